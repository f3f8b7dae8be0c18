"""Command line: ``randvib report``, ``sweep``, ``comfort``, ``profile``, ``models``,
``--version``.

Exit codes: 0 success; 2 invalid input or an output folder randvib refuses to write (the
error is one line on stderr and nothing is written); 1 an internal error (a bug: one line on
stderr, ``RANDVIB_DEBUG=1`` shows the traceback); 130 interrupted.

Long commands print stage lines on stderr (``randvib: analysing 15 cases ...``) when stderr
is a terminal, or always with ``--progress``; ``-q`` silences them (and the sweep's tqdm
bar).
"""

from __future__ import annotations

import argparse
import contextlib
import os
import re
import sys
import warnings

import numpy as np

from ._atomic import OutputError, OutputFolder
from ._version import __version__
from .specs import DEFAULT_SPEC, SpecError, load_spec, parse_spec
from .vehicle.library import MODELS

__all__ = ["main"]

_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__)) + os.sep

#: Errors that mean "bad input" when randvib raises them: one line, exit code 2.
_INPUT_ERRORS = (SpecError, OutputError, ValueError, TypeError, KeyError, OSError, MemoryError)


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (exit 2)."""

    def error(self, message: str):
        _fail(f"{message} (see `{self.prog} --help`)")


def _fail(message: str, code: int = 2):
    text = " ".join(str(message).split())
    print(f"randvib: error: {text}", file=sys.stderr)
    sys.exit(code)


def _spec(path):
    return parse_spec(DEFAULT_SPEC, source="<default>") if path is None else load_spec(path)


def _progress(args):
    """The stage-line printer of a command (None when silenced or not on a terminal)."""
    if getattr(args, "quiet", False):
        return None
    if not (getattr(args, "progress", False) or sys.stderr.isatty()):
        return None

    def say(text: str) -> None:
        print(f"randvib: {text}", file=sys.stderr, flush=True)

    return say


def _summary(report) -> str:
    seat = report.cases[0].seat is not None
    value = "a_v" if seat else "a_w"
    lines = [f"{report.spec.title}",
             f"{'road':<12s}{'km/h':>6s}{'a_w':>8s}{value:>8s}  {'comfort (ISO 2631-1)':<24s}"
             f"{'max DLC':>8s}  validity"]
    for c in report.cases:
        ri, v = c.indices, c.validity
        lines.append(f"{c.road:<12s}{c.speed_kmh:6.0f}{ri.weighted_accel_rms:8.3f}"
                     f"{c.comfort_value:8.3f}  {c.comfort:<24s}{v.dlc or float('nan'):8.3f}  "
                     + ("ok" if v.valid else "OUTSIDE: " + "; ".join(v.flags)))
    flagged = len(report.flagged)
    lines.append(f"\n{flagged} of {len(report.cases)} cases outside the model's validity"
                 if flagged else f"\nall {len(report.cases)} cases within the model's validity")
    return "\n".join(lines)


def _cmd_report(args) -> int:
    from . import report as rep

    say = _progress(args)
    spec = _spec(args.spec)
    template = rep.load_template(args.template) if args.template else None
    with OutputFolder(args.output, kind="report", force=args.force,
                      expected=rep.REPORT_FILES) as folder:
        report = rep.build_report(spec, progress=say)
        if say is not None:
            say("writing the report")
        with folder.staging() as stage:
            rep.write_report_files(report, stage, template=template)
    print(_summary(report))
    if report.warnings:
        print(f"\n{len(report.warnings)} warning(s), listed in the report.")
    print(f"\nReport written to {folder.path / 'report.html'} (results.json, "
          "ride_indices.csv, modes.csv)")
    return 0


def _read_record(args):
    """The record of ``randvib comfort`` (a reader's complaint names the file argument)."""
    from .comfort import read_record

    try:
        return read_record(args.file, column=args.column, fs=args.fs)
    except ValueError as exc:
        if not _raised_in_randvib(exc):
            raise
        message = str(exc.args[0]) if exc.args else str(exc)
        if message.startswith(("column: ", "fs: ")):
            message = message.replace("with column=", "with --column")
            raise ValueError(f"--{message}") from None
        raise ValueError(f"FILE: {message}") from None


def _cmd_comfort(args) -> int:
    from .comfort import evaluate
    from .report import load_template
    from .report.comfort import COMFORT_FILES, write_comfort_files

    say = _progress(args) or (lambda text: None)
    if args.duration_h is not None and not 0 < args.duration_h <= 24:
        raise ValueError(f"--duration-h: a daily exposure in (0, 24] h, got {args.duration_h}")
    if args.fs is not None and not (np.isfinite(args.fs) and args.fs > 0):
        raise ValueError(f"--fs: must be a finite rate > 0 Hz, got {args.fs}")
    if args.template and args.output is None:
        raise ValueError("--template: only with -o (the HTML page goes into the folder)")
    with contextlib.ExitStack() as stack:
        folder = template = None
        if args.output is not None:
            template = load_template(args.template, default="comfort.html")
            folder = stack.enter_context(OutputFolder(args.output, kind="comfort",
                                                      force=args.force,
                                                      expected=COMFORT_FILES))
        say(f"reading {args.file}")
        record = _read_record(args)
        say(f"weighting {record.a.size} samples ({record.duration_s:.4g} s at "
            f"{record.fs:g} Hz) with {args.weighting}")
        result = evaluate(record, weighting=args.weighting, duration_h=args.duration_h)
        if folder is not None:
            say("writing the comfort report")
            with folder.staging() as stage:
                write_comfort_files(result, stage, template=template)
    if args.json:
        print(result.to_json())
        return 0
    print(result.summary())
    if folder is not None:
        print(f"\nComfort report written to {folder.path / 'comfort.html'} (comfort.json)")
    return 0


def _read_profile(args):
    """The profile of ``randvib profile`` (a reader's complaint names the file argument)."""
    from .road import read_erd, read_profile_csv

    kind = args.format or ("erd" if str(args.file).lower().endswith(".erd") else "csv")
    kw = {"units": args.units} if args.units else {}
    try:
        return read_erd(args.file, **kw) if kind == "erd" else read_profile_csv(args.file, **kw)
    except OSError as exc:
        raise ValueError(f"FILE: cannot read {args.file} ({exc.strerror or exc})") from None
    except ValueError as exc:
        if not _raised_in_randvib(exc):
            raise
        raise ValueError(f"FILE: {exc.args[0] if exc.args else exc}") from None


def _cmd_profile(args) -> int:
    from .report import load_template
    from .report.profile import PROFILE_FILES, write_profile_files
    from .road import analyse_profile

    say = _progress(args) or (lambda text: None)
    for name in ("segment", "threshold", "base_length"):
        value = getattr(args, name)
        if not (np.isfinite(value) and value > 0):
            raise ValueError(f"--{name.replace('_', '-')}: must be a finite number > 0, "
                             f"got {value}")
    if args.template and args.output is None:
        raise ValueError("--template: only with -o (the HTML page goes into the folder)")
    with contextlib.ExitStack() as stack:
        folder = template = None
        if args.output is not None:
            template = load_template(args.template, default="profile.html")
            folder = stack.enter_context(OutputFolder(args.output, kind="profile",
                                                      force=args.force,
                                                      expected=PROFILE_FILES))
        say(f"reading {args.file}")
        profile = _read_profile(args)
        say(f"analysing {profile.heights.shape[0]} track(s) of "
            f"{profile.x[-1] - profile.x[0]:.6g} m in {args.segment:g} m segments")
        res = analyse_profile(profile, args.segment, threshold=args.threshold,
                              base_length=args.base_length)
        if folder is not None:
            say("writing the profile report")
            with folder.staging() as stage:
                write_profile_files(res, stage, source=str(args.file), template=template)
    if args.json:
        import json

        print(json.dumps({"source": str(args.file), **res.to_dict()}, allow_nan=False))
        return 0
    print(_profile_summary(res, args.file))
    if folder is not None:
        print(f"\nProfile report written to {folder.path / 'profile.html'} (profile.json, "
              "iri_segments.csv)")
    return 0


def _profile_summary(res, source) -> str:
    names = list(res.tracks) + (["MRI", "HRI"] if res.mri is not None else [])
    series = list(res.iri) + ([res.mri, res.hri] if res.mri is not None else [])
    lines = [f"{source}: {res.profile.x[-1] - res.profile.x[0]:.6g} m, dx = "
             f"{res.profile.dx:.4g} m",
             f"{'from [m]':>10s}{'to [m]':>10s}" + "".join(f"{n:>12s}" for n in names)
             + f"{'RN':>7s}"]
    for j in range(len(series[0])):
        lines.append(f"{series[0].start[j]:10.6g}{series[0].end[j]:10.6g}"
                     + "".join(f"{s.iri[j]:12.3f}" for s in series)
                     + f"{res.ride_number.rn[j]:7.2f}")
    lines.append(f"{'whole':>20s}" + "".join(f"{s.overall:12.3f}" for s in series)
                 + "   (IRI in m/km)")
    for name, scan in zip(res.tracks, res.localized, strict=True):
        lines.append(f"{name}: {len(scan.exceedances)} stretch(es) above {scan.threshold:g} "
                     f"m/km over {scan.base_length:g} m ({scan.total_length:.4g} m)")
    for name, secs in zip(res.tracks, res.sections, strict=True):
        lines.append(f"{name}: ISO 8608 class " + ", ".join(
            f"{s.iso.road_class} ({s.start:.6g}-{s.end:.6g} m)" for s in secs))
    return "\n".join(lines)


def _cmd_sweep(args) -> int:
    from .sweep import sweep, write_sweep_files

    cores = os.cpu_count() or 1
    if not 1 <= args.workers <= 4 * cores:
        raise ValueError(f"--workers: must be between 1 and {4 * cores} (4 x the {cores} "
                         f"cores), got {args.workers}")
    spec = load_spec(args.spec)
    if spec.sweep is None:
        raise SpecError(f"{spec.source}: sweep: missing [sweep] table")
    sw = spec.sweep
    label, road = spec.roads[sw["road"]]
    with OutputFolder(args.output, kind="sweep", force=args.force,
                      expected=("sweep.csv", "sweep.json")) as folder:
        executor = None
        if args.workers > 1:
            from concurrent.futures import ProcessPoolExecutor

            executor = ProcessPoolExecutor(args.workers)
        try:
            say = _progress(args)
            if say is not None:
                sizes = [len(v) for v in sw["parameters"].values()]
                sizes += [len(sw["speed"])] if isinstance(sw["speed"], list) else []
                say(f"sweeping {int(np.prod(sizes))} designs on {label} "
                    f"({args.workers} worker(s))")
            res = sweep(spec.vehicle_model, sw["parameters"], road, sw["speed"],
                        indices=sw["indices"], base=spec.vehicle_parameters,
                        coherence=spec.coherence, f=spec.f, executor=executor,
                        workers=args.workers if executor is not None else None,
                        progress=False if args.quiet else (True if args.progress else None))
        finally:
            if executor is not None:
                executor.shutdown()
        with folder.staging() as stage:
            write_sweep_files(res, stage)
    kmh = [3.6 * v for v in np.atleast_1d(sw["speed"])]
    at = f"{kmh[0]:.0f} km/h" if len(kmh) == 1 else f"{len(kmh)} speeds {min(kmh):.0f}–" \
        f"{max(kmh):.0f} km/h"
    print(f"{len(res.rows)} designs on {label} at {at} -> {folder.path}")
    for i in res.indices:
        r = min(res.rows, key=lambda row, i=i: row[i])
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


def _parser() -> argparse.ArgumentParser:
    from .iso2631 import WEIGHTINGS

    parser = _Parser(
        prog="randvib",
        description="Frequency-domain random-vibration analysis of vehicles on rough roads.")
    parser.add_argument("--version", action="version", version=f"randvib {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    rep = sub.add_parser(
        "report", help="ride-comfort report (HTML + JSON + CSV)",
        description="Ride-comfort report of a spec, or with no SPEC of the built-in default: "
                    "a passenger car (Ikenaga et al. 2000) on ISO 8608 classes A, B, C at "
                    "30–120 km/h.")
    rep.add_argument("spec", nargs="?", help="TOML spec (default: the built-in example)")
    rep.add_argument("-o", "--output", default="randvib-report",
                     help="output folder (default: randvib-report)")
    rep.add_argument("--template", metavar="FILE",
                     help="jinja2 template replacing the built-in report.html (it may "
                          "{%% extends 'base.html' %%})")
    rep.set_defaults(func=_cmd_report)
    sw = sub.add_parser("sweep", help="trade study over a parameter grid",
                        description="Evaluate the [sweep] grid of a spec; writes sweep.csv, "
                                    "sweep.json and plots.")
    sw.add_argument("spec", help="TOML spec with a [sweep] table")
    sw.add_argument("-o", "--output", default="randvib-sweep", help="output folder")
    sw.add_argument("-j", "--workers", type=int, default=1,
                    help="worker processes (default 1: serial)")
    sw.set_defaults(func=_cmd_sweep)
    com = sub.add_parser(
        "comfort", help="ISO 2631-1 evaluation of a measured acceleration record",
        description="Weighted RMS, running RMS and MTVV, VDV, crest factor and the "
                    "evaluation ISO 2631-1 asks for, of an acceleration record [m/s²] in a "
                    "CSV file (a time column, or --fs).")
    com.add_argument("file", metavar="FILE", help="CSV record (time column or --fs)")
    com.add_argument("--column", help="data column (name or 0-based index; default: the "
                                      "only column that is not time)")
    com.add_argument("--fs", type=float, help="sample rate [Hz] (when there is no time column)")
    com.add_argument("--weighting", default="Wk", choices=list(WEIGHTINGS),
                     help="ISO 2631-1 weighting (default Wk, vertical seat)")
    com.add_argument("--duration-h", type=float, metavar="H",
                     help="daily exposure [h]: eVDV, VDV and the Annex B caution zone")
    com.add_argument("--json", action="store_true",
                     help="print the results as one JSON object (the last stdout line)")
    com.add_argument("-o", "--output", help="also write comfort.html and comfort.json here")
    com.add_argument("--template", metavar="FILE",
                     help="jinja2 template replacing the built-in comfort.html (with -o)")
    com.set_defaults(func=_cmd_comfort)
    pro = sub.add_parser(
        "profile", help="roughness of a measured road profile (IRI, RN, ISO 8608 class)",
        description="IRI per segment from one continuous run per track (ASTM E1926), MRI and "
                    "HRI for two tracks, Ride Number, the localized-roughness scan and the "
                    "PSD and ISO 8608 class per section, of a profile in a CSV or ERD file.")
    pro.add_argument("file", metavar="FILE", help="profile file (CSV with a distance column, "
                                                  "or ERD)")
    pro.add_argument("--format", choices=["csv", "erd"],
                     help="file format (default: from the extension)")
    pro.add_argument("--units", help="elevation unit when the file does not say (e.g. mm)")
    pro.add_argument("--segment", type=float, default=100.0, metavar="M",
                     help="segment length [m] (default 100; 160.9 = 0.1 mi)")
    pro.add_argument("--threshold", type=float, default=2.5, metavar="M_PER_KM",
                     help="localized-roughness threshold [m/km] (default 2.5 = 160 in/mi)")
    pro.add_argument("--base-length", type=float, default=7.6, metavar="M",
                     help="localized-roughness base length [m] (default 7.6 = 25 ft)")
    pro.add_argument("--json", action="store_true",
                     help="print the results as one JSON object (the last stdout line)")
    pro.add_argument("-o", "--output",
                     help="also write profile.html, profile.json and iri_segments.csv here")
    pro.add_argument("--template", metavar="FILE",
                     help="jinja2 template replacing the built-in profile.html (with -o)")
    pro.set_defaults(func=_cmd_profile)
    for p in (rep, sw, com, pro):
        p.add_argument("--force", action="store_true",
                       help="write into a non-empty folder that randvib did not create (its "
                            "files are kept; randvib never overwrites a file it did not write)")
        p.add_argument("-q", "--quiet", action="store_true",
                       help="no progress lines on stderr")
        p.add_argument("--progress", action="store_true",
                       help="progress lines on stderr even when it is not a terminal")
    mod = sub.add_parser("models", help="list the built-in vehicle models",
                         description="List the built-in models, their outputs and defaults.")
    mod.set_defaults(func=_cmd_models)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``randvib`` command; returns the exit code.

    Warnings are printed after a successful run, one line each (``randvib: warning: ...``);
    a numerical ``RuntimeWarning`` (an inf or NaN in randvib's arithmetic) is an internal
    error.
    """
    args = _parser().parse_args(argv)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        warnings.simplefilter("error", RuntimeWarning)
        code = _run(args)
    if code == 0:
        for text in dict.fromkeys(f"{w.category.__name__}: {' '.join(str(w.message).split())}"
                                  for w in caught):
            print(f"randvib: warning: {text}", file=sys.stderr)
    return code


def _run(args) -> int:
    try:
        return args.func(args)
    except KeyboardInterrupt:
        print("randvib: interrupted", file=sys.stderr)
        return 130
    except _INPUT_ERRORS as exc:
        if not _raised_by_randvib(exc):
            return _internal_error(exc)
        message = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
        if isinstance(exc, OSError) and not isinstance(exc, OutputError) and exc.strerror:
            message = f"{exc.filename or ''}: {exc.strerror}".lstrip(": ")
        text = " ".join(str(message).split())
        print(f"randvib: error: {text}", file=sys.stderr)
        return 2
    except Exception as exc:  # a bug: say so in one line, the traceback on request
        return _internal_error(exc)


def _raised_in_randvib(exc: BaseException) -> bool:
    """Whether the innermost frame of ``exc``'s traceback is randvib's code."""
    tb = exc.__traceback__
    while tb is not None and tb.tb_next is not None:
        tb = tb.tb_next
    return tb is not None and os.path.abspath(tb.tb_frame.f_code.co_filename).startswith(
        _PACKAGE_DIR)


def _raised_by_randvib(exc: BaseException) -> bool:
    """Whether randvib's own checks raised ``exc``: the innermost frame is randvib's code
    and, for a ValueError/TypeError/KeyError, the message names the parameter
    (``"name: ..."``, randvib's convention) — not a bug of ours that reached numpy or
    matplotlib."""
    if isinstance(exc, SpecError | OutputError):
        return True
    tb = exc.__traceback__
    while tb is not None and tb.tb_next is not None:
        tb = tb.tb_next
    if tb is None or not os.path.abspath(tb.tb_frame.f_code.co_filename).startswith(
            _PACKAGE_DIR):
        return False
    if isinstance(exc, OSError | MemoryError):
        return True
    message = exc.args[0] if exc.args else ""
    return isinstance(message, str) and re.match(r"^[-\w.\[\]() ]+: ", message) is not None


def _internal_error(exc: BaseException) -> int:
    if os.environ.get("RANDVIB_DEBUG"):
        raise exc
    text = " ".join(str(exc).split())
    print(f"randvib: internal error: {type(exc).__name__}: {text} (this is a bug; please "
          "report it — RANDVIB_DEBUG=1 shows the traceback)", file=sys.stderr)
    return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
