"""The reference quarter cars of road-roughness indices and one continuous run over a profile.

The golden car of the IRI and the Ride Number's filter share one form: a linear 2-DOF car per
unit sprung mass driven by the profile slope at 80 km/h. This module holds the cars, the exact
zero-order-hold run over a uniformly or irregularly sampled profile (:func:`run_profile`), and
the averaging of the rectified output over segments (:func:`segment_averages`); the indices
built on them are in :mod:`randvib.road.iri` (IRI, MRI, HRI) and :mod:`randvib.road.roughness`
(Ride Number, localized roughness). The algorithm and its references are described there.

References
----------
Sayers (1995) [sayers1995]; ASTM E1926-08 [astm_e1926].
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .._validate import check_finite_array, check_positive

__all__ = [
    "BOUNDARY_TOL",
    "GOLDEN_CAR",
    "INITIALISATION_LENGTH",
    "RIDE_NUMBER_FILTER",
    "SMOOTHING_BASE",
    "CarRun",
    "ModalCar",
    "SegmentIRI",
    "golden_car_matrices",
    "mean_power",
    "quarter_car_matrices",
    "run_profile",
    "segment_averages",
    "segment_shares",
    "smoothing_samples",
]

#: The IRI "golden car" (per unit sprung mass, Sayers 1995): k1 tire, k2 suspension [1/s²],
#: c suspension [1/s], mu unsprung/sprung mass ratio; simulated at 80 km/h.
GOLDEN_CAR = {"k1": 653.0, "k2": 63.3, "c": 6.0, "mu": 0.15, "speed": 80.0 / 3.6}
#: The Ride Number's profile-index filter (Sayers & Karamihas 1996; ASTM E1489-08): the same
#: quarter-car form with these coefficients, at 80 km/h, output averaged as an RMS.
RIDE_NUMBER_FILTER = {"k1": 5120.0, "k2": 390.0, "c": 17.0, "mu": 0.036, "speed": 80.0 / 3.6}
SMOOTHING_BASE = 0.25        # m, ASTM E1926 moving-average base length
INITIALISATION_LENGTH = 11.0  # m, slope used to start the car
BOUNDARY_TOL = 1e-9   # relative tolerance on segment boundaries


def quarter_car_matrices(car: dict = GOLDEN_CAR) -> tuple[np.ndarray, np.ndarray]:
    """State matrices (A, B) of a reference quarter car, states ``[zs, zs', zu, zu']``.

    ``car`` holds ``k1``, ``k2`` [1/s²], ``c`` [1/s] and ``mu`` [-] per unit sprung mass
    (:data:`GOLDEN_CAR`, :data:`RIDE_NUMBER_FILTER`); the input acts through the tire spring.
    """
    k1, k2, c, mu = (float(car[k]) for k in ("k1", "k2", "c", "mu"))
    A = np.array([[0.0, 1.0, 0.0, 0.0], [-k2, -c, k2, c], [0.0, 0.0, 0.0, 1.0],
                  [k2 / mu, c / mu, -(k1 + k2) / mu, -c / mu]])
    B = np.array([0.0, 0.0, 0.0, k1 / mu])
    return A, B


def golden_car_matrices() -> tuple[np.ndarray, np.ndarray]:
    """State matrices (A, B) of the golden car, states ``[zs, zs', zu, zu']``, input road."""
    return quarter_car_matrices(GOLDEN_CAR)


class ModalCar:
    """The slope-input quarter car in modal coordinates ``w = V^-1 x`` (4 decoupled modes).

    Over a step of duration ``dt`` with constant input ``u``: ``w <- a w + b u`` with
    ``a = exp(lam dt)`` and ``b = (a - 1) / lam * V^-1 B`` (exact zero-order hold); the output
    ``zs' - zu'`` is ``Re(c . w)``.
    """

    def __init__(self, car: dict):
        A, B = quarter_car_matrices(car)
        self.lam, V = np.linalg.eig(A)
        self.Vinv = np.linalg.inv(V)
        self.beta = self.Vinv @ B
        self.c = V[0] - V[2]
        self.speed = float(car["speed"])

    def step(self, dt):
        """``(a, b)`` of steps of duration ``dt`` [s] (scalar or (m,)), shapes (..., 4)."""
        a = np.exp(np.multiply.outer(dt, self.lam))
        return a, (a - 1.0) / self.lam * self.beta

    def initial_state(self, slope0: float) -> np.ndarray:
        return self.Vinv @ np.array([slope0, 0.0, slope0, 0.0])


def smoothing_samples(dx: float, smoothing: bool) -> int:
    return max(1, round(SMOOTHING_BASE / dx)) if smoothing else 1


# ---------------------------------------------------------------------- results

@dataclass(frozen=True)
class SegmentIRI:
    """Per-segment IRI of one continuous run: ``iri[j]`` over ``[start[j], end[j])`` [m].

    ``iri`` in m/km; ``overall`` is the IRI of the whole run. The last segment is shorter
    than ``segment_length`` when the profile does not end on a segment boundary.

    Parameters
    ----------
    start, end : numpy.ndarray
        Segment limits [m], shape (nseg,).
    iri : numpy.ndarray
        IRI of each segment [m/km], shape (nseg,).
    overall : float
        IRI of the whole run [m/km].
    segment_length : float
        The nominal segment length [m].

    Examples
    --------
    >>> import numpy as np
    >>> from randvib.road import iri
    >>> y = 0.002 * np.sin(2 * np.pi * np.arange(0.0, 250.0, 0.1) / 8.0)
    >>> seg = iri(y, 0.1, 100.0)
    >>> len(seg), seg.start.tolist(), np.round(seg.length, 1).tolist()
    (3, [0.0, 100.0, 200.0], [100.0, 100.0, 49.9])
    >>> np.round(seg.iri, 4).tolist(), round(seg.overall, 4)          # m/km
    ([1.1735, 1.1763, 1.1695], 1.1738)
    """

    start: np.ndarray
    end: np.ndarray
    iri: np.ndarray
    overall: float
    segment_length: float

    def __len__(self) -> int:
        return int(self.iri.size)

    @property
    def length(self) -> np.ndarray:
        """Segment lengths [m]."""
        return self.end - self.start


@dataclass(frozen=True)
class CarRun:
    """Filter output of one run: step midpoints, lengths [m] and outputs (slope, m/m) at
    the end of each step."""

    mid: np.ndarray
    h: np.ndarray
    out: np.ndarray
    x0: float
    x_end: float

    def values(self, power: int) -> np.ndarray:
        """``|output|^power`` per step, taken at the step's end (ASTM E1926)."""
        return np.abs(self.out) ** power


