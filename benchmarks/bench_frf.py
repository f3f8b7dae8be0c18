"""The FRF pipeline (7-DOF full car, 4096 f, 12 outputs, ride indices) against three
baselines and against a floor measured on this CPU, and where its time goes.

The stages are timed round-robin with the numpy modal script: randvib's *core* is the
script's job done with randvib's algebra (the cached road factor, the real modal form, its
evaluator, the PSDs and the variances, as the script computes them); ``rv.analyze`` adds
the validation, the divergence check (which variances are infinite in theory, read off the
FRF on far grids) and the :class:`~randvib.spectra.Spectrum`; the pipeline adds the ride
indices (statics, body modes, lift-off probabilities)."""

from __future__ import annotations

import numpy as np
from baselines import common, frf
from baselines.frf import psd
from timing import best, best_interleaved, gemm_rate

import randvib as rv
from randvib.ride import RideIndices
from randvib.vehicle.frf import modal_response_factor


def floor_flops(n: int, N: int, T: int, p: int, nf: int) -> float:
    """Flops of the minimal computation: the real modal form's two real-times-complex GEMMs,
    numerators ``(2n x 3N) @ (3N x 2 T nf)`` and outputs ``(p x (2n + 2N)) @ (.. x 2 T nf)``
    (rank-T road input, real arithmetic on the float view of complex columns)."""
    cols = 2 * T * nf
    return 2.0 * (2 * n) * (3 * N) * cols + 2.0 * p * (2 * n + 2 * N) * cols


def run(nf: int, repeat: int) -> dict:
    car = rv.vehicles.full_car()
    f = common.grid(nf)
    road, coh = common.road(), common.coherence()

    def ours(check: bool = False):
        car._cache.clear()
        res = rv.analyze(car, road, common.SPEED, f, coherence=coh,
                         outputs=common.RIDE_OUTPUTS, check_grid=check)
        RideIndices.from_analysis(res, check=check)
        return res

    def analysis_only():
        car._cache.clear()
        return rv.analyze(car, road, common.SPEED, f, coherence=coh,
                          outputs=common.RIDE_OUTPUTS, check_grid=False)

    def core():
        car._cache.clear()
        Y = modal_response_factor(car, f, common.road_factor(car, f), common.RIDE_OUTPUTS)
        return common.stats_from_psd(f, psd(Y))

    ref = common.randvib_stats(ours())
    sys = frf.control_statespace(car)
    contenders = {
        "batched_solve": lambda: frf.batched_solve(car, f, common.road_factor(car, f)),
        "numpy_modal": lambda: frf.numpy_modal(car, f, common.road_factor(car, f)),
        "control": lambda: frf.control_mimo(sys, f, common.road_factor(car, f)),
    }
    agreement = {k: common.check_close(k, ref, fn()) for k, fn in contenders.items()}
    agreement["randvib_core"] = common.check_close("randvib core", ref, core())
    # each ratio from its own round-robin pair (randvib and one baseline in turn): in one
    # round of all, a heavy contender (python-control allocates ~50 MB a call and leaves
    # the heap trimmed) slows whichever runs after it, measured at +1.3 ms on randvib's 3
    t = {}
    pairs = {}
    for name, fn in contenders.items():
        pair = best_interleaved({"randvib": ours, name: fn}, repeat)
        pairs[name] = pair["randvib"]
        t[name] = pair[name]
    t["randvib"] = pairs["numpy_modal"]
    t["randvib_with_checks"] = best_interleaved({"randvib": ours,
                                                 "checks": lambda: ours(True)},
                                                max(repeat // 2, 1))["checks"]
    stages = best_interleaved({"core": core, "analyze": analysis_only, "pipeline": ours,
                               "numpy_modal": contenders["numpy_modal"]}, repeat)
    # the floor: the two GEMMs at this CPU's GEMM rate, plus evaluating the coherence
    # function on the grid (the one special-function evaluation the road needs)
    L = common.road_factor(car, f)
    rate = gemm_rate()
    flops = floor_flops(car.n_dof, len(car.wheels), L.shape[1], len(common.RIDE_OUTPUTS), nf)
    dy = float(np.ptp([w[2] for w in car.wheel_positions]))
    t_coh = best(lambda: coh(f / common.SPEED, dy, road), repeat)
    floor = flops / rate + t_coh
    return {"nf": nf, "seconds": t, "agreement_rtol": agreement,
            "gemm_rate_gflops": rate / 1e9, "floor_mflop": flops / 1e6,
            "floor_coherence_s": t_coh, "floor_s": floor,
            "randvib_in_pair": pairs, "stages_s": stages,
            "frf_core_vs_numpy_modal": stages["numpy_modal"] / stages["core"],
            "frf_vs_numpy_modal": t["numpy_modal"] / pairs["numpy_modal"],
            "frf_vs_batched_solve": t["batched_solve"] / pairs["batched_solve"],
            "frf_vs_control": t["control"] / pairs["control"],
            "frf_floor_ratio": t["randvib"] / floor}
