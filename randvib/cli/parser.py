"""The argument parser of the ``randvib`` command (one sub-parser per command)."""

from __future__ import annotations

import argparse

from .._version import __version__
from .commands import cmd_comfort, cmd_models, cmd_report, cmd_sweep
from .errors import Parser
from .profile import cmd_profile

__all__ = ["build_parser"]


def build_parser() -> argparse.ArgumentParser:
    from ..iso2631 import WEIGHTINGS

    parser = Parser(
        prog="randvib",
        description="Frequency-domain random-vibration analysis of vehicles on rough roads.")
    parser.add_argument("--version", action="version", version=f"randvib {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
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
    rep.set_defaults(func=cmd_report)
    sw = sub.add_parser("sweep", help="trade study over a parameter grid",
                        description="Evaluate the [sweep] grid of a spec; writes sweep.csv, "
                                    "sweep.json and plots.")
    sw.add_argument("spec", help="TOML spec with a [sweep] table")
    sw.add_argument("-o", "--output", default="randvib-sweep",
                    help="output folder (default: randvib-sweep)")
    sw.add_argument("-j", "--workers", type=int, default=1,
                    help="worker processes (default 1: serial)")
    sw.set_defaults(func=cmd_sweep)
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
    com.set_defaults(func=cmd_comfort)
    pro = sub.add_parser(
        "profile", help="roughness of a measured road profile (IRI, RN, ISO 8608 class)",
        description="IRI per segment from one continuous run per track (ASTM E1926), MRI and "
                    "HRI for two tracks, Ride Number, the localized-roughness scan and the "
                    "PSD and ISO 8608 class per section, of a profile in a CSV or ERD file.")
    pro.add_argument("file", metavar="FILE", help="profile file (CSV with a distance column, "
                                                  "or ERD)")
    pro.add_argument("--format", choices=["csv", "erd"],
                     help="file format (default: from the extension)")
    pro.add_argument("--units", help="elevation unit (e.g. mm; replaces the file's own)")
    pro.add_argument("--distance-units", metavar="UNIT",
                     help="distance unit of a CSV file (e.g. m, ft; replaces its header's)")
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
    pro.set_defaults(func=cmd_profile)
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
    mod.set_defaults(func=cmd_models)
    return parser
