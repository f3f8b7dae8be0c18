"""The table of a trade study (:class:`SweepResult`): columns, selection, optimum, files.

A study's results are stored **column-wise**: one float array per index, and for a design
list one per parameter; a full grid keeps only its axes (:attr:`SweepResult.grid`) and
derives the parameter columns on demand. Beyond the index arrays a design costs 0 bytes on
a grid and 8 bytes per parameter in a design list (:attr:`SweepResult.nbytes`).

What an engineer does with the table: :meth:`~SweepResult.feasible` / :meth:`~SweepResult.where`
(constraints on indices, :mod:`randvib.constraints`), :meth:`~SweepResult.best` (the
constrained minimum), :meth:`~SweepResult.pareto` (non-dominated designs,
:mod:`randvib.pareto`), :meth:`~SweepResult.sel` (slicing by parameter values),
:meth:`~SweepResult.elasticities` (normalised sensitivities on the grid), and the files:
CSV and JSON with the units and the study's vehicle, road, speed and coherence, pandas and
xarray with the same as attributes.
"""

from __future__ import annotations

import csv
import io
import json
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from .constraints import parse_constraints
from .indices import REGISTRY, parse_index_name
from .pareto import pareto_mask
from .warnings import deprecate

__all__ = ["SweepResult", "index_unit", "write_sweep_files"]


def index_unit(name: str) -> str:
    """The SI unit of an index or of a known parameter (``"speed"``: m/s; else "")."""
    try:
        return REGISTRY[parse_index_name(name).index.field].unit
    except (KeyError, ValueError):
        return ""


