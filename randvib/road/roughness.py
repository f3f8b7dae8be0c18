"""Roughness indices beyond the IRI: the Ride Number and the localized-roughness scan.

Both run a reference quarter car once over the profile (:mod:`randvib.road.reference_car`):
the Ride Number's filter (an RMS profile index turned into a 0–5 rating), and the golden car
whose output is averaged over a short moving base length to find the places a smoothness
specification flags.

References
----------
Sayers & Karamihas (1996) [sayers1996]; ASTM E1489-08 [astm_e1489] (from NCHRP 1-23, Janoff
et al. 1985, NCHRP Report 275); ASTM E1926-08 [astm_e1926] (IRI); the continuous IRI over a
25 ft (7.6 m) base of profile-analysis practice (FHWA ProVAL's smoothness assurance).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validate import check_finite_array, check_positive
from .reference_car import (
    BOUNDARY_TOL,
    GOLDEN_CAR,
    RIDE_NUMBER_FILTER,
    run_profile,
    segment_averages,
)

__all__ = ["Exceedance", "LocalizedRoughness", "RideNumber", "localized_roughness",
           "ride_number"]


@dataclass(frozen=True)
class RideNumber:
    """Ride Number (0–5, 5 = perfectly smooth) and its profile index PI [m/m].

    ``profile_index`` has one row per track (one value, or one per segment); ``rn`` is a
    float, or an array per segment with ``start``/``end`` [m].

    Parameters
    ----------
    rn : float or numpy.ndarray
        Ride Number [-], ``5 exp(-160 PI)``.
    profile_index : numpy.ndarray
        Profile index PI of each track [m/m] (per segment: shape (tracks, nseg)).
    start, end : numpy.ndarray, optional
        Segment limits [m] when computed per segment.

    Examples
    --------
    >>> import numpy as np
    >>> y = 0.002 * np.sin(2 * np.pi * np.arange(0.0, 300.0, 0.1) / 8.0)
    >>> res = ride_number(y, 0.1)
    >>> round(res.rn, 3), bool(np.isclose(res.rn, 5 * np.exp(-160 * res.profile_index[0])))
    (4.141, True)
    """

    rn: float | np.ndarray
    profile_index: np.ndarray
    start: np.ndarray | None = None
    end: np.ndarray | None = None


def ride_number(heights, dx: float | None = None, segment_length: float | None = None, *,
                x=None) -> RideNumber:
    """Ride Number of one or two profile tracks (ASTM E1489, NCHRP 1-23).

    Each track is smoothed by the 250 mm moving average and filtered with the quarter-car
    form of :data:`RIDE_NUMBER_FILTER` at 80 km/h (initialised like the IRI); its profile
    index ``PI`` is the RMS of the filter's slope output [m/m]. Two tracks combine as
    ``PI = sqrt((PI_L² + PI_R²) / 2)`` and ``RN = 5 exp(-160 PI)``.

    Parameters
    ----------
    heights : array_like, shape (nx,) or (2, nx)
        Elevations [m] of one track or of the left and right tracks.
    dx, segment_length, x
        As for :func:`~randvib.road.iri.iri`.

    Returns
    -------
    RideNumber

    References
    ----------
    Sayers & Karamihas (1996); ASTM E1489-08 (see the module docstring).

    Examples
    --------
    >>> import numpy as np
    >>> ride_number(np.zeros(1000), 0.25).rn      # a perfectly smooth road
    5.0
    """
    h = check_finite_array("heights", heights)
    tracks = h[None, :] if h.ndim == 1 else h
    if tracks.ndim != 2 or tracks.shape[0] not in (1, 2):
        raise ValueError(f"heights: expected shape (nx,) or (2, nx), got {h.shape}")
    pis, seg = [], None
    for t in tracks:
        run = run_profile(t, dx, x, RIDE_NUMBER_FILTER)
        overall, seg = segment_averages(run, segment_length, 2)
        pis.append(overall if seg is None else seg.iri)
    pi = np.array(pis)
    combined = np.sqrt(np.mean(pi ** 2, axis=0))
    rn = 5.0 * np.exp(-160.0 * combined)
    if seg is None:
        return RideNumber(float(rn), pi)
    return RideNumber(rn, pi, seg.start, seg.end)


# ---------------------------------------------------------------------- localized roughness

@dataclass(frozen=True)
class Exceedance:
    """A stretch where the continuous IRI exceeds the threshold: ``[start, end]`` [m],
    its ``length`` [m] and the ``peak`` continuous IRI [m/km] in it.

    Parameters
    ----------
    start, end : float
        Limits of the stretch [m].
    length : float
        ``end - start`` [m].
    peak : float
        Highest continuous IRI in the stretch [m/km].

    Examples
    --------
    See :class:`LocalizedRoughness`.

    >>> Exceedance(10.0, 12.5, 2.5, 4.2).length
    2.5
    """

    start: float
    end: float
    length: float
    peak: float


@dataclass(frozen=True)
class LocalizedRoughness:
    """Continuous IRI [m/km] at ``position`` [m] (centre of each base length) and the
    stretches where it exceeds ``threshold`` [m/km].

    Parameters
    ----------
    position : numpy.ndarray
        Centres of the base-length windows [m].
    iri : numpy.ndarray
        Continuous IRI at ``position`` [m/km].
    base_length : float
        Window length [m].
    threshold : float
        The threshold [m/km].
    exceedances : tuple of Exceedance
        The stretches above the threshold, in order.

    Examples
    --------
    A smooth road with a 20 m rough patch at 140–160 m:

    >>> import numpy as np
    >>> x = np.arange(0.0, 300.0, 0.1)
    >>> y = 2e-4 * np.sin(2 * np.pi * x / 8.0) + np.where((x > 140) & (x < 160),
    ...                                                   0.01 * np.sin(2 * np.pi * x / 4.0), 0)
    >>> scan = localized_roughness(y, 0.1, threshold=3.0)
    >>> [(e.start, e.end) for e in scan.exceedances], round(scan.total_length, 1)
    ([(138.4, 163.3)], 24.9)
    """

    position: np.ndarray
    iri: np.ndarray
    base_length: float
    threshold: float
    exceedances: tuple[Exceedance, ...]

    @property
    def total_length(self) -> float:
        """Summed length of the exceedances [m]."""
        return float(sum(e.length for e in self.exceedances))


def localized_roughness(heights, dx: float | None = None, *, threshold: float,
                        base_length: float = 7.6, x=None) -> LocalizedRoughness:
    """Continuous IRI over a short base length and the places it exceeds a threshold.

    The localized-roughness scan of smoothness specifications: one continuous golden-car run
    (as :func:`~randvib.road.iri.iri`); at every step midpoint, the IRI of the window of
    ``base_length`` [m] centred there (default 7.6 m = 25 ft; steps cut by the window's ends
    count for the part inside, as in IRI segments), evaluated where the whole window lies in
    the run.
    Consecutive positions above ``threshold`` [m/km] form one :class:`Exceedance`, from the
    first to the last such position.

    Parameters
    ----------
    heights : array_like, shape (nx,)
        Profile elevations [m].
    dx : float, optional
        Sample spacing [m] (or ``x``).
    threshold : float
        IRI limit [m/km] (> 0).
    base_length : float
        Base length of the continuous IRI [m].
    x : array_like, optional
        Sample positions [m] for irregular sampling.

    Returns
    -------
    LocalizedRoughness

    Examples
    --------
    >>> import numpy as np
    >>> xs = np.arange(0.0, 200.0, 0.05)
    >>> bump = 0.01 * np.sin(np.pi * np.clip(xs - 100.0, 0.0, 1.0)) ** 2   # 1 m, 10 mm
    >>> scan = localized_roughness(bump, 0.05, threshold=2.0)
    >>> [(round(e.start, 1), round(e.end, 1)) for e in scan.exceedances]  # windows touching it
    [(97.7, 105.1)]
    """
    thr = check_positive("threshold", threshold)
    B = check_positive("base_length", base_length)
    run = run_profile(heights, dx, x, GOLDEN_CAR)
    edges = np.concatenate([run.mid - run.h / 2, [run.mid[-1] + run.h[-1] / 2]])
    C = np.concatenate([[0.0], np.cumsum(run.values(1) * run.h)])   # piecewise linear
    tol = BOUNDARY_TOL * B
    inside = (run.mid - B / 2 >= edges[0] - tol) & (run.mid + B / 2 <= edges[-1] + tol)
    if not np.any(inside):
        raise ValueError(f"base_length: must be shorter than the run, got {B!r} m")
    pos = run.mid[inside]
    cont = 1000.0 * (np.interp(pos + B / 2, edges, C) - np.interp(pos - B / 2, edges, C)) / B
    return LocalizedRoughness(pos, cont, B, thr, _exceedances(pos, cont, thr))


def _exceedances(pos: np.ndarray, value: np.ndarray, thr: float) -> tuple[Exceedance, ...]:
    above = np.concatenate([[False], value > thr, [False]])
    edges = np.flatnonzero(np.diff(above.astype(int)))
    out = []
    for a, b in zip(edges[::2], edges[1::2], strict=True):     # [a, b) runs above
        out.append(Exceedance(float(pos[a]), float(pos[b - 1]), float(pos[b - 1] - pos[a]),
                              float(value[a:b].max())))
    return tuple(out)