def segment_shares(lo: np.ndarray, hi: np.ndarray, start: float, L: float):
    """Split steps ``[lo, hi]`` between the segments ``[start + j L, start + (j + 1) L)``.

    Returns ``((a, share_a), (b, share_b))``: the segments holding each step's start and end
    and the fractions of its length in each (a step is shorter than a segment).
    """
    a = np.floor((lo - start) / L + BOUNDARY_TOL).astype(int)
    b = np.floor((hi - start) / L - BOUNDARY_TOL).astype(int)
    edge = start + (a + 1) * L
    share_a = np.clip((np.minimum(hi, edge) - lo) / (hi - lo), 0.0, 1.0)
    return (a, share_a), (b, np.where(b > a, 1.0 - share_a, 0.0))


def mean_power(sums, weights, power: int):
    mean = np.asarray(sums) / np.asarray(weights)
    val = 1000.0 * mean if power == 1 else np.sqrt(mean)
    return float(val) if np.ndim(val) == 0 else val


def _uniform_run(y: np.ndarray, dx: float, car: dict, smoothing: bool, x0: float) -> CarRun:
    """The whole run over a uniform profile, keeping every step's output."""
    k = smoothing_samples(dx, smoothing)
    carm = ModalCar(car)
    lead = min(round(INITIALISATION_LENGTH / dx), y.size - k)
    s0 = (y[lead:lead + k].mean() - y[:k].mean()) / (lead * dx)
    a, b = carm.step(dx / carm.speed)
    w0 = carm.initial_state(s0)
    slope = (y[k:] - y[:-k]) / (k * dx)
    out = np.zeros(slope.size)
    from scipy import signal  # deferred: ~0.3 s to import

    for j in range(4):
        wj, _ = signal.lfilter([b[j]], [1.0, -a[j]], slope, zi=np.array([a[j] * w0[j]]))
        out += (carm.c[j] * wj).real
    mid = x0 + (np.arange(slope.size) + k / 2.0) * dx
    return CarRun(mid, np.full(slope.size, dx), out, x0, x0 + (y.size - 1) * dx)


