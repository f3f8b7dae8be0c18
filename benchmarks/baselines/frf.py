"""FRF-pipeline baselines: ride-output variances of one design on one road.

Each function takes the model, the grid ``f`` [Hz] and the road factor ``L`` (N, T, nf) and
returns ``stats_from_psd`` (the 12 output variances and the Wk-weighted seat variance); all
of them include their own eigen- or LU-decomposition.
"""

from __future__ import annotations

import numpy as np

from baselines.common import RIDE_OUTPUTS, output_maps, stats_from_psd


def psd(Y: np.ndarray) -> np.ndarray:
    """``sum_t |Y_pt|²`` (p, nf) from Y (p, T, nf)."""
    return np.einsum("ptf,ptf->pf", Y.real, Y.real) + np.einsum("ptf,ptf->pf", Y.imag, Y.imag)


def batched_solve(car, f, L):
    """One stacked ``np.linalg.solve`` of ``[K - w² M + i w C] H = (Kf + i w Cf) L``."""
    Dq, Dv, Da, Ex, Ev = output_maps(car)
    s = 2j * np.pi * f
    A = car.K[None] + s[:, None, None] * car.C[None] + (s * s)[:, None, None] * car.M[None]
    rhs = np.einsum("jk,ktf->fjt", car.Kf, L) + s[:, None, None] * np.einsum(
        "jk,ktf->fjt", car.Cf, L)                                      # (nf, n, T)
    q = np.linalg.solve(A, rhs)                                        # (nf, n, T)
    sq = s[:, None, None] * q
    Y = (Dq @ q + Dv @ sq + Da @ (s[:, None, None] * sq)
         + np.einsum("pk,ktf->fpt", Ex, L) + s[:, None, None] * np.einsum("pk,ktf->fpt", Ev, L))
    return stats_from_psd(f, psd(np.transpose(Y, (1, 2, 0))))


def numpy_modal(car, f, L):
    """Complex pole–residue form over all frequencies: ``A = V diag(lam) V^-1`` of the state
    matrix, modal inputs ``V^-1 B(s) L``, outputs by two complex GEMMs."""
    M, C, K, Kf, Cf = car.M, car.C, car.K, car.Kf, car.Cf
    Dq, Dv, Da, Ex, Ev = output_maps(car)
    n, (N, T, nf) = M.shape[0], L.shape
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
    lam, V = np.linalg.eig(A)
    W = np.linalg.inv(V)[:, n:] @ Minv                                  # (2n, n)
    s = 2j * np.pi * f
    Lf = L.reshape(N, T * nf)
    sL = (L * s).reshape(N, T * nf)
    z = ((W @ Kf) @ Lf + (W @ Cf) @ sL).reshape(2 * n, T, nf) / (s - lam[:, None, None])
    z = z.reshape(2 * n, T * nf)
    Vb = V[n:]
    # q = V_top z, q' = V_bot z, q'' = s q' = V_bot (s z)
    Y = (Dq @ V[:n] + Dv @ Vb) @ z + (Da @ Vb) @ (z.reshape(2 * n, T, nf) * s).reshape(
        2 * n, T * nf) + Ex @ Lf + Ev @ sL
    return stats_from_psd(f, psd(Y.reshape(len(RIDE_OUTPUTS), T, nf)))


def control_statespace(car):
    """The python-control model (made once, outside the timed region: a user builds it once)."""
    return car.to_statespace(RIDE_OUTPUTS)


def control_mimo(sys, f, L):
    """python-control used well: one MIMO ``frequency_response`` (slycot's ``tb05ad`` when
    installed) of the model driven by road velocities, ``H = i w H_ss``, then the spectra."""
    w = 2 * np.pi * f
    resp = sys.frequency_response(w)
    H = np.asarray(resp.complex) * (1j * w)                            # (p, N, nf)
    Y = np.einsum("pjf,jtf->ptf", H, L)
    return stats_from_psd(f, psd(Y))
