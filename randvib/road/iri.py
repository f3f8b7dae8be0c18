"""The International Roughness Index (IRI), MRI and HRI, per segment from one continuous run.

Every index of this module and of :mod:`randvib.road.roughness` runs a *reference quarter car*
— a linear 2-DOF filter per unit sprung mass, driven by the profile slope at 80 km/h — over the
profile ONCE, and then averages the filter output over whatever stretch is reported (the whole
profile, fixed-length segments, a moving base length). That is the practice of ASTM E1926 and
of profile-analysis software: the car is initialised once (with the profile slope over its
first 11 m), never restarted per segment.

Algorithm (Sayers 1995; ASTM E1926):

1. Where the sampling is finer than the tire's footprint, the profile is smoothed by a 250 mm
   moving average: ``k = max(1, round(0.25 / dx))`` samples, so the slope of the smoothed
   profile is ``(y[i + k] - y[i]) / (k dx)``.
2. That slope drives the car ``x' = A x + B u`` (states ``[zs, zs', zu, zu']`` of the
   slope-input form) with the exact zero-order-hold transition over each step ``dx / v``.
   The initial state is ``[s0, 0, s0, 0]``, ``s0`` the slope over the first 11 m.
3. The rectified output ``|zs' - zu'|`` (a slope, m/m) is averaged: ×1000 gives m/km.

Irregular sampling (``x=``): the profile is the piecewise-linear interpolant of its samples, the
250 mm moving average (when the mean spacing calls for it, same rule as above) is the exact
average of that interpolant, and every step gets its own exact transition matrix; averages are
weighted by step length (the output at each step's end stands for the step, as in step 3).
A uniformly spaced ``x`` takes the regular path. (Sampling a profile differently changes the
IRI at the level of the discretisation of that average: about 0.3 % between 0.25 m and finer
samplings of the same road.)

References
----------
Sayers (1995) [sayers1995]; ASTM E1926-08 [astm_e1926]; Sayers (1989) [sayers1989] (the
half-car index HRI).
"""

from __future__ import annotations

from typing import Any, cast

import numpy as np

from .._validate import check_finite_array, check_positive
from .reference_car import (
    GOLDEN_CAR,
    INITIALISATION_LENGTH,
    ModalCar,
    SegmentIRI,
    golden_car_matrices,
    mean_power,
    run_profile,
    segment_averages,
    segment_shares,
    smoothing_samples,
)

__all__ = [
    "GOLDEN_CAR",
    "GoldenCarRun",
    "SegmentIRI",
    "golden_car_matrices",
    "hri",
    "iri",
    "mri",
]

# ---------------------------------------------------------------------- the run

