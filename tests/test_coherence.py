"""Coherence models: Heath's integral against closed forms; limits of the other models."""

import itertools

import numpy as np
import pytest
from scipy import special

from randvib.road import (
    ISO8608,
    Empirical,
    FirstOrderRational,
    FullyCorrelated,
    Isotropic,
    Parkhilovskii,
    PowerLaw,
    RationalCoherence,
    Shift,
    Uncorrelated,
)


@pytest.mark.reference(
    source="Heath (1987) [heath1987]: γ = ΩB K1(ΩB) for an isotropic w = 2 road",
    quantity="isotropic coherence, numerical integral and fast path",
    tolerance="atol 1e-6")
@pytest.mark.parametrize("B", [0.3, 1.3, 1.8, 3.0])
def test_heath_numeric_equals_bessel_closed_form_for_w2(B):
    """Isotropic road with Gd ~ n^-2: gamma(Omega) = Omega B K1(Omega B) (Heath's closed
    form)."""
    n = np.geomspace(1e-4, 20.0, 400)
    gamma = Isotropic(method="numeric")(n, B, ISO8608("C"))
    x = 2 * np.pi * n * B
    np.testing.assert_allclose(gamma, x * special.k1(x), rtol=0, atol=1e-6)
    # the closed-form fast path agrees with the numerical integral
    np.testing.assert_allclose(Isotropic()(n, B, ISO8608("C")), gamma, rtol=0, atol=1e-6)


@pytest.mark.parametrize("a", [0.2, 1.0])
def test_heath_numeric_for_exponential_correlation(a):
    """S = S0/(Omega²+a²) <-> R = e^{-a rho}, a valid isotropic correlation; its cross-spectrum
    (1/2pi) integral e^{-a sqrt(X²+Y²)} e^{-i Omega X} dX gives gamma = r Y K1(r Y),
    r = sqrt(a² + Omega²) (Gradshteyn & Ryzhik 3.961.2)."""
    Y = 1.5
    n = np.geomspace(1e-3, 5.0, 200)
    gamma = Isotropic(method="numeric")(n, Y, FirstOrderRational(S0=1e-5, a=a))
    r = np.sqrt(a ** 2 + (2 * np.pi * n) ** 2)
    np.testing.assert_allclose(gamma, r * Y * special.k1(r * Y), rtol=0, atol=2e-6)


@pytest.mark.parametrize("B, n_max", [(1.8, 2.83), (0.9, 1.0)])
def test_heath_band_limited_road_matches_adaptive_quadrature(B, n_max):
    """A band-limited PSD vanishes for sqrt(n² + eta²) > n_max, a jump in Heath's integrand
    at eta = sqrt(n_max² - n²); the reference is scipy's adaptive quad on sub-intervals that
    end exactly there (half Bessel periods before it)."""
    from scipy import integrate

    road = ISO8608("C", n_min=0.011, n_max=n_max)
    n = np.geomspace(0.012, 0.999 * n_max, 25)
    got = Isotropic()(n, B, road)
    c = 2 * np.pi * B

    def reference(nn):
        edge = np.sqrt(n_max ** 2 - nn ** 2)
        cuts = [*np.arange(0.0, edge, 1 / (2 * B)), edge]
        total = sum(integrate.quad(lambda e: road(np.array([np.hypot(nn, e)]))[0]
                                   * special.j1(c * e), lo, hi, epsabs=0, epsrel=1e-12,
                                   limit=200)[0] for lo, hi in itertools.pairwise(cuts))
        return 1.0 - c * total / road(np.array([nn]))[0]

    np.testing.assert_allclose(got, [reference(x) for x in n], rtol=0, atol=1e-9)


def test_heath_general_power_law_limits():
    g = Isotropic()(np.array([1e-5, 0.05, 0.5, 5.0]), 1.8, PowerLaw(1e-4, w=2.5))
    assert g[0] == pytest.approx(1.0, abs=1e-4)
    assert np.all(np.diff(g) < 0) and g[-1] == pytest.approx(0.0, abs=1e-6)


