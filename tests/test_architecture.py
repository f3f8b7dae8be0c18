"""The house rules, checked on the source: no private name crosses a module boundary (no
``from m import _name`` and no ``obj._attr`` on anything but ``self``/``cls``), and imports
follow the layers (road never imports vehicles, numerics never import the command line or
the report, ...)."""

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1] / "randvib"
FILES = sorted(ROOT.rglob("*.py"))

#: Justified exceptions, (file, text found): none.
ALLOWED: set[tuple[str, str]] = set()

#: Justified upward imports, (file, imported module) with the reason.
UPWARD = {("vehicles.py", "timedomain.coupled"):
          "deprecated alias rv.vehicles.moving_force, kept for one release"}


def private_uses(tree: ast.AST) -> list[str]:
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            found += [f"line {node.lineno}: imports {a.name} from {node.module}"
                      for a in node.names if a.name.startswith("_")
                      and not (a.name.startswith("__") and a.name.endswith("__"))]
        elif isinstance(node, ast.Attribute) and node.attr.startswith("_") \
                and not (node.attr.startswith("__") and node.attr.endswith("__")):
            owner = node.value
            if not (isinstance(owner, ast.Name) and owner.id in ("self", "cls")):
                found.append(f"line {node.lineno}: {ast.unparse(node)}")
    return found


@pytest.mark.parametrize("path", FILES, ids=lambda p: str(p.relative_to(ROOT)))
def test_no_private_name_from_another_module(path):
    found = private_uses(ast.parse(path.read_text(), str(path)))
    rel = str(path.relative_to(ROOT))
    assert [f for f in found if (rel, f.split(": ", 1)[1]) not in ALLOWED] == []


def test_the_checker_finds_both_kinds():
    src = "from a import _b\nimport x\ny = x._z\nself._ok\n"
    assert private_uses(ast.parse(src)) == ["line 1: imports _b from a", "line 3: x._z"]


#: The layers, lowest first (ARCHITECTURE): a module imports only from its own layer or below.
LAYERS = ["Base", "Spectrum", "Vehicle|Road", "TimeDomain", "Pavement", "Analysis",
          "Studies", "Face"]
#: Layers of equal rank that must not import each other.
APART = {("Vehicle", "Road"), ("Road", "Vehicle")}


def layer_of(module: str) -> str:
    """The layer of a module given by its dotted name below ``randvib``."""
    top = module.split(".")[0]
    if module in ("timedomain.compare", "timedomain"):
        return "Analysis"     # the time-vs-frequency cross-check (and the facade that
        #                       exports it) uses analyze()
    table = {"_validate": "Base", "_workspace": "Base", "_atomic": "Base", "_budget": "Base",
             "gaussian": "Base",
             "_threads": "Base", "_lazy": "Base",
             "warnings": "Base", "spectra": "Spectrum", "spectral_storage": "Spectrum",
             "truncation": "Spectrum", "estimate": "Spectrum", "vehicle": "Vehicle",
             "vehicles": "Vehicle", "road": "Road", "timedomain": "TimeDomain",
             "pavement": "Pavement", "analysis": "Analysis", "indices": "Analysis",
             "ride": "Analysis", "iso2631": "Analysis", "comfort": "Analysis",
             "fatigue": "Analysis", "divergence": "Analysis", "periodic": "Analysis",
             "active": "Analysis", "nonlinear": "Analysis",
             "sweep": "Studies", "batched": "Studies", "sweep_result": "Studies",
             "_memo": "Base", "gradients": "Studies", "evaluator": "Studies",
             "optimize": "Studies", "pareto": "Studies", "duty_cycle": "Studies",
             "constraints": "Studies", "sweep_plots": "Studies",
             "cli": "Face", "specs": "Face",
             "report": "Face", "plotting": "Face", "__init__": "Face", "_version": "Base",
             "references": "Base"}
    return table[top]


def _rank(layer: str) -> int:
    return next(i for i, names in enumerate(LAYERS) if layer in names.split("|"))


def imports_of(path: Path) -> list[tuple[int, str]]:
    """(line, dotted module below randvib) of every randvib import in ``path``."""
    rel = path.relative_to(ROOT).with_suffix("")
    package = list(rel.parts[:-1])
    out = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.ImportFrom) and node.level > 0:
            base = package[:len(package) - (node.level - 1)] if node.level > 1 else package
            target = [*base, *(node.module.split(".") if node.module else [])]
            if not target:           # "from . import x" at the top: x is the module
                target = [node.names[0].name]
            elif node.module is None:
                target = [*target, node.names[0].name]
            out.append((node.lineno, ".".join(target)))
        elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith("randvib."):
            out.append((node.lineno, node.module.removeprefix("randvib.")))
    return out


@pytest.mark.parametrize("path", FILES, ids=lambda p: str(p.relative_to(ROOT)))
def test_imports_follow_the_layers(path):
    rel = path.relative_to(ROOT).with_suffix("")
    own = layer_of(".".join(rel.parts) if rel.name != "__init__" else ".".join(
        rel.parts[:-1]) or "__init__")
    bad = []
    for line, target in imports_of(path):
        other = layer_of(target)
        if (_rank(other) > _rank(own) or (own, other) in APART) and \
                (str(path.relative_to(ROOT)), target) not in UPWARD:
            bad.append(f"line {line}: {own} imports {target} ({other})")
    assert bad == []
