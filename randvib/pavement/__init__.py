"""Pavement models and their response to moving stochastic wheel loads (follow-up frame)."""

from . import damage, layered
from .damage import PassDamage, damage_law, pass_damage
from .layered import Layer, LayeredPavement, StaticResponse, presets, static_response
from .models import BeamOnFoundation, PlateOnFoundation
from .moving import (
    MovingResponse,
    follow_up_frf,
    moving_response,
    track_wheels,
    wavenumber_grid,
)

__all__ = ["BeamOnFoundation", "Layer", "LayeredPavement", "MovingResponse", "PassDamage",
           "PlateOnFoundation", "StaticResponse", "damage", "damage_law", "follow_up_frf",
           "layered", "moving_response", "pass_damage", "presets", "static_response",
           "track_wheels", "wavenumber_grid"]
