"""Assembled vehicle matrices against the seed papers' printed matrices and statics."""

import numpy as np
import pytest

import randvib as rv
from randvib.road import Isotropic, excitation
from randvib.vehicle import G_ACCEL, Assembly, VehicleModel, Wheel


def chen_matrices(p):
    """Chen et al. (2019) eq. 2–5, typed entry by entry from the print.

    Coordinates X = [x1 heave, x2 roll, x3 pitch, x4..x7 wheels 1..4]; wheels 1, 2 front and
    3, 4 rear. The extraction lost every minus sign; they are restored here with x3 positive
    nose *up* (K13 = 2(L1 kfs - L2 krs) requires +L1 at the front) and x2 positive raising
    wheels 2 and 4 (K24 = -Ls1 kfs, K25 = +Ls1 kfs). Under that reading the print is
    consistent except for C, whose rows 4–7 print "Ld1 cfd" in the pitch column and "L1 cfd"
    in the roll column of row 5 — a transposition slip; C is typed here as the symmetric
    matrix its first three rows imply (C[i, j] = C[j, i]).
    """
    mb, Ir, Ip = p["ms"], p["Ix"], p["Iy"]
    mu1 = mu2 = p["muf"]
    mu3 = mu4 = p["mur"]
    kfs, krs, cfd, crd = p["ksf"], p["ksr"], p["csf"], p["csr"]
    ktf, ktr = p["ktf"], p["ktr"]
    L1, L2 = p["a"], p["b"]
    Ls1, Ls2 = p["track_f"] / 2, p["track_r"] / 2
    Ld1, Ld2 = p["damper_track_f"] / 2, p["damper_track_r"] / 2
    M = np.diag([mb, Ir, Ip, mu1, mu2, mu3, mu4])
    K = np.array([
        [2 * (kfs + krs), 0, 2 * (L1 * kfs - L2 * krs), -kfs, -kfs, -krs, -krs],
        [0, 2 * (Ls1 ** 2 * kfs + Ls2 ** 2 * krs), 0, Ls1 * kfs, -Ls1 * kfs, Ls2 * krs,
         -Ls2 * krs],
        [2 * (L1 * kfs - L2 * krs), 0, 2 * (L1 ** 2 * kfs + L2 ** 2 * krs), -L1 * kfs,
         -L1 * kfs, L2 * krs, L2 * krs],
        [-kfs, Ls1 * kfs, -L1 * kfs, kfs + ktf, 0, 0, 0],
        [-kfs, -Ls1 * kfs, -L1 * kfs, 0, kfs + ktf, 0, 0],
        [-krs, Ls2 * krs, L2 * krs, 0, 0, krs + ktr, 0],
        [-krs, -Ls2 * krs, L2 * krs, 0, 0, 0, krs + ktr],
    ])
    C = np.array([
        [2 * (cfd + crd), 0, 2 * (L1 * cfd - L2 * crd), -cfd, -cfd, -crd, -crd],
        [0, 2 * (Ld1 ** 2 * cfd + Ld2 ** 2 * crd), 0, Ld1 * cfd, -Ld1 * cfd, Ld2 * crd,
         -Ld2 * crd],
        [2 * (L1 * cfd - L2 * crd), 0, 2 * (L1 ** 2 * cfd + L2 ** 2 * crd), -L1 * cfd,
         -L1 * cfd, L2 * crd, L2 * crd],
        [-cfd, Ld1 * cfd, -L1 * cfd, cfd, 0, 0, 0],
        [-cfd, -Ld1 * cfd, -L1 * cfd, 0, cfd, 0, 0],
        [-crd, Ld2 * crd, L2 * crd, 0, 0, crd, 0],
        [-crd, -Ld2 * crd, L2 * crd, 0, 0, 0, crd],
    ])
    Kq = np.zeros((7, 4))
    Kq[3:, :] = np.diag([ktf, ktf, ktr, ktr])
    return M, C, K, Kq


