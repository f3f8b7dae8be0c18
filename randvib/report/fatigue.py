"""The report's fatigue table (``[fatigue]`` in the spec): for each part — a stress
proportional to one vehicle output — and each case, the expected damage per km and the life in
km and hours from the response spectrum by a spectral method, with the part's S–N curve through
one point. References: Dirlik (1985) [dirlik1985]."""

from __future__ import annotations

from ..fatigue import SNCurve, fatigue_from_spectrum

__all__ = ["fatigue_curve", "fatigue_table"]


def fatigue_curve(part: dict) -> SNCurve:
    """The S–N curve of a ``[[fatigue.parts]]`` entry (stress in Pa)."""
    return SNCurve.from_point(part["stress"], part["cycles"], part["k"], range=part["range"],
                              knee_cycles=part.get("knee_cycles"), k2=part.get("k2"),
                              cutoff_cycles=part.get("cutoff_cycles"))


def fatigue_table(spec, cases) -> dict:
    """Damage per km, life [km] and life [h] of every part in every case."""
    cfg = spec.fatigue
    labels = spec.vehicle.outputs.labels
    rows = []
    for part in cfg["parts"]:
        if part["output"] not in labels:
            raise ValueError(f"fatigue.parts: unknown output {part['output']!r} of "
                             f"{part['name']!r}; see `randvib models`")
        curve = fatigue_curve(part)
        for case in cases:
            res = fatigue_from_spectrum(case.analysis, part["output"], curve,
                                        scale=part["scale"], method=cfg["method"])
            rms = float(res.moments.sigma)
            rows.append({"part": part["name"], "output": part["output"], "road": case.road,
                         "speed_kmh": case.speed_kmh, "stress_rms": rms,
                         "damage_per_km": float(res.damage_per_km),
                         "life_km": float(res.life_km), "life_h": float(res.life_hours)})
    return {"method": cfg["method"], "parts": cfg["parts"], "rows": rows}
