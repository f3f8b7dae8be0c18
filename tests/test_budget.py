"""Bounded work: requests whose memory will not fit are refused up front, naming the
parameter, the estimate and the limit; the estimates bound the real peak."""

import tracemalloc

import numpy as np
import pytest

import randvib as rv
from randvib._budget import WorkTooLargeError, memory_limit, set_memory_limit
from randvib.analysis import analysis_bytes
from randvib.specs import SpecError, parse_spec

ROAD = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)


@pytest.fixture
def one_gb(monkeypatch):
    monkeypatch.setenv("RANDVIB_MEMORY_LIMIT", "1GB")
    assert memory_limit() == 1e9
    yield


@pytest.mark.parametrize("name, coherence", [("quarter_car", None),
                                             ("full_car", rv.road.Isotropic()),
                                             ("tandem_truck", rv.road.Isotropic())])
def test_analysis_estimate_bounds_the_traced_peak(name, coherence):
    car = rv.vehicles.MODELS[name]()
    f = np.geomspace(0.05, 80.0, 20000)
    # caches warm, and every module the indices import loaded (imports are not the arrays)
    rv.ride_indices(rv.analyze(car, ROAD, 20.0, f, coherence=coherence, check_grid=False))
    tracemalloc.start()
    rv.ride_indices(rv.analyze(car, ROAD, 20.0, f, coherence=coherence, check_grid=False))
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    estimate = analysis_bytes(car, f.size)
    assert peak <= estimate <= 3.0 * peak, (peak, estimate)


def test_reproduction_huge_requests_are_refused_before_allocating(one_gb):
    """Reproduction: n_frequencies = 5e6 took 4.6 GB; duration = 1e7 likewise."""
    spec = ("[vehicle]\nmodel = 'full_car'\n[road]\nclasses = ['C']\nn_min = 0.011\n"
            "n_max = 2.83\n[analysis]\nn_frequencies = 5000000\n")
    with pytest.raises(SpecError, match=r"analysis.n_frequencies: an analysis of 5000000 "
                                        r"frequencies would need about 18.2 GB .* limit of 1 GB"):
        parse_spec(spec, source="spec.toml")
    car = rv.vehicles.quarter_car()
    with pytest.raises(WorkTooLargeError, match="duration: a simulation of 2000"):
        rv.timedomain.simulate(car, ROAD, 20.0, duration=1e7, dt=0.005, warmup=0.0, rng=1)
    with pytest.raises(WorkTooLargeError, match="f: an analysis of 3000000 frequencies"):
        rv.analyze(car, ROAD, 20.0, np.geomspace(0.05, 80.0, 3_000_000))
    with pytest.raises(WorkTooLargeError, match="length: a profile of 1e"):
        rv.road.synthesize(ROAD, length=1e9, dx=0.1, rng=1)
    # (results are stored column-wise: 10^6 designs fit; 10^8 do not)
    with pytest.raises(WorkTooLargeError, match=r"parameters: a grid of 1e\+08 designs"):
        rv.sweep("quarter_car", {"cs": np.linspace(1e3, 2e4, 10_000),
                                 "ks": np.linspace(2e5, 1e6, 10_000)}, ROAD, 20.0)
    res = rv.analyze(rv.vehicles.full_car(), ROAD, 20.0, np.geomspace(0.05, 80.0, 200_000))
    with pytest.raises(MemoryError, match="labels: the full spectral matrix"):
        _ = res.spectrum.data


@pytest.mark.parametrize("value, expected", [("2GB", 2e9), ("512 MiB", 512 * 2 ** 20),
                                             (3e8, 3e8)])
def test_memory_limit_settings(value, expected):
    try:
        set_memory_limit(value)
        assert memory_limit() == expected
    finally:
        set_memory_limit(None)
    with pytest.raises(ValueError, match="memory limit"):
        set_memory_limit("lots")
    with pytest.raises(ValueError, match="must be > 0"):
        set_memory_limit(-1)


def test_the_available_memory_is_read_again_after_a_quarter_second(monkeypatch):
    """A loop of analyses reads /proc/meminfo at most every 0.25 s; a later check sees the
    memory as it is then."""
    from randvib import _budget

    readings = iter([8e9, 2e9])
    monkeypatch.setattr(_budget, "_read_available", lambda: next(readings))
    clock = [100.0]
    monkeypatch.setattr(_budget.time, "monotonic", lambda: clock[0])
    monkeypatch.setattr(_budget, "_last", (-1e9, 0.0))
    assert _budget._available() == 8e9
    clock[0] += 0.1
    assert _budget._available() == 8e9              # the same reading
    clock[0] += 0.2
    assert _budget._available() == 2e9              # read again
