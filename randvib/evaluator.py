"""Ride indices of single designs for optimisers: the road prepared once, exact gradients.

``ev = rv.Evaluator("passenger_car", road, speed, ["weighted_accel_rms", "max.dlc"],
parameters=["csf", "csr"])`` prepares everything that does not depend on the design — the
frequency grid, the road excitation and its coherence (cached by value,
:data:`randvib.road.excitation.EXCITATION_CACHE`), the affine map from the parameters to the
model matrices (:func:`randvib.batched.affine_plan`), the work arrays — and then evaluates a
design (a dict or a vector of the parameters) through the batched real-modal path
(:class:`randvib.batched.BatchedEvaluator`), one at a time or many at once. Gradients are
exact (:mod:`randvib.gradients`: direct differentiation of the response, eigenvalue
sensitivities, complex step on the index formulas), and :meth:`Evaluator.minimize` hands
both to :func:`scipy.optimize.minimize` with constraints on indices
(:mod:`randvib.optimize`).

A factory that builds closed loops or nonlinear models (:class:`randvib.active.ClosedLoop`,
:class:`randvib.nonlinear.NonlinearVehicle`, :class:`randvib.active.SemiActive`) is
evaluated design by design instead (:func:`randvib.sweep.analyze_design`: each nonlinear
design linearized to its own fixed point, on the same grid and road); the values are those
of :func:`randvib.analyze`, and gradients are not available on that route (use a
derivative-free method). A design without a fixed point raises
:class:`~randvib.nonlinear.LinearizationDidNotConverge` naming it (an optimiser cannot use
NaN); so does a design the factory refuses (its own error: a negative spring), and an
unstable one (:class:`~randvib.vehicle.UnstableVehicle`).
"""

from __future__ import annotations

import inspect
import time
from collections.abc import Callable, Mapping, Sequence
from typing import NoReturn

import numpy as np

from .analysis import AnalysableModel
from .batched import BatchedEvaluator, affine_plan
from .fatigue.index import DamageSettings
from .gradients import IndexGradients, index_gradients
from .indices import REGISTRY, parse_index_name
from .nonlinear import LinearizationDidNotConverge
from .ride import RideIndices
from .sweep import ParameterRanges, analyze_design, build_design, index_value
from .vehicle.frf import MIN_POINTS_PER_BAND, half_power_points
from .vehicle.library import MODELS
from .vehicle.model import UnstableVehicle, unstable_reason
from .warnings import GridResolutionWarning, warn

__all__ = ["Evaluator"]


def _factory(vehicle) -> tuple[Callable, str]:
    if isinstance(vehicle, str):
        if vehicle not in MODELS:
            raise ValueError(f"vehicle: unknown model {vehicle!r}; choose from {list(MODELS)}")
        return MODELS[vehicle], vehicle
    if not callable(vehicle):
        raise TypeError(f"vehicle: a library model name or a factory, got {vehicle!r}")
    return vehicle, getattr(vehicle, "__name__", "factory")


def _reference(factory, parameters, base) -> dict[str, float]:
    """The reference design: given values, else the factory's defaults."""
    if isinstance(parameters, Mapping):
        return {k: float(v) for k, v in parameters.items()}
    names = [parameters] if isinstance(parameters, str) else list(parameters)
    if not names:
        raise ValueError("parameters: name at least one design parameter")
    sig = inspect.signature(factory)
    out = {}
    for k in names:
        if k in base:
            out[k] = float(base[k])
        elif k in sig.parameters and isinstance(sig.parameters[k].default, int | float):
            out[k] = float(sig.parameters[k].default)
        else:
            raise ValueError(f"parameters: {k!r} has no numeric default in the factory; pass "
                             "parameters as a dict {name: reference value}")
    return out


