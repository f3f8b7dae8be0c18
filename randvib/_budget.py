"""Bounded work: estimate the memory a request needs before allocating, refuse what won't fit.

The limit is a share (by default one half) of the memory available when the check runs
(``MemAvailable`` on Linux, but never less than a quarter of the physical memory, so that a
passing peak of other processes does not refuse ordinary work). Set it with
:func:`set_memory_limit` or the environment variable ``RANDVIB_MEMORY_LIMIT`` (bytes,
``"4GB"``, ``"500 MiB"``, or a fraction such as ``"0.8"``). A request above it raises
:class:`WorkTooLargeError` (a ``MemoryError``) naming the parameter that drives the size, the
estimate and the limit — before any large array exists.
"""

from __future__ import annotations

import os
import re
import time

__all__ = ["WorkTooLargeError", "check_memory", "memory_limit", "set_memory_limit"]

_DEFAULT_SHARE = 0.5
_limit_override: float | None = None
_UNITS = {"": 1, "b": 1, "kb": 1e3, "mb": 1e6, "gb": 1e9, "tb": 1e12, "kib": 2 ** 10,
          "mib": 2 ** 20, "gib": 2 ** 30, "tib": 2 ** 40}


class WorkTooLargeError(MemoryError):
    """A request whose estimated memory exceeds randvib's limit (the message says which)."""


_FRESH_S = 0.25          # a reading of the available memory is reused this long [s]
_last: tuple[float, float] = (-1e9, 0.0)


def _available() -> float:
    """Bytes of memory available to a new allocation: ``MemAvailable``, but at least a
    quarter of ``MemTotal`` (read at most every :data:`_FRESH_S` seconds: a loop of small
    analyses would otherwise spend a tenth of its time reading ``/proc/meminfo``)."""
    global _last
    now = time.monotonic()
    if now - _last[0] < _FRESH_S:
        return _last[1]
    value = _read_available()
    _last = (now, value)
    return value


def _read_available() -> float:
    try:
        with open("/proc/meminfo", encoding="ascii") as fh:
            info = {line.split(":")[0]: float(line.split()[1]) * 1024.0 for line in fh
                    if line.startswith(("MemAvailable:", "MemTotal:"))}
        if "MemAvailable" in info:
            return max(info["MemAvailable"], 0.25 * info.get("MemTotal", 0.0))
    except (OSError, ValueError, IndexError):
        pass
    try:
        return float(os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE"))
    except (ValueError, OSError, AttributeError):  # pragma: no cover - other systems
        return 8e9


def _parse(value) -> float:
    """Bytes (> 1) or a share of the available memory (0 < x <= 1)."""
    if isinstance(value, int | float) and not isinstance(value, bool):
        number, unit = float(value), ""
    else:
        m = re.fullmatch(r"\s*([0-9.eE+-]+)\s*([A-Za-z]*)\s*", str(value))
        if not m:
            raise ValueError(f"memory limit: expected bytes, '4GB' or a fraction, got "
                             f"{value!r}")
        number, unit = float(m.group(1)), m.group(2).lower()
        if unit not in _UNITS:
            raise ValueError(f"memory limit: unknown unit {m.group(2)!r} in {value!r}")
        number *= _UNITS[unit]
    if not number > 0 or number != number or number == float("inf"):
        raise ValueError(f"memory limit: must be > 0, got {value!r}")
    return number


def set_memory_limit(limit) -> None:
    """Set the memory limit: bytes (``4e9``, ``"4GB"``), a share of the available memory
    (``0.8``), or ``None`` for the default (one half of the available memory).

    Parameters
    ----------
    limit : float, str or None
        Bytes (a number > 1, or a string with a unit: ``"4GB"``, ``"500 MiB"``), a share
        ``0 < x <= 1`` of the memory available when a check runs, or None (then
        ``RANDVIB_MEMORY_LIMIT``, else one half).

    Raises
    ------
    ValueError
        If ``limit`` is not > 0 or has an unknown unit.

    Examples
    --------
    >>> set_memory_limit("2GB"); memory_limit()
    2000000000.0
    >>> set_memory_limit(None)
    """
    global _limit_override
    _limit_override = None if limit is None else _parse(limit)


def memory_limit() -> float:
    """The current limit [bytes].

    Returns
    -------
    float
        The limit set by :func:`set_memory_limit` (else ``RANDVIB_MEMORY_LIMIT``, else one
        half), in bytes; a share is applied to the memory available now.

    Examples
    --------
    >>> set_memory_limit("500 MiB"); memory_limit() == 500 * 2 ** 20
    True
    >>> set_memory_limit(None)
    """
    raw = _limit_override
    if raw is None and os.environ.get("RANDVIB_MEMORY_LIMIT"):
        raw = _parse(os.environ["RANDVIB_MEMORY_LIMIT"])
    share = _DEFAULT_SHARE if raw is None else raw
    return share * _available() if share <= 1.0 else share


def _fmt(nbytes: float) -> str:
    for unit, size in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if nbytes >= size:
            return f"{nbytes / size:.3g} {unit}"
    return f"{nbytes:.0f} B"


def check_memory(nbytes: float, parameter: str, what: str) -> None:
    """Raise :class:`WorkTooLargeError` if ``nbytes`` exceeds :func:`memory_limit`.

    ``parameter`` names what the user controls (e.g. ``"f"``, ``"duration"``) and ``what``
    describes the size, e.g. ``"5000000 frequencies x 12 outputs"``.
    """
    limit = memory_limit()
    if nbytes > limit:
        raise WorkTooLargeError(
            f"{parameter}: {what} would need about {_fmt(nbytes)} of memory, above randvib's "
            f"limit of {_fmt(limit)} (half of the available memory by default); reduce "
            f"{parameter}, or raise the limit with rv.set_memory_limit(...) or "
            "RANDVIB_MEMORY_LIMIT")
