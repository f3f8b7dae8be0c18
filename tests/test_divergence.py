"""Variances that are infinite in theory are inf with a reason, never a grid-dependent number;
grids that miss the road are errors, never silent zeros."""

import itertools
import warnings

import numpy as np
import pytest

import randvib as rv
from randvib.vehicle.realmodal import ResponseEvaluator
from randvib.warnings import InfiniteVarianceWarning

BANDED = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)


def test_reproduction_undamped_quarter_car_is_infinite_not_301():
    """Reproduction: cs = ct = 0 gave 301 m/s² and DLC 41.9 with only a grid warning."""
    car = rv.vehicles.quarter_car(cs=0.0, ct=0.0)
    with pytest.warns(rv.warnings.GridResolutionWarning, match="undamped"):
        res = rv.analyze(car, BANDED, 20.0)
    with pytest.warns(InfiniteVarianceWarning, match="undamped"):
        assert res.rms("body.accel") == np.inf
    with pytest.warns(InfiniteVarianceWarning):
        ri = rv.ride_indices(res)
    assert ri.dlc["W"] == np.inf and ri.weighted_accel_rms == np.inf
    assert ri.liftoff_probability["W"] == 0.5          # Phi(-1/DLC) -> Phi(0)
    # one damper is enough: every mode is damped, every variance finite
    ri = rv.ride_indices(rv.vehicles.quarter_car(cs=5e3, ct=0.0), BANDED, 20.0)
    assert np.isfinite(ri.dlc["W"]) and ri.dlc["W"] > 0


@pytest.mark.parametrize("road, ct, infinite", [
    (rv.road.ISO8608("C"), 2e3, True),                          # w = 2: G_F ~ ct² w² G flat
    (rv.road.ISO8608("C", n_max=2.83), 2e3, False),             # band-limited above
    (rv.road.ISO8608("C"), 0.0, False),                         # no damper in the tire
    (rv.road.PowerLaw(1e-5, w=3.0, n_min=0.01), 2e3, True),     # f^-1: log divergence
    (rv.road.PowerLaw(1e-5, w=3.2, n_min=0.01), 2e3, False),    # f^-1.2 integrates
])
def test_reproduction_tire_force_white_noise_limit(road, ct, infinite):
    """Reproduction: with tire damping on a band-unlimited w = 2 road the tire-force variance
    is infinite (the c xi' term is white), but was reported finite with '1.9 % outside'."""
    res = rv.analyze(rv.vehicles.quarter_car(ct=ct), road, 20.0)
    if infinite:
        with pytest.warns(InfiniteVarianceWarning, match="no upper band limit"):
            assert res.rms("tire.W.force") == np.inf
        assert res.spectrum.divergences["tire.W.force"].where == "high"
    else:
        assert np.isfinite(res.rms("tire.W.force"))
        assert "tire.W.force" not in res.spectrum.divergences
    assert np.isfinite(res.rms("body.accel"))


def _decade_variances(vehicle, road, speed, coherence, labels, edges):
    """Brute force, independent of randvib's divergence code: the output variances
    integrated over each decade ``[edges[i], edges[i+1]]`` [Hz] from stacked-solve FRFs
    and the road excitation."""
    out = []
    for lo, hi in itertools.pairwise(edges):
        f = np.geomspace(lo, hi, 41)
        H = vehicle.frf(f, labels, method="reference").H                        # (nf, p, N)
        L = rv.road.excitation(road, f, speed, vehicle.wheel_positions,
                               coherence=coherence).factor                    # (N, T, nf)
        G = np.sum(np.abs(np.einsum("fpj,jtf->ptf", H, L)) ** 2, axis=1)     # (p, nf)
        out.append(np.trapezoid(G, f, axis=1))
    return np.array(out)                                                     # (decades, p)


