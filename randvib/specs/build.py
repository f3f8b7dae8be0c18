"""Building a checked spec (:class:`~randvib.specs.read.SpecData`) into the objects the report
and the sweep use: the vehicle, the roads, the coherence and the frequency grid."""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .._budget import check_memory
from ..analysis import analysis_bytes, default_frequency_grid
from ..divergence import check_input_coverage
from ..fatigue.index import DamageSettings
from ..indices import needed_outputs, parse_index_name
from ..road import coherence as coh
from ..road.formats import read_erd, read_profile_csv
from ..road.measured import MeasuredRoad, section_psd
from ..road.profile import Profile
from ..vehicle.assembly import Assembly
from ..vehicle.library import MODELS
from ..vehicle.model import VehicleModel
from .checks import COHERENCE, ROAD_MODELS, Reporter
from .read import SpecData

__all__ = ["Spec", "build_spec"]


@dataclass(frozen=True)
class Spec:
    """A built spec: the checked plain ``data`` (:class:`SpecData`) and the objects built
    from it — the vehicle, the roads (a list of ``(label, RoadPSD)``), the coherence and the
    frequency grid ``f`` [Hz] (None: each analysis's default); ``profiles`` holds the
    measured profile of a measured road (label -> :class:`~randvib.road.Profile`). The other
    fields of ``data`` are properties here (speeds in m/s).

    Made by :func:`build_spec` (or :func:`~randvib.specs.parse_spec`,
    :func:`~randvib.specs.load_spec`), not by hand.

    Attributes
    ----------
    data : SpecData
        The checked plain data the objects were built from.
    vehicle : VehicleModel
        The library model with the spec's parameters, or the custom assembly.
    roads : list of (str, RoadPSD)
        One labelled road per class (ISO 8608 / GB/T 7031) or alpha (Kim–Kawatani), else
        one; spatial PSDs one-sided per cycle/m.
    coherence : Coherence
        Coherence between the tracks of the road.
    f : numpy.ndarray or None
        Frequency grid [Hz] (``[analysis] f_min``...), None for each analysis's default.
    profiles : dict of str to Profile
        The measured profile of a measured road, by road label (empty otherwise).

    Examples
    --------
    The built vehicle is the library model with the spec's parameters (here the body on a
    softer spring: the same modes as ``quarter_car(ks=2e4)``), and the default speed of
    72 km/h is 20 m/s:

    >>> import numpy as np
    >>> from randvib.specs import parse_spec
    >>> from randvib.vehicles import quarter_car
    >>> spec = parse_spec('''
    ... [vehicle]
    ... model = "quarter_car"
    ... parameters = {ks = 2.0e4}
    ... [road]
    ... model = "ISO8608"
    ... classes = ["B", "C"]
    ... ''')
    >>> bool(np.allclose(spec.vehicle.modes().frequency_hz,
    ...                  quarter_car(ks=2e4).modes().frequency_hz, rtol=1e-12))
    True
    >>> spec.speeds, [label for label, _ in spec.roads], spec.f is None
    ([20.0], ['class B', 'class C'], True)
    """

    data: SpecData
    vehicle: VehicleModel
    roads: list
    coherence: coh.Coherence
    f: np.ndarray | None
    profiles: dict[str, Profile] = field(default_factory=dict)

    title = property(lambda self: self.data.title, doc="The report title (``title``).")
    vehicle_model = property(lambda self: self.data.vehicle["model"],
                             doc="The library model's name, or 'custom'.")
    vehicle_parameters = property(lambda self: dict(self.data.vehicle.get("parameters", {})),
                                  doc="Keyword overrides of the library model (a copy; "
                                      "SI units; empty for a custom vehicle).")
    speeds = property(lambda self: list(self.data.analysis["speeds"]),
                      doc="The analysis speeds [m/s] (``speed``, or ``speed_kmh`` converted).")
    outputs = property(lambda self: self.data.analysis.get("outputs"),
                       doc="The outputs the report plots (``[analysis] outputs``; None: "
                           "its defaults).")
    timedomain = property(lambda self: self.data.timedomain,
                          doc="The ``[timedomain]`` cross-check settings (duration [s], "
                              "seed, road), None without the table.")
    pavement = property(lambda self: self.data.pavement,
                        doc="The ``[pavement]`` settings (SI units), None without the table.")
    sweep = property(lambda self: self.data.sweep,
                     doc="The ``[sweep]`` settings (parameter lists, road index, speed "
                         "[m/s], indices), None without the table.")
    source = property(lambda self: self.data.source,
                      doc="The name errors are reported under (the file name, or "
                          "``'<spec>'``).")
    text = property(lambda self: self.data.text,
                    doc="The TOML text as read (empty when the spec was a dict).")
    raw = property(lambda self: self.data.raw,
                   doc="The parsed TOML tables as written (no defaults filled in).")
    validity = property(lambda self: dict(self.data.validity),
                        doc="Validity thresholds (``[validity]``, defaults filled in).")
    exposure_h = property(lambda self: self.data.comfort.get("exposure_h", 8.0),
                          doc="Daily exposure [h] of the comfort evaluation.")
    fatigue = property(lambda self: self.data.fatigue,
                       doc="The ``[fatigue]`` method and parts (None without the table).")

    @property
    def sweep_fatigue(self) -> DamageSettings | None:
        """The S–N curves of the ``damage.<output>`` indices of ``[sweep]`` (from the
        ``[[fatigue.parts]]`` that follow those outputs; None without such an index)."""
        return _sweep_fatigue(self.data)


