"""Time-domain path: Newmark-beta integration, vehicle simulation and the cross-check."""

from .coupled import (
    Crossing,
    FoundationBeam,
    MovingForce,
    SimplySupportedBeam,
    cross,
    dif_statistics,
    moving_force,
)
from .newmark import NewmarkResult, newmark, newmark_recurrence
from .simulate import CrossCheck, Simulation, crosscheck, simulate

__all__ = [
    "CrossCheck",
    "Crossing",
    "FoundationBeam",
    "MovingForce",
    "NewmarkResult",
    "SimplySupportedBeam",
    "Simulation",
    "cross",
    "crosscheck",
    "dif_statistics",
    "moving_force",
    "newmark",
    "newmark_recurrence",
    "simulate",
]
