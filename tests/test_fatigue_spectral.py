"""Spectral fatigue damage against FLife, the open-source reference implementation.

FLife (Zorman, Slavič, Boltežar 2023, "Vibration fatigue by spectral methods — a review with
open-source support", MSSP 190:110149; PyPI ``FLife``) uses the same conventions as randvib,
which these tests state explicitly rather than assume:

* its PSD input is one-sided per Hz, ``{"PSD": G(f), "f": f}``;
* its spectral moments are ``trapezoid((2 pi f)^i G, f)`` (rad/s, like ours);
* its S–N curve is ``N = C s^-k`` with ``s`` the cycle AMPLITUDE (its PDFs are amplitude PDFs,
  e.g. the narrow-band Rayleigh ``s/m0 exp(-s²/2 m0)``);
* ``get_life`` returns the life in seconds, i.e. ``1 / damage rate``.

A range-based curve ``N = C_r Δσ^-k`` is converted once, ``C = C_r / 2^k``, on our side by
``SNCurve.from_range`` and on FLife's side by hand.
"""

import FLife
import numpy as np
import pytest
from scipy import integrate
from scipy.special import gamma

import randvib as rv
from randvib.fatigue import SNCurve, amplitude_pdf, cycle_distribution, damage_rate

F = np.linspace(0.0, 300.0, 3001)
F_GEOM = np.concatenate([[0.0], np.geomspace(0.5, 300.0, 2500)])


def _band(f, lo, hi, var):
    p = np.where((f >= lo) & (f <= hi), 1.0, 0.0)
    return p * var / np.trapezoid(p, f)


PSDS = {  # MPa²/Hz
    "narrow": (F, 10.0 * np.exp(-0.5 * ((F - 50.0) / 1.0) ** 2)),           # alpha2 = 0.999
    "broad": (F, _band(F, 5.0, 200.0, 10.0)),                               # alpha2 = 0.75
    "bimodal": (F, _band(F, 20.0, 40.0, 5.0) + _band(F, 150.0, 170.0, 2.0)),  # alpha2 = 0.58
    "broad_geometric_grid": (F_GEOM, 40.0 * np.exp(-((F_GEOM - 60.0) / 40.0) ** 2)),
}
K, C = 4.3, 1.8e12          # MPa^k, amplitude-based (FLife's convention)


def _flife(method, sd):
    return {"narrowband": lambda: FLife.Narrowband(sd).get_life(C, K),
            "wirsching_light": lambda: FLife.WirschingLight(sd).get_life(C, K),
            "dirlik": lambda: FLife.Dirlik(sd).get_life(C, K),
            "tovo_benasciutti": lambda: FLife.TovoBenasciutti(sd).get_life(
                C, K, method="method 2"),
            "zhao_baker": lambda: FLife.ZhaoBaker(sd).get_life(C, K, method="method 1"),
            }[method]()


@pytest.mark.reference(
    source="FLife (Zorman, Slavič & Boltežar 2023), independent library",
    quantity="damage rate by narrowband, Wirsching–Light, Dirlik, Tovo–Benasciutti and "
             "Zhao–Baker",
    tolerance="rtol 1e-6")
@pytest.mark.parametrize("case", sorted(PSDS))
@pytest.mark.parametrize("method", rv.fatigue.METHODS)
def test_every_method_equals_flife(case, method):
    f, psd = PSDS[case]
    sd = FLife.SpectralData(input={"PSD": psd, "f": f})
    expected = 1.0 / _flife(method, sd)                     # damage per second
    assert damage_rate(f, psd, k=K, C=C, method=method) == pytest.approx(expected, rel=1e-6)


@pytest.mark.parametrize("method", ["dirlik", "tovo_benasciutti"])
def test_range_based_curve_converted_like_flife(method):
    f, psd = PSDS["broad"]
    C_range = 3.0e13                                          # N = C_r (2 s)^-k
    sd = FLife.SpectralData(input={"PSD": psd, "f": f})
    C_amp = C_range / 2.0 ** K
    life = (FLife.Dirlik(sd).get_life(C_amp, K) if method == "dirlik"
            else FLife.TovoBenasciutti(sd).get_life(C_amp, K, method="method 2"))
    ours = damage_rate(f, psd, curve=SNCurve.from_range(C_range, K), method=method)
    assert ours == pytest.approx(1.0 / life, rel=1e-6)


@pytest.mark.reference(
    source="closed form D = ν0 (√2 σ)^k Γ(1 + k/2) / C (Bendat 1964), moments by hand",
    quantity="narrowband damage rate",
    tolerance="rtol 1e-12")
@pytest.mark.parametrize("case", sorted(PSDS))
@pytest.mark.parametrize("k", [3.0, 5.0, 7.3])
def test_narrowband_closed_form(case, k):
    """D = nu0+ (sqrt2 sigma)^k Gamma(1 + k/2) / C (Bendat 1964), moments by hand."""
    f, psd = PSDS[case]
    w = 2 * np.pi * f
    m0, m2 = np.trapezoid(psd, f), np.trapezoid(w ** 2 * psd, f)
    nu0 = np.sqrt(m2 / m0) / (2 * np.pi)
    expected = nu0 * (np.sqrt(2 * m0)) ** k * gamma(1 + k / 2) / 1e14
    assert damage_rate(f, psd, k=k, C=1e14, method="narrowband") == pytest.approx(
        expected, rel=1e-12)


@pytest.mark.reference(
    source="FLife (independent library)",
    quantity="amplitude PDF (narrowband, Dirlik, Zhao–Baker)",
    tolerance="atol 1e-6 of the peak")
@pytest.mark.parametrize("case", sorted(PSDS))
@pytest.mark.parametrize("method, cls", [("narrowband", FLife.Narrowband),
                                         ("dirlik", FLife.Dirlik),
                                         ("zhao_baker", FLife.ZhaoBaker)])