class Evaluator:
    """Ride indices of one vehicle family on one road at one speed, design by design.

    Parameters
    ----------
    vehicle : str or callable
        A library model name or a factory ``f(**params) -> VehicleModel``.
    road : RoadPSD
    speed : float
        [m/s].
    indices : sequence of str
        Index names (:func:`randvib.indices.parse_index_name`).
    f : array_like, optional
        Frequency grid [Hz]; default the grid :func:`randvib.analyze` chooses for the
        reference design (which resolves its modes; designs far from it are checked, and a
        :class:`~randvib.warnings.GridResolutionWarning` is raised once if one is
        under-resolved).
    coherence : Coherence, optional
        Between the wheel tracks (default fully correlated).
    parameters : sequence of str or dict
        The design parameters (keyword arguments of the factory), in the order of design
        vectors; a dict gives their reference values (default: ``base`` or the factory's
        defaults). For a vehicle model they must enter the model matrices affinely
        (stiffnesses, dampers, masses, inertias, anti-roll bar rates do; motion ratios and
        geometry do not); a closed loop or a nonlinear model takes any parameter (module
        docstring).
    base : dict, optional
        Fixed keyword arguments of the factory.
    linearization : dict, optional
        ``tol``, ``max_iter``, ``relaxation`` of the statistical linearization of a
        nonlinear model.
    fatigue : DamageSettings, optional
        The S–N curves and stress scales of ``damage.<output>`` indices
        (:class:`randvib.fatigue.DamageSettings`). Damage indices have no exact gradients
        (the spectral methods branch on the bandwidth): :meth:`minimize` then uses a
        derivative-free method.

    Attributes
    ----------
    parameters : list of str
    reference : dict
        The reference design.
    evaluations, gradient_evaluations : int
        Designs evaluated and gradients computed so far.
    elapsed : float
        Time spent in them [s].

    Examples
    --------
    >>> import randvib as rv
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    >>> ev = rv.Evaluator("quarter_car", road, 20.0, ["body_accel_rms", "dlc.W"],
    ...                   parameters=["cs"])
    >>> {k: round(v, 3) for k, v in ev({"cs": 15e3}).items()}
    {'body_accel_rms': 2.946, 'dlc.W': 0.288}
    >>> bool(ev.gradient([15e3])["dlc.W"][0] < 0)           # more damping, steadier tire load
    True

    An asymmetric damper, statistically linearized design by design:

    >>> from randvib.nonlinear import AsymmetricDamper, NonlinearVehicle
    >>> def damper(c_comp=10e3, c_reb=20e3):
    ...     return NonlinearVehicle(rv.vehicles.quarter_car(), {"stroke.W": AsymmetricDamper(
    ...         compression=c_comp, rebound=c_reb)})
    >>> nl = rv.Evaluator(damper, road, 20.0, ["dlc.W"], parameters=["c_comp", "c_reb"])
    >>> round(nl({"c_reb": 30e3})["dlc.W"], 3)
    0.258
    """

    def __init__(self, vehicle, road, speed: float, indices: Sequence[str], f=None, *,
                 coherence=None, parameters, base: dict | None = None,
                 linearization: Mapping | None = None, fatigue: DamageSettings | None = None):
        self.factory, self.vehicle_name = _factory(vehicle)
        self.base = dict(base or {})
        self.reference = _reference(self.factory, parameters, self.base)
        self.parameters = list(self.reference)
        self.indices = [indices] if isinstance(indices, str) else list(indices)
        if not self.indices:
            raise ValueError("indices: name at least one index")
        self.road, self.speed, self.coherence = road, float(speed), coherence
        self.linearization = dict(linearization or {})
        self.fatigue = fatigue
        model = build_design(self.factory, self.base, self.reference)
        self.per_design = isinstance(model, AnalysableModel)
        if self.linearization and not (self.per_design and model.is_nonlinear):
            raise ValueError(f"linearization: {sorted(self.linearization)} apply to nonlinear "
                             f"models; {type(model).__name__} is linear")
        probe = analyze_design(model, road, speed, f, coherence=coherence,
                               check_grid=f is None, linearization=self.linearization)
        ri = RideIndices.from_analysis(probe, check=False, fatigue=fatigue)
        for name in self.indices:
            if parse_index_name(name).index.field != "speed":
                index_value(ri, name)
        self.f = probe.f
        self.evaluations = self.gradient_evaluations = 0
        self.elapsed = 0.0
        self._warned = False
        self._last: tuple | None = None
        if self.per_design:          # closed loops, nonlinear models: design by design
            self.plan = None
            self._batched = None
            return
        plan = affine_plan(self.factory, self.base, [self.reference], self.indices)
        if plan is None:
            raise ValueError(
                f"parameters: {self.parameters} do not all enter the model matrices affinely "
                "(or one moves a wheel): the evaluator needs stiffnesses, dampers, masses or "
                "inertias (use rv.sweep's reference path for the others)")
        self.plan = plan
        self._ranges = ParameterRanges(self.factory, self.base, self.parameters,
                                       [self.reference[k] for k in self.parameters])
        self._batched = BatchedEvaluator(plan, road, speed, coherence, self.f, self.indices,
                                         excitation_spectrum=probe.excitation, fatigue=fatigue)

    def __repr__(self) -> str:
        return (f"Evaluator({self.vehicle_name!r}, {self.parameters} -> {self.indices}, "
                f"{self.f.size} frequencies, {self.evaluations} evaluations)")

    # ------------------------------------------------------------------ designs
    def vector(self, design) -> np.ndarray:
        """The design as a parameter vector (P,): a dict (missing parameters at the
        reference) or a sequence in :attr:`parameters` order.

        Parameters
        ----------
        design : dict or array_like
            ``{parameter: value}`` or ``(P,)`` [SI units].

        Returns
        -------
        ndarray (P,)

        Examples
        --------
        >>> import randvib as rv
        >>> ev = rv.Evaluator("quarter_car", rv.road.ISO8608("C", n_min=0.011, n_max=2.83),
        ...                   20.0, ["dlc.W"], parameters=["cs", "ks"])
        >>> ev.vector({"cs": 5e3}).tolist()                     # ks at its reference
        [5000.0, 1000000.0]
        """
        if isinstance(design, Mapping):
            unknown = sorted(set(design) - set(self.parameters))
            if unknown:
                raise KeyError(f"design: {unknown} are not parameters of this evaluator "
                               f"({self.parameters})")
            return np.array([float(design.get(k, self.reference[k]))
                             for k in self.parameters])
        x = np.asarray(design, dtype=float).ravel()
        if x.size != len(self.parameters):
            raise ValueError(f"design: expected {len(self.parameters)} values "
                             f"({self.parameters}), got {x.size}")
        return x

    def design(self, x) -> dict[str, float]:
        """A parameter vector as a dict.

        Parameters
        ----------
        x : array_like (P,) or dict

        Returns
        -------
        dict of float

        Examples
        --------
        >>> import randvib as rv
        >>> ev = rv.Evaluator("quarter_car", rv.road.ISO8608("C", n_min=0.011, n_max=2.83),
        ...                   20.0, ["dlc.W"], parameters=["cs", "ks"])
        >>> ev.design([5e3, 8e5])
        {'cs': 5000.0, 'ks': 800000.0}
        """
        return dict(zip(self.parameters, (float(v) for v in self.vector(x)), strict=True))

    def _matrix(self, designs) -> np.ndarray:
        if isinstance(designs, Mapping):
            cols = [np.broadcast_to(np.asarray(designs.get(k, self.reference[k]), float),
                                    np.shape(next(iter(designs.values()))))
                    for k in self.parameters]
            return np.column_stack([np.ravel(c) for c in cols])
        X = np.atleast_2d(np.asarray(designs, dtype=float))
        if X.shape[1] != len(self.parameters):
            raise ValueError(f"designs: expected rows of {len(self.parameters)} values, got "
                             f"shape {X.shape}")
        return X

    # ------------------------------------------------------------------ evaluation
    def check_designs(self, designs) -> None:
        """Raise the factory's error (naming the design) unless it accepts every design.

        The batched path evaluates designs without building their models; this applies the
        factory's checks of single parameters to them (:class:`~randvib.sweep.ParameterRanges`:
        at most two builds per parameter beyond the values already accepted).

        Parameters
        ----------
        designs : array_like (B, P) or dict of array_like

        Raises
        ------
        ValueError
            For a value the factory refuses, or NaN.

        Examples
        --------
        >>> import randvib as rv
        >>> ev = rv.Evaluator("quarter_car", rv.road.ISO8608("C", n_min=0.011, n_max=2.83),
        ...                   20.0, ["dlc.W"], parameters=["cs", "ks"])
        >>> ev.check_designs({"cs": [5e3, 15e3]})
        >>> ev.check_designs({"ks": [-1e4]})
        Traceback (most recent call last):
        ...
        ValueError: design {'cs': 15000.0, 'ks': -10000.0}: stroke.W.k: must be >= 0, got -10000.0
        """
        X = self._matrix(designs)
        if self._batched is not None:
            self._ranges.check(X)
            return
        for x in X:
            build_design(self.factory, self.base, self.design(x))

    def batch(self, designs) -> dict[str, np.ndarray]:
        """Indices of many designs at once: rows of an array (B, P), or a dict of equal-length
        arrays per parameter.

        Parameters
        ----------
        designs : array_like (B, P) or dict of array_like

        Returns
        -------
        dict of ndarray
            ``{index: (B,)}``.

        Examples
        --------
        >>> import randvib as rv
        >>> ev = rv.Evaluator("quarter_car", rv.road.ISO8608("C", n_min=0.011, n_max=2.83),
        ...                   20.0, ["dlc.W"], parameters=["cs", "ks"])
        >>> ev.batch({"cs": [5e3, 15e3]})["dlc.W"].shape
        (2,)
        """
        X = self._matrix(designs)
        if self._batched is None:
            return self._per_design(X)
        self._ranges.check(X)       # the factory's checks (the batched path builds no model)
        start = time.perf_counter()
        table = self._batched(X)
        self.elapsed += time.perf_counter() - start
        if table is None:
            raise ValueError("designs: some modes do not pair into well-conditioned real "
                             "blocks (near-defective damping); evaluate them with rv.sweep")
        if table.unstable.any():    # an optimiser cannot use NaN
            d = int(np.flatnonzero(table.unstable)[0])
            self._refuse_unstable(X[d], table.worst_eigenvalue[d])
        self.evaluations += len(X)
        self._check_resolution(table.resolution)
        return table.values

    def _refuse_unstable(self, x: np.ndarray, eigenvalue: complex) -> NoReturn:
        name = self._batched.plan.vehicle if self._batched is not None else self.vehicle_name
        raise UnstableVehicle(f"design {self.design(x)}: vehicle: model {name!r} is "
                              f"{unstable_reason(eigenvalue)}")

    def _per_design(self, X: np.ndarray) -> dict[str, np.ndarray]:
        """Indices of the rows of ``X`` one design at a time (:func:`analyze_design`)."""
        out = {name: np.empty(len(X)) for name in self.indices}
        start = time.perf_counter()
        try:
            for d, x in enumerate(X):
                design = self.design(x)
                model = build_design(self.factory, self.base, design)
                try:
                    res = analyze_design(model, self.road, self.speed, self.f,
                                         coherence=self.coherence,
                                         linearization=self.linearization)
                except LinearizationDidNotConverge as exc:
                    raise LinearizationDidNotConverge(f"design {design}: {exc}",
                                                      exc.history) from exc
                ri = RideIndices.from_analysis(res, check=False, fatigue=self.fatigue)
                for name in self.indices:
                    out[name][d] = index_value(ri, name)       # (speed too: ri.speed)
                modes = res.vehicle.modes()
                self._check_resolution(half_power_points(modes.frequency_hz,
                                                         modes.damping_ratio, self.f))
                self.evaluations += 1
        finally:
            self.elapsed += time.perf_counter() - start
        return out

    def __call__(self, design) -> dict[str, float]:
        """Indices of one design (a dict or a vector): ``{index: value}``.

        Parameters
        ----------
        design : dict or array_like

        Returns
        -------
        dict of float

        Examples
        --------
        >>> import randvib as rv
        >>> ev = rv.Evaluator("quarter_car", rv.road.ISO8608("C", n_min=0.011, n_max=2.83),
        ...                   20.0, ["dlc.W"], parameters=["cs", "ks"])
        >>> round(ev({"cs": 15e3})["dlc.W"], 3)
        0.288
        """
        x = self.vector(design)
        if self._last is not None and np.array_equal(self._last[0], x):
            return dict(self._last[1])
        values = {k: float(v[0]) for k, v in self.batch(x[None]).items()}
        self._last = (x.copy(), values)
        return dict(values)

    def values(self, design) -> np.ndarray:
        """The indices of one design as a vector, in :attr:`indices` order.

        Parameters
        ----------
        design : dict or array_like

        Returns
        -------
        ndarray (len(indices),)

        Examples
        --------
        >>> import randvib as rv
        >>> ev = rv.Evaluator("quarter_car", rv.road.ISO8608("C", n_min=0.011, n_max=2.83),
        ...                   20.0, ["dlc.W"], parameters=["cs", "ks"])
        >>> ev.values({"cs": 15e3}).round(3).tolist()
        [0.288]
        """
        out = self(design)
        return np.array([out[k] for k in self.indices])

    def _check_resolution(self, resolution) -> None:
        bad = (resolution >= 0) & (resolution < MIN_POINTS_PER_BAND)
        if bad.any() and not self._warned:
            self._warned = True
            warn(f"f: a design has a mode with {int(resolution[bad].min())} grid points across "
                 f"its half-power band (fewer than {MIN_POINTS_PER_BAND}); its indices depend on "
                 "the grid: pass a finer f to the Evaluator", GridResolutionWarning)

    # ------------------------------------------------------------------ gradients
    @property
    def exact_gradients(self) -> bool:
        """Whether :meth:`gradients` can differentiate every index exactly: a linear
        vehicle model on the batched path, without ``damage.<output>`` indices.

        Returns
        -------
        bool

        Examples
        --------
        >>> import randvib as rv
        >>> ev = rv.Evaluator("quarter_car", rv.road.ISO8608("C", n_min=0.011, n_max=2.83),
        ...                   20.0, ["dlc.W"], parameters=["cs"])
        >>> ev.exact_gradients
        True
        """
        return not self.per_design and not any(
            parse_index_name(name).index.per == "output" for name in self.indices)

    def gradients(self, design) -> IndexGradients:
        """Values and exact gradients of every index at one design.

        Parameters
        ----------
        design : dict or array_like

        Returns
        -------
        IndexGradients

        Raises
        ------
        ValueError
            For closed loops and nonlinear models (no batched path), a design the factory
            refuses, or an unstable design (:class:`~randvib.vehicle.UnstableVehicle`).

        Examples
        --------
        >>> import randvib as rv
        >>> ev = rv.Evaluator("quarter_car", rv.road.ISO8608("C", n_min=0.011, n_max=2.83),
        ...                   20.0, ["dlc.W"], parameters=["cs", "ks"])
        >>> g = ev.gradients({"cs": 15e3})
        >>> round(g.values["dlc.W"], 3), g.gradient["dlc.W"].shape
        (0.288, (2,))
        """
        x = self.vector(design)
        if self._batched is None:
            raise ValueError(f"design: exact gradients need the batched path of a linear "
                             f"vehicle model; {self.vehicle_name!r} builds closed loops or "
                             "nonlinear models, evaluated design by design: optimise with a "
                             "derivative-free method or on the values (ev(design))")
        self._ranges.check(x[None])
        start = time.perf_counter()
        try:
            out = index_gradients(self._batched, x)
        except UnstableVehicle as exc:
            raise UnstableVehicle(f"design {self.design(x)}: {exc}") from exc
        finally:
            self.elapsed += time.perf_counter() - start
        self.gradient_evaluations += 1
        return out

    def gradient(self, design) -> dict[str, np.ndarray]:
        """``{index: dI/dp (P,)}`` at one design [index unit per parameter unit].

        Parameters
        ----------
        design : dict or array_like

        Returns
        -------
        dict of ndarray

        Examples
        --------
        >>> import randvib as rv
        >>> ev = rv.Evaluator("quarter_car", rv.road.ISO8608("C", n_min=0.011, n_max=2.83),
        ...                   20.0, ["dlc.W"], parameters=["cs", "ks"])
        >>> bool(ev.gradient({"cs": 15e3})["dlc.W"][0] < 0)   # damping steadies the tire
        True
        """
        return self.gradients(design).gradient

    def jacobian(self, design) -> np.ndarray:
        """The gradients as a matrix (indices x parameters).

        Parameters
        ----------
        design : dict or array_like

        Returns
        -------
        ndarray (len(indices), P)

        Examples
        --------
        >>> import randvib as rv
        >>> ev = rv.Evaluator("quarter_car", rv.road.ISO8608("C", n_min=0.011, n_max=2.83),
        ...                   20.0, ["dlc.W"], parameters=["cs", "ks"])
        >>> ev.jacobian({"cs": 15e3}).shape
        (1, 2)
        """
        g = self.gradient(design)
        return np.array([g[k] for k in self.indices])

    def elasticities(self, design) -> dict[str, dict[str, float]]:
        """Normalised sensitivities ``(p / I) dI/dp`` (the % change of each index per % of
        each parameter): ``{index: {parameter: elasticity}}``; NaN for an index whose value
        is exactly 0 (no relative change is defined).

        Parameters
        ----------
        design : dict or array_like

        Returns
        -------
        dict of dict of float

        Examples
        --------
        >>> import randvib as rv
        >>> ev = rv.Evaluator("quarter_car", rv.road.ISO8608("C", n_min=0.011, n_max=2.83),
        ...                   20.0, ["dlc.W"], parameters=["cs", "ks"])
        >>> sorted(ev.elasticities({"cs": 15e3})["dlc.W"])
        ['cs', 'ks']
        """
        x = self.vector(design)
        g = self.gradients(x)
        return {k: {p: float(x[j] * g.gradient[k][j] / g.values[k]) if g.values[k] else
                    float("nan") for j, p in enumerate(self.parameters)}
                for k in self.indices}

    # ------------------------------------------------------------------ optimisation
    def minimize(self, objective: str, x0=None, *, constraints=None, bounds=None,
                 method: str | None = None, options: dict | None = None):
        """Minimise an index subject to constraints on indices (scipy.optimize.minimize).

        See :func:`randvib.optimize.minimize_index` for the parameters and the scaling.

        Parameters
        ----------
        objective : str
            The index to minimise.
        x0 : dict or array_like, optional
            Start (default the reference design).
        constraints, bounds, method, options
            As for :func:`randvib.optimize.minimize_index`.

        Returns
        -------
        OptimumResult

        Examples
        --------
        >>> import randvib as rv
        >>> ev = rv.Evaluator("quarter_car", rv.road.ISO8608("C", n_min=0.011, n_max=2.83),
        ...                   20.0, ["dlc.W"], parameters=["cs", "ks"])
        >>> opt = ev.minimize("dlc.W", bounds={"cs": (5e3, 30e3), "ks": (5e5, 2e6)})
        >>> opt.x.shape
        (2,)
        """
        from .optimize import minimize_index

        return minimize_index(self, objective, x0, constraints=constraints, bounds=bounds,
                              method=method, options=options)

    @property
    def units(self) -> dict[str, str]:
        """Unit of each index."""
        return {k: REGISTRY[parse_index_name(k).index.field].unit for k in self.indices}
