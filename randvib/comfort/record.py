"""Measured acceleration records: a uniformly sampled series read from CSV.

Accepted files: comma, semicolon, tab or whitespace separated; ``#`` comment lines and blank
lines skipped; an optional header row of column names; numbers in the C locale (decimal
point). The sample rate comes either from ``fs=`` or from a time column [s] (named ``t``,
``time``, ``time_s``, ``timestamp``, ``seconds`` or ``s``, optionally followed by a unit in
brackets, e.g. ``time [s]``), whose steps must be uniform within 1 %.
"""

from __future__ import annotations

import csv
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .._validate import check_positive, parse_number

__all__ = ["Record", "read_record"]

_TIME_NAMES = {"t", "time", "time_s", "timestamp", "seconds", "s", "sec"}
_UNIFORM_RTOL = 0.01


@dataclass(frozen=True)
class Record:
    """A uniformly sampled acceleration record.

    Attributes
    ----------
    a : numpy.ndarray
        Samples [m/s²] (after ``scale``).
    fs : float
        Sample rate [Hz].
    t0 : float
        Time of the first sample [s].
    column : str
        Name of the data column read.
    source : str
        File the record came from.
    time_column : str or None
        Name of the time column used for ``fs``, if any.

    Examples
    --------
    >>> import numpy as np
    >>> rec = Record(np.zeros(1000), 100.0)
    >>> rec.duration_s, rec.column
    (10.0, 'a')
    """

    a: np.ndarray = field(repr=False)
    fs: float
    t0: float = 0.0
    column: str = "a"
    source: str = "<array>"
    time_column: str | None = None

    @property
    def duration_s(self) -> float:
        """Record duration ``n / fs`` [s]."""
        return self.a.size / self.fs

    @property
    def t(self) -> np.ndarray:
        """Sample times [s]."""
        return self.t0 + np.arange(self.a.size) / self.fs


def _is_time_name(name: str) -> bool:
    base = re.sub(r"[\[(].*?[\])]", "", name).strip().lower().replace(" ", "_")
    return base.rstrip("_") in _TIME_NAMES


def _split_lines(path: Path):
    """(line number, fields) of the non-comment lines, split on the detected delimiter."""
    try:
        text = path.read_text(encoding="utf-8-sig")
    except FileNotFoundError:
        raise FileNotFoundError(f"{path}: no such file") from None
    except UnicodeDecodeError as exc:
        raise ValueError(f"{path}: not a UTF-8 text file ({exc.reason})") from None
    lines = [(i, ln) for i, ln in enumerate(text.splitlines(), start=1)
             if ln.strip() and not ln.lstrip().startswith("#")]
    if not lines:
        raise ValueError(f"{path}: no data (empty, or only comments)")
    first = lines[0][1]
    delim = next((d for d in (",", ";", "\t") if d in first), None)
    if delim is None:
        return [(i, ln.split()) for i, ln in lines]
    return [(i, [c.strip() for c in next(csv.reader([ln], delimiter=delim))])
            for i, ln in lines]


def _parse_float(cell: str, path: Path, line: int, name: str) -> float:
    return parse_number(cell, f"{path}: line {line}, column {name!r}")

def _header(rows, path: Path):
    """Column names and the data rows (a first row that is not all numbers is a header)."""
    first = rows[0][1]
    try:
        [float(c) for c in first]
    except ValueError:
        names = [c or f"column {j}" for j, c in enumerate(first)]
        if len(set(names)) != len(names):
            raise ValueError(f"{path}: line {rows[0][0]}: duplicate column names "
                             f"{names}") from None
        return names, rows[1:]
    return [str(j) for j in range(len(first))], rows


def _pick_column(names, column, time_col, path: Path) -> int:
    if column is None:
        data = [j for j in range(len(names)) if j != time_col]
        if len(data) != 1:
            raise ValueError(f"column: {path} has data columns {[names[j] for j in data]}; "
                             "choose one with column=")
        return data[0]
    if isinstance(column, int):
        if not -len(names) <= column < len(names):
            raise ValueError(f"column: index {column} out of range for {path} "
                             f"({len(names)} columns)")
        return column % len(names)
    if column not in names:
        raise ValueError(f"column: no column {column!r} in {path}; columns: {names}")
    return names.index(column)


