"""Sweeps: identical tables serially, on a process pool and on a Dask LocalCluster."""

import dataclasses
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
    # more damping, less stroke (Chen et al. 2019, Fig. 4)
    stroke = serial.array("stroke_rms.FL")
    assert np.all(np.diff(stroke[:, 0]) < 0)


def test_process_pool_gives_the_same_table(serial):
    with ProcessPoolExecutor(2) as pool:
        par = sweep("full_car", GRID, ROAD, 20.0, indices=INDICES, executor=pool,
                    progress=False, chunk_size=2)
    same_table(par, serial)


def _blas_threads_during_evaluation(task):
    """(Runs in a worker) the BLAS thread count while ``_evaluate`` works on ``task``."""
    import importlib

    from threadpoolctl import threadpool_info

    s = importlib.import_module("randvib.sweep")  # (the package exports the function)
    seen, job = [], s._evaluate_job
    s._evaluate_job = lambda *a: seen.append(
        [p["num_threads"] for p in threadpool_info() if p["user_api"] == "blas"]) or job(*a)
    s._evaluate(task)
    return seen[0]


def test_process_pool_workers_limit_their_blas_threads():
    """Workers x BLAS threads must not exceed the cores (2 x 2 on 2 cores ran 3.5x slower)."""
    f = np.geomspace(0.02, 100.0, 400)
    task = ("quarter_car", {}, ["cs"], np.array([[9e3]]), ROAD, 20.0, None, f,
            ["body_accel_rms"],
            "reference", None, None, None, 1)
    with ProcessPoolExecutor(1) as pool:
        # (numpy and scipy may each load their own BLAS: every one is limited)
        assert set(pool.submit(_blas_threads_during_evaluation, task).result()) == {1}
    # in the main process (serial runs, thread pools) nothing is limited
    from threadpoolctl import threadpool_info
    before = [p["num_threads"] for p in threadpool_info() if p["user_api"] == "blas"]
    assert _blas_threads_during_evaluation(task) == before


def test_dask_local_cluster_gives_the_same_table(serial):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        par = sweep("full_car", GRID, ROAD, 20.0, indices=INDICES,
                    executor=client.get_executor(), progress=False)
    same_table(par, serial)


ALL_WHEEL_INDICES = ["max.dlc", "max.stroke_rms", "max.tire_force_rms", "max.static_load",
                     "max.liftoff_probability", "max.damage_factor", "weighted_accel_rms"]


@pytest.mark.parametrize("model, grid, indices", [
    pytest.param("full_car", {"csf": [3e3, 9e3], "ksr": [3.5e6, 5e6], "mur": [700.0, 900.0]},
                 [*INDICES, "body_accel_rms", "roll_accel_rms", "max.stroke_rms"],
                 id="full-car-mass-stiffness-damping"),
    pytest.param("quarter_car", {"cs": [2e3, 15e3, 2e5, 6e5], "ct": [0.0, 5e4]},
                 ["body_accel_rms", "stroke_rms.W", "tire_force_rms.W", "dlc.W",
                  "liftoff_probability.W", "damage_factor.W", "static_load.W", "speed"],
                 id="quarter-car-into-overdamped"),
    pytest.param("half_car", {"ms": [900.0, 1500.0], "Iy": [1500.0, 2600.0],
                              "ksr": [2e4, 5e4]},
                 ["pitch_accel_rms", *ALL_WHEEL_INDICES], id="half-car-pitch"),
    pytest.param("walking_beam", {"m2": [3900.0, 5000.0], "k3": [1e6, 1.6e6],
                                  "c3": [1.5e4, 3e4]}, ALL_WHEEL_INDICES, id="walking-beam"),
])
def test_batched_path_equals_reference_path(model, grid, indices):
    """The fast path (affine plan, batched real modal form, index arrays) against the
    design-by-design reference path, including designs whose modes are overdamped."""
    kw = dict(indices=indices, coherence=rv.road.Isotropic(), progress=False)
    fast = sweep(model, grid, ROAD, 25.0, method="batched", **kw)
    ref = sweep(model, grid, ROAD, 25.0, method="reference", **kw)
    assert len(fast.rows) == len(ref.rows) >= 4
    for ra, rb in zip(fast.rows, ref.rows, strict=True):
        for k in indices:
            assert ra[k] == pytest.approx(rb[k], rel=1e-9), k


