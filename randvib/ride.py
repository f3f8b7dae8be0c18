"""Ride and road-load indices: RMS accelerations, ISO 2631-1 weighting, stroke, DLC, lift-off.

* RMS vertical, pitch and roll body acceleration and driver-seat acceleration (Chen et al.
  2019, eq. 11–13 [chen2019]), from the response PSDs of :func:`randvib.analyze`.
* ISO 2631-1 frequency-weighted RMS acceleration ``a_w = sqrt(integral |W(f)|² G(f) df)``
  with the standard's filters and its annex-C comfort reactions (defined in
  :mod:`randvib.iso2631`, re-exported here as ``weighting``, ``WEIGHTINGS``,
  ``COMFORT_SCALE``, ``comfort_reaction``).
* Suspension stroke RMS per corner (Chen et al. 2019, eq. 14–15 — computed with the full response
  cross-spectra, which eq. 15 as printed omits).
* Dynamic tire load RMS ``sigma_P`` and relative dynamic load (dynamic load coefficient)
  ``DLC = sigma_P / P0`` per wheel (Chen et al. 2019, eq. 16–20); probability of wheel
  lift-off ``P(P0 + P_dyn < 0) = Phi(-1/DLC)`` for the Gaussian contact force (Sun 2013,
  §3.3 [sun2013]); and the fourth-power road-damage factor ``E[P⁴]/P0⁴ = 1 + 6 s² + 3 s⁴``
  with ``s = DLC``.
* Static sag per suspension stroke, the body's ride frequencies (bounce, pitch, roll) and
  their pitch/bounce ratio (:mod:`randvib.vehicle.body_modes`), so that studies can
  constrain them.
"""

from __future__ import annotations

import functools
import math
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from ._validate import as_frequency_grid, check_finite_array
from .analysis import AnalysableModel, Analysis, analyze
from .fatigue.index import DamageSettings
from .indices import (
    REGISTRY,
    IndexStats,
    covariance_pairs,
    damage_factor,
    liftoff_probability,
    needed_outputs,
    seat_channel,
)
from .iso2631 import COMFORT_SCALE, WEIGHTINGS, comfort_reaction, weighting
from .vehicle.body_modes import body_modes
from .vehicle.model import VehicleModel
from .vehicle.statics import static_equilibrium

__all__ = [
    "COMFORT_SCALE",
    "WEIGHTINGS",
    "RideIndices",
    "comfort_reaction",
    "damage_factor",
    "index_stats",
    "liftoff_probability",
    "ride_indices",
    "weighted_rms",
    "weighting",
    "weighting_squared",
]


@functools.lru_cache(maxsize=32)
def _weighting_squared(name: str, f_bytes: bytes) -> np.ndarray:
    """|W(f)|² for a frequency grid given as bytes (cached: sweeps reuse one grid)."""
    return np.abs(weighting(name, np.frombuffer(f_bytes, dtype=np.float64))) ** 2


def weighting_squared(name: str, f) -> np.ndarray:
    """``|W(f)|²`` of an ISO 2631-1 weighting on a grid ``f`` [Hz] (cached per grid, so that
    sweeps over one grid compute it once; read-only).

    Parameters
    ----------
    name : {"Wk", "Wd", "Wc", "We", "Wf"}
        The weighting (:func:`randvib.iso2631.weighting`).
    f : array_like
        Frequencies [Hz] (>= 0).

    Returns
    -------
    ndarray
        ``|W(f)|²`` [1], read-only (the same array for the same grid).

    Examples
    --------
    >>> import numpy as np
    >>> f = np.linspace(0.5, 80.0, 160)
    >>> bool(np.array_equal(weighting_squared("Wk", f), np.abs(weighting("Wk", f)) ** 2))
    True
    >>> round(float(weighting_squared("Wk", [4.0])[0]), 4)      # |Wk(4 Hz)|² = 0.9672²
    0.9354
    """
    out = _weighting_squared(name, np.ascontiguousarray(f, dtype=np.float64).tobytes())
    out.flags.writeable = False
    return out


