"""Trade studies: ride indices over a grid of vehicle parameters, on any Executor.

``rv.sweep("full_car", {"csf": [...], "csr": [...]}, road, speed)`` evaluates every
combination and returns a :class:`SweepResult` table (parameters + requested indices). Pass
any :class:`concurrent.futures.Executor` — a ``ProcessPoolExecutor`` on one machine, or
``dask.distributed.Client(...).get_executor()`` on a cluster — to run designs in parallel;
the table is identical to the serial one. A tqdm progress bar appears on runs that last more
than about 1.5 s (when tqdm is installed).

The factory may build any model :func:`randvib.analyze` takes. Linear passive
:class:`~randvib.vehicle.model.VehicleModel` designs go through the batched fast path
(:mod:`randvib.batched`) when their parameters enter the matrices affinely; closed loops
(:class:`randvib.active.ClosedLoop`: a skyhook gain, an LQR weight) and models with nonlinear
elements (:class:`randvib.nonlinear.NonlinearVehicle`, :class:`randvib.active.SemiActive`:
an asymmetric damper's coefficients, a bump stop's gap) run design by design through
:func:`analyze_design` — each nonlinear design statistically linearized to its own fixed
point — into the same table with the same index names. A design without a stationary
response — its linearization finds no fixed point, its closed loop is unstable
(:class:`randvib.active.UnstableClosedLoop`), or the model itself is
(:class:`randvib.vehicle.UnstableVehicle`: a factory that allows negative damping) — gets
NaN for every index, its reason in
``result.meta["failures"]`` and one :class:`~randvib.warnings.NumericalStabilityWarning`
for the study (the first design sets the grid: there it is an error); any other error of a
design (a bad parameter) is raised, naming the design.
"""

from __future__ import annotations

import itertools
import multiprocessing
import os
from collections.abc import Callable, Mapping, Sequence

import numpy as np
from threadpoolctl import threadpool_limits

from ._budget import check_memory
from ._validate import check_speed
from .active.closed_loop import UnstableClosedLoop
from .analysis import AnalysableModel, Analysis, analyze, default_road_grid
from .batched import affine_plan, batched_indices, worst_resolution
from .fatigue.index import DamageSettings
from .indices import index_names as registry_index_names
from .indices import needed_outputs, parse_index_name
from .nonlinear import LinearizationDidNotConverge
from .ride import RideIndices
from .road.coherence import Coherence
from .road.psd import RoadPSD
from .sweep_result import SweepResult, write_sweep_files
from .vehicle.frf import MIN_POINTS_PER_BAND
from .vehicle.library import MODELS
from .vehicle.model import UnstableVehicle, VehicleModel, unstable_reason
from .warnings import (
    GridResolutionWarning,
    InfiniteVarianceWarning,
    NumericalStabilityWarning,
    warn,
)

__all__ = ["SweepResult", "analyze_design", "build_design", "check_index_names",
           "index_names", "index_value", "sweep", "write_sweep_files"]



def index_names(vehicle) -> list[str]:
    """Every index name :func:`index_value` accepts for ``vehicle`` (without computing).

    Parameters
    ----------
    vehicle : VehicleModel or AnalysableModel
        A vehicle, a closed loop (its actuator indices included) or a nonlinear model.

    Returns
    -------
    list of str

    Examples
    --------
    >>> import randvib as rv
    >>> index_names(rv.active.skyhook(rv.vehicles.quarter_car(), 5e3))[-2:]
    ['actuator_absolute_power.W', 'max.actuator_absolute_power']
    """
    return registry_index_names(vehicle.outputs.labels, vehicle.wheel_names)


def check_index_names(vehicle, names) -> None:
    """Raise ``KeyError`` naming the first index that ``vehicle`` does not have.

    Parameters
    ----------
    vehicle : VehicleModel or AnalysableModel
    names : sequence of str
        Index names (:func:`randvib.indices.parse_index_name`).

    Examples
    --------
    >>> import randvib as rv
    >>> check_index_names(rv.vehicles.quarter_car(), ["dlc.W"])       # (no error)
    >>> check_index_names(rv.vehicles.quarter_car(), ["dlc.FL"])
    Traceback (most recent call last):
    ...
    KeyError: "indices: unknown index 'dlc.FL' for this model ..."
    """
    needed_outputs(names, vehicle.outputs.labels, vehicle.wheel_names)


