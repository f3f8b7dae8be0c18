"""Plotting: every ``*_plot`` function draws into the ``ax`` it is given (a new figure without
one), returns the artists it drew, labels both axes with units, plots the data it was given
(absolute units, no normalisation), keeps its legend off the data and its labels apart."""

import itertools
import re

import matplotlib
import numpy as np
import pytest
from matplotlib.figure import Figure

import randvib as rv
from randvib import plotting as rp
from randvib.comfort import evaluate
from randvib.iso2631 import COMFORT_SCALE

matplotlib.use("Agg")

ROAD = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
SPEEDS = [30.0, 50.0, 80.0, 100.0, 120.0]


@pytest.fixture(scope="module")
def analysis():
    return rv.analyze(rv.vehicles.quarter_car(), ROAD, 20.0)


@pytest.fixture(scope="module")
def record():
    t = np.arange(0.0, 30.0, 1.0 / 200.0)
    noise = 0.05 * np.random.default_rng(4).standard_normal(t.size)
    return evaluate(0.8 * np.sin(2 * np.pi * 4.0 * t) + noise, 200.0)


def _calls(analysis, record):
    """name -> (callable taking ax=, the data each drawn line must carry, or None)."""
    prof = rv.road.synthesize(ROAD, length=300.0, dx=0.1, rng=2)
    scan = rv.road.localized_roughness(prof.heights[0], prof.dx, threshold=6.0)
    section = rv.road.section_psd(prof.heights[0], prof.dx)[0]
    x = np.linspace(-3.0, 3.0, 31)
    mean, std = 1e-3 * np.exp(-x ** 2), 1e-4 * (1 + 0 * x)
    series = {"class B": [0.2, 0.28, 0.35, 0.42, 0.44], "class C": [0.4, 0.55, 0.7, 0.84, 0.9]}
    n = np.geomspace(0.011, 2.83, 50)
    return {
        "road_psd_plot": (lambda ax: rp.road_psd_plot([("class C", ROAD)], ax=ax, n=n),
                          {"class C": (n, ROAD(n))}),
        "frf_plot": (lambda ax: rp.frf_plot(analysis, ["body.accel", "wheel.W.accel"], ax=ax),
                     {"body.accel": (analysis.f, analysis.frf.magnitude("body.accel", "W"))}),
        "response_psd_plot": (lambda ax: rp.response_psd_plot(analysis, ["tire.W.force"],
                                                              ax=ax),
                              {"tire.W.force": (analysis.f, analysis.psd("tire.W.force"))}),
        "comfort_plot": (lambda ax: rp.comfort_plot(SPEEDS, series, ax=ax),
                         {k: (SPEEDS, v) for k, v in series.items()}),
        "speed_plot": (lambda ax: rp.speed_plot(SPEEDS, series, ax=ax, ylabel="a_w [m/s²]",
                                                threshold=0.5),
                       {k: (SPEEDS, v) for k, v in series.items()}),
        "wheel_bars_plot": (lambda ax: rp.wheel_bars_plot(
            {"class C": {"FL": 0.2, "RL": 0.3}}, ax=ax, ylabel="DLC [–]", threshold=0.333),
            None),
        "pavement_plot": (lambda ax: rp.pavement_plot(x, mean, std, ax=ax),
                          {"mean (static loads)": (x, 1e3 * mean)}),
        "profile_plot": (lambda ax: rp.profile_plot(prof, ax=ax), None),
        "weighted_psd_plot": (lambda ax: rp.weighted_psd_plot(record, ax=ax),
                              {"unweighted": (record.psd.f[1:], record.psd.psd[1:])}),
        "running_rms_plot": (lambda ax: rp.running_rms_plot(record, ax=ax), None),
        "strain_plot": (lambda ax: rp.strain_plot(x, 1e-4 * mean, std, ax=ax, label="ε_x"),
                        {"mean (static loads)": (x, 1e6 * 1e-4 * mean)}),
        "iri_segments_plot": (lambda ax: rp.iri_segments_plot(
            {"track": rv.road.iri(prof.heights[0], prof.dx, 100.0)}, ax=ax), None),
        "localized_roughness_plot": (lambda ax: rp.localized_roughness_plot(
            {"track": scan}, ax=ax), {"track": (scan.position, scan.iri)}),
        "section_psd_plot": (lambda ax: rp.section_psd_plot({"0-300 m": section}, ax=ax),
                             {f"0-300 m (class {section.iso.road_class})":
                              (section.n[1:], section.psd[1:])}),
    }


