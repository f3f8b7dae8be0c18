"""Sphinx extension generating randvib's documentation pages from the code itself.

At ``builder-inited`` it writes (into ``docs/generated/`` and ``docs/notebooks/``, both
ignored by git):

* the API reference: one page per public namespace found by walking ``randvib.__all__``,
  every public top-level module and the module-valued entries of their ``__all__``
  (:mod:`.api`), each name documented once at its canonical path;
* the spec reference from :data:`randvib.specs.schema.SCHEMA` (:mod:`.specs`);
* the validation record from the ``@pytest.mark.reference`` markers in ``tests/``
  (:mod:`.validation`);
* the bibliography from :data:`randvib.references.REFERENCES` (:mod:`.bibliography`),
  and turns every ``[key]`` citation in a docstring into a link to its entry;
* copies of ``notebooks/*.ipynb`` for myst-nb to render.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from . import api, bibliography, lenient, specs, validation

ROOT = Path(__file__).resolve().parents[3]


def _generate(app) -> None:
    src = Path(app.srcdir)
    out = src / "generated"
    out.mkdir(exist_ok=True)
    _write(out / "api_index.rst", api.index_page())
    pages = api.namespace_pages()
    for name, text in pages.items():
        _write(out / f"{name}.rst", text)
    # autosummary reads the pages named here (an incremental build's environment does not
    # know pages that are new in this build yet)
    app.config.autosummary_generate = [f"generated/{name}.rst" for name in pages]
    stubs = {p.path for p in api.documented() if p.kind != "data"}
    for stale in (out / "api").glob("*.rst"):   # names that left the API
        if stale.stem not in stubs:
            stale.unlink()
    _write(out / "spec_reference.rst", specs.reference_page())
    _write(out / "validation.rst", validation.page(ROOT / "tests"))
    _write(out / "bibliography.rst", bibliography.page())
    nb_dir = src / "notebooks"
    nb_dir.mkdir(exist_ok=True)
    # the notebooks and their helper modules (executed in this folder when asked to)
    wanted = sorted([*(ROOT / "notebooks").glob("*.ipynb"), *(ROOT / "notebooks").glob("*.py")])
    for source in wanted:
        target = nb_dir / source.name
        if not target.exists() or target.read_bytes() != source.read_bytes():
            shutil.copyfile(source, target)
    for stale in nb_dir.iterdir():        # notebooks that left notebooks/
        if stale.is_file() and stale.name != "index.rst" and \
                stale.name not in {p.name for p in wanted}:
            stale.unlink()
    _write(nb_dir / "index.rst", _notebook_index(sorted((ROOT / "notebooks").glob("*.ipynb"))))


def _notebook_index(notebooks: list[Path]) -> str:
    lines = ["Worked examples (notebooks)", "===========================", "",
             "The teaching notebooks of ``notebooks/``, rendered. The test suite executes each",
             "of them (their closing cells are assertions).", "", ".. toctree::",
             "   :maxdepth: 1", ""]
    lines += [f"   {nb.stem}" for nb in notebooks]
    return "\n".join(lines) + "\n"


def _write(path: Path, text: str) -> None:
    """Write only when the text changed (keeps Sphinx's incremental build incremental)."""
    if not path.exists() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")


def _always_reread(app, env, added, changed, removed) -> list[str]:
    """Namespace pages are re-read every build: their autosummary toctrees must see stubs
    that autosummary wrote in this build (names new to the API)."""
    return sorted(d for d in env.found_docs if d.startswith("generated/randvib"))


def setup(app):
    app.connect("env-get-outdated", _always_reread)
    app.add_config_value("randvib_lenient_docstrings", [], "env", types=[list])
    app.connect("builder-inited", lenient.install, priority=50)
    app.connect("build-finished", lenient.report)
    app.connect("builder-inited", _generate, priority=100)  # before autosummary
    app.connect("autodoc-process-docstring", bibliography.link_citations)
    return {"parallel_read_safe": True, "parallel_write_safe": True, "version": "1"}
