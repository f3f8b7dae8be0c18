"""Spectral representation of coherent road tracks: random harmonic coefficients with a target
PSD and coherence, and the FFT grid on which they are summed by an inverse real FFT.

For ``T`` parallel tracks with the one-sided PSD ``Gd(n)`` [m³] and the coherence matrix
``Gamma(n)`` between them, coefficients ``Z_k`` (one row per frequency ``n_k`` spaced ``dn``)
with ``E[Z_k Z_k^H] = 2 dn Gamma(n_k) Gd(n_k)`` make ``xi_j(x) = Re sum_k Z_kj e^{i 2 pi n_k x}``
a set of profiles with that PSD and coherence (Shinozuka & Deodatis 1991).

References
----------
Shinozuka & Deodatis (1991) [shinozuka1991].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .excitation import track_coherence_matrix
from .psd import RoadPSD

__all__ = ["FFTGrid", "spectral_coefficients", "track_spectral_matrix"]

_TWO_PI = 2.0 * np.pi


def track_spectral_matrix(road: RoadPSD, n, tracks, coherence) -> np.ndarray:
    """``Gamma(n) Gd(n)`` (nk, T, T) [m³]: the spectral matrix of ``T`` tracks at lateral
    positions ``tracks`` [m], at spatial frequencies ``n`` [cycles/m]."""
    gd = road(n)
    gam = track_coherence_matrix(n, np.asarray(tracks), coherence, road)
    return gam * gd[:, None, None]


def _factor(G: np.ndarray) -> np.ndarray:
    """``L`` with ``L L^H = G`` for Hermitian PSD ``G`` (nk, T, T) (eigen-based: allows rank
    deficiency, e.g. fully correlated or shifted tracks)."""
    lam, V = np.linalg.eigh(G)
    return V * np.sqrt(np.clip(lam, 0.0, None))[:, None, :]


def spectral_coefficients(road: RoadPSD, n, dn: float, tracks, coherence, rng, *,
                          gaussian: bool = True) -> np.ndarray:
    """Complex harmonic coefficients ``Z`` (nk, T) of ``T`` coherent tracks at ``n``.

    ``E[Z Z^H] = 2 dn Gamma(n) Gd(n)`` so that ``Re sum_k Z_k e^{i 2 pi n_k x}`` has the
    one-sided PSD ``Gd`` on every track and the coherence ``Gamma`` between them.

    Parameters
    ----------
    road : RoadPSD
        Target PSD ``Gd(n)`` [m³] (one-sided per cycle/m).
    n : array_like (nk,)
        Spatial frequencies [cycles/m].
    dn : float
        Bandwidth each frequency stands for [cycles/m].
    tracks : sequence of float
        Lateral positions of the tracks [m].
    coherence : Coherence
        Coherence between tracks.
    rng : numpy.random.Generator
        Random source.
    gaussian : bool
        ``True``: complex Gaussian coefficients (random amplitudes); ``False``: the
        deterministic amplitudes with independent uniform phases of the spectral
        representation.

    Returns
    -------
    ndarray (nk, T), complex
        Coefficients [m].

    Examples
    --------
    >>> import numpy as np
    >>> from randvib.road import ISO8608, FullyCorrelated
    >>> Z = spectral_coefficients(ISO8608("C"), [0.1], 0.01, [0.0], FullyCorrelated(),
    ...                           np.random.default_rng(0), gaussian=False)
    >>> bool(np.isclose(abs(Z[0, 0]) ** 2, 2 * 0.01 * 256e-6))
    True
    """
    L = _factor(track_spectral_matrix(road, n, tracks, coherence))    # (nk, T, T)
    shape = (np.size(n), len(tracks))
    if gaussian:
        e = (rng.normal(size=shape) + 1j * rng.normal(size=shape)) / np.sqrt(2.0)
    else:
        e = np.exp(1j * rng.uniform(0.0, _TWO_PI, shape))
    return np.sqrt(2.0 * dn) * np.einsum("kjm,km->kj", L, e)


@dataclass(frozen=True)
class FFTGrid:
    """The FFT grid of an ``"ifft"`` synthesis: ``nfft`` samples ``dx`` apart [m], spatial
    frequencies ``n = k / (nfft dx)`` [cycles/m] and the mask ``band`` of the synthesized ones.

    The band never holds the zero frequency (a profile has no mean) nor the Nyquist bin, whose
    coefficient an inverse real FFT would keep only in its real part (half the variance).
    """

    nfft: int
    dx: float
    n: np.ndarray
    band: np.ndarray

    @classmethod
    def covering(cls, points: int, dx: float, n_min: float, n_max: float) -> FFTGrid:
        """The power-of-two grid of at least ``points`` samples, band ``[n_min, n_max]``."""
        nfft = int(2 ** np.ceil(np.log2(points)))
        n = np.fft.rfftfreq(nfft, dx)
        band = (n >= n_min) & (n <= n_max) & (n > 0) & (np.arange(n.size) < nfft // 2)
        return cls(nfft, float(dx), n, band)

    @property
    def dn(self) -> float:
        """Spacing of the spatial frequencies [cycles/m]."""
        return float(self.n[1])

    def series(self, coef: np.ndarray, points: int) -> np.ndarray:
        """The first ``points`` samples of ``Re sum_k coef_k e^{i 2 pi n_k x}`` (last axis).

        ``irfft`` computes ``(1/nfft) sum_k c_k e^{...}`` with the ``k > 0`` terms doubled as
        the real part, so ``coef`` is scaled by ``nfft/2``.
        """
        return np.fft.irfft(coef * (self.nfft / 2.0), n=self.nfft, axis=-1)[..., :points]
