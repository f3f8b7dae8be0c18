"""Coupled vehicle–structure crossings: a vehicle (or a moving force) over a modal beam.

The structure is reduced to its first modes, mass-normalised, ``w(x, t) = sum_k phi_k(x)
a_k(t)`` with ``w`` positive downward (seed 001 eq. 30–32, seed 000 eq. 14 and 18–23). Wheel
``j`` is at ``s_j(t) = v t + (x_j - x_min)`` along the road; the bridge spans
``[s_b, s_b + L]``. The road surface under the wheel is ``xi_j - w(s_j, t)`` (displacement
compatibility), so with ``w_c = Phi_c(t) a`` and ``w_c' = Phi_c a' + v Phi_c'(t) a``:

    M q'' + C q' + K q + Kf w_c + Cf w_c'        = Kf xi + Cf xi'          (vehicle)
    a'' + 2 zeta w a' + w² a - sum_j phi_j F_j   = 0                       (structure)
    F_j = P0_j + k_j (xi_j - w_j - z_j) + c_j (xi_j' - w_j' - z_j')     (contact force, down +)

``z_j = J_j q`` is the wheel point. The time-varying coupled system is integrated with
Newmark's average-acceleration scheme, the effective stiffness re-factorised every step. The
vehicle starts on a rigid approach long enough for its start-up transient to die out, so it
enters the structure in its stationary random state.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as sla

from .._validate import check_nonnegative, check_positive, check_speed
from ..road.coherence import Coherence
from ..road.profile import Profile
from ..road.psd import RoadPSD
from ..vehicle.model import VehicleModel
from .newmark import newmark

__all__ = ["Crossing", "FoundationBeam", "MovingForce", "SimplySupportedBeam", "cross",
           "dif_statistics", "moving_force"]


class _ModalBeam:
    """Common modal machinery of pinned–pinned beams (mass-normalised sine modes)."""

    def _init_modes(self, n_modes: int):
        self.n_modes = int(n_modes)
        if self.n_modes < 1:
            raise ValueError(f"n_modes: must be >= 1, got {n_modes!r}")
        self.k_pi = np.arange(1, self.n_modes + 1) * np.pi / self.L

    def shapes(self, x) -> np.ndarray:
        """Mode shapes ``phi_k(x) = sqrt(2/(m L)) sin(k pi x / L)``, (n_modes, nx); zero off
        the span."""
        x = np.atleast_1d(np.asarray(x, dtype=float))
        on = (x >= 0) & (x <= self.L)
        return np.sqrt(2.0 / (self.m * self.L)) * np.sin(np.outer(self.k_pi, x)) * on

    def slopes(self, x) -> np.ndarray:
        """``d phi_k / dx`` (n_modes, nx)."""
        x = np.atleast_1d(np.asarray(x, dtype=float))
        on = (x >= 0) & (x <= self.L)
        return (np.sqrt(2.0 / (self.m * self.L)) * self.k_pi[:, None]
                * np.cos(np.outer(self.k_pi, x)) * on)

    def moment_shapes(self, x) -> np.ndarray:
        """Bending moment per unit modal coordinate, ``-EI phi_k''`` (sagging +)."""
        x = np.atleast_1d(np.asarray(x, dtype=float))
        return self.EI * self.k_pi[:, None] ** 2 * self.shapes(x)

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Natural frequencies [Hz]."""
        return self.omega / (2 * np.pi)

    def static_deflection(self, x, loads, positions) -> np.ndarray:
        """Modal static deflection [m] at ``x`` under point loads [N] at ``positions`` [m]
        (truncated to the model's modes, consistent with the dynamic response)."""
        phi_x = self.shapes(x)
        phi_p = self.shapes(positions)
        return phi_x.T @ ((phi_p @ np.asarray(loads, dtype=float)) / self.omega ** 2)


