"""Modal blocked scan (randvib.timedomain.scan) against the step-by-step Newmark recurrence.

The reference is ``newmark(..., method="reference")`` (the recurrence stepped in Python) or
the recurrence stepped here; the scan must agree to rtol 1e-9 relative to the largest value
for vehicle models, both Newmark schemes, non-zero initial states and every series length
around a block and a chunk (tail handling), and must decline (return None, so newmark falls
back) where its precision would not hold. The closed form of the average-acceleration scheme
for undamped free vibration (Chopra, Dynamics of Structures, §5.5: no amplitude decay, phase
``2 arctan(omega dt / 2)`` per step) is the check against something we did not write.
"""

import numpy as np
import pytest

import randvib as rv
from randvib.timedomain import newmark
from randvib.timedomain.compiled import available as compiled_available
from randvib.timedomain.newmark import newmark_recurrence
from randvib.timedomain.scan import GROWTH_MAX, run_scan, run_scan_split, scan_plan

RTOL = 1e-9
DT = 1e-3


def _stepped(A, B1, B0, p, x0):
    x = np.empty((p.shape[0], A.shape[0]))
    x[0] = x0
    for i in range(p.shape[0] - 1):
        x[i + 1] = A @ x[i] + B1 @ p[i + 1] + B0 @ p[i]
    return x


def _road_load(vehicle, steps):
    """Generalised forces [N] of a rough road under the wheels (a random walk), as in the
    Newmark benchmark."""
    rng = np.random.default_rng(0)
    xi = np.cumsum(rng.normal(size=(steps, vehicle.Kf.shape[1])), axis=0) * 1e-5
    xid = np.gradient(xi, DT, axis=0)
    return xi @ vehicle.Kf.T + xid @ vehicle.Cf.T


def _case(name):
    """(M, C, K, scheme, u0, v0) of a named test case."""
    car = rv.vehicles.quarter_car() if name == "quarter_car" else rv.vehicles.full_car()
    n = car.n_dof
    rng = np.random.default_rng(7)
    u0 = rng.normal(size=n) * 1e-2 if name == "initial_state" else None
    v0 = rng.normal(size=n) * 1e-1 if name == "initial_state" else None
    scheme = "linear" if name == "linear_acceleration" else "average"
    return car, scheme, u0, v0


def _agree(got, want, rtol=RTOL):
    np.testing.assert_allclose(got, want, rtol=rtol, atol=rtol * np.abs(want).max())


@pytest.mark.parametrize("case", ["full_car", "quarter_car", "linear_acceleration",
                                  "initial_state"])
@pytest.mark.parametrize("length", ["1", "2", "L-1", "L", "L+1", "chunk-1", "chunk",
                                    "chunk+1", "3 chunks+7"])
@pytest.mark.parametrize("compiled", [False, pytest.param(True, marks=pytest.mark.skipif(
    not compiled_available(), reason="numba is not installed"))])
def test_scan_equals_the_reference_loop(case, length, compiled):
    """The blocked scan in numpy and the compiled recursion alike, at every length that
    meets a block or chunk boundary."""
    car, scheme, u0, v0 = _case(case)
    beta, gamma = {"average": (0.25, 0.5), "linear": (1 / 6, 0.5)}[scheme]
    rec = newmark_recurrence(car.M, car.C, car.K, DT, beta, gamma)
    plan = scan_plan(rec.A, rec.B1, rec.B0)
    assert plan is not None                                      # the scan path is taken
    assert plan.same == (scheme == "average")                    # one load GEMM or two
    L, chunk = plan.block, plan.block * plan.nblk
    steps = {"1": 0, "2": 1, "L-1": L - 1, "L": L, "L+1": L + 1, "chunk-1": chunk - 1,
             "chunk": chunk, "chunk+1": chunk + 1, "3 chunks+7": 3 * chunk + 7}[length]
    p = _road_load(car, steps + 8)[:steps + 1]
    n = car.n_dof
    x0 = np.concatenate([np.zeros(n) if u0 is None else u0, np.zeros(n) if v0 is None else v0])
    extra = (-rec.Minv @ np.hstack([car.K, car.C]), rec.Minv)     # a from equilibrium
    plan_a = scan_plan(rec.A, rec.B1, rec.B0, extra)
    fast = run_scan(plan_a, p, x0, compiled=compiled)
    ref = newmark(car.M, car.C, car.K, p, DT, scheme=scheme, u0=u0, v0=v0,
                  method="reference")
    for name, cols in (("u", slice(0, n)), ("v", slice(n, 2 * n)), ("a", slice(2 * n, None))):
        _agree(fast[:, cols], getattr(ref, name))
    # the same outputs as arrays of their own, by one product each (as newmark takes them)
    split = run_scan_split(plan_a, p, x0, (n, n, n), compiled=compiled)
    for name, got in zip("uva", split, strict=True):
        assert got.shape == (p.shape[0], n) and got.flags.c_contiguous
        _agree(got, getattr(ref, name))
    lean = run_scan(plan, p, x0, compiled=compiled)               # no accelerations
    assert lean.shape == (p.shape[0], 2 * n)
    _agree(lean[:, :n], ref.u)
    _agree(lean[:, n:], ref.v)
    u, v = run_scan_split(plan, p, x0, (1, 2 * n - 1), compiled=compiled)   # uneven groups
    _agree(np.hstack([u, v]), lean)


