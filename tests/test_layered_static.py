"""Static layered response against closed forms and published layered-elastic programs.

Sources of the reference numbers (all outputs of programs we did not write):

* Boussinesq/Love: uniform circular load on an elastic half-space (S. P. Timoshenko,
  J. N. Goodier, *Theory of Elasticity*, 3rd ed., 1970, §138; axis formulas as in
  Y. H. Huang, *Pavement Analysis and Design*, 2nd ed., 2004, §2.1).
* KENPAVE (KENLAYER), three layers, bonded: the output file ``Validation/Kenpave.csv``
  distributed with PyMastic (github.com/Mostafa-Nakhaei/PyMastic, M. Nakhaei 2020), input
  in its ``Validation/Strain_Validation.py``: q = 100 psi, a = 5.99 in, h = 6, 10 in,
  E = 500, 40, 10 ksi, nu = 0.35, 0.40, 0.45 (compression positive there).
* ELLEA1 (E. Levenberg 2016), three layers, two loads: the table ``dualdepth`` of
  ``validation/validation_let.m`` in ALVA (github.com/asmusskar/ALVA, Skar & Andersen
  2020), input in its ``examples/ALVA_let_validation2.m`` (q = 1.1 MPa, a = 150 mm at
  y = ±150 mm; h = 150, 600 mm; E = 3000, 200, 40 MPa; nu = 0.30, 0.35, 0.40), and its
  homogeneous case ``halfspace`` (``ALVA_let_validation1.m``: E = 200 MPa, nu = 0.35).
* BISAR / KENLAYER / GAMES benchmark of the EU project AMADEUS (Belgian Road Research
  Centre, "Advanced models for analytical design of European pavement structures", 2000),
  as tabulated in ALVA's ``examples/ALVA_bonding_validation1.m``: h = 260, 500 mm,
  E = 5000, 200, 50 MPa, nu = 0.35, 0.40, 0.45, q = 0.7 MPa, a = 150.8 mm; full bond, and
  the first interface frictionless (“slip”).
* PyMastic (commit be301be, run locally for these tests), two layers: h = 200 mm,
  E = 2000, 50 MPa, nu = 0.35, 0.45, q = 0.7 MPa, a = 150 mm, bonded and frictionless.
  (Its frictionless surface deflection diverges beyond 20 Bessel-zero intervals; the value
  used is the 20-interval one, which agrees with its bonded-case convergence.)
"""

import numpy as np
import pytest
from scipy import special

from randvib.pavement import Layer, LayeredPavement, static_response
from randvib.warnings import GridResolutionWarning

INCH, PSI, MPA = 0.0254, 6894.757, 1e6


def love_axis(q, a, E, nu, z):
    """Huang (2004) eq. 2.4-2.8: axis of a uniform circular load on a half-space."""
    R = np.sqrt(a ** 2 + z ** 2)
    w = (1 + nu) * q * a / E * (a / R + (1 - 2 * nu) / a * (R - z))
    sz = -q * (1 - z ** 3 / R ** 3)
    sr = -q / 2 * ((1 + 2 * nu) - 2 * (1 + nu) * z / R + z ** 3 / R ** 3)
    return w, sz, sr


def surface_deflection_half_space(q, a, E, nu, r):
    """Timoshenko & Goodier §138 (complete elliptic integrals of parameter m = k²)."""
    r = np.asarray(r, dtype=float)
    out = np.empty_like(r)
    inside = r <= a
    out[inside] = 4 * (1 - nu ** 2) * q * a / (np.pi * E) * special.ellipe((r[inside] / a) ** 2)
    m = (a / r[~inside]) ** 2
    out[~inside] = 4 * (1 - nu ** 2) * q * r[~inside] / (np.pi * E) * (
        special.ellipe(m) - (1 - m) * special.ellipk(m))
    return out


@pytest.mark.reference(
    source="Huang (2004) [huang2004] eq. 2.4–2.8 (Love's solution on the axis of a circular "
           "load)",
    quantity="deflection and vertical, radial, tangential stress on the axis of a half-space",
    tolerance="rtol 1e-3")
