"""Cycle distributions: expected cycle rate and amplitude PDF as a Weibull mixture.

Every spectral method of :mod:`randvib.fatigue` ends in the same object: cycles at an expected
rate ``nu_c`` [1/s] whose stress amplitudes ``S`` have the density

    p(S) = sum_c w_c (beta_c / lambda_c) (S / lambda_c)^(beta_c - 1) exp(-(S / lambda_c)^beta_c)

(a Rayleigh component of standard deviation ``sigma`` is ``beta = 2, lambda = sqrt(2) sigma``;
an exponential of mean ``q`` is ``beta = 1, lambda = q``). For an S–N curve made of power-law
pieces ``N = C_i S^-k_i`` on ``[S_lo, S_hi)`` the expected damage rate is then exact:

    D = nu_c sum_c w_c sum_i (lambda_c^k_i / C_i) Gamma(1 + k_i/beta_c)
        [Q(1 + k_i/beta_c, (S_lo/lambda_c)^beta_c) - Q(1 + k_i/beta_c, (S_hi/lambda_c)^beta_c)]

with ``Q`` the regularised upper incomplete gamma function. All arrays carry any leading
(design) axes: ``rate`` (...), ``weights`` and ``scales`` (..., n_components).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import special

from .meanstress import MeanStress
from .sn import SNCurve

__all__ = ["CycleDistribution"]


@dataclass(frozen=True)
class CycleDistribution:
    """Cycle rate and Weibull-mixture amplitude PDF implied by a spectral method.

    Attributes
    ----------
    rate : ndarray, shape (...)
        Expected number of cycles per second [1/s].
    weights : ndarray, shape (..., n)
        Mixture weights (sum 1 over the last axis).
    scales : ndarray, shape (..., n)
        Weibull scales ``lambda`` [stress] of the components.
    shapes : ndarray, shape (..., n)
        Weibull shapes ``beta`` of the components.
    method : str
        The spectral method that produced it.

    Examples
    --------
    Band-limited white stress noise on 5–10 Hz (σ = 2.24 MPa): the narrowband distribution
    is one Rayleigh component (Weibull shape 2, scale √2 σ) at the rate ν0 = 7.64 Hz:

    >>> import numpy as np
    >>> from randvib.fatigue import cycle_distribution
    >>> f = np.linspace(0.0, 20.0, 2001)
    >>> psd = np.where((f >= 5.0) & (f <= 10.0), 1e12, 0.0)            # Pa²/Hz
    >>> d = cycle_distribution(f, psd, "narrowband")
    >>> round(float(d.rate), 3), d.shapes.tolist(), round(float(d.scales[0]) / 1e6, 4)
    (7.638, [2.0], 3.1654)
    """

    rate: np.ndarray
    weights: np.ndarray
    scales: np.ndarray
    shapes: np.ndarray
    method: str

    def pdf(self, amplitude) -> np.ndarray:
        """Amplitude PDF ``p(S)`` [1/stress] at amplitudes ``S`` (1-D, >= 0).

        Parameters
        ----------
        amplitude : array_like
            Stress amplitudes [stress], 1-D, finite and >= 0.

        Returns
        -------
        numpy.ndarray
            The PDF [1/stress], shape (..., nS) (leading axes: designs).

        Examples
        --------
        >>> import numpy as np
        >>> d = CycleDistribution(np.array(1.0), np.array([1.0]), np.array([2.0]),
        ...                       np.array([2.0]), "narrowband")       # Rayleigh, scale 2
        >>> float(d.pdf([2.0])[0])                                      # (2 S / 4) e^{-1}
        0.36787944117144233
        """
        S = np.asarray(amplitude, dtype=float)
        if S.ndim != 1 or np.any(~np.isfinite(S)) or np.any(S < 0):
            raise ValueError("amplitude: must be a 1-D array of finite values >= 0, "
                             f"got {amplitude!r}")
        lam = self.scales[..., None, :]                                  # (..., 1, n)
        beta = self.shapes[..., None, :]
        ok = lam > 0
        lam_safe = np.where(ok, lam, 1.0)
        z = S[:, None] / lam_safe                                         # (..., nS, n)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            comp = beta / lam_safe * z ** (beta - 1.0) * np.exp(-(z ** beta))
        comp = np.where(ok & np.isfinite(comp), comp, 0.0)
        return np.einsum("...sn,...n->...s", comp, self.weights)

    def damage_rate(self, curve: SNCurve, mean_stress: MeanStress | None = None) -> np.ndarray:
        """Expected Miner damage per second [1/s] on ``curve`` (amplitude-based).

        Exact (incomplete gamma functions) for any piecewise curve; with a Walker mean-stress
        correction, whose equivalent amplitude is not proportional to the amplitude, the
        damage integral is evaluated by adaptive quadrature (``scipy.integrate.quad_vec``,
        relative tolerance 1e-10).

        Parameters
        ----------
        curve : SNCurve
            Amplitude-based S–N curve.
        mean_stress : MeanStress, optional
            Mean-stress correction of the amplitudes.

        Returns
        -------
        numpy.ndarray
            Damage per second [1/s], shape of :attr:`rate`.

        Examples
        --------
        Rayleigh amplitudes of scale √2 σ at rate ν0 on ``N = C S^-k``:
        ``D = ν0 (√2 σ)^k Γ(1 + k/2) / C``:

        >>> import math
        >>> import numpy as np
        >>> d = CycleDistribution(np.array(2.0), np.array([1.0]), np.array([10.0]),
        ...                       np.array([2.0]), "narrowband")
        >>> D = float(d.damage_rate(SNCurve(1e9, 3.0)))
        >>> bool(np.isclose(D, 2.0 * 10.0 ** 3 * math.gamma(2.5) / 1e9, rtol=1e-12))
        True
        """
        if not isinstance(curve, SNCurve):
            raise TypeError(f"curve: must be an SNCurve, got {curve!r}")
        if mean_stress is not None and not isinstance(mean_stress, MeanStress):
            raise TypeError(f"mean_stress: must be a MeanStress, got {mean_stress!r}")
        if mean_stress is None or mean_stress.is_linear:
            if mean_stress is not None:
                curve = curve.scaled(mean_stress.factor)
            per_cycle = self._mean_damage_per_cycle(curve)
        else:
            per_cycle = self._walker_damage_per_cycle(curve, mean_stress)
        return self.rate * per_cycle

    def _mean_damage_per_cycle(self, curve: SNCurve) -> np.ndarray:
        """``E[1/N(S)]`` over the amplitude PDF (exact)."""
        lam = self.scales
        beta = self.shapes
        ok = lam > 0
        lam_safe = np.where(ok, lam, 1.0)
        total = np.zeros(np.shape(lam))
        for lo, hi, C, k in curve.segments():
            a = 1.0 + k / beta
            q_lo = special.gammaincc(a, (lo / lam_safe) ** beta) if lo > 0 else 1.0
            q_hi = special.gammaincc(a, (hi / lam_safe) ** beta) if np.isfinite(hi) else 0.0
            with np.errstate(over="ignore"):
                scale = np.exp(k * np.log(lam_safe) - np.log(C) + special.gammaln(a))
            total = total + scale * (q_lo - q_hi)
        total = np.where(ok, total, 0.0)
        return np.sum(self.weights * total, axis=-1)

    def _walker_damage_per_cycle(self, curve: SNCurve, ms: MeanStress) -> np.ndarray:
        """``E[1/N(S_ar(S))]`` with the Walker equivalent amplitude (adaptive quadrature).

        In ``u = (S/lambda)^beta`` each component has density ``e^-u``; the S–N breakpoints are
        mapped to ``u`` once (bisection on the monotone ``S_ar(S)``), so each integration
        interval is smooth inside and ``t in [0, 1]`` spans it for every component at once.
        """
        lam = np.asarray(self.scales, dtype=float)
        beta = self.shapes
        ok = lam > 0
        lam_safe = np.where(ok, lam, 1.0)
        total = np.zeros(lam.shape)
        for lo, hi, C, k in curve.segments():
            u_lo = (_walker_inverse(ms, lo) / lam_safe) ** beta
            finite = np.isfinite(hi)
            u_hi = (_walker_inverse(ms, hi) / lam_safe) ** beta if finite else None

            def integrand(t, u_lo=u_lo, u_hi=u_hi, C=C, k=k, finite=finite):
                if finite:
                    u, du = u_lo + (u_hi - u_lo) * t, u_hi - u_lo
                else:
                    if t >= 1.0:
                        return np.zeros(lam.shape)
                    u, du = u_lo + t / (1.0 - t), 1.0 / (1.0 - t) ** 2
                S = lam_safe * u ** (1.0 / beta)
                Sar = ms.equivalent_amplitude(S)
                # normalised by lambda^k Gamma(1 + k/beta) so that every entry is O(1)
                with np.errstate(over="ignore", under="ignore"):
                    val = np.exp(k * (np.log(np.maximum(Sar, 1e-300)) - np.log(lam_safe))
                                 - special.gammaln(1.0 + k / beta) - u) * du
                return np.where(np.isfinite(val), val, 0.0)

            from scipy import integrate  # deferred: ~0.15 s to import
            piece, _ = integrate.quad_vec(integrand, 0.0, 1.0, epsrel=1e-10, epsabs=0.0,
                                          norm="max")
            ref = np.exp(k * np.log(lam_safe) - np.log(C) + special.gammaln(1.0 + k / beta))
            total = total + piece * ref
        total = np.where(ok, total, 0.0)
        return np.sum(self.weights * total, axis=-1)


def _walker_inverse(ms: MeanStress, S_ar: float) -> float:
    """The amplitude ``S`` with ``S_ar(S) = S_ar`` (bisection; ``S_ar`` increases with S)."""
    if S_ar <= 0:
        return 0.0
    if not np.isfinite(S_ar):
        return np.inf
    lo, hi = 0.0, S_ar          # S_ar(S) >= S for a tensile mean, so S <= S_ar
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if ms.equivalent_amplitude(mid) < S_ar:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-15 * hi:
            break
    return 0.5 * (lo + hi)
