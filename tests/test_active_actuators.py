"""Actuators (randvib.active.actuators): rows split from the assembly's stroke outputs (the
full car's corner rows written out here from its geometry), and bad input."""

import numpy as np
import pytest

import randvib as rv
from randvib.active import Actuator


def test_full_car_corner_split():
    car = rv.vehicles.full_car()
    a = Actuator.at_stroke(car, "stroke.RL")
    dofs = car.dofs
    J = car.outputs.Dq[car.outputs.index(["stroke.RL"])[0]]
    lower = np.zeros(len(dofs))
    lower[dofs.index("wheel.RL.z")] = 1.0
    np.testing.assert_array_equal(a.lower, lower)
    np.testing.assert_array_equal(a.row, J)
    # the upper point is the body corner: heave + x pitch + y roll rows, no wheel part
    np.testing.assert_array_equal(a.upper, J + lower)
    assert a.upper[dofs.index("body.z")] == 1.0 and a.name == "RL"


def test_between_rows_and_outputs():
    car = rv.vehicles.quarter_car()
    a = Actuator.between(car, "x", [1.0, 0.0], "wheel.W.disp")
    np.testing.assert_array_equal(a.row, [1.0, -1.0])


@pytest.mark.parametrize("upper, lower, exc, match", [
    ([1.0, 0.0], [1.0, 0.0], ValueError, "no relative displacement"),
    ([1.0, 0.0, 0.0], "wheel.W.disp", ValueError, "upper: expected a row of 2 entries"),
    ("body.vel", "wheel.W.disp", ValueError, "'body.vel' is not a pure displacement"),
    ([1.0, np.nan], [0.0, 1.0], ValueError, "upper: contains NaN"),
    ("body.nothing", [0.0, 1.0], KeyError, "unknown output 'body.nothing'"),
])
def test_bad_points(upper, lower, exc, match):
    with pytest.raises(exc, match=match):
        Actuator.between(rv.vehicles.quarter_car(), "a", upper, lower)


def test_bad_name_and_lower():
    car = rv.vehicles.quarter_car()
    with pytest.raises(ValueError, match="name: must be a non-empty string"):
        Actuator("", np.ones(2), np.zeros(2))
    with pytest.raises(ValueError, match="lower: unknown coordinate 'hub'"):
        Actuator.at_stroke(car, "stroke.W", lower=["hub"])
    with pytest.raises(ValueError, match="lower: give the lower-side coordinates"):
        Actuator.at_stroke(car, "body.disp")
