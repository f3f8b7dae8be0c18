"""Layered follow-up FRFs through the public API, moving_response, and the variance of a
critical strain under a white load against the covariance (impulse-response) form."""

import numpy as np
import pytest
from scipy import special

import randvib as rv
from randvib import Spectrum
from randvib.pavement import Layer, LayeredPavement, follow_up_frf, moving_response, presets
from randvib.pavement.layered import KelvinVoigt
from randvib.pavement.layered import follow_up as fu
from randvib.pavement.layered.kernels import Quantity
from randvib.pavement.layered.quadrature import gauss_panels

MPA = 1e6


def test_public_follow_up_frf_dispatches_to_the_layered_solver():
    pav = presets.three_layer_asphalt()
    x = np.array([-1.0, 0.0, 0.5])
    H = follow_up_frf(pav, x, [0.0, 8.0], 15.0, y=0.3, quantity="strain_x", layer="AC")
    assert H.shape == (2, 3)
    np.testing.assert_allclose(H, fu.follow_up_frf(pav, x, [0.0, 8.0], 15.0, y=0.3,
                                                   quantity="strain_x", layer=0), rtol=1e-12)
    assert pav.units("strain_x") == "1/N" and pav.units("deflection") == "m/N"


def test_wheel_frfs_are_shifted_single_load_frfs():
    """Up to the quadrature's tolerance (0.1 % of the maximum): the wavenumber panels
    depend on the set of points evaluated together."""
    pav = presets.three_layer_asphalt()
    x = np.array([-2.0, 0.0, 1.5])
    pos = np.array([[1.0, 0.9], [-0.5, -0.9]])
    f = np.array([0.0, 4.0, 11.0])
    Hs, H0 = fu.wheel_frfs(pav, x, 0.9, pos, f[1:], 20.0, quantity="strain_z", layer=2)
    for j, (xj, yj) in enumerate(pos):
        single = fu.follow_up_frf(pav, x - xj, f, 20.0, y=0.9 - yj, quantity="strain_z",
                                  layer=2)
        np.testing.assert_allclose(Hs[:, :, j], single[1:], rtol=0,
                                   atol=1e-3 * np.abs(single).max())
        np.testing.assert_allclose(H0[:, j], single[0], rtol=0,
                                   atol=1e-3 * np.abs(single).max())


def test_moving_response_superposes_coherent_and_independent_wheels():
    pav = presets.three_layer_asphalt()
    f = np.linspace(0.0, 20.0, 41)
    g = 1e6 * np.exp(-f / 8.0)
    x = np.linspace(-2.0, 2.0, 5)
    one = Spectrum(f, g, ["P"], units="N")
    r1 = moving_response(pav, one, x, speed=20.0, static_loads=[40e3], offsets=[0.0],
                         quantity="strain_x", layer="AC")
    for gamma, factor in ((1.0, 4.0), (0.0, 2.0)):
        data = np.zeros((f.size, 2, 2))
        data[:, 0, 0] = data[:, 1, 1] = g
        data[:, 0, 1] = data[:, 1, 0] = gamma * g
        two = Spectrum(f, data, ["P1", "P2"], units="N")
        r2 = moving_response(pav, two, x, speed=20.0, static_loads=[40e3, 40e3],
                             offsets=[0.0, 0.0], quantity="strain_x", layer="AC")
        np.testing.assert_allclose(r2.psd, factor * r1.psd, rtol=1e-9)
        np.testing.assert_allclose(r2.mean, 2 * r1.mean, rtol=1e-9)
    H0 = follow_up_frf(pav, x, [0.0], 20.0, quantity="strain_x", layer="AC")[0].real
    np.testing.assert_allclose(r1.mean, 40e3 * H0, rtol=0, atol=1e-5 * np.abs(r1.mean).max())
    assert r1.unit == "1" and np.all(r1.std > 0)


def test_moving_response_from_a_vehicle_analysis():
    car = rv.vehicles.full_car()
    road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    res = rv.analyze(car, road, 20.0, np.geomspace(0.5, 30.0, 300),  # (past the wheel hops)
                     coherence=rv.road.Isotropic())
    pav = presets.three_layer_asphalt()
    x = np.array([-1.5, 0.5, 2.5])
    mr = moving_response(pav, res, x, y=0.9, quantity="deflection")
    # under the rear-left wheel the mean is dominated by the two rear wheels
    H0 = follow_up_frf(pav, [0.0, 0.0], [0.0], 20.0, y=0.0)[0, 0].real
    H0_far = follow_up_frf(pav, [0.0], [0.0], 20.0, y=1.8)[0, 0].real
    rear = car.static_loads["RL"]
    assert mr.mean[0] > rear * (H0 + H0_far)
    assert mr.mean[0] > mr.mean[1]
    assert np.all(mr.std > 0) and np.all(mr.std < mr.mean)


