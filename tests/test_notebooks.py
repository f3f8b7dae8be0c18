"""Teaching notebooks: stored without outputs, in the lesson form, and executed.

Every notebook in ``notebooks/`` is a lesson (issue 20; the form is described in
``notebooks/README.md``) and is checked here:

* stored form (fast): a title and a "Learning goals" cell first, at least one displayed LaTeX
  equation, at least two numbered exercises each with a hidden solution cell that asserts the
  expected outcome, citations by key that exist in :data:`randvib.references.REFERENCES`, no
  pointer outside the repository (seed file names, the shared folder), no silenced warnings;
* executed (slow): every cell runs (the closing assertions and the solutions hold), nothing
  is printed on stderr (no warnings), no cell ends with a stray matplotlib repr, and every
  visible matplotlib axis and colorbar carries a label with a unit in brackets (``[m/s²]``,
  ``[-]`` for a pure number) — checked by a cell appended to the executed copy, which walks
  every figure the notebook opened.

The checkers themselves are tested on small synthetic notebooks that break each rule.
"""

import json
import re
import subprocess
from pathlib import Path

import pytest

from randvib.references import REFERENCES

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
HOOK = ROOT / ".githooks" / "pre-commit"

#: notebooks being rewritten into the lesson form on another branch (strict: remove the entry
#: when the rewrite arrives, or the form test reports an unexpected pass)
PENDING_FORM = {"08_trade_study.ipynb": "the trade-study rewrite (issue 20) brings the form"}

KEY = re.compile(r"\[([a-z][a-z_]*\d{4}|iso\d+|astm_e\d+|elevendof|chrono)\]")
GOALS = re.compile(r"^#{1,3}\s*Learning goals\s*$", re.M | re.I)
EXERCISE = re.compile(r"^#{2,4}\s*Exercise\s+(\d+)\b", re.M)
SOLUTION = re.compile(r"^# Solution to exercise (\d+)\b")
DISPLAY_MATH = re.compile(r"\$\$.+?\$\$|\\begin\{(equation|align|gather)\*?\}", re.S)
OUTSIDE = re.compile(r"seed\s*0\d\d|\.\./shared|DESIGN\.md|seeds[/]", re.I)
SILENCED = re.compile(r"(simplefilter|filterwarnings)\(\s*['\"]ignore")
STRAY_REPR = re.compile(r"<[\w.]+(:| at 0x| object| size)|^\[?Text\(", re.M)


def _source(cell) -> str:
    src = cell["source"]
    return "".join(src) if isinstance(src, list) else src


def form_problems(nb: dict) -> list[str]:
    """What the stored notebook ``nb`` (nbformat 4 JSON) lacks of the lesson form."""
    cells = nb["cells"]
    md = [_source(c) for c in cells if c["cell_type"] == "markdown"]
    problems = []
    if not cells or cells[0]["cell_type"] != "markdown" or \
            not _source(cells[0]).lstrip().startswith("# "):
        problems.append("the first cell is not a markdown title ('# ...')")
    head = [_source(c) for c in cells[:2] if c["cell_type"] == "markdown"]
    goals = [s[m.end():] for s in head for m in [GOALS.search(s)] if m]
    if not goals:
        problems.append("no 'Learning goals' heading in the first two cells")
    elif len(re.findall(r"^\s*[-*]\s+\S", goals[0], re.M)) < 2:
        problems.append("the learning goals list fewer than two items")
    if not any(DISPLAY_MATH.search(s) for s in md):
        problems.append("no displayed LaTeX equation ($$...$$)")
    problems += _exercise_problems(cells)
    keys = {k for s in md for k in KEY.findall(s)}
    if not keys:
        problems.append("no citation by key, e.g. 'Sun (2013) [sun2013]'")
    problems += [f"cites unknown key [{k}]" for k in sorted(keys - set(REFERENCES))]
    for i, c in enumerate(cells):
        s = _source(c)
        if OUTSIDE.search(s):
            problems.append(f"cell {i} points outside the repository: "
                            f"{OUTSIDE.search(s).group(0)!r} (cite the paper)")
        if c["cell_type"] == "code" and SILENCED.search(s):
            problems.append(f"cell {i} silences warnings (explain them or band-limit)")
    return problems


def _exercise_problems(cells) -> list[str]:
    exercises, solutions, problems = {}, {}, []
    for i, c in enumerate(cells):
        s = _source(c)
        if c["cell_type"] == "markdown":
            for m in EXERCISE.finditer(s):
                exercises.setdefault(int(m.group(1)), i)
        elif "solution" in c.get("metadata", {}).get("tags", []):
            m = SOLUTION.match(s)
            if not m:
                problems.append(f"solution cell {i} does not start with "
                                f"'# Solution to exercise N'")
                continue
            k = int(m.group(1))
            solutions[k] = i
            if "assert" not in s:
                problems.append(f"the solution of exercise {k} asserts no expected outcome")
            if not c["metadata"].get("jupyter", {}).get("source_hidden"):
                problems.append(f"the solution of exercise {k} is not hidden "
                                f"(metadata jupyter.source_hidden)")
    if len(exercises) < 2:
        problems.append(f"{len(exercises)} exercise(s), need at least 2 ('### Exercise N')")
    if sorted(exercises) != list(range(1, len(exercises) + 1)):
        problems.append(f"exercises are not numbered 1..N: {sorted(exercises)}")
    for k, i in sorted(exercises.items()):
        if k not in solutions:
            problems.append(f"exercise {k} has no solution cell")
        elif solutions[k] < i:
            problems.append(f"the solution of exercise {k} comes before the exercise")
    problems += [f"solution {k} has no exercise" for k in sorted(set(solutions) - set(exercises))]
    return problems


