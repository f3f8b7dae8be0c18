"""SweepResult: column storage, selection, constrained optimum, Pareto, files, round trips."""

import json

import matplotlib
import numpy as np
import pytest

import randvib as rv
from randvib.pareto import pareto_mask
from randvib.sweep_result import SweepResult

matplotlib.use("Agg")

ROAD = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
GRID = {"csf": [800.0, 1290.0, 2000.0, 3000.0], "csr": [1000.0, 1620.0, 2500.0],
        "ksf": [15e3, 19960.0, 30e3]}
INDICES = ["weighted_accel_rms", "max.dlc", "static_sag.FL", "max.stroke_rms"]


@pytest.fixture(scope="module")
def study():
    return rv.sweep("passenger_car", GRID, ROAD, 22.0, indices=INDICES, progress=False)


def synthetic(shape=(3, 4)):
    a, b = np.meshgrid(np.arange(1.0, shape[0] + 1), np.arange(1.0, shape[1] + 1),
                       indexing="ij")
    return SweepResult(["a", "b"], ["J", "K"], {"J": (a * b).ravel(), "K": (a / b).ravel()},
                       {"a": list(range(1, shape[0] + 1)), "b": list(range(1, shape[1] + 1))},
                       {"road": "synthetic"})


def test_grid_stores_no_parameter_columns_and_design_lists_eight_bytes_each(study):
    """Issue 17: <= 100 bytes per design beyond the index arrays."""
    n = len(study)
    assert n == 36 and study.nbytes == n * 8 * len(INDICES)       # grid: index arrays only
    listed = study.subset(np.ones(n, dtype=bool))
    assert listed.nbytes - n * 8 * len(INDICES) == n * 8 * 3         # 24 B per design
    np.testing.assert_array_equal(study.column("csr"),
                                  np.tile(np.repeat(GRID["csr"], 3), 4))


def test_a_million_designs_of_four_indices_fit_in_well_under_a_gigabyte():
    n = 10**6
    cols = {k: np.zeros(n) for k in ["p1", "p2", "p3", "p4", "i1", "i2", "i3", "i4"]}
    res = SweepResult(["p1", "p2", "p3", "p4"], ["i1", "i2", "i3", "i4"], cols)
    assert res.nbytes == 64 * n and (res.nbytes - 32 * n) / n == 32.0


def test_rows_and_array_agree(study):
    rows = study.rows
    assert rows[7] == study.row(7)
    assert study.array("max.dlc")[0, 2, 1] == rows[(0 * 3 + 2) * 3 + 1]["max.dlc"]


def test_best_is_the_constrained_minimum_of_the_table(study):
    where = ["max.dlc <= 0.245", "static_sag.FL <= 0.2"]
    best = study.best("weighted_accel_rms", where=where)
    aw = study.column("weighted_accel_rms")
    ok = (study.column("max.dlc") <= 0.245) & (study.column("static_sag.FL") <= 0.2)
    assert ok.any() and not ok.all()
    assert best["weighted_accel_rms"] == aw[ok].min()
    assert best["max.dlc"] <= 0.245
    sub = study.where(where)
    assert len(sub) == ok.sum() and sub.meta["constraints"] == where
    with pytest.raises(ValueError, match="where: no design satisfies"):
        study.best("max.dlc", where="max.dlc <= 0")


def test_pareto_of_a_study_is_the_brute_force_front(study):
    front = study.pareto("weighted_accel_rms", "max.dlc", where="static_sag.FL <= 0.2")
    ok = study.column("static_sag.FL") <= 0.2
    v = np.column_stack([study.column("weighted_accel_rms"), study.column("max.dlc")])[ok]
    dominated = [any(np.all(w <= u) and np.any(w < u) for w in v) for u in v]
    assert len(front) == len(v) - sum(dominated) >= 2
    assert set(front.column("weighted_accel_rms")) == {u[0] for u, d in zip(v, dominated,
                                                                             strict=True)
                                                       if not d}
    with pytest.raises(ValueError, match="indices: a Pareto front needs at least two"):
        study.pareto("max.dlc")


def test_sel_keeps_a_grid_and_slices_by_value_and_range(study):
    one = study.sel(csf=1290.0)
    assert one.shape == (1, 3, 3)
    np.testing.assert_array_equal(one.array("max.dlc")[0], study.array("max.dlc")[1])
    band = study.sel(csf=slice(1000.0, 2500.0), ksf=[15e3, 30e3])
    assert band.shape == (2, 3, 2)
    np.testing.assert_array_equal(band.array("max.dlc"),
                                  study.array("max.dlc")[1:3][:, :, [0, 2]])
    with pytest.raises(ValueError, match="sel: csf=1.0 is not a value of the study"):
        study.sel(csf=1.0)
    with pytest.raises(KeyError, match="sel: \\['zz'\\] are not parameters"):
        study.sel(zz=1.0)