@pytest.mark.parametrize("case", ["full_car", "linear_acceleration", "initial_state"])
def test_newmark_takes_the_scan_on_long_records(case, monkeypatch):
    """From SCAN_MIN_STEPS steps on, newmark runs the scan (and equals the loop); shorter
    records of small models go by blocks of steps (the scan is not even planned)."""
    import importlib

    nm = importlib.import_module("randvib.timedomain.newmark")   # (the module, not the function)
    car, scheme, u0, v0 = _case(case)
    p = _road_load(car, nm.SCAN_MIN_STEPS + 5)
    planned = []
    real_plan = nm.scan_plan
    monkeypatch.setattr(nm, "scan_plan", lambda *a, **k: planned.append(1) or real_plan(*a, **k))
    fast = newmark(car.M, car.C, car.K, p, DT, scheme=scheme, u0=u0, v0=v0)
    assert planned == [1]
    ref = newmark(car.M, car.C, car.K, p, DT, scheme=scheme, u0=u0, v0=v0,
                  method="reference")
    for name in ("u", "v", "a"):
        _agree(getattr(fast, name), getattr(ref, name))
    lean = newmark(car.M, car.C, car.K, p, DT, scheme=scheme, u0=u0, v0=v0,
                   accelerations=False)                       # the scan without a
    assert planned == [1, 1] and lean.a is None
    for name in ("u", "v"):
        _agree(getattr(lean, name), getattr(ref, name))
    newmark(car.M, car.C, car.K, p[:nm.SCAN_MIN_STEPS - 1], DT, scheme=scheme)
    assert planned == [1, 1]


@pytest.mark.parametrize("chunk", [1, 256, 1000, 5000])
def test_any_chunk_size_and_extra_rows(chunk):
    """Chunks shorter than a block (one block each), not a multiple of it, longer than the
    series; random extra rows ``E x + F p``."""
    car = rv.vehicles.full_car()
    rec = newmark_recurrence(car.M, car.C, car.K, 2e-3)
    rng = np.random.default_rng(chunk)
    p = rng.normal(size=(3001, car.n_dof)) * 1e3
    x0 = rng.normal(size=2 * car.n_dof) * 1e-3
    E, F = rng.normal(size=(3, 2 * car.n_dof)), rng.normal(size=(3, car.n_dof))
    plan = scan_plan(rec.A, rec.B1, rec.B0, (E, F), chunk=chunk)
    out = run_scan(plan, p, x0)
    ref = _stepped(rec.A, rec.B1, rec.B0, p, x0)
    _agree(out[:, :2 * car.n_dof], ref)
    _agree(out[:, 2 * car.n_dof:], ref @ E.T + p @ F.T)


@pytest.mark.parametrize("wdt", [0.05, 0.5, 2.0])
def test_undamped_free_vibration_closed_form(wdt):
    """Average acceleration, undamped: |lam| = 1 and u_i = cos(i 2 arctan(w dt / 2)) exactly
    (Chopra, Dynamics of Structures, §5.5), over 20 000 steps."""
    omega = 2 * np.pi
    dt = wdt / omega
    M, C, K = np.eye(1), np.zeros((1, 1)), np.full((1, 1), omega ** 2)
    rec = newmark_recurrence(M, C, K, dt)
    assert scan_plan(rec.A, rec.B1, rec.B0) is not None
    nt = 20_000
    res = newmark(M, C, K, np.zeros((nt, 1)), dt, u0=[1.0], method="filter")
    i = np.arange(nt)
    np.testing.assert_allclose(res.u[:, 0], np.cos(i * 2 * np.arctan(wdt / 2)), rtol=0,
                               atol=1e-9)
    np.testing.assert_allclose(res.a[:, 0], -omega ** 2 * res.u[:, 0], rtol=0,
                               atol=1e-9 * omega ** 2)


