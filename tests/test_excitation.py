"""Excitation matrix: delays, coherence, Hermitian PSD, the csd sign convention, and the
grouping of wheels into tracks."""

import numpy as np
import pytest
from scipy import signal

import randvib as rv
from randvib.road import (
    ISO8608,
    Empirical,
    FullyCorrelated,
    Isotropic,
    Parkhilovskii,
    PowerLaw,
    RationalCoherence,
    Shift,
    Uncorrelated,
    WheelPosition,
    excitation,
    track_layout,
)

FOUR = [("FL", 1.3, 0.8), ("FR", 1.3, -0.8), ("RL", -1.5, 0.8), ("RR", -1.5, -0.8)]
SIX = [("1L", 2.8, 1.0), ("1R", 2.8, -1.0), ("2L", -0.55, 0.9), ("2R", -0.55, -0.9),
       ("3L", -1.85, 0.9), ("3R", -1.85, -0.9)]
MODELS = [FullyCorrelated(), Uncorrelated(), Isotropic(), Empirical(),
          RationalCoherence.for_iso_class("B"), Shift(0.35), Shift(0.35, width=1.8),
          Parkhilovskii(ISO8608("C"), PowerLaw(1e-4))]


TWO_TRACKS_3_AXLES = [(name, x, 0.9 if y > 0 else -0.9) for name, x, y in SIX]


@pytest.mark.parametrize("layout", [FOUR, TWO_TRACKS_3_AXLES], ids=["4 wheels", "2 tracks x3"])
@pytest.mark.parametrize("model", MODELS, ids=lambda m: type(m).__name__)
def test_excitation_is_hermitian_psd(model, layout):
    f = np.geomspace(0.05, 60, 300)
    S = excitation(ISO8608("C"), f, 17.0, layout, coherence=model).data
    scale = np.abs(S).max()
    np.testing.assert_allclose(S, np.conj(np.swapaxes(S, 1, 2)), rtol=0, atol=1e-14 * scale)
    lam = np.linalg.eigvalsh(S)
    scale = np.abs(S).max(axis=(1, 2))
    assert np.all(lam.min(axis=1) >= -1e-10 * scale)


def test_three_track_layout_with_consistent_models():
    f = np.geomspace(0.05, 60, 100)
    for model in (Isotropic(), Shift(0.2, width=1.0), Uncorrelated()):
        S = excitation(ISO8608("C"), f, 20.0, SIX, coherence=model).data
        assert np.linalg.eigvalsh(S).min() >= -1e-10 * np.abs(S).max()


def test_single_track_and_delay_closed_form():
    f = np.linspace(0.5, 30, 60)
    v, L = 12.0, 3.1
    S = excitation(ISO8608("D"), f, v, [("F", L / 2, 0.0), ("R", -L / 2, 0.0)])
    G = ISO8608("D").temporal(f, v)
    np.testing.assert_allclose(S.psd("F"), G, rtol=1e-14)
    np.testing.assert_allclose(S.csd("F", "R"), G * np.exp(1j * 2 * np.pi * f * L / v),
                               rtol=1e-12)
    single = excitation(ISO8608("D"), f, v, [("W", 0.0, 0.0)])
    np.testing.assert_allclose(single.psd("W"), G, rtol=1e-14)


def test_isotropic_cross_spectrum_between_tracks():
    f = np.linspace(0.5, 10, 20)
    v = 25.0
    S = excitation(ISO8608("C"), f, v, FOUR[:2], coherence=Isotropic())
    gamma = Isotropic()(f / v, 1.6, ISO8608("C"))   # FL/FR at y = +-0.8 m: 1.6 m apart
    np.testing.assert_allclose(S.csd("FL", "FR"), gamma * ISO8608("C").temporal(f, v),
                               rtol=1e-12)


def test_delay_sign_matches_a_delayed_signal_through_scipy_csd():
    """Rear wheel sees the front profile delayed by tau: G_FR = G e^{+i omega tau}.
    scipy.signal.csd(a, b) estimates E[conj(A) B] = conj(G_ab) (a textbook closed form)."""
    rng = np.random.default_rng(7)
    fs, lag = 200.0, 7
    x = rng.normal(size=200_000 + lag)
    front, rear = x[lag:], x[:-lag]          # rear(t) = front(t - lag/fs)
    fw, p = signal.csd(front, rear, fs=fs, nperseg=1024)
    est = np.conj(p)
    tau = lag / fs
    band = (fw > 1) & (fw < 60)
    phase_err = np.angle(est[band] * np.exp(-1j * 2 * np.pi * fw[band] * tau))
    assert np.max(np.abs(phase_err)) < 0.1
    # and randvib's matrix has the same phase for wheels tau*v apart
    v = 10.0
    S = excitation(ISO8608("C"), fw[band], v, [("F", tau * v, 0), ("R", 0.0, 0)])
    np.testing.assert_allclose(np.angle(S.csd("F", "R") * np.exp(-1j * 2 * np.pi * fw[band]
                                                                 * tau)), 0.0, atol=1e-9)


def test_shift_gives_rank_one_matrix_for_two_tracks():
    f = np.linspace(1, 20, 30)
    S = excitation(ISO8608("C"), f, 20.0, FOUR[:2], coherence=Shift(0.5)).data
    lam = np.linalg.eigvalsh(S)
    assert np.all(np.abs(lam[:, 0]) <= 1e-12 * lam[:, 1])


