"""Nonlinear suspension elements: Gaussian-closure statistical linearization (frequency domain)
and Newmark–Newton integration (time domain).

>>> from randvib.nonlinear import AsymmetricDamper, BumpStop, NonlinearVehicle, linearize
"""

from .elements import (
                       AsymmetricDamper,
                       BumpStop,
                       CubicSpring,
                       Equivalent,
                       NonlinearElement,
                       PiecewiseLinearDamper,
                       UnilateralTire,
)
from .integrate import NewtonNewmarkResult, newmark_newton
from .linearization import (
                       LinearizationDidNotConverge,
                       LinearizationStep,
                       LinearizedAnalysis,
                       linearize,
)
from .simulate import NonlinearSimulation, simulate_nonlinear
from .vehicle import Attachment, NonlinearVehicle

__all__ = ["AsymmetricDamper", "Attachment", "BumpStop", "CubicSpring", "Equivalent",
           "LinearizationDidNotConverge", "LinearizationStep", "LinearizedAnalysis",
           "NewtonNewmarkResult", "NonlinearElement", "NonlinearSimulation",
           "NonlinearVehicle", "PiecewiseLinearDamper", "UnilateralTire",
           "linearize", "newmark_newton", "simulate_nonlinear"]
