"""ISO 2631-1:1997 relations: weightings, VDV, Annex B caution zone, Annex C, total values."""

import numpy as np
import pytest

import randvib as rv
from randvib import iso2631
from randvib.iso2631 import (
    caution_zone_rms,
    caution_zone_vdv,
    combined_vdv,
    comfort_reactions,
    estimated_vdv,
    health_guidance,
    overall_vibration_total_value,
    seat_vibration_total_value,
    vdv_for_exposure,
    vibration_total_value,
    weighting,
)
from randvib.spectra import Spectrum

H8 = 8 * 3600.0


def test_ride_keeps_the_moved_names():
    assert rv.ride.weighting is iso2631.weighting
    assert rv.ride.WEIGHTINGS is iso2631.WEIGHTINGS
    assert rv.ride.comfort_reaction is iso2631.comfort_reaction
    assert rv.ride.COMFORT_SCALE is iso2631.COMFORT_SCALE


@pytest.mark.reference(
    source="ISO 2631-1:1997 [iso2631] Table 3",
    quantity="|Wk(4 Hz)| = 0.967 and |Wd(1 Hz)| = 1.011",
    tolerance="atol 5e-4")
def test_spot_values_table_3():
    """ISO 2631-1:1997 Table 3: Wk(4 Hz) = 0.967, Wd(1 Hz) = 1.011."""
    assert abs(weighting("Wk", 4.0)) == pytest.approx(0.967, abs=5e-4)
    assert abs(weighting("Wd", 1.0)) == pytest.approx(1.011, abs=5e-4)


@pytest.mark.reference(
    source="ISO 2631-1:1997 [iso2631] Annex A (filter parameters)",
    quantity="transition filter of We at f equals that of Wd at 2 f",
    tolerance="rtol 1e-12")
def test_we_is_wd_shifted_one_octave_down():
    """Annex A: We and Wd share Q4 = 0.63 with f3 = f4 = 1 Hz vs 2 Hz, so their transition
    filters satisfy Ht_We(f) = Ht_Wd(2 f) (the band-limiting filters are common)."""
    f = np.geomspace(0.5, 40.0, 50)

    def band(x):
        s = 2j * np.pi * x
        w1, w2 = 2 * np.pi * 0.4, 2 * np.pi * 100.0
        return (s ** 2 / (s ** 2 + np.sqrt(2) * w1 * s + w1 ** 2)
                * w2 ** 2 / (s ** 2 + np.sqrt(2) * w2 * s + w2 ** 2))

    np.testing.assert_allclose(weighting("We", f) / band(f),
                               weighting("Wd", 2 * f) / band(2 * f), rtol=1e-12)


@pytest.mark.reference(
    source="ISO 2631-1:1997 [iso2631] estimated VDV, by hand",
    quantity="eVDV = 1.4 a_w T^¼ of 0.5 m/s² over 8 h = 9.1190 m/s^1.75",
    tolerance="atol 1e-4")
def test_estimated_vdv_hand_value():
    """eVDV = 1.4 a_w T^¼: 1.4 x 0.5 x 28800^¼ = 0.7 x 13.02714 = 9.1190 m/s^1.75."""
    assert estimated_vdv(0.5, H8) == pytest.approx(9.1190, abs=1e-4)


@pytest.mark.parametrize("n", [2, 3, 16])
def test_vdv_of_repeated_periods(n):
    """Fourth-power summation (clause 6.3.2): n equal periods give n^¼ VDV, which is the
    T^¼ scaling of vdv_for_exposure."""
    assert combined_vdv([1.7] * n) == pytest.approx(1.7 * n ** 0.25, rel=1e-12)
    assert vdv_for_exposure(1.7, 60.0, n * 60.0) == pytest.approx(1.7 * n ** 0.25, rel=1e-12)


