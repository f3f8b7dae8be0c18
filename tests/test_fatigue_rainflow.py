"""Time-domain check: rainflow counting of Gaussian records synthesised from the same PSD.

Records: harmonic superposition on the FFT grid of the record (deterministic amplitudes
sqrt(2 G df), independent uniform phases), so the record's discrete spectrum is exactly the
PSD the spectral methods see. Rainflow counting: fatpack (ASTM E1049 four-point algorithm,
residue closed by the usual repetition), 4096 load classes. Miner damage sum (S_range/2)^k / C.
"""

import fatpack
import numpy as np
import pytest

import randvib as rv
from randvib.fatigue import damage_rate

DURATION = 600.0          # s per record
FS = 400.0                # Hz (5x the top of the grid, 7x the road's band limit at 20 m/s)
SEEDS = (0, 1, 2, 3)      # numpy default_rng seeds, one record each (2400 s in all)
K, C = 3.0, 1e12          # MPa, amplitude-based; k = 3 as for welded steel (EN 1993-1-9)


def _record(f, psd, seed):
    n = int(DURATION * FS)
    fk = np.fft.rfftfreq(n, 1.0 / FS)
    assert np.allclose(fk[1:f.size + 1], f)              # the PSD lives on the FFT grid
    G = np.zeros(fk.size)
    G[1:f.size + 1] = psd
    phase = np.random.default_rng(seed).uniform(0.0, 2 * np.pi, fk.size)
    X = np.sqrt(G * (fk[1] - fk[0]) / 2.0) * n * np.exp(1j * phase)
    return np.fft.irfft(X, n)


def _rainflow_damage_rate(f, psd):
    out = []
    for seed in SEEDS:
        ranges = fatpack.find_rainflow_ranges(_record(f, psd, seed), k=4096)
        out.append(np.sum((ranges / 2.0) ** K) / C / DURATION)
    return np.array(out)


@pytest.fixture(scope="module")
def spring_stress():
    """Coil-spring stress of a quarter car (stress proportional to the suspension stroke,
    5 MPa per mm) at 20 m/s on an ISO 8608 class C road: broad band, alpha2 = 0.34."""
    f = np.arange(1, int(80.0 * DURATION) + 1) / DURATION       # 1/600 ... 80 Hz
    road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    res = rv.analyze(rv.vehicles.quarter_car(), road, 20.0, f, outputs=["stroke.W"])
    return f, (5.0e3) ** 2 * res.psd("stroke.W")                  # MPa²/Hz


@pytest.mark.reference(
    source="fatpack rainflow counting (ASTM E1049) of synthesized records; Dirlik (1985) "
           "[dirlik1985]",
    quantity="damage rate of a broadband vehicle stress: rainflow of time records vs Dirlik",
    tolerance="rtol 0.05")
def test_rainflow_damage_matches_dirlik_on_a_broadband_vehicle_stress(spring_stress):
    f, psd = spring_stress
    assert float(rv.fatigue.spectral_moments(f, psd).alpha2) < 0.5      # broad band
    rf = _rainflow_damage_rate(f, psd)
    dirlik = damage_rate(f, psd, k=K, C=C, method="dirlik")
    assert rf.mean() == pytest.approx(dirlik, rel=0.05)
    # the estimate is precise enough for the 5 % check to mean something
    assert rf.std() / np.sqrt(rf.size) < 0.01 * rf.mean()


def test_narrowband_bound_is_conservative_for_broadband_records(spring_stress):
    """For k >= 1 the narrow-band damage bounds the rainflow damage (Rychlik 1993, "On the
    'narrow-band' approximation for expected fatigue damage", Probab. Eng. Mech. 8:1–4);
    for broad-band stresses the margin (here 10-100 %) dwarfs the sampling scatter."""
    f, psd = spring_stress
    bimodal = (np.where((f > 2) & (f < 6), 40.0, 0.0) + np.where((f > 40) & (f < 50), 8.0, 0.0))
    for G in (psd, bimodal):
        rf = _rainflow_damage_rate(f, G)
        nb = damage_rate(f, G, k=K, C=C, method="narrowband")
        assert nb > rf.mean() + 5 * rf.std()
