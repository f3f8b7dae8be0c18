"""Sweeps: identical tables serially, on a process pool and on a Dask LocalCluster."""

from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest

import randvib as rv
from randvib.sweep import index_value, sweep


def same_table(a, b):
    """Equal parameters and indices equal to round-off (BLAS blocking depends on how many
    designs a task batches, so the last bits may differ between executors)."""
    assert [{k: r[k] for k in GRID} for r in a.rows] == [{k: r[k] for k in GRID} for r in b.rows]
    for ra, rb in zip(a.rows, b.rows, strict=True):
        for k in INDICES:
            assert ra[k] == pytest.approx(rb[k], rel=1e-12)

ROAD = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
GRID = {"csf": [3e3, 6e3, 12e3], "csr": [10e3, 20e3]}
INDICES = ["seat_accel_rms", "weighted_accel_rms", "max.dlc", "stroke_rms.FL"]


@pytest.fixture(scope="module")
def serial():
    return sweep("full_car", GRID, ROAD, 20.0, indices=INDICES, progress=False)


def test_serial_table_matches_direct_calls(serial):
    assert serial.shape == (3, 2) and len(serial.rows) == 6
    row = serial.rows[3]
    ri = rv.ride_indices(rv.vehicles.full_car(csf=row["csf"], csr=row["csr"]), ROAD, 20.0,
                         f=serial.f)
    assert row["seat_accel_rms"] == pytest.approx(ri.seat_accel_rms, rel=1e-9)
    assert row["max.dlc"] == pytest.approx(max(ri.dlc.values()), rel=1e-9)
    # more damping, less stroke (seed 004 Fig. 4)
    stroke = serial.array("stroke_rms.FL")
    assert np.all(np.diff(stroke[:, 0]) < 0)


def test_process_pool_gives_the_same_table(serial):
    with ProcessPoolExecutor(2) as pool:
        par = sweep("full_car", GRID, ROAD, 20.0, indices=INDICES, executor=pool,
                    progress=False, chunk_size=2)
    same_table(par, serial)


def test_dask_local_cluster_gives_the_same_table(serial):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        par = sweep("full_car", GRID, ROAD, 20.0, indices=INDICES,
                    executor=client.get_executor(), progress=False)
    same_table(par, serial)


def test_batched_path_equals_reference_path():
    """The fast path (affine matrices, batched modal evaluation) against design-by-design."""
    grid = {"csf": [3e3, 9e3], "ksr": [3.5e6, 5e6], "mur": [700.0, 900.0]}
    kw = dict(indices=[*INDICES, "body_accel_rms", "roll_accel_rms", "max.stroke_rms"],
              coherence=rv.road.Isotropic(), progress=False)
    fast = sweep("full_car", grid, ROAD, 25.0, method="batched", **kw)
    ref = sweep("full_car", grid, ROAD, 25.0, method="reference", **kw)
    for ra, rb in zip(fast.rows, ref.rows, strict=True):
        for k in kw["indices"]:
            assert ra[k] == pytest.approx(rb[k], rel=1e-9)


def test_outputs_and_plots(serial, tmp_path):
    text = serial.to_csv(tmp_path / "s.csv")
    assert text.splitlines()[0] == "csf,csr," + ",".join(INDICES)
    assert (tmp_path / "s.csv").read_text() == text
    serial.to_json(tmp_path / "s.json")
    df = pytest.importorskip("pandas") and serial.to_pandas()
    assert list(df.columns) == ["csf", "csr", *INDICES]
    art = serial.plot("seat_accel_rms")
    assert art is not None
    one = sweep("quarter_car", {"cs": [5e3, 15e3]}, ROAD, 20.0, indices=["dlc.W"],
                progress=False)
    (line,) = [one.plot("dlc.W")]
    assert len(line.get_xdata()) == 2


def test_bad_sweeps():
    with pytest.raises(ValueError, match="unknown model 'boat'"):
        sweep("boat", GRID, ROAD, 20.0)
    with pytest.raises(KeyError, match="unknown index 'comfyness'"):
        sweep("full_car", GRID, ROAD, 20.0, indices=["comfyness"], progress=False)
    with pytest.raises(ValueError, match="must be > 0|must be >= 0"):
        sweep("quarter_car", {"ks": [-1.0]}, ROAD, 20.0, progress=False)
    ri = rv.ride_indices(rv.vehicles.quarter_car(), ROAD, 20.0)
    with pytest.raises(KeyError, match="no entry 'FL'"):
        index_value(ri, "dlc.FL")
