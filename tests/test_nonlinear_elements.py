"""Gaussian-closure equivalents of the nonlinear elements, against their definitions evaluated by
adaptive quadrature (Roberts & Spanos (1990) [roberts1990], eq. 5.x: k = E[F (d - m)] / s²,
c = E[F d'] / s_v², mean = E[F]) — independent of the closed forms in the code."""

import itertools

import numpy as np
import pytest
from scipy import integrate, stats

from randvib.nonlinear import (
    AsymmetricDamper,
    BumpStop,
    CubicSpring,
    PiecewiseLinearDamper,
    UnilateralTire,
)


def gauss_mean(fun, mean, std):
    pdf = stats.norm(mean, std).pdf
    lo, hi = mean - 12 * std, mean + 12 * std
    kinks = np.linspace(lo, hi, 41)
    return sum(integrate.quad(lambda x: fun(x) * pdf(x), a, b, epsabs=0, epsrel=1e-12,
                              limit=200)[0] for a, b in itertools.pairwise(kinks))


def stein_gains(element, mean, std, std_rate):
    """(k, c, mean force) from the definitions, for laws separable in d and d'."""
    k = gauss_mean(lambda x: element.force(x, 0.0) * (x - mean), mean, std) / std**2
    c = gauss_mean(lambda v: element.force(mean, v) * v, 0.0, std_rate) / std_rate**2
    f0 = element.force(mean, 0.0)
    mean_force = gauss_mean(lambda x: element.force(x, 0.0), mean, std) + \
        gauss_mean(lambda v: element.force(mean, v), 0.0, std_rate) - f0
    return k, c, mean_force


SEPARABLE = [
    AsymmetricDamper(compression=8e3, rebound=22e3),
    AsymmetricDamper(compression=0.0, rebound=5e3),
    PiecewiseLinearDamper([1.5e3, 6e3, 2e3], [-0.08, 0.12]),
    PiecewiseLinearDamper([4e3, 1e3], [0.05]),
    CubicSpring(3e7),
    CubicSpring(-1e6),
    BumpStop(gap=0.02, k=2e5),
    BumpStop(gap=0.01, k=4e7, exponent=2.0),
    BumpStop(gap=0.0, k=1e9, exponent=3.0, side="extension"),
    BumpStop(gap=0.015, k=3e5, compression_sign=+1),
]


@pytest.mark.parametrize("element", SEPARABLE, ids=repr)
@pytest.mark.parametrize("mean,std,std_rate", [(0.0, 0.01, 0.15), (-0.004, 0.02, 0.4),
                                               (0.006, 0.005, 0.05)])
def test_equivalent_gains_match_their_definitions(element, mean, std, std_rate):
    eq = element.equivalent(mean, std, std_rate)
    k, c, mean_force = stein_gains(element, mean, std, std_rate)
    scale_k = max(abs(k), 1.0)
    np.testing.assert_allclose(eq.k, k, rtol=1e-8, atol=1e-9 * scale_k)
    np.testing.assert_allclose(eq.c, c, rtol=1e-8, atol=1e-6)
    np.testing.assert_allclose(eq.mean_force, mean_force, rtol=1e-7,
                               atol=1e-9 * (abs(k) * std + abs(c) * std_rate + 1.0))


@pytest.mark.parametrize("c_comp,c_reb", [(1e3, 3e3), (12e3, 4e3), (0.0, 0.0)])
def test_asymmetric_damper_is_the_mean_of_its_coefficients(c_comp, c_reb):
    """For zero-mean Gaussian rates the two halves weigh equally: c_eq = (c_c + c_r)/2 exactly,
    and the jacking force is (c_r - c_c) s_v / sqrt(2 pi)."""
    eq = AsymmetricDamper(c_comp, c_reb).equivalent(0.0, 0.01, 0.3)
    assert eq.c == pytest.approx(0.5 * (c_comp + c_reb), rel=1e-15, abs=0)
    assert eq.mean_force == pytest.approx((c_reb - c_comp) * 0.3 / np.sqrt(2 * np.pi), rel=1e-14)


@pytest.mark.parametrize("mean,std,std_rate,c", [(0.0, 0.01, 0.3, 0.0), (0.002, 0.02, 0.5, 500.0),
                                                 (-0.01, 0.005, 0.1, 2000.0)])
