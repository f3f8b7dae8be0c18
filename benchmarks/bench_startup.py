"""Start-up: ``import randvib`` against ``import numpy, scipy.linalg, scipy.special`` in fresh
interpreters, and ``randvib report`` on the default spec."""

from __future__ import annotations

import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _import_time(statement: str) -> float:
    code = f"import time; t = time.perf_counter(); {statement}; print(time.perf_counter() - t)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, env={**os.environ, "PYTHONDONTWRITEBYTECODE": "1"})
    return float(out.stdout.strip().splitlines()[-1])


def import_times(repeat: int) -> dict:
    """Min over ``repeat`` fresh interpreters of each import (interleaved, so that a burst of
    load hits all of them alike)."""
    cases = {"randvib": "import randvib",
             "randvib_analyze": "import randvib; randvib.analyze",
             "numpy_scipy": "import numpy, scipy.linalg, scipy.special"}
    times = {k: [] for k in cases}
    for _ in range(repeat):
        for k, stmt in cases.items():
            times[k].append(_import_time(stmt))
    best = {k: min(v) for k, v in times.items()}
    return {"seconds": best, "import_ratio": best["randvib"] / best["numpy_scipy"],
            "import_analyze_ratio": best["randvib_analyze"] / best["numpy_scipy"]}


def report_time(repeat: int) -> dict:
    """Wall time and CPU time (user + system) [s] of ``randvib report`` on the default spec
    (no spec argument; a whole process), best of ``repeat``: on a shared machine the CPU time
    is what the report costs, the wall time what it took."""
    best = {"wall": float("inf"), "cpu": float("inf")}
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(repeat):
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            t = time.perf_counter()
            subprocess.run([sys.executable, "-m", "randvib.cli", "report", "-o",
                            str(Path(tmp) / f"out{k}")], capture_output=True, check=True)
            wall = time.perf_counter() - t
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
            best = {"wall": min(best["wall"], wall), "cpu": min(best["cpu"], cpu)}
    return best
