"""What the report says about the vehicle: its parameters with units and meaning, a
readable name for each mode (in-phase / anti-phase axle modes told apart), and its source."""

from __future__ import annotations

import numpy as np

from ..references import cite

__all__ = ["MODEL_SOURCES", "describe_modes", "parameter_rows"]

#: The work each library model's default parameters come from (a key of
#: :data:`randvib.references.REFERENCES`), or None for textbook-typical values.
MODEL_SOURCES = {"quarter_car": "xia2015", "half_car": None, "full_car": "elevendof",
                 "passenger_car": "ikenaga2000", "walking_beam": "sun2013",
                 "tandem_truck": "kim1997"}

_CORNER = {"f": "front", "r": "rear"}

#: Parameter name -> (unit, meaning) where the name alone does not say it.
_EXPLICIT = {
    "ms": ("kg", "sprung (body) mass"), "mu": ("kg", "unsprung (wheel) mass"),
    "Ix": ("kg m^2", "body roll inertia"), "Iy": ("kg m^2", "body pitch inertia"),
    "ks": ("N/m", "suspension stiffness"), "cs": ("N s/m", "suspension damping"),
    "kt": ("N/m", "tire stiffness"), "ct": ("N s/m", "tire damping"),
    "a": ("m", "CG to front axle"), "b": ("m", "CG to rear axle"),
    "seat": ("m", "seat point (x forward, y left) from the CG"),
    "total_mass": ("kg", "total mass"), "front_share": ("1", "share of the body weight on "
                                                        "the front axle"),
    "m1": ("kg", "axle (unsprung) mass"), "m2": ("kg", "sprung mass"),
    "I": ("kg m^2", "axle roll inertia"), "s": ("m", "effective width between the tires"),
    "a1": ("1", "suspension point: fraction of s from the right tire"),
    "a2": ("1", "suspension point: fraction of s from the left tire"),
    "k1": ("N/m", "right tire stiffness"), "k2": ("N/m", "left tire stiffness"),
    "k3": ("N/m", "suspension stiffness"), "c1": ("N s/m", "right tire damping"),
    "c2": ("N s/m", "left tire damping"), "c3": ("N s/m", "suspension damping"),
}
_PREFIX = {"mu": ("kg", "unsprung mass"), "ks": ("N/m", "suspension stiffness"),
           "cs": ("N s/m", "suspension damping"), "kt": ("N/m", "tire stiffness"),
           "ct": ("N s/m", "tire damping"), "track": ("m", "track width"),
           "damper_track": ("m", "lateral spacing of the dampers"),
           "m_tire": ("kg", "unsprung mass per tire"), "wheelbase": ("m", "wheelbase"),
           "tandem_spread": ("m", "spacing of the tandem axles"),
           "spring_track": ("m", "lateral spacing of the springs"),
           "body_pitch_gyration": ("m", "body pitch radius of gyration"),
           "body_roll_gyration": ("m", "body roll radius of gyration"),
           "axle_roll_gyration": ("m", "axle roll radius of gyration")}
#: Models whose front/rear values are per corner (the others: per axle or per side).
_PER_CORNER = {"full_car", "passenger_car"}


def _unit_and_meaning(model: str, name: str) -> tuple[str, str]:
    if name in _EXPLICIT:
        return _EXPLICIT[name]
    for prefix, (unit, meaning) in sorted(_PREFIX.items(), key=lambda kv: -len(kv[0])):
        if name.startswith(prefix):
            rest = name[len(prefix):].lstrip("_")
            where = {"f": "front", "r": "rear", "front": "front", "rear": "rear"}.get(rest)
            if where and prefix in ("mu", "ks", "cs", "kt", "ct"):
                per = "per corner" if model in _PER_CORNER else "per axle"
                if model == "tandem_truck":
                    per = "per side" if prefix in ("ks", "cs") else "per tire"
                return unit, f"{where} {meaning}, {per}"
            return unit, f"{meaning} ({where})" if where else meaning
    return "", "model parameter"


def _value(value) -> str:
    if value is None:
        return "–"
    if isinstance(value, tuple | list):
        return "(" + ", ".join(f"{v:.4g}" for v in value) + ")"
    return f"{value:.6g}" if isinstance(value, float) else str(value)


def parameter_rows(model: str, parameters: dict, custom: dict | None = None) -> list[dict]:
    """The vehicle parameter table: one dict per parameter with ``name``, ``value`` (text),
    ``unit`` and ``meaning``; a custom vehicle (``custom``: the spec's vehicle table) lists
    its bodies, springs and tires.

    Examples
    --------
    >>> rows = parameter_rows("passenger_car", {"ksf": 19960.0, "Iy": 2460.0})
    >>> [(r["name"], r["unit"], r["meaning"]) for r in rows]  # doctest: +NORMALIZE_WHITESPACE
    [('ksf', 'N/m', 'front suspension stiffness, per corner'),
     ('Iy', 'kg m^2', 'body pitch inertia')]
    """
    if model == "custom" and custom is not None:
        return _custom_rows(custom)
    rows = []
    for name, value in parameters.items():
        unit, meaning = _unit_and_meaning(model, name)
        rows.append({"name": name, "value": _value(value), "unit": unit, "meaning": meaning})
    return rows


