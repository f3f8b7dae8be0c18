"""Exact gradients of every index type against central finite differences (rtol 1e-5)."""

import numpy as np
import pytest

import randvib as rv

ROAD = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
SPEED = 80 / 3.6
#: seated (off-centre: left-right loads differ), anti-roll bars, isotropic road (roll excited)
BASE = dict(karf=8e3, karr=3e3, seat_k=45e3, seat_c=900.0)
PARAMS = ["ms", "ksf", "ksr", "csf", "csr", "karf", "seat_k", "seat_c", "ktf"]
X = np.array([1400.0, 23e3, 19e3, 1450.0, 1800.0, 9e3, 40e3, 800.0, 180e3])
#: one name of every index type (and the maxima over wheels)
INDICES = ["weighted_accel_rms", "body_accel_rms", "pitch_accel_rms", "roll_accel_rms",
           "seat_accel_rms", "stroke_rms.FL", "max.stroke_rms", "dlc.RL", "max.dlc",
           "tire_force_rms.FR", "liftoff_probability.FL", "damage_factor.RR",
           "static_sag.FL", "max.static_sag", "static_load.RL", "body_frequency.bounce",
           "body_frequency.pitch", "body_frequency.roll", "pitch_bounce_ratio"]


@pytest.fixture(scope="module")
def ev():
    return rv.Evaluator("passenger_car", ROAD, SPEED, INDICES, coherence=rv.road.Isotropic(),
                        parameters=PARAMS, base=BASE)


@pytest.fixture(scope="module")
def central(ev):
    """Central differences, relative step 1e-4 (truncation ~1e-8, round-off ~1e-11)."""
    out = {k: np.empty(len(X)) for k in INDICES}
    for j in range(len(X)):
        h = 1e-4 * X[j]
        up, down = X.copy(), X.copy()
        up[j] += h
        down[j] -= h
        table = ev.batch(np.stack([up, down]))
        for k in INDICES:
            out[k][j] = (table[k][0] - table[k][1]) / (2 * h)
    return out


@pytest.fixture(scope="module")
def exact(ev):
    return ev.gradients(X)


@pytest.mark.parametrize("name", INDICES)
def test_gradient_matches_central_differences(exact, central, name):
    g, fd = exact.gradient[name], central[name]
    scale = np.abs(fd).max()
    assert scale > 0
    # component-wise rtol 1e-5; entries far below the largest are compared at 1e-5 of it
    np.testing.assert_allclose(g, fd, rtol=1e-5, atol=1e-5 * scale)


def test_values_come_with_the_gradient(ev, exact):
    values = ev(X)
    for k in INDICES:
        assert exact.values[k] == pytest.approx(values[k], rel=1e-12)


def test_static_sag_gradient_closed_form():
    """Quarter car: sag = (ms + mu) g / kt + ms g / ks (springs in series carry the weights),
    so d sag / d ks = -ms g / ks² exactly."""
    ev = rv.Evaluator("quarter_car", ROAD, 20.0, ["static_sag.W"], parameters=["ks", "ms"])
    ks, ms = 1000e3, 4450.0
    g = ev.gradient([ks, ms])["static_sag.W"]
    assert g[0] == pytest.approx(-ms * 9.80665 / ks**2, rel=1e-12)
    assert g[1] == pytest.approx(9.80665 / ks, rel=1e-12)


def test_elasticities_are_normalised_gradients(ev, exact):
    e = ev.elasticities(X)
    j = PARAMS.index("csf")
    expected = X[j] * exact.gradient["stroke_rms.FL"][j] / exact.values["stroke_rms.FL"]
    assert e["stroke_rms.FL"]["csf"] == pytest.approx(expected, rel=1e-12)


def test_elasticities_obey_euler_homogeneity():
    """The undamped body frequency is homogeneous of degree 0 in (masses, stiffnesses): its
    elasticities over every mass and stiffness sum to 0 (Euler's theorem), and those of the
    masses sum to -1/2 (f ~ sqrt(k/m))."""
    ev = rv.Evaluator("quarter_car", ROAD, 20.0, ["body_frequency.bounce"],
                      parameters=["ms", "mu", "ks", "kt"])
    e = ev.elasticities([4450.0, 550.0, 1000e3, 3500e3])["body_frequency.bounce"]
    assert sum(e.values()) == pytest.approx(0.0, abs=1e-12)
    assert e["ms"] + e["mu"] == pytest.approx(-0.5, rel=1e-12)


def test_jacobian_rows_follow_indices(ev):
    J = ev.jacobian(X)
    assert J.shape == (len(INDICES), len(PARAMS))
    np.testing.assert_array_equal(J[INDICES.index("max.dlc")], ev.gradient(X)["max.dlc"])


def test_heavy_full_car_gradients_match_central_differences():
    """The same check on the 7-DOF heavy vehicle (eleven-DOF paper's Table A1 defaults):
    every index type, the road isotropic (roll excited), masses, springs and dampers."""
    params = ["ms", "ksf", "csr", "mur"]
    ev = rv.Evaluator("full_car", ROAD, 20.0, INDICES, coherence=rv.road.Isotropic(),
                      parameters=params, base=dict(karf=40e3))
    x = np.array([18e3, 1.3e6, 21e3, 800.0])
    g = ev.gradient(x)
    for j in range(len(x)):
        h = 1e-4 * x[j]
        up, down = x.copy(), x.copy()
        up[j] += h
        down[j] -= h
        t = ev.batch(np.stack([up, down]))
        for k in INDICES:
            fd = (t[k][0] - t[k][1]) / (2 * h)
            scale = max(abs(v) for v in g[k])
            assert g[k][j] == pytest.approx(fd, rel=1e-5, abs=1e-5 * scale), (k, params[j])
