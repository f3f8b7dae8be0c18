"""randvib: frequency-domain random-vibration analysis of vehicles on rough roads.

Conventions: SI units; one-sided PSDs per Hz (per cycle/m in space); time dependence
``e^{+i omega t}``; response spectra ``G_y = H G_in H^H``. See the README for a tour.
"""

from . import (
    active,
    fatigue,
    pavement,
    periodic,
    ride,
    road,
    timedomain,
    vehicle,
    vehicles,
    warnings,
)
from ._budget import WorkTooLargeError, memory_limit, set_memory_limit
from ._version import __version__
from .analysis import Analysis, analyze, default_frequency_grid
from .ride import RideIndices, ride_indices
from .spectra import Spectrum
from .sweep import SweepResult, sweep

__all__ = [
    "Analysis",
    "RideIndices",
    "Spectrum",
    "SweepResult",
    "WorkTooLargeError",
    "__version__",
    "active",
    "analyze",
    "default_frequency_grid",
    "fatigue",
    "memory_limit",
    "pavement",
    "periodic",
    "ride",
    "ride_indices",
    "road",
    "set_memory_limit",
    "sweep",
    "timedomain",
    "vehicle",
    "vehicles",
    "warnings",
]
