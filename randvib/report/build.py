"""The report's contents, computed: every road x speed case with its ride indices, ISO 2631-1
evaluation and validity, the modes, and the optional cross-check and pavement response."""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from ..analysis import Analysis, analyze, default_frequency_grid
from ..iso2631 import (
    HealthGuidance,
    SeatVibrationTotal,
    comfort_reaction,
    comfort_reactions,
    estimated_vdv,
    health_guidance,
    seat_vibration_total_value,
)
from ..ride import RideIndices
from ..road.iri import iri
from ..road.measured import MeasuredRoad, section_psd
from ..specs import Spec
from .validity import Validity, assess
from .vehicle_info import describe_modes

__all__ = ["Case", "MeasuredProfile", "Report", "build_report"]


@dataclass
class Case:
    """One road at one speed: the analysis, its indices, ISO 2631-1 evaluation, validity.

    ``seat``: the seat point vibration total value (ISO 2631-1 clause 8.2.2 and 6.5);
    ``comfort_value`` [m/s²]: what the Annex C reaction is judged on (``seat.a_v``, or a_w
    without a seat evaluation); ``evdv`` [m/s^1.75] and ``health`` for the spec's exposure.
    """

    road: str
    road_model: object
    speed: float
    analysis: Analysis
    indices: RideIndices
    seat: SeatVibrationTotal | None
    comfort_value: float
    comfort: str
    comfort_bands: tuple[str, ...]
    evdv: float | None
    health: HealthGuidance | None
    validity: Validity

    @property
    def speed_kmh(self) -> float:
        """Speed [km/h]."""
        return 3.6 * self.speed

    @property
    def name(self) -> str:
        """``"class B, 80 km/h"``."""
        return f"{self.road}, {self.speed_kmh:.0f} km/h"

    def to_dict(self) -> dict:
        """The case in ``results.json``."""
        return {"road": self.road, "speed": self.speed, "speed_kmh": self.speed_kmh,
                "indices": self.indices.to_dict(),
                "iso2631": {"seat": None if self.seat is None else self.seat.to_dict(),
                            "comfort_value": self.comfort_value, "comfort": self.comfort,
                            "comfort_bands": list(self.comfort_bands), "evdv": self.evdv,
                            "health": None if self.health is None else self.health.to_dict()},
                "validity": self.validity.to_dict()}


@dataclass
class MeasuredProfile:
    """A measured road's profile and what the report states about it: the covered band
    [cycles/m], the Welch estimate ``n``, ``psd`` [m³], the ISO 8608 class and the IRI."""

    label: str
    profile: object
    track: int
    band: tuple[float, float]
    n: np.ndarray
    psd: np.ndarray
    iso_class: str
    Gd0: float
    iri: float

    def to_dict(self) -> dict:
        p = self.profile
        return {"label": self.label, "source": str(p.meta.get("source", "")),
                "length_m": p.length, "dx_m": p.dx, "tracks": int(p.heights.shape[0]),
                "track": self.track, "band_cycles_per_m": list(self.band),
                "iso_class": self.iso_class, "Gd0_m3": self.Gd0, "iri_m_per_km": self.iri}