def _rate_from_time(t: np.ndarray, lines: list[int], path: Path, name: str) -> float:
    if t.size < 2:
        raise ValueError(f"{path}: column {name!r}: need at least two time stamps")
    dt = np.diff(t)
    bad = np.flatnonzero(dt <= 0)
    if bad.size:
        i = int(bad[0]) + 1
        raise ValueError(f"{path}: line {lines[i]}, column {name!r}: time stamp {float(t[i])!r}"
                         f" does not increase (previous {float(t[i - 1])!r})")
    step = float(np.median(dt))
    bad = np.flatnonzero(np.abs(dt - step) > _UNIFORM_RTOL * step)
    if bad.size:
        i = int(bad[0]) + 1
        raise ValueError(
            f"{path}: line {lines[i]}, column {name!r}: non-uniform time stamps (step "
            f"{dt[i - 1]:.6g} s against the median {step:.6g} s, at {bad.size} place(s)); "
            "resample the record to a uniform rate first")
    return (t.size - 1) / float(t[-1] - t[0])


def read_record(path, column: str | int | None = None, fs: float | None = None, *,
                scale: float = 1.0) -> Record:
    """Read an acceleration record from a CSV file.

    Parameters
    ----------
    path : str or path-like
        CSV file (see the module docstring for the accepted layout).
    column : str or int, optional
        Data column (name, or 0-based index). Default: the only column that is not the
        time column.
    fs : float, optional
        Sample rate [Hz]. Required when the file has no time column; when it has one, the
        two must agree within 1 %.
    scale : float
        Factor applied to the samples to get m/s² (e.g. 9.80665 for a record in g).

    Returns
    -------
    Record

    Raises
    ------
    FileNotFoundError, ValueError
        With the file, line and column of the problem: unreadable numbers, short rows,
        unknown columns, missing sample rate, decreasing or non-uniform time stamps.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "seat.csv"
    >>> _ = p.write_text("time [s],az\\n0.00,0.1\\n0.01,-0.2\\n0.02,0.3\\n")
    >>> rec = read_record(p)
    >>> rec.fs, rec.column, rec.time_column
    (100.0, 'az', 'time [s]')
    """
    path = Path(path)
    scale = check_positive("scale", scale)
    if column is not None and (isinstance(column, bool) or not isinstance(column, int | str)):
        raise TypeError(f"column: must be a column name or index, got {column!r}")
    names, rows = _header(_split_lines(path), path)
    if not rows:
        raise ValueError(f"{path}: no data rows after the header")
    time_col = next((j for j, n in enumerate(names) if _is_time_name(n)), None)
    j = _pick_column(names, column, time_col, path)
    if j == time_col:
        raise ValueError(f"column: {names[j]!r} is the time column of {path}")
    width = max(j, -1 if time_col is None else time_col) + 1
    for line, cells in rows:
        if len(cells) < width:
            raise ValueError(f"{path}: line {line}: {len(cells)} fields, expected at least "
                             f"{width} (column {names[width - 1]!r} missing)")
    lines = [line for line, _ in rows]
    a = np.array([_parse_float(c[j], path, ln, names[j]) for ln, c in rows]) * scale
    t0, rate = 0.0, None
    if time_col is not None:
        t = np.array([_parse_float(c[time_col], path, ln, names[time_col]) for ln, c in rows])
        rate, t0 = _rate_from_time(t, lines, path, names[time_col]), float(t[0])
    if fs is not None:
        fs = check_positive("fs", fs)
        if rate is not None and abs(rate - fs) > _UNIFORM_RTOL * fs:
            raise ValueError(f"fs: {fs!r} Hz disagrees with the time column {names[time_col]!r} "
                             f"of {path} ({rate:.6g} Hz)")
        rate = fs
    if rate is None:
        raise ValueError(f"fs: {path} has no time column (named one of {sorted(_TIME_NAMES)}); "
                         "give the sample rate with fs=")
    return Record(a, float(rate), t0, names[j], str(path),
                  None if time_col is None else names[time_col])
