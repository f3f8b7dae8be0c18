"""TOML specs <-> objects: vehicle, road, speeds, frequency grid, outputs, report and sweep.

A spec is a TOML file (or dict) with these tables; every key is checked and an error names the
file and the key, e.g. ``spec.toml: vehicle.parameters.ks: must be > 0, got -5``::

    title = "Heavy truck on ISO roads"

    [vehicle]
    model = "full_car"            # quarter_car | half_car | full_car | walking_beam |
                                  # tandem_truck | custom
    [vehicle.parameters]          # overrides of the library model's keyword arguments
    csf = 6000.0

    [road]
    model = "ISO8608"             # ISO8608 | GBT7031 | PowerLaw | KimKawatani |
                                  # FilteredWhiteNoise
    classes = ["B", "C", "D"]     # ISO8608/GBT7031: one road per class
    n_min = 0.011                 # band limits [cycles/m] (optional)
    n_max = 2.83
    coherence = "isotropic"       # fully-correlated | uncorrelated | isotropic | empirical
                                  # or a table: {model = "shift", lag = 0.3}

    [analysis]
    speeds_kmh = [36, 54, 72, 90, 108]    # or speeds = [...] in m/s
    f_min = 0.05                  # Hz; the default grid resolves every mode
    f_max = 80.0
    n_frequencies = 2000
    outputs = ["body.accel", "seat.accel"]  # outputs plotted in the report (optional)

    [timedomain]                  # optional time-vs-frequency cross-check in the report
    duration = 300.0
    seed = 1

    [pavement]                    # optional: beam on foundation under the vehicle
    EI = 2.0e7
    m = 500.0
    k = 5.0e7
    c = 1.0e5

    [sweep]                       # for `randvib sweep`
    road = "C"                    # class (or index) of the road to sweep on
    speed_kmh = 72.0              # or a list, [54, 72, 90]: a last grid axis "speed"
    indices = ["seat_accel_rms", "stroke_rms.FL", "dlc.RL"]
    [sweep.parameters]
    csf = [2000.0, 5000.0, 10000.0]
    csr = [10000.0, 20000.0, 40000.0]

A custom vehicle lists ``[[vehicle.bodies]]`` (name, mass, x, y, pitch_inertia,
roll_inertia), ``[[vehicle.points]]`` (name, body, x, y), ``[[vehicle.springs]]`` (name, top,
bottom, k, c; top/bottom ``[body, x, y]``) and ``[[vehicle.tires]]`` (wheel, point, k, c).
"""

from __future__ import annotations

import inspect
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .road import coherence as coh
from .road import psd as psd_models
from .vehicle.assembly import Assembly
from .vehicle.library import MODELS
from .vehicle.model import VehicleModel

__all__ = ["DEFAULT_SPEC", "Spec", "SpecError", "load_spec", "parse_spec"]


class SpecError(ValueError):
    """An invalid spec; the message names the source and the key."""


DEFAULT_SPEC = """\
title = "Default example: 7-DOF full vehicle on ISO 8608 classes B, C, D"

[vehicle]
model = "full_car"

[road]
model = "ISO8608"
classes = ["B", "C", "D"]
n_min = 0.011
n_max = 2.83
coherence = "isotropic"

[analysis]
speeds_kmh = [36, 54, 72, 90, 108]
outputs = ["body.accel", "seat.accel", "body.pitch_accel", "body.roll_accel", "stroke.FL",
           "tire.FL.force", "tire.RL.force"]

[timedomain]
duration = 300.0
seed = 1

[pavement]
EI = 2.0e7
m = 500.0
k = 5.0e7
c = 1.0e5
"""

_TOP = {"title", "vehicle", "road", "analysis", "timedomain", "pavement", "sweep"}
_ROAD_MODELS = {"ISO8608": psd_models.ISO8608, "GBT7031": psd_models.GBT7031,
                "PowerLaw": psd_models.PowerLaw, "KimKawatani": psd_models.KimKawatani,
                "FilteredWhiteNoise": psd_models.FilteredWhiteNoise}
