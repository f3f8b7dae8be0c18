"""The report's layered-pavement section: its numbers are those of the pavement API on the
report's reference case; the damage follows the Asphalt Institute laws in closed form for a
Gaussian strain (checked by quadrature here); bad [pavement] keys are named."""

import numpy as np
import pytest
from scipy import integrate, stats

import randvib as rv
from randvib.pavement.damage import ASPHALT_INSTITUTE_FATIGUE, ASPHALT_INSTITUTE_RUTTING
from randvib.pavement.layered import presets
from randvib.report import build_report, render_html
from randvib.report.layered import layered_frequencies
from randvib.specs import SpecError, parse_spec

SPEC = """
title = "layered"
[vehicle]
model = "passenger_car"
[road]
model = "ISO8608"
classes = ["C"]
[analysis]
speed_kmh = [72.0]
[pavement]
type = "layered"
{extra}
"""


@pytest.fixture(scope="module")
def report():
    spec = parse_spec(SPEC.format(extra="points = 7"), source="layered.toml")
    return build_report(spec, figures=True)


def test_strains_under_the_wheels_are_the_api_s(report):
    p = report.pavement
    car = rv.vehicles.passenger_car()
    road = rv.road.ISO8608("C")
    f = layered_frequencies(car, road, 20.0)
    assert f[0] == 0.5 and f[-1] == 80.0 and f.size >= 96      # no n_max: up to 80 Hz
    res = rv.analyze(car, road, 20.0, f)
    pav = presets.three_layer_asphalt()
    left = [w for w in car.wheels if w.y > 0]
    assert [r["wheel"] for r in p["wheels"]] == [w.name for w in left]
    for row, w in zip(p["wheels"], left, strict=True):
        mr = rv.pavement.moving_response(pav, res, [w.x], y=w.y, quantity="strain_x",
                                         layer="AC", check=False)
        assert row["strain_t_mean"] == pytest.approx(mr.mean[0], rel=1e-12)
        assert row["strain_t_std"] == pytest.approx(mr.std[0], rel=1e-12)
    assert p["speed"] == pytest.approx(20.0) and p["road"] == "class C"
    assert len(p["x"]) == 7 and p["verdict"].startswith("passed")


def _gaussian_damage(mean, std, b, coefficient):
    """E[max(eps, 0)^b] * coefficient by quadrature over the Gaussian."""
    pdf = stats.norm(mean, std).pdf
    val = integrate.quad(lambda e: e**b * pdf(e), 0.0, mean + 12 * std, epsabs=0,
                         epsrel=1e-11, points=[mean])[0]
    return coefficient * val


def test_damage_per_pass_from_the_laws_by_quadrature(report):
    """Asphalt Institute (1982): N_f = 0.0796 eps_t^-3.291 |E*|^-0.854 (|E*| in psi),
    N_d = 1.365e-9 eps_c^-4.477; one pass of a wheel with a Gaussian strain does
    E[eps_+^b] / (N coefficient) of damage."""
    p = report.pavement
    E_psi = p["modulus"] / 6894.757293168361
    for row in p["wheels"]:
        fat = _gaussian_damage(row["strain_t_mean"], row["strain_t_std"], 3.291,
                               E_psi**0.854 / 0.0796)
        rut = _gaussian_damage(-row["strain_v_mean"], row["strain_v_std"], 4.477,
                               1.0 / 1.365e-9)
        assert row["fatigue"] == pytest.approx(fat, rel=1e-8)
        assert row["rutting"] == pytest.approx(rut, rel=1e-8)
    assert p["fatigue_per_pass"] == pytest.approx(sum(r["fatigue"] for r in p["wheels"]))
    assert ASPHALT_INSTITUTE_FATIGUE.f2 == 3.291 and ASPHALT_INSTITUTE_RUTTING.f5 == 4.477
    # roughness adds damage, less than the fourth-power law's (1 + 6 s² + 3 s⁴) at DLC ~ 0.1
    assert 1.0 < p["fatigue_dynamic_factor"] < p["rutting_dynamic_factor"] < 1.5


def test_asphalt_modulus_is_taken_at_the_stated_frequency(report):
    pav = presets.three_layer_asphalt()
    expected = abs(complex(pav.layers[0].modulus(2 * np.pi * 10.0)))
    assert report.pavement["modulus"] == pytest.approx(expected, rel=1e-12)


def test_the_page_has_the_section(report):
    html = render_html(report)
    assert "Layered pavement in the moving frame" in html
    assert "Asphalt Institute (1982) fatigue" in html and "rutting damage" in html
    assert "pavement" in report.figures


@pytest.mark.parametrize("extra,match", [
    ('preset = "kenlayer"', "pavement.preset"),
    ('asphalt_layer = "SAC-16"', None),
    ('viscoelastic = "yes"', "pavement.viscoelastic"),
    ('EI = 1e7', "pavement.EI: unknown key for type = 'layered'"),
    ('points = 2', "pavement.points"),
    ('damage_frequency = -1.0', "pavement.damage_frequency"),
])
def test_bad_layered_keys_are_named(extra, match):
    if match is None:            # a layer the preset does not have: named at build time
        spec = parse_spec(SPEC.format(extra=extra), source="layered.toml")
        with pytest.raises(ValueError, match="pavement.asphalt_layer: no layer 'SAC-16'"):
            build_report(spec, figures=False)
        return
    with pytest.raises(SpecError, match=match):
        parse_spec(SPEC.format(extra=extra), source="layered.toml")


def test_x_min_beyond_the_default_x_max_is_named():
    spec = parse_spec(SPEC.format(extra="x_min = 50.0"), source="layered.toml")
    with pytest.raises(ValueError, match="pavement.x_min: must be below x_max"):
        build_report(spec, figures=False)


def test_viscoelastic_only_with_the_three_layer_preset():
    extra = 'preset = "heavy_vehicle_paper_structure"\nviscoelastic = true'
    with pytest.raises(SpecError, match="only for preset = 'three_layer_asphalt'"):
        parse_spec(SPEC.format(extra=extra), source="layered.toml")


def test_beam_pavement_specs_still_read_with_and_without_type():
    base = SPEC.replace('type = "layered"\n', "")
    beam = "EI = 2e7\nm = 500.0\nk = 5e7\nc = 1e5"
    for text in (base.format(extra=beam), base.format(extra='type = "beam"\n' + beam)):
        spec = parse_spec(text, source="beam.toml")
        assert spec.pavement["type"] == "beam" and spec.pavement["EI"] == 2e7
