"""Time-domain path: Newmark-beta integration, vehicle simulation and the cross-check."""

from .newmark import NewmarkResult, newmark, newmark_recurrence
from .simulate import CrossCheck, Simulation, crosscheck, simulate

__all__ = ["CrossCheck", "NewmarkResult", "Simulation", "crosscheck", "newmark",
           "newmark_recurrence", "simulate"]