_COHERENCE = {"fully-correlated": coh.FullyCorrelated, "uncorrelated": coh.Uncorrelated,
              "isotropic": coh.Isotropic, "empirical": coh.Empirical, "shift": coh.Shift,
              "rational": coh.RationalCoherence}


@dataclass
class Spec:
    """A validated spec. ``roads`` is a list of ``(label, RoadPSD)``; speeds in m/s."""

    title: str
    vehicle_model: str
    vehicle_parameters: dict
    vehicle: VehicleModel
    roads: list
    coherence: coh.Coherence
    speeds: list[float]
    f: np.ndarray | None
    outputs: list[str] | None
    timedomain: dict | None
    pavement: dict | None
    sweep: dict | None
    source: str = "<spec>"
    text: str = ""
    raw: dict = field(default_factory=dict)

    def build_vehicle(self, **overrides) -> VehicleModel:
        """The vehicle with extra parameter overrides (library models only)."""
        if self.vehicle_model == "custom":
            if overrides:
                raise SpecError(f"{self.source}: sweep: a custom vehicle has no parameters")
            return self.vehicle
        return MODELS[self.vehicle_model](**{**self.vehicle_parameters, **overrides})


def load_spec(path) -> Spec:
    """Read and validate a TOML spec file."""
    p = Path(path)
    try:
        text = p.read_text()
    except OSError as exc:
        raise SpecError(f"{p}: cannot read the spec ({exc.strerror})") from None
    return parse_spec(text, source=p.name)


def parse_spec(text: str | dict, source: str = "<spec>") -> Spec:
    """Validate a spec given as TOML text or an already parsed dict."""
    if isinstance(text, dict):
        raw, text_str = text, ""
    else:
        text_str = text
        try:
            raw = tomllib.loads(text)
        except tomllib.TOMLDecodeError as exc:
            raise SpecError(f"{source}: malformed TOML: {exc}") from None
    err = _Err(source)
    _unknown(raw, _TOP, "", err)
    title = raw.get("title", "randvib report")
    if not isinstance(title, str):
        err("title", f"must be a string, got {title!r}")
    if "vehicle" not in raw:
        err("vehicle", "missing: a [vehicle] table is required")
    if "road" not in raw:
        err("road", "missing: a [road] table is required")
    model, params, vehicle = _vehicle(raw["vehicle"], err)
    roads, coherence = _road(raw["road"], err)
    speeds, f, outputs = _analysis(raw.get("analysis", {}), vehicle, err)
    td = _timedomain(raw.get("timedomain"), err)
    pav = _pavement(raw.get("pavement"), err)
    sw = _sweep(raw.get("sweep"), model, roads, err)
    return Spec(title, model, params, vehicle, roads, coherence, speeds, f, outputs, td, pav,
                sw, source, text_str, raw)


class _Err:
    def __init__(self, source):
        self.source = source

    def __call__(self, key, problem):
        raise SpecError(f"{self.source}: {key}: {problem}")


def _unknown(table, allowed, prefix, err):
    if not isinstance(table, dict):
        err(prefix.rstrip(".") or "spec", f"must be a table, got {table!r}")
    for key in table:
        if key not in allowed:
            err(f"{prefix}{key}", f"unknown key; allowed: {', '.join(sorted(allowed))}")


def _number(value, key, err, *, positive=False, nonneg=False):
    if isinstance(value, bool) or not isinstance(value, int | float):
        err(key, f"must be a number, got {value!r}")
    v = float(value)
    if not math.isfinite(v):
        err(key, f"must be finite, got {value!r}")
    if positive and v <= 0:
        err(key, f"must be > 0, got {value!r}")
    if nonneg and v < 0:
        err(key, f"must be >= 0, got {value!r}")
    return v