ROADS = {"unbounded": rv.road.ISO8608("C"), "n_max only": rv.road.ISO8608("C", n_max=2.83),
         "n_min only": rv.road.ISO8608("C", n_min=0.011), "Kim-Kawatani": rv.road.KimKawatani(
             0.003)}
COHERENCES = {"full": rv.road.FullyCorrelated(), "isotropic": rv.road.Isotropic(),
              "shift": rv.road.Shift(0.3, width=1.8)}


@pytest.mark.parametrize("model", sorted(rv.vehicles.MODELS))
@pytest.mark.parametrize("road", sorted(ROADS))
@pytest.mark.parametrize("coherence", sorted(COHERENCES))
def test_verdicts_equal_brute_force_decade_integrals(model, road, coherence):
    """For every library vehicle, unbounded road and coherence: an output is called
    infinite exactly when its variance per decade does not fall off well below the model's
    dynamics (1e-4–1e-2 Hz; lower, the round-off of the excitation factor, ~1e-8 of it,
    would pose as an uncorrelated road) or far above them (1e2–1e4 Hz). Per-decade ratio
    r = 10^(e+1) for G ~ f^e: r >= 1 diverges; cases with 0.5 < r < 0.95 (slow convergence)
    are not judged."""
    car = rv.vehicles.MODELS[model]()
    labels = [s for s in car.outputs.labels if s.endswith((".accel", ".disp", ".force"))
              or s.startswith("stroke")]
    res = rv.analyze(car, ROADS[road], 20.0, outputs=labels, check_grid=False,
                     coherence=COHERENCES[coherence])
    div = res.spectrum.divergences
    s_low, s_high = ROADS[road].tail_slopes()
    low = _decade_variances(car, ROADS[road], 20.0, COHERENCES[coherence], labels,
                            [1e-4, 1e-3, 1e-2]) if s_low is not None else None
    high = _decade_variances(car, ROADS[road], 20.0, COHERENCES[coherence], labels,
                             [1e2, 1e3, 1e4]) if s_high is not None else None
    judged = 0
    for i, label in enumerate(labels):
        expect = None
        for decades, outer, inner in ((low, 0, 1), (high, 1, 0)):
            if decades is None:
                continue
            if decades[inner, i] <= 1e-30 * max(decades[:, i].max(), 1e-300):
                continue                                        # the output vanishes there
            r = decades[outer, i] / decades[inner, i]
            if r >= 0.95:
                expect = True
            elif r <= 0.5 and expect is None:
                expect = False
        if expect is not None:
            judged += 1
            assert (label in div) == expect, (label, div.get(label))
    assert judged >= len(labels) // 2


def test_psd_tail_follows_the_stated_exponent():
    """On a wide grid the tire-force PSD of the unlimited road is flat at high f (exponent 0
    as stated) and the body displacement's grows as f^-2 towards 0 (as stated)."""
    road = rv.road.ISO8608("C")
    f = np.geomspace(1e-3, 1e4, 3000)
    res = rv.analyze(rv.vehicles.quarter_car(), road, 20.0, f, check_grid=False)
    div = res.spectrum.divergences
    hi = f > 2e3
    slope = np.polyfit(np.log(f[hi]), np.log(res.psd("tire.W.force")[hi]), 1)[0]
    assert slope == pytest.approx(div["tire.W.force"].exponent, abs=0.02)
    lo = f < 1e-2
    slope = np.polyfit(np.log(f[lo]), np.log(res.psd("body.disp")[lo]), 1)[0]
    assert slope == pytest.approx(div["body.disp"].exponent, abs=0.02)
    assert div["body.disp"].where == "low"
    with pytest.warns(InfiniteVarianceWarning, match="no lower band limit"):
        assert res.rms("body.disp") == np.inf
    # a road that levels off at low n (finite at 0): the displacement variance is finite
    fwn = rv.analyze(rv.vehicles.quarter_car(), rv.road.FilteredWhiteNoise(
        256e-6, n_max=2.83), 20.0, np.geomspace(1e-4, 80.0, 3000), check_grid=False)
    assert "body.disp" not in fwn.spectrum.divergences
    assert np.isfinite(fwn.rms("body.disp"))