def _isotropic_power_law_reference(n: float, B: float, w: float) -> float:
    """The coherence of an isotropic surface whose profiles fall as n^-w, from its 2-D
    spectrum ~ (n² + eta²)^-(w+1)/2: its cosine transform across the tracks over its
    integral (scipy's QAWF and QAGI quadratures, not Heath's form)."""
    from scipy import integrate

    mu = 0.5 * (w + 1.0)
    total = integrate.quad(lambda e: (n * n + e * e) ** -mu, 0.0, np.inf, epsabs=0.0,
                           epsrel=1e-13)[0]
    cross = integrate.quad(lambda e: (n * n + e * e) ** -mu, 0.0, np.inf, weight="cos",
                           wvar=2.0 * np.pi * B, epsabs=1e-12 * total, limlst=200)[0]
    return cross / total


@pytest.mark.reference(
    source="Gradshteyn & Ryzhik 3.771.2 [gradshteyn2007], checked by quadrature of the "
           "isotropic spectrum",
    quantity="isotropic coherence of a power-law road of any w, with or without n_min",
    tolerance="atol 1e-9 (closed form), 1e-6 (Heath's integral)")
@pytest.mark.parametrize("w", [1.5, 2.0, 2.5, 3.0])
@pytest.mark.parametrize("B", [0.9, 1.8])
def test_power_law_coherence_closed_form(w, B):
    """gamma = 2^(1-nu)/Gamma(nu) x^nu K_nu(x), nu = w/2: equal to an independent quadrature
    of the isotropic spectrum, and to randvib's numerical Heath integral, with and without
    n_min (above n_min the integrand never reads the PSD below it); 0 below n_min."""
    import warnings

    n = np.array([0.012, 0.05, 0.2, 0.6, 2.0])
    reference = [_isotropic_power_law_reference(x, B, w) for x in n]
    for road in (PowerLaw(1e-4, w=w), PowerLaw(3e-5, w=w, n_min=0.011)):
        closed = Isotropic()(n, B, road)
        np.testing.assert_allclose(closed, reference, rtol=0, atol=1e-9)
        numeric = Isotropic(method="numeric")(n, B, road)
        np.testing.assert_allclose(closed, numeric, rtol=0, atol=1e-6)
    below = np.array([0.0, 0.005, 0.0109])
    with warnings.catch_warnings():
        warnings.simplefilter("error")            # (no overflow or underflow warnings)
        for method in ("auto", "numeric"):
            got = Isotropic(method=method)(below, B, PowerLaw(1e-4, w=w, n_min=0.011))
            assert got.tolist() == [1.0, 0.0, 0.0]
        # (scipy's kve is NaN above x ~ 1e9: that gave gamma = 1 at n = 1e9)
        ends = Isotropic()(np.array([1e-300, 1e-12, 50.0, 1e5, 1e9, 1e12]), B,
                           PowerLaw(1e-4, w=w))
    np.testing.assert_allclose(ends, [1.0, 1.0, 0.0, 0.0, 0.0, 0.0], rtol=0, atol=1e-9)


@pytest.mark.parametrize("road", [ISO8608("C", n_min=0.011), PowerLaw(1e-4, w=3.0),
                                  PowerLaw(1e-4, w=2.5, n_min=0.02)])
def test_power_law_without_n_max_takes_no_numerical_integral(road, monkeypatch):
    """A power law without n_max costs no quadrature, however far the grid reaches: the
    numerical integral's nodes grow as 20 max(n) (measured before the closed form served
    roads with n_min: 3 s for a 2000-point grid to 1 kHz at 20 m/s, 154 s to 100 kHz). A
    band-limited road still takes the integral."""
    def refuse(*args):
        raise AssertionError("the numerical integral ran")

    monkeypatch.setattr(Isotropic, "_numeric", refuse)
    g = Isotropic()(np.geomspace(0.02, 5e4, 2000), 1.8, road)
    assert np.all(np.isfinite(g)) and g[0] > 0.5 and g[-1] == 0.0
    with pytest.raises(AssertionError, match="numerical integral ran"):
        Isotropic()(np.array([0.05, 1.0]), 1.8, ISO8608("C", n_min=0.011, n_max=2.83))


