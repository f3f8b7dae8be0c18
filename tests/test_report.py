"""Reports: end-to-end on the default and every example; JSON = Python API; the summary flags
exactly the cases over the thresholds; figures in absolute units with labelled axes; atomic
writes; user templates; a measured road; rendered in a real (headless) browser."""

import json
import re
from pathlib import Path

import numpy as np
import pytest
from headless import probe_images, screenshot
from scipy import stats

import randvib as rv
from randvib._atomic import OutputError
from randvib.report import build_report, render_html, write_report
from randvib.specs import DEFAULT_SPEC, load_spec, parse_spec
from randvib.warnings import VarianceTruncationWarning

EXAMPLES = sorted((Path(__file__).resolve().parents[1] / "examples").glob("*.toml"))
ISO_BAND = {"n_min": 0.011, "n_max": 2.83}


@pytest.fixture(scope="module")
def default_report():
    return build_report(parse_spec(DEFAULT_SPEC, source="<default>"))


@pytest.fixture(scope="module")
def default_report_dir(tmp_path_factory, default_report):
    out = tmp_path_factory.mktemp("rep") / "default"
    write_report(default_report.spec, out, report=default_report)
    return out


def test_default_report_files_and_json_equal_python_api(default_report_dir):
    out = default_report_dir
    for name in ("report.html", "results.json", "ride_indices.csv", "modes.csv"):
        assert (out / name).stat().st_size > 0
    res = json.loads((out / "results.json").read_text())
    assert res["randvib_version"] == rv.__version__
    # recompute one case with the public API
    case = next(c for c in res["cases"] if c["road"] == "class B" and round(c["speed_kmh"]) == 80)
    car = rv.vehicles.passenger_car()
    api = rv.ride_indices(car, rv.road.ISO8608("B", **ISO_BAND), speed=80 / 3.6,
                          coherence=rv.road.Isotropic())
    assert case["indices"]["weighted_accel_rms"] == api.weighted_accel_rms
    assert case["indices"]["dlc"] == api.dlc
    assert res["vehicle"]["modes"][0]["frequency_hz"] == pytest.approx(
        car.modes().frequency_hz[0], rel=1e-12)
    assert res["vehicle"]["model"] == "passenger_car"
    assert "Ikenaga" in res["vehicle"]["source"]
    html = (out / "report.html").read_text()
    assert html.count("<img ") == 7 and "ISO 2631-1" in html and rv.__version__ in html
    assert "Ikenaga" in html and "<script" not in html      # no test-only code in the page


def test_default_example_is_a_plausible_passenger_car(default_report):
    """Issue 14: the default reads like a car a ride engineer knows — every case inside the
    validity, a_v between 'not uncomfortable' and 'fairly uncomfortable' (ISO 2631-1
    Annex C), body modes near 1–1.5 Hz and wheel hop near 11 Hz."""
    cases = default_report.cases
    assert len(cases) == 15 and not default_report.flagged
    assert {c.comfort for c in cases} <= {"not uncomfortable", "a little uncomfortable",
                                          "fairly uncomfortable"}
    f = sorted(m["frequency_hz"] for m in default_report.modes)
    assert 0.8 < f[0] and f[2] < 2.0 and 9.0 < f[3] and f[-1] < 14.0
    a_v = [c.comfort_value for c in cases]
    assert 0.05 < min(a_v) and max(a_v) < 1.25


def _over_thresholds(case, th):
    """The independent verdict: max DLC, max lift-off Phi(-1/DLC) and the stroke exceedance
    2 Phi(-L/sigma) from the raw indices, against the thresholds."""
    ri = case.indices
    dlc = max(ri.dlc.values())
    liftoff = stats.norm.cdf(-1.0 / dlc)
    over = dlc > th["max_dlc"] or liftoff > th["max_liftoff_probability"]
    if th.get("stroke_limit"):
        sigma = max(ri.stroke_rms.values())
        over |= 2 * stats.norm.sf(th["stroke_limit"] / sigma) > th["max_stroke_exceedance"]
    return over


