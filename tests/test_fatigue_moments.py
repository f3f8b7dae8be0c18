"""Spectral moments, Rice rates and bandwidth parameters against closed forms."""

import numpy as np
import pytest

from randvib.fatigue import spectral_moments
from randvib.warnings import VarianceTruncationWarning


@pytest.mark.reference(
    source="closed forms of band-limited white noise; Rice (1944) [rice1944] rates",
    quantity="spectral moments, ν0, νp, α1, α2",
    tolerance="rtol 1e-5")
@pytest.mark.parametrize("a, b", [(0.0, 10.0), (5.0, 6.0), (2.0, 40.0)])
def test_band_limited_white_noise_closed_forms(a, b):
    """G = 1 on [a, b] Hz: lambda_i = (2 pi)^i (b^(i+1) - a^(i+1)) / (i + 1)."""
    f = np.linspace(a, b, 400_001)
    top = np.linspace(b * (1 + 1e-12), 1.2 * b, 50)     # zero above the band
    f = np.concatenate([f, top])
    G = np.where(f <= b, 1.0, 0.0)
    m = spectral_moments(f, G)
    lam = {i: (2 * np.pi) ** i * (b ** (i + 1) - a ** (i + 1)) / (i + 1) for i in (0, 1, 2, 4)}
    for i, got in ((0, m.m0), (1, m.m1), (2, m.m2), (4, m.m4)):
        assert got == pytest.approx(lam[i], rel=1e-5)
    assert m.nu0 == pytest.approx(np.sqrt(lam[2] / lam[0]) / (2 * np.pi), rel=1e-5)
    assert m.nu_p == pytest.approx(np.sqrt(lam[4] / lam[2]) / (2 * np.pi), rel=1e-5)
    assert m.alpha2 == pytest.approx(lam[2] / np.sqrt(lam[0] * lam[4]), rel=1e-5)
    assert m.alpha1 == pytest.approx(lam[1] / np.sqrt(lam[0] * lam[2]), rel=1e-5)
    if a == 0.0:      # white noise from 0: alpha2 = sqrt(5)/3 (limit of an ideal low-pass)
        assert m.alpha2 == pytest.approx(np.sqrt(5.0) / 3.0, rel=1e-5)


def test_leading_axes_and_vanishing_psd():
    f = np.linspace(0.0, 20.0, 401)
    G = np.stack([np.where(f < 10, 1.0, 0.0), np.zeros(f.size)])
    m = spectral_moments(f, G)
    assert m.m0.shape == (2,)
    assert m.nu0[1] == 0.0 and m.nu_p[1] == 0.0 and m.alpha2[1] == 0.0
    assert set(m.as_dict()) == {"m0", "m1", "m2", "m4", "nu0", "nu_p", "alpha1", "alpha2"}


def test_slowly_decaying_psd_warns_that_the_peak_rate_is_grid_dependent():
    """A displacement PSD ~ f^-4 (an oscillator under white noise) has a divergent lambda_4:
    the peak rate is infinite in theory, so the finite-grid value must come with a warning."""
    f = np.linspace(0.1, 2000.0, 40000)
    G = 1.0 / (1.0 + (f / 5.0) ** 2) ** 2
    with pytest.warns(VarianceTruncationWarning, match="lambda_4 diverges"):
        spectral_moments(f, G)
    spectral_moments(f, G, check_order=2)            # lambda_2: 0.3 % beyond, no warning
    steep = 1.0 / (1.0 + (f / 5.0) ** 2) ** 5        # ~ f^-10: lambda_4 converges
    spectral_moments(f, steep)


def test_bad_input_names_the_parameter():
    f = np.linspace(0.0, 10.0, 11)
    with pytest.raises(ValueError, match="f: must be strictly increasing"):
        spectral_moments(f[::-1], np.ones(11))
    with pytest.raises(ValueError, match="f: needs at least two"):
        spectral_moments([1.0], [1.0])
    with pytest.raises(ValueError, match="psd: last axis must match f"):
        spectral_moments(f, np.ones((11, 3)))