def _library_params(model, params, err):
    factory = MODELS[model]
    sig = inspect.signature(factory)
    out = {}
    for key, value in params.items():
        full = f"vehicle.parameters.{key}"
        if key not in sig.parameters:
            err(full, f"unknown parameter of {model}; allowed: {', '.join(sig.parameters)}")
        default = sig.parameters[key].default
        if isinstance(default, tuple) or key == "seat":
            if not (isinstance(value, list) and len(value) == 2):
                err(full, f"must be [x, y] in m, got {value!r}")
            out[key] = tuple(_number(v, full, err) for v in value)
            continue
        damping_like = key.startswith(("c", "eta"))
        out[key] = _number(value, full, err, positive=not damping_like, nonneg=damping_like)
    return out


def _vehicle(table, err):
    _unknown(table, {"model", "parameters", "name", "bodies", "points", "springs", "tires"},
             "vehicle.", err)
    model = table.get("model")
    if model is None:
        err("vehicle.model", "missing: name a library model or 'custom'")
    if model != "custom" and model not in MODELS:
        err("vehicle.model", f"unknown model {model!r}; choose from {', '.join(MODELS)} "
                             "or 'custom'")
    if model != "custom":
        params = _library_params(model, table.get("parameters", {}), err)
        try:
            vehicle = MODELS[model](**params)
        except (ValueError, TypeError) as exc:
            err("vehicle.parameters", str(exc))
        return model, params, vehicle
    asm = Assembly(str(table.get("name", "custom vehicle")))
    try:
        for i, b in enumerate(table.get("bodies", [])):
            _unknown(b, {"name", "mass", "x", "y", "pitch_inertia", "roll_inertia"},
                     f"vehicle.bodies[{i}].", err)
            kw = {k: _number(b[k], f"vehicle.bodies[{i}].{k}", err, positive=k != "x"
                             and k != "y") for k in ("mass", "x", "y", "pitch_inertia",
                                                      "roll_inertia") if k in b}
            asm.add_body(str(b["name"]), **kw)
        for i, p in enumerate(table.get("points", [])):
            _unknown(p, {"name", "body", "x", "y"}, f"vehicle.points[{i}].", err)
            asm.add_point(str(p["name"]), str(p["body"]),
                          _number(p.get("x", 0.0), f"vehicle.points[{i}].x", err),
                          _number(p.get("y", 0.0), f"vehicle.points[{i}].y", err))
        for i, s in enumerate(table.get("springs", [])):
            _unknown(s, {"name", "top", "bottom", "k", "c"}, f"vehicle.springs[{i}].", err)
            asm.add_spring_damper(
                str(s["name"]), _pt(s["top"]), None if "bottom" not in s else _pt(s["bottom"]),
                k=_number(s.get("k", 0.0), f"vehicle.springs[{i}].k", err, nonneg=True),
                c=_number(s.get("c", 0.0), f"vehicle.springs[{i}].c", err, nonneg=True))
        for i, t in enumerate(table.get("tires", [])):
            _unknown(t, {"wheel", "point", "k", "c"}, f"vehicle.tires[{i}].", err)
            asm.add_tire(str(t["wheel"]), _pt(t["point"]),
                         k=_number(t["k"], f"vehicle.tires[{i}].k", err, positive=True),
                         c=_number(t.get("c", 0.0), f"vehicle.tires[{i}].c", err, nonneg=True))
        vehicle = asm.build()
    except KeyError as exc:
        err("vehicle", f"missing key {exc.args[0]!r} in a custom vehicle entry")
    except ValueError as exc:
        err("vehicle", str(exc))
    return "custom", {}, vehicle


def _pt(value):
    if isinstance(value, str):
        return value
    return (str(value[0]), float(value[1]), float(value[2]))