def test_full_car_matrices_equal_chen2019_eq2_to_5():
    car = rv.vehicles.full_car(ctf=0.0, ctr=0.0, damper_track_f=1.5, damper_track_r=1.4)
    M, C, K, Kq = chen_matrices(car.parameters)
    # Chen's coordinates -> ours: x1 = z, x2 = -phi (his roll raises wheel 2 = FR, the right
    # side; ours raises the left), x3 = -theta (his pitch raises the nose; ours lowers it);
    # wheels 1..4 = FL, FR, RL, RR.
    idx = {d: i for i, d in enumerate(car.dofs)}
    T = np.zeros((7, 7))
    T[idx["body.z"], 0] = 1
    T[idx["body.roll"], 1] = -1
    T[idx["body.pitch"], 2] = -1
    for j, tag in enumerate(("FL", "FR", "RL", "RR")):
        T[idx[f"wheel.{tag}.z"], 3 + j] = 1
    np.testing.assert_allclose(T.T @ car.M @ T, M, rtol=1e-14)
    np.testing.assert_allclose(T.T @ car.K @ T, K, rtol=1e-12, atol=1e-6)
    np.testing.assert_allclose(T.T @ car.C @ T, C, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(T.T @ car.Kf, Kq, rtol=1e-14)
    assert car.wheel_names == ("FL", "FR", "RL", "RR")


def test_full_car_static_loads_chen2019_eq17():
    """G1 = L2 mb g / (2L) + mu1 g (Chen et al. 2019, eq. 17) for a symmetric vehicle."""
    car = rv.vehicles.full_car()
    p = car.parameters
    L = p["a"] + p["b"]
    front = (p["b"] * p["ms"] / (2 * L) + p["muf"]) * G_ACCEL
    rear = (p["a"] * p["ms"] / (2 * L) + p["mur"]) * G_ACCEL
    loads = car.static_loads
    assert loads["FL"] == pytest.approx(front, rel=1e-10)
    assert loads["FR"] == pytest.approx(front, rel=1e-10)
    assert loads["RL"] == pytest.approx(rear, rel=1e-10)
    assert sum(loads.values()) == pytest.approx(200e3, rel=1e-12)  # Table A1: G = 200 kN


def sun_walking_beam_frf(p, omega):
    """Sun (2013) §3.3.3: the printed M, C, K and force matrix of the walking beam, in its
    coordinates u = [Z1, Z2, y3] (Z_i = y_i - xi_i: 1 right, 2 left), with b = s.

    The print's third row (the beam's moment equation) has a sign slip: its inertia terms
    (-I/b, +I/b, and +I/b, -I/b in the force matrix) carry the opposite sign to its
    stiffness and damping terms, which would make the beam's roll statically unstable.
    Here the inertia terms of row 3 are negated; everything else is as printed.
    Returns the tire-force FRFs P_i = -(k_i Z_i + c_i Z_i') per unit road height,
    shape (nw, 2 forces [R, L], 2 inputs [xi1 = R, xi2 = L]).
    """
    m1, m2, I, b = p["m1"], p["m2"], p["I"], p["s"]  # noqa: E741 (the paper's names)
    a1, a2 = p["a1"], p["a2"]
    k1, k2, k3, c1, c2, c3 = p["k1"], p["k2"], p["k3"], p["c1"], p["c2"], p["c3"]
    M = np.array([[0, 0, m2], [m1 * a2, m1 * a1, 0], [+I / b, -I / b, 0]])  # row 3 fixed
    C = np.array([[-c3 * a2, -c3 * a1, c3], [c1 + c3 * a2, c2 + c3 * a1, -c3],
                  [c1 * a2 * b, -c2 * a1 * b, 0]])
    K = np.array([[-k3 * a2, -k3 * a1, k3], [k1 + k3 * a2, k2 + k3 * a1, -k3],
                  [k1 * a2 * b, -k2 * a1 * b, 0]])
    # force matrix rows act on [xi1'', xi1', xi1, xi2'', xi2', xi2]
    F = np.array([[0, c3 * a2, k3 * a2, 0, c3 * a1, k3 * a1],
                  [-m1 * a2, -c3 * a2, -k3 * a2, -m1 * a1, -c3 * a1, -k3 * a1],
                  [-I / b, 0, 0, +I / b, 0, 0]])                            # row 3 fixed
    out = np.empty((omega.size, 2, 2), complex)
    for i, w in enumerate(omega):
        d = np.array([-w ** 2, 1j * w, 1.0])
        B = np.stack([F[:, :3] @ d, F[:, 3:] @ d], axis=1)
        U = np.linalg.solve(K - w ** 2 * M + 1j * w * C, B)
        out[i, 0] = -(k1 + 1j * w * c1) * U[0]
        out[i, 1] = -(k2 + 1j * w * c2) * U[1]
    return out


def test_walking_beam_contact_force_psd_equals_sun2013_printed_model():
    beam = rv.vehicles.walking_beam()
    f = np.linspace(0.1, 50.0, 2000)
    v = 20.0
    road = rv.road.PowerLaw.two_sided(S0=3.37e-6, w=2.0)
    res = rv.analyze(beam, road, speed=v, f=f, coherence=Isotropic())
    H_sun = sun_walking_beam_frf(beam.parameters, 2 * np.pi * f)
    # Sun's inputs are [xi1 (right), xi2 (left)]; build the same excitation in that order
    S_in = excitation(road, f, v, [("R", 0.0, -0.65), ("L", 0.0, 0.65)],
                      coherence=Isotropic()).data
    S_sun = H_sun @ S_in @ np.conj(np.swapaxes(H_sun, 1, 2))
    np.testing.assert_allclose(res.psd("tire.R.force"), S_sun[:, 0, 0].real, rtol=1e-9)
    np.testing.assert_allclose(res.psd("tire.L.force"), S_sun[:, 1, 1].real, rtol=1e-9)
    np.testing.assert_allclose(res.spectrum.csd("tire.R.force", "tire.L.force"), S_sun[:, 0, 1],
                               rtol=1e-9, atol=1e-9 * np.abs(S_sun[:, 0, 1]).max())


def test_quarter_car_undamped_frequencies_closed_form():
    ms, mu, ks, kt = 4450.0, 550.0, 1000e3, 1750e3
    car = rv.vehicles.quarter_car(ms=ms, mu=mu, ks=ks, kt=kt)
    # ms mu w^4 - (ks mu + (ks + kt) ms) w^2 + ks kt = 0
    w2 = np.roots([ms * mu, -(ks * mu + (ks + kt) * ms), ks * kt])
    np.testing.assert_allclose(car.modes().undamped_hz, np.sort(np.sqrt(w2)) / (2 * np.pi),
                               rtol=1e-12)


@pytest.mark.parametrize("name", sorted(rv.vehicles.MODELS))
def test_damped_modes_match_characteristic_polynomial(name):
    """Eigenvalues of the state matrix = roots of det(M s² + C s + K) (numpy roots of the
    determinant sampled and fitted as a polynomial would be ill-conditioned, so use the
    companion linearisation through scipy.linalg.eigvals of the pencil)."""
    import scipy.linalg as sla

    car = rv.vehicles.MODELS[name]()
    n = car.n_dof
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-car.K, -car.C]])
    B = np.block([[np.eye(n), np.zeros((n, n))], [np.zeros((n, n)), car.M]])
    lam = sla.eigvals(A, B)
    osc = lam[lam.imag > 1e-9 * np.abs(lam)]
    modes = car.modes()
    np.testing.assert_allclose(np.sort(np.abs(osc)) / (2 * np.pi),
                               np.sort(modes.frequency_hz[modes.damping_ratio < 1]), rtol=1e-8)