def test_bad_arguments():
    pav = presets.three_layer_asphalt()
    with pytest.raises(ValueError, match="layer: the vertical strain at the surface"):
        follow_up_frf(pav, [0.0], [0.0], 10.0, quantity="strain_z", layer=0)
    with pytest.raises(ValueError, match="layer: the half-space"):
        follow_up_frf(pav, [0.0], [0.0], 10.0, quantity="strain_x", layer="subgrade")
    with pytest.raises(ValueError, match="layer: give the layer"):
        follow_up_frf(pav, [0.0], [0.0], 10.0, quantity="strain_x")
    with pytest.raises(ValueError, match="quantity: must be one of"):
        follow_up_frf(pav, [0.0], [0.0], 10.0, quantity="moment")
    with pytest.raises(ValueError, match="speed: must be >= 0"):
        follow_up_frf(pav, [0.0], [0.0], -3.0)
    with pytest.raises(ValueError, match="layer: only a LayeredPavement"):
        follow_up_frf(rv.pavement.BeamOnFoundation(EI=2e7, m=500.0, k=5e7), [0.0], [0.0], 1.0,
                      layer=0)
    with pytest.raises(ValueError, match="density"):
        follow_up_frf(LayeredPavement([Layer(1e8, 0.3, 0.2), Layer(5e7, 0.4)]), [0.0], [1.0],
                      10.0)


def test_variance_of_a_subgrade_strain_equals_the_covariance_form_for_white_load():
    """White two-sided force PSD S0 per rad/s, i.e. one-sided G0 = 4 pi S0 per Hz.
    Covariance form (L. Sun 2013 eq. 116 with R_PP = 2 pi S0 delta): sigma² =
    2 pi S0 int_0^inf h(xi + v t, t)² dt, with h the fixed-frame impulse response of the
    vertical strain at the top of the subgrade, built independently of the moving-frame
    code: per wavenumber g(k, t) = (1/pi) Re int_0^inf K(k, Omega) e^{i Omega t} dOmega
    (trapezoid), then h(x, t) = (1/2 pi) int F(k) g(k, t) J0(k |x|) k dk. PSD form: the
    one-sided PSD of the follow-up FRF integrated over f (Kelvin–Voigt layers: causal, and
    damped enough for both integrals to converge)."""
    pav = LayeredPavement([Layer(KelvinVoigt(200 * MPA, 2e-3), 0.35, 1.0, density=2000.0),
                           Layer(KelvinVoigt(60 * MPA, 2e-3), 0.40, density=1900.0)],
                          footprint=0.15)
    q = Quantity(pav, "strain_z", 1)
    v, S0 = 20.0, 1.0
    k, wk = gauss_panels(40.0, 1.5, order=12)
    om = np.arange(601) * 20.0                                      # rad/s
    K = q.kernel(np.repeat(k, om.size), np.tile(om, k.size)).reshape(k.size, om.size)
    assert np.abs(K[:, -1]).max() < 1e-3 * np.abs(K).max()
    w_om = np.full(om.size, 20.0)
    w_om[[0, -1]] = 10.0
    t = np.linspace(0.0, 0.15, 1501)
    g = ((K * w_om) @ np.exp(1j * np.outer(om, t))).real / np.pi    # (nk, nt)
    F = pav.footprint.transform(k, 0.0)
    f = np.linspace(0.0, 1500.0, 151)
    for xi in (0.3, -0.5):
        h = ((wk * k * F)[:, None] * g * special.j0(np.outer(k, np.abs(xi + v * t)))).sum(
            axis=0) / (2 * np.pi)
        assert np.abs(h[-50:]).max() < 1e-4 * np.abs(h).max()      # decayed in the window
        cov_form = 2 * np.pi * S0 * np.trapezoid(h ** 2, t)
        spec = Spectrum(f, np.full(f.size, 4 * np.pi * S0), ["P"], units="N")
        mr = moving_response(pav, spec, [xi], speed=v, static_loads=[0.0], offsets=[0.0],
                             quantity="strain_z", layer=1)
        assert mr.std[0] ** 2 == pytest.approx(cov_form, rel=2e-3)
