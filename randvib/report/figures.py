"""The report's figures, assembled from :mod:`randvib.plotting` (this module only lays them
out and writes the captions), and their encoding as SVG for the page."""

from __future__ import annotations

import base64
import io
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from scipy import special

from .. import plotting as rp

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["ReportFigure", "plotted_outputs", "report_figures"]

#: Outputs the spectra figures show when the spec names none (those the model has).
DEFAULT_OUTPUTS = ("seat.accel", "body.accel", "body.pitch_accel", "body.roll_accel")


@dataclass
class ReportFigure:
    """A figure of the report: its matplotlib ``figure``, ``title`` and ``caption``."""

    name: str
    title: str
    caption: str
    figure: Figure

    def svg(self) -> bytes:
        """The figure as SVG (vector; text as paths, so it looks the same everywhere)."""
        buf = io.BytesIO()
        self.figure.savefig(buf, format="svg", metadata={"Date": None})
        return buf.getvalue()

    def data_uri(self) -> str:
        """``data:image/svg+xml;base64,...`` for an ``<img>``."""
        return "data:image/svg+xml;base64," + base64.b64encode(self.svg()).decode("ascii")


def plotted_outputs(spec) -> list[str]:
    """The spec's ``analysis.outputs``, or the ride outputs plus the first and last wheel's
    stroke and tire force."""
    if spec.outputs:
        return list(spec.outputs)
    labels = spec.vehicle.outputs.labels
    out = [o for o in DEFAULT_OUTPUTS if o in labels]
    wheels = spec.vehicle.wheel_names
    for w in dict.fromkeys((wheels[0], wheels[-1])):
        out += [o for o in (f"stroke.{w}", f"tire.{w}.force") if o in labels]
    return out or list(labels[:4])


def _figure(width: float, height: float, rows: int = 1, cols: int = 1):
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height), layout="constrained")
    axes = fig.subplots(rows, cols, squeeze=False)
    return fig, list(axes.flat)


