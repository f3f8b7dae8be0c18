"""Vehicle models: assembly from bodies and elements, the built-in library, and FRFs."""

from .assembly import G_ACCEL, Assembly, RigidBody
from .frf import FRF, check_grid_resolution, coordinate_frf, frf
from .library import (
    MODELS,
    full_car,
    half_car,
    passenger_car,
    quarter_car,
    tandem_truck,
    walking_beam,
)
from .model import Modes, UnstableVehicle, VehicleModel, Wheel

__all__ = [
    "FRF",
    "G_ACCEL",
    "MODELS",
    "Assembly",
    "Modes",
    "RigidBody",
    "UnstableVehicle",
    "VehicleModel",
    "Wheel",
    "check_grid_resolution",
    "coordinate_frf",
    "frf",
    "full_car",
    "half_car",
    "passenger_car",
    "quarter_car",
    "tandem_truck",
    "walking_beam",
]