@pytest.mark.parametrize("nu", [0.25, 0.35, 0.45])
def test_half_space_axis_against_love(nu):
    q, a, E = 0.7 * MPA, 0.15, 100 * MPA
    z = np.array([0.01, 0.05, 0.15, 0.4, 1.5])
    res = static_response(LayeredPavement([Layer(E, nu)]), q, a, [0.0], z)
    w, sz, sr = love_axis(q, a, E, nu, z)
    np.testing.assert_allclose(res.deflection[:, 0], w, rtol=1e-3)
    np.testing.assert_allclose(res.stress_z[:, 0], sz, rtol=1e-3)
    np.testing.assert_allclose(res.stress_r[:, 0], sr, rtol=1e-3, atol=1e-4 * q)
    np.testing.assert_allclose(res.stress_t[:, 0], sr, rtol=1e-3, atol=1e-4 * q)


@pytest.mark.reference(
    source="Timoshenko & Goodier (1970) [timoshenko1970] §138 (elliptic integrals)",
    quantity="surface deflection basin of a half-space, through a stack of identical layers",
    tolerance="rtol 1e-3")
def test_surface_deflection_through_layers_against_timoshenko_goodier():
    """Two identical layers over an identical half-space: the assembled stack and the
    surface subtraction must give the half-space's surface basin."""
    q, a, E, nu = 0.7 * MPA, 0.15, 100 * MPA, 0.35
    stack = LayeredPavement([Layer(E, nu, 0.04), Layer(E, nu, 0.3), Layer(E, nu)])
    r = np.array([0.0, 0.05, 0.1, 0.149, 0.2, 0.3, 0.6, 1.2])
    res = static_response(stack, q, a, r, [0.0])
    np.testing.assert_allclose(res.deflection[0], surface_deflection_half_space(q, a, E, nu, r),
                               rtol=1e-3)
    # and the ELLEA1 half-space case (E = 200 MPa, nu = 0.35, q = 1.1 MPa, a = 150 mm)
    hs = LayeredPavement([Layer(200 * MPA, 0.35)])
    res = static_response(hs, 1.1 * MPA, 0.15, [0.0], [0.0, 0.1, 0.5, 1.0])
    np.testing.assert_allclose(res.deflection[:, 0] * 1e3, [1.4478, 1.1055, 0.3691, 0.1901],
                               rtol=2e-4)


KENPAVE = np.array([  # z [in], w [in], sigma_z, sigma_r [psi], eps_z, eps_r (compression +)
    [0, 0.02252, 100.0, 259.181, -0.0001034, 0.0002461],
    [1, 0.02247, 95.838, 156.984, -0.0000281, 0.000137],
    [3, 0.02239, 67.411, 25.997, 0.00009843, -0.00001339],
    [5, 0.0221, 32.784, -96.245, 0.0002003, -0.0001481],
    [6, 0.02186, 24.051, -166.448, 0.0002811, -0.0002332],
    [7, 0.0213, 20.789, -0.699, 0.0005337, -0.0002184],
    [10, 0.01991, 13.195, -3.682, 0.0004035, -0.0001872],
    [16, 0.01774, 5.722, -11.87, 0.0003804, -0.0002353],
    [17, 0.01722, 5.354, 0.372, 0.0005019, -0.0002204],
    [22, 0.01505, 3.986, 0.254, 0.0003758, -0.0001654],
    [29, 0.01283, 2.844, 0.156, 0.0002703, -0.0001194],
])


def test_three_layers_bonded_against_kenpave():
    pav = LayeredPavement([Layer(500e3 * PSI, 0.35, 6 * INCH), Layer(40e3 * PSI, 0.40, 10 * INCH),
                           Layer(10e3 * PSI, 0.45)])
    z = KENPAVE[:, 0] * INCH
    res = static_response(pav, 100 * PSI, 5.99 * INCH, [0.0], z)
    np.testing.assert_allclose(res.deflection[:, 0] / INCH, KENPAVE[:, 1], rtol=1e-2)
    # below the surface (KENPAVE's own surface strains are not converged: its radial stress
    # there is 10 % above the limit z -> 0 of both programs)
    deep = KENPAVE[:, 0] > 0
    np.testing.assert_allclose(-res.stress_z[deep, 0] / PSI, KENPAVE[deep, 2], rtol=2e-3)
    np.testing.assert_allclose(-res.strain_z[deep, 0], KENPAVE[deep, 4], rtol=2e-2)
    np.testing.assert_allclose(-res.strain_r[deep, 0], KENPAVE[deep, 5], rtol=2e-2)
    # the critical strains: tension at the bottom of the asphalt, compression on the subgrade
    assert res.strain_r[4, 0] == pytest.approx(233.2e-6, rel=2e-3)
    assert res.strain_z[7, 0] == pytest.approx(-380.4e-6, rel=2e-3)  # base side of z = 16 in


