"""Which public callables miss a docstring section: summary, Parameters, Returns, Examples.

Used by ``tests/test_docs.py``; walks the same public API as the reference (:mod:`.api`).
A function or method needs a summary line; **Parameters** when it takes any (beyond
``self``/``cls``); **Returns** (or **Yields**) when it returns a value (a return annotation
other than ``None``, or a ``return <value>`` in its source); **Examples** always. A class
needs a summary, **Parameters** (or **Attributes**) when its constructor takes any, and
**Examples**; exceptions and warning categories need a summary only. Properties need a
summary only.
"""

from __future__ import annotations

import ast
import inspect
import re
import textwrap
from dataclasses import dataclass

from .api import documented


@dataclass(frozen=True)
class Gap:
    """One callable and the sections it misses."""

    module: str     # the defining module
    name: str       # the public path (methods: path.method)
    missing: tuple[str, ...]


def _has(doc: str, *sections: str) -> bool:
    return any(re.search(rf"^\s*{s}\s*\n\s*-{{3,}}\s*$", doc, flags=re.M) for s in sections)


def _parameters(obj) -> list[str]:
    try:
        sig = inspect.signature(obj)
    except (TypeError, ValueError):
        return []
    return [p for p in sig.parameters if p not in ("self", "cls")]


def _returns_value(func) -> bool:
    func = inspect.unwrap(func)
    ann = getattr(func, "__annotations__", {}).get("return", inspect.Signature.empty)
    if ann is not inspect.Signature.empty:
        return ann not in (None, "None", type(None), "NoReturn")
    try:
        tree = ast.parse(textwrap.dedent(inspect.getsource(func)))
    except (OSError, TypeError, SyntaxError):
        return False
    top = tree.body[0]
    for node in ast.walk(top):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.Lambda) \
                and node is not top:
            continue
        if isinstance(node, ast.Yield | ast.YieldFrom):
            return True
        if isinstance(node, ast.Return) and node.value is not None and not (
                isinstance(node.value, ast.Constant) and node.value.value is None):
            return True
    return False


def _function_gaps(func, doc: str) -> list[str]:
    missing = []
    if not doc.strip():
        return ["summary", "Parameters", "Returns", "Examples"][: 1 + 3]
    if _parameters(func) and not _has(doc, "Parameters", "Other Parameters"):
        missing.append("Parameters")
    if _returns_value(func) and not _has(doc, "Returns", "Yields"):
        missing.append("Returns")
    if not _has(doc, "Examples"):
        missing.append("Examples")
    return missing


def _class_gaps(cls) -> list[tuple[str, list[str]]]:
    doc = inspect.getdoc(cls) or ""
    if issubclass(cls, BaseException):
        return [("", [] if doc.strip() else ["summary"])]
    own = [] if doc.strip() else ["summary"]
    if _parameters(cls) and not _has(doc, "Parameters", "Attributes"):
        own.append("Parameters")
    if not _has(doc, "Examples"):
        own.append("Examples")
    out = [("", own)]
    for name, value in vars(cls).items():
        if name.startswith("_"):
            continue
        if isinstance(value, property):
            out.append((name, [] if (value.__doc__ or "").strip() else ["summary"]))
            continue
        if isinstance(value, staticmethod | classmethod):
            value = value.__func__
        if inspect.isfunction(value):
            out.append((name, _function_gaps(value, inspect.getdoc(value) or "")))
    return out


def gaps() -> list[Gap]:
    """Every public callable with missing sections (documented ones are not listed)."""
    found: list[Gap] = []
    for p in documented():
        if p.kind in ("class", "exception"):
            for member, missing in _class_gaps(p.obj):
                if missing:
                    name = f"{p.path}.{member}" if member else p.path
                    found.append(Gap(p.home, name, tuple(missing)))
        elif p.kind == "function":
            missing = _function_gaps(p.obj, inspect.getdoc(p.obj) or "")
            if missing:
                found.append(Gap(p.home, p.path, tuple(missing)))
    return found


def counts() -> dict[str, int]:
    """Defining module -> number of callables with a gap."""
    out: dict[str, int] = {}
    for g in gaps():
        out[g.module] = out.get(g.module, 0) + 1
    return dict(sorted(out.items()))
