"""Command line: ``randvib report``, ``randvib models``, ``randvib --version``."""

from __future__ import annotations

import argparse
import sys
import warnings
from dataclasses import dataclass

import numpy as np

from . import __version__
from .analysis import analyze
from .ride import RideIndices
from .road import ISO8608, Isotropic
from .vehicle.library import MODELS

__all__ = ["TextReport", "default_report", "main"]

#: The built-in default example: the 7-DOF full vehicle on ISO 8608 classes B, C and D (class
#: means over ISO's fitting band 0.011–2.83 cycles/m, isotropic road) at 36–108 km/h.
DEFAULT_CLASSES = ("B", "C", "D")
DEFAULT_SPEEDS_KMH = (36.0, 54.0, 72.0, 90.0, 108.0)


@dataclass
class TextReport:
    """A ride-comfort report: its text and the ride indices behind every row."""

    text: str
    results: list[RideIndices]


def default_report(model: str = "full_car", classes=DEFAULT_CLASSES,
                   speeds_kmh=DEFAULT_SPEEDS_KMH) -> TextReport:
    """Text ride-comfort report of a library model on ISO road classes at several speeds."""
    vehicle = MODELS[model]()
    modes = vehicle.modes()
    lines = [f"randvib {__version__} — ride-comfort report", "",
             f"Vehicle: {vehicle.name} ({vehicle.description})",
             "Road: ISO 8608 class means, band 0.011–2.83 cycles/m, isotropic 2-D surface",
             "", "Modes:"]
    for row in modes.table():
        lines.append(f"  {row['mode']:2d}  {row['frequency_hz']:7.3f} Hz  "
                     f"zeta {row['damping_ratio']:.3f}  ({row['dominant']})")
    lines += ["", "Static wheel loads [kN]: " + ", ".join(
        f"{k} {v / 1e3:.2f}" for k, v in vehicle.static_loads.items()), ""]
    header = (f"{'class':>5s} {'km/h':>6s} {'a_body':>8s} {'a_w':>8s}  {'comfort':<24s}"
              f"{'stroke':>8s} {'DLC max':>8s} {'P(lift)':>9s}")
    lines += ["a_body: RMS body vertical acceleration [m/s²]; a_w: ISO 2631-1 Wk-weighted RMS "
              "at the seat [m/s²];", "stroke: largest suspension stroke RMS [mm]; DLC: "
              "dynamic load coefficient sigma_P/P0; P(lift): lift-off probability", "", header,
              "-" * len(header)]
    results = []
    for cls in classes:
        road = ISO8608(cls, n_min=0.011, n_max=2.83)
        for kmh in speeds_kmh:
            v = kmh / 3.6
            res = analyze(vehicle, road, v, coherence=Isotropic())
            ri = RideIndices.from_analysis(res)
            results.append(ri)
            stroke = 1e3 * max(ri.stroke_rms.values())
            worst = max(ri.dlc, key=ri.dlc.get)
            lines.append(f"{cls:>5s} {kmh:6.0f} {ri.body_accel_rms:8.3f} "
                         f"{ri.weighted_accel_rms:8.3f}  {ri.comfort:<24s}{stroke:8.2f} "
                         f"{ri.dlc[worst]:8.4f} {ri.liftoff_probability[worst]:9.2e}")
    return TextReport("\n".join(lines), results)


def _cmd_report(args) -> int:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        report = default_report(args.model)
    print(report.text)
    seen = sorted({str(w.message) for w in caught})
    if seen:
        print("\nWarnings:", *(f"  {m}" for m in seen), sep="\n")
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
    rep = sub.add_parser("report", help="ride-comfort report of the built-in default example",
                         description="Ride-comfort report: the 7-DOF full vehicle on ISO 8608 "
                                     "classes B, C, D at 36–108 km/h (text, to stdout).")
    rep.add_argument("--model", default="full_car", choices=sorted(MODELS),
                     help="library model to report on (default: full_car)")
    rep.set_defaults(func=_cmd_report)
    mod = sub.add_parser("models", help="list the built-in vehicle models",
                         description="List the built-in models, their outputs and defaults.")
    mod.set_defaults(func=_cmd_models)
    args = parser.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
