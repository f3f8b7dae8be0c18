"""Specs: parsing, validation messages that name the key, and the examples."""

from pathlib import Path

import pytest

import randvib as rv
from randvib.specs import DEFAULT_SPEC, SpecError, load_spec, parse_spec

EXAMPLES = sorted((Path(__file__).resolve().parents[1] / "examples").glob("*.toml"))

MINIMAL = """
[vehicle]
model = "quarter_car"
[road]
model = "ISO8608"
classes = ["C"]
"""


def test_default_spec_is_the_documented_example():
    spec = parse_spec(DEFAULT_SPEC)
    assert spec.vehicle_model == "full_car"
    assert [lab for lab, _ in spec.roads] == ["class B", "class C", "class D"]
    assert [round(3.6 * v) for v in spec.speeds] == [36, 54, 72, 90, 108]
    assert isinstance(spec.coherence, rv.road.Isotropic)


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_examples_parse(path):
    spec = load_spec(path)
    assert spec.roads and spec.speeds


def test_parameter_overrides_reach_the_model():
    spec = parse_spec(MINIMAL.replace('model = "quarter_car"',
                                      'model = "quarter_car"\n[vehicle.parameters]\nks = 5e5'))
    assert spec.vehicle.parameters["ks"] == 5e5


@pytest.mark.parametrize("text, match", [
    (MINIMAL.replace("quarter_car", "hovercraft"), r"spec.toml: vehicle.model: unknown model "
                                                   r"'hovercraft'"),
    (MINIMAL + "\n[analysis]\nspeed = 3\n", r"spec.toml: analysis.speed: unknown key"),
    (MINIMAL.replace('model = "quarter_car"', 'model = "quarter_car"\n[vehicle.parameters]\n'
                                              'ks = -5'),
     r"spec.toml: vehicle.parameters.ks: must be > 0, got -5$"),
    ("[vehicle]\nmodel = 'quarter_car'\n", r"spec.toml: road: missing"),
    (MINIMAL.replace('model = "quarter_car"', 'model = "quarter_car"\n[vehicle.parameters]\n'
                                              'ms = "heavy"'),
     r"spec.toml: vehicle.parameters.ms: must be a number, got 'heavy'"),
    (MINIMAL + "\n[analysis\n", r"spec.toml: malformed TOML"),
    (MINIMAL.replace('classes = ["C"]', 'classes = ["Q"]'), r"road.classes: unknown class"),
    (MINIMAL + "\n[analysis]\nspeeds = [0]\n", r"analysis.speeds: must be > 0, got 0"),
    (MINIMAL.replace('model = "ISO8608"', 'model = "ISO8608"\ncoherence = "telepathic"'),
     r"road.coherence: unknown coherence 'telepathic'"),
    (MINIMAL + "\n[analysis]\noutputs = ['body.jerk']\n", r"unknown output 'body.jerk'"),
    (MINIMAL + "\n[sweep]\n[sweep.parameters]\nwings = [1, 2]\n",
     r"sweep.parameters.wings: unknown parameter"),
])
def test_bad_specs_name_the_problem(text, match):
    with pytest.raises(SpecError, match=match):
        parse_spec(text, source="spec.toml")


def test_missing_file():
    with pytest.raises(SpecError, match="cannot read"):
        load_spec("/nonexistent/spec.toml")
