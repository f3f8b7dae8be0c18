"""Road profile synthesis, Welch/ISO-class analysis and the IRI against closed forms."""

import numpy as np
import pytest
from scipy import signal, stats

import randvib as rv
from randvib.road import (
    ISO8608,
    FilteredWhiteNoise,
    Isotropic,
    Joints,
    Profile,
    Shift,
    estimate_iso_class,
    iri,
    synthesize,
    welch_psd,
)
from randvib.road.profile import golden_car_matrices

METHODS = ["ifft", "harmonic", "gaussian"]


def _in_band_fraction(est, target, nu, confidence=0.99):
    lo = target * nu / stats.chi2.ppf(1 - (1 - confidence) / 2, nu)
    hi = target * nu / stats.chi2.ppf((1 - confidence) / 2, nu)
    return np.mean((est >= lo) & (est <= hi))


@pytest.mark.parametrize("method", METHODS)
def test_synthesized_psd_within_welch_confidence_band(method):
    road = ISO8608("D", n_min=0.05, n_max=2.0)
    prof = synthesize(road, length=4000.0, dx=0.1, rng=11, method=method, n_harmonics=4000)
    nperseg = 2048
    spec = prof.welch(nperseg=nperseg)
    n = spec.f
    sel = (n > 0.08) & (n < 1.8)          # away from the band edges (window leakage)
    K = 2 * prof.x.size // nperseg - 1
    frac = _in_band_fraction(spec.psd("track0")[sel], road(n[sel]), 1.89 * K)
    assert frac > 0.9
    ratio = np.mean(spec.psd("track0")[sel] / road(n[sel]))
    assert ratio == pytest.approx(1.0, abs=0.05)


def test_gaussian_and_deterministic_amplitudes_have_the_same_expected_psd():
    road = ISO8608("C", n_min=0.1, n_max=1.0)
    acc = {}
    for method in ("harmonic", "gaussian"):
        ps = []
        for seed in range(24):
            prof = synthesize(road, 1000.0, 0.1, rng=seed, method=method, n_harmonics=900)
            n, p = signal.welch(prof.heights[0], fs=10.0, nperseg=1024)
            ps.append(p)
        acc[method] = np.mean(ps, axis=0)
    sel = (n > 0.15) & (n < 0.9)
    for method in acc:
        assert np.mean(acc[method][sel] / road(n[sel])) == pytest.approx(1.0, abs=0.03)
    assert np.mean(acc["harmonic"][sel] / acc["gaussian"][sel]) == pytest.approx(1.0, abs=0.04)
    # and the variances equal the band integral of the model
    var_model = road.variance(0.1, 1.0)
    prof = synthesize(road, 1000.0, 0.1, rng=0, method="harmonic", n_harmonics=900)
    assert np.var(prof.heights[0]) == pytest.approx(var_model, rel=0.15)


@pytest.mark.reference(
    source="Heath (1987) [heath1987] isotropic coherence and the shift model",
    quantity="Welch coherence of synthesized two-track profiles, in 6 bands",
    tolerance="atol 0.06 per band",
    agreement="< 0.05 over 8 seeds")
@pytest.mark.parametrize("coherence", [Isotropic(), Shift(0.6)], ids=["isotropic", "shift"])
def test_two_track_coherence_matches_model(coherence):
    road = ISO8608("C", n_min=0.02, n_max=3.0)
    B = 1.6
    prof = synthesize(road, 20000.0, 0.1, rng=5, tracks=(B / 2, -B / 2), coherence=coherence)
    spec = prof.welch(nperseg=4096)
    n = spec.f
    sel = (n > 0.05) & (n < 1.0)
    target = coherence(n[sel], B, road)
    got = spec.coherence("track0", "track1")[sel]
    # average the complex coherence over 6 log-spaced bands (each holding 20-160 bins) to
    # beat the estimator's scatter (~(1 - gamma²)/sqrt(2K) per bin for K ~ 97 segments);
    # over 8 seeds the band errors were all below 0.05 with no systematic bias
    edges = np.geomspace(0.05, 1.0, 7)
    band = np.digitize(n[sel], edges) - 1
    for b in range(6):
        m = band == b
        assert abs(np.mean(got[m]) - np.mean(target[m])) < 0.06


