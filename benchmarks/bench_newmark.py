"""Newmark-beta integration of the 7-DOF full car against a Numba-compiled textbook loop
and ``scipy.signal.dlsim`` with the recurrence precomputed.

randvib is timed with ``method="compiled"`` (the modal scan's recursion compiled by Numba,
the ``fast`` extra; its start-up, like the baseline's compilation, happens before the
timing) and by default (numpy only)."""

from __future__ import annotations

import numpy as np
from baselines import newmark as nb
from timing import best, best_interleaved

import randvib as rv
from randvib.timedomain import compiled

DT = 1e-3


def load(car, steps: int) -> np.ndarray:
    """Generalised forces [N] of a rough road under the 4 wheels (a random walk)."""
    rng = np.random.default_rng(0)
    xi = np.cumsum(rng.normal(size=(steps, 4)), axis=0) * 1e-5
    xid = np.gradient(xi, DT, axis=0)
    return xi @ car.Kf.T + xid @ car.Cf.T


def _agree(name, ours, theirs) -> float:
    err = max(float(np.abs(a - b).max() / np.abs(a).max()) for a, b in zip(ours, theirs,
                                                                           strict=True))
    if not err <= 1e-9:
        raise AssertionError(f"{name}: differs from randvib by {err:.3g} (rtol 1e-9)")
    return err


def _uva(res) -> tuple:
    return res.u, res.v, res.a


def run(steps: int, dlsim_steps: int, repeat: int) -> dict:
    car = rv.vehicles.full_car()
    M, C, K = car.M, car.C, car.K
    p = load(car, steps)
    method = "compiled" if compiled.available() else "auto"
    res = rv.timedomain.newmark(M, C, K, p, DT, method=method)   # (loads randvib's kernel)
    nb.numba_newmark(M, C, K, p[:16], DT)                  # compile outside the timing
    agreement = {"numba": _agree("numba", (res.u, res.v, res.a),
                                 nb.numba_newmark(M, C, K, p, DT)),
                 "numpy_only": _agree("numpy only", (res.u, res.v, res.a), _uva(
                     rv.timedomain.newmark(M, C, K, p, DT)))}
    system = nb.dlsim_system(M, C, K, DT)
    pd = p[:dlsim_steps]
    agreement["dlsim"] = _agree("dlsim", (res.u[:dlsim_steps], res.v[:dlsim_steps],
                                          res.a[:dlsim_steps]), nb.dlsim_newmark(system, M, pd))
    t = best_interleaved({
        "randvib": lambda: rv.timedomain.newmark(M, C, K, p, DT, method=method),
        "randvib_no_accelerations": lambda: rv.timedomain.newmark(
            M, C, K, p, DT, method=method, accelerations=False),
        "randvib_numpy_only": lambda: rv.timedomain.newmark(M, C, K, p, DT),
        "numba": lambda: nb.numba_newmark(M, C, K, p, DT)}, repeat)
    t["dlsim_extrapolated"] = best(lambda: nb.dlsim_newmark(system, M, pd), 1) * steps \
        / dlsim_steps
    return {"steps": steps, "dt": DT, "seconds": t, "agreement_rtol": agreement,
            "compiled_kernel": compiled.available(),
            "newmark_vs_numba": t["numba"] / t["randvib"],
            "newmark_vs_numba_numpy_only": t["numba"] / t["randvib_numpy_only"],
            "newmark_vs_numba_no_accelerations": t["numba"] / t["randvib_no_accelerations"],
            "newmark_vs_dlsim": t["dlsim_extrapolated"] / t["randvib"]}
