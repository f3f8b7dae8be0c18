"""Pavement follow-up FRFs against closed forms, contour integration and the time domain."""

import warnings

import numpy as np
import pytest

import randvib as rv
from randvib import Spectrum
from randvib.pavement import BeamOnFoundation, PlateOnFoundation, follow_up_frf, moving_response
from randvib.warnings import GridResolutionWarning, PhysicsWarning

BEAM = dict(EI=2.0e7, m=500.0, k=5.0e7)


def residue_frf(EI, m, k, c, xi, omega, v):
    """Contour integration of (1/2pi) int e^{i kappa xi} / D(kappa, w - kappa v) d kappa: D is
    a quartic in kappa, so H = i sum_{Im r > 0} e^{i r xi}/D'(r) for xi >= 0 and
    -i sum_{Im r < 0} e^{i r xi}/D'(r) for xi < 0 (Jordan's lemma)."""
    # D = EI k^4 - m v^2 k^2 + (2 m w v - i c v) k + (k - m w^2 + i c w)
    coeffs = [EI, 0.0, -m * v ** 2, 2 * m * omega * v - 1j * c * v,
              k - m * omega ** 2 + 1j * c * omega]
    roots = np.roots(coeffs)
    dD = np.polyder(np.poly1d(coeffs))
    out = np.zeros(np.size(xi), complex)
    for i, x in enumerate(np.atleast_1d(xi)):
        if x >= 0:
            sel = roots[roots.imag > 0]
            out[i] = 1j * np.sum(np.exp(1j * sel * x) / dD(sel))
        else:
            sel = roots[roots.imag < 0]
            out[i] = -1j * np.sum(np.exp(1j * sel * x) / dD(sel))
    return out


@pytest.mark.reference(
    source="Hetényi (1946) [hetenyi1946]: static deflection of a beam on an elastic "
           "foundation",
    quantity="follow-up FRF at ω = 0, v = 0",
    tolerance="atol 1e-6 of the peak")
def test_static_limit_is_hetenyi():
    beam = BeamOnFoundation(**BEAM)
    x = np.linspace(-8, 8, 33)
    H = follow_up_frf(beam, x, [0.0], 0.0, kappa_max=150 * beam.beta)
    np.testing.assert_allclose(H[0].real, beam.static_deflection(x), rtol=0,
                               atol=1e-6 * beam.static_deflection(0.0))
    np.testing.assert_allclose(H[0].imag, 0.0, atol=1e-12)


def test_pasternak_static_deflection_of_a_stiff_shear_layer_is_the_membrane():
    """G >> sqrt(EI k): a membrane on springs, w = P e^{-sqrt(k/G)|x|} / (2 sqrt(G k)); the
    small root no longer cancels (G = 1e16 N gave NaN)."""
    beam = BeamOnFoundation(**BEAM, shear=1e16)
    x = np.array([0.0, 1e3, 1e4])
    membrane = np.exp(-np.sqrt(BEAM["k"] / 1e16) * x) / (2 * np.sqrt(1e16 * BEAM["k"]))
    np.testing.assert_allclose(beam.static_deflection(x), membrane, rtol=1e-6)


@pytest.mark.reference(
    source="scipy.integrate.quad (QAWF) of the Fourier integral P/pi int cos(kx) / "
           "(EI k^4 + G k^2 + k) dk",
    quantity="static deflection of a beam on a Pasternak foundation (shear layer G)",
    tolerance="atol 1e-7 of the peak", agreement="QAWF at epsabs 1e-24")
