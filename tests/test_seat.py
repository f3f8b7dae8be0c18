"""Seats: cushion transmissibility and the biodynamic occupant against closed forms."""

import numpy as np
import pytest

import randvib as rv
from randvib.vehicle import Assembly
from randvib.vehicle.seat import add_seat, apparent_mass

F = np.geomspace(0.3, 40.0, 200)


def shaker(occupant, **kw):
    """A seat on a (very) stiffly mounted floor mass driven through its tire: the floor
    follows the input, so seat/floor is the seat's own transmissibility."""
    asm = Assembly("shaker")
    asm.add_body("body", mass=1e4)
    asm.add_tire("W", "body", k=1e14)
    add_seat(asm, ("body", 0.0, 0.0), k=40e3, c=900.0, mass=60.0, occupant=occupant, **kw)
    return asm.build()


def transmissibility(car):
    H = car.frf(F, ["seat.accel", "seat_floor.accel"])
    return H("seat.accel", "W") / H("seat_floor.accel", "W")


def test_rigid_occupant_transmissibility_closed_form():
    """T = (k + i w c) / (k - w² m + i w c) for a mass on a spring-damper (base excitation)."""
    w = 2 * np.pi * F
    k, c, m = 40e3, 900.0, 60.0
    expected = (k + 1j * w * c) / (k - w**2 * m + 1j * w * c)
    np.testing.assert_allclose(transmissibility(shaker("rigid")), expected, rtol=1e-6)


def test_biodynamic_transmissibility_uses_the_apparent_mass():
    """With the occupant, the cushion carries the apparent mass M(w) of the seat surface:
    T = (k + i w c) / (k + i w c - w² M(w))."""
    w = 2 * np.pi * F
    k, c = 40e3, 900.0
    expected = (k + 1j * w * c) / (k + 1j * w * c - w**2 * apparent_mass(F, mass=60.0))
    np.testing.assert_allclose(transmissibility(shaker("biodynamic")), expected, rtol=1e-6)


def test_apparent_mass_limits_and_resonance():
    """Static: the whole seated mass and the pan; high frequency: the rigid share and the pan;
    the modulus peaks near the occupant frequency (Fairley & Griffin (1989) [fairley1989]:
    about 5 Hz for seated subjects)."""
    lo, hi = np.abs(apparent_mass(np.array([1e-4, 1e4]), mass=60.0))
    assert lo == pytest.approx(63.0, rel=1e-9)
    assert hi == pytest.approx(3.0 + 0.12 * 60.0, rel=1e-3)
    f = np.linspace(1.0, 15.0, 2801)
    peak = f[np.argmax(np.abs(apparent_mass(f, occupant_damping=0.3)))]
    assert 4.0 < peak < 5.0


def test_seated_car_has_seat_coordinates_and_weight():
    car = rv.vehicles.passenger_car(seat_k=45e3, seat_c=900.0, occupant="biodynamic")
    assert car.dofs[-2:] == ("seat.z", "occupant.z")
    assert sum(car.static_loads.values()) / rv.vehicle.G_ACCEL == pytest.approx(1611 + 63.0,
                                                                                 rel=1e-12)


def test_seat_lowers_weighted_acceleration_above_the_cushion_frequency():
    """A soft cushion (2 Hz seated) isolates the 4–8 Hz band where Wk peaks."""
    road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    floor = rv.ride_indices(rv.vehicles.passenger_car(), road, 22.0)
    seated = rv.ride_indices(rv.vehicles.passenger_car(seat_k=60 * (2 * np.pi * 2.0)**2,
                                                       seat_c=300.0), road, 22.0)
    assert seated.weighted_accel_rms < floor.weighted_accel_rms


@pytest.mark.parametrize(("kwargs", "match"), [
    (dict(occupant="soft"), "occupant: must be one of"),
    (dict(k=-1.0), "seat k: must be > 0"),
    (dict(mass=0.0), "seat mass: must be > 0"),
    (dict(occupant="biodynamic", rigid_fraction=1.0), "rigid_fraction: must be in \\[0, 1\\)"),
    (dict(floor="nowhere"), "floor: unknown point 'nowhere'"),
    (dict(floor=3), "floor: expected \\(body, x, y\\)"),
])
def test_bad_seat_input(kwargs, match):
    asm = Assembly()
    asm.add_body("body", mass=100.0)
    args = dict(floor=("body", 0.0, 0.0), k=40e3, c=900.0)
    args.update(kwargs)
    floor = args.pop("floor")
    with pytest.raises(ValueError, match=match):
        add_seat(asm, floor, **args)


def test_seat_damping_without_stiffness_is_refused():
    with pytest.raises(ValueError, match="seat_k: a seat cushion needs the seat position"):
        rv.vehicles.passenger_car(seat=None, seat_k=40e3)
    with pytest.raises(ValueError, match="seat_c: give the cushion damping"):
        rv.vehicles.passenger_car(seat_k=40e3)