def _rows_left_out(monkeypatch, designs: int) -> list[int]:
    """A list that receives, per response evaluation of a chunk of ``designs`` designs, how
    many of the evaluator's outputs it left out."""
    from randvib.vehicle import realmodal

    left_out: list[int] = []
    real_call = realmodal.ResponseEvaluator.__call__

    def spy(self, maps, **kw):
        if maps.Q.shape[0] == designs:
            left_out.append(self._out_shape[1] - maps.G.shape[1])
        return real_call(self, maps, **kw)

    monkeypatch.setattr(realmodal.ResponseEvaluator, "__call__", spy)
    return left_out


@pytest.mark.parametrize("model, grid, indices, dropped", [
    pytest.param("full_car", {"csf": [3e3, 9e3], "ksr": [3.5e6, 5e6]},
                 ["max.dlc", "tire_force_rms.FL", "body_accel_rms", "weighted_accel_rms",
                  "seat_accel_rms", "max.stroke_rms", "roll_accel_rms"], 4,
                 id="full-car-tire-forces-infinite"),
    pytest.param("quarter_car", {"cs": [5e3, 15e3], "ct": [0.0, 5e4]},
                 ["dlc.W", "body_accel_rms", "stroke_rms.W"], 0,
                 id="quarter-car-tire-force-infinite-for-some"),
])
def test_outputs_infinite_for_a_whole_chunk_are_not_evaluated(model, grid, indices, dropped,
                                                              monkeypatch):
    """On a road without band limits tire damping makes the tire forces' variances infinite
    (their PSD tends to a constant): the batched path leaves those rows out of the response
    products when they are infinite for every design of a chunk (the full car's 4 tire
    forces), and its indices still equal the reference path's (inf where it says inf). With
    undamped tires (ct = 0) in the chunk the rows are evaluated."""
    left_out = _rows_left_out(monkeypatch, designs=4)
    kw = dict(indices=indices, coherence=rv.road.Isotropic(), progress=False,
              f=np.geomspace(0.01, 1000.0, 3000))
    sweep(model, grid, ROAD, 20.0, method="batched", **kw)     # band-limited: all finite
    assert left_out == [0]
    road = rv.road.ISO8608("C")                              # no band limits
    with pytest.warns(rv.warnings.InfiniteVarianceWarning):
        fast = sweep(model, grid, road, 20.0, method="batched", **kw)
    assert left_out == [0, dropped]
    with pytest.warns(rv.warnings.InfiniteVarianceWarning):
        ref = sweep(model, grid, road, 20.0, method="reference", **kw)
    infinite = 0
    for ra, rb in zip(fast.rows, ref.rows, strict=True):
        for k in indices:
            assert ra[k] == pytest.approx(rb[k], rel=1e-9), k
            infinite += np.isinf(rb[k])
    assert infinite >= len(fast.rows) // 2        # the damped tires' indices are infinite


def test_a_seat_infinite_for_the_whole_chunk_still_gives_its_weighted_acceleration(
        monkeypatch):
    """On a road whose PSD falls only as n^-0.5 the seat's acceleration variance is infinite
    (its PSD grows at high frequency) but the Wk-weighted one is finite (Wk decays): the
    seat row stays in the products while other infinite rows are left out, and a_w equals
    the reference path's."""
    left_out = _rows_left_out(monkeypatch, designs=2)
    road = rv.road.PowerLaw(1e-6, w=0.5)
    indices = ["weighted_accel_rms", "seat_accel_rms", "max.stroke_rms", "body_accel_rms"]
    kw = dict(indices=indices, progress=False, f=np.geomspace(0.01, 1000.0, 3000))
    with pytest.warns(rv.warnings.InfiniteVarianceWarning):
        fast = sweep("full_car", {"csf": [3e3, 9e3]}, road, 20.0, method="batched", **kw)
    with pytest.warns(rv.warnings.InfiniteVarianceWarning):
        ref = sweep("full_car", {"csf": [3e3, 9e3]}, road, 20.0, method="reference", **kw)
    assert len(left_out) == 1 and left_out[0] > 0          # some rows were left out
    for ra, rb in zip(fast.rows, ref.rows, strict=True):
        assert np.isinf(rb["seat_accel_rms"]) and np.isfinite(rb["weighted_accel_rms"])
        for k in indices:
            assert ra[k] == pytest.approx(rb[k], rel=1e-9), k


