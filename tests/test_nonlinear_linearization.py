"""Statistical linearization of vehicles with nonlinear elements, refereed by closed forms and by
the nonlinear time domain (Newmark-Newton Monte Carlo on the same roads)."""

import numpy as np
import pytest
from scipy import integrate

import randvib as rv
from randvib.nonlinear import (
    AsymmetricDamper,
    BumpStop,
    CubicSpring,
    LinearizationDidNotConverge,
    NonlinearVehicle,
    UnilateralTire,
    linearize,
    newmark_newton,
    simulate_nonlinear,
)
from randvib.vehicle.model import VehicleModel, Wheel

ROAD = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)


@pytest.mark.parametrize("c_comp,c_reb", [(10e3, 30e3), (25e3, 5e3)])
def test_asymmetric_damper_linearizes_to_the_symmetric_car(c_comp, c_reb):
    """Zero-mean Gaussian stroke rates: the linearized quarter car is the symmetric one with
    c = (c_comp + c_reb)/2 (every output, every frequency)."""
    car = rv.vehicles.quarter_car()
    res = rv.analyze(NonlinearVehicle(car, {"stroke.W": AsymmetricDamper(c_comp, c_reb)}),
                     ROAD, 20.0, linearize="statistical")
    sym = rv.analyze(car.replace(cs=0.5 * (c_comp + c_reb)), ROAD, 20.0, f=res.f)
    for label in car.outputs.labels:
        np.testing.assert_allclose(res.psd(label), sym.psd(label), rtol=1e-9, atol=0)
    assert res.gains["stroke.W"].c == pytest.approx(0.5 * (c_comp + c_reb), rel=1e-12)
    # the jacking force moves the mean stroke by -E[F]/ks
    expected = -res.gains["stroke.W"].mean_force / car.parameters["ks"]
    assert res.mean["stroke.W"] == pytest.approx(expected, rel=1e-6)


def duffing(k3, zeta=0.05, f0=1.0):
    """A unit mass on a spring k (natural frequency f0) with damping zeta, forced through
    c_in xi' by the road (a w = 2 road: white force), with a cubic spring on its displacement."""
    k = (2 * np.pi * f0) ** 2
    c = 2 * zeta * np.sqrt(k)
    wheel = Wheel("W", 0.0, 0.0, k=1.0, c=0.0, body="mass", static_load=1.0)
    model = VehicleModel.from_matrices([[1.0]], [[c]], [[k]], [[0.0]], [[100.0]],
                                       wheels=[wheel], dofs=["x"])
    return model, NonlinearVehicle(model, {"x.disp": CubicSpring(k3)}), k, c


@pytest.mark.reference(
    source="Roberts & Spanos (1990) [roberts1990]: Gaussian-closure fixed point of the "
           "Duffing oscillator",
    quantity="statistically linearized displacement variance and equivalent stiffness",
    tolerance="rtol 1e-5")
def test_duffing_variance_solves_the_closed_form_fixed_point():
    """Gaussian closure for x'' + c x' + k x + k3 x³ = w: k_eq = k + 3 k3 s², s² = theta/k_eq
    with theta = G_F / (4 c) (G_F the one-sided force PSD per Hz), so
    s² = (sqrt(k² + 12 k3 theta) - k) / (6 k3) (Roberts & Spanos (1990) [roberts1990])."""
    road = rv.road.ISO8608("C", n_min=1e-7, n_max=50.0)    # white force over 2e-6..1000 Hz
    speed = 20.0
    f = np.geomspace(2e-6, 900.0, 40000)
    model, _, k, c = duffing(0.0)
    G_F = (100.0 * 2 * np.pi * 2.0) ** 2 * float(road(2.0 / speed)) / speed
    theta = G_F / (4 * c)
    lin = rv.analyze(model, road, speed, f=f).spectrum.moment("x.disp", 0)
    assert lin == pytest.approx(theta / k, rel=1e-5)        # the linear limit, same grid
    k3 = 2.0 * k / (theta / k)                               # strongly nonlinear: 3 k3 s0² = 6 k
    res = rv.analyze(duffing(k3)[1], road, speed, f=f, linearize="statistical")
    closed = (np.sqrt(k * k + 12 * k3 * theta) - k) / (6 * k3)
    assert res.spectrum.moment("x.disp", 0) == pytest.approx(closed, rel=1e-5)
    assert res.gains["x.disp"].k == pytest.approx(3 * k3 * closed, rel=1e-5)
    assert res.history[-1].change < 1e-8


@pytest.mark.reference(
    source="Caughey (1963) [caughey1963]: exact stationary (Fokker–Planck) density of the "
           "Duffing oscillator",
    quantity="Newmark–Newton Monte Carlo variance, 32 records",
    tolerance="3.5 standard errors",
    agreement="Gaussian closure 7.2 % low (asserted as its known error)")
