"""The spectral fatigue methods: cycle rate and amplitude PDF from the spectral moments.

Each method maps :class:`~randvib.fatigue.moments.SpectralMoments` to a
:class:`~randvib.fatigue.cycles.CycleDistribution` (cycle rate and a Weibull mixture of
amplitudes, ``sigma = sqrt(lambda_0)``):

``narrowband`` (Rice; Bendat 1964)
    Rayleigh(sigma) at ``nu_0``: ``D = nu_0 (sqrt2 sigma)^k Gamma(1 + k/2) / C``.
``wirsching_light`` (1980)
    the narrow-band distribution at ``rho nu_0``, ``rho = a + (1 - a)(1 - eps)^b``,
    ``a = 0.926 - 0.033 k``, ``b = 1.587 k - 2.323``, ``eps = sqrt(1 - alpha_2²)``: the
    correction depends on the S–N slope ``k`` (that of the upper segment).
``dirlik`` (1985)
    exponential + two Rayleigh components at ``nu_p``.
``tovo_benasciutti`` (2005 improved weight ``b``)
    ``D = [b + (1 - b) alpha_2^(k-1)] D_NB``, i.e. a share ``b`` of narrow-band cycles at
    ``nu_0`` and ``1 - b`` of range-counted cycles (Rayleigh(alpha_2 sigma) at ``nu_p``):
    rate ``b nu_0 + (1 - b) nu_p``.
``zhao_baker`` (1992, method 1)
    Weibull(a, b) + Rayleigh at ``nu_p``.

A degenerate spectrum (``alpha_2 = 1`` to round-off: one spectral line) gives the narrow-band
limit for every method; a vanishing PSD gives zero cycles.

References
----------
* Rice (1944) [rice1944]: crossing and peak rates.
* Bendat (1964) [bendat1964]: the narrow-band (Rayleigh) method.
* Wirsching & Light (1980) [wirsching1980].
* Dirlik (1985) [dirlik1985].
* Benasciutti & Tovo (2005) [benasciutti2005].
* Zhao & Baker (1992) [zhao1992].
* Zorman, Slavič & Boltežar (2023) [zorman2023]: the review and its FLife package.
"""

from __future__ import annotations

import numpy as np
from scipy import special

from .cycles import CycleDistribution
from .moments import SpectralMoments

__all__ = ["METHODS", "distribution_from_moments"]

METHODS = ("narrowband", "wirsching_light", "dirlik", "tovo_benasciutti", "zhao_baker")

_SQRT2 = np.sqrt(2.0)
_DEGENERATE = 1e-10          # 1 - alpha_2 below this: a single spectral line


def _narrowband(m: SpectralMoments, k):
    sig = m.sigma
    return m.nu0, [(1.0, _SQRT2 * sig, 2.0)]


def _wirsching_light(m: SpectralMoments, k):
    if k is None:
        raise ValueError("k: the Wirsching-Light correction depends on the S-N slope k")
    a = 0.926 - 0.033 * k
    b = 1.587 * k - 2.323
    eps = np.sqrt(np.maximum(1.0 - m.alpha2 ** 2, 0.0))
    rho = a + (1.0 - a) * (1.0 - eps) ** b
    return rho * m.nu0, [(1.0, _SQRT2 * m.sigma, 2.0)]


def _dirlik(m: SpectralMoments, k):
    a2 = m.alpha2
    xm = m.m1 / m.m0 * np.sqrt(m.m2 / m.m4)
    G1 = 2.0 * (xm - a2 ** 2) / (1.0 + a2 ** 2)
    R = (a2 - xm - G1 ** 2) / (1.0 - a2 - G1 + G1 ** 2)
    G2 = (1.0 - a2 - G1 + G1 ** 2) / (1.0 - R)
    G3 = 1.0 - G1 - G2
    Q = 1.25 * (a2 - G3 - G2 * R) / G1
    sig = m.sigma
    return m.nu_p, [(G1, np.abs(Q) * sig, 1.0), (G2, _SQRT2 * np.abs(R) * sig, 2.0),
                    (G3, _SQRT2 * sig, 2.0)]


def _tovo_benasciutti(m: SpectralMoments, k):
    a1, a2 = m.alpha1, m.alpha2
    b = (a1 - a2) * (1.112 * (1.0 + a1 * a2 - (a1 + a2)) * np.exp(2.11 * a2) + (a1 - a2)) \
        / (a2 - 1.0) ** 2
    nb_rate, rc_rate = b * m.nu0, (1.0 - b) * m.nu_p
    rate = nb_rate + rc_rate
    sig = m.sigma
    return rate, [(nb_rate / rate, _SQRT2 * sig, 2.0),
                  (rc_rate / rate, _SQRT2 * a2 * sig, 2.0)]


