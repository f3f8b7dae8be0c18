"""The page's contents as the template sees them: the summary first, then the vehicle, the
roads, the spectra, ISO 2631-1 comfort, validity, every index, and the spec at the end.

:func:`report_context` turns a :class:`~randvib.report.Report` into plain values and
:class:`~randvib.report.tables.Table` objects; the template (``randvib/templates/report.html``
or a user's ``--template``) only lays them out. The keys are documented in the template.
"""

from __future__ import annotations

import datetime as dt
import json

from .._version import __version__
from ..indices import REGISTRY
from ..iso2631 import AXIS_FACTORS, COMFORT_SCALE
from .tables import Column, Table, fmt, fmt_hours, fmt_probability
from .vehicle_info import parameter_rows, source_text

__all__ = ["report_context"]


def _summary(report) -> dict:
    cases, th = report.cases, report.cases[0].validity.thresholds
    exposure = report.spec.exposure_h
    seat = cases[0].seat is not None
    t = Table([Column("road"), Column("speed", "km/h"),
               Column("a_w", "m/s^2", "Wk-weighted RMS at the seat (ISO 2631-1 clause 6.1)"),
               Column("a_v" if seat else "a_w", "m/s^2", "judged by Annex C: the seat point "
                      "vibration total value (clauses 6.5, 8.2.2)" if seat else "judged by "
                      "Annex C"),
               Column("comfort reaction (Annex C)"),
               Column(f"eVDV, {exposure:g} h", "m/s^1.75", "1.4 a_w T^¼ (clause 6.3.2)"),
               Column(f"caution zone at {exposure:g} h (Annex B, B.1)"),
               Column("largest DLC", "1", "sigma_P / P0"),
               Column("largest P(lift-off)", "1", "Phi(-1/DLC)"),
               Column("validity")], name="summary")
    for c in cases:
        v = c.validity
        status = "within the model's validity" if v.valid else "⚠ outside: " + "; ".join(v.flags)
        if v.warnings:
            status += f" (numerical warning{'s' if len(v.warnings) > 1 else ''}: see Validity)"
        zone = c.health.rms.zone if c.health is not None else "–"
        t.add([c.road, f"{c.speed_kmh:.4g}", fmt(c.indices.weighted_accel_rms),
               fmt(c.comfort_value), c.comfort, fmt(c.evdv), zone, fmt(v.dlc),
               fmt_probability(v.liftoff), status], flagged=not v.valid, note="; ".join(v.flags))
    groups = []
    for _limit, reaction in COMFORT_SCALE:
        names = [c.name for c in cases if c.comfort == reaction]
        if names:
            groups.append({"reaction": reaction, "cases": names})
    thresholds = [f"DLC ≤ {th['max_dlc']:.3g}",
                  f"P(lift-off) ≤ {th['max_liftoff_probability']:.3g}"]
    if th.get("stroke_limit"):
        thresholds.append(f"P(|stroke| > {1e3 * th['stroke_limit']:.3g} mm) ≤ "
                          f"{th['max_stroke_exceedance']:.3g}")
    return {"table": t, "reactions": groups, "n_cases": len(cases),
            "n_roads": len(report.spec.roads), "n_speeds": len(report.spec.speeds),
            "flagged": [{"name": c.name, "flags": list(c.validity.flags)}
                        for c in report.flagged],
            "with_warnings": [c.name for c in cases if c.validity.warnings],
            "thresholds": thresholds, "exposure_h": exposure,
            "comfort_quantity": "a_v" if seat else "a_w"}


def _vehicle(report) -> dict:
    spec, v = report.spec, report.spec.vehicle
    params = Table([Column("parameter"), Column("value"), Column("unit"),
                    Column("meaning")], name="parameters")
    for r in parameter_rows(spec.vehicle_model, v.parameters, spec.data.vehicle):
        params.add([r["name"], r["value"], r["unit"] and _pretty(r["unit"]), r["meaning"]])
    loads = Table([Column("wheel"), Column("x", "m", "forward of the CG"),
                   Column("y", "m", "left of the CG"), Column("tire stiffness", "N/m"),
                   Column("static load P0", "kN")], name="wheels")
    for w in v.wheels:
        loads.add([w.name, fmt(w.x, 4), fmt(w.y, 4), fmt(w.k, 4), fmt(w.static_load / 1e3, 4)])
    modes = Table([Column("mode"), Column("frequency", "Hz", "damped natural frequency"),
                   Column("damping ratio ζ", "1"), Column("mode shape")], name="modes")
    for m in report.modes:
        modes.add([m["mode"], fmt(m["frequency_hz"], 4), fmt(m["damping_ratio"], 3),
                   m["description"]])
    return {"name": v.name, "model": spec.vehicle_model, "description": v.description,
            "source": source_text(spec.vehicle_model), "parameters": params, "wheels": loads,
            "modes": modes, "dofs": ", ".join(v.dofs)}


