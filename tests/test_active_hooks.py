"""Ideal skyhook and groundhook (randvib.active.hooks) on a quarter car against their closed
forms, derived here by hand from the 2-DOF equations:

    ms zs'' = -ks (zs - zu) - cs (zs' - zu') + u
    mu zu'' =  ks (zs - zu) + cs (zs' - zu') - u + kt (r - zu) + ct (r' - zu')

with u = -c_sky zs' (skyhook, Karnopp, Crosby, Harwood (1974)) or u = +c_gnd zu' (groundhook:
the force on the wheel is -c_gnd zu', its reaction +c_gnd zu' on the body). With e^{i w t}:
a11 Zs + a12 Zu = 0, a21 Zs + a22 Zu = (kt + i w ct) R, solved by Cramer's rule.
"""

import numpy as np
import pytest

import randvib as rv

F = np.geomspace(0.05, 80.0, 400)


def closed_form(p, c_sky=0.0, c_gnd=0.0):
    """(Zs/R, Zu/R) of the quarter car with sky and ground dampers."""
    iw = 2j * np.pi * F
    ms, mu, ks, cs, kt, ct = (p[k] for k in ("ms", "mu", "ks", "cs", "kt", "ct"))
    a11 = ms * iw ** 2 + (cs + c_sky) * iw + ks
    a12 = -(cs * iw + ks) - c_gnd * iw
    a21 = -(cs * iw + ks) - c_sky * iw
    a22 = mu * iw ** 2 + (cs + ct + c_gnd) * iw + ks + kt
    rhs = kt + ct * iw
    det = a11 * a22 - a12 * a21
    return -a12 * rhs / det, a11 * rhs / det


@pytest.mark.parametrize("c_sky", [500.0, 8000.0, 30000.0])
@pytest.mark.parametrize("ct", [0.0, 300.0])
def test_skyhook_against_its_closed_form(c_sky, ct):
    car = rv.vehicles.quarter_car(ct=ct)
    loop = rv.active.skyhook(car, c_sky)
    H = loop.frf(F, ["body.accel", "stroke.W", "actuator.W.force", "wheel.W.disp"])
    Zs, Zu = closed_form(car.parameters, c_sky=c_sky)
    iw = 2j * np.pi * F
    for got, want in ((H("body.accel", "W"), iw ** 2 * Zs), (H("stroke.W", "W"), Zs - Zu),
                      (H("actuator.W.force", "W"), -c_sky * iw * Zs),
                      (H("wheel.W.disp", "W"), Zu)):
        np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-9 * np.abs(want).max())


@pytest.mark.parametrize("c_gnd", [1000.0, 10000.0])
def test_groundhook_against_its_closed_form(c_gnd):
    car = rv.vehicles.quarter_car()
    loop = rv.active.groundhook(car, c_gnd)
    H = loop.frf(F, ["body.disp", "wheel.W.disp", "actuator.W.force"])
    Zs, Zu = closed_form(car.parameters, c_gnd=c_gnd)
    np.testing.assert_allclose(H("body.disp", "W"), Zs, rtol=1e-9)
    np.testing.assert_allclose(H("wheel.W.disp", "W"), Zu, rtol=1e-9)
    np.testing.assert_allclose(H("actuator.W.force", "W"), c_gnd * 2j * np.pi * F * Zu,
                               rtol=1e-9)


def test_zero_sky_damper_is_the_passive_car():
    """Limit case: c_sky = 0 gives the passive car's FRF (VehicleModel.frf)."""
    car = rv.vehicles.full_car()
    labels = list(car.outputs.labels)
    passive = car.frf(F, labels).H
    np.testing.assert_allclose(rv.active.skyhook(car, 0.0).frf(F, labels).H, passive,
                               rtol=1e-12, atol=1e-12 * np.abs(passive).max())


def test_full_car_has_one_actuator_per_corner():
    car = rv.vehicles.full_car()
    loop = rv.active.skyhook(car, [1000.0, 1000.0, 2000.0, 2000.0])
    assert [a.name for a in loop.actuators] == ["FL", "FR", "RL", "RR"]
    np.testing.assert_array_equal(np.diag(loop.controller.D), [-1e3, -1e3, -2e3, -2e3])


def test_gain_count_must_match():
    with pytest.raises(ValueError, match=r"c_sky: expected one value per actuator \(4\)"):
        rv.active.skyhook(rv.vehicles.full_car(), [1.0, 2.0])
    with pytest.raises(ValueError, match="c_ground: contains NaN"):
        rv.active.groundhook(rv.vehicles.quarter_car(), float("nan"))
