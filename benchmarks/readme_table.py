"""Write the README's "Performance" section from benchmark JSON files.

    python benchmarks/run.py --quick --out /tmp/idle.json
    python benchmarks/run.py --quick --loaded --out /tmp/loaded.json
    python benchmarks/readme_table.py /tmp/idle.json [/tmp/loaded.json] [--readme README.md]

The section between ``## Performance`` and the next ``## `` heading is replaced; every ratio
names its baseline, and the load average and BLAS threads of each run are stated. Several
files of one mode (idle or loaded) give the median of each figure over those runs (on a
busy machine one run's ratios move by tens of percent).
"""

from __future__ import annotations

import argparse
import json
import statistics
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

#: (key, what is measured, baseline, target, format)
ROWS = [
    ("frf_vs_numpy_modal", "FRF pipeline: 7-DOF car, 4096 f, 12 outputs, ride indices",
     "numpy modal script (complex pole–residue, all f at once)", ">= 2", "{:.2f}x"),
    ("frf_vs_batched_solve", "the same", "one batched `np.linalg.solve` on the (nf, n, n) stack",
     "", "{:.2f}x"),
    ("frf_vs_control", "the same", "python-control, one MIMO `frequency_response`", "",
     "{:.1f}x"),
    ("frf_core_vs_numpy_modal", "the same, randvib's core only: real modal form, evaluation, "
     "PSDs and variances as the script computes them (no validation, divergence check, "
     "`Spectrum` or ride indices)", "the same numpy modal script", "", "{:.2f}x"),
    ("frf_floor_ratio", "the same, time / floor",
     "floor: the real modal form's 2 GEMMs at this CPU's GEMM rate + the coherence "
     "evaluation", "<= 2", "{:.1f}"),
    ("sweep_designs_per_s", "sweep: full car, 4 parameters, 1024 f, 7 indices", "", "",
     "{:,.0f}/s"),
    ("sweep_vs_numpy_batched", "the same", "batched numpy modal over designs x frequencies",
     ">= 3", "{:.2f}x"),
    ("sweep_bytes_per_design", "memory kept per design by a sweep result", "", "<= 100",
     "{:,.0f} B"),
    ("newmark_vs_numba", "Newmark-β, 7-DOF car, u, v and a, `method=\"compiled\"` "
     "(Numba, the `fast` extra; its ~1 s start-up once per process not timed, as for the "
     "baseline)", "Numba-compiled textbook Newmark (Chopra Table 5.4.2)", ">= 1.5",
     "{:.2f}x"),
    ("newmark_vs_numba_no_accelerations", "the same, u and v only", "the same Numba loop "
     "(which computes a anyway)", "", "{:.2f}x"),
    ("newmark_vs_numba_numpy_only", "the same, u, v and a, by default (numpy only)",
     "the same Numba loop", "", "{:.2f}x"),
    ("newmark_vs_dlsim", "the same, u, v and a", "`scipy.signal.dlsim`, recurrence "
     "precomputed", "", "{:.1f}x"),
    ("import_ratio", "`import randvib`, fresh interpreter", "`import numpy, scipy.linalg, "
     "scipy.special`", "<= 1.5", "{:.2f}"),
    ("import_analyze_ratio", "`import randvib; randvib.analyze`", "the same", "", "{:.2f}"),
    ("report_s", "`randvib report` on the default spec (whole process), wall time", "",
     "< 5 s", "{:.1f} s"),
    ("report_cpu_s", "the same, CPU time (user + system)", "", "", "{:.1f} s"),
]


