"""Road inputs at a vehicle's wheels on a time grid: the height and slope under each wheel.

Wheel ``j`` at longitudinal position ``x_j`` (forward positive) on the track at lateral
position ``y_j`` meets the road at ``s = v t + x_j``. Positions along the road are measured
from the rear-most wheel: at ``t = 0`` it is at the start of its track and wheel ``j`` is
``x_j - x_min`` ahead, so the rear wheels see what the front wheels saw ``(x_j - x_min)/v``
earlier.

:func:`wheel_inputs` synthesizes the road for a run: one set of Gaussian spectral
coefficients per track (with the target coherence, :mod:`randvib.road.spectral`) on the FFT
grid of the run, each wheel's series obtained by the exact phase shift
``e^{i 2 pi n (x_j - x_min)}`` and its slope ``d xi/ds = Re sum i 2 pi n Z e^{i 2 pi n s}``
from the same coefficients, so that wheelbase delays and slopes are exact, without
interpolation. :func:`profile_inputs` samples a given :class:`~randvib.road.profile.Profile`
instead (linear interpolation, slopes by central differences, each wheel on its nearest
track).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .._validate import check_nonnegative, check_positive, check_speed
from .coherence import Coherence, FullyCorrelated
from .excitation import track_layout
from .profile import Profile
from .psd import RoadPSD
from .spectral import FFTGrid, spectral_coefficients

__all__ = ["WheelInputs", "profile_inputs", "wheel_inputs"]

_TWO_PI = 2.0 * np.pi


@dataclass
class WheelInputs:
    """Road heights and slopes under each wheel at the times ``t_i = i dt``.

    Attributes
    ----------
    heights : ndarray (nt, N)
        Road height under each wheel [m].
    slopes : ndarray (nt, N)
        Road slope ``d xi / ds`` under each wheel [m/m].
    speed : float
        Driving speed [m/s].
    dt : float
        Time step [s].
    wheel_names : tuple of str
    profile : Profile
        The track profiles the wheels ran on (synthesized on ``x = x_min + v t``, or the
        given profile).
    n_band : tuple of float
        Spatial-frequency band the inputs hold [cycles/m].

    Examples
    --------
    Two wheels 2.6 m apart on one track at 20 m/s: the rear wheel sees the front wheel's
    road 0.13 s (13 steps) later — the wheelbase delay:

    >>> import numpy as np
    >>> import randvib as rv
    >>> road = rv.road.ISO8608("C", n_min=0.05, n_max=2.0)
    >>> inp = rv.road.wheel_inputs(road, [("F", 1.2, 0.0), ("R", -1.4, 0.0)], 20.0, 1000,
    ...                            0.01, rng=1)
    >>> inp.heights.shape, inp.wheel_names
    ((1000, 2), ('F', 'R'))
    >>> bool(np.allclose(inp.heights[13:, 1], inp.heights[:-13, 0], atol=1e-12))
    True
    """

    heights: np.ndarray
    slopes: np.ndarray
    speed: float
    dt: float
    wheel_names: tuple[str, ...]
    profile: Profile
    n_band: tuple[float, float]

    @property
    def rates(self) -> np.ndarray:
        """Rate of change of the height under each wheel, ``v d xi / ds`` (nt, N) [m/s]."""
        return self.speed * self.slopes

    @property
    def t(self) -> np.ndarray:
        """Times [s]."""
        return np.arange(self.heights.shape[0]) * self.dt


def _positions(wheels: Sequence) -> tuple[tuple[str, ...], np.ndarray, np.ndarray]:
    """Names, longitudinal and lateral positions [m] of wheels given as objects with ``.x``
    and ``.y`` (a name from ``.name`` if present) or as ``(name, x, y)`` tuples."""
    if len(wheels) == 0:
        raise ValueError("wheels: need at least one wheel")
    names, xy = [], []
    for j, w in enumerate(wheels):
        if hasattr(w, "x") and hasattr(w, "y"):
            names.append(str(getattr(w, "name", j)))
            xy.append((w.x, w.y))
        elif isinstance(w, Sequence) and len(w) == 3:
            names.append(str(w[0]))
            xy.append((w[1], w[2]))
        else:
            raise TypeError(f"wheels: entry {j} must have .x and .y or be (name, x, y), "
                            f"got {w!r}")
    pos = np.array(xy, dtype=float)
    if not np.all(np.isfinite(pos)):
        raise ValueError(f"wheels: positions must be finite, got {pos.tolist()}")
    return tuple(names), pos[:, 0], pos[:, 1]


@dataclass(frozen=True)
class _Run:
    """A validated run: speed [m/s], steps, time step [s], wheel names, positions ahead of the
    rear-most wheel and lateral positions [m], and the rear-most wheel's ``x`` [m]."""

    v: float
    nt: int
    dt: float
    names: tuple[str, ...]
    ahead: np.ndarray
    y: np.ndarray
    x_min: float


