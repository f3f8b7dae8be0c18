"""Atomic output directories: write into a temporary sibling, move into place when complete."""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path

__all__ = ["atomic_directory"]


@contextlib.contextmanager
def atomic_directory(out_dir, marker: str) -> Iterator[Path]:
    """Yield a temporary directory that replaces ``out_dir`` only if the block succeeds.

    An existing ``out_dir`` is replaced only when it holds ``marker`` (a file that a previous
    randvib run wrote) or is empty, so that a foreign directory is never deleted; on any error
    the temporary directory is removed and ``out_dir`` is left as it was.
    """
    out = Path(out_dir).resolve()
    if out.exists() and not (out / marker).exists() and any(out.iterdir()):
        raise FileExistsError(f"-o: {out} exists and is not a randvib output (no {marker}); "
                              "choose another directory")
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.tmp-", dir=out.parent))
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o777 & ~umask)   # mkdtemp makes 0700; use the usual permissions
        yield tmp
        if out.exists():
            backup = out.with_name(f".{out.name}.old-{os.getpid()}")
            os.replace(out, backup)
            os.replace(tmp, out)
            shutil.rmtree(backup, ignore_errors=True)
        else:
            os.replace(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