def test_empirical_chen2019_reconstruction():
    B = 1.8
    model = Empirical()
    assert model(np.array([0.1]), B)[0] ** 2 == pytest.approx(0.1, rel=1e-12)
    assert model(np.array([0.0]), B)[0] == pytest.approx(1.0, abs=1e-14)
    mid = model(np.array([0.2, 1.0, 2.0]), B)
    np.testing.assert_allclose(mid ** 2, 0.1, rtol=1e-12)
    assert model(np.array([2.01]), B)[0] == 0.0
    r = 4 * B
    b = 10 * (1 - 0.1 ** (1 / r))
    assert model(np.array([0.05]), B)[0] == pytest.approx(np.sqrt((1 - 0.05 * b) ** r),
                                                          rel=1e-12)


@pytest.mark.reference(
    source="Chen et al. (2019) [chen2019] eq. 10 as printed",
    quantity="squared empirical coherence between wheel tracks",
    tolerance="rtol 1e-12")
@pytest.mark.parametrize("B", [1.0, 1.25, 1.8, 2.5])
def test_empirical_equals_the_published_form_above_min_separation(B):
    """Chen et al. (2019) eq. 10 as printed (a = 1, b = 10 (1 - 0.1^(1/r)), r = 4 B)."""
    n = np.array([0.0, 0.01, 0.03, 0.07, 0.1, 0.5, 2.0, 2.5])
    r = 4 * B
    b = 10 * (1 - 0.1 ** (1 / r))
    published = np.where(n <= 0.1, (1 - b * np.minimum(n, 0.1)) ** r, (1 - 0.1 * b) ** r)
    published[n > 2] = 0.0
    np.testing.assert_allclose(Empirical()(n, B) ** 2, published, rtol=1e-12, atol=1e-15)


def test_empirical_tends_to_full_coherence_as_the_tracks_coincide():
    """Reproduction (issue: near-coincident tracks): the plateau was forced to 0.1 for any
    separation and cancelled to 0 below ~1.5 cm; now log coh² scales with the separation
    below min_separation, continuous there, and -> 0 (gamma -> 1) as B -> 0."""
    model = Empirical()
    n = np.array([0.02, 0.1, 0.5, 1.5])
    assert np.all(model(np.array([0.5]), 0.01) ** 2 > 0.97)
    seps = np.array([1e-6, 1e-3, 0.01, 0.1, 0.5, 0.999999])
    log_c2 = np.array([np.log(model(n, B) ** 2) for B in seps])      # (seps, n)
    reference = np.log(model(n, 1.0) ** 2)
    np.testing.assert_allclose(log_c2, np.outer(seps, reference), rtol=1e-9, atol=1e-15)
    assert np.all(np.diff(log_c2, axis=0) < 0)                       # decreasing in B
    # tracks 10 cm apart (a tandem truck's front and rear tracks) stay strongly coherent
    assert model(np.array([0.1]), 0.1)[0] ** 2 == pytest.approx(0.1 ** 0.1, rel=1e-12)
    with pytest.raises(ValueError, match="min_separation"):
        Empirical(min_separation=0.0)


def test_rational_chrono_presets():
    model = RationalCoherence.for_iso_class("C")
    assert (model.omega_p, model.p) == (3.0, 1.3)
    Om = 2 * np.pi * np.array([0.0, 0.5])
    np.testing.assert_allclose(model(Om / (2 * np.pi), 1.8),
                               (1 + (Om * 1.8 / 3.0) ** 2) ** -1.3, rtol=1e-14)
    with pytest.raises(ValueError, match="road_class"):
        RationalCoherence.for_iso_class("F")


