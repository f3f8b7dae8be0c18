"""Evaluator: one design through the batched path equals rv.analyze + ride_indices."""

import numpy as np
import pytest

import randvib as rv
from randvib.sweep import index_value

ROAD = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
SPEED = 80 / 3.6
#: A seated passenger car with anti-roll bars, on an isotropic road (roll is excited)
BASE = dict(karf=8e3, karr=3e3, seat_k=45e3, seat_c=900.0)
PARAMS = ["ksf", "ksr", "csf", "csr", "karf", "seat_k"]
INDICES = ["weighted_accel_rms", "body_accel_rms", "pitch_accel_rms", "roll_accel_rms",
           "seat_accel_rms", "stroke_rms.FL", "max.stroke_rms", "dlc.RL", "max.dlc",
           "tire_force_rms.FR", "liftoff_probability.FL", "damage_factor.RR",
           "static_sag.FL", "max.static_sag", "static_load.RL", "body_frequency.bounce",
           "body_frequency.pitch", "body_frequency.roll", "pitch_bounce_ratio"]


@pytest.fixture(scope="module")
def ev():
    return rv.Evaluator("passenger_car", ROAD, SPEED, INDICES, coherence=rv.road.Isotropic(),
                        parameters=PARAMS, base=BASE)


X = np.array([23e3, 19e3, 1450.0, 1800.0, 9e3, 40e3])


@pytest.mark.parametrize("x", [X, X * np.array([0.8, 1.2, 1.3, 0.7, 1.5, 1.1])])
def test_values_equal_analyze_and_ride_indices(ev, x):
    car = rv.vehicles.passenger_car(**{**BASE, **ev.design(x)})
    ri = rv.ride_indices(car, ROAD, SPEED, f=ev.f, coherence=rv.road.Isotropic())
    values = ev(x)
    for name in INDICES:
        assert values[name] == pytest.approx(index_value(ri, name), rel=1e-12, abs=0), name


def test_dict_vector_and_batch_agree(ev):
    one = ev(dict(zip(PARAMS, X, strict=True)))
    assert ev.values(X) == pytest.approx([one[k] for k in INDICES], rel=0, abs=0)
    X2 = np.stack([X, X * 1.1, X * 0.9])
    table = ev.batch(X2)
    for k in INDICES:
        assert table[k][1] == pytest.approx(ev(X * 1.1)[k], rel=1e-12)
    by_column = ev.batch({p: X2[:, j] for j, p in enumerate(PARAMS)})
    for k in INDICES:
        np.testing.assert_allclose(by_column[k], table[k], rtol=1e-14)


def test_missing_parameters_take_the_reference(ev):
    assert ev({"ksf": 21e3}) == ev(ev.vector({"ksf": 21e3}))
    assert ev.vector({"ksf": 21e3})[1] == ev.reference["ksr"] == 17500.0   # Ikenaga et al.


def test_counts_and_units(ev):
    before = ev.evaluations
    ev.batch(np.stack([X, X]))
    assert ev.evaluations == before + 2
    assert ev.units["static_sag.FL"] == "m" and ev.units["dlc.RL"] == "1"


@pytest.mark.parametrize(("kwargs", "match"), [
    (dict(vehicle="no_such_car"), "vehicle: unknown model"),
    (dict(vehicle=3.0), "vehicle: a library model name"),
    (dict(parameters=[]), "parameters: name at least one"),
    (dict(parameters=["zz"]), "parameters: 'zz' has no numeric default"),
    (dict(parameters=["a", "b"]), "do not all enter the model matrices affinely"),
    (dict(indices=[]), "indices: name at least one"),
])
def test_bad_construction(kwargs, match):
    args = dict(vehicle="passenger_car", parameters=["csf"], indices=["max.dlc"])
    args.update(kwargs)
    with pytest.raises((ValueError, TypeError), match=match):
        rv.Evaluator(args["vehicle"], ROAD, SPEED, args["indices"],
                     parameters=args["parameters"])


