"""The benchmark problem shared by randvib and every baseline, and the equality check.

The 7-DOF full car (``rv.vehicles.full_car``) at 20 m/s over an ISO 8608 class C road (no band
limits: its isotropic coherence has a closed form), isotropic coherence between the two
tracks, the twelve ride outputs. The tire forces of this car (tire damping) have infinite
variances on an unbounded road: randvib says ``inf``, a baseline integrates the grid; they
are compared where randvib's value is finite. The road factor ``L`` (N wheels x
T tracks x nf, ``G_in = L L^H``) is computed by ``rv.road.excitation`` for every contender,
so that all of them pay the same road cost and differ only in the vehicle algebra.
"""

from __future__ import annotations

import numpy as np

import randvib as rv
from randvib.ride import weighting_squared

RIDE_OUTPUTS = ["body.accel", "body.pitch_accel", "body.roll_accel", "seat.accel",
                "stroke.FL", "stroke.FR", "stroke.RL", "stroke.RR",
                "tire.FL.force", "tire.FR.force", "tire.RL.force", "tire.RR.force"]
SEAT = RIDE_OUTPUTS.index("seat.accel")
SPEED = 20.0


def road():
    """ISO 8608 class C, unbounded."""
    return rv.road.ISO8608("C")


def coherence():
    return rv.road.Isotropic()


def grid(nf: int) -> np.ndarray:
    return np.geomspace(0.1, 100.0, nf)


def road_factor(car, f) -> np.ndarray:
    """``L`` (N, T, nf) complex: the road factor every contender starts from."""
    return rv.road.excitation(road(), f, SPEED, car.wheel_positions,
                              coherence=coherence()).factor


def output_maps(car, outputs=RIDE_OUTPUTS):
    """``Dq, Dv, Da, Ex, Ev`` rows of the named outputs (plain arrays)."""
    o = car.outputs
    idx = o.index(outputs)
    return tuple(np.asarray(m[idx]) for m in (o.Dq, o.Dv, o.Da, o.Ex, o.Ev))


def trapezoid_weights(f: np.ndarray) -> np.ndarray:
    half = np.diff(f) / 2.0
    w = np.zeros(f.size)
    w[1:] += half
    w[:-1] += half
    return w


def stats_from_psd(f: np.ndarray, psd: np.ndarray) -> np.ndarray:
    """``[variance of every output..., Wk-weighted seat variance]`` from PSDs (..., p, nf)."""
    w = trapezoid_weights(f)
    var = psd @ w
    weighted = (psd[..., SEAT, :] * weighting_squared("Wk", f)) @ w
    return np.concatenate([var, weighted[..., None]], axis=-1)


def randvib_stats(res) -> np.ndarray:
    """The same numbers from a randvib :class:`~randvib.analysis.Analysis`."""
    sp = res.spectrum
    var = sp.variances(RIDE_OUTPUTS, warn=False)
    weighted = float((weighting_squared("Wk", sp.f) * sp.psd("seat.accel")) @ sp.weights)
    return np.array([var[s] for s in RIDE_OUTPUTS] + [weighted])


def check_close(name: str, ours, theirs, rtol: float = 1e-9) -> float:
    """Raise unless ``theirs`` equals ``ours`` to ``rtol`` wherever randvib's value is
    finite; returns the largest relative difference (recorded in the JSON)."""
    ours, theirs = np.asarray(ours, dtype=float), np.asarray(theirs, dtype=float)
    finite = np.isfinite(ours)
    if not finite.any() or not np.all(np.isfinite(theirs)):
        raise AssertionError(f"{name}: nothing finite to compare")
    ours, theirs = ours[finite], theirs[finite]
    err = float(np.max(np.abs(theirs - ours) / np.maximum(np.abs(ours), 1e-300)))
    if not err <= rtol:
        raise AssertionError(f"{name}: differs from randvib by {err:.3g} (rtol {rtol:g})")
    return err