def test_parkhilovskii_limits():
    road = ISO8608("C")
    no_slope = Parkhilovskii(road, PowerLaw(1e-30))
    np.testing.assert_allclose(no_slope(np.array([0.1, 1.0]), 1.8), 1.0, atol=1e-12)
    # f and (B/2) c equally strong: the tracks are uncorrelated
    balanced = Parkhilovskii(road, PowerLaw(256e-6 / 0.81))
    np.testing.assert_allclose(balanced(np.array([0.1, 1.0]), 1.8), 0.0, atol=1e-12)
    np.testing.assert_allclose(balanced.road(1.8)(0.1), 2 * 256e-6, rtol=1e-12)


def test_shift_is_a_pure_phase_with_sign_of_separation():
    model = Shift(lag=0.4)
    n = np.array([0.1, 0.7])
    g = model(n, 1.8)
    np.testing.assert_allclose(np.abs(g), 1.0, rtol=1e-14)
    np.testing.assert_allclose(g, np.exp(1j * 2 * np.pi * n * 0.4), rtol=1e-14)
    np.testing.assert_allclose(model(n, -1.8), np.conj(g), rtol=1e-14)


@pytest.mark.parametrize("model", [FullyCorrelated(), Uncorrelated(), Isotropic(), Empirical(),
                                   RationalCoherence(3.0, 1.3), Shift(0.3)])
def test_coherence_magnitude_at_most_one_and_one_at_zero_separation(model):
    n = np.geomspace(1e-3, 10, 50)
    g = model(n, 1.6, ISO8608("C"))
    assert np.all(np.abs(g) <= 1 + 1e-12)
    np.testing.assert_allclose(model(n, 0.0, ISO8608("C")), 1.0)


def test_empirical_roll_is_continuous_in_the_track_difference():
    """Reproduction (tandem truck roll x1.48): with front and rear tracks 10 cm apart the
    published form made same-side wheels nearly independent, so the body roll jumped from
    1.27 to 1.93 rad/s² between equal tracks and tracks 1 cm apart; now it changes
    smoothly with the track difference."""
    import randvib as rv

    road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)

    def roll(track_f, coherence):
        res = rv.analyze(rv.vehicles.tandem_truck(track_f=track_f), road, 20.0,
                         coherence=coherence)
        return res.rms("body.roll_accel")

    equal = roll(1.8, Empirical())
    assert roll(1.81, Empirical()) == pytest.approx(equal, rel=0.02)
    assert equal < roll(1.9, Empirical()) < roll(2.0, Empirical())
    published = Empirical(min_separation=1e-6)          # the printed formula at any width
    assert roll(1.81, published) / roll(1.8, published) > 1.4


# ---------------------------------------------------------------- the same-track tolerance

def _models(same_track=None):
    kw = {} if same_track is None else {"same_track": same_track}
    road = ISO8608("C", n_min=0.011, n_max=2.83)
    return {"FullyCorrelated": FullyCorrelated(**kw), "Uncorrelated": Uncorrelated(**kw),
            "Isotropic": Isotropic(road, **kw), "Empirical": Empirical(**kw),
            "RationalCoherence": RationalCoherence(0.2, 2.0, **kw),
            "Parkhilovskii": Parkhilovskii(road, road, **kw),
            "Shift": Shift(0.3, **kw), "Shift(width)": Shift(0.3, 1.5, **kw)}


#: defaults [m]: round-off for models continuous at zero separation, 5 cm for the two that
#: jump there (module docstring of randvib.road.coherence)
DEFAULTS = {"FullyCorrelated": 1e-6, "Uncorrelated": 0.05, "Isotropic": 1e-6,
            "Empirical": 1e-6, "RationalCoherence": 1e-6, "Parkhilovskii": 1e-6,
            "Shift": 0.05, "Shift(width)": 1e-6}


@pytest.mark.parametrize("name", list(DEFAULTS))
def test_every_model_has_a_documented_same_track_tolerance(name):
    model = _models()[name]
    assert model.same_track == DEFAULTS[name]
    wide = _models(same_track=0.02)[name]
    assert wide.same_track == 0.02 and "same_track=0.02" in repr(wide)
    n = np.array([0.05, 0.5])
    np.testing.assert_array_equal(wide(n, 0.019), 1.0)        # one track
    if name != "FullyCorrelated":
        assert not np.allclose(wide(n, 1.5), 1.0)             # distinct tracks


