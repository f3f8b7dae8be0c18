"""Duty cycles: combination rules against closed forms, gradients against differences."""

import numpy as np
import pytest

import randvib as rv
from randvib.duty_cycle import Condition, DutyCycleEvaluator, combine, duty_cycle

B = rv.road.ISO8608("B", n_min=0.011, n_max=2.83)
C = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
INDICES = ["body_accel_rms", "dlc.W", "damage_factor.W", "liftoff_probability.W",
           "static_sag.W", "speed"]


@pytest.fixture(scope="module")
def cycle():
    conditions = [Condition(B, 20.0, 0.6, "B"), Condition(C, 20.0, 0.4, "C")]
    return duty_cycle("quarter_car", conditions, {"cs": [5e3, 15e3, 30e3]}, indices=INDICES,
                      progress=False)


def test_rms_over_iso_classes_closed_form(cycle):
    """ISO 8608: class C has 4x the PSD of class B (2x the RMS), so at one speed the cycle's
    RMS is x_B sqrt(0.6 + 0.4 x 4) (time shares = distance shares at equal speeds)."""
    sb, sc = cycle.studies
    for k in ("body_accel_rms", "dlc.W"):
        np.testing.assert_allclose(sc.column(k), 2 * sb.column(k), rtol=1e-12)
        np.testing.assert_allclose(cycle.combined.column(k), sb.column(k) * np.sqrt(2.2),
                                   rtol=1e-12)
        np.testing.assert_array_equal(cycle.worst.column(k), sc.column(k))


def test_distance_time_and_same_rules(cycle):
    sb, sc = cycle.studies
    np.testing.assert_allclose(cycle.combined.column("damage_factor.W"),
                               0.6 * sb.column("damage_factor.W")
                               + 0.4 * sc.column("damage_factor.W"), rtol=1e-14)
    np.testing.assert_allclose(cycle.combined.column("liftoff_probability.W"),
                               0.6 * sb.column("liftoff_probability.W")
                               + 0.4 * sc.column("liftoff_probability.W"), rtol=1e-14)
    np.testing.assert_array_equal(cycle.combined.column("static_sag.W"),
                                  sb.column("static_sag.W"))
    np.testing.assert_allclose(cycle.combined.column("speed"), 20.0, rtol=1e-15)
    assert cycle.combined.meta["conditions"] == ["B", "C"]
    assert cycle.combined.grid == sb.grid


def test_time_shares_follow_speed():
    """Half the distance at 10 m/s and half at 30 m/s: 3/4 of the time at 10 m/s."""
    d, t = np.array([0.5, 0.5]), np.array([0.75, 0.25])
    assert combine("dlc.W", [[2.0], [4.0]], d, t)[0] == pytest.approx(np.sqrt(0.75 * 4 + 4))
    assert combine("liftoff_probability.W", [[0.1], [0.3]], d, t)[0] == pytest.approx(0.15)
    assert combine("damage_factor.W", [[1.0], [3.0]], d, t)[0] == pytest.approx(2.0)
    ev = DutyCycleEvaluator("quarter_car", [Condition(C, 10.0, 1.0), Condition(C, 30.0, 1.0)],
                            ["dlc.W"], parameters=["cs"])
    np.testing.assert_allclose(ev.time_share, [0.75, 0.25], rtol=1e-15)


def test_evaluator_values_and_gradients(cycle):
    conditions = [Condition(B, 25.0, 0.7), Condition(C, 15.0, 0.3)]
    ev = DutyCycleEvaluator("quarter_car", conditions, INDICES[:-1], parameters=["cs", "ks"])
    x = np.array([12e3, 9e5])
    g = ev.gradients(x)
    for k in INDICES[:-1]:
        fd = []
        for j in range(2):
            h = 1e-4 * x[j]
            up, down = x.copy(), x.copy()
            up[j] += h
            down[j] -= h
            fd.append((ev(up)[k] - ev(down)[k]) / (2 * h))
        np.testing.assert_allclose(g.gradient[k], fd, rtol=1e-5,
                                   atol=1e-5 * np.abs(fd).max())
    one = [e(x) for e in ev.evaluators]
    assert g.values["dlc.W"] == pytest.approx(
        np.sqrt(np.dot(ev.time_share, [o["dlc.W"] ** 2 for o in one])), rel=1e-12)


def test_robust_optimum_over_the_cycle():
    conditions = [Condition(B, 25.0, 0.7), Condition(C, 15.0, 0.3)]
    ev = DutyCycleEvaluator("quarter_car", conditions, ["body_accel_rms", "static_sag.W"],
                            parameters=["ks", "cs"])
    opt = ev.minimize("body_accel_rms", {"ks": 1e6, "cs": 15e3},
                      constraints="static_sag.W <= 0.08",
                      bounds=[(200e3, 3000e3), (5e3, 30e3)])
    assert opt.success and opt.values["static_sag.W"] == pytest.approx(0.08, rel=1e-6)


@pytest.mark.parametrize(("conditions", "match"), [
    ([], "conditions: give at least one condition"),
    ([Condition(B, 20.0, 0.0)], "conditions\\[0\\].share: must be > 0"),
    ([Condition(B, 20.0, 1.0), Condition(B, -1.0, 1.0)], "conditions\\[1\\].speed: must be"),
])
def test_bad_conditions(conditions, match):
    with pytest.raises(ValueError, match=match):
        duty_cycle("quarter_car", conditions, {"cs": [5e3]}, indices=["dlc.W"],
                   progress=False)