def _summary_rows(html):
    table = re.search(r'<table class="summary">(.*?)</table>', html, flags=re.S).group(1)
    rows = re.findall(r"<tr( class=\"flagged\")?[^>]*>(.*?)</tr>", table.split("<tbody>")[1],
                      flags=re.S)
    out = []
    for flagged, body in rows:
        cells = re.findall(r"<td[^>]*>(.*?)</td>", body, flags=re.S)
        out.append(((cells[0], int(cells[1])), bool(flagged)))
    return out


STRICT = DEFAULT_SPEC.replace("max_dlc = 0.333", "max_dlc = 0.2").replace(
    "max_liftoff_probability = 1e-3", "max_liftoff_probability = 1e-5")


STROKE = DEFAULT_SPEC.replace("stroke_limit = 0.08", "stroke_limit = 0.04")


@pytest.mark.parametrize("source", ["default", "strict", "stroke", "full_car.toml"])
def test_summary_flags_exactly_the_cases_over_the_thresholds(source, default_report):
    if source == "default":
        report = default_report
    elif source == "strict":          # DLC 0.244-0.300 and lift-off 2e-5 of class C flagged
        report = build_report(parse_spec(STRICT), figures=False)
    elif source == "stroke":          # a 40 mm travel limit: the rough-road cases flagged
        report = build_report(parse_spec(STROKE), figures=False)
    else:                             # the heavy vehicle: lift-off on rough roads
        report = build_report(load_spec(EXAMPLES[0].with_name(source)), figures=False)
    th = report.results()["thresholds"]
    expected = {(c.road, round(c.speed_kmh)) for c in report.cases if _over_thresholds(c, th)}
    if source == "strict":
        assert expected == {("class C", 80), ("class C", 100), ("class C", 120)}
    elif source == "stroke":
        assert expected and all(road != "class A" for road, _ in expected)
        assert all(any("stroke" in f for f in c.validity.flags) for c in report.flagged)
    elif source != "default":
        assert expected
    html = render_html(report)
    rows = _summary_rows(html)
    assert len(rows) == len(report.cases)
    assert {key for key, flagged in rows if flagged} == expected
    data = report.results()
    assert {(f["road"], round(f["speed_kmh"])) for f in data["flagged"]} == expected
    assert {(c["road"], round(c["speed_kmh"])) for c in data["cases"]
            if not c["validity"]["valid"]} == expected
    verdict = re.search(r'<div class="verdict[^"]*">(.*?)</div>', html, flags=re.S).group(1)
    if expected:
        assert f"{len(expected)} of {len(report.cases)} cases lie outside" in verdict
    else:
        assert f"All {len(report.cases)} cases lie within" in verdict


def _has_unit(label: str) -> bool:
    return re.search(r"\[[^\]]+\]", label) is not None


def test_every_figure_axis_has_a_label_with_a_unit(default_report):
    """Asserted on the matplotlib figures the page embeds (the wheel axis of the bar chart is
    categorical)."""
    figs = default_report.figures
    assert {"road_psd", "frf", "response_psd", "comfort", "validity", "wheel_loads",
            "rms_vs_speed"} <= set(figs)
    n_axes = 0
    for name, fig in figs.items():
        for ax in fig.figure.axes:
            if not ax.get_visible():
                continue
            n_axes += 1
            assert _has_unit(ax.get_ylabel()), (name, ax.get_ylabel())
            assert _has_unit(ax.get_xlabel()) or ax.get_xlabel() == "wheel", (name,
                                                                               ax.get_xlabel())
        assert fig.data_uri().startswith("data:image/svg+xml;base64,")     # vector
    assert n_axes >= 14


def test_spectra_figures_are_absolute_log_log_without_normalisation(default_report):
    """The plotted curves are the API's FRF magnitudes and PSDs in their own units."""
    ref = default_report.reference
    res = ref.analysis
    car = default_report.spec.vehicle
    H = car.frf(res.f, method="reference")          # stacked solves, not the modal path
    psd_axes = default_report.figures["response_psd"].figure.axes
    frf_axes = default_report.figures["frf"].figure.axes
    checked = 0
    for ax in psd_axes + frf_axes:
        if not ax.get_visible():
            continue
        assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
        for line in ax.get_lines():
            label = line.get_label()
            x, y = line.get_data()
            want = res.psd(label) if ax in psd_axes else H.magnitude(label, "FL")
            assert np.asarray(x) == pytest.approx(res.f, rel=1e-12)
            ok = np.isfinite(y)
            assert np.asarray(y)[ok] == pytest.approx(np.asarray(want)[ok], rel=1e-9)
            checked += 1
    assert checked >= 8