def test_caution_zone_rms_hand_values():
    """Eq. B.1 through 0.43 and 0.86 m/s² at 8 h: for a_w = 1 m/s² the zone is entered at
    8 h x 0.43² = 1.4792 h and left at 8 h x 0.86² = 5.9168 h."""
    z = caution_zone_rms(1.0)
    assert z.enter_s / 3600 == pytest.approx(1.4792, abs=1e-4)
    assert z.leave_s / 3600 == pytest.approx(5.9168, abs=1e-4)
    assert caution_zone_rms(0.43).enter_s == pytest.approx(H8, rel=1e-12)
    assert caution_zone_rms(0.86).leave_s == pytest.approx(H8, rel=1e-12)


def test_caution_zone_vdv_hand_values():
    """B.2 form with VDV 8.5 and 17 m/s^1.75: for eVDV = 1.4 x 1 m/s² x T^¼ the zone is
    entered at (8.5/1.4)⁴ = 1358.8 s and left at (17/1.4)⁴ = 21741 s."""
    z = caution_zone_vdv(estimated_vdv(1.0, 600.0), 600.0)
    assert z.enter_s == pytest.approx(1358.8, abs=0.1)
    assert z.leave_s == pytest.approx(21741.2, abs=0.1)
    # a measured VDV of 8.5 over one hour enters the zone after exactly that hour
    assert caution_zone_vdv(8.5, 3600.0).enter_s == pytest.approx(3600.0, rel=1e-12)


@pytest.mark.parametrize("hours", [4.0, 8.0])
def test_both_zone_forms_agree_for_4_to_8_hours(hours):
    """Annex B: the zones of eq. B.1 and B.2 coincide for 4 h to 8 h exposures (where most
    data lie). With our constants the a_w bounds of the two forms agree within 10 %."""
    T = 3600 * hours
    b1 = np.array(iso2631.CAUTION_ZONE_RMS_8H) * np.sqrt(H8 / T)
    b2 = np.array(iso2631.CAUTION_ZONE_VDV) / (iso2631.EVDV_FACTOR * T ** 0.25)
    np.testing.assert_allclose(b1, b2, rtol=0.10)


@pytest.mark.parametrize("hours, zone", [(1.0, "below"), (3.0, "within"), (7.0, "above")])
def test_zone_classification(hours, zone):
    """a_w = 1 m/s²: zone between 1.479 h and 5.917 h (eq. B.1)."""
    assert caution_zone_rms(1.0, 3600 * hours).zone == zone


def test_health_guidance_uses_measured_vdv_when_given():
    h = health_guidance(0.5, H8, vdv=3.0, measured_s=600.0)
    assert h.vdv_source == "measured VDV"
    assert h.vdv.value == pytest.approx(3.0 * (H8 / 600.0) ** 0.25, rel=1e-12)
    with pytest.raises(ValueError, match="measured_s"):
        health_guidance(0.5, H8, vdv=3.0)
    assert health_guidance(0.5, H8).vdv.value == pytest.approx(estimated_vdv(0.5, H8))


@pytest.mark.parametrize("aw, expected", [
    (0.2, ("not uncomfortable",)),
    (0.6, ("a little uncomfortable", "fairly uncomfortable")),
    (0.9, ("fairly uncomfortable", "uncomfortable")),
    (1.4, ("uncomfortable", "very uncomfortable")),
    (2.2, ("very uncomfortable", "extremely uncomfortable")),
    (4.0, ("extremely uncomfortable",)),
])
@pytest.mark.reference(
    source="ISO 2631-1:1997 [iso2631] Annex C.2.3",
    quantity="comfort reactions of a_w in the overlapping bands",
    tolerance="exact")
def test_annex_c_overlapping_bands(aw, expected):
    """ISO 2631-1 Annex C.2.3 bands: <0.315, 0.315–0.63, 0.5–1, 0.8–1.6, 1.25–2.5, >2."""
    assert comfort_reactions(aw) == expected