def _box_average(x: np.ndarray, y: np.ndarray, q: np.ndarray, base: float) -> np.ndarray:
    """Exact ``base``-long moving average of the piecewise-linear interpolant at ``q``."""
    h = np.diff(x)
    F = np.concatenate([[0.0], np.cumsum(0.5 * (y[1:] + y[:-1]) * h)])
    m = np.diff(y) / h

    def antiderivative(p):
        i = np.clip(np.searchsorted(x, p, side="right") - 1, 0, x.size - 2)
        t = p - x[i]
        return F[i] + y[i] * t + 0.5 * m[i] * t * t

    return (antiderivative(q + base / 2) - antiderivative(q - base / 2)) / base


def _modal_scan(a: np.ndarray, bu: np.ndarray, w0: np.ndarray) -> np.ndarray:
    """``w[n+1] = a[n] w[n] + bu[n]`` for (m, 4) arrays; returns ``w[1..m]`` (m, 4).

    Solved block by block in closed form, ``w = P (w_s + cumsum(bu / P))`` with ``P`` the
    running product of ``a`` inside the block; blocks end before ``|1/P|`` passes e^30.
    """
    m = a.shape[0]
    out = np.empty((m, 4), complex)
    decay = np.cumsum(-np.log(np.abs(a)).max(axis=1))
    s, w = 0, w0
    while s < m:
        base = decay[s - 1] if s else 0.0
        e = max(int(np.searchsorted(decay, base + 30.0, side="right")), s + 1)
        P = np.cumprod(a[s:e], axis=0)
        out[s:e] = P * (w + np.cumsum(bu[s:e] / P, axis=0))
        w = out[e - 1]
        s = e
    return out


def _irregular_run(x: np.ndarray, y: np.ndarray, car: dict, smoothing: bool) -> CarRun:
    """The run over a non-uniform profile (piecewise-linear between samples)."""
    carm = ModalCar(car)
    mean_dx = (x[-1] - x[0]) / (x.size - 1)
    if smoothing_samples(mean_dx, smoothing) > 1:
        B = SMOOTHING_BASE
        pos = x[(x >= x[0] + B / 2 - BOUNDARY_TOL) & (x <= x[-1] - B / 2 + BOUNDARY_TOL)]
        ys = _box_average(x, y, pos, B)
    else:
        pos, ys = x, y
    if pos.size < 2 or pos[-1] - pos[0] <= INITIALISATION_LENGTH:
        raise ValueError(f"heights: a quarter-car index (IRI, RN) needs a profile longer "
                         f"than 11 m (its initialisation length), got {x[-1] - x[0]:.6g} m")
    h = np.diff(pos)
    slope = np.diff(ys) / h
    s0 = (np.interp(pos[0] + INITIALISATION_LENGTH, pos, ys) - ys[0]) / INITIALISATION_LENGTH
    a, b = carm.step(h / carm.speed)
    w = _modal_scan(a, b * slope[:, None], carm.initial_state(s0))
    out = (w @ carm.c).real
    return CarRun(0.5 * (pos[1:] + pos[:-1]), h, out, float(x[0]), float(x[-1]))