class SimplySupportedBeam(_ModalBeam):
    """Simply supported Euler–Bernoulli beam (bridge girder), modal.

    Parameters
    ----------
    L : float
        Span [m].
    EI : float
        Bending stiffness [N m²].
    m : float
        Mass per unit length [kg/m].
    zeta : float, optional
        Modal damping ratio of every mode (default 0.02 unless ``rayleigh``).
    n_modes : int
        Number of modes (default 5).
    rayleigh : (zeta1, zeta2), optional
        Rayleigh damping ``C = a M + b K`` fitted to damping ratios of modes 1 and 2 (seed 001
        eq. 9–11): ``zeta_k = a/(2 w_k) + b w_k / 2``.

    Examples
    --------
    >>> beam = SimplySupportedBeam(L=40.4, EI=2.1e11 * 0.2122, m=7706.0)
    >>> round(float(beam.frequencies_hz[0]), 2)
    2.31
    """

    def __init__(self, L: float, EI: float, m: float, zeta: float | None = None,
                 n_modes: int = 5, rayleigh: tuple[float, float] | None = None):
        self.L = check_positive("L", L)
        self.EI = check_positive("EI", EI)
        self.m = check_positive("m", m)
        self._init_modes(n_modes)
        self.omega = self.k_pi ** 2 * np.sqrt(self.EI / self.m)
        if rayleigh is not None:
            z1, z2 = (check_nonnegative("rayleigh", z) for z in rayleigh)
            w1, w2 = (self.omega[:2] if self.n_modes > 1
                      else (self.omega[0], 4 * self.omega[0]))
            a, b = np.linalg.solve([[1 / (2 * w1), w1 / 2], [1 / (2 * w2), w2 / 2]], [z1, z2])
            self.zeta = a / (2 * self.omega) + b * self.omega / 2
        else:
            z = 0.02 if zeta is None else check_nonnegative("zeta", zeta)
            self.zeta = np.full(self.n_modes, z)

    def __repr__(self) -> str:
        return f"SimplySupportedBeam(L={self.L}, EI={self.EI:.4g}, m={self.m:.4g})"

    @property
    def critical_speed(self) -> float:
        """Speed at which the first-mode forcing frequency ``pi v / L`` equals ``w_1`` [m/s]."""
        return float(self.omega[0] * self.L / np.pi)


class FoundationBeam(_ModalBeam):
    """Finite pinned–pinned beam on a viscoelastic (Winkler + dashpot) foundation: a pavement
    strip. ``w_k² = (EI (k pi/L)^4 + k) / m``, ``zeta_k = c / (2 m w_k)``."""

    def __init__(self, L: float, EI: float, m: float, k: float, c: float = 0.0,
                 n_modes: int = 40):
        self.L = check_positive("L", L)
        self.EI = check_positive("EI", EI)
        self.m = check_positive("m", m)
        self.k = check_positive("k", k)
        self.c = check_nonnegative("c", c)
        self._init_modes(n_modes)
        self.omega = np.sqrt((self.EI * self.k_pi ** 4 + self.k) / self.m)
        self.zeta = self.c / (2 * self.m * self.omega)

    def __repr__(self) -> str:
        return f"FoundationBeam(L={self.L}, EI={self.EI:.4g}, k={self.k:.4g})"


@dataclass(frozen=True)
class MovingForce:
    """A constant force ``P`` [N] (downward) moving over the structure — the classical
    benchmark (a "vehicle" without dynamics)."""

    P: float
    x: float = 0.0


def moving_force(P: float, x: float = 0.0) -> MovingForce:
    """A constant moving force ``P`` [N] (see :class:`MovingForce`)."""
    return MovingForce(check_positive("P", P), float(x))


