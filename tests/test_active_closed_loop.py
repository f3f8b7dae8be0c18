"""The closed loop (randvib.active.closed_loop): its frequency-domain FRF (a linear
fractional transformation of plant and controller FRFs) against python-control's own
interconnection of the vehicle's state space with the controller, on a quarter car and a
full car; the explicit closed-loop state space; algebraic loops against control.feedback;
bad input."""

import control
import numpy as np
import pytest

import randvib as rv
from randvib.active import Actuator, ClosedLoop

F = np.geomspace(0.1, 60.0, 150)
W = 2.0 * np.pi * F


def plant_with_actuators(car, actuators, outputs):
    """The car's own state space (VehicleModel.to_statespace, driven by road velocities)
    with actuator-force inputs added: B_u = [0; 0; M^-1 J^T], D_u = Da M^-1 J^T."""
    base = car.to_statespace(outputs)
    n, N = car.n_dof, len(car.wheels)
    J = np.array([a.upper - a.lower for a in actuators])
    MinvJt = np.linalg.solve(car.M, J.T)
    B_u = np.vstack([np.zeros((N + n, len(actuators))), MinvJt])
    Da = car.outputs.Da[car.outputs.index(outputs)]
    D_u = Da @ MinvJt
    return control.ss(base.A, np.hstack([base.B, B_u]), base.C, np.hstack([base.D, D_u]),
                      inputs=[f"r{j}" for j in range(N)] + [f"u{j}" for j in
                                                           range(len(actuators))],
                      outputs=[f"y{i}" for i in range(len(outputs))], name="plant")


def interconnected_frf(car, actuators, controller, measurements, outputs):
    """FRF from road heights by control.interconnect + control.frequency_response (the
    road-velocity system times i w)."""
    sig = list(outputs) + [m for m in measurements if m not in outputs]
    P = plant_with_actuators(car, actuators, sig)
    k = len(measurements)
    Kc = control.ss(controller) if not isinstance(controller, control.StateSpace) \
        else controller
    Kc = control.ss(Kc.A, Kc.B, Kc.C, Kc.D, inputs=[f"y{sig.index(m)}" for m in measurements],
                    outputs=[f"u{j}" for j in range(len(actuators))], name="ctrl")
    assert Kc.ninputs == k
    N = len(car.wheels)
    cl = control.interconnect([P, Kc], inplist=[f"r{j}" for j in range(N)],
                              outlist=[f"y{i}" for i in range(len(outputs))]
                              + [f"u{j}" for j in range(len(actuators))])
    resp = control.frequency_response(cl, W).complex          # (p, N, nf)
    return np.moveaxis(resp, -1, 0) * (1j * W)[:, None, None]


def quarter_case():
    car = rv.vehicles.quarter_car()
    acts = [Actuator.at_stroke(car, "stroke.W")]
    # a band-limited skyhook: u = -c wc/(s + wc) * body velocity, plus a little groundhook
    ctrl = control.ss([[-30.0]], [[1.0, 0.0]], [[-30.0 * 6000.0]], [[0.0, 800.0]])
    return car, acts, ctrl, ["body.vel", "wheel.W.vel"]


def full_case():
    car = rv.vehicles.full_car()
    acts = [Actuator.at_stroke(car, f"stroke.{c}") for c in ("FL", "FR", "RL", "RR")]
    meas = ["body.vel", "body.pitch_vel", "body.roll_vel"]
    # each corner pushes against the filtered body velocity at its corner
    G = np.array([[a.upper[0], a.upper[1], a.upper[2]] for a in acts])       # corner rows
    wc, c = 40.0, 1500.0
    ctrl = control.ss(-wc * np.eye(3), np.eye(3), -c * wc * G, np.zeros((4, 3)))
    return car, acts, ctrl, meas


@pytest.mark.parametrize("case", [quarter_case, full_case], ids=["quarter", "full"])
def test_frf_equals_python_control_interconnection(case):
    car, acts, ctrl, meas = case()
    loop = ClosedLoop(car, acts, ctrl, meas)
    outputs = list(car.outputs.labels)
    ref = interconnected_frf(car, acts, ctrl, meas, outputs)
    mine = loop.frf(F, outputs + [f"actuator.{a.name}.force" for a in acts]).H
    scale = np.abs(ref).max(axis=(0, 2), keepdims=True)
    np.testing.assert_allclose(mine / scale, ref / scale, rtol=0, atol=1e-9)


@pytest.mark.parametrize("case", [quarter_case, full_case], ids=["quarter", "full"])
def test_statespace_equals_frequency_domain_frf(case):
    car, acts, ctrl, meas = case()
    loop = ClosedLoop(car, acts, ctrl, meas)
    ss = loop.statespace()
    ref = np.moveaxis(control.frequency_response(ss, W).complex, -1, 0) * (1j * W)[:, None,
                                                                                     None]
    mine = loop.frf(F).H
    scale = np.abs(ref).max(axis=(0, 2), keepdims=True)
    np.testing.assert_allclose(mine / scale, ref / scale, rtol=0, atol=1e-9)
    assert ss.noutputs == len(loop.outputs) and ss.ninputs == len(car.wheels)


