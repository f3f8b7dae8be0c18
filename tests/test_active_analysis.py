"""rv.analyze and rv.ride_indices on a closed loop (randvib.active.analysis): a zero-gain
controller reproduces the passive analysis (the engine's modal path) to 1e-12; the
closed-loop response spectra equal H G_in H^H built here from the closed form of the ideal
skyhook; infinite variances and grid warnings as for a passive vehicle."""

import control
import numpy as np
import pytest

import randvib as rv
from randvib.active import Actuator, ClosedLoop
from randvib.warnings import GridResolutionWarning

BAND = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)


def zero_loop(car, dynamic: bool):
    acts = rv.active.default_actuators(car)
    meas = ["body.vel", "body.accel"]
    if dynamic:          # a controller with states and zero output matrix
        ctrl = control.ss(-np.eye(2), np.eye(2), np.zeros((len(acts), 2)),
                          np.zeros((len(acts), 2)))
    else:
        ctrl = np.zeros((len(acts), 2))
    return ClosedLoop(car, acts, ctrl, meas)


@pytest.mark.parametrize("model", ["quarter_car", "full_car", "passenger_car"])
@pytest.mark.parametrize("dynamic", [False, True], ids=["static", "dynamic"])
def test_zero_gain_reproduces_the_passive_analysis(model, dynamic):
    car = getattr(rv.vehicles, model)()
    f = rv.default_frequency_grid(car, f_min=0.2, f_max=100.0)
    passive = rv.analyze(car, BAND, 20.0, f, coherence=rv.road.Isotropic())
    active = rv.analyze(zero_loop(car, dynamic), BAND, 20.0, f,
                        coherence=rv.road.Isotropic())
    for label in car.outputs.labels:
        np.testing.assert_allclose(active.psd(label), passive.psd(label), rtol=1e-12,
                                   atol=1e-12 * passive.psd(label).max())
        assert active.rms(label) == pytest.approx(passive.rms(label), rel=1e-12)
    ri_p = rv.ride_indices(passive)
    ri_a = rv.ride_indices(active)
    for key, value in ri_p.to_dict().items():
        if key == "vehicle":
            continue
        if isinstance(value, float):
            assert ri_a.to_dict()[key] == pytest.approx(value, rel=1e-12), key
        elif isinstance(value, dict):
            for w, x in value.items():
                assert ri_a.to_dict()[key][w] == pytest.approx(x, rel=1e-12), (key, w)
    assert np.all(active.psd("actuator.FL.force" if model != "quarter_car"
                             else "actuator.W.force") == 0)


def test_zero_gain_reproduces_the_passive_divergences():
    """On a road without band limits, body displacement diverges at low frequency and the
    tire force (tire damping) at high frequency, for the passive car and the closed loop."""
    car = rv.vehicles.quarter_car()
    road = rv.road.ISO8608("C")
    passive = rv.analyze(car, road, 20.0).spectrum.divergences
    active = rv.analyze(zero_loop(car, False), road, 20.0).spectrum.divergences
    vehicle_part = {k: (d.where, d.exponent) for k, d in active.items()
                    if not k.startswith("actuator.")}
    assert vehicle_part == {k: (d.where, d.exponent) for k, d in passive.items()}
    assert {"body.disp", "tire.W.force"} <= set(vehicle_part)


@pytest.mark.parametrize("speed", [0.3, 3.0, 20.0])
@pytest.mark.parametrize("coherence", [None, rv.road.Uncorrelated(), rv.road.Isotropic()],
                         ids=["one profile", "uncorrelated", "isotropic"])
@pytest.mark.parametrize("model", ["passenger_car", "full_car"])
def test_zero_gain_has_the_passive_verdicts_far_below(model, coherence, speed):
    """The closed loop's own check (its FRF by solves, not the modal form) reaches the
    passive verdicts, the warp of the passenger car's tracks of unequal widths on
    independent tracks included (its strokes and tire forces infinite at every speed: the
    low end read again three decades further down)."""
    car = getattr(rv.vehicles, model)()
    road = rv.road.ISO8608("C")
    labels = [s for s in car.outputs.labels if s.startswith(("stroke.", "tire.", "body."))]
    from randvib.divergence import response_divergences

    passive = response_divergences(car, road, coherence, speed, labels)
    active = rv.active.closed_loop_divergences(zero_loop(car, False), road, coherence,
                                               speed, labels)
    assert sorted(active) == sorted(passive)
    for label, d in passive.items():
        assert active[label].where == d.where
        np.testing.assert_allclose(active[label].exponent, d.exponent, rtol=0, atol=1e-6)
    if model == "passenger_car" and isinstance(coherence, rv.road.Uncorrelated):
        assert {"stroke.FL", "tire.RR.force"} <= set(active)