def preloaded_quarter_car(cs=15e3):
    """A quarter car whose wheel carries twice its spring-network static load (a factory at
    module level, so that it pickles)."""
    car = rv.vehicles.quarter_car(cs=cs)
    wheels = [dataclasses.replace(w, static_load=2.0 * w.static_load) for w in car.wheels]
    return rv.vehicle.VehicleModel(name="preloaded", dofs=car.dofs, M=car.M, C=car.C, K=car.K,
                                   Kf=car.Kf, Cf=car.Cf, wheels=wheels, outputs=car.outputs)


def test_batched_path_declines_models_whose_static_loads_it_cannot_reproduce():
    """The batched statics are the assembly's (K q_s = -g m); a model that carries other
    static loads is evaluated design by design, so its DLC uses its own P0."""
    kw = dict(indices=["dlc.W"], progress=False)
    with pytest.raises(ValueError, match="batched path does not apply"):
        sweep(preloaded_quarter_car, {"cs": [5e3, 15e3]}, ROAD, 20.0, method="batched", **kw)
    auto = sweep(preloaded_quarter_car, {"cs": [5e3, 15e3]}, ROAD, 20.0, **kw)
    ri = rv.ride_indices(preloaded_quarter_car(cs=15e3), ROAD, 20.0, f=auto.f)
    assert auto.rows[1]["dlc.W"] == pytest.approx(ri.dlc["W"], rel=1e-12)


def test_batched_method_refuses_a_non_affine_sweep():
    """A parameter that moves the wheels (the wheelbase) cannot use the affine plan."""
    kw = dict(indices=["max.dlc"], progress=False)
    with pytest.raises(ValueError, match="batched path does not apply"):
        sweep("half_car", {"a": [1.0, 1.3]}, ROAD, 20.0, method="batched", **kw)
    auto = sweep("half_car", {"a": [1.0, 1.3]}, ROAD, 20.0, **kw)
    ri = rv.ride_indices(rv.vehicles.half_car(a=1.3), ROAD, 20.0, f=auto.f)
    assert auto.rows[1]["max.dlc"] == pytest.approx(max(ri.dlc.values()), rel=1e-9)


def test_outputs_and_plots(serial, tmp_path):
    text = serial.to_csv(tmp_path / "s.csv")
    assert text.splitlines()[0] == "csf,csr," + ",".join(INDICES)
    assert (tmp_path / "s.csv").read_text() == text
    serial.to_json(tmp_path / "s.json")
    df = pytest.importorskip("pandas") and serial.to_pandas()
    assert list(df.columns) == ["csf", "csr", *INDICES]
    art = serial.plot("seat_accel_rms")         # a filled contour of the grid's values
    z = serial.array("seat_accel_rms")
    assert art.levels[0] <= z.min() and art.levels[-1] >= z.max()
    assert (art.axes.get_xlabel(), art.axes.get_ylabel()) == ("csf", "csr")
    one = sweep("quarter_car", {"cs": [5e3, 15e3]}, ROAD, 20.0, indices=["dlc.W"],
                progress=False)
    line = one.plot("dlc.W")
    np.testing.assert_array_equal(line.get_xdata(), [5e3, 15e3])
    np.testing.assert_array_equal(line.get_ydata(), one.array("dlc.W"))


def test_xarray_dataset_is_indexed_by_the_parameter_values():
    xr = pytest.importorskip("xarray")
    res = sweep("quarter_car", {"cs": [5e3, 15e3], "ks": [8e5, 1.0e6, 1.2e6]}, ROAD, 20.0,
                indices=["body_accel_rms", "dlc.W"], progress=False)
    ds = res.to_xarray()
    assert isinstance(ds, xr.Dataset) and dict(ds.sizes) == {"cs": 2, "ks": 3}
    for row in res.rows:  # every row at its own coordinates
        here = ds.sel(cs=row["cs"], ks=row["ks"])
        assert float(here["body_accel_rms"]) == row["body_accel_rms"]
        assert float(here["dlc.W"]) == row["dlc.W"]


