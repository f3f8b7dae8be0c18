"""The real block-diagonal modal form against direct solves and closed forms."""


import numpy as np
import pytest

import randvib as rv
from randvib.road import ISO8608, Isotropic
from randvib.vehicle.realmodal import ResponseEvaluator, real_modal_maps

F = np.geomspace(0.1, 80.0, 600)
W = 2 * np.pi * F


def _stack(models, outputs):
    """The ten matrices of ``real_modal_maps`` for several models, stacked on axis 0."""
    mats = []
    for car in models:
        o = car.outputs
        idx = o.index(outputs)
        mats.append([car.M, car.C, car.K, car.Kf, car.Cf]
                    + [m[idx] for m in (o.Dq, o.Dv, o.Da, o.Ex, o.Ev)])
    return [np.stack(col) for col in zip(*mats, strict=True)]


def _solve_reference(car, outputs, L):
    """Y = H_y L with H from stacked LAPACK solves (the reference path), (p, T, nf)."""
    H = car.frf(F, outputs, method="reference").H                       # (nf, p, N)
    return np.einsum("fpj,jtf->ptf", H, L)


@pytest.mark.parametrize("designs", [
    pytest.param([{"cs": 15e3}], id="underdamped"),
    pytest.param([{"cs": 2e5, "ct": 0.0}], id="two-real-eigenvalues"),
    pytest.param([{"cs": 15e3}, {"cs": 2e5}, {"cs": 6e5, "ct": 5e4}], id="mixed-batch"),
])
def test_batched_real_form_equals_stacked_solves(designs):
    """One batch may hold designs with complex pairs only, and with real eigenvalue pairs
    (overdamped modes); every design must match its own direct solve."""
    cars = [rv.vehicles.quarter_car(**d) for d in designs]
    outputs = ["body.accel", "stroke.W", "tire.W.force", "wheel.W.accel"]
    L = rv.road.excitation(ISO8608("C"), F, 20.0, cars[0].wheel_positions).factor
    maps = real_modal_maps(*_stack(cars, outputs))
    assert maps is not None
    sums = np.full((len(cars), len(outputs)), np.nan)
    Y = ResponseEvaluator(W, L, cars[0].n_dof, len(outputs), batch=len(cars))(maps, sums=sums)
    Y = Y.view(complex).reshape(len(cars), len(outputs), *L.shape[1:])
    for b, car in enumerate(cars):
        ref = _solve_reference(car, outputs, L)
        np.testing.assert_allclose(Y[b], ref, rtol=1e-9, atol=1e-12 * np.abs(ref).max())
        # the fused sums of squares: sum over tracks and frequencies of |Y|² per output
        np.testing.assert_allclose(sums[b], (np.abs(ref) ** 2).sum(axis=(1, 2)), rtol=1e-9,
                                   atol=0)


@pytest.mark.parametrize("rows", [[2], [0, 3], [3, 1, 2]])
def test_a_subset_of_the_outputs_equals_their_solves(rows):
    """``maps.rows``: the evaluator then writes those outputs only (the first rows of its
    work array), each equal to its own stacked solve, with its sum of squares."""
    cars = [rv.vehicles.quarter_car(), rv.vehicles.quarter_car(cs=4e4, ct=3e3)]
    outputs = ["body.accel", "stroke.W", "tire.W.force", "wheel.W.accel"]
    L = rv.road.excitation(ISO8608("C"), F, 20.0, cars[0].wheel_positions).factor
    maps = real_modal_maps(*_stack(cars, outputs)).rows(np.array(rows))
    sums = np.full((2, len(rows)), np.nan)
    Y = ResponseEvaluator(W, L, 2, len(outputs), batch=2)(maps, sums=sums)
    assert Y.shape == (2, len(rows), 2 * F.size)
    Y = Y.view(complex).reshape(2, len(rows), *L.shape[1:])
    for b, car in enumerate(cars):
        ref = _solve_reference(car, [outputs[j] for j in rows], L)
        np.testing.assert_allclose(Y[b], ref, rtol=1e-9, atol=1e-12 * np.abs(ref).max())
        np.testing.assert_allclose(sums[b], (np.abs(ref) ** 2).sum(axis=(1, 2)), rtol=1e-9,
                                   atol=0)


def test_more_output_rows_than_the_evaluator_holds_are_named():
    car = rv.vehicles.quarter_car()
    L = rv.road.excitation(ISO8608("C"), F, 20.0, car.wheel_positions).factor
    maps = real_modal_maps(*_stack([car], ["body.accel", "stroke.W", "tire.W.force"]))
    with pytest.raises(ValueError, match="maps: 3 output rows, more than the 2 this "
                                         "evaluator was made for"):
        ResponseEvaluator(W, L, 2, 2)(maps)
    with pytest.raises(ValueError, match="maps: 3 output rows, more than the 1 of out"):
        ResponseEvaluator(W, L, 2, 3)(maps, out=np.empty((1, 1, 2 * F.size)))