def index_value(ri: RideIndices, name: str) -> float:
    """A scalar index of ``ri`` by name (:func:`randvib.indices.parse_index_name`):
    ``"weighted_accel_rms"``, ``"stroke_rms.FL"``, ``"dlc.RL"``, ``"max.dlc"`` (largest over
    wheels), ``"actuator_power.W"``...

    Parameters
    ----------
    ri : RideIndices
    name : str

    Returns
    -------
    float
        In the index's unit (:data:`randvib.indices.REGISTRY`).

    Examples
    --------
    >>> import randvib as rv
    >>> ri = rv.ride_indices(rv.vehicles.quarter_car(), rv.road.ISO8608("C", n_min=0.011,
    ...                      n_max=2.83), 20.0)
    >>> round(index_value(ri, "max.dlc"), 3)
    0.288
    """
    parsed = parse_index_name(name)
    if parsed.index.field == "speed":
        return float(ri.speed)
    value = getattr(ri, parsed.index.field)
    if parsed.largest and parsed.index.per == "output":
        raise KeyError(f"indices: {name!r}: {parsed.index.field} is per output: name one, "
                       f"e.g. '{parsed.index.field}.stroke.W'")
    if parsed.largest:
        return float(max(value.values()))
    if parsed.key is not None:
        if parsed.key not in value and parsed.index.per == "output":
            raise KeyError(f"indices: {name!r}: no S-N curve for output {parsed.key!r} of "
                           f"this vehicle (damage for {list(value)}); pass fatigue="
                           "rv.fatigue.DamageSettings({output: SNCurve}, {output: scale})")
        if parsed.key not in value:
            raise KeyError(f"indices: {name!r}: no entry {parsed.key!r}; have {list(value)}")
        value = value[parsed.key]
    if value is None:
        raise KeyError(f"indices: {name!r} is not an index of this vehicle")
    return float(value)


def build_design(factory: Callable, base: Mapping, design: Mapping):
    """The model of one design: ``factory(**base, **design)``, an error of the factory
    re-raised (same type) with the design named.

    Parameters
    ----------
    factory : callable
        ``f(**params) -> model``.
    base : mapping
        Fixed keyword arguments.
    design : mapping
        ``{parameter: value}`` of this design (SI units).

    Returns
    -------
    VehicleModel or AnalysableModel

    Examples
    --------
    >>> import randvib as rv
    >>> build_design(rv.vehicles.quarter_car, {}, {"cs": 5e3}).parameters["cs"]
    5000.0
    >>> build_design(rv.active.skyhook, {"vehicle": rv.vehicles.quarter_car()},
    ...              {"c_sky": -1e6})
    Traceback (most recent call last):
    ...
    randvib.active.closed_loop.UnstableClosedLoop: design {'c_sky': -1000000.0}: controller: ...
    """
    try:
        return factory(**{**base, **design})
    except (ValueError, TypeError, KeyError) as exc:
        shown = {k: float(v) if isinstance(v, int | float | np.floating) else v
                 for k, v in design.items()}
        message = exc.args[0] if len(exc.args) == 1 else str(exc)
        raise type(exc)(f"design {shown}: {message}") from exc


class ParameterRanges:
    """The values of each parameter a factory has accepted, so that designs evaluated
    without building their models (the batched path) still meet the factory's checks.

    The factory validates single parameters (a stiffness, damper or mass must be >= 0 or
    > 0), so the values it accepts form an interval per parameter: :meth:`check` builds
    the design holding a parameter's smallest (largest) value only when that value lies
    below (above) the accepted interval, at most 2 builds per parameter. A design that is
    valid but unstable is found by the evaluation itself (NaN in a sweep).

    Parameters
    ----------
    factory : callable
        ``f(**params) -> model``.
    base : mapping
        Fixed keyword arguments.
    names : sequence of str
        The swept parameters.
    accepted : array_like (P,)
        A design the factory has accepted [SI units].

    Examples
    --------
    >>> import randvib as rv
    >>> ranges = ParameterRanges(rv.vehicles.quarter_car, {}, ["ks"], [1e6])
    >>> ranges.check(np.array([[5e5], [2e6]]))            # two builds: both accepted
    >>> ranges.lower.tolist(), ranges.upper.tolist()
    ([500000.0], [2000000.0])
    >>> ranges.check(np.array([[-1e4]]))
    Traceback (most recent call last):
    ...
    ValueError: design {'ks': -10000.0}: stroke.W.k: must be >= 0, got -10000.0
    """

    def __init__(self, factory: Callable, base: Mapping, names: Sequence[str], accepted):
        self.factory, self.base, self.names = factory, dict(base), list(names)
        self.lower = np.array(accepted, dtype=float).ravel()
        self.upper = self.lower.copy()

    def check(self, values: np.ndarray) -> None:
        """Raise (:func:`build_design`'s error, naming the design) unless the factory
        accepts the designs ``values`` (B, P) [SI units]; NaN or inf is refused as such."""
        values = np.atleast_2d(np.asarray(values, dtype=float))
        finite = np.isfinite(values)
        if not finite.all():
            d, j = np.argwhere(~finite)[0]
            raise ValueError(f"design {self._design(values[d])}: {self.names[j]}: must be "
                             f"finite, got {float(values[d, j])}")
        for rows in (values.argmin(axis=0), values.argmax(axis=0)):
            for j, d in enumerate(rows):
                if self.lower[j] <= values[d, j] <= self.upper[j]:
                    continue
                build_design(self.factory, self.base, self._design(values[d]))
                self.lower = np.minimum(self.lower, values[d])
                self.upper = np.maximum(self.upper, values[d])

    def _design(self, row) -> dict[str, float]:
        return dict(zip(self.names, (float(v) for v in row), strict=True))


