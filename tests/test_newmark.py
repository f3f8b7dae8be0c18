"""Newmark-beta: closed-form period error, stability limits, exact damped free vibration, the
fast (modal lfilter) path against the reference loop, and the time-varying step against the
recurrence and an independent ODE solution."""

import importlib

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import randvib as rv
from randvib.timedomain import NewmarkConstants, newmark, newmark_varying
from randvib.timedomain.newmark import equilibrium_acceleration
from randvib.warnings import NumericalStabilityWarning


def free_sdof(omega, dt, nt, zeta=0.0, scheme="average", method="auto"):
    m, k = 1.0, omega ** 2
    c = 2 * zeta * omega
    return newmark([[m]], [[c]], [[k]], np.zeros((nt, 1)), dt, u0=[1.0], scheme=scheme,
                   method=method)


@pytest.mark.parametrize("wdt", [0.1, 0.5, 1.0, 2.0])
@pytest.mark.parametrize("method", ["filter", "reference"])
def test_average_acceleration_period_error_closed_form(wdt, method):
    """Undamped free vibration: u_n = cos(n Omega_bar dt) with Omega_bar dt = 2 atan(w dt/2),
    i.e. T_bar/T = w dt / (2 atan(w dt / 2)), and no amplitude decay (Chopra, Dynamics of
    Structures, §5.5: period elongation of the average-acceleration method)."""
    omega = 2 * np.pi
    dt = wdt / omega
    res = free_sdof(omega, dt, 400, method=method)
    n = np.arange(400)
    np.testing.assert_allclose(res.u[:, 0], np.cos(2 * n * np.arctan(wdt / 2)), rtol=0,
                               atol=1e-10)
    ratio = wdt / (2 * np.arctan(wdt / 2))
    assert ratio >= 1.0  # period elongation


@pytest.mark.parametrize("wdt", [10.0, 100.0, 1e4])
def test_average_acceleration_unconditionally_stable(wdt):
    res = free_sdof(1.0, wdt, 20_000)
    energy = res.u[:, 0] ** 2 + res.v[:, 0] ** 2  # k = m = 1
    np.testing.assert_allclose(energy, 1.0, rtol=1e-8)


@pytest.mark.parametrize("ratio, stable", [(0.50, True), (0.54, True), (0.56, False),
                                           (0.70, False)])
def test_linear_acceleration_stability_limit(ratio, stable):
    """Linear acceleration (beta = 1/6) is stable only for dt/T <= sqrt(3)/pi = 0.5513."""
    omega = 2 * np.pi
    if stable:
        res = free_sdof(omega, ratio * 1.0, 3000, scheme="linear", method="reference")
    else:
        with pytest.warns(NumericalStabilityWarning, match="stability limit"), \
                np.errstate(over="ignore", invalid="ignore"):
            res = free_sdof(omega, ratio * 1.0, 3000, scheme="linear", method="reference")
    growth = np.abs(res.u[-200:, 0]).max()
    assert bool(growth < 2.0) == stable
    assert np.sqrt(3) / np.pi == pytest.approx(0.5513, abs=1e-4)


def test_damped_free_vibration_against_exact_solution():
    omega, zeta = 2 * np.pi * 1.5, 0.05
    wd = omega * np.sqrt(1 - zeta ** 2)
    dt = 1e-3
    res = free_sdof(omega, dt, 4000, zeta=zeta)
    t = res.t
    exact = np.exp(-zeta * omega * t) * (np.cos(wd * t) + zeta * omega / wd * np.sin(wd * t))
    # second-order accurate: error ~ (w dt)² / 12 of the phase over the run
    assert np.abs(res.u[:, 0] - exact).max() < 2e-4


@pytest.mark.parametrize("block", [1, 7, 16, 33])
def test_fast_path_equals_reference_loop(block, monkeypatch):
    car = rv.vehicles.full_car()
    rng = np.random.default_rng(3)
    p = rng.normal(size=(5000, car.n_dof)) * 1e3
    u0 = rng.normal(size=car.n_dof) * 1e-3
    v0 = rng.normal(size=car.n_dof) * 1e-2
    nm_mod = importlib.import_module("randvib.timedomain.newmark")

    orig = nm_mod.block_plan
    monkeypatch.setattr(nm_mod, "block_plan",
                        lambda A, B1, B0: orig(A, B1, B0, block=block))
    monkeypatch.setattr(nm_mod, "scan_plan", lambda *args: None)   # the blocked fallback
    fast = newmark(car.M, car.C, car.K, p, 2e-3, u0=u0, v0=v0, method="filter")
    ref = newmark(car.M, car.C, car.K, p, 2e-3, u0=u0, v0=v0, method="reference")
    for name in ("u", "v", "a"):
        a, b = getattr(fast, name), getattr(ref, name)
        np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-9 * np.abs(b).max())