@pytest.mark.parametrize("shape", [(2, 1), (1, 2), (2,), (2, 2, 1)])
def test_sums_of_a_wrong_shape_are_named(shape):
    """Room for at least the batch's designs, one column per output."""
    cars = [rv.vehicles.quarter_car(), rv.vehicles.quarter_car(cs=2e4)]
    outputs = ["body.accel", "stroke.W"]
    L = rv.road.excitation(ISO8608("C"), F, 20.0, cars[0].wheel_positions).factor
    maps = real_modal_maps(*_stack(cars, outputs))
    with pytest.raises(ValueError, match=r"sums: expected shape \(>= 2, 2\)"):
        ResponseEvaluator(W, L, cars[0].n_dof, len(outputs), batch=2)(maps,
                                                                      sums=np.empty(shape))


@pytest.mark.parametrize("model", ["full_car", "walking_beam", "tandem_truck"])
def test_full_models_in_one_batch(model):
    """Batches of the larger library models (varied damping) against direct solves."""
    make = rv.vehicles.MODELS[model]
    base = make()
    stiff = rv.vehicle.VehicleModel(name=base.name, dofs=base.dofs, M=base.M, C=3.0 * base.C,
                                    K=base.K, Kf=base.Kf, Cf=3.0 * base.Cf, wheels=base.wheels,
                                    outputs=base.outputs)
    cars = [base, stiff]
    outputs = list(cars[0].outputs.labels)
    L = rv.road.excitation(ISO8608("C"), F, 25.0, cars[0].wheel_positions,
                           coherence=Isotropic()).factor
    maps = real_modal_maps(*_stack(cars, outputs))
    Y = ResponseEvaluator(W, L, cars[0].n_dof, len(outputs), batch=2)(maps)
    Y = Y.view(complex).reshape(2, len(outputs), *L.shape[1:])
    for b, car in enumerate(cars):
        ref = _solve_reference(car, outputs, L)
        for i, name in enumerate(outputs):  # outputs that vanish by symmetry: round-off
            np.testing.assert_allclose(Y[b, i], ref[i], rtol=1e-9,
                                       atol=1e-12 * np.abs(ref[i]).max(), err_msg=name)


@pytest.mark.parametrize("c", [2.0 - 1e-6, 2.0 - 1e-9, 2.0 + 1e-9, 2.0 + 1e-6])
def test_near_critical_damping_matches_closed_form(c):
    """m = k = 1: H = 1 / (1 - w² + i c w) for the displacement under a unit force; near
    c = 2 the eigenvalues pass from a complex pair to two real ones."""
    one = lambda x: np.array([[[x]]])  # noqa: E731
    maps = real_modal_maps(one(1.0), one(c), one(1.0), one(1.0), one(0.0), one(1.0),
                           one(0.0), one(0.0), one(0.0), one(0.0))
    w = np.linspace(0.0, 5.0, 501)
    Y = ResponseEvaluator(w, np.ones((1, 1, w.size), complex), 1, 1)(maps)
    np.testing.assert_allclose(Y.view(complex).ravel(), 1.0 / (1.0 - w ** 2 + 1j * c * w),
                               rtol=1e-9)


def test_defective_modes_fall_back_to_the_solve_path():
    """Exactly critical damping has a defective eigenvalue: no modal form (None), and
    analyze() then uses stacked solves; the variance matches the closed form."""
    one = lambda x: np.array([[[x]]])  # noqa: E731
    assert real_modal_maps(one(1.0), one(2.0), one(1.0), one(1.0), one(0.0), one(1.0),
                           one(0.0), one(0.0), one(0.0), one(0.0)) is None
    asm = rv.vehicle.Assembly("critical")
    m, k = 100.0, 4e4
    asm.add_body("mass", mass=m)
    asm.add_tire("W", "mass", k=k, c=2.0 * np.sqrt(k * m))
    car = asm.build()
    assert car.modes().damping_ratio == pytest.approx([1.0], rel=1e-6)
    f = np.geomspace(1e-3, 1e5, 40001)  # the PSD falls as f^-2: 4e-5 beyond 1e5 Hz
    road = rv.road.PowerLaw(Gd0=1e-6, w=2.0, n0=1.0)        # white road velocity
    res = rv.analyze(car, road, 10.0, f, outputs=["tire.W.deflection"], check_grid=False)
    # relative displacement z of m z'' + c z' + k z = -m xi'' under white road velocity of
    # two-sided PSD S_v per rad/s: E[z²] = pi S_v m / c (base excitation)
    Sv = np.pi * 1e-6 * 10.0
    assert res.spectrum.variance("tire.W.deflection") == pytest.approx(
        np.pi * Sv * m / (2.0 * np.sqrt(k * m)), rel=1e-3)