def _panels(n: int):
    cols = 1 if n == 1 else 2
    rows = -(-n // cols)
    fig, axes = _figure(5.2 * cols, 3.1 * rows, rows, cols)
    for ax in axes[n:]:
        ax.set_visible(False)
    return fig, axes[:n]


def _by_road(report, value) -> tuple[list[float], dict[str, list[float]]]:
    speeds = [3.6 * v for v in report.spec.speeds]
    series = {label: [value(c) for c in report.cases if c.road == label]
              for label, _ in report.spec.roads}
    return speeds, series


def _road_figure(report) -> ReportFigure:
    fig, (ax,) = _figure(7.5, 3.8)
    estimates = {f"{m.label}: Welch estimate": (m.n, m.psd) for m in report.measured}
    rp.road_psd_plot(report.spec.roads, ax=ax, estimates=estimates)
    text = ("Road displacement PSDs Gd(n), one-sided per cycle/m, of the roads of the cases "
            "(zero outside their band).")
    if report.measured:
        text += " Grey: the Welch estimate of the measured profile; the model follows it " \
                "inside the covered band."
    return ReportFigure("road_psd", "Road roughness", text, fig)


def _profile_figure(report) -> ReportFigure:
    m = report.measured[0]
    fig, (ax,) = _figure(9.0, 2.8)
    rp.profile_plot(m.profile, ax=ax)
    return ReportFigure("profile", "Measured profile",
                        f"Elevation of {m.label} (every track; long profiles drawn decimated).",
                        fig)


def _spectra_figures(report) -> list[ReportFigure]:
    ref = report.reference
    res = ref.analysis
    outputs = plotted_outputs(report.spec)
    groups = rp.group_by_unit(outputs, res.spectrum.units)
    wheel = report.spec.vehicle.wheel_names[0]
    fig, axes = _panels(len(groups))
    for ax, members in zip(axes, groups.values(), strict=True):
        rp.frf_plot(res, members, wheel=wheel, ax=ax)
    frf = ReportFigure("frf", "Frequency responses",
                       f"FRF magnitudes from the road height under wheel {wheel} to the "
                       "outputs, per metre of road height, one panel per unit.", fig)
    fig, axes = _panels(len(groups))
    for ax, members in zip(axes, groups.values(), strict=True):
        rp.response_psd_plot(res, members, ax=ax)
    psd = ReportFigure("response_psd", "Response spectra",
                       f"One-sided response PSDs on {ref.road} at {ref.speed_kmh:.4g} km/h "
                       "(all wheels driven, with the road's track coherence and wheelbase "
                       "delays), one panel per unit.", fig)
    return [frf, psd]


def _comfort_figure(report) -> ReportFigure:
    fig, (ax,) = _figure(8.0, 4.2)
    speeds, series = _by_road(report, lambda c: c.comfort_value)
    seat = report.cases[0].seat is not None
    ylabel = "a_v, seat vibration total value [m/s²]" if seat else "a_w, Wk [m/s²]"
    rp.comfort_plot(speeds, series, ax=ax, ylabel=ylabel)
    what = ("the seat point vibration total value a_v (ISO 2631-1 clauses 6.5 and 8.2.2: "
            "Wk vertical, We pitch and roll with k = 0.40 and 0.63)" if seat else
            "the Wk-weighted acceleration a_w (ISO 2631-1 clause 6.1)")
    return ReportFigure("comfort", "Ride comfort (ISO 2631-1 Annex C)",
                        f"Comfort against speed: {what}, over the likely reactions of Annex C "
                        "(each printed band's upper limit taken as the threshold to the "
                        "next).", fig)


def _largest(d: dict) -> float:
    return max(d.values()) if d else float("nan")


def _speed_figure(report) -> ReportFigure:
    cases = report.cases
    strokes = bool(cases[0].indices.stroke_rms)
    fig, axes = _panels(2 if strokes else 1)
    seat = "seat" if cases[0].indices.seat_accel_rms is not None else "body"
    speeds, series = _by_road(report, lambda c: getattr(c.indices, f"{seat}_accel_rms"))
    rp.speed_plot(speeds, series, ax=axes[0],
                  ylabel=f"RMS {seat} acceleration [m/s²]")
    caption = f"Unweighted RMS {seat} acceleration against speed"
    if strokes:
        th = cases[0].validity.thresholds
        speeds, series = _by_road(report, lambda c: 1e3 * _largest(c.indices.stroke_rms))
        sigma = None
        if th.get("stroke_limit"):
            sigma = th["stroke_limit"] / (np.sqrt(2.0) * special.erfcinv(
                th["max_stroke_exceedance"]))
        rp.speed_plot(speeds, series, ax=axes[1], ylabel="largest RMS stroke [mm]",
                      threshold=None if sigma is None else 1e3 * sigma,
                      threshold_label="RMS at the travel limit's\nexceedance threshold")
        caption += " and the largest RMS suspension stroke"
        if sigma is not None:
            caption += (f" (dashed: the RMS at which a ±{1e3 * th['stroke_limit']:.3g} mm travel "
                        f"is exceeded with probability {th['max_stroke_exceedance']:.3g})")
    return ReportFigure("rms_vs_speed", "RMS against speed", caption + ".", fig)


def _validity_figures(report) -> list[ReportFigure]:
    cases = report.cases
    if not cases[0].indices.dlc:
        return []
    th = cases[0].validity.thresholds
    fig, axes = _panels(2)
    speeds, series = _by_road(report, lambda c: c.validity.dlc)
    rp.speed_plot(speeds, series, ax=axes[0], ylabel="largest DLC σ_P/P0 [–]",
                  threshold=th["max_dlc"], threshold_label=f"max_dlc {th['max_dlc']:.3g}")
    speeds, series = _by_road(report, lambda c: c.validity.liftoff)
    rp.speed_plot(speeds, series, ax=axes[1], ylabel="largest P(lift-off) [–]",
                  threshold=th["max_liftoff_probability"], log=True, floor=1e-12,
                  threshold_label=f"max {th['max_liftoff_probability']:.3g}")
    axes[1].set_ylim(1e-12, 1.0)
    limits = ReportFigure("validity", "Validity: wheel loads against the thresholds",
                          "The largest dynamic load coefficient and lift-off probability "
                          "Φ(−1/DLC) of each case against the thresholds of the linear model "
                          "(dashed); lift-off probabilities below 1e-12 are drawn at 1e-12.",
                          fig)
    top = max(report.spec.speeds)
    values = {c.road: c.indices.dlc for c in cases if c.speed == top}
    fig, (ax,) = _figure(7.5, 3.4)
    rp.wheel_bars_plot(values, ax=ax, ylabel="DLC σ_P/P0 [–]", threshold=th["max_dlc"],
                       threshold_label=f"max_dlc {th['max_dlc']:.3g}")
    bars = ReportFigure("wheel_loads", "Dynamic wheel loads",
                        f"DLC of every wheel at the highest speed, {3.6 * top:.4g} km/h.", fig)
    return [limits, bars]


def _layered_figure(report) -> ReportFigure:
    from matplotlib.figure import Figure

    p = report.pavement
    fig = Figure(figsize=(7.5, 8.4), layout="constrained")
    ax1, ax2, ax3 = fig.subplots(3, 1, sharex=True)
    rp.pavement_plot(p["x"], p["deflection_mean"], p["deflection_std"], ax=ax1)
    rp.strain_plot(p["x"], p["strain_t_mean"], p["strain_t_std"], ax=ax2,
                   label=f"ε_x, bottom of {p['asphalt_layer']}")
    rp.strain_plot(p["x"], p["strain_v_mean"], p["strain_v_std"], ax=ax3,
                   label=f"ε_z, top of {p['subgrade_layer']}")
    for ax in (ax1, ax2):
        ax.set_xlabel("")
    return ReportFigure("pavement", "Layered pavement in the moving frame",
                        f"Surface deflection, horizontal strain at the bottom of "
                        f"{p['asphalt_layer']} and vertical strain on top of "
                        f"{p['subgrade_layer']} along the wheel path y = {p['track_y']:g} m "
                        f"under the vehicle on {p['road']} at {3.6 * p['speed']:.4g} km/h: "
                        "mean (static loads) and mean ± 2σ.", fig)


def _pavement_figure(report) -> ReportFigure:
    p = report.pavement
    if p.get("kind") == "layered":
        return _layered_figure(report)
    fig, (ax,) = _figure(7.5, 3.6)
    rp.pavement_plot(p["x"], p["mean"], p["std"], ax=ax)
    return ReportFigure("pavement", "Pavement response in the moving frame",
                        f"Beam deflection along the wheel path of "
                        f"{', '.join(p.get('wheels', ['the vehicle']))} on {p['road']} at "
                        f"{3.6 * p['speed']:.4g} km/h: mean (static loads) and mean ± 2σ.",
                        fig)


def report_figures(report) -> dict[str, ReportFigure]:
    """Every figure of ``report`` by name, in page order (matplotlib figures, not drawn)."""
    figs = [_road_figure(report)]
    if report.measured:
        figs.append(_profile_figure(report))
    figs += _spectra_figures(report)
    figs.append(_comfort_figure(report))
    figs += _validity_figures(report)
    figs.append(_speed_figure(report))
    if report.pavement:
        figs.append(_pavement_figure(report))
    return {f.name: f for f in figs}
