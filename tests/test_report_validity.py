"""The report's validity flags: DLC, lift-off and stroke exceedance against the thresholds,
checked against scipy.stats and against the ride indices of a real analysis."""

from types import SimpleNamespace as NS

import numpy as np
import pytest
from scipy import stats

import randvib as rv
from randvib.report.validity import DEFAULT_THRESHOLDS, assess, stroke_exceedance

TH = {"max_dlc": 0.333, "max_liftoff_probability": 1e-3}


@pytest.mark.parametrize("sigma, limit", [(0.01, 0.03), (0.02, 0.08), (0.05, 0.01),
                                          (1e-3, 0.08)])
def test_stroke_exceedance_is_the_gaussian_two_sided_tail(sigma, limit):
    """P(|s| > L) = 2 (1 - Phi(L / sigma)) for a zero-mean Gaussian stroke."""
    want = 2.0 * stats.norm.sf(limit / sigma)
    assert stroke_exceedance(sigma, limit) == pytest.approx(want, rel=1e-12, abs=1e-300)


@pytest.mark.parametrize("sigma, want", [(0.0, 0.0), (np.inf, 1.0), (np.nan, 1.0)])
def test_stroke_exceedance_limits(sigma, want):
    assert stroke_exceedance(sigma, 0.05) == want


def _ri(dlc, stroke=None):
    return NS(dlc=dlc, liftoff_probability={w: float(stats.norm.cdf(-1.0 / d))
                                            for w, d in dlc.items()},
              stroke_rms=stroke or {})


@pytest.mark.parametrize("dlc, n_flags", [
    ({"FL": 0.2, "RL": 0.25}, 0),                 # lift-off Phi(-4) = 3e-5
    ({"FL": 0.31, "RL": 0.2}, 0),                 # lift-off Phi(-3.23) = 6.3e-4
    ({"FL": 0.325, "RL": 0.2}, 1),                # DLC inside, lift-off 1.05e-3 outside
    ({"FL": 0.2, "RL": 0.34}, 2),                 # both outside
])
def test_flags_against_the_default_thresholds(dlc, n_flags):
    v = assess(_ri(dlc), TH)
    largest = max(dlc.values())
    expected = int(largest > TH["max_dlc"]) + int(stats.norm.cdf(-1 / largest)
                                                   > TH["max_liftoff_probability"])
    assert len(v.flags) == expected == n_flags
    assert v.valid == (n_flags == 0)


def test_thresholds_are_inclusive():
    assert assess(_ri({"FL": 0.25}), {"max_dlc": 0.25, "max_liftoff_probability": 0.5}).valid
    p = float(stats.norm.cdf(-1 / 0.25))
    assert assess(_ri({"FL": 0.25}), {"max_dlc": 1.0, "max_liftoff_probability": p}).valid


def test_liftoff_alone_flags_with_a_strict_threshold():
    v = assess(_ri({"FL": 0.3}), {"max_dlc": 0.5, "max_liftoff_probability": 1e-4})
    assert v.flags == ("P(lift-off) 0.000429 at FL > 0.0001",)
    assert v.liftoff == pytest.approx(stats.norm.cdf(-1 / 0.3), rel=1e-12)
    assert v.dlc_wheel == "FL" and v.liftoff_wheel == "FL"


def test_an_infinite_dlc_is_flagged_not_dropped():
    v = assess(_ri({"FL": 0.1, "RL": np.inf}), TH)
    assert not v.valid and v.dlc_wheel == "RL" and "DLC inf at RL" in v.flags[0]


def test_stroke_limit_only_when_given():
    ri = _ri({"FL": 0.1}, stroke={"FL": 0.02, "RL": 0.03})
    assert assess(ri, TH).stroke_exceedance is None
    v = assess(ri, {**TH, "stroke_limit": 0.08})
    assert v.stroke == "RL" and v.stroke_rms == 0.03
    assert v.stroke_exceedance == pytest.approx(2 * stats.norm.sf(0.08 / 0.03), rel=1e-12)
    assert v.flags == ("P(|stroke RL| > 80 mm) 0.00766 > 0.001",)
    assert assess(ri, {**TH, "stroke_limit": 0.08, "max_stroke_exceedance": 0.01}).valid


def test_missing_thresholds_take_the_defaults_and_warnings_are_kept_apart():
    v = assess(_ri({"FL": 0.1}), {}, ("GridResolutionWarning: coarse",))
    assert v.thresholds == DEFAULT_THRESHOLDS
    assert v.valid and v.warnings == ("GridResolutionWarning: coarse",)
    d = v.to_dict()
    assert d["valid"] is True and d["warnings"] == ["GridResolutionWarning: coarse"]


def test_on_a_real_analysis_the_liftoff_is_phi_of_minus_one_over_dlc():
    """The heavy vehicle on class D at 80 km/h (every wheel leaves the road often): flagged on
    both counts; the lift-off probability is the Gaussian tail of the largest DLC."""
    road = rv.road.ISO8608("D", n_min=0.011, n_max=2.83)
    ri = rv.ride_indices(rv.vehicles.full_car(), road, speed=80 / 3.6,
                         coherence=rv.road.Isotropic())
    v = assess(ri, TH)
    assert v.dlc == max(ri.dlc.values()) > TH["max_dlc"]
    assert v.liftoff == pytest.approx(stats.norm.cdf(-1.0 / v.dlc), rel=1e-9)
    assert len(v.flags) == 2 and not v.valid
