"""Reading and writing measured longitudinal profiles: CSV and the ERD text format.

Both readers return a :class:`~randvib.road.profile.Profile` (heights in m on a uniform grid,
one or two tracks) and refuse to guess units: a height in mm read as m is a factor 1000 in
every index. Errors name the file, the line and the column.

**CSV** — one distance column followed by one or two elevation columns, separated by commas,
semicolons, tabs or blanks; lines starting with ``#`` and blank lines are skipped. An optional
header row names the columns and states their units in brackets, e.g.
``distance [m], left [mm], right [mm]``; units given as ``units=`` / ``distance_units=``
override the header. Distances must be uniformly spaced.

**ERD** (the text "ERD" format of UMTRI's profile software, as found in LTPP data). The subset
supported:

* line 1 starts with ``ERDFILEV2``;
* line 2 holds comma-separated numbers of which randvib reads field 1 (number of channels),
  field 2 (samples per channel) and field 6 (the sample spacing); the others are not
  interpreted (the writer puts ``-1, 1, 5`` in fields 3–5 and ``-1`` in field 7, as
  published LTPP files do);
* keyword lines (an 8-character keyword, then its value) up to a line ``END``: ``UNITSNAM``
  (one 8-character unit per channel — required unless ``units=`` is given), ``XUNITS``
  (distance unit, default m), ``SHORTNAM`` (8-character channel names), ``SCALFACT`` (one
  multiplier per channel), ``TITLE``, ``DATE``, and the randvib extension ``XSTART``
  (position of the first sample, default 0); other keywords are kept in ``meta``;
* then the samples as text, one line per sample with one number per channel (blank- or
  comma-separated). Binary ERD files are not supported.

Units understood: m, cm, mm, um (µm), km, in, ft, mi.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .._validate import parse_number
from .profile import Profile

__all__ = ["read_erd", "read_profile_csv", "write_erd", "write_profile_csv"]

UNITS = {"m": 1.0, "cm": 1e-2, "mm": 1e-3, "um": 1e-6, "µm": 1e-6, "km": 1e3,
         "in": 0.0254, "ft": 0.3048, "mi": 1609.344}
_UNIT_IN_NAME = re.compile(r"^(.*?)\s*[\[(]\s*([^\])]+?)\s*[\])]\s*$")


def _unit_factor(unit: str | None, where: str) -> float:
    key = str(unit).strip()
    if key not in UNITS and key.lower() in UNITS:
        key = key.lower()
    if key not in UNITS:
        raise ValueError(f"{where}: unknown unit {unit!r}; use one of {sorted(UNITS)}")
    return UNITS[key]


def _per_column(value, n: int, name: str) -> list:
    if value is None or isinstance(value, str):
        return [value] * n
    vals = list(value)
    if len(vals) != n:
        raise ValueError(f"{name}: expected {n} entries (one per elevation column), got {vals!r}")
    return vals


def _split(line: str) -> list[str]:
    for sep in (",", ";", "\t"):
        if sep in line:
            return [t.strip() for t in line.split(sep)]
    return line.split()


def _number(token: str, path, line: int, col: int) -> float:
    return parse_number(token, f"{path}, line {line}, column {col}")

def _uniform_grid(x: np.ndarray, path, first_line: list[int]) -> None:
    d = np.diff(x)
    bad = np.flatnonzero(d <= 0)
    if bad.size:
        i = int(bad[0])
        raise ValueError(f"{path}, line {first_line[i + 1]}, column 1: distances must increase "
                         f"({float(x[i])!r} then {float(x[i + 1])!r})")
    off = np.abs(d - np.median(d)) > 1e-6 * np.median(d) + 1e-12
    if np.any(off):
        i = int(np.flatnonzero(off)[0])
        typical = float(np.median(d))
        raise ValueError(f"{path}, line {first_line[i + 1]}, column 1: distances are not "
                         f"uniformly spaced (step {float(d[i]):.6g} m, typical {typical:.6g} m); "
                         "resample the profile, or pass the positions to rv.road.iri(x=...)")


def _make_profile(x, heights, track_y, meta) -> Profile:
    T = heights.shape[0]
    ty = (0.0,) * T if track_y is None else tuple(float(v) for v in track_y)
    x = x[0] + np.arange(x.size) * (x[-1] - x[0]) / (x.size - 1)   # exact uniform grid
    return Profile(x, heights, ty, None, "measured", meta)


# ---------------------------------------------------------------------- CSV

def _parse_header(tokens, path, line) -> tuple[list[str], list[str | None]]:
    names, units = [], []
    for tok in tokens:
        m = _UNIT_IN_NAME.match(tok)
        names.append(m.group(1).strip() if m else tok.strip())
        units.append(m.group(2) if m else None)
    return names, units


def read_profile_csv(path, *, units: str | Sequence[str] | None = None,
                     distance_units: str | None = None,
                     track_y: Sequence[float] | None = None) -> Profile:
    """Read a longitudinal profile from a CSV file (see the module docstring).

    Parameters
    ----------
    path : str or Path
        The file.
    units : str or sequence of str, optional
        Unit of the elevation column(s) (e.g. ``"mm"``), overriding the header.
    distance_units : str, optional
        Unit of the distance column, overriding the header.
    track_y : sequence of float, optional
        Lateral positions of the tracks [m] (default 0 for each).

    Returns
    -------
    Profile
        Heights in m, distances in m; ``meta`` holds the column names, units and source.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "p.csv"
    >>> _ = p.write_text("distance [m],left [mm]\\n0,1.5\\n0.25,2.5\\n0.5,0\\n")
    >>> prof = read_profile_csv(p)
    >>> prof.dx, prof.heights[0].tolist()
    (0.25, [0.0015, 0.0025, 0.0])
    """
    path = Path(path)
    rows: list[list[str]] = []
    lines: list[int] = []
    header = None
    with path.open(encoding="utf-8-sig") as fh:
        for ln, raw in enumerate(fh, start=1):
            text = raw.strip()
            if not text or text.startswith("#"):
                continue
            tokens = _split(text)
            if header is None and not rows and not _is_numeric(tokens[0]):
                header = _parse_header(tokens, path, ln)
                continue
            rows.append(tokens)
            lines.append(ln)
    if not rows:
        raise ValueError(f"{path}: no data rows")
    ncol = len(header[0]) if header else len(rows[0])
    if ncol not in (2, 3):
        raise ValueError(f"{path}, line {lines[0]}: expected a distance column and one or two "
                         f"elevation columns, got {ncol} columns")
    data = np.empty((len(rows), ncol))
    for r, (tokens, ln) in enumerate(zip(rows, lines, strict=True)):
        if len(tokens) != ncol:
            raise ValueError(f"{path}, line {ln}: expected {ncol} fields, got {len(tokens)}")
        data[r] = [_number(t, path, ln, c + 1) for c, t in enumerate(tokens)]
    names, head_units = header if header else (
        ["distance"] + [f"elevation{j}" for j in range(ncol - 1)], [None] * ncol)
    x_unit = distance_units or head_units[0]
    h_units = [u or hu for u, hu in zip(_per_column(units, ncol - 1, "units"), head_units[1:],
                                        strict=True)]
    if x_unit is None:
        raise ValueError(f"{path}, column 1 ({names[0]!r}): distance units not stated; write "
                         "e.g. 'distance [m]' in the header, or pass distance_units='m' (randvib "
                         "profile: --distance-units m)")
    for j, u in enumerate(h_units):
        if u is None:
            raise ValueError(f"{path}, column {j + 2} ({names[j + 1]!r}): elevation units not "
                             "stated; write e.g. 'left [mm]' in the header, or pass units='mm' "
                             "(randvib profile: --units mm)")
    x = data[:, 0] * _unit_factor(x_unit, f"{path}, column 1")
    if x.size < 2:
        raise ValueError(f"{path}: a profile needs at least two samples, got {x.size}")
    _uniform_grid(x, path, lines)
    heights = (data[:, 1:] * np.array([_unit_factor(u, f"{path}, column {j + 2}")
                                       for j, u in enumerate(h_units)])).T
    meta = {"source": str(path), "format": "csv", "columns": names[1:],
            "units": h_units, "distance_units": x_unit}
    return _make_profile(x, heights, track_y, meta)


def _is_numeric(token: str) -> bool:
    try:
        float(token)
    except ValueError:
        return False
    return True


def write_profile_csv(path, profile: Profile, *, units: str = "mm", distance_units: str = "m",
                      names: Sequence[str] | None = None) -> Path:
    """Write ``profile`` as CSV with a header that states the units.

    Heights are written in ``units`` (default mm) and distances in ``distance_units`` with 10
    significant digits; ``names`` label the tracks (default ``elevation`` or
    ``left``/``right``). Returns the path. Read back with :func:`read_profile_csv`.

    Parameters
    ----------
    path : str or os.PathLike
        File to write (replaced if it exists).
    profile : Profile
        The profile (one or more tracks).
    units : str
        Unit of the heights in the file (``m``, ``mm``, ``in``, ...).
    distance_units : str
        Unit of the distances in the file.
    names : sequence of str, optional
        Column names of the tracks.

    Returns
    -------
    pathlib.Path
        The path written.

    Raises
    ------
    ValueError
        For an unknown unit or a wrong number of names.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import numpy as np
    >>> import randvib as rv
    >>> prof = rv.road.synthesize(rv.road.ISO8608("C", n_min=0.05, n_max=2.0), 20.0, 0.25,
    ...                           rng=1)
    >>> path = write_profile_csv(pathlib.Path(tempfile.mkdtemp()) / "p.csv", prof)
    >>> path.read_text().splitlines()[0]
    'distance [m],elevation [mm]'
    >>> bool(np.allclose(read_profile_csv(path).heights, prof.heights, rtol=1e-9, atol=1e-12))
    True
    """
    path = Path(path)
    hs, xs = _unit_factor(units, "units"), _unit_factor(distance_units, "distance_units")
    T = profile.heights.shape[0]
    names = list(names) if names is not None else (["elevation"] if T == 1 else
                                                   ["left", "right"] if T == 2 else
                                                   [f"track{j}" for j in range(T)])
    if len(names) != T:
        raise ValueError(f"names: expected {T} names (one per track), got {names!r}")
    header = ",".join([f"distance [{distance_units}]"] + [f"{n} [{units}]" for n in names])
    table = np.column_stack([profile.x / xs, profile.heights.T / hs])
    np.savetxt(path, table, fmt="%.10g", delimiter=",", header=header, comments="")
    return path


# ---------------------------------------------------------------------- ERD

def _fields8(value: str, n: int) -> list[str]:
    out = [value[8 * j:8 * (j + 1)].strip() for j in range(n)]
    if not all(out) and len(value.split()) == n:      # blank-separated instead of fixed width
        out = value.split()
    return out


def read_erd(path, *, units: str | Sequence[str] | None = None,
             channels: Sequence[int] | None = None,
             track_y: Sequence[float] | None = None) -> Profile:
    """Read a text ERD profile file (the subset in the module docstring).

    Parameters
    ----------
    path : str or Path
        The file.
    units : str or sequence of str, optional
        Unit of the channels, overriding ``UNITSNAM``.
    channels : sequence of int, optional
        Which channels (0-based) are elevation tracks, at most two; default all (a file with
        more than two channels needs this).
    track_y : sequence of float, optional
        Lateral positions of the tracks [m] (default 0 for each).

    Returns
    -------
    Profile

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "p.erd"
    >>> text = ("ERDFILEV2.00\\n      1,      3,     -1,      1,      5,   0.25,     -1,\\n"
    ...         "UNITSNAMmm\\nXUNITS  m\\nEND\\n1.0\\n2.0\\n3.0\\n")
    >>> _ = p.write_text(text)
    >>> read_erd(p).heights[0].tolist()
    [0.001, 0.002, 0.003]
    """
    path = Path(path)
    lines = path.read_text(encoding="latin-1").splitlines()
    if not lines or not lines[0].strip().upper().startswith("ERDFILEV2"):
        got = lines[0][:20] if lines else ""
        raise ValueError(f"{path}, line 1: not a text ERD file (expected 'ERDFILEV2.00', got "
                         f"{got!r})")
    if len(lines) < 2:
        raise ValueError(f"{path}, line 2: missing the header numbers")
    fields = [t.strip() for t in lines[1].split(",") if t.strip()]
    if len(fields) < 6:
        raise ValueError(f"{path}, line 2: expected at least 6 comma-separated numbers, got "
                         f"{len(fields)}")
    nchan = int(_number(fields[0], path, 2, 1))
    nsamp = int(_number(fields[1], path, 2, 2))
    dx = _number(fields[5], path, 2, 6)
    if nchan < 1 or nsamp < 2 or dx <= 0:
        raise ValueError(f"{path}, line 2: need channels >= 1, samples >= 2 and spacing > 0, "
                         f"got {nchan}, {nsamp}, {dx}")
    keys, end = _erd_keywords(lines, path)
    body = _erd_samples(lines, end + 1, nchan, nsamp, path)
    scale = keys.get("SCALFACT")
    if scale is not None:
        body = body * np.array([_number(t, path, 0, j + 1)
                                for j, t in enumerate(scale.split()[:nchan])])
    chans = list(range(nchan)) if channels is None else [int(c) for c in channels]
    if len(chans) > 2 or any(c < 0 or c >= nchan for c in chans):
        raise ValueError(f"channels: choose one or two of the file's {nchan} channels "
                         f"(0-based), got {chans}")
    u_file = _fields8(keys["UNITSNAM"], nchan) if "UNITSNAM" in keys else [None] * nchan
    u = [a or u_file[c] for a, c in zip(_per_column(units, len(chans), "units"), chans,
                                        strict=True)]
    for c, uc in zip(chans, u, strict=True):
        if not uc:
            raise ValueError(f"{path}: channel {c + 1} has no unit (UNITSNAM); pass "
                             "units='mm' (randvib profile: --units mm)")
    xf = _unit_factor(keys.get("XUNITS", "m").split()[0] if keys.get("XUNITS") else "m",
                      f"{path}, XUNITS")
    x0 = _number(keys["XSTART"].split()[0], path, 0, 1) if keys.get("XSTART") else 0.0
    x = (x0 + np.arange(nsamp) * dx) * xf
    heights = np.array([body[:, c] * _unit_factor(uc, f"{path}, UNITSNAM")
                        for c, uc in zip(chans, u, strict=True)])
    names = _fields8(keys.get("SHORTNAM", ""), nchan)
    meta = {"source": str(path), "format": "erd", "columns": [names[c] for c in chans],
            "units": u, "keywords": keys}
    return _make_profile(x, heights, track_y, meta)


def _erd_keywords(lines: list[str], path) -> tuple[dict, int]:
    keys: dict[str, str] = {}
    for i in range(2, len(lines)):
        line = lines[i]
        if line.strip().upper() == "END":
            return keys, i
        key = line[:8].strip().upper()
        if key:
            keys[key] = line[8:]
    raise ValueError(f"{path}: no 'END' line closes the ERD header")


def _erd_samples(lines, first: int, nchan: int, nsamp: int, path) -> np.ndarray:
    rows = []
    for i in range(first, len(lines)):
        tokens = lines[i].replace(",", " ").split()
        if not tokens:
            continue
        if len(tokens) != nchan:
            raise ValueError(f"{path}, line {i + 1}: expected {nchan} values (one per channel), "
                             f"got {len(tokens)}")
        rows.append([_number(t, path, i + 1, c + 1) for c, t in enumerate(tokens)])
    if len(rows) != nsamp:
        raise ValueError(f"{path}: the header announces {nsamp} samples, the file holds "
                         f"{len(rows)}")
    return np.array(rows)


def write_erd(path, profile: Profile, *, units: str = "mm", title: str = "randvib profile",
              names: Sequence[str] | None = None) -> Path:
    """Write ``profile`` as a text ERD file (distances in m, heights in ``units``).

    The first sample's position goes to the ``XSTART`` keyword when it is not 0. Returns the
    path. Read back with :func:`read_erd`.

    Parameters
    ----------
    path : str or os.PathLike
        File to write (replaced if it exists).
    profile : Profile
        The profile (one or two tracks).
    units : str
        Unit of the heights in the file (``UNITSNAM``).
    title : str
        The file's ``TITLE``.
    names : sequence of str, optional
        Short channel names (``SHORTNAM``, 8 characters each).

    Returns
    -------
    pathlib.Path
        The path written.

    Raises
    ------
    ValueError
        For an unknown unit or a wrong number of names.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import numpy as np
    >>> import randvib as rv
    >>> prof = rv.road.synthesize(rv.road.ISO8608("C", n_min=0.05, n_max=2.0), 20.0, 0.25,
    ...                           rng=1)
    >>> path = write_erd(pathlib.Path(tempfile.mkdtemp()) / "p.erd", prof)
    >>> path.read_text(encoding="latin-1").splitlines()[0]
    'ERDFILEV2.00'
    >>> bool(np.allclose(read_erd(path).heights, prof.heights, rtol=1e-9, atol=1e-12))
    True
    """
    path = Path(path)
    f = _unit_factor(units, "units")
    T, n = profile.heights.shape
    names = list(names) if names is not None else (["Elev"] if T == 1 else ["Left", "Right"])
    if len(names) != T:
        raise ValueError(f"names: expected {T} names (one per track), got {names!r}")
    head = ["ERDFILEV2.00",
            f"{T:7d},{n:7d},{-1:7d},{1:7d},{5:7d},{profile.dx:14.8g},{-1:7d},",
            f"TITLE   {title}",
            "SHORTNAM" + "".join(f"{s[:8]:<8s}" for s in names),
            "UNITSNAM" + "".join(f"{units:<8s}" for _ in names),
            "XUNITS  m"]
    if profile.x[0] != 0.0:
        head.append(f"XSTART  {profile.x[0]:.10g}")
    head.append("END")
    body = "\n".join(" ".join(f"{v:.10g}" for v in row) for row in profile.heights.T / f)
    path.write_text("\n".join(head) + "\n" + body + "\n", encoding="latin-1")
    return path
