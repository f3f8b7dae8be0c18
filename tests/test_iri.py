"""IRI per segment from one continuous run, irregular sampling, MRI/HRI, Ride Number and the
localized-roughness scan, against closed forms and an independent published implementation."""

import numpy as np
import pytest

import randvib as rv
from randvib.road import (
    GoldenCarRun,
    hri,
    iri,
    localized_roughness,
    mri,
    ride_number,
)
from randvib.road.reference_car import GOLDEN_CAR, RIDE_NUMBER_FILTER, quarter_car_matrices

V = 80.0 / 3.6


def _steady_gain(car, wavelength, dx):
    """Steady-state amplitude of the filter output (zs' - zu')/v [m/m] per metre of a height
    sinusoid of ``wavelength`` sampled every ``dx``: the quarter car's FRF, times the gain of
    the k-sample moving average, times sinc² (the piecewise-linear profile the exact
    zero-order hold on slope sees)."""
    A, B = quarter_car_matrices(car)
    w = 2 * np.pi * V / wavelength
    X = np.linalg.solve(1j * w * np.eye(4) - A, B)
    H = abs(X[1] - X[3]) / V
    k = max(1, round(0.25 / dx))
    ma = abs(np.sin(np.pi * k * dx / wavelength) / (k * np.sin(np.pi * dx / wavelength)))
    return H * ma * np.sinc(dx / wavelength) ** 2


def _reference_profile(x):
    """Deterministic test road: 40 sinusoids, wavelengths 0.5–60 m with amplitude
    1 mm·sqrt(lambda/m) (roughly an n^-2 road), golden-angle phases, plus a 15 mm bump."""
    lam = np.geomspace(0.5, 60.0, 40)
    amp = 1e-3 * np.sqrt(lam)
    phase = 2.399963 * np.arange(lam.size)
    y = (amp[:, None] * np.sin(2 * np.pi * x[None, :] / lam[:, None] + phase[:, None])).sum(0)
    return y + 0.015 * np.exp(-0.5 * ((x - 230.0) / 0.6) ** 2)


# ---------------------------------------------------------------------------- closed forms

@pytest.mark.parametrize("wavelength, dx", [(2.0, 0.025), (5.0, 0.05), (10.0, 0.1),
                                            (25.0, 0.25)])
def test_segment_iri_of_a_sinusoid_is_golden_car_gain_times_moving_average_gain(wavelength, dx):
    """Steady state: mean |output| = (2/pi) x amplitude; segments hold whole periods. The
    moving average has k = 10, 5, 2, 1 samples (even and odd)."""
    A = 0.004
    x = np.arange(0.0, 600.0 + dx / 2, dx)
    res = iri(A * np.sin(2 * np.pi * x / wavelength), dx, segment_length=100.0)
    expected = 1000 * (2 / np.pi) * A * _steady_gain(GOLDEN_CAR, wavelength, dx)
    assert len(res) == 6
    np.testing.assert_allclose(res.iri[1:], expected, rtol=2e-3)   # after the start transient
    np.testing.assert_allclose(res.start, np.arange(0.0, 600.0, 100.0), atol=1e-9)


@pytest.mark.parametrize("dx", [0.05, 0.25])
def test_a_ramp_gives_zero(dx):
    x = np.arange(0.0, 300.0 + dx / 2, dx)
    ramp = 0.03 * x - 1.0
    assert iri(ramp, dx) == pytest.approx(0.0, abs=1e-9)
    np.testing.assert_allclose(iri(ramp, dx, 50.0).iri, 0.0, atol=1e-9)
    jitter = x + 0.3 * dx * np.sin(3.1 * np.arange(x.size))       # irregular, same ramp
    np.testing.assert_allclose(iri(0.03 * jitter - 1.0, x=jitter, segment_length=50.0).iri,
                               0.0, atol=1e-9)


def test_continuous_run_is_independent_of_chunking():
    x = np.arange(0.0, 500.0 + 0.025, 0.025)
    y = _reference_profile(x)
    whole = iri(y, 0.025, 20.0)
    rng = np.random.default_rng(4)
    for n_cuts in (1, 7, 300):              # chunks down to single samples, shorter than k
        run = GoldenCarRun(0.025, 20.0)
        for chunk in np.split(y, np.sort(rng.choice(np.arange(1, y.size), n_cuts, False))):
            run.push(chunk)
        res = run.result()
        np.testing.assert_allclose(res.iri, whole.iri, rtol=1e-12)
        assert res.overall == pytest.approx(whole.overall, rel=1e-12)
    # the whole-profile value of the run is today's single value
    assert whole.overall == pytest.approx(iri(y, 0.025), rel=1e-12)