def test_inputs_that_cancel_do_not_count():
    """Walking beam on a single-profile road (both tires at the same x): the axle roll is not
    excited at all, so its tire-damping feed-through cancels; the tire forces still diverge."""
    res = rv.analyze(rv.vehicles.walking_beam(), rv.road.ISO8608("C"), 20.0,
                     coherence=rv.road.FullyCorrelated())
    assert "axle.roll_accel" not in res.spectrum.divergences
    assert res.rms("axle.roll_accel") == pytest.approx(0.0, abs=1e-9)
    assert res.spectrum.divergences["tire.L.force"].where == "high"
    with_roll = rv.analyze(rv.vehicles.walking_beam(), rv.road.ISO8608("C"), 20.0,
                           coherence=rv.road.Isotropic())
    assert with_roll.spectrum.divergences["axle.roll_accel"].where == "high"


def test_batched_sweep_reports_the_same_infinities_as_the_reference_path():
    grid = {"cs": [0.0, 5e3], "ct": [0.0, 2e3]}
    road = rv.road.ISO8608("C", n_min=0.011)
    kw = dict(indices=["dlc.W", "body_accel_rms", "weighted_accel_rms"], progress=False)
    with pytest.warns(InfiniteVarianceWarning) as record:
        fast = rv.sweep("quarter_car", grid, road, 20.0, method="batched", **kw)
    assert any("3 of 4 designs" in str(w.message) for w in record)
    with pytest.warns(InfiniteVarianceWarning):
        ref = rv.sweep("quarter_car", grid, road, 20.0, method="reference", **kw)
    for a, b in zip(fast.rows, ref.rows, strict=True):
        for k in kw["indices"]:
            assert (np.isinf(a[k]) and np.isinf(b[k])) or a[k] == pytest.approx(b[k],
                                                                                 rel=1e-9)
    assert [np.isinf(r["dlc.W"]) for r in fast.rows] == [True, True, False, True]
    assert np.isinf(fast.rows[0]["weighted_accel_rms"])      # undamped: a_w infinite too
    assert np.isfinite(fast.rows[1]["weighted_accel_rms"])   # white tail: Wk decays


def test_moments_and_rates_of_a_divergent_signal_are_their_limits():
    res = rv.analyze(rv.vehicles.quarter_car(), rv.road.ISO8608("C", n_min=0.011), 20.0)
    sp = res.spectrum
    with pytest.warns(InfiniteVarianceWarning):
        assert sp.zero_crossing_rate("tire.W.force") == np.inf
    with pytest.warns(InfiniteVarianceWarning), pytest.raises(ValueError, match="undefined"):
        sp.irregularity_factor("tire.W.force")
    banded = sp.band(0.5, 20.0)                   # a band-limited view is finite
    assert not banded.divergences and np.isfinite(banded.rms("tire.W.force", warn=False))


@pytest.mark.parametrize("f, speed, match", [
    ([5.0], 20.0, "1 frequency cannot integrate"),            # reproduction: rms was 0.0
    (np.linspace(100.0, 200.0, 50), 20.0, "lies outside the road's band"),
    (np.geomspace(0.05, 80.0, 500), 1e-9, "lies outside the road's band"),
    (None, 1e12, "the default grid .* lies outside the road's band .* stops at 1 kHz"),
    # a grid that spans the band without a point in it does not lie outside it
    ([0.0, 100.0], 20.0, r"the grid 0–100 Hz has 0 point\(s\) inside the road's band"),
])
def test_reproduction_grids_that_miss_the_road_are_errors(f, speed, match):
    with pytest.raises(ValueError, match=match):
        rv.analyze(rv.vehicles.quarter_car(), BANDED, speed, f).rms("body.accel")


