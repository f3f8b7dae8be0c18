"""Frequency-domain analysis of a closed loop on a rough road, with its infinite variances.

The same pipeline as :func:`randvib.analyze` (road excitation, FRF, ``G_y = H G_in H^H``) on
the FRF of a :class:`~randvib.active.closed_loop.ClosedLoop`. Which variances are infinite in
theory is decided as for a passive vehicle: where the road has no band limit, the exact
response a decade beyond the closed-loop dynamics gives the exponent ``e`` of ``G_y ~ f^e``;
the variance diverges at high frequency when ``e >= -1`` and at low frequency when
``e <= -1``; on one profile or on fully correlated or independent tracks the low end is
read again three decades further down, the lower order kept (as for a passive vehicle:
tracks of slightly different widths hand the low end to a lower order only there). A
closed-loop pole on the imaginary axis makes every output infinite (a
conservative rule: whether the road excites the pole and an output observes it is not
checked, unlike for a passive vehicle).
"""

from __future__ import annotations

import numpy as np

from .._validate import as_frequency_grid, check_speed
from ..analysis import Analysis, default_road_grid
from ..divergence import DEEP_DECADES, check_input_coverage, effective_order, reads_deep_band
from ..road.coherence import FullyCorrelated
from ..road.excitation import excitation
from ..road.psd import RoadPSD
from ..spectra import Divergence, Spectrum
from ..vehicle.frf import MIN_POINTS_PER_BAND, UNDAMPED, half_power_points
from ..warnings import GridResolutionWarning, warn

__all__ = ["analyze_closed_loop", "closed_loop_divergences"]

_POINTS = 17                # points per far band (a decade)
_ZERO = 1e-14               # far PSD below this share of the independent-input one: vanishes
#: ... and in the deep low band below this share (what is read there lies far above the
#: solves' rounding: the stroke of tracks of unequal widths at 5e-6)
_ZERO_DEEP = 1e-10


def analyze_closed_loop(loop, road: RoadPSD, speed: float = 20.0, f=None, *, coherence=None,
                        outputs=None, check_grid: bool = True) -> Analysis:
    """Response spectra of a closed loop driven at ``speed`` over ``road``.

    Parameters
    ----------
    loop : ClosedLoop
    road : RoadPSD
        One-sided per cycle/m.
    speed : float
        [m/s].
    f : array_like, optional
        Frequencies [Hz]; by default the grid :func:`randvib.analyze` would use, built on the
        closed-loop poles.
    coherence : Coherence, optional
        Between the tracks (default fully correlated).
    outputs : sequence of str, optional
        Default all of ``loop.outputs``.
    check_grid : bool
        Warn when the grid under-resolves a closed-loop pole.

    Returns
    -------
    Analysis
        With ``vehicle`` the closed loop.

    Examples
    --------
    >>> import randvib as rv
    >>> car = rv.vehicles.quarter_car()
    >>> loop = rv.active.skyhook(car, 8000.0)
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    >>> res = rv.analyze(loop, road, 20.0)
    >>> bool(res.rms("body.accel") < rv.analyze(car, road, 20.0).rms("body.accel"))
    True
    """
    if not isinstance(road, RoadPSD):
        raise TypeError(f"road: must be a road PSD model (RoadPSD), got {type(road).__name__}")
    v = check_speed(speed)
    default = f is None
    f = default_road_grid([loop], road, v) if f is None else as_frequency_grid(f)
    check_input_coverage(road, f, v, default_grid=default)
    coherence = FullyCorrelated() if coherence is None else coherence
    S_in = excitation(road, f, v, loop.wheel_positions, coherence=coherence)
    H = loop.frf(f, outputs)
    if check_grid:
        check_loop_grid(loop, f)
    spectrum = Spectrum.from_frf(f, H.H, S_in, H.outputs, H.units)
    spectrum = spectrum.with_divergences(
        closed_loop_divergences(loop, road, coherence, v, H.outputs))
    return Analysis(loop, road, coherence, v, f, H, S_in, spectrum, outputs)


def check_loop_grid(loop, f: np.ndarray, *, min_points: int = MIN_POINTS_PER_BAND) -> list[str]:
    """Warn (:class:`~randvib.warnings.GridResolutionWarning`) for every closed-loop pole
    inside the grid whose half-power band ``f_n (1 +- zeta)`` holds < ``min_points``."""
    modes = loop.modes()
    counts = half_power_points(modes.frequency_hz, modes.damping_ratio, f)
    messages = []
    for fn, zeta, count in zip(modes.frequency_hz, modes.damping_ratio, counts, strict=True):
        if 0 <= count < min_points:
            msg = (f"f: the grid has {count} point(s) across the half-power band of the "
                   f"{fn:.4g} Hz closed-loop pole (zeta={zeta:.3g}); use at least "
                   f"{min_points} (e.g. a finer or geometric grid)")
            warn(msg, GridResolutionWarning)
            messages.append(msg)
    return messages


