"""The modal recursion ``w_{i+1} = lam w_i + r_{i+1}`` compiled by Numba (optional).

With Numba installed (``pip install "randvib[fast]"``), ``newmark(..., method="compiled")``
(:func:`randvib.timedomain.newmark`, module :mod:`randvib.timedomain.scan`) runs its modal
coordinates through this one compiled loop instead of the blocked scaled cumulative sums of
numpy; the loads going in and the outputs coming out stay one real GEMM each. It is opt-in:
Numba's start-up and the loading of the cached loop cost about 1 s once per process
(measured here), more than the loop saves on one record of 10⁶ steps (0.05–0.1 s), so
it pays for many long records in one process, not for one. The loop is the
modal recurrence itself, step after step, so it has no growth inside a block to guard against
(the scan's other precision guards, on the eigenvectors' conditioning, still decide whether
the modal path is taken at all).

Numba is imported, and the loop compiled (cached on disk after the first time), on the first
call only: ``import randvib`` and every path that does not run it never load Numba.
"""

from __future__ import annotations

import functools
import importlib.util

import numpy as np

__all__ = ["available", "modal_recursion", "recursion_kernel"]

INSTALL_HINT = 'the compiled kernel needs Numba: pip install "randvib[fast]" (or numba)'


@functools.cache
def available() -> bool:
    """Whether Numba can be imported (the compiled kernel can run).

    Returns
    -------
    bool
        True when the ``numba`` package is installed.

    Examples
    --------
    >>> isinstance(available(), bool)
    True
    """
    return importlib.util.find_spec("numba") is not None


def _recursion(r, out, lam, state):                       # pragma: no cover (compiled)
    steps, k = r.shape
    for i in range(steps):
        for q in range(k):
            state[q] = lam[q] * state[q] + r[i, q]
            out[i, q] = state[q]


@functools.cache
def recursion_kernel():
    """The compiled loop ``kernel(r, out, lam, state)`` itself, without the checks of
    :func:`modal_recursion` (for callers that run it on many chunks of one series).

    Numba is imported and the loop compiled (or loaded from its on-disk cache) on the first
    call. Where Numba finds no writable cache location (a read-only installation without a
    writable ``NUMBA_CACHE_DIR`` or home directory) the loop is compiled without a cache,
    once per process (about 1 s more at its first call).

    Returns
    -------
    callable
        ``kernel(r, out, lam, state)`` with the arrays of :func:`modal_recursion`.

    Raises
    ------
    ImportError
        If Numba is not installed.

    Examples
    --------
    >>> import numpy as np
    >>> state = np.array([1.0 + 0j])
    >>> out = np.empty((3, 1), complex)
    >>> recursion_kernel()(np.zeros((3, 1), complex), out, np.array([0.5 + 0j]), state)
    >>> out[:, 0].real.tolist(), state.real.tolist()      # free decay 1/2, 1/4, 1/8
    ([0.5, 0.25, 0.125], [0.125])
    """
    if not available():
        raise ImportError(INSTALL_HINT)
    from numba import njit

    try:
        return njit(cache=True, nogil=True)(_recursion)
    except RuntimeError:        # no writable cache location (Numba's "no locator available")
        return njit(cache=False, nogil=True)(_recursion)   # compiled anew in each process


def modal_recursion(r: np.ndarray, lam: np.ndarray, state: np.ndarray,
                    out: np.ndarray | None = None) -> np.ndarray:
    """Run ``w_{i+1} = lam w_i + r_{i+1}`` over the rows of ``r``, from ``w_0 = state``.

    Parameters
    ----------
    r : numpy.ndarray (steps, k), complex
        Modal inputs ``r_1 .. r_steps`` [units of ``w``], one column per mode.
    lam : numpy.ndarray (k,), complex
        The modes' eigenvalues of the step (``|lam| <= 1`` for a stable scheme)
        [dimensionless].
    state : numpy.ndarray (k,), complex
        ``w_0``, the modal state before the first row; overwritten with the state after
        the last row, so that consecutive calls continue one series.
    out : numpy.ndarray (steps, k), complex, optional
        Where to write ``w_1 .. w_steps`` (any row stride; may be ``r`` itself). Default: a
        new array.

    Returns
    -------
    numpy.ndarray (steps, k), complex
        ``w_1 .. w_steps`` (``out`` when given).

    Raises
    ------
    ImportError
        If Numba is not installed.
    ValueError
        If the shapes do not fit together or an array is not complex.

    Examples
    --------
    A constant input sums a geometric series, ``w_i = (1 - lam^i) / (1 - lam)`` from rest:

    >>> import numpy as np
    >>> lam = np.array([0.9 + 0.1j])
    >>> w = modal_recursion(np.ones((50, 1), complex), lam, np.zeros(1, complex))
    >>> i = np.arange(1, 51)
    >>> bool(np.allclose(w[:, 0], (1 - lam[0] ** i) / (1 - lam[0]), rtol=1e-13, atol=0))
    True
    """
    steps, k = _check(r, lam, state)
    if out is None:
        out = np.empty((steps, k), complex)
    elif out.shape != (steps, k) or out.dtype != np.complex128:
        raise ValueError(f"out: expected a complex array of shape {(steps, k)}, got "
                         f"{out.dtype} {out.shape}")
    recursion_kernel()(r, out, lam, state)
    return out


def _check(r, lam, state) -> tuple[int, int]:
    """``(steps, k)``; ValueError naming the first array that does not fit."""
    for name, arr in (("r", r), ("lam", lam), ("state", state)):
        if not isinstance(arr, np.ndarray) or arr.dtype != np.complex128:
            raise ValueError(f"{name}: expected a complex128 array, got "
                             f"{getattr(arr, 'dtype', type(arr).__name__)}")
    if r.ndim != 2:
        raise ValueError(f"r: expected shape (steps, k), got {r.shape}")
    k = r.shape[1]
    if lam.shape != (k,):
        raise ValueError(f"lam: expected shape ({k},), got {lam.shape}")
    if state.shape != (k,):
        raise ValueError(f"state: expected shape ({k},), got {state.shape}")
    return r.shape[0], k