def analyze_design(model, road: RoadPSD, speed: float, f=None, *,
                   coherence: Coherence | None = None, check_grid: bool = False,
                   linearization: Mapping | None = None) -> Analysis:
    """:func:`randvib.analyze` on one design of a study: a nonlinear model
    (``is_nonlinear``) statistically linearized to its fixed point, anything else as is.

    Parameters
    ----------
    model : VehicleModel or AnalysableModel
        One design.
    road : RoadPSD
    speed : float
        [m/s].
    f : array_like, optional
        Frequency grid [Hz] (a study passes one grid to all its designs).
    coherence : Coherence, optional
    check_grid : bool
        Warn for an under-resolved mode (a study checks all designs at once instead).
    linearization : mapping, optional
        ``tol``, ``max_iter``, ``relaxation`` of the statistical linearization (nonlinear
        models only).

    Returns
    -------
    Analysis
        A ``LinearizedAnalysis`` / ``SemiActiveAnalysis`` for a nonlinear model.

    Raises
    ------
    LinearizationDidNotConverge
        When a nonlinear design has no fixed point within ``max_iter``.

    Examples
    --------
    >>> import randvib as rv
    >>> from randvib.nonlinear import AsymmetricDamper, NonlinearVehicle
    >>> car = NonlinearVehicle(rv.vehicles.quarter_car(),
    ...                        {"stroke.W": AsymmetricDamper(compression=10e3, rebound=20e3)})
    >>> res = analyze_design(car, rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 20.0)
    >>> res.gains["stroke.W"].c                        # the mean of the two coefficients
    15000.0
    """
    options: dict = {}
    if isinstance(model, AnalysableModel) and model.is_nonlinear:
        options = {"linearize": "statistical", **(linearization or {})}
    return analyze(model, road, speed, f, coherence=coherence, check_grid=check_grid,
                   **options)


def _evaluate(task) -> tuple[dict[str, np.ndarray], dict]:
    """Worker: evaluate a chunk of designs (module level so that it pickles).

    With an affine ``plan`` the chunk is evaluated by the batched fast path
    (:mod:`randvib.batched`), else (or if its modes do not pair into well-conditioned real
    blocks, unless ``method="batched"``) design by design by the reference path.
    """
    *job, blas_threads = task
    if blas_threads is None or multiprocessing.parent_process() is None:
        return _evaluate_job(*job)
    # a process-pool worker: its BLAS threads would compete with the other workers' for the
    # same cores (measured 3.5x slower on 2 cores with 2 workers x 2 threads)
    with threadpool_limits(limits=blas_threads, user_api="blas"):
        return _evaluate_job(*job)


