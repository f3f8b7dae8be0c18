"""Sweep baseline: batched numpy modal over designs x frequencies.

The model matrices of the full car are affine in its suspension parameters, so a
performance-minded engineer builds the whole design stack from the base model and one
perturbed model per parameter (checked exact on a design), then evaluates every design of a
chunk with batched ``eig``/``inv`` and batched complex GEMMs (pole–residue form), the
trapezoid weights' square roots folded into the road factor.
"""

from __future__ import annotations

import numpy as np

import randvib as rv
from baselines.common import RIDE_OUTPUTS, SEAT, output_maps
from randvib.ride import weighting_squared


def _flat(car):
    return [np.asarray(m, dtype=float) for m in (car.M, car.C, car.K, car.Kf, car.Cf,
                                                  *output_maps(car))]


def affine_plan(names):
    """The full car's matrices at its defaults and their slopes in each parameter (one
    perturbed build per parameter: the matrices are affine in the suspension constants)."""
    base = rv.vehicles.full_car()
    X0 = _flat(base)
    p0 = np.array([base.parameters[k] for k in names])
    slopes = []
    for k, name in enumerate(names):
        Xk = _flat(base.replace(**{name: 2.0 * p0[k]}))
        slopes.append([(b - a) / p0[k] for a, b in zip(X0, Xk, strict=True)])
    return p0, X0, slopes


def check_plan(plan, names, design: np.ndarray) -> None:
    """The affine stack equals the model the library builds at ``design``."""
    check = _flat(rv.vehicles.full_car(**dict(zip(names, design, strict=True))))
    for a, b in zip(check, (m[0] for m in affine_stack(plan, design[None])), strict=True):
        assert np.allclose(a, b, rtol=1e-12, atol=1e-12 * max(np.abs(a).max(), 1.0))


def affine_stack(plan, designs: np.ndarray):
    """``[M, C, K, Kf, Cf, Dq, Dv, Da, Ex, Ev]`` stacks (B, ...) at the parameter values
    ``designs`` (B, n_parameters)."""
    p0, X0, slopes = plan
    d = designs - p0
    return [X0[i][None] + np.tensordot(d, np.stack([s[i] for s in slopes]), axes=1)
            for i in range(len(X0))]


def numpy_batched_sweep(names, designs: np.ndarray, f, L, chunk: int = 64) -> np.ndarray:
    """``(B, 13)``: the 12 ride-output variances and the Wk-weighted seat variance of every
    design (road factor ``L`` (N, T, nf)).

    Per chunk: batched ``eig`` of the state matrices; the modal inputs of all designs by one
    complex GEMM each for ``Kf`` and ``Cf`` (designs stacked on the rows); one reciprocal per
    pole and frequency; the outputs ``Y = C_q z + s C_a z + (Ex + s Ev) L`` by one batched
    complex GEMM of ``[C_q; C_a]`` and one stacked GEMM for the direct terms; the variances as
    sums of squares of the float view.
    """
    sw = np.sqrt(np.diff(f, prepend=f[0]) / 2 + np.diff(f, append=f[-1]) / 2)
    N, T, nf = L.shape
    s = 2j * np.pi * f
    Lw = (L * sw).reshape(N, T * nf)
    sLw = (L * (sw * s)).reshape(N, T * nf)
    wk2 = np.repeat(np.tile(weighting_squared("Wk", f), T), 2)      # on the float view
    p = len(RIDE_OUTPUTS)
    out = np.empty((len(designs), p + 1))
    plan = affine_plan(names)
    check_plan(plan, names, designs[-1])
    for start in range(0, len(designs), chunk):
        M, C, K, Kf, Cf, Dq, Dv, Da, Ex, Ev = affine_stack(plan, designs[start:start + chunk])
        B, n = M.shape[:2]
        Minv = np.linalg.inv(M)
        A = np.zeros((B, 2 * n, 2 * n))
        A[:, :n, n:] = np.eye(n)
        A[:, n:, :n] = -Minv @ K
        A[:, n:, n:] = -Minv @ C
        lam, V = np.linalg.eig(A)
        W = np.linalg.inv(V)[:, :, n:] @ Minv.astype(complex)           # (B, 2n, n)
        z = ((W @ Kf).reshape(B * 2 * n, N) @ Lw
             + (W @ Cf).reshape(B * 2 * n, N) @ sLw).reshape(B, 2 * n, T, nf)
        z *= (1.0 / (s[None, None, :] - lam[:, :, None]))[:, :, None, :]
        z = z.reshape(B, 2 * n, T * nf)
        Vb = V[:, n:]
        Cqa = np.concatenate([Dq @ V[:, :n] + Dv @ Vb, Da @ Vb], axis=1)   # (B, 2p, 2n)
        Yqa = Cqa @ z                                                       # (B, 2p, T nf)
        Y = (Ex.astype(complex).reshape(B * p, N) @ Lw
             + Ev.astype(complex).reshape(B * p, N) @ sLw).reshape(B, p, T, nf)
        Y += Yqa[:, :p].reshape(B, p, T, nf)
        Y += Yqa[:, p:].reshape(B, p, T, nf) * s
        Yf = Y.reshape(B, p, T * nf).view(float)
        out[start:start + B, :p] = np.vecdot(Yf, Yf)
        out[start:start + B, p] = Yf[:, SEAT] ** 2 @ wk2
    return out
