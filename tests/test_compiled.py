"""The Numba-compiled modal recursion (randvib.timedomain.compiled) and the Newmark path that
runs it.

The recursion ``w_{i+1} = lam w_i + r_{i+1}`` is checked against the closed form of a
geometric series; ``newmark(method="compiled")`` against the step-by-step reference loop
(rtol 1e-9 of the largest value, the bar of every fast path) on vehicle models, both Newmark
schemes, an initial state and record lengths around the chunk size; and Numba stays out of
every process that does not run the kernel.
"""

import importlib
import subprocess
import sys

import numpy as np
import pytest

import randvib as rv
from randvib.timedomain import compiled, newmark

RTOL = 1e-9
DT = 1e-3
needs_numba = pytest.mark.skipif(not compiled.available(), reason="numba is not installed")


def _road_load(vehicle, steps):
    """Generalised forces [N] of a rough road under the wheels (a random walk)."""
    rng = np.random.default_rng(0)
    xi = np.cumsum(rng.normal(size=(steps, vehicle.Kf.shape[1])), axis=0) * 1e-5
    xid = np.gradient(xi, DT, axis=0)
    return xi @ vehicle.Kf.T + xid @ vehicle.Cf.T


@needs_numba
@pytest.mark.parametrize("lam", [0.9 + 0.1j, 0.999 * np.exp(0.3j), -0.5 + 0j, 1.0 + 0j])
def test_constant_input_sums_a_geometric_series(lam):
    """From rest, ``w_i = sum_{j<i} lam^j = (1 - lam^i) / (1 - lam)`` (``i`` at lam = 1)."""
    steps = 400
    w = compiled.modal_recursion(np.ones((steps, 1), complex), np.array([lam]),
                                 np.zeros(1, complex))
    i = np.arange(1, steps + 1)
    want = i.astype(complex) if lam == 1 else (1 - lam ** i) / (1 - lam)
    np.testing.assert_allclose(w[:, 0], want, rtol=1e-12, atol=0)


@needs_numba
def test_free_decay_of_several_modes_at_once():
    lam = np.array([0.99 * np.exp(0.05j), 0.5 + 0.5j, 0.2 + 0j])
    w0 = np.array([1.0 + 2.0j, -1.0j, 3.0 + 0j])
    w = compiled.modal_recursion(np.zeros((60, 3), complex), lam, w0.copy())
    i = np.arange(1, 61)[:, None]
    np.testing.assert_allclose(w, w0 * lam ** i, rtol=1e-12, atol=1e-300)


@needs_numba
def test_consecutive_calls_continue_one_series():
    """The state carries over: two halves equal one call, bit for bit (the same operations
    in the same order), in place and into a strided output alike."""
    rng = np.random.default_rng(4)
    r = rng.normal(size=(1000, 5)) + 1j * rng.normal(size=(1000, 5))
    lam = 0.98 * np.exp(1j * rng.uniform(-1, 1, 5))
    whole = compiled.modal_recursion(r, lam, np.zeros(5, complex))
    state = np.zeros(5, complex)
    wide = np.zeros((1000, 8), complex)                     # rows of stride 8
    compiled.modal_recursion(r[:377], lam, state, out=wide[:377, :5])
    second = r[377:].copy()
    compiled.modal_recursion(second, lam, state, out=second)  # in place
    assert np.array_equal(wide[:377, :5], whole[:377])
    assert np.array_equal(second, whole[377:])
    assert np.array_equal(state, whole[-1])


@pytest.mark.parametrize("args, match", [
    ((np.ones((4, 2)), np.ones(2, complex), np.zeros(2, complex)), "r: expected a complex128"),
    ((np.ones((4, 2), complex), np.ones(3, complex), np.zeros(2, complex)),
     r"lam: expected shape \(2,\)"),
    ((np.ones((4, 2), complex), np.ones(2, complex), np.zeros(1, complex)),
     r"state: expected shape \(2,\)"),
    ((np.ones(4, complex), np.ones(4, complex), np.zeros(4, complex)),
     r"r: expected shape \(steps, k\)"),
    ((np.ones((4, 2), complex), [1.0, 1.0], np.zeros(2, complex)), "lam: expected a complex128"),
])
def test_bad_input_is_named(args, match):
    with pytest.raises(ValueError, match=match):
        compiled.modal_recursion(*args)


