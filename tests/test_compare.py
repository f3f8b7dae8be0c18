"""Time-vs-frequency cross-check: RMS and Welch PSD of Newmark simulations against the
frequency-domain analysis of the same vehicle, road band and speed."""

import pytest

import randvib as rv
from randvib.road import ISO8608, Isotropic
from randvib.timedomain import crosscheck
from randvib.timedomain.simulate import default_step

ROAD = ISO8608("C", n_min=0.011, n_max=2.83)


@pytest.mark.slow
@pytest.mark.parametrize("name, duration", [("quarter_car", 2400.0), ("full_car", 2400.0),
                                            ("walking_beam", 2400.0)])
def test_time_domain_rms_agrees_with_frequency_domain(name, duration):
    """Fixed seed, at the modes' time step (simulate's default). Over 8 seeds the relative
    RMS differences scattered without bias, with a standard deviation of about 1.5 % (full
    car, 600 s) and 0.9 % (walking beam, 1200 s); at 2400 s the 3 % tolerance sits at four
    to five standard deviations."""
    vehicle = rv.vehicles.MODELS[name]()
    cc = crosscheck(vehicle, ROAD, 20.0, duration=duration, rng=2024, coherence=Isotropic(),
                    dt=default_step(vehicle))
    for row in cc.table:
        assert abs(row["rel_diff"]) < 0.03, cc.summary()
    # the Welch PSD of the tire forces lies in the 95 % band almost everywhere
    for row in cc.table:
        if row["output"].endswith(".force"):
            assert row["in_band"] > 0.85, cc.summary()
    assert "RMS freq" in cc.summary()


@pytest.mark.parametrize("seed", [3, 7])
def test_default_step_resolves_the_road_band(seed):
    """The default step is also sized to the top of the road's band (1/(20 n_max v) =
    0.88 ms here): every default output's Welch PSD lies in the 95 % band at >= 90 % of its
    points (with the modes' 3.5 ms step the stroke's share was 73 %: the scheme's period
    error reaches 12 % at the band's 56.6 Hz)."""
    car = rv.vehicles.quarter_car()
    cc = crosscheck(car, ROAD, 20.0, duration=600.0, rng=seed)
    assert cc.meta["dt"] == pytest.approx(1.0 / (20.0 * 2.83 * 20.0), rel=1e-12)
    assert {r["output"] for r in cc.table} >= {"body.accel", "stroke.W", "tire.W.force"}
    for row in cc.table:
        assert row["in_band"] >= 0.90, cc.summary()


def test_table_rows_and_band_bookkeeping():
    car = rv.vehicles.quarter_car()
    cc = crosscheck(car, ROAD, 20.0, duration=60.0, rng=3, outputs=["body.accel"],
                    nperseg=1024)
    sim = cc.simulation
    K = 2 * sim.t.size // 1024 - 1                 # Hann segments at 50 % overlap
    assert cc.meta["nu"] == pytest.approx(1.89 * K)
    assert cc.meta["n_band"] == sim.n_band
    row = cc.row("body.accel")
    assert row["rel_diff"] == pytest.approx((row["rms_time"] - row["rms_frequency"])
                                            / row["rms_frequency"], rel=1e-12)
    p = cc.psd["body.accel"]
    assert (p["lower"] < p["analytic"]).all() and (p["analytic"] < p["upper"]).all()
    with pytest.raises(KeyError, match="name: 'seat.accel' not in the cross-check"):
        cc.row("seat.accel")
