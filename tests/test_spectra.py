"""Spectrum: conversions, Parseval, moments and Rice rates against closed forms."""

import numpy as np
import pytest

from randvib import Spectrum


def test_parseval_rms_squared_equals_integral():
    f = np.linspace(0.0, 50.0, 5001)
    g = np.exp(-f / 7.0)
    s = Spectrum(f, g, ["x"], units="m")
    # closed form of integral_0^50 e^{-f/7} df
    expected = 7.0 * (1.0 - np.exp(-50.0 / 7.0))
    assert s.rms("x") ** 2 == pytest.approx(expected, rel=1e-5)


@pytest.mark.parametrize("k, m, c", [(1e4, 10.0, 50.0), (2e5, 400.0, 1.5e3)])
def test_one_dof_white_force_closed_forms(wide_grid, k, m, c):
    """E[x²] = pi S0/(k c), E[x'²] = pi S0/(m c) for two-sided white force S0 per rad/s."""
    S0 = 3.0
    omega = 2 * np.pi * wide_grid
    H = 1.0 / (k - m * omega ** 2 + 1j * c * omega)
    data = np.stack([np.abs(H) ** 2 * S0, omega ** 2 * np.abs(H) ** 2 * S0], axis=1)
    full = np.zeros((omega.size, 2, 2), complex)
    full[:, 0, 0], full[:, 1, 1] = data[:, 0], data[:, 1]
    full[:, 0, 1] = H * np.conj(1j * omega * H) * S0
    full[:, 1, 0] = np.conj(full[:, 0, 1])
    s = Spectrum.from_angular(omega, full, ["x", "v"], units=["m", "m/s"], two_sided=True)
    assert s.variance("x") == pytest.approx(np.pi * S0 / (k * c), rel=1e-4)
    assert s.variance("v") == pytest.approx(np.pi * S0 / (m * c), rel=1e-4)
    # displacement and velocity of a stationary process are uncorrelated: Re integral = 0
    cross = np.trapezoid(s.csd("x", "v").real, s.f)
    assert abs(cross) < 1e-3 * np.sqrt(s.variance("x") * s.variance("v"))


def test_conversions_round_trip_exactly():
    f = np.linspace(0.1, 10.0, 50)
    S = np.random.default_rng(1).random(50)
    two = Spectrum.from_two_sided(f, S, ["a"])
    np.testing.assert_allclose(two.psd("a"), 2 * S, rtol=0, atol=0)
    np.testing.assert_allclose(two.to_two_sided()[:, 0, 0].real, S, rtol=1e-15)
    ang = Spectrum.from_angular(2 * np.pi * f, S, ["a"], two_sided=True)
    np.testing.assert_allclose(ang.psd("a"), 4 * np.pi * S, rtol=1e-15)
    np.testing.assert_allclose(ang.to_angular(two_sided=True)[:, 0, 0].real, S, rtol=1e-15)
    one = Spectrum.from_angular(2 * np.pi * f, S, ["a"], two_sided=False)
    np.testing.assert_allclose(one.psd("a"), 2 * np.pi * S, rtol=1e-15)
    np.testing.assert_allclose(one.f, f, rtol=1e-15)


def test_moments_and_rice_rates_of_band_limited_white_noise():
    """Ideal band f1..f2 white noise: lambda_k = G (2pi)^k (f2^{k+1}-f1^{k+1})/(k+1)."""
    f1, f2, G = 2.0, 5.0, 0.3
    f = np.linspace(f1, f2, 30001)
    s = Spectrum(f, np.full(f.size, G), ["x"])
    lam = {k: G * (2 * np.pi) ** k * (f2 ** (k + 1) - f1 ** (k + 1)) / (k + 1) for k in (0, 2, 4)}
    m = s.moments("x")
    for k in (0, 2, 4):
        assert m[f"lambda{k}"] == pytest.approx(lam[k], rel=1e-7)
    assert s.zero_crossing_rate("x") == pytest.approx(np.sqrt(lam[2] / lam[0]) / (2 * np.pi),
                                                      rel=1e-7)
    assert s.peak_rate("x") == pytest.approx(np.sqrt(lam[4] / lam[2]) / (2 * np.pi), rel=1e-7)
    # a narrow band around f0 crosses zero at f0 per second
    narrow = Spectrum(np.linspace(9.99, 10.01, 101), np.ones(101), ["y"])
    assert narrow.zero_crossing_rate("y") == pytest.approx(10.0, rel=1e-5)
    assert narrow.irregularity_factor("y") == pytest.approx(1.0, abs=1e-5)


