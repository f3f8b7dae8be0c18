"""The report's contents, computed: every road x speed case with its ride indices, ISO 2631-1
evaluation and validity, the modes, and the optional cross-check and pavement response."""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import cast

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
from ..road.profile import Profile
from ..road.psd import RoadPSD
from ..specs import Spec
from .validity import Validity, assess
from .vehicle_info import describe_modes

__all__ = ["Case", "MeasuredProfile", "Report", "build_report"]


@dataclass
class Case:
    """One road at one speed: the analysis, its indices, ISO 2631-1 evaluation, validity.

    Attributes
    ----------
    road : str
        The road's label (``"class B"``, ``"measured <file>"``).
    road_model : RoadPSD
        The road (one-sided PSD per cycle/m).
    speed : float
        [m/s].
    analysis : Analysis
        The frequency-domain result.
    indices : RideIndices
        Its ride indices.
    seat : SeatVibrationTotal or None
        The seat point vibration total value (ISO 2631-1 clause 8.2.2 and 6.5); None
        without a seat or body acceleration.
    comfort_value : float
        What the Annex C reaction is judged on [m/s²]: ``seat.a_v``, or a_w without a
        seat evaluation.
    comfort : str
        The ISO 2631-1 Annex C reaction (``"not uncomfortable"`` ... ``"extremely
        uncomfortable"``).
    comfort_bands : tuple of str
        Every Annex C band (they overlap) containing ``comfort_value``.
    evdv : float or None
        Estimated vibration dose value ``1.4 a_w T^(1/4)`` over the spec's exposure
        [m/s^1.75].
    health : HealthGuidance or None
        ISO 2631-1 Annex B health guidance for the exposure.
    validity : Validity
        The case against the spec's validity thresholds.

    Examples
    --------
    >>> from randvib.specs import parse_spec
    >>> spec = parse_spec({"vehicle": {"model": "quarter_car"},
    ...                    "road": {"model": "ISO8608", "classes": ["B", "C"],
    ...                             "n_min": 0.011, "n_max": 2.83},
    ...                    "analysis": {"speed_kmh": [72.0]}})
    >>> report = build_report(spec, figures=False)
    >>> case = report.cases[0]
    >>> case.name, round(case.evdv / (1.4 * case.comfort_value * (8 * 3600) ** 0.25), 9)
    ('class B, 72 km/h', 1.0)

    Class C has four times the PSD of class B, so twice the RMS:

    >>> round(report.cases[1].comfort_value / case.comfort_value, 9)
    2.0
    """

    road: str
    road_model: RoadPSD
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
        """Speed [km/h] (to 12 digits: 108, not the 108.00000000000001 of 3.6 * 30)."""
        return float(f"{3.6 * self.speed:.12g}")

    @property
    def name(self) -> str:
        """``"class B, 80 km/h"`` (``"class B, 0.1 km/h"``: not rounded to 0)."""
        return f"{self.road}, {self.speed_kmh:.4g} km/h"

    def to_dict(self) -> dict:
        """The case in ``results.json``.

        Returns
        -------
        dict
            ``road``, ``speed`` [m/s], ``speed_kmh``, ``indices``
            (:meth:`RideIndices.to_dict <randvib.RideIndices.to_dict>`), ``iso2631``
            (``seat``, ``comfort_value`` [m/s²], ``comfort``, ``comfort_bands``, ``evdv``
            [m/s^1.75], ``health``) and ``validity``.

        Examples
        --------
        >>> from randvib.specs import parse_spec
        >>> spec = parse_spec({"vehicle": {"model": "quarter_car"},
        ...                    "road": {"model": "ISO8608", "classes": ["B", "C"],
        ...                             "n_min": 0.011, "n_max": 2.83},
        ...                    "analysis": {"speed_kmh": [72.0]}})
        >>> report = build_report(spec, figures=False)
        >>> d = report.cases[1].to_dict()
        >>> d["road"], d["speed_kmh"], d["iso2631"]["comfort"]
        ('class C', 72.0, 'very uncomfortable')
        """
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
    [cycles/m], the Welch estimate ``n``, ``psd`` [m³], the ISO 8608 class and the IRI.

    Attributes
    ----------
    label : str
        The road's label in the report.
    profile : Profile
        The profile read (heights [m]).
    track : int
        The track whose PSD was estimated.
    band : tuple of float
        The band the road model covers [cycles/m].
    n : ndarray
        Spatial frequencies of the Welch estimate [cycles/m].
    psd : ndarray
        The one-sided PSD estimate [m³] (m² per cycle/m).
    iso_class : str
        The ISO 8608 class of the estimate.
    Gd0 : float
        Its fitted ``G_d(n0 = 0.1 cycles/m)`` [m³].
    iri : float
        International Roughness Index of the track [m/km].

    Examples
    --------
    A kilometre synthesised from class C is classified C:

    >>> import randvib as rv
    >>> from randvib.road.iri import iri
    >>> from randvib.road.measured import section_psd
    >>> prof = rv.road.synthesize(rv.road.ISO8608("C", n_min=0.011, n_max=2.83),
    ...                           length=1000.0, dx=0.1, rng=1)
    >>> sec = section_psd(prof.heights[0], prof.dx)[0]
    >>> mp = MeasuredProfile("synthetic C", prof, 0, (0.011, 2.83), sec.n, sec.psd,
    ...                      sec.iso.road_class, sec.iso.Gd0, float(iri(prof.heights[0], prof.dx)))
    >>> mp.iso_class, bool(128e-6 < mp.Gd0 < 512e-6)         # class C: 128e-6 to 512e-6 m³
    ('C', True)
    """

    label: str
    profile: Profile
    track: int
    band: tuple[float, float]
    n: np.ndarray
    psd: np.ndarray
    iso_class: str
    Gd0: float
    iri: float

    def to_dict(self) -> dict:
        """The measured road in ``results.json``.

        Returns
        -------
        dict
            ``label``, ``source`` (the file), ``length_m`` [m], ``dx_m`` [m], ``tracks``,
            ``track``, ``band_cycles_per_m``, ``iso_class``, ``Gd0_m3`` [m³] and
            ``iri_m_per_km`` [m/km].

        Examples
        --------
        >>> import numpy as np, randvib as rv
        >>> prof = rv.road.Profile(np.arange(0.0, 100.0, 0.25), np.zeros(400))
        >>> mp = MeasuredProfile("flat", prof, 0, (0.01, 2.0), np.array([0.1]),
        ...                      np.array([1e-9]), "A", 1e-9, 0.0)
        >>> d = mp.to_dict()
        >>> d["length_m"], d["dx_m"], d["tracks"], d["band_cycles_per_m"]
        (99.75, 0.25, 1, [0.01, 2.0])
        """
        p = self.profile
        return {"label": self.label, "source": str(p.meta.get("source", "")),
                "length_m": p.length, "dx_m": p.dx, "tracks": int(p.heights.shape[0]),
                "track": self.track, "band_cycles_per_m": list(self.band),
                "iso_class": self.iso_class, "Gd0_m3": self.Gd0, "iri_m_per_km": self.iri}


@dataclass
class Report:
    """Everything a report shows (see :func:`build_report`); :meth:`results` is
    ``results.json``.

    Attributes
    ----------
    spec : Spec
        The spec it was built from.
    cases : list of Case
        Every road x speed case, roads outer.
    modes : list of dict
        The vehicle's modes: ``mode``, ``frequency_hz`` [Hz], ``damping_ratio``,
        ``dominant`` and a ``description``.
    crosscheck : list of dict, optional
        The time-domain cross-check's rows (:class:`randvib.timedomain.CrossCheck`) with
        ``unit``, ``road`` and ``speed`` [m/s].
    pavement : dict, optional
        The pavement response of the reference case: ``kind`` ``"beam"`` (the ``wheels``
        of the path, positions ``x`` [m], ``mean`` and ``std`` of the deflection [m], the
        grid ``checks``) or ``"layered"``.
    warnings : list of str
        Warnings raised while computing (``"Category: message"``).
    fatigue : dict, optional
        The fatigue table of the spec's parts.
    figures : dict
        Name -> :class:`~randvib.report.figures.ReportFigure` (empty without figures).
    measured : list of MeasuredProfile
        The measured roads.

    Examples
    --------
    >>> from randvib.specs import parse_spec
    >>> spec = parse_spec({"vehicle": {"model": "quarter_car"},
    ...                    "road": {"model": "ISO8608", "classes": ["B", "C"],
    ...                             "n_min": 0.011, "n_max": 2.83},
    ...                    "analysis": {"speed_kmh": [72.0]}})
    >>> report = build_report(spec, figures=False)
    >>> [c.name for c in report.cases], report.reference.name, report.flagged
    (['class B, 72 km/h', 'class C, 72 km/h'], 'class C, 72 km/h', [])
    >>> [m["description"] for m in report.modes]
    ['body heave', 'wheel W hop']
    """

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
        """The JSON-serialisable results (non-finite numbers are made null on writing).

        Returns
        -------
        dict
            ``results.json``: the randvib version, title, spec, vehicle, index units,
            thresholds, exposure [h], the cases (:meth:`Case.to_dict`), the flagged ones,
            the measured roads, cross-check, pavement, fatigue, warnings and which values
            are infinite.

        Examples
        --------
        >>> from randvib.specs import parse_spec
        >>> spec = parse_spec({"vehicle": {"model": "quarter_car"},
        ...                    "road": {"model": "ISO8608", "classes": ["B", "C"],
        ...                             "n_min": 0.011, "n_max": 2.83},
        ...                    "analysis": {"speed_kmh": [72.0]}})
        >>> report = build_report(spec, figures=False)
        >>> res = report.results()
        >>> res["exposure_h"], [c["road"] for c in res["cases"]]
        (8.0, ['class B', 'class C'])
        """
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
                                   sec.iso.road_class, sec.iso.Gd0,
                                   float(cast(float, iri(y, prof.dx)))))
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

    Returns
    -------
    Report

    Examples
    --------
    The quarter car's modes: body heave near ``sqrt(ks kt / (ks + kt) / ms) / (2 pi)``
    = 1.90 Hz and wheel hop near ``sqrt((ks + kt) / mu) / (2 pi)`` = 11.25 Hz (the
    damped modes are a little off the undamped estimates):

    >>> from randvib.specs import parse_spec
    >>> spec = parse_spec({"vehicle": {"model": "quarter_car"},
    ...                    "road": {"model": "ISO8608", "classes": ["B", "C"],
    ...                             "n_min": 0.011, "n_max": 2.83},
    ...                    "analysis": {"speed_kmh": [72.0]}})
    >>> report = build_report(spec, figures=False)
    >>> [round(m["frequency_hz"], 2) for m in report.modes]
    [1.89, 11.31]
    >>> report.cases[0].comfort
    'fairly uncomfortable'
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
    from ..pavement import BeamOnFoundation, moving_response, track_wheels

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
    path = track_wheels(spec.vehicle)                # (a beam is one wheel path)
    with warnings.catch_warnings(record=True) as caught:     # the checks' verdict
        warnings.simplefilter("always")
        res = analyze(spec.vehicle, ref.road_model, ref.speed, f, coherence=spec.coherence)
        mr = moving_response(beam, res, x, check=True, wheels=path)
        finite = bool(np.all(np.isfinite(mr.std)))
    checks = sorted({f"{w.category.__name__}: {w.message}" for w in caught})
    for w in caught:                                 # (and in the report's warning list)
        warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    return {"kind": "beam", "model": repr(beam), "wheels": path,
            "road": ref.road, "speed": ref.speed,
            "critical_speed": beam.critical_speed, "x": x.tolist(), "mean": mr.mean.tolist(),
            "std": mr.std.tolist(), "max_mean": float(mr.mean.max()),
            "max_std": float(mr.std.max()) if finite else None, "checks": checks,
            "verdict": "passed: the wavenumber and frequency grids resolve the response"
            if not checks else "see the checks: the numbers depend on the grids"}