@pytest.mark.parametrize("zeta", [0.01, 0.3, 2.0])
def test_block_length_keeps_the_growth_bounded(zeta):
    """The block is the longest power of two (<= 256) with |lam|^-L <= GROWTH_MAX."""
    omega = 2 * np.pi * 10
    M, C, K = np.eye(1), np.full((1, 1), 2 * zeta * omega), np.full((1, 1), omega ** 2)
    rec = newmark_recurrence(M, C, K, 1e-3)
    smallest = np.abs(np.linalg.eigvals(rec.A)).min()
    plan = scan_plan(rec.A, rec.B1, rec.B0)
    L = plan.block
    assert L in (16, 32, 64, 128, 256)
    assert smallest ** -L <= GROWTH_MAX
    assert L == 256 or smallest ** (-2 * L) > GROWTH_MAX


def _fallback_cases():
    k, m = 1e6, 1.0
    return {
        # heavily damped and stiff: poles near -2/dt, where average acceleration maps
        # s -> lam = (1 + s dt/2) / (1 - s dt/2) ~ 0.08, and |lam|^-16 >> 1e4
        "heavily_damped_stiff": (np.diag([1.0, 2.0]), np.diag([2e3, 1.0]),
                                 np.array([[5e5, -1e3], [-1e3, 1e3]])),
        # two free masses joined by a spring, no damping: an undamped rigid-body mode
        # (lam = 1, defective: u grows linearly; eig splits it to 1 +- 1e-8, |lam| > 1)
        "undamped_rigid_body": (np.eye(2) * m, np.zeros((2, 2)),
                                np.array([[k, -k], [-k, k]])),
    }


@pytest.mark.parametrize("name", ["heavily_damped_stiff", "undamped_rigid_body"])
def test_the_scan_declines_where_precision_would_not_hold(name):
    M, C, K = _fallback_cases()[name]
    rec = newmark_recurrence(M, C, K, DT)
    assert scan_plan(rec.A, rec.B1, rec.B0) is None               # newmark falls back
    p = np.random.default_rng(1).normal(size=(3000, 2)) * 1e3
    u0, v0 = np.array([1e-3, -2e-3]), np.array([0.1, 0.3])
    fast = newmark(M, C, K, p, DT, u0=u0, v0=v0, method="filter")
    ref = newmark(M, C, K, p, DT, u0=u0, v0=v0, method="reference")
    for name_ in ("u", "v", "a"):
        _agree(getattr(fast, name_), getattr(ref, name_))


@pytest.mark.parametrize("A", [np.array([[0.9, 1.0], [0.0, 0.9]]),       # a Jordan block
                               np.array([[1.1, 0.0], [0.0, 0.5]]),       # |lam| > 1: grows
                               np.array([[np.inf, 0.0], [0.0, 0.5]])],   # not finite
                         ids=["defective", "growing", "not_finite"])
def test_unsafe_recurrences_have_no_plan(A):
    assert scan_plan(A, np.eye(2), np.eye(2)) is None


def _repeated_cases():
    k, c = (2 * np.pi * 1.3) ** 2, 0.4
    return {
        # two identical uncoupled oscillators: a double pair, diagonalisable
        "identical_oscillators": (np.eye(2), np.eye(2) * c, np.eye(2) * k),
        # the same undamped: a double pair on the unit circle
        "undamped_double_mode": (np.eye(2), np.zeros((2, 2)), np.eye(2) * k),
        # a damped rigid-body mode: lam = 1 (constant displacement), not defective
        "damped_rigid_body": (np.eye(2), np.array([[c, 0.0], [0.0, c]]),
                              np.array([[k, -k], [-k, k]])),
    }


@pytest.mark.parametrize("name", ["identical_oscillators", "undamped_double_mode",
                                  "damped_rigid_body"])
def test_repeated_eigenvalues_are_exact(name):
    M, C, K = _repeated_cases()[name]
    rec = newmark_recurrence(M, C, K, DT)
    assert scan_plan(rec.A, rec.B1, rec.B0) is not None           # the scan path is taken
    rng = np.random.default_rng(2)
    p = rng.normal(size=(5001, 2))
    u0, v0 = np.array([1e-2, -3e-2]), np.array([0.2, 0.1])
    fast = newmark(M, C, K, p, DT, u0=u0, v0=v0, method="filter")
    ref = newmark(M, C, K, p, DT, u0=u0, v0=v0, method="reference")
    for name_ in ("u", "v", "a"):
        _agree(getattr(fast, name_), getattr(ref, name_))