#: prepended to the executed copy: keep every figure open so that the last cell sees them all
KEEP_FIGURES = """\
from IPython import get_ipython as _get_ipython
_get_ipython().run_line_magic("config", "InlineBackend.close_figures = False")
"""

#: appended to the executed copy: every visible axis and colorbar labelled with a unit
AXIS_CHECK = r"""
import re as _re
import matplotlib.pyplot as _plt

def _axis_problems():
    unit = _re.compile(r"\[[^\]]+\]")
    out = []
    for num in _plt.get_fignums():
        fig = _plt.figure(num)
        for k, ax in enumerate(fig.axes):
            if not ax.axison:                      # a sketch drawn without axes
                continue
            where = f"figure {num} axis {k} ({ax.get_title() or 'untitled'})"
            if ax.get_label() == "<colorbar>":
                label = ax.get_ylabel() or ax.get_xlabel()
                if not unit.search(label):
                    out.append(f"{where}: colorbar label {label!r} has no [unit]")
                continue
            names = ["x", "y"] + (["z"] if hasattr(ax, "get_zlabel") else [])
            for name in names:
                axis = getattr(ax, name + "axis")
                if not axis.get_visible() or not axis.get_ticklabels(which="both"):
                    continue
                label = axis.get_label_text()
                if not label and name in "xy":             # shared axes: one label suffices
                    group = getattr(ax, f"get_shared_{name}_axes")().get_siblings(ax)
                    label = next((getattr(a, f"get_{name}label")() for a in group
                                  if getattr(a, f"get_{name}label")()), "")
                if not unit.search(label):
                    out.append(f"{where}: {name} label {label!r} has no [unit]")
    return out

_problems = _axis_problems()
assert not _problems, "axes without a labelled unit:\n" + "\n".join(_problems)
"""


def output_problems(nb) -> list[str]:
    """What the executed notebook ``nb`` printed that a lesson must not: text on stderr
    (warnings) and cells ending with a stray matplotlib repr."""
    problems = []
    for i, c in enumerate(nb["cells"]):
        for out in c.get("outputs", []):
            if out.get("output_type") == "stream" and out.get("name") == "stderr":
                problems.append(f"cell {i} prints on stderr: {''.join(out['text'])[:200]!r}")
            if out.get("output_type") == "execute_result":
                text = "".join(out.get("data", {}).get("text/plain", ""))
                if STRAY_REPR.search(text):
                    problems.append(f"cell {i} ends with a stray repr: {text[:80]!r} "
                                    f"(end the line with ';' or assign it)")
    return problems


def execute(nb, path: Path):
    """Execute ``nb`` (an nbformat node) in ``path``'s folder with the figure check around it;
    returns the executed notebook."""
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    nb = nbformat.from_dict(json.loads(json.dumps(nb)))
    nb.cells.insert(0, nbformat.v4.new_code_cell(KEEP_FIGURES))
    nb.cells.append(nbformat.v4.new_code_cell(AXIS_CHECK))
    nbclient.NotebookClient(nb, timeout=120, kernel_name="python3",
                            resources={"metadata": {"path": str(path.parent)}}).execute()
    del nb.cells[0]               # report cell numbers of the stored notebook
    return nb


def _outputs(path):
    nb = json.loads(path.read_text())
    return [i for i, c in enumerate(nb["cells"]) if c["cell_type"] == "code"
            and (c.get("outputs") or c.get("execution_count") is not None)]


def _form_param(path):
    marks = [pytest.mark.xfail(strict=True, reason=PENDING_FORM[path.name])] \
        if path.name in PENDING_FORM else []
    return pytest.param(path, id=path.name, marks=marks)


def test_there_are_notebooks():
    assert len(NOTEBOOKS) >= 9
    assert NOTEBOOKS[0].name == "00_conventions.ipynb"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_stored_without_outputs(path):
    assert _outputs(path) == [], f"{path.name}: clear the outputs before committing"


@pytest.mark.parametrize("path", [_form_param(p) for p in NOTEBOOKS])
def test_lesson_form(path):
    assert form_problems(json.loads(path.read_text())) == []


