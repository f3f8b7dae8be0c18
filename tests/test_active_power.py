"""Actuator force and power (randvib.active.power): the absolute moment E|ab| of correlated
normals against numerical integration over the bivariate normal density (scipy); the mean
power of a force law that is a pure damper (u = -c v: correlation -1, E[uv] = -c E[v²]); the
mean power against the cross-spectrum integrated here."""

import numpy as np
import pytest
from scipy import integrate, stats

import randvib as rv
from randvib.active import ClosedLoop, actuator_power, default_actuators, mean_absolute_product
from randvib.warnings import InfiniteVarianceWarning

BAND = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)


@pytest.mark.parametrize("rho", [-0.9, -0.3, 0.0, 0.5, 0.99])
def test_mean_absolute_product_against_quadrature(rho):
    sa, sb = 1.7, 0.4
    dist = stats.multivariate_normal([0.0, 0.0], [[sa ** 2, rho * sa * sb],
                                                  [rho * sa * sb, sb ** 2]])
    L = 9.0
    val, _ = integrate.dblquad(lambda b, a: abs(a * b) * dist.pdf([a, b]),
                                 -L * sa, L * sa, -L * sb, L * sb, epsabs=1e-11,
                                 epsrel=1e-10)
    assert mean_absolute_product(sa, sb, rho) == pytest.approx(val, rel=1e-7)


def test_a_damper_law_dissipates_exactly():
    """u = -c v with v the actuator's own relative velocity: the actuator is a damper."""
    car = rv.vehicles.quarter_car()
    c = 3000.0
    loop = ClosedLoop(car, default_actuators(car), -c, ["actuator.W.vel"])
    res = rv.analyze(loop, BAND, 20.0)
    p = actuator_power(res, "W")
    assert p.correlation == pytest.approx(-1.0, abs=1e-12)
    assert p.mean_power == pytest.approx(-c * p.velocity_rms ** 2, rel=1e-12)
    assert p.mean_absolute_power == pytest.approx(c * p.velocity_rms ** 2, rel=1e-12)
    assert p.force_rms == pytest.approx(c * p.velocity_rms, rel=1e-12)
    # ... and the same as adding c to the passive damper
    stiffer = rv.analyze(car.replace(cs=car.parameters["cs"] + c), BAND, 20.0, res.f)
    assert res.rms("body.accel") == pytest.approx(stiffer.rms("body.accel"), rel=1e-10)


def test_mean_power_is_the_cross_spectrum_integral():
    res = rv.analyze(rv.active.skyhook(rv.vehicles.full_car(), 2500.0), BAND, 15.0)
    p = actuator_power(res, "RL")
    G = res.spectrum.csd("actuator.RL.force", "actuator.RL.vel")
    assert p.mean_power == pytest.approx(np.trapezoid(G.real, res.f), rel=1e-10)
    assert p.force_rms == pytest.approx(res.rms("actuator.RL.force"), rel=1e-12)


def test_infinite_force_variance_gives_infinite_power():
    """Feeding back the tire force (tire damping passes the road velocity) on a road
    without an upper band limit: the force variance is infinite, and so is the power."""
    car = rv.vehicles.quarter_car()
    loop = ClosedLoop(car, default_actuators(car), 0.05, ["tire.W.force"])
    res = rv.analyze(loop, rv.road.ISO8608("C", n_min=0.011), 20.0)
    with pytest.warns(InfiniteVarianceWarning, match="actuator.W.force: infinite variance"):
        p = actuator_power(res, "W")
    assert p.force_rms == np.inf and p.mean_power == np.inf
    assert p.mean_absolute_power == np.inf and np.isnan(p.correlation)


def test_unknown_actuator():
    res = rv.analyze(rv.active.skyhook(rv.vehicles.quarter_car(), 2500.0), BAND, 15.0)
    with pytest.raises(KeyError, match="'actuator.X.force' is not in the analysis"):
        actuator_power(res, "X")