def test_speed_axis_equals_one_sweep_per_speed():
    """A list of speeds is the grid's last axis; each slice equals a sweep at that speed on
    the same grid (the default grid at the highest speed)."""
    speeds = [12.0, 25.0, 33.0]
    grid = {"csf": [3e3, 12e3], "ksr": [3.5e6, 5e6]}
    kw = dict(indices=["max.dlc", "weighted_accel_rms"], coherence=rv.road.Isotropic(),
              progress=False)
    both = sweep("full_car", grid, ROAD, speeds, **kw)
    assert both.parameters == ["csf", "ksr", "speed"] and both.shape == (2, 2, 3)
    for k, v in enumerate(speeds):
        one = sweep("full_car", grid, ROAD, v, f=both.f, **kw)
        np.testing.assert_allclose(both.array("max.dlc")[:, :, k], one.array("max.dlc"),
                                   rtol=1e-12)
        np.testing.assert_allclose(both.array("weighted_accel_rms")[:, :, k],
                                   one.array("weighted_accel_rms"), rtol=1e-12)
    # the grid covers the road's band at the highest speed: n_max v = 2.83 x 33 m/s
    assert both.f[-1] >= 2.83 * 33.0
    assert both.rows[1]["speed"] == 25.0 and both.meta["speed"] == speeds
    assert both.to_csv().splitlines()[0] == "csf,ksr,speed,max.dlc,weighted_accel_rms"
    with pytest.raises(ValueError, match="'speed' is the speed axis"):
        sweep("quarter_car", {"speed": [1.0]}, ROAD, [10.0, 20.0], progress=False)
    with pytest.raises(ValueError, match="speed"):
        sweep("quarter_car", {"cs": [5e3]}, ROAD, [10.0, -1.0], progress=False)


@pytest.mark.parametrize("method", ["batched", "reference"])
def test_designs_whose_modes_the_grid_misses_are_reported_once(method):
    """cs = 300 N s/m leaves the body mode at zeta = 0.0037: a 400-point grid over 0.05–80 Hz
    puts no point in its half-power band; one warning names the count and the worst design."""
    f = np.geomspace(0.05, 80.0, 400)
    with pytest.warns(rv.warnings.GridResolutionWarning) as record:
        sweep("quarter_car", {"cs": [15e3, 300.0, 1000.0]}, ROAD, 20.0, f=f,
              indices=["dlc.W"], progress=False, method=method)
    (msg,) = [str(w.message) for w in record]
    assert msg.startswith("f: 2 of 3 designs have a mode with fewer than 5 grid points")
    assert "worst: 0 points at 1.887 Hz, zeta=0.0037, for cs=300" in msg
    assert record[0].filename == __file__           # it points at the caller's line
    # over several speeds: still one warning, counting every (design, speed)
    with pytest.warns(rv.warnings.GridResolutionWarning) as record:
        sweep("quarter_car", {"cs": [15e3, 300.0, 1000.0]}, ROAD, [15.0, 25.0], f=f,
              indices=["dlc.W"], progress=False, method=method)
    (msg,) = [str(w.message) for w in record]
    assert msg.startswith("f: 4 of 6 designs") and record[0].filename == __file__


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


# ---------------------------------------------------------------- the shared default grid

XIA_GRID = {"ks": [400e3, 700e3, 1000e3, 1300e3, 1600e3], "cs": [6e3, 15e3, 24e3]}
ROAD_B = rv.road.ISO8608("B", n_min=0.011, n_max=2.83)


def test_default_grid_resolves_the_most_lightly_damped_design():
    """Xia et al.'s ks x cs study at 36 km/h: the stiffest, least damped corner (ks = 1.6e6,
    cs = 6e3, body zeta = 0.0164) needs the finest grid; the first design's default grid
    (zeta = 0.0526) leaves it 4 points across its half-power band (warned)."""
    zeta = {(ks, cs): float(rv.vehicles.quarter_car(ks=ks, cs=cs).modes().damping_ratio.min())
            for ks in XIA_GRID["ks"] for cs in XIA_GRID["cs"]}
    assert min(zeta, key=zeta.get) == (1.6e6, 6e3)
    kw = dict(indices=["dlc.W", "body_accel_rms"], progress=False)
    res = sweep("quarter_car", XIA_GRID, ROAD_B, 10.0, **kw)   # (a warning fails the test)
    lightest = rv.vehicles.quarter_car(ks=1.6e6, cs=6e3)
    np.testing.assert_array_equal(res.f, rv.default_road_grid([lightest], ROAD_B, 10.0))
    first = rv.analyze(rv.vehicles.quarter_car(ks=400e3, cs=6e3), ROAD_B, 10.0).f
    assert first.size < res.f.size
    with pytest.warns(rv.warnings.GridResolutionWarning, match="f: 1 of 15 designs"):
        coarse = sweep("quarter_car", XIA_GRID, ROAD_B, 10.0, f=first, **kw)
    # the lightest design's indices: the shared grid gives what its own default gives (the
    # coarse grid's differ by 1e-5: small here, but grid-dependent)
    direct = rv.ride_indices(lightest, ROAD_B, 10.0).dlc["W"]
    assert res.array("dlc.W")[-1, 0] == pytest.approx(direct, rel=1e-9)
    assert abs(coarse.array("dlc.W")[-1, 0] / direct - 1.0) > 1e-6
    # over several speeds: the grid of the highest speed
    by_speed = sweep("quarter_car", XIA_GRID, ROAD_B, [5.0, 10.0], **kw)
    np.testing.assert_array_equal(by_speed.f, res.f)