def test_segment_iri_is_not_the_iri_of_restarted_pieces():
    """The quarter car is not restarted per segment: the pieces' own IRI differ (what the
    per-segment result fixes), while the length-weighted mean of the segments is the whole."""
    x = np.arange(0.0, 500.0 + 0.05, 0.05)
    y = _reference_profile(x)
    seg = iri(y, 0.05, 100.0)
    pieces = [iri(y[i:i + 2001], 0.05) for i in range(0, 10000, 2000)]
    assert np.max(np.abs(np.array(pieces) / seg.iri - 1)) > 2e-3
    assert np.sum(seg.iri * seg.length) / 500.0 == pytest.approx(seg.overall, rel=1e-3)


# ------------------------------------------------------ against an independent implementation

# Reference values: F. Sroubek, M. Sorel, J. Zak (2021), "Precise International Roughness
# Index calculation", Int. J. Pavement Res. Technol. — their published Python code
# (github.com/michalsorel/iri, python/iri.py, commit dcd1e58, MIT licence), semi-analytical
# method 2, run locally on _reference_profile with 100 m segments (numpy's removed in1d
# aliased to isin). Their car starts from the slope over 0.5 s = 11.1 m (ours: 11 m), which
# alone moves the first segment by 1e-4. Their box filter is applied in place (each average
# reuses already-averaged neighbours), so it is not the ASTM E1926 moving average; for the
# finely sampled case we fed their code our 5-point average with its filter off
# (-filter_off, start at 0.1 m, where the averaged profile starts).
SOREL_025 = [11.295484814129, 10.41720248793, 10.845459495605, 10.742035571408,
             10.953274660058]            # dx = 0.25 m (no averaging), segments from 0
SOREL_005 = [11.531033019603, 10.598635093566, 11.041033042627, 10.971703585399]
SOREL_IRREGULAR = [11.174096205505, 10.330460904747, 10.783324943295, 10.697744116771,
                   10.885416514631]      # x_i = 0.25 i + 0.08 sin(1.7 i), no averaging


@pytest.mark.reference(
    source="Sroubek, Sorel & Zak (2021), published Python IRI code (semi-analytical method "
           "2), run on the same profile",
    quantity="per-segment IRI (100 m segments) at dx = 0.25 m and 0.05 m",
    tolerance="rtol 2e-4",
    agreement="1.1e-4 (0.25 m), 1.3e-5 (0.05 m)")
def test_per_segment_iri_matches_published_implementation_regular():
    x = np.arange(0.0, 500.0 + 0.125, 0.25)
    res = iri(_reference_profile(x), 0.25, 100.0)
    np.testing.assert_allclose(res.iri, SOREL_025, rtol=2e-4)       # measured 1.1e-4
    x = np.arange(0.0, 500.0 + 0.025, 0.05)
    res = iri(_reference_profile(x), 0.05, 100.0, start=0.1)
    np.testing.assert_allclose(res.iri[:4], SOREL_005, rtol=2e-4)   # measured 1.3e-5


@pytest.mark.reference(
    source="Sroubek, Sorel & Zak (2021), published Python IRI code, irregular positions",
    quantity="per-segment IRI of an irregularly sampled profile",
    tolerance="rtol 1e-3",
    agreement="2.7e-4")
def test_per_segment_iri_matches_published_implementation_irregular():
    i = np.arange(2001)
    x = 0.25 * i + 0.08 * np.sin(1.7 * i)
    res = iri(_reference_profile(x), x=x, segment_length=100.0)
    np.testing.assert_allclose(res.iri[:5], SOREL_IRREGULAR, rtol=1e-3)   # measured 2.7e-4


# ---------------------------------------------------------------------------- irregular

def test_uniform_positions_take_the_regular_path():
    x = np.arange(0.0, 500.0 + 0.125, 0.25)
    y = _reference_profile(x)
    reg = iri(y, 0.25, 100.0)
    shifted = iri(y, x=x + 3.0, segment_length=100.0)
    np.testing.assert_allclose(shifted.iri, reg.iri, rtol=1e-12)
    np.testing.assert_allclose(shifted.start, reg.start + 3.0, rtol=1e-12)


