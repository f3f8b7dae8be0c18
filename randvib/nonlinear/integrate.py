"""Newmark average-acceleration integration with Newton iterations for nonlinear elements.

Solves ``M q'' + C q' + K q + sum_e r_e F_e(d_e, d_e') = p(t)`` with ``d_e = r_e q + s_e(t)``
(``s_e`` the road part of an element's coordinate) for a batch of independent realizations at
once. The trapezoidal rule (beta = 1/4, gamma = 1/2) is unconditionally stable for the linear
part and second-order accurate; each step solves the nonlinear equilibrium by Newton's method
with the elements' tangents. References: Newmark (1959) [newmark1959].
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .._validate import check_finite_array, check_positive
from .elements import NonlinearElement

__all__ = ["NewtonNewmarkResult", "newmark_newton"]

_BETA, _GAMMA = 0.25, 0.5


@dataclass(frozen=True)
class NewtonNewmarkResult:
    """Displacements, velocities, accelerations, each (R, nt, n), and element forces
    (R, nt, n_elements) [N]; ``newton_iterations`` is the largest count any step took.

    Parameters
    ----------
    u, v, a : numpy.ndarray
        Displacements [m], velocities [m/s], accelerations [m/s²], each (R, nt, n).
    forces : numpy.ndarray
        Element forces [N], (R, nt, n_elements).
    newton_iterations : int
        Largest number of Newton iterations of any step.

    Examples
    --------
    See :func:`newmark_newton`.

    >>> import numpy as np
    >>> r = NewtonNewmarkResult(np.zeros((1, 2, 1)), np.zeros((1, 2, 1)), np.zeros((1, 2, 1)),
    ...                         np.zeros((1, 2, 0)), 1)
    >>> r.u.shape, r.newton_iterations
    ((1, 2, 1), 1)
    """

    u: np.ndarray
    v: np.ndarray
    a: np.ndarray
    forces: np.ndarray
    newton_iterations: int


def _element_terms(laws, R_rows, d, d_rate):
    """Forces (R, E), stiffness and damping tangents (R, E) of every element."""
    F = np.empty_like(d)
    kt = np.empty_like(d)
    ct = np.empty_like(d)
    for j, law in enumerate(laws):
        F[:, j] = law.force(d[:, j], d_rate[:, j])
        kt[:, j], ct[:, j] = law.tangent(d[:, j], d_rate[:, j])
    return F, kt, ct


def newmark_newton(M, C, K, load, dt: float, rows, laws: Sequence[NonlinearElement], *,
                   offsets=None, offset_rates=None, tol: float = 1e-10,
                   max_newton: int = 30) -> NewtonNewmarkResult:
    """Integrate a nonlinear structural system from rest.

    Parameters
    ----------
    M, C, K : ndarray (n, n)
        Mass [kg], damping [N s/m], stiffness [N/m] of the linear part.
    load : ndarray (R, nt, n)
        Generalised forces [N] at ``t_i = i dt`` for ``R`` realizations.
    dt : float
        Step [s].
    rows : ndarray (E, n)
        ``r_e``: each element's coordinate ``d_e = r_e q + s_e``.
    laws : sequence of NonlinearElement
        One per row.
    offsets, offset_rates : ndarray (R, nt, E), optional
        ``s_e(t)`` [m] and ``s_e'(t)`` [m/s] (road parts of the coordinates; default 0).
    tol : float
        Newton stops when the residual's norm is below ``tol`` times the sum of the norms of
        the equation's terms (inertia, damping, stiffness, element and load forces).
    max_newton : int
        Newton iterations allowed per step before a ``RuntimeError``.

    Returns
    -------
    NewtonNewmarkResult

    Examples
    --------
    A linear element behaves like the spring it is (one mass, 1 N/m via an element):

    >>> import numpy as np
    >>> from randvib.nonlinear import CubicSpring
    >>> res = newmark_newton(np.eye(1), np.zeros((1, 1)), np.eye(1), np.zeros((1, 3, 1)),
    ...                      0.1, np.ones((1, 1)), [CubicSpring(0.0)])
    >>> res.u.shape
    (1, 3, 1)
    """
    M, C, K = (check_finite_array(name, a, ndim=2) for name, a in (("M", M), ("C", C),
                                                                    ("K", K)))
    dt = check_positive("dt", dt)
    load = check_finite_array("load", load, ndim=3)
    R, nt, n = load.shape
    rows = np.asarray(rows, dtype=float).reshape(len(laws), n)
    E = rows.shape[0]
    s = np.zeros((R, nt, E)) if offsets is None else np.asarray(offsets, dtype=float)
    sd = np.zeros((R, nt, E)) if offset_rates is None else np.asarray(offset_rates, dtype=float)
    m0, c0 = 1.0 / (_BETA * dt * dt), _GAMMA / (_BETA * dt)
    u = np.zeros((R, nt, n))
    v = np.zeros((R, nt, n))
    a = np.zeros((R, nt, n))
    forces = np.zeros((R, nt, E))
    F, _, _ = _element_terms(laws, rows, s[:, 0], sd[:, 0])
    forces[:, 0] = F
    a[:, 0] = np.linalg.solve(M, (load[:, 0] - F @ rows).T).T
    J_lin = K + c0 * C + m0 * M
    worst = 0
    for i in range(nt - 1):
        un, vn, an = u[:, i], v[:, i], a[:, i]
        # predictor: the linear step's history terms
        hist_a = -m0 * un - vn / (_BETA * dt) - (0.5 / _BETA - 1.0) * an
        hist_v = -c0 * un + (1.0 - _GAMMA / _BETA) * vn + dt * (1.0 - 0.5 * _GAMMA / _BETA) * an
        q = un + dt * vn + 0.5 * dt * dt * an
        p = load[:, i + 1]
        for it in range(1, max_newton + 1):  # noqa: B007 (it is read after the loop)
            qd = c0 * q + hist_v
            qdd = m0 * q + hist_a
            d = q @ rows.T + s[:, i + 1]
            dd = qd @ rows.T + sd[:, i + 1]
            F, kt, ct = _element_terms(laws, rows, d, dd)
            terms = (qdd @ M.T, qd @ C.T, q @ K.T, F @ rows, -p)
            res = sum(terms)
            scale = sum(np.linalg.norm(x, axis=1) for x in terms) + 1e-300
            if np.all(np.linalg.norm(res, axis=1) <= tol * scale):
                break
            J = J_lin + np.einsum("re,ei,ej->rij", kt + c0 * ct, rows, rows)
            q = q - np.linalg.solve(J, res[..., None])[..., 0]
        else:
            raise RuntimeError(f"newmark_newton: Newton did not converge within {max_newton} "
                               f"iterations at step {i + 1} (t = {(i + 1) * dt:.4g} s); use a "
                               "smaller dt")
        worst = max(worst, it)
        u[:, i + 1], v[:, i + 1], a[:, i + 1] = q, c0 * q + hist_v, m0 * q + hist_a
        forces[:, i + 1] = F
    return NewtonNewmarkResult(u, v, a, forces, worst)