def build_spec(data: SpecData) -> Spec:
    """Turn checked plain data into the objects (vehicle, roads, coherence, grid).

    Parameters
    ----------
    data : SpecData
        A checked spec (:func:`~randvib.specs.read_spec_data`).

    Returns
    -------
    Spec
        ``data`` with the vehicle, the roads, the coherence and the frequency grid [Hz].

    Raises
    ------
    SpecError
        (a ValueError) naming ``data.source`` and the key when an object cannot be built
        from values that are each valid: a library model refusing its parameters, an output
        or a sweep index the vehicle does not have, a grid beyond the memory budget.

    Examples
    --------
    ``[analysis] f_min, f_max, n_frequencies`` give a log-spaced grid [Hz], 100 points
    per decade here:

    >>> from randvib.specs import SpecError, read_spec_data
    >>> road = {"model": "ISO8608", "classes": ["C"]}
    >>> data = read_spec_data({"vehicle": {"model": "quarter_car"}, "road": road,
    ...                        "analysis": {"f_min": 0.1, "f_max": 100.0,
    ...                                     "n_frequencies": 301}})
    >>> build_spec(data).f[::100].round(12).tolist()
    [0.1, 1.0, 10.0, 100.0]

    A quarter car has no seat: the check needs the built vehicle, so it is made here:

    >>> data = read_spec_data({"vehicle": {"model": "quarter_car"}, "road": road,
    ...                        "analysis": {"outputs": ["seat.accel"]}})
    >>> try:
    ...     build_spec(data)
    ... except SpecError as exc:
    ...     print(str(exc)[:53])
    <spec>: analysis.outputs: unknown output 'seat.accel'
    """
    err = Reporter(data.source)
    vehicle = _build_vehicle(data.vehicle, err)
    profiles: dict[str, Profile] = {}
    if data.road["model"] == "measured":
        label, profile, road = _build_measured_road(data.road, err)
        roads, profiles = [(label, road)], {label: profile}
    else:
        roads = _build_roads(data.road, err)
    coherence = _build_coherence(data.road["coherence"], err)
    try:
        f = _build_grid(data.analysis, vehicle)
    except MemoryError as exc:
        err("analysis.n_frequencies", str(exc).removeprefix("analysis.n_frequencies: "))
    if f is not None:              # (a grid that misses a road's band, named by its keys)
        for label, road in roads:
            for v in data.analysis["speeds"]:
                try:
                    with warnings.catch_warnings():  # (the analysis warns, once)
                        warnings.simplefilter("ignore")
                        check_input_coverage(road, f, float(v), advice=(
                            "widen f_min/f_max across the band, or drop them for the "
                            "default grid"))
                except ValueError as exc:
                    err("analysis.f_min/f_max", f"road {label!r}: "
                        + str(exc).removeprefix("f: "))
    outputs = data.analysis.get("outputs")
    for o in outputs or []:
        if o not in vehicle.outputs:
            err("analysis.outputs", f"unknown output {o!r} of this vehicle; see "
                                    "`randvib models`")
    if data.sweep is not None:
        try:
            needed_outputs(data.sweep["indices"], vehicle.outputs.labels, vehicle.wheel_names)
        except KeyError as exc:
            err("sweep.indices", exc.args[0].removeprefix("indices: "))
        try:
            _sweep_fatigue(data)
        except ValueError as exc:
            err("sweep.indices", str(exc))
    return Spec(data, vehicle, roads, coherence, f, profiles)


def _sweep_fatigue(data: SpecData) -> DamageSettings | None:
    """The ``DamageSettings`` of the sweep's ``damage.<output>`` indices (ValueError naming
    the index when ``[fatigue]`` does not define it unambiguously)."""
    names = [n for n in data.sweep["indices"] if parse_index_name(n).index.per == "output"] \
        if data.sweep is not None else []
    if not names:
        return None
    if data.fatigue is None:
        raise ValueError(f"{names[0]!r} needs a [fatigue] table whose [[fatigue.parts]] "
                         "follow that output (name, output, scale, stress)")
    outputs = [str(parse_index_name(n).key) for n in names]
    try:
        return DamageSettings.from_parts(data.fatigue["parts"], data.fatigue["method"],
                                         outputs)
    except ValueError as exc:
        bad = next((n for n, o in zip(names, outputs, strict=True) if repr(o) in str(exc)),
                   names[0])
        raise ValueError(f"{bad!r}: {exc}") from None