def _evaluate_job(factory, base, names, values, road, speed, coherence, f, indices, method,
                  s_in, plan, fatigue=None,
                  linearization=None) -> tuple[dict[str, np.ndarray], dict]:
    """Indices (columns) of the designs whose parameter values are the rows of ``values``."""
    if plan is not None:
        table = batched_indices(plan, values, road, speed, coherence, f, indices,
                                excitation_spectrum=s_in, fatigue=fatigue)
        if table is not None:
            report = _under_resolved(names, values, table.resolution, table.worst_mode)
            report["infinite"] = int(table.infinite.sum())
            report["failures"] = [
                {"design": {**dict(zip(names, values[d].tolist(), strict=True)),
                            "speed": float(speed)},
                 "reason": f"vehicle: model {plan.vehicle!r} is "
                           f"{unstable_reason(table.worst_eigenvalue[d])}"}
                for d in np.flatnonzero(table.unstable)]
            return {name: table.values[name] for name in indices}, report
        if method == "batched":
            raise ValueError("method: the batched path does not apply to this sweep "
                             "(its modes do not form well-conditioned real blocks)")
    make = MODELS[factory] if isinstance(factory, str) else factory
    columns = {name: np.full(len(values), np.nan) for name in indices}
    fn, zeta, solved, failures, infinite = [], [], [], [], 0
    for d, row in enumerate(values):
        design = dict(zip(names, row.tolist(), strict=True))
        try:
            model = build_design(make, base, design)
            res = analyze_design(model, road, speed, f, coherence=coherence,
                                 linearization=linearization)
        except (LinearizationDidNotConverge, UnstableClosedLoop,
                UnstableVehicle) as exc:                                # NaN, with why
            failures.append({"design": {**design, "speed": float(speed)},
                             "reason": str(exc)})
            continue
        ri = RideIndices.from_analysis(res, fatigue=fatigue)
        for name in indices:
            columns[name][d] = index_value(ri, name)
        infinite += any(np.isinf(columns[name][d]) for name in indices)
        modes = res.vehicle.modes()        # (the equivalent linear model's, or the loop's)
        fn.append(modes.frequency_hz)
        zeta.append(modes.damping_ratio)
        solved.append(d)
    report = {"designs": 0} if not solved else \
        _under_resolved(names, values[solved], *_resolution(fn, zeta, f))
    report["infinite"] = infinite
    report["failures"] = failures
    return columns, report


def _resolution(fn, zeta, f) -> tuple[np.ndarray, np.ndarray]:
    """:func:`~randvib.batched.worst_resolution` of designs given by their modes."""
    if len({len(x) for x in fn}) == 1:
        return worst_resolution(np.array(fn), np.array(zeta), f)
    # (a factory whose designs differ in their number of modes)
    pairs = [worst_resolution(a[None], b[None], f) for a, b in zip(fn, zeta, strict=True)]
    return np.concatenate([p[0] for p in pairs]), np.concatenate([p[1] for p in pairs])


def _under_resolved(names, values, fewest, worst) -> dict:
    """How many designs have a mode with fewer than 5 points across its half-power band,
    and the worst of them (its count, mode and design)."""
    bad = np.flatnonzero((fewest >= 0) & (fewest < MIN_POINTS_PER_BAND))
    if not bad.size:
        return {"designs": 0}
    k = bad[np.lexsort((worst[bad, 1], fewest[bad]))[0]]   # fewest points, then least damped
    return {"designs": int(bad.size), "points": int(fewest[k]), "fn": float(worst[k, 0]),
            "zeta": float(worst[k, 1]),
            "design": dict(zip(names, values[k].tolist(), strict=True))}


def _warn_failures(failures: list[dict], n_designs: int) -> None:
    if not failures:
        return
    first = failures[0]
    design = ", ".join(f"{k}={v:.6g}" for k, v in first["design"].items())
    warn(f"designs: {len(failures)} of {n_designs} designs have no stationary response "
         "(an unstable model or closed loop, or no statistical-linearization fixed point); "
         f"their indices are NaN (the reasons are in result.meta['failures']; first: {design}: "
         f"{first['reason']})", NumericalStabilityWarning)


def _warn_under_resolved(reports, n_designs: int) -> None:
    infinite = sum(r.get("infinite", 0) for r in reports)
    if infinite:
        warn(f"indices: {infinite} of {n_designs} designs have indices that are infinite in "
             "theory (an undamped mode, or a road without band limits whose white-noise tail "
             "the output passes), reported as inf; see rv.analyze on one of them for the "
             "reason", InfiniteVarianceWarning)
    flagged = [r for r in reports if r["designs"]]
    if not flagged:
        return
    worst = min(flagged, key=lambda r: (r["points"], r["zeta"]))
    total = sum(r["designs"] for r in flagged)
    design = ", ".join(f"{k}={v:.6g}" for k, v in worst["design"].items())
    warn(
        f"f: {total} of {n_designs} designs have a mode with fewer than {MIN_POINTS_PER_BAND} grid "
        f"points across its half-power band (worst: {worst['points']} points at "
        f"{worst['fn']:.4g} Hz, zeta={worst['zeta']:.3g}, for {design}); their indices depend "
        "on the grid: pass a finer f (e.g. the default grid of the most lightly damped "
        "design; in a spec, more [analysis] n_frequencies)",
        GridResolutionWarning)


