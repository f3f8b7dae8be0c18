"""Spectral moments of one-sided per-Hz PSDs and the rates and bandwidths built on them.

``lambda_i = integral_0^inf omega^i G(f) df`` with ``omega = 2 pi f`` [stress² (rad/s)^i], by
the trapezoidal rule on the given grid (any spacing), for any number of leading (design) axes.
Rice's rates: zero up-crossings ``nu_0 = sqrt(lambda_2/lambda_0) / 2pi``, peaks
``nu_p = sqrt(lambda_4/lambda_2) / 2pi`` [1/s]; bandwidth parameters
``alpha_i = lambda_i / sqrt(lambda_0 lambda_2i)`` (``alpha_2`` is the irregularity factor).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validate import as_frequency_grid, check_finite_array
from ..warnings import VarianceTruncationWarning, warn

__all__ = ["SpectralMoments", "spectral_moments"]

_TWO_PI = 2.0 * np.pi


def _ratio(num, den):
    num, den = np.asarray(num, float), np.asarray(den, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(den > 0, num / np.where(den > 0, den, 1.0), 0.0)


@dataclass(frozen=True)
class SpectralMoments:
    """Spectral moments ``lambda_0, lambda_1, lambda_2, lambda_4`` (arrays over designs).

    Attributes
    ----------
    m0, m1, m2, m4 : ndarray, shape (...)
        ``lambda_i`` [stress² (rad/s)^i]; ``m0`` is the variance.

    Examples
    --------
    Band-limited white noise on 5–10 Hz, by :func:`spectral_moments`:

    >>> import numpy as np
    >>> f = np.linspace(0.0, 20.0, 2001)
    >>> m = spectral_moments(f, np.where((f >= 5.0) & (f <= 10.0), 1e12, 0.0))  # Pa²/Hz
    >>> round(float(m.sigma) / 1e6, 4), round(float(m.nu0), 4), round(float(m.alpha2), 4)
    (2.2383, 7.6382, 0.9369)
    """

    m0: np.ndarray
    m1: np.ndarray
    m2: np.ndarray
    m4: np.ndarray

    @property
    def sigma(self) -> np.ndarray:
        """Standard deviation ``sqrt(lambda_0)`` [stress]."""
        return np.sqrt(self.m0)

    @property
    def nu0(self) -> np.ndarray:
        """Rate of zero up-crossings [1/s] (Rice); 0 for a vanishing PSD."""
        return np.sqrt(_ratio(self.m2, self.m0)) / _TWO_PI

    @property
    def nu_p(self) -> np.ndarray:
        """Rate of peaks (local maxima) [1/s] (Rice); 0 for a vanishing PSD."""
        return np.sqrt(_ratio(self.m4, self.m2)) / _TWO_PI

    @property
    def alpha1(self) -> np.ndarray:
        """Bandwidth parameter ``lambda_1 / sqrt(lambda_0 lambda_2)``."""
        return _ratio(self.m1, np.sqrt(self.m0 * self.m2))

    @property
    def alpha2(self) -> np.ndarray:
        """Irregularity factor ``lambda_2 / sqrt(lambda_0 lambda_4) = nu_0 / nu_p`` (1 for a
        narrow band)."""
        return _ratio(self.m2, np.sqrt(self.m0 * self.m4))

    def as_dict(self) -> dict[str, np.ndarray]:
        """The moments and the quantities built on them, by name.

        Returns
        -------
        dict of str to numpy.ndarray
            ``"m0", "m1", "m2", "m4"`` [stress² (rad/s)^i], ``"nu0", "nu_p"`` [1/s],
            ``"alpha1", "alpha2"`` [-].

        Examples
        --------
        >>> import numpy as np
        >>> f = np.linspace(0.0, 20.0, 2001)
        >>> m = spectral_moments(f, np.where((f >= 5.0) & (f <= 10.0), 1.0, 0.0))
        >>> sorted(m.as_dict())
        ['alpha1', 'alpha2', 'm0', 'm1', 'm2', 'm4', 'nu0', 'nu_p']
        """
        return {"m0": self.m0, "m1": self.m1, "m2": self.m2, "m4": self.m4, "nu0": self.nu0,
                "nu_p": self.nu_p, "alpha1": self.alpha1, "alpha2": self.alpha2}


def spectral_moments(f, psd, *, check_order: int | None = 4) -> SpectralMoments:
    """Spectral moments of one-sided per-Hz PSDs on a frequency grid.

    Parameters
    ----------
    f : array_like, shape (nf,)
        Frequencies [Hz], strictly increasing, >= 0 (any spacing).
    psd : array_like, shape (..., nf)
        One-sided PSDs [stress²/Hz] (``variance = integral_0^inf G df``); leading axes are
        designs, evaluated together.
    check_order : int or None
        Warn (:class:`~randvib.warnings.VarianceTruncationWarning`) when the power-law trend
        of the PSD at the top of the grid leaves more than 1 % of ``lambda_<check_order>``
        beyond it (or makes it diverge); None: no check.

    Returns
    -------
    SpectralMoments

    Examples
    --------
    A band-limited white PSD ``G = 1`` on 0–10 Hz (zero above, up to the grid's end at
    12 Hz): ``lambda_0 = 10``, ``nu_0 = 10/sqrt(3)`` Hz:

    >>> import numpy as np
    >>> f = np.linspace(0.0, 12.0, 24001)
    >>> m = spectral_moments(f, np.where(f <= 10.0, 1.0, 0.0))
    >>> round(float(m.m0), 3), round(float(m.nu0), 3)
    (10.0, 5.774)
    """
    f, G = _validated(f, psd)
    w = np.zeros(f.size)
    df = np.diff(f) / 2.0
    w[1:] += df
    w[:-1] += df
    omega = _TWO_PI * f
    m = {i: G @ (w * omega ** i) for i in (0, 1, 2, 4)}
    if check_order is not None:
        _check_tail(f, G, m[int(check_order)], int(check_order))
    return SpectralMoments(m[0], m[1], m[2], m[4])


def _validated(f, psd) -> tuple[np.ndarray, np.ndarray]:
    f = as_frequency_grid(f)
    if f.size < 2:
        raise ValueError(f"f: needs at least two frequencies, got {f.size}")
    G = check_finite_array("psd", psd)
    if G.ndim == 0 or G.shape[-1] != f.size:
        raise ValueError(f"psd: last axis must match f ({f.size} frequencies), got shape "
                         f"{G.shape}")
    scale = float(np.abs(G).max()) if G.size else 0.0
    if np.any(G < -1e-12 * max(scale, np.finfo(float).tiny)):
        raise ValueError(f"psd: must be >= 0 (a one-sided PSD), got min {G.min()!r}")
    return f, np.maximum(G, 0.0)


def _check_tail(f: np.ndarray, G: np.ndarray, total: np.ndarray, order: int) -> None:
    """Warn when the PSD's trend at the top of the grid leaves > 1 % of ``lambda_order``
    outside (power law fitted in log-log to the points within a factor 1.5 of ``f_max``)."""
    sel = np.flatnonzero(f >= f[-1] / 1.5)
    if sel.size < 4:
        sel = np.arange(max(f.size - 4, 0), f.size)
    ff = f[sel]
    if ff[0] <= 0 or ff[-1] / ff[0] < 1.0001:
        return
    gg = G[..., sel]
    good = np.all(gg > 0, axis=-1)            # a band-limited PSD (zeros at the top) is fine
    if not np.any(good):
        return
    lx = np.log(ff)
    lxc = lx - lx.mean()
    ly = np.log(np.where(gg > 0, gg, 1.0))
    my = ly.mean(axis=-1, keepdims=True)
    slope = (ly - my) @ lxc / (lxc @ lxc)
    fit = my + slope[..., None] * lxc                  # least squares in log-log
    good &= np.std(ly - fit, axis=-1) <= 1.5           # no trend (ripple, round-off): no check
    a = slope + order                                  # trend of omega^order G(f) ~ f^a
    edge_g = np.exp(fit[..., -1])                      # the trend's value at f_max
    edge = edge_g * (_TWO_PI * f[-1]) ** order * f[-1]
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        tail = np.where(a < -1.0, edge / (-a - 1.0), np.inf)
        frac = np.where(total > 0, tail / np.where(total > 0, total, 1.0), 0.0)
    diverging = good & ~np.isfinite(frac)
    truncated = good & np.isfinite(frac) & (frac > 0.01)
    if np.any(diverging) or np.any(truncated):
        n_all = int(np.size(good))
        parts = []
        if np.any(diverging):
            parts.append(f"diverges for {int(np.count_nonzero(diverging))} of {n_all} PSDs "
                         f"(log-log slope at {f[-1]:.4g} Hz up to "
                         f"{float(np.max(slope[diverging])):.2f}, >= {-order - 1})")
        if np.any(truncated):
            worst = float(np.max(np.where(truncated, frac, 0.0)))
            parts.append(f"has up to {100 * min(worst, 1.0):.1f} % beyond {f[-1]:.4g} Hz for "
                         f"{int(np.count_nonzero(truncated))} of {n_all} PSDs")
        warn(f"psd: spectral moment lambda_{order} " + "; ".join(parts) + ": the cycle "
             "rate and the damage depend on where the grid ends: widen the grid or "
             "band-limit the input", VarianceTruncationWarning)