def run_profile(heights, dx, x, car: dict, smoothing: bool = True,
                name: str = "heights") -> CarRun:
    """One continuous run of ``car`` over heights [m] sampled every ``dx`` [m] or at ``x`` [m].

    Uniform sampling (``dx``, or a uniform ``x``) follows ASTM E1926 exactly; irregular
    sampling treats the profile as piecewise linear (see :mod:`randvib.road.iri`).
    """
    y = check_finite_array(name, heights, ndim=1)
    if x is None:
        if dx is None:
            raise TypeError("dx: give the sample spacing dx [m] or the positions x= [m]")
        dx = check_positive("dx", dx)
        if (y.size - 1) * dx <= INITIALISATION_LENGTH:
            raise ValueError(f"{name}: a quarter-car index (IRI, RN) needs a profile longer "
                             f"than 11 m (its initialisation length), got "
                             f"{(y.size - 1) * dx:.6g} m")
        return _uniform_run(y, dx, car, smoothing, 0.0)
    xs = _check_positions(x, y.size)
    if dx is not None:
        raise TypeError("dx: give either dx or x=, not both")
    step = np.diff(xs)
    if np.abs(step - step.mean()).max() <= 1e-9 * step.mean():
        return _uniform_run(y, float(step.mean()), car, smoothing, float(xs[0]))
    return _irregular_run(xs, y, car, smoothing)


def _check_positions(x, n: int) -> np.ndarray:
    xs = check_finite_array("x", x, ndim=1)
    if xs.size != n:
        raise ValueError(f"x: expected {n} positions (one per height), got {xs.size}")
    if n < 2 or np.any(np.diff(xs) <= 0):
        i = int(np.flatnonzero(np.diff(xs) <= 0)[0]) if n >= 2 else 0
        raise ValueError(f"x: positions must be strictly increasing, but x[{i}]="
                         f"{xs[i]!r} and x[{i + 1}]={xs[min(i + 1, n - 1)]!r}")
    return xs


def segment_averages(run: CarRun, segment_length: float | None, power: int,
                    start: float | None = None):
    """Length-weighted averages of ``|out|^power`` over the whole run and its segments.

    Returns ``(overall, SegmentIRI or None)``: ×1000 (m/km) for ``power=1``, the root
    (an RMS, m/m) for ``power=2``; segments ``[start + j L, start + (j + 1) L)`` [m], steps
    cut by a boundary shared by length.
    """
    value = run.values(power) * run.h
    overall: Any = mean_power(value.sum(), run.h.sum(), power)
    if segment_length is None:
        return overall, None
    L = check_positive("segment_length", segment_length)
    first = run.x0 if start is None else float(start)
    if np.any(run.h >= L):
        raise ValueError(f"segment_length: must exceed the sample spacing, got {L!r} m")
    nseg = int(np.floor((run.x_end - first) / L + BOUNDARY_TOL)) + 1
    if nseg <= 0:
        raise ValueError(f"start: must lie before the end of the profile, got {start!r}")
    sums, wts = np.zeros(nseg + 1), np.zeros(nseg + 1)
    for idx, share in segment_shares(run.mid - run.h / 2, run.mid + run.h / 2, first, L):
        keep = (idx >= 0) & (share > 0)
        sums += np.bincount(idx[keep], weights=(share * value)[keep], minlength=nseg + 1)
        wts += np.bincount(idx[keep], weights=(share * run.h)[keep], minlength=nseg + 1)
    seg = np.flatnonzero(wts > 0)
    seg_start = first + seg * L
    end = np.minimum(seg_start + L, run.x_end)
    return overall, SegmentIRI(seg_start, end, mean_power(sums[seg], wts[seg], power),
                               overall, L)