@needs_numba
def test_a_wrong_out_is_named():
    with pytest.raises(ValueError, match=r"out: expected a complex array of shape \(4, 2\)"):
        compiled.modal_recursion(np.ones((4, 2), complex), np.ones(2, complex),
                                 np.zeros(2, complex), out=np.empty((4, 2)))


@pytest.mark.parametrize("case", ["full_car", "quarter_car", "linear_acceleration",
                                  "initial_state"])
@pytest.mark.parametrize("steps", [20_000, 20_481, 45_001])
@pytest.mark.parametrize("accelerations", [True, False])
@needs_numba
def test_newmark_compiled_equals_the_reference_loop(case, steps, accelerations):
    """At and past the scan's threshold (2e4 steps) and chunk boundaries (2048 steps)."""
    car = rv.vehicles.quarter_car() if case == "quarter_car" else rv.vehicles.full_car()
    scheme = "linear" if case == "linear_acceleration" else "average"
    rng = np.random.default_rng(7)
    u0 = rng.normal(size=car.n_dof) * 1e-2 if case == "initial_state" else None
    v0 = rng.normal(size=car.n_dof) * 1e-1 if case == "initial_state" else None
    p = _road_load(car, steps)
    kw = dict(scheme=scheme, u0=u0, v0=v0, accelerations=accelerations)
    fast = newmark(car.M, car.C, car.K, p, DT, method="compiled", **kw)
    ref = newmark(car.M, car.C, car.K, p, DT, method="reference", **kw)
    for name in ("u", "v") + (("a",) if accelerations else ()):
        want = getattr(ref, name)
        np.testing.assert_allclose(getattr(fast, name), want, rtol=RTOL,
                                   atol=RTOL * np.abs(want).max())
    assert (fast.a is None) == (not accelerations)


@needs_numba
@pytest.mark.parametrize("method, runs_kernel", [("auto", False), ("compiled", True),
                                                 ("filter", False)])
@pytest.mark.parametrize("scheme, kernel_name", [("average", "pair_recursion_kernel"),
                                                 ("linear", "recursion_kernel")])
def test_only_the_compiled_method_runs_the_kernel(method, runs_kernel, scheme, kernel_name,
                                                  monkeypatch):
    """The kernel is opt-in (Numba's start-up costs ~1 s a process): Numba installed or
    not, ``auto`` and ``filter`` keep to numpy. Average acceleration (``B1 == B0``) runs
    the kernel of load-row pairs, linear acceleration the plain recursion."""
    scan = importlib.import_module("randvib.timedomain.scan")
    calls = []
    for name in ("recursion_kernel", "pair_recursion_kernel"):
        kernel = getattr(compiled, name)()
        monkeypatch.setattr(scan, name, lambda k=kernel, n=name: (
            lambda *a: calls.append(n) or k(*a)))
    car = rv.vehicles.full_car()
    newmark(car.M, car.C, car.K, _road_load(car, 20_000), DT, method=method, scheme=scheme)
    assert set(calls) == ({kernel_name} if runs_kernel else set())


@needs_numba
@pytest.mark.parametrize("in_place", [False, True])
def test_pair_kernel_equals_the_recurrence_of_summed_rows(in_place):
    """``w_{i+1} = lam w_i + q_i + q_{i+1}`` against the recurrence stepped in numpy, over
    two consecutive calls (the state carries over), written over ``q`` or apart; the rows
    passed beside are copied unchanged."""
    rng = np.random.default_rng(11)
    q = rng.normal(size=(301, 4)) + 1j * rng.normal(size=(301, 4))
    lam = np.array([0.99 * np.exp(0.05j), 0.5 + 0.5j, -0.3 + 0j, 1.0 + 0j])
    w0 = rng.normal(size=4) + 1j * rng.normal(size=4)
    want = np.empty((300, 4), complex)
    w = w0.copy()
    for i in range(300):
        w = lam * w + q[i] + q[i + 1]
        want[i] = w
    kernel, state, q_in = compiled.pair_recursion_kernel(), w0.copy(), q.copy()
    got = q_in[:300] if in_place else np.empty((300, 4), complex)
    rows, beside = rng.normal(size=(300, 3)), np.zeros((300, 5))
    kernel(q_in[:121], got[:120], lam, state, rows[:120], beside[:120, 2:])  # q_0 .. q_120
    kernel(q_in[120:], got[120:], lam, state, rows[120:], beside[120:, 2:])  # q_120 .. q_300
    np.testing.assert_allclose(got, want, rtol=1e-13, atol=1e-13 * np.abs(want).max())
    np.testing.assert_allclose(state, want[-1], rtol=1e-13, atol=0)
    assert (beside[:, 2:] == rows).all() and (beside[:, :2] == 0).all()