@pytest.mark.reference(
    source="closed form: variance and spectrum of the filtered white noise of Xia et al. "
           "(2015) [xia2015]",
    quantity="variance and Welch PSD (scipy.signal.welch) of a synthesized profile",
    tolerance="rtol 0.08 (variance); 0.06 (mean PSD ratio)")
def test_filtered_white_noise_exact_discretisation():
    road = FilteredWhiteNoise(Gd0=256e-6, n00=0.05)
    prof = synthesize(road, 20000.0, 0.2, rng=2, method="filtered-white-noise")
    assert np.var(prof.heights[0]) == pytest.approx(road.variance_total, rel=0.08)
    n, p = signal.welch(prof.heights[0], fs=5.0, nperseg=8192)
    sel = (n > 0.01) & (n < 1.0)
    # the sampled OU process has an AR(1) spectrum; its low-n part equals the model
    assert np.mean(p[sel] / road(n[sel])) == pytest.approx(1.0, abs=0.06)
    # temporal cut-off at speed v: f0 = n00 v
    v = 20.0
    G = road.temporal(np.array([road.n00 * v]), v)[0]
    assert G == pytest.approx(0.5 * road.Gd0 * 0.01 / (road.n00 ** 2 * v), rel=1e-12)
    with pytest.raises(ValueError, match="FilteredWhiteNoise"):
        synthesize(ISO8608("C"), 100.0, 0.1, method="filtered-white-noise")


def test_reproducible_through_rng():
    a = synthesize(ISO8608("C"), 200.0, 0.1, rng=42)
    b = synthesize(ISO8608("C"), 200.0, 0.1, rng=np.random.default_rng(42))
    c = synthesize(ISO8608("C"), 200.0, 0.1, rng=43)
    np.testing.assert_array_equal(a.heights, b.heights)
    assert not np.allclose(a.heights, c.heights)


def test_joints_are_added_to_the_random_profile():
    j = Joints(d=5.0, width=0.03, depth=0.01, shape="rectangular")
    plain = synthesize(ISO8608("B"), 100.0, 0.005, rng=1)
    with_j = synthesize(ISO8608("B"), 100.0, 0.005, rng=1, joints=j)
    diff = with_j.heights[0] - plain.heights[0]
    np.testing.assert_allclose(diff, j.profile(plain.x), atol=1e-15)
    assert diff.min() == pytest.approx(-0.01, rel=1e-12)
    assert np.mean(diff) == pytest.approx(-0.01 * 0.03 / 5.0, rel=0.2)


def test_iso_class_estimate_recovers_synthesized_class():
    for cls in ("A", "C", "E"):
        prof = synthesize(ISO8608(cls), 3000.0, 0.05, rng=7)
        est = prof.iso_class()
        assert est.road_class == cls
        assert est.Gd0 == pytest.approx(ISO8608(cls).Gd0, rel=0.15)


# ---------------------------------------------------------------------------- IRI

def test_iri_of_a_ramp_is_zero():
    x = np.arange(0.0, 300.0, 0.1)
    assert iri(0.02 * x + 0.3, 0.1) == pytest.approx(0.0, abs=1e-9)


def test_iri_scales_linearly_with_amplitude():
    prof = synthesize(ISO8608("C"), 1000.0, 0.1, rng=3)
    one = iri(prof.heights[0], 0.1)
    assert iri(2.5 * prof.heights[0], 0.1) == pytest.approx(2.5 * one, rel=1e-10)


