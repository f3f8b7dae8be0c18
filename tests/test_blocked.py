"""Blocked recurrence (randvib.timedomain.blocked) against the step-by-step recurrence.

The reference steps ``x_{i+1} = A x_i + B1 p_{i+1} + B0 p_i`` in Python; the blocked GEMMs
must agree to rtol 1e-9 for every block length, series length (including those shorter
than a block and with a remainder), initial state, the extra rows, and defective or degenerate
matrices.
"""

import numpy as np
import pytest

import randvib as rv
from randvib.timedomain.blocked import block_plan, run_blocked
from randvib.timedomain.newmark import newmark_recurrence


def _stepped(A, B1, B0, p, x0):
    x = np.empty((p.shape[0], A.shape[0]))
    x[0] = x0
    for i in range(p.shape[0] - 1):
        x[i + 1] = A @ x[i] + B1 @ p[i + 1] + B0 @ p[i]
    return x


@pytest.fixture(scope="module")
def car_recurrence():
    car = rv.vehicles.full_car()
    return car, newmark_recurrence(car.M, car.C, car.K, 1e-3)


@pytest.mark.parametrize("block", [1, 3, 16, 40])
@pytest.mark.parametrize("nt", [1, 2, 15, 17, 1001])
def test_blocked_equals_the_stepped_recurrence(car_recurrence, block, nt):
    car, rec = car_recurrence
    rng = np.random.default_rng(nt + block)
    p = rng.normal(size=(nt, car.n_dof)) * 1e3
    x0 = rng.normal(size=2 * car.n_dof) * 1e-3
    ref = _stepped(rec.A, rec.B1, rec.B0, p, x0)
    Y = run_blocked(block_plan(rec.A, rec.B1, rec.B0, block=block), p, x0)
    np.testing.assert_allclose(Y, ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())


def test_extra_rows(car_recurrence):
    car, rec = car_recurrence
    rng = np.random.default_rng(4)
    p = rng.normal(size=(500, car.n_dof)) * 1e3
    x0 = rng.normal(size=2 * car.n_dof) * 1e-3
    E, F = rng.normal(size=(3, 2 * car.n_dof)), rng.normal(size=(3, car.n_dof))
    ref = _stepped(rec.A, rec.B1, rec.B0, p, x0)
    x, z = run_blocked(block_plan(rec.A, rec.B1, rec.B0), p, x0, (E, F))
    want = ref @ E.T + p @ F.T
    np.testing.assert_allclose(x, ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())
    np.testing.assert_allclose(z, want, rtol=1e-9, atol=1e-9 * np.abs(want).max())


@pytest.mark.parametrize("A", [np.array([[0.9, 1.0], [0.0, 0.9]]),       # a Jordan block
                               np.array([[0.0, 1.0], [-1.0, 0.0]])])     # A^4 = I
def test_defective_and_degenerate_recurrences(A):
    """No eigen-decomposition is used: a defective A and one whose block power is the
    identity (an undamped oscillator at a quarter period per step) are exact."""
    B1, B0 = np.array([[1.0], [0.5]]), np.array([[0.2], [1.0]])
    plan = block_plan(A, B1, B0, block=4)
    p = np.random.default_rng(0).normal(size=(1003, 1))
    ref = _stepped(A, B1, B0, p, np.array([1.0, -1.0]))
    np.testing.assert_allclose(run_blocked(plan, p, np.array([1.0, -1.0])), ref, rtol=1e-9,
                               atol=1e-12)
