"""``randvib profile FILE``: the roughness of a measured road profile (IRI per segment,
MRI/HRI, Ride Number, localized roughness, ISO 8608 class per section) and its page."""

from __future__ import annotations

import numpy as np

from .commands import page_folder, progress
from .errors import raised_in_randvib

__all__ = ["cmd_profile", "profile_of", "profile_summary"]


def profile_of(args):
    """The profile of ``randvib profile`` (a reader's complaint names the file argument)."""
    from ..road import read_erd, read_profile_csv

    kind = args.format or ("erd" if str(args.file).lower().endswith(".erd") else "csv")
    kw = {"units": args.units} if args.units else {}
    if args.distance_units and kind == "erd":
        raise ValueError("--distance-units: an ERD file states its distance unit in its "
                         "header (XUNITS); the option is for CSV files")
    try:
        if kind == "erd":
            return read_erd(args.file, **kw)
        if args.distance_units:
            kw["distance_units"] = args.distance_units
        return read_profile_csv(args.file, **kw)
    except OSError as exc:
        raise ValueError(f"FILE: cannot read {args.file} ({exc.strerror or exc})") from None
    except ValueError as exc:
        if not raised_in_randvib(exc):
            raise
        raise ValueError(f"FILE: {exc.args[0] if exc.args else exc}") from None


def cmd_profile(args) -> int:
    from ..report.profile import PROFILE_FILES, write_profile_files
    from ..road.profile_analysis import analyse_profile

    say = progress(args) or (lambda text: None)
    for name in ("segment", "threshold", "base_length"):
        value = getattr(args, name)
        if not (np.isfinite(value) and value > 0):
            raise ValueError(f"--{name.replace('_', '-')}: must be a finite number > 0, "
                             f"got {value}")
    with page_folder(args, "profile", PROFILE_FILES, "profile.html") as (folder, template):
        say(f"reading {args.file}")
        profile = profile_of(args)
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
    print(profile_summary(res, args.file))
    if folder is not None:
        print(f"\nProfile report written to {folder.path / 'profile.html'} (profile.json, "
              "iri_segments.csv)")
    return 0


def profile_summary(res, source) -> str:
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