def _build_vehicle(table: dict, err: Reporter) -> VehicleModel:
    if table["model"] != "custom":
        try:
            return MODELS[table["model"]](**table["parameters"])
        except (ValueError, TypeError) as exc:
            err("vehicle.parameters", str(exc))
    asm = Assembly(table["name"])
    part = "vehicle"
    try:
        for i, b in enumerate(table["bodies"]):
            part = f"vehicle.bodies[{i}]"
            asm.add_body(b["name"], **{k: v for k, v in b.items() if k != "name"})
        for i, p in enumerate(table["points"]):
            part = f"vehicle.points[{i}]"
            asm.add_point(p["name"], p["body"], p.get("x", 0.0), p.get("y", 0.0))
        for i, s in enumerate(table["springs"]):
            part = f"vehicle.springs[{i}]"
            asm.add_spring_damper(s["name"], s["top"], s.get("bottom"), k=s.get("k", 0.0),
                                  c=s.get("c", 0.0))
        for i, t in enumerate(table["tires"]):
            part = f"vehicle.tires[{i}]"
            asm.add_tire(t["wheel"], t["point"], k=t["k"], c=t.get("c", 0.0))
        part = "vehicle"
        return asm.build()
    except ValueError as exc:
        err(part, str(exc))


def _build_roads(table: dict, err: Reporter) -> list:
    band = {k: table[k] for k in ("n_min", "n_max") if k in table}
    cls = ROAD_MODELS[table["model"]]
    try:
        if table["model"] in ("ISO8608", "GBT7031"):
            return [(f"class {c}", cls(c, bound=table["bound"], **band))
                    for c in table["classes"]]
        if table["model"] == "PowerLaw":
            return [("power law", cls(table["Gd0"], table["w"], table["n0"], **band))]
        if table["model"] == "KimKawatani":
            return [(f"alpha {a:g}", cls(a, table["beta"], table["exponent"], **band))
                    for a in table["alpha"]]
        return [("filtered white noise", cls(table["Gd0"], table["n00"], **band))]
    except ValueError as exc:
        err("road", str(exc))


def _build_measured_road(table: dict, err: Reporter) -> tuple[str, Profile, MeasuredRoad]:
    """Read the profile file and turn one track's Welch PSD into a :class:`MeasuredRoad`."""
    path = Path(table["file"])
    kw = {"units": table["units"]} if "units" in table else {}
    try:
        if table["format"] == "erd":
            profile = read_erd(path, **kw)
        else:
            if "distance_units" in table:
                kw["distance_units"] = table["distance_units"]
            profile = read_profile_csv(path, **kw)
    except OSError as exc:
        err("road.file", f"cannot read {path} ({exc.strerror or exc})")
    except (ValueError, TypeError) as exc:
        err("road.file", str(exc))
    track = table["track"]
    if track >= profile.heights.shape[0]:
        err("road.track", f"the profile has {profile.heights.shape[0]} track(s), got {track}")
    band = (table["n_min"], table["n_max"]) if {"n_min", "n_max"} <= set(table) else None
    label = f"measured {path.name}"
    try:
        sec = section_psd(profile.heights[track], profile.dx, nperseg=table.get("nperseg"))[0]
        if band is None and ("n_min" in table or "n_max" in table):
            default = MeasuredRoad(sec.n, sec.psd).band
            band = (table.get("n_min", default[0]), table.get("n_max", default[1]))
        road = MeasuredRoad(sec.n, sec.psd, n_band=band, label=label)
    except ValueError as exc:
        err("road", str(exc))
    return label, profile, road


def _build_coherence(table: dict, err: Reporter) -> coh.Coherence:
    kw = {k: v for k, v in table.items() if k != "model"}
    try:
        if table["model"] == "rational" and "iso_class" in kw:
            return coh.RationalCoherence.for_iso_class(kw["iso_class"])
        return COHERENCE[table["model"]](**kw)
    except (TypeError, ValueError) as exc:
        err("road.coherence", str(exc))


def _build_grid(table: dict, vehicle: VehicleModel) -> np.ndarray | None:
    if "f_min" not in table:
        return None
    if "n_frequencies" in table:     # refuse before allocating even the grid
        nf = table["n_frequencies"]
        check_memory(analysis_bytes(vehicle, nf), "analysis.n_frequencies",
                     f"an analysis of {nf} frequencies")
    if "n_frequencies" not in table:
        return default_frequency_grid(vehicle, f_min=table["f_min"], f_max=table["f_max"])
    return np.geomspace(table["f_min"], table["f_max"], table["n_frequencies"])
