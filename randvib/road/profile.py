"""Road profiles: synthesis from a PSD model (one or more coherent tracks), Welch PSD estimate,
ISO 8608 class estimation; the International Roughness Index lives in :mod:`randvib.road.iri`
(re-exported here).

Synthesis methods (``method=``), all reproducible through ``rng``:

``"harmonic"``
    Deterministic amplitudes and random phases (the heavy vehicle–pavement model, eq. 15–17):
    ``xi(x) = sum_k sqrt(2 Gd(n_k) dn) cos(2 pi n_k x + phi_k)`` with ``phi_k`` uniform; for
    several tracks the spectral-representation form of Shinozuka & Deodatis (1991)
    (:mod:`randvib.road.spectral`):
    ``xi_j = sum_m sum_k |L_jm| sqrt(2 dn) cos(2 pi n_k x + arg L_jm + phi_mk)`` with
    ``L L^H = Gamma(n_k) Gd(n_k)``.
``"gaussian"``
    Harmonic superposition with Gaussian amplitudes (Kim, Kawatani & Lee 1997, eq. 42, with the
    variance set so that the one-sided PSD equals the model): complex Gaussian coefficients
    ``Z_k`` with ``E[Z Z^H] = 2 dn Gamma Gd``, ``xi = Re sum_k Z_k e^{i 2 pi n_k x}``.
``"ifft"``
    The Gaussian form on the FFT grid ``n_k = k / length``, evaluated by an inverse real FFT
    (fast for long profiles; periodic with period ``length``).
``"filtered-white-noise"``
    Xia et al. (2015) eq. 3 for a :class:`~randvib.road.psd.FilteredWhiteNoise` road, discretised
    exactly: ``xi_{i+1} = e^{-2 pi n00 dx} xi_i + sigma sqrt(1 - e^{-4 pi n00 dx}) eps_i``
    (the Ornstein–Uhlenbeck process sampled without error), single or uncorrelated tracks.

The harmonic methods use ``n_harmonics`` frequencies, one per equal band of the synthesis
range, jittered uniformly inside its band (so that the profile does not repeat).

References
----------
The heavy vehicle–pavement paper [elevendof]; Kim, Kawatani & Lee (1997) [kim1997]; Xia et al.
(2015) [xia2015].
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import cast

import numpy as np

from .._budget import check_memory
from .._validate import check_finite_array, check_positive
from ..estimate import welch_spectrum
from ..spectra import Spectrum
from .coherence import Coherence, FullyCorrelated, Uncorrelated
from .iri import GOLDEN_CAR, golden_car_matrices, iri  # noqa: F401  (kept importable here)
from .psd import ISO8608, FilteredWhiteNoise, RoadPSD, iso_class
from .spectral import FFTGrid, spectral_coefficients

__all__ = [
    "ISOClassEstimate",
    "Profile",
    "estimate_iso_class",
    "iri",
    "synthesize",
    "welch_psd",
]

_TWO_PI = 2.0 * np.pi
METHODS = ("harmonic", "gaussian", "ifft", "filtered-white-noise")


@dataclass
class Profile:
    """Road heights on a uniform grid: ``heights[j, i]`` at ``x[i]`` on track ``j`` [m].

    ``track_y`` are the tracks' lateral positions [m] (y to the left). ``n_band`` is the
    spatial-frequency band [cycles/m] the synthesis covered (None for measured profiles).

    Parameters
    ----------
    x : numpy.ndarray
        Uniformly spaced positions [m], shape (nx,).
    heights : numpy.ndarray
        Heights [m], shape (tracks, nx) (or (nx,) for one track).
    track_y : tuple of float
        Lateral position of each track [m].
    n_band : tuple of float, optional
        Band covered by a synthesis [cycles/m].
    method : str
        How the profile was made (``"measured"``, ``"harmonic"``, ...).
    meta : dict
        Free-form metadata (file name, units, ...).

    Examples
    --------
    >>> import numpy as np
    >>> prof = Profile(np.arange(0.0, 10.0, 0.5), np.zeros(20))
    >>> prof.heights.shape, prof.dx, prof.length
    ((1, 20), 0.5, 9.5)
    """

    x: np.ndarray
    heights: np.ndarray
    track_y: tuple[float, ...] = (0.0,)
    n_band: tuple[float, float] | None = None
    method: str = "measured"
    meta: dict = field(default_factory=dict)

    def __post_init__(self):
        self.x = check_finite_array("x", self.x, ndim=1)
        h = check_finite_array("heights", self.heights)
        if h.ndim == 1:
            h = h[None, :]
        if h.ndim != 2 or h.shape[1] != self.x.size:
            raise ValueError(f"heights: expected shape (tracks, {self.x.size}), got {h.shape}")
        self.heights = h
        if len(self.track_y) != h.shape[0]:
            raise ValueError(f"track_y: expected {h.shape[0]} entries, got {len(self.track_y)}")
        _uniform_spacing(self.x)

    @property
    def dx(self) -> float:
        """Sample spacing [m]."""
        return float(self.x[1] - self.x[0])

    @property
    def length(self) -> float:
        """Profile length [m]."""
        return float(self.x[-1] - self.x[0])

    def welch(self, nperseg: int | None = None) -> Spectrum:
        """Welch estimate of the tracks' spectral matrix, one-sided per cycle/m.

        The returned :class:`Spectrum`'s frequency axis is the spatial frequency ``n``
        [cycles/m] and its data are m³ (m²/(cycle/m)); cross-spectra follow randvib's
        ``E[A conj(B)]`` convention.

        Parameters
        ----------
        nperseg : int, optional
            Samples per Hann segment.

        Returns
        -------
        Spectrum
            One-sided per cycle/m, labels ``track0``, ``track1``, ...

        Examples
        --------
        >>> import randvib as rv
        >>> prof = rv.road.synthesize(rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 2000.0,
        ...                           0.05, rng=1)
        >>> prof.welch().labels
        ('track0',)
        """
        return welch_psd(self.heights, self.dx, nperseg=nperseg,
                         labels=[f"track{j}" for j in range(self.heights.shape[0])])

    def iri(self, track: int = 0) -> float:
        """International Roughness Index of one track [m/km].

        Parameters
        ----------
        track : int
            Track index.

        Returns
        -------
        float
            IRI [m/km] (:func:`randvib.road.iri`).

        Examples
        --------
        >>> import randvib as rv
        >>> prof = rv.road.synthesize(rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 2000.0,
        ...                           0.05, rng=1)
        >>> round(prof.iri(), 2)
        8.74
        """
        return cast(float, iri(self.heights[track], self.dx))

    def iso_class(self, track: int = 0) -> ISOClassEstimate:
        """ISO 8608 class estimate of one track.

        Parameters
        ----------
        track : int
            Track index.

        Returns
        -------
        ISOClassEstimate
            Fitted ``Gd(0.1)`` [m³] and the class (:func:`estimate_iso_class`).

        Examples
        --------
        >>> import randvib as rv
        >>> prof = rv.road.synthesize(rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 2000.0,
        ...                           0.05, rng=1)
        >>> prof.iso_class().road_class
        'C'
        """
        return estimate_iso_class(self.heights[track], self.dx)

    def at(self, s, track: int = 0) -> np.ndarray:
        """Heights [m] of ``track`` at positions ``s`` [m] (linear interpolation).

        Parameters
        ----------
        s : array_like
            Positions [m].
        track : int
            Track index.

        Returns
        -------
        numpy.ndarray
            Heights [m], shape of ``s``.

        Examples
        --------
        >>> import numpy as np
        >>> Profile(np.array([0.0, 1.0]), np.array([0.0, 0.01])).at([0.5]).tolist()
        [0.005]
        """
        return np.interp(s, self.x, self.heights[track])


def _uniform_spacing(x: np.ndarray, name: str = "x") -> float:
    if x.size < 2:
        raise ValueError(f"{name}: a profile needs at least two samples")
    d = np.diff(x)
    if np.any(d <= 0):
        raise ValueError(f"{name}: positions must be strictly increasing")
    if np.abs(d - d.mean()).max() > 1e-6 * d.mean():
        raise ValueError(
            f"{name}: spacing must be uniform (min {d.min():.6g} m, max {d.max():.6g} m); "
            "resample the profile first"
        )
    return float(d.mean())


def synthesize(road: RoadPSD, length: float, dx: float, rng=None, *, method: str = "ifft",
               tracks: Sequence[float] | None = None, coherence: Coherence | None = None,
               n_min: float | None = None, n_max: float | None = None,
               n_harmonics: int = 2000, joints=None) -> Profile:
    """Synthesize a random road profile whose one-sided PSD is ``road`` [m³].

    Parameters
    ----------
    road : RoadPSD
        Target PSD ``Gd(n)`` (one-sided per cycle/m).
    length : float
        Profile length [m].
    dx : float
        Sample spacing [m].
    rng : numpy.random.Generator or int, optional
        Random source (a seed is turned into ``numpy.random.default_rng(seed)``).
    method : {"ifft", "harmonic", "gaussian", "filtered-white-noise"}
        See the module docstring.
    tracks : sequence of float, optional
        Lateral positions of parallel tracks [m] (default one track at 0).
    coherence : Coherence, optional
        Coherence between tracks (default fully correlated); the complex ``Shift`` works too.
    n_min, n_max : float, optional
        Synthesis band [cycles/m]; default: the road's band limits, else
        ``[1/length, 1/(2 dx)]``.
    n_harmonics : int
        Number of harmonics of the ``"harmonic"`` and ``"gaussian"`` methods.
    joints : Joints, optional
        Periodic slab joints (:class:`~randvib.road.joints.Joints`) added to every track.

    Returns
    -------
    Profile

    Examples
    --------
    >>> import numpy as np
    >>> from randvib.road import ISO8608
    >>> prof = synthesize(ISO8608("C"), length=2000.0, dx=0.1, rng=1)
    >>> prof.iso_class().road_class
    'C'
    """
    length = check_positive("length", length)
    dx = check_positive("dx", dx)
    if dx >= length / 2:
        raise ValueError(f"dx: must be much smaller than length={length!r}, got {dx!r}")
    points = length / dx
    check_memory(8.0 * points * 12, "length",
                 f"a profile of {points:.3g} points (length / dx) per track")
    if method not in METHODS:
        raise ValueError(f"method: must be one of {METHODS}, got {method!r}")
    rng = np.random.default_rng(rng)
    tracks = (0.0,) if tracks is None else tuple(float(y) for y in tracks)
    coherence = FullyCorrelated() if coherence is None else coherence
    nx = int(np.floor(length / dx)) + 1
    x = np.arange(nx) * dx
    lo = n_min if n_min is not None else (road.n_min or 1.0 / length)
    hi = n_max if n_max is not None else (road.n_max or 0.5 / dx)
    hi = min(hi, 0.5 / dx)
    lo = max(lo, 1.0 / length) if method != "filtered-white-noise" else lo
    if lo >= hi:
        raise ValueError(f"n_min: synthesis band [{lo:.4g}, {hi:.4g}] cycles/m is empty")

    if method == "filtered-white-noise":
        heights = _filtered_white_noise(road, nx, dx, len(tracks), coherence, rng)
    elif method == "ifft":
        heights = _ifft(road, nx, dx, tracks, coherence, rng, lo, hi)
    else:
        n_harmonics = int(n_harmonics)
        if n_harmonics < 1:
            raise ValueError(f"n_harmonics: must be >= 1, got {n_harmonics}")
        edges = np.linspace(lo, hi, n_harmonics + 1)
        dn = edges[1] - edges[0]
        nk = edges[:-1] + rng.uniform(0.0, 1.0, n_harmonics) * dn
        Z = spectral_coefficients(road, nk, dn, tracks, coherence, rng,
                                  gaussian=method == "gaussian")
        heights = _harmonic_sum(x, nk, Z)
    prof = Profile(x, heights, tracks, (float(lo), float(hi)), method,
                   {"road": repr(road), "coherence": repr(coherence)})
    if joints is not None:
        prof.heights = prof.heights + joints.profile(x)[None, :]
        prof.meta["joints"] = repr(joints)
    return prof


def _harmonic_sum(x: np.ndarray, nk: np.ndarray, Z: np.ndarray, chunk: int = 2048):
    """``Re sum_k Z_k e^{i 2 pi n_k x}`` for every track on the uniform grid ``x``.

    Chunked over x; with ``x = x_s + m dx`` the sum is ``W @ (e^{i 2 pi n x_s} Z)`` where
    ``W[m, k] = e^{i 2 pi n_k m dx}`` is computed once (a matrix product per chunk).
    """
    out = np.empty((Z.shape[1], x.size))
    dx = x[1] - x[0] if x.size > 1 else 1.0
    m = np.arange(min(chunk, x.size))
    W = np.exp(1j * _TWO_PI * np.outer(m * dx, nk))                 # (chunk, nk)
    for s in range(0, x.size, chunk):
        e = min(s + chunk, x.size)
        base = np.exp(1j * _TWO_PI * nk * x[s])[:, None] * Z         # (nk, T)
        out[:, s:e] = (W[:e - s] @ base).real.T
    return out


def _ifft(road, nx, dx, tracks, coherence, rng, lo, hi):
    grid = FFTGrid.covering(nx, dx, lo, hi)
    coef = np.zeros((len(tracks), grid.n.size), complex)
    if np.any(grid.band):
        coef[:, grid.band] = spectral_coefficients(road, grid.n[grid.band], grid.dn, tracks,
                                                   coherence, rng).T
    return grid.series(coef, nx)


def _filtered_white_noise(road, nx, dx, T, coherence, rng):
    if not isinstance(road, FilteredWhiteNoise):
        raise ValueError(
            "method: 'filtered-white-noise' synthesises a FilteredWhiteNoise road "
            f"(Xia et al. 2015, eq. 3), got {road!r}"
        )
    if T > 1 and not isinstance(coherence, FullyCorrelated | Uncorrelated):
        raise ValueError("coherence: 'filtered-white-noise' supports only fully correlated or "
                         "uncorrelated tracks; use method='ifft' for a coherence model")
    rho = np.exp(-_TWO_PI * road.n00 * dx)
    sigma = np.sqrt(road.variance_total)
    ntr = 1 if isinstance(coherence, FullyCorrelated) else T
    eps = rng.normal(size=(ntr, nx))
    drive = sigma * np.sqrt(1.0 - rho ** 2) * eps
    drive[:, 0] = sigma * eps[:, 0]          # start in the stationary distribution
    from scipy import signal  # deferred: scipy.signal costs ~0.3 s to import

    out = signal.lfilter([1.0], [1.0, -rho], drive, axis=1)
    return np.repeat(out, T, axis=0) if ntr == 1 else out


# ---------------------------------------------------------------------- analysis

def welch_psd(heights, dx: float, *, nperseg: int | None = None,
              labels: Sequence[str] | None = None) -> Spectrum:
    """Welch estimate (Hann window, 50 % overlap) of one or more profiles, per cycle/m.

    Parameters
    ----------
    heights : array_like (nx,) or (tracks, nx)
        Profile heights [m] sampled every ``dx``.
    dx : float
        Sample spacing [m], > 0.
    nperseg : int, optional
        Segment length [samples]; default the largest power of two not above an eighth of
        the record (at most the record).
    labels : sequence of str, optional
        Track names (default ``"track0"``, ``"track1"``, ...).

    Returns
    -------
    Spectrum
        On spatial frequency ``n`` [cycles/m] (its ``f`` axis), data in m³, one-sided;
        cross-spectra ``E[A conj(B)]`` (the conjugate of ``scipy.signal.csd``). Computed by
        :func:`randvib.estimate.welch_spectrum`.

    Examples
    --------
    >>> import numpy as np
    >>> h = np.random.default_rng(0).normal(scale=0.01, size=(2, 8192))
    >>> welch_psd(h, 0.05).labels
    ('track0', 'track1')
    """
    h = check_finite_array("heights", heights)
    if h.ndim == 1:
        h = h[None, :]
    dx = check_positive("dx", dx)
    labels = labels or [f"track{j}" for j in range(h.shape[0])]
    return welch_spectrum(h, 1.0 / dx, labels, "m", nperseg=nperseg)


@dataclass(frozen=True)
class ISOClassEstimate:
    """Fitted ``Gd(n0 = 0.1)`` [m³] (w = 2) of a profile and its ISO 8608 class.

    Parameters
    ----------
    Gd0 : float
        Fitted ``Gd(0.1)`` [m³].
    road_class : str
        ISO 8608 class letter.
    n_band : tuple of float
        Band the fit used [cycles/m].

    Examples
    --------
    >>> est = ISOClassEstimate(2.2e-4, "C", (0.011, 2.83))
    >>> est.road().Gd0                          # the class mean
    0.000256
    """

    Gd0: float
    road_class: str
    n_band: tuple[float, float]

    def road(self) -> ISO8608:
        """The ISO 8608 class-mean road of the estimated class.

        Returns
        -------
        ISO8608
            The class-mean road (no band limits).

        Examples
        --------
        >>> ISOClassEstimate(2.2e-4, "C", (0.011, 2.83)).road()
        ISO8608('C')
        """
        return ISO8608(self.road_class)


def estimate_iso_class(heights, dx: float, *, n_band=(0.011, 2.83),
                       nperseg: int | None = None) -> ISOClassEstimate:
    """ISO 8608 classification of a measured profile.

    Fits ``Gd(n) = Gd0 (n/0.1)^-2`` to the Welch PSD over ``n_band`` [cycles/m] (ISO 8608's
    0.011–2.83 cycles/m by default, restricted to what the record resolves) by least squares
    in log–log with the slope fixed at -2, i.e. ``log Gd0 = mean(log Gd(n) + 2 log(n/0.1))``
    over log-spaced frequency bins. A Welch estimate with ``nu`` equivalent degrees of freedom
    is ``Gd chi²_nu / nu``, whose log is biased by ``psi(nu/2) - ln(nu/2)`` (about ``-1/nu``):
    that bias is removed (:func:`~randvib.road.welch_dof`; it made the estimate 3–4 % low
    for 1–2 km records). Returns the value and the class.

    Parameters
    ----------
    heights : array_like
        One track's heights [m], 1-D, sampled every ``dx``.
    dx : float
        Sample spacing [m].
    n_band : tuple of float
        Fitting band [cycles/m].
    nperseg : int, optional
        Welch segment length [samples].

    Returns
    -------
    ISOClassEstimate
        The fitted ``Gd(0.1)`` [m³] and the class.

    Raises
    ------
    ValueError
        If the record resolves no part of the band.

    Examples
    --------
    >>> import randvib as rv
    >>> prof = rv.road.synthesize(rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 2000.0, 0.05,
    ...                           rng=1)
    >>> est = estimate_iso_class(prof.heights[0], prof.dx)
    >>> est.road_class, round(est.Gd0 * 1e6)                 # class C mean: 256e-6 m³
    ('C', 230)
    """
    h = check_finite_array("heights", heights, ndim=1)
    spec = welch_psd(h, dx, nperseg=nperseg)
    n, g = spec.f, spec.psd("track0")
    lo, hi = max(n_band[0], 2 * n[1]), min(n_band[1], n[-1])
    if lo >= hi:
        raise ValueError(f"heights: the record resolves no part of the band {n_band} cycles/m")
    edges = np.geomspace(lo, hi, 25)
    vals = []
    for a, b in itertools.pairwise(edges):
        sel = (n >= a) & (n < b) & (g > 0)
        if np.any(sel):
            vals.append(np.mean(np.log(g[sel] * (n[sel] / 0.1) ** 2)))
    from scipy.special import digamma

    from .measured import welch_dof

    nu = welch_dof(h.size, round(float(1.0 / (dx * n[1]))))
    bias = float(digamma(nu / 2.0) - np.log(nu / 2.0))          # E[ln(chi²_nu / nu)]
    Gd0 = float(np.exp(np.mean(vals) - bias))
    return ISOClassEstimate(Gd0, iso_class(Gd0), (float(lo), float(hi)))