class GoldenCarRun:
    """One continuous reference-car run over a uniformly sampled profile fed in chunks.

    ``push`` any number of chunks of heights [m] (consecutive samples ``dx`` apart); the
    moving-average tail and the car's state carry over between chunks, so the result does
    not depend on how the profile is split in memory. :meth:`result` returns the
    :class:`SegmentIRI` (or the single IRI [m/km] when ``segment_length`` is None).

    Parameters
    ----------
    dx : float
        Sample spacing [m].
    segment_length : float, optional
        Reporting segment length [m].
    x0 : float
        Position of the first sample [m].
    start : float, optional
        Where the first segment starts [m] (default ``x0``); steps before it count only in
        the overall value.
    car : dict
        Reference car (default :data:`GOLDEN_CAR`).
    power : {1, 2}
        1 averages ``|output|`` (IRI), 2 its square (an RMS, as the Ride Number's index).
    smoothing : bool
        Apply the 250 mm moving average (when ``dx`` calls for it).

    Examples
    --------
    >>> import numpy as np
    >>> y = 0.002 * np.sin(2 * np.pi * np.arange(0.0, 300.0, 0.1) / 8.0)
    >>> run = GoldenCarRun(0.1, segment_length=100.0)
    >>> for chunk in np.array_split(y, 7):
    ...     run.push(chunk)
    >>> res = run.result()
    >>> bool(np.allclose(res.iri, iri(y, 0.1, 100.0).iri, rtol=1e-12))
    True
    """

    def __init__(self, dx: float, segment_length: float | None = None, *, x0: float = 0.0,
                 start: float | None = None, car: dict = GOLDEN_CAR, power: int = 1,
                 smoothing: bool = True):
        self.dx = check_positive("dx", dx)
        self.segment_length = (None if segment_length is None
                               else check_positive("segment_length", segment_length))
        self.x0 = float(x0)
        self.start = self.x0 if start is None else float(start)
        if power not in (1, 2):
            raise ValueError(f"power: must be 1 or 2, got {power!r}")
        self.power = power
        self.k = smoothing_samples(self.dx, smoothing)
        self._car = ModalCar(car)
        self._a, self._b = self._car.step(self.dx / self._car.speed)
        self._lead = round(INITIALISATION_LENGTH / self.dx)
        self._pending = np.zeros(0)
        self._zi: np.ndarray | None = None
        self._n_raw = 0
        self._n_steps = 0
        self._sums = np.zeros(1)
        self._counts = np.zeros(1)
        self._total = 0.0

    def push(self, heights) -> None:
        """Feed the next chunk of heights [m].

        Parameters
        ----------
        heights : array_like
            The next consecutive samples [m], ``dx`` apart (1-D; any length).

        Examples
        --------
        >>> import numpy as np
        >>> y = 0.002 * np.sin(2 * np.pi * np.arange(0.0, 300.0, 0.1) / 8.0)
        >>> run = GoldenCarRun(0.1)
        >>> run.push(y[:1000])
        >>> run.push(y[1000:])
        >>> bool(np.isclose(run.result(), iri(y, 0.1), rtol=1e-12))
        True
        """
        y = check_finite_array("heights", np.atleast_1d(heights), ndim=1)
        self._n_raw += y.size
        self._pending = np.concatenate([self._pending, y])
        if self._zi is None:
            if self._pending.size < self._lead + self.k:
                return
            self._initialise(self._lead)
        self._advance()

    def _initialise(self, lead: int) -> None:
        y, k = self._pending, self.k
        s0 = (y[lead:lead + k].mean() - y[:k].mean()) / (lead * self.dx)
        self._zi = self._car.initial_state(s0)

    def _advance(self) -> None:
        y, k = self._pending, self.k
        m = y.size - k
        if m <= 0:
            return
        slope = (y[k:] - y[:m]) / (k * self.dx)
        out = np.zeros(m)
        zf = np.empty(4, complex)
        from scipy import signal  # deferred: ~0.3 s to import

        for j in range(4):                   # four first-order modal recursions (lfilter)
            a, b, w0 = self._a[j], self._b[j], cast(np.ndarray, self._zi)[j]
            wj, z = signal.lfilter([b], [1.0, -a], slope, zi=np.array([a * w0]))
            out += (self._car.c[j] * wj).real
            zf[j] = z[0] / a
        self._zi = zf
        self._accumulate(out)
        self._pending = y[m:]

    def _accumulate(self, out: np.ndarray) -> None:
        n = self._n_steps + np.arange(out.size)
        self._n_steps += out.size
        value = np.abs(out) ** self.power
        self._total += value.sum()
        if self.segment_length is None:
            self._sums[0] += value.sum()
            self._counts[0] += out.size
            return
        lo = self.x0 + (n + (self.k - 1) / 2.0) * self.dx
        parts = segment_shares(lo, lo + self.dx, self.start, self.segment_length)
        for idx, share in parts:
            keep = (idx >= 0) & (share > 0)
            if not np.any(keep):
                continue
            size = max(int(idx[keep].max()) + 1, self._sums.size)
            self._sums = np.pad(self._sums, (0, size - self._sums.size))
            self._counts = np.pad(self._counts, (0, size - self._counts.size))
            self._sums += np.bincount(idx[keep], weights=(share * value)[keep], minlength=size)
            self._counts += np.bincount(idx[keep], weights=share[keep], minlength=size)

    def result(self):
        """The single IRI [m/km] (``segment_length=None``) or the :class:`SegmentIRI`.

        Returns
        -------
        float or SegmentIRI
            IRI [m/km] of everything pushed, or per segment with the overall value.

        Raises
        ------
        ValueError
            If the profile pushed is not longer than the 11 m initialisation length.

        Examples
        --------
        >>> import numpy as np
        >>> run = GoldenCarRun(0.1)
        >>> run.push(0.002 * np.sin(2 * np.pi * np.arange(0.0, 300.0, 0.1) / 8.0))
        >>> round(run.result(), 4)                           # m/km
        1.1751
        """
        length = (self._n_raw - 1) * self.dx
        if length <= INITIALISATION_LENGTH:
            raise ValueError(f"heights: IRI needs a profile longer than 11 m, got {length:.6g} m")
        if self._zi is None:          # short profile: initialise on what there is
            self._initialise(min(self._lead, self._pending.size - self.k))
            self._advance()
        if self._n_steps == 0:
            raise ValueError("heights: the profile is too short for one filter step")
        overall = mean_power(self._total, self._n_steps, self.power)
        if self.segment_length is None:
            return overall
        keep = self._counts > 0
        seg = np.flatnonzero(keep)
        start = self.start + seg * self.segment_length
        end = np.minimum(start + self.segment_length, self.x0 + length)
        values = mean_power(self._sums[keep], self._counts[keep], self.power)
        return SegmentIRI(start, end, values, overall, self.segment_length)


# ---------------------------------------------------------------------- IRI family