@dataclass
class Report:
    """Everything a report shows (see :func:`build_report`); :meth:`results` is
    ``results.json``."""

    spec: Spec
    cases: list[Case]
    modes: list[dict]
    crosscheck: list[dict] | None = None
    pavement: dict | None = None
    warnings: list[str] = field(default_factory=list)
    fatigue: dict | None = None
    figures: dict = field(default_factory=dict)
    measured: list[MeasuredProfile] = field(default_factory=list)

    @property
    def reference(self) -> Case:
        """The case the spectra figures show (the middle one)."""
        return self.cases[len(self.cases) // 2]

    @property
    def flagged(self) -> list[Case]:
        """Cases outside the model's validity."""
        return [c for c in self.cases if not c.validity.valid]

    def results(self) -> dict:
        """The JSON-serialisable results (non-finite numbers are made null on writing)."""
        from .results import results_dict

        return results_dict(self)


def _case_grid(spec: Spec, road, speed: float):
    """The spec's grid, or for a measured road the default grid inside its covered band at
    this speed (outside it the road is unknown, not zero)."""
    if spec.f is not None or not isinstance(road, MeasuredRoad):
        return spec.f
    lo, hi = road.band
    return default_frequency_grid(spec.vehicle, f_min=lo * speed, f_max=hi * speed)


def _one_case(spec: Spec, label: str, road, v: float) -> Case:
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        warnings.simplefilter("error", RuntimeWarning)    # an inf/NaN in the arithmetic
        res = analyze(spec.vehicle, road, v, _case_grid(spec, road, v),
                      coherence=spec.coherence)
        ri = RideIndices.from_analysis(res)
        try:
            seat = seat_vibration_total_value(res)
        except ValueError:                                # no seat or body acceleration
            seat = None
    found = tuple(dict.fromkeys(f"{w.category.__name__}: {' '.join(str(w.message).split())}"
                                for w in rec))
    for w in rec:                                         # (and in the report's list)
        warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    a_w = ri.weighted_accel_rms
    value = seat.a_v if seat is not None else a_w
    exposure = 3600.0 * spec.exposure_h
    finite = value is not None and np.isfinite(value) and value > 0
    evdv = estimated_vdv(a_w, exposure) if a_w is not None and np.isfinite(a_w) else None
    health = health_guidance(a_w, exposure) if a_w is not None and np.isfinite(a_w) \
        and a_w > 0 else None
    return Case(label, road, v, res, ri, seat, value,
                comfort_reaction(value) if finite else ri.comfort,
                comfort_reactions(value) if finite else (), evdv, health,
                assess(ri, spec.validity, found))


def _measured(spec: Spec) -> list[MeasuredProfile]:
    out = []
    for label, road in spec.roads:
        if label not in spec.profiles:
            continue
        prof = spec.profiles[label]
        track = spec.data.road.get("track", 0)
        y = prof.heights[track]
        sec = section_psd(y, prof.dx, nperseg=spec.data.road.get("nperseg"))[0]
        out.append(MeasuredProfile(label, prof, track, road.band, sec.n, sec.psd,
                                   sec.iso.road_class, sec.iso.Gd0, float(iri(y, prof.dx))))
    return out


def build_report(spec: Spec, *, figures: bool = True,
                 progress: Callable[[str], None] | None = None) -> Report:
    """Compute the report's contents for ``spec`` (no files are written).

    Parameters
    ----------
    spec : Spec
        A built spec (:func:`randvib.specs.load_spec`).
    figures : bool
        Draw the figures (:func:`randvib.report.figures.report_figures`); False for the
        numbers only.
    progress : callable, optional
        Called with a short line before each long stage (the command line prints them).
    """
    say = progress or (lambda text: None)
    vehicle = spec.vehicle
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        warnings.simplefilter("error", RuntimeWarning)
        say(f"analysing {len(spec.roads) * len(spec.speeds)} cases ({len(spec.roads)} "
            f"road(s) x {len(spec.speeds)} speed(s)) of {vehicle.name}")
        cases = [_one_case(spec, label, road, v) for label, road in spec.roads
                 for v in spec.speeds]
        modes = [{**m, "description": d} for m, d in
                 zip(vehicle.modes().table(), describe_modes(vehicle), strict=True)]
        ref = cases[len(cases) // 2]
        cross = pav = None
        if spec.timedomain:
            say(f"time-domain cross-check ({spec.timedomain['duration']:g} s simulated)")
            cross = _crosscheck(spec, ref)
        if spec.pavement:
            say("pavement response in the moving frame")
            pav = _pavement(spec, ref)
        measured = _measured(spec)
        fatigue = None
        if spec.fatigue:
            from .fatigue import fatigue_table

            say(f"fatigue of {len(spec.fatigue['parts'])} part(s)")
            fatigue = fatigue_table(spec, cases)
        caught = sorted({f"{w.category.__name__}: {' '.join(str(w.message).split())}"
                         for w in rec})
    report = Report(spec, cases, modes, cross, pav, caught, measured=measured, fatigue=fatigue)
    if figures:
        from .figures import report_figures

        say("drawing the figures")
        report.figures = report_figures(report)
    return report


def _crosscheck(spec: Spec, ref: Case) -> list[dict]:
    from ..timedomain import crosscheck

    opts = spec.timedomain
    v = opts.get("speed", ref.speed)
    label, road = spec.roads[opts["road"]] if "road" in opts else (ref.road, ref.road_model)
    cc = crosscheck(spec.vehicle, road, v, duration=opts["duration"], dt=opts.get("dt"),
                    rng=opts["seed"], coherence=spec.coherence)
    units = dict(zip(spec.vehicle.outputs.labels, spec.vehicle.outputs.units, strict=True))
    return [{**row, "unit": units.get(row["output"], ""), "road": label, "speed": v}
            for row in cc.table]


def _pavement(spec: Spec, ref: Case) -> dict:
    from ..pavement import BeamOnFoundation, moving_response

    if spec.pavement["type"] == "layered":
        from .layered import layered_section

        return layered_section(spec, ref)
    p = dict(spec.pavement)
    p.pop("type")
    x_min, x_max = p.pop("x_min", None), p.pop("x_max", None)
    beam = BeamOnFoundation(**p)
    xs = [w.x for w in spec.vehicle.wheels]
    lo = x_min if x_min is not None else min(xs) - 3.0
    hi = x_max if x_max is not None else max(xs) + 3.0
    if not lo < hi:
        raise ValueError(f"pavement.x_min: must be below x_max = {hi:g} m (x_max defaults to 3 m "
                         f"ahead of the first axle), got {lo:g} m")
    x = np.linspace(lo, hi, 61)
    f = np.geomspace(0.2, 60.0, 500)
    with warnings.catch_warnings(record=True) as caught:     # the checks' verdict
        warnings.simplefilter("always")
        res = analyze(spec.vehicle, ref.road_model, ref.speed, f, coherence=spec.coherence)
        mr = moving_response(beam, res, x, check=True)
        finite = bool(np.all(np.isfinite(mr.std)))
    checks = sorted({f"{w.category.__name__}: {w.message}" for w in caught})
    for w in caught:                                 # (and in the report's warning list)
        warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    return {"kind": "beam", "model": repr(beam), "road": ref.road, "speed": ref.speed,
            "critical_speed": beam.critical_speed, "x": x.tolist(), "mean": mr.mean.tolist(),
            "std": mr.std.tolist(), "max_mean": float(mr.mean.max()),
            "max_std": float(mr.std.max()) if finite else None, "checks": checks,
            "verdict": "passed: the wavenumber and frequency grids resolve the response"
            if not checks else "see the checks: the numbers depend on the grids"}