def test_hook_rejects_a_notebook_with_outputs(tmp_path):
    repo = tmp_path / "repo"
    repo.mkdir()
    subprocess.run(["git", "init", "-q", str(repo)], check=True)
    nb = json.loads(NOTEBOOKS[0].read_text())
    nb["cells"][1]["outputs"] = [{"output_type": "stream", "name": "stdout", "text": "x"}]
    nb["cells"][1]["execution_count"] = 1
    (repo / "a.ipynb").write_text(json.dumps(nb))
    subprocess.run(["git", "-C", str(repo), "add", "a.ipynb"], check=True)
    run = subprocess.run(["bash", str(HOOK)], cwd=repo, capture_output=True, text=True)
    assert run.returncode == 1 and "carry outputs" in run.stdout


@pytest.mark.slow
@pytest.mark.parametrize("path", [_form_param(p) for p in NOTEBOOKS])
def test_notebook_executes(path):
    """Every cell runs, the closing assertions and the solutions hold, every axis carries a
    unit, and nothing is printed on stderr. (No wall-clock assertion: the run times are
    printed by pytest's ``--durations`` report in every run; 120 s per cell only guards
    against a hang.)"""
    nbformat = pytest.importorskip("nbformat")
    executed = execute(nbformat.read(path, as_version=4), path)
    assert output_problems(executed) == []


# ---------------------------------------------------------------- the checkers can fail
def _cell(kind, source, **meta):
    cell = {"cell_type": kind, "metadata": meta, "source": source}
    if kind == "code":
        cell.update(outputs=[], execution_count=None)
    return cell


def _lesson(**replace):
    cells = {
        "title": _cell("markdown", "# A lesson\n\n## Learning goals\n- one thing\n- another\n"),
        "math": _cell("markdown", "The variance (Sun (2013) [sun2013]):\n\n"
                                  "$$\\sigma^2 = \\int_0^\\infty G(f)\\,df$$"),
        "code": _cell("code", "x = 1"),
        "ex1": _cell("markdown", "### Exercise 1\nDo it."),
        "sol1": _cell("code", "# Solution to exercise 1\nassert x == 1", tags=["solution"],
                      jupyter={"source_hidden": True}),
        "ex2": _cell("markdown", "### Exercise 2\nDo more."),
        "sol2": _cell("code", "# Solution to exercise 2\nassert x + 1 == 2",
                      tags=["solution"], jupyter={"source_hidden": True}),
    }
    cells.update(replace)
    return {"cells": [c for c in cells.values() if c is not None], "metadata": {},
            "nbformat": 4, "nbformat_minor": 5}


def test_form_checker_accepts_a_lesson():
    assert form_problems(_lesson()) == []


@pytest.mark.parametrize("replace, problem", [
    ({"title": _cell("markdown", "# A lesson\n\nNo goals here.")}, "Learning goals"),
    ({"title": _cell("markdown", "# A lesson\n## Learning goals\n- only one\n")},
     "fewer than two"),
    ({"math": _cell("markdown", "Sun (2013) [sun2013] and inline $x$ only")}, "LaTeX"),
    ({"ex2": None, "sol2": None}, "need at least 2"),
    ({"sol2": None}, "exercise 2 has no solution"),
    ({"sol2": _cell("code", "# Solution to exercise 2\nprint(2)", tags=["solution"],
                    jupyter={"source_hidden": True})}, "asserts no expected outcome"),
    ({"sol2": _cell("code", "# Solution to exercise 2\nassert True", tags=["solution"])},
     "not hidden"),
    ({"math": _cell("markdown", "Sun (2013), see the " + "seed 0" + "03 file.\n\n$$a$$")},
     "outside the repo"),
    ({"math": _cell("markdown", "Nobody (2000) [nobody2000]\n\n$$a$$")}, "unknown key"),
    ({"math": _cell("markdown", "$$a$$")}, "no citation"),
    ({"code": _cell("code", "import warnings\nwarnings.simplefilter('ignore')")},
     "silences warnings"),
])
def test_form_checker_flags(replace, problem):
    problems = form_problems(_lesson(**replace))
    assert any(problem in p for p in problems), problems


@pytest.mark.slow
def test_execution_checks_flag_unlabelled_axes_warnings_and_reprs(tmp_path):
    pytest.importorskip("nbclient")
    plot = ("import warnings\nimport matplotlib.pyplot as plt\nx = 1\n"
            "fig, ax = plt.subplots()\nax.plot([0, 1])\nax.set_xlabel('f [Hz]')\n")
    nb = _lesson(code=_cell("code", plot + "ax.set_ylabel('PSD [m²/Hz]')\nax.legend(['a'])"))
    problems = output_problems(execute(nb, tmp_path / "a.ipynb"))
    assert len(problems) == 1 and "stray repr: '<matplotlib.legend.Legend" in problems[0]
    nb["cells"][2]["source"] = plot + "ax.legend(['a']);"
    with pytest.raises(Exception, match="y label '' has no"):
        execute(nb, tmp_path / "a.ipynb")
    nb["cells"][2]["source"] = plot + "ax.set_ylabel('PSD [m²/Hz]');\nwarnings.warn('careful')"
    problems = output_problems(execute(nb, tmp_path / "a.ipynb"))
    assert len(problems) == 1 and "stderr" in problems[0] and "careful" in problems[0]