def _pretty(unit: str) -> str:
    from ..plotting.units import pretty_unit

    return pretty_unit(unit)


def _roads(report) -> dict:
    t = Table([Column("road"), Column("model"), Column("band n", "cycles/m"),
               Column("wavelengths", "m")], name="roads")
    for label, road in report.spec.roads:
        lo, hi = road.n_min, road.n_max
        band = f"{fmt(lo)}–{fmt(hi)}" if lo and hi else "unbounded"
        waves = f"{fmt(1 / hi)}–{fmt(1 / lo)}" if lo and hi else "–"
        t.add([label, repr(road), band, waves])
    measured = None
    if report.measured:
        measured = Table([Column("road"), Column("source"), Column("length", "m"),
                          Column("spacing dx", "m"), Column("covered band", "cycles/m"),
                          Column("ISO 8608 class (fit)"), Column("Gd(0.1)", "m^3"),
                          Column("IRI", "m/km")], name="measured")
        for m in report.measured:
            d = m.to_dict()
            measured.add([m.label, d["source"], fmt(d["length_m"], 5), fmt(d["dx_m"]),
                          f"{fmt(m.band[0])}–{fmt(m.band[1])}", m.iso_class, fmt(m.Gd0),
                          fmt(m.iri)])
    return {"table": t, "measured": measured, "coherence": repr(report.spec.coherence)}


def _comfort(report) -> dict:
    cases = report.cases
    exposure = report.spec.exposure_h
    k = {ax: AXIS_FACTORS["seat"][ax][1] for ax in ("rx", "ry")}
    t = Table([Column("road"), Column("speed", "km/h"),
               Column("a_w z (Wk)", "m/s^2", "clause 6.1, weighting Wk (Annex A)"),
               Column("a_w roll rx (We)", "rad/s^2", "clause 6.1, weighting We"),
               Column("a_w pitch ry (We)", "rad/s^2", "clause 6.1, weighting We"),
               Column("a_v", "m/s^2", f"clause 6.5 with the seat k of 8.2.2 (z 1, rx "
                      f"{k['rx']:g}, ry {k['ry']:g} m/rad)"),
               Column("Annex C bands (C.2.3)"),
               Column(f"eVDV {exposure:g} h", "m/s^1.75", "clause 6.3.2"),
               Column("B.1 zone entered", "h"), Column("B.1 zone left", "h"),
               Column("B.2 zone entered", "h"), Column("B.2 zone left", "h"),
               Column(f"zone at {exposure:g} h (B.1 / B.2)")], name="iso2631")
    for c in cases:
        a = c.seat.a_w if c.seat is not None else {}
        h = c.health
        zones = [fmt_hours(z) for z in (h.rms.enter_s, h.rms.leave_s, h.vdv.enter_s,
                                        h.vdv.leave_s)] if h else ["–"] * 4
        t.add([c.road, f"{c.speed_kmh:.4g}", fmt(c.indices.weighted_accel_rms),
               fmt(a.get("rx")), fmt(a.get("ry")), fmt(c.comfort_value),
               " / ".join(c.comfort_bands) or "–", fmt(c.evdv), *zones,
               f"{h.rms.zone} / {h.vdv.zone}" if h else "–"])
    seat = cases[0].seat
    return {"table": t, "exposure_h": exposure,
            "missing_axes": ", ".join(seat.missing) if seat is not None else "",
            "axes_labels": seat.labels if seat is not None else {}}


def _validity(report) -> dict:
    th = report.cases[0].validity.thresholds
    limit = th.get("stroke_limit")
    cols = [Column("road"), Column("speed", "km/h"), Column("largest DLC", "1"),
            Column("at wheel"), Column("largest P(lift-off)", "1"),
            Column("largest RMS stroke", "mm")]
    if limit:
        cols.append(Column(f"P(|stroke| > {1e3 * limit:.3g} mm)", "1"))
    cols += [Column("outside the validity"), Column("numerical warnings")]
    t = Table(cols, name="validity")
    for c in report.cases:
        v = c.validity
        stroke = None if v.stroke_rms is None else 1e3 * v.stroke_rms
        row = [c.road, f"{c.speed_kmh:.4g}", fmt(v.dlc), v.dlc_wheel or "–",
               fmt_probability(v.liftoff), fmt(stroke)]
        if limit:
            row.append(fmt_probability(v.stroke_exceedance))
        row += ["; ".join(v.flags) or "no", "; ".join(v.warnings) or "none"]
        t.add(row, flagged=not v.valid)
    return {"table": t, "thresholds": th}