def _custom_rows(table: dict) -> list[dict]:
    rows = []
    units = {"mass": "kg", "pitch_inertia": "kg m^2", "roll_inertia": "kg m^2", "x": "m",
             "y": "m", "k": "N/m", "c": "N s/m"}
    for part in ("bodies", "springs", "tires"):
        for e in table.get(part, []):
            tag = e.get("name", e.get("wheel"))
            kind = "body" if part == "bodies" else part[:-1]
            for key, value in e.items():
                if key in units:
                    rows.append({"name": f"{part}.{tag}.{key}", "value": _value(value),
                                 "unit": units[key],
                                 "meaning": f"{kind} {tag}: {key.replace('_', ' ')}"})
    return rows


def source_text(model: str) -> str:
    """The full citation of a library model's parameter source (or what they are)."""
    if model == "custom":
        return "a custom vehicle assembled from the spec's [vehicle] tables"
    key = MODEL_SOURCES.get(model)
    return cite(key) if key else "textbook-typical values (not from a paper)"


def _coordinate_words(dof: str) -> tuple[str, str]:
    """(part, motion) of a coordinate name: ``"wheel.FL.z"`` -> ("wheel FL", "hop")."""
    part, _, coord = dof.rpartition(".")
    words = part.replace(".", " ")
    if coord == "z":
        return words, "hop" if part.startswith("wheel") else "heave"
    return words, coord


def _axle_name(x: float, xs: list[float]) -> str:
    if len(set(xs)) > 1 and x >= max(xs) - 1e-9:
        return "front axle"
    if len(set(xs)) > 1 and x <= min(xs) + 1e-9:
        return "rear axle"
    return f"axle at x = {x:.3g} m"


def _describe_one(vehicle, shape, share) -> str:
    sig = [i for i in np.argsort(-share) if share[i] >= 0.2]
    dofs = [vehicle.dofs[i] for i in sig]
    wheel_x = {w.name: w.x for w in vehicle.wheels}
    tags = [d.split(".")[1] for d in dofs if d.startswith("wheel.") and d.endswith(".z")]
    if len(tags) >= 2 and len(tags) == len(dofs) and all(t in wheel_x for t in tags):
        xs = {round(wheel_x[t], 6) for t in tags}
        phase = np.real(shape[sig] / shape[sig[0]])
        kind = "in-phase (axle bounce)" if np.all(phase > 0) else "anti-phase (axle tramp)"
        if len(xs) == 1:
            return f"{_axle_name(xs.pop(), [w.x for w in vehicle.wheels])} wheel hop, {kind}"
        return f"wheel hop {' + '.join(tags)}, {kind.split(' (')[0]}"
    part, motion = _coordinate_words(dofs[0])
    if len(dofs) == 1:
        return f"{part} {motion}"
    others = []
    for d in dofs[1:]:
        p2, m2 = _coordinate_words(d)
        others.append(m2 if p2 == part else f"{p2} {m2}")
    return f"{part} {motion} with {' and '.join(others)}"


def describe_modes(vehicle) -> list[str]:
    """A distinct readable name for every mode of ``vehicle`` (in the order of
    ``vehicle.modes()``): the coordinates holding at least 20 % of the modal kinetic energy
    name it, and the wheel hops of one axle are told apart as in-phase (bounce) and
    anti-phase (tramp); names that still coincide get the mode number.

    Examples
    --------
    >>> import randvib as rv
    >>> for name in describe_modes(rv.vehicles.passenger_car()):
    ...     print(name)
    body heave with pitch
    body pitch with heave
    body roll
    front axle wheel hop, anti-phase (axle tramp)
    front axle wheel hop, in-phase (axle bounce)
    rear axle wheel hop, in-phase (axle bounce)
    rear axle wheel hop, anti-phase (axle tramp)
    """
    modes = vehicle.modes()
    shapes = np.asarray(modes.shapes)
    energy = np.abs(shapes) ** 2 * np.diag(vehicle.M)[:, None]
    share = energy / energy.sum(axis=0, keepdims=True)
    names = [_describe_one(vehicle, shapes[:, k], share[:, k]) for k in range(shapes.shape[1])]
    counts = {n: names.count(n) for n in names}
    return [f"{n} (mode {k + 1})" if counts[n] > 1 else n for k, n in enumerate(names)]
