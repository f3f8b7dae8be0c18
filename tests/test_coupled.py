"""Coupled vehicle–structure crossings against closed forms, an independent ODE solution,
the rigid-road limit and the bridge and truck of Kim, Kawatani & Lee (1997), "A study on
traffic-induced vibration of steel girder-bridge by three-dimensional vehicle model on random
road profile", KSSC."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import randvib as rv
from randvib.timedomain import (
    FiniteBeamOnFoundation,
    SimplySupportedBeam,
    cross,
    dif_statistics,
    moving_force,
)

# Kim, Kawatani & Lee (1997) Table 1: span 40.4 m, girder I = 0.2122 m^4 (E = 2.1e11 Pa); the
# mass per unit length, printed "7.706 x 10^2 kg/m", is taken as 7.706e3 kg/m, which gives the
# paper's first bending frequency 2.35 Hz within 2 % (770.6 kg/m would give 7.3 Hz)
BRIDGE = dict(L=40.4, EI=2.1e11 * 0.2122, m=7706.0)


def fryba(P, beam, v, x, t, n_modes):
    """Undamped simply supported beam under a constant moving force (Fryba 1972):
    a_k = 2P/(mL) (sin(W t) - (W/w) sin(w t)) / (w² - W²), W = k pi v / L; at resonance
    W = w the limit (P/(mL w²)) (sin w t - w t cos w t)."""
    w_ex = np.zeros_like(t)
    for k in range(1, n_modes + 1):
        wk = beam.omega[k - 1]
        W = k * np.pi * v / beam.L
        if abs(W - wk) < 1e-9 * wk:
            ak = P / (beam.m * beam.L * wk ** 2) * (np.sin(wk * t) - wk * t * np.cos(wk * t))
        else:
            ak = 2 * P / (beam.m * beam.L) * (np.sin(W * t) - W / wk * np.sin(wk * t)) / (
                wk ** 2 - W ** 2)
        w_ex += np.sin(k * np.pi * x / beam.L) * ak
    return w_ex


@pytest.mark.reference(
    source="Frýba (1999) [fryba1999], Vibration of Solids and Structures under Moving Loads: "
           "force on a simply supported beam",
    quantity="deflection histories at L/2 and L/4 (3 modes), up to the critical speed",
    tolerance="atol 1e-3 of the peak")
@pytest.mark.parametrize("alpha", [0.1, 0.5, 0.95, 1.0])
def test_constant_force_on_undamped_beam_against_fryba(alpha):
    beam = SimplySupportedBeam(**BRIDGE, zeta=0.0, n_modes=3)
    v = alpha * beam.critical_speed
    P = 1e5
    c = cross(moving_force(P), beam, v)
    on = c.t <= beam.L / v
    for x in (beam.L / 2, beam.L / 4):
        exact = fryba(P, beam, v, x, c.t, 3)
        np.testing.assert_allclose(c.deflection(x)[on], exact[on], rtol=0,
                                   atol=1e-3 * np.abs(exact[on]).max())
    assert beam.critical_speed == pytest.approx(beam.omega[0] * beam.L / np.pi)


@pytest.mark.reference(
    source="scipy.integrate.solve_ivp (DOP853, rtol 1e-10) on the coupled ODEs written out by "
           "hand",
    quantity="mid-span deflection of a damped beam crossed by a sprung mass",
    tolerance="atol 2e-3 of the peak")
def test_moving_sprung_mass_against_independent_ode_solution():
    """1-DOF vehicle (mass on spring + damper) on a damped beam; the coupled ODEs written out by
    hand and integrated with scipy's DOP853 (rtol 1e-10) as the independent solution."""
    mv, kv, cv = 5000.0, 4e5, 8e3
    asm = rv.vehicle.Assembly("sprung mass")
    asm.add_body("body", mass=mv)
    asm.add_tire("W", "body", k=kv, c=cv)
    veh = asm.build()
    beam = SimplySupportedBeam(L=25.0, EI=5e9, m=4000.0, zeta=0.01, n_modes=4)
    v = 20.0
    c = cross(veh, beam, v, dt=2e-4, approach=0.0)
    P0 = mv * rv.vehicle.G_ACCEL
    L, m = beam.L, beam.m

    def rhs(t, y):
        z, zd = y[0], y[1]
        a, ad = y[2:2 + 4], y[6:]
        s = v * t
        phi = np.sqrt(2 / (m * L)) * np.sin(beam.k_pi * s) * (0 <= s <= L)
        dphi = np.sqrt(2 / (m * L)) * beam.k_pi * np.cos(beam.k_pi * s) * (0 <= s <= L)
        w, wd = phi @ a, phi @ ad + v * dphi @ a
        F_dyn = kv * (-w - z) + cv * (-wd - zd)          # change of the contact force
        zdd = F_dyn / mv
        add = phi * (P0 + F_dyn) - 2 * beam.zeta * beam.omega * ad - beam.omega ** 2 * a
        return np.concatenate([[zd, zdd], ad, add])

    t_end = L / v
    sol = solve_ivp(rhs, (0, t_end), np.zeros(10), method="DOP853", rtol=1e-10, atol=1e-14,
                    dense_output=True, max_step=1e-3)
    t = c.t[c.t <= t_end]
    y = sol.sol(t)
    mid = np.sqrt(2 / (m * L)) * np.sin(beam.k_pi * L / 2) @ y[2:6]
    np.testing.assert_allclose(c.deflection(L / 2)[: t.size], mid, rtol=0,
                               atol=2e-3 * np.abs(mid).max())
    phi_c = np.sqrt(2 / (m * L)) * np.sin(np.outer(beam.k_pi, v * t))
    dphi_c = np.sqrt(2 / (m * L)) * beam.k_pi[:, None] * np.cos(np.outer(beam.k_pi, v * t))
    w = np.einsum("kt,kt->t", phi_c, y[2:6])
    wd = np.einsum("kt,kt->t", phi_c, y[6:]) + v * np.einsum("kt,kt->t", dphi_c, y[2:6])
    F = P0 + kv * (-w - y[0]) + cv * (-wd - y[1])
    np.testing.assert_allclose(c.contact_force("W")[: t.size], F, rtol=0,
                               atol=2e-3 * np.abs(F - P0).max())


