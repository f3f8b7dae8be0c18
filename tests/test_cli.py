"""Command line and README: the two documented commands stay true."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

import randvib as rv
from randvib.cli import default_report, main

ROOT = Path(__file__).resolve().parents[1]


def test_readme_has_exactly_two_commands_and_ci_runs_the_test_one():
    readme = (ROOT / "README.md").read_text()
    blocks = re.findall(r"```bash\n(.*?)```", readme, flags=re.S)
    assert len(blocks) == 2
    main_cmd, test_cmd = (b.strip() for b in blocks)
    assert "randvib report" in main_cmd
    assert "pytest" in test_cmd
    assert test_cmd in (ROOT / ".ci" / "run").read_text()


def test_report_prints_ride_indices(capsys):
    assert main(["report"]) == 0
    out = capsys.readouterr().out
    assert "ISO 2631-1" in out and "DLC" in out
    for cls in ("B", "C", "D"):
        assert re.search(rf"^\s+{cls}\s+108\s", out, flags=re.M)


def test_report_numbers_equal_python_api(capsys):
    first = default_report().results[0]
    res = rv.analyze(rv.vehicles.full_car(), rv.road.ISO8608("B", n_min=0.011, n_max=2.83),
                     36 / 3.6, coherence=rv.road.Isotropic())
    assert first.weighted_accel_rms == pytest.approx(rv.ride_indices(res).weighted_accel_rms,
                                                     rel=1e-12)


def test_models_lists_every_model(capsys):
    assert main(["models"]) == 0
    out = capsys.readouterr().out
    for name in rv.vehicles.MODELS:
        assert f"{name}:" in out


def test_version_and_help():
    run = subprocess.run([sys.executable, "-m", "randvib.cli", "--version"],
                         capture_output=True, text=True, check=True)
    assert run.stdout.strip() == f"randvib {rv.__version__}"
    for cmd in ([], ["report"], ["models"]):
        r = subprocess.run([sys.executable, "-m", "randvib.cli", *cmd, "--help"],
                           capture_output=True, text=True)
        assert r.returncode == 0 and "usage" in r.stdout