def test_a_default_grid_above_the_band_says_where_it_starts():
    """A road with n_max only, at 1 mm/s: its band 0–0.00283 Hz lies below the default
    grid, which does not stop at 1 kHz here (the message said so)."""
    with pytest.raises(ValueError, match=r"the default grid 0\.05–80 Hz lies outside the "
                                         r"road's band 0–0\.00283 Hz .* \(n = 0–2\.83 "
                                         r"cycles/m\).* starts at 0\.05 Hz"):
        rv.analyze(rv.vehicles.quarter_car(), rv.road.ISO8608("C", n_max=2.83), 1e-3)


def test_default_grid_reaches_the_road_band_at_low_speed():
    res = rv.analyze(rv.vehicles.quarter_car(), BANDED, 1.0)         # band from 0.011 Hz
    assert res.f[0] <= 0.011
    assert np.isfinite(res.rms("body.disp"))


@pytest.mark.parametrize("beam, f, speed, match", [
    (dict(c=0.0), [0.0, 5.0], 20.0, "undamped: its response to a fluctuating"),
    (dict(c=0.0), [0.0], 400.0, "at or above its critical speed"),
])
def test_reproduction_undamped_pavement_is_refused(beam, f, speed, match):
    """Reproduction: the undamped beam above its critical speed reported '-298 mm mean,
    10 185 mm std' (the report ran the pavement code with its checks off)."""
    model = rv.pavement.BeamOnFoundation(EI=2e7, m=500.0, k=5e7, **beam)
    with pytest.raises(ValueError, match=match):
        rv.pavement.follow_up_frf(model, [0.0, 1.0], f, speed)
    # below the critical speed the constant load alone is Kenney's closed form
    H = rv.pavement.follow_up_frf(model, [0.0], [0.0], 0.5 * model.critical_speed)
    alpha = 0.5
    assert H[0, 0].real == pytest.approx(model.beta / (2 * model.k) / np.sqrt(1 - alpha ** 2),
                                         rel=1e-4)


def _far_by_evaluator(maps, f, L):
    """The far PSDs by the main pipeline's modal evaluator (the reference path): the road
    factor and independent wheel inputs of the road's level side by side."""
    N, T, nf = L.shape
    G_road = np.sum(np.abs(L) ** 2, axis=(0, 1)) / N
    both = np.empty((N, T + N, nf), complex)
    both[:, :T] = L
    both[:, T:] = np.sqrt(G_road) * np.eye(N)[:, :, None]
    p = maps.G.shape[1]
    with ResponseEvaluator(2 * np.pi * f, both, maps.c0.shape[1], p) as evaluate:
        Y2 = evaluate(maps).reshape(p, T + N, nf, 2) ** 2
        return Y2[:, :T].sum(axis=(1, 3)), Y2[:, T:].sum(axis=(1, 3))


def _assert_close(got, want, rtol, floor):
    err = np.abs(got - want) - rtol * np.abs(want)
    assert np.all(err <= floor), float(np.max(err / np.maximum(np.abs(want), 1e-300)))