@pytest.mark.parametrize("freq, dt, zeta", [(0.1, 1e-3, 1.0), (10.0, 1e-3, 1.0),
                                            (1.0, 1e-2, 1.0 - 1e-6), (10.0, 1e-3, 1.0 - 1e-6),
                                            (0.01, 1e-2, 1.0 - 1e-6), (1.0, 1e-3, 1.0 + 1e-4)])
def test_critical_damping_is_exact_or_declined(freq, dt, zeta):
    """Critical damping makes A defective (a double real eigenvalue with one eigenvector);
    near it, nearly so: whichever path newmark takes agrees with the loop to 1e-9."""
    omega = 2 * np.pi * freq
    M, C, K = np.eye(1), np.full((1, 1), 2 * zeta * omega), np.full((1, 1), omega ** 2)
    p = np.random.default_rng(0).normal(size=(20_000, 1))
    fast = newmark(M, C, K, p, dt, u0=[1.0], v0=[0.5], method="filter")
    ref = newmark(M, C, K, p, dt, u0=[1.0], v0=[0.5], method="reference")
    for name in ("u", "v", "a"):
        _agree(getattr(fast, name), getattr(ref, name))


@pytest.mark.parametrize("p, x0, match", [(np.zeros((10, 2)), np.zeros(2), "p: expected"),
                                          (np.zeros(10), np.zeros(2), "p: expected"),
                                          (np.zeros((10, 1)), np.zeros(3), "x0: expected")])
def test_bad_input(p, x0, match):
    rec = newmark_recurrence(np.eye(1), np.zeros((1, 1)), np.eye(1), 0.05)
    with pytest.raises(ValueError, match=match):
        run_scan(scan_plan(rec.A, rec.B1, rec.B0), p, x0)


@pytest.mark.parametrize("widths", [(), (1,), (1, 2), (0, 2), (-1, 3)])
def test_widths_must_split_the_outputs(widths):
    """The groups' widths are >= 1 and add up to the plan's outputs (2 here)."""
    rec = newmark_recurrence(np.eye(1), np.zeros((1, 1)), np.eye(1), 0.05)
    with pytest.raises(ValueError, match=r"widths: expected column counts >= 1 summing to "
                                         r"the plan's 2 outputs"):
        run_scan_split(scan_plan(rec.A, rec.B1, rec.B0), np.zeros((10, 1)), np.zeros(2),
                       widths)


@pytest.mark.parametrize("row", ["0", "1", "chunk", "chunk+1", "last"])
@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("compiled", [False, pytest.param(True, marks=pytest.mark.skipif(
    not compiled_available(), reason="numba is not installed"))])
def test_a_bad_load_anywhere_is_named(row, bad, compiled):
    """The scan checks the loads chunk by chunk as it reads them (newmark leaves the check
    to it): NaN or inf in any row, at the chunk boundaries too, is a ValueError naming the
    loads and the first bad flat index, from run_scan and from newmark alike."""
    import importlib

    nm = importlib.import_module("randvib.timedomain.newmark")
    car = rv.vehicles.full_car()
    n = car.n_dof
    p = _road_load(car, nm.SCAN_MIN_STEPS + 3000)
    rec = newmark_recurrence(car.M, car.C, car.K, DT)
    plan = scan_plan(rec.A, rec.B1, rec.B0)
    chunk = plan.block * plan.nblk
    i = {"0": 0, "1": 1, "chunk": chunk, "chunk+1": chunk + 1, "last": p.shape[0] - 1}[row]
    p[i, 3] = bad
    flat = i * n + 3
    with pytest.raises(ValueError, match=rf"^p: contains NaN or infinite values \(first at "
                                         rf"flat index {flat}\)"):
        run_scan(plan, p, np.zeros(2 * n), compiled=compiled)
    p[i, 5] = bad                                           # the first of two is named
    with pytest.raises(ValueError, match=rf"^load: contains NaN or infinite values \(first "
                                         rf"at flat index {flat}\)"):
        newmark(car.M, car.C, car.K, p, DT, method="compiled" if compiled else "auto")


def test_no_step_is_an_error():
    rec = newmark_recurrence(np.eye(1), np.zeros((1, 1)), np.eye(1), 0.05)
    with pytest.raises(ValueError, match="p: needs at least one time step"):
        run_scan(scan_plan(rec.A, rec.B1, rec.B0), np.zeros((0, 1)), np.zeros(2))