def _road(table, err):
    _unknown(table, {"model", "class", "classes", "bound", "Gd0", "w", "n0", "alpha", "beta",
                     "exponent", "n00", "n_min", "n_max", "coherence"}, "road.", err)
    model = table.get("model", "ISO8608")
    if model not in _ROAD_MODELS:
        err("road.model", f"unknown road model {model!r}; choose from {', '.join(_ROAD_MODELS)}")
    band = {k: _number(table[k], f"road.{k}", err, positive=True)
            for k in ("n_min", "n_max") if k in table}
    roads = []
    try:
        if model in ("ISO8608", "GBT7031"):
            classes = table.get("classes", [table.get("class", "C")])
            if isinstance(classes, str):
                classes = [classes]
            for c in classes:
                if str(c).upper() not in psd_models.ISO_CLASS_MEANS:
                    err("road.classes", f"unknown class {c!r}; classes are A–H")
                roads.append((f"class {str(c).upper()}", _ROAD_MODELS[model](
                    str(c), bound=table.get("bound", "mean"), **band)))
        elif model == "PowerLaw":
            gd0 = _number(table.get("Gd0", None) or err("road.Gd0", "missing for PowerLaw"),
                          "road.Gd0", err, positive=True)
            roads.append(("power law", psd_models.PowerLaw(
                gd0, _number(table.get("w", 2.0), "road.w", err, positive=True),
                _number(table.get("n0", 0.1), "road.n0", err, positive=True), **band)))
        elif model == "KimKawatani":
            alphas = table.get("alpha", 0.003)
            for a in alphas if isinstance(alphas, list) else [alphas]:
                roads.append((f"alpha {a}", psd_models.KimKawatani(
                    _number(a, "road.alpha", err, positive=True),
                    _number(table.get("beta", 0.02), "road.beta", err, positive=True),
                    _number(table.get("exponent", 2.5), "road.exponent", err, positive=True),
                    **band)))
        else:
            gd0 = _number(table.get("Gd0", 256e-6), "road.Gd0", err, positive=True)
            roads.append(("filtered white noise", psd_models.FilteredWhiteNoise(
                gd0, _number(table.get("n00", 0.011), "road.n00", err, positive=True),
                **band)))
    except ValueError as exc:
        if isinstance(exc, SpecError):
            raise
        err("road", str(exc))
    c = table.get("coherence", "fully-correlated")
    ckw = {}
    if isinstance(c, dict):
        _unknown(c, {"model", "lag", "width", "omega_p", "p", "w", "a", "iso_class"},
                 "road.coherence.", err)
        ckw = {k: v for k, v in c.items() if k != "model"}
        c = c.get("model")
    if c not in _COHERENCE:
        err("road.coherence", f"unknown coherence {c!r}; choose from {', '.join(_COHERENCE)}")
    try:
        if c == "rational" and "iso_class" in ckw:
            coherence = coh.RationalCoherence.for_iso_class(ckw["iso_class"])
        else:
            coherence = _COHERENCE[c](**{k: _number(v, f"road.coherence.{k}", err)
                                         for k, v in ckw.items()})
    except TypeError as exc:
        err("road.coherence", str(exc))
    except ValueError as exc:
        err("road.coherence", str(exc))
    return roads, coherence


def _analysis(table, vehicle, err):
    _unknown(table, {"speeds", "speeds_kmh", "f_min", "f_max", "n_frequencies", "outputs"},
             "analysis.", err)
    if "speeds" in table and "speeds_kmh" in table:
        err("analysis.speeds", "give speeds (m/s) or speeds_kmh, not both")
    if "speeds" in table:
        raw, scale, key = table["speeds"], 1.0, "analysis.speeds"
    else:
        raw, scale, key = table.get("speeds_kmh", [72.0]), 1 / 3.6, "analysis.speeds_kmh"
    if not isinstance(raw, list) or not raw:
        raw = [raw]
    speeds = [_number(s, key, err, positive=True) * scale for s in raw]
    f = None
    if any(k in table for k in ("f_min", "f_max", "n_frequencies")):
        from .analysis import default_frequency_grid

        f_min = _number(table.get("f_min", 0.05), "analysis.f_min", err, positive=True)
        f_max = _number(table.get("f_max", 80.0), "analysis.f_max", err, positive=True)
        if f_max <= f_min:
            err("analysis.f_max", f"must be > f_min={f_min}, got {f_max}")
        n = table.get("n_frequencies")
        if n is None:
            f = default_frequency_grid(vehicle, f_min=f_min, f_max=f_max)
        else:
            n = int(_number(n, "analysis.n_frequencies", err, positive=True))
            f = np.geomspace(f_min, f_max, n)
    outputs = table.get("outputs")
    if outputs is not None:
        if not isinstance(outputs, list):
            err("analysis.outputs", f"must be a list of output names, got {outputs!r}")
        for o in outputs:
            if o not in vehicle.outputs:
                err("analysis.outputs", f"unknown output {o!r} of this vehicle")
    return speeds, f, outputs