def test_assembly_errors_name_parameter_and_value():
    asm = Assembly()
    with pytest.raises(ValueError, match="body.mass: must be > 0, got -1.0"):
        asm.add_body("body", mass=-1.0)
    with pytest.raises(TypeError, match="body.mass: must be a real number"):
        asm.add_body("body", mass="heavy")
    with pytest.raises(ValueError, match="body.mass: must be > 0, got nan"):
        asm.add_body("body", mass=float("nan"))
    asm.add_body("body", mass=100.0)
    with pytest.raises(ValueError, match="stroke.k: must be >= 0, got -5.0"):
        asm.add_spring_damper("stroke", "body", None, k=-5.0)
    with pytest.raises(ValueError, match="unknown body 'axle'"):
        asm.add_tire("W", ("axle", 0, 0), k=1e5)
    with pytest.raises(ValueError, match="add at least one tire"):
        asm.build()
    with pytest.raises(ValueError, match="ks: must be > 0|stroke.W.k: must be >= 0"):
        rv.vehicles.quarter_car(ks=-5)
    with pytest.raises(ValueError, match="tire.W.k: must be > 0, got 0"):
        rv.vehicles.quarter_car(kt=0)


def test_singular_assembly_is_reported():
    asm = Assembly()
    asm.add_body("body", mass=100.0, pitch_inertia=10.0)
    asm.add_tire("W", "body", k=1e5)  # nothing restrains the pitch
    with pytest.raises(ValueError, match="singular"):
        asm.build()


