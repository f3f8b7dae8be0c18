"""Welch spectral-matrix estimate against scipy.signal.csd (element by element), Parseval's
closed form for a windowed cosine, the phase of a delayed copy, and bad input."""

import numpy as np
import pytest
from scipy import signal

from randvib.estimate import default_nperseg, welch_spectrum


@pytest.mark.parametrize("p, n, nperseg, fs", [
    (1, 5000, 512, 100.0),
    (3, 4097, 1024, 250.0),       # even segments: a Nyquist bin
    (4, 3001, 255, 2.0),          # odd segments: no Nyquist bin
    (2, 777, 777, 10.0),          # one segment
    (5, 20000, None, 20.0),       # default segment length
])
@pytest.mark.reference(
    source="scipy.signal.csd (independent library)",
    quantity="every element of the Welch spectral matrix equals conj(csd(a, b)); frequencies",
    tolerance="rtol 1e-12")
def test_every_element_is_the_conjugate_of_scipy_csd(p, n, nperseg, fs):
    """randvib's S_ab = E[A conj(B)] is conj(scipy.signal.csd(a, b)) for every pair."""
    rng = np.random.default_rng(p * n)
    x = rng.normal(size=(p, n)) + np.linspace(0, 3, n)            # a trend per segment too
    x[-1] = np.convolve(x[0], [0.5, 1.0, -0.3], mode="same")       # correlated with x[0]
    S = welch_spectrum(x, fs, [f"r{j}" for j in range(p)], "m", nperseg=nperseg)
    seg = default_nperseg(n) if nperseg is None else nperseg
    for a in range(p):
        for b in range(p):
            f, pab = signal.csd(x[a], x[b], fs=fs, nperseg=seg)
            np.testing.assert_allclose(S.f, f, rtol=1e-15, atol=0)
            np.testing.assert_allclose(S.csd(f"r{a}", f"r{b}"), np.conj(pab), rtol=1e-12,
                                       atol=1e-12 * np.abs(pab).max())


@pytest.mark.parametrize("cycles", [3, 17, 100])
def test_windowed_cosine_carries_its_mean_square(cycles):
    """Parseval: sum_k G_k df = sum (w x)² / sum w² per segment, which for a cosine with an
    integer number (>= 3) of periods per segment is exactly A²/2 (the Hann window's squared
    harmonics reach only 2 periods per segment)."""
    nperseg, fs, amp = 512, 64.0, 0.3
    t = np.arange(8 * nperseg) / fs
    x = amp * np.cos(2 * np.pi * cycles * fs / nperseg * t + 0.4)
    S = welch_spectrum(x, fs, ["x"], "m", nperseg=nperseg)
    df = S.f[1] - S.f[0]
    assert np.sum(S.psd("x")) * df == pytest.approx(amp ** 2 / 2, rel=1e-12)


@pytest.mark.parametrize("delay_fraction", [0.1, 0.25, 0.4])
def test_cross_spectrum_phase_of_a_delayed_copy(delay_fraction):
    """b(t) = a(t - tau): with e^{+i w t}, S_ab = E[A conj(B)] has phase +w tau."""
    nperseg, fs, f0 = 256, 100.0, 12.5
    t = np.arange(16 * nperseg) / fs
    tau = delay_fraction / f0
    a, b = np.cos(2 * np.pi * f0 * t), np.cos(2 * np.pi * f0 * (t - tau))
    S = welch_spectrum(np.array([a, b]), fs, ["a", "b"], nperseg=nperseg)
    k = int(np.argmin(np.abs(S.f - f0)))
    assert S.f[k] == f0
    assert np.angle(S.csd("a", "b")[k]) == pytest.approx(2 * np.pi * f0 * tau, abs=1e-9)
    np.testing.assert_allclose(S.csd("b", "a"), np.conj(S.csd("a", "b")), rtol=1e-15)


def test_long_segments_are_cut_to_the_record_and_defaults():
    x = np.random.default_rng(0).normal(size=(2, 300))
    long = welch_spectrum(x, 1.0, ["a", "b"], nperseg=1000)
    exact = welch_spectrum(x, 1.0, ["a", "b"], nperseg=300)
    np.testing.assert_array_equal(long.data, exact.data)
    assert welch_spectrum(x[0], 1.0).labels == ("x0",)
    assert default_nperseg(100_000) == 8192 and default_nperseg(10) == 10
    assert default_nperseg(640_000, fraction=64, minimum=64) == 8192


@pytest.mark.parametrize("kwargs, match", [
    (dict(records=np.full((2, 50), np.nan)), "records: contains NaN"),
    (dict(records=np.zeros((2, 3, 4))), r"records: expected shape \(p, n\)"),
    (dict(records=np.zeros((2, 1))), "records: need at least 2 samples"),
    (dict(fs=0.0), "fs: must be > 0, got 0.0"),
    (dict(labels=["a"]), "labels: expected 2 names"),
    (dict(nperseg=1), "nperseg: must be an integer >= 2, got 1"),
    (dict(nperseg=12.5), "nperseg: must be an integer >= 2, got 12.5"),
])
def test_bad_input(kwargs, match):
    args = dict(records=np.zeros((2, 50)), fs=1.0, labels=["a", "b"])
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        welch_spectrum(args.pop("records"), args.pop("fs"), args.pop("labels"), **args)