@pytest.mark.parametrize("shapes, match", [
    (((2, 3), (2, 1), (2, 1), None), "A: expected a square matrix"),
    (((2, 2), (3, 1), (3, 1), None), r"B1: expected shape \(2, n_in\)"),
    (((2, 2), (2, 1), (2, 2), None), "B0: expected the shape of B1"),
    (((2, 2), (2, 1), (2, 1), ((1, 3), (1, 1))), r"extra: E expected shape \(e, 2\)"),
    (((2, 2), (2, 1), (2, 1), ((1, 2), (2, 1))), r"extra: F expected shape \(1, 1\)")])
def test_mismatched_shapes_name_the_matrix(shapes, match):
    a, b1, b0, extra = shapes
    extra = None if extra is None else tuple(np.zeros(s) for s in extra)
    with pytest.raises(ValueError, match=match):
        scan_plan(0.5 * np.eye(*a) if a[0] == a[1] else np.zeros(a), np.zeros(b1),
                  np.zeros(b0), extra)


@pytest.mark.parametrize("vehicle, dt, declined", [("quarter_car", 1e-7, True),
                                                    ("full_car", 1e-5, True),
                                                    ("full_car", 1e-4, False),
                                                    ("quarter_car", 1e-4, False)])
def test_a_step_far_below_the_periods_is_declined(vehicle, dt, declined):
    """lam -> 1 amplifies the modal rounding by 1 / |1 - lam| (reviewer's measurement: the
    quarter car at dt = 1e-7 differed from the loop by 3e-9): the plan declines where
    eps cond(V) / min |1 - lam| > ROUNDING_MAX, and where it is taken each output column
    equals the loop to 1e-9 of its own largest value over 40 000 steps."""
    car = getattr(rv.vehicles, vehicle)()
    rec = newmark_recurrence(car.M, car.C, car.K, dt)
    plan = scan_plan(rec.A, rec.B1, rec.B0)
    assert (plan is None) == declined
    if plan is not None:
        rng = np.random.default_rng(3)
        p = np.cumsum(rng.normal(size=(40_000, car.n_dof)), axis=0)
        got = run_scan(plan, p, np.zeros(2 * car.n_dof))
        ref = _stepped(rec.A, rec.B1, rec.B0, p, np.zeros(2 * car.n_dof))
        err = np.abs(got - ref).max(axis=0) / np.abs(ref).max(axis=0)
        assert err.max() <= 1e-9, err.max()


def test_block_start_matrix_is_bounded_for_large_models():
    """A 100-DOF spring chain with a 16-step block: the chunk's block-start matrix stays
    within 4 MB (it grew as (k, 129, 129) complex, 27 MB, before)."""
    n = 100
    K = 2e5 * (2 * np.eye(n) - np.eye(n, k=1) - np.eye(n, k=-1))
    C = 2e2 * (2 * np.eye(n) - np.eye(n, k=1) - np.eye(n, k=-1))
    rec = newmark_recurrence(np.eye(n), C, K, 5e-3)
    plan = scan_plan(rec.A, rec.B1, rec.B0)
    assert plan is not None and plan.carry.nbytes <= 4e6
    p = np.random.default_rng(0).normal(size=(700, n))
    _agree(run_scan(plan, p, np.zeros(2 * n)), _stepped(rec.A, rec.B1, rec.B0, p, np.zeros(2 * n)))


def test_a_declined_scan_shares_its_eigen_decomposition_with_the_sections(monkeypatch):
    """A 30-DOF heavily damped chain (|lam| down to ~0.1: the scan declines, the modal
    sections run): one eigen-decomposition for both, and the result is the loop's."""
    n = 30
    lap = 2 * np.eye(n) - np.eye(n, k=1) - np.eye(n, k=-1)
    M, C, K = np.eye(n), 2e3 * lap, 1e6 * lap
    rec = newmark_recurrence(M, C, K, 2e-3)
    assert scan_plan(rec.A, rec.B1, rec.B0) is None
    calls = []
    real_eig = np.linalg.eig
    monkeypatch.setattr(np.linalg, "eig", lambda a: calls.append(1) or real_eig(a))
    p = np.random.default_rng(5).normal(size=(400, n))
    fast = newmark(M, C, K, p, 2e-3)
    assert calls == [1]
    ref = newmark(M, C, K, p, 2e-3, method="reference")
    for name in ("u", "v", "a"):
        _agree(getattr(fast, name), getattr(ref, name))
