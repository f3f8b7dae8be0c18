"""The roughness page of a measured profile (``randvib profile FILE -o DIR``): elevation, IRI
per segment, the localized-roughness map and the section PSDs against the ISO 8608 classes,
with the tables an analyst reports (``randvib/templates/profile.html`` extends ``base.html``)."""

from __future__ import annotations

import csv
import datetime as dt
import json
from pathlib import Path

from .. import plotting as rp
from .._version import __version__
from .figures import ReportFigure
from .render import load_template, render
from .results import jsonable
from .tables import Column, Table, fmt

__all__ = ["PROFILE_FILES", "profile_context", "profile_figures", "write_profile_files"]

#: The files a profile folder holds (besides randvib's manifest).
PROFILE_FILES = ("profile.html", "profile.json", "iri_segments.csv")


def _figure(name, title, caption, draw, size=(8.5, 3.2)) -> ReportFigure:
    from matplotlib.figure import Figure

    fig = Figure(figsize=size, layout="constrained")
    draw(fig.add_subplot())
    return ReportFigure(name, title, caption, fig)


def _index_series(res) -> dict:
    out = dict(zip(res.tracks, res.iri, strict=True))
    if res.mri is not None:
        out["MRI"] = res.mri
        out["HRI"] = res.hri
    return out


def profile_figures(res) -> dict[str, ReportFigure]:
    """The four figures of a :class:`~randvib.road.ProfileAnalysis` (matplotlib)."""
    loc = res.localized[0]
    secs = {f"{t}, {s.start:.6g}–{s.end:.6g} m": s
            for t, ss in zip(res.tracks, res.sections, strict=True) for s in ss}
    return {f.name: f for f in (
        _figure("elevation", "Elevation",
                "Measured elevation of every track (decimated for drawing).",
                lambda ax: rp.profile_plot(res.profile, ax=ax)),
        _figure("iri", "IRI per segment",
                f"IRI of each {res.segment_length:g} m segment from one continuous "
                "golden-car run per track (ASTM E1926), with MRI and HRI for two tracks.",
                lambda ax: rp.iri_segments_plot(_index_series(res), ax=ax)),
        _figure("localized", "Localized roughness",
                f"Continuous IRI over a {loc.base_length:g} m base length; shaded where it "
                f"exceeds {loc.threshold:g} m/km.",
                lambda ax: rp.localized_roughness_plot(
                    dict(zip(res.tracks, res.localized, strict=True)), ax=ax)),
        _figure("psd", "Displacement PSD per section",
                "Welch PSD (one-sided per cycle/m) of each section with its confidence band, "
                "over the ISO 8608 class bands (dotted: class upper limits).",
                lambda ax: rp.section_psd_plot(secs, ax=ax), size=(7.5, 4.2)),
    )}


def _segment_table(res) -> Table:
    series = _index_series(res)
    cols = [Column("from", "m"), Column("to", "m")]
    cols += [Column(f"IRI {name}" if name not in ("MRI", "HRI") else name, "m/km")
             for name in series]
    cols.append(Column("Ride Number", "1", "0–5, 5 = perfectly smooth (ASTM E1489)"))
    t = Table(cols, name="segments")
    first = next(iter(series.values()))
    rn = res.ride_number
    for j in range(len(first)):
        t.add([fmt(first.start[j], 6), fmt(first.end[j], 6),
               *(fmt(s.iri[j], 3) for s in series.values()), fmt(rn.rn[j], 3)])
    t.add(["whole", "profile", *(fmt(s.overall, 3) for s in series.values()), "–"])
    return t


def _exceedance_table(res) -> Table:
    t = Table([Column("track"), Column("from", "m"), Column("to", "m"), Column("length", "m"),
               Column("peak", "m/km")], name="exceedances")
    for name, scan in zip(res.tracks, res.localized, strict=True):
        for e in scan.exceedances:
            t.add([name, fmt(e.start, 6), fmt(e.end, 6), fmt(e.length, 3), fmt(e.peak, 3)],
                  flagged=True)
    return t


def _section_table(res) -> Table:
    t = Table([Column("track"), Column("from", "m"), Column("to", "m"),
               Column("Gd(n0 = 0.1)", "1e-6 m^3", "fitted with w = 2 over the resolved band"),
               Column("fitted band", "cycles/m"), Column("ISO 8608 class")], name="sections")
    for name, secs in zip(res.tracks, res.sections, strict=True):
        for s in secs:
            lo, hi = s.iso.n_band
            t.add([name, fmt(s.start, 6), fmt(s.end, 6), fmt(1e6 * s.iso.Gd0, 3),
                   f"{fmt(lo, 2)}–{fmt(hi, 3)}", s.iso.road_class])
    return t


def profile_context(res, *, source: str = "profile", figures: dict | None = None) -> dict:
    """The template's variables for a :class:`~randvib.road.ProfileAnalysis`."""
    figs = figures if figures is not None else {
        name: {"title": f.title, "caption": f.caption, "src": f.data_uri()}
        for name, f in profile_figures(res).items()}
    loc = res.localized[0]
    n_exc = sum(len(s.exceedances) for s in res.localized)
    return {
        "title": f"Roughness of {Path(source).name}",
        "version": __version__,
        "generated": dt.datetime.now(dt.UTC).strftime("%Y-%m-%d %H:%M UTC"),
        "source": source,
        "length_m": fmt(float(res.profile.x[-1] - res.profile.x[0]), 6),
        "dx_m": fmt(res.profile.dx, 4),
        "tracks": list(res.tracks),
        "segment_length": fmt(res.segment_length, 6),
        "overall": {name: fmt(s.overall, 3) for name, s in _index_series(res).items()},
        "threshold": fmt(loc.threshold, 3), "base_length": fmt(loc.base_length, 3),
        "n_exceedances": n_exc,
        "exceedance_length": fmt(sum(s.total_length for s in res.localized), 4),
        "segments": _segment_table(res), "exceedances": _exceedance_table(res),
        "sections": _section_table(res),
        "figures": figs,
        "results": jsonable(res.to_dict()),
    }


def write_profile_files(res, folder: Path, *, source: str = "profile", template=None) -> None:
    """Write :data:`PROFILE_FILES` of ``res`` into ``folder`` (``template``: a loaded template
    or a path; default the package's ``profile.html``)."""
    folder = Path(folder)
    if template is None or isinstance(template, str | Path):
        template = load_template(template, default="profile.html")
    html = render(template, profile_context(res, source=source), "profile.html")
    (folder / "profile.html").write_text(html, encoding="utf-8")
    data = {"source": source, **res.to_dict()}
    (folder / "profile.json").write_text(json.dumps(jsonable(data), indent=1, allow_nan=False),
                                         encoding="utf-8")
    series = _index_series(res)
    first = next(iter(series.values()))
    with open(folder / "iri_segments.csv", "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["start_m", "end_m", *(f"iri_{n}_m_per_km" for n in series), "ride_number"])
        for j in range(len(first)):
            w.writerow([repr(float(first.start[j])), repr(float(first.end[j])),
                        *(repr(float(s.iri[j])) for s in series.values()),
                        repr(float(res.ride_number.rn[j]))])