def _timedomain(table, err):
    if table is None:
        return None
    _unknown(table, {"duration", "seed", "dt", "speed_kmh", "road"}, "timedomain.", err)
    out = {"duration": _number(table.get("duration", 300.0), "timedomain.duration", err,
                               positive=True),
           "seed": int(_number(table.get("seed", 1), "timedomain.seed", err, nonneg=True))}
    if "dt" in table:
        out["dt"] = _number(table["dt"], "timedomain.dt", err, positive=True)
    if "speed_kmh" in table:
        out["speed"] = _number(table["speed_kmh"], "timedomain.speed_kmh", err,
                               positive=True) / 3.6
    return out


def _pavement(table, err):
    if table is None:
        return None
    _unknown(table, {"EI", "m", "k", "c", "shear", "fibre", "x_min", "x_max"}, "pavement.", err)
    out = {k: _number(table[k], f"pavement.{k}", err, positive=k in ("EI", "m", "k"),
                      nonneg=k not in ("EI", "m", "k", "x_min", "x_max"))
           for k in table}
    for k in ("EI", "m", "k"):
        if k not in out:
            err(f"pavement.{k}", "missing")
    return out


def _sweep(table, model, roads, err):
    if table is None:
        return None
    _unknown(table, {"parameters", "road", "speed_kmh", "speed", "indices"}, "sweep.", err)
    params = table.get("parameters")
    if not isinstance(params, dict) or not params:
        err("sweep.parameters", "must be a table of parameter = [values]")
    if model == "custom":
        err("sweep.parameters", "sweeps need a library vehicle model")
    sig = inspect.signature(MODELS[model])
    grid = {}
    for key, values in params.items():
        if key not in sig.parameters:
            err(f"sweep.parameters.{key}", f"unknown parameter of {model}")
        if not isinstance(values, list) or not values:
            err(f"sweep.parameters.{key}", f"must be a non-empty list, got {values!r}")
        damping_like = key.startswith(("c", "eta"))
        grid[key] = [_number(v, f"sweep.parameters.{key}", err, positive=not damping_like,
                             nonneg=damping_like) for v in values]
    road = table.get("road", 0)
    labels = [lab for lab, _ in roads]
    if isinstance(road, str):
        key = f"class {road.upper()}"
        if key not in labels:
            err("sweep.road", f"no road {road!r} in [road]; have {labels}")
        road_idx = labels.index(key)
    else:
        road_idx = int(_number(road, "sweep.road", err, nonneg=True))
        if road_idx >= len(roads):
            err("sweep.road", f"index {road_idx} out of range ({len(roads)} roads)")
    if "speed" in table and "speed_kmh" in table:
        err("sweep.speed", "give speed (m/s) or speed_kmh, not both")
    key, scale = ("speed", 1.0) if "speed" in table else ("speed_kmh", 1 / 3.6)
    raw = table.get(key, 72.0)
    if isinstance(raw, list):  # a list of speeds: the sweep's last axis
        if not raw:
            err(f"sweep.{key}", "must be a number or a non-empty list")
        speed = [_number(v, f"sweep.{key}", err, positive=True) * scale for v in raw]
    else:
        speed = _number(raw, f"sweep.{key}", err, positive=True) * scale
    indices = table.get("indices", ["weighted_accel_rms"])
    if not isinstance(indices, list) or not indices:
        err("sweep.indices", f"must be a non-empty list, got {indices!r}")
    return {"parameters": grid, "road": road_idx, "speed": speed, "indices": list(indices)}