@pytest.mark.parametrize(("parameters", "designs", "rows"), [
    ({"ks": [1.0, 2.0, 3.0], "cs": [4.0, 5.0]}, None, [[1, 4], [1, 5], [3, 4], [3, 5]]),
    (None, {"ks": [3.0, 1.0, 2.0], "cs": [6.0, 5.0, 4.0]}, [[3, 6], [1, 5], [2, 4]]),
])
def test_grid_probes_are_the_corners_or_every_listed_design(parameters, designs, rows):
    from randvib.sweep import _design_table, _grid_probes

    probes = _grid_probes(_design_table(parameters, designs))
    np.testing.assert_array_equal(probes, np.array(rows, dtype=float))


@pytest.mark.parametrize("n_parameters", [7, 0])
def test_large_tables_probe_64_spread_designs(n_parameters):
    """Beyond 2^6 corners (or for a long design list): 64 designs spread evenly, the first
    and the last among them."""
    from randvib.sweep import MAX_GRID_PROBES, _design_table, _grid_probes

    if n_parameters:
        table = _design_table({f"p{i}": [1.0, 2.0] for i in range(n_parameters)}, None)
    else:
        table = _design_table(None, {"ks": np.arange(1.0, 1001.0)})
    probes = _grid_probes(table)
    assert len(probes) == MAX_GRID_PROBES
    np.testing.assert_array_equal(probes[[0, -1]], table[1][[0, -1]])
    assert np.all(np.diff(probes[:, 0]) >= 0) and len(np.unique(probes, axis=0)) == 64


def test_default_road_grid_needs_a_model():
    with pytest.raises(ValueError, match="vehicles: give at least one model"):
        rv.default_road_grid([], ROAD_B, 10.0)


# ---------------------------------------------------------------- invalid and unstable designs

@pytest.mark.parametrize(("parameters", "match"), [
    ({"ks": [1e6, -1e4, 2e6, 3e6]}, "design {'ks': -10000.0}: stroke.W.k: must be >= 0"),
    ({"cs": [1e4, -5e4, 2e4, 3e4]}, "design {'cs': -50000.0}: stroke.W.c: must be >= 0"),
    ({"cs": [1e4, float("nan"), 2e4]}, "parameters: 'cs' must be finite, got nan"),
])
def test_designs_the_batched_path_never_builds_meet_the_factory_checks(parameters, match):
    """A bad design between the first and the last (which the plan builds) used to get
    finite indices: body acceleration 0.77 m/s² for ks = -1e4 N/m."""
    with pytest.raises(ValueError, match=match):
        sweep("quarter_car", parameters, ROAD, 20.0, indices=["body_accel_rms"],
              progress=False, method="batched")


def sdof(c=800.0, k=160e3, m=400.0):
    """A body on its tire whose damping may be negative (no check): unstable for c < 0."""
    tire = rv.vehicle.Wheel("W", 0.0, 0.0, k, 0.0, "body", m * 9.80665)
    return rv.vehicle.VehicleModel.from_matrices([[m]], [[c]], [[k]], [[k]], [[0.0]],
                                                 wheels=[tire], dofs=["body.z"])