def test_duffing_time_domain_reproduces_the_fokker_planck_variance():
    """The exact stationary density of x'' + c x' + U'(x) = w (two-sided S0 per rad/s) is
    p(x) ~ exp(-c U(x) / (pi S0)) (Caughey (1963) [caughey1963]); Newmark-Newton Monte Carlo
    (seed 7, 32 records of 150 s after 20 s, dt = 10 ms) reproduces its variance within 3.5
    standard errors, while the Gaussian closure is 7 % low (its documented error here)."""
    m, k = 1.0, (2 * np.pi) ** 2
    c = 2 * 0.05 * np.sqrt(k * m)
    theta = k * 1.0                   # linear variance theta/k = 1 m²
    k3 = k
    G_F = 4 * c * theta               # one-sided per Hz force level
    U = lambda x: k * x**2 / 2 + k3 * x**4 / 4                               # noqa: E731
    exact = (integrate.quad(lambda x: x * x * np.exp(-U(x) / theta), -np.inf, np.inf)[0]
             / integrate.quad(lambda x: np.exp(-U(x) / theta), -np.inf, np.inf)[0])
    dt, R = 0.01, 32
    nt = int(170.0 / dt) + 1
    load = np.random.default_rng(7).standard_normal((R, nt, 1)) * np.sqrt(G_F / (2 * dt))
    res = newmark_newton([[m]], [[c]], [[k]], load, dt, [[1.0]], [CubicSpring(k3)])
    per_record = np.mean(res.u[:, int(20.0 / dt):, 0] ** 2, axis=1)
    mc, se = per_record.mean(), per_record.std(ddof=1) / np.sqrt(R)
    assert abs(mc - exact) < 3.5 * se
    assert se / exact < 0.025
    gaussian = (np.sqrt(k * k + 12 * k3 * theta) - k) / (6 * k3)
    assert (gaussian - exact) / exact == pytest.approx(-0.072, abs=0.002)


@pytest.fixture(scope="module")
def bump_runs():
    """Quarter car with a linear bump stop (k = 5 MN/m) at 2.5, 1.0 and 0.5 linear stroke RMS,
    linearized and simulated (seed 1, 4 roads of 100 s after 10 s, dt = 4 ms); the same roads
    with the stop never touching give the linear model's Monte Carlo RMS."""
    car = rv.vehicles.quarter_car()
    s0 = rv.analyze(car, ROAD, 20.0).rms("stroke.W")
    kw = dict(duration=100.0, dt=0.004, rng=1, n_realizations=4, warmup=10.0)
    never = NonlinearVehicle(car, {"stroke.W": BumpStop(gap=1.0, k=5e6)})
    mc_linear = np.std(simulate_nonlinear(never, ROAD, 20.0, **kw).histories["stroke.W"])
    out = {}
    for gap in (2.5, 1.0, 0.5):
        nl = NonlinearVehicle(car, {"stroke.W": BumpStop(gap=gap * s0, k=5e6)})
        res = rv.analyze(nl, ROAD, 20.0, linearize="statistical")
        stroke = simulate_nonlinear(nl, ROAD, 20.0, **kw).histories["stroke.W"]
        out[gap] = (res, stroke)
    return s0, mc_linear, out


def test_bump_stop_that_engages_rarely_is_linearized_within_5_percent(bump_runs):
    """Gap 2.5 RMS (engaged 0.6 % of the time): the RMS stroke (about zero, mean included)
    within 5 % of the Monte Carlo, and its change from the linear car within 1 %."""
    s0, mc_linear, out = bump_runs
    res, stroke = out[2.5]
    rms_sl = np.hypot(res.rms("stroke.W"), res.mean["stroke.W"])
    assert rms_sl == pytest.approx(np.sqrt(np.mean(stroke**2)), rel=0.05)
    assert res.rms("stroke.W") / s0 == pytest.approx(np.std(stroke) / mc_linear, rel=0.01)


@pytest.mark.parametrize("gap,mean_ratio,engage_ratio", [(1.0, (1.5, 2.1), (0.65, 0.85)),
                                                          (0.5, (1.2, 1.7), (0.55, 0.75))])
def test_bump_stop_that_engages_often_has_its_documented_error(bump_runs, gap, mean_ratio,
                                                               engage_ratio):
    """Where the stop carries load often (10-25 % of the time) the Gaussian closure still gets
    the stroke's standard deviation within 1.5 % of the Monte Carlo (relative to the same roads
    without the stop), but it overestimates the mean push into extension (by 1.8x at a gap of
    one RMS, 1.4x at half an RMS) and underestimates how often the stop is touched (0.75x,
    0.65x): the stroke is not Gaussian there (measured with these seeds)."""
    s0, mc_linear, out = bump_runs
    res, stroke = out[gap]
    assert res.rms("stroke.W") / s0 == pytest.approx(np.std(stroke) / mc_linear, rel=0.015)
    assert mean_ratio[0] < res.mean["stroke.W"] / np.mean(stroke) < mean_ratio[1]
    engaged_sl = res.gains["stroke.W"].k / 5e6
    engaged_mc = np.mean(-stroke > gap * s0)
    assert engage_ratio[0] < engaged_sl / engaged_mc < engage_ratio[1]