@dataclass
class Crossing:
    """Time histories of a crossing. Attributes: ``t`` [s], ``a`` modal coordinates (nt, nm),
    ``positions`` (nt, N) wheel positions along the road [m] (bridge from ``bridge_start``),
    ``forces`` total contact forces (nt, N) [N] (down +), ``histories`` vehicle outputs."""

    t: np.ndarray
    structure: object
    a: np.ndarray
    positions: np.ndarray
    forces: np.ndarray
    static_loads: np.ndarray
    wheel_names: tuple[str, ...]
    bridge_start: float
    speed: float
    histories: dict = field(default_factory=dict)

    def deflection(self, x: float) -> np.ndarray:
        """Deflection history [m] (down +) at ``x`` [m] along the span."""
        return self.a @ self.structure.shapes([x])[:, 0]

    def moment(self, x: float) -> np.ndarray:
        """Bending-moment history [N m] (sagging +) at ``x`` [m]."""
        return self.a @ self.structure.moment_shapes([x])[:, 0]

    def static_deflection(self, x: float) -> np.ndarray:
        """Quasi-static deflection history [m] under the static loads at their positions."""
        s = self.positions - self.bridge_start
        phi_x = self.structure.shapes([x])[:, 0]
        out = np.zeros(self.t.size)
        for j in range(s.shape[1]):
            phi = self.structure.shapes(s[:, j])                    # (nm, nt)
            out += self.static_loads[j] * (phi_x / self.structure.omega ** 2) @ phi
        return out

    def contact_force(self, wheel: str) -> np.ndarray:
        """Total contact force history [N] (static + dynamic, compression +) of a wheel."""
        return self.forces[:, self.wheel_names.index(wheel)]

    @property
    def loss_of_contact(self) -> dict[str, bool]:
        """Per wheel: did the (linear) contact force ever become tensile?"""
        return {w: bool(np.any(self.forces[:, j] < 0)) for j, w in enumerate(self.wheel_names)}

    def on_bridge(self) -> np.ndarray:
        """Mask of times with at least one wheel on the structure."""
        s = self.positions - self.bridge_start
        return np.any((s >= 0) & (s <= self.structure.L), axis=1)

    def dif(self, x: float | None = None) -> float:
        """Dynamic increment factor at ``x`` (midspan by default):
        ``max |Y_d - Y_s| / max |Y_s|`` over the crossing, with ``Y_s`` the quasi-static
        deflection under the static loads (seed 001 Fig. 11)."""
        x = self.structure.L / 2 if x is None else float(x)
        yd, ys = self.deflection(x), self.static_deflection(x)
        return float(np.abs(yd - ys).max() / np.abs(ys).max())

    def history(self, name: str) -> np.ndarray:
        """Vehicle output history (same names as the frequency path)."""
        return self.histories[name]


def _roughness(vehicle, road, profile, coherence, v, dt, nt, rng):
    """Road heights and slopes under each wheel at every step (zero if no road)."""
    N = len(vehicle.wheels)
    if road is None and profile is None:
        return np.zeros((nt, N)), np.zeros((nt, N))
    from .simulate import _inputs_from_profile, _synthesize_at_wheels

    t = np.arange(nt) * dt
    if coherence is None:
        from ..road.coherence import FullyCorrelated

        coherence = FullyCorrelated()
    if profile is None:
        nyq = 0.5 / (v * dt)
        hi = min(road.n_max or nyq, nyq)
        xi, slope, _ = _synthesize_at_wheels(road, vehicle, v, nt, dt, coherence, rng,
                                                road.n_min or 0.0, hi)
    else:
        if not isinstance(profile, Profile):
            raise TypeError(f"profile: must be a randvib Profile, got {profile!r}")
        xi, slope = _inputs_from_profile(profile, vehicle, v, t)
    return xi, v * slope