@pytest.mark.parametrize("method", ["batched", "reference"])
def test_unstable_designs_are_nan_with_the_reason(method):
    with pytest.warns(rv.warnings.NumericalStabilityWarning,
                      match="1 of 4 designs have no stationary response"):
        res = sweep(sdof, {"c": [800.0, -800.0, 400.0, 1600.0]}, ROAD, 20.0,
                    indices=["dlc.W"], progress=False, method=method)
    values = res.column("dlc.W")
    assert np.isnan(values[1]) and np.all(np.isfinite(values[[0, 2, 3]]))
    direct = rv.ride_indices(sdof(400.0), ROAD, 20.0, f=res.f).dlc["W"]
    assert values[2] == pytest.approx(direct, rel=1e-9)
    (failure,) = res.meta["failures"]
    assert failure["design"] == {"c": -800.0, "speed": 20.0}
    assert failure["reason"].startswith("vehicle: model 'custom' is unstable: the eigenvalue "
                                        "1+19.97i 1/s has a positive real part")
    # the unstable corner sets no grid (its negative damping ratio asked for 36894 points):
    # the first design and the other corner do
    stable = rv.default_road_grid([sdof(800.0), sdof(1600.0)], ROAD, 20.0)
    np.testing.assert_array_equal(res.f, stable)
    assert res.f.size < 2000


def test_an_unstable_first_design_is_named():
    with pytest.raises(rv.vehicle.UnstableVehicle, match=r"design \{'c': -800.0\}: the first "
                                                          "design of a study sets its frequency "
                                                          "grid .* it is unstable"):
        sweep(sdof, {"c": [-800.0, 800.0]}, ROAD, 20.0, indices=["dlc.W"], progress=False)


# ---------------------------------------------------------------- design lists

def test_design_list_equals_the_grid_on_the_same_points():
    """Paired designs (a scipy.stats.qmc sample, plus grid points) on the fast path."""
    from scipy.stats import qmc

    grid = {"csf": [3e3, 6e3, 12e3], "csr": [10e3, 20e3]}
    indices = ["weighted_accel_rms", "max.dlc", "static_sag.FL"]
    full = sweep("full_car", grid, ROAD, 20.0, indices=indices, progress=False)
    points = {"csf": full.column("csf")[::-1].copy(), "csr": full.column("csr")[::-1].copy()}
    listed = sweep("full_car", designs=points, road=ROAD, speed=20.0, indices=indices,
                   f=full.f, progress=False)
    assert listed.grid is None and len(listed) == 6
    for k in indices:
        np.testing.assert_allclose(listed.column(k), full.column(k)[::-1], rtol=1e-12)
    sample = qmc.scale(qmc.LatinHypercube(d=2, seed=3).random(8), [2e3, 8e3], [15e3, 30e3])
    lhs = sweep("full_car", designs={"csf": sample[:, 0], "csr": sample[:, 1]}, road=ROAD,
                speed=20.0, indices=indices, f=full.f, progress=False)
    ref = sweep("full_car", designs={"csf": sample[:, 0], "csr": sample[:, 1]}, road=ROAD,
                speed=20.0, indices=indices, f=full.f, progress=False, method="reference")
    for k in indices:
        np.testing.assert_allclose(lhs.column(k), ref.column(k), rtol=1e-9)


def test_design_list_over_speeds():
    res = sweep("quarter_car", designs={"cs": [5e3, 15e3], "ks": [8e5, 1.2e6]}, road=ROAD,
                speed=[10.0, 20.0], indices=["dlc.W"], progress=False)
    assert res.parameters == ["cs", "ks", "speed"] and len(res) == 4
    assert res.column("speed").tolist() == [10.0, 20.0, 10.0, 20.0]
    one = sweep("quarter_car", designs={"cs": [15e3], "ks": [1.2e6]}, road=ROAD, speed=20.0,
                indices=["dlc.W"], f=res.f, progress=False)
    assert res.column("dlc.W")[3] == pytest.approx(one.column("dlc.W")[0], rel=1e-12)


@pytest.mark.parametrize(("kwargs", "match"), [
    (dict(parameters={"cs": [1e4]}, designs={"cs": [1e4]}), "give either parameters"),
    (dict(designs={"cs": [1e4, 2e4], "ks": [1e6]}), "designs: every parameter needs one"),
    (dict(designs={"cs": []}), "designs: 'cs' has no values"),
    (dict(), "parameters: give at least one parameter"),
    # a grid axis listing a value twice ran the same designs twice (speeds were refused)
    (dict(parameters={"cs": [1e3, 5e3, 1e3]}), r"parameters: 'cs' lists 1000\.0 2 times"),
])
def test_bad_design_lists(kwargs, match):
    with pytest.raises(ValueError, match=match):
        sweep("quarter_car", road=ROAD, speed=20.0, progress=False, **kwargs)