@dataclass(init=False)
class SweepResult:
    """Parameters and indices of the designs of a study, column-wise.

    Parameters
    ----------
    parameters, indices : list of str
    columns : dict of array_like
        ``{name: values (designs,)}`` for every index and, for a design list, every
        parameter (a list of row dicts is accepted too).
    grid : dict of list, optional
        ``{parameter: axis values}`` of a full factorial grid (C order, last parameter
        fastest); None for a design list.
    meta : dict, optional
        The study (vehicle, road, speed, coherence, base parameters).
    f : ndarray, optional
        The frequency grid [Hz] of the study.
    units : dict, optional
        Units of the columns (default from the index registry; parameters unknown: "").
    """

    parameters: list[str]
    indices: list[str]
    grid: dict[str, list[float]] | None
    meta: dict
    f: np.ndarray | None
    units: dict[str, str]
    _columns: dict[str, np.ndarray] = field(repr=False)

    def __init__(self, parameters, indices, columns, grid=None, meta=None, f=None,
                 units=None):
        self.parameters, self.indices = list(parameters), list(indices)
        self.grid = None if grid is None else {p: [float(v) for v in grid[p]]
                                               for p in self.parameters}
        self.meta = dict(meta or {})
        self.f = f
        names = self.indices if self.grid is not None else self.parameters + self.indices
        if isinstance(columns, list):           # rows (the old form)
            columns = {k: [r[k] for r in columns] for k in names}
        self._columns = {k: np.asarray(columns[k], dtype=float) for k in names}
        sizes = {v.shape for v in self._columns.values()}
        if len(sizes) > 1 or (sizes and len(next(iter(sizes))) != 1):
            raise ValueError(f"columns: need equal-length 1-D arrays, got shapes {sizes}")
        if self.grid is not None and sizes and next(iter(sizes))[0] != int(np.prod(self.shape)):
            raise ValueError(f"columns: {next(iter(sizes))[0]} designs do not fill the grid "
                             f"{self.shape}")
        self.units = {k: index_unit(k) for k in self.parameters + self.indices}
        self.units.update(self.meta.get("units", {}))
        self.units.update(units or {})

    # ------------------------------------------------------------------ storage
    def __len__(self) -> int:
        return int(np.prod(self.shape)) if self.grid is not None else \
            len(next(iter(self._columns.values()), ()))

    @property
    def shape(self) -> tuple[int, ...]:
        """The grid shape (one axis per parameter), or ``(designs,)`` for a design list."""
        if self.grid is None:
            return (len(self),)
        return tuple(len(self.grid[p]) for p in self.parameters)

    @property
    def nbytes(self) -> int:
        """Bytes of the stored columns (index arrays included)."""
        return int(sum(v.nbytes for v in self._columns.values()))

    @property
    def values(self) -> dict[str, list[float]]:
        """Deprecated name of :attr:`grid` (the parameter values of each axis)."""
        deprecate("SweepResult.values is deprecated; use SweepResult.grid (the parameter "
                  "values of each axis)")
        return self.grid

    def column(self, name: str) -> np.ndarray:
        """The values of a parameter or an index for every design, (designs,)."""
        if name in self._columns:
            return self._columns[name]
        if name in self.parameters:          # a grid axis, spread over the designs
            axis = self.parameters.index(name)
            shape = [1] * len(self.shape)
            shape[axis] = -1
            return np.broadcast_to(np.reshape(self.grid[name], shape), self.shape).ravel()
        raise KeyError(f"index: {name!r} was not computed; have {self.indices} (parameters "
                       f"{self.parameters})")

    def array(self, index: str) -> np.ndarray:
        """Index values on the parameter grid, shape :attr:`shape`."""
        if index not in self.indices:
            raise KeyError(f"index: {index!r} was not computed; have {self.indices}")
        return self._columns[index].reshape(self.shape)

    @property
    def rows(self) -> list[dict]:
        """The table as a list of row dicts (built on demand; prefer :meth:`column`)."""
        names = self.parameters + self.indices
        cols = [self.column(k).tolist() for k in names]
        return [dict(zip(names, vals, strict=True)) for vals in zip(*cols, strict=True)]

    def row(self, i: int) -> dict[str, float]:
        """Parameters and indices of design ``i``."""
        return {k: float(self.column(k)[i]) for k in self.parameters + self.indices}

    # ------------------------------------------------------------------ selection
    def subset(self, mask) -> SweepResult:
        """The designs where ``mask`` (bool, (designs,)) holds, as a design list."""
        mask = np.asarray(mask, dtype=bool).ravel()
        if mask.size != len(self):
            raise ValueError(f"mask: expected {len(self)} entries, got {mask.size}")
        cols = {k: self.column(k)[mask] for k in self.parameters + self.indices}
        return SweepResult(self.parameters, self.indices, cols, None, self.meta, self.f,
                           self.units)

    def feasible(self, constraints) -> np.ndarray:
        """Boolean mask (designs,) of the designs that satisfy every constraint
        (:func:`randvib.constraints.parse_constraints`: ``"max.dlc <= 0.3"``, ...)."""
        ok = np.ones(len(self), dtype=bool)
        for c in parse_constraints(constraints):
            ok &= c.satisfied(self.column(c.index))
        return ok

    def where(self, constraints) -> SweepResult:
        """The feasible designs (a design list), the constraints recorded in :attr:`meta`."""
        out = self.subset(self.feasible(constraints))
        out.meta["constraints"] = [str(c) for c in parse_constraints(constraints)]
        return out

    def best(self, index: str, where=None) -> dict[str, float]:
        """Parameters and indices of the design with the smallest ``index`` among those
        satisfying ``where`` (constraints); ties: the first in table order."""
        values = np.where(self.feasible(where), self.column(index), np.nan)
        if np.all(np.isnan(values)):
            raise ValueError(f"where: no design satisfies {where!r} (of {len(self)})")
        return self.row(int(np.nanargmin(values)))

    def pareto(self, *indices: str, where=None) -> SweepResult:
        """The non-dominated designs (minimising every index) among the feasible ones."""
        return self.subset(self.pareto_mask(*indices, where=where))

    def pareto_mask(self, *indices: str, where=None) -> np.ndarray:
        """Boolean mask (designs,) of the feasible non-dominated designs."""
        if len(indices) < 2:
            raise ValueError(f"indices: a Pareto front needs at least two indices, got "
                             f"{list(indices)}")
        ok = self.feasible(where)
        values = np.column_stack([self.column(i) for i in indices])[ok]
        mask = np.zeros(len(self), dtype=bool)
        mask[np.flatnonzero(ok)[pareto_mask(values)]] = True
        return mask

    def sel(self, **values) -> SweepResult:
        """Designs whose parameters take the given values: a number (the nearest grid or
        design value, to 1e-9 relative), a list of numbers, or a ``slice(low, high)``
        (inclusive range). A grid stays a grid (one-value axes kept)."""
        unknown = sorted(set(values) - set(self.parameters))
        if unknown:
            raise KeyError(f"sel: {unknown} are not parameters ({self.parameters})")
        if self.grid is None:
            mask = np.ones(len(self), dtype=bool)
            for p, v in values.items():
                mask &= _matches(self.column(p), v, p)
            return self.subset(mask)
        keep = {p: _matches(np.array(self.grid[p]), values[p], p) if p in values
                else np.ones(len(self.grid[p]), dtype=bool) for p in self.parameters}
        grid = {p: [v for v, k in zip(self.grid[p], keep[p], strict=True) if k]
                for p in self.parameters}
        sel = np.ix_(*(np.flatnonzero(keep[p]) for p in self.parameters))
        cols = {i: self.array(i)[sel].ravel() for i in self.indices}
        return SweepResult(self.parameters, self.indices, cols, grid, self.meta, self.f,
                           self.units)

    def elasticities(self, index: str) -> dict[str, np.ndarray]:
        """Normalised sensitivities ``d ln I / d ln p`` of ``index`` on the grid, one array
        (grid shape) per parameter with more than two values: second-order central
        differences in ``ln p`` (one-sided at the edges). Exact values at a design:
        :meth:`randvib.Evaluator.elasticities`."""
        if self.grid is None:
            raise ValueError("elasticities: need a grid study (a design list has no axes; "
                             "use rv.Evaluator.elasticities)")
        z = self.array(index)
        out = {}
        with np.errstate(divide="ignore", invalid="ignore"):
            lz = np.log(np.abs(z))
            for axis, p in enumerate(self.parameters):
                v = np.asarray(self.grid[p])
                if v.size > 2 and np.all(v > 0):
                    out[p] = np.gradient(lz, np.log(v), axis=axis)
        return out

    # ------------------------------------------------------------------ files
    def metadata(self) -> dict:
        """The study's description written with the files: meta, units, constraints."""
        return {**_jsonable(self.meta), "units": self.units,
                "grid": self.grid, "designs": len(self)}

    def to_csv(self, path=None, *, metadata: bool = False) -> str:
        """CSV text (and write it to ``path`` if given); with ``metadata`` the study's
        description (:meth:`metadata`: units, vehicle, road, speed, coherence) precedes the
        header as ``# key: json`` comment lines (``pandas.read_csv(..., comment="#")``)."""
        buf = io.StringIO()
        if metadata:
            for k, v in self.metadata().items():
                buf.write(f"# {k}: {json.dumps(v)}\n")
        names = self.parameters + self.indices
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(names)
        cols = [self.column(k) for k in names]
        w.writerows(zip(*([repr(float(x)) for x in c] for c in cols), strict=True))
        return _written(buf.getvalue(), path)

    def to_json(self, path=None) -> str:
        """JSON text {parameters, indices, units, meta, columns} (to ``path`` if given)."""
        text = json.dumps({"parameters": self.parameters, "indices": self.indices,
                           "units": self.units, "meta": self.metadata(),
                           "columns": {k: [_num(x) for x in self.column(k)]
                                       for k in self.parameters + self.indices}}, indent=1)
        return _written(text, path)

    @classmethod
    def from_json(cls, text: str) -> SweepResult:
        """The result written by :meth:`to_json` (text or a path)."""
        if not text.lstrip().startswith("{"):
            with open(text) as fh:
                text = fh.read()
        d = json.loads(text)
        meta = {k: v for k, v in d["meta"].items() if k not in ("grid", "designs")}
        return cls(d["parameters"], d["indices"], d["columns"], d["meta"].get("grid"),
                   meta, None, d["units"])

    def to_pandas(self):
        """A pandas DataFrame; ``df.attrs`` holds the units and the study (requires pandas)."""
        import pandas as pd

        df = pd.DataFrame({k: self.column(k) for k in self.parameters + self.indices})
        df.attrs.update(self.metadata())
        return df

    def to_xarray(self):
        """An xarray Dataset (requires xarray): on the parameter grid (one dimension per
        parameter) or along ``design`` for a design list; variables carry their ``units``,
        the dataset the study (JSON strings for nested values)."""
        import xarray as xr

        attrs = {k: v if isinstance(v, str | int | float) else json.dumps(v)
                 for k, v in self.metadata().items() if k != "units"}
        if self.grid is None:
            data = {k: ("design", self.column(k), {"units": self.units[k]})
                    for k in self.parameters + self.indices}
            return xr.Dataset(data, attrs=attrs)
        coords = {p: (p, self.grid[p], {"units": self.units[p]}) for p in self.parameters}
        data = {i: (self.parameters, self.array(i), {"units": self.units[i]})
                for i in self.indices}
        return xr.Dataset(data, coords=coords, attrs=attrs)

    def plot(self, index: str, ax=None, *, x: str | None = None, y: str | None = None,
             reduce: str = "min"):
        """Line plot (one varying parameter) or filled contour (two); with more, the
        parameters other than ``x`` and ``y`` are reduced by ``reduce`` (``"min"``,
        ``"max"`` or ``"mean"``: the carpet of the best design per point). Returns the
        artist. See :func:`randvib.sweep_plots.plot_sweep`."""
        from .sweep_plots import plot_sweep

        return plot_sweep(self, index, ax=ax, x=x, y=y, reduce=reduce)