def test_skyhook_spectrum_against_the_closed_form():
    """G_y = |H|² G(f) for one wheel, H the closed-form skyhook body acceleration."""
    car = rv.vehicles.quarter_car()
    c_sky = 10000.0
    f = np.geomspace(0.3, 60.0, 3000)
    res = rv.analyze(rv.active.skyhook(car, c_sky), BAND, 25.0, f)
    p = car.parameters
    iw = 2j * np.pi * f
    a11 = p["ms"] * iw ** 2 + (p["cs"] + c_sky) * iw + p["ks"]
    a12 = -(p["cs"] * iw + p["ks"])
    a21 = a12 - c_sky * iw
    a22 = p["mu"] * iw ** 2 + (p["cs"] + p["ct"]) * iw + p["ks"] + p["kt"]
    Zs = -a12 * (p["kt"] + p["ct"] * iw) / (a11 * a22 - a12 * a21)
    G = BAND(f / 25.0) / 25.0                     # road seen at speed v: Gd(f/v)/v
    np.testing.assert_allclose(res.psd("body.accel"), np.abs(iw ** 2 * Zs) ** 2 * G,
                               rtol=1e-9)
    assert res.psd("actuator.W.force") == pytest.approx(np.abs(c_sky * iw * Zs) ** 2 * G,
                                                        rel=1e-9)


def test_skyhook_improves_ride_on_the_passenger_car():
    car = rv.vehicles.passenger_car()
    passive = rv.ride_indices(car, BAND, 20.0)
    sky = rv.ride_indices(rv.active.skyhook(car, 2000.0), BAND, 20.0)
    assert sky.body_accel_rms < passive.body_accel_rms
    assert sky.vehicle.endswith("(skyhook)")


def test_skyhook_force_is_finite_on_an_unbounded_road():
    """On an unbounded w = 2 road the skyhook force follows the body velocity (finite
    variance: its PSD decays at both ends) while the body displacement follows the road
    height at low frequency (infinite, as for the passive car)."""
    car = rv.vehicles.quarter_car()
    road = rv.road.ISO8608("C")
    res = rv.analyze(rv.active.skyhook(car, 5000.0), road, 20.0,
                     outputs=["actuator.W.force", "actuator.W.vel", "body.disp"])
    div = res.spectrum.divergences
    assert "actuator.W.force" not in div
    assert div["body.disp"].where == "low"
    assert np.isfinite(res.rms("actuator.W.force"))


def test_coarse_grid_warns():
    loop = rv.active.skyhook(rv.vehicles.quarter_car(), 1000.0)
    with pytest.warns(GridResolutionWarning, match="closed-loop pole"):
        rv.analyze(loop, BAND, 20.0, np.linspace(0.5, 40.0, 12))


def test_bad_road_and_speed():
    loop = rv.active.skyhook(rv.vehicles.quarter_car(), 1000.0)
    with pytest.raises(TypeError, match="road: must be a road PSD model"):
        rv.analyze(loop, "C", 20.0)
    with pytest.raises(ValueError, match="speed: must be > 0, got -1.0"):
        rv.analyze(loop, BAND, -1.0)
    with pytest.raises(KeyError, match="unknown output 'body.jerk'"):
        rv.analyze(loop, BAND, 20.0, outputs=["body.jerk"])


def test_actuator_between_output_rows():
    car = rv.vehicles.quarter_car()
    a = Actuator.between(car, "strut", "body.disp", "wheel.W.disp")
    b = Actuator.at_stroke(car, "stroke.W", name="strut")
    np.testing.assert_array_equal(a.row, b.row)