def test_unilateral_tire_against_a_two_dimensional_quadrature(mean, std, std_rate, c):
    """F = max(k d + c d', -W) is not separable: E[dF/dd], E[dF/dd'] and E[F] by nested
    adaptive quadrature over (d, d'), split at the lift-off line."""
    k, W = 2.0e5, 3000.0
    tire = UnilateralTire(k=k, c=c, static_load=W)
    eq = tire.equivalent(mean, std, std_rate)
    pd, pv = stats.norm(mean, std).pdf, stats.norm(0.0, std_rate).pdf

    def e2(fun):
        def inner(v):                      # over d, split at the lift-off point of this v
            kink = (-W - c * v) / k
            lo, hi = mean - 10 * std, mean + 10 * std
            edges = sorted({lo, hi, min(max(kink, lo), hi)})
            return sum(integrate.quad(lambda d: fun(d, v) * pd(d), a, b, epsabs=1e-13,
                                      epsrel=1e-11)[0] for a, b in itertools.pairwise(edges))
        return integrate.quad(lambda v: inner(v) * pv(v), -10 * std_rate, 10 * std_rate,
                              epsabs=1e-12, epsrel=1e-10, limit=200)[0]

    np.testing.assert_allclose(eq.k, e2(lambda d, v: tire.tangent(d, v)[0]), rtol=2e-6)
    np.testing.assert_allclose(eq.mean_force, e2(lambda d, v: tire.force(d, v)), rtol=2e-6,
                               atol=1e-6 * W)
    if c > 0:
        np.testing.assert_allclose(eq.c, e2(lambda d, v: tire.tangent(d, v)[1]), rtol=2e-6)


def test_unilateral_tire_that_never_lifts_is_the_linear_tire():
    eq = UnilateralTire(k=2e5, c=300.0, static_load=1e6).equivalent(0.0, 0.01, 0.3)
    assert (eq.k, eq.c) == pytest.approx((2e5, 300.0), rel=1e-15)
    assert eq.mean_force == pytest.approx(0.0, abs=1e-9)


@pytest.mark.parametrize("element", [*SEPARABLE, UnilateralTire(200000.0, 400.0, 3000.0)], ids=repr)
def test_tangents_are_the_derivatives_of_the_force(element):
    rng = np.random.default_rng(3)
    d = rng.normal(0.0, 0.03, 200)
    v = rng.normal(0.0, 0.4, 200)
    h = 1e-7
    kt, ct = element.tangent(d, v)
    dk = (element.force(d + h, v) - element.force(d - h, v)) / (2 * h)
    dc = (element.force(d, v + h) - element.force(d, v - h)) / (2 * h)
    smooth = np.ones(d.size, bool)
    for law_kink in _kinks(element):
        smooth &= (np.abs(d - law_kink) > 1e-5) & (np.abs(v - law_kink) > 1e-5)
    if isinstance(element, UnilateralTire):
        u = element.k * d + element.c * v
        smooth &= np.abs(u + element.static_load) > 10.0
    np.testing.assert_allclose(kt[smooth], dk[smooth], rtol=1e-5, atol=1e-3)
    np.testing.assert_allclose(ct[smooth], dc[smooth], rtol=1e-5, atol=1e-3)


def _kinks(element):
    if isinstance(element, PiecewiseLinearDamper):
        return [0.0, *element.knees]
    if isinstance(element, BumpStop):
        return [element.gap, -element.gap]
    return [0.0]


@pytest.mark.parametrize("make,message", [
    (lambda: AsymmetricDamper(-1.0, 2.0), "compression"),
    (lambda: AsymmetricDamper(1.0, float("nan")), "rebound"),
    (lambda: PiecewiseLinearDamper([1.0, 2.0], [0.1, 0.2]), "knees"),
    (lambda: PiecewiseLinearDamper([1.0, 2.0, 3.0], [0.2, 0.1]), "knees"),
    (lambda: BumpStop(gap=-0.01, k=1e5), "gap"),
    (lambda: BumpStop(gap=0.01, k=0.0), "k"),
    (lambda: BumpStop(gap=0.01, k=1e5, exponent=0.5), "exponent"),
    (lambda: BumpStop(gap=0.01, k=1e5, side="up"), "side"),
    (lambda: UnilateralTire(k=2e5, c=0.0, static_load=-1.0), "static_load"),
    (lambda: CubicSpring(float("inf")), "k3"),
])
def test_bad_parameters_are_named(make, message):
    with pytest.raises(ValueError, match=message):
        make()
