"""A linear recurrence ``x_{i+1} = A x_i + B1 p_{i+1} + B0 p_i`` run as real modal sections.

The fast path of :func:`randvib.timedomain.newmark`. With ``A = V diag(lam) V^-1`` the modal
coordinates ``w = V^-1 x`` obey ``w_{i+1} = lam w_i + r_{i+1}``. For a complex pair
``lam, conj(lam)`` (A is real) only ``lam`` is kept, and

    w = r / (1 - lam z^-1) = (1 - conj(lam) z^-1) q,      q = r / D(z),
    D(z) = 1 - 2 Re(lam) z^-1 + |lam|² z^-2,

so the real and imaginary parts of the modal input ``r`` are filtered by one real all-pole
second-order section (``scipy.signal.lfilter``, one compiled call for both channels of a
mode), and ``x = sum_real V w + 2 Re(sum_pairs V w)`` is a real linear map of ``q_i`` and
``q_{i-1}``: one real GEMM per output block. A real eigenvalue is a first-order section.
The initial state enters as the input at step 0 (``w_0 = V^-1 x_0``, zero state before it).
Time runs in blocks of bounded memory, the filter states carried across blocks.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import signal

__all__ = ["ModalSections", "modal_sections", "run_sections"]

_COND_MAX = 1e8


@dataclass(frozen=True)
class ModalSections:
    """The real modal sections of a recurrence (see the module docstring).

    Attributes
    ----------
    denominators : list of ndarray
        ``[1, a1, a2]`` of each complex pair, ``[1, -lam]`` of each real eigenvalue.
    rows : list of slice
        The channels (rows of the modal input) of each section: two for a pair, one for a
        real eigenvalue.
    G1, G0 : ndarray (channels, n_in)
        Real modal input maps of ``p_{i+1}`` and ``p_i``.
    W0 : ndarray (channels, m)
        Real modal coordinates of the initial state (``V^-1 x_0`` as real channels).
    C_now, C_prev : ndarray (channels, m)
        Output maps of ``q_i`` and ``q_{i-1}``.
    """

    denominators: list
    rows: list
    G1: np.ndarray
    G0: np.ndarray
    W0: np.ndarray
    C_now: np.ndarray
    C_prev: np.ndarray


def modal_sections(A, B1, B0, eig=None) -> ModalSections | None:
    """The real modal sections of ``x_{i+1} = A x_i + B1 p_{i+1} + B0 p_i``; None when the
    eigenvectors of ``A`` are ill-conditioned (nearly defective: use a step-by-step loop).
    ``eig``: ``np.linalg.eig(A)`` if the caller has made it already."""
    lam, V = np.linalg.eig(A) if eig is None else eig
    if not np.isfinite(lam).all() or np.linalg.cond(V) > _COND_MAX:
        return None
    Vinv = np.linalg.inv(V)
    tol = 1e-12 * max(1.0, float(np.abs(lam).max()))
    real = np.abs(lam.imag) <= tol
    dens: list[np.ndarray] = []
    rows: list[slice] = []
    gin: list[np.ndarray] = []
    now: list[np.ndarray] = []
    prev: list[np.ndarray] = []
    m = A.shape[0]
    for k in np.flatnonzero(real | (lam.imag > tol)):
        g = Vinv[k]                                 # (m,) complex: w_k = g x
        v = V[:, k]
        start = len(gin)
        if real[k]:
            dens.append(np.array([1.0, -lam[k].real]))
            gin.append(g.real)
            now.append(v.real)
            prev.append(np.zeros(m))
        else:
            lk = lam[k]
            dens.append(np.array([1.0, -2.0 * lk.real, abs(lk) ** 2]))
            gin.extend([g.real, g.imag])
            vl = v * np.conj(lk)
            # 2 Re(v (q - conj(lam) q_prev)) with q = q_re + i q_im
            now.extend([2.0 * v.real, -2.0 * v.imag])
            prev.extend([-2.0 * vl.real, 2.0 * vl.imag])
        rows.append(slice(start, len(gin)))
    Gx = np.array(gin)                              # (channels, m): real modal rows of V^-1
    if Gx.shape[0] != m:                            # pairs did not close up: not diagonalised
        return None
    return ModalSections(dens, rows, Gx @ B1, Gx @ B0, Gx, np.array(now), np.array(prev))


def run_sections(sec: ModalSections, p: np.ndarray, x0: np.ndarray, extra=None,
                 block: int = 65536) -> np.ndarray:
    """The states, transposed: ``X`` (m + e, nt) with ``X[:m, i] = x_i`` of the recurrence
    driven by ``p`` (nt, n_in) from ``x0``.

    ``extra = (E, F)`` appends ``e`` rows ``E x_i + F p_i`` (E (e, m), F (e, n_in)), folded
    into the same products (e.g. the accelerations of a Newmark recurrence).
    """
    nt = p.shape[0]
    ch, m = sec.C_now.shape
    Cn, Cp, F = sec.C_now.T, sec.C_prev.T, None                  # (m, ch)
    if extra is not None:
        E, F = extra
        Cn, Cp = np.vstack([Cn, E @ Cn]), np.vstack([Cp, E @ Cp])
    X = np.empty((Cn.shape[0], nt))
    states = [np.zeros((s.stop - s.start, len(d) - 1)) for s, d in zip(sec.rows,
                                                                        sec.denominators,
                                                                        strict=True)]
    q = np.zeros((ch, min(block, nt) + 1))        # column 0: the previous block's last q
    tmp = np.empty((Cn.shape[0], min(block, nt)))
    for start in range(0, nt, block):
        stop = min(start + block, nt)
        k = stop - start
        qb = q[:, 1:k + 1]
        # modal input r_i = G1 p_i + G0 p_{i-1} (i >= 1), r_0 = the initial state's
        np.matmul(sec.G1, p[start:stop].T, out=qb)
        if start == 0:
            qb[:, 0] = sec.W0 @ x0
            if k > 1:
                qb[:, 1:] += sec.G0 @ p[:k - 1].T
        else:
            qb += sec.G0 @ p[start - 1:stop - 1].T
        for s, d, z in zip(sec.rows, sec.denominators, states, strict=True):
            qb[s], z[...] = signal.lfilter([1.0], d, qb[s], axis=-1, zi=z)
        Xb = X[:, start:stop]
        np.matmul(Cn, qb, out=Xb)
        Xb += np.matmul(Cp, q[:, :k], out=tmp[:, :k])
        if F is not None:
            Xb[m:] += F @ p[start:stop].T
        q[:, 0] = qb[:, -1]
    return X