HOW = [
    "How the fast paths get there, each tested against its reference path to rtol 1e-9:",
    "",
    "* **Real modal form** (`randvib/vehicle/realmodal.py`): eigenvectors paired into real "
    "2x2 blocks, so the response to the low-rank road factor `G_in = L L^H` is two "
    "real-times-complex GEMMs over all frequencies, without forming H.",
    "* **Batched sweeps** (`randvib/batched.py`): parameters entering the matrices affinely "
    "are evaluated in chunks of designs along a leading axis; the response products run "
    "design after design in one cache-resident work array of one design, for the outputs "
    "that are not infinite for every design of the chunk (an index's variance infinite in "
    "theory is `inf` whatever its grid sum).",
    "* **Divergence check** (`randvib/divergence.py`): which variances are infinite is read "
    "off the modal form's FRF on 20 far frequencies (5 at each end of a decade below and "
    "of one above the dynamics: the points the slope is read from; 30 on one profile or "
    "on fully correlated or independent tracks, whose low end is read again three decades "
    "further down), as one real product "
    "over the basis `s^i / det_k(s)`, on far grids snapped to quarter decades so that a "
    "sweep's designs share their cached excitations (against the main evaluator: rtol 1e-9 "
    "above the dynamics, 1e-6 below them, where the modal residues cancel in every form).",
    "* **Newmark** (`randvib/timedomain/scan.py`): a modal scan. In modal coordinates the "
    "recurrence is one complex first-order recurrence per mode; the loads go in as one "
    "real GEMM per chunk of 2,048 steps and `u`, `v`, `a` come out as one each, into "
    "arrays of their own (each below glibc's 32 MiB mmap threshold up to 599,000 steps of "
    "the 7-DOF car, so that a freed record's heap pages are reused). With "
    "`method=\"compiled\"` (Numba, `pip install \"randvib[fast]\"`, "
    "`randvib/timedomain/compiled.py`; opt-in: Numba's start-up costs ~1 s once per "
    "process) the recurrence is one compiled loop that also sums the load pairs "
    "`p_i + p_(i+1)` and copies the loads beside the modal states for the accelerations' "
    "product; by default blocks of up to 256 steps "
    "are scaled cumulative sums and the block starts a small Toeplitz product per chunk. "
    "Taken when the eigenvalues allow it (growth over a block <= 1e4, |lambda| <= 1, eigenvectors "
    "conditioned below 1e5); otherwise blocks of 8 steps as GEMMs (`blocked.py`, exact for "
    "defective modes), real modal sections (`sections.py`) or the loop. "
    "`accelerations=False` skips the accelerations.",
    "* **BLAS threads**: small-matrix hot paths run with one BLAS thread (threadpoolctl); "
    "`rv.set_hot_path_threads(None)` or `RANDVIB_HOT_PATH_THREADS=none` leaves the BLAS "
    "alone.",
    "* **Start-up**: `randvib` and `randvib.road` import lazily (PEP 562), so an analysis "
    "never imports `scipy.signal`, `scipy.stats` or `scipy.integrate`, and neither does "
    "`randvib report` (they are imported where a profile is filtered or a quadrature runs).",
    "* **Excitation**: the road excitation is cached by the values of (road, grid, speed, "
    "wheels, coherence); the isotropic coherence integral by the road's shape (ISO 8608 "
    "classes share it, and mirrored track pairs are one: the default report computes 20 "
    "integrals, not 90). A power law without `n_max` (any `w`, with or without `n_min`) "
    "takes the closed form `2^(1-nu)/Gamma(nu) x^nu K_nu(x)`, `nu = w/2`, not the "
    "integral, whose nodes grow with the grid's top (a 2000-point grid to 1 kHz at 20 m/s "
    "on a road with `n_min`: 3 s before, 0.5 ms now).",
    "* **Timing**: each FRF ratio is its own round-robin pair (randvib and one baseline in "
    "turn), and glibc's allocator is pinned for the whole run (arrays below 32 MiB from "
    "the heap, never trimmed): with its adaptive default the numpy modal script took 3.3 "
    "or 4.7 ms depending on what ran before it (fresh pages for its temporaries at every "
    "call, or not), which had moved this ratio between 0.8 and 1.5.",
    "",
    "Why the missed targets are missed, and how close the others are (measured on this "
    "project's 2-core machine kind, GEMM rate 47–71 GFLOP/s between runs):",
    "",
    "* **FRF vs the numpy script, and the floor** (both missed). The stages, timed in one "
    "round with the script (7-DOF car, 4096 f, one BLAS thread): randvib's core, the "
    "script's job done with randvib's algebra, takes 2.0–2.2 ms, 1.70–1.79x the script. It "
    "is the cached road factor (0.08 ms: the cache key hashes the grid), the real modal "
    "form (0.19 ms, of which the 14x14 eigen-decomposition 0.04), the stack "
    "`[L; sL; s²L]` (0.11), the evaluator (0.80: its two products 0.22 and 0.30 ms, the "
    "complex reciprocals 0.09, the scaling of the numerators 0.10, the rest Python) and "
    "the PSDs (0.17). `rv.analyze` adds 0.3–0.4 ms to that without computing the PSDs (the "
    "`Spectrum` computes them when asked): the validation, the divergence check (0.29 ms: "
    "which variances are infinite in theory, read off the FRF on 20–30 far frequencies, "
    "which the script does not know) and the `Spectrum`. The ride indices add 0.6–0.8 ms: the "
    "PSDs, statics, body modes (0.07) and the indices' formulas. 2x the script would be "
    "1.6–1.8 ms for all of it, less than the core alone takes. The floor counts the two "
    "products at the GEMM rate of a 768³ product (47–71 GFLOP/s); with inner dimensions "
    "12 and 22 they run at 25–30 GFLOP/s in OpenBLAS, so within 2x of the floor "
    "(0.75 ms) is less than the evaluator alone. Measured and rejected: chunks of "
    "256–4096 frequencies to keep the evaluator's work array in L2 (0.72–0.80 ms, no "
    "gain), faster sums for the PSDs (the squares of a 1.5 MB factor take 0.14–0.22 ms "
    "in every numpy form tried). Meeting either target needs one compiled kernel for the "
    "whole pipeline, not faster numpy calls.",
    "* **Newmark vs Numba** (met by the medians, at the edge under load: quick runs "
    "1.53–1.59x idle and 1.45–1.62x loaded for the table, 1.62–1.66x and 1.59–1.63x on a "
    "quieter host the same day; 1.40x for the code before the outputs were split, back to "
    "back on one host): the textbook loop does "
    "~200 multiply-adds per step in compiled scalar code "
    "(~107 ns per step at 2e5 steps). randvib's compiled path takes 66–78 ns per step: "
    "the loads in as one product per chunk, the compiled recursion (which also adds the "
    "load pairs and copies the loads beside the modal states), `u`, `v` and `a` out by "
    "one product each, and ~1–2 ms of checks and set-up per call (eigen-decomposition, "
    "plan, the chunk-wise NaN check) with the caches cold. The record is memory-bound: "
    "34 MB of outputs written per call, as by the baseline. Before the split the one "
    "(nt, 21) output array (33.6 MB) lay just above glibc's largest heap threshold "
    "(32 MiB, where the benchmark pins it) and came as fresh pages at every call (measured "
    "17.5–18.2 ms at 199,000 steps, 22.3–23.5 ms at 200,000); three arrays of 11 MB are "
    "reused from the heap. Numpy only, the blocked scan's scalings and cumulative sums "
    "take the recursion's place (0.95–1.05x).",
    "* **Sweep vs batched numpy** (met: quick runs 3.40–3.56x idle and 3.40–3.66x loaded; "
    "3.13x for the code before the outputs infinite for every design were left out, back "
    "to back on one host): with the allocator pinned the baseline no longer "
    "page-faults on its temporaries. randvib's 0.27–0.33 ms per design are mostly the "
    "response products, then the divergence check (20 far frequencies per design, which "
    "the baseline does not make) and the eigen-decompositions; the outputs infinite for "
    "every design of a chunk (here the four tire forces: tire damping on a road without "
    "band limits) are not evaluated, which the baseline, not knowing them infinite, "
    "integrates over the grid.",
]