def test_unilateral_tire_that_never_lifts_off_is_the_linear_car():
    """On a smooth road (ISO A: DLC 0.07, lift-off probability Phi(-14) ~ 1e-44) the
    unilateral tire is the linear one."""
    car = rv.vehicles.quarter_car()
    w = car.wheels[0]
    smooth = rv.road.ISO8608("A", n_min=0.011, n_max=2.83)
    nl = NonlinearVehicle(car, {"tire.W.deflection": UnilateralTire(w.k, w.c, w.static_load)})
    res = rv.analyze(nl, smooth, 20.0, linearize="statistical")
    lin = rv.analyze(car, smooth, 20.0, f=res.f)
    assert res.rms("tire.W.rel_load") < 0.08
    for label in ("body.accel", "tire.W.force", "tire.W.rel_load", "stroke.W"):
        np.testing.assert_allclose(res.psd(label), lin.psd(label), rtol=1e-10)


def test_unilateral_tire_softens_on_a_rough_road_and_the_time_domain_agrees_on_contact_loss():
    """ISO E at 30 m/s with a light corner: the tire leaves the road; the linearized contact
    probability equals the share of time the simulated force is above -W (within 2 points)."""
    car = rv.vehicles.quarter_car(ms=400.0, mu=40.0, ks=2e4, cs=1.5e3, kt=2e5, ct=0.0)
    w = car.wheels[0]
    road = rv.road.ISO8608("E", n_min=0.011, n_max=2.83)
    nl = NonlinearVehicle(car, {"tire.W.deflection": UnilateralTire(w.k, 0.0, w.static_load)})
    res = rv.analyze(nl, road, 30.0, linearize="statistical")
    p_contact = res.gains["tire.W.deflection"].k / w.k
    assert 0.5 < p_contact < 0.99
    sim = simulate_nonlinear(nl, road, 30.0, duration=60.0, dt=0.002, rng=3, n_realizations=4,
                             warmup=5.0)
    share = np.mean(sim.histories["tire.W.force"] > -w.static_load + 1e-9)
    assert share == pytest.approx(p_contact, abs=0.02)


def test_nonconvergence_raises_with_the_history():
    """The bump stop at half an RMS needs 16 iterations: cut at 8 the error carries the 8
    steps, whose changes shrink towards the fixed point the full run reaches."""
    car = rv.vehicles.quarter_car()
    s0 = rv.analyze(car, ROAD, 20.0).rms("stroke.W")
    nl = NonlinearVehicle(car, {"stroke.W": BumpStop(gap=0.5 * s0, k=5e6)})
    with pytest.raises(LinearizationDidNotConverge, match="within 8 iterations") as info:
        linearize(nl, ROAD, 20.0, max_iter=8)
    history = info.value.history
    changes = [step.change for step in history[1:]]
    assert len(history) == 8 and all(1e-8 < c < 1.0 for c in changes)
    assert changes[-1] < 1e-2 * changes[0]                   # contracting, just not there
    full = linearize(nl, ROAD, 20.0)
    assert 8 < full.iterations <= 40
    np.testing.assert_allclose(full.history[7].std, history[7].std, rtol=1e-12)


@pytest.mark.parametrize("kwargs,error,match", [
    (dict(), ValueError, "linearize='statistical'"),
    (dict(linearize="equivalent"), ValueError, "linearize"),
])
def test_analyze_asks_for_the_linearization(kwargs, error, match):
    nl = NonlinearVehicle(rv.vehicles.quarter_car(), {"stroke.W": AsymmetricDamper(1e4, 2e4)})
    with pytest.raises(error, match=match):
        rv.analyze(nl, ROAD, 20.0, **kwargs)


def test_options_without_linearization_are_refused():
    with pytest.raises(TypeError, match="tol"):
        rv.analyze(rv.vehicles.quarter_car(), ROAD, 20.0, tol=1e-6)


@pytest.mark.parametrize("elements,linear,error,match", [
    ({"nope": AsymmetricDamper(1, 2)}, None, KeyError, "nope"),
    ({"body.vel": CubicSpring(1.0)}, None, ValueError, "displacement"),
    ({"stroke.W": "damper"}, None, TypeError, "NonlinearElement"),
    ({}, None, ValueError, "at least one"),
])
def test_bad_attachments_are_named(elements, linear, error, match):
    with pytest.raises(error, match=match):
        NonlinearVehicle(rv.vehicles.quarter_car(), elements, linear=linear)