def weighted_rms(f, psd, name: str = "Wk") -> float:
    """Frequency-weighted RMS ``sqrt(integral |W(f)|² G(f) df)`` of an acceleration PSD.

    ``f`` [Hz], ``psd`` one-sided [(m/s²)²/Hz]; returns [m/s²].

    Parameters
    ----------
    f : array_like
        Frequency grid [Hz], increasing.
    psd : array_like
        One-sided acceleration PSD on ``f`` [(m/s²)²/Hz] (rotational: [(rad/s²)²/Hz] with
        ``We``).
    name : {"Wk", "Wd", "Wc", "We", "Wf"}, default "Wk"
        The ISO 2631-1 weighting.

    Returns
    -------
    float
        ``a_w`` [m/s²] (trapezoidal integral over the grid).

    Raises
    ------
    ValueError
        For a bad grid, or a ``psd`` of another shape, with NaN or inf, or negative.

    Examples
    --------
    A PSD of ``1 / |Wk|²`` on 1–10 Hz weighs to ``sqrt(10 - 1) = 3`` m/s²; the vehicle's
    weighted index is this integral of its body acceleration (no seat):

    >>> import numpy as np
    >>> import randvib as rv
    >>> f = np.linspace(1.0, 10.0, 91)
    >>> round(weighted_rms(f, 1.0 / weighting_squared("Wk", f)), 12)
    3.0
    >>> res = rv.analyze(rv.vehicles.quarter_car(),
    ...                  rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 20.0)
    >>> aw = weighted_rms(res.f, res.psd("body.accel"))
    >>> bool(np.isclose(aw, rv.RideIndices.from_analysis(res).weighted_accel_rms, rtol=1e-12))
    True
    """
    f = as_frequency_grid(f)
    g = check_finite_array("psd", psd)
    if g.shape != f.shape:
        raise ValueError(f"psd: expected shape {f.shape}, got {g.shape}")
    if g.size and g.min() < 0:
        k = int(np.argmin(g))
        raise ValueError(f"psd: a PSD is never negative, got psd[{k}]={float(g[k])!r}")
    return float(np.sqrt(np.trapezoid(np.abs(weighting(name, f)) ** 2 * g, f)))