@pytest.mark.parametrize("shear", [5e6, 5e7, 2.0 * np.sqrt(BEAM["EI"] * BEAM["k"]), 1e9])
def test_pasternak_static_deflection_against_quadrature(shear):
    """Complex-conjugate roots, the double root G² = 4 EI k and real roots; the Winkler
    formula (which used to be returned whatever G) is 34 % off at G = 5e7 N."""
    from scipy import integrate

    beam = BeamOnFoundation(**BEAM, shear=shear)
    x = np.array([0.0, 0.5, 1.3, 4.0, 9.0])

    def quad(xi):
        g = lambda kap: 1.0 / (beam.EI * kap ** 4 + shear * kap ** 2 + beam.k)   # noqa: E731
        if xi == 0:
            return integrate.quad(g, 0, np.inf, epsabs=1e-24, epsrel=1e-12)[0] / np.pi
        with warnings.catch_warnings():   # (QAWF's own notes at this tight tolerance)
            warnings.simplefilter("ignore", integrate.IntegrationWarning)
            return integrate.quad(g, 0, np.inf, weight="cos", wvar=xi, epsabs=1e-24,
                                  limlst=200)[0] / np.pi

    ref = np.array([quad(xi) for xi in x])
    np.testing.assert_allclose(beam.static_deflection(x), ref, rtol=0, atol=1e-7 * ref[0])
    np.testing.assert_allclose(beam.static_deflection(-x), ref, rtol=0, atol=1e-7 * ref[0])
    assert beam.static_deflection([0.0], P=2.0)[0] == pytest.approx(2 * ref[0], rel=1e-9)


@pytest.mark.reference(
    source="Kenney (1954) [kenney1954] closed form, peak β/(2k)/√(1 - α²); contour "
           "(residue) integration of the wavenumber integral",
    quantity="moving constant load on an undamped beam on a foundation: peak and deflection "
             "along x",
    tolerance="rtol 1e-5 (peak); atol 1e-4 of the peak (along x)")
@pytest.mark.parametrize("alpha", [0.2, 0.5, 0.8, 0.95])
def test_undamped_moving_constant_load_kenney(alpha):
    beam = BeamOnFoundation(**BEAM)
    vcr = (4 * BEAM["k"] * BEAM["EI"] / BEAM["m"] ** 2) ** 0.25
    assert beam.critical_speed == pytest.approx(vcr, rel=1e-14)
    v = alpha * vcr
    H = follow_up_frf(beam, [0.0], [0.0], v, kappa_max=150 * beam.beta)
    peak = beam.beta / (2 * BEAM["k"]) / np.sqrt(1 - alpha ** 2)
    assert H[0, 0].real == pytest.approx(peak, rel=1e-5)
    x = np.linspace(-10, 10, 41)
    full = follow_up_frf(beam, x, [0.0], v)
    np.testing.assert_allclose(full[0], residue_frf(**BEAM, c=0.0, xi=x, omega=0.0, v=v),
                               rtol=0, atol=1e-4 * peak)


def test_response_grows_towards_critical_speed():
    beam = BeamOnFoundation(**BEAM, c=2e4)
    vcr = beam.critical_speed
    peaks = [np.abs(follow_up_frf(beam, np.linspace(-3, 3, 61), [0.0], a * vcr)).max()
             for a in (0.0, 0.5, 0.8, 0.9)]
    assert np.all(np.diff(peaks) > 0)
    with pytest.warns(PhysicsWarning, match="critical speed"):
        follow_up_frf(beam, [0.0], [0.0], 0.98 * vcr, check=False)


@pytest.mark.parametrize("f_hz", [0.0, 5.0, 20.0, 60.0])
def test_v_to_zero_is_the_fixed_point_receptance(f_hz):
    """Harmonic fixed load: (1/(8 EI lam³)) e^{-lam|x|}(cos lam|x| + sin lam|x|),
    lam⁴ = (k - m w² + i c w)/(4 EI), the root with Re lam > |Im lam|."""
    c = 1e5
    beam = BeamOnFoundation(**BEAM, c=c)
    w = 2 * np.pi * f_hz
    lam4 = (BEAM["k"] - BEAM["m"] * w ** 2 + 1j * c * w) / (4 * BEAM["EI"])
    roots = lam4 ** 0.25 * np.exp(1j * np.pi / 2 * np.arange(4))
    lam = roots[np.argmax(roots.real - np.abs(roots.imag))]
    x = np.linspace(-6, 6, 25)
    ax = np.abs(x)
    exact = np.exp(-lam * ax) * (np.cos(lam * ax) + np.sin(lam * ax)) / (8 * BEAM["EI"] * lam ** 3)
    H = follow_up_frf(beam, x, [f_hz], 1e-9, kappa_max=150 * beam.beta)
    np.testing.assert_allclose(H[0], exact, rtol=0, atol=2e-6 * np.abs(exact).max())