@pytest.mark.parametrize("model", ["quarter_car", "half_car", "full_car", "tandem_truck"])
@pytest.mark.parametrize("coherence", sorted(COHERENCES))
def test_far_responses_equal_the_reference_paths(model, coherence):
    """The far-band PSDs of the divergence check (the real modal form's FRF evaluated
    directly on the few far frequencies) against the main pipeline's modal evaluator (rtol
    1e-9) and against ``H`` of the stacked LAPACK solve (``method="reference"``) times the
    road factor (rtol 1e-7: a displacement 30x above the top mode is a sum of modal
    residues that cancel, measured 2e-8 for the full car's seat), each with atol 1e-12 of
    an output's largest value in the band (an output that vanishes is round-off in every
    form). Below the dynamics (~1e-3 Hz) the residues cancel further (the two modal paths
    and the solve differ by up to 2e-7 there, in every pairing): rtol 1e-6."""
    from randvib.divergence import _TRUST, _far_grids, _far_responses

    car = rv.vehicles.MODELS[model]()
    road, coh = rv.road.ISO8608("C"), COHERENCES[coherence]
    labels = [s for s in car.outputs.labels if s.endswith((".accel", ".disp", ".force"))
              or s.startswith("stroke")]
    maps = car.real_modal_form(labels)
    bands = _far_grids(np.sqrt(np.abs(maps.c0)).ravel() / (2 * np.pi), 20.0,
                       car.wheel_positions)
    for f, band in zip(bands, ("low", "high", "deep"), strict=True):
        L = rv.road.excitation(road, f, 20.0, car.wheel_positions, coherence=coh).factor
        H = rv.vehicle.frf(car, f, labels, method="reference").H          # (nf, p, N)
        G_road = np.sum(np.abs(L) ** 2, axis=(0, 1)) / L.shape[0]
        solve = (np.sum(np.abs(np.einsum("fpj,jtf->ptf", H, L)) ** 2, axis=1),
                 np.sum(np.abs(H) ** 2, axis=2).T * G_road)
        got_road, *got, rounding = _far_responses(maps, f, L)
        np.testing.assert_allclose(got_road, G_road, rtol=1e-12)
        # the rounding floor bounds the PSD (|H_pj| <= the sum of its terms' magnitudes)
        assert np.all(rounding[0] >= got[0][0] * (1 - 1e-12))
        # three decades further down only what the check reads there: far above rounding
        read = got[0][0] > _TRUST * rounding[0] if band == "deep" else True
        for want, rtol in ((_far_by_evaluator(maps, f, L), 1e-9), (solve, 1e-7)):
            floor = 1e-12 * np.maximum(*(w.max(axis=1, keepdims=True) for w in want))
            for g, w in zip(got, want, strict=True):
                _assert_close(np.where(read, g[0], w), w, 1e-6 if band != "high" else rtol,
                              floor)
        if band == "deep":       # (and something is read there: strokes, tire forces)
            assert np.mean(read) >= 0.1


def test_far_responses_of_a_batch_are_those_of_each_design_alone():
    """Three different designs stacked on the leading axis give, row by row, what each
    gives alone (rtol 1e-12): no design's residues or poles end up in another's row."""
    from randvib.divergence import _far_grids, _far_responses

    cars = [rv.vehicles.quarter_car(cs=cs, ct=ct) for cs, ct in ((1e3, 0.0), (5e3, 2e3),
                                                                  (2e4, 8e3))]
    labels = ["body.accel", "stroke.W", "tire.W.force"]
    single = [car.real_modal_form(labels) for car in cars]
    stacked = type(single[0])(*(np.concatenate([getattr(m, k) for m in single])
                                for k in ("Q", "c0", "c1", "G")))
    fn = np.sqrt(np.abs(stacked.c0)).ravel() / (2 * np.pi)
    f = np.sort(np.concatenate(_far_grids(fn, 20.0, cars[0].wheel_positions)))
    L = rv.road.excitation(rv.road.ISO8608("C"), f, 20.0, cars[0].wheel_positions).factor
    batch = _far_responses(stacked, f, L)
    for b, maps in enumerate(single):
        alone = _far_responses(maps, f, L)
        for got, want in zip(batch[1:], alone[1:], strict=True):
            np.testing.assert_allclose(got[b], want[0], rtol=1e-12, atol=0)


@pytest.mark.parametrize("model, labels, speed", [
    ("tandem_truck", ["axle.1.roll_accel", "bogie.roll_accel"], 0.5),
    ("tandem_truck", ["axle.1.roll_accel", "bogie.roll_accel"], 1.0),
    ("full_car", ["body.roll_accel"], 0.3)])
