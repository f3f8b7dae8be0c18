"""Warning categories raised by randvib (filter them with :mod:`warnings`)."""

from __future__ import annotations

__all__ = [
    "GridResolutionWarning",
    "NumericalStabilityWarning",
    "PhysicsWarning",
    "RandvibWarning",
    "VarianceTruncationWarning",
]


class RandvibWarning(UserWarning):
    """Base class of every warning randvib emits."""


class GridResolutionWarning(RandvibWarning):
    """A frequency (or wavenumber, or time-step) grid does not resolve a resonance."""


class VarianceTruncationWarning(RandvibWarning):
    """A finite frequency grid leaves a meaningful share of a variance outside its range."""


class NumericalStabilityWarning(RandvibWarning):
    """A time step beyond the stability limit of a conditionally stable integration scheme."""


class PhysicsWarning(RandvibWarning):
    """The inputs are valid but the physics is doubtful (near-critical speed, lift-off, ...)."""
