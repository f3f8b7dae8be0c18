"""The public API of randvib, found by walking ``__all__`` (no list written twice).

A *namespace* is ``randvib``, every public top-level module or subpackage of randvib, and
every module named in a namespace's ``__all__`` (``randvib.pavement.layered``...). Each public
object is documented once, at its *canonical* path: the first namespace (in :func:`namespaces`
order: ``randvib`` first, then by name) whose ``__all__`` holds it; the other namespaces link
to it. A new subpackage therefore appears in the reference as soon as it has an ``__all__``.

This module imports nothing from Sphinx: ``tests/test_docs.py`` uses it to walk the same
API for the docstring-completeness check.
"""

from __future__ import annotations

import functools
import importlib
import inspect
import pkgutil
import types
from dataclasses import dataclass

PACKAGE = "randvib"


@dataclass(frozen=True)
class PublicName:
    """One public object at its canonical path."""

    namespace: str      # e.g. "randvib.road"
    name: str           # e.g. "ISO8608"
    obj: object

    @property
    def path(self) -> str:
        return f"{self.namespace}.{self.name}"

    @property
    def kind(self) -> str:
        if isinstance(self.obj, types.ModuleType):
            return "module"
        if inspect.isclass(self.obj):
            return "exception" if issubclass(self.obj, BaseException) else "class"
        if callable(self.obj):
            return "function"
        return "data"

    @property
    def home(self) -> str:
        """The module that defines the object (its ``__module__``; the namespace for data)."""
        return getattr(self.obj, "__module__", None) or self.namespace


def public_names(module: types.ModuleType) -> list[str]:
    """``module.__all__``, or the names defined in the module when it has no ``__all__``."""
    names = getattr(module, "__all__", None)
    if names is not None:
        return list(names)
    return sorted(n for n, v in vars(module).items() if not n.startswith("_")
                  and getattr(v, "__module__", None) == module.__name__)


def namespaces() -> list[types.ModuleType]:
    """Every public namespace, ``randvib`` first, then sorted by dotted name."""
    root = importlib.import_module(PACKAGE)
    found: dict[str, types.ModuleType] = {PACKAGE: root}
    for info in pkgutil.iter_modules(root.__path__):
        if not info.name.startswith("_"):
            found[f"{PACKAGE}.{info.name}"] = importlib.import_module(f"{PACKAGE}.{info.name}")
    queue = list(found.values())
    while queue:
        module = queue.pop()
        for name in public_names(module):
            value = getattr(module, name)
            if isinstance(value, types.ModuleType) and value.__name__.startswith(PACKAGE) \
                    and value.__name__ not in found:
                found[value.__name__] = value
                queue.append(value)
    rest = sorted(n for n in found if n != PACKAGE)
    return [found[PACKAGE]] + [found[n] for n in rest]


def _key(name: str, obj: object) -> tuple:
    if isinstance(obj, types.ModuleType):
        return ("module", obj.__name__)
    if inspect.isclass(obj) or inspect.isroutine(obj):
        return ("def", id(obj))
    return ("data", name, id(obj))


@functools.cache
def walk() -> tuple[list[types.ModuleType], dict[str, list[PublicName]], dict[str, list]]:
    """Namespaces, the canonical names documented in each, and the re-exports of each.

    Returns ``(modules, own, reexports)``: ``own[ns]`` the names documented on ``ns``'s page,
    ``reexports[ns]`` pairs ``(name, canonical PublicName)`` of the names it re-exports.
    """
    modules = namespaces()
    canonical: dict[tuple, PublicName] = {}
    own: dict[str, list[PublicName]] = {m.__name__: [] for m in modules}
    reexports: dict[str, list] = {m.__name__: [] for m in modules}
    for module in modules:
        for name in public_names(module):
            obj = getattr(module, name)
            if isinstance(obj, types.ModuleType):
                continue
            key = _key(name, obj)
            if key in canonical:
                reexports[module.__name__].append((name, canonical[key]))
            else:
                canonical[key] = PublicName(module.__name__, name, obj)
                own[module.__name__].append(canonical[key])
    return modules, own, reexports


def documented() -> list[PublicName]:
    """Every public object once, at its canonical path."""
    _, own, _ = walk()
    return [p for names in own.values() for p in names]


# ---------------------------------------------------------------- pages (reStructuredText)

def _title(text: str, char: str = "=") -> list[str]:
    return [text, char * len(text), ""]