def test_rolls_on_a_single_profile_road_vanish_at_walking_speed(model, labels, speed):
    """Reproduction: on a fully correlated (single-profile) road a symmetric vehicle does not
    roll, but at 0.3-1 m/s the far low band lies so far below the dynamics that each
    wheel's FRF is rounding noise of cancelling modal terms; that noise was read as a
    slope and the roll called infinite ('grows as f^-2 towards 0 Hz'). Its variance on a
    grid is zero to rounding; with partially coherent tracks the roll is real and still
    analysed."""
    from randvib.divergence import response_divergences

    car = rv.vehicles.MODELS[model]()
    road = rv.road.ISO8608("C")
    assert response_divergences(car, road, rv.road.FullyCorrelated(), speed, labels) == {}
    res = rv.analyze(car, road, speed, outputs=labels)
    for label in labels:          # [rad/s²]; a real roll on class C is ~0.1-1 rad/s²
        assert res.rms(label) < 1e-9
    ends = rv.divergence.end_behaviour(car.real_modal_form(labels), road,
                                       rv.road.Isotropic(), speed, car.wheel_positions)
    assert np.all(np.isfinite(ends.low)) and np.all(np.isfinite(ends.high))


@pytest.mark.parametrize("model", sorted(rv.vehicles.MODELS))
def test_every_output_of_every_model_analyses_without_a_numerical_warning(model):
    """All outputs (velocities and rotations too, some exactly zero at far points: 0/0 in a
    slope), on an unbounded road with a closed-form coherence: no RuntimeWarning (pytest
    turns one into an error) and every exponent a finite number (with partial coherence
    between the tracks no output cancels exactly, so none vanishes: NaN would be a
    genuine output misread as rounding noise)."""
    car = rv.vehicles.MODELS[model]()
    road = rv.road.KimKawatani(0.003)
    ends = rv.divergence.end_behaviour(car.real_modal_form(list(car.outputs.labels)), road,
                                       rv.road.Isotropic(), 20.0, car.wheel_positions)
    for exponents in (ends.low, ends.high):
        assert np.all(np.isfinite(exponents))
    rv.analyze(car, road, 20.0, coherence=rv.road.Isotropic())


@pytest.mark.parametrize("where, exponent, order, diverges", [
    ("high", -1.0 - 1e-12, 0, True), ("high", -1.0 - 1e-6, 0, False),
    ("low", -1.0 + 1e-12, 0, True), ("low", -1.0 + 1e-6, 0, False),
    ("high", -3.0 - 1e-12, 2, True), ("low", -3.0 + 1e-6, 2, False)])
def test_divergence_entries_share_the_checks_tolerance(where, exponent, order, diverges):
    """An exponent within 1e-9 of the boundary is the boundary (a log-log slope read off
    far bands is not exact): the Divergence entry answers as the check that made it."""
    from randvib.spectra import Divergence

    assert Divergence("r", where, exponent).diverges(order) is diverges


def _far_below(car, road, coherence, speed, label, f):
    """``G_y / G_road`` at ``f`` [Hz] by stacked LAPACK solves (the reference FRF) times the
    road factor: independent of the modal form and of the far bands."""
    H = car.frf(f, [label], method="reference").H                      # (nf, 1, N)
    L = rv.road.excitation(road, f, speed, car.wheel_positions, coherence=coherence).factor
    G_y = np.sum(np.abs(np.einsum("fpj,jtf->ptf", H, L)) ** 2, axis=1)[0]
    return G_y / (np.sum(np.abs(L) ** 2, axis=(0, 1)) / L.shape[0])


@pytest.mark.parametrize("speed", [0.3, 1.0, 3.0, 10.0, 40.0])
@pytest.mark.parametrize("model, label, infinite", [
    ("passenger_car", "stroke.FL", True),      # front track 1.522 m, rear 1.510 m
    ("passenger_car", "tire.RR.force", True),
    ("full_car", "stroke.FL", False)])          # equal tracks