def _zhao_baker(m: SpectralMoments, k):
    a2 = m.alpha2
    a = 8.0 - 7.0 * a2
    b = np.where(a2 < 0.9, 1.1, 1.1 + 9.0 * (a2 - 0.9))
    w = (1.0 - a2) / (1.0 - np.sqrt(2.0 / np.pi) * special.gamma(1.0 + 1.0 / b)
                      * a ** (-1.0 / b))
    sig = m.sigma
    # w (a b / sigma)(S/sigma)^(b-1) exp(-a (S/sigma)^b): Weibull of scale sigma a^(-1/b)
    return m.nu_p, [(w, sig * a ** (-1.0 / b), b), (1.0 - w, _SQRT2 * sig, 2.0)]


# index of each method's Rayleigh component of standard deviation sigma
_RAYLEIGH_COMPONENT = {"narrowband": 0, "wirsching_light": 0, "dirlik": 2,
                       "tovo_benasciutti": 0, "zhao_baker": 1}

_BUILDERS = {"narrowband": _narrowband, "wirsching_light": _wirsching_light,
             "dirlik": _dirlik, "tovo_benasciutti": _tovo_benasciutti,
             "zhao_baker": _zhao_baker}


def distribution_from_moments(moments: SpectralMoments, method: str = "dirlik",
                              k: float | None = None) -> CycleDistribution:
    """Cycle rate and amplitude PDF of ``method`` for the given spectral moments.

    Parameters
    ----------
    moments : SpectralMoments
        From :func:`~randvib.fatigue.moments.spectral_moments` (any leading shape).
    method : str
        One of :data:`METHODS`.
    k : float, optional
        S–N inverse slope (needed by ``"wirsching_light"`` only).

    Returns
    -------
    CycleDistribution

    Examples
    --------
    Moments computed once serve every method (and every design along the leading axes):

    >>> import numpy as np
    >>> from randvib.fatigue import SNCurve, spectral_moments
    >>> f = np.linspace(0.0, 50.0, 1001)
    >>> m = spectral_moments(f, np.where((f > 2.0) & (f < 30.0), 1.0, 0.0))
    >>> curve = SNCurve(C=1e10, k=3.0)
    >>> d = {name: distribution_from_moments(m, name, k=3.0).damage_rate(curve)
    ...      for name in METHODS}
    >>> bool(max(d.values()) == d["narrowband"])      # the narrow-band bound
    True
    """
    name = str(method).lower()
    if name not in _BUILDERS:
        raise ValueError(f"method: must be one of {METHODS}, got {method!r}")
    shape = np.shape(moments.m0)
    live = np.asarray(moments.m0 > 0) & np.asarray(moments.m2 > 0) & np.asarray(moments.m4 > 0)
    degenerate = live & (np.asarray(moments.alpha2) >= 1.0 - _DEGENERATE)
    regular = live & ~degenerate
    # evaluate the method on safe stand-in moments where it is undefined, then substitute
    safe = SpectralMoments(*(np.where(regular, getattr(moments, n), s) for n, s in
                             (("m0", 1.0), ("m1", 1.0), ("m2", 1.0), ("m4", 2.0))))
    with np.errstate(divide="ignore", invalid="ignore"):
        rate, comps = _BUILDERS[name](safe, k)
    nb_rate, nb_comps = _narrowband(moments, k)
    n = len(comps)
    weights = np.zeros((*shape, n))
    scales = np.zeros((*shape, n))
    shapes = np.zeros((*shape, n))
    for i, (w, lam, beta) in enumerate(comps):
        weights[..., i] = np.where(regular, w, 0.0)
        scales[..., i] = np.where(regular, lam, 0.0)
        shapes[..., i] = beta
    # the narrow-band limit: the method's Rayleigh(sigma) component carries every cycle
    ray = _RAYLEIGH_COMPONENT[name]
    weights[..., ray] = np.where(degenerate, 1.0, weights[..., ray])
    scales[..., ray] = np.where(degenerate, nb_comps[0][1], scales[..., ray])
    rate = np.where(regular, rate, np.where(degenerate, nb_rate, 0.0))
    return CycleDistribution(rate=rate, weights=weights, scales=scales, shapes=shapes,
                             method=name)