def sweep(vehicle: str | Callable, parameters: dict[str, Sequence[float]] | None = None,
          road: RoadPSD | None = None, speed: float | Sequence[float] = 20.0, *,
          designs: Mapping[str, Sequence[float]] | None = None,
          indices: Sequence[str] = ("weighted_accel_rms",),
          base: dict | None = None, coherence: Coherence | None = None, f=None,
          executor=None, workers: int | None = None, chunk_size: int | None = None,
          progress: bool | None = None, method: str = "auto",
          linearization: Mapping | None = None,
          fatigue: DamageSettings | None = None) -> SweepResult:
    """Ride indices of every combination of ``parameters`` (a full factorial grid), or of
    the paired designs of ``designs`` (a design list).

    Parameters
    ----------
    vehicle : str or callable
        A library model name (``"full_car"``) or a factory ``f(**params) -> model``
        (module level, so that it pickles, when an executor is used): a
        :class:`~randvib.vehicle.model.VehicleModel`, or a closed loop or nonlinear model
        (:class:`~randvib.analysis.AnalysableModel`, run design by design; module
        docstring).
    parameters : dict
        ``{name: [values]}`` of the factory's keyword arguments (SI units): the axes of a
        full grid. Not with ``designs``. Designs the batched path evaluates without
        building their models still meet the factory's checks of single parameters
        (:class:`ParameterRanges`; a check across parameters applies to the designs it
        builds: the first, a middle and the last, and each parameter's extremes).
    road : RoadPSD
    speed : float or sequence of float
        [m/s]. A sequence adds ``"speed"`` as the last axis of the grid (all speeds share
        one frequency grid: ``f``, or the default grid at the highest speed, which covers
        the road's band at every lower one).
    designs : dict, optional
        ``{name: values}`` of equal length: design ``i`` takes the ``i``-th value of every
        parameter (a Latin hypercube or Sobol' sample of :mod:`scipy.stats.qmc` scaled to
        the bounds, a list of candidates). Evaluated on the same paths as a grid; the result
        is a design list (no :attr:`~SweepResult.grid`).
    indices : sequence of str
        See :func:`index_value`.
    base : dict, optional
        Fixed keyword arguments of the factory.
    executor : concurrent.futures.Executor, optional
        Where to run the chunks (default: in this process). In worker processes the BLAS
        threads are limited to the machine's cores divided by ``workers``, so that the
        workers do not oversubscribe the cores.
    workers : int, optional
        How many workers the executor runs (for the chunking and the BLAS limit; default
        the machine's cores).
    chunk_size : int, optional
        Designs per task (default: about four tasks per worker).
    progress : bool, optional
        Force the tqdm bar on/off (default: shown after 1.5 s if tqdm is installed).
    method : {"auto", "batched", "reference"}
        ``"auto"`` evaluates chunks of designs together (:mod:`randvib.batched`) when the
        swept parameters enter the matrices affinely, else design by design
        (``"reference"``). All designs share one frequency grid: ``f``, or a default grid
        that resolves the most lightly damped of the probed designs (every corner of a
        grid of up to 6 parameters, else up to 64 designs spread over the table;
        :func:`~randvib.analysis.default_road_grid`); for closed loops and nonlinear
        models, the first design's default. Closed loops and nonlinear models always run
        design by design (``"batched"`` is refused for them).
    linearization : mapping, optional
        ``tol``, ``max_iter``, ``relaxation`` of the statistical linearization of nonlinear
        designs (:func:`randvib.nonlinear.linearize`); refused for linear models.
    fatigue : randvib.fatigue.DamageSettings, optional
        S–N curves and stress scales of the ``damage.<output>`` indices (fatigue damage per
        km, e.g. ``indices=["damage.stroke.W"]``).

    Returns
    -------
    SweepResult
        One column per index (NaN for designs without a linearization fixed point, listed
        with their reasons in ``meta["failures"]``).

    Examples
    --------
    >>> import randvib as rv
    >>> res = rv.sweep("quarter_car", {"cs": [5e3, 15e3]}, rv.road.ISO8608("C", n_max=2.83),
    ...                20.0, indices=["body_accel_rms", "dlc.W"], progress=False)
    >>> res.shape
    (2,)
    >>> by_speed = rv.sweep("quarter_car", {"cs": [5e3, 15e3]}, rv.road.ISO8608("C",
    ...                     n_min=0.011, n_max=2.83), [10.0, 20.0, 30.0], indices=["dlc.W"],
    ...                     progress=False)
    >>> by_speed.parameters, by_speed.shape
    (['cs', 'speed'], (2, 3))
    >>> listed = rv.sweep("quarter_car", road=rv.road.ISO8608("C", n_min=0.011, n_max=2.83),
    ...                   speed=20.0, designs={"cs": [5e3, 15e3], "ks": [8e5, 1.2e6]},
    ...                   indices=["dlc.W"], progress=False)
    >>> listed.grid is None, len(listed)
    (True, 2)

    A skyhook gain, design by design on the closed loop:

    >>> def skyhook_car(c_sky):
    ...     return rv.active.skyhook(rv.vehicles.quarter_car(), c_sky)
    >>> sky = rv.sweep(skyhook_car, {"c_sky": [2e3, 8e3]}, rv.road.ISO8608("C",
    ...                n_min=0.011, n_max=2.83), 20.0,
    ...                indices=["body_accel_rms", "actuator_force_rms.W"], progress=False)
    >>> bool(sky.column("body_accel_rms")[1] < sky.column("body_accel_rms")[0])
    True
    """
    if isinstance(vehicle, str) and vehicle not in MODELS:
        raise ValueError(f"vehicle: unknown model {vehicle!r}; choose from {list(MODELS)}")
    if road is None:
        raise TypeError("road: a road PSD model is required")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int)
                                or workers < 1):
        raise ValueError(f"workers: must be an integer >= 1, got {workers!r}")
    if executor is not None and workers is None:
        workers = os.cpu_count() or 1
    table = _design_table(parameters, designs)
    kw = dict(indices=indices, base=base, coherence=coherence, f=f, executor=executor,
              workers=workers, chunk_size=chunk_size, progress=progress, method=method,
              linearization=None if linearization is None else dict(linearization),
              fatigue=fatigue)
    if np.ndim(speed) > 0:
        result, reports = _sweep_speeds(vehicle, table, road, speed, **kw)
    else:
        result, reports = _sweep_grid(vehicle, table, road, speed, **kw)
    _warn_failures(result.meta.get("failures", []), len(result))
    _warn_under_resolved(reports, len(result))
    return result