@pytest.mark.parametrize("elements,linear,error,match", [
    ([("stroke.W", AsymmetricDamper(1, 2))], None, TypeError, "mapping"),
    ({"stroke.W": AsymmetricDamper(1, 2)}, {"stroke.W": 5}, TypeError, "a pair"),
    ({"stroke.W": AsymmetricDamper(1, 2)}, {"stroke.W": (np.nan, 1.0)}, ValueError, "finite"),
    ({"stroke.W": AsymmetricDamper(1, 2)}, {"tire.W.deflection": (1.0, 1.0)}, ValueError,
     "carry no element"),
    ({"tire.W.deflection": UnilateralTire(1.75e6, 2000.0, 4000.0)}, None, ValueError,
     "not the wheel's static load"),
    ({"stroke.W": UnilateralTire(1.75e6, 2000.0, 49033.25)}, None, ValueError,
     "tire deflection"),
    ({"tire.W.deflection": BumpStop(0.01, 1e6)}, None, ValueError, "compression_sign=\\+1"),
])
def test_inconsistent_elements_are_named(elements, linear, error, match):
    with pytest.raises(error, match=match):
        NonlinearVehicle(rv.vehicles.quarter_car(), elements, linear=linear)


def test_an_element_on_a_band_unlimited_tire_rate_is_refused():
    """A damped tire on a road without n_max: the deflection's rate variance grows with the
    grid (the c xi' term is white); the closure has no finite statistics to work with."""
    car = rv.vehicles.quarter_car()
    w = car.wheels[0]
    nl = NonlinearVehicle(car, {"tire.W.deflection": UnilateralTire(w.k, w.c, w.static_load)})
    with pytest.raises(ValueError, match="infinite on this road"):
        linearize(nl, rv.road.ISO8608("C", n_min=0.011), 20.0, np.geomspace(0.05, 500, 3000))


@pytest.mark.parametrize("dt,load,match", [(0.0, np.zeros((1, 3, 1)), "dt"),
                                           (-0.1, np.zeros((1, 3, 1)), "dt"),
                                           (0.1, np.full((1, 3, 1), np.nan), "load")])
def test_newmark_newton_names_bad_input(dt, load, match):
    with pytest.raises(ValueError, match=match):
        newmark_newton(np.eye(1), np.zeros((1, 1)), np.eye(1), load, dt, np.ones((1, 1)),
                       [CubicSpring(1.0)])


def test_replacing_an_unknown_coefficient_asks_for_it():
    car = rv.vehicles.full_car()
    with pytest.raises(ValueError, match="linear="):
        NonlinearVehicle(car, {"stroke.FL": AsymmetricDamper(1e3, 3e3)})
    nl = NonlinearVehicle(car, {"stroke.FL": AsymmetricDamper(1e3, 3e3)},
                          linear={"stroke.FL": (0.0, car.parameters["csf"])})
    assert nl.attachments[0].c0 == car.parameters["csf"]


def test_timedomain_simulate_steps_nonlinear_models():
    nl = NonlinearVehicle(rv.vehicles.quarter_car(), {"stroke.W": AsymmetricDamper(1e4, 2e4)})
    sim = rv.timedomain.simulate(nl, ROAD, 20.0, duration=2.0, dt=0.005, rng=2, warmup=1.0)
    direct = simulate_nonlinear(nl, ROAD, 20.0, duration=2.0, dt=0.005, rng=2, warmup=1.0)
    np.testing.assert_array_equal(sim.histories["body.accel"], direct.histories["body.accel"])
    with pytest.raises(ValueError, match="profile"):
        rv.timedomain.simulate(nl, ROAD, 20.0, duration=2.0, scheme="linear")


def test_newmark_newton_with_linear_elements_is_the_linear_newmark():
    """Elements that are linear springs/dampers reproduce randvib's linear Newmark to 1e-10."""
    car = rv.vehicles.quarter_car()
    sim = rv.timedomain.simulate(car, ROAD, 20.0, duration=3.0, dt=0.004, rng=5, warmup=0.0)
    p = car.parameters
    nl = NonlinearVehicle(car, {"stroke.W": AsymmetricDamper(p["cs"], p["cs"])})
    nls = simulate_nonlinear(nl, ROAD, 20.0, duration=3.0, dt=0.004, rng=5, warmup=0.0)
    for label in ("body.accel", "stroke.W", "tire.W.force"):
        ref = sim.histories[label]
        np.testing.assert_allclose(nls.histories[label][0], ref, rtol=0,
                                   atol=1e-9 * np.max(np.abs(ref)))