def test_without_numba_compiled_is_an_import_error_and_auto_runs(monkeypatch):
    nm = importlib.import_module("randvib.timedomain.newmark")
    monkeypatch.setattr(nm, "compiled_available", lambda: False)
    car = rv.vehicles.full_car()
    p = _road_load(car, 20_000)
    with pytest.raises(ImportError, match=r"method: 'compiled': .*pip install"):
        newmark(car.M, car.C, car.K, p, DT, method="compiled")
    auto = newmark(car.M, car.C, car.K, p, DT)                  # the numpy scan
    ref = newmark(car.M, car.C, car.K, p, DT, method="reference")
    np.testing.assert_allclose(auto.a, ref.a, rtol=RTOL, atol=RTOL * np.abs(ref.a).max())


@pytest.mark.parametrize("name", ["recursion_kernel", "pair_recursion_kernel"])
def test_the_kernel_needs_numba(name, monkeypatch):
    monkeypatch.setattr(compiled, "available", lambda: False)
    getter = getattr(compiled, name)
    getter.cache_clear()
    try:
        with pytest.raises(ImportError, match=r"needs Numba: pip install \"randvib\[fast\]\""):
            getter()
    finally:
        getter.cache_clear()       # (the next caller compiles afresh)


@pytest.mark.parametrize("code, loads_numba", [
    ("import randvib.timedomain", False),
    ("import numpy as np, randvib as rv\ncar = rv.vehicles.full_car()\n"
     "rv.timedomain.newmark(car.M, car.C, car.K, np.zeros((30000, 7)), 1e-3, "
     "method='filter')", False),
    ("import numpy as np, randvib as rv\ncar = rv.vehicles.full_car()\n"
     "rv.timedomain.newmark(car.M, car.C, car.K, np.zeros((300, 7)), 1e-3)", False),
    ("import numpy as np, randvib as rv\ncar = rv.vehicles.full_car()\n"
     "rv.timedomain.newmark(car.M, car.C, car.K, np.zeros((30000, 7)), 1e-3)", False),
    ("import numpy as np, randvib as rv\ncar = rv.vehicles.full_car()\n"
     "rv.timedomain.newmark(car.M, car.C, car.K, np.zeros((30000, 7)), 1e-3, "
     "method='compiled')", True),
])
def test_numba_is_loaded_only_to_run_the_kernel(code, loads_numba):
    if loads_numba and not compiled.available():
        pytest.skip("numba is not installed")
    out = subprocess.run([sys.executable, "-c", code + "\nimport sys\nprint('numba' in "
                          "sys.modules)"], capture_output=True, text=True, check=True)
    assert out.stdout.split()[-1] == str(loads_numba)


@needs_numba
def test_without_a_writable_cache_the_kernel_compiles_uncached(monkeypatch):
    """A read-only installation without a writable cache directory: Numba finds no cache
    locator ("cannot cache function ... no locator available"); the loop is then compiled
    without a cache and gives the same series."""
    from numba.core import caching

    monkeypatch.setattr(caching.CacheImpl, "_locator_classes", [])
    compiled.recursion_kernel.cache_clear()
    try:
        lam = np.array([0.9 + 0.1j])
        w = compiled.modal_recursion(np.ones((50, 1), complex), lam, np.zeros(1, complex))
    finally:
        compiled.recursion_kernel.cache_clear()       # (the next caller compiles afresh)
    i = np.arange(1, 51)
    np.testing.assert_allclose(w[:, 0], (1 - lam[0] ** i) / (1 - lam[0]), rtol=1e-12, atol=0)


def test_run_scan_compiled_without_numba_names_the_parameter(monkeypatch):
    scan = importlib.import_module("randvib.timedomain.scan")
    monkeypatch.setattr(scan, "available", lambda: False)
    car = rv.vehicles.full_car()
    nm = importlib.import_module("randvib.timedomain.newmark")   # (not the function)
    rec = nm.newmark_recurrence(car.M, car.C, car.K, DT)
    plan = scan.scan_plan(rec.A, rec.B1, rec.B0)
    with pytest.raises(ImportError, match=r"compiled=True: .*pip install \"randvib\[fast\]\""):
        scan.run_scan(plan, np.zeros((100, car.n_dof)), np.zeros(2 * car.n_dof),
                      compiled=True)
