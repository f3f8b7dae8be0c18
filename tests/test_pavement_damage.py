"""Pavement damage laws on Gaussian strain statistics: exact moments, a hand-computed pass,
the fourth-power law, and the ranking of roughness classes."""

import numpy as np
import pytest
from numpy.polynomial.hermite_e import hermegauss
from scipy import integrate, stats
from scipy.special import gamma

import randvib as rv
from randvib import Spectrum
from randvib.pavement import BeamOnFoundation, damage_law, moving_response, pass_damage
from randvib.pavement.damage import (
    ASPHALT_INSTITUTE_FATIGUE,
    SHELL_RUTTING,
    expected_damage_per_pass,
    gaussian_abs_moment,
    gaussian_positive_moment,
    power_law_factor,
)

PSI = 6894.757293168361          # Pa


# ---------------------------------------------------------------------- Gaussian moments

@pytest.mark.parametrize("mu, s", [(0.0, 1.0), (1.0, 0.3), (-2.0, 1.5), (3.0, 0.0)])
def test_even_moments_are_the_polynomials(mu, s):
    """E[X²] = mu² + s², E[X⁴] = mu⁴ + 6 mu² s² + 3 s⁴, E[X⁶] = mu⁶ + 15 mu⁴ s² + 45 mu² s⁴
    + 15 s⁶ (moments of the normal distribution)."""
    exact = {2.0: mu ** 2 + s ** 2, 4.0: mu ** 4 + 6 * mu ** 2 * s ** 2 + 3 * s ** 4,
             6.0: mu ** 6 + 15 * mu ** 4 * s ** 2 + 45 * mu ** 2 * s ** 4 + 15 * s ** 6}
    for b, val in exact.items():
        assert float(gaussian_abs_moment(mu, s, b)) == pytest.approx(val, rel=1e-12)


@pytest.mark.parametrize("b", [1.0, 3.291, 4.477, 5.671])
def test_zero_mean_absolute_moment_closed_form(b):
    """E|X|^b = s^b 2^(b/2) Gamma((b+1)/2) / sqrt(pi) for X ~ N(0, s²)."""
    s = 2.5
    expected = s ** b * 2 ** (b / 2) * gamma((b + 1) / 2) / np.sqrt(np.pi)
    assert float(gaussian_abs_moment(0.0, s, b)) == pytest.approx(expected, rel=1e-13)
    assert float(gaussian_positive_moment(0.0, s, b)) == pytest.approx(expected / 2, rel=1e-12)


@pytest.mark.parametrize("b", [3.291, 4.477, 5.671])
@pytest.mark.parametrize("m", [-1.0, 0.4, 2.0, 6.0, 20.0, 40.0])
def test_non_integer_moments_against_quadrature(b, m):
    mu, s = m * 1e-4, 1e-4
    pdf = stats.norm(mu, s).pdf
    lo, hi = min(mu - 40 * s, 0.0), mu + 40 * s
    pos = integrate.quad(lambda x: x ** b * pdf(x), 0.0, hi, points=[max(mu, 0.0) + 1e-12],
                         epsabs=0, epsrel=1e-12, limit=200)[0]
    neg = integrate.quad(lambda x: (-x) ** b * pdf(x), lo, 0.0, epsabs=0, epsrel=1e-12,
                         limit=200)[0] if lo < 0 else 0.0
    assert float(gaussian_positive_moment(mu, s, b)) == pytest.approx(pos, rel=1e-9)
    assert float(gaussian_abs_moment(mu, s, b)) == pytest.approx(pos + neg, rel=1e-9)


def test_power_law_factor_is_the_fourth_power_law():
    """E[P⁴] = P0⁴ (1 + 6 s² + 3 s⁴) for a Gaussian load with dynamic load coefficient s."""
    s = np.array([0.0, 0.05, 0.1, 0.3])
    np.testing.assert_allclose(power_law_factor(s), 1 + 6 * s ** 2 + 3 * s ** 4, rtol=1e-13)


# ---------------------------------------------------------------------- the laws

