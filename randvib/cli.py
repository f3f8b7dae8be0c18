"""Command line: ``randvib report``, ``randvib sweep``, ``randvib models``, ``--version``.

Exit codes: 0 success, 2 invalid input (bad spec, bad option); the error is one line on
stderr and no output is written.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from . import __version__
from .specs import DEFAULT_SPEC, SpecError, load_spec, parse_spec
from .vehicle.library import MODELS

__all__ = ["main"]


def _spec(path):
    return parse_spec(DEFAULT_SPEC, source="<default>") if path is None else load_spec(path)


def _summary(report) -> str:
    lines = [f"{report.spec.title}", f"{'road':<10s}{'km/h':>6s}{'a_body':>9s}{'a_w':>9s}  "
             f"{'comfort':<24s}{'max DLC':>9s}"]
    for c in report.cases:
        ri = c["indices"]
        lines.append(f"{c['road']:<10s}{3.6 * c['speed']:6.0f}{ri.body_accel_rms:9.3f}"
                     f"{ri.weighted_accel_rms:9.3f}  {ri.comfort:<24s}{max(ri.dlc.values()):9.4f}")
    return "\n".join(lines)


def _cmd_report(args) -> int:
    from .report import build_report, write_report

    spec = _spec(args.spec)
    report = build_report(spec)
    out = write_report(spec, args.output, report=report)
    print(_summary(report))
    if report.warnings:
        print(f"\n{len(report.warnings)} warning(s), listed in the report.")
    print(f"\nReport written to {out / 'report.html'} (results.json, ride_indices.csv, "
          "modes.csv)")
    return 0


def _cmd_sweep(args) -> int:
    from ._atomic import atomic_directory
    from .sweep import sweep

    spec = load_spec(args.spec)
    if spec.sweep is None:
        raise SpecError(f"{spec.source}: sweep: missing [sweep] table")
    sw = spec.sweep
    label, road = spec.roads[sw["road"]]
    executor = None
    if args.workers > 1:
        from concurrent.futures import ProcessPoolExecutor

        executor = ProcessPoolExecutor(args.workers)
    try:
        res = sweep(spec.vehicle_model, sw["parameters"], road, sw["speed"],
                    indices=sw["indices"], base=spec.vehicle_parameters,
                    coherence=spec.coherence, f=spec.f, executor=executor)
    finally:
        if executor is not None:
            executor.shutdown()
    out = Path(args.output).resolve()
    with atomic_directory(out, "sweep.json") as tmp:
        res.to_csv(tmp / "sweep.csv")
        res.to_json(tmp / "sweep.json")
        if len(res.parameters) <= 2:
            import matplotlib

            matplotlib.use("Agg", force=False)
            import matplotlib.pyplot as plt

            for index in res.indices:
                fig, ax = plt.subplots()
                res.plot(index, ax=ax)
                fig.savefig(tmp / f"{index.replace('.', '_')}.png", dpi=90)
                plt.close(fig)
    kmh = [3.6 * v for v in np.atleast_1d(sw["speed"])]
    at = f"{kmh[0]:.0f} km/h" if len(kmh) == 1 else f"{len(kmh)} speeds {min(kmh):.0f}–" \
        f"{max(kmh):.0f} km/h"
    print(f"{len(res.rows)} designs on {label} at {at} -> {out}")
    best = {i: min(res.rows, key=lambda r, i=i: r[i]) for i in res.indices}
    for i, r in best.items():
        params = ", ".join(f"{p}={r[p]:.6g}" for p in res.parameters)
        print(f"  lowest {i}: {r[i]:.5g} at {params}")
    return 0


def _cmd_models(args) -> int:
    for name, factory in MODELS.items():
        v = factory()
        freqs = ", ".join(f"{x:.2f}" for x in np.round(v.modes().frequency_hz, 2))
        print(f"{name}: {v.description}")
        print(f"  wheels: {' '.join(v.wheel_names)};  modes [Hz]: {freqs}")
        print(f"  outputs: {', '.join(v.outputs.labels)}")
        params = ", ".join(f"{k}={val:.6g}" if isinstance(val, float) else f"{k}={val}"
                           for k, val in v.parameters.items())
        print(f"  parameters: {params}\n")
    return 0


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``randvib`` command."""
    parser = argparse.ArgumentParser(
        prog="randvib",
        description="Frequency-domain random-vibration analysis of vehicles on rough roads.")
    parser.add_argument("--version", action="version", version=f"randvib {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    rep = sub.add_parser(
        "report", help="ride-comfort report (HTML + JSON + CSV)",
        description="Ride-comfort report of a spec, or with no SPEC of the built-in default: "
                    "the 7-DOF full vehicle on ISO 8608 classes B, C, D at 36–108 km/h.")
    rep.add_argument("spec", nargs="?", help="TOML spec (default: the built-in example)")
    rep.add_argument("-o", "--output", default="randvib-report",
                     help="output directory (default: randvib-report)")
    rep.set_defaults(func=_cmd_report)
    sw = sub.add_parser("sweep", help="trade study over a parameter grid",
                        description="Evaluate the [sweep] grid of a spec; writes sweep.csv, "
                                    "sweep.json and plots.")
    sw.add_argument("spec", help="TOML spec with a [sweep] table")
    sw.add_argument("-o", "--output", default="randvib-sweep", help="output directory")
    sw.add_argument("-j", "--workers", type=int, default=1,
                    help="worker processes (default 1: serial)")
    sw.set_defaults(func=_cmd_sweep)
    mod = sub.add_parser("models", help="list the built-in vehicle models",
                         description="List the built-in models, their outputs and defaults.")
    mod.set_defaults(func=_cmd_models)
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except (SpecError, FileExistsError) as exc:
        print(f"randvib: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
