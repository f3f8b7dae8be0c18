"""Newmark-beta integration of ``M u'' + C u' + K u = p(t)`` with constant matrices.

The scheme (Newmark 1959; Chopra, *Dynamics of Structures*, §5.4): with
``K_hat = K + gamma/(beta dt) C + 1/(beta dt²) M`` factorised once,

    u_{i+1} = K_hat^-1 [p_{i+1} + M (u_i/(beta dt²) + v_i/(beta dt) + (1/(2 beta) - 1) a_i)
                         + C (gamma u_i/(beta dt) + (gamma/beta - 1) v_i
                              + dt (gamma/(2 beta) - 1) a_i)],
    a_{i+1} = (u_{i+1} - u_i)/(beta dt²) - v_i/(beta dt) - (1/(2 beta) - 1) a_i,
    v_{i+1} = v_i + dt ((1 - gamma) a_i + gamma a_{i+1}).

Average acceleration (``gamma = 1/2, beta = 1/4``, the default) is unconditionally stable and
conserves amplitude; linear acceleration (``gamma = 1/2, beta = 1/6``) is stable for
``dt/T <= sqrt(3)/pi``.

Because equilibrium holds at every step (``M a_i = p_i - C v_i - K u_i``), the scheme is a
linear recurrence ``x_{i+1} = A x_i + B1 p_{i+1} + B0 p_i`` in ``x = [u, v]``. Two
implementations are kept: a plain allocation-free loop (the reference) and a fast path that
diagonalises ``A`` once and runs each of its 2n modal first-order recursions through
``scipy.signal.lfilter`` (compiled), in blocks of bounded memory. They agree to round-off.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from scipy import signal

from .._validate import check_finite_array, check_positive, check_square_symmetric
from ..warnings import NumericalStabilityWarning, warn

__all__ = ["NewmarkResult", "newmark", "newmark_recurrence"]

SCHEMES = {"average": (0.5, 0.25), "linear": (0.5, 1.0 / 6.0)}


@dataclass
class NewmarkResult:
    """Displacements, velocities and accelerations, each (nt, n), at times ``t`` [s]."""

    t: np.ndarray
    u: np.ndarray
    v: np.ndarray
    a: np.ndarray


@dataclass(frozen=True)
class Recurrence:
    """``x_{i+1} = A x_i + B1 p_{i+1} + B0 p_i`` with ``x = [u, v]`` and ``a`` recovered from
    equilibrium ``a = Minv (p - C v - K u)``."""

    A: np.ndarray
    B1: np.ndarray
    B0: np.ndarray
    Minv: np.ndarray


def newmark_recurrence(M, C, K, dt: float, beta: float = 0.25, gamma: float = 0.5) -> Recurrence:
    """The Newmark step as a linear recurrence in ``[u, v]`` (see module docstring)."""
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    b, g = beta, gamma
    Khat = K + g / (b * dt) * C + M / (b * dt ** 2)
    Kinv = np.linalg.inv(Khat)  # factorised once; n is small for vehicle models
    # u_{i+1} = Kinv p_{i+1} + Ru u_i + Rv v_i + Ra a_i
    Ru = Kinv @ (M / (b * dt ** 2) + g / (b * dt) * C)
    Rv = Kinv @ (M / (b * dt) + (g / b - 1.0) * C)
    Ra = Kinv @ (M * (1.0 / (2 * b) - 1.0) + C * dt * (g / (2 * b) - 1.0))
    # a_i = Minv (p_i - C v_i - K u_i)
    Au = Ru - Ra @ Minv @ K
    Av = Rv - Ra @ Minv @ C
    P1u, P0u = Kinv, Ra @ Minv
    # a_{i+1} = (u_{i+1} - u_i)/(b dt²) - v_i/(b dt) - (1/(2b) - 1) a_i
    # v_{i+1} = v_i + dt((1-g) a_i + g a_{i+1})
    c1 = g / (b * dt)
    I = np.eye(n)  # noqa: E741
    # v_{i+1} = v_i + dt(1-g) a_i + dt g [ (u_{i+1}-u_i)/(b dt²) - v_i/(b dt) - (1/(2b)-1) a_i ]
    #         = c1 (u_{i+1} - u_i) + (1 - g/b) v_i + dt (1 - g/(2b)) a_i
    ka = dt * (1.0 - g / (2 * b))
    Vu = c1 * (Au - I) - ka * (Minv @ K)
    Vv = c1 * Av + (1.0 - g / b) * I - ka * (Minv @ C)
    V1 = c1 * P1u
    V0 = c1 * P0u + ka * Minv
    A = np.block([[Au, Av], [Vu, Vv]])
    B1 = np.vstack([P1u, V1])
    B0 = np.vstack([P0u, V0])
    return Recurrence(A, B1, B0, Minv)


def _loop(rec: Recurrence, p: np.ndarray, x0: np.ndarray) -> np.ndarray:
    """Reference: the recurrence stepped in Python, allocation-free inside the loop."""
    nt = p.shape[0]
    m = rec.A.shape[0]
    x = np.empty((nt, m))
    x[0] = x0
    buf = np.empty(m)
    buf2 = np.empty(m)
    A, B1, B0 = rec.A, rec.B1, rec.B0
    for i in range(nt - 1):
        np.dot(A, x[i], out=buf)
        np.dot(B1, p[i + 1], out=buf2)
        buf += buf2
        np.dot(B0, p[i], out=buf2)
        np.add(buf, buf2, out=x[i + 1])
    return x


def _filtered(rec: Recurrence, p: np.ndarray, x0: np.ndarray, block: int = 262144):
    """Fast path: modal decomposition of A, one compiled first-order filter per mode.

    ``A = V diag(lam) V^-1``; the modal coordinates ``w = V^-1 x`` obey
    ``w_{i+1} = lam w_i + r_{i+1}``. A is real, so only one eigenvalue of each complex-conjugate
    pair is filtered and ``x = sum_real V w + 2 Re(sum_pairs V w)``. Returns None when V is
    ill-conditioned (a nearly defective A), for the caller to fall back to the loop.
    """
    lam, V = np.linalg.eig(rec.A)
    if np.linalg.cond(V) > 1e8:
        return None
    Vinv = np.linalg.inv(V)
    tol = 1e-12 * max(1.0, float(np.abs(lam).max()))
    real = np.abs(lam.imag) <= tol
    keep = np.flatnonzero(real | (lam.imag > tol))
    weight = np.where(real[keep], 1.0, 2.0)
    lam_k, V_k = lam[keep], V[:, keep] * weight
    G1, G0 = Vinv[keep] @ rec.B1, Vinv[keep] @ rec.B0
    G1r, G1i, G0r, G0i = G1.real.T.copy(), G1.imag.T.copy(), G0.real.T.copy(), G0.imag.T.copy()
    Vr, Vi = V_k.real.T.copy(), V_k.imag.T.copy()
    nt, m = p.shape[0], rec.A.shape[0]
    out = np.empty((nt, m))
    out[0] = x0
    cur = (Vinv[keep] @ x0.astype(complex))
    start = 1
    while start < nt:
        stop = min(start + block, nt)
        pa, pb = p[start:stop], p[start - 1:stop - 1]
        r = (pa @ G1r + pb @ G0r) + 1j * (pa @ G1i + pb @ G0i)          # (len, modes)
        rt = np.ascontiguousarray(r.T)
        wb = np.empty_like(rt)
        for k in range(lam_k.size):
            wb[k], _ = signal.lfilter([1.0], [1.0, -lam_k[k]], rt[k],
                                      zi=np.array([lam_k[k] * cur[k]]))
        cur = wb[:, -1].copy()
        out[start:stop] = wb.real.T @ Vr - wb.imag.T @ Vi
        start = stop
    return out


def _check_stability(M, K, dt, beta, gamma) -> None:
    """Warn when a conditionally stable scheme (2 beta < gamma) exceeds its undamped limit
    ``w dt <= 1 / sqrt(gamma/2 - beta)`` for the highest natural frequency."""
    if gamma < 0.5:
        warn(f"gamma: {gamma} < 1/2 makes Newmark's method unstable (negative "
                      "numerical damping)", NumericalStabilityWarning)
        return
    if 2 * beta >= gamma:
        return
    w_max = float(np.sqrt(np.abs(sla.eigh(K, M, eigvals_only=True)).max()))
    limit = 1.0 / np.sqrt(gamma / 2.0 - beta)
    if w_max * dt > limit:
        warn(
            f"dt: {dt:.4g} s exceeds the stability limit of this Newmark scheme (beta={beta:.4g}, "
            f"gamma={gamma:.4g}) for the {w_max / (2 * np.pi):.4g} Hz mode: dt/T = "
            f"{w_max * dt / (2 * np.pi):.4g} > {limit / (2 * np.pi):.4g}; the response will grow "
            "without bound", NumericalStabilityWarning)


def newmark(M, C, K, load, dt: float, *, beta: float | None = None, gamma: float | None = None,
            scheme: str = "average", u0=None, v0=None, method: str = "auto") -> NewmarkResult:
    """Integrate ``M u'' + C u' + K u = p(t)`` with the Newmark-beta method.

    Parameters
    ----------
    M, C, K : array_like (n, n)
        Mass [kg], damping [N s/m] and stiffness [N/m] matrices (symmetric).
    load : array_like (nt, n)
        Load ``p`` [N] at the times ``t_i = i dt``, ``i = 0 .. nt-1``.
    dt : float
        Time step [s] (> 0).
    beta, gamma : float, optional
        Newmark parameters; default from ``scheme``.
    scheme : {"average", "linear"}
        Average acceleration (gamma 1/2, beta 1/4, default) or linear acceleration
        (gamma 1/2, beta 1/6).
    u0, v0 : array_like (n,), optional
        Initial displacement and velocity (default zero); the initial acceleration follows
        from equilibrium.
    method : {"auto", "filter", "loop"}
        ``"filter"``: modal recursion through ``scipy.signal.lfilter`` (fast, default via
        ``"auto"``); ``"loop"``: the plain reference loop.

    Returns
    -------
    NewmarkResult

    Examples
    --------
    Free vibration of an undamped 1-DOF oscillator (T = 1 s) keeps its amplitude:

    >>> import numpy as np
    >>> k, m = 4 * np.pi ** 2, 1.0
    >>> res = newmark([[m]], [[0.0]], [[k]], np.zeros((2001, 1)), 0.01, u0=[1.0])
    >>> round(float(np.abs(res.u).max()), 6)
    1.0
    """
    Mm = check_square_symmetric("M", M)
    n = Mm.shape[0]
    Cm = check_square_symmetric("C", C)
    Km = check_square_symmetric("K", K)
    for name, mat in (("C", Cm), ("K", Km)):
        if mat.shape != (n, n):
            raise ValueError(f"{name}: expected shape ({n}, {n}), got {mat.shape}")
    dt = check_positive("dt", dt)
    p = check_finite_array("load", load)
    if p.ndim == 1 and n == 1:
        p = p[:, None]
    if p.ndim != 2 or p.shape[1] != n:
        raise ValueError(f"load: expected shape (nt, {n}), got {p.shape}")
    if p.shape[0] < 1:
        raise ValueError("load: needs at least one time step")
    if scheme not in SCHEMES:
        raise ValueError(f"scheme: must be 'average' or 'linear', got {scheme!r}")
    g0, b0 = SCHEMES[scheme]
    gamma = g0 if gamma is None else float(gamma)
    beta = b0 if beta is None else check_positive("beta", beta)
    if method not in ("auto", "filter", "loop"):
        raise ValueError(f"method: must be 'auto', 'filter' or 'loop', got {method!r}")
    u0 = np.zeros(n) if u0 is None else check_finite_array("u0", u0).reshape(n)
    v0 = np.zeros(n) if v0 is None else check_finite_array("v0", v0).reshape(n)
    _check_stability(Mm, Km, dt, beta, gamma)
    rec = newmark_recurrence(Mm, Cm, Km, dt, beta, gamma)
    x0 = np.concatenate([u0, v0])
    x = None
    if method in ("auto", "filter"):
        x = _filtered(rec, p, x0)
    if x is None:
        x = _loop(rec, p, x0)
    u, v = x[:, :n], x[:, n:]
    a = (p - v @ Cm.T - u @ Km.T) @ rec.Minv.T
    return NewmarkResult(np.arange(p.shape[0]) * dt, u, v, a)
