"""Controllers (randvib.active.controllers): the frequency response of the checked
controller against control.frequency_response, and the refusals (non-proper, discrete
time, wrong counts, non-finite)."""

import control
import numpy as np
import pytest

from randvib.active import as_controller

W = np.geomspace(0.1, 500.0, 60)


@pytest.mark.parametrize("sys", [
    control.tf([3.0, 1.0], [1.0, 4.0, 2.0]),
    control.tf([[[1.0], [2.0, 0.0]]], [[[1.0, 1.0], [1.0, 5.0]]]),     # 1 out, 2 in
    control.ss([[-2.0, 1.0], [0.0, -3.0]], [[1.0], [1.0]], [[1.0, -1.0]], [[0.5]]),
])
def test_frequency_response_equals_python_control(sys):
    c = as_controller(sys, sys.ninputs, sys.noutputs)
    ref = np.moveaxis(np.atleast_3d(control.frequency_response(
        sys, W, squeeze=False).complex), -1, 0)
    np.testing.assert_allclose(c.frequency_response(W), ref, rtol=1e-12, atol=1e-14)


def test_static_gains():
    c = as_controller(-2.5, 1, 1)
    assert c.n_states == 0 and c.frequency_response(W).shape == (W.size, 1, 1)
    np.testing.assert_array_equal(c.frequency_response(W)[:, 0, 0], -2.5)
    assert as_controller(np.ones((2, 3)), 3, 2).D.shape == (2, 3)


@pytest.mark.parametrize("ctrl, match", [
    (control.tf([1.0, 0.0], [1.0]), r"entry \(0, 0\) is not proper"),
    (control.tf([1.0], [1.0, 0.5], 0.01), "must be continuous time"),
    (control.ss([[0.5]], [[1.0]], [[1.0]], [[0.0]], 0.1), "must be continuous time"),
    (np.array([[1.0, np.inf]]), "its D matrix has NaN"),
    (np.ones((1, 3)), r"must have 2 input\(s\)"),
])
def test_refused(ctrl, match):
    with pytest.raises(ValueError, match=match):
        as_controller(ctrl, 2 if np.ndim(ctrl) else 1, 1)


def test_wrong_type():
    with pytest.raises(TypeError, match="controller: must be a control.StateSpace"):
        as_controller(True, 1, 1)