def test_equilibrium_holds_at_every_step():
    car = rv.vehicles.quarter_car()
    p = np.random.default_rng(0).normal(size=(500, 2))
    r = newmark(car.M, car.C, car.K, p, 1e-3)
    resid = r.a @ car.M.T + r.v @ car.C.T + r.u @ car.K.T - p
    assert np.abs(resid).max() < 1e-8 * np.abs(p).max()


@pytest.mark.parametrize("kwargs, match", [
    (dict(dt=0.0), "dt: must be > 0, got 0.0"),
    (dict(dt=-1e-3), "dt: must be > 0"),
    (dict(load=np.full((10, 1), np.nan)), "load: contains NaN"),
    (dict(load=np.zeros((10, 2))), "load: expected shape"),
    (dict(scheme="central"), "scheme"),
    # (a negative mass ran to |u| = 3e13; a singular one raised numpy's LinAlgError)
    (dict(M=[[-1.0]]), r"M: must be positive definite .* smallest eigenvalue -1"),
    (dict(M=np.diag([1.0, 0.0]), C=np.eye(2), K=np.eye(2), load=np.zeros((10, 2))),
     r"M: must be positive definite .* smallest eigenvalue 0"),
])
def test_bad_input(kwargs, match):
    args = dict(M=[[1.0]], C=[[0.1]], K=[[10.0]], load=np.zeros((10, 1)), dt=0.01)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        newmark(args.pop("M"), args.pop("C"), args.pop("K"), args.pop("load"), args.pop("dt"),
                **args)


@pytest.mark.parametrize("path", ["reference", "blocks", "scan", "scan, linear",
                                  "sections", "loop"])
@pytest.mark.parametrize("row", ["first", "last"])
def test_a_bad_load_is_named_on_every_path(path, row, monkeypatch):
    """Every path checks the loads (the scan chunk by chunk as it reads them, the others
    before they start): NaN in the first or last row is a ValueError with its flat index,
    whichever path the record takes."""
    import importlib

    nm = importlib.import_module("randvib.timedomain.newmark")    # (not the function)
    car = rv.vehicles.full_car()
    n = car.n_dof
    long = path.startswith("scan") or path in ("sections", "loop")
    p = np.ones((nm.SCAN_MIN_STEPS + 10 if long else 300, n))
    if path in ("sections", "loop"):                          # the scan declines
        monkeypatch.setattr(nm, "scan_plan", lambda *a, **k: None)
        monkeypatch.setattr(nm, "MAX_DOF", 0)                 # and blocks are not taken
    if path == "loop":
        monkeypatch.setattr(nm, "modal_sections", lambda *a, **k: None)
    taken = []
    for name in ("run_scan_split", "run_blocked", "run_sections", "_loop"):
        real = getattr(nm, name)
        monkeypatch.setattr(nm, name, lambda *a, _r=real, _n=name, **k: taken.append(_n)
                            or _r(*a, **k))
    i = 0 if row == "first" else p.shape[0] - 1
    p[i, 2] = np.nan
    with pytest.raises(ValueError, match=rf"^load: contains NaN or infinite values \(first "
                                         rf"at flat index {i * n + 2}\)"):
        newmark(car.M, car.C, car.K, p, 1e-3, scheme="linear" if "linear" in path
                else "average", method="reference" if path == "reference" else "auto")
    want = {"reference": [], "blocks": [], "scan": ["run_scan_split"],
            "scan, linear": ["run_scan_split"], "sections": [], "loop": []}[path]
    assert taken == want          # the scan reached the row; the others checked up front
    p[i, 2] = 1.0                 # and with the NaN gone, the path is the one named
    newmark(car.M, car.C, car.K, p, 1e-3, scheme="linear" if "linear" in path
            else "average", method="reference" if path == "reference" else "auto")
    assert taken[len(want):] == [{"reference": "_loop", "blocks": "run_blocked",
                                  "scan": "run_scan_split", "scan, linear": "run_scan_split",
                                  "sections": "run_sections", "loop": "_loop"}[path]]


def _run_varying(M, system, nt, dt, u0, v0, scheme="average"):
    """Drive newmark_varying from rest-or-given initial state, a_0 from equilibrium."""
    k = NewmarkConstants.of(dt, scheme)
    n = M.shape[0]
    u, v, a = np.zeros((nt, n)), np.zeros((nt, n)), np.zeros((nt, n))
    u[0], v[0] = u0, v0
    C, K, p = system(0)
    a[0] = equilibrium_acceleration(M, C, K, p, u[0], v[0])
    newmark_varying(M, system, u, v, a, k, 0, nt - 1)
    return u, v, a