@pytest.mark.parametrize("gain", [-300.0, 150.0])
def test_algebraic_loop_against_control_feedback(gain):
    """Body-acceleration feedback through a static gain: an algebraic loop (the
    acceleration depends directly on the force), closed by control.feedback."""
    car = rv.vehicles.quarter_car()
    act = Actuator.at_stroke(car, "stroke.W")
    outputs = ["body.accel", "tire.W.force", "stroke.W"]
    loop = ClosedLoop(car, act, gain, ["body.accel"])
    P = plant_with_actuators(car, [act], outputs)              # inputs [r, u], outputs y
    Kbig = np.zeros((2, 3))
    Kbig[1, 0] = gain                                          # u = gain * body.accel
    cl = control.feedback(P, control.ss(np.zeros((0, 0)), np.zeros((0, 3)), np.zeros((2, 0)), Kbig),
                          sign=+1)
    ref = np.moveaxis(control.frequency_response(cl[:, 0], W).complex, -1, 0) \
        * (1j * W)[:, None, None]
    mine = loop.frf(F, outputs).H
    scale = np.abs(ref).max(axis=(0, 2), keepdims=True)
    np.testing.assert_allclose(mine / scale, ref / scale, rtol=0, atol=1e-9)
    ss = loop.statespace(outputs)
    via_ss = np.moveaxis(control.frequency_response(ss, W).complex, -1, 0) \
        * (1j * W)[:, None, None]
    np.testing.assert_allclose(via_ss / scale, ref / scale, rtol=0, atol=1e-9)


def test_poles_of_a_zero_gain_loop_are_the_vehicle_modes():
    car = rv.vehicles.full_car()
    loop = rv.active.skyhook(car, 0.0)
    modes, m = loop.modes(), car.modes()
    np.testing.assert_allclose(modes.frequency_hz, m.frequency_hz, rtol=1e-9)
    np.testing.assert_allclose(modes.damping_ratio, m.damping_ratio, rtol=1e-9)


def test_vehicle_like_attributes():
    car = rv.vehicles.full_car()
    loop = rv.active.skyhook(car, 1000.0)
    assert loop.wheel_names == car.wheel_names
    assert loop.static_loads == car.static_loads
    assert loop.outputs.labels[-4:] == tuple(f"actuator.{c}.force" for c in
                                             ("FL", "FR", "RL", "RR"))
    assert "actuator.FL.vel" in loop.outputs and len(loop.outputs) == len(car.outputs) + 8
    assert "4 actuator(s)" in repr(loop)


# ---------------------------------------------------------------------- bad input
def test_non_proper_controller_is_refused():
    car = rv.vehicles.quarter_car()
    act = Actuator.at_stroke(car, "stroke.W")
    with pytest.raises(ValueError, match=r"controller: entry \(0, 0\) is not proper"):
        ClosedLoop(car, act, control.tf([1.0, 0.0, 0.0], [1.0, 1.0]), ["body.vel"])


@pytest.mark.parametrize("gain, meas, match", [
    (np.zeros((1, 2)), ["body.vel"], r"must have 1 input\(s\).*got 2 input"),
    (np.zeros((2, 1)), ["body.vel"], r"and 1 output\(s\).*got 1 input\(s\) and 2 output"),
])
def test_wrong_controller_dimensions(gain, meas, match):
    car = rv.vehicles.quarter_car()
    with pytest.raises(ValueError, match=match):
        ClosedLoop(car, Actuator.at_stroke(car, "stroke.W"), gain, meas)


def test_unknown_measurement_and_controller_type():
    car = rv.vehicles.quarter_car()
    act = Actuator.at_stroke(car, "stroke.W")
    with pytest.raises(KeyError, match="unknown signal 'body.jerk'"):
        ClosedLoop(car, act, 1.0, ["body.jerk"])
    with pytest.raises(TypeError, match="controller: must be a control.StateSpace"):
        ClosedLoop(car, act, "skyhook", ["body.vel"])


def test_unstable_closed_loop_is_an_error():
    car = rv.vehicles.quarter_car()        # cs = 2000 N s/m: a negative sky damper beyond it
    with pytest.raises(ValueError, match="closed loop is unstable"):
        rv.active.skyhook(car, -3.0 * car.parameters["cs"] - 20000.0)


def test_ill_posed_algebraic_loop_is_an_error():
    car = rv.vehicles.quarter_car()
    act = Actuator.at_stroke(car, "stroke.W")
    # body.accel = ... + u / ms: the gain ms makes I - D_c D_u = 0
    with pytest.raises(ValueError, match="algebraic loop"):
        ClosedLoop(car, act, car.parameters["ms"], ["body.accel"])
