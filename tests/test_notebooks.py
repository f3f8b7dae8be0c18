"""Teaching notebooks: stored without outputs, and executed (their closing asserts are tests)."""

import json
import subprocess
from pathlib import Path

import pytest

NOTEBOOKS = sorted((Path(__file__).resolve().parents[1] / "notebooks").glob("*.ipynb"))
HOOK = Path(__file__).resolve().parents[1] / ".githooks" / "pre-commit"


def _outputs(path):
    nb = json.loads(path.read_text())
    return [i for i, c in enumerate(nb["cells"]) if c["cell_type"] == "code"
            and (c.get("outputs") or c.get("execution_count") is not None)]


def test_there_are_notebooks():
    assert len(NOTEBOOKS) >= 6


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_stored_without_outputs(path):
    assert _outputs(path) == [], f"{path.name}: clear the outputs before committing"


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
@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_executes(path):
    """Every cell runs and the closing assertions hold. (No wall-clock assertion: the run
    times are printed by pytest's ``--durations`` report in every run; 120 s per cell only
    guards against a hang.)"""
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    nb = nbformat.read(path, as_version=4)
    nbclient.NotebookClient(nb, timeout=120, kernel_name="python3",
                            resources={"metadata": {"path": str(path.parent)}}).execute()
