"""The modal recursion ``w_{i+1} = lam w_i + r_{i+1}`` compiled by Numba (optional).

With Numba installed (``pip install "randvib[fast]"``), ``newmark(..., method="compiled")``
(:func:`randvib.timedomain.newmark`, module :mod:`randvib.timedomain.scan`) runs its modal
coordinates through this one compiled loop instead of the blocked scaled cumulative sums of
numpy; the loads going in and the outputs coming out stay real GEMMs. With average
acceleration (``B1 == B0``) the loop of :func:`pair_recursion_kernel` also sums the load
rows ``p_i + p_{i+1}`` (in modal coordinates) and copies the loads beside the modal states
for the accelerations' product, so neither is a pass of numpy's of its own. It is opt-in:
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

__all__ = ["available", "modal_recursion", "pair_recursion_kernel", "recursion_kernel"]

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


def _pair_recursion(q, out, lam, state, rows, rows_out):  # pragma: no cover (compiled)
    steps, k = out.shape
    width = rows.shape[1]
    for i in range(steps):
        for j in range(k):
            state[j] = lam[j] * state[j] + (q[i, j] + q[i + 1, j])
            out[i, j] = state[j]
        for j in range(width):
            rows_out[i, j] = rows[i, j]


def _compile(fn):
    """``fn`` compiled by Numba (cached on disk where Numba finds a writable location)."""
    from numba import njit

    try:
        return njit(cache=True, nogil=True)(fn)
    except RuntimeError:        # no writable cache location (Numba's "no locator available")
        return njit(cache=False, nogil=True)(fn)   # compiled anew in each process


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
    return _compile(_recursion)


@functools.cache
def pair_recursion_kernel():
    """The compiled loop ``kernel(q, out, lam, state, rows, rows_out)`` of
    ``w_{i+1} = lam w_i + q_i + q_{i+1}``: the modal input of a load ``p_{i+1} + p_i``
    (average acceleration, where ``B1 == B0``) from the rows ``q_i`` of one product of the
    loads themselves, without their sum as a series of its own.

    ``q`` is (steps + 1, k) complex (rows ``q_0 .. q_steps``), ``out`` (steps, k) receives
    ``w_1 .. w_steps`` and may be ``q[:steps]`` itself (row ``i`` is read before it is
    overwritten) or have any row stride; ``lam`` and ``state`` as for
    :func:`modal_recursion`. In the same pass the real (steps, width) ``rows`` are copied
    to ``rows_out`` (e.g. the loads beside the modal states in one array, for one output
    product of both; width 0 for none). Compiled as :func:`recursion_kernel` is, and like
    it without checks: the caller guarantees the shapes (a ``q`` of fewer than steps + 1
    rows, or a ``rows_out`` narrower than ``rows``, reads or writes past their ends).

    Returns
    -------
    callable
        ``kernel(q, out, lam, state, rows, rows_out)``.

    Raises
    ------
    ImportError
        If Numba is not installed.

    Examples
    --------
    Equal inputs ``q_i = 1`` add 2 per step: from rest with ``lam = 1/2``, ``w`` runs
    2, 3, 3.5 (``w_{i+1} = w_i / 2 + 2``), written over ``q`` itself:

    >>> import numpy as np
    >>> q = np.ones((4, 1), complex)
    >>> state, none = np.zeros(1, complex), np.zeros((3, 0))
    >>> pair_recursion_kernel()(q, q[:3], np.array([0.5 + 0j]), state, none, none)
    >>> q[:3, 0].real.tolist(), state.real.tolist()
    ([2.0, 3.0, 3.5], [3.5])
    """
    if not available():
        raise ImportError(INSTALL_HINT)
    return _compile(_pair_recursion)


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
