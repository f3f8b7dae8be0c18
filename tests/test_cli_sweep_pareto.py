"""``randvib sweep`` with a design list and a Pareto set: the files equal the API's
``SweepResult.pareto`` on the same sweep, and bad keys are named."""

import csv

import numpy as np
import pytest

import randvib as rv
from randvib.cli import main
from randvib.specs import SpecError, parse_spec

SPEC = """
[vehicle]
model = "quarter_car"
[road]
model = "ISO8608"
classes = ["C"]
n_max = 2.83
[sweep]
indices = ["weighted_accel_rms", "max.dlc", "max.stroke_rms"]
{extra}
[sweep.{table}]
cs = [8000.0, 10000.0, 12000.0, 16000.0, 24000.0, 32000.0]
ks = [4e5, 6e5, 8e5, 1e6, 1.2e6, 1.6e6]
"""


def _rows(path):
    lines = [line for line in open(path) if not line.startswith("#")]
    return list(csv.DictReader(lines))


@pytest.mark.parametrize("table", ["designs", "parameters"])
def test_pareto_files_equal_the_api(table, tmp_path, capsys):
    extra = 'pareto = ["weighted_accel_rms", "max.dlc"]\nwhere = ["max.stroke_rms <= 0.02"]'
    spec_file = tmp_path / "s.toml"
    spec_file.write_text(SPEC.format(table=table, extra=extra))
    assert main(["sweep", str(spec_file), "-o", str(tmp_path / "out"), "-q"]) == 0
    assert "Pareto set of weighted_accel_rms, max.dlc" in capsys.readouterr().out
    grid = {"cs": [8000.0, 10000.0, 12000.0, 16000.0, 24000.0, 32000.0],
            "ks": [4e5, 6e5, 8e5, 1e6, 1.2e6, 1.6e6]}
    road = rv.road.ISO8608("C", n_max=2.83)
    kw = {"designs": grid} if table == "designs" else {"parameters": grid}
    api = rv.sweep("quarter_car", road=road, speed=20.0,
                   indices=["weighted_accel_rms", "max.dlc", "max.stroke_rms"], **kw)
    front = api.pareto("weighted_accel_rms", "max.dlc", where=["max.stroke_rms <= 0.02"])
    rows = _rows(tmp_path / "out" / "pareto.csv")
    assert len(rows) == len(front) >= 1
    np.testing.assert_allclose([float(r["weighted_accel_rms"]) for r in rows],
                               front.column("weighted_accel_rms"), rtol=1e-12)
    assert all(float(r["max.stroke_rms"]) <= 0.02 for r in rows)
    assert (tmp_path / "out" / "pareto.png").stat().st_size > 1000
    n = 6 if table == "designs" else 36
    assert len(_rows(tmp_path / "out" / "sweep.csv")) == n


@pytest.mark.parametrize("table,extra,match", [
    ("designs", 'pareto = ["weighted_accel_rms"]', "two or more indices"),
    ("designs", 'pareto = ["weighted_accel_rms", "max.vdv"]', "not among sweep.indices"),
    ("designs", 'where = ["max.dlc <= 0.3"]', "give sweep.pareto too"),
    ("designs", 'pareto = ["weighted_accel_rms", "max.dlc"]\nwhere = ["max.dlc << 0.3"]',
     "sweep.where"),
    ("designs", 'pareto = ["weighted_accel_rms", "max.dlc"]\nwhere = ["body_frequency <= 2"]',
     "not among sweep.indices"),
])
def test_bad_sweep_keys_are_named(table, extra, match):
    with pytest.raises(SpecError, match=match):
        parse_spec(SPEC.format(table=table, extra=extra), source="s.toml")


def test_design_lists_need_equal_lengths_and_not_both():
    text = SPEC.format(table="designs", extra="").replace("1.6e6]", "1.6e6, 2e6]")
    with pytest.raises(SpecError, match="one value per design"):
        parse_spec(text, source="s.toml")
    both = SPEC.format(table="designs", extra="") + "[sweep.parameters]\ncs = [1e4]\n"
    with pytest.raises(SpecError):
        parse_spec(both, source="s.toml")
