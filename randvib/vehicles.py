"""The built-in vehicle models (``rv.vehicles.quarter_car(...)`` and friends)."""

from .timedomain.coupled import moving_force
from .vehicle.library import MODELS, full_car, half_car, quarter_car, tandem_truck, walking_beam

__all__ = ["MODELS", "full_car", "half_car", "moving_force", "quarter_car", "tandem_truck",
           "walking_beam"]