@dataclass
class RideIndices:
    """Ride and road-load indices of one vehicle on one road at one speed.

    Accelerations in m/s², rotational in rad/s², strokes and sags in m, forces in N,
    frequencies in Hz; ``None`` where the model has no such coordinate. Per-wheel,
    per-corner and per-body-mode indices are dicts keyed by tag.

    Parameters
    ----------
    vehicle, road : str
        Names of the vehicle and the road.
    speed : float
        [m/s].
    body_accel_rms, pitch_accel_rms, roll_accel_rms, seat_accel_rms : float or None
        RMS body vertical [m/s²], pitch [rad/s²], roll [rad/s²] and seat [m/s²]
        accelerations.
    weighted_accel_rms : float
        ISO 2631-1 Wk-weighted RMS ``a_w`` [m/s²].
    weighted_at : str
        Where ``a_w`` is taken: ``"seat"`` or ``"body"``.
    comfort : str
        ISO 2631-1 Annex C reaction to ``a_w`` (``"n/a"`` when the model has no
        acceleration output to weigh).
    stroke_rms, static_sag : dict of str to float
        Per stroke: RMS stroke and static sag [m].
    tire_force_rms, static_load : dict of str to float
        Per wheel: dynamic tire-force RMS ``sigma_P`` and static load ``P0`` [N].
    dlc, liftoff_probability, damage_factor : dict of str to float
        Per wheel: ``sigma_P / P0``, ``Phi(-1/DLC)`` and ``E[P⁴]/P0⁴`` [1].
    body_frequency : dict of str to float
        Undamped body bounce/pitch/roll frequencies [Hz].
    pitch_bounce_ratio : float or None
        Pitch over bounce frequency [1].
    actuator_force_rms, actuator_power, actuator_absolute_power : dict of str to float
        Per actuator of a closed loop: force RMS [N], mean power ``E[u v]`` and mean
        absolute power ``E|u v|`` [W].
    damage : dict of str to float
        Fatigue damage per km [1/km] per output (with fatigue settings).

    Examples
    --------
    Made by :func:`ride_indices` or :meth:`from_analysis`; the per-wheel indices are the
    closed forms of the registry on the tire-force RMS:

    >>> import randvib as rv
    >>> res = rv.analyze(rv.vehicles.quarter_car(),
    ...                  rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 20.0)
    >>> ri = RideIndices.from_analysis(res)
    >>> ri.dlc["W"] == ri.tire_force_rms["W"] / ri.static_load["W"]
    True
    >>> ri.liftoff_probability["W"] == liftoff_probability(ri.dlc["W"])
    True
    >>> round(ri.weighted_accel_rms, 3), ri.weighted_at, ri.comfort        # m/s²
    (1.775, 'body', 'very uncomfortable')
    """

    vehicle: str
    road: str
    speed: float
    body_accel_rms: float | None
    pitch_accel_rms: float | None
    roll_accel_rms: float | None
    seat_accel_rms: float | None
    weighted_accel_rms: float
    weighted_at: str
    comfort: str
    stroke_rms: dict[str, float] = field(default_factory=dict)
    tire_force_rms: dict[str, float] = field(default_factory=dict)
    static_load: dict[str, float] = field(default_factory=dict)
    dlc: dict[str, float] = field(default_factory=dict)
    liftoff_probability: dict[str, float] = field(default_factory=dict)
    damage_factor: dict[str, float] = field(default_factory=dict)
    static_sag: dict[str, float] = field(default_factory=dict)
    body_frequency: dict[str, float] = field(default_factory=dict)
    pitch_bounce_ratio: float | None = None
    actuator_force_rms: dict[str, float] = field(default_factory=dict)
    actuator_power: dict[str, float] = field(default_factory=dict)
    actuator_absolute_power: dict[str, float] = field(default_factory=dict)
    damage: dict[str, float] = field(default_factory=dict)

    def to_dict(self) -> dict:
        """Plain-Python dict (JSON-serialisable).

        Returns
        -------
        dict
            Every field by name, per-wheel/stroke/mode entries as nested dicts (units as
            in the class docstring).

        Examples
        --------
        >>> import json
        >>> import randvib as rv
        >>> ri = rv.ride_indices(rv.vehicles.quarter_car(),
        ...                      rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 20.0)
        >>> d = ri.to_dict()
        >>> d["dlc"] == ri.dlc, json.loads(json.dumps(d)) == d
        (True, True)
        """
        return asdict(self)

    def summary(self) -> str:
        """A readable multi-line summary.

        Returns
        -------
        str
            One line per scalar index with its unit, then strokes and sags [mm], body
            frequencies [Hz], actuators, and a table of the per-wheel indices (P0 and
            sigma_P in kN).

        Examples
        --------
        >>> import randvib as rv
        >>> ri = rv.ride_indices(rv.vehicles.quarter_car(),
        ...                      rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 20.0)
        >>> print(ri.summary().splitlines()[0])
        quarter car on ISO8608('C') at 20.00 m/s (72.0 km/h)
        >>> ri.summary().splitlines()[1].split()[-2:]
        ['2.946', 'm/s^2']
        """
        lines = [f"{self.vehicle} on {self.road} at {self.speed:.2f} m/s "
                 f"({3.6 * self.speed:.1f} km/h)"]

        def opt(label, value, unit):
            if value is not None:
                lines.append(f"  {label:<34s}{value:10.4g} {unit}")

        opt("RMS body vertical acceleration", self.body_accel_rms, "m/s^2")
        opt("RMS body pitch acceleration", self.pitch_accel_rms, "rad/s^2")
        opt("RMS body roll acceleration", self.roll_accel_rms, "rad/s^2")
        opt("RMS seat vertical acceleration", self.seat_accel_rms, "m/s^2")
        opt(f"ISO 2631 Wk-weighted ({self.weighted_at})", self.weighted_accel_rms, "m/s^2")
        lines.append(f"  {'comfort (ISO 2631-1 Annex C)':<34s}{self.comfort:>10s}")
        if self.stroke_rms:
            lines.append("  suspension stroke RMS [mm]: " + ", ".join(
                f"{k} {1e3 * v:.2f}" for k, v in self.stroke_rms.items()))
        if self.static_sag:
            lines.append("  static sag [mm]: " + ", ".join(
                f"{k} {1e3 * v:.1f}" for k, v in self.static_sag.items()))
        if self.body_frequency:
            lines.append("  body ride frequencies [Hz]: " + ", ".join(
                f"{k} {v:.3f}" for k, v in self.body_frequency.items()))
        for a, u in self.actuator_force_rms.items():
            lines.append(f"  actuator {a}: force RMS {u:.4g} N, mean power "
                         f"{self.actuator_power.get(a, float('nan')):.4g} W, mean absolute "
                         f"power {self.actuator_absolute_power.get(a, float('nan')):.4g} W")
        lines.append("  wheel   P0 [kN]  sigma_P [kN]     DLC   P(lift-off)  E[P^4]/P0^4")
        for w in self.dlc:
            lines.append(f"  {w:<6s}{self.static_load[w] / 1e3:9.2f}"
                         f"{self.tire_force_rms[w] / 1e3:13.3f}"
                         f"{self.dlc[w]:9.4f}{self.liftoff_probability[w]:13.3e}"
                         f"{self.damage_factor[w]:12.4f}")
        return "\n".join(lines)

    @classmethod
    def from_analysis(cls, res: Analysis, lines=None, *, check: bool = True,
                      fatigue: DamageSettings | None = None) -> RideIndices:
        """Compute the indices (:data:`randvib.indices.REGISTRY`) from an
        :class:`~randvib.analysis.Analysis` result.

        Parameters
        ----------
        res : Analysis
            A :func:`randvib.analyze` result.
        lines : LineSpectrum, optional
            Periodic lines (e.g. of slab joints, :class:`~randvib.periodic.LineSpectrum`)
            whose mean squares add to the random ones; lift-off probability and the damage
            factor then treat the combined load as Gaussian with the combined sigma (an
            approximation: the periodic part is not Gaussian).
        check : bool
            False skips the variance-truncation diagnostics (for speed in loops whose grid
            has been checked once).
        fatigue : DamageSettings, optional
            S–N curves and stress scales (:class:`~randvib.fatigue.DamageSettings`): adds
            :attr:`damage`, the fatigue damage per km [1/km] of its outputs.

        Returns
        -------
        RideIndices

        Examples
        --------
        >>> import randvib as rv
        >>> res = rv.analyze(rv.vehicles.quarter_car(), rv.road.ISO8608("C", n_min=0.011,
        ...                  n_max=2.83), 20.0)
        >>> curve = rv.fatigue.SNCurve.from_point(71e6, 2e6, 3.0, range=True)    # Pa
        >>> settings = rv.fatigue.DamageSettings({"stroke.W": curve}, {"stroke.W": 5e9})
        >>> ri = RideIndices.from_analysis(res, fatigue=settings)
        >>> round(ri.dlc["W"], 3), f"{ri.damage['stroke.W']:.3e}"            # [1], [1/km]
        (0.288, '1.344e-03')
        """
        stats = index_stats(res, lines, check=check, fatigue=fatigue)
        available, _ = _index_plan(tuple(res.spectrum.labels), stats.wheels,
                                   tuple(REGISTRY.items()))
        values: dict[str, Any] = {}
        for name, entry in REGISTRY.items():
            if entry.per == "output":
                v = entry.formula(stats) if fatigue is not None else {}
                values[name] = {k: float(x[0]) for k, x in v.items()}
                continue
            if name == "speed" or name not in available or \
                    (name == "static_sag" and stats.static is None):
                values[name] = {} if entry.per else None
                continue
            v = entry.formula(stats)
            values[name] = {k: float(x[0]) for k, x in v.items()} if isinstance(v, dict) \
                else float(v[0])
        seat = seat_channel(stats.labels)
        aw = values["weighted_accel_rms"]
        return cls(vehicle=res.vehicle.name, road=repr(res.road), speed=res.speed,
                   weighted_at=(seat or "body.accel").split(".")[0],
                   comfort="n/a" if aw is None or math.isnan(aw) else comfort_reaction(aw),
                   **{k: v for k, v in values.items() if k != "speed"})


