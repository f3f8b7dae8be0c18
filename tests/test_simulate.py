"""Vehicle simulation: time-domain RMS against the frequency path, delays, inputs, errors."""

import numpy as np
import pytest

import randvib as rv
from randvib.road import ISO8608, Profile, synthesize
from randvib.timedomain import simulate
from randvib.warnings import GridResolutionWarning

ROAD = ISO8608("C", n_min=0.011, n_max=2.83)


def test_same_output_names_and_static_load_added():
    car = rv.vehicles.quarter_car()
    sim = simulate(car, ROAD, 20.0, duration=30.0, rng=1)
    assert set(car.outputs.labels) <= set(sim.histories)
    np.testing.assert_allclose(sim.history("tire.W.load"),
                               car.static_loads["W"] + sim.history("tire.W.force"), rtol=1e-14)
    assert sim.rms("body.accel") > 0
    lines = sim.plot(["body.accel"])
    assert len(lines) == 1


def test_liftoff_fraction_matches_gaussian_probability():
    car = rv.vehicles.quarter_car()
    road = ISO8608("E", n_min=0.011, n_max=2.83)
    ri = rv.ride_indices(car, road, 20.0)
    sim = simulate(car, road, 20.0, duration=600.0, rng=3)
    assert sim.liftoff_fraction("W") == pytest.approx(ri.liftoff_probability["W"], abs=0.02)


def test_rear_wheel_input_is_the_front_input_delayed():
    car = rv.vehicles.half_car()
    v, dt = 15.0, 0.002
    sim = simulate(car, ROAD, v, duration=20.0, dt=dt, rng=5)
    lag = (car.parameters["a"] + car.parameters["b"]) / v
    k = round(lag / dt)
    front, rear = sim.road_inputs[:, 0], sim.road_inputs[:, 1]
    # the delay is exact (FFT phase shift): for an integer number of steps it is a pure shift
    assert abs(lag / dt - k) < 1e-9
    np.testing.assert_allclose(rear[k:], front[:-k], rtol=0, atol=1e-12 * np.abs(front).max())


def test_given_profile_is_used_with_delays():
    car = rv.vehicles.half_car()
    v, dt = 20.0, 0.002
    prof = synthesize(ISO8608("C", n_max=2.0), 1000.0, 0.01, rng=7)
    sim = simulate(car, None, v, duration=10.0, dt=dt, profile=prof, warmup=1.0)
    s = prof.x[0] + v * (sim.t + 1.0) + (car.parameters["a"] + car.parameters["b"])
    np.testing.assert_allclose(sim.road_inputs[:, 0], np.interp(s, prof.x, prof.heights[0]),
                               rtol=1e-12)


def test_bad_inputs():
    car = rv.vehicles.full_car()
    prof = synthesize(ISO8608("C"), 50.0, 0.05, rng=1)
    with pytest.raises(ValueError, match="profile: 50.00 m long, but the run needs"):
        simulate(car, None, 20.0, duration=10.0, profile=prof, warmup=0.0)
    with pytest.raises(ValueError, match="duration: must be > 0"):
        simulate(car, ROAD, 20.0, duration=0.0)
    with pytest.raises(ValueError, match="dt: must be > 0"):
        simulate(car, ROAD, 20.0, duration=1.0, dt=-0.01)
    with pytest.raises(ValueError, match="speed: must be > 0"):
        simulate(car, ROAD, 0.0, duration=1.0)
    with pytest.raises(ValueError, match="road: give a road PSD model or a profile"):
        simulate(car, None, 20.0, duration=1.0)
    with pytest.raises(ValueError, match="heights: contains NaN"):
        Profile(np.arange(100.0), np.r_[np.zeros(99), np.nan])


def test_warnings_for_coarse_steps_and_spacing():
    car = rv.vehicles.full_car()   # highest mode ~21.6 Hz
    with pytest.warns(GridResolutionWarning, match="steps per period"):
        simulate(car, ROAD, 20.0, duration=2.0, dt=0.01, rng=1, warmup=0.0)
    coarse = synthesize(ISO8608("C"), 500.0, 1.0, rng=1)
    with pytest.warns(GridResolutionWarning, match="coarser than half the shortest wavelength"):
        simulate(car, None, 20.0, duration=5.0, profile=coarse, warmup=0.0)


def test_welch_of_simulation_uses_randvib_cross_spectrum_convention():
    """For the half car on one track, the front/rear cross-spectrum of the tire deflections has
    the same phase as the frequency path's (the front leads by w L / v)."""
    car = rv.vehicles.half_car()
    sim = simulate(car, ROAD, 20.0, duration=200.0, rng=9, outputs=["tire.F.deflection",
                                                                     "tire.R.deflection"])
    spec = sim.welch(nperseg=4096)
    f = spec.f
    v = 20.0
    res = rv.analyze(car, ROAD, v, f[(f > 0.5) & (f < 5)],    # (a band, not a variance:
                     outputs=["tire.F.deflection", "tire.R.deflection"],   # no grid check)
                     check_grid=False)
    sel = (f > 0.5) & (f < 5)
    got = spec.csd("tire.F.deflection", "tire.R.deflection")[sel]
    want = res.spectrum.csd("tire.F.deflection", "tire.R.deflection")
    phase_err = np.angle(got * np.conj(want))
    assert np.median(np.abs(phase_err)) < 0.2
