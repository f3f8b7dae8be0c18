"""Reusable work arrays for the hot paths (internal).

Large temporaries that are freed and re-allocated on every call are, depending on the
allocator's state, handed back to the operating system each time and faulted in again page by
page — measured at up to 2 ms per 7-DOF analysis at 4096 frequencies, as much as the
arithmetic. The hot paths borrow their internal work arrays here and give them back when done.

Thread-safe without locks: ``dict.pop`` and assignment are atomic under the GIL, so a
concurrent caller that finds no spare array simply allocates its own. At most
``MAX_ARRAYS`` spares (together at most ``MAX_BYTES``) are kept.
"""

from __future__ import annotations

import numpy as np

MAX_ARRAYS = 6
MAX_BYTES = 64e6

_spares: dict[tuple, np.ndarray] = {}


def borrow(shape: tuple[int, ...], dtype=float) -> np.ndarray:
    """An uninitialised array of ``shape`` and ``dtype`` (a spare one when available)."""
    key = (tuple(shape), np.dtype(dtype).str)
    arr = _spares.pop(key, None)
    return np.empty(key[0], dtype) if arr is None else arr


def give_back(*arrays: np.ndarray) -> None:
    """Return arrays obtained from :func:`borrow` (the caller must not use them after)."""
    for arr in arrays:
        if arr.nbytes > MAX_BYTES:
            continue
        _spares[(arr.shape, arr.dtype.str)] = arr
        try:
            while len(_spares) > MAX_ARRAYS or \
                    sum(a.nbytes for a in list(_spares.values())) > MAX_BYTES:
                _spares.pop(next(iter(_spares)), None)              # the oldest spare
        except (RuntimeError, StopIteration):  # another thread changed the dict: fine
            pass