def _indices(report) -> Table:
    first = report.cases[0].indices.to_dict()
    cols = [Column("road"), Column("speed", "km/h")]
    fields = []
    for name, entry in REGISTRY.items():
        if name in ("speed", "static_load") or first.get(name) in (None, {}):
            continue
        fields.append(name)
        title = name if entry.per is None else f"max {name}"
        cols.append(Column(title, entry.unit, entry.description))
    t = Table(cols, name="indices")
    for c in report.cases:
        d = c.indices.to_dict()
        cells = [c.road, f"{c.speed_kmh:.4g}"]
        for name in fields:
            value = d[name]
            cells.append(fmt(max(value.values()) if isinstance(value, dict) else value, 4))
        t.add(cells, flagged=not c.validity.valid)
    return t


def _crosscheck(report) -> Table | None:
    if not report.crosscheck:
        return None
    t = Table([Column("output"), Column("unit"),
               Column("RMS, frequency domain", "", "in the output's unit"),
               Column("RMS, time domain", "", "in the output's unit"),
               Column("difference", "%"), Column("Welch PSD inside the 95 % band", "%")],
              name="crosscheck")
    for r in report.crosscheck:
        t.add([r["output"], _pretty(r["unit"]), fmt(r["rms_frequency"], 4),
               fmt(r["rms_time"], 4), f"{100 * r['rel_diff']:.2f}",
               f"{100 * r['in_band']:.0f}"])
    first = report.crosscheck[0]
    t.caption = (f"{first['road']} at {3.6 * first['speed']:.4g} km/h: Newmark-β simulation "
                 "over a synthesized profile against the frequency-domain result.")
    return t


def _fatigue(report) -> Table | None:
    if not report.fatigue:
        return None
    rows = report.fatigue["rows"]
    mean = any(r.get("mean_stress") is not None for r in rows)   # columns only if given
    t = Table([Column("part"), Column("output"), Column("road"), Column("speed", "km/h"),
               Column("stress RMS", "MPa")]
              + ([Column("mean stress", "MPa", "static stress of the part"),
                  Column("correction", "", "mean-stress correction")] if mean else [])
              + [Column("damage per km", "1/km"), Column("life", "km"), Column("life", "h")],
              name="fatigue")
    for r in rows:
        ms = r.get("mean_stress")
        t.add([r["part"], r["output"], r["road"], fmt(r["speed_kmh"], 3),
               fmt(r["stress_rms"] / 1e6, 3)]
              + ([fmt(None if ms is None else ms / 1e6, 3), r["mean_stress_method"] or "–"]
                 if mean else [])
              + [fmt(r["damage_per_km"], 3), fmt(r["life_km"], 3), fmt(r["life_h"], 3)],
              flagged=r["reason"] is not None, note=r["reason"] or "")
    return t


def report_context(report, *, figures: dict | None = None) -> dict:
    """The template's variables for ``report`` (figures as ``{name: {title, caption,
    src}}``; ``src`` a data URI)."""
    spec = report.spec
    figs = figures if figures is not None else {
        name: {"title": f.title, "caption": f.caption, "src": f.data_uri()}
        for name, f in report.figures.items()}
    grid = report.reference.analysis.f
    return {
        "title": spec.title,
        "version": __version__,
        "generated": dt.datetime.now(dt.UTC).strftime("%Y-%m-%d %H:%M UTC"),
        "grid": f"{grid.size} frequencies, {fmt(grid[0])}–{fmt(grid[-1])} Hz (geometric)",
        "summary": _summary(report),
        "vehicle": _vehicle(report),
        "roads": _roads(report),
        "figures": figs,
        "comfort": _comfort(report),
        "validity": _validity(report),
        "indices": _indices(report),
        "crosscheck": _crosscheck(report),
        "pavement": report.pavement,
        "fatigue": _fatigue(report),
        "fatigue_method": report.fatigue["method"] if report.fatigue else None,
        "warnings": report.warnings,
        "spec_text": spec.text or json.dumps(spec.raw, indent=1, default=str),
        "results": report.results(),
    }