def test_bad_designs(ev):
    with pytest.raises(KeyError, match="design: \\['zz'\\] are not parameters"):
        ev({"zz": 1.0})
    with pytest.raises(ValueError, match="design: expected 6 values"):
        ev([1.0, 2.0])
    with pytest.raises(ValueError, match="designs: expected rows of 6 values"):
        ev.batch(np.ones((2, 3)))


def sdof(c=800.0, k=160e3, m=400.0):
    """A body on its tire whose damping may be negative (no check): unstable for c < 0."""
    tire = rv.vehicle.Wheel("W", 0.0, 0.0, k, 0.0, "body", m * 9.80665)
    return rv.vehicle.VehicleModel.from_matrices([[m]], [[c]], [[k]], [[k]], [[0.0]],
                                                 wheels=[tire], dofs=["body.z"])


QUARTER = dict(parameters=["ks", "cs", "ms"])


@pytest.mark.parametrize(("design", "match"), [
    ({"ks": -1e4}, "design {'ks': -10000.0, .*}: stroke.W.k: must be >= 0, got -10000.0"),
    ({"cs": -5e4}, "stroke.W.c: must be >= 0, got -50000.0"),
    ({"ms": 0.0}, "body.mass: must be > 0, got 0.0"),
    ({"ms": -100.0}, "body.mass: must be > 0, got -100.0"),
    ({"cs": float("nan")}, "cs: must be finite, got nan"),
])
def test_designs_the_factory_refuses_are_refused(design, match):
    """The batched path builds no model: it used to return finite indices for a negative
    spring (body acceleration 0.77 m/s², the reference design's is 2.95) and let minimize
    converge onto ks = -3078 N/m."""
    ev = rv.Evaluator("quarter_car", ROAD, 20.0, ["body_accel_rms"], **QUARTER)
    for call in (ev, ev.gradients, ev.check_designs):
        with pytest.raises(ValueError, match=match):
            call(design)
    assert ev.evaluations == 0


def test_bounds_the_factory_refuses_are_refused_before_optimising():
    ev = rv.Evaluator("quarter_car", ROAD, 20.0, ["body_accel_rms"], parameters=["ks"])
    with pytest.raises(ValueError, match="bounds: design {'ks': -1000000.0}: stroke.W.k: "
                                         "must be >= 0"):
        ev.minimize("body_accel_rms", bounds={"ks": (-1e6, 2e6)})
    assert ev.evaluations == 0


def test_accepted_values_are_remembered():
    """At most two builds per parameter beyond the values already accepted."""
    built = []

    def car(ks=1e6, cs=15e3):
        built.append((ks, cs))
        return rv.vehicles.quarter_car(ks=ks, cs=cs)

    ev = rv.Evaluator(car, ROAD, 20.0, ["dlc.W"], parameters=["ks", "cs"])
    before = len(built)
    ev.batch({"ks": [5e5, 8e5, 2e6], "cs": [5e3, 1e4, 2e4]})
    assert len(built) - before <= 4
    before = len(built)
    ev.batch({"ks": [6e5, 1.5e6], "cs": [6e3, 1.5e4]})   # inside the accepted ranges
    assert len(built) == before


def test_unstable_design_raises_naming_it():
    ev = rv.Evaluator(sdof, ROAD, 20.0, ["dlc.W"], parameters=["c"])
    assert ev({"c": 400.0})["dlc.W"] > 0
    for call in (ev, ev.gradients):
        with pytest.raises(rv.vehicle.UnstableVehicle,
                           match=r"design \{'c': -800.0\}: vehicle: model 'custom' is "
                                 r"unstable: the eigenvalue 1\+19.97i 1/s"):
            call({"c": -800.0})


def test_under_resolved_design_warns_once():
    ev = rv.Evaluator("quarter_car", ROAD, 20.0, ["dlc.W"], parameters=["cs"])
    with pytest.warns(rv.warnings.GridResolutionWarning, match="pass a finer f"):
        ev([300.0])           # a very lightly damped body mode on the reference grid
