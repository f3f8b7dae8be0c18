"""Exact gradients of ride indices with respect to the design parameters.

Method (no finite differences anywhere):

* **variances** — direct differentiation of the discretised response. With
  ``A(s) = K + s C + s² M``, ``Q(s) = Kf + s Cf``, ``s = i omega``, the coordinate response to
  the road factor ``L`` (trapezoid weights folded in, as in :mod:`randvib.batched`) is
  ``Z = A^-1 Q L`` and the outputs are ``Y = (Dq + s Dv + s² Da) Z + (Ex + s Ev) L``. For a
  parameter ``p`` with matrix derivatives ``A'``, ``Q'``, ``D'``, ``E'`` (constant for an
  affine plan),

      Z' = A^-1 (Q' L - A' Z),    Y' = D' Z + D Z' + E' L,
      (sigma²)' = 2 Re sum_f sum_t conj(Y) Y',

  one batched solve per frequency for all parameters at once; the ISO 2631 weighted variance
  is the same sum with ``|Wk|²``. This is the exact derivative of the quantity the evaluator
  sums (the same grid and weights), so it agrees with the value to round-off.
* **statics** — ``K q_s = g``: ``q_s' = K^-1 (g' - K' q_s)``, ``P0' = -Kf'^T q_s - Kf^T q_s'``.
* **body ride frequencies** — eigenvalue sensitivities of ``K phi = lambda M phi``
  (:mod:`randvib.vehicle.body_modes`).
* **index formulas** (square roots, ratios, ``Phi(-1/DLC)``, maxima) — complex step on the
  :class:`~randvib.indices.IndexStats` they read: ``f'(x) = Im f(x + i h) / h`` with
  ``h = 1e-30 |x|``, exact to round-off (no subtraction).

Infinite variances (see :mod:`randvib.divergence`) have no gradient: NaN.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .batched import BatchedEvaluator
from .indices import IndexStats, evaluate
from .ride import weighting_squared
from .vehicle.body_modes import body_modes
from .vehicle.model import UnstableVehicle, unstable_reason
from .vehicle.statics import G_ACCEL

__all__ = ["IndexGradients", "index_gradients"]


@dataclass(frozen=True)
class IndexGradients:
    """Indices of one design and their gradients.

    Attributes
    ----------
    values : dict of float
        ``{index: value}`` (from the same computation as the gradient).
    gradient : dict of ndarray
        ``{index: (P,)}`` derivatives with respect to the plan's parameters [index unit per
        parameter unit].
    parameters : list of str
        The parameter order of the gradients.

    Examples
    --------
    The gradient of the body acceleration with respect to the damper against a central
    difference of the value:

    >>> import randvib as rv
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    >>> ev = rv.Evaluator("quarter_car", road, 20.0, ["body_accel_rms"], parameters=["cs"])
    >>> g = ev.gradients([15e3])                     # [(m/s²) / (N s/m)]
    >>> central = (ev([15.01e3])["body_accel_rms"] - ev([14.99e3])["body_accel_rms"]) / 20.0
    >>> g.parameters, round(float(central / g.gradient["body_accel_rms"][0]), 6)
    (['cs'], 1.0)
    """

    values: dict[str, float]
    gradient: dict[str, np.ndarray]
    parameters: list[str]


def _apply(matrix: np.ndarray, V: np.ndarray) -> np.ndarray:
    """``matrix @ V`` for constant matrices (..., a, b) and V (b, T, nf): one GEMM,
    result (..., a, T, nf)."""
    b = matrix.shape[-1]
    # a real matrix on the float view of a complex array: one real GEMM (numpy's mixed
    # real @ complex product does not reach BLAS, 10x slower)
    Vf = np.ascontiguousarray(V).reshape(b, -1).view(float)
    flat = (np.ascontiguousarray(matrix).reshape(-1, b) @ Vf).view(complex)
    return flat.reshape(*matrix.shape[:-1], *V.shape[1:])


def _apply_sum(terms, P: int, a: int, tail: tuple) -> np.ndarray:
    """``sum_k coeff_k * dmat_k @ V_k`` over terms ``(dmat (P, a, b), V (b, T, nf), coeff)``,
    result (P, a, T, nf); only the parameters whose ``dmat`` is nonzero are multiplied (a
    stiffness changes K and the output maps of its element, nothing else)."""
    out = np.zeros((P, a, *tail), dtype=complex)
    for dmat, V, coeff in terms:
        nz = np.flatnonzero(np.any(dmat.reshape(P, -1) != 0.0, axis=1))
        if nz.size:
            out[nz] += coeff * _apply(dmat[nz], V)
    return out


def _solve_per_frequency(A: np.ndarray, R: np.ndarray) -> np.ndarray:
    """``A(f)^-1 R(f)`` for A (nf, n, n) and R (..., n, T, nf) (every leading index at once)."""
    lead = R.shape[:-3]
    n, T, nf = R.shape[-3:]
    rhs = np.moveaxis(R.reshape(-1, n, T, nf), (0, 1, 2, 3), (2, 1, 3, 0)).reshape(nf, n, -1)
    X = np.linalg.solve(A, rhs).reshape(nf, n, -1, T)
    return np.moveaxis(X, (0, 1, 2, 3), (3, 1, 0, 2)).reshape(*lead, n, T, nf)


def _response_and_derivatives(ev: BatchedEvaluator, mats, dmats):
    """``Y`` (p, T, nf) and ``Y'`` (P, p, T, nf) by direct differentiation."""
    M, C, K, Kf, Cf, Dq, Dv, Da, Ex, Ev = (m[0] for m in mats)
    dM, dC, dK, dKf, dCf, dDq, dDv, dDa, dEx, dEv = dmats
    s = 1j * ev.w                                                       # (nf,)
    L = ev.L                                                            # (N, T, nf)
    A = K[None] + s[:, None, None] * C[None] + (s * s)[:, None, None] * M[None]
    Z = _solve_per_frequency(A, _apply(Kf, L) + s * _apply(Cf, L))      # (n, T, nf)
    sZ, sL = s * Z, s * L
    Y = _apply(Dq, Z) + _apply(Dv, sZ) + _apply(Da, s * sZ) + _apply(Ex, L) + _apply(Ev, sL)
    P, n, p = len(dM), Z.shape[0], Y.shape[0]
    R = _apply_sum([(dKf, L, 1.0), (dCf, sL, 1.0), (dK, Z, -1.0), (dC, sZ, -1.0),
                    (dM, s * sZ, -1.0)], P, n, Z.shape[1:])             # (P, n, T, nf)
    X = _solve_per_frequency(A, R)                                      # (P, n, T, nf)
    Xc = np.moveaxis(X, 0, 1).reshape(n, -1, X.shape[-1])               # (n, P T, nf)
    DX = (_apply(Dq, Xc) + s * _apply(Dv, Xc) + (s * s) * _apply(Da, Xc))
    DX = np.moveaxis(DX.reshape(p, P, *X.shape[2:]), 1, 0)
    dY = DX + _apply_sum([(dDq, Z, 1.0), (dDv, sZ, 1.0), (dDa, s * sZ, 1.0), (dEx, L, 1.0),
                          (dEv, sL, 1.0)], P, p, Z.shape[1:])
    return Y, dY