ELLEA_DUAL = np.array([  # z [mm], sigma_x, sigma_y, sigma_z [MPa], u_z [mm] (compression +)
    [10, 2.7463, 2.1929, 1.0708, 1.9191], [50, 1.1197, 1.1293, 0.8758, 1.9202],
    [100, -0.5021, -0.1813, 0.5674, 1.9121], [150, -2.2806, -1.4829, 0.3726, 1.8936],
    [200, 0.0101, 0.0456, 0.3148, 1.8148], [400, -0.0288, -0.0193, 0.1546, 1.5871],
    [750, -0.1144, -0.1102, 0.0419, 1.3645], [1000, -0.0009, -0.0006, 0.0284, 1.1442]])


def test_three_layers_dual_load_against_ellea():
    """Two loads at y = ±150 mm, observed at the midpoint: superpose the single-load
    response at r = 150 mm (x is tangential there, y radial)."""
    pav = LayeredPavement([Layer(3000 * MPA, 0.30, 0.15), Layer(200 * MPA, 0.35, 0.60),
                           Layer(40 * MPA, 0.40)])
    z = ELLEA_DUAL[:, 0] / 1000
    res = static_response(pav, 1.1 * MPA, 0.15, [0.15], z)
    np.testing.assert_allclose(2 * res.deflection[:, 0] * 1e3, ELLEA_DUAL[:, 4], rtol=1e-3)
    for col, got in ((1, res.stress_t), (2, res.stress_r), (3, res.stress_z)):
        np.testing.assert_allclose(-2 * got[:, 0] / MPA, ELLEA_DUAL[:, col], rtol=2e-3,
                                   atol=2e-4)


AMADEUS = {  # center / edge: eps_h bottom L1, eps_z top L2, eps_z top L3 [µε, tension +]
    "bonded": [(100.5, -251.7, -185.0), (61.9, -192.2, -177.5)],
    "slip": [(120.0, -1.0, -217.0), (78.0, 10.0, -205.0)],
}


@pytest.mark.parametrize("case", ["bonded", "slip"])
def test_three_layers_against_bisar_amadeus(case):
    """BISAR values (KENLAYER agrees with them to the printed digits). The slip values are
    printed as integers: atol 0.5 µε there."""
    interfaces = "bonded" if case == "bonded" else ["frictionless", "bonded"]
    pav = LayeredPavement([Layer(5000 * MPA, 0.35, 0.26), Layer(200 * MPA, 0.40, 0.50),
                           Layer(50 * MPA, 0.45)], interface=interfaces)
    a = 0.1508
    res = static_response(pav, 0.7 * MPA, a, [0.0, a], [0.26, 0.26 + 1e-9, 0.76 + 1e-9])
    got = np.array([res.strain_r[0], res.strain_z[1], res.strain_z[2]]).T * 1e6
    ref = np.array(AMADEUS[case])
    atol = 0.05 if case == "bonded" else 0.5
    np.testing.assert_allclose(got, ref, rtol=2e-2, atol=atol)
    if case == "bonded":
        np.testing.assert_allclose(got, ref, rtol=2e-3, atol=atol)


PYMASTIC = {  # r = 0, 150, 300 mm: w(0) [mm]; eps_r, eps_t bottom L1; eps_z top L2 (comp. +)
    "bonded": dict(w=[0.8412, 0.7711, 0.6519], er=[3.8141e-4, 2.0520e-4, 1.5451e-5],
                   et=[3.8141e-4, 3.1769e-4, 2.0582e-4], ez=[9.7298e-4, 7.0694e-4, 3.5793e-4]),
    "frictionless": dict(w=[0.8752, 0.8028, 0.6791], er=[4.0844e-4, 2.2421e-4, 2.3363e-5],
                         et=[4.0844e-4, 3.4186e-4, 2.2441e-4],
                         ez=[1.9140e-4, 1.5454e-4, 9.9614e-5]),
}