NAMES = ["road_psd_plot", "frf_plot", "response_psd_plot", "comfort_plot", "speed_plot",
         "wheel_bars_plot", "pavement_plot", "profile_plot", "weighted_psd_plot",
         "running_rms_plot", "strain_plot", "iri_segments_plot", "localized_roughness_plot",
         "section_psd_plot"]


def test_every_plot_function_is_tested():
    assert {n for n in rp.__all__ if n.endswith("_plot")} == set(NAMES)


def _artists(art):
    """Every artist in the returned dict (values may be artists, dicts or containers)."""
    out = []
    for key, value in art.items():
        if key in ("ax", "wheel", "legend") or value is None:
            continue
        items = value.values() if isinstance(value, dict) else \
            value if isinstance(value, list) else [value]
        for v in items:
            out.extend(list(v) if hasattr(v, "patches") else [v])
    return out


@pytest.mark.parametrize("name", NAMES)
def test_draws_into_the_given_ax_and_returns_its_artists(name, analysis, record):
    call, expected = _calls(analysis, record)[name]
    fig = Figure(figsize=(7.0, 4.0), layout="constrained")
    ax = fig.add_subplot()
    art = call(ax)
    assert art["ax"] is ax
    drawn = set(ax.get_children())
    artists = _artists(art)
    assert artists and all(a in drawn for a in artists), name
    # units on both axes (the bars' abscissa is the categorical wheel axis)
    assert re.search(r"\[[^\]]+\]", ax.get_ylabel()), ax.get_ylabel()
    assert re.search(r"\[[^\]]+\]", ax.get_xlabel()) or ax.get_xlabel() == "wheel"
    # the data as given, in absolute units
    for label, (xs, ys) in (expected or {}).items():
        line = next(ln for ln in ax.get_lines() if ln.get_label() == label)
        lx, ly = (np.asarray(d, dtype=float) for d in line.get_data())
        np.testing.assert_allclose(lx, np.asarray(xs, dtype=float), rtol=1e-12)
        ys = np.asarray(ys, dtype=float)
        ok = np.isfinite(ly)
        assert ok.sum() >= 0.5 * ly.size
        np.testing.assert_allclose(ly[ok], ys[ok], rtol=1e-12)
        # gaps only where a log axis cannot draw (<= 0) or 10 decades below the peak
        assert np.all(ys[~ok] <= 1e-10 * np.nanmax(ys))


@pytest.mark.parametrize("name", NAMES)
def test_without_ax_a_new_figure(name, analysis, record):
    import matplotlib.pyplot as plt

    call, _ = _calls(analysis, record)[name]
    before = set(plt.get_fignums())
    art = call(None)
    try:
        assert art["ax"].figure.number not in before
    finally:
        plt.close(art["ax"].figure)


@pytest.mark.parametrize("name", ["road_psd_plot", "frf_plot", "speed_plot", "comfort_plot",
                                  "pavement_plot", "running_rms_plot", "weighted_psd_plot"])
def test_legend_does_not_cover_the_data(name, analysis, record):
    call, _ = _calls(analysis, record)[name]
    fig = Figure(figsize=(7.0, 4.0), layout="constrained")
    art = call(fig.add_subplot())
    fig.canvas.draw()
    legend = art["legend"]
    assert legend is not None
    box, axes_box = legend.get_window_extent(), art["ax"].get_window_extent()
    assert not box.overlaps(axes_box), (box, axes_box)