def _quarter_car_with(**changes) -> VehicleModel:
    car = rv.vehicles.quarter_car()
    parts = dict(name="edited", dofs=car.dofs, M=car.M, C=car.C, K=car.K, Kf=car.Kf,
                 Cf=car.Cf, wheels=car.wheels, outputs=car.outputs)
    return VehicleModel(**{**parts, **changes})


ROAD_BAND = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)


@pytest.mark.parametrize("change, eigenvalue", [
    # -C: the damped eigenvalues mirrored, +16.46 1/s the largest real part
    (lambda car: {"C": -car.C}, r"16\.\d+[+-]"),
    # K[0,0] < 0: a real pair +16.69 / -18.20 1/s (modes() reads it as a 2.77 Hz "mode")
    (lambda car: {"K": car.K * np.where(np.eye(2, dtype=bool), [[-1.0, 1.0]], 1.0)},
     r"16\.\d+ 1/s"),
])
def test_an_unstable_model_has_no_stationary_response(change, eigenvalue):
    """Negative damping or an indefinite K: analyze and simulate refuse, naming the model
    and the growing eigenvalue (they returned finite RMS values, e.g. 2.9456 m/s² for -C,
    as the stable car's 2.9456)."""
    car = rv.vehicles.quarter_car()
    bad = _quarter_car_with(**change(car))
    lam = np.linalg.eigvals(bad.state_matrix())
    assert lam.real.max() > 10.0                        # (the premise: it is unstable)
    message = rf"vehicle: model 'edited' is unstable: the eigenvalue {eigenvalue}"
    with pytest.raises(ValueError, match=message):
        rv.analyze(bad, ROAD_BAND, 20.0)
    with pytest.raises(ValueError, match=message):
        rv.timedomain.simulate(bad, ROAD_BAND, 20.0, duration=1.0, rng=1)


def test_a_slowly_growing_mode_is_unstable_too():
    """A -1 N s/m suspension damper and no tire damping: Re(lambda) = +0.000978 1/s,
    1.4e-5 of the largest |lambda|, far above the round-off of an undamped mode (1e-9 of
    it)."""
    car = rv.vehicles.quarter_car()
    C = np.array([[-1.0, 1.0], [1.0, -1.0]])
    slow = _quarter_car_with(C=C, Cf=np.zeros_like(car.Cf))
    lam = np.linalg.eigvals(slow.state_matrix())
    assert 1e-5 < lam.real.max() / np.abs(lam).max() < 1e-4
    with pytest.raises(ValueError, match=r"is unstable: the eigenvalue 0\.000978"):
        slow.check_stable()


def test_an_unstable_model_without_a_real_modal_form_is_refused():
    """Negative critical damping: a defective double eigenvalue +20 1/s, no real modal
    form (its eigenvectors are parallel), so the eigenvalues are read directly."""
    m, k = 400.0, 160e3
    c = -2.0 * np.sqrt(k * m)
    car = VehicleModel.from_matrices([[m]], [[c]], [[k]], [[k]], [[0.0]], dofs=["z"],
                                     wheels=[Wheel("W", 0.0, 0.0, k, 0.0, "z", m * G_ACCEL)])
    assert car.real_modal_form() is None
    with pytest.raises(ValueError, match=r"is unstable: the eigenvalue 20 1/s"):
        car.check_stable()


def test_a_free_undamped_coordinate_analyses_without_numerical_warnings():
    """A body on nothing (no spring, no damper) beside a wheel on its tire: the
    eigenvectors' condition number overflowed (RuntimeWarning in the real modal form) and
    the free pair's damping ratio was 0/0; the body's displacement, which no road force
    reaches, has variance 0."""
    free = VehicleModel.from_matrices(
        np.diag([400.0, 40.0]), np.zeros((2, 2)), np.diag([0.0, 1.6e5]), [[0.0], [1.6e5]],
        [[0.0], [0.0]], dofs=["body", "wheel"],
        wheels=[Wheel("W", 0.0, 0.0, 1.6e5, 0.0, "wheel", 440.0 * 9.80665)])
    assert free.real_modal_form(coordinates=True) is None
    free.check_stable()
    assert np.isinf(free.modes().damping_ratio[0]) and free.modes().frequency_hz[0] == 0.0
    with pytest.warns(rv.warnings.GridResolutionWarning, match="10.07 Hz mode .* undamped"):
        res = rv.analyze(free, ROAD_BAND, 20.0)
    assert res.spectrum.variances(["body.disp"], warn=False)["body.disp"] == 0.0


