"""The comfort page of a measured record (``randvib comfort FILE -o DIR``): the same layout
as the model report (``randvib/templates/comfort.html`` extends ``base.html``), with the
ISO 2631-1 evaluation, the weighted Welch PSD and the running RMS."""

from __future__ import annotations

import datetime as dt
import json
from pathlib import Path

from .. import plotting as rp
from .._version import __version__
from .figures import ReportFigure
from .render import load_template, render
from .results import jsonable
from .tables import Column, Table, fmt, fmt_hours

__all__ = ["COMFORT_FILES", "comfort_context", "comfort_figures", "write_comfort_files"]

#: The files a comfort folder holds (besides randvib's manifest).
COMFORT_FILES = ("comfort.html", "comfort.json")


def comfort_figures(result) -> dict[str, ReportFigure]:
    """The weighted Welch PSD and the running RMS of a record (matplotlib figures)."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(7.5, 4.0), layout="constrained")
    ax = fig.add_subplot()
    rp.weighted_psd_plot(result, ax=ax)
    psd = ReportFigure("weighted_psd", "Weighted acceleration PSD",
                       f"Welch PSD of the record, unweighted and {result.weighting}-weighted "
                       "(one-sided per Hz; the weighted curve integrates to a_w).", fig)
    fig = Figure(figsize=(8.5, 3.0), layout="constrained")
    ax = fig.add_subplot()
    rp.running_rms_plot(result, ax=ax)
    run = ReportFigure("running_rms", "Running RMS",
                       "Running RMS of the weighted record (ISO 2631-1 clause 6.3.1, eq. 2 "
                       "with τ = 1 s unless stated) and its maximum, the MTVV.", fig)
    return {"weighted_psd": psd, "running_rms": run}


def _values(r) -> Table:
    t = Table([Column("quantity"), Column("value"), Column("unit"),
               Column("ISO 2631-1:1997")], name="comfort-values")
    rows = [("weighted RMS a_w", fmt(r.a_w, 4), "m/s²", "clause 6.1, eq. 1"),
            ("unweighted RMS", fmt(r.unweighted_rms, 4), "m/s²", ""),
            ("peak |a_w(t)|", fmt(r.peak, 4), "m/s²", ""),
            ("crest factor", fmt(r.crest_factor, 3), "–", "clause 6.2.1 (basic method up to 9)"),
            ("MTVV", fmt(r.mtvv, 4), "m/s²",
             f"clause 6.3.1, eq. {2 if r.integration == 'linear' else 3} and 4"),
            ("MTVV / a_w", fmt(r.mtvv_ratio, 3), "–", "clause 6.3.3, eq. 6 (limit 1.5)"),
            ("VDV", fmt(r.vdv, 4), "m/s^1.75", "clause 6.3.2, eq. 5"),
            ("VDV / (a_w T^¼)", fmt(r.vdv_ratio, 3), "–", "clause 6.3.3, eq. 7 (limit 1.75)"),
            ("comfort reaction", r.comfort or f"n/a for {r.weighting}", "", "Annex C"),
            ("Annex C bands", " / ".join(r.comfort_reactions) or "–", "", "Annex C (C.2.3)")]
    if r.duration_h is not None:
        rows += [(f"eVDV, {r.duration_h:g} h", fmt(r.evdv, 4), "m/s^1.75", "clause 6.3.2"),
                 (f"VDV of {r.duration_h:g} h", fmt(r.vdv_exposure, 4), "m/s^1.75",
                  "clause 6.3.2 (VDV grows as T^¼)")]
    for row in rows:
        t.add([row[0], row[1], rp.pretty_unit(row[2]) if row[2] not in ("", "–") else row[2],
               row[3]])
    return t


def _health(r) -> Table | None:
    if r.health is None:
        return None
    t = Table([Column("form"), Column("compared value"), Column("zone entered", "h"),
               Column("zone left", "h"), Column(f"at {r.duration_h:g} h")], name="health")
    for z in (r.health.rms, r.health.vdv):
        unit = "m/s²" if z.form == "B.1" else "m/s¹·⁷⁵"
        t.add([f"eq. {z.form}", f"{fmt(z.value, 4)} {unit}", fmt_hours(z.enter_s),
               fmt_hours(z.leave_s), z.zone])
    return t


def comfort_context(result, *, figures: dict | None = None) -> dict:
    """The template's variables for a :class:`~randvib.comfort.ComfortResult`."""
    figs = figures if figures is not None else {
        name: {"title": f.title, "caption": f.caption, "src": f.data_uri()}
        for name, f in comfort_figures(result).items()}
    name = Path(result.source).name if result.source else "record"
    return {
        "title": f"Ride comfort of {name} (ISO 2631-1)",
        "version": __version__,
        "generated": dt.datetime.now(dt.UTC).strftime("%Y-%m-%d %H:%M UTC"),
        "record": {"source": result.source or "array", "column": result.column or "–",
                   "fs": fmt(result.fs, 6), "duration_s": fmt(result.duration_s, 5),
                   "samples": len(result.weighted) if result.weighted is not None else "–",
                   "weighting": result.weighting, "method": result.method},
        "evaluation": result.evaluation,
        "basic_method_sufficient": result.basic_method_sufficient,
        "values": _values(result),
        "health": _health(result),
        "health_k": result.health_k,
        "figures": figs,
        "results": jsonable(result.to_dict()),
    }


def write_comfort_files(result, folder: Path, *, template=None) -> None:
    """Write :data:`COMFORT_FILES` of ``result`` into ``folder`` (``template``: a loaded
    template or a path; default the package's ``comfort.html``)."""
    folder = Path(folder)
    if template is None or isinstance(template, str | Path):
        template = load_template(template, default="comfort.html")
    html = render(template, comfort_context(result), "comfort.html")
    (folder / "comfort.html").write_text(html, encoding="utf-8")
    (folder / "comfort.json").write_text(json.dumps(jsonable(result.to_dict()), indent=1,
                                                    allow_nan=False), encoding="utf-8")
