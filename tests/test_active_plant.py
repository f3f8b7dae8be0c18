"""The plant (randvib.active.plant): its state space against the vehicle's own
VehicleModel.to_statespace (road part) and its FRF against VehicleModel.frf (road part)
and against the force FRF solved here from M, C, K."""

import numpy as np
import pytest

import randvib as rv
from randvib.active import Plant, default_actuators


@pytest.mark.parametrize("model", ["quarter_car", "full_car"])
def test_road_part_is_the_vehicle(model):
    car = getattr(rv.vehicles, model)()
    plant = Plant(car, default_actuators(car))
    labels = list(car.outputs.labels)
    A, B_r, _, C, D_r, _ = plant.matrices(plant.signals.take(labels))
    ref = car.to_statespace(labels)
    for got, want in ((A, ref.A), (B_r, ref.B), (C, ref.C), (D_r, ref.D)):
        np.testing.assert_allclose(got, want, rtol=1e-13, atol=1e-13 * np.abs(want).max())
    f = np.geomspace(0.1, 50.0, 40)
    G_r = plant.frf(2 * np.pi * f, plant.signals.take(labels))[0]
    H = car.frf(f, labels).H
    np.testing.assert_allclose(G_r, H, rtol=1e-10, atol=1e-12 * np.abs(H).max())
    w = 2 * np.pi * f
    Z = car.K[None] - w[:, None, None] ** 2 * car.M[None] + 1j * w[:, None, None] * car.C[None]
    Hq = np.linalg.solve(Z, np.broadcast_to(plant.J.T, (f.size, *plant.J.T.shape)))
    stroke = [f"stroke.{a.name}" for a in plant.actuators]
    G_s = plant.frf(w, plant.signals.take(stroke))[1]
    np.testing.assert_allclose(G_s, plant.J[None] @ Hq, rtol=1e-12)


def test_state_signals():
    car = rv.vehicles.quarter_car()
    plant = Plant(car, default_actuators(car))
    assert plant.state_labels == ("state.road.W", "state.body.z", "state.wheel.W.z",
                                  "state.body.z.rate", "state.wheel.W.z.rate")
    rows = plant.signals.take(plant.state_labels)
    _, _, _, C, D_r, D_u = plant.matrices(rows)
    np.testing.assert_array_equal(C, np.eye(5))        # the states themselves
    assert not D_r.any() and not D_u.any()


def test_bad_actuators():
    car = rv.vehicles.quarter_car()
    with pytest.raises(ValueError, match="at least one actuator"):
        Plant(car, [])
    a = default_actuators(car)[0]
    with pytest.raises(ValueError, match="names must be unique"):
        Plant(car, [a, a])
    with pytest.raises(ValueError, match="the vehicle has 2 coordinates"):
        Plant(car, default_actuators(rv.vehicles.full_car()))
