"""Pavement models and their response to moving stochastic wheel loads (follow-up frame)."""

from .models import BeamOnFoundation, PlateOnFoundation
from .moving import MovingResponse, follow_up_frf, moving_response, wavenumber_grid

__all__ = ["BeamOnFoundation", "MovingResponse", "PlateOnFoundation", "follow_up_frf",
           "moving_response", "wavenumber_grid"]
