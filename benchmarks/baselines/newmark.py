"""Newmark-beta baselines: a Numba-compiled textbook loop and ``scipy.signal.dlsim``.

Both integrate ``M u'' + C u' + K u = p(t)`` with average acceleration (gamma 1/2, beta 1/4)
from rest, as in Chopra, *Dynamics of Structures*, Table 5.4.2, and return ``u, v, a``
(nt, n) each.
"""

from __future__ import annotations

import numpy as np
from numba import njit
from scipy import signal


def textbook_matrices(M, C, K, dt, beta=0.25, gamma=0.5):
    """``Khat^-1`` and the three matrices of the effective load (Chopra Table 5.4.2)."""
    a1 = M / (beta * dt ** 2) + gamma / (beta * dt) * C
    a2 = M / (beta * dt) + (gamma / beta - 1.0) * C
    a3 = (1.0 / (2.0 * beta) - 1.0) * M + dt * (gamma / (2.0 * beta) - 1.0) * C
    return np.linalg.inv(K + a1), a1, a2, a3


@njit(cache=True, fastmath=False)
def _newmark_loop(Kinv, a1, a2, a3, Minv, C, K, p, dt, beta, gamma):
    nt, n = p.shape
    u = np.zeros((nt, n))
    v = np.zeros((nt, n))
    a = np.zeros((nt, n))
    for j in range(n):                       # a0 = M^-1 (p0 - C v0 - K u0), from rest
        acc = 0.0
        for k in range(n):
            acc += Minv[j, k] * p[0, k]
        a[0, j] = acc
    rhs = np.empty(n)
    c_u, c_v, c_a = gamma / (beta * dt), 1.0 - gamma / beta, dt * (1.0 - gamma / (2 * beta))
    m_u, m_v, m_a = 1.0 / (beta * dt ** 2), 1.0 / (beta * dt), 1.0 / (2 * beta) - 1.0
    for i in range(nt - 1):
        for j in range(n):
            acc = p[i + 1, j]
            for k in range(n):
                acc += a1[j, k] * u[i, k] + a2[j, k] * v[i, k] + a3[j, k] * a[i, k]
            rhs[j] = acc
        for j in range(n):
            acc = 0.0
            for k in range(n):
                acc += Kinv[j, k] * rhs[k]
            u[i + 1, j] = acc
        for j in range(n):
            du = u[i + 1, j] - u[i, j]
            v[i + 1, j] = c_u * du + c_v * v[i, j] + c_a * a[i, j]
            a[i + 1, j] = m_u * du - m_v * v[i, j] - m_a * a[i, j]
    return u, v, a


def numba_newmark(M, C, K, p, dt, beta=0.25, gamma=0.5):
    """Textbook Newmark, compiled by Numba (call once before timing: the first call
    compiles)."""
    Kinv, a1, a2, a3 = textbook_matrices(M, C, K, dt, beta, gamma)
    return _newmark_loop(Kinv, a1, a2, a3, np.linalg.inv(M), C, K, np.ascontiguousarray(p),
                         float(dt), float(beta), float(gamma))


def dlsim_system(M, C, K, dt, beta=0.25, gamma=0.5):
    """The textbook step as a discrete state-space system in ``x = [u, v, a]`` driven by
    ``p_{i+1}`` (precomputed once): ``x_{i+1} = A x_i + B p_{i+1}``, outputs ``x``."""
    n = M.shape[0]
    Kinv, a1, a2, a3 = textbook_matrices(M, C, K, dt, beta, gamma)
    Au = Kinv @ np.hstack([a1, a2, a3])                       # u_{i+1} = Au x_i + Kinv p
    I = np.eye(n)  # noqa: E741
    m_u, m_v, m_a = 1.0 / (beta * dt ** 2), 1.0 / (beta * dt), 1.0 / (2 * beta) - 1.0
    c_u, c_v, c_a = gamma / (beta * dt), 1.0 - gamma / beta, dt * (1.0 - gamma / (2 * beta))
    minus_u = np.hstack([I, 0 * I, 0 * I])
    Av = c_u * (Au - minus_u) + np.hstack([0 * I, c_v * I, c_a * I])
    Aa = m_u * (Au - minus_u) - np.hstack([0 * I, m_v * I, m_a * I])
    A = np.vstack([Au, Av, Aa])
    B = np.vstack([Kinv, c_u * Kinv, m_u * Kinv])
    return signal.dlti(A, B, np.eye(3 * n), np.zeros((3 * n, n)), dt=dt)


def dlsim_newmark(system, M, p):
    """``scipy.signal.dlsim`` of :func:`dlsim_system` from rest (``a0 = M^-1 p0``)."""
    n = M.shape[0]
    x0 = np.concatenate([np.zeros(2 * n), np.linalg.solve(M, p[0])])
    # dlsim's input at step i drives x_{i+1}: feed p_{i+1}
    u_in = np.vstack([p[1:], p[-1:]])
    _, y, _ = signal.dlsim(system, u_in, x0=x0)
    return y[:, :n], y[:, n:2 * n], y[:, 2 * n:]
