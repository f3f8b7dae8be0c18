"""Lazy package attributes (randvib._lazy): ``import randvib`` loads no heavy module, every
public name still resolves, and functions named like their modules stay functions."""

import subprocess
import sys
import types

import pytest

import randvib as rv


def _modules_after(code: str) -> set[str]:
    out = subprocess.run([sys.executable, "-c", code + "\nimport sys\nprint(' '.join("
                          "sorted(sys.modules)))"], capture_output=True, text=True, check=True)
    return set(out.stdout.split())


def test_import_loads_no_heavy_module():
    mods = _modules_after("import randvib")
    for heavy in ("scipy.signal", "scipy.stats", "scipy.integrate", "control", "matplotlib",
                  "randvib.analysis", "randvib.timedomain"):
        assert heavy not in mods


def test_analysis_does_not_load_the_time_domain():
    mods = _modules_after("import randvib\nrandvib.analyze")
    assert "randvib.analysis" in mods
    for heavy in ("scipy.signal", "scipy.stats", "scipy.integrate", "randvib.timedomain"):
        assert heavy not in mods


@pytest.mark.parametrize("name", rv.__all__)
def test_every_public_name_resolves(name):
    assert getattr(rv, name) is not None
    assert name in dir(rv)


@pytest.mark.parametrize("name", rv.road.__all__)
def test_every_road_name_resolves(name):
    assert getattr(rv.road, name) is not None


def test_functions_named_like_modules_stay_functions():
    import randvib.road.iri
    import randvib.sweep  # noqa: F401

    assert isinstance(rv.sweep, types.FunctionType) and rv.sweep.__name__ == "sweep"
    assert isinstance(rv.road.iri, types.FunctionType) and rv.road.iri.__name__ == "iri"


@pytest.mark.parametrize("name", ["iso2631", "comfort", "indices", "optimize", "pareto",
                                  "estimate", "constraints", "duty_cycle"])
def test_public_submodules_resolve_in_a_fresh_interpreter(name):
    """``rv.iso2631.weighting`` (as the guide writes it) works without importing the
    submodule first; private modules stay hidden."""
    out = subprocess.run([sys.executable, "-c", f"import randvib as rv\nprint(rv.{name}.__name__)"],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == [f"randvib.{name}"]


def test_private_submodules_are_not_attributes():
    out = subprocess.run([sys.executable, "-c", "import randvib as rv\nrv._budget"],
                         capture_output=True, text=True)
    assert "AttributeError" in out.stderr


def test_unknown_name_is_an_attribute_error():
    with pytest.raises(AttributeError, match="no_such_name"):
        _ = rv.no_such_name


def test_the_report_command_loads_no_signal_statistics_or_quadrature(tmp_path):
    """``randvib report`` on the default spec needs none of scipy.signal, scipy.stats,
    scipy.integrate (~0.5 s of imports together), python-control or the time domain."""
    mods = _modules_after(f"from randvib.cli import main\nmain(['report', '-o', "
                          f"{str(tmp_path / 'out')!r}])")
    assert "randvib.report" in mods
    for heavy in ("scipy.signal", "scipy.stats", "scipy.integrate", "control",
                  "randvib.timedomain"):
        assert heavy not in mods
