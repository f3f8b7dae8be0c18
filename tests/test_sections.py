"""Real modal sections (randvib.timedomain.sections) against the step-by-step recurrence.

The reference is the recurrence ``x_{i+1} = A x_i + B1 p_{i+1} + B0 p_i`` stepped in Python
(the Newmark reference path); the fast path must agree to rtol 1e-9 for complex pairs, real
(overdamped) eigenvalues, non-zero initial states and any block length.
"""

import numpy as np
import pytest

import randvib as rv
from randvib.timedomain.newmark import newmark, newmark_recurrence
from randvib.timedomain.sections import modal_sections, run_sections


def _stepped(A, B1, B0, p, x0):
    x = np.empty((p.shape[0], A.shape[0]))
    x[0] = x0
    for i in range(p.shape[0] - 1):
        x[i + 1] = A @ x[i] + B1 @ p[i + 1] + B0 @ p[i]
    return x


def _overdamped():
    """A 2-DOF chain with one heavily damped coordinate: two real eigenvalue pairs' worth of
    overdamped modes next to an oscillating one."""
    M = np.diag([1.0, 2.0])
    K = np.array([[400.0, -100.0], [-100.0, 100.0]])
    C = np.array([[200.0, -5.0], [-5.0, 5.0]])
    return M, C, K


@pytest.mark.parametrize("system", ["full_car", "overdamped"])
@pytest.mark.parametrize("block", [1, 5, 997, 65536])
def test_sections_equal_the_stepped_recurrence(system, block):
    if system == "full_car":
        car = rv.vehicles.full_car()
        M, C, K = car.M, car.C, car.K
    else:
        M, C, K = _overdamped()
    rec = newmark_recurrence(M, C, K, 2e-3)
    sec = modal_sections(rec.A, rec.B1, rec.B0)
    assert sec is not None
    rng = np.random.default_rng(5)
    n = M.shape[0]
    p = rng.normal(size=(3001, n)) * 1e3
    x0 = rng.normal(size=2 * n) * 1e-3
    ref = _stepped(rec.A, rec.B1, rec.B0, p, x0)
    X = run_sections(sec, p, x0, block=block)
    np.testing.assert_allclose(X.T, ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())


def test_overdamped_system_has_real_sections():
    rec = newmark_recurrence(*_overdamped(), 2e-3)
    sec = modal_sections(rec.A, rec.B1, rec.B0)
    orders = sorted(len(d) - 1 for d in sec.denominators)
    assert 1 in orders and 2 in orders            # real eigenvalues and a complex pair


def test_extra_rows_are_the_accelerations():
    car = rv.vehicles.full_car()
    rng = np.random.default_rng(2)
    p = rng.normal(size=(2000, car.n_dof)) * 1e3
    ref = newmark(car.M, car.C, car.K, p, 1e-3, method="reference")
    fast = newmark(car.M, car.C, car.K, p, 1e-3, method="filter")
    for a, b in ((fast.u, ref.u), (fast.v, ref.v), (fast.a, ref.a)):
        np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-9 * np.abs(b).max())


@pytest.mark.parametrize("method", ["filter", "reference"])
def test_accelerations_only_when_asked(method):
    car = rv.vehicles.quarter_car()
    p = np.random.default_rng(1).normal(size=(500, car.n_dof)) * 1e3
    full = newmark(car.M, car.C, car.K, p, 1e-3, method=method)
    lean = newmark(car.M, car.C, car.K, p, 1e-3, method=method, accelerations=False)
    assert lean.a is None
    np.testing.assert_allclose(lean.u, full.u, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(lean.v, full.v, rtol=1e-12, atol=1e-15)


def test_defective_matrix_has_no_sections():
    """A Jordan block (one eigenvector for a double eigenvalue): no modal sections, the
    caller falls back to the loop."""
    A = np.array([[0.5, 1.0], [0.0, 0.5]])
    assert modal_sections(A, np.eye(2), np.eye(2)) is None