def _design_table(parameters, designs) -> tuple[list[str], np.ndarray, dict | None]:
    """``(names, values (designs, P), grid or None)`` of a grid or a design list."""
    if (parameters is None) == (designs is None):
        raise ValueError("parameters: give either parameters (a grid) or designs (a design "
                         "list), not both" if parameters is not None else
                         "parameters: give at least one parameter with a list of values")
    source = parameters if designs is None else designs
    if not source:
        raise ValueError("parameters: give at least one parameter with a list of values")
    names = list(source)
    cols = {k: np.asarray(source[k], dtype=float).ravel() for k in names}
    for k, vals in cols.items():
        where = "designs" if designs is not None else "parameters"
        if not vals.size:
            raise ValueError(f"{where}: {k!r} has no values")
        if not np.all(np.isfinite(vals)):
            raise ValueError(f"{where}: {k!r} must be finite, got "
                             f"{float(vals[~np.isfinite(vals)][0])}")
    if designs is not None:
        sizes = {k: v.size for k, v in cols.items()}
        if len(set(sizes.values())) > 1:
            raise ValueError(f"designs: every parameter needs one value per design, got "
                             f"lengths {sizes}")
        check_memory(next(iter(sizes.values())) * _design_bytes(len(names)), "designs",
                     f"a list of {next(iter(sizes.values()))} designs")
        return names, np.column_stack([cols[k] for k in names]), None
    for k, vals in cols.items():        # (a grid axis listing a value twice repeats designs)
        uniq, seen = np.unique(vals, return_counts=True)
        if np.any(seen > 1):
            raise ValueError(f"parameters: {k!r} lists {float(uniq[seen > 1][0])!r} "
                             f"{int(seen.max())} times; give each value once")
    count = int(np.prod([cols[k].size for k in names], dtype=float))
    shape = " x ".join(str(cols[k].size) for k in names)
    check_memory(count * _design_bytes(len(names)), "parameters",
                 f"a grid of {count:.4g} designs ({shape})")
    mesh = np.meshgrid(*(cols[k] for k in names), indexing="ij")
    return names, np.column_stack([m.ravel() for m in mesh]), {k: cols[k].tolist()
                                                               for k in names}


