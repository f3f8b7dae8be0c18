"""Benchmark: one trade-study evaluation of the 7-DOF car with the road excitation cached.

    python benchmarks/bench_evaluator.py            # best of 200 evaluations, 1 BLAS thread
    python benchmarks/bench_evaluator.py --json     # ... and a last line with one JSON object

Issue 21's target: with the cached excitation one evaluation of the 7-DOF car (1000
frequencies, comfort + DLC + stroke indices) costs <= 3 ms. Reported with its reference —
``rv.analyze`` + ``rv.ride_indices`` of the same design — and the exact 4-parameter gradient,
with the load average (the machine is shared).
"""

from __future__ import annotations

import argparse
import json
import os
import time

import numpy as np

import randvib as rv


def best(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def run(repeat: int = 200) -> dict:
    from threadpoolctl import threadpool_limits

    road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    speed = 80.0 / 3.6
    f = np.geomspace(0.2, 80.0, 1000)       # covers the road band n_max v = 63 Hz
    indices = ["weighted_accel_rms", "max.dlc", "max.stroke_rms"]
    params = ["csf", "csr", "ksf", "ksr"]
    car = rv.vehicles.full_car()
    x0 = [car.parameters[p] for p in params]
    ev = rv.Evaluator("full_car", road, speed, indices, f, parameters=params)
    rng = np.random.default_rng(1)
    designs = [np.array(x0) * rng.uniform(0.8, 1.25, 4) for _ in range(repeat)]
    it = iter(designs * 3)
    with threadpool_limits(1):
        ev(dict(zip(params, x0, strict=True)))                         # warm the caches
        one = best(lambda: ev(dict(zip(params, next(it), strict=True))), repeat)
        ref = best(lambda: rv.ride_indices(rv.analyze(car, road, speed, f)), 20)
        grad = best(lambda: ev.gradient(x0), 10)
    return {"evaluation_ms": 1e3 * one, "analyze_plus_ride_indices_ms": 1e3 * ref,
            "gradient_4_parameters_ms": 1e3 * grad, "target_ms": 3.0,
            "meets_target": bool(one <= 3e-3), "load_average": os.getloadavg()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--repeat", type=int, default=200)
    args = parser.parse_args()
    r = run(args.repeat)
    print(f"one evaluation {r['evaluation_ms']:.2f} ms (target <= 3 ms), analyze + "
          f"ride_indices {r['analyze_plus_ride_indices_ms']:.2f} ms, 4-parameter gradient "
          f"{r['gradient_4_parameters_ms']:.1f} ms; load {r['load_average'][0]:.1f}")
    if args.json:
        print(json.dumps(r))


if __name__ == "__main__":
    main()
