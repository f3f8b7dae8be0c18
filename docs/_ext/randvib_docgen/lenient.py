"""Docstring warnings from modules still being finished do not fail the ``-W`` build.

``randvib_lenient_docstrings`` (conf.py) lists source files (paths relative to the
repository, e.g. ``randvib/vehicle/model.py``) whose docstrings still produce reST warnings.
Their warnings are dropped before Sphinx counts them and listed at the end of the build as
notes; every other warning still fails ``-W``. The list is meant to shrink to nothing.
"""

from __future__ import annotations

import logging

from docutils import nodes
from sphinx.util import logging as sphinx_logging

_logger = sphinx_logging.getLogger(__name__)


def _location(app, record) -> str:
    location = getattr(record, "location", None)
    if isinstance(location, nodes.Node):
        return sphinx_logging.get_node_location(location) or ""
    if isinstance(location, tuple) and location[0]:
        return str(app.env.doc2path(location[0]))
    return str(location or "")


class LenientDocstrings(logging.Filter):
    """Drops (and remembers) warnings located in a lenient file."""

    def __init__(self, app, files: list[str]) -> None:
        super().__init__()
        self.app, self.files, self.dropped = app, [f.replace("\\", "/") for f in files], []

    def filter(self, record: logging.LogRecord) -> bool:
        if record.levelno < logging.WARNING or not self.files:
            return True
        where = _location(self.app, record).replace("\\", "/")
        if any(f"/{f}:" in where or where.endswith(f"/{f}") for f in self.files):
            self.dropped.append(f"{where}: {record.getMessage()}")
            return False
        return True


def install(app) -> None:
    files = list(app.config.randvib_lenient_docstrings)
    filt = LenientDocstrings(app, files)
    app.randvib_lenient_filter = filt
    for handler in logging.getLogger(sphinx_logging.NAMESPACE).handlers:
        if isinstance(handler, sphinx_logging.WarningStreamHandler):
            names = [type(f).__name__ for f in handler.filters]
            at = names.index("WarningSuppressor") if "WarningSuppressor" in names else 0
            handler.filters.insert(at, filt)


def report(app, exception) -> None:
    filt = getattr(app, "randvib_lenient_filter", None)
    if filt is None or not filt.dropped:
        return
    _logger.info("randvib: %d docstring warning(s) in lenient files (not fatal; fix them and "
                 "shrink randvib_lenient_docstrings):", len(filt.dropped))
    for line in filt.dropped:
        _logger.info("  %s", line)