def _threads(summary: dict) -> str:
    libs = summary.get("blas", {}).get("libraries", [])
    if not libs:
        return "unknown"
    apis = sorted({str(d.get("internal_api")) for d in libs})
    threads = sorted({int(d.get("num_threads") or 0) for d in libs})
    return (f"{len(libs)} {'/'.join(apis)} librar{'y' if len(libs) == 1 else 'ies'} at "
            f"{'/'.join(map(str, threads))} thread(s)")


def _describe(name: str, s: dict) -> str:
    load = s.get("load_average", {})
    runs = s.get("runs", 1)
    kind = f"{'quick' if s.get('quick') else 'full'} run"
    if runs > 1:
        kind = f"median of {runs} {kind}s"
    return (f"*{name}*: {kind} on the shared 2-core "
            f"machine{' with our own busy process on the other core' if s.get('loaded') else ''}"
            f", load average (1 min) "
            f"{load.get('before', ['?'])[0]} before and {load.get('end', ['?'])[0]} after, "
            f"BLAS {_threads(s)}, slycot {'installed' if s.get('slycot') else 'absent'}, "
            f"malloc {s.get('malloc', 'default')}, "
            f"GEMM rate {s.get('gemm_gflops', float('nan')):.0f} GFLOP/s, floor "
            f"{s.get('floor_mflop', float('nan')):.1f} MFLOP = "
            f"{s.get('frf_floor_ms', float('nan')):.2f} ms, randvib "
            f"{s.get('frf_ms', float('nan')):.2f} ms (in a round of its stages: core "
            f"{s.get('frf_core_ms', float('nan')):.2f}, `analyze` "
            f"{s.get('frf_analyze_ms', float('nan')):.2f}, with ride indices "
            f"{s.get('frf_pipeline_ms', float('nan')):.2f} ms)")


