"""Gaussian expectations used across randvib: the standard normal density and distribution,
and the moments ``E[|X|^b]`` and ``E[max(X, 0)^b]`` of ``X ~ N(mean, std²)`` in closed form
(pavement damage laws of the random critical strains; the Gaussian-closure gains of nonlinear
elements). References: Winkelbauer (2012) [winkelbauer2012].
"""

from __future__ import annotations

import numpy as np
from scipy import special

from ._validate import check_finite_array, check_positive

__all__ = ["gaussian_abs_moment", "gaussian_positive_moment", "normal_cdf", "normal_pdf"]


def normal_pdf(z):
    """Standard normal density ``exp(-z²/2) / sqrt(2 pi)``.

    Parameters
    ----------
    z : array_like
        Standard normal values [-].

    Returns
    -------
    numpy.ndarray
        The density [-].

    Examples
    --------
    >>> round(float(normal_pdf(0.0)), 6)
    0.398942
    """
    z = np.asarray(z, dtype=float)
    return np.exp(-0.5 * z * z) / np.sqrt(2.0 * np.pi)


def normal_cdf(z):
    """Standard normal distribution function ``Phi(z)``.

    Parameters
    ----------
    z : array_like
        Standard normal values [-].

    Returns
    -------
    numpy.ndarray
        ``P(Z <= z)`` [-].

    Examples
    --------
    >>> round(float(normal_cdf(-1.0)), 6)
    0.158655
    """
    return special.ndtr(np.asarray(z, dtype=float))


def _inputs(mean, std, b):
    mu = check_finite_array("mean", mean)
    sd = check_finite_array("std", std)
    if np.any(sd < 0):
        raise ValueError(f"std: must be >= 0, got min {sd.min()!r}")
    b = check_positive("b", b)
    return [*np.broadcast_arrays(mu, sd), b]


def gaussian_abs_moment(mean, std, b: float) -> np.ndarray:
    """``E[|X|^b]`` of ``X ~ N(mean, std²)``, exact (Winkelbauer 2012, eq. 18):

    ``std^b 2^(b/2) Gamma((b+1)/2) / sqrt(pi) 1F1(-b/2; 1/2; -mean²/(2 std²))``
    (Winkelbauer (2012) [winkelbauer2012]).

    Parameters
    ----------
    mean, std : array_like
        Mean and standard deviation of ``X`` (broadcast), ``std >= 0``.
    b : float
        Exponent, > 0.

    Returns
    -------
    numpy.ndarray
        The moment, broadcast shape of ``mean`` and ``std``.

    Examples
    --------
    >>> round(float(gaussian_abs_moment(1.0, 0.1, 4.0)), 12)     # 1 + 6 s² + 3 s⁴
    1.0603
    """
    mu, sd, b = _inputs(mean, std, b)
    out = np.abs(mu) ** b
    live = sd > 0
    s = np.where(live, sd, 1.0)
    m2 = (mu / s) ** 2
    val = s ** b * 2.0 ** (b / 2) * special.gamma((b + 1) / 2) / np.sqrt(np.pi) \
        * special.hyp1f1(-b / 2, 0.5, -m2 / 2)
    return np.where(live, val, out)


def gaussian_positive_moment(mean, std, b: float) -> np.ndarray:
    """``E[max(X, 0)^b]`` of ``X ~ N(mean, std²)``, exact:

    ``std^b Gamma(b+1) / sqrt(2 pi) exp(-m²/4) D_{-b-1}(-m)`` with ``m = mean/std`` and
    ``D`` the parabolic cylinder function (for ``m > 25``, where ``P(X < 0) < 1e-137``,
    :func:`gaussian_abs_moment`).

    Parameters
    ----------
    mean, std : array_like
        Mean and standard deviation of ``X`` (broadcast), ``std >= 0``.
    b : float
        Exponent, > 0.

    Returns
    -------
    numpy.ndarray
        The moment, broadcast shape of ``mean`` and ``std``.

    Examples
    --------
    >>> round(float(gaussian_positive_moment(0.0, 1.0, 2.0)), 12)   # half of E[X²]
    0.5
    """
    mu, sd, b = _inputs(mean, std, b)
    out = np.maximum(mu, 0.0) ** b
    live = sd > 0
    s = np.where(live, sd, 1.0)
    m = np.clip(mu / s, -25.0, 25.0)
    with np.errstate(under="ignore"):
        val = s ** b * special.gamma(b + 1) / np.sqrt(2 * np.pi) * np.exp(-m * m / 4) \
            * special.pbdv(-b - 1, -m)[0]
    far = live & (mu / s > 25.0)
    if np.any(far):
        val = np.where(far, gaussian_abs_moment(mu, s, b), val)
    return np.where(live, val, out)
