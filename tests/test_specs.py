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
    assert spec.vehicle_model == "passenger_car"
    assert [lab for lab, _ in spec.roads] == ["class A", "class B", "class C"]
    assert [round(3.6 * v) for v in spec.speeds] == [30, 50, 80, 100, 120]
    assert isinstance(spec.coherence, rv.road.Isotropic)
    assert spec.validity == {"max_dlc": 0.333, "max_liftoff_probability": 1e-3,
                             "stroke_limit": 0.08, "max_stroke_exceedance": 1e-3}
    assert spec.exposure_h == 2.0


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
    (MINIMAL + "\n[analysis]\nvelocity = 3\n", r"spec.toml: analysis.velocity: unknown key"),
    (MINIMAL.replace('model = "quarter_car"', 'model = "quarter_car"\n[vehicle.parameters]\n'
                                              'ks = -5'),
     r"spec.toml: vehicle.parameters.ks: must be > 0, got -5$"),
    ("[vehicle]\nmodel = 'quarter_car'\n", r"spec.toml: road: missing"),
    (MINIMAL.replace('model = "quarter_car"', 'model = "quarter_car"\n[vehicle.parameters]\n'
                                              'ms = "heavy"'),
     r"spec.toml: vehicle.parameters.ms: must be a number, got 'heavy'"),
    (MINIMAL + "\n[analysis\n", r"spec.toml: malformed TOML"),
    (MINIMAL.replace('classes = ["C"]', 'classes = ["Q"]'), r"road.classes: unknown class"),
    (MINIMAL + "\n[analysis]\nspeed = [0]\n", r"analysis.speed: must be > 0, got 0"),
    (MINIMAL.replace('model = "ISO8608"', 'model = "ISO8608"\ncoherence = "telepathic"'),
     r"road.coherence: unknown coherence 'telepathic'"),
    (MINIMAL + "\n[analysis]\noutputs = ['body.jerk']\n", r"unknown output 'body.jerk'"),
    (MINIMAL + "\n[sweep]\n[sweep.parameters]\nwings = [1, 2]\n",
     r"sweep.parameters.wings: unknown parameter"),
    # a grid missing a road's band names the keys, not "f:" (the API's parameter)
    (MINIMAL + "n_min = 0.011\nn_max = 2.83\n"
     "[analysis]\nspeed_kmh = [36]\nf_min = 100.0\nf_max = 1000.0\n",
     r"^spec.toml: analysis.f_min/f_max: road 'class C': the grid 100–1000 Hz lies outside "
     r"the road's band 0.11–28.3 Hz at 10 m/s"),
])
def test_bad_specs_name_the_problem(text, match):
    with pytest.raises(SpecError, match=match):
        parse_spec(text, source="spec.toml")


def test_missing_file():
    with pytest.raises(SpecError, match="cannot read"):
        load_spec("/nonexistent/spec.toml")


SWEEP = MINIMAL + "\n[sweep]\nindices = ['dlc.W']\n[sweep.parameters]\ncs = [5e3, 15e3]\n"
CUSTOM = """
[vehicle]
model = "custom"
[[vehicle.bodies]]
name = "body"
mass = 400.0
[[vehicle.bodies]]
name = "wheel.W"
mass = 40.0
[[vehicle.springs]]
name = "stroke.W"
top = ["body", 0.0, 0.0]
bottom = ["wheel.W", 0.0, 0.0]
k = 20e3
[[vehicle.tires]]
wheel = "W"
point = ["wheel.W", 0.0, 0.0]
k = 200e3
[road]
model = "ISO8608"
"""


