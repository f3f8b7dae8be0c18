"""randvib: frequency-domain random-vibration analysis of vehicles on rough roads.

Conventions: SI units; one-sided PSDs per Hz (per cycle/m in space); time dependence
``e^{+i omega t}``; response spectra ``G_y = H G_in H^H``. See the README for a tour.

The package imports lazily (PEP 562): ``import randvib`` loads only this file and the
version; each public name (``rv.analyze``, ``rv.road``, ...) imports its module on first use,
so a script that never touches the time domain never imports ``scipy.signal``.
"""

from __future__ import annotations

from ._lazy import install
from ._version import __version__ as __version__

#: Public name -> (module, attribute or None for the module itself).
_LAZY = {
    "active": ("active", None),
    "fatigue": ("fatigue", None),
    "pavement": ("pavement", None),
    "periodic": ("periodic", None),
    "ride": ("ride", None),
    "road": ("road", None),
    "timedomain": ("timedomain", None),
    "vehicle": ("vehicle", None),
    "vehicles": ("vehicles", None),
    "warnings": ("warnings", None),
    "WorkTooLargeError": ("_budget", "WorkTooLargeError"),
    "memory_limit": ("_budget", "memory_limit"),
    "set_memory_limit": ("_budget", "set_memory_limit"),
    "hot_path_threads": ("_threads", "hot_path_threads"),
    "set_hot_path_threads": ("_threads", "set_hot_path_threads"),
    "nonlinear": ("nonlinear", None),
    "Analysis": ("analysis", "Analysis"),
    "Evaluator": ("evaluator", "Evaluator"),
    "analyze": ("analysis", "analyze"),
    "default_frequency_grid": ("analysis", "default_frequency_grid"),
    "default_road_grid": ("analysis", "default_road_grid"),
    "RideIndices": ("ride", "RideIndices"),
    "ride_indices": ("ride", "ride_indices"),
    "Spectrum": ("spectra", "Spectrum"),
    "SweepResult": ("sweep", "SweepResult"),
    "sweep": ("sweep", "sweep"),
}

__all__ = sorted([*_LAZY, "__version__"])


install(__name__, _LAZY, function_over_module=("sweep",))
