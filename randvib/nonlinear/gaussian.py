"""Expectations of a function of a Gaussian variable: the closure behind statistical
linearization.

For ``x ~ N(mean, std²)`` the equivalent linear gain of a law ``F(x)`` that minimises the mean
square error ``E[(F(x) - F̄ - k (x - mean))²]`` is ``k = E[F(x) (x - mean)] / std²``, which for a
piecewise-smooth ``F`` equals ``E[F'(x)]`` (Stein's lemma); the mean force is ``F̄ = E[F(x)]``.
References: Roberts & Spanos (1990) [roberts1990], ch. 5.
"""

from __future__ import annotations

import functools

import numpy as np
from scipy import special

__all__ = ["expectation", "normal_cdf", "normal_pdf"]



def normal_pdf(z):
    """Standard normal density ``exp(-z²/2) / sqrt(2 pi)`` (dimensionless)."""
    z = np.asarray(z, dtype=float)
    return np.exp(-0.5 * z * z) / np.sqrt(2.0 * np.pi)


def normal_cdf(z):
    """Standard normal distribution function ``Phi(z)`` (dimensionless)."""
    return special.ndtr(np.asarray(z, dtype=float))


@functools.lru_cache(maxsize=8)
def _hermite(n: int) -> tuple[np.ndarray, np.ndarray]:
    z, w = special.roots_hermitenorm(n)
    return z, w / np.sqrt(2.0 * np.pi)


def expectation(fun, mean: float, std: float, *, n: int = 96) -> float:
    """``E[fun(x)]`` for ``x ~ N(mean, std²)`` by ``n``-point Gauss–Hermite quadrature.

    Exact for polynomials of degree ``< 2 n``; use it for smooth laws (power-law bump stops),
    not across kinks (those have closed forms in :mod:`randvib.nonlinear.elements`).

    Examples
    --------
    >>> round(expectation(lambda x: x**4, 0.0, 2.0), 10)     # 3 std^4
    48.0
    """
    z, w = _hermite(int(n))
    return float(np.dot(w, fun(mean + std * z)))