def _summary(obj: object) -> str:
    doc = inspect.getdoc(obj) or ""
    first = doc.strip().split("\n\n")[0].replace("\n", " ").strip()
    return first or "(no docstring)"


def namespace_page(module: types.ModuleType, own: list[PublicName], reexports: list) -> str:
    name = module.__name__
    lines = _title(f"``{name}``")
    # ``randvib.sweep`` is both a module and (in ``randvib``) the function ``rv.sweep``: the
    # module is then described without an index entry (no duplicate target).
    shadowed = any(p.path == name for names in _all_own().values() for p in names)
    lines += [f".. automodule:: {name}", "   :no-members:"]
    lines += ["   :no-index:"] if shadowed else []
    lines += ["", f".. currentmodule:: {name}", ""]
    submodules = [n for n in public_names(module)
                  if isinstance(getattr(module, n), types.ModuleType)]
    groups = [("Classes", ("class",)), ("Functions", ("function",)),
              ("Exceptions and warnings", ("exception",))]
    for heading, kinds in groups:
        entries = [p for p in own if p.kind in kinds]
        if entries:
            lines += _title(heading, "-")
            lines += [".. autosummary::", "   :toctree: api", "   :nosignatures:", ""]
            lines += [f"   {p.name}" for p in entries] + [""]
    data = [p for p in own if p.kind == "data"]
    if data:
        lines += _title("Constants and tables", "-")
        for p in data:
            lines += _data_entry(p)
    if submodules:
        lines += _title("Subpackages and modules", "-")
        lines += [f"* :mod:`{getattr(module, n).__name__}`" for n in submodules] + [""]
    if reexports:
        lines += _title("Also available here", "-")
        lines += [f"``{name}.{n}`` is :py:obj:`{p.path}` ({p.kind})." if n == p.name else
                  f"``{name}.{n}`` is :py:obj:`{p.path}` ({p.kind}), under another name."
                  for n, p in reexports]
        lines = lines[:-len(reexports)] + [f"* {t}" for t in lines[-len(reexports):]] + [""]
    return "\n".join(lines) + "\n"


def _all_own() -> dict[str, list[PublicName]]:
    return walk()[1]


def _data_doc(p: PublicName) -> str:
    """The ``#:`` comment (or string after the assignment) documenting a constant, found in
    the randvib module that assigns it."""
    import sys

    from sphinx.pycode import ModuleAnalyzer

    for modname in sorted(m for m in sys.modules if m.split(".")[0] == PACKAGE):
        module = sys.modules[modname]
        if getattr(module, p.name, None) is not p.obj:
            continue
        try:
            docs = ModuleAnalyzer.for_module(modname).find_attr_docs()
        except Exception:  # a module without source (never in a source tree)
            continue
        if ("", p.name) in docs:
            return "\n".join(docs[("", p.name)]).strip()
    return ""


def _data_entry(p: PublicName) -> list[str]:
    lines = [f".. py:data:: {p.name}", f"   :type: {type(p.obj).__name__}", ""]
    doc = _data_doc(p) or "(undocumented)"
    lines += [f"   {line}" if line else "" for line in doc.splitlines()] + [""]
    text = repr(p.obj)
    if len(text) <= 300:
        lines += ["   Value::", "", f"      {text}", ""]
    elif isinstance(p.obj, dict):
        keys = ", ".join(f"``{k!r}``" for k in list(p.obj)[:40])
        lines += [f"   Keys: {keys}{' ...' if len(p.obj) > 40 else ''}", ""]
    return lines


def namespace_pages() -> dict[str, str]:
    modules, own, reexports = walk()
    return {m.__name__: namespace_page(m, own[m.__name__], reexports[m.__name__])
            for m in modules}


def index_page() -> str:
    modules, own, _ = walk()
    lines = _title("API reference")
    lines += ["Generated from the package: every name in the ``__all__`` of ``randvib``, of each",
              "public module and subpackage, and of the modules they export, documented once",
              "at its canonical path (the others link there).", "",
              f"{sum(len(v) for v in own.values())} public names in {len(modules)} namespaces.",
              "", ".. list-table::", "   :header-rows: 1", "   :widths: 30 70", "",
              "   * - namespace", "     - what"]
    for m in modules:
        lines += [f"   * - :doc:`{m.__name__}`", f"     - {_summary(m)}"]
    lines += ["", ".. toctree::", "   :hidden:", ""]
    lines += [f"   {m.__name__}" for m in modules]
    return "\n".join(lines) + "\n"
