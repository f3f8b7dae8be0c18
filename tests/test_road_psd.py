"""Road PSD models against ISO 8608 values, published normalisations and closed forms."""

import numpy as np
import pytest
from scipy import integrate

import randvib as rv
from randvib.road import (
    GBT7031,
    ISO8608,
    BandLimitedPowerLaw,
    DampedCosine,
    FirstOrderRational,
    Gillespie,
    KimKawatani,
    PiecewisePowerLaw,
    PowerLaw,
    SayersPower,
    SecondOrderRational,
    SecondOrderResonant,
    iso_class,
)

ISO_MEANS_E6 = {"A": 16, "B": 64, "C": 256, "D": 1024, "E": 4096, "F": 16384, "G": 65536,
                "H": 262144}


@pytest.mark.parametrize("cls, mean", sorted(ISO_MEANS_E6.items()))
def test_iso8608_class_means_and_bounds(cls, mean):
    assert ISO8608(cls).Gd0 == pytest.approx(mean * 1e-6, rel=1e-15)
    assert ISO8608(cls, bound="lower").Gd0 == pytest.approx(mean * 0.5e-6, rel=1e-15)
    assert ISO8608(cls, bound="upper").Gd0 == pytest.approx(mean * 2e-6, rel=1e-15)
    road = ISO8608(cls)
    assert road(0.1) == pytest.approx(mean * 1e-6, rel=1e-15)
    assert road(1.0) == pytest.approx(mean * 1e-6 * 0.01, rel=1e-14)  # n^-2
    assert GBT7031(cls)(0.1) == road(0.1)
    assert iso_class(road(0.1)) == cls
    assert iso_class(ISO8608(cls, bound="lower").Gd0 * 1.0001) == cls
    assert iso_class(ISO8608(cls, bound="upper").Gd0 * 0.9999) == cls


def test_band_limits_zero_outside_and_default_unbounded():
    road = ISO8608("C", n_min=0.011, n_max=2.83)
    n = np.array([0.005, 0.011, 1.0, 2.83, 3.0])
    g = road(n)
    assert g[0] == 0.0 and g[-1] == 0.0 and np.all(g[1:4] > 0)
    assert ISO8608("C")(1e-4) == pytest.approx(256e-6 * (1e-4 / 0.1) ** -2, rel=1e-14)


@pytest.mark.reference(
    source="Chen et al. (2019) [chen2019] eq. 8",
    quantity="temporal road PSD G(f) = Gq(n0) n0² v / f² of a w = 2 road, one-sided per Hz",
    tolerance="rtol 1e-14")
def test_temporal_form_matches_chen2019_eq8():
    """G(f) = Gq(n0) n0² v / f² for W = 2 (Chen et al. 2019, eq. 8, per Hz)."""
    road = BandLimitedPowerLaw(256e-6, n_min=0.011, n_max=2.83)
    v = 15.0
    f = np.array([0.5, 2.0, 10.0, 40.0])
    np.testing.assert_allclose(road.temporal(f, v), 256e-6 * 0.01 * v / f ** 2, rtol=1e-14)
    assert road.temporal(np.array([0.1]), v)[0] == 0.0  # n = 0.0067 < n_l


def test_per_rad_and_two_sided_constructors_round_trip_exactly():
    Phi0, S0 = 1.0e-6, 2.0e-6
    a = PowerLaw.angular(Phi0=Phi0, w=2.0, Omega0=1.0)
    Omega = np.array([0.3, 1.0, 7.0])
    np.testing.assert_allclose(a.angular_psd(Omega), Phi0 * Omega ** -2.0, rtol=1e-14)
    np.testing.assert_allclose(a(Omega / (2 * np.pi)), 2 * np.pi * Phi0 * Omega ** -2.0,
                               rtol=1e-14)
    b = PowerLaw.two_sided(S0=S0, w=2.5, Omega0=2.0)
    np.testing.assert_allclose(b.two_sided_angular_psd(Omega), S0 * (Omega / 2.0) ** -2.5,
                               rtol=1e-14)
    # ISO class A at n0 = 0.1 c/m equals Phi0 = 16e-6 (0.1)^2/(2 pi) at Omega0 = 1 rad/m
    iso_a = PowerLaw.angular(Phi0=16e-6 * (2 * np.pi * 0.1) ** 2 / (2 * np.pi))
    assert iso_a(0.1) == pytest.approx(16e-6, rel=1e-13)


@pytest.mark.reference(
    source="Kim et al. (1997) [kim1997]: alpha = 0.003, 0.01, 0.03 are 'Good', 'Average', "
           "'Poor'",
    quantity="ISO 8608 class of the Kim–Kawatani spectrum (B, C, D) and its value at n = 0.1",
    tolerance="class exact; rtol 1e-14")
def test_kim_kawatani_good_road_is_iso_class_b():
    """Kim et al. (1997): alpha = 0.003 cm²/(m/cycle), beta = 0.02, n = 2.5 is 'Good' (ISO class B);
    0.01 'Average' (C) and 0.03 'Poor' (D)."""
    for alpha, cls in ((0.003, "B"), (0.01, "C"), (0.03, "D")):
        road = KimKawatani(alpha, 0.02, 2.5)
        assert iso_class(road(0.1)) == cls
    assert KimKawatani(0.003)(0.1) == pytest.approx(0.003e-4 / (0.1 ** 2.5 + 0.02 ** 2.5),
                                                    rel=1e-14)