def test_selection_and_factored_form_agree():
    rng = np.random.default_rng(0)
    f = np.linspace(0.0, 5.0, 20)
    H = rng.normal(size=(20, 3, 2)) + 1j * rng.normal(size=(20, 3, 2))
    A = rng.normal(size=(20, 2, 2)) + 1j * rng.normal(size=(20, 2, 2))
    S = A @ np.conj(np.swapaxes(A, 1, 2))
    lazy = Spectrum.from_frf(f, H, S, ["a", "b", "c"])
    full = Spectrum(f, H @ S @ np.conj(np.swapaxes(H, 1, 2)), ["a", "b", "c"])
    np.testing.assert_allclose(lazy.csd("a", "c"), full.csd("a", "c"), rtol=1e-12)
    np.testing.assert_allclose(lazy.data, full.data, rtol=1e-12)
    sub = full.select(["c", "a"])
    np.testing.assert_allclose(sub.csd("c", "a"), full.csd("c", "a"), rtol=0)
    assert sub.labels == ("c", "a")
    np.testing.assert_allclose(lazy.select(["b"]).psd("b"), full.psd("b"), rtol=1e-12)


@pytest.mark.parametrize("layout, axes", [("fpr", (0, 1, 2)), ("pfr", (1, 0, 2)),
                                          ("prf", (1, 2, 0))])
def test_factor_layouts_give_the_dense_matrix(layout, axes):
    """G = L L^H for a factor given in any of the three layouts (the dense product is the
    reference), and the factored statistics (psd_all, variances, band) agree with it."""
    rng = np.random.default_rng(3)
    f = np.linspace(0.0, 5.0, 40)
    L = rng.normal(size=(40, 3, 2)) + 1j * rng.normal(size=(40, 3, 2))     # (nf, p, r)
    dense = Spectrum(f, L @ np.conj(np.swapaxes(L, 1, 2)), ["a", "b", "c"])
    lazy = Spectrum.from_factor(f, np.transpose(L, axes), ["a", "b", "c"], layout=layout)
    np.testing.assert_allclose(lazy.data, dense.data, rtol=1e-12)
    np.testing.assert_allclose(lazy.psd_all(), np.real(np.diagonal(dense.data, axis1=1,
                                                                    axis2=2)), rtol=1e-12)
    got = lazy.variances(["c", "a"], warn=False)
    assert got["c"] == pytest.approx(dense.variance("c", warn=False), rel=1e-12)
    assert got["a"] == pytest.approx(dense.variance("a", warn=False), rel=1e-12)
    np.testing.assert_allclose(lazy.band(1.0, 3.0).csd("a", "b"),
                               dense.band(1.0, 3.0).csd("a", "b"), rtol=1e-12)
    with pytest.raises(ValueError, match="layout: must be 'fpr', 'pfr' or 'prf'"):
        Spectrum.from_factor(f, L, ["a", "b", "c"], layout="rfp")


@pytest.mark.parametrize(
    "f, data, match",
    [
        ([0.0, 1.0, 1.0], np.ones(3), "strictly increasing"),
        ([0.0, 2.0, 1.0], np.ones(3), "strictly increasing"),
        ([-1.0, 1.0], np.ones(2), ">= 0"),
        ([0.0, np.nan], np.ones(2), "NaN"),
        ([0.0, 1.0], np.array([1.0, np.nan]), "NaN"),
        ([0.0, 1.0], np.array([[[1, 1j], [1j, 1]]] * 2), "Hermitian"),
        ([0.0, 1.0], -np.ones(2), ">= 0"),
    ],
)
def test_invalid_spectra_raise(f, data, match):
    labels = ["a", "b"] if np.ndim(data) == 3 else ["a"]
    with pytest.raises(ValueError, match=match):
        Spectrum(f, data, labels)


def test_unknown_label_names_it():
    s = Spectrum([0.0, 1.0], np.ones(2), ["body.accel"])
    with pytest.raises(KeyError, match="body.acc"):
        s.psd("body.acc")