@pytest.mark.parametrize("bad", [float("nan"), -0.5])
def test_comfort_reaction_refuses_nan_and_negative(bad):
    """(NaN read as "extremely uncomfortable" and -0.5 as "not uncomfortable".)"""
    with pytest.raises(ValueError, match=r"aw: must be >= 0"):
        iso2631.comfort_reaction(bad)


def test_comfort_reaction_of_an_infinite_aw_is_the_top_band():
    assert iso2631.comfort_reaction(float("inf")) == "extremely uncomfortable"


def test_vibration_total_value_factors():
    """Clause 7.2.3 (health): kx = ky = 1.4, kz = 1; clause 8.2.2 (seat, comfort):
    rx 0.63, ry 0.40, rz 0.20 m/rad."""
    assert vibration_total_value({"x": 1.0, "y": 1.0, "z": 1.0}, "health_seat") == \
        pytest.approx(np.sqrt(1.4 ** 2 * 2 + 1), rel=1e-12)
    assert vibration_total_value({"rx": 1.0}) == pytest.approx(0.63)
    assert vibration_total_value({"ry": 1.0}) == pytest.approx(0.40)
    assert vibration_total_value({"rz": 1.0}) == pytest.approx(0.20)
    assert vibration_total_value({"x": 1.0}, "backrest") == pytest.approx(0.8)
    assert overall_vibration_total_value([0.3, 0.4]) == pytest.approx(0.5)


def test_seat_total_value_from_a_narrowband_spectrum():
    """A narrow band of variance s² at f0 has a_w = |W(f0)| s; the seat combines Wk-weighted
    z with We-weighted pitch (k = 0.4)."""
    f = np.linspace(0.0, 20.0, 20001)
    sz, sp = 0.8, 0.5
    gz = np.where(np.abs(f - 4.0) < 0.0015, sz ** 2 / 0.003, 0.0)
    gp = np.where(np.abs(f - 1.0) < 0.0015, sp ** 2 / 0.003, 0.0)
    data = np.zeros((f.size, 2, 2))
    data[:, 0, 0], data[:, 1, 1] = gz, gp
    spec = Spectrum(f, data, ["seat.accel", "body.pitch_accel"])
    sv = seat_vibration_total_value(spec)
    awz, awp = abs(weighting("Wk", 4.0)) * sz, abs(weighting("We", 1.0)) * sp
    assert sv.a_w["z"] == pytest.approx(awz, rel=2e-3)
    assert sv.a_w["ry"] == pytest.approx(awp, rel=2e-3)
    assert sv.a_v == pytest.approx(np.hypot(awz, 0.4 * awp), rel=2e-3)
    assert sv.missing == ("x", "y", "rx", "rz")


def test_seat_total_value_of_the_full_car_names_the_axes_it_lacks():
    res = rv.analyze(rv.vehicles.full_car(), rv.road.ISO8608("B"), speed=20.0)
    sv = seat_vibration_total_value(res)
    assert sv.labels == {"z": "seat.accel", "rx": "body.roll_accel", "ry": "body.pitch_accel"}
    assert sv.missing == ("x", "y", "rz")
    sp = res.spectrum
    assert sv.a_w["z"] == pytest.approx(rv.ride.weighted_rms(sp.f, sp.psd("seat.accel")),
                                        rel=1e-12)


@pytest.mark.parametrize("call, match", [
    (lambda: estimated_vdv(-1.0, 10.0), "a_w: must be >= 0"),
    (lambda: caution_zone_rms(0.0), "a_w: must be > 0"),
    (lambda: caution_zone_vdv(1.0, -3.0), "measured_s: must be > 0"),
    (lambda: vibration_total_value({"q": 1.0}), "axis 'q'"),
    (lambda: vibration_total_value({"z": 1.0}, "hand"), "point: unknown"),
    (lambda: combined_vdv([]), "vdvs"),
    (lambda: weighting("Wz", 1.0), "unknown weighting 'Wz'"),
])
def test_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()
