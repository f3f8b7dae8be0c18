"""Batched ride indices for many designs at once (the fast path of :func:`randvib.sweep`).

For a sweep whose parameters enter the model matrices affinely (stiffnesses, dampings, masses
and inertias of the library models do; :func:`affine_plan` verifies it numerically, per
parameter and jointly on the last and a middle design), the matrices of every design are
``X0 + sum_i (p_i - p_i0) X_i`` — no model is rebuilt. Designs are then evaluated in chunks
along a leading array axis:

* the real block-diagonal modal form of every design of the chunk
  (:mod:`randvib.vehicle.realmodal`: one batched eigen-decomposition, real coefficients);
* the outputs ``Y = H_y L`` over all frequencies with the road factor ``G_in = L L^H`` and
  the square roots of the trapezoid weights folded into ``L``, so that every variance is a
  plain sum of squares (outputs whose variance is infinite in theory for every design of
  the chunk are left out: their indices are ``inf``);
* ISO 2631 weighting of the seat channel, statics by one batched solve, the spectral moments
  ``lambda_0, 1, 2, 4`` of the outputs when a ``damage.<output>`` index asks for them (one
  pass over ``Y`` per chunk), and every requested index as an array over the chunk (no
  per-design Python objects).

Anything else (wheels that move with a parameter, non-affine parameters, modes that do not
pair into well-conditioned real blocks, indices this path does not know) is left to the
per-design reference path, which the tests compare with this one to rtol 1e-9.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from .divergence import divergent_outputs
from .fatigue.index import DamageSettings
from .indices import IndexStats, evaluate, needed_outputs, parse_index_name, seat_channel
from .ride import weighting_squared
from .road.excitation import excitation
from .spectra import Spectrum
from .vehicle.body_modes import body_modes
from .vehicle.frf import half_power_points
from .vehicle.realmodal import ResponseEvaluator, real_modal_maps
from .vehicle.statics import static_equilibrium

__all__ = ["AffinePlan", "BatchedEvaluator", "BatchedIndices", "affine_plan", "batched_indices",
           "worst_resolution"]

_TWO_PI = 2.0 * np.pi
#: Spectral moments ``lambda_i`` the ``damage`` indices read.
_MOMENT_ORDERS = np.array([0, 1, 2, 4])
#: Index fields that need the body modes.
_MODE_FIELDS = ("body_frequency", "pitch_bounce_ratio")
_MATRICES = ("M", "C", "K", "Kf", "Cf")
_OUTPUT_MAPS = ("Dq", "Dv", "Da", "Ex", "Ev")


@dataclass(frozen=True)
class AffinePlan:
    """Model matrices of a family of designs as ``X0 + dP @ S``.

    Attributes
    ----------
    names : list of str
        Swept parameters (factory keyword arguments).
    origin : ndarray, (P,)
        Their values at the reference design.
    X0 : ndarray
        ``M, C, K, Kf, Cf`` and the output maps ``Dq, Dv, Da, Ex, Ev`` of the selected
        outputs at the reference design, flattened and concatenated (SI units).
    S : ndarray, (P, X0.size)
        Derivatives of ``X0`` with respect to each parameter.
    outputs : list of str
        The outputs the requested indices need.
    vehicle, dofs, wheel_names, wheel_positions
        Of the reference model (common to every design).

    Examples
    --------
    Made by :func:`affine_plan`. The quarter car's damping matrix is affine in ``cs`` [N s/m]:
    the plan's matrices at another design are that model's:

    >>> import numpy as np, randvib as rv
    >>> plan = affine_plan(rv.vehicles.quarter_car, {}, [{"cs": 5e3}, {"cs": 15e3}], ["dlc.W"])
    >>> plan.names, plan.origin.tolist(), plan.outputs
    (['cs'], [5000.0], ['tire.W.force'])
    >>> C = plan.matrices(np.array([[15e3]]))[1][0]                   # N s/m
    >>> bool(np.allclose(C, rv.vehicles.quarter_car(cs=15e3).C))
    True
    """

    names: list[str]
    origin: np.ndarray
    X0: np.ndarray
    S: np.ndarray
    outputs: list[str]
    vehicle: str
    dofs: tuple[str, ...]
    wheel_names: tuple[str, ...]
    wheel_positions: list

    @property
    def shapes(self) -> list[tuple[int, int]]:
        """Shapes of the ten matrices, in the order they are concatenated in ``X0``."""
        n, N, p = len(self.dofs), len(self.wheel_names), len(self.outputs)
        return [(n, n)] * 3 + [(n, N)] * 2 + [(p, n)] * 3 + [(p, N)] * 2

    def matrices(self, values: np.ndarray) -> list[np.ndarray]:
        """``[M, C, K, Kf, Cf, Dq, Dv, Da, Ex, Ev]``, each with a leading axis over the
        designs whose parameter values are the rows of ``values`` (B, P).

        Parameters
        ----------
        values : ndarray (B, P)
            Parameter values (columns in ``names`` order, in the factory's units).

        Returns
        -------
        list of ndarray
            Ten arrays ``(B, *shape)`` of :attr:`shapes`, SI units (kg, N s/m, N/m and the
            output rows).

        Examples
        --------
        >>> import numpy as np, randvib as rv
        >>> plan = affine_plan(rv.vehicles.quarter_car, {}, [{"ks": 1e6}, {"ks": 2e6}],
        ...                    ["dlc.W"])
        >>> K = plan.matrices(np.array([[1e6], [2e6]]))[2]                  # N/m
        >>> K.shape, K[1, 0, 0], bool(np.allclose(K[1], rv.vehicles.quarter_car(ks=2e6).K))
        ((2, 2, 2), np.float64(2000000.0), True)
        """
        return self._split(self.X0[None] + (values - self.origin[None]) @ self.S)

    def derivatives(self) -> list[np.ndarray]:
        """The derivatives of the ten matrices with respect to each parameter, each with a
        leading axis (P,) (constant: the plan is affine).

        Returns
        -------
        list of ndarray
            Ten arrays ``(P, *shape)`` of :attr:`shapes`: ``dX / dp_i`` [unit of X per unit of
            p_i].

        Examples
        --------
        The damper ``cs`` between body and wheel enters ``C`` as ``cs [[1, -1], [-1, 1]]``:

        >>> import randvib as rv
        >>> plan = affine_plan(rv.vehicles.quarter_car, {}, [{"cs": 5e3}], ["dlc.W"])
        >>> plan.derivatives()[1][0].tolist()                               # dC/dcs [1]
        [[1.0, -1.0], [-1.0, 1.0]]
        """
        return self._split(self.S)

    def _split(self, X: np.ndarray) -> list[np.ndarray]:
        out, start = [], 0
        for shape in self.shapes:
            size = shape[0] * shape[1]
            out.append(X[:, start:start + size].reshape(len(X), *shape))
            start += size
        return out


@dataclass(frozen=True)
class BatchedIndices:
    """Indices of every design of a batch, and how well the grid resolves their modes.

    Attributes
    ----------
    values : dict of ndarray
        ``{index: values (designs,)}``.
    resolution : ndarray of int, (designs,)
        Fewest grid points across a half-power band of the design's under-damped modes in
        the grid (-1: none there).
    worst_mode : ndarray, (designs, 2)
        Frequency [Hz] and damping ratio of that mode.
    infinite : ndarray of bool, (designs,)
        Designs with an index that is infinite in theory (an undamped mode, a white-noise
        limit of the road; see :mod:`randvib.divergence`), reported as ``inf``.
    unstable : ndarray of bool, (designs,)
        Designs with an eigenvalue of positive real part (no stationary response): their
        indices are NaN.
    worst_eigenvalue : ndarray of complex, (designs,)
        Each design's eigenvalue with the largest real part [1/s].

    Examples
    --------
    Made by :func:`batched_indices` or a :class:`BatchedEvaluator`; the DLC of each design
    is its tire-force RMS over its static load:

    >>> import numpy as np, randvib as rv
    >>> designs = [{"cs": 5e3}, {"cs": 15e3}]
    >>> plan = affine_plan(rv.vehicles.quarter_car, {}, designs, ["dlc.W", "tire_force_rms.W"])
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    >>> out = batched_indices(plan, designs, road, 20.0, None, np.geomspace(0.05, 80.0, 2000),
    ...                       ["dlc.W", "tire_force_rms.W"])
    >>> P0 = rv.vehicles.quarter_car().static_loads["W"]                      # N
    >>> bool(np.allclose(out.values["dlc.W"], out.values["tire_force_rms.W"] / P0))
    True
    >>> out.infinite.tolist(), out.unstable.tolist(), out.worst_mode.shape
    ([False, False], [False, False], (2, 2))
    """

    values: dict[str, np.ndarray]
    resolution: np.ndarray
    worst_mode: np.ndarray
    infinite: np.ndarray
    unstable: np.ndarray
    worst_eigenvalue: np.ndarray


def worst_resolution(fn: np.ndarray, zeta: np.ndarray, f: np.ndarray):
    """Per design (rows of ``fn``, ``zeta``): the fewest grid points across a half-power band
    (-1 if no under-damped mode lies in the grid) and that mode's (fn, zeta).

    Parameters
    ----------
    fn : ndarray (B, modes)
        Natural frequencies [Hz].
    zeta : ndarray (B, modes)
        Damping ratios [1].
    f : ndarray (nf,)
        The frequency grid [Hz], increasing.

    Returns
    -------
    tuple of ndarray
        The fewest points (B,) of int (-1: no under-damped mode in the grid) and that
        mode's ``(fn [Hz], zeta [1])`` (B, 2).

    Examples
    --------
    On a 0.01 Hz grid the band ``1 Hz (1 +- 0.105)`` holds 21 points, ``10 Hz (1 +- 0.0505)``
    holds 101:

    >>> import numpy as np
    >>> count, mode = worst_resolution(np.array([[1.0, 10.0]]), np.array([[0.105, 0.0505]]),
    ...                                np.linspace(0.0, 20.0, 2001))
    >>> count.tolist(), mode.tolist()
    ([21], [[1.0, 0.105]])
    """
    counts = half_power_points(fn, zeta, f)
    big = np.iinfo(counts.dtype).max
    masked = np.where(counts < 0, big, counts)
    j = np.argmin(masked, axis=1)
    rows = np.arange(len(fn))
    fewest = masked[rows, j]
    return np.where(fewest == big, -1, fewest), np.stack([fn[rows, j], zeta[rows, j]], axis=1)


def _flat(model, out_idx) -> np.ndarray:
    o = model.outputs
    return np.concatenate([getattr(model, k).ravel() for k in _MATRICES]
                          + [getattr(o, k)[out_idx].ravel() for k in _OUTPUT_MAPS])


def _needed_outputs(model, indices: Sequence[str]) -> list[str] | None:
    """The outputs the indices need, in model order; None for an index the model lacks."""
    try:
        return needed_outputs(indices, model.outputs.labels, model.wheel_names)
    except KeyError:
        return None


def affine_plan(factory: Callable, base: dict, designs: Sequence[dict],
                indices: Sequence[str]) -> AffinePlan | None:
    """The affine plan of ``designs`` (parameter dicts of ``factory``), or None when the
    parameters do not enter the matrices affinely, move the wheels or change the DOFs, or
    an index is not available on this path.

    Checked numerically: two more values per parameter must lie on one line (to 1e-11 of
    the matrices' size), and the plan must reproduce the first, a middle and the last
    design (to 1e-10) and their static wheel loads (to 1e-9).

    Parameters
    ----------
    factory : callable
        Builds a model from keyword arguments (e.g. :func:`randvib.vehicles.quarter_car`).
    base : dict
        Fixed keyword arguments of ``factory``.
    designs : sequence of dict
        The swept keyword arguments of each design (the keys of the first name the
        parameters; values in the factory's units).
    indices : sequence of str
        Index names the plan must serve.

    Returns
    -------
    AffinePlan or None
        None when the batched path does not apply (evaluate by the reference path).

    Examples
    --------
    A stiffness enters ``K`` affinely; its square does not:

    >>> import randvib as rv
    >>> affine_plan(rv.vehicles.quarter_car, {}, [{"ks": 1e6}, {"ks": 2e6}], ["dlc.W"]).names
    ['ks']
    >>> print(affine_plan(lambda k: rv.vehicles.quarter_car(ks=k ** 2), {},
    ...                   [{"k": 1e3}, {"k": 2e3}], ["dlc.W"]))
    None
    """
    if not designs:
        return None
    names = list(designs[0])
    d0 = designs[0]
    m0 = factory(**{**base, **d0})
    outs = _needed_outputs(m0, indices)
    if outs is None:
        return None
    idx = m0.outputs.index(outs) if outs else []
    X0 = _flat(m0, idx)
    pos0 = m0.wheel_positions

    def same_layout(m) -> bool:
        return m.wheel_positions == pos0 and m.dofs == m0.dofs

    slopes = []
    for p in names:
        v0 = d0[p]
        v1, v2 = (1.5 * v0, 2.0 * v0) if v0 != 0 else (1.0, 2.0)
        m1 = factory(**{**base, **d0, p: v1})
        m2 = factory(**{**base, **d0, p: v2})
        if not (same_layout(m1) and same_layout(m2)):
            return None
        X1, X2 = _flat(m1, idx), _flat(m2, idx)
        s = (X1 - X0) / (v1 - v0)
        scale = max(np.abs(X2).max(), np.abs(X0).max())
        if np.abs(X0 + s * (v2 - v0) - X2).max() > 1e-11 * scale:
            return None
        slopes.append(s)
    origin = np.array([d0[p] for p in names], dtype=float)
    plan = AffinePlan(names, origin, X0, np.array(slopes), outs, m0.name, m0.dofs,
                      m0.wheel_names, pos0)
    for d in {id(x): x for x in (d0, designs[len(designs) // 2], designs[-1])}.values():
        m = factory(**{**base, **d})
        pred = plan.X0 + (np.array([d[p] for p in names]) - origin) @ plan.S
        if not same_layout(m) or \
                np.abs(pred - _flat(m, idx)).max() > 1e-10 * max(np.abs(pred).max(), 1.0):
            return None
        # the statics this path uses must be the model's (true for assembled models)
        P0 = static_equilibrium(m.M, m.K, m.Kf, m.dofs).wheel_loads
        ref = np.array([m.static_loads[w] for w in m.wheel_names])
        if np.abs(P0 - ref).max() > 1e-9 * np.abs(ref).max():
            return None
    return plan


class BatchedEvaluator:
    """Indices of designs of one :class:`AffinePlan` on one road, speed and grid.

    Everything that does not depend on the design is prepared once: the road excitation
    (from the value-keyed cache of :func:`randvib.road.excitation.excitation`), its factor
    with the square roots of the trapezoid weights folded in, the ISO 2631 weighting and the
    work arrays. Calling it with a (B, P) array of parameter values evaluates the designs in
    chunks (see the module docstring). :func:`batched_indices` is the one-shot form;
    :class:`randvib.Evaluator` keeps one alive for an optimiser.

    Parameters
    ----------
    plan : AffinePlan
    road, speed, coherence, f
        As for :func:`randvib.analyze`; ``f`` [Hz] is required.
    indices : sequence of str
        Index names.
    chunk : int, optional
        Designs per batched evaluation (default: a working set of about 32 MB).
    excitation_spectrum : Spectrum, optional
        The road excitation on ``f`` for the plan's wheels (recomputed if it does not match).
    fatigue : DamageSettings, optional
        S–N curves and stress scales of the ``damage.<output>`` indices (required by them).

    Examples
    --------
    >>> import numpy as np, randvib as rv
    >>> designs = [{"cs": 5e3}, {"cs": 15e3}]
    >>> plan = affine_plan(rv.vehicles.quarter_car, {}, designs, ["dlc.W"])
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    >>> with BatchedEvaluator(plan, road, 20.0, None, np.geomspace(0.05, 80.0, 2000),
    ...                       ["dlc.W"]) as ev:
    ...     ev(np.array([[5e3], [15e3]])).values["dlc.W"].round(3).tolist()
    [0.46, 0.288]
    """

    def __init__(self, plan: AffinePlan, road, speed: float, coherence, f,
                 indices: Sequence[str], *, chunk: int | None = None,
                 excitation_spectrum: Spectrum | None = None,
                 fatigue: DamageSettings | None = None):
        self.plan, self.road, self.speed, self.coherence = plan, road, float(speed), coherence
        self.indices = list(indices)
        self.f = f = np.asarray(f, dtype=float)
        self.w = _TWO_PI * f
        n, N, p = len(plan.dofs), len(plan.wheel_names), len(plan.outputs)
        S_in = excitation_spectrum
        if S_in is None or S_in.labels != plan.wheel_names or S_in.f.shape != f.shape \
                or np.any(S_in.f != f):
            S_in = excitation(road, f, speed, plan.wheel_positions, coherence=coherence)
        self.excitation = S_in
        # trapezoid weights on f, their square roots folded into L: variances = sums of squares
        self.L = np.sqrt(S_in.weights) * S_in.factor                        # (N, T, nf)
        T = self.L.shape[1]
        self.chunk = chunk or int(np.clip(32e6 // (8 * (2 * n + 2 * N + p) * 2 * T * f.size),
                                          4, 64))
        seat = seat_channel(plan.outputs)
        self.weighted = seat is not None and any(
            parse_index_name(name).index.field == "weighted_accel_rms" for name in indices)
        self.j_seat = plan.outputs.index(seat) if self.weighted and seat is not None else None
        # |Wk|² on the float view's (t, f, re/im) order
        self.wk2 = np.tile(np.repeat(weighting_squared("Wk", f), 2), T) if self.weighted \
            else None
        self.modes = any(parse_index_name(name).index.field in _MODE_FIELDS
                         for name in indices)
        self.fatigue = fatigue
        self.powers = _moment_powers(self.w, T, indices, fatigue)
        self._evaluators: dict[int, ResponseEvaluator] = {}

    def _response(self, batch: int) -> ResponseEvaluator:
        """The response evaluator for chunks of up to ``batch`` designs (kept)."""
        ev = self._evaluators.get(batch)
        if ev is None:
            ev = ResponseEvaluator(self.w, self.L, len(self.plan.dofs), len(self.plan.outputs),
                                   batch)
            self._evaluators[batch] = ev
        return ev

    def close(self) -> None:
        """Give the work arrays back.

        The evaluator stays usable: the next call allocates them again. ``with`` closes it
        on exit.

        Examples
        --------
        >>> import numpy as np, randvib as rv
        >>> plan = affine_plan(rv.vehicles.quarter_car, {}, [{"cs": 5e3}], ["dlc.W"])
        >>> ev = BatchedEvaluator(plan, rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 20.0,
        ...                       None, np.geomspace(0.05, 80.0, 2000), ["dlc.W"])
        >>> before = ev(np.array([[15e3]])).values["dlc.W"]
        >>> ev.close()
        >>> bool(ev(np.array([[15e3]])).values["dlc.W"] == before)
        True
        >>> ev.close()
        """
        for ev in self._evaluators.values():
            ev.close()
        self._evaluators.clear()

    def __enter__(self) -> BatchedEvaluator:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __call__(self, values) -> BatchedIndices | None:
        """Indices of the designs whose parameter values are the rows of ``values`` (B, P);
        None if some chunk's modes do not pair into well-conditioned real blocks."""
        values = np.atleast_2d(np.asarray(values, dtype=float))
        B_all = len(values)
        table = {name: np.empty(B_all) for name in self.indices}
        resolution = np.empty(B_all, dtype=int)
        worst_mode = np.empty((B_all, 2))
        infinite = np.zeros(B_all, dtype=bool)
        unstable = np.zeros(B_all, dtype=bool)
        worst_lam = np.empty(B_all, dtype=complex)
        step = max(1, min(self.chunk, B_all))
        for start in range(0, B_all, step):
            part = self.chunk_stats(values[start:start + step])
            if part is None:
                return None
            stats, maps, bad = part
            B = len(maps.c0)
            chunk = slice(start, start + B)
            fn, zeta = maps.modal_parameters()
            resolution[chunk], worst_mode[chunk] = worst_resolution(fn, zeta, self.f)
            unstable[chunk], worst_lam[chunk] = maps.unstable()
            infinite[chunk] = bad
            for name, values_of_chunk in evaluate(self.indices, stats).items():
                table[name][chunk] = values_of_chunk
        if unstable.any():      # no stationary response: no indices, no grid check
            for column in table.values():
                column[unstable] = np.nan
            resolution[unstable], infinite[unstable] = -1, False
        return BatchedIndices(table, resolution, worst_mode, infinite, unstable, worst_lam)

    def chunk_stats(self, values: np.ndarray):
        """``(IndexStats, RealModalMaps, infinite (B,))`` of one chunk (B <= chunk), or None
        when its modes do not pair into well-conditioned real blocks.

        Parameters
        ----------
        values : ndarray (B, P)
            Parameter values of at most ``chunk`` designs (columns in ``plan.names`` order).

        Returns
        -------
        tuple or None
            ``(IndexStats, RealModalMaps, infinite)``: the variances [unit²], weighted
            variance [(m/s²)²], static loads [N] etc. of the designs, their real modal maps,
            and which designs have an index infinite in theory (B,) of bool.

        Examples
        --------
        The batched variance of the tire force is the reference path's
        (:func:`randvib.analyze` of that design on the same grid):

        >>> import numpy as np, randvib as rv
        >>> plan = affine_plan(rv.vehicles.quarter_car, {}, [{"cs": 5e3}], ["dlc.W"])
        >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
        >>> f = np.geomspace(0.05, 80.0, 2000)
        >>> with BatchedEvaluator(plan, road, 20.0, None, f, ["dlc.W"]) as ev:
        ...     stats, maps, infinite = ev.chunk_stats(np.array([[15e3]]))
        >>> ref = rv.analyze(rv.vehicles.quarter_car(cs=15e3), road, 20.0, f)
        >>> bool(np.isclose(stats.rms("tire.W.force")[0], ref.rms("tire.W.force"), rtol=1e-9))
        True
        >>> infinite.tolist()
        [False]
        """
        plan = self.plan
        mats = plan.matrices(values)
        M, K, Kf, Dq = mats[0], mats[2], mats[3], mats[5]
        B = len(M)
        maps = real_modal_maps(*mats)
        if maps is None:
            return None
        # variances infinite in theory (their grid sums are finite): inf
        orders = (0,) if self.powers is None else _MOMENT_ORDERS
        ends, at_modes = divergent_outputs(maps, self.road, self.coherence, self.speed,
                                           plan.wheel_positions, orders)
        at_ends = ends[..., 0]
        # outputs infinite for every design of the chunk are not evaluated (e.g. tire forces
        # on a road without band limits), unless the seat's weighted acceleration (Wk
        # decays at both ends) or the spectral moments (finite at some orders where the
        # variance is not) need them
        seat = self.j_seat if self.weighted else None
        if self.powers is not None:
            rows = np.arange(len(plan.outputs))
        else:
            rows = np.flatnonzero(~(at_ends | at_modes).all(axis=0))
            if seat is not None:
                rows = np.union1d(rows, [seat])
        var = np.full((B, len(plan.outputs)), np.inf)
        sums = np.empty((B, rows.size))                                    # sums of squares
        Y = self._response(B if B == 1 else self.chunk)(
            maps if rows.size == len(plan.outputs) else maps.rows(rows), sums=sums)
        var[:, rows] = sums                                                # Y: (B, rows, 2 T nf)
        aw2 = Y[:, int(np.searchsorted(rows, seat))] ** 2 @ self.wk2 if seat is not None \
            else np.zeros(B)
        var[at_ends | at_modes] = np.inf
        if seat is not None:  # Wk decays at both ends: only an undamped mode makes a_w infinite
            aw2 = np.where(at_modes[:, seat], np.inf, aw2)
        statics = static_equilibrium(M, K, Kf, plan.dofs)
        static = np.einsum("bpn,bn->bp", Dq, statics.displacement)
        frequency = body_modes(M, K, plan.dofs).frequency if self.modes else None
        moments = None
        if self.powers is not None:   # lambda_i = sum over (t, f, re/im) of Y² omega^i
            moments = (Y * Y) @ self.powers                                  # (B, p, 4)
            # moments infinite in theory (an end where omega^k G does not integrate)
            moments[ends | at_modes[..., None]] = np.inf
        stats = IndexStats(tuple(plan.outputs), var, aw2, statics.wheel_loads,
                           tuple(plan.wheel_names), self.speed, static, frequency, moments,
                           self.fatigue)
        return stats, maps, (at_ends | at_modes).any(axis=1)


def _moment_powers(w: np.ndarray, T: int, indices: Sequence[str],
                   fatigue: DamageSettings | None) -> np.ndarray | None:
    """``omega^i`` (2 T nf, 4) on the float view's (t, f, re/im) order, for the spectral
    moments of a ``damage`` index (None without one); checks its settings."""
    damage = [name for name in indices if parse_index_name(name).index.per == "output"]
    if not damage:
        return None
    if fatigue is None:
        raise KeyError(f"indices: {damage[0]!r} needs fatigue settings: pass fatigue="
                       "rv.fatigue.DamageSettings(...)")
    for name in damage:
        fatigue.check_output(str(parse_index_name(name).key), name)
    return np.tile(np.repeat(w[:, None] ** _MOMENT_ORDERS, 2, axis=0), (T, 1))


def batched_indices(plan: AffinePlan, designs, road, speed: float, coherence,
                    f, indices: Sequence[str], *, chunk: int | None = None,
                    excitation_spectrum: Spectrum | None = None,
                    fatigue: DamageSettings | None = None) -> BatchedIndices | None:
    """Ride indices (named as for :func:`randvib.sweep.index_value`) of every design.

    Parameters
    ----------
    plan : AffinePlan
        From :func:`affine_plan` for a family containing ``designs``.
    designs : sequence of dict, or ndarray (B, P)
        Parameter values (the names of ``plan``; array columns in ``plan.names`` order).
    road, speed, coherence, f
        As for :func:`randvib.analyze`; ``f`` [Hz] is required.
    indices : sequence of str
        Index names.
    chunk : int, optional
        Designs per batched evaluation (default: a working set of about 32 MB).
    excitation_spectrum : Spectrum, optional
        The road excitation on ``f`` for the plan's wheels (recomputed if it does not match).
    fatigue : DamageSettings, optional
        S–N curves and stress scales of the ``damage.<output>`` indices (required by them).

    Returns
    -------
    BatchedIndices or None
        None if some chunk's modes do not pair into well-conditioned real blocks (evaluate
        those designs by the reference path).

    Examples
    --------
    >>> import numpy as np, randvib as rv
    >>> designs = [{"cs": 5e3}, {"cs": 15e3}]
    >>> plan = affine_plan(rv.vehicles.quarter_car, {}, designs, ["dlc.W"])
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    >>> out = batched_indices(plan, designs, road, 20.0, None, np.geomspace(0.05, 80.0, 2000),
    ...                       ["dlc.W"])
    >>> out.values["dlc.W"].round(3).tolist(), out.resolution.tolist()   # DLC, points/band
    ([0.46, 0.288], [11, 31])
    """
    values = designs if isinstance(designs, np.ndarray) else \
        np.array([[d[k] for k in plan.names] for d in designs], dtype=float)
    with BatchedEvaluator(plan, road, speed, coherence, f, indices, chunk=chunk,
                          excitation_spectrum=excitation_spectrum,
                          fatigue=fatigue) as evaluator:
        return evaluator(values)