def test_mode_labels_are_distinct_and_tell_axle_modes_apart(default_report):
    """In-phase / anti-phase names agree with the sign of the left/right wheel amplitudes of
    the mode shape."""
    car = default_report.spec.vehicle
    shapes = np.asarray(car.modes().shapes)
    names = [m["description"] for m in default_report.modes]
    assert len(set(names)) == len(names)
    dof = {d: i for i, d in enumerate(car.dofs)}
    for k, name in enumerate(names):
        for axle, (left, right) in {"front": ("FL", "FR"), "rear": ("RL", "RR")}.items():
            if name.startswith(f"{axle} axle wheel hop"):
                ratio = np.real(shapes[dof[f"wheel.{left}.z"], k]
                                / shapes[dof[f"wheel.{right}.z"], k])
                assert ("in-phase" in name) == (ratio > 0), (name, ratio)
    assert sum("in-phase" in n for n in names) == 2 and sum("anti-phase" in n for n in names) == 2


def test_document_order_units_in_every_column_and_the_spec_last(default_report_dir):
    html = (default_report_dir / "report.html").read_text()
    heads = re.findall(r'<h2 id="(\w+)">', html)
    assert heads[0] == "summary" and heads[1] == "vehicle" and heads[-1] == "spec"
    assert {"roads", "spectra", "comfort", "validity"} <= set(heads)
    assert "exposure_h = 2.0" in html.split('<h2 id="spec">')[1]
    # every numeric column heading carries [unit]; text columns hold no bare numbers
    for table in re.findall(r"<table.*?</table>", html, flags=re.S):
        heads = re.findall(r"<th(?:\s[^>]*)?>(.*?)</th>", table)
        body = table.split("<tbody>")[1]
        for row in re.findall(r"<tr[^>]*>(.*?)</tr>", body, flags=re.S):
            cells = re.findall(r"<td[^>]*>(.*?)</td>", row, flags=re.S)
            for head, cell in zip(heads, cells, strict=True):
                numeric = re.fullmatch(r"[-−]?[\d.]+(e[-+]?\d+)?", cell.strip()) is not None
                if numeric and "unit" not in heads and head not in ("mode", "value"):
                    assert _has_unit(head), (head, cell)
    # ISO 2631-1 beyond a_w: eVDV, Annex B zones, Annex C reactions, We and a_v, clauses
    for text in ("eVDV", "B.1 zone entered", "B.2 zone left", "Annex C", "a_w roll rx (We)",
                 "clause 6.5", "clause 6.3.2", "8.2.2"):
        assert text in html, text
@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_report_on_every_example(path, tmp_path):
    spec = load_spec(path)
    report = build_report(spec)
    out = write_report(spec, tmp_path / "r", report=report)
    data = json.loads((out / "results.json").read_text())
    assert len(data["cases"]) == len(spec.roads) * len(spec.speeds)
    first = data["cases"][0]
    _label, road = spec.roads[0]
    api = rv.ride_indices(rv.analyze(spec.vehicle, road, spec.speeds[0], spec.f,
                                     coherence=spec.coherence))
    assert first["indices"]["weighted_accel_rms"] == pytest.approx(api.weighted_accel_rms,
                                                                  rel=1e-12)


def test_write_is_atomic_on_error(tmp_path, monkeypatch):
    spec = parse_spec(DEFAULT_SPEC)
    report = build_report(spec, figures=False)
    import randvib.report as rep

    def boom(*a, **k):
        raise RuntimeError("disk full")

    monkeypatch.setattr(rep, "render_html", boom)
    with pytest.raises(RuntimeError, match="disk full"):
        write_report(spec, tmp_path / "out", report=report)
    assert list(tmp_path.iterdir()) == []