def iri(heights, dx: float | None = None, segment_length: float | None = None, *,
        x=None, start: float | None = None) -> float | SegmentIRI:
    """International Roughness Index [m/km] of a profile, whole or per segment.

    Parameters
    ----------
    heights : array_like, shape (nx,)
        Profile elevations [m].
    dx : float, optional
        Sample spacing [m] of a uniformly sampled profile (or give ``x``).
    segment_length : float, optional
        ``None`` returns the IRI of the whole profile (a float). A length [m] returns the
        IRI of consecutive segments ``[x0 + j L, x0 + (j + 1) L)`` from ONE continuous run
        (the car is initialised once, at the start of the profile) as a :class:`SegmentIRI`;
        a step of the run belongs to the segment holding its midpoint, and the last segment
        is shorter when the profile does not end on a boundary.
    x : array_like, optional
        Sample positions [m] (strictly increasing) instead of ``dx``, for irregular sampling;
        see the module docstring.
    start : float, optional
        Where the first segment starts [m] (default: the first sample; the car still starts
        at the first sample).

    Returns
    -------
    float or SegmentIRI
        IRI in m/km (= mm/m).

    References
    ----------
    Sayers (1995); ASTM E1926-08 (see the module docstring).

    Examples
    --------
    A straight ramp has no roughness:

    >>> import numpy as np
    >>> xs = np.arange(0.0, 500.0, 0.25)
    >>> round(iri(0.01 * xs, 0.25), 9)
    0.0
    >>> seg = iri(0.003 * np.sin(2 * np.pi * xs / 10.0), 0.25, segment_length=100.0)
    >>> seg.start.tolist(), [round(float(v), 2) for v in seg.iri]
    ([0.0, 100.0, 200.0, 300.0, 400.0], [1.5, 1.51, 1.51, 1.51, 1.51])
    """
    if x is None:
        y = check_finite_array("heights", heights, ndim=1)
        if dx is None:
            raise TypeError("dx: give the sample spacing dx [m] or the positions x= [m]")
        run = GoldenCarRun(dx, segment_length, start=start)
        run.push(y)
        return run.result()
    car_run = run_profile(heights, dx, x, GOLDEN_CAR)
    overall, seg = segment_averages(car_run, segment_length, 1, start)
    return overall if seg is None else seg


def _two_tracks(left, right) -> tuple[np.ndarray, np.ndarray]:
    lt = check_finite_array("left", left, ndim=1)
    rt = check_finite_array("right", right, ndim=1)
    if lt.shape != rt.shape:
        raise ValueError(f"right: must have the shape of left {lt.shape}, got {rt.shape}")
    return lt, rt


def mri(left, right, dx: float | None = None, segment_length: float | None = None, *,
        x=None) -> float | SegmentIRI:
    """Mean Roughness Index [m/km]: the mean of the two wheel paths' IRI.

    Same arguments as :func:`iri` with the two tracks' heights [m]; per segment when
    ``segment_length`` is given (``overall`` is then the MRI of the whole profile).

    Parameters
    ----------
    left, right : array_like
        Elevations of the two wheel paths [m], same shape.
    dx : float, optional
        Sample spacing [m] (or give the positions ``x``).
    segment_length : float, optional
        Reporting segment length [m].
    x : array_like, optional
        Sample positions [m] of an irregularly sampled profile.

    Returns
    -------
    float or SegmentIRI
        The index [m/km], or per segment (with ``overall``) when ``segment_length`` is given.

    Examples
    --------
    >>> import numpy as np
    >>> xs = np.arange(0.0, 300.0, 0.25)
    >>> l, r = 0.002 * np.sin(xs), 0.004 * np.sin(xs)
    >>> bool(np.isclose(mri(l, r, 0.25), 1.5 * iri(l, 0.25)))
    True
    """
    lt, rt = _two_tracks(left, right)
    a: Any = iri(lt, dx, segment_length, x=x)
    b: Any = iri(rt, dx, segment_length, x=x)
    if segment_length is None:
        return 0.5 * (a + b)
    return SegmentIRI(a.start, a.end, 0.5 * (a.iri + b.iri), 0.5 * (a.overall + b.overall),
                      a.segment_length)


def hri(left, right, dx: float | None = None, segment_length: float | None = None, *,
        x=None) -> float | SegmentIRI:
    """Half-car Roughness Index [m/km]: the IRI of the average of the two tracks.

    Sayers (1989) [sayers1989]: the golden car run over ``(left + right) / 2`` — a half car
    whose axle averages the two wheel paths, so that roll (the difference) is ignored.
    Because the filter is linear, ``HRI <= MRI`` always.

    Parameters
    ----------
    left, right : array_like
        Elevations of the two wheel paths [m], same shape.
    dx : float, optional
        Sample spacing [m] (or give the positions ``x``).
    segment_length : float, optional
        Reporting segment length [m].
    x : array_like, optional
        Sample positions [m] of an irregularly sampled profile.

    Returns
    -------
    float or SegmentIRI
        The index [m/km], or per segment (with ``overall``) when ``segment_length`` is given.

    Examples
    --------
    Tracks in anti-phase average to a flat road:

    >>> import numpy as np
    >>> xs = np.arange(0.0, 300.0, 0.25)
    >>> round(hri(0.002 * np.sin(xs), -0.002 * np.sin(xs), 0.25), 12)
    0.0
    """
    lt, rt = _two_tracks(left, right)
    return iri(0.5 * (lt + rt), dx, segment_length, x=x)