def test_stiff_structure_converges_to_rigid_road_simulation():
    car = rv.vehicles.quarter_car()
    v, dt = 15.0, 1e-3
    prof = rv.road.synthesize(rv.road.ISO8608("C", n_max=3.0), 300.0, 0.01, rng=4)
    rigid = rv.timedomain.simulate(car, None, v, duration=6.0, dt=dt, profile=prof, warmup=0.0)
    errors = []
    for factor in (1.0, 1e2, 1e4):
        beam = SimplySupportedBeam(L=40.0, EI=5e9 * factor, m=5000.0, zeta=0.02, n_modes=4)
        c = cross(car, beam, v, dt=dt, profile=prof, approach=20.0)
        n = min(rigid.t.size, c.t.size)
        dyn = c.contact_force("W")[:n] - car.static_loads["W"]
        ref = rigid.history("tire.W.force")[:n]
        errors.append(np.abs(dyn - ref).max() / np.abs(ref).max())
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 1e-3


@pytest.mark.parametrize("vehicle", ["quarter_car", "tandem_truck"])
def test_fast_rigid_approach_equals_stepping_the_coupled_system_throughout(vehicle):
    """The approach (vehicle on the rigid road, structure at rest) by the fast Newmark, then
    the coupled loop, against the coupled loop from t = 0 (the reference)."""
    car = rv.vehicles.MODELS[vehicle]()
    beam = SimplySupportedBeam(**BRIDGE, zeta=0.02, n_modes=3)
    road = rv.road.ISO8608("B", n_min=0.011, n_max=2.83)
    kw = dict(speed=15.0, dt=2e-3, road=road, rng=7, approach=25.0, exit_time=0.3)
    fast = cross(car, beam, **kw)
    ref = cross(car, beam, method="reference", **kw)
    for w in car.wheel_names:
        np.testing.assert_allclose(fast.contact_force(w), ref.contact_force(w), rtol=1e-9,
                                   atol=1e-9 * np.abs(ref.contact_force(w)).max())
    np.testing.assert_allclose(fast.a, ref.a, rtol=1e-9, atol=1e-9 * np.abs(ref.a).max())
    with pytest.raises(ValueError, match="method: must be one of 'auto', 'reference'"):
        cross(car, beam, method="fast", **kw)