def test_a_warp_of_tracks_of_unequal_widths_is_seen_at_every_speed(model, label, infinite,
                                                                   speed):
    """Reproduction (review): on independent tracks, front and rear tracks of different
    widths make the body twist under a long wave on one track, so a stroke follows the road
    height itself (order 0) below ~3e-4 cycles/m and its velocity above: an infinite
    variance on an ISO 8608 road without n_min. The far band a decade below the dynamics
    saw only the velocity at 0.3-3 m/s (finite there, infinite from 10 m/s). The reference
    solves confirm the order far below: ``G_y / G_road`` is a constant (5.5e-6 for the
    stroke, far above rounding) from 1e-10 to 1e-9 Hz, and falls as ``f²`` on the car with
    equal tracks."""
    car = rv.vehicles.MODELS[model]()
    road, coh = rv.road.ISO8608("C"), rv.road.Uncorrelated()
    ratio = _far_below(car, road, coh, speed, label, np.array([1e-10, 1e-9]))
    if infinite:
        assert ratio[0] > 1e-8
        np.testing.assert_allclose(ratio[1], ratio[0], rtol=1e-3)
    else:
        np.testing.assert_allclose(ratio[1] / ratio[0], 100.0, rtol=1e-3)
    f = np.geomspace(1e-4, 100.0, 3000)        # (the default grid starts too high at 0.3 m/s)
    res = rv.analyze(car, road, speed, f, coherence=coh, outputs=[label])
    if infinite:
        with pytest.warns(InfiniteVarianceWarning, match=rf"{label}: infinite variance .* "
                                                         r"band-limit the road \(n_min\)"):
            assert np.isinf(res.rms(label))
    else:
        assert np.isfinite(res.rms(label))


@pytest.mark.parametrize("speed", [0.3, 1.0, 20.0])
def test_the_lower_of_the_two_low_readings_is_kept(speed):
    """A soft-sprung half car's pitch follows the road's slope (order 1: ``G_y / G_road``
    grows 100-fold a decade in the reference solves) while the deep band loses it to
    rounding: the near band's reading stands, and on a ``w = 3`` road (``s = -3``) the
    exponent ``2 - 3 = -1`` makes the variance infinite."""
    car = rv.vehicles.half_car(ksf=100.0, ksr=100.0)
    road = rv.road.PowerLaw(2.56e-4, 3.0, 0.1)
    ratio = _far_below(car, road, None, speed, "body.pitch", np.array([1e-9, 1e-8, 1e-7]))
    np.testing.assert_allclose(ratio[1:] / ratio[:-1], 100.0, rtol=1e-6)
    from randvib.divergence import response_divergences

    found = response_divergences(car, road, None, speed, ["body.pitch"])
    assert found["body.pitch"].where == "low"
    np.testing.assert_allclose(found["body.pitch"].exponent, -1.0, rtol=0, atol=1e-6)


@pytest.mark.parametrize("damping", [3e3, 1e5, 3e5, 1e6])
def test_heavily_damped_designs_raise_no_false_alarm_far_below(damping):
    """Review reproduction: with 100 to 300 times the suspension damping the half car's
    eigenvalues lie 4e3-4e5 apart, and three decades below the dynamics the modal residues'
    rounding (flat in ``f``, like a term that follows the road height) stood 3e14 eps²
    above the rounding floor. A half car follows a single profile with its two rigid-body
    DOFs, so its strokes vanish towards 0 Hz: finite variances for any damping. The trust
    threshold there scales with the square of the pole spread (checked against numpy's
    eigenvalues of the state matrix)."""
    from randvib.divergence import _pole_spread, response_divergences

    car = rv.vehicles.half_car(csf=damping, csr=damping)
    n = car.n_dof
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(car.M, car.K), -np.linalg.solve(car.M, car.C)]])
    lam = np.abs(np.linalg.eigvals(A))
    maps = car.real_modal_form(["stroke.F", "stroke.R"])
    np.testing.assert_allclose(_pole_spread(maps.c0, maps.c1), lam.max() / lam.min(),
                               rtol=1e-8)
    assert response_divergences(car, rv.road.ISO8608("C"), None, 20.0,
                                ["stroke.F", "stroke.R"]) == {}