@pytest.mark.parametrize("v, f_hz", [(20.0, 0.0), (20.0, 12.0), (60.0, 30.0), (150.0, 5.0)])
def test_damped_case_against_contour_integration(v, f_hz):
    c = 2e5
    beam = BeamOnFoundation(**BEAM, c=c)
    x = np.linspace(-10, 10, 81)
    H = follow_up_frf(beam, x, [f_hz], v)
    exact = residue_frf(**BEAM, c=c, xi=x, omega=2 * np.pi * f_hz, v=v)
    np.testing.assert_allclose(H[0], exact, rtol=0, atol=1e-4 * np.abs(exact).max())


def impulse_response_on_path(xi, v, theta, c, kappa_max=30.0, nk=3000):
    """h(xi + v theta, theta) from the per-wavenumber impulse response of the viscous beam,
    g(kappa, t) = e^{-c t / 2m} sin(wd t) / (m wd), and h(x, t) = (1/pi) int_0^inf cos(kappa x)
    g dkappa — a time-domain kernel, independent of the follow-up FRF."""
    EI, m, k = BEAM["EI"], BEAM["m"], BEAM["k"]
    kap = (np.arange(nk) + 0.5) * (kappa_max / nk)
    wd = np.sqrt((EI * kap ** 4 + k) / m - (c / (2 * m)) ** 2)
    g = np.exp(-c * theta[:, None] / (2 * m)) * np.sin(wd * theta[:, None]) / (m * wd)
    x = xi + v * theta
    return (np.cos(np.outer(x, kap)) * g).sum(axis=1) * (kappa_max / nk) / np.pi


@pytest.mark.parametrize("xi, f_hz", [(0.0, 0.0), (0.0, 15.0), (1.5, 15.0), (-2.0, 40.0)])
def test_generalized_duhamel_integral_reproduces_follow_up_frf(xi, f_hz):
    """Sun (2013) eq. 104/119: H(xi, w) = int_0^inf h(xi + v theta, theta) e^{-i w theta} d theta
    for a harmonic moving load, with h from the time-domain kernel above."""
    c, v = 1e5, 25.0
    theta = np.linspace(0.0, 0.12, 24001)       # e^{-c t/2m} = e^{-12} at the end
    h = impulse_response_on_path(xi, v, theta, c)
    w = 2 * np.pi * f_hz
    gdi = np.trapezoid(h * np.exp(-1j * w * theta), theta)
    beam = BeamOnFoundation(**BEAM, c=c)
    H = follow_up_frf(beam, [xi], [f_hz], v)[0, 0]
    assert abs(gdi - H) < 2e-3 * abs(H)


def test_variance_from_psd_equals_covariance_form_for_white_load():
    """White dynamic load with two-sided PSD S0 per rad/s: eq. 116 with R_PP = 2 pi S0 delta
    gives sigma² = 2 pi S0 int_0^inf h(xi + v theta, theta)² d theta; eq. 122 integrates
    |H|² S0 over all w (here: one-sided G0 = 4 pi S0 per Hz over f >= 0)."""
    c, v, xi = 1e5, 25.0, 0.5
    S0 = 1e6
    theta = np.linspace(0.0, 0.12, 24001)
    h = impulse_response_on_path(xi, v, theta, c)
    cov_form = 2 * np.pi * S0 * np.trapezoid(h ** 2, theta)
    beam = BeamOnFoundation(**BEAM, c=c)
    f = np.linspace(0.0, 1500.0, 6001)
    H = follow_up_frf(beam, [xi], f, v, check=False)[:, 0]
    psd_form = np.trapezoid(np.abs(H) ** 2 * 4 * np.pi * S0, f)
    assert psd_form == pytest.approx(cov_form, rel=5e-3)