@pytest.mark.parametrize("interface", ["bonded", "frictionless"])
def test_two_layers_against_pymastic(interface):
    pav = LayeredPavement([Layer(2000 * MPA, 0.35, 0.20), Layer(50 * MPA, 0.45)],
                          interface=interface)
    ref = PYMASTIC[interface]
    res = static_response(pav, 0.7 * MPA, 0.15, [0.0, 0.15, 0.3], [0.0, 0.2, 0.2 + 1e-9])
    np.testing.assert_allclose(res.deflection[0] * 1e3, ref["w"], rtol=1e-2)
    np.testing.assert_allclose(res.deflection[0] * 1e3, ref["w"], rtol=1e-3)
    np.testing.assert_allclose(-res.strain_r[1], -np.array(ref["er"]), rtol=2e-3)
    np.testing.assert_allclose(res.strain_t[1], ref["et"], rtol=2e-3)
    np.testing.assert_allclose(-res.strain_z[2], ref["ez"], rtol=2e-3)


def test_layer_on_bedrock_limits():
    q, a, E, nu = 0.7 * MPA, 0.15, 100 * MPA, 0.35
    # a thick layer on bedrock tends to the half-space (the difference decays like a / H)
    hs = static_response(LayeredPavement([Layer(E, nu)]), q, a, [0.0, 0.3], [0.0, 0.2])
    errs = []
    for H in (3.0, 30.0, 300.0):
        deep = static_response(LayeredPavement([Layer(E, nu, H)], bedrock=True), q, a,
                               [0.0, 0.3], [0.0, 0.2])
        errs.append(np.abs(deep.deflection / hs.deflection - 1).max())
    assert errs[0] > errs[1] > errs[2] and errs[2] < 2e-3
    assert errs[1] / errs[2] == pytest.approx(10.0, rel=0.1)
    # a thin layer on bedrock under a wide load compresses like an oedometer: w = q h / M
    M = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu))
    for h in (1e-3, 1e-2):
        thin = static_response(LayeredPavement([Layer(E, nu, h)], bedrock=True), q, a,
                               [0.0], [0.0, h / 2])
        assert thin.deflection[0, 0] == pytest.approx(q * h / M, rel=h / a)
        assert thin.deflection[1, 0] == pytest.approx(q * h / (2 * M), rel=h / a)
        assert thin.strain_z[1, 0] == pytest.approx(-q / M, rel=h / a)


def test_a_stiff_thin_layer_acts_like_a_plate_on_the_half_space():
    """A stiff skin spreads the load: the deflection under the load falls, and the
    surface strain under the load turns from compression to the bending tension at the
    skin's bottom as the skin stiffens."""
    q, a = 0.7 * MPA, 0.15
    base = Layer(50 * MPA, 0.4)
    w0 = static_response(LayeredPavement([base]), q, a, [0.0], [0.0]).deflection[0, 0]
    prev = w0
    for E1 in (500 * MPA, 5000 * MPA, 50000 * MPA):
        pav = LayeredPavement([Layer(E1, 0.3, 0.05), base])
        res = static_response(pav, q, a, [0.0], [0.0, 0.05])
        assert res.deflection[0, 0] < prev
        prev = res.deflection[0, 0]
    assert res.strain_r[1, 0] > 0 > res.strain_r[0, 0]


def test_bad_input_and_truncation_warning():
    pav = LayeredPavement([Layer(3000 * MPA, 0.3, 0.1), Layer(100 * MPA, 0.4)])
    with pytest.raises(ValueError, match="pressure: must be > 0, got -1"):
        static_response(pav, -1.0, 0.1, [0.0], [0.0])
    with pytest.raises(ValueError, match="radius: must be > 0"):
        static_response(pav, 1e5, 0.0, [0.0], [0.0])
    with pytest.raises(ValueError, match="r: must be >= 0"):
        static_response(pav, 1e5, 0.1, [-0.1], [0.0])
    with pytest.raises(ValueError, match="z: must be in"):
        static_response(LayeredPavement([Layer(1e8, 0.3, 1.0)], bedrock=True), 1e5, 0.1,
                        [0.0], [2.0])
    with pytest.raises(TypeError, match="model: must be a LayeredPavement"):
        static_response("pavement", 1e5, 0.1, [0.0], [0.0])
    with pytest.warns(GridResolutionWarning, match="truncated"):
        static_response(LayeredPavement([Layer(1e8, 0.3)]), 1e5, 0.1, [0.0, 0.5], [1e-6],
                        check=False)
