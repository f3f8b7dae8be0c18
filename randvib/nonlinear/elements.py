"""Nonlinear suspension and tire elements: force laws and their Gaussian-closure equivalents.

Each element acts along one coordinate ``d`` of the vehicle — the output it is attached to, e.g.
``"stroke.FL"`` (extension positive) or ``"tire.FL.deflection"`` (compression positive) — and
exerts the restoring force ``F(d, d')`` [N] on it (the generalised force on the coordinates is
``-r F`` with ``r = dd/dq``). ``d`` and ``d'`` are the *dynamic* parts, measured from the static
equilibrium of the linear model, so a law's static part (the preload a spring or tire carries)
is not repeated here.

For the frequency domain each element gives its equivalent linear stiffness and damping for a
Gaussian coordinate ``d ~ N(m, s²)`` with velocity ``d' ~ N(0, s_v²)`` (independent of ``d`` in
a stationary response): ``k = E[dF/dd]``, ``c = E[dF/dd']`` and the mean force ``E[F]``
(non-zero where the law is not odd, e.g. an asymmetric damper's "jacking" force).

References: Caughey (1963) [caughey1963]; Roberts & Spanos (1990) [roberts1990], ch. 5.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validate import check_positive
from ..gaussian import gaussian_positive_moment, normal_cdf, normal_pdf

__all__ = ["AsymmetricDamper", "BumpStop", "CubicSpring", "Equivalent", "NonlinearElement",
           "PiecewiseLinearDamper", "UnilateralTire"]


@dataclass(frozen=True)
class Equivalent:
    """Gaussian-closure equivalent of an element at one operating point.

    Attributes
    ----------
    k : float
        Equivalent stiffness ``E[dF/dd]`` [N/m].
    c : float
        Equivalent damping ``E[dF/dd']`` [N s/m].
    mean_force : float
        ``E[F]`` [N].

    Examples
    --------
    >>> Equivalent(k=0.0, c=2000.0, mean_force=-50.0).c
    2000.0
    """

    k: float
    c: float
    mean_force: float


def _nonneg(name: str, value) -> float:
    value = float(value)
    if not np.isfinite(value) or value < 0:
        raise ValueError(f"{name}: must be finite and >= 0, got {value!r}")
    return value


class NonlinearElement:
    """Base class: ``force``, ``tangent`` (time domain) and ``equivalent`` (frequency domain).

    ``replaces`` names the linear coefficients of the model's own element on the same
    coordinate that this law replaces: ``"c"`` (a damper law), ``"k"`` (a spring law),
    ``"kc"`` (the whole element, e.g. a tire) or ``""`` (the law acts in addition, e.g. a bump
    stop).

    A subclass defines the three methods; their documentation below is the contract every
    element follows (the subclasses' methods inherit it).

    Examples
    --------
    >>> from randvib.nonlinear import CubicSpring
    >>> spring = CubicSpring(2.0)
    >>> isinstance(spring, NonlinearElement), spring.replaces
    (True, '')
    """

    replaces: str = ""

    def force(self, d, d_rate):
        """Force [N] at displacement ``d`` [m] and rate ``d_rate`` [m/s] (arrays broadcast).

        Parameters
        ----------
        d : array_like
            Displacement of the element's coordinate [m] (from the static equilibrium).
        d_rate : array_like
            Its rate [m/s].

        Returns
        -------
        numpy.ndarray
            The element's force [N], broadcast shape of ``d`` and ``d_rate``.

        Examples
        --------
        >>> from randvib.nonlinear import CubicSpring
        >>> float(CubicSpring(2.0).force(0.5, 0.0))            # k3 d³
        0.25
        """
        raise NotImplementedError

    def tangent(self, d, d_rate):
        """``(dF/dd [N/m], dF/dd' [N s/m])`` at ``(d, d_rate)`` (for Newton iterations).

        Parameters
        ----------
        d : array_like
            Displacement [m].
        d_rate : array_like
            Rate [m/s].

        Returns
        -------
        tuple of numpy.ndarray
            Tangent stiffness [N/m] and tangent damping [N s/m].

        Examples
        --------
        >>> from randvib.nonlinear import CubicSpring
        >>> k, c = CubicSpring(2.0).tangent(0.5, 0.0)            # 3 k3 d², 0
        >>> float(k), float(c)
        (1.5, 0.0)
        """
        raise NotImplementedError

    def equivalent(self, mean: float, std: float, std_rate: float) -> Equivalent:
        """Gaussian-closure gains for ``d ~ N(mean, std²)``, ``d' ~ N(0, std_rate²)``.

        Parameters
        ----------
        mean : float
            Mean displacement [m].
        std : float
            Standard deviation of the displacement [m].
        std_rate : float
            Standard deviation of the rate [m/s].

        Returns
        -------
        Equivalent
            ``k = E[dF/dd]`` [N/m], ``c = E[dF/dd']`` [N s/m] and ``E[F]`` [N].

        Examples
        --------
        >>> from randvib.nonlinear import CubicSpring
        >>> eq = CubicSpring(2.0).equivalent(0.0, 0.1, 1.0)    # k_eq = 3 k3 s²
        >>> round(eq.k, 12), eq.c, eq.mean_force
        (0.06, 0.0, 0.0)
        """
        raise NotImplementedError


class AsymmetricDamper(NonlinearElement):
    """A linear damper with different coefficients in compression and rebound.

    Parameters
    ----------
    compression, rebound : float
        Damping coefficients [N s/m] (>= 0) when the coordinate's rate is negative
        (compression of an extension-positive stroke) and positive (rebound).

    Notes
    -----
    For ``d' ~ N(0, s_v²)``: ``c_eq = (c_comp + c_reb) / 2`` exactly, and the mean force is
    ``(c_reb - c_comp) s_v / sqrt(2 pi)`` (the damper "jacks" the body down when rebound is the
    stiffer side).

    Examples
    --------
    >>> AsymmetricDamper(compression=1000.0, rebound=3000.0).equivalent(0.0, 0.01, 0.2).c
    2000.0
    """

    replaces = "c"

    def __init__(self, compression: float, rebound: float):
        self.compression = _nonneg("compression", compression)
        self.rebound = _nonneg("rebound", rebound)

    def __repr__(self) -> str:
        return f"AsymmetricDamper(compression={self.compression:g}, rebound={self.rebound:g})"

    def force(self, d, d_rate):
        d_rate = np.asarray(d_rate, dtype=float)
        return np.where(d_rate > 0, self.rebound, self.compression) * d_rate

    def tangent(self, d, d_rate):
        d_rate = np.asarray(d_rate, dtype=float)
        return np.zeros_like(d_rate), np.where(d_rate > 0, self.rebound, self.compression)

    def equivalent(self, mean, std, std_rate):
        c = 0.5 * (self.compression + self.rebound)
        mean_force = (self.rebound - self.compression) * std_rate / np.sqrt(2.0 * np.pi)
        return Equivalent(0.0, c, float(mean_force))


class PiecewiseLinearDamper(NonlinearElement):
    """A damper whose force is piecewise linear in velocity (digressive or progressive).

    Parameters
    ----------
    slopes : sequence of float
        Damping coefficients [N s/m] (>= 0) on successive velocity intervals.
    knees : sequence of float
        Knee velocities [m/s], strictly increasing, ``len(slopes) - 1`` of them; the force is
        zero at zero velocity and continuous at the knees.

    Notes
    -----
    ``c_eq = E[F'(d')] = sum_j slope_j P(knee_{j-1} < d' < knee_j)`` (Stein's lemma; exact for a
    Gaussian rate), ``E[F] = sum_j slope_j E[(min(max(d', a_j), b_j) - clip(0))]`` in closed form.

    Examples
    --------
    A digressive damper, 4000 N s/m up to ±0.1 m/s and 1000 N s/m beyond; for a small rate it is
    the low-speed coefficient:

    >>> dmp = PiecewiseLinearDamper([1000.0, 4000.0, 1000.0], [-0.1, 0.1])
    >>> round(dmp.equivalent(0.0, 0.0, 0.01).c, 3)
    4000.0
    """

    replaces = "c"

    def __init__(self, slopes, knees):
        self.slopes = np.array([_nonneg(f"slopes[{i}]", s) for i, s in enumerate(slopes)])
        self.knees = np.asarray(knees, dtype=float)
        if self.knees.ndim > 1:
            raise ValueError(f"knees: a list of knee velocities [m/s], got shape "
                             f"{self.knees.shape}")
        self.knees = self.knees.ravel()
        if self.knees.size != self.slopes.size - 1:
            raise ValueError(f"knees: expected {self.slopes.size - 1} knee velocities for "
                             f"{self.slopes.size} slopes, got {self.knees.size}")
        if not np.all(np.isfinite(self.knees)) or np.any(np.diff(self.knees) <= 0):
            raise ValueError(f"knees: must be finite and strictly increasing, got "
                             f"{self.knees.tolist()}")
        # interval edges, with -inf/+inf ends
        self._edges = np.concatenate([[-np.inf], self.knees, [np.inf]])

    def __repr__(self) -> str:
        return f"PiecewiseLinearDamper(slopes={self.slopes.tolist()}, knees={self.knees.tolist()})"

    def force(self, d, d_rate):
        v = np.asarray(d_rate, dtype=float)
        lo, hi = self._edges[:-1], self._edges[1:]
        # F(v) = sum_j slope_j * (clip(v, lo_j, hi_j) - clip(0, lo_j, hi_j))
        parts = np.clip(v[..., None], lo, hi) - np.clip(0.0, lo, hi)
        return parts @ self.slopes

    def tangent(self, d, d_rate):
        v = np.asarray(d_rate, dtype=float)
        j = np.searchsorted(self.knees, v, side="right")
        return np.zeros_like(v), self.slopes[j]

    def equivalent(self, mean, std, std_rate):
        if std_rate <= 0:
            c = float(self.slopes[np.searchsorted(self.knees, 0.0, side="right")])
            return Equivalent(0.0, c, 0.0)
        z = self._edges / std_rate
        prob = np.diff(normal_cdf(z))
        c = float(prob @ self.slopes)
        # E[clip(v, a, b)] for v ~ N(0, s²): a Phi(za) + b (1 - Phi(zb)) + s (phi(za) - phi(zb))
        za, zb = z[:-1], z[1:]
        with np.errstate(invalid="ignore"):
            ea = np.where(np.isinf(za), 0.0, self._edges[:-1] * normal_cdf(za))
            eb = np.where(np.isinf(zb), 0.0, self._edges[1:] * (1.0 - normal_cdf(zb)))
        clipped = ea + eb + std_rate * (normal_pdf(za) - normal_pdf(zb))
        at_zero = np.clip(0.0, self._edges[:-1], self._edges[1:])
        return Equivalent(0.0, c, float((clipped - at_zero) @ self.slopes))


class CubicSpring(NonlinearElement):
    """A hardening (``k3 > 0``) or softening cubic spring term ``F = k3 d³`` [N], in addition to
    the model's linear spring (a Duffing element).

    Parameters
    ----------
    k3 : float
        Cubic coefficient [N/m³] (finite; negative: softening).

    Notes
    -----
    ``k_eq = 3 k3 (s² + m²)``, ``E[F] = k3 (m³ + 3 m s²)``.

    Examples
    --------
    >>> round(CubicSpring(2.0e6).equivalent(0.0, 0.01, 0.1).k, 6)        # 3 k3 s²
    600.0
    """

    def __init__(self, k3: float):
        k3 = float(k3)
        if not np.isfinite(k3):
            raise ValueError(f"k3: must be finite, got {k3!r}")
        self.k3 = k3

    def __repr__(self) -> str:
        return f"CubicSpring(k3={self.k3:g})"

    def force(self, d, d_rate):
        return self.k3 * np.asarray(d, dtype=float) ** 3

    def tangent(self, d, d_rate):
        d = np.asarray(d, dtype=float)
        return 3.0 * self.k3 * d * d, np.zeros_like(d)

    def equivalent(self, mean, std, std_rate):
        k = 3.0 * self.k3 * (std * std + mean * mean)
        return Equivalent(float(k), 0.0, float(self.k3 * (mean**3 + 3 * mean * std**2)))


class BumpStop(NonlinearElement):
    """A bump stop (or rebound limit) engaging after a free gap, in addition to the spring.

    Parameters
    ----------
    gap : float
        Free travel from the static position before the stop touches [m] (>= 0).
    k : float
        Stop stiffness [N/m^exponent] (> 0): the stop force is ``k * penetration**exponent``.
    exponent : float
        >= 1 (1: a linear stop; 2-3: a progressive polyurethane stop).
    side : {"compression", "extension"}
        Which way the stop acts along the coordinate.
    compression_sign : {-1, +1}
        Sign of the coordinate in compression: ``-1`` for randvib's strokes (extension
        positive, the default), ``+1`` for tire deflections.

    Notes
    -----
    With ``u = sign * d`` the travel towards the stop and ``p = max(u - gap, 0)``,
    ``F = sign * k p^e``; ``k_eq = k e E[p^(e-1)]`` and ``E[F]`` are one-dimensional integrals
    over the Gaussian tail, in closed form (:func:`randvib.gaussian.gaussian_positive_moment`).

    Examples
    --------
    A linear stop whose gap equals one standard deviation engages 15.9 % of the time:

    >>> round(BumpStop(gap=0.02, k=1.0e5).equivalent(0.0, 0.02, 0.3).k, 1)
    15865.5
    """

    def __init__(self, gap: float, k: float, exponent: float = 1.0, *,
                 side: str = "compression", compression_sign: int = -1):
        self.gap = _nonneg("gap", gap)
        self.k = check_positive("k", k)
        self.exponent = float(exponent)
        if not np.isfinite(self.exponent) or self.exponent < 1.0:
            raise ValueError(f"exponent: must be >= 1, got {exponent!r}")
        if side not in ("compression", "extension"):
            raise ValueError(f"side: must be 'compression' or 'extension', got {side!r}")
        if isinstance(compression_sign, bool) or compression_sign not in (-1, 1):
            raise ValueError(f"compression_sign: must be -1 or +1, got {compression_sign!r}")
        self.side = side
        self.compression_sign = int(compression_sign)
        self.sign = self.compression_sign if side == "compression" else -self.compression_sign

    def __repr__(self) -> str:
        return (f"BumpStop(gap={self.gap:g}, k={self.k:g}, exponent={self.exponent:g}, "
                f"side={self.side!r})")

    def force(self, d, d_rate):
        p = np.maximum(self.sign * np.asarray(d, dtype=float) - self.gap, 0.0)
        return self.sign * self.k * p ** self.exponent

    def tangent(self, d, d_rate):
        d = np.asarray(d, dtype=float)
        p = np.maximum(self.sign * d - self.gap, 0.0)
        e = self.exponent
        kt = np.where(p > 0, self.k * e * p ** (e - 1.0), 0.0) if e > 1 else \
            np.where(p > 0, self.k, 0.0)
        return kt, np.zeros_like(d)

    def equivalent(self, mean, std, std_rate):
        mu = self.sign * mean                         # travel towards the stop ~ N(mu, std²)
        e = self.exponent
        if std <= 0:
            p = max(mu - self.gap, 0.0)
            k = self.k * e * p ** (e - 1.0) if p > 0 else 0.0
            return Equivalent(float(k), 0.0, float(self.sign * self.k * p**e))
        a = (self.gap - mu) / std                     # engagement in standard units
        over = mu - self.gap                          # p = max(u - gap, 0), u - gap ~ N(over, s)
        if e == 1.0:                                  # E[dF/dd] = k P(u > gap)
            k = self.k * (1.0 - normal_cdf(a))
        else:
            k = self.k * e * gaussian_positive_moment(over, std, e - 1.0)
        mean_p = gaussian_positive_moment(over, std, e)
        return Equivalent(float(k), 0.0, float(self.sign * self.k * mean_p))


class UnilateralTire(NonlinearElement):
    """A tire that can leave the road: the contact force cannot fall below zero.

    Attached to ``"tire.<w>.deflection"`` (compression positive), it replaces the model's
    linear tire (stiffness ``k`` [N/m], damping ``c`` [N s/m]) whose static load is
    ``static_load`` [N]: the dynamic force is ``F = max(k d + c d', -static_load)``.

    Parameters
    ----------
    k : float
        Tire stiffness [N/m], > 0.
    c : float
        Tire damping [N s/m], >= 0.
    static_load : float
        Static wheel load [N], > 0.

    Notes
    -----
    With ``u = k d + c d' ~ N(k m, k² s² + c² s_v²)`` and ``P = Pr(u > -static_load)`` (the
    probability of contact): ``k_eq = k P``, ``c_eq = c P``,
    ``E[F] = E[max(u, -W)] = mu_u + (-W - mu_u) Phi(a) + s_u phi(a)``, ``a = (-W - mu_u)/s_u``.

    Examples
    --------
    >>> tire = UnilateralTire(k=2.0e5, c=0.0, static_load=4000.0)
    >>> round(tire.equivalent(0.0, 0.02, 0.5).k / 2.0e5, 4)   # P(contact) at 1 sigma
    0.8413
    """

    replaces = "kc"

    def __init__(self, k: float, c: float, static_load: float):
        self.k = check_positive("k", k)
        self.c = _nonneg("c", c)
        self.static_load = check_positive("static_load", static_load)

    def __repr__(self) -> str:
        return f"UnilateralTire(k={self.k:g}, c={self.c:g}, static_load={self.static_load:g})"

    def force(self, d, d_rate):
        u = self.k * np.asarray(d, dtype=float) + self.c * np.asarray(d_rate, dtype=float)
        return np.maximum(u, -self.static_load)

    def tangent(self, d, d_rate):
        u = self.k * np.asarray(d, dtype=float) + self.c * np.asarray(d_rate, dtype=float)
        on = (u > -self.static_load).astype(float)
        return self.k * on, self.c * on

    def equivalent(self, mean, std, std_rate):
        mu = self.k * mean
        s = float(np.hypot(self.k * std, self.c * std_rate))
        W = self.static_load
        if s <= 0:
            on = float(mu > -W)
            return Equivalent(self.k * on, self.c * on, float(max(mu, -W)))
        a = (-W - mu) / s
        P = 1.0 - normal_cdf(a)
        mean_force = mu + (-W - mu) * normal_cdf(a) + s * normal_pdf(a)
        return Equivalent(float(self.k * P), float(self.c * P), float(mean_force))
