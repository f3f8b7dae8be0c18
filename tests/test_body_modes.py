"""Body ride frequencies: closed forms, mode assignment, eigenvalue sensitivities."""

import numpy as np
import pytest

import randvib as rv
from randvib.vehicle.body_modes import body_modes


def test_quarter_car_bounce_closed_form():
    """Two-mass undamped quarter car: the body mode is the lower root of
    m_s m_u w⁴ - (m_s (k_s + k_t) + m_u k_s) w² + k_s k_t = 0."""
    ms, mu, ks, kt = 4450.0, 550.0, 1000e3, 1750e3
    car = rv.vehicles.quarter_car(ms=ms, mu=mu, ks=ks, kt=kt)
    roots = np.roots([ms * mu, -(ms * (ks + kt) + mu * ks), ks * kt])
    expected = np.sqrt(roots.min()) / (2 * np.pi)
    f = body_modes(car.M, car.K, car.dofs).frequency["bounce"][0]
    assert f == pytest.approx(expected, rel=1e-12)


def test_half_car_decoupled_bounce_and_pitch():
    """Rigid tires and a centred CG with equal springs (a = b, kf = kr): heave and pitch
    decouple, f_b = sqrt(2k/m)/2pi and f_p = sqrt(2k a²/I)/2pi (Gillespie 1992, ch. 5
    [gillespie1992])."""
    m, Iy, a, k = 1200.0, 2100.0, 1.35, 25e3
    car = rv.vehicles.half_car(ms=m, Iy=Iy, a=a, b=a, ksf=k, ksr=k, ktf=1e12, ktr=1e12)
    modes = body_modes(car.M, car.K, car.dofs)
    assert modes.frequency["bounce"][0] == pytest.approx(np.sqrt(2 * k / m) / (2 * np.pi),
                                                         rel=1e-6)
    assert modes.frequency["pitch"][0] == pytest.approx(
        np.sqrt(2 * k * a**2 / Iy) / (2 * np.pi), rel=1e-6)


def test_batched_designs_equal_one_by_one():
    cars = [rv.vehicles.passenger_car(ksf=k) for k in (15e3, 20e3, 30e3)]
    M = np.stack([c.M for c in cars])
    K = np.stack([c.K for c in cars])
    both = body_modes(M, K, cars[0].dofs)
    for i, c in enumerate(cars):
        one = body_modes(c.M, c.K, c.dofs)
        for m in ("bounce", "pitch", "roll"):
            assert both.frequency[m][i] == pytest.approx(one.frequency[m][0], rel=1e-12)


def test_frequency_derivative_against_central_differences():
    def modes(k):
        car = rv.vehicles.passenger_car(ksf=k)
        return car, body_modes(car.M, car.K, car.dofs)

    k, h = 20e3, 1.0
    car, m0 = modes(k)
    dK = (rv.vehicles.passenger_car(ksf=k + 1).K - car.K)[None, None]   # K is affine in ksf
    dM = np.zeros_like(dK)
    for mode in ("bounce", "pitch", "roll"):
        exact = m0.frequency_derivative(mode, dK, dM)[0, 0]
        fd = (modes(k + h)[1].frequency[mode][0] - modes(k - h)[1].frequency[mode][0]) / (2 * h)
        assert exact == pytest.approx(fd, rel=1e-6)


def test_model_without_body_coordinates_has_no_body_modes():
    assert body_modes(np.eye(2), np.eye(2), ["a.z", "b.z"]).frequency == {}