def _matches(values: np.ndarray, wanted, name: str) -> np.ndarray:
    if isinstance(wanted, slice):
        lo = -np.inf if wanted.start is None else wanted.start
        hi = np.inf if wanted.stop is None else wanted.stop
        return (values >= lo) & (values <= hi)
    targets = np.atleast_1d(np.asarray(wanted, dtype=float))
    out = np.zeros(values.shape, dtype=bool)
    for t in targets:
        hit = np.isclose(values, t, rtol=1e-9, atol=0.0)
        if not hit.any():
            raise ValueError(f"sel: {name}={float(t)!r} is not a value of the study (have "
                             f"{np.unique(values)[:8].tolist()}...)")
        out |= hit
    return out


def _num(x: float):
    """JSON number, with inf/NaN as strings (strict JSON has neither)."""
    x = float(x)
    return x if np.isfinite(x) else repr(x)


def _jsonable(obj):
    if isinstance(obj, Mapping):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, float | int | str | bool) or obj is None:
        return obj
    if isinstance(obj, np.generic):
        return obj.item()
    return repr(obj)


def _written(text: str, path) -> str:
    if path is not None:
        with open(path, "w") as fh:
            fh.write(text)
    return text


def write_sweep_files(result: SweepResult, folder, *, csv_metadata: bool = False,
                      pareto: tuple[str, ...] | None = None, where=None) -> list[str]:
    """Write ``sweep.csv``, ``sweep.json`` and one PNG plot per index into ``folder``;
    with ``pareto`` (two or more indices) also ``pareto.csv`` (the non-dominated feasible
    designs, ``where`` the constraints) and ``pareto.png``. Returns the file names."""
    from pathlib import Path

    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    from .sweep_plots import plot_pareto

    folder = Path(folder)
    result.to_csv(folder / "sweep.csv", metadata=csv_metadata)
    result.to_json(folder / "sweep.json")
    names = ["sweep.csv", "sweep.json"]
    figures = [(f"{i.replace('.', '_')}.png", lambda ax, i=i: result.plot(i, ax=ax))
               for i in result.indices] if result.grid is not None else []
    if pareto:
        result.pareto(*pareto, where=where).to_csv(folder / "pareto.csv", metadata=True)
        names.append("pareto.csv")
        figures.append(("pareto.png", lambda ax: plot_pareto(result, *pareto[:2], where=where,
                                                             ax=ax)))
    for name, draw in figures:
        fig, ax = plt.subplots()
        try:
            draw(ax)
            fig.savefig(folder / name, dpi=90)
            names.append(name)
        finally:
            plt.close(fig)
    return names
