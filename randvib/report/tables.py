"""Tables of the report's page: columns that carry their unit, rows that can be flagged,
and the number formats."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..plotting.units import pretty_unit

__all__ = ["Column", "Row", "Table", "fmt", "fmt_hours", "fmt_probability"]


@dataclass(frozen=True)
class Column:
    """A column: its ``title``, ``unit`` (plain form, e.g. ``"m/s^2"``; ``"1"`` for
    dimensionless, ``""`` for text) and a ``note`` (what it means, shown on hover)."""

    title: str
    unit: str = ""
    note: str = ""

    @property
    def heading(self) -> str:
        """``"a_w [m/s²]"`` (text columns: the title alone)."""
        return f"{self.title} [{pretty_unit(self.unit)}]" if self.unit else self.title


@dataclass
class Row:
    """A row of cell texts; ``flagged`` rows are marked (outside the model's validity),
    ``note`` says why."""

    cells: list[str]
    flagged: bool = False
    note: str = ""


@dataclass
class Table:
    """A table of the page."""

    columns: list[Column]
    rows: list[Row] = field(default_factory=list)
    caption: str = ""
    name: str = ""

    def add(self, cells, *, flagged: bool = False, note: str = "") -> None:
        if len(cells) != len(self.columns):
            raise ValueError(f"cells: expected {len(self.columns)} cells, got {len(cells)}")
        self.rows.append(Row([str(c) for c in cells], flagged, note))


def fmt(x, digits: int = 3) -> str:
    """A number with ``digits`` significant digits; None or NaN as a dash, inf as ∞.

    The number is first rounded to 12 significant digits, so that values equal up to
    round-off print alike (the full car's rear static loads are 64174.99999999999 and
    64175.00000000001 N).

    Examples
    --------
    >>> fmt(0.123456), fmt(None), fmt(float("inf")), fmt(2.5e-13)
    ('0.123', '–', '∞', '2.5e-13')
    >>> fmt(64174.99999999999 / 1e3, 4), fmt(64175.00000000001 / 1e3, 4)
    ('64.17', '64.17')
    """
    if x is None:
        return "–"
    x = float(x)
    if np.isnan(x):
        return "–"
    if np.isinf(x):
        return "∞" if x > 0 else "−∞"
    return f"{float(f'{x:.12g}'):.{digits}g}"


def fmt_probability(p, floor: float = 1e-12) -> str:
    """A probability with 2 significant digits, ``"< 1e-12"`` below ``floor``.

    Examples
    --------
    >>> fmt_probability(4.37e-4), fmt_probability(7e-181)
    ('0.00044', '< 1e-12')
    """
    if p is not None and np.isfinite(p) and p < floor:
        return f"< {floor:.0e}"
    return fmt(p, 2)


def fmt_hours(seconds) -> str:
    """A duration [s] in hours, ``"> 1000 h"`` beyond a thousand hours.

    Examples
    --------
    >>> fmt_hours(7200.0), fmt_hours(5e7)
    ('2 h', '> 1000 h')
    """
    if seconds is None:
        return "–"
    hours = float(seconds) / 3600.0
    return "> 1000 h" if hours > 1000.0 else f"{hours:.3g} h"