def test_invalid_inputs():
    f = np.linspace(1, 20, 30)
    with pytest.raises(ValueError, match="speed: must be > 0, got 0"):
        excitation(ISO8608("C"), f, 0, FOUR)
    with pytest.raises(ValueError, match="speed: must be > 0"):
        excitation(ISO8608("C"), f, -3.0, FOUR)
    with pytest.raises(ValueError, match="strictly increasing"):
        excitation(ISO8608("C"), f[::-1], 20.0, FOUR)
    with pytest.raises(TypeError, match="coherence"):
        excitation(ISO8608("C"), f, 20.0, FOUR, coherence=0.5)

    class AntiCorrelated(rv.road.Coherence):
        def _gamma(self, n, sep, psd):
            return np.full(n.shape, -0.9)

    with pytest.raises(ValueError, match="positive semi-definite"):
        excitation(ISO8608("C"), f, 20.0, SIX, coherence=AntiCorrelated())


def test_rv_namespace_names_exist():
    assert rv.road.ISO8608 is ISO8608 and rv.road.Isotropic is Isotropic


@pytest.mark.parametrize("wheels, tol, tracks, index", [
    (FOUR, 1e-6, [0.8, -0.8], [0, 1, 0, 1]),
    (SIX, 1e-6, [1.0, -1.0, 0.9, -0.9], [0, 1, 2, 3, 2, 3]),
    (SIX, 0.1, [1.0, -1.0], [0, 1, 0, 1, 0, 1]),        # |0.9 - 1.0| = 0.1 <= tol: joins
    (SIX, 0.099, [1.0, -1.0, 0.9, -0.9], [0, 1, 2, 3, 2, 3]),
    ([("A", 0.0, 0.0), ("B", 1.0, 0.06), ("C", 2.0, 0.11)], 0.1, [0.0, 0.11], [0, 0, 1]),
])
def test_track_layout_groups_wheels_within_tol_of_the_first_wheel_of_a_track(wheels, tol,
                                                                             tracks, index):
    """Hand-worked groupings; C (0.11) is within tol of B (0.06) but not of the track
    opened by A (0.0), so it opens its own track."""
    lay = track_layout(wheels, tol)
    np.testing.assert_allclose(lay.track_y, tracks, rtol=0, atol=0)
    assert lay.track_of.tolist() == index and len(lay) == len(tracks)
    objects = track_layout([WheelPosition(*w) for w in wheels], tol)
    assert objects.track_of.tolist() == index
    car = rv.vehicles.full_car()
    assert track_layout(car.wheels).track_of.tolist() == [0, 1, 0, 1]
    with pytest.raises(ValueError, match="tol: must be >= 0, got -1"):
        track_layout(wheels, -1.0)


# ---------------------------------------------------------------- the value-keyed cache

def test_excitation_cache_reuses_equal_values_only():
    from randvib.road.excitation import EXCITATION_CACHE

    EXCITATION_CACHE.clear()
    hits = EXCITATION_CACHE.hits
    wheels = [("FL", 1.2, 0.76), ("FR", 1.2, -0.76), ("RL", -1.8, 0.755), ("RR", -1.8, -0.755)]
    f = np.geomspace(0.5, 30.0, 64)
    args = (ISO8608("C"), f, 22.0, wheels)
    a = excitation(*args, coherence=Isotropic())
    b = excitation(ISO8608("C"), f.copy(), 22.0, list(wheels), coherence=Isotropic())
    assert b is a and EXCITATION_CACHE.hits == hits + 1
    c = excitation(*args[:2], 23.0, wheels, coherence=Isotropic())      # another speed
    assert c is not a
    fresh = excitation(*args, coherence=Isotropic(), cache=False)
    np.testing.assert_array_equal(fresh.data, a.data)
    with pytest.raises(ValueError):
        a.factor[0, 0, 0] = 1.0                                          # read-only


@pytest.mark.parametrize(("same_track", "tracks"), [(None, 2), (0.001, 4), (0.02, 2)])
def test_same_track_tolerance_groups_wheels(same_track, tracks):
    """Uncorrelated: front and rear tracks 5 mm apart are one track by default (5 cm)."""
    from randvib.road.excitation import WheelPosition, track_layout

    pos = [WheelPosition("FL", 1.2, 0.760), WheelPosition("FR", 1.2, -0.760),
           WheelPosition("RL", -1.8, 0.755), WheelPosition("RR", -1.8, -0.755)]
    model = rv.road.Uncorrelated(same_track=same_track)
    assert len(track_layout(pos, model.same_track).track_y) == tracks


@pytest.mark.parametrize("wheel", [("A", 0.0), ("A", 0.0, 0.5, 1.0), "A", ("A", "front", 0.5)])
def test_a_malformed_wheel_is_named(wheel):
    """(A 2-tuple raised 'WheelPosition.__init__() missing 1 required positional argument'.)"""
    with pytest.raises(TypeError, match=r"wheels: each wheel is \(name, x \[m\], y \[m\]\), got"):
        excitation(ISO8608("C"), np.geomspace(1.0, 10.0, 5), 20.0, [wheel])
