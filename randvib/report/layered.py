"""The report's layered-pavement section (``[pavement] type = "layered"``): the surface
deflection, the tensile strain at the bottom of the asphalt and the vertical strain on top of
the subgrade along one wheel path in the moving frame (mean from the static loads, standard
deviation from the wheels' dynamic loads with their cross-spectra), and the expected damage per
pass by the Asphalt Institute's fatigue and rutting laws."""

from __future__ import annotations

import warnings

import numpy as np

from ..analysis import analyze, default_frequency_grid
from ..pavement import moving_response, track_wheels
from ..pavement.damage import (
    ASPHALT_INSTITUTE_FATIGUE,
    ASPHALT_INSTITUTE_RUTTING,
    expected_damage_per_pass,
)
from ..pavement.layered import presets

__all__ = ["LAYERED_F_MIN", "layered_frequencies", "layered_section"]

#: Lowest frequency of the section's grid [Hz].
LAYERED_F_MIN = 0.5


def layered_frequencies(vehicle, road, speed: float) -> np.ndarray:
    """The section's grid [Hz]: from 0.5 Hz to the road's band at this speed (30-80 Hz), six
    points across the half-power band of the most lightly damped mode, at least 96 points
    (the layered kernels cost in proportion to the number of frequencies)."""
    top = 1.05 * road.n_max * speed if road.n_max is not None else 80.0
    return default_frequency_grid(vehicle, f_min=LAYERED_F_MIN,
                                  f_max=float(np.clip(top, 30.0, 80.0)), points_per_band=6,
                                  min_points=96)

_ASPHALT = {"three_layer_asphalt": "AC", "heavy_vehicle_paper_structure": "AC-25"}


def _preset(p: dict):
    if p["preset"] == "three_layer_asphalt":
        return presets.three_layer_asphalt(viscoelastic=p.get("viscoelastic", False))
    return presets.heavy_vehicle_paper_structure()


def _layer(pav, name: str, key: str):
    names = [layer.name for layer in pav.layers]
    if name not in names:
        raise ValueError(f"pavement.{key}: no layer {name!r} in this pavement; layers are "
                         f"{', '.join(names)}")
    return pav.layers[names.index(name)]


def layered_section(spec, ref) -> dict:
    """Compute the section for the report's reference case ``ref`` (its road and speed)."""
    p = spec.pavement
    pav = _preset(p)
    asphalt = p.get("asphalt_layer") or _ASPHALT[p["preset"]]
    subgrade = p["subgrade_layer"]
    modulus = abs(complex(_layer(pav, asphalt, "asphalt_layer").modulus(
        2 * np.pi * p["damage_frequency"])))
    _layer(pav, subgrade, "subgrade_layer")
    wheels = spec.vehicle.wheels
    y = wheels[0].y
    # the wheels on the first wheel's side pass over this path (each is one repetition,
    # its critical strains taken under its own centre)
    on_path = set(track_wheels(spec.vehicle, y))
    path = [w for w in wheels if w.name in on_path]
    xs = [w.x for w in wheels]
    lo = p.get("x_min", min(xs) - 3.0)
    hi = p.get("x_max", max(xs) + 3.0)
    if not lo < hi:
        raise ValueError(f"pavement.x_min: must be below x_max = {hi:g} m (x_max defaults to 3 m "
                         f"ahead of the first axle), got {lo:g} m")
    x = np.linspace(lo, hi, p["points"])
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        res = analyze(spec.vehicle, ref.road_model, ref.speed,
                      layered_frequencies(spec.vehicle, ref.road_model, ref.speed),
                      coherence=spec.coherence)
        out = {}
        for name, quantity, layer in (("deflection", "deflection", None),
                                      ("strain_t", "strain_x", asphalt),
                                      ("strain_v", "strain_z", subgrade)):
            line = moving_response(pav, res, x, y=y, quantity=quantity, layer=layer,
                                   check=True)
            at = [moving_response(pav, res, [w.x], y=w.y, quantity=quantity, layer=layer,
                                  check=False) for w in path]
            out[name] = (line.mean, line.std, np.array([r.mean[0] for r in at]),
                         np.array([r.std[0] for r in at]))
    checks = sorted({f"{w.category.__name__}: {' '.join(str(w.message).split())}"
                     for w in caught})
    for w in caught:                                 # (and in the report's warning list)
        warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    return {**_summary(p, pav, asphalt, subgrade, modulus, ref, y, x, out, checks),
            **_damage(path, out, modulus)}


def _damage(path, out: dict, modulus: float) -> dict:
    """Expected fatigue and rutting damage per pass of each wheel on the path."""
    _, _, mt, st = out["strain_t"]
    _, _, mv, sv = out["strain_v"]
    fatigue = expected_damage_per_pass(mt, st, ASPHALT_INSTITUTE_FATIGUE, modulus=modulus)
    fatigue0 = expected_damage_per_pass(mt, 0 * st, ASPHALT_INSTITUTE_FATIGUE, modulus=modulus)
    rutting = expected_damage_per_pass(-mv, sv, ASPHALT_INSTITUTE_RUTTING)   # compression +
    rutting0 = expected_damage_per_pass(-mv, 0 * sv, ASPHALT_INSTITUTE_RUTTING)
    rows = [{"wheel": w.name, "x": w.x,
             "strain_t_mean": float(mt[j]), "strain_t_std": float(st[j]),
             "strain_v_mean": float(mv[j]), "strain_v_std": float(sv[j]),
             "fatigue": float(fatigue[j]), "rutting": float(rutting[j])}
            for j, w in enumerate(path)]
    return {"wheels": rows,
            "fatigue_per_pass": float(np.sum(fatigue)),
            "rutting_per_pass": float(np.sum(rutting)),
            "fatigue_dynamic_factor": float(np.sum(fatigue) / np.sum(fatigue0)),
            "rutting_dynamic_factor": float(np.sum(rutting) / np.sum(rutting0)),
            "fatigue_law": ASPHALT_INSTITUTE_FATIGUE.name,
            "rutting_law": ASPHALT_INSTITUTE_RUTTING.name}


def _summary(p, pav, asphalt, subgrade, modulus, ref, y, x, out, checks) -> dict:
    return {
        "kind": "layered", "model": f"{p['preset']}" + (" (viscoelastic asphalt)"
                                                        if p.get("viscoelastic") else ""),
        "layers": [{"name": layer.name, "thickness": layer.thickness, "E": layer.E,
                    "nu": layer.nu} for layer in pav.layers],
        "asphalt_layer": asphalt, "subgrade_layer": subgrade,
        "modulus": modulus, "damage_frequency": p["damage_frequency"],
        "road": ref.road, "speed": ref.speed, "track_y": y,
        "critical_speed": pav.critical_speed, "x": x.tolist(),
        **{f"{k}_mean": v[0].tolist() for k, v in out.items()},
        **{f"{k}_std": v[1].tolist() for k, v in out.items()},
        "max_mean": float(np.max(out["deflection"][0])),
        "max_std": float(np.max(out["deflection"][1])),
        "checks": checks,
        "verdict": "passed: the wavenumber and angular quadratures resolve the response"
        if not checks else "see the checks: the numbers depend on the quadrature",
    }