def index_stats(res: Analysis, lines=None, *, check: bool = True,
                fatigue: DamageSettings | None = None) -> IndexStats:
    """The :class:`~randvib.indices.IndexStats` (one design) of an analysis.

    Parameters
    ----------
    res : Analysis
        A :func:`randvib.analyze` result.
    lines : LineSpectrum, optional
        Periodic lines whose mean squares add to the variances.
    check : bool
        False skips the variance-truncation diagnostics.
    fatigue : DamageSettings, optional
        Adds the spectral moments ``lambda_0, 1, 2, 4`` of its outputs (the periodic lines
        do not enter them) and the settings themselves.

    Returns
    -------
    IndexStats
        Variances of every output an index needs, the Wk-weighted variance of the seat
        channel, the static loads and outputs, the body-mode frequencies (one design).

    Examples
    --------
    >>> import numpy as np, randvib as rv
    >>> res = rv.analyze(rv.vehicles.quarter_car(), rv.road.ISO8608("C", n_min=0.011,
    ...                  n_max=2.83), 20.0)
    >>> curve = rv.fatigue.SNCurve(1e20, 3.0)
    >>> stats = index_stats(res, fatigue=rv.fatigue.DamageSettings({"stroke.W": curve}))
    >>> j = stats.labels.index("stroke.W")
    >>> bool(np.isclose(stats.moments[0, j, 0], stats.variance[0, j], rtol=1e-12))
    True
    """
    sp = res.spectrum
    labels = sp.labels
    wheels = tuple(w for w in res.vehicle.wheel_names if f"tire.{w}.force" in sp)
    wanted = list(_index_plan(tuple(labels), wheels, tuple(REGISTRY.items()))[1])
    if fatigue is not None:
        wanted = [s for s in labels if s in wanted or s in fatigue.outputs]
    variances = sp.variances(wanted, warn=check)       # one pass over the factored spectrum
    if lines is not None:
        for label in wanted:
            if label in lines.labels:
                variances[label] += lines.variance(label)
    seat = seat_channel(labels)
    weighted = np.nan
    if seat is not None:
        weighted = float((weighting_squared("Wk", sp.f) * sp.psd(seat)) @ sp.weights)
        if seat in sp.divergences and sp.divergences[seat].where == "mode":
            weighted = np.inf          # (Wk decays at both ends: only a mode diverges)
        if lines is not None and seat in lines.labels:
            weighted += lines.weighted_variance(seat, lambda f: weighting("Wk", f))
    P0 = res.vehicle.static_loads
    static, frequency = _statics_and_body_modes(res.vehicle, wanted)
    covariance = {(a, b): np.array([float(np.real(sp.csd(a, b)) @ sp.weights)])
                  for a, b in covariance_pairs(labels)} or None
    moments = None if fatigue is None else _output_moments(res, wanted, fatigue.outputs)
    return IndexStats(tuple(wanted), np.array([[variances[s] for s in wanted]]),
                      np.array([weighted]), np.array([[P0[w] for w in wheels]]), wheels,
                      res.speed, static, frequency, moments, fatigue,
                      covariance=covariance)