def _design_bytes(n_parameters: int) -> float:
    """Peak memory per design while a study runs [bytes]: the parameter table, the index
    columns and their copies when chunks are joined (a generous bound: 16 indices)."""
    return 8.0 * (n_parameters + 2 * 16)


#: A study without ``f`` probes this many designs at most for its shared default grid.
MAX_GRID_PROBES = 64


def _grid_probes(table) -> np.ndarray:
    """The designs whose default grids set a study's shared grid ``(k, P)``: every corner
    of a parameter grid of up to 6 parameters (a damping ratio that varies monotonically
    with the parameters is smallest at a corner of the box), else up to
    :data:`MAX_GRID_PROBES` designs spread evenly over the table, its first included."""
    names, values, grid = table
    if grid is not None and 2 ** len(names) <= MAX_GRID_PROBES:
        ends = [(min(grid[k]), max(grid[k])) for k in names]
        return np.unique(np.array(list(itertools.product(*ends)), dtype=float), axis=0)
    rows = np.linspace(0, len(values) - 1, min(len(values), MAX_GRID_PROBES))
    return values[np.unique(np.rint(rows).astype(int))]


def _study_grid(make, base, table, road, speed) -> np.ndarray | None:
    """The default grid [Hz] shared by a study's designs (:func:`default_road_grid` of the
    probes of :func:`_grid_probes` at the highest speed), or ``None`` for closed loops and
    nonlinear models (they take the first design's default)."""
    names, values, _ = table
    base = dict(base or {})
    first = build_design(make, base, dict(zip(names, values[0].tolist(), strict=True)))
    if not isinstance(first, VehicleModel):
        return None
    models = []
    for k, row in enumerate([values[0], *_grid_probes(table)]):
        if k and np.array_equal(row, values[0]):
            continue
        try:
            model = first if k == 0 else build_design(
                make, base, dict(zip(names, row.tolist(), strict=True)))
            model.check_stable()       # an unstable design is NaN: it sets no grid
        except (ValueError, TypeError, ArithmeticError):
            continue        # (the study meets this design again and handles it there)
        models.append(model)
    return default_road_grid(models, road, speed) if models else None


def _probe(make, base, first, road, speed, f, coherence,
           linearization) -> tuple[Analysis, object]:
    """The analysis and the model of the first design (it sets the study's grid and checks
    the indices); a nonlinear first design without a fixed point is an error naming it."""
    model = build_design(make, base, first)
    nonlinear = isinstance(model, AnalysableModel) and model.is_nonlinear
    if linearization and not nonlinear:
        raise ValueError(f"linearization: {sorted(linearization)} apply to nonlinear models; "
                         f"the designs of this study ({type(model).__name__}) are linear")
    try:
        return analyze_design(model, road, speed, f, coherence=coherence,
                              linearization=linearization), model
    except UnstableVehicle as exc:
        raise UnstableVehicle(f"design {first}: the first design of a study sets its "
                              f"frequency grid and checks its indices, and it is unstable "
                              f"({exc}); put a stable design first") from exc
    except LinearizationDidNotConverge as exc:
        raise LinearizationDidNotConverge(
            f"design {first}: the first design of a study sets its frequency grid and checks "
            f"its indices, and it has no fixed point: {exc}", exc.history) from exc


