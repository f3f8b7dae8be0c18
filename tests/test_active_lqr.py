"""LQR design (randvib.active.lqr): the augmented quarter-car model written out by hand here
(states [zr, zs, zu, zs', zu'], road zr' = -a zr + w, a = 2 pi n_c v, tire damping seeing
zr' = -a zr + w); the gain against scipy's Riccati solver and control.lqr; optimality (a
perturbed gain costs more, by Lyapunov equations); the closed-loop body-acceleration RMS
below the passive car's."""

import control
import numpy as np
import pytest
import scipy.linalg as sla

import randvib as rv
from randvib.active import lqr_design, lqr_weights

BAND = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
WEIGHTS = {"body.accel": 1.0, "stroke.W": 1e4, "tire.W.deflection": 1e5}


def hand_model(p, a):
    ms, mu, ks, cs, kt, ct = (p[k] for k in ("ms", "mu", "ks", "cs", "kt", "ct"))
    A = np.array([
        [-a, 0, 0, 0, 0],
        [0, 0, 0, 1, 0],
        [0, 0, 0, 0, 1],
        [0, -ks / ms, ks / ms, -cs / ms, cs / ms],
        [(kt - ct * a) / mu, ks / mu, -(ks + kt) / mu, cs / mu, -(cs + ct) / mu]])
    B = np.array([[0.0], [0], [0], [1 / ms], [-1 / mu]])
    rows = {"body.accel": (A[3], 1 / ms), "stroke.W": (np.array([0, 1, -1, 0, 0.0]), 0.0),
            "tire.W.deflection": (np.array([1, 0, -1, 0, 0.0]), 0.0)}
    return A, B, rows


@pytest.mark.parametrize("ct", [0.0, 2000.0])
@pytest.mark.parametrize("force_weight", [1e-9, 1e-7])
def test_gain_equals_riccati_and_control_lqr(ct, force_weight):
    car = rv.vehicles.quarter_car(ct=ct)
    v, n_c = 20.0, 0.01
    d = lqr_design(car, WEIGHTS, force_weight=force_weight, speed=v, road_cutoff=n_c)
    a = 2 * np.pi * n_c * v
    A, B, rows = hand_model(car.parameters, a)
    Q = sum(w * np.outer(rows[s][0], rows[s][0]) for s, w in WEIGHTS.items())
    N = sum(w * rows[s][0][:, None] * rows[s][1] for s, w in WEIGHTS.items())
    R = np.array([[force_weight + WEIGHTS["body.accel"] / car.parameters["ms"] ** 2]])
    np.testing.assert_allclose(d.A, A, rtol=1e-12, atol=1e-12 * np.abs(A).max())
    np.testing.assert_allclose(d.B, B, rtol=1e-12)
    np.testing.assert_allclose(d.Q, Q, rtol=1e-12, atol=1e-12 * np.abs(Q).max())
    np.testing.assert_allclose(d.N, N, rtol=1e-12, atol=1e-12 * np.abs(N).max())
    np.testing.assert_allclose(d.R, R, rtol=1e-12)
    P = sla.solve_continuous_are(A, B, Q, R, s=N)
    K_ref = np.linalg.solve(R, B.T @ P + N.T)
    np.testing.assert_allclose(d.gain, K_ref, rtol=1e-9)
    K_ctrl, _, _ = control.lqr(A, B, Q, R, N)
    np.testing.assert_allclose(d.gain, K_ctrl, rtol=1e-9)
    assert d.road_pole == pytest.approx(a, rel=1e-15)


def lqr_cost(d, K):
    """E[x^T Q x + 2 x^T N u + u^T R u] under unit white noise on the road filter, from
    the Lyapunov equation of the closed loop x' = (A - B K) x + e_road w."""
    Acl = d.A - d.B @ K
    G = np.zeros((d.A.shape[0], 1))
    G[0, 0] = 1.0
    X = sla.solve_continuous_lyapunov(Acl, -G @ G.T)
    M = d.Q - d.N @ K - K.T @ d.N.T + K.T @ d.R @ K
    return float(np.trace(M @ X))


@pytest.mark.parametrize("scale", [0.97, 1.03])
def test_the_gain_is_optimal(scale):
    car = rv.vehicles.quarter_car()
    d = lqr_design(car, WEIGHTS, force_weight=1e-8, speed=20.0)
    best = lqr_cost(d, d.gain)
    rng = np.random.default_rng(7)
    K = d.gain * (scale + 0.01 * rng.standard_normal(d.gain.shape))
    assert lqr_cost(d, K) > best


@pytest.mark.parametrize("model", ["quarter_car", "full_car"])
def test_lqr_lowers_body_acceleration(model):
    car = getattr(rv.vehicles, model)()
    weights = lqr_weights(car, ride=1.0, stroke=1e4, handling=1e5)
    d = lqr_design(car, weights, force_weight=1e-8, speed=20.0)
    passive = rv.analyze(car, BAND, 20.0)
    active = rv.analyze(d.loop, BAND, 20.0)
    assert active.rms("body.accel") < 0.8 * passive.rms("body.accel")
    forces = [f"actuator.{a.name}.force" for a in d.loop.actuators]
    assert all(0 < active.rms(s) < np.inf for s in forces)
    ri = rv.ride_indices(d.loop, BAND, 20.0)
    assert ri.body_accel_rms == pytest.approx(active.rms("body.accel"), rel=1e-12)


def test_lqr_weights_groups():
    car = rv.vehicles.full_car()
    w = lqr_weights(car, ride=2.0, handling=3.0)
    assert w["body.pitch_accel"] == 2.0 and w["tire.RR.deflection"] == 3.0
    assert not any(k.startswith("stroke.") for k in w)
    with pytest.raises(ValueError, match="stroke: must be >= 0, got -1.0"):
        lqr_weights(car, stroke=-1.0)


@pytest.mark.parametrize("kwargs, match", [
    ({"force_weight": 0.0}, "force_weight: must be > 0, got 0.0"),
    ({"road_cutoff": -0.1}, "road_cutoff: must be > 0, got -0.1"),
    ({"speed": 0.0}, "speed: must be > 0, got 0.0"),
])
def test_bad_design_input(kwargs, match):
    args = {"force_weight": 1e-8, "speed": 20.0, **kwargs}
    with pytest.raises(ValueError, match=match):
        lqr_design(rv.vehicles.quarter_car(), WEIGHTS, **args)


def test_empty_or_unknown_weights():
    car = rv.vehicles.quarter_car()
    with pytest.raises(ValueError, match="weights: at least one"):
        lqr_design(car, {}, force_weight=1e-8, speed=20.0)
    with pytest.raises(KeyError, match="unknown signal 'body.jerk'"):
        lqr_design(car, {"body.jerk": 1.0}, force_weight=1e-8, speed=20.0)
