"""Newmark-beta integration of ``M u'' + C u' + K u = p(t)``: one step, two drivers.

The scheme (Newmark 1959; Chopra, *Dynamics of Structures*, §5.4): with
``K_hat = K + gamma/(beta dt) C + 1/(beta dt²) M``,

    u_{i+1} = K_hat^-1 [p_{i+1} + M (u_i/(beta dt²) + v_i/(beta dt) + (1/(2 beta) - 1) a_i)
                         + C (gamma u_i/(beta dt) + (gamma/beta - 1) v_i
                              + dt (gamma/(2 beta) - 1) a_i)],
    a_{i+1} = (u_{i+1} - u_i)/(beta dt²) - v_i/(beta dt) - (1/(2 beta) - 1) a_i,
    v_{i+1} = v_i + dt ((1 - gamma) a_i + gamma a_{i+1}).

:class:`NewmarkConstants` holds the coefficients of this step for one ``dt``, ``beta``,
``gamma`` and is the only place they are written. Average acceleration (``gamma = 1/2,
beta = 1/4``, the default) is unconditionally stable and conserves amplitude; linear
acceleration (``gamma = 1/2, beta = 1/6``) is stable for ``dt/T <= sqrt(3)/pi``.

Constant matrices (:func:`newmark`): because equilibrium holds at every step
(``M a_i = p_i - C v_i - K u_i``), the scheme is a linear recurrence
``x_{i+1} = A x_i + B1 p_{i+1} + B0 p_i`` in ``x = [u, v]`` (:func:`newmark_recurrence`).
Two implementations are kept: a plain allocation-free loop (the reference) and a fast path
that takes the first of these whose precision holds for the matrices:

1. the modal blocked scan (:mod:`randvib.timedomain.scan`, records of at least
   :data:`SCAN_MIN_STEPS` steps, any size of model): in modal coordinates
   ``A = V diag(lam) V^-1``, blocks of steps as scaled cumulative sums, the loads in and
   ``u``, ``v`` and ``a`` out as real GEMMs, into arrays of their own; taken when the
   eigenvalues decay slowly enough over a block, ``|lam| <= 1``, ``V`` is well
   conditioned (not for defective modes) and ``dt`` is not far below the slowest period.
   With ``method="compiled"`` (Numba, the ``fast`` extra) the modal recursion itself runs
   as one compiled loop (:mod:`randvib.timedomain.compiled`) instead of the blocked
   cumulative sums;
2. blocks of steps (:mod:`randvib.timedomain.blocked`, up to :data:`MAX_DOF` DOFs): within a
   block the states are exact superpositions of the block's loads and its starting state,
   so all blocks at once are three real GEMMs, and the starting states follow a recurrence
   over blocks run the same way (no eigen-decomposition: defective modes are exact);
3. real modal second-order sections (:mod:`randvib.timedomain.sections`, larger models);
4. the loop, if those are ill-conditioned.

They agree to round-off.

Time-varying matrices (:func:`newmark_varying`, a vehicle coupled to a structure through
moving contact points): the step itself (:func:`newmark_step`), ``K_hat`` factorised afresh
at every step.

References
----------
N. M. Newmark (1959), "A method of computation for structural dynamics", Journal of the
Engineering Mechanics Division (ASCE) 85(3):67–94 [newmark1959].

A. K. Chopra, *Dynamics of Structures: Theory and Applications to Earthquake Engineering*,
Prentice Hall, §5.4.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from .._threads import hot_path
from .._validate import (
    check_finite_array,
    check_positive,
    check_positive_definite,
    check_square_symmetric,
    choice,
)
from ..warnings import NumericalStabilityWarning, warn
from .blocked import MAX_DOF, block_plan, run_blocked
from .compiled import INSTALL_HINT
from .compiled import available as compiled_available
from .scan import run_scan_split, scan_plan
from .sections import modal_sections, run_sections

__all__ = ["NewmarkConstants", "NewmarkResult", "equilibrium_acceleration", "newmark",
           "newmark_recurrence", "newmark_step", "newmark_varying"]

SCHEMES = {"average": (0.5, 0.25), "linear": (0.5, 1.0 / 6.0)}
#: Fewest steps for which a model of up to ``MAX_DOF`` DOFs runs as a modal scan (shorter
#: records by blocks of steps: measured faster below ~2e4 steps on the vehicle models).
SCAN_MIN_STEPS = 20_000


@dataclass
class NewmarkResult:
    """Displacements, velocities and accelerations, each (nt, n), at times ``t`` [s]
    (``a`` is None when :func:`newmark` was asked not to compute it). Other paths than the
    modal scan may return them as column views of one (nt, 2n) array (copy one to keep it
    contiguous).

    Attributes
    ----------
    t : numpy.ndarray
        Times ``i dt`` [s], (nt,).
    u : numpy.ndarray
        Displacements (nt, n) [m; rad for rotations].
    v : numpy.ndarray
        Velocities (nt, n) [m/s].
    a : numpy.ndarray or None
        Accelerations (nt, n) [m/s²], from equilibrium ``M a = p - C v - K u``.

    Examples
    --------
    Undamped free vibration: the accelerations satisfy ``m a = -k u`` at every step:

    >>> import numpy as np
    >>> k = 4 * np.pi ** 2                                  # m = 1 kg, T = 1 s
    >>> res = newmark([[1.0]], [[0.0]], [[k]], np.zeros((101, 1)), 0.01, u0=[0.02])
    >>> float(res.t[-1]), res.u.shape
    (1.0, (101, 1))
    >>> bool(np.allclose(res.a, -k * res.u, rtol=1e-12, atol=1e-15))
    True
    """

    t: np.ndarray
    u: np.ndarray
    v: np.ndarray
    a: np.ndarray | None


@dataclass(frozen=True)
class NewmarkConstants:
    """The coefficients of a Newmark step of ``dt`` [s] with parameters ``beta``, ``gamma``.

    With ``du = u_{i+1} - u_i`` the step reads (module docstring)::

        (K + c0 C + m0 M) u_{i+1} = p_{i+1} + M (m0 u_i + m1 v_i + m2 a_i)
                                            + C (c0 u_i + c1 v_i + c2 a_i),
        a_{i+1} = m0 du - m1 v_i - m2 a_i,      v_{i+1} = c0 du - c1 v_i - c2 a_i,

    with ``(m0, m1, m2) = (1/(beta dt²), 1/(beta dt), 1/(2 beta) - 1)`` and
    ``(c0, c1, c2) = (gamma/(beta dt), gamma/beta - 1, dt (gamma/(2 beta) - 1))``: the same
    six numbers build the effective load and advance the velocity and acceleration.

    Parameters
    ----------
    dt : float
        Time step [s], > 0 (use :meth:`of` for a checked construction).
    beta : float, default 0.25
        Newmark's ``beta`` [dimensionless].
    gamma : float, default 0.5
        Newmark's ``gamma`` [dimensionless].

    Examples
    --------
    Average acceleration with ``dt`` = 0.1 s: ``m0 = 1/(beta dt²) = 400`` 1/s²,
    ``m1 = 40`` 1/s, ``m2 = 1``; ``c0 = gamma/(beta dt) = 20`` 1/s, ``c1 = 1``, ``c2 = 0`` s:

    >>> k = NewmarkConstants(0.1)
    >>> [round(x, 9) for x in k.mass], k.damping
    ([400.0, 40.0, 1.0], (20.0, 1.0, 0.0))
    """

    dt: float
    beta: float = 0.25
    gamma: float = 0.5

    @classmethod
    def of(cls, dt: float, scheme: str = "average", beta: float | None = None,
           gamma: float | None = None) -> NewmarkConstants:
        """Validated constants: ``beta``, ``gamma`` default to those of ``scheme``
        (``"average"``: 1/4, 1/2; ``"linear"``: 1/6, 1/2).

        Parameters
        ----------
        dt : float
            Time step [s], > 0.
        scheme : {"average", "linear"}, default "average"
            Average or linear acceleration.
        beta, gamma : float, optional
            Override the scheme's ``beta`` (> 0) and ``gamma`` [dimensionless].

        Returns
        -------
        NewmarkConstants

        Raises
        ------
        ValueError
            For ``dt <= 0``, ``beta <= 0`` or an unknown ``scheme``.

        Examples
        --------
        >>> NewmarkConstants.of(0.01, "linear").beta == 1 / 6
        True
        >>> NewmarkConstants.of(0.01, "cubic")
        Traceback (most recent call last):
        ...
        ValueError: scheme: must be 'average' or 'linear', got 'cubic'
        """
        dt = check_positive("dt", dt)
        if scheme not in SCHEMES:
            raise ValueError(f"scheme: must be 'average' or 'linear', got {scheme!r}")
        g0, b0 = SCHEMES[scheme]
        gamma = g0 if gamma is None else float(gamma)
        beta = b0 if beta is None else check_positive("beta", beta)
        return cls(dt, beta, gamma)

    @property
    def mass(self) -> tuple[float, float, float]:
        """``(m0, m1, m2)`` multiplying ``M`` [1/s², 1/s, 1]."""
        b, dt = self.beta, self.dt
        return 1.0 / (b * dt ** 2), 1.0 / (b * dt), 1.0 / (2 * b) - 1.0

    @property
    def damping(self) -> tuple[float, float, float]:
        """``(c0, c1, c2)`` multiplying ``C`` [1/s, 1, s]."""
        b, g, dt = self.beta, self.gamma, self.dt
        return g / (b * dt), g / b - 1.0, dt * (g / (2 * b) - 1.0)

    def effective_stiffness(self, M, C, K) -> np.ndarray:
        """``K + c0 C + m0 M`` [N/m].

        Parameters
        ----------
        M, C, K : numpy.ndarray (n, n)
            Mass [kg], damping [N s/m] and stiffness [N/m] matrices.

        Returns
        -------
        numpy.ndarray
            The effective stiffness ``K_hat`` (n, n) [N/m].

        Examples
        --------
        An oscillator of natural period 1 s and 5 % damping (``m`` = 0.2533, ``k`` = 10,
        ``c = 2 zeta sqrt(k m)`` = 0.1592) with ``dt`` = 0.1 s:
        ``K_hat = 10 + 20 c + 400 m`` = 114.5:

        >>> import numpy as np
        >>> m, k = 0.2533, 10.0
        >>> c = 2 * 0.05 * np.sqrt(k * m)
        >>> M, C, K = np.array([[m]]), np.array([[c]]), np.array([[k]])
        >>> Khat = NewmarkConstants(0.1).effective_stiffness(M, C, K)
        >>> round(float(Khat[0, 0]), 1)
        114.5
        """
        return K + self.damping[0] * C + self.mass[0] * M

    def effective_load(self, p, M, C, u, v, a) -> np.ndarray:
        """Right-hand side of the step for the new displacement [N].

        Parameters
        ----------
        p : numpy.ndarray (n,)
            Load at the new time [N].
        M, C : numpy.ndarray (n, n)
            Mass [kg] and damping [N s/m] matrices.
        u, v, a : numpy.ndarray (n,)
            Displacement [m], velocity [m/s] and acceleration [m/s²] at the old time.

        Returns
        -------
        numpy.ndarray
            ``p + M (m0 u + m1 v + m2 a) + C (c0 u + c1 v + c2 a)`` (n,) [N].

        Examples
        --------
        Static equilibrium under a constant load is a fixed point of the step:
        ``K_hat u = effective_load`` for ``u = K^-1 p`` at rest:

        >>> import numpy as np
        >>> M, C, K = np.diag([2.0, 1.0]), np.diag([3.0, 1.0]), np.array([[5.0, -1.0],
        ...                                                             [-1.0, 2.0]])
        >>> p = np.array([1.0, 4.0])
        >>> u = np.linalg.solve(K, p)
        >>> k = NewmarkConstants(0.05)
        >>> rhs = k.effective_load(p, M, C, u, np.zeros(2), np.zeros(2))
        >>> bool(np.allclose(np.linalg.solve(k.effective_stiffness(M, C, K), rhs), u,
        ...                  rtol=1e-12))
        True
        """
        (m0, m1, m2), (c0, c1, c2) = self.mass, self.damping
        return p + M @ (m0 * u + m1 * v + m2 * a) + C @ (c0 * u + c1 * v + c2 * a)

    def advance(self, u_new, u, v, a) -> tuple[np.ndarray, np.ndarray]:
        """New velocity and acceleration from the new displacement.

        Parameters
        ----------
        u_new : numpy.ndarray (n,)
            Displacement at the new time [m].
        u, v, a : numpy.ndarray (n,)
            Displacement [m], velocity [m/s] and acceleration [m/s²] at the old time.

        Returns
        -------
        v_new : numpy.ndarray
            Velocity at the new time [m/s].
        a_new : numpy.ndarray
            Acceleration at the new time [m/s²].

        Examples
        --------
        With ``gamma = 1/2`` the velocity follows the trapezoidal rule
        ``v_new = v + dt (a + a_new) / 2``, and with ``beta = 1/4`` the displacement does
        too, ``u_new = u + dt (v + v_new) / 2``:

        >>> import numpy as np
        >>> k = NewmarkConstants(0.1)
        >>> u, v, a, u_new = np.array([0.3]), np.array([-1.2]), np.array([2.5]), np.array([0.2])
        >>> v_new, a_new = k.advance(u_new, u, v, a)
        >>> bool(np.allclose(v_new, v + 0.1 * (a + a_new) / 2, rtol=1e-12))
        True
        >>> bool(np.allclose(u_new, u + 0.1 * (v + v_new) / 2, rtol=1e-12))
        True
        """
        (m0, m1, m2), (c0, c1, c2) = self.mass, self.damping
        du = u_new - u
        return c0 * du - c1 * v - c2 * a, m0 * du - m1 * v - m2 * a


def equilibrium_acceleration(M, C, K, p, u, v) -> np.ndarray:
    """``a = M^-1 (p - C v - K u)`` [m/s²]: the acceleration equilibrium implies."""
    return np.linalg.solve(M, p - C @ v - K @ u)


def newmark_step(M, C, K, p_next, u, v, a, constants: NewmarkConstants):
    """One Newmark step of ``M u'' + C u' + K u = p`` with the matrices of the new time.

    Returns the displacement, velocity and acceleration at ``t + dt``.

    Parameters
    ----------
    M, C, K : numpy.ndarray (n, n)
        Mass [kg], damping [N s/m] and stiffness [N/m] matrices at the new time.
    p_next : numpy.ndarray (n,)
        Load at the new time [N].
    u, v, a : numpy.ndarray (n,)
        Displacement [m], velocity [m/s] and acceleration [m/s²] at the old time.
    constants : NewmarkConstants
        The step ``dt`` [s] and the scheme.

    Returns
    -------
    u_new, v_new, a_new : numpy.ndarray (n,)
        Displacement [m], velocity [m/s] and acceleration [m/s²] at ``t + dt``.

    Examples
    --------
    Average acceleration conserves the energy ``(k u² + m v²) / 2`` of undamped free
    vibration exactly, whatever the step:

    >>> import numpy as np
    >>> M, C, K = np.array([[1.0]]), np.array([[0.0]]), np.array([[4 * np.pi ** 2]])
    >>> u, v = np.array([0.02]), np.array([0.0])
    >>> a = -K[0] * u
    >>> step = NewmarkConstants(0.2)                        # dt/T = 0.2: coarse
    >>> energy = float(K[0, 0] * u @ u + v @ v) / 2
    >>> for _ in range(50):
    ...     u, v, a = newmark_step(M, C, K, np.zeros(1), u, v, a, step)
    >>> bool(np.isclose(float(K[0, 0] * u @ u + v @ v) / 2, energy, rtol=1e-12))
    True
    """
    Khat = constants.effective_stiffness(M, C, K)
    rhs = constants.effective_load(p_next, M, C, u, v, a)
    u_new = np.linalg.solve(Khat, rhs)
    v_new, a_new = constants.advance(u_new, u, v, a)
    return u_new, v_new, a_new


def newmark_varying(M, system, u, v, a, constants: NewmarkConstants, start: int,
                    stop: int) -> None:
    """Step ``M u'' + C_i u' + K_i u = p_i`` with time-varying ``C_i``, ``K_i`` in place.

    ``system(i)`` returns ``(C_i, K_i, p_i)`` at step ``i``; the states ``u, v, a`` (nt, n)
    must hold step ``start``, and steps ``start + 1 .. stop`` are filled. The effective
    stiffness is factorised afresh every step (the matrices change as wheels move).

    Parameters
    ----------
    M : numpy.ndarray (n, n)
        Mass matrix [kg] (constant).
    system : callable
        ``system(i) -> (C_i [N s/m], K_i [N/m], p_i [N])`` at step ``i`` (time ``i dt``).
    u, v, a : numpy.ndarray (nt, n)
        Displacements [m], velocities [m/s] and accelerations [m/s²]; row ``start`` is
        read, rows ``start + 1 .. stop`` are written.
    constants : NewmarkConstants
        The step ``dt`` [s] and the scheme.
    start, stop : int
        The first step (given) and the last step (computed).

    Examples
    --------
    With constant matrices it is :func:`newmark` (step by step instead of the
    recurrence); a 1-DOF oscillator under a step load:

    >>> import numpy as np
    >>> M, C, K = np.array([[1.0]]), np.array([[0.4]]), np.array([[4 * np.pi ** 2]])
    >>> load = np.ones((201, 1))
    >>> u, v, a = np.zeros((201, 1)), np.zeros((201, 1)), np.zeros((201, 1))
    >>> a[0] = 1.0                                          # M a0 = p0 at rest
    >>> newmark_varying(M, lambda i: (C, K, load[i]), u, v, a, NewmarkConstants(0.01),
    ...                 0, 200)
    >>> ref = newmark(M, C, K, load, 0.01, method="reference")
    >>> bool(np.allclose(u, ref.u, rtol=1e-10, atol=1e-15) and np.allclose(a, ref.a, rtol=1e-10))
    True
    """
    for i in range(start, stop):
        C, K, p = system(i + 1)
        u[i + 1], v[i + 1], a[i + 1] = newmark_step(M, C, K, p, u[i], v[i], a[i], constants)


@dataclass(frozen=True)
class Recurrence:
    """``x_{i+1} = A x_i + B1 p_{i+1} + B0 p_i`` with ``x = [u, v]`` and ``a`` recovered from
    equilibrium ``a = Minv (p - C v - K u)``."""

    A: np.ndarray
    B1: np.ndarray
    B0: np.ndarray
    Minv: np.ndarray


def newmark_recurrence(M, C, K, dt: float, beta: float = 0.25, gamma: float = 0.5) -> Recurrence:
    """The Newmark step as a linear recurrence in ``[u, v]`` (see module docstring).

    With ``R = Khat^-1`` and equilibrium ``a_i = Minv (p_i - C v_i - K u_i)`` substituted
    into the step of :class:`NewmarkConstants`:
    ``u_{i+1} = R p_{i+1} + Ru u_i + Rv v_i + Ra a_i`` with ``Ru = R (m0 M + c0 C)``,
    ``Rv = R (m1 M + c1 C)``, ``Ra = R (m2 M + c2 C)``, and
    ``v_{i+1} = c0 (u_{i+1} - u_i) - c1 v_i - c2 a_i``.

    Parameters
    ----------
    M, C, K : numpy.ndarray (n, n)
        Mass [kg], damping [N s/m] and stiffness [N/m] matrices (``M`` invertible).
    dt : float
        Time step [s].
    beta, gamma : float, default 0.25, 0.5
        Newmark parameters [dimensionless].

    Returns
    -------
    Recurrence
        ``A`` (2n, 2n) [dimensionless, s and 1/s blocks], ``B1``, ``B0`` (2n, n) [m/N and
        m/(N s)] and ``Minv`` (n, n) [1/kg].

    Examples
    --------
    For an undamped oscillator, average acceleration has ``|lambda| = 1`` (no numerical
    damping) and the phase per step ``2 arctan(omega dt / 2)`` (its period elongation):

    >>> import numpy as np
    >>> w, dt = 2 * np.pi, 0.1
    >>> rec = newmark_recurrence(np.eye(1), np.zeros((1, 1)), np.array([[w * w]]), dt)
    >>> lam = np.linalg.eigvals(rec.A)
    >>> bool(np.allclose(np.abs(lam), 1.0, rtol=1e-12))
    True
    >>> bool(np.allclose(np.abs(np.angle(lam)), 2 * np.arctan(w * dt / 2), rtol=1e-12))
    True
    """
    n = M.shape[0]
    k = NewmarkConstants(float(dt), float(beta), float(gamma))
    (m0, m1, m2), (c0, c1, c2) = k.mass, k.damping
    Minv = np.linalg.inv(M)
    R = np.linalg.inv(k.effective_stiffness(M, C, K))   # once; n is small for vehicle models
    Ru, Rv, Ra = R @ (m0 * M + c0 * C), R @ (m1 * M + c1 * C), R @ (m2 * M + c2 * C)
    Au = Ru - Ra @ Minv @ K
    Av = Rv - Ra @ Minv @ C
    P1u, P0u = R, Ra @ Minv
    I = np.eye(n)  # noqa: E741
    Vu = c0 * (Au - I) + c2 * (Minv @ K)
    Vv = c0 * Av - c1 * I + c2 * (Minv @ C)
    V1 = c0 * P1u
    V0 = c0 * P0u - c2 * Minv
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


def _fast_path(rec: Recurrence, K, C, p, x0, accelerations: bool, compiled: bool = False):
    """``u``, ``v`` (nt, n) and the accelerations (or None) by the first exact fast path:
    the modal scan (its recursion compiled if asked), blocks of steps (small models), modal
    sections, the loop."""
    n = K.shape[0]
    # a = Minv (p - K u - C v): rows of the same products when asked
    extra = (-rec.Minv @ np.hstack([K, C]), rec.Minv) if accelerations else None
    # the scan's set-up (an eigen-decomposition, the block-start matrices) pays off on long
    # records; short ones of small models go by blocks of steps
    eig = None
    plan = None
    if p.shape[0] >= SCAN_MIN_STEPS or n > MAX_DOF:
        # (the eigen-decomposition, once: the modal sections reuse it if the scan declines)
        eig = np.linalg.eig(rec.A) if np.isfinite(rec.A).all() else None
        plan = scan_plan(rec.A, rec.B1, rec.B0, extra, eig=eig)
    if plan is not None:                          # u, v, a: arrays of their own
        u, v, *acc = run_scan_split(plan, p, x0, (n,) * (3 if accelerations else 2),
                                    compiled=compiled, loads_name="load")
        return u, v, (acc[0] if accelerations else None)
    check_finite_array("load", p)
    if n <= MAX_DOF:
        if extra is None:
            x, a = run_blocked(block_plan(rec.A, rec.B1, rec.B0), p, x0), None
        else:
            x, a = run_blocked(block_plan(rec.A, rec.B1, rec.B0), p, x0, extra)
        return x[:, :n], x[:, n:], a
    sec = modal_sections(rec.A, rec.B1, rec.B0, eig)
    x = run_sections(sec, p, x0).T if sec is not None else _loop(rec, p, x0)
    a = x @ extra[0].T + p @ extra[1].T if extra is not None else None
    return x[:, :n], x[:, n:], a


def _check_stability(M, K, constants: NewmarkConstants) -> None:
    """Warn when a conditionally stable scheme (2 beta < gamma) exceeds its undamped limit
    ``w dt <= 1 / sqrt(gamma/2 - beta)`` for the highest natural frequency."""
    dt, beta, gamma = constants.dt, constants.beta, constants.gamma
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
            scheme: str = "average", u0=None, v0=None, method: str = "auto",
            accelerations: bool = True) -> NewmarkResult:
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
    method : {"auto", "filter", "compiled", "reference"}
        ``"filter"``: a fast path whose precision holds for these matrices — the modal
        blocked scan (:mod:`.scan`) when the eigenvalues allow it and the record has at
        least :data:`SCAN_MIN_STEPS` steps (or the model more than 24 DOFs), else blocks of
        steps as GEMMs (up to 24 DOFs), else real modal sections through
        ``scipy.signal.lfilter``, else the loop; ``"auto"`` (default): the same;
        ``"compiled"``: the same with the modal scan's recursion compiled by Numba
        (:mod:`.compiled`; ImportError without Numba), about 1.5 times faster on long
        records once Numba has started, which costs about 1 s once per process (worth it
        for many long records in one process, not for one); where the scan is not taken
        (shorter records of up to 24 DOFs, or eigenvalues the scan declines) it is the
        same as ``"filter"``; ``"reference"``: the plain step-by-step loop.
    accelerations : bool
        Compute the accelerations (from equilibrium); False leaves ``a`` None and saves
        about a third of the time.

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
    check_positive_definite("M", Mm, "every coordinate needs inertia")
    Cm = check_square_symmetric("C", C)
    Km = check_square_symmetric("K", K)
    for name, mat in (("C", Cm), ("K", Km)):
        if mat.shape != (n, n):
            raise ValueError(f"{name}: expected shape ({n}, {n}), got {mat.shape}")
    constants = NewmarkConstants.of(dt, scheme, beta, gamma)
    # (NaN and inf: checked where the loads are read, by the modal scan chunk by chunk)
    p = check_finite_array("load", load, finite=False)
    if p.ndim == 1 and n == 1:
        p = p[:, None]
    if p.ndim != 2 or p.shape[1] != n:
        raise ValueError(f"load: expected shape (nt, {n}), got {p.shape}")
    if p.shape[0] < 1:
        raise ValueError("load: needs at least one time step")
    method = choice("method", method, ("auto", "filter", "compiled", "reference"),
                    renamed_from={"loop": "reference"})
    if method == "compiled" and not compiled_available():
        raise ImportError(f"method: 'compiled': {INSTALL_HINT}")
    u0 = np.zeros(n) if u0 is None else check_finite_array("u0", u0).reshape(n)
    v0 = np.zeros(n) if v0 is None else check_finite_array("v0", v0).reshape(n)
    _check_stability(Mm, Km, constants)
    rec = newmark_recurrence(Mm, Cm, Km, constants.dt, constants.beta, constants.gamma)
    x0 = np.concatenate([u0, v0])
    with hot_path():
        if method != "reference":
            u, v, a = _fast_path(rec, Km, Cm, p, x0, accelerations, method == "compiled")
        else:
            check_finite_array("load", p)
            x = _loop(rec, p, x0)
            u, v = x[:, :n], x[:, n:]
            a = (p - v @ Cm.T - u @ Km.T) @ rec.Minv.T if accelerations else None
    t = np.arange(p.shape[0], dtype=float)       # (i dt, without an integer temporary)
    t *= constants.dt
    return NewmarkResult(t, u, v, a)