@pytest.mark.parametrize("wavelength, dx", [(2.0, 0.02), (5.0, 0.05), (15.0, 0.25)])
def test_iri_of_a_sinusoid_matches_golden_car_gain(wavelength, dx):
    """Steady state: mean |zs' - zu'|/v = (2/pi) |H(w)| A M(lambda), with H the golden car's
    FRF from road height to (zs_dot - zu_dot)/v at w = 2 pi v / lambda and M the gain of the
    250 mm moving average of k = round(0.25/dx) samples."""
    A = 0.004
    x = np.arange(0.0, 3000.0 + dx / 2, dx)
    y = A * np.sin(2 * np.pi * x / wavelength)
    v = 80 / 3.6
    w = 2 * np.pi * v / wavelength
    Am, Bm = golden_car_matrices()
    X = np.linalg.solve(1j * w * np.eye(4) - Am, Bm)        # states per unit road height
    H = (X[1] - X[3]) / v
    k = max(1, round(0.25 / dx))
    gain = abs(np.sin(np.pi * k * dx / wavelength) / (k * np.sin(np.pi * dx / wavelength)))
    expected = 1000 * (2 / np.pi) * abs(H) * A * gain
    assert iri(y, dx) == pytest.approx(expected, rel=0.01)


def test_iri_any_spacing_consistent():
    prof = synthesize(ISO8608("C", n_max=2.0), 2000.0, 0.025, rng=4)
    fine = iri(prof.heights[0], 0.025)
    coarse = iri(prof.heights[0][::4], 0.1)
    assert coarse == pytest.approx(fine, rel=0.05)


# ---------------------------------------------------------------------------- errors

def test_profile_input_errors():
    with pytest.raises(ValueError, match="heights: contains NaN"):
        iri(np.array([0.0, np.nan] * 100), 0.1)
    with pytest.raises(ValueError, match="dx: must be > 0"):
        iri(np.zeros(1000), 0.0)
    with pytest.raises(ValueError, match="longer than 11 m"):
        iri(np.zeros(50), 0.1)
    x = np.cumsum(np.r_[0.0, np.full(50, 0.1), np.full(50, 0.2)])
    with pytest.raises(ValueError, match="spacing must be uniform"):
        Profile(x, np.zeros(x.size))
    with pytest.raises(ValueError, match="heights: contains NaN"):
        Profile(np.arange(10.0), np.r_[np.zeros(9), np.nan])
    with pytest.raises(ValueError, match="length: must be > 0"):
        synthesize(ISO8608("C"), -5.0, 0.1)
    with pytest.raises(ValueError, match="method"):
        synthesize(ISO8608("C"), 100.0, 0.1, method="fractal")


def test_welch_psd_units_and_convention():
    """One-sided per cycle/m: the integral of the estimate is the variance."""
    rng = np.random.default_rng(0)
    h = rng.normal(scale=0.003, size=200_000)
    spec = welch_psd(h, 0.05, nperseg=1024)
    assert np.trapezoid(spec.psd("track0"), spec.f) == pytest.approx(np.var(h), rel=0.02)
    est = estimate_iso_class(synthesize(ISO8608("B"), 2000.0, 0.1, rng=1).heights[0], 0.1)
    assert est.road().road_class == "B"


@pytest.mark.parametrize(("length", "dx"), [(2000.0, 0.05), (1000.0, 0.1)])
def test_iso_class_estimate_is_unbiased(length, dx):
    """The mean log of the Welch estimate is biased by psi(nu/2) - ln(nu/2) (chi-square with
    nu degrees of freedom): over 40 synthesized class C records the fitted Gd0 was 3.8 % and
    2.7 % low (5.6 and 3.6 standard errors); corrected, within 3 standard errors of the
    class value."""
    logs = np.array([np.log(estimate_iso_class(synthesize(ISO8608("C", n_min=0.011,
                                                                   n_max=2.83),
                                                          length, dx, rng=seed).heights[0],
                                                dx).Gd0 / 256e-6) for seed in range(40)])
    se = logs.std(ddof=1) / np.sqrt(logs.size)
    assert abs(logs.mean()) < 3 * se, (logs.mean(), se)


def test_rv_road_synthesize_public_name():
    assert rv.road.synthesize is synthesize and rv.road.iri is iri