def _sweep_grid(vehicle, table, road, speed, *, indices, base, coherence, f, executor,
                workers, chunk_size, progress, method,
                linearization=None, fatigue=None) -> tuple[SweepResult, list[dict]]:
    """:func:`sweep` at one speed: the table and the grid-resolution reports of its tasks."""
    names, values, grid = table
    base = dict(base or {})
    make = MODELS[vehicle] if isinstance(vehicle, str) else vehicle
    # validate once, serially, so that bad input fails fast with a clear message
    if method not in ("auto", "batched", "reference"):
        raise ValueError(f"method: must be 'auto', 'batched' or 'reference', got {method!r}")
    first = dict(zip(names, values[0].tolist(), strict=True))
    if f is None:
        f = _study_grid(make, base, table, road, check_speed(speed))
    probe_res, probe_model = _probe(make, base, first, road, speed, f, coherence,
                                    linearization)
    probe = RideIndices.from_analysis(probe_res, fatigue=fatigue)
    for name in indices:
        index_value(probe, name)
    f = probe_res.f  # one grid for every design
    workers = workers or 1
    n = len(values)
    chunk = chunk_size or (max(1, int(np.ceil(n / (4 * workers)))) if executor else 480)
    s_in = probe_res.excitation
    plan = None
    if isinstance(probe_model, AnalysableModel):
        if method == "batched":
            raise ValueError("method: the batched path applies to linear passive vehicle "
                             "models; closed loops and nonlinear models run design by design "
                             "(method='auto' or 'reference')")
    elif method != "reference":
        samples = [dict(zip(names, values[i].tolist(), strict=True)) for i in (0, n // 2, -1)]
        plan = affine_plan(make, base, samples, indices)
        if plan is None and method == "batched":
            raise ValueError("method: the batched path does not apply to this sweep (a "
                             "parameter enters the matrices non-affinely or moves a wheel, "
                             "or an index is not available on it)")
        if plan is not None:    # the factory's own checks, for the designs it never builds
            ParameterRanges(make, base, names, values[0]).check(values)
    # BLAS threads per worker process: the cores shared out among the workers
    blas_threads = None if executor is None else max(1, (os.cpu_count() or 1) // workers)
    tasks = [(vehicle, base, names, values[i:i + chunk], road, speed, coherence, f,
              list(indices), method, s_in, plan, fatigue, linearization, blas_threads)
             for i in range(0, n, chunk)]
    bar = _bar(n, progress)
    parts: list[dict] = []
    resolution = []
    try:
        results = map(_evaluate, tasks) if executor is None else \
            (fut.result() for fut in [executor.submit(_evaluate, t) for t in tasks])
        for t, (part, report) in zip(tasks, results, strict=True):
            parts.append(part)
            resolution.append(report)
            bar.update(len(t[3]))
    finally:
        bar.close()
    columns = {name: np.concatenate([p[name] for p in parts]) for name in indices}
    if grid is None:
        columns.update({k: values[:, j] for j, k in enumerate(names)})
    meta = {"vehicle": vehicle if isinstance(vehicle, str) else getattr(vehicle, "__name__", "?"),
            "road": repr(road), "speed": speed, "coherence": repr(coherence), "base": base}
    failures = [x for r in resolution for x in r.get("failures", [])]
    if failures:
        meta["failures"] = failures
    return SweepResult(names, list(indices), columns, grid, meta, f), resolution


def _sweep_speeds(vehicle, table, road, speeds, *, f, base, coherence, linearization,
                  **kw) -> tuple[SweepResult, list[dict]]:
    """:func:`sweep` with ``"speed"`` as the last axis (one sweep per speed)."""
    names, values, grid = table
    if "speed" in names:
        raise ValueError("parameters: 'speed' is the speed axis; pass the speeds as speed=")
    speeds = [float(v) for v in speeds]
    if not speeds:
        raise ValueError("speed: give at least one speed")
    for v in speeds:
        check_speed(v)
    if f is None:  # one grid for all: the default at the highest speed covers every band
        make = MODELS[vehicle] if isinstance(vehicle, str) else vehicle
        f = _study_grid(make, base, table, road, max(speeds))
        if f is None:
            first = dict(zip(names, values[0].tolist(), strict=True))
            f = _probe(make, dict(base or {}), first, road, max(speeds), None, coherence,
                       linearization)[0].f
    runs = [_sweep_grid(vehicle, table, road, v, f=f, base=base, coherence=coherence,
                        linearization=linearization, **kw) for v in speeds]
    parts = [part for part, _ in runs]
    indices = parts[0].indices
    # design-major, speed fastest: the speed is the last axis
    columns = {i: np.stack([p.column(i) for p in parts], axis=1).ravel() for i in indices}
    if grid is None:
        columns.update({k: np.repeat(values[:, j], len(speeds)) for j, k in enumerate(names)})
        columns["speed"] = np.tile(speeds, len(values))
    meta = {**parts[0].meta, "speed": speeds}
    failures = [x for p in parts for x in p.meta.get("failures", [])]
    if failures:
        meta["failures"] = failures
    reports = [r for _, part_reports in runs for r in part_reports]
    return SweepResult([*names, "speed"], indices, columns,
                       None if grid is None else {**grid, "speed": speeds}, meta, f), reports


class _NoBar:
    def update(self, n):
        pass

    def close(self):
        pass


def _bar(total: int, progress: bool | None):
    if progress is False:
        return _NoBar()
    try:
        from tqdm.auto import tqdm
    except ImportError:
        return _NoBar()
    return tqdm(total=total, unit="design", delay=0.0 if progress else 1.5,
                desc="randvib sweep")
