"""Wavenumber quadrature for layered pavements: Gauss–Legendre panels and Bessel tables.

The panels are graded geometrically towards ``k = 0`` (where the kernels vary on the scale
of the total depth) and uniform beyond, with a width that resolves the oscillation of the
Bessel factors for the farthest observation point. Bessel functions of integer order come
from forward recurrence where it is stable (``m <= x``) and from Miller's backward
recurrence elsewhere (scipy's ``jv`` is ~100x slower for these array sizes).
"""

from __future__ import annotations

import itertools

import numpy as np
from scipy import special

__all__ = ["bessel_table", "gauss_panels"]


def gauss_panels(k_max: float, width: float, *, order: int = 12, grading: int = 24,
                 refine: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Nodes and weights on ``[0, k_max]`` [rad/m].

    The first panel ``[0, width]`` is split geometrically (ratio 2, ``grading`` levels);
    panels of ``width`` follow up to ``k_max``. ``refine`` splits every panel into that
    many equal parts (for convergence checks).

    Examples
    --------
    >>> k, w = gauss_panels(10.0, 1.0)
    >>> bool(abs(np.sum(w * np.exp(-k)) - (1 - np.exp(-10.0))) < 1e-13)
    True
    """
    n_uniform = max(int(np.ceil(k_max / width)), 1)
    uniform = np.linspace(0.0, n_uniform * width, n_uniform + 1)
    graded = width * 2.0 ** -np.arange(grading, 0, -1)
    edges = np.concatenate([[0.0], graded, uniform[1:]])
    if refine > 1:
        fine = [np.linspace(a, b, refine + 1)[:-1] for a, b in itertools.pairwise(edges)]
        edges = np.concatenate([*fine, edges[-1:]])
    x, wx = np.polynomial.legendre.leggauss(order)
    a, b = edges[:-1, None], edges[1:, None]
    nodes = 0.5 * (b - a) * x[None, :] + 0.5 * (b + a)
    weights = 0.5 * (b - a) * wx[None, :]
    return nodes.ravel(), weights.ravel()


def bessel_table(m_max: int, x) -> np.ndarray:
    """``J_m(x)`` for ``m = 0..m_max`` and ``x >= 0`` (any shape): array (m_max + 1, *x.shape).

    Examples
    --------
    >>> x = np.array([0.0, 0.3, 5.0, 40.0])
    >>> bool(np.allclose(bessel_table(12, x), special.jv(np.arange(13)[:, None], x),
    ...                  rtol=1e-12, atol=1e-15))
    True
    """
    x = np.asarray(x, dtype=float)
    shape = x.shape
    x = x.ravel()
    out = np.zeros((m_max + 1, x.size))
    out[0] = special.j0(x)
    if m_max >= 1:
        out[1] = special.j1(x)
    if m_max >= 2:
        fwd = np.flatnonzero(x > m_max)
        if fwd.size:
            two_over_x = 2.0 / x[fwd]
            block = np.empty((m_max + 1, fwd.size))
            block[:2] = out[:2, fwd]
            for m in range(1, m_max):
                np.multiply(block[m], m * two_over_x, out=block[m + 1])
                block[m + 1] -= block[m - 1]
            out[:, fwd] = block
        bwd = np.flatnonzero((x <= m_max) & (x > 0))
        if bwd.size:
            out[:, bwd] = _miller(m_max, x[bwd])
    return out.reshape((m_max + 1, *shape))


def _miller(m_max: int, x: np.ndarray) -> np.ndarray:
    """Backward recurrence from ``m_start`` well above ``max(m_max, x)``, normalised by
    ``J0 + 2 sum J_2j = 1``."""
    start = int(m_max + 20 + 2 * np.sqrt(m_max + 20)) + int(np.max(x))
    start += start % 2
    jp = np.zeros_like(x)
    jm = np.full_like(x, 1e-300)
    out = np.zeros((m_max + 1, x.size))
    norm = np.zeros_like(x)
    for m in range(start, 0, -1):
        jmm = 2.0 * m / x * jm - jp                        # J_{m-1}
        jp, jm = jm, jmm
        if m - 1 <= m_max:
            out[m - 1] = jm
        if (m - 1) % 2 == 0:
            norm += jm if m - 1 == 0 else 2.0 * jm
        big = np.abs(jm) > 1e250                           # rescale to avoid overflow
        if np.any(big):
            s = np.where(big, 1e-250, 1.0)
            jm, jp, norm = jm * s, jp * s, norm * s
            out *= s
    return out / norm
