"""Command line and README: the documented commands, exit codes, and no output on error."""

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import randvib as rv
from randvib.cli import main

ROOT = Path(__file__).resolve().parents[1]

GOOD = """
[vehicle]
model = "quarter_car"
[road]
model = "ISO8608"
classes = ["C"]
n_min = 0.011
n_max = 2.83
[analysis]
speed_kmh = [60]
"""


def test_readme_has_exactly_two_commands_and_ci_runs_the_test_one():
    readme = (ROOT / "README.md").read_text()
    blocks = re.findall(r"```bash\n(.*?)```", readme, flags=re.S)
    assert len(blocks) == 2
    main_cmd, test_cmd = (b.strip() for b in blocks)
    assert "randvib report" in main_cmd
    assert "pytest" in test_cmd
    assert test_cmd in (ROOT / ".ci" / "run").read_text()


def test_report_on_a_spec(tmp_path, capsys):
    spec = tmp_path / "spec.toml"
    spec.write_text(GOOD)
    out = tmp_path / "out"
    assert main(["report", str(spec), "-o", str(out)]) == 0
    text = capsys.readouterr().out
    assert "Report written to" in text and "class C" in text
    data = json.loads((out / "results.json").read_text())
    api = rv.ride_indices(rv.vehicles.quarter_car(),
                          rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 60 / 3.6)
    assert data["cases"][0]["indices"]["dlc"]["W"] == api.dlc["W"]
    # running again replaces the previous report
    assert main(["report", str(spec), "-o", str(out)]) == 0