def _two_sided_variance(model):
    """integral_-inf^inf S(Omega) dOmega for a two-sided per rad/m model."""
    val, _ = integrate.quad(lambda Om: model.S(Om), 0, np.inf, limit=400)
    return 2 * val


@pytest.mark.reference(
    source="closed form: variances of the correlation functions of the rational forms of Sun "
           "(2013) [sun2013]",
    quantity="variance by adaptive quadrature (scipy.integrate.quad), two-sided S and "
             "one-sided Gd",
    tolerance="rtol 1e-6")
@pytest.mark.parametrize(
    "model, expected",
    [
        (FirstOrderRational(S0=2e-6, a=0.3), np.pi * 2e-6 / 0.3),
        (SecondOrderRational(S0=2e-6, a=0.3), np.pi * 2e-6 / (2 * 0.3 ** 3)),
        (DampedCosine(S0=2e-6, a=0.3, b=0.8), np.pi * 2e-6 / 0.3),
    ],
)
def test_rational_forms_variances_closed_form(model, expected):
    # closed forms of the correlation functions these spectra transform to
    assert _two_sided_variance(model) == pytest.approx(expected, rel=1e-6)
    # and Gd integrates over n >= 0 to the same variance (Gd = 4 pi S)
    val, _ = integrate.quad(model, 0, np.inf, limit=400)
    assert val == pytest.approx(expected, rel=1e-6)


@pytest.mark.reference(
    source="Sun (2013) [sun2013] eq. 2a",
    quantity="damped-cosine S(Ω) vs the cosine transform of R(X) = σ² e^{-a|X|} cos(bX) "
             "(quad)",
    tolerance="rtol 1e-6")
def test_damped_cosine_is_transform_of_its_correlation():
    """R(X) = sigma² e^{-a|X|} cos(bX) <-> S0 = sigma² a / pi (Sun (2013) eq. 2a)."""
    sigma2, a, b = 1.5e-5, 0.4, 1.1
    model = DampedCosine(S0=sigma2 * a / np.pi, a=a, b=b)
    for Om in (0.0, 0.5, 1.1, 3.0):
        R_ft, _ = integrate.quad(lambda X: sigma2 * np.exp(-a * X) * np.cos(b * X), 0, np.inf,
                                 weight="cos", wvar=Om, epsabs=1e-16)
        assert model.S(Om) == pytest.approx(R_ft / np.pi, rel=1e-6)


def test_bolotin_form_is_one_sided_with_variance_sigma2():
    model = SecondOrderResonant(sigma=0.004, a=0.2, Omega0=1.5)
    val, _ = integrate.quad(model, 0, np.inf, limit=400)
    assert val == pytest.approx(0.004 ** 2, rel=1e-6)


def test_sayers_gillespie_piecewise_values():
    s = SayersPower(A=1e-6, a=-2.0)  # two-sided per rad/m
    assert s(0.1) == pytest.approx(4 * np.pi * 1e-6 * (2 * np.pi * 0.1) ** -2, rel=1e-14)
    one = SayersPower(A=1e-6, a=-2.0, convention="one-sided")
    assert one(0.1) == pytest.approx(s(0.1) / 2, rel=1e-14)
    g = Gillespie(Gs=5e-6, n_transition=0.05)
    assert g(0.05) == pytest.approx(2 * 5e-6 / (2 * np.pi * 0.05) ** 2, rel=1e-14)
    p = PiecewisePowerLaw(Gd0=256e-6, n0=0.1, w1=3.0, w2=1.5, n_max=3.0)
    assert p(0.05) == pytest.approx(256e-6 * 0.5 ** -3, rel=1e-14)
    assert p(0.4) == pytest.approx(256e-6 * 4 ** -1.5, rel=1e-14)
    assert p(3.5) == 0.0


def test_exponential_piecewise_branches():
    m = rv.road.ExponentialPiecewise(A1=1e-4, k=2.0, p=1.0, A2=1e-6, q=2.0, Omega1=1.0,
                                     Omega0=0.2)
    assert m.S(0.5) == pytest.approx(1e-4 * np.exp(-1.0), rel=1e-13)
    assert m.S(2.0) == pytest.approx(1e-6 * 1.8 ** -2, rel=1e-13)


@pytest.mark.parametrize(
    "make, match",
    [
        (lambda: ISO8608("Z"), "road_class"),
        (lambda: ISO8608("C", bound="max"), "bound"),
        (lambda: PowerLaw(Gd0=-1e-6), "Gd0: must be > 0, got -1e-06"),
        (lambda: PowerLaw(Gd0=float("nan")), "Gd0"),
        (lambda: PowerLaw(Gd0=1e-6, n_min=1.0, n_max=0.5), "n_min"),
        (lambda: KimKawatani(alpha=0.0), "alpha"),
        (lambda: SayersPower(1e-6, convention="per-Hz"), "convention"),
    ],
)
def test_invalid_parameters(make, match):
    with pytest.raises(ValueError, match=match):
        make()


def test_invalid_arguments():
    road = ISO8608("C")
    with pytest.raises(ValueError, match="speed: must be > 0, got 0.0"):
        road.temporal([1.0], 0.0)
    with pytest.raises(ValueError, match="n: .*>= 0"):
        road(np.array([-0.1, 0.2]))
    with pytest.raises(ValueError, match="NaN"):
        road(np.array([np.nan]))
