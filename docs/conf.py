"""Sphinx configuration of randvib's documentation.

Build: ``python -m sphinx -W -b html docs docs/_build/html``. Pages under ``generated/`` and
``notebooks/`` are written at build time by the ``randvib_docgen`` extension (``_ext/``).
Environment: ``RANDVIB_DOCS_EXECUTE=auto|force|cache`` executes the notebooks (default
``off``: rendered from their stored, output-free cells); ``RANDVIB_DOCS_OFFLINE=1`` skips the
intersphinx inventories (they are also dropped when unreachable).
"""

from __future__ import annotations

import os
import sys
import urllib.request
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "_ext"))

import randvib  # noqa: E402

project = "randvib"
author = "the randvib developers"
copyright = "the randvib developers"
release = randvib.__version__
version = ".".join(release.split(".")[:2])

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.napoleon",
    "sphinx.ext.intersphinx",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
    "myst_nb",
    "randvib_docgen",
]

templates_path = ["_templates"]
exclude_patterns = ["_build", "**.ipynb_checkpoints", "jupyter_execute"]
source_suffix = {".rst": "restructuredtext", ".md": "myst-nb", ".ipynb": "myst-nb"}
root_doc = "index"
default_role = "py:obj"

# ---- API reference
autosummary_generate = True
autosummary_imported_members = True
autodoc_default_options = {"members": True, "show-inheritance": True}
autodoc_member_order = "groupwise"
autodoc_typehints = "description"
autodoc_typehints_description_target = "documented"
autodoc_preserve_defaults = True
autodoc_inherit_docstrings = True
napoleon_google_docstring = False
napoleon_numpy_docstring = True
napoleon_use_ivar = True           # Attributes as fields: no duplicate attribute targets
napoleon_use_rtype = False
napoleon_preprocess_types = False
add_module_names = False
toc_object_entries = False
suppress_warnings = [
    # re-exported names keep their defining module in __module__; the canonical page is
    # the one in the reference, other paths link to it.
    "ref.python",
    "autosummary.import_cycle",
]

# ---- notebooks (myst-nb)
nb_execution_mode = os.environ.get("RANDVIB_DOCS_EXECUTE", "off")
nb_execution_timeout = 300
nb_execution_raise_on_error = True
nb_execution_show_tb = True
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 3

# ---- cross-links: numpy, scipy, python, python-control (only those reachable)
_INVENTORIES = {
    "python": "https://docs.python.org/3",
    "numpy": "https://numpy.org/doc/stable",
    "scipy": "https://docs.scipy.org/doc/scipy",
    "control": "https://python-control.readthedocs.io/en/latest",
    "matplotlib": "https://matplotlib.org/stable",
}


def _reachable(url: str) -> bool:
    try:
        with urllib.request.urlopen(f"{url}/objects.inv", timeout=3) as response:
            return response.status == 200
    except Exception:  # offline CI, DNS failure, proxy: no cross-links, no warning
        return False


intersphinx_mapping = ({} if os.environ.get("RANDVIB_DOCS_OFFLINE") else
                       {k: (v, None) for k, v in _INVENTORIES.items() if _reachable(v)})
intersphinx_timeout = 5

# ---- HTML
html_theme = "alabaster"
html_title = f"randvib {release}"
html_theme_options = {"description": "Random vibration of vehicles on rough roads",
                      "fixed_sidebar": True, "page_width": "1200px", "sidebar_width": "260px"}
html_static_path = ["_static"]
html_css_files = ["randvib.css"]

# ---- docstrings of modules other work is still changing: their reST warnings are listed at
# the end of the build but do not fail -W (TODO: fix them and empty this list)
randvib_lenient_docstrings: list[str] = []
