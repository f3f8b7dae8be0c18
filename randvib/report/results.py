"""``results.json``: the report's numbers as plain JSON, with the units of every index."""

from __future__ import annotations

import numpy as np

from .._version import __version__
from ..indices import REGISTRY
from .vehicle_info import MODEL_SOURCES, parameter_rows, source_text

__all__ = ["jsonable", "results_dict"]


def jsonable(obj):
    """Plain JSON values; a non-finite number (an index that is infinite in theory) becomes
    null, and ``results["infinite"]`` says why."""
    if isinstance(obj, dict):
        return {str(k): jsonable(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return jsonable(obj.tolist())
    if isinstance(obj, np.generic):
        obj = obj.item()
    if isinstance(obj, float) and not np.isfinite(obj):
        return None
    return obj


def results_dict(report) -> dict:
    """The results of a :class:`~randvib.report.Report` (see the module docstring)."""
    spec, v = report.spec, report.spec.vehicle
    model = spec.vehicle_model
    return {
        "randvib_version": __version__,
        "title": spec.title,
        "spec": spec.raw,
        "vehicle": {"name": v.name, "model": model, "description": v.description,
                    "source": source_text(model), "source_key": MODEL_SOURCES.get(model),
                    "dofs": list(v.dofs), "parameters": v.parameters,
                    "parameter_table": parameter_rows(model, v.parameters,
                                                      spec.data.vehicle),
                    "static_loads": v.static_loads, "modes": report.modes},
        "index_units": {name: {"unit": e.unit, "description": e.description}
                        for name, e in REGISTRY.items()},
        "thresholds": report.cases[0].validity.thresholds if report.cases else {},
        "exposure_h": spec.exposure_h,
        "cases": [c.to_dict() for c in report.cases],
        "flagged": [{"road": c.road, "speed_kmh": c.speed_kmh, "flags": list(c.validity.flags)}
                    for c in report.flagged],
        "measured_roads": [m.to_dict() for m in report.measured],
        "crosscheck": report.crosscheck,
        "pavement": report.pavement,
        "fatigue": report.fatigue,
        "warnings": report.warnings,
        "infinite": [{"road": c.road, "speed": c.speed, "output": label, "reason": d.reason}
                     for c in report.cases
                     for label, d in c.analysis.spectrum.divergences.items()],
    }