def test_irregular_sampling_with_moving_average_equals_regular_sampling():
    """A smooth road sampled every 5 cm and at jittered positions (same mean spacing): the
    continuous 250 mm average of the interpolant vs the 5-sample average."""
    x = np.arange(0.0, 800.0 + 0.025, 0.05)
    rng = np.random.default_rng(2)
    xj = x + rng.uniform(-0.4, 0.4, x.size) * 0.05
    xj[0], xj[-1] = 0.0, 800.0

    def road(s):
        lam = np.geomspace(1.5, 40.0, 25)
        return (1e-3 * np.sqrt(lam)[:, None]
                * np.sin(2 * np.pi * s[None] / lam[:, None] + np.arange(25)[:, None])).sum(0)

    reg, irr = iri(road(x), 0.05, 100.0), iri(road(xj), x=xj, segment_length=100.0)
    np.testing.assert_allclose(irr.iri, reg.iri, rtol=5e-3)        # measured 3.2e-3


# ---------------------------------------------------------------------------- MRI / HRI

@pytest.mark.reference(
    source="closed form with the ASTM E1926 [astm_e1926] quarter car: HRI = |cos(φ/2)| IRI "
           "for phase-shifted sinusoids",
    quantity="HRI and MRI of two sinusoidal tracks",
    tolerance="rtol 2e-3")
def test_mri_hri_closed_forms():
    """l = A sin(kx), r = A sin(kx + phi): HRI = |cos(phi/2)| IRI(l), MRI = IRI(l)."""
    x = np.arange(0.0, 1000.0 + 0.05, 0.1)
    phi = 1.2
    left = 0.003 * np.sin(2 * np.pi * x / 8.0)
    right = 0.003 * np.sin(2 * np.pi * x / 8.0 + phi)
    one = iri(left, 0.1, 200.0)
    assert mri(left, right, 0.1) == pytest.approx(iri(left, 0.1), rel=2e-3)
    h = hri(left, right, 0.1, 200.0)
    np.testing.assert_allclose(h.iri[1:], abs(np.cos(phi / 2)) * one.iri[1:], rtol=2e-3)
    assert hri(left, -left, 0.1) == pytest.approx(0.0, abs=1e-12)    # anti-phase: flat axle
    assert hri(left, left, 0.1) == pytest.approx(mri(left, left, 0.1), rel=1e-12)


def test_hri_is_the_iri_of_the_averaged_tracks_and_never_exceeds_mri():
    x = np.arange(0.0, 500.0 + 0.05, 0.1)
    left = _reference_profile(x)
    right = _reference_profile(x[::-1].copy() * 0.7)
    h, m = hri(left, right, 0.1, 100.0), mri(left, right, 0.1, 100.0)
    np.testing.assert_allclose(h.iri, iri(0.5 * (left + right), 0.1, 100.0).iri, rtol=1e-12)
    np.testing.assert_allclose(m.iri, 0.5 * (iri(left, 0.1, 100.0).iri
                                             + iri(right, 0.1, 100.0).iri), rtol=1e-12)
    assert np.all(h.iri <= m.iri + 1e-12)


# ---------------------------------------------------------------------------- Ride Number

def test_ride_number_of_a_smooth_road_is_five():
    assert ride_number(np.linspace(0.0, 3.0, 4001), 0.05).rn == pytest.approx(5.0, abs=1e-12)


@pytest.mark.parametrize("wavelength", [1.0, 4.0, 10.0])
def test_ride_number_of_a_sinusoid(wavelength):
    """PI = RMS of the RN filter output = gain x amplitude / sqrt(2); RN = 5 exp(-160 PI)
    (ASTM E1489-08 eq. 1). Whole periods, long profile: the start transient is < 0.3 %."""
    A, dx = 0.002, 0.05
    x = np.arange(0.0, 2000.0 + dx / 2, dx)
    res = ride_number(A * np.sin(2 * np.pi * x / wavelength), dx)
    pi = A * _steady_gain(RIDE_NUMBER_FILTER, wavelength, dx) / np.sqrt(2)
    assert res.profile_index[0] == pytest.approx(pi, rel=2e-3)     # measured <= 3.3e-4
    assert res.rn == pytest.approx(5.0 * np.exp(-160.0 * pi), rel=2e-3)


