"""Lazy package attributes (PEP 562): a public name imports its module on first use.

:func:`install` gives a package a module ``__getattr__`` over a table ``name -> (module,
attribute)`` and makes sure that importing a submodule never hides a function of the same
name (``randvib.sweep``, ``randvib.road.iri``): an eager package bound the function after
the submodule, and so does this one.
"""

from __future__ import annotations

import importlib
import importlib.util
import sys
import types

__all__ = ["install"]


class _Package(types.ModuleType):
    """A package module whose function-over-submodule names stay functions."""

    def __setattr__(self, name, value):
        shadowed = self.__dict__.get("_FUNCTION_OVER_MODULE", ())
        if name in shadowed and isinstance(value, types.ModuleType):
            value = getattr(value, name)
        super().__setattr__(name, value)


def _has_submodule(package: str, name: str) -> bool:
    try:
        return importlib.util.find_spec(f"{package}.{name}") is not None
    except (ImportError, ValueError):     # (a module in sys.modules without a spec)
        return False


def install(package: str, table: dict, function_over_module=()) -> None:
    """Make the names of ``table`` (``name -> (module, attribute or None)``, modules
    relative to ``package``) attributes of ``package`` imported on first access, and any
    public submodule of ``package`` (a name not starting with ``_``) too."""
    mod = sys.modules[package]
    mod.__dict__["_FUNCTION_OVER_MODULE"] = frozenset(function_over_module)

    def __getattr__(name: str):
        try:
            module, attr = table[name]
        except KeyError:
            # a public submodule not in the table (``rv.iso2631``, ``rv.comfort``) imports
            # on first access too, as it would after ``import randvib.iso2631``
            if name.startswith("_") or not _has_submodule(package, name):
                raise AttributeError(f"module {package!r} has no attribute {name!r}") from None
            module, attr = name, None
        target = importlib.import_module(f".{module}", package)
        value = target if attr is None else getattr(target, attr)
        setattr(mod, name, value)          # later look-ups skip __getattr__
        return value

    def __dir__() -> list[str]:
        return sorted(set(mod.__dict__) | set(table))

    mod.__dict__["__getattr__"] = __getattr__
    mod.__dict__["__dir__"] = __dir__
    mod.__class__ = _Package
