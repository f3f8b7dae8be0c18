"""SemiActive (randvib.active.clipped): rv.analyze(..., linearize="statistical") on a
clipped loop is semi_active's fixed point (the same numbers to 1e-12), refuses to run
linear, and raises the linearization's failure when no fixed point is found."""

import pytest

import randvib as rv
from randvib.active import SemiActive, semi_active
from randvib.nonlinear import LinearizationDidNotConverge

BAND = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)


@pytest.mark.parametrize("model", ["quarter_car", "full_car"])
def test_analyze_runs_the_semi_active_linearization(model):
    loop = rv.active.skyhook(getattr(rv.vehicles, model)(), 6000.0)
    res = rv.analyze(SemiActive(loop), BAND, 20.0, linearize="statistical")
    direct = semi_active(loop, BAND, 20.0)
    for s in ("body.accel", "stroke.FL" if model == "full_car" else "stroke.W"):
        assert res.rms(s) == pytest.approx(direct.analysis.rms(s), rel=1e-12)
    assert res.linearization.converged and res.iterations == len(direct.history) - 1
    ri = rv.ride_indices(res)
    assert ri.body_accel_rms == pytest.approx(res.rms("body.accel"), rel=1e-12)


def test_outputs_restrict_the_result():
    loop = rv.active.skyhook(rv.vehicles.quarter_car(), 6000.0)
    res = rv.analyze(SemiActive(loop), BAND, 20.0, linearize="statistical",
                     outputs=["body.accel", "actuator.W.force"])
    assert res.outputs == ("body.accel", "actuator.W.force")


def test_needs_linearize_and_a_loop():
    sa = SemiActive(rv.active.skyhook(rv.vehicles.quarter_car(), 6000.0))
    with pytest.raises(ValueError, match="has nonlinear elements; pass linearize"):
        rv.analyze(sa, BAND, 20.0)
    with pytest.raises(TypeError, match="loop: must be a ClosedLoop, got VehicleModel"):
        SemiActive(rv.vehicles.quarter_car())


def test_no_fixed_point_raises():
    sa = SemiActive(rv.active.skyhook(rv.vehicles.quarter_car(), 6000.0))
    with pytest.raises(LinearizationDidNotConverge, match="max_iter=2") as info:
        rv.analyze(sa, BAND, 20.0, linearize="statistical", max_iter=2)
    assert info.value.history.shape == (3, 2)