def test_moment_and_strain_quantities():
    beam = BeamOnFoundation(**BEAM, fibre=0.15)
    x = np.array([0.5, 1.0, 3.0])
    M = follow_up_frf(beam, x, [0.0], 0.0, quantity="moment")[0].real
    # Hetényi: M = (P / 4 beta) e^{-beta x}(cos beta x - sin beta x)
    b = beam.beta
    np.testing.assert_allclose(M, np.exp(-b * x) * (np.cos(b * x) - np.sin(b * x)) / (4 * b),
                               rtol=0, atol=2e-4 / (4 * b))
    eps = follow_up_frf(beam, x, [0.0], 0.0, quantity="strain")[0].real
    np.testing.assert_allclose(eps, 0.15 * M / BEAM["EI"], rtol=1e-12)
    with pytest.raises(ValueError, match="fibre"):
        follow_up_frf(BeamOnFoundation(**BEAM), x, [0.0], 0.0, quantity="strain")


def test_hysteretic_damping_is_causal_symmetric():
    """With sign(Omega) the moving-frame response satisfies H(xi, -w) = conj(H(xi, w)), the
    condition for a real impulse response. follow_up_frf only takes w >= 0, so the -w side is
    the wavenumber integral summed here by hand from the public dynamic stiffness."""
    beam = BeamOnFoundation(**BEAM, eta_beam=0.1, eta_foundation=0.2)
    x = np.linspace(-4, 4, 9)
    v, w = 30.0, 2 * np.pi * 7.0
    Hp = follow_up_frf(beam, x, [7.0], v)[0]
    kap = (np.arange(200_000) - 100_000 + 0.5) * (80 * beam.beta / 200_000)
    Hm = (np.exp(1j * np.outer(x, kap)) / beam.dynamic_stiffness(kap, -w - kap * v)).sum(
        axis=1) * (kap[1] - kap[0]) / (2 * np.pi)
    np.testing.assert_allclose(Hm, np.conj(Hp), rtol=0, atol=1e-4 * np.abs(Hp).max())
    # without the sign(Omega) the loss would be anti-causal on one side: the symmetry breaks
    D_bad = (beam.EI * (1 + 0.1j) * kap ** 4 + beam.k * (1 + 0.2j)
             - beam.m * (-w - kap * v) ** 2)
    H_bad = (np.exp(1j * np.outer(x, kap)) / D_bad).sum(axis=1) * (kap[1] - kap[0]) / (2 * np.pi)
    assert np.abs(H_bad - np.conj(Hp)).max() > 0.1 * np.abs(Hp).max()
    kap = np.linspace(-5, 5, 11)
    D = beam.dynamic_stiffness(kap, 3.0)
    np.testing.assert_allclose(beam.dynamic_stiffness(kap, -3.0), np.conj(D), rtol=1e-14)


def test_plate_integrated_across_width_is_the_beam():
    """A point load on a plate; the deflection integrated over y equals the response of a beam
    with EI = D, m = rho h, k = K, c = C (the kappa_y = 0 slice of the plate's transform)."""
    plate = PlateOnFoundation(E=30e9, h=0.25, nu=0.15, m=600.0, k=8e7, c=2e5)
    beam = BeamOnFoundation(EI=plate.D, m=plate.m, k=plate.k, c=plate.c)
    ell = plate.radius_of_relative_stiffness
    ys = np.linspace(-12 * ell, 12 * ell, 97)
    x = np.array([0.0, 1.0])
    f = [0.0, 10.0]
    Hy = np.array([follow_up_frf(plate, x, f, 20.0, y=y, check=False) for y in ys])
    integrated = np.trapezoid(Hy, ys, axis=0)
    Hb = follow_up_frf(beam, x, f, 20.0)
    np.testing.assert_allclose(integrated, Hb, rtol=0, atol=5e-3 * np.abs(Hb).max())