def test_refuses_to_overwrite_a_foreign_directory(tmp_path):
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "thesis.tex").write_text("precious")
    spec = parse_spec(DEFAULT_SPEC)
    with pytest.raises(OutputError, match="not written by randvib"):
        write_report(spec, tmp_path / "mine", report=build_report(spec, figures=False))
    assert (tmp_path / "mine" / "thesis.tex").read_text() == "precious"
    # with force the report joins the folder; the folder's own file is untouched
    write_report(spec, tmp_path / "mine", report=build_report(spec, figures=False), force=True)
    assert (tmp_path / "mine" / "thesis.tex").read_text() == "precious"
    assert (tmp_path / "mine" / "report.html").exists()


def test_report_renders_in_a_real_browser(default_report_dir, default_report, tmp_path):
    page = default_report_dir / "report.html"
    img = screenshot(page, tmp_path / "page.png", tmp_path / "p1")
    assert img.shape[0] >= 3000 * 0.9 and img.shape[1] >= 1000
    rgb = img[..., :3]
    assert rgb.std() > 0.05                       # not a blank page
    assert (rgb.mean(axis=2) < 0.5).mean() > 0.005  # some dark ink (text, axes)
    total, loaded, widths, _ = probe_images(page, tmp_path / "probe.html", tmp_path / "p2")
    assert total == len(default_report.figures) and loaded == total
    # figures drawn at their size in points (SVG): wider than the 522 px of old PNGs
    assert min(widths) >= 0.9 * 72 * 5.2 and max(widths) >= 72 * 7.5


def test_a_user_template_extending_base_replaces_the_page(tmp_path, default_report):
    tpl = tmp_path / "mine.html"
    tpl.write_text("{% extends 'base.html' %}{% block body %}<h1>Ours: {{ title }}</h1>"
                   "{{ summary.n_cases }} cases; {{ vehicle.name }}{% endblock %}")
    html = render_html(default_report, tpl)
    assert "<h1>Ours: Default example" in html and "15 cases; passenger car" in html
    assert "<style>" in html                      # the base's layout
    bad = tmp_path / "bad.html"
    bad.write_text("line one\n{% if %}\n")
    with pytest.raises(ValueError, match=r"--template: .*bad\.html: line 2"):
        render_html(default_report, bad)
    undefined = tmp_path / "undef.html"
    undefined.write_text("{{ no_such_variable }}")
    with pytest.raises(ValueError, match="--template: .*no_such_variable"):
        render_html(default_report, undefined)


def test_report_on_a_measured_road(tmp_path):
    """A synthesized class C profile written as CSV becomes the road of a report: the profile
    figure and table are there, the estimate is classified C, and the case equals the API's
    analysis on the same MeasuredRoad."""
    prof = rv.road.synthesize(rv.road.ISO8608("C", **ISO_BAND), length=4000.0, dx=0.1, rng=3)
    from randvib.road.formats import write_profile_csv

    write_profile_csv(tmp_path / "road.csv", prof)
    (tmp_path / "spec.toml").write_text(
        "[vehicle]\nmodel = 'quarter_car'\n[road]\nmodel = 'measured'\nfile = 'road.csv'\n"
        "n_min = 0.011\nn_max = 2.83\n[analysis]\nspeed_kmh = [60]\n")
    spec = load_spec(tmp_path / "spec.toml")
    # the grid stops at the covered band (2.83 cycles/m x 16.7 m/s = 47 Hz), where the tire
    # force's tail still holds ~2 % of its variance: said in a warning, kept with the case
    # and in the report's list (build_report records warnings instead of raising them)
    report = build_report(spec)
    assert any("VarianceTruncationWarning: tire.W.force" in w
               for w in report.cases[0].validity.warnings)
    assert any("tire.W.force" in w for w in report.warnings)
    assert {"profile", "road_psd"} <= set(report.figures)
    (m,) = report.measured
    assert m.iso_class == "C" and m.band == (0.011, 2.83)
    html = render_html(report)
    assert "Measured profile" in html and "road.csv" in html
    _label, road = spec.roads[0]
    case = report.cases[0]
    assert case.analysis.f[0] >= 0.011 * 60 / 3.6 * (1 - 1e-9)     # inside the covered band
    with pytest.warns(VarianceTruncationWarning):
        api = rv.ride_indices(rv.analyze(spec.vehicle, road, 60 / 3.6, case.analysis.f))
    assert case.indices.weighted_accel_rms == pytest.approx(api.weighted_accel_rms, rel=1e-12)
    data = report.results()["measured_roads"][0]
    assert data["iso_class"] == "C" and data["band_cycles_per_m"] == [0.011, 2.83]