@pytest.mark.parametrize("values", [[0.05, 3.0], [0.3, 0.33], [0.1, 0.2]])
def test_comfort_band_labels_do_not_collide(values):
    """The Annex C band names in the margin never overlap (they overprinted before)."""
    fig = Figure(figsize=(8.0, 3.0), layout="constrained")
    art = rp.comfort_plot([50, 100], {"case": values}, ax=fig.add_subplot())
    fig.canvas.draw()
    boxes = sorted((t.get_window_extent() for t in art["band_labels"].values()),
                   key=lambda b: b.y0)
    assert len(boxes) >= 2
    for low, high in itertools.pairwise(boxes):
        assert low.y1 <= high.y0 + 0.5, (low, high)
    names = [name for _, name in COMFORT_SCALE]
    assert set(art["band_labels"]) <= set(names)


@pytest.mark.parametrize("wishes, gap", [([0.5, 0.51, 0.52], 0.1), ([0.0, 0.0, 0.0, 1.0], 0.2),
                                         ([0.9, 0.95, 0.99], 0.15), ([0.3], 0.5)])
def test_spread_keeps_order_gap_and_bounds(wishes, gap):
    """Against the constrained least-squares optimum from scipy (SLSQP)."""
    from scipy.optimize import minimize

    out = rp.spread(wishes, gap)
    w = np.sort(wishes)
    cons = [{"type": "ineq", "fun": lambda y, i=i: y[i + 1] - y[i] - gap}
            for i in range(len(w) - 1)]
    best = minimize(lambda y: np.sum((y - w) ** 2), w, constraints=cons,
                    bounds=[(0.0, 1.0)] * len(w), method="SLSQP", options={"ftol": 1e-12})
    np.testing.assert_allclose(np.sort(out), best.x, atol=1e-6)
    order = np.argsort(wishes, kind="stable")
    s = out[order]
    assert np.all(np.diff(s) >= gap - 1e-9)
    assert s[0] >= -1e-9 and s[-1] <= 1.0 + 1e-9
    if len(wishes) == 1:
        assert out[0] == wishes[0]


def test_spread_leaves_points_far_enough_apart_alone():
    np.testing.assert_array_equal(rp.spread([0.1, 0.5, 0.9], 0.2), [0.1, 0.5, 0.9])


@pytest.mark.parametrize("unit, psd, frf", [("m/s^2", "(m/s²)²/Hz", "(m/s²)/m"),
                                            ("N", "N²/Hz", "N/m"), ("rad/s^2",
                                                                    "(rad/s²)²/Hz",
                                                                    "(rad/s²)/m")])
def test_unit_strings(unit, psd, frf):
    assert rp.psd_unit(unit) == psd and rp.frf_unit(unit) == frf


def test_group_by_unit_puts_one_unit_per_axes(analysis):
    groups = rp.group_by_unit(list(analysis.spectrum.labels), analysis.spectrum.units)
    for members in groups.values():
        assert len({analysis.spectrum.units[m] for m in members}) == 1
    assert sorted(m for ms in groups.values() for m in ms) == sorted(analysis.spectrum.labels)


def test_frf_of_outputs_of_two_units_is_refused(analysis):
    fig = Figure()
    with pytest.raises(ValueError, match="outputs"):
        rp.frf_plot(analysis, ["body.accel", "tire.W.force"], ax=fig.add_subplot())


def test_weighted_psd_plot_cuts_the_welch_floor_and_accepts_records(record):
    """A clean sine's Welch floor lies 30+ decades down; the axis shows 10 below the peak.
    A bare record is analysed with the weighting asked for (same curve as the result's)."""
    from randvib.comfort import Record

    t = np.arange(0.0, 30.0, 1.0 / 200.0)
    clean = evaluate(np.sin(2 * np.pi * 4.0 * t), 200.0)
    art = rp.weighted_psd_plot(clean, ax=Figure().add_subplot())
    lo, hi = art["ax"].get_ylim()
    assert hi / lo == pytest.approx(3e10, rel=1e-9)
    assert np.nanmin(art["psd"].get_ydata()) >= lo
    rec = Record(np.sin(2 * np.pi * 4.0 * t), fs=200.0)
    art2 = rp.weighted_psd_plot(rec, ax=Figure().add_subplot(), weighting="Wd")
    assert art2["weighted"].get_label().startswith("Wd-weighted")
    with pytest.raises(TypeError, match="result: expected"):
        rp.weighted_psd_plot([1.0, 2.0])

