"""Ride indices: ISO 2631-1 weightings, Gaussian load statistics, and the index pipeline."""

import json

import numpy as np
import pytest
from scipy import integrate, stats

import randvib as rv
from randvib.ride import (
    comfort_reaction,
    damage_factor,
    liftoff_probability,
    weighted_rms,
    weighting,
)


def test_iso2631_spot_values_from_design():
    assert abs(weighting("Wk", 4.0)) == pytest.approx(0.967, abs=5e-4)
    assert abs(weighting("Wd", 1.0)) == pytest.approx(1.011, abs=5e-4)


@pytest.mark.parametrize("name, f, table", [
    ("Wk", 0.5, 0.418), ("Wk", 1.0, 0.482), ("Wk", 2.0, 0.531), ("Wk", 5.0, 1.039),
    ("Wk", 10.0, 0.988), ("Wk", 31.5, 0.405), ("Wk", 63.0, 0.186),
    ("Wd", 2.0, 0.890), ("Wd", 4.0, 0.512), ("Wd", 10.0, 0.202),
])
def test_iso2631_table3_values(name, f, table):
    """ISO 2631-1:1997 Table 3 weighting factors (x1000 in the standard)."""
    assert abs(weighting(name, f)) == pytest.approx(table, abs=1.5e-3)


def test_weighting_band_limits():
    assert abs(weighting("Wk", 0.01)) < 1e-3
    assert abs(weighting("Wk", 2000.0)) < 1e-2
    with pytest.raises(ValueError, match="unknown weighting 'Wz'"):
        weighting("Wz", 1.0)


def test_weighted_rms_of_a_sinusoid():
    """A narrow band of variance A²/2 at 4 Hz has a_w = |Wk(4)| A / sqrt 2."""
    A = 1.3
    f = np.linspace(3.999, 4.001, 201)
    g = np.full(f.size, (A ** 2 / 2) / 0.002)
    assert weighted_rms(f, g, "Wk") == pytest.approx(abs(weighting("Wk", 4.0)) * A / np.sqrt(2),
                                                     rel=1e-6)


@pytest.mark.parametrize("psd, match", [
    (np.r_[np.ones(9), np.nan], r"psd: contains NaN"),
    (-np.ones(10), r"psd: a PSD is never negative, got psd\[0\]=-1\.0"),
    (np.ones(9), r"psd: expected shape \(10,\)"),
])
def test_weighted_rms_refuses_a_bad_psd(psd, match):
    """(A NaN gave a NaN a_w, a negative PSD numpy's 'invalid value in sqrt'.)"""
    with pytest.raises(ValueError, match=match):
        weighted_rms(np.geomspace(1.0, 10.0, 10), psd, "Wk")


def test_ride_indices_of_a_model_without_accelerations_have_no_comfort_reaction():
    """(A missing a_w was passed on as NaN and read as "extremely uncomfortable".)"""
    res = rv.analyze(rv.vehicles.quarter_car(), rv.road.ISO8608("C", n_min=0.011,
                                                                n_max=2.83), 20.0,
                     outputs=["stroke.W", "tire.W.force"])
    ri = rv.RideIndices.from_analysis(res)
    assert ri.weighted_accel_rms is None and ri.comfort == "n/a"


@pytest.mark.parametrize("s", [0.05, 0.2, 0.5])
def test_fourth_power_damage_factor_is_gaussian_moment(s):
    """E[P⁴] = P0⁴ (1 + 6 s² + 3 s⁴) for P ~ N(P0, (s P0)²)."""
    P0 = 40e3
    m4 = stats.norm(loc=P0, scale=s * P0).expect(lambda x: x ** 4)
    assert damage_factor(s) == pytest.approx(m4 / P0 ** 4, rel=1e-9)


@pytest.mark.parametrize("s", [0.1, 0.3, 1.0])
def test_liftoff_probability_is_gaussian_tail(s):
    assert liftoff_probability(s) == pytest.approx(stats.norm.cdf(-1.0 / s), rel=1e-12)


def test_comfort_reactions():
    assert comfort_reaction(0.2) == "not uncomfortable"
    assert comfort_reaction(0.5) == "a little uncomfortable"
    assert comfort_reaction(0.9) == "fairly uncomfortable"
    assert comfort_reaction(1.2) == "uncomfortable"
    assert comfort_reaction(2.0) == "very uncomfortable"
    assert comfort_reaction(3.0) == "extremely uncomfortable"


def test_ride_indices_quarter_car_against_closed_form(wide_grid):
    ms, mu, ks, cs, kt = 400.0, 40.0, 20e3, 1.5e3, 200e3
    car = rv.vehicles.quarter_car(ms=ms, mu=mu, ks=ks, cs=cs, kt=kt, ct=0.0)
    road, v = rv.road.ISO8608("B"), 25.0
    ri = rv.ride_indices(car, road, speed=v, f=wide_grid)
    Sv = np.pi * road.Gd0 * road.n0 ** 2 * v
    assert ri.stroke_rms["W"] == pytest.approx(np.sqrt(np.pi * Sv * (ms + mu) / cs), rel=1e-4)
    P0 = (ms + mu) * rv.vehicle.G_ACCEL
    assert ri.static_load["W"] == pytest.approx(P0, rel=1e-12)
    assert ri.dlc["W"] == pytest.approx(ri.tire_force_rms["W"] / P0, rel=1e-12)
    assert ri.damage_factor["W"] == pytest.approx(1 + 6 * ri.dlc["W"] ** 2 + 3 * ri.dlc["W"] ** 4)
    json.dumps(ri.to_dict())
    text = ri.summary()
    assert "DLC" in text and "stroke" in text


def test_ride_indices_full_car_fields():
    car = rv.vehicles.full_car()
    road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    ri = rv.ride_indices(car, road, speed=20.0, coherence=rv.road.Isotropic())
    assert set(ri.stroke_rms) == {"FL", "FR", "RL", "RR"}
    assert ri.seat_accel_rms is not None and ri.roll_accel_rms > 0 and ri.pitch_accel_rms > 0
    assert ri.weighted_at == "seat"
    # weighted <= unweighted since |Wk| <= 1.04 and most energy sits where |Wk| < 1
    assert ri.weighted_accel_rms < 1.05 * ri.seat_accel_rms
    # symmetric vehicle on a statistically symmetric road: left = right
    assert ri.dlc["FL"] == pytest.approx(ri.dlc["FR"], rel=1e-9)


def test_ride_indices_accepts_analysis_and_requires_road():
    res = rv.analyze(rv.vehicles.walking_beam(), rv.road.ISO8608("B", n_max=3.0), 20.0,
                     coherence=rv.road.Isotropic())
    ri = rv.ride_indices(res)
    assert ri.tire_force_rms["R"] == pytest.approx(res.rms("tire.R.force"), rel=1e-12)
    with pytest.raises(ValueError, match="road: a road PSD model is required"):
        rv.ride_indices(rv.vehicles.quarter_car())


def test_integrated_gaussian_fourth_moment_numerically():
    # independent check of the closed form by quadrature
    s = 0.3
    val, _ = integrate.quad(lambda x: (1 + s * x) ** 4 * stats.norm.pdf(x), -12, 12)
    assert damage_factor(s) == pytest.approx(val, rel=1e-10)