def test_pavement_runs_with_its_checks_on_and_shows_the_verdict():
    """Reproduction (the report ran the pavement code with its checks off): the pavement
    section carries the checks' verdict, and an undamped beam is refused in the spec."""
    from randvib.specs import SpecError

    text = ("[vehicle]\nmodel = 'quarter_car'\n[road]\nclasses = ['C']\nn_min = 0.011\n"
            "n_max = 2.83\n[analysis]\nspeed_kmh = [72]\n[pavement]\nEI = 2.0e7\n"
            "m = 500.0\nk = 5.0e7\n")
    report = build_report(parse_spec(text + "c = 1.0e5\n"), figures=False)
    pav = report.pavement
    assert pav["verdict"].startswith(("passed", "see the checks"))
    assert isinstance(pav["checks"], list) and np.isfinite(pav["max_std"])
    assert "Numerical checks" in render_html(report)
    with pytest.raises(SpecError, match="pavement.c: must be > 0"):
        parse_spec(text, source="spec.toml")


def test_iso2631_numbers_of_the_report_from_their_definitions(default_report):
    """Every case: a_w of each seat axis = sqrt(integral |W|² G df) of the response PSD
    (Wk for z, We for roll rx and pitch ry: ISO 2631-1 clause 6.1, Annex A); a_v with the
    seat-surface factors of clause 8.2.2 (k_z = 1, k_rx = 0.63 m/rad, k_ry = 0.40 m/rad,
    typed from the standard); eVDV = 1.4 a_w T^¼ for the spec's 2 h (clause 6.3.2)."""
    from randvib.ride import weighting

    def a_w(res, output, name):
        f = res.f
        return np.sqrt(np.trapezoid(np.abs(weighting(name, f)) ** 2 * res.psd(output), f))

    for c in default_report.cases:
        res = c.analysis
        z = a_w(res, "seat.accel", "Wk")
        rx = a_w(res, "body.roll_accel", "We")
        ry = a_w(res, "body.pitch_accel", "We")
        assert c.seat.a_w["z"] == pytest.approx(z, rel=1e-3)
        assert c.seat.a_w["rx"] == pytest.approx(rx, rel=1e-3)
        assert c.seat.a_w["ry"] == pytest.approx(ry, rel=1e-3)
        assert c.comfort_value == pytest.approx(np.sqrt(z ** 2 + (0.63 * rx) ** 2
                                                        + (0.40 * ry) ** 2), rel=1e-3)
        assert c.evdv == pytest.approx(1.4 * c.indices.weighted_accel_rms * 7200.0 ** 0.25,
                                       rel=1e-12)
        assert c.comfort in c.comfort_bands


def test_speeds_read_as_given():
    """108 km/h is 108 in the results (3.6 * 30 was 108.00000000000001 in the CSV), and
    0.1 km/h is not rounded to 0 in a case's name."""
    from randvib.specs import parse_spec

    spec = parse_spec({"vehicle": {"model": "quarter_car"},
                       "road": {"model": "ISO8608", "classes": ["C"], "n_min": 0.011,
                                "n_max": 2.83},
                       "analysis": {"speed_kmh": [0.1, 108.0]}})
    report = build_report(spec, figures=False)
    assert [c.speed_kmh for c in report.cases] == [0.1, 108.0]
    assert [c.name for c in report.cases] == ["class C, 0.1 km/h", "class C, 108 km/h"]