def test_moving_response_multi_wheel_superposition():
    beam = BeamOnFoundation(**BEAM, c=1e5)
    f = np.linspace(0.0, 40.0, 201)
    g = np.exp(-f / 10.0) * 1e6
    x = np.linspace(-3, 3, 7)
    one = Spectrum(f, g, ["P"], units="N")
    r1 = moving_response(beam, one, x, speed=20.0, static_loads=[40e3], offsets=[0.0])
    for gamma, factor in ((1.0, 4.0), (0.0, 2.0)):
        data = np.zeros((f.size, 2, 2))
        data[:, 0, 0] = data[:, 1, 1] = g
        data[:, 0, 1] = data[:, 1, 0] = gamma * g
        two = Spectrum(f, data, ["P1", "P2"], units="N")
        r2 = moving_response(beam, two, x, speed=20.0, static_loads=[40e3, 40e3],
                             offsets=[0.0, 0.0])
        np.testing.assert_allclose(r2.psd, factor * r1.psd, rtol=1e-10)
        np.testing.assert_allclose(r2.mean, 2 * r1.mean, rtol=1e-10)
    # mean of the static load is P0 H(xi, 0) (eq. 112)
    H0 = follow_up_frf(beam, x, [0.0], 20.0)[0].real
    np.testing.assert_allclose(r1.mean, 40e3 * H0, rtol=1e-10)
    assert np.all(r1.expected_maximum(10.0) > r1.mean)


def test_moving_response_from_vehicle_analysis():
    car = rv.vehicles.full_car()
    road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    res = rv.analyze(car, road, 20.0, np.geomspace(0.2, 60.0, 1500),
                     coherence=rv.road.Isotropic())
    beam = BeamOnFoundation(**BEAM, c=1e5)
    x = np.array([-1.5, 0.0, 2.5])
    mr = moving_response(beam, res, x)
    # a beam is one wheel path: the left track's wheels FL (x = 2.5) and RL (x = -1.5)
    # load it, not all four (which doubled the mean)
    mean = sum(car.static_loads[w] * follow_up_frf(beam, x - xw, [0.0], 20.0)[0].real
               for w, xw in (("FL", 2.5), ("RL", -1.5)))
    np.testing.assert_allclose(mr.mean, mean, rtol=1e-10)
    assert np.all(mr.std > 0) and np.all(mr.std < mr.mean)
    right = moving_response(beam, res, x, wheels=["FR", "RR"])       # the symmetric track
    np.testing.assert_allclose(right.mean, mr.mean, rtol=1e-10)
    np.testing.assert_allclose(right.std, mr.std, rtol=1e-6)
    both = moving_response(beam, res, x, wheels=["FL", "FR", "RL", "RR"])
    np.testing.assert_allclose(both.mean, 2 * mr.mean, rtol=1e-10)


@pytest.mark.parametrize(("vehicle", "y", "track"), [
    ("full_car", 0.0, ["FL", "RL"]), ("full_car", 0.9, ["FL", "RL"]),
    ("full_car", -0.2, ["FR", "RR"]), ("full_car", -5.0, ["FR", "RR"]),
    # one wheel per axle when the axles' tracks differ (0.761 / 0.755 m; 1.0 / 0.9 m)
    ("passenger_car", 0.0, ["FL", "RL"]), ("tandem_truck", 0.0, ["1L", "2L", "3L"]),
    ("tandem_truck", -0.95, ["1R", "2R", "3R"]), ("half_car", 0.0, ["F", "R"]),
    ("half_car", -1.0, ["F", "R"]),               # (single track: on the centreline)
])
def test_track_wheels_is_one_side(vehicle, y, track):
    assert rv.pavement.track_wheels(rv.vehicles.MODELS[vehicle](), y) == track


def test_wheel_choice_errors():
    res = rv.analyze(rv.vehicles.full_car(), rv.road.ISO8608("C", n_min=0.011, n_max=2.83),
                     20.0)
    beam = BeamOnFoundation(**BEAM, c=1e5)
    with pytest.raises(ValueError, match=r"wheels: unknown \['XX'\]"):
        moving_response(beam, res, [0.0], wheels=["XX"])
    with pytest.raises(ValueError, match="wheels: name at least one wheel"):
        moving_response(beam, res, [0.0], wheels=[])
    with pytest.raises(ValueError, match="wheels: selects the wheels of an Analysis"):
        moving_response(beam, res.contact_force_spectrum(), [0.0], speed=20.0,
                        static_loads=[1.0] * 4, offsets=[0.0] * 4, wheels=["FL"])


