"""Constrained optimum: SLSQP with exact gradients against a fine grid, from two starts."""

import numpy as np
import pytest

import randvib as rv
from randvib.optimize import minimize_index

ROAD = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
SPEED = 80 / 3.6
BASE = dict(seat_k=45e3, seat_c=900.0)                 # a seated passenger car
INDICES = ["weighted_accel_rms", "max.dlc", "max.stroke_rms"]
CONSTRAINTS = ["max.dlc <= 0.25", "max.stroke_rms <= 0.016"]
BOUNDS = [(400.0, 4000.0), (400.0, 4000.0)]


@pytest.fixture(scope="module")
def ev():
    return rv.Evaluator("passenger_car", ROAD, SPEED, INDICES, parameters=["csf", "csr"],
                        base=BASE)


def grid_optimum(ev, lo, hi, n):
    a, b = np.meshgrid(np.linspace(lo[0], hi[0], n), np.linspace(lo[1], hi[1], n),
                       indexing="ij")
    X = np.column_stack([a.ravel(), b.ravel()])
    t = ev.batch(X)
    ok = (t["max.dlc"] <= 0.25) & (t["max.stroke_rms"] <= 0.016)
    k = np.flatnonzero(ok)[np.argmin(t["weighted_accel_rms"][ok])]
    return X[k], t["weighted_accel_rms"][k]


@pytest.fixture(scope="module")
def fine_grid(ev):
    """An 11 x 11 grid over the bounds, zoomed twice (11 x 11 over the best point's
    neighbour cells): final spacing SPACING, 363 designs."""
    x, _ = grid_optimum(ev, [400.0, 400.0], [4000.0, 4000.0], 11)
    cell = 3600.0 / 10
    for _ in range(2):
        x, aw = grid_optimum(ev, x - cell, x + cell, 11)
        cell /= 5
    return x, aw


SPACING = 3600.0 / 10 / 25              # [N s/m]
STARTS = {"stiff": [3500.0, 3500.0], "soft front": [900.0, 2500.0]}


@pytest.fixture(scope="module")
def optima(ev):
    return {k: minimize_index(ev, "weighted_accel_rms", x0, constraints=CONSTRAINTS,
                              bounds=BOUNDS) for k, x0 in STARTS.items()}


@pytest.mark.parametrize("start", list(STARTS))
def test_slsqp_reaches_the_grid_optimum_from_two_starts(fine_grid, optima, start):
    opt = optima[start]
    assert opt.success and opt.feasible
    x_grid, aw_grid = fine_grid
    # both constraints are active (a vertex of the feasible set): the best feasible grid
    # point is within about a spacing per axis of it and no better than SLSQP's optimum;
    # the objective differs by at most |grad| x the distance
    assert opt.values["max.dlc"] == pytest.approx(0.25, rel=1e-6)
    assert opt.values["max.stroke_rms"] == pytest.approx(0.016, rel=1e-6)
    gap = aw_grid - opt.values["weighted_accel_rms"]
    slope = np.abs(opt.gradient["weighted_accel_rms"]).sum()
    assert 0.0 <= gap <= 2 * SPACING * slope
    np.testing.assert_allclose(opt.x, x_grid, atol=3 * SPACING)
    assert opt.evaluations < 40


def test_the_two_starts_agree(optima):
    a, b = optima.values()
    np.testing.assert_allclose(a.x, b.x, rtol=1e-4)


def test_dict_forms_and_a_gradient_free_method():
    """Quarter car: softer springs lower the body acceleration until the sag limit, which
    is active at the optimum: ks = ms g / 0.08 m."""
    ev = rv.Evaluator("quarter_car", ROAD, 20.0, ["body_accel_rms", "static_sag.W"],
                      parameters=["ks", "cs"])
    kw = dict(constraints={"static_sag.W": (None, 0.08)},
              bounds={"ks": (200e3, 3000e3), "cs": (5e3, 30e3)})
    slsqp = ev.minimize("body_accel_rms", {"ks": 1e6, "cs": 15e3}, **kw)
    cobyla = ev.minimize("body_accel_rms", {"ks": 1e6, "cs": 15e3}, method="COBYLA",
                         options={"maxiter": 300}, **kw)
    ks_sag = 4450.0 * 9.80665 / 0.08          # the stroke carries the body's weight
    assert slsqp.design["ks"] == pytest.approx(ks_sag, rel=1e-6)
    assert cobyla.feasible
    assert cobyla.values["body_accel_rms"] == pytest.approx(slsqp.values["body_accel_rms"],
                                                            rel=1e-3)


@pytest.mark.parametrize(("kwargs", "match"), [
    (dict(objective="comfort"), "objective: 'comfort' is not an index of the evaluator"),
    (dict(constraints="dlc.FL <= 0.3"), "constraints: 'dlc.FL' is not an index"),
    (dict(bounds={"zz": (1, 2)}), "bounds: \\['zz'\\] are not parameters"),
    (dict(bounds=[(1.0, 2.0)]), "bounds: expected 2 \\(low, high\\) pairs"),
    (dict(bounds=[(2.0, 1.0), (1.0, 2.0)]), "bounds: 'csf': low 2.0 > high 1.0"),
])
def test_bad_problems(ev, kwargs, match):
    args = dict(objective="weighted_accel_rms")
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        minimize_index(ev, args.pop("objective"), **args)


def test_scipy_problem_plugs_into_minimize():
    """The scaled problem in scipy's own minimize reaches the sag-limited optimum; the
    unscaled one evaluates the same functions."""
    from scipy.optimize import minimize

    from randvib.optimize import scipy_problem

    ev = rv.Evaluator("quarter_car", ROAD, 20.0, ["body_accel_rms", "static_sag.W"],
                      parameters=["ks"])
    res = minimize(x0=[1.0], method="SLSQP", bounds=[(0.2, 3.0)],
                   **scipy_problem(ev, "body_accel_rms", "static_sag.W <= 0.08"))
    assert res.x[0] * 1e6 == pytest.approx(4450.0 * 9.80665 / 0.08, rel=1e-6)
    problem = scipy_problem(ev, "body_accel_rms", scaled=False)
    assert problem["fun"]([1e6]) == ev([1e6])["body_accel_rms"]
    assert problem["jac"]([1e6])[0] == ev.gradient([1e6])["body_accel_rms"][0]