def test_fast_approach_and_exit_equal_the_coupled_loop_on_a_foundation_beam():
    """A pavement strip (20 modes up to ~600 Hz on a stiff Winkler foundation) with a free
    exit: the fast path's three stages against the coupled loop throughout."""
    beam = FiniteBeamOnFoundation(L=30.0, EI=5e7, m=500.0, k=1e8, c=1e5, n_modes=20)
    kw = dict(road=rv.road.ISO8608("B", n_min=0.011, n_max=2.83), rng=3, approach=10.0,
              exit_time=0.2)
    car = rv.vehicles.quarter_car()
    fast = cross(car, beam, 20.0, **kw)
    ref = cross(car, beam, 20.0, method="reference", **kw)
    assert fast.on_bridge().sum() < fast.t.size - 100        # approach and exit both present
    np.testing.assert_allclose(fast.forces, ref.forces, rtol=1e-9,
                               atol=1e-9 * np.abs(ref.forces).max())
    np.testing.assert_allclose(fast.a, ref.a, rtol=1e-9, atol=1e-9 * np.abs(ref.a).max())
    np.testing.assert_allclose(fast.history("body.disp"), ref.history("body.disp"),
                               rtol=1e-9, atol=1e-9 * np.abs(ref.history("body.disp")).max())


@pytest.mark.reference(
    source="Kim et al. (1997) [kim1997] Tables 1–2",
    quantity="bridge first frequency 2.35 Hz; truck body 4.0 Hz and axle hop 19.5 Hz",
    tolerance="rtol 0.02 (bridge); rtol 0.15 (truck: geometry assumed)",
    agreement="3.55 Hz body, 22.0 Hz axle")
def test_kim_kawatani_lee_bridge_and_truck_frequencies():
    """Bridge: the paper's 2.35 Hz within 2 %. Truck: the paper reports 4.0 Hz (body) and
    19.5 Hz (axle); with our assumed geometry (Fig. 7 is missing: 4.0 m wheelbase, CG at 70 %,
    per-side spring reading of Table 2) we get 3.55 Hz body bounce and 22.0 Hz front-axle hop
    — within 15 %; a stiffer assumed pitch/roll inertia or a per-axle spring reading moves
    them, which is why this is not a tighter test."""
    beam = SimplySupportedBeam(**BRIDGE)
    assert beam.frequency_hz[0] == pytest.approx(2.35, rel=0.02)
    truck = rv.vehicles.tandem_truck()
    modes = truck.modes()
    body = modes.frequency_hz[list(modes.dominant).index("body.z")]
    axle = modes.frequency_hz[list(modes.dominant).index("axle.1.z")]
    assert body == pytest.approx(4.0, rel=0.15)
    assert axle == pytest.approx(19.5, rel=0.15)


@pytest.mark.slow
def test_dif_spread_grows_with_roughness():
    """Kim, Kawatani & Lee (1997) Fig. 12–14: the DIF varies more between road realisations
    on rougher roads (alpha = 0.003, 0.01, 0.03; beta = 0.02, n = 2.5)."""
    truck = rv.vehicles.tandem_truck()
    beam = SimplySupportedBeam(**BRIDGE, rayleigh=(0.02, 0.02), n_modes=3)
    spreads = []
    for alpha in (0.003, 0.01, 0.03):
        road = rv.road.KimKawatani(alpha, 0.02, 2.5, n_min=0.01, n_max=3.0)
        stats = [cross(truck, beam, 10.0, 2e-3, road, rng=seed, approach=30.0).dif()
                 for seed in range(5)]
        spreads.append(np.std(stats))
    assert spreads[0] < spreads[1] < spreads[2]


def test_loss_of_contact_flag_and_outputs():
    car = rv.vehicles.quarter_car()
    beam = SimplySupportedBeam(L=20.0, EI=1e9, m=3000.0, n_modes=3)
    smooth = cross(car, beam, 20.0, approach=5.0)
    assert smooth.loss_of_contact == {"W": False}
    assert "body.accel" in smooth.histories and smooth.on_bridge().any()
    rough = cross(car, beam, 20.0, road=rv.road.ISO8608("G", n_max=3.0), rng=1, approach=5.0)
    assert rough.loss_of_contact["W"]
    stats = dif_statistics(car, beam, [10.0], rv.road.ISO8608("B", n_max=3.0), 2, rng=0)
    assert stats[0]["max"] >= stats[0]["min"] > 0
    with pytest.raises(ValueError, match="speed: must be > 0"):
        cross(car, beam, 0.0)
    with pytest.raises(ValueError, match="P: must be > 0"):
        moving_force(-1.0)
    with pytest.raises(ValueError, match="n_modes"):
        SimplySupportedBeam(L=10, EI=1e9, m=1e3, n_modes=0)