def test_grid_warning_and_bad_parameters():
    light = BeamOnFoundation(**BEAM, c=10.0)
    with pytest.warns(GridResolutionWarning, match="wavenumber grid"):
        follow_up_frf(light, [0.0, 5.0], [80.0], 30.0, n_kappa=256)
    with pytest.raises(ValueError, match="EI: must be > 0, got -1"):
        BeamOnFoundation(EI=-1, m=1.0, k=1.0)
    with pytest.raises(ValueError, match="c: must be >= 0"):
        BeamOnFoundation(EI=1.0, m=1.0, k=1.0, c=-2.0)
    with pytest.raises(ValueError, match="nu"):
        PlateOnFoundation(E=30e9, h=0.2, nu=0.7, m=500.0, k=1e8)
    with pytest.raises(ValueError, match="speed: must be >= 0"):
        follow_up_frf(BeamOnFoundation(**BEAM), [0.0], [0.0], -1.0)


# ---------------------------------------------------------------------------- joints

@pytest.mark.reference(
    source="Sun (2013) [sun2013] Table 1 and its 4 : 1.78 : 1.62 : 1",
    quantity="zero-frequency spectra of rectangular, parabolic, cosine and triangular slab "
             "joints",
    tolerance="rtol 1e-12 (closed forms); atol 5e-3 (the paper's rounded ratios)")
def test_joint_spectra_ratios_4_16_9_16_pi2_1():
    S0 = {s: rv.road.Joints(5.0, 0.03, 0.01, s).spectrum(0)[0]
          for s in ("rectangular", "parabolic", "cosine", "triangular")}
    S2 = (0.01 * 0.03 / 5.0) ** 2
    np.testing.assert_allclose([S0["rectangular"] / S2, S0["parabolic"] / S2,
                                S0["cosine"] / S2, S0["triangular"] / S2],
                               [4.0, 16.0 / 9.0, 16.0 / np.pi ** 2, 1.0], rtol=1e-12)
    # the paper's "4 : 1.78 : 1.62 : 1"
    np.testing.assert_allclose(S0["parabolic"] / S0["triangular"], 1.78, atol=5e-3)
    np.testing.assert_allclose(S0["cosine"] / S0["triangular"], 1.62, atol=5e-3)


@pytest.mark.reference(
    source="Sun (2013) [sun2013] eq. 15",
    quantity="Fourier coefficients of the joint profiles, closed form vs numerical quadrature",
    tolerance="atol 1e-10 of a_0")
@pytest.mark.parametrize("shape", ["rectangular", "parabolic", "cosine", "triangular"])
def test_joint_numeric_fourier_coefficients_equal_closed_forms(shape):
    j = rv.road.Joints(d=5.0, width=0.3, depth=0.01, shape=shape)
    n = np.arange(0, 60)
    np.testing.assert_allclose(j.coefficients(n, numeric=True), j.coefficients(n), rtol=0,
                               atol=1e-10 * abs(j.coefficients(0)[0]))
    # and eq. 15a: the mean of the periodic profile is a_0 / 2
    x = np.linspace(-2.5, 2.5, 200001)
    assert np.trapezoid(j.profile(x), x) / 5.0 == pytest.approx(j.coefficients(0)[0] / 2,
                                                                 rel=1e-4)


def test_user_shape_function():
    j = rv.road.Joints(d=4.0, width=0.2, depth=0.01, shape=lambda x: -0.01 * np.ones_like(x))
    ref = rv.road.Joints(d=4.0, width=0.2, depth=0.01, shape="rectangular")
    np.testing.assert_allclose(j.coefficients(np.arange(10)), ref.coefficients(np.arange(10)),
                               rtol=1e-8, atol=1e-14)