@pytest.mark.parametrize("wdt", [0.1, 1.0, 2.0])
def test_time_varying_stepper_period_error_closed_form(wdt):
    """The step form on a constant undamped oscillator: u_n = cos(2 n atan(w dt / 2))."""
    omega = 2 * np.pi
    dt = wdt / omega
    M, C, K = np.eye(1), np.zeros((1, 1)), np.full((1, 1), omega ** 2)
    u, _, _ = _run_varying(M, lambda i: (C, K, np.zeros(1)), 400, dt, [1.0], [0.0])
    n = np.arange(400)
    np.testing.assert_allclose(u[:, 0], np.cos(2 * n * np.arctan(wdt / 2)), rtol=0, atol=1e-10)


@pytest.mark.parametrize("scheme", ["average", "linear"])
def test_step_form_equals_the_recurrence_on_constant_matrices(scheme):
    """Two derivations of one scheme: newmark_varying (Chopra's step) against newmark's
    recurrence, stepped (loop) and modal (filter), for the full car under random loads."""
    car = rv.vehicles.full_car()
    rng = np.random.default_rng(8)
    p = rng.normal(size=(3000, car.n_dof)) * 1e3
    u0, v0 = rng.normal(size=car.n_dof) * 1e-3, rng.normal(size=car.n_dof) * 1e-2
    M, C, K = np.asarray(car.M), np.asarray(car.C), np.asarray(car.K)
    u, v, a = _run_varying(M, lambda i: (C, K, p[i]), p.shape[0], 1e-3, u0, v0, scheme)
    for method in ("reference", "filter"):
        ref = newmark(M, C, K, p, 1e-3, u0=u0, v0=v0, scheme=scheme, method=method)
        for got, want in ((u, ref.u), (v, ref.v), (a, ref.a)):
            np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-9 * np.abs(want).max())


def test_time_varying_stiffness_against_an_independent_ode_solution():
    """Damped parametric oscillator u'' + 2 zeta w u' + w² (1 + 0.3 sin(W t)) u = sin(2 t)
    against scipy's DOP853 (rtol 1e-11): second-order convergence, the error falling by
    4 (3.6 to 4.4) per halving of dt."""
    w, zeta, W = 2 * np.pi, 0.05, 3.0
    M, C = np.eye(1), np.full((1, 1), 2 * zeta * w)

    def system(dt):
        return lambda i: (C, np.full((1, 1), w ** 2 * (1 + 0.3 * np.sin(W * i * dt))),
                          np.array([np.sin(2.0 * i * dt)]))

    def rhs(t, y):
        return [y[1], np.sin(2.0 * t) - 2 * zeta * w * y[1]
                - w ** 2 * (1 + 0.3 * np.sin(W * t)) * y[0]]

    T = 5.0
    sol = solve_ivp(rhs, (0, T), [0.01, 0.0], method="DOP853", rtol=1e-11, atol=1e-14,
                    dense_output=True)
    errors = []
    for nt in (1001, 2001, 4001):
        dt = T / (nt - 1)
        u, _, _ = _run_varying(M, system(dt), nt, dt, [0.01], [0.0])
        errors.append(np.abs(u[:, 0] - sol.sol(np.arange(nt) * dt)[0]).max())
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all((ratios > 3.6) & (ratios < 4.4)), ratios
    assert errors[-1] < 1e-5


def test_step_constants_match_the_textbook_coefficients():
    """Chopra Table 5.4.2: a1 = m/(beta dt²) + gamma c/(beta dt), a2 = m/(beta dt) +
    (gamma/beta - 1) c, a3 = (1/(2 beta) - 1) m + dt (gamma/(2 beta) - 1) c."""
    k = NewmarkConstants.of(0.01, "linear")
    b, g, dt = 1 / 6, 0.5, 0.01
    np.testing.assert_allclose(k.mass, [1 / (b * dt ** 2), 1 / (b * dt), 1 / (2 * b) - 1],
                               rtol=1e-15)
    np.testing.assert_allclose(k.damping, [g / (b * dt), g / b - 1, dt * (g / (2 * b) - 1)],
                               rtol=1e-15)
    assert NewmarkConstants.of(0.01, beta=0.3, gamma=0.6) == NewmarkConstants(0.01, 0.3, 0.6)
    with pytest.raises(ValueError, match="scheme: must be 'average' or 'linear'"):
        NewmarkConstants.of(0.01, "wilson")
    with pytest.raises(ValueError, match="beta: must be > 0, got -0.1"):
        NewmarkConstants.of(0.01, beta=-0.1)
    with pytest.raises(ValueError, match="dt: must be > 0"):
        NewmarkConstants.of(0.0)