def test_grid_elasticities_match_power_laws():
    """J = a b, K = a / b: d ln J / d ln a = 1, d ln K / d ln b = -1, exactly (edges too,
    where the differences are one-sided in ln p of a power law)."""
    e = synthetic().elasticities("K")
    np.testing.assert_allclose(e["a"], 1.0, rtol=1e-12)
    np.testing.assert_allclose(e["b"], -1.0, rtol=1e-12)


def test_grid_elasticity_agrees_with_the_evaluator():
    grid = {"csf": list(1290.0 * np.exp(np.linspace(-0.01, 0.01, 5)))}
    res = rv.sweep("passenger_car", grid, ROAD, 22.0, indices=["max.stroke_rms"],
                   progress=False)
    ev = rv.Evaluator("passenger_car", ROAD, 22.0, ["max.stroke_rms"], f=res.f,
                      parameters=["csf"])
    exact = ev.elasticities([1290.0])["max.stroke_rms"]["csf"]
    assert res.elasticities("max.stroke_rms")["csf"][2] == pytest.approx(exact, rel=1e-4)


def test_json_round_trip_keeps_units_and_study(study, tmp_path):
    text = study.to_json(tmp_path / "s.json")
    d = json.loads(text)
    assert d["units"]["static_sag.FL"] == "m" and d["units"]["max.dlc"] == "1"
    assert d["meta"]["road"] == repr(ROAD) and d["meta"]["speed"] == 22.0
    back = SweepResult.from_json(str(tmp_path / "s.json"))
    assert back.shape == study.shape and back.units == study.units
    np.testing.assert_array_equal(back.column("max.dlc"), study.column("max.dlc"))
    np.testing.assert_array_equal(back.column("csr"), study.column("csr"))


def test_csv_with_metadata_reads_back_in_pandas(study, tmp_path):
    import pandas as pd

    plain = study.to_csv()
    assert plain.splitlines()[0] == "csf,csr,ksf," + ",".join(INDICES)
    study.to_csv(tmp_path / "s.csv", metadata=True)
    lines = (tmp_path / "s.csv").read_text().splitlines()
    meta = dict(line[2:].split(": ", 1) for line in lines if line.startswith("# "))
    assert json.loads(meta["speed"]) == 22.0 and json.loads(meta["road"]) == repr(ROAD)
    assert json.loads(meta["units"])["weighted_accel_rms"] == "m/s^2"
    df = pd.read_csv(tmp_path / "s.csv", comment="#")
    np.testing.assert_array_equal(df["max.dlc"].to_numpy(), study.column("max.dlc"))


def test_pandas_and_xarray_carry_units_and_metadata(study):
    df = study.to_pandas()
    assert df.attrs["units"]["static_sag.FL"] == "m" and df.attrs["speed"] == 22.0
    ds = study.to_xarray()
    assert ds["max.dlc"].dims == ("csf", "csr", "ksf")
    assert ds["static_sag.FL"].attrs["units"] == "m" and ds.attrs["road"] == repr(ROAD)
    np.testing.assert_array_equal(ds["max.dlc"].values, study.array("max.dlc"))
    listed = study.where("max.dlc <= 0.2").to_xarray()
    assert listed["max.dlc"].dims == ("design",)


def test_write_sweep_files_with_a_pareto_set(study, tmp_path):
    from randvib.sweep_result import write_sweep_files

    names = write_sweep_files(study, tmp_path, pareto=("weighted_accel_rms", "max.dlc"),
                              where="static_sag.FL <= 0.2")
    assert {"sweep.csv", "sweep.json", "pareto.csv", "pareto.png"} <= set(names)
    import pandas as pd

    front = pd.read_csv(tmp_path / "pareto.csv", comment="#")
    mask = pareto_mask(front[["weighted_accel_rms", "max.dlc"]].to_numpy())
    assert mask.all() and len(front) >= 2


@pytest.mark.parametrize(("columns", "grid", "match"), [
    ({"J": [1.0, 2.0], "K": [1.0]}, None, "columns: need equal-length 1-D arrays"),
    ({"J": [1.0] * 5, "K": [1.0] * 5}, {"a": [1, 2], "b": [1, 2]}, "do not fill the grid"),
])
def test_bad_columns(columns, grid, match):
    cols = dict(columns)
    if grid is None:
        cols.update(a=[1.0, 2.0], b=[1.0, 2.0])
    with pytest.raises(ValueError, match=match):
        SweepResult(["a", "b"], ["J", "K"], cols, grid)