def test_periodic_response_against_time_domain_simulation():
    """Quarter car (no tire damping) over cosine joints: the steady-state RMS of a Newmark run
    over the joint profile equals the line-spectrum RMS sum |Y_n|²/2."""
    car = rv.vehicles.quarter_car(ct=0.0)
    joints = rv.road.Joints(d=6.0, width=0.5, depth=0.01, shape="cosine")
    v = 15.0
    lines = rv.periodic.periodic_response(car, joints, v, f_max=300.0)
    dt = 1e-3
    x = np.arange(0.0, v * 80.0 + 10.0, 0.005)
    prof = rv.road.Profile(x, joints.profile(x))
    sim = rv.timedomain.simulate(car, None, v, duration=60.0, dt=dt, profile=prof, warmup=20.0)
    for name in ("body.accel", "tire.W.force", "stroke.W"):
        y = sim.history(name)
        assert np.std(y) == pytest.approx(lines.rms(name), rel=0.02)


def test_ride_indices_combine_random_and_periodic():
    car = rv.vehicles.quarter_car(ct=0.0)
    road = rv.road.ISO8608("B", n_min=0.011, n_max=2.83)
    joints = rv.road.Joints(d=5.0, width=0.4, depth=0.005, shape="cosine")
    res = rv.analyze(car, road, 20.0)
    plain = rv.ride_indices(res)
    both = rv.ride_indices(res, joints=joints)
    lines = rv.periodic.periodic_response(car, joints, 20.0, f_max=float(res.f[-1]))
    assert both.tire_force_rms["W"] ** 2 == pytest.approx(
        plain.tire_force_rms["W"] ** 2 + lines.variance("tire.W.force"), rel=1e-12)
    assert both.dlc["W"] > plain.dlc["W"]


def test_sharp_joints_warn_about_truncated_lines_instead_of_failing():
    """Reproduction (issue: a ``warn`` parameter shadowed the warning helper, so sharp joints
    raised ``TypeError: 'bool' object is not callable``)."""
    road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    joints = rv.road.Joints(d=5, width=0.03, depth=0.01)
    with pytest.warns(rv.warnings.VarianceTruncationWarning, match="top 10 % of lines"):
        ri = rv.ride_indices(rv.vehicles.quarter_car(), road, 20.0, joints=joints)
    assert np.isfinite(ri.dlc["W"]) and ri.dlc["W"] > 0


def test_plate_moment_under_a_point_load_is_refused_not_a_grid_number():
    """Infinite in theory (ln(1/r)): the value at r = 0 used to grow by (1 + nu) ln 2 /
    (4 pi) per doubling of kappa_max (0.284, 0.348, 0.411, 0.475 N m/m/N)."""
    plate = PlateOnFoundation(D=5e7, m=500.0, k=5e7, c=1e5, h=0.25)
    for quantity in ("moment_x", "moment_y", "strain_x", "strain_y"):
        with pytest.raises(ValueError, match=f"x, y: {quantity} at 1 point.* infinite under "
                                             "the load"):
            follow_up_frf(plate, [0.0, 1.0], [0.0], 0.0, quantity=quantity)
    # 4 / kappa_max = 0.1 m at the default kappa_max of about 40 / length_scale
    with pytest.raises(ValueError, match="within 0.1 m of a point load"):
        follow_up_frf(plate, [0.06], [0.0], 0.0, y=0.06, quantity="moment_x")
    follow_up_frf(plate, [0.09], [0.0], 0.0, y=0.06, quantity="moment_x", check=False)
    assert np.all(np.isfinite(follow_up_frf(plate, [0.0], [0.0], 0.0)))   # deflection: finite
    car = rv.vehicles.quarter_car()
    res = rv.analyze(car, rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 20.0,
                     np.geomspace(0.3, 60, 300), check_grid=False)
    with pytest.raises(ValueError, match="model: the strain under a point wheel load on a "
                                         "PlateOnFoundation is infinite"):
        rv.pavement.pass_damage(plate, res, "asphalt_institute_fatigue", modulus=3e9)