def _slope(f: np.ndarray, G: np.ndarray) -> np.ndarray:
    """Log-log slope between the means of the first and last third of a band (..., nf)."""
    k = max(len(f) // 3, 1)
    lo, hi = G[..., :k].mean(axis=-1), G[..., -k:].mean(axis=-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.log(hi / lo) / (np.log(f[-k:]).mean() - np.log(f[:k]).mean())


def _far_bands(loop, speed: float) -> dict[str, np.ndarray]:
    fn = loop.modes().frequency_hz
    fn = fn[np.isfinite(fn) & (fn > 0)]
    xs = np.array([w[1] for w in loop.wheel_positions])
    ys = np.array([w[2] for w in loop.wheel_positions])
    scale = max(float(np.ptp(xs)), float(np.ptp(ys)), 0.1)
    f_lo = 0.01 * min(float(fn.min()) if fn.size else 1.0, speed / scale)
    f_hi = 20.0 * (float(fn.max()) if fn.size else 1.0)
    low = np.geomspace(f_lo / 10.0, f_lo, _POINTS)
    return {"deep": low * 10.0 ** -DEEP_DECADES, "low": low,
            "high": np.geomspace(f_hi, 10.0 * f_hi, _POINTS)}


def closed_loop_divergences(loop, road, coherence, speed: float,
                            labels, order: float = 0.0) -> dict[str, Divergence]:
    """The outputs among ``labels`` whose variance (or spectral moment ``lambda_order``) is
    infinite in theory, with the reason (``{label: Divergence}``; see the module docstring).

    Parameters
    ----------
    loop : ClosedLoop
    road : RoadPSD
    coherence : Coherence
        Between the tracks.
    speed : float
        [m/s].
    labels : sequence of str
        Outputs of the loop.
    order : float, default 0
        The moment ``lambda_order = integral omega^order G df`` (0: the variance; spectral
        fatigue reads 2 and 4).

    Returns
    -------
    dict of Divergence

    Examples
    --------
    >>> import randvib as rv
    >>> from randvib.road.coherence import FullyCorrelated
    >>> car = rv.vehicles.quarter_car()        # feeding back the tire force (road velocity)
    >>> loop = rv.active.ClosedLoop(car, rv.active.default_actuators(car), 0.05,
    ...                             ["tire.W.force"])
    >>> sorted(closed_loop_divergences(loop, rv.road.ISO8608("C", n_min=0.011),
    ...                                FullyCorrelated(), 20.0, ["actuator.W.force",
    ...                                                          "stroke.W"]))
    ['actuator.W.force']
    """
    labels = list(labels)
    out: dict[str, Divergence] = {}
    slope_low, slope_high = road.tail_slopes()
    slopes = {"deep": slope_low, "low": slope_low, "high": slope_high}
    deep_too = reads_deep_band(coherence)
    read = {}                  # band -> effective order k (p,), NaN where the PSD vanishes
    for where, f in _far_bands(loop, speed).items():
        s = slopes[where]
        if s is None or not np.isfinite(s) or (where == "deep" and not deep_too):
            continue
        L = excitation(road, f, speed, loop.wheel_positions, coherence=coherence).factor
        if L is None:          # (the road excitation is always stored factored)
            raise TypeError("coherence: the road excitation has no factor L (G = L L^H)")
        G_road = np.sum(np.abs(L) ** 2, axis=(0, 1)) / L.shape[0]
        if not np.all(G_road > 0):
            continue
        H = loop.frf(f, labels).H                                        # (nf, p, N)
        G_y = np.sum(np.abs(np.einsum("fpj,jrf->prf", H, L)) ** 2, axis=1)
        reference = np.sum(np.abs(H) ** 2, axis=2).T * G_road            # independent inputs
        zero = _ZERO_DEEP if where == "deep" else _ZERO
        vanishes = G_y.mean(axis=-1) <= zero * reference.mean(axis=-1)
        read[where] = np.where(vanishes, np.nan,
                               effective_order(_slope(f, G_y) - _slope(f, G_road)))
    if "deep" in read:         # the lower reading of the two low bands (NaN: vanished)
        read["low"] = np.fmin(read.get("low", np.nan), read.pop("deep"))
    for where, k in read.items():
        s = slopes[where]
        exponent = 2.0 * k + s
        with np.errstate(invalid="ignore"):                   # (NaN: the output vanishes)
            diverging = (exponent + order >= -1.0 - 1e-9) if where == "high" else \
                (exponent + order <= -1.0 + 1e-9)
        what = "infinite variance" if order == 0 else \
            f"infinite spectral moment lambda_{order:g}"
        for row in np.flatnonzero(diverging):
            label = labels[row]
            out[label] = Divergence(
                f"{label}: {what} — the road PSD (~ n^{s:.3g}) has no "
                f"{'upper' if where == 'high' else 'lower'} band limit and the closed-loop "
                f"{label} follows the road height times f^{k[row]:.3g} at "
                f"{where} frequency (PSD ~ f^{exponent[row]:.3g}); band-limit the road "
                f"({'n_max' if where == 'high' else 'n_min'})", where, float(exponent[row]))
    modes = loop.modes()
    undamped = modes.frequency_hz[np.abs(modes.damping_ratio) < UNDAMPED]
    for fn in undamped:
        for label in labels:
            out[label] = Divergence(
                f"{label}: infinite variance — the closed loop has an undamped pole at "
                f"{fn:.4g} Hz (on the imaginary axis); change the gains", "mode",
                frequency=float(fn))
    return out