def test_ride_number_combines_two_tracks_as_rms_of_profile_indices():
    x = np.arange(0.0, 600.0 + 0.05, 0.1)
    left, right = _reference_profile(x), 0.5 * _reference_profile(x + 37.0)
    both = ride_number(np.vstack([left, right]), 0.1, segment_length=200.0)
    pl = ride_number(left, 0.1, segment_length=200.0).profile_index[0]
    pr = ride_number(right, 0.1, segment_length=200.0).profile_index[0]
    np.testing.assert_allclose(both.profile_index, [pl, pr], rtol=1e-12)
    np.testing.assert_allclose(both.rn, 5 * np.exp(-160 * np.sqrt((pl ** 2 + pr ** 2) / 2)),
                               rtol=1e-12)
    assert both.start.tolist() == [0.0, 200.0, 400.0]
    assert np.all((both.rn > 0) & (both.rn < 5))


# ---------------------------------------------------------------------------- localized

def test_localized_roughness_finds_the_hand_built_bumps():
    """Flat road with two 1 m long sine² bumps (12 mm at 100 m, 6 mm at 300 m): the
    continuous IRI over 7.6 m exceeds 1 m/km only from where the window's front reaches a
    bump until the car's response to it has died out."""
    dx = 0.05
    x = np.arange(0.0, 400.0 + dx / 2, dx)
    y = (0.012 * np.sin(np.pi * np.clip(x - 100.0, 0.0, 1.0)) ** 2
         + 0.006 * np.sin(np.pi * np.clip(x - 300.0, 0.0, 1.0)) ** 2)
    scan = localized_roughness(y, dx, threshold=1.0)
    assert len(scan.exceedances) == 2
    for e, start in zip(scan.exceedances, (100.0, 300.0), strict=True):
        assert start - 3.8 - 0.2 <= e.start <= start       # the window's front reaches it
        assert start + 1.0 <= e.end <= start + 30.0        # the car rings after it
        assert e.length == pytest.approx(e.end - e.start)
    # linearity: the peak of the 12 mm bump is twice that of the 6 mm one
    assert scan.exceedances[0].peak == pytest.approx(2 * scan.exceedances[1].peak, rel=0.02)
    # a higher threshold keeps only the big bump
    big = localized_roughness(y, dx, threshold=1.2 * scan.exceedances[1].peak)
    assert len(big.exceedances) == 1
    assert scan.exceedances[0].start <= big.exceedances[0].start <= 101.0
    assert scan.total_length == pytest.approx(sum(e.length for e in scan.exceedances))


def test_continuous_iri_equals_segment_iri_over_the_same_window():
    x = np.arange(0.0, 300.0 + 0.025, 0.05)
    y = _reference_profile(x)
    scan = localized_roughness(y, 0.05, threshold=50.0)
    assert scan.exceedances == ()
    for i in (0, 1234, scan.position.size - 1):
        p = scan.position[i]
        ref = iri(y, 0.05, 7.6, start=p - 3.8).iri[0]
        assert scan.iri[i] == pytest.approx(ref, rel=1e-10)


# ---------------------------------------------------------------------------- errors

def test_input_errors_name_the_parameter():
    y = np.zeros(1000)
    with pytest.raises(TypeError, match="dx: give either"):
        iri(y, 0.1, x=np.arange(1000.0))
    with pytest.raises(TypeError, match="dx: give the sample spacing"):
        iri(y)
    with pytest.raises(ValueError, match="x: expected 1000 positions"):
        iri(y, x=np.arange(10.0))
    with pytest.raises(ValueError, match=r"x: positions must be strictly increasing"):
        iri(y, x=np.r_[np.arange(999.0), 5.0])
    with pytest.raises(ValueError, match="segment_length: must be > 0"):
        iri(y, 0.1, -5.0)
    with pytest.raises(ValueError, match="longer than 11 m"):
        iri(np.zeros(50), x=np.cumsum(np.r_[0.0, np.full(49, 0.1)]) * np.r_[1, np.ones(49)]
            + np.r_[0, np.linspace(0, 0.01, 49)])
    with pytest.raises(ValueError, match="threshold: must be > 0"):
        localized_roughness(y, 0.1, threshold=0.0)
    with pytest.raises(ValueError, match="heights: expected shape"):
        ride_number(np.zeros((3, 100)), 0.1)
    with pytest.raises(ValueError, match="right: must have the shape"):
        mri(y, y[:10], 0.1)
    with pytest.raises(ValueError, match="power"):
        GoldenCarRun(0.1, power=3)


def test_public_names():
    assert rv.road.iri is iri and rv.road.profile.iri is iri
    assert rv.road.hri is hri and rv.road.ride_number is ride_number
