"""Constraints on ride indices: ``"max.dlc <= 0.3"``, ``{"static_sag.FL": (None, 0.12)}``.

One parser for the two places that take constraints: :meth:`randvib.SweepResult.where` (which
designs of a study are feasible) and :meth:`randvib.Evaluator.minimize` (an optimiser's
inequality constraints). A constraint is given as

* a string ``"index <= value"``, ``"index >= value"`` (``<`` and ``>`` mean the same) or
  ``"low <= index <= high"``, values in the index's SI unit (``"static_sag.FL <= 0.12"``);
* a dict entry ``index: (low, high)`` with ``None`` for an open side, or ``index: high``
  (an upper bound).
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

import numpy as np

__all__ = ["Constraint", "parse_constraints"]

_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_NAME = r"[A-Za-z_][\w.]*"
_ONE = re.compile(rf"^\s*({_NAME})\s*(<=|>=|<|>)\s*({_NUMBER})\s*$")
_FLIPPED = re.compile(rf"^\s*({_NUMBER})\s*(<=|>=|<|>)\s*({_NAME})\s*$")
_RANGE = re.compile(rf"^\s*({_NUMBER})\s*(<=|<)\s*({_NAME})\s*(<=|<)\s*({_NUMBER})\s*$")


@dataclass(frozen=True)
class Constraint:
    """``lower <= index <= upper`` (either side may be None).

    Parameters
    ----------
    index : str
        An index name (e.g. ``"max.dlc"``, ``"static_sag.FL"``).
    lower, upper : float, optional
        Bounds in the index's SI unit; None for an open side.

    Examples
    --------
    >>> c = Constraint("static_sag.FL", upper=0.12)                 # [m]
    >>> str(c), c.satisfied([0.10, 0.12, 0.15]).tolist()
    ('static_sag.FL <= 0.12', [True, True, False])
    """

    index: str
    lower: float | None = None
    upper: float | None = None

    def satisfied(self, values) -> np.ndarray:
        """Boolean mask of the values that satisfy the constraint (NaN never does).

        Parameters
        ----------
        values : array_like
            Values of the index, in its SI unit (``inf`` compares as infinite).

        Returns
        -------
        ndarray of bool
            The shape of ``values``; True where ``lower <= value <= upper``.

        Examples
        --------
        >>> c = Constraint("dlc.W", 0.1, 0.3)
        >>> c.satisfied([0.05, 0.2, 0.3, float("nan"), float("inf")]).tolist()
        [False, True, True, False, False]
        """
        v = np.asarray(values, dtype=float)
        ok = np.isfinite(v) | np.isinf(v)
        if self.lower is not None:
            ok &= v >= self.lower
        if self.upper is not None:
            ok &= v <= self.upper
        return ok & ~np.isnan(v)

    def __str__(self) -> str:
        if self.lower is not None and self.upper is not None:
            return f"{self.lower:g} <= {self.index} <= {self.upper:g}"
        if self.upper is not None:
            return f"{self.index} <= {self.upper:g}"
        return f"{self.index} >= {self.lower:g}"


def _from_string(text: str) -> Constraint:
    m = _RANGE.match(text)
    if m:
        low, high = float(m.group(1)), float(m.group(5))
        if low > high:
            raise ValueError(f"constraints: {text!r}: low {low!r} > high {high!r} (no value "
                             "satisfies it)")
        return Constraint(m.group(3), low, high)
    m = _ONE.match(text)
    if m:
        name, op, value = m.group(1), m.group(2), float(m.group(3))
        return Constraint(name, upper=value) if op[0] == "<" else Constraint(name, lower=value)
    m = _FLIPPED.match(text)
    if m:
        value, op, name = float(m.group(1)), m.group(2), m.group(3)
        return Constraint(name, lower=value) if op[0] == "<" else Constraint(name, upper=value)
    raise ValueError(f"constraints: cannot read {text!r}; write 'index <= value', "
                     "'index >= value' or 'low <= index <= high' (e.g. 'max.dlc <= 0.3')")


def _from_bounds(name: str, bounds) -> Constraint:
    if isinstance(bounds, int | float):
        return Constraint(name, upper=float(bounds))
    try:
        low, high = bounds
    except (TypeError, ValueError):
        raise ValueError(f"constraints: {name!r}: expected (low, high) or an upper bound, "
                         f"got {bounds!r}") from None
    if low is None and high is None:
        raise ValueError(f"constraints: {name!r}: give at least one bound")
    c = Constraint(name, None if low is None else float(low),
                   None if high is None else float(high))
    if c.lower is not None and c.upper is not None and c.lower > c.upper:
        raise ValueError(f"constraints: {name!r}: low {c.lower!r} > high {c.upper!r}")
    return c


def parse_constraints(spec) -> list[Constraint]:
    """Constraints from strings, a dict of bounds, Constraint objects or a mix.

    Parameters
    ----------
    spec : str, dict, Constraint, a sequence of them, or None
        ``"index <= value"``, ``"index >= value"`` (``<``/``>`` mean the same),
        ``"low <= index <= high"``; ``{index: (low, high)}`` with None for an open side or
        ``{index: high}``; values in the index's SI unit. None gives no constraints.

    Returns
    -------
    list of Constraint

    Raises
    ------
    ValueError
        If a string cannot be read, a dict entry has no bound or ``low > high``.
    TypeError
        If an item is none of the above.

    Examples
    --------
    >>> [str(c) for c in parse_constraints(["max.dlc <= 0.3", "0.9 <= body_frequency.bounce "
    ...                                     "<= 1.4", {"static_sag.FL": (None, 0.12)}])]
    ['max.dlc <= 0.3', '0.9 <= body_frequency.bounce <= 1.4', 'static_sag.FL <= 0.12']
    """
    if spec is None:
        return []
    if isinstance(spec, str | Constraint | Mapping):
        spec = [spec]
    out: list[Constraint] = []
    for item in spec if isinstance(spec, Iterable) else [spec]:
        if isinstance(item, Constraint):
            out.append(item)
        elif isinstance(item, str):
            out.append(_from_string(item))
        elif isinstance(item, Mapping):
            out += [_from_bounds(str(k), v) for k, v in item.items()]
        else:
            raise TypeError(f"constraints: expected strings, dicts or Constraints, got "
                            f"{item!r}")
    return out