def cross(vehicle, structure, speed: float, dt: float | None = None, road: RoadPSD | None = None,
          rng=None, *, coherence: Coherence | None = None, profile: Profile | None = None,
          approach: float | None = None, exit_time: float = 0.0,
          method: str = "auto") -> Crossing:
    """Simulate ``vehicle`` (a VehicleModel or a :class:`MovingForce`) crossing ``structure``.

    Parameters
    ----------
    vehicle : VehicleModel or MovingForce
    structure : SimplySupportedBeam or FoundationBeam
    speed : float
        [m/s], > 0.
    dt : float, optional
        Time step [s]; default: 1/40 of the shortest period of the vehicle and the structure's
        modes (and at most L/(200 v)).
    road : RoadPSD, optional
        Road roughness (the same along approach and bridge); ``None`` for a smooth road.
    rng : numpy.random.Generator or int, optional
    coherence : Coherence, optional
        Coherence between tracks.
    profile : Profile, optional
        A given road profile (instead of ``road``); the rear-most wheel is at the profile's
        start at t = 0.
    approach : float, optional
        Rigid approach length [m] ahead of the bridge for the front wheel; default: the
        distance covered in seven time constants of the vehicle's slowest-decaying mode
        (0 for a moving force).
    exit_time : float
        Extra time after the last wheel leaves the bridge [s].
    method : {"auto", "loop"}
        ``"auto"`` integrates the rigid approach and exit, where vehicle and structure are
        decoupled, by the fast constant-matrix Newmark (:func:`~randvib.timedomain.newmark`)
        and steps the coupled system while wheels are on the span; ``"loop"`` (the
        reference) steps the coupled system throughout.

    Returns
    -------
    Crossing
    """
    v = check_speed(speed)
    if method not in ("auto", "loop"):
        raise ValueError(f"method: must be 'auto' or 'loop', got {method!r}")
    is_force = isinstance(vehicle, MovingForce)
    if not is_force and not isinstance(vehicle, VehicleModel):
        raise TypeError(f"vehicle: must be a VehicleModel or a moving_force, got {vehicle!r}")
    nm = structure.n_modes
    L = structure.L
    if is_force:
        n, N = 0, 1
        xw = np.array([vehicle.x])
        kt = ct = np.zeros(1)
        P0 = np.array([vehicle.P])
        names = ("P",)
        approach = 0.0 if approach is None else check_nonnegative("approach", approach)
    else:
        n, N = vehicle.n_dof, len(vehicle.wheels)
        xw = np.array([w.x for w in vehicle.wheels])
        kt = np.array([w.k for w in vehicle.wheels])
        ct = np.array([w.c for w in vehicle.wheels])
        P0 = np.array([w.static_load for w in vehicle.wheels])
        names = vehicle.wheel_names
        if approach is None:
            from .simulate import _default_warmup

            approach = v * _default_warmup(vehicle)
        approach = check_nonnegative("approach", approach)
    offs = xw - xw.min()
    span = offs.max()
    s_b = approach + span                # bridge start: the front wheel reaches it at approach/v
    t_end = (s_b + L) / v + exit_time    # the rear wheel leaves at (s_b + L)/v
    if dt is None:
        w_top = float(structure.omega.max())
        if not is_force:
            w_top = max(w_top, 2 * np.pi * float(vehicle.modes().frequency_hz.max()))
        dt = min(2 * np.pi / w_top / 40.0, L / (200.0 * v))
    dt = check_positive("dt", dt)
    nt = int(np.ceil(t_end / dt)) + 1
    t = np.arange(nt) * dt
    pos = v * t[:, None] + offs[None, :]                                 # (nt, N)
    sb = pos - s_b                                                       # along the span
    Phi = np.moveaxis(structure.shapes(sb.ravel()).reshape(nm, nt, N), 0, 1)   # (nt, nm, N)
    dPhi = np.moveaxis(structure.slopes(sb.ravel()).reshape(nm, nt, N), 0, 1)
    if is_force:
        xi = xid = np.zeros((nt, 1))
    else:
        xi, xid = _roughness(vehicle, road, profile, coherence, v, dt, nt,
                             np.random.default_rng(rng))

    m = n + nm
    Mg = np.zeros((m, m))
    Cg0 = np.zeros((m, m))
    Kg0 = np.zeros((m, m))
    if n:
        Mg[:n, :n], Cg0[:n, :n], Kg0[:n, :n] = vehicle.M, vehicle.C, vehicle.K
        Jt = (vehicle.Kf / kt).T                                           # (N, n) wheel rows
    Mg[n:, n:] = np.eye(nm)
    Cg0[n:, n:] = np.diag(2 * structure.zeta * structure.omega)
    Kg0[n:, n:] = np.diag(structure.omega ** 2)

    def matrices(i):
        Ph, dPh = Phi[i], dPhi[i]                                          # (nm, N)
        C = Cg0.copy()
        K = Kg0.copy()
        F = np.zeros(m)
        if n:
            # vehicle rows: + Kf Phi^T a + Cf (Phi^T a' + v dPhi^T a)
            K[:n, n:] += vehicle.Kf @ Ph.T + v * vehicle.Cf @ dPh.T
            C[:n, n:] += vehicle.Cf @ Ph.T
            F[:n] = vehicle.Kf @ xi[i] + vehicle.Cf @ xid[i]
            # structure rows: + sum_j phi_j [k_j (phi_j^T a + J_j q) + c_j (...)]
            K[n:, n:] += (Ph * kt) @ Ph.T + v * (Ph * ct) @ dPh.T
            C[n:, n:] += (Ph * ct) @ Ph.T
            K[n:, :n] += (Ph * kt) @ Jt
            C[n:, :n] += (Ph * ct) @ Jt
            F[n:] = Ph @ (P0 + kt * xi[i] + ct * xid[i])
        else:
            F[n:] = Ph @ P0
        return C, K, F

    beta, gamma = 0.25, 0.5
    y = np.zeros((nt, m))
    yd = np.zeros((nt, m))
    ydd = np.zeros((nt, m))
    # until the first wheel reaches the span, and after the last has left it, the vehicle and
    # the structure are decoupled and constant: those stretches are integrated by the fast
    # (modal, lfilter) Newmark with the same beta, gamma (the unloaded structure at rest
    # before, in free vibration after); the coupled, time-varying system is stepped one
    # solve at a time while wheels are on the span
    coupled = np.any(Phi != 0.0, axis=(1, 2)) | np.any(dPhi != 0.0, axis=(1, 2))
    on = np.flatnonzero(coupled)
    i_on, i_off = (int(on[0]), int(on[-1]) + 1) if on.size else (nt, nt)
    fast = bool(n) and method == "auto"
    start = 0
    if fast and i_on > 1:
        p = xi[:i_on] @ vehicle.Kf.T + xid[:i_on] @ vehicle.Cf.T
        pre = newmark(vehicle.M, vehicle.C, vehicle.K, p, dt, beta=beta, gamma=gamma)
        y[:i_on, :n], yd[:i_on, :n], ydd[:i_on, :n] = pre.u, pre.v, pre.a
        start = i_on - 1
    else:
        C, K, F = matrices(0)
        ydd[0] = np.linalg.solve(Mg, F - C @ yd[0] - K @ y[0])
    a1 = Mg / (beta * dt ** 2)
    a2 = Mg / (beta * dt)
    a3 = (1 / (2 * beta) - 1) * Mg
    stop = min(i_off, nt - 1) if fast else nt - 1
    for i in range(start, stop):
        C, K, F = matrices(i + 1)
        Khat = K + gamma / (beta * dt) * C + a1
        rhs = (F + a1 @ y[i] + a2 @ yd[i] + a3 @ ydd[i]
               + C @ (gamma / (beta * dt) * y[i] + (gamma / beta - 1) * yd[i]
                      + dt * (gamma / (2 * beta) - 1) * ydd[i]))
        y[i + 1] = sla.solve(Khat, rhs, check_finite=False)
        ydd[i + 1] = ((y[i + 1] - y[i]) / (beta * dt ** 2) - yd[i] / (beta * dt)
                      - (1 / (2 * beta) - 1) * ydd[i])
        yd[i + 1] = yd[i] + dt * ((1 - gamma) * ydd[i] + gamma * ydd[i + 1])
    if stop < nt - 1:  # off the span again: vehicle on the rigid exit, structure free
        p = np.zeros((nt - stop, m))
        p[:, :n] = xi[stop:] @ vehicle.Kf.T + xid[stop:] @ vehicle.Cf.T
        post = newmark(Mg, Cg0, Kg0, p, dt, beta=beta, gamma=gamma, u0=y[stop], v0=yd[stop])
        y[stop:], yd[stop:], ydd[stop:] = post.u, post.v, post.a
    a, ad = y[:, n:], yd[:, n:]
    wc = np.einsum("tkj,tk->tj", Phi, a)
    wcd = np.einsum("tkj,tk->tj", Phi, ad) + v * np.einsum("tkj,tk->tj", dPhi, a)
    hist = {}
    if n:
        q, qd, qdd = y[:, :n], yd[:, :n], ydd[:, :n]
        z, zd = q @ Jt.T, qd @ Jt.T
        forces = P0 + kt * (xi - wc - z) + ct * (xid - wcd - zd)
        o = vehicle.outputs
        # outputs with the structure: the road under each wheel is xi - w_c
        rin, rind = xi - wc, xid - wcd
        Y = q @ o.Dq.T + qd @ o.Dv.T + qdd @ o.Da.T + rin @ o.Ex.T + rind @ o.Ev.T
        hist = {lab: Y[:, k] for k, lab in enumerate(o.labels)}
    else:
        forces = np.broadcast_to(P0, (nt, 1)).copy()
    return Crossing(t, structure, a, pos, forces, P0, tuple(names), s_b, v, hist)


def dif_statistics(vehicle, structure, speeds, road: RoadPSD, n_realizations: int = 5,
                   rng=None, *, coherence: Coherence | None = None, x: float | None = None,
                   dt: float | None = None) -> list[dict]:
    """Monte-Carlo statistics of the dynamic increment factor over road realisations.

    Returns one dict per speed: ``speed``, ``mean``, ``std``, ``min``, ``max`` and the
    individual ``values``.
    """
    rng = np.random.default_rng(rng)
    out = []
    for v in speeds:
        vals = [cross(vehicle, structure, v, dt, road, rng, coherence=coherence).dif(x)
                for _ in range(int(n_realizations))]
        out.append({"speed": float(v), "mean": float(np.mean(vals)), "std": float(np.std(vals)),
                    "min": float(np.min(vals)), "max": float(np.max(vals)), "values": vals})
    return out