def test_stable_library_models_pass(library_model):
    library_model.check_stable()


def test_marginal_modes_pass():
    """An undamped model (real parts zero to round-off: its infinite variances are the
    analysis's to report) and a rigid-body mode pass."""
    car = rv.vehicles.quarter_car()
    _quarter_car_with(C=np.zeros_like(car.C), Cf=np.zeros_like(car.Cf)).check_stable()
    # a body held by a damper only: K singular, an eigenvalue 0 (to round-off)
    free = VehicleModel.from_matrices(
        np.diag([400.0, 40.0]), [[800.0, -800.0], [-800.0, 800.0]], np.diag([0.0, 1.6e5]),
        [[0.0], [1.6e5]], [[0.0], [0.0]], dofs=["body", "wheel"],
        wheels=[Wheel("W", 0.0, 0.0, 1.6e5, 0.0, "wheel", 440.0 * 9.80665)])
    assert np.abs(np.linalg.eigvals(free.state_matrix())).min() < 1e-9
    free.check_stable()


@pytest.mark.parametrize("name, kwargs, match", [
    # (it said "Assembly: tire R carries no static load (-4.64e+04 N)")
    ("half_car", {"a": -1.2}, r"^a: must be > 0, got -1\.2$"),
    ("full_car", {"track_f": -1.8}, r"^track_f: must be > 0, got -1\.8$"),   # (accepted)
    ("passenger_car", {"b": 0.0}, r"^b: must be > 0, got 0\.0$"),
    ("tandem_truck", {"wheelbase": 0.0}, r"^wheelbase: must be > 0"),
    ("walking_beam", {"s": -1.3}, r"^s: must be > 0"),
])
def test_library_geometry_must_be_positive(name, kwargs, match):
    with pytest.raises(ValueError, match=match):
        getattr(rv.vehicles, name)(**kwargs)


def test_from_matrices_validates():
    w = [Wheel("W", 0.0, 0.0, 1e5, 0.0, "q", 1e3)]
    good = dict(M=[[1.0]], C=[[10.0]], K=[[1e5]], Kf=[[1e5]], Cf=[[0.0]], wheels=w)
    assert isinstance(VehicleModel.from_matrices(**good), VehicleModel)
    with pytest.raises(ValueError, match="M: must be square"):
        VehicleModel.from_matrices(**{**good, "M": [[1.0, 0.0]]})
    with pytest.raises(ValueError, match="K: must be symmetric"):
        VehicleModel.from_matrices(**{**good, "M": np.eye(2), "C": np.eye(2),
                                      "K": [[1.0, 2.0], [0.0, 1.0]], "Kf": [[1e5], [0]],
                                      "Cf": [[0], [0]]})
    with pytest.raises(ValueError, match="C: contains NaN"):
        VehicleModel.from_matrices(**{**good, "C": [[np.nan]]})
    with pytest.raises(ValueError, match="M: must be positive definite"):
        VehicleModel.from_matrices(**{**good, "M": [[-1.0]]})


def test_library_models_document_outputs(library_model):
    labels = library_model.outputs.labels
    assert "body.accel" in labels
    for w in library_model.wheel_names:
        assert f"tire.{w}.force" in labels and f"tire.{w}.rel_load" in labels
    assert all(v > 0 for v in library_model.static_loads.values())


def test_tandem_truck_geometry_and_statics():
    truck = rv.vehicles.tandem_truck()
    assert truck.wheel_names == ("1L", "1R", "2L", "2R", "3L", "3R")
    loads = truck.static_loads
    p = truck.parameters
    assert sum(loads.values()) == pytest.approx(p["total_mass"] * G_ACCEL, rel=1e-10)
    body = p["total_mass"] - 2 * p["m_tire_front"] - 4 * p["m_tire_rear"]
    front = (p["front_share"] * body + 2 * p["m_tire_front"]) * G_ACCEL
    assert loads["1L"] + loads["1R"] == pytest.approx(front, rel=1e-10)
    assert loads["2L"] == pytest.approx(loads["3L"], rel=1e-10)  # walking beam equalises
    assert truck.n_dof == 8