@pytest.mark.parametrize("text, match", [
    # reproductions of the tracebacks and silently ignored input
    (MINIMAL.replace('classes = ["C"]', "classes = []"),
     r"road.classes: must be a non-empty list of strings, got \[\]"),
    (MINIMAL + "\n[analysis]\nn_frequencies = 0.5\n",
     r"analysis.n_frequencies: must be an integer, got 0.5"),
    (MINIMAL + "\n[analysis]\nn_frequencies = 2\n",
     r"analysis.n_frequencies: must be an integer >= 100, got 2"),
    (MINIMAL + "\n[sweep]\nparameters = 'x'\n", r"sweep.parameters: must be a table, got 'x'"),
    (CUSTOM.replace('top = ["body", 0.0, 0.0]', 'top = ["body", 0.0]'),
     r"vehicle.springs\[0\].top: must be \[body, x, y\]"),
    ("title = 1979-05-27T07:32:00Z\n" + MINIMAL, r"title: must be a string, got datetime"),
    (CUSTOM.replace('name = "body"', "name = 1979-05-27"),
     r"vehicle.bodies\[0\].name: must be a string"),
    (SWEEP.replace("'dlc.W'", "'dlc.FL'"), r"sweep.indices: unknown index 'dlc.FL'"),
    (MINIMAL + "\n[timedomain]\nseed = 1.7\n", r"timedomain.seed: must be an integer, got 1.7"),
    (MINIMAL + "\n[timedomain]\nroad = 'D'\n", r"timedomain.road: no road 'D'"),
    (MINIMAL + "\n[timedomain]\nduration = 1e7\n", r"timedomain.duration: must be <= 36000"),
    (MINIMAL.replace('classes = ["C"]', 'classes = ["C"]\nalpha = 0.01'),
     r"road.alpha: unknown key for ISO8608 roads"),
    (MINIMAL.replace('model = "quarter_car"', 'model = "quarter_car"\nname = "mine"'),
     r"vehicle.name: only for model = 'custom'"),
    (MINIMAL.replace('classes = ["C"]', 'classes = ["C"]\ncoherence = {model = "shift"}'),
     r"road.coherence.lag: missing"),
    (MINIMAL.replace('classes = ["C"]', 'classes = ["C"]\n'
                                        'coherence = {model = "isotropic", lag = 1}'),
     r"road.coherence.lag: unknown key for isotropic coherence"),
    (MINIMAL + "\n[analysis]\nspeed_kmh = [nan]\n", r"speed_kmh: must be finite, got nan"),
    (MINIMAL + "\n[pavement]\nEI = 1e7\nm = 500.0\n", r"pavement.k: missing"),
])
def test_bad_input_gets_one_message_naming_key_and_value(text, match):
    with pytest.raises(SpecError, match=match):
        parse_spec(text, source="spec.toml")


def test_non_utf8_spec_is_refused(tmp_path):
    path = tmp_path / "latin1.toml"
    path.write_bytes(MINIMAL.replace("[road]", "# Stra\xdfe\n[road]").encode("latin-1"))
    with pytest.raises(SpecError, match=r"latin1.toml: not UTF-8 text \(byte 0xdf"):
        load_spec(path)


def test_timedomain_road_is_used(tmp_path):
    """Reproduction: ``[timedomain] road`` was accepted and ignored."""
    from randvib.report import build_report

    text = MINIMAL.replace('classes = ["C"]', 'classes = ["A", "B", "C"]') + (
        "\n[timedomain]\nduration = 60.0\nroad = 'A'\n")
    report = build_report(parse_spec(text), figures=False)
    assert {row["road"] for row in report.crosscheck} == {"class A"}


def test_spec_data_is_plain_and_rebuilds_the_same_objects():
    from randvib.specs import build_spec, read_spec_data

    data = read_spec_data(SWEEP)
    assert data.sweep == {"parameters": {"cs": [5e3, 15e3]}, "road": 0, "speed": 20.0,
                          "indices": ["dlc.W"]}
    assert data.road["classes"] == ["C"] and data.road["coherence"] == {
        "model": "fully-correlated"}
    spec = build_spec(data)
    assert spec.vehicle.parameters == rv.vehicles.quarter_car().parameters