def test_unequal_tracks_are_one_track_for_uncorrelated_roads():
    """Issue 21: a car whose rear track is 0.1 mm narrower saw independent rear profiles.
    With the 5 cm default its rear wheels run in the front tracks, as with equal tracks."""
    import randvib as rv

    road = ISO8608("C", n_min=0.011, n_max=2.83)
    equal = rv.vehicles.passenger_car(track_r=1.522)
    unequal = rv.vehicles.passenger_car(track_r=1.5219)
    f = rv.default_frequency_grid(equal)
    a = rv.ride_indices(equal, road, 22.0, f=f, coherence=Uncorrelated())
    b = rv.ride_indices(unequal, road, 22.0, f=f, coherence=Uncorrelated())
    assert b.pitch_accel_rms == pytest.approx(a.pitch_accel_rms, rel=1e-3)
    split = rv.ride_indices(unequal, road, 22.0, f=f, coherence=Uncorrelated(same_track=0.0))
    assert split.pitch_accel_rms > 1.03 * a.pitch_accel_rms


def test_negative_same_track_is_refused():
    with pytest.raises(ValueError, match="same_track: must be >= 0"):
        Uncorrelated(same_track=-1.0)


@pytest.mark.parametrize("level", ["A", "E", "H"])
def test_isotropic_integral_is_shared_by_roads_of_one_shape(level):
    """Heath's gamma depends on the PSD's shape, not its level: a class-C band-limited road's
    integral serves every ISO 8608 class and equals a fresh evaluation (quadrature on the
    other class's own PSD, cache emptied first) to round-off; a returned array changed by the
    caller does not change the cache."""
    from randvib.road.coherence import ISOTROPIC_CACHE

    n = np.geomspace(0.012, 2.5, 300)
    model = Isotropic()
    ISOTROPIC_CACHE.clear()
    fresh = model(n, 1.6, ISO8608(level, n_min=0.011, n_max=2.83))
    ISOTROPIC_CACHE.clear()
    first = model(n, 1.6, ISO8608("C", n_min=0.011, n_max=2.83))
    first[:] = 7.0                                         # the caller's copy only
    entries = len(ISOTROPIC_CACHE)
    shared = model(n, 1.6, ISO8608(level, n_min=0.011, n_max=2.83))
    assert len(ISOTROPIC_CACHE) == entries == 1
    np.testing.assert_allclose(shared, fresh, rtol=1e-13, atol=1e-15)
    # a different shape (another band edge, another waviness) is another entry
    model(n, 1.6, ISO8608("C", n_min=0.011, n_max=2.0))
    model(n, 1.6, PowerLaw(1e-4, w=2.5, n_min=0.011, n_max=2.83))
    assert len(ISOTROPIC_CACHE) == 3


class _Plateau(PowerLaw):
    """A power law flattened below 0.05 cycles/m: another shape, though a PowerLaw."""

    def _gd(self, n):
        return self.Gd0 * (np.maximum(n, 0.05) / self.n0) ** (-self.w)


def test_a_power_law_subclass_with_its_own_formula_is_not_served_a_plain_power_law():
    from randvib.road.coherence import ISOTROPIC_CACHE

    n = np.geomspace(0.012, 2.5, 200)
    ISOTROPIC_CACHE.clear()
    fresh = Isotropic()(n, 1.6, _Plateau(256e-6, n_min=0.011, n_max=2.83))
    ISOTROPIC_CACHE.clear()
    Isotropic()(n, 1.6, ISO8608("C", n_min=0.011, n_max=2.83))
    served = Isotropic()(n, 1.6, _Plateau(256e-6, n_min=0.011, n_max=2.83))
    np.testing.assert_allclose(served, fresh, rtol=1e-13, atol=1e-15)
    assert np.abs(served - Isotropic()(n, 1.6, ISO8608("C", n_min=0.011,
                                                       n_max=2.83))).max() > 0.05