@functools.lru_cache(maxsize=64)
def _index_plan(labels: tuple[str, ...], wheels: tuple[str, ...],
                registry: tuple) -> tuple[frozenset[str], tuple[str, ...]]:
    """The registry indices a model with these outputs and wheels has, and the outputs they
    need (model order): a function of the names and the registry's entries (its items are
    part of the key, so a replaced entry is a new plan), kept for the next design (a loop
    of analyses would otherwise spend a tenth of its time here)."""
    available = frozenset(name for name, entry in registry
                          if entry.available(labels, wheels))
    wanted = needed_outputs([name if entry.per is None else f"max.{name}"
                             for name, entry in registry
                             if name != "speed" and name in available], labels, wheels)
    return available, tuple(wanted)


def _output_moments(res: Analysis, labels, outputs) -> np.ndarray:
    """Spectral moments ``lambda_0, 1, 2, 4`` (1, p, 4) of the ``outputs`` among ``labels``
    (NaN for the others; ``inf`` where a moment is infinite in theory)."""
    sp = res.spectrum
    moments = np.full((1, len(labels), 4), np.nan)
    orders = (0, 1, 2, 4)
    powers = sp.weights[:, None] * sp.omega[:, None] ** np.array(orders)
    for j, label in enumerate(labels):
        if label in outputs:
            moments[0, j] = sp.psd(label) @ powers
            infinite = res.infinite_moments(label, orders)
            for k, order in enumerate(orders):
                if order in infinite:
                    moments[0, j, k] = np.inf
    return moments