def _stat_derivatives(ev: BatchedEvaluator, stats: IndexStats, mats, dmats) -> dict:
    """Derivatives (P, ...) of every entry of ``stats`` (one design)."""
    M, K, Kf, Dq = (mats[i][0] for i in (0, 2, 3, 5))
    dM, dK, dKf, dDq = (dmats[i] for i in (0, 2, 3, 5))
    Y, dY = _response_and_derivatives(ev, mats, dmats)
    dvar = 2.0 * np.einsum("jtf,pjtf->pj", np.conj(Y), dY).real           # (P, p)
    out = {"variance": dvar, "weighted_variance": np.zeros(len(dM))}
    if ev.weighted:
        wk2 = weighting_squared("Wk", ev.f)
        j = ev.j_seat
        out["weighted_variance"] = 2.0 * np.einsum("f,tf,ptf->p", wk2, np.conj(Y[j]),
                                                   dY[:, j]).real
    heave = np.array([d.endswith(".z") for d in ev.plan.dofs], dtype=float)
    g = -G_ACCEL * np.diag(M) * heave
    dg = -G_ACCEL * np.diagonal(dM, axis1=1, axis2=2) * heave             # (P, n)
    q_s = np.linalg.solve(K, g)
    dq_s = np.linalg.solve(K[None], (dg - dK @ q_s)[..., None])[..., 0]   # (P, n)
    out["static_load"] = -(dKf.transpose(0, 2, 1) @ q_s) - dq_s @ Kf      # (P, N)
    out["static"] = dDq @ q_s + dq_s @ Dq.T                               # (P, p)
    if stats.body_frequency is not None:
        modes = body_modes(M[None], K[None], ev.plan.dofs)
        out["body_frequency"] = {m: modes.frequency_derivative(m, dK[None], dM[None])[0]
                                 for m in stats.body_frequency}
    return out