def test_amplitude_pdf_equals_flife(case, method, cls):
    f, psd = PSDS[case]
    sd = FLife.SpectralData(input={"PSD": psd, "f": f})
    s = np.linspace(0.0, 8.0 * np.sqrt(sd.moments[0]), 400)
    ref = cls(sd).get_PDF(s)
    np.testing.assert_allclose(amplitude_pdf(s, f, psd, method), ref, rtol=0,
                               atol=1e-6 * ref.max())


@pytest.mark.parametrize("case", sorted(PSDS))
@pytest.mark.parametrize("method", rv.fatigue.METHODS)
def test_pdf_is_normalised_and_reproduces_the_damage(case, method):
    """rate * integral s^k p(s) ds / C equals the method's damage (quadrature of the PDF).

    For Tovo–Benasciutti this fixes what PDF the closed form D = [b + (1-b) alpha2^(k-1)] D_NB
    implies: b narrow-band cycles at nu0 plus (1-b) range-counted cycles at nu_p (a share-b
    Rayleigh mixture taken at nu0 alone, as FLife's get_PDF, would give alpha2^k instead)."""
    f, psd = PSDS[case]
    dist = cycle_distribution(f, psd, method, k=K)
    sigma = np.sqrt(np.trapezoid(psd, f))

    def pdf(s):
        return dist.pdf(np.atleast_1d(s))[0]

    top = 40.0 * sigma
    mass = integrate.quad(pdf, 0.0, top, limit=200, points=[sigma, 5 * sigma])[0]
    moment = integrate.quad(lambda s: s ** K * pdf(s), 0.0, top, limit=200,
                            points=[sigma, 5 * sigma])[0]
    assert mass == pytest.approx(1.0, rel=1e-8)
    assert dist.rate * moment / C == pytest.approx(
        damage_rate(f, psd, k=K, C=C, method=method), rel=1e-7)


@pytest.mark.parametrize("method", rv.fatigue.METHODS)
def test_leading_axes_are_designs(method):
    stack = np.stack([PSDS[c][1] for c in ("narrow", "broad", "bimodal")])
    stack = np.stack([stack, 2.0 * stack])                    # (2, 3, nf)
    D = damage_rate(F, stack, k=K, C=C, method=method)
    assert D.shape == (2, 3)
    for i, c in enumerate(("narrow", "broad", "bimodal")):
        assert D[0, i] == pytest.approx(damage_rate(F, PSDS[c][1], k=K, C=C, method=method),
                                        rel=1e-13)
    # stress x sqrt2 -> damage x 2^(k/2) (every method is homogeneous of degree k in sigma)
    np.testing.assert_allclose(D[1], 2 ** (K / 2) * D[0], rtol=1e-12)


@pytest.mark.parametrize("method", rv.fatigue.METHODS)
def test_single_spectral_line_is_the_narrowband_limit(method):
    """A Gaussian process with one spectral line is a sinusoid with Rayleigh amplitude: every
    method's undefined constants (alpha2 = 1) give way to the narrow-band result."""
    psd = np.zeros(F.size)
    psd[500] = 4.0
    expected = damage_rate(F, psd, k=3.0, C=1e10, method="narrowband")
    assert damage_rate(F, psd, k=3.0, C=1e10, method=method) == pytest.approx(expected,
                                                                              rel=1e-9)


@pytest.mark.parametrize("method", rv.fatigue.METHODS)
def test_zero_psd_does_no_damage(method):
    stack = np.stack([np.zeros(F.size), PSDS["broad"][1]])
    D = damage_rate(F, stack, k=3.0, C=1e10, method=method)
    assert D[0] == 0.0 and D[1] > 0.0


def test_bad_input_names_the_parameter():
    f, psd = PSDS["broad"]
    with pytest.raises(ValueError, match="method: must be one of"):
        damage_rate(f, psd, k=3.0, C=1e10, method="rainflow")
    with pytest.raises(ValueError, match="k, C: both are needed"):
        damage_rate(f, psd, k=3.0)
    with pytest.raises(ValueError, match="curve: give either"):
        damage_rate(f, psd, k=3.0, C=1.0, curve=SNCurve(1.0, 3.0))
    with pytest.raises(ValueError, match="psd: must be >= 0"):
        damage_rate(f, -psd, k=3.0, C=1e10)
    with pytest.raises(ValueError, match="psd: last axis must match f"):
        damage_rate(f[:-1], psd, k=3.0, C=1e10)
    with pytest.raises(ValueError, match="k: must be > 0, got -3"):
        damage_rate(f, psd, k=-3.0, C=1e10)
    with pytest.raises(ValueError, match="k: the Wirsching-Light correction"):
        cycle_distribution(f, psd, "wirsching_light")
    with pytest.raises(ValueError, match="psd: contains NaN"):
        damage_rate(f, np.full(f.size, np.nan), k=3.0, C=1e10)


def test_a_divergent_peak_rate_is_flagged_not_hidden():
    """An oscillator's displacement under white noise (PSD ~ f^-4) has lambda_4 = inf: the
    peak rate, and with it Dirlik's damage, depends on where the grid ends -> a warning. The
    narrow-band method needs lambda_2 only, which converges on this grid."""
    f = np.linspace(0.1, 2000.0, 40000)
    psd = 1.0 / (1.0 + (f / 5.0) ** 2) ** 2
    with pytest.warns(rv.warnings.VarianceTruncationWarning, match="lambda_4 diverges"):
        damage_rate(f, psd, k=3.0, C=1e10, method="dirlik")
    damage_rate(f, psd, k=3.0, C=1e10, method="narrowband")