@pytest.mark.parametrize("coherence, deep", [(None, True), (rv.road.FullyCorrelated(), True),
                                             (rv.road.Uncorrelated(), True),
                                             (rv.road.Isotropic(), False),
                                             (rv.road.RationalCoherence(1.0, 2.0), False)])
def test_the_deep_band_is_read_only_where_the_road_factor_is_exact(coherence, deep,
                                                                   monkeypatch):
    """Partially coherent models tend to 1 at long wavelengths and lose ``1 - gamma²`` to
    rounding three decades below the dynamics: their low end is read in the near band
    only (30 far frequencies with the deep band, 20 without)."""
    import importlib

    dv = importlib.import_module("randvib.divergence")
    grids = []
    real = dv.excitation
    monkeypatch.setattr(dv, "excitation", lambda road, f, *a, **k: grids.append(f) or
                        real(road, f, *a, **k))
    car = rv.vehicles.full_car()
    dv.end_behaviour(car.real_modal_form(["body.accel"]), rv.road.ISO8608("C"), coherence,
                     20.0, car.wheel_positions)
    assert [g.size for g in grids] == [30 if deep else 20]


def test_a_resonance_beyond_the_grid_is_reported():
    """The quarter car's 11.3 Hz wheel hop above a grid to 5 Hz: the trend at the grid's top
    put 1 % of the tire force's variance outside, the truth (a grid to 2 kHz) is 16 %;
    analyze now says which mode is missed. A grid starting above the 1.9 Hz body mode
    misses that one; the default grid and a grid across both modes warn of nothing."""
    car = rv.vehicles.quarter_car()
    road = rv.road.ISO8608("B", n_min=0.011, n_max=2.83)
    with pytest.warns(rv.warnings.GridResolutionWarning,
                      match=r"the 11\.31 Hz mode \(wheel\.W\.z\) lies above the grid 0\.05–5 Hz"):
        res = rv.analyze(car, road, 30.0, np.geomspace(0.05, 5.0, 500))
    exact = rv.analyze(car, road, 30.0, np.geomspace(0.01, 2000.0, 200_000))
    missed = 1 - res.spectrum.variances(["tire.W.force"], warn=False)["tire.W.force"] \
        / exact.spectrum.variances(["tire.W.force"], warn=False)["tire.W.force"]
    assert 0.14 < missed < 0.17
    with pytest.warns(rv.warnings.GridResolutionWarning,
                      match=r"the 1\.894 Hz mode \(body\.z\) lies below the grid 3–100 Hz"):
        rv.analyze(car, road, 30.0, np.geomspace(3.0, 100.0, 2000))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        rv.analyze(car, road, 30.0)
        rv.analyze(car, road, 30.0, np.geomspace(0.3, 100.0, 2000))
        # over-damped modes have no resonance to miss (modes() puts this one's at
        # 0.198 and 108 Hz, zeta 2 and 5: outside the grid, inside the band)
        heavy = rv.vehicle.VehicleModel(name="heavy", dofs=car.dofs, M=car.M, C=200 * car.C,
                                        K=car.K, Kf=car.Kf, Cf=200 * car.Cf,
                                        wheels=car.wheels, outputs=car.outputs)
        fn = heavy.modes().frequency_hz
        assert fn[0] < 0.3 < 100.0 < fn[-1] and np.all(heavy.modes().damping_ratio > 1)
        rv.analyze(heavy, road, 30.0, np.geomspace(0.3, 100.0, 2000))
        # a mode outside the road's band is not the grid's to cover
        rv.analyze(car, rv.road.ISO8608("B", n_min=0.011, n_max=0.1), 30.0,
                   np.geomspace(0.3, 3.5, 2000))