def section(runs: dict[str, dict]) -> str:
    """The Markdown of the section for ``{"idle": summary, "loaded": summary}``."""
    names = list(runs)
    head = "| measure | baseline | " + " | ".join(names) + " | target |"
    lines = ["## Performance", "",
             "Generated by `benchmarks/readme_table.py` from the JSON of "
             "`python benchmarks/run.py --out FILE` (add `--loaded` to keep the other core "
             "busy with a process of the benchmark's own). Ratios are baseline time / randvib "
             "time, taken side by side in one run, best of several repeats; every baseline "
             "is checked equal to randvib to rtol 1e-9 before it is timed.", "",
             head, "| --- | --- | " + " | ".join("---" for _ in names) + " | --- |"]
    for key, what, base, target, fmt in ROWS:
        cells = []
        for n in names:
            v = runs[n].get(key)
            cells.append("–" if v is None else fmt.format(v))
        lines.append(f"| {what} | {base} | " + " | ".join(cells) + f" | {target} |")
    lines.append("")
    lines += [f"- {_describe(n, runs[n])}." for n in names]
    lines += ["", "Where a target is missed the table says so: the baselines are not weakened "
              "to meet it. With a load average above the core count (other processes "
              "running), ratios of compiled loops against BLAS-bound code move by tens of "
              "percent between runs even timed round-robin; rerun on a quiet machine before "
              "reading a ratio to two digits.", "", *HOW, ""]
    return "\n".join(lines) + "\n"


def replace_section(readme: str, text: str) -> str:
    start = readme.index("## Performance")
    end = readme.index("\n## ", start + 1) + 1
    return readme[:start] + text + readme[end:]


def median_summary(summaries: list[dict]) -> dict:
    """One summary from several runs of one mode: the median of every number (and of each
    entry of the load averages), the rest from the first run; ``runs`` counts them."""
    if len(summaries) == 1:
        return summaries[0]
    out = dict(summaries[0], runs=len(summaries))
    for key, value in summaries[0].items():
        if isinstance(value, bool):
            continue
        if isinstance(value, int | float):
            out[key] = statistics.median(s[key] for s in summaries)
        elif key == "load_average":
            out[key] = {k: [round(statistics.median(s[key][k][i] for s in summaries), 2)
                            for i in range(len(v))] for k, v in value.items()}
    return out


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("json", nargs="+", help="JSON files of benchmarks/run.py --out")
    ap.add_argument("--readme", default=str(ROOT / "README.md"))
    args = ap.parse_args(argv)
    by_mode: dict[str, list[dict]] = {}
    for path in args.json:
        summary = json.loads(Path(path).read_text())["summary"]
        by_mode.setdefault("loaded" if summary.get("loaded") else "idle", []).append(summary)
    runs = {mode: median_summary(summaries) for mode, summaries in sorted(
        by_mode.items(), key=lambda kv: kv[0] != "idle")}
    readme = Path(args.readme)
    readme.write_text(replace_section(readme.read_text(), section(runs)))


if __name__ == "__main__":
    main()