def _run(wheels, speed, nt, dt) -> _Run:
    v = check_speed(speed)
    if int(nt) != nt or nt < 1:
        raise ValueError(f"nt: must be an integer >= 1, got {nt!r}")
    dt = check_positive("dt", dt)
    names, x, y = _positions(wheels)
    return _Run(v, int(nt), dt, names, x - x.min(), y, float(x.min()))


def _synthesis_band(road: RoadPSD, n_min, n_max, nyquist: float) -> tuple[float, float]:
    """``[n_min, n_max]`` [cycles/m]: by default the road's band limits, capped at the
    Nyquist frequency of the run's spatial sampling."""
    lo = (road.n_min or 0.0) if n_min is None else check_nonnegative("n_min", n_min)
    hi = (road.n_max or nyquist) if n_max is None else check_positive("n_max", n_max)
    hi = min(hi, nyquist)
    if lo >= hi:
        raise ValueError(f"n_min: the synthesis band [{lo:.4g}, {hi:.4g}] cycles/m is empty "
                         f"(the run resolves up to {nyquist:.4g} cycles/m)")
    return lo, hi


def wheel_inputs(road: RoadPSD, wheels: Sequence, speed: float, nt: int, dt: float, *,
                 coherence: Coherence | None = None, rng=None, n_min: float | None = None,
                 n_max: float | None = None, track_tol: float | None = None) -> WheelInputs:
    """Synthesize the road heights and slopes under each wheel for a run of ``nt`` steps.

    Parameters
    ----------
    road : RoadPSD
        Road PSD ``Gd(n)`` [m³] (one-sided per cycle/m).
    wheels : sequence
        Wheel positions in the vehicle frame [m] (x forward, y to the left): objects with
        ``.x`` and ``.y`` (``WheelPosition``, a vehicle's ``wheels``) or ``(name, x, y)``.
    speed : float
        Driving speed [m/s], > 0.
    nt : int
        Number of time steps ``t_i = i dt``, ``i = 0 .. nt-1``.
    dt : float
        Time step [s], > 0; the road is sampled every ``v dt`` [m].
    coherence : Coherence, optional
        Coherence between tracks (default fully correlated).
    rng : numpy.random.Generator or int, optional
        Random source.
    n_min, n_max : float, optional
        Synthesis band [cycles/m]; default the road's band limits. ``n_max`` is capped at the
        Nyquist frequency ``1/(2 v dt)``; the lowest frequency is the run's FFT spacing.
    track_tol : float, optional
        Wheels whose lateral positions differ by at most this [m] share a track
        (:func:`~randvib.road.excitation.track_layout`); default the coherence model's
        ``same_track`` (as in the frequency domain).

    Returns
    -------
    WheelInputs
        ``n_band`` is the band actually synthesized.

    Examples
    --------
    The rear wheel, 2.5 m behind the front one, sees the front wheel's road 0.125 s later:

    >>> import numpy as np
    >>> from randvib.road import ISO8608
    >>> w = wheel_inputs(ISO8608("C", n_max=3.0), [("F", 1.0, 0.0), ("R", -1.5, 0.0)],
    ...                  speed=20.0, nt=2000, dt=0.005, rng=1)
    >>> bool(np.allclose(w.heights[25:, 1], w.heights[:-25, 0], rtol=0, atol=1e-15))
    True
    """
    if not isinstance(road, RoadPSD):
        raise TypeError(f"road: must be a randvib RoadPSD, got {type(road).__name__}")
    run = _run(wheels, speed, nt, dt)
    coherence = FullyCorrelated() if coherence is None else coherence
    if not isinstance(coherence, Coherence):
        raise TypeError(f"coherence: must be a randvib Coherence model, got {coherence!r}")
    rng = np.random.default_rng(rng)
    nt, dx, ahead = run.nt, run.v * run.dt, run.ahead
    lo, hi = _synthesis_band(road, n_min, n_max, 0.5 / dx)
    grid = FFTGrid.covering(nt + int(np.ceil(ahead.max() / dx)) + 2, dx, lo, hi)
    if not np.any(grid.band):
        raise ValueError(f"n_max: the band [{lo:.4g}, {hi:.4g}] cycles/m holds no frequency "
                         f"of the run's FFT grid (spacing {grid.dn:.4g} cycles/m)")
    layout = track_layout(wheels, coherence.same_track if track_tol is None else track_tol)
    nb = grid.n[grid.band]
    Z = spectral_coefficients(road, nb, grid.dn, layout.track_y, coherence, rng)   # (nb, T)
    coef = np.zeros(grid.n.size, complex)
    heights, slopes = np.empty((nt, ahead.size)), np.empty((nt, ahead.size))
    for j in range(ahead.size):   # per wheel (few): two inverse FFTs each
        coef[grid.band] = Z[:, layout.track_of[j]] * np.exp(1j * _TWO_PI * nb * ahead[j])
        heights[:, j] = grid.series(coef, nt)
        slopes[:, j] = grid.series(1j * _TWO_PI * grid.n * coef, nt)
    tracks = np.zeros((len(layout), grid.n.size), complex)
    tracks[:, grid.band] = Z.T
    band = (float(max(lo, grid.dn)), float(nb.max()))
    profile = Profile(np.arange(nt) * dx + run.x_min, grid.series(tracks, nt),
                      tuple(layout.track_y), band, "ifft")
    return WheelInputs(heights, slopes, run.v, run.dt, run.names, profile, band)


