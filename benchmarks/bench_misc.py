"""The other benchmarks: vehicle–bridge crossing, beam/plate follow-up spectra, and how the
FRF, the model size and the sweep scale."""

from __future__ import annotations

import numpy as np
from timing import best

import randvib as rv

ROAD = rv.road.ISO8608("C")
COHERENCE = rv.road.Isotropic()
SPEED = 20.0


def crossing_bench() -> dict:
    """A quarter car over the girder of Kim et al. (1997) on a class B road: the rigid
    approach by the fast Newmark then the coupled loop, against the coupled loop throughout."""
    car = rv.vehicles.quarter_car()
    beam = rv.timedomain.SimplySupportedBeam(L=40.4, EI=2.1e11 * 0.2122, m=7706.0, zeta=0.02,
                                             n_modes=5)
    kw = dict(road=rv.road.ISO8608("B", n_min=0.011, n_max=2.83), rng=1)
    t_fast = best(lambda: rv.timedomain.cross(car, beam, 20.0, **kw), 3)
    t_loop = best(lambda: rv.timedomain.cross(car, beam, 20.0, method="reference", **kw), 1)
    steps = rv.timedomain.cross(car, beam, 20.0, **kw).t.size
    return {"t_fast": t_fast, "t_loop": t_loop, "steps": steps,
            "crossing_vs_loop": t_loop / t_fast}


# ---------------------------------------------------------------------------- pavement

def pavement_bench(nf_beam: int, nf_plate: int) -> dict:
    """Follow-up FRFs of a beam and a plate on a foundation, the beam's scaling with the
    number of frequencies (nf and 2 nf)."""
    beam = rv.pavement.BeamOnFoundation(EI=2e7, m=500.0, k=5e7, c=1e5)
    x = np.linspace(-10, 10, 64)
    t_beam = []
    for nf in (nf_beam, 2 * nf_beam):
        fb = np.linspace(0.0, 60.0, nf)
        t_beam.append(best(lambda fb=fb: rv.pavement.follow_up_frf(
            beam, x, fb, 20.0, n_kappa=4096, check=False), 2))
    plate = rv.pavement.PlateOnFoundation(E=30e9, h=0.25, m=600.0, k=8e7, c=2e5)
    fp = np.linspace(0.0, 60.0, nf_plate)
    t_plate = best(lambda: rv.pavement.follow_up_frf(plate, x[::4], fp, 20.0, n_kappa=512,
                                                     check=False), 1)
    return {"beam_followup_s": t_beam[0], "beam_grid": f"4096 wavenumbers x {nf_beam} f",
            "beam_exponent_vs_nf": _exponent([nf_beam, 2 * nf_beam], t_beam),
            "plate_followup_s": t_plate, "plate_grid": f"512 x 512 wavenumbers x {nf_plate} f"}


def layered_bench(nf: int) -> dict:
    """The strain spectrum under a layered pavement (benchmarks/layered.py) at nf and 2 nf
    force frequencies (the first size best of two: it warms the wavenumber tables up)."""
    import layered

    out = {}
    for k in (nf, 2 * nf):
        spec, car = layered.force_spectrum(nf=k)
        pav = rv.pavement.presets.three_layer_asphalt()
        x = np.linspace(-4.5, 5.5, 64)
        offsets = np.array([(w.x, w.y) for w in car.wheels])
        P0 = np.array([car.static_loads[w] for w in car.wheel_names])
        out[k] = best(lambda spec=spec, pav=pav, x=x, offsets=offsets, P0=P0, car=car:
                      rv.pavement.moving_response(pav, spec, x, speed=20.0,
                                                  y=car.wheels[0].y, static_loads=P0,
                                                  offsets=offsets, quantity="strain_x",
                                                  layer="AC"), 2 if k == nf else 1)
    return {"layered_s": out[nf], "layered_nf": nf,
            "layered_exponent_vs_nf": _exponent(list(out), list(out.values()))}


def multi_axle(n_axles: int) -> rv.vehicle.VehicleModel:
    asm = rv.vehicle.Assembly(f"{n_axles}-axle")
    asm.add_body("body", mass=4000.0 * n_axles, pitch_inertia=3000.0 * n_axles ** 3,
                 roll_inertia=3000.0 * n_axles)
    for i in range(n_axles):
        x = 1.5 * (i - (n_axles - 1) / 2)
        for side, y in (("L", 0.9), ("R", -0.9)):
            tag = f"{i}{side}"
            asm.add_body(f"wheel.{tag}", mass=300.0, x=x, y=y)
            asm.add_spring_damper(f"stroke.{tag}", ("body", x, y), f"wheel.{tag}", k=6e5,
                                  c=1e4)
            asm.add_tire(tag, f"wheel.{tag}", k=1.5e6)
    return asm.build()


def _exponent(xs, ts):
    return float(np.polyfit(np.log(xs), np.log(ts), 1)[0])


def scaling_bench(quick: bool) -> dict:
    car = rv.vehicles.full_car()
    nfs = [512, 1024, 2048, 4096, 8192] if not quick else [512, 2048, 8192]
    t_nf = []
    for nf in nfs:
        f = np.geomspace(0.1, 100.0, nf)
        t_nf.append(best(lambda f=f: rv.ride_indices(rv.analyze(
            car, ROAD, SPEED, f, coherence=COHERENCE, check_grid=False)), 3))
    axles = [2, 4, 8, 16] if not quick else [2, 8]
    dofs, t_dof = [], []
    for na in axles:
        v = multi_axle(na)
        dofs.append(v.n_dof)
        f = np.geomspace(0.1, 100.0, 2048)
        t_dof.append(best(lambda v=v, f=f: v.frf(f, ["body.accel"]), 3))
    designs, t_des = [], []
    f = np.geomspace(0.1, 100.0, 1024)
    for k in ([4, 6, 8] if not quick else [3, 5]):
        grid = {"csf": list(np.linspace(2e3, 2e4, k)), "csr": list(np.linspace(5e3, 4e4, k)),
                "ksf": list(np.linspace(1e6, 1.4e6, k))}
        designs.append(k ** 3)
        t_des.append(best(lambda g=grid: rv.sweep("full_car", g, ROAD, SPEED, f=f,
                                                  progress=False), 1))
    return {"nf": {"points": nfs, "seconds": t_nf, "exponent": _exponent(nfs, t_nf)},
            "dof": {"points": dofs, "seconds": t_dof, "exponent": _exponent(dofs, t_dof)},
            "designs": {"points": designs, "seconds": t_des,
                        "exponent": _exponent(designs, t_des)}}