BAD = {
    "unknown model": (GOOD.replace("quarter_car", "hovercraft"), "vehicle.model"),
    "unknown key": (GOOD + "colour = 'red'\n", "analysis.colour: unknown key"),
    "negative stiffness": (GOOD.replace('model = "quarter_car"',
                                        'model = "quarter_car"\n[vehicle.parameters]\nks = -5'),
                           "vehicle.parameters.ks: must be > 0, got -5"),
    "missing road": ("[vehicle]\nmodel = 'quarter_car'\n", "road: missing"),
    "non-numeric": (GOOD.replace("[60]", "['fast']"), "analysis.speed_kmh: must be a number"),
    "malformed TOML": (GOOD + "[analysis\n", "malformed TOML"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_specs_exit_2_with_one_line_and_no_output(case, tmp_path):
    text, message = BAD[case]
    spec = tmp_path / "spec.toml"
    spec.write_text(text)
    out = tmp_path / "out"
    run = subprocess.run([sys.executable, "-m", "randvib.cli", "report", str(spec), "-o",
                          str(out)], capture_output=True, text=True)
    assert run.returncode == 2
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0] and "spec.toml" in lines[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["spec.toml"]


def test_sweep_command(tmp_path, capsys):
    spec = tmp_path / "s.toml"
    spec.write_text(GOOD + "\n[sweep]\nindices = ['dlc.W']\n[sweep.parameters]\n"
                           "cs = [5e3, 15e3]\n")
    assert main(["sweep", str(spec), "-o", str(tmp_path / "sw")]) == 0
    assert "2 designs" in capsys.readouterr().out
    assert (tmp_path / "sw" / "sweep.csv").read_text().startswith("cs,dlc.W")
    assert (tmp_path / "sw" / "dlc_W.png").exists()
    spec.write_text(GOOD)
    assert main(["sweep", str(spec), "-o", str(tmp_path / "sw2")]) == 2
    assert not (tmp_path / "sw2").exists()
    # a directory that is not a randvib output is never replaced
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("keep")
    spec.write_text(GOOD + "\n[sweep]\nindices = ['dlc.W']\n[sweep.parameters]\ncs = [5e3]\n")
    assert main(["sweep", str(spec), "-o", str(tmp_path / "mine")]) == 2
    assert (tmp_path / "mine" / "notes.txt").read_text() == "keep"


def test_sweep_command_over_speeds(tmp_path, capsys):
    """``speed_kmh = [...]`` adds the speed axis: 2 dampers x 3 speeds, a contour plot."""
    spec = tmp_path / "s.toml"
    spec.write_text(GOOD + "\n[sweep]\nindices = ['dlc.W']\nspeed_kmh = [36, 72, 108]\n"
                           "[sweep.parameters]\ncs = [5e3, 15e3]\n")
    assert main(["sweep", str(spec), "-o", str(tmp_path / "sw")]) == 0
    assert "6 designs on class C at 3 speeds 36–108 km/h" in capsys.readouterr().out
    lines = (tmp_path / "sw" / "sweep.csv").read_text().splitlines()
    assert lines[0] == "cs,speed,dlc.W" and len(lines) == 7
    # the API at 108 km/h on its own default grid (another design's: agrees to 1e-3)
    api = rv.ride_indices(rv.vehicles.quarter_car(cs=15e3),
                          rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 30.0)
    assert float(lines[-1].split(",")[2]) == pytest.approx(api.dlc["W"], rel=1e-3)
    assert (tmp_path / "sw" / "dlc_W.png").exists()


def test_models_lists_every_model(capsys):
    assert main(["models"]) == 0
    out = capsys.readouterr().out
    for name in rv.vehicles.MODELS:
        assert f"{name}:" in out


def test_version_and_help():
    run = subprocess.run([sys.executable, "-m", "randvib.cli", "--version"],
                         capture_output=True, text=True, check=True)
    assert run.stdout.strip() == f"randvib {rv.__version__}"
    for cmd in ([], ["report"], ["sweep"], ["models"]):
        r = subprocess.run([sys.executable, "-m", "randvib.cli", *cmd, "--help"],
                           capture_output=True, text=True)
        assert r.returncode == 0 and "usage" in r.stdout


def test_readme_python_examples_run(tmp_path, monkeypatch):
    """The README's tour is executed as written (one namespace, in order)."""
    import warnings

    readme = (ROOT / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", readme, flags=re.S)
    assert len(blocks) >= 2
    monkeypatch.chdir(tmp_path)
    ns: dict = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rv.warnings.RandvibWarning)
        for block in blocks:
            exec(compile(block, "README.md", "exec"), ns)
    assert ns["ri"].dlc and ns["crossing"].dif() > 0 and ns["table"].shape == (3, 3)


def test_sweep_with_one_value_axes_writes_its_results(tmp_path, capsys):
    """Reproduction: ``speed_kmh = [36.0]`` crashed after computing and lost the results."""
    spec = tmp_path / "s.toml"
    spec.write_text(GOOD + "\n[sweep]\nindices = ['dlc.W']\nspeed_kmh = [36.0]\n"
                           "[sweep.parameters]\ncs = [5e3, 15e3]\nks = [1e6]\n")
    assert main(["sweep", str(spec), "-o", str(tmp_path / "sw")]) == 0
    lines = (tmp_path / "sw" / "sweep.csv").read_text().splitlines()
    assert lines[0] == "cs,ks,speed,dlc.W" and len(lines) == 3
    api = rv.ride_indices(rv.vehicles.quarter_car(cs=5e3),
                          rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 10.0)
    assert float(lines[1].split(",")[3]) == pytest.approx(api.dlc["W"], rel=1e-3)
    assert (tmp_path / "sw" / "dlc_W.png").exists()


@pytest.mark.parametrize("argv, message", [
    (["sweep", "SPEC", "--workers", "0"], "--workers: must be between 1 and"),
    (["sweep", "SPEC", "--workers", "100000"], "--workers: must be between 1 and"),
    (["sweep", "SPEC", "--workers", "two"], "argument -j/--workers: invalid int value"),
    (["report", "SPEC", "--colour"], "unrecognized arguments: --colour"),
    (["report", "/nonexistent/spec.toml"], "cannot read the spec"),
])
def test_cli_failures_are_one_line_exit_2(argv, message, tmp_path):
    spec = tmp_path / "s.toml"
    spec.write_text(GOOD + "\n[sweep]\nindices = ['dlc.W']\n[sweep.parameters]\ncs = [5e3]\n")
    argv = [str(spec) if a == "SPEC" else a for a in argv]
    run = subprocess.run([sys.executable, "-m", "randvib.cli", *argv, "-o",
                          str(tmp_path / "out")], capture_output=True, text=True)
    assert run.returncode == 2
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0], run.stderr
    assert not (tmp_path / "out").exists()


def test_reproduction_a_grid_above_the_road_band_is_an_error_not_comfort(tmp_path):
    """Reproduction: f_min = 100, f_max = 200 reported every case 'not uncomfortable'."""
    spec = tmp_path / "s.toml"
    spec.write_text(GOOD + "f_min = 100.0\nf_max = 200.0\n")
    run = subprocess.run([sys.executable, "-m", "randvib.cli", "report", str(spec), "-o",
                          str(tmp_path / "out")], capture_output=True, text=True)
    assert run.returncode == 2
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and "lies outside the road's band" in lines[0]
    assert not (tmp_path / "out").exists()


@pytest.mark.skipif(hasattr(os, "geteuid") and os.geteuid() == 0,
                    reason="root writes into read-only folders")
def test_an_unwritable_folder_is_one_line_before_computing(tmp_path):
    locked = tmp_path / "locked"
    locked.mkdir()
    locked.chmod(0o500)
    try:
        spec = tmp_path / "s.toml"
        spec.write_text(GOOD)
        run = subprocess.run([sys.executable, "-m", "randvib.cli", "report", str(spec), "-o",
                              str(locked / "out")], capture_output=True, text=True)
        assert run.returncode == 2 and len(run.stderr.strip().splitlines()) == 1
        assert "not writable" in run.stderr or "cannot" in run.stderr
    finally:
        locked.chmod(0o700)


# --- randvib comfort on a measured record ---------------------------------------------------

def _sine_csv(path, A=1.2, f0=4.0, T=40.0, fs=400.0, header="time [s],seat_z,floor_z"):
    t = np.arange(0.0, T, 1.0 / fs)
    a = A * np.sin(2 * np.pi * f0 * t)
    rows = [header] if header else []
    rows += [f"{ti:.6f},{ai:.9f},{0.5 * ai:.9f}" for ti, ai in zip(t, a, strict=True)]
    path.write_text("\n".join(rows) + "\n")
    return path


def _last_json(text):
    return json.loads(text.strip().splitlines()[-1])


@pytest.mark.parametrize("weighting", ["Wk", "Wd"])
def test_comfort_command_on_a_sine_record_against_closed_forms(tmp_path, capsys, weighting):
    """A 4 Hz sine of amplitude A for T s: a_w = |W(4 Hz)| A / sqrt 2 and VDV = |W(4 Hz)| A
    (3T/8)^¼ (the integral of sin⁴ over whole periods is 3T/8) within 1 % (ISO 2631-1
    clauses 6.1, 6.3.2); MTVV about a_w and crest factor about sqrt 2 (6.3.1, 6.2.1)."""
    from randvib.iso2631 import weighting as iso_weighting

    A, T = 1.2, 40.0
    csv_file = _sine_csv(tmp_path / "ride.csv", A=A, T=T)
    assert main(["comfort", str(csv_file), "--column", "seat_z", "--weighting", weighting,
                 "--json"]) == 0
    res = _last_json(capsys.readouterr().out)
    assert {"a_w", "vdv", "mtvv", "crest_factor", "duration_s"} <= set(res)
    W4 = abs(iso_weighting(weighting, 4.0))
    assert res["a_w"] == pytest.approx(W4 * A / np.sqrt(2), rel=0.01)
    assert res["vdv"] == pytest.approx(W4 * A * (3 * T / 8) ** 0.25, rel=0.01)
    # the running RMS over whole periods is a_w and the steady peak sqrt 2 a_w; the IIR
    # filters' start-up transient (the record starts from rest) lifts the first second and
    # the peak: measured +3 % (Wk) and +22 % (Wd, its 0.4 Hz poles settle slowly) in the
    # crest factor, +4 % (Wd) in the MTVV
    assert res["a_w"] * 0.99 <= res["mtvv"] <= 1.06 * res["a_w"]
    assert np.sqrt(2) * 0.99 <= res["crest_factor"] <= 1.25 * np.sqrt(2)
    assert res["duration_s"] == pytest.approx(T, rel=1e-9)


def test_comfort_command_writes_the_page_and_json(tmp_path, capsys):
    csv_file = _sine_csv(tmp_path / "ride.csv", header=None)
    out = tmp_path / "out"
    assert main(["comfort", str(csv_file), "--fs", "400", "--column", "1", "--duration-h", "2",
                 "-o", str(out)]) == 0
    text = capsys.readouterr().out
    assert "weighted RMS a_w" in text and "Comfort report written to" in text
    data = json.loads((out / "comfort.json").read_text())
    assert data["duration_h"] == 2.0 and data["evdv"] == pytest.approx(
        1.4 * data["a_w"] * (2 * 3600.0) ** 0.25, rel=1e-12)      # clause 6.3.2
    html = (out / "comfort.html").read_text()
    assert html.count("<img ") == 2 and "Running RMS" in html and "Weighted acceleration PSD" \
        in html and "<style>" in html and "Annex B" in html
    for head in re.findall(r"<th(?:\s[^>]*)?>(.*?)</th>", html):
        assert head                                   # no empty column heading
    # the --json numbers are the file's numbers
    assert main(["comfort", str(csv_file), "--fs", "400", "--column", "1", "--json"]) == 0
    assert _last_json(capsys.readouterr().out)["a_w"] == data["a_w"]


def test_comfort_crest_factor_over_9_asks_for_the_additional_methods(tmp_path, capsys):
    """ISO 2631-1 clause 6.2.1: beyond a crest factor of 9 the basic method is not enough
    (clause 6.3: running RMS / MTVV and VDV)."""
    fs, T = 400.0, 60.0
    t = np.arange(0.0, T, 1.0 / fs)
    a = 0.05 * np.sin(2 * np.pi * 4.0 * t)
    a[(t > 30.0) & (t < 30.25)] += 8.0 * np.sin(2 * np.pi * 4.0 * t[(t > 30.0) & (t < 30.25)])
    path = tmp_path / "shock.csv"
    path.write_text("t,a\n" + "\n".join(f"{ti:.6f},{ai:.9f}" for ti, ai in zip(t, a,
                                                                               strict=True)))
    assert main(["comfort", str(path), "--json"]) == 0
    res = _last_json(capsys.readouterr().out)
    assert res["crest_factor"] > 9 and res["basic_method_sufficient"] is False
    assert "6.3" in res["evaluation"]


@pytest.mark.parametrize("argv, message", [
    (["--column", "nope"], "--column: "),
    ([], "choose one with --column"),              # two data columns: which one?
    (["--duration-h", "30"], "--duration-h: "),
    (["--fs", "-1"], "--fs: "),
    (["--template", "x.html"], "--template: "),
])
def test_comfort_bad_options_are_one_line_exit_2(tmp_path, argv, message):
    csv_file = _sine_csv(tmp_path / "ride.csv", T=5.0)
    r = subprocess.run([sys.executable, "-m", "randvib.cli", "comfort", str(csv_file), *argv],
                       capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("randvib: error: ") and message in lines[0]


# --- progress on stderr, silenced by -q ------------------------------------------------------

def _stage_lines(text):
    return [ln for ln in text.splitlines() if ln.startswith("randvib: ")
            and not ln.startswith(("randvib: warning", "randvib: error"))]


@pytest.mark.parametrize("command", ["report", "comfort", "sweep"])
def test_progress_lines_on_stderr_and_q_silences_them(command, tmp_path, capsys):
    spec = tmp_path / "spec.toml"
    spec.write_text(GOOD + "[sweep]\nparameters = { cs = [1000.0, 2000.0] }\n")
    argv = [command, str(spec), "-o", str(tmp_path / "out")]
    if command == "comfort":
        argv[1:2] = [str(_sine_csv(tmp_path / "ride.csv", T=5.0)), "--column", "seat_z"]
    assert main([*argv, "--progress"]) == 0
    err = capsys.readouterr().err
    stages = _stage_lines(err)
    first = {"report": "randvib: analysing 1 cases", "comfort": "randvib: reading",
             "sweep": "randvib: sweeping 2 designs"}[command]
    assert stages and stages[0].startswith(first), err
    if command == "report":
        assert "randvib: drawing the figures" in stages and \
            stages[-1] == "randvib: writing the report"
    assert main([*argv, "--progress", "-q"]) == 0
    err = capsys.readouterr().err
    assert _stage_lines(err) == [] and "it/s" not in err          # no tqdm bar either
    assert main(argv) == 0                     # stderr not a terminal: no stage lines
    assert _stage_lines(capsys.readouterr().err) == []


def test_report_template_option_and_a_bad_template_before_computing(tmp_path, capsys):
    spec = tmp_path / "spec.toml"
    spec.write_text(GOOD)
    tpl = tmp_path / "mine.html"
    tpl.write_text("{% extends 'base.html' %}{% block body %}<p>{{ summary.n_cases }} case"
                   "</p>{% endblock %}")
    out = tmp_path / "out"
    assert main(["report", str(spec), "-o", str(out), "--template", str(tpl)]) == 0
    assert "<p>1 case</p>" in (out / "report.html").read_text()
    bad = tmp_path / "bad.html"
    bad.write_text("{% for %}")
    capsys.readouterr()
    assert main(["report", str(spec), "-o", str(tmp_path / "out2"), "--template",
                 str(bad)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--template: " in err[0] and "bad.html" in err[0]
    assert not (tmp_path / "out2").exists()


def test_default_report_command_is_fast(tmp_path, capsys):
    """`randvib report` on the built-in default: 15 cases, every figure, well under the 5 s
    target on an idle machine (3 s measured; bounded loosely here for a loaded CI host)."""
    import time

    t0 = time.perf_counter()
    assert main(["report", "-o", str(tmp_path / "rep")]) == 0
    elapsed = time.perf_counter() - t0
    out = capsys.readouterr().out
    assert "all 15 cases within the model's validity" in out
    assert elapsed < 20.0


def test_comfort_template_replaces_the_page(tmp_path, capsys):
    csv_file = _sine_csv(tmp_path / "ride.csv", T=5.0)
    tpl = tmp_path / "mine.html"
    tpl.write_text("{% extends 'base.html' %}{% block body %}<p>a_w {{ results.a_w | round(3) }}"
                   " m/s²; {{ figures | length }} figures</p>{% endblock %}")
    out = tmp_path / "out"
    assert main(["comfort", str(csv_file), "--column", "seat_z", "-o", str(out), "--template",
                 str(tpl)]) == 0
    html = (out / "comfort.html").read_text()
    a_w = json.loads((out / "comfort.json").read_text())["a_w"]
    assert f"<p>a_w {round(a_w, 3)} m/s²; 2 figures</p>" in html
