"""Multi-wheel road excitation: the N x N input spectral matrix for a wheel layout at a speed.

Wheel ``j`` at longitudinal position ``x_j`` (forward positive) on the track at lateral
position ``y_j`` meets the road at ``s = v t + x_j``, so ``Xi_j = e^{i omega x_j / v} Xi_ref``
and (Sun 2013, eq. 50–60 [sun2013]; Chen et al. 2019, eq. 9 [chen2019])::

    G_jk(f) = gamma(n; y_j - y_k) G(f) e^{i omega (x_j - x_k) / v},   n = f / v,

with ``gamma = 1`` on the same track and ``G(f) = Gd(f/v)/v`` the temporal road PSD per Hz.

The excitation depends only on the road, the grid, the speed, the wheel geometry and the
coherence model, not on the suspension: :func:`excitation` keeps the last ones it computed in
a bounded cache keyed by those *values* (:data:`EXCITATION_CACHE`, at most 32 entries and
64 MB), so that sweeps, optimisers and repeated analyses of the same car on the same road
compute it — and the coherence integral, the costly part — once.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import cast

import numpy as np

from .._memo import ValueCache
from .._validate import as_frequency_grid, check_nonnegative, check_speed
from ..spectra import Spectrum
from .coherence import Coherence, FullyCorrelated
from .psd import RoadPSD

__all__ = ["EXCITATION_CACHE", "TrackLayout", "WheelPosition", "excitation",
           "track_coherence_matrix", "track_layout"]

_TWO_PI = 2.0 * np.pi

#: The excitations computed last, by the values of (road, grid, speed, wheels, coherence,
#: track tolerance); ``EXCITATION_CACHE.clear()`` empties it.
EXCITATION_CACHE = ValueCache(max_entries=32, max_bytes=64e6)


@dataclass(frozen=True)
class WheelPosition:
    """Where a wheel meets the road: name, ``x`` forward [m] and ``y`` to the left [m].

    Attributes
    ----------
    name : str
        The wheel's tag (``"FL"``, ``"W"``, ...).
    x : float
        Longitudinal position in the vehicle frame [m], forward +.
    y : float
        Lateral position [m], to the left +.

    Examples
    --------
    A wheel 2.6 m behind another on the same track meets the road ``2.6 / v`` seconds later:

    >>> front, rear = WheelPosition("FL", 1.2, 0.8), WheelPosition("RL", -1.4, 0.8)
    >>> round((front.x - rear.x) / 20.0, 3)                  # delay [s] at 20 m/s
    0.13
    >>> track_layout([front, rear]).track_of.tolist()
    [0, 0]
    """

    name: str
    x: float
    y: float


@dataclass(frozen=True)
class TrackLayout:
    """The distinct wheel tracks of a layout (see :func:`track_layout`).

    Attributes
    ----------
    track_y : ndarray (T,)
        Lateral positions of the tracks [m] (to the left +), in order of first appearance.
    track_of : ndarray of int (N,)
        The index into ``track_y`` of each wheel's track.

    Examples
    --------
    A three-axle layout on two tracks; ``len`` is the number of tracks:

    >>> lay = track_layout([("1L", 0.0, 1.0), ("1R", 0.0, -1.0), ("2L", -4.0, 0.9),
    ...                     ("2R", -4.0, -0.9)], tol=0.15)
    >>> len(lay), lay.track_y.tolist(), lay.track_of.tolist()
    (2, [1.0, -1.0], [0, 1, 0, 1])
    """

    track_y: np.ndarray
    track_of: np.ndarray

    def __len__(self) -> int:
        return int(self.track_y.size)


def track_layout(wheels: Sequence, tol: float = 1e-6) -> TrackLayout:
    """Group wheels into tracks by their lateral position.

    Parameters
    ----------
    wheels : sequence
        Objects with a lateral position ``.y`` [m] (WheelPosition, a vehicle's wheels) or
        ``(name, x, y)`` tuples.
    tol : float
        A wheel joins the first track whose position (that of the wheel that opened it)
        differs from its own ``y`` by at most ``tol`` [m]; otherwise it opens a new track at
        its ``y``. >= 0.

    Returns
    -------
    TrackLayout

    Examples
    --------
    >>> lay = track_layout([("FL", 1.2, 0.8), ("FR", 1.2, -0.8), ("RL", -1.4, 0.8)])
    >>> lay.track_y.tolist(), lay.track_of.tolist()
    ([0.8, -0.8], [0, 1, 0])
    """
    tol = check_nonnegative("tol", tol)
    ys: list[float] = []
    index = np.empty(len(wheels), dtype=int)
    for j, w in enumerate(wheels):
        y = float(w.y if hasattr(w, "y") else w[2])
        for t, y_track in enumerate(ys):
            if abs(y - y_track) <= tol:
                index[j] = t
                break
        else:
            ys.append(y)
            index[j] = len(ys) - 1
    return TrackLayout(np.array(ys), index)


def track_coherence_matrix(n, track_y, coherence: Coherence, road: RoadPSD) -> np.ndarray:
    """Coherence matrix between tracks, shape (nn, T, T), Hermitian, unit diagonal.

    Parameters
    ----------
    n : array_like (nn,)
        Spatial frequencies [cycles/m].
    track_y : sequence of float (T,)
        The tracks' lateral positions [m] (to the left +).
    coherence : Coherence
        The coherence model between two tracks, called with their separation
        ``y_a - y_b`` [m].
    road : RoadPSD
        The road PSD model (one-sided per cycle/m), for coherence models derived from it.

    Returns
    -------
    ndarray of complex (nn, T, T)
        ``gamma_ab(n)`` (dimensionless); ``gamma_ba = conj(gamma_ab)``.

    Examples
    --------
    Sun & Su's shift hypothesis: the left track lags the right one by 0.5 m, so the
    coherence is ``e^{i 2 pi n 0.5}``, a quarter turn at 0.5 cycles/m and half a turn at 1:

    >>> from randvib.road import ISO8608, Shift
    >>> gam = track_coherence_matrix([0.5, 1.0], [0.8, -0.8], Shift(lag=0.5), ISO8608("C"))
    >>> np.round(gam[:, 0, 1], 12).tolist(), np.round(gam[:, 1, 0], 12).tolist()
    ([1j, (-1+0j)], [-1j, (-1-0j)])
    """
    n = np.asarray(n, dtype=float)
    T = len(track_y)
    gam = np.zeros((n.size, T, T), dtype=complex)
    done: dict[float, np.ndarray] = {}        # by separation: gamma(-s) = conj(gamma(s))
    for a in range(T):
        gam[:, a, a] = 1.0
        for b in range(a + 1, T):
            sep = float(track_y[a] - track_y[b])
            if -sep in done:
                g = np.conj(done[-sep])
            elif sep in done:
                g = done[sep]
            else:
                g = done[sep] = np.asarray(coherence(n, sep, road), dtype=complex)
            gam[:, a, b] = g
            gam[:, b, a] = np.conj(g)
    return gam


def _wheel_position(wheel) -> WheelPosition:
    """A wheel given as a :class:`WheelPosition` or a ``(name, x, y)`` sequence."""
    if isinstance(wheel, WheelPosition):
        return wheel
    try:
        name, x, y = wheel
        return WheelPosition(name, float(x), float(y))
    except (TypeError, ValueError):
        raise TypeError(f"wheels: each wheel is (name, x [m], y [m]), got {wheel!r}") from None


def excitation(road: RoadPSD, f, speed: float, wheels: Sequence, *,
               coherence: Coherence | None = None, track_tol: float | None = None,
               check_psd: bool = True, cache: bool = True) -> Spectrum:
    """Input spectral matrix of road heights under ``N`` wheels, one-sided per Hz [m²/Hz].

    Parameters
    ----------
    road : RoadPSD
        Road PSD model ``Gd(n)`` (one-sided per cycle/m).
    f : array_like
        Frequencies [Hz], strictly increasing.
    speed : float
        Vehicle speed [m/s], > 0.
    wheels : sequence of WheelPosition or (name, x, y)
        Wheel layout in the vehicle frame [m] (x forward, y to the left).
    coherence : Coherence, optional
        Coherence between distinct tracks; default :class:`FullyCorrelated` (one profile).
    track_tol : float, optional
        Wheels whose ``y`` differ by at most this [m] share a track (gamma = 1); default the
        coherence model's :attr:`~randvib.road.coherence.Coherence.same_track`.
    check_psd : bool
        Verify that the track-coherence matrix is positive semi-definite at every frequency
        (always true for two tracks with ``|gamma| <= 1``) and raise ``ValueError`` otherwise.
    cache : bool
        Reuse (and keep) the result for the same values of every argument
        (:data:`EXCITATION_CACHE`); the returned Spectrum is read-only either way.

    Returns
    -------
    Spectrum
        Labels are the wheel names, unit ``"m"``.

    Examples
    --------
    >>> from randvib.road import ISO8608, Isotropic
    >>> S = excitation(ISO8608("C"), [1.0, 2.0], 20.0,
    ...                [("FL", 1.2, 0.8), ("FR", 1.2, -0.8)], coherence=Isotropic())
    >>> S.labels
    ('FL', 'FR')
    """
    f = as_frequency_grid(f)
    v = check_speed(speed)
    if coherence is None:
        coherence = FullyCorrelated()
    if not isinstance(coherence, Coherence):
        raise TypeError(f"coherence: must be a randvib Coherence model, got {coherence!r}")
    pos = [_wheel_position(w) for w in wheels]
    if not pos:
        raise ValueError("wheels: need at least one wheel")
    tol = coherence.same_track if track_tol is None else check_nonnegative("track_tol",
                                                                           track_tol)

    def compute() -> Spectrum:
        return _excitation(road, f, v, pos, coherence, tol, check_psd)

    if not cache:
        return compute()
    layout = tuple((w.name, float(w.x), float(w.y)) for w in pos)
    return cast(Spectrum, EXCITATION_CACHE.get(
        ("excitation", road, f, v, layout, coherence, tol, check_psd), compute))


def _excitation(road, f, v, pos, coherence, tol, check_psd) -> Spectrum:
    """The excitation (uncached); arguments checked by :func:`excitation`."""
    n = f / v
    G = road.temporal(f, v)
    layout = track_layout(pos, tol)
    track_y, track_of = layout.track_y, layout.track_of
    if len(track_y) == 2:  # one coherence function: no matrix needed
        g = np.asarray(coherence(n, track_y[0] - track_y[1], road))
        mag = np.abs(g)
        gam = None
    else:
        gam = track_coherence_matrix(n, track_y, coherence, road)
        mag = np.abs(gam)
    if np.any(mag > 1.0 + 1e-9):
        raise ValueError(f"coherence: {coherence!r} returned |gamma| > 1 (max {mag.max():.6g})")
    if check_psd and len(track_y) > 2 and gam is not None:
        lam = np.linalg.eigvalsh(gam)
        if lam.min() < -1e-9:
            k = int(np.argmin(lam.min(axis=1)))
            raise ValueError(
                f"coherence: {coherence!r} gives a track-coherence matrix that is not positive "
                f"semi-definite at f={f[k]:.4g} Hz (eigenvalue {lam[k].min():.3g}); choose a "
                "model that is consistent for more than two tracks (Isotropic, Shift with width)"
            )
    x = np.array([w.x for w in pos])
    # e^{i w x_j / v}; a phase common to all wheels cancels in L L^H, so measure x from the
    # front-most wheel and evaluate the exponential once per distinct offset, times sqrt(G)
    offsets, which = np.unique(x - x.max(), return_inverse=True)
    amp = np.sqrt(G)
    ph = np.empty((offsets.size, f.size), complex)
    for k, d in enumerate(offsets):
        ang = (_TWO_PI * d / v) * f
        np.multiply(amp, np.cos(ang), out=ph[k].real)
        np.multiply(amp, np.sin(ang), out=ph[k].imag)
    # factor G_in = L L^H with L = sqrt(G) diag(phase) E F, Gamma = F F^H per frequency;
    # F is built (T, T, nf) and L wheel-major (N, T, nf): the layout Spectrum stores
    if len(track_y) == 1:
        F = np.ones((1, 1, f.size), complex)
    elif len(track_y) == 2:
        # Cholesky of [[1, g], [g*, 1]]: [[1, 0], [g*, sqrt(1 - |g|²)]]
        F = np.zeros((2, 2, f.size), complex)
        F[0, 0] = 1.0
        F[1, 0] = np.conj(g)
        F[1, 1] = np.sqrt(np.clip(1.0 - mag ** 2, 0.0, None))
    else:
        lam, U = np.linalg.eigh(cast(np.ndarray, gam))    # more than two tracks
        F = np.ascontiguousarray(np.transpose(U * np.sqrt(np.clip(lam, 0.0, None))[:, None, :],
                                              (1, 2, 0)))
    L = np.empty((len(pos), F.shape[1], f.size), complex)
    for j in range(len(pos)):  # per wheel (few), vectorised over tracks and frequencies
        np.multiply(ph[which[j]], F[track_of[j]], out=L[j])
    L.flags.writeable = False                      # shared by every caller of the cache
    f = f.copy()
    f.flags.writeable = False
    return Spectrum.from_factor(f, L, [w.name for w in pos], "m", layout="prf",
                                check=False)