def test_published_constants_and_units():
    """Asphalt Institute (1982): N_f = 0.0796 eps^-3.291 |E*|^-0.854 with |E*| in psi.
    By hand for eps_t = 200e-6, |E*| = 3 GPa = 435 113 psi:
    log10 N_f = log10 0.0796 - 3.291 log10 2e-4 - 0.854 log10 435113
              = -1.09909 + 12.17338 - 4.81537 = 6.25892  ->  N_f = 1.8149e6."""
    law = damage_law("asphalt_institute_fatigue")
    assert (law.f1, law.f2, law.f3) == (0.0796, 3.291, 0.854)
    assert float(law.cycles(200e-6, 3.0e9)) == pytest.approx(1.8149e6, rel=1e-4)
    assert float(law.cycles(200e-6, 435113.23 * PSI)) == pytest.approx(1.8149e6, rel=1e-4)
    rut = damage_law("asphalt_institute_rutting")
    assert (rut.f4, rut.f5) == (1.365e-9, 4.477)
    # Shell's subgrade strain criterion eps_c = k_s N^-0.25 (Claussen et al. 1977
    # [claussen1977], Shell 1978 [shell1978]): k_s = 2.8e-2, 2.1e-2, 1.8e-2 at 50, 85 and
    # 95 % reliability, so f4 = k_s⁴ (rounded to 3 digits) and f5 = 4
    for name, k_s in (("shell_rutting", 2.8e-2), ("shell_rutting_85", 2.1e-2),
                      ("shell_rutting_95", 1.8e-2)):
        shell = damage_law(name)
        assert shell.f4 == pytest.approx(k_s ** 4, rel=3e-3) and shell.f5 == 4.0  # 3 digits
    assert damage_law("shell_fatigue").f2 == 5.671
    with pytest.raises(ValueError, match="name: unknown damage law 'aashto'"):
        damage_law("aashto")
    with pytest.raises(ValueError, match="modulus: the Asphalt Institute"):
        expected_damage_per_pass(1e-4, 1e-5, ASPHALT_INSTITUTE_FATIGUE)
    with pytest.raises(ValueError, match="std: must be >= 0"):
        expected_damage_per_pass(1e-4, -1e-5, SHELL_RUTTING)


@pytest.mark.parametrize("modulus_unit,off_by", [("psi", None), ("MPa", 1e5), ("ksi", 1e7)])
def test_shell_fatigue_constants_go_with_psi(modulus_unit, off_by):
    """Huang's (2004) [huang2004] power-law Shell fatigue law, |E*| in psi, against the Shell
    Pavement Design Manual's own criterion (Shell 1978 [shell1978], as printed by Wang 2011,
    eq. 7-77 [wang2011]) N = [eps / ((0.856 Vb + 1.08) S^-0.36)]^-5 with S in Pa, for
    Vb = 11 %: within a factor 3.3 over 70–300 microstrain and 1–12 GPa (log10 of the ratio
    within ±0.52, mean -0.01). Reading |E*| in MPa or ksi misses by 10^5 or 10^7."""
    law = damage_law("shell_fatigue")
    assert (law.f1, law.f2, law.f3) == (0.0685, 5.671, 2.363)
    to_unit = {"psi": PSI, "MPa": 1e6, "ksi": 1e3 * PSI}[modulus_unit]
    eps, E = np.meshgrid([70e-6, 100e-6, 200e-6, 300e-6], [1e9, 2e9, 4e9, 8e9, 12e9])
    power_law = law.f1 * eps ** -law.f2 * (E / to_unit) ** -law.f3
    shell = (eps / ((0.856 * 11.0 + 1.08) * E ** -0.36)) ** -5.0
    log_ratio = np.log10(power_law / shell)
    if off_by is None:
        assert np.abs(log_ratio).max() < 0.53 and abs(log_ratio.mean()) < 0.05
        np.testing.assert_allclose([float(law.cycles(a, b)) for a, b in
                                    zip(eps.ravel(), E.ravel(), strict=True)],
                                   power_law.ravel(), rtol=1e-12)  # the code: Pa -> psi
    else:
        assert abs(log_ratio.mean() - np.log10(off_by)) < 0.6


# ---------------------------------------------------------------------- one pass by hand

EI, FIBRE, BETA_K = 2e7, 0.1, 5e7


@pytest.fixture(scope="module")
def quasi_static_pass():
    """One wheel, P0 = 40 kN, dynamic load with sigma_P = 6 kN in 0.01–0.2 Hz, at 0.05 m/s on
    a beam whose first resonance is 50 Hz: the strain under the wheel is quasi-static,
    eps = e P / (4 beta EI) (Hetényi's moment P/(4 beta) under a point load)."""
    beam = BeamOnFoundation(EI=EI, m=500.0, k=BETA_K, c=1e5, fibre=FIBRE)
    f = np.linspace(0.0, 0.3, 61)
    band = np.where((f >= 0.01) & (f <= 0.2), 1.0, 0.0)
    G = band * 6e3 ** 2 / np.trapezoid(band, f)
    spec = Spectrum(f, G, ["P"], units="N")
    return beam, spec