def _statics_and_body_modes(vehicle, labels) -> tuple[np.ndarray | None, dict]:
    """Static values ``Dq q_s`` of the outputs ``labels`` (1, p) and the body-mode
    frequencies of a single vehicle (for :class:`~randvib.indices.IndexStats`)."""
    if isinstance(vehicle, AnalysableModel):
        # a closed loop (randvib.active): the statics and body modes of its passive car
        vehicle = vehicle.passive_vehicle
    if not isinstance(vehicle, VehicleModel):
        return None, {}
    q_s = vehicle.static_displacement
    if q_s is None:
        try:
            q_s = static_equilibrium(vehicle.M, vehicle.K, vehicle.Kf, vehicle.dofs).displacement
        except ValueError:
            q_s = None
    static = None
    if q_s is not None:
        static = np.full((1, len(labels)), np.nan)      # (outputs the car does not have: NaN)
        have = [j for j, s in enumerate(labels) if s in vehicle.outputs]
        idx = vehicle.outputs.index([labels[j] for j in have])
        static[0, have] = vehicle.outputs.Dq[idx] @ q_s
    return static, body_modes(vehicle.M, vehicle.K, vehicle.dofs).frequency


def ride_indices(source, road=None, speed: float = 20.0, f=None, *, coherence=None,
                 joints=None) -> RideIndices:
    """Ride and road-load indices of a vehicle on ``road`` at ``speed`` [m/s].

    Parameters
    ----------
    source : VehicleModel or Analysis
        The vehicle (then ``road``, ``speed``, ``f`` and ``coherence`` are passed to
        :func:`randvib.analyze`), or an :class:`~randvib.analysis.Analysis` already computed
        (then they are ignored).
    road, speed, f, coherence
        As for :func:`randvib.analyze`.
    joints : Joints, optional
        Slab joints whose periodic response (:func:`randvib.periodic.periodic_response`) adds
        to the random one.

    Returns
    -------
    RideIndices

    Examples
    --------
    >>> import randvib as rv
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    >>> ri = rv.ride_indices(rv.vehicles.quarter_car(), road, speed=20.0)
    >>> round(ri.dlc["W"], 3)
    0.288
    """
    from .periodic import periodic_response

    res = source if isinstance(source, Analysis) else None
    if res is None:
        if road is None:
            raise ValueError("road: a road PSD model is required, e.g. rv.road.ISO8608('C')")
        res = analyze(source, road, speed, f, coherence=coherence)
    lines = None
    if joints is not None:
        lines = periodic_response(res.vehicle, joints, res.speed, f_max=float(res.f[-1]),
                                  outputs=list(res.spectrum.labels))
    return RideIndices.from_analysis(res, lines)
