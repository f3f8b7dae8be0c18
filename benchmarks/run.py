"""randvib benchmarks: ratios against the strongest baselines, measured side by side.

    python benchmarks/run.py                  # full run
    python benchmarks/run.py --quick          # smaller problems
    python benchmarks/run.py --json           # ... and a last line with one JSON object
    python benchmarks/run.py --loaded         # with the other core kept busy by our process
    python benchmarks/run.py --json --out X   # also write the JSON to file X (for the README)

Every figure is the best of several repeats, the contenders of a ratio timed in turn
(round-robin, so that a burst of load hits all alike); every baseline is first checked
equal to randvib to rtol 1e-9 (``baselines/``). The BLAS is limited to one thread for the whole run
(set before numpy loads) unless ``--blas-threads`` says otherwise, and glibc's allocator is
pinned (no adaptive mmap threshold: see ``_pin_malloc``). Targets (issue 17):
frf_vs_numpy_modal >= 2, frf_floor_ratio <= 2, sweep_vs_numpy_batched >= 3,
newmark_vs_numba >= 1.5, import_ratio <= 1.5, report_s < 5.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
import warnings

TARGETS = {"frf_vs_numpy_modal": (">=", 2.0), "frf_floor_ratio": ("<=", 2.0),
           "sweep_vs_numpy_batched": (">=", 3.0), "newmark_vs_numba": (">=", 1.5),
           "import_ratio": ("<=", 1.5), "report_s": ("<", 5.0)}


def _parse(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="smaller problems")
    ap.add_argument("--json", action="store_true", help="end with one JSON line")
    ap.add_argument("--loaded", action="store_true",
                    help="keep the other core busy with a process of our own")
    ap.add_argument("--blas-threads", default="1",
                    help="OPENBLAS/OMP/MKL thread count for the run (default 1)")
    ap.add_argument("--out", help="write the JSON object to this file too")
    return ap.parse_args(argv)


def _measure(q: bool) -> dict:
    import bench_frf
    import bench_misc
    import bench_newmark
    import bench_startup
    import bench_sweep

    r = {"frf": bench_frf.run(4096, 60 if q else 100),
         "sweep": bench_sweep.run(6 if q else 10, 3),
         "newmark": bench_newmark.run(200_000 if q else 1_000_000, 20_000 if q else 50_000,
                                      9 if q else 7),
         "startup": bench_startup.import_times(5 if q else 9),
         "report_s": bench_startup.report_time(1 if q else 3)}
    if not q:
        r["crossing"] = bench_misc.crossing_bench()
        r["pavement"] = bench_misc.pavement_bench(1024, 128)
        r["layered"] = bench_misc.layered_bench(128)
        r["scaling"] = bench_misc.scaling_bench(False)
    return r


def _flat(r: dict, loaded: bool, load: dict, blas: dict, quick: bool) -> dict:
    f, s, n, st = r["frf"], r["sweep"], r["newmark"], r["startup"]
    flat = {
        "frf_vs_numpy_modal": f["frf_vs_numpy_modal"],
        "frf_vs_batched_solve": f["frf_vs_batched_solve"],
        "frf_vs_control": f["frf_vs_control"],
        "frf_floor_ratio": f["frf_floor_ratio"],
        "frf_ms": 1e3 * f["seconds"]["randvib"],
        "frf_floor_ms": 1e3 * f["floor_s"],
        "frf_core_vs_numpy_modal": f["frf_core_vs_numpy_modal"],
        "frf_core_ms": 1e3 * f["stages_s"]["core"],
        "frf_analyze_ms": 1e3 * f["stages_s"]["analyze"],
        "frf_pipeline_ms": 1e3 * f["stages_s"]["pipeline"],
        "floor_mflop": f["floor_mflop"],
        "gemm_gflops": f["gemm_rate_gflops"],
        "sweep_designs_per_s": s["sweep_designs_per_s"],
        "sweep_vs_numpy_batched": s["sweep_vs_numpy_batched"],
        "sweep_designs": s["designs"],
        "newmark_vs_numba": n["newmark_vs_numba"],
        "newmark_vs_numba_no_accelerations": n["newmark_vs_numba_no_accelerations"],
        "newmark_vs_numba_numpy_only": n["newmark_vs_numba_numpy_only"],
        "newmark_compiled_kernel": n["compiled_kernel"],
        "newmark_vs_dlsim": n["newmark_vs_dlsim"],
        "newmark_steps": n["steps"],
        "import_ratio": st["import_ratio"],
        "import_analyze_ratio": st["import_analyze_ratio"],
        "report_s": r["report_s"]["wall"],
        "report_cpu_s": r["report_s"]["cpu"],
        "sweep_bytes_per_design": s["sweep_bytes_per_design"],
        "loaded": loaded,
        "load_average": load,
        "blas": blas,
        "slycot": _has("slycot"),
        "quick": quick,
    }
    if "pavement" in r:
        flat.update({k: r["pavement"][k] for k in ("beam_followup_s", "beam_exponent_vs_nf",
                                                   "plate_followup_s")})
        flat.update({k: r["layered"][k] for k in ("layered_s", "layered_exponent_vs_nf")})
        flat["scaling"] = {k: v["exponent"] for k, v in r["scaling"].items()}
        flat["crossing_vs_loop"] = r["crossing"]["crossing_vs_loop"]
    return flat


def _has(module: str) -> bool:
    import importlib.util

    return importlib.util.find_spec(module) is not None


def _print(flat: dict, total: float) -> None:
    print(f"randvib benchmarks ({'quick' if flat['quick'] else 'full'}, "
          f"{'loaded' if flat['loaded'] else 'idle'}), {total:.0f} s; load average "
          f"{flat['load_average']}")
    for key, value in flat.items():
        if isinstance(value, bool | dict | list | str) or key == "quick":
            continue
        mark = ""
        if key in TARGETS:
            op, tgt = TARGETS[key]
            ok = {"<=": value <= tgt, ">=": value >= tgt, "<": value < tgt}[op]
            mark = f"{op} {tgt:g} " + ("ok" if ok else "MISSED")
        print(f"  {key:<36s}{value:14.4g}  {mark}")


def _pin_malloc() -> str:
    """Fix glibc's allocator so that every contender meets the same one: arrays below
    32 MiB from the heap (not fresh pages from ``mmap``), the heap never trimmed.

    By default glibc raises its mmap threshold after freeing a large block, so the same
    baseline took 3.3 or 4.7 ms depending on what ran before it (the numpy modal script's
    temporaries page-faulting afresh at every call, or not). Pinned, each contender runs at
    its best, reproducibly. Returns what was done (recorded in the JSON)."""
    import ctypes
    import ctypes.util

    name = ctypes.util.find_library("c")
    try:
        libc = ctypes.CDLL(name or "libc.so.6")
        mallopt = libc.mallopt
    except (OSError, AttributeError):
        return "default (no glibc mallopt)"
    m_trim_threshold, m_mmap_threshold = -1, -3
    ok = mallopt(m_mmap_threshold, 32 * 2 ** 20) == 1 and mallopt(m_trim_threshold,
                                                                    2 ** 30) == 1
    return "glibc: mmap threshold 32 MiB, no trim" if ok else "default (mallopt refused)"


def main(argv=None) -> dict:
    args = _parse(argv)
    malloc = _pin_malloc()
    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ[var] = str(args.blas_threads)
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from timing import BusyCore, blas_config, load_average

    warnings.simplefilter("ignore")
    t0 = time.perf_counter()
    load = {"before": load_average()}
    if args.loaded:
        with BusyCore():
            load["start"] = load_average()
            results = _measure(args.quick)
            load["end"] = load_average()
    else:
        results = _measure(args.quick)
        load["end"] = load_average()
    flat = _flat(results, args.loaded, load, blas_config(), args.quick)
    flat["malloc"] = malloc
    _print(flat, time.perf_counter() - t0)
    if args.out:
        with open(args.out, "w") as fh:
            json.dump({"summary": flat, "details": results}, fh, indent=1, default=str)
    if args.json:
        print(json.dumps(flat, default=str))
    return flat


if __name__ == "__main__":
    main()