def test_damage_per_pass_against_a_hand_computation(quasi_static_pass):
    beam, spec = quasi_static_pass
    beta = (BETA_K / (4 * EI)) ** 0.25                         # 0.889 1/m
    per_newton = FIBRE / (4 * beta * EI)                       # strain per N under the load
    mu, s = 40e3 * per_newton, 6e3 * per_newton                # 56.2e-6, 8.43e-6
    law = SHELL_RUTTING                                        # b = 4: a polynomial by hand
    hand = (mu ** 4 + 6 * mu ** 2 * s ** 2 + 3 * s ** 4) / law.f4
    r = pass_damage(beam, spec, law, static_loads=[40e3], offsets=[0.0], speed=0.05)
    assert r.mean_strain[0] == pytest.approx(mu, rel=2e-3)
    assert r.std_strain[0] == pytest.approx(s, rel=2e-3)
    assert r.per_vehicle == pytest.approx(hand, rel=1e-2)
    # the same pass with the model's own strains: exact agreement of the damage arithmetic
    exact = (r.mean_strain[0] ** 4 + 6 * r.mean_strain[0] ** 2 * r.std_strain[0] ** 2
             + 3 * r.std_strain[0] ** 4) / law.f4
    assert r.per_vehicle == pytest.approx(exact, rel=1e-12)
    # strain proportional to load and b = 4: the fourth-power law exactly (s = DLC = 0.15)
    assert r.load_dlc[0] == pytest.approx(0.15, rel=1e-12)
    assert r.dynamic_factor == pytest.approx(r.fourth_power_factor, rel=2e-3)
    assert r.fourth_power_factor == pytest.approx(1 + 6 * 0.15 ** 2 + 3 * 0.15 ** 4, rel=1e-12)


def test_asphalt_fatigue_pass_against_gauss_hermite(quasi_static_pass):
    """Non-integer exponent: E[eps_+^3.291] against 80-point Gauss–Hermite quadrature
    (the strain is 6.7 standard deviations from zero, so the kink at 0 is irrelevant)."""
    beam, spec = quasi_static_pass
    E = 3.0e9
    r = pass_damage(beam, spec, "asphalt_institute_fatigue", modulus=E,
                    static_loads=[40e3], offsets=[0.0], speed=0.05)
    z, w = hermegauss(80)
    moment = np.sum(w * np.maximum(r.mean_strain[0] + r.std_strain[0] * z, 0) ** 3.291) \
        / np.sqrt(2 * np.pi)
    hand = moment * (E / PSI) ** 0.854 / 0.0796
    assert r.per_wheel[0] == pytest.approx(hand, rel=1e-10)
    assert r.passes_to_failure == pytest.approx(1 / hand, rel=1e-10)
    assert 1.0 < r.dynamic_factor < r.fourth_power_factor     # b = 3.291 < 4


# ---------------------------------------------------------------------- roughness and speed

@pytest.fixture(scope="module")
def roughness_speed_table():
    beam = BeamOnFoundation(EI=EI, m=500.0, k=BETA_K, c=1e5, fibre=FIBRE)
    car = rv.vehicles.quarter_car()
    f = np.geomspace(0.3, 60.0, 300)
    table = {}
    for cls in ("B", "C", "D"):
        road = rv.road.ISO8608(cls, n_min=0.011, n_max=2.83)
        for v in (10.0, 25.0):
            res = rv.analyze(car, road, v, f)
            table[cls, v] = pass_damage(beam, res, "asphalt_institute_fatigue", modulus=3e9)
    return table