def test_parkhilovskii_tracks_of_other_separations_or_models_are_other_roads():
    """Two track roads of one model (or of two models) are different values: the excitation
    cache and the coherence cache must not serve one for the other."""
    from randvib._memo import value_key

    model = Parkhilovskii(PowerLaw(Gd0=256e-6), PowerLaw(Gd0=256e-6 / 3))
    other = Parkhilovskii(PowerLaw(Gd0=256e-6), PowerLaw(Gd0=1e-6))
    assert value_key(model.road(0.2)) != value_key(model.road(2.0))
    assert value_key(model.road(2.0)) != value_key(other.road(2.0))
    assert value_key(model.road(2.0)) == value_key(model.road(2.0))
    n = np.array([0.05, 0.3])
    np.testing.assert_allclose(model.road(0.2)(n), model.track_psd(n, 0.2), rtol=1e-15)


def test_track_matrix_reuses_mirrored_separations():
    """Four tracks in the order ``track_layout`` gives FL, FR, RL, RR (front and rear track
    widths 1.6 and 1.5 m), so that FL-RR and FR-RL are the same separation with opposite
    signs: the matrix equals the pairwise evaluation, gamma_ab = model(y_a - y_b), for a
    complex model (Shift: the sign matters, gamma(-s) = conj(gamma(s))) and the isotropic
    one."""
    from randvib.road import track_coherence_matrix, track_layout

    wheels = [("FL", 1.3, 0.8), ("FR", 1.3, -0.8), ("RL", -1.4, 0.75), ("RR", -1.4, -0.75)]
    y = [float(v) for v in track_layout(wheels, 1e-6).track_y]
    assert y == [0.8, -0.8, 0.75, -0.75]
    n = np.geomspace(0.02, 2.0, 50)
    road = ISO8608("C", n_min=0.011, n_max=2.83)
    for model in (Shift(lag=0.4, width=1.6), Isotropic()):
        gam = track_coherence_matrix(n, y, model, road)
        for a, b in itertools.permutations(range(4), 2):
            np.testing.assert_allclose(gam[:, a, b], model(n, y[a] - y[b], road),
                                       rtol=1e-13, atol=1e-15)


@pytest.mark.parametrize("n", [np.array([0.05, 1.0, 300.0]),    # 3 rows of 1.4 MB a chunk
                               np.array([0.05, 1.0, 2500.0]),   # 1 row of 11 MB a chunk
                               np.geomspace(0.02, 30.0, 300)],  # full chunks of 16 MB
                         ids=["few rows", "one row", "full chunks"])
def test_isotropic_integral_memory_estimate_bounds_its_peak(n, monkeypatch):
    """The memory guard of the numerical isotropic integral (taken by ``method="numeric"``;
    a power law with n_min has a closed form) counts what the integral really holds:
    tracemalloc's peak stays below the estimate, and the estimate within 2x of it (a guard
    that refuses work that would fit is no better than one that lets through work that
    will not)."""
    import tracemalloc

    from randvib.road import coherence as coherence_module

    estimates = []
    monkeypatch.setattr(coherence_module, "check_memory",
                        lambda nbytes, *a: estimates.append(nbytes))
    road = ISO8608("C", n_min=0.011)
    tracemalloc.start()
    try:
        Isotropic(method="numeric")(n, 1.8, road)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert len(estimates) == 1
    assert peak <= estimates[0] <= 2.0 * peak


def test_isotropic_integral_too_large_is_refused_up_front():
    """Nodes up to 20 n_max: with n near 5e4 cycles/m, ~1e9 bytes a row; refused under a
    limit of 100 MB before any node array exists."""
    import randvib as rv
    from randvib import WorkTooLargeError

    rv.set_memory_limit("100 MB")
    try:
        with pytest.raises(WorkTooLargeError, match=r"n: the isotropic coherence integral"):
            Isotropic(method="numeric")(np.array([0.05, 5e4]), 1.8,
                                        ISO8608("C", n_min=0.011))
    finally:
        rv.set_memory_limit(None)