def test_models_are_immutable_and_replace_rebuilds():
    """Reproduction (issue: ``car.C[:] *= 2`` left the cached modal form stale, body RMS
    2.946 instead of 2.282): the arrays are read-only, attributes cannot be reassigned, and
    ``replace`` builds a new model equal to a fresh one."""
    road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    car = rv.vehicles.full_car()
    before = rv.analyze(car, road, 20.0).rms("body.accel")
    for name in ("M", "C", "K", "Kf", "Cf", "static_displacement"):
        with pytest.raises(ValueError, match="read-only"):
            getattr(car, name)[0, ...] *= 2.0
    with pytest.raises(ValueError, match="read-only"):
        car.outputs.Dq[0, 0] = 1.0
    with pytest.raises(ValueError, match="read-only"):
        car.modes().frequency_hz[0] = 0.0
    with pytest.raises(ValueError, match="read-only"):        # (review: caches too)
        car.real_modal_form().c1[0, 0] *= 2.0
    with pytest.raises(ValueError, match="WRITEABLE"):
        car.C.setflags(write=True)
    with pytest.raises(AttributeError, match="immutable"):
        car.C = 2.0 * car.C
    car.parameters["csf"] = 0.0                       # a copy: the model is unaffected
    assert rv.analyze(car, road, 20.0).rms("body.accel") == before
    doubled = {k: 2.0 * car.parameters[k] for k in ("csf", "csr", "ctf", "ctr")}
    changed = car.replace(**doubled)
    fresh = rv.vehicles.full_car(**doubled)
    np.testing.assert_array_equal(changed.C, fresh.C)
    np.testing.assert_array_equal(changed.C, 2.0 * car.C)
    assert rv.analyze(changed, road, 20.0).rms("body.accel") == pytest.approx(
        rv.analyze(fresh, road, 20.0).rms("body.accel"), rel=1e-14)
    assert rv.analyze(car, road, 20.0).rms("body.accel") == before
    with pytest.raises(TypeError, match="not parameters"):
        car.replace(cs=1.0)
    custom = rv.vehicle.VehicleModel.from_matrices(
        car.M, car.C, car.K, car.Kf, car.Cf, wheels=car.wheels)
    with pytest.raises(TypeError, match="not built by a factory"):
        custom.replace(csf=1.0)


# ---------------------------------------------------------------- motion ratios, anti-roll bars

@pytest.mark.parametrize("mr", [0.6, 0.75, 1.0, 1.3])
def test_motion_ratio_wheel_rate_is_spring_rate_times_mr_squared(mr):
    """Wheel rate = spring rate x MR² (and damper rate x MR²), Gillespie (1992) [gillespie1992]
    ch. 6; the static sag of the stroke is then ms g / (k MR²) + ..."""
    ks, cs, kt, ms, mu = 30e3, 2e3, 200e3, 400.0, 40.0
    asm = Assembly()
    asm.add_body("body", mass=ms)
    asm.add_body("wheel.W", mass=mu)
    asm.add_spring_damper("stroke.W", "body", "wheel.W", k=ks, c=cs, motion_ratio=mr)
    asm.add_tire("W", "wheel.W", k=kt)
    car = asm.build()
    kw, cw = ks * mr**2, cs * mr**2
    np.testing.assert_allclose(car.K, [[kw, -kw], [-kw, kw + kt]], rtol=1e-14)
    np.testing.assert_allclose(car.C, [[cw, -cw], [-cw, cw]], rtol=1e-14)
    sag = rv.ride_indices(car, rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 20.0)
    assert sag.static_sag["W"] == pytest.approx(ms * G_ACCEL / kw, rel=1e-12)


def test_full_car_motion_ratio_equals_scaled_rates():
    a = rv.vehicles.passenger_car(mrf=0.7, mrr=0.9)
    b = rv.vehicles.passenger_car(ksf=19960.0 * 0.49, csf=1290.0 * 0.49, ksr=17500.0 * 0.81,
                                  csr=1620.0 * 0.81)
    for m in ("M", "C", "K", "Kf", "Cf"):
        np.testing.assert_allclose(getattr(a, m), getattr(b, m), rtol=1e-13, atol=1e-9)


