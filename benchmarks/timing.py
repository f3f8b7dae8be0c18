"""Timing on a shared machine: best of N, the load average, the BLAS configuration, this
CPU's GEMM rate, and a busy-core load of our own (``--loaded``)."""

from __future__ import annotations

import multiprocessing as mp
import os
import time

import numpy as np


def best(fn, repeat: int) -> float:
    """The smallest wall time [s] of ``repeat`` calls (the machine's noise only adds)."""
    times = []
    for _ in range(max(1, repeat)):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def best_interleaved(fns: dict, repeat: int) -> dict:
    """The smallest wall time [s] of each of ``fns`` (name -> callable) over ``repeat``
    rounds, one call of each per round: a burst of load on a shared machine then hits
    every contender alike, and a ratio of minima compares like with like."""
    times = {k: float("inf") for k in fns}
    for _ in range(max(1, repeat)):
        for k, fn in fns.items():
            t = time.perf_counter()
            fn()
            times[k] = min(times[k], time.perf_counter() - t)
    return times


def load_average() -> list[float]:
    """The 1, 5 and 15 minute load averages (empty where the OS has none)."""
    try:
        return [round(x, 2) for x in os.getloadavg()]
    except OSError:
        return []


def blas_config() -> dict:
    """The BLAS libraries numpy and scipy use and their thread counts (threadpoolctl)."""
    from threadpoolctl import threadpool_info

    libs = [{k: d.get(k) for k in ("internal_api", "version", "num_threads", "architecture")}
            for d in threadpool_info() if d.get("user_api") == "blas"]
    env = {k: os.environ[k] for k in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS",
                                      "MKL_NUM_THREADS") if k in os.environ}
    return {"libraries": libs, "env": env, "cpus": os.cpu_count()}


def gemm_rate(repeat: int = 7) -> float:
    """This CPU's double-precision GEMM rate [flop/s] on one thread: 2 k³ flops of a square
    product (k = 768), best of ``repeat``."""
    from threadpoolctl import threadpool_limits

    k = 768
    rng = np.random.default_rng(0)
    a, b = rng.random((k, k)), rng.random((k, k))
    out = np.empty((k, k))
    with threadpool_limits(1, user_api="blas"):
        np.matmul(a, b, out=out)
        return 2.0 * k ** 3 / best(lambda: np.matmul(a, b, out=out), repeat)


def _spin(stop) -> None:
    x = np.random.default_rng(1).random((256, 256))
    while not stop.is_set():
        for _ in range(20):
            x = np.tanh(x @ x * 1e-3)   # numerical work on one core (BLAS limited to 1)


class BusyCore:
    """A process of our own that keeps one core busy (numpy work, one BLAS thread) for the
    duration of a ``with`` block."""

    def __enter__(self) -> BusyCore:
        os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
        ctx = mp.get_context("spawn")
        self.stop = ctx.Event()
        self.proc = ctx.Process(target=_spin, args=(self.stop,), daemon=True)
        self.proc.start()
        time.sleep(1.0)                 # let it start and get scheduled
        return self

    def __exit__(self, *exc) -> None:
        self.stop.set()
        self.proc.join(5.0)
        if self.proc.is_alive():
            self.proc.terminate()
            self.proc.join(5.0)
