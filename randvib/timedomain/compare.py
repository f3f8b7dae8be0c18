"""The time-vs-frequency cross-check: a Newmark simulation against the frequency-domain result.

The simulation synthesizes the road on the band it can represent; the frequency-domain
analysis uses the same band. Per output: RMS both ways with their relative difference, and
the Welch PSD of the simulation against the analytical PSD with a chi-square confidence band.
A Welch estimate averaging ``K`` Hann segments overlapping by half has about
``nu = 1.89 K`` equivalent degrees of freedom (Welch 1967), and ``nu G_est / G`` is
chi-square distributed with ``nu`` degrees of freedom, so ``G_est`` lies in
``[nu G / chi2_(1-alpha/2), nu G / chi2_(alpha/2)]`` with probability ``1 - alpha``.

References
----------
Welch (1967), cited in full in :mod:`randvib.estimate`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy import stats

from .._validate import check_speed
from ..analysis import analyze
from ..road.coherence import Coherence
from ..road.psd import RoadPSD
from ..vehicle.model import VehicleModel
from .simulate import Simulation, default_step, simulate

__all__ = ["CrossCheck", "crosscheck"]


class _Band(RoadPSD):
    """A road restricted to a band (the band the simulation could represent)."""

    def __init__(self, road, lo, hi):
        self.inner = road
        self.finite_at_zero = road.finite_at_zero
        self._set_band(max(lo, road.n_min or 0.0) or None, min(hi, road.n_max or np.inf))

    def _gd(self, n):
        return self.inner(n)

    def _describe(self):
        return f"{self.inner!r} on {self.n_min:.4g}–{self.n_max:.4g} cycles/m"


@dataclass
class CrossCheck:
    """Frequency-domain vs time-domain statistics of the same vehicle, road and speed, as
    returned by :func:`crosscheck`.

    Attributes
    ----------
    table : list of dict
        One row per output: ``output`` (its name), ``rms_frequency`` and ``rms_time`` (the
        frequency-domain RMS and the simulated standard deviation, in the output's unit),
        ``rel_diff`` ``(time - frequency) / frequency`` and ``in_band``, the share (0 to 1)
        of Welch PSD points inside the confidence band of the analytical PSD.
    psd : dict of str to dict of ndarray
        Per output: ``f`` [Hz], the ``welch`` estimate, the ``analytic`` PSD and the band's
        ``lower`` and ``upper`` bounds, one-sided [unit²/Hz].
    confidence : float
        Probability of the band (0 to 1).
    simulation : Simulation
        The time-domain run.
    meta : dict
        ``vehicle`` (name), ``speed`` [m/s], ``duration`` [s], ``dt`` [s], ``nu`` (equivalent
        degrees of freedom of the Welch estimate) and ``n_band`` [cycles/m].

    Examples
    --------
    >>> import randvib as rv
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    >>> cc = rv.timedomain.crosscheck(rv.vehicles.quarter_car(), road, speed=20.0,
    ...                               duration=300.0, rng=1,
    ...                               outputs=["body.accel", "tire.W.force"])
    >>> [round(r["rel_diff"], 3) for r in cc.table]       # RMS: time vs frequency domain
    [0.009, 0.009]
    >>> cc.confidence, round(cc.meta["nu"], 2)
    (0.95, 35.91)
    """

    table: list[dict]
    psd: dict[str, dict[str, np.ndarray]]
    confidence: float
    simulation: Simulation
    meta: dict = field(default_factory=dict)

    def row(self, name: str) -> dict:
        """The table row of one output.

        Parameters
        ----------
        name : str
            An output of the cross-check.

        Returns
        -------
        dict
            ``output``, ``rms_frequency``, ``rms_time`` [the output's unit], ``rel_diff`` and
            ``in_band`` (see :class:`CrossCheck`).

        Raises
        ------
        KeyError
            If ``name`` was not cross-checked.

        Examples
        --------
        >>> import randvib as rv
        >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
        >>> cc = rv.timedomain.crosscheck(rv.vehicles.quarter_car(), road, speed=20.0,
        ...                               duration=300.0, rng=1,
        ...                               outputs=["body.accel", "tire.W.force"])
        >>> r = cc.row("tire.W.force")                      # [N]
        >>> round(r["rms_frequency"]), round(r["rms_time"]), r["in_band"] > 0.9
        (14097, 14220, True)
        """
        for r in self.table:
            if r["output"] == name:
                return r
        raise KeyError(f"name: {name!r} not in the cross-check")

    def summary(self) -> str:
        """A readable table: one line per output with both RMS values, their difference [%]
        and the share of Welch points inside the confidence band [%].

        Returns
        -------
        str

        Examples
        --------
        >>> import randvib as rv
        >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
        >>> cc = rv.timedomain.crosscheck(rv.vehicles.quarter_car(), road, speed=20.0,
        ...                               duration=300.0, rng=1,
        ...                               outputs=["body.accel", "tire.W.force"])
        >>> print(cc.summary())
        time vs frequency domain: quarter car, 20.0 m/s, record 300.0 s, dt 0.0008834 s
        output                      RMS freq    RMS time   diff % in 95% band
        body.accel                    2.9456      2.9714     0.88       92.5%
        tire.W.force                   14097       14220     0.87       92.5%
        """
        lines = [f"time vs frequency domain: {self.meta.get('vehicle')}, "
                 f"{self.meta.get('speed')} m/s, record {self.meta.get('duration')} s, "
                 f"dt {self.meta.get('dt'):.4g} s",
                 f"{'output':<24s}{'RMS freq':>12s}{'RMS time':>12s}{'diff %':>9s}"
                 f"{'in ' + str(int(100 * self.confidence)) + '% band':>12s}"]
        for r in self.table:
            lines.append(f"{r['output']:<24s}{r['rms_frequency']:12.5g}{r['rms_time']:12.5g}"
                         f"{100 * r['rel_diff']:9.2f}{100 * r['in_band']:11.1f}%")
        return "\n".join(lines)


def _default_outputs(vehicle: VehicleModel) -> list[str]:
    """Body and seat accelerations, suspension strokes and tire forces."""
    out = [s for s in ("body.accel", "body.pitch_accel", "body.roll_accel", "seat.accel")
           if s in vehicle.outputs]
    return out + [s for s in vehicle.outputs.labels
                  if s.startswith("stroke") or s.endswith(".force")]


def _resolving_nperseg(vehicle: VehicleModel, sim: Simulation) -> int:
    """Segments resolving the narrowest half-power band ``2 zeta f_n`` with >= 8 Welch bins,
    and short enough for >= 8 segments."""
    m = vehicle.modes()
    osc = m.damping_ratio < 1
    width = float(np.min(2 * m.damping_ratio[osc] * m.frequency_hz[osc])) if osc.any() else 1.0
    nperseg = int(2 ** np.ceil(np.log2(8.0 / (width * sim.dt))))
    return min(nperseg, int(2 ** np.floor(np.log2(sim.t.size / 8))))


def _chi2_band(n_samples: int, nperseg: int, confidence: float) -> tuple[float, float, float]:
    """Equivalent degrees of freedom ``nu`` of the Welch estimate and the factors on the
    exact PSD bounding the estimate with probability ``confidence``."""
    K = max(1, 2 * n_samples // nperseg - 1)
    nu = 1.89 * K
    alpha = 1.0 - confidence
    return nu, nu / stats.chi2.ppf(1 - alpha / 2, nu), nu / stats.chi2.ppf(alpha / 2, nu)


def crosscheck(vehicle: VehicleModel, road: RoadPSD, speed: float = 20.0,
               duration: float = 600.0, dt: float | None = None, rng=None, *,
               coherence: Coherence | None = None, outputs: Sequence[str] | None = None,
               nperseg: int | None = None, confidence: float = 0.95) -> CrossCheck:
    """Cross-check the frequency-domain result against a Newmark simulation.

    Parameters
    ----------
    vehicle : VehicleModel
    road : RoadPSD
        Road PSD model (one-sided per cycle/m).
    speed : float
        [m/s], > 0.
    duration : float
        Simulated record [s] (after the warm-up of :func:`~randvib.timedomain.simulate`).
    dt : float, optional
        Time step [s]. Default: :func:`~randvib.timedomain.simulate`'s (sized to the
        modes), and at most ``1 / (20 n_max v)`` on a road with ``n_max``, so that the
        Welch estimate is compared where the scheme is accurate up to the top of the
        road's band (with the modes' step alone, 3.5 ms for the quarter car, 73 % of the
        stroke's points lay in the 95 % band at 20 m/s, 93 % with this one).
    rng : numpy.random.Generator or int, optional
    coherence : Coherence, optional
        Coherence between tracks (default fully correlated).
    outputs : sequence of str, optional
        Outputs to compare (default body/seat accelerations, strokes and tire forces).
    nperseg : int, optional
        Welch segment length [samples]; default: the narrowest modal half-power band
        resolved with 8 bins, with at least 8 segments.
    confidence : float
        Probability of the PSD confidence band (default 0.95).

    Returns
    -------
    CrossCheck

    References
    ----------
    Welch (1967), cited in full in :mod:`randvib.estimate`.

    Examples
    --------
    Five minutes of a quarter car on a band-limited class C road: the RMS values agree to
    half a per cent and most Welch points lie in the 95 % band of the analytical PSD.

    >>> import randvib as rv
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    >>> cc = rv.timedomain.crosscheck(rv.vehicles.quarter_car(), road, speed=20.0,
    ...                               duration=300.0, rng=1,
    ...                               outputs=["body.accel", "tire.W.force"])
    >>> all(abs(r["rel_diff"]) < 0.01 and r["in_band"] > 0.8 for r in cc.table)
    True
    """
    outputs = _default_outputs(vehicle) if outputs is None else list(outputs)
    if dt is None:
        dt = default_step(vehicle)
        if road.n_max is not None:
            dt = min(dt, 1.0 / (20.0 * road.n_max * check_speed(speed)))
    sim = simulate(vehicle, road, speed, duration, dt, rng, coherence=coherence,
                   outputs=outputs)
    lo, hi = sim.n_band
    band_road = _Band(road, lo, hi)
    v = sim.speed
    fd = analyze(vehicle, band_road, v, np.geomspace(lo * v, hi * v, 6000),
                 coherence=coherence, outputs=outputs)
    nperseg = _resolving_nperseg(vehicle, sim) if nperseg is None else nperseg
    if sim.t.size < 8 * nperseg:
        raise ValueError(f"duration: {duration:.4g} s gives {sim.t.size} samples, fewer than "
                         f"the 8 Welch segments of {nperseg} samples that resolve the modes; "
                         f"use at least {8 * nperseg * sim.dt:.4g} s")
    nu, lo_fac, hi_fac = _chi2_band(sim.t.size, nperseg, confidence)
    est = sim.welch(outputs, nperseg)
    sel = (est.f >= fd.f[0]) & (est.f <= fd.f[-1])
    if np.count_nonzero(sel) < 8:
        raise ValueError(f"duration: {duration:.4g} s is too short for the cross-check: its "
                         f"Welch estimate has {np.count_nonzero(sel)} frequencies in the road's "
                         f"band {fd.f[0]:.3g}–{fd.f[-1]:.3g} Hz; simulate longer")
    exact = analyze(vehicle, band_road, v, est.f[sel], coherence=coherence, outputs=outputs,
                    check_grid=False).spectrum
    table, psd = [], {}
    for name in outputs:
        rms_fd, rms_td = fd.spectrum.rms(name, warn=False), sim.std(name)
        g_est, g_ex = est.psd(name)[sel], exact.psd(name)
        lower, upper = g_ex * lo_fac, g_ex * hi_fac
        table.append({"output": name, "rms_frequency": rms_fd, "rms_time": rms_td,
                      "rel_diff": (rms_td - rms_fd) / rms_fd,
                      "in_band": float(np.mean((g_est >= lower) & (g_est <= upper)))})
        psd[name] = {"f": est.f[sel], "welch": g_est, "analytic": g_ex, "lower": lower,
                     "upper": upper}
    return CrossCheck(table, psd, confidence, sim,
                      {"vehicle": vehicle.name, "speed": v, "duration": duration,
                       "dt": sim.dt, "nu": nu, "n_band": (lo, hi)})