def _roll_frequency_hand(ks, kt, karf, karr, tf, tr, Ix):
    """Roll natural frequency with massless wheels: per axle the suspension roll rate
    ks t²/2 + k_arb in series with the tire roll rate kt t²/2 (Gillespie 1992, ch. 7)."""
    total = 0.0
    for k_arb, t in ((karf, tf), (karr, tr)):
        k_s, k_t = ks * t**2 / 2 + k_arb, kt * t**2 / 2
        total += k_s * k_t / (k_s + k_t)
    return np.sqrt(total / Ix) / (2 * np.pi)


@pytest.mark.parametrize(("karf", "karr"), [(0.0, 0.0), (15e3, 0.0), (20e3, 8e3)])
def test_anti_roll_bar_roll_frequency_against_hand_formula(karf, karr):
    from randvib.vehicle.body_modes import body_modes

    ks, kt, tf, tr, Ix = 20e3, 180e3, 1.52, 1.50, 460.0
    car = rv.vehicles.passenger_car(ksf=ks, ksr=ks, ktf=kt, ktr=kt, track_f=tf, track_r=tr,
                                    Ix=Ix, muf=1e-3, mur=1e-3, karf=karf, karr=karr)
    modes = body_modes(car.M, car.K, car.dofs)
    hand = _roll_frequency_hand(ks, kt, karf, karr, tf, tr, Ix)
    # the residual is the wheels' 1 g of mass against the body's 460 kg m²
    assert modes.frequency["roll"][0] == pytest.approx(hand, rel=1e-5)


def test_anti_roll_bar_leaves_bounce_and_pitch_unchanged():
    from randvib.vehicle.body_modes import body_modes

    plain = rv.vehicles.passenger_car()
    barred = rv.vehicles.passenger_car(karf=20e3, karr=5e3)
    m0 = body_modes(plain.M, plain.K, plain.dofs)
    m1 = body_modes(barred.M, barred.K, barred.dofs)
    for mode in ("bounce", "pitch"):
        assert m1.frequency[mode][0] == pytest.approx(m0.frequency[mode][0], rel=1e-12)
    assert m1.frequency["roll"][0] > 1.1 * m0.frequency["roll"][0]


def test_anti_roll_bar_twist_output():
    """The output is the twist (s_L - s_R) / (y_L - y_R): a pure body roll phi twists it by phi."""
    car = rv.vehicles.passenger_car(karf=10e3)
    o = car.outputs
    j = o.index(["arb.F"])[0]
    roll = np.zeros(car.n_dof)
    roll[car.dofs.index("body.roll")] = 0.01
    assert o.Dq[j] @ roll == pytest.approx(0.01, rel=1e-12)


@pytest.mark.parametrize(("kwargs", "match"), [
    (dict(motion_ratio=0.0), "stroke.motion_ratio: must be > 0"),
    (dict(motion_ratio=-1.0), "stroke.motion_ratio: must be > 0"),
])
def test_bad_motion_ratio(kwargs, match):
    asm = Assembly()
    asm.add_body("body", mass=1.0)
    with pytest.raises(ValueError, match=match):
        asm.add_spring_damper("stroke", "body", None, k=1.0, **kwargs)


def test_bad_anti_roll_bar_ends():
    asm = Assembly()
    asm.add_body("body", mass=1.0, roll_inertia=1.0)
    with pytest.raises(ValueError, match="arb: left and right must be \\(top, bottom\\) pairs"):
        asm.add_anti_roll_bar("arb", "body", "body", k=1.0)


def test_library_assembly_can_be_extended_before_building():
    """A library model's .assembly() returns an Assembly a user adds to (an engine mount)."""
    asm = rv.vehicles.passenger_car.assembly()
    asm.add_body("engine", mass=150.0)
    asm.add_spring_damper("mount", "engine", ("body", 0.9, 0.0), k=300e3, c=800.0)
    car = asm.build()
    assert car.dofs[-1] == "engine.z"
    total = sum(car.static_loads.values()) / G_ACCEL
    assert total == pytest.approx(1611.0 + 150.0, abs=1.0)    # Ikenaga et al. + the engine