def _flatten(stats: IndexStats) -> list[tuple[str, object]]:
    """The scalar entries of a one-design ``stats`` and where each comes from."""
    entries: list[tuple[str, object]] = [("variance", j) for j in range(stats.variance.shape[1])]
    entries += [("weighted_variance", None)]
    entries += [("static_load", j) for j in range(stats.static_load.shape[1])]
    if stats.static is not None:
        entries += [("static", j) for j in range(stats.static.shape[1])]
    if stats.body_frequency is not None:
        entries += [("body_frequency", m) for m in stats.body_frequency]
    return entries


def _complex_step(indices, stats: IndexStats, entries) -> dict[str, np.ndarray]:
    """``{index: (E,)}`` partial derivatives of each index with respect to each entry."""
    E = len(entries)

    def tile(a):
        return None if a is None else np.repeat(np.asarray(a, dtype=complex), E, axis=0)

    var, aw2 = tile(stats.variance), tile(stats.weighted_variance)
    P0, static = tile(stats.static_load), tile(stats.static)
    freq = None if stats.body_frequency is None else \
        {m: np.repeat(np.asarray(v, dtype=complex), E) for m, v in stats.body_frequency.items()}
    steps = np.empty(E)
    at: tuple[int, ...]
    for e, (kind, j) in enumerate(entries):
        if kind == "weighted_variance":
            array, at = aw2, (e,)
        elif kind == "body_frequency":
            assert freq is not None     # such entries exist only when stats have them
            array, at = freq[j], (e,)
        else:
            array, at = {"variance": var, "static_load": P0, "static": static}[kind], (e, j)
        x = abs(array[at].real)
        h = max(1e-30 * x, 1e-300) if np.isfinite(x) else 1.0
        array[at] += 1j * h
        steps[e] = h
    perturbed = IndexStats(stats.labels, var, aw2, P0, stats.wheels, stats.speed, static, freq)
    with np.errstate(invalid="ignore", divide="ignore"):
        values = evaluate(indices, perturbed)
        return {name: np.imag(v) / steps if np.iscomplexobj(v) else np.zeros(E)
                for name, v in values.items()}


def index_gradients(ev: BatchedEvaluator, x) -> IndexGradients:
    """Indices and their exact gradients (module docstring) for one design.

    Parameters
    ----------
    ev : BatchedEvaluator
        The prepared evaluator (plan, road, speed, grid, indices).
    x : array_like, (P,)
        Parameter values in ``ev.plan.names`` order.

    Returns
    -------
    IndexGradients

    Examples
    --------
    >>> import numpy as np, randvib as rv
    >>> from randvib.batched import affine_plan
    >>> plan = affine_plan(rv.vehicles.quarter_car, {}, [{"cs": 15e3}], ["dlc.W"])
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    >>> with BatchedEvaluator(plan, road, 20.0, None, np.geomspace(0.05, 80, 2000),
    ...                       ["dlc.W"]) as ev:
    ...     g = index_gradients(ev, [15e3])
    >>> round(g.values["dlc.W"], 4), bool(g.gradient["dlc.W"][0] < 0)  # more damping, less DLC
    (0.2875, True)
    """
    x = np.asarray(x, dtype=float).reshape(1, -1)
    part = ev.chunk_stats(x)
    if part is None:
        raise ValueError("x: the modes of this design do not pair into well-conditioned real "
                         "blocks (near-defective damping): no batched evaluation")
    stats, maps, _ = part
    unstable, worst = maps.unstable()
    if unstable[0]:               # (no stationary response: no index, no gradient)
        raise UnstableVehicle(f"vehicle: model {ev.plan.vehicle!r} is "
                              f"{unstable_reason(worst[0])}")
    mats = ev.plan.matrices(x)
    dmats = ev.plan.derivatives()
    d = _stat_derivatives(ev, stats, mats, dmats)
    entries = _flatten(stats)
    partial = _complex_step(ev.indices, stats, entries)
    columns = []
    for kind, j in entries:
        if kind == "weighted_variance":
            columns.append(d[kind])
        elif kind == "body_frequency":
            columns.append(d[kind][j])
        else:
            columns.append(d[kind][:, j])
    J = np.stack(columns, axis=1)                                       # (P, E)
    values = {name: float(v[0]) for name, v in evaluate(ev.indices, stats).items()}
    gradient = {}
    for name in ev.indices:
        with np.errstate(invalid="ignore"):
            grad = J @ np.nan_to_num(partial[name], nan=0.0, posinf=0.0, neginf=0.0)
        used = partial[name] != 0
        if not np.isfinite(values[name]) or not np.all(np.isfinite(partial[name][used])):
            grad = np.full(J.shape[0], np.nan)
        gradient[name] = grad
    return IndexGradients(values, gradient, list(ev.plan.names))
