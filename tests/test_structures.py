"""Modal beams against closed forms: Euler–Bernoulli frequencies, the static point-load
deflection of a simply supported beam, mass-normalised modes, Rayleigh damping and the
beam on a Winkler foundation."""

import numpy as np
import pytest
from scipy.integrate import quad

from randvib.timedomain import FiniteBeamOnFoundation, SimplySupportedBeam


def point_load_deflection(P, a, x, L, EI):
    """Simply supported beam, load P at a (b = L - a), deflection at x <= a (down +):
    P b x (L² - b² - x²) / (6 L EI) (e.g. Roark's Formulas for Stress and Strain, Table 8.1,
    case 1e); the mirrored form for x > a."""
    b = L - a
    if x <= a:
        return P * b * x * (L ** 2 - b ** 2 - x ** 2) / (6 * L * EI)
    return point_load_deflection(P, L - a, L - x, L, EI)


@pytest.mark.reference(
    source="Roark's Formulas for Stress and Strain, Table 8.1 case 1e",
    quantity="static deflection of a simply supported beam by its 60-mode series",
    tolerance="rtol 1e-5")
@pytest.mark.parametrize("a, x", [(10.0, 10.0), (10.0, 4.0), (6.0, 15.0), (17.5, 2.0)])
def test_static_deflection_converges_to_the_point_load_closed_form(a, x):
    """The modal series sum_k phi_k(x) phi_k(a) P / w_k² is the Fourier series of the static
    influence line; its truncation error falls as k^-4 (60 modes: < 1e-5)."""
    L, EI, P = 20.0, 3e9, 1e5
    beam = SimplySupportedBeam(L=L, EI=EI, m=4000.0, n_modes=60)
    got = beam.static_deflection([x], [P], [a])[0]
    assert got == pytest.approx(point_load_deflection(P, a, x, L, EI), rel=1e-5)


def test_modes_are_mass_normalised_and_frequencies_follow_euler_bernoulli():
    """int_0^L m phi_j phi_k dx = delta_jk; f_k = (k pi / L)² sqrt(EI/m) / (2 pi)."""
    L, EI, m = 30.0, 8e9, 6000.0
    beam = SimplySupportedBeam(L=L, EI=EI, m=m, n_modes=3)
    for j in range(3):
        for k in range(3):
            val, _ = quad(lambda s, j=j, k=k: m * beam.shapes([s])[j, 0] * beam.shapes([s])[k, 0],
                          0, L, limit=200)
            assert val == pytest.approx(float(j == k), abs=1e-10)
    k = np.arange(1, 4)
    np.testing.assert_allclose(beam.frequency_hz, (k * np.pi / L) ** 2 * np.sqrt(EI / m)
                               / (2 * np.pi), rtol=1e-14)
    assert beam.shapes([-1.0, L + 1.0]).max() == 0.0


def test_rayleigh_damping_hits_the_two_target_ratios():
    """zeta_k = a/(2 w_k) + b w_k/2 fitted to modes 1 and 2; higher modes more damped."""
    beam = SimplySupportedBeam(L=40.4, EI=2.1e11 * 0.2122, m=7706.0, rayleigh=(0.02, 0.03),
                               n_modes=4)
    np.testing.assert_allclose(beam.zeta[:2], [0.02, 0.03], rtol=1e-12)
    assert np.all(np.diff(beam.zeta[1:]) > 0)


def test_foundation_beam_frequencies_and_damping():
    """w_k² = (EI (k pi/L)^4 + k_f)/m and zeta_k = c/(2 m w_k)."""
    L, EI, m, kf, c = 12.0, 5e7, 600.0, 8e7, 2e5
    beam = FiniteBeamOnFoundation(L=L, EI=EI, m=m, k=kf, c=c, n_modes=5)
    kk = np.arange(1, 6) * np.pi / L
    w = np.sqrt((EI * kk ** 4 + kf) / m)
    np.testing.assert_allclose(beam.omega, w, rtol=1e-14)
    np.testing.assert_allclose(beam.zeta, c / (2 * m * w), rtol=1e-14)
    with pytest.raises(ValueError, match="k: must be > 0"):
        FiniteBeamOnFoundation(L=L, EI=EI, m=m, k=0.0)