def test_results_never_alias_the_pooled_work_arrays():
    """analyze() borrows its work arrays; a result must survive later analyses intact."""
    car = rv.vehicles.full_car()
    first = rv.analyze(car, ISO8608("C"), 20.0, F, coherence=Isotropic(), check_grid=False)
    rv.analyze(car, ISO8608("E"), 30.0, F, coherence=Isotropic(), check_grid=False)
    again = rv.analyze(car, ISO8608("C"), 20.0, F, coherence=Isotropic(), check_grid=False)
    np.testing.assert_array_equal(first.psd("seat.accel"), again.psd("seat.accel"))


def test_workspace_lends_each_array_to_one_borrower_and_stays_bounded():
    from randvib import _workspace

    a = _workspace.borrow((3, 5))
    b = _workspace.borrow((3, 5))
    assert a is not b                      # concurrent borrowers never share
    _workspace.give_back(a)
    assert _workspace.borrow((3, 5)) is a  # a spare is reused
    for k in range(2 * _workspace.MAX_ARRAYS):
        _workspace.give_back(np.empty((k + 1, 7)))
    assert len(_workspace._spares) <= _workspace.MAX_ARRAYS
    _workspace.give_back(np.empty(int(_workspace.MAX_BYTES // 8) + 1))  # too big: dropped
    assert all(x.nbytes <= _workspace.MAX_BYTES for x in _workspace._spares.values())


def test_undamped_resonance_on_the_grid_is_an_error_not_a_nan():
    """An undamped mode exactly on a grid point (or a rigid-body mode at 0 Hz) has no finite
    response there: a clear error, as on the solve path."""
    asm = rv.vehicle.Assembly("undamped")
    asm.add_body("mass", mass=1.0)
    asm.add_tire("W", "mass", k=(2 * np.pi) ** 2)                   # 1 Hz, no damping
    car = asm.build()
    with pytest.raises(ValueError, match="singular on the grid"):
        rv.analyze(car, ISO8608("C"), 10.0, [0.5, 1.0, 2.0], check_grid=False)
    # a rigid-body mode (no spring to ground), evaluated at 0 Hz
    one = lambda x: np.array([[[x]]])  # noqa: E731
    maps = real_modal_maps(one(1.0), one(1.0), one(0.0), one(0.0), one(1.0), one(1.0),
                           one(0.0), one(0.0), one(0.0), one(0.0))
    with pytest.raises(ValueError, match="rigid-body mode at 0 Hz"):
        ResponseEvaluator(np.array([0.0, 1.0]), np.ones((1, 1, 2), complex), 1, 1)(maps)
    # ... and off 0 Hz it is fine: x per metre of road height through the damper,
    # i w / (i w - w²)
    w = np.array([0.5, 1.0])
    Y = ResponseEvaluator(w, np.ones((1, 1, 2), complex), 1, 1)(maps).view(complex).ravel()
    np.testing.assert_allclose(Y, 1j * w / (-w ** 2 + 1j * w), rtol=1e-12)


def test_threads_sharing_the_work_array_pool_get_the_serial_results():
    """Concurrent analyses borrow from one pool; each must see only its own work arrays."""
    from concurrent.futures import ThreadPoolExecutor

    car = rv.vehicles.full_car()
    roads = [ISO8608(c) for c in "ABCDEFGH"] * 3

    def seat_psd(road):
        res = rv.analyze(car, road, 20.0, F, coherence=Isotropic(), check_grid=False)
        return res.psd("seat.accel")

    serial = [seat_psd(r) for r in roads]
    with ThreadPoolExecutor(4) as pool:
        threaded = list(pool.map(seat_psd, roads))
    for a, b in zip(threaded, serial, strict=True):
        np.testing.assert_array_equal(a, b)


def test_block_modal_parameters_equal_the_eigen_analysis(library_model):
    """The grid screen uses the blocks' (f_n, zeta); they are vehicle.modes()' under-damped
    modes (the overdamped blocks report zeta = inf, modes() reports them with zeta >= 1)."""
    fn, zeta = library_model.modal_parameters()
    fn, zeta = fn[None], zeta[None]
    under = np.isfinite(zeta[0])
    modes = library_model.modes()
    keep = modes.damping_ratio < 1.0
    order = np.argsort(fn[0][under])
    np.testing.assert_allclose(fn[0][under][order], np.sort(modes.frequency_hz[keep]),
                               rtol=1e-10)
    np.testing.assert_allclose(zeta[0][under][order],
                               modes.damping_ratio[keep][np.argsort(modes.frequency_hz[keep])],
                               rtol=1e-8)