def test_rougher_roads_and_higher_speeds_do_more_damage(roughness_speed_table):
    t = roughness_speed_table
    for v in (10.0, 25.0):
        d = [t[c, v].per_vehicle for c in ("B", "C", "D")]
        assert d[0] < d[1] < d[2]
        assert all(t[c, v].dynamic_factor > 1.0 for c in ("B", "C", "D"))
    # faster is more damaging on every class here (the DLC grows with speed; the beam stays
    # far below its critical speed, so the mean strain hardly changes)
    for c in ("B", "C", "D"):
        assert t[c, 25.0].per_vehicle > t[c, 10.0].per_vehicle
        assert t[c, 25.0].mean_strain[0] == pytest.approx(t[c, 10.0].mean_strain[0], rel=1e-2)
    # the dynamic load coefficient doubles from one ISO class to the next (Gd x 4)
    dlc = [t[c, 25.0].load_dlc[0] for c in ("B", "C", "D")]
    np.testing.assert_allclose(np.diff(np.log2(dlc)), [1.0, 1.0], rtol=1e-6)


def test_wheel_selection_and_bad_input(roughness_speed_table):
    beam = BeamOnFoundation(EI=EI, m=500.0, k=BETA_K, c=1e5, fibre=FIBRE)
    car = rv.vehicles.full_car()
    road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    res = rv.analyze(car, road, 20.0, np.geomspace(0.3, 60.0, 500))
    left = pass_damage(beam, res, "asphalt_institute_fatigue", modulus=3e9,
                       wheels=["FL", "RL"])
    assert left.wheels == ("FL", "RL")
    assert left.per_vehicle == pytest.approx(left.per_wheel.sum(), rel=1e-14)
    # the default on a beam is one track (all four wheels on one beam made the damage per
    # vehicle 12.5 times larger)
    default = pass_damage(beam, res, "asphalt_institute_fatigue", modulus=3e9)
    assert default.wheels == ("FL", "RL")
    assert default.per_vehicle == pytest.approx(left.per_vehicle, rel=1e-12)
    with pytest.raises(ValueError, match="wheels: unknown"):
        pass_damage(beam, res, "shell_rutting", wheels=["XX"])
    with pytest.raises(ValueError, match="static_loads, offsets, speed: required"):
        pass_damage(beam, res.contact_force_spectrum(), "shell_rutting")
    with pytest.raises(ValueError, match="wheels: selects the wheels of an Analysis"):
        pass_damage(beam, res.contact_force_spectrum(), "shell_rutting", static_loads=[1.0] * 4,
                    offsets=[0.0] * 4, speed=20.0, wheels=["FL"])
    with pytest.raises(TypeError, match="source: must be an Analysis or a force Spectrum"):
        pass_damage(beam, 3.0, "shell_rutting")


@pytest.fixture(scope="module")
def layered_case():
    from randvib.pavement.layered import presets
    from randvib.report.layered import layered_frequencies

    car, road = rv.vehicles.quarter_car(), rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    res = rv.analyze(car, road, 20.0, layered_frequencies(car, road, 20.0))
    return presets.three_layer_asphalt(), res


@pytest.mark.parametrize(("law", "quantity", "layer", "sense"), [
    ("asphalt_institute_fatigue", "strain_x", "AC", 1.0),
    ("asphalt_institute_rutting", "strain_z", "subgrade", -1.0),
])
def test_layered_pass_damage_takes_the_law_s_strain_and_sense(layered_case, law, quantity,
                                                                layer, sense):
    """It used to fail ("layer: give the layer"; ``layer=`` was not accepted). The damage
    is the law applied to the moving response under the wheel, the subgrade's vertical
    strain (tension +) turned compression-positive for rutting: fed as is, the rutting
    damage was 2.4e-14 instead of about 5e-7."""
    pav, res = layered_case
    kw = {"modulus": 3e9} if "fatigue" in law else {}
    r = pass_damage(pav, res, law, **kw)
    mr = moving_response(pav, res, [0.0], quantity=quantity, layer=layer)
    assert r.mean_strain[0] == pytest.approx(sense * mr.mean[0], rel=1e-12)
    assert r.std_strain[0] == pytest.approx(mr.std[0], rel=1e-12)
    expected = expected_damage_per_pass(sense * mr.mean, mr.std, damage_law(law), **kw)
    assert r.per_vehicle == pytest.approx(float(expected[0]), rel=1e-12)
    wrong_sense = expected_damage_per_pass(-sense * mr.mean, mr.std, damage_law(law), **kw)
    assert r.mean_strain[0] > 0 and r.per_vehicle > 1e3 * float(wrong_sense[0])
    with pytest.raises(ValueError, match="layer: only a LayeredPavement has layers"):
        pass_damage(BeamOnFoundation(EI=EI, m=500.0, k=BETA_K, c=1e5, fibre=FIBRE), res,
                    law, layer=0, **kw)