def profile_inputs(profile: Profile, wheels: Sequence, speed: float, nt: int,
                   dt: float) -> WheelInputs:
    """Road heights and slopes under each wheel, sampled from a given profile.

    The rear-most wheel is at the profile's start at ``t = 0``; each wheel runs on the track
    nearest to its lateral position. Heights are linearly interpolated and slopes are the
    profile's central differences, interpolated the same way.

    Parameters
    ----------
    profile : Profile
        One track for all wheels, or several at ``profile.track_y``.
    wheels : sequence
        As in :func:`wheel_inputs`.
    speed : float
        [m/s], > 0.
    nt : int
        Number of time steps.
    dt : float
        Time step [s], > 0. The profile must cover ``v (nt - 1) dt`` plus the wheelbase.

    Returns
    -------
    WheelInputs
        ``n_band`` is the profile's band, or ``[1/length, 1/(2 dx)]`` if it has none.

    Examples
    --------
    >>> import numpy as np
    >>> from randvib.road import Profile
    >>> prof = Profile(np.arange(0.0, 100.0, 0.1), np.sin(np.arange(1000) * 0.1))
    >>> w = profile_inputs(prof, [("F", 2.0, 0.0), ("R", 0.0, 0.0)], 10.0, 100, 0.01)
    >>> round(float(w.heights[0, 0]), 6) == round(float(np.sin(2.0)), 6)
    True
    """
    if not isinstance(profile, Profile):
        raise TypeError(f"profile: must be a randvib Profile, got {type(profile).__name__}")
    run = _run(wheels, speed, nt, dt)
    v, ahead = run.v, run.ahead
    t = np.arange(run.nt) * run.dt
    need = v * t[-1] + ahead.max()
    if profile.length < need:
        raise ValueError(
            f"profile: {profile.length:.2f} m long, but the run needs {need:.2f} m "
            f"(speed x run time = {v * t[-1]:.2f} m plus the wheelbase {ahead.max():.2f} m)")
    ys = np.asarray(profile.track_y)
    track = [0 if ys.size == 1 else int(np.argmin(np.abs(ys - y_j))) for y_j in run.y]
    gradient = np.gradient(profile.heights, profile.dx, axis=1)
    s = profile.x[0] + v * t
    heights = np.column_stack([np.interp(s + d, profile.x, profile.heights[k])
                               for d, k in zip(ahead, track, strict=True)])
    slopes = np.column_stack([np.interp(s + d, profile.x, gradient[k])
                              for d, k in zip(ahead, track, strict=True)])
    band = profile.n_band or (1.0 / profile.length, 0.5 / profile.dx)
    return WheelInputs(heights, slopes, v, run.dt, run.names, profile,
                       (float(band[0]), float(band[1])))
