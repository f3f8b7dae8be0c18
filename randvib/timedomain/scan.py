"""A linear recurrence ``x_{i+1} = A x_i + B1 p_{i+1} + B0 p_i`` as a modal blocked scan.

The default fast path of :func:`randvib.timedomain.newmark`. With ``A = V diag(lam) V^-1``
the modal coordinates ``w = V^-1 x`` obey ``w_{i+1} = lam w_i + r_{i+1}`` with the modal
input ``r_{i+1} = G1 p_{i+1} + G0 p_i`` (``G1 = V^-1 B1``, ``G0 = V^-1 B0``). ``A`` is real:
of each complex-conjugate pair only ``lam`` is kept (weight 2, ``x = 2 Re(V w)`` for the
pair), real eigenvalues with weight 1. Within a block of ``L`` steps that starts after the
state ``c_b``,

    w_{bL+j} = lam^(j+1) (c_b + sum_{l<=j} lam^-(l+1) r_{bL+l}),      j = 0 .. L-1,

one scaled cumulative sum per block. The block starts follow
``c_{b+1} = lam^L (c_b + e_b)`` (``e_b`` the block's whole scaled sum, one GEMV per block),
which for a chunk of ``nblk`` blocks is a small lower-triangular Toeplitz product with
entries ``lam^(L(b-b'))`` (all ``<= 1`` in modulus); each start is added to its block's
first scaled input, so the cumulative sum yields the bracket directly. The modal inputs are
ONE real GEMM of the loads (the complex coordinates interleaved as re/im floats; with
``B1 == B0`` to round-off, as for average acceleration, of ``p_{i+1} + p_i``, or with the
compiled recursion of ``p_i`` itself, the recursion adding the rows ``q_i + q_{i+1}``) and the
outputs ``[x, E x + F p]`` real GEMMs that fold ``2 Re(V w)``: one per column group asked
for (:func:`run_scan_split`: Newmark's ``u``, ``v`` and ``a`` as arrays of their own), of
``w`` for the states and of ``w`` and ``p`` for the extra outputs. Time runs in cache-sized
chunks: no series-long temporaries; the loads are checked for NaN and inf chunk by chunk
as they are read.

Precision is decided up front from the eigenvalues: the growth ``|lam|^-L`` inside a block
stays below :data:`GROWTH_MAX` (``L`` a power of two from the smallest ``|lam|``), and
:func:`scan_plan` returns None (the caller falls back to another path) when that forces
``L < 16``, when ``|lam| > 1`` (a growing recurrence), when the eigenvectors are
ill-conditioned (defective or nearly defective ``A``, e.g. an undamped rigid-body mode) or
the eigenvalues are not finite or do not come in conjugate pairs.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from itertools import pairwise

import numpy as np

from .._validate import check_finite_array
from .compiled import INSTALL_HINT, available, pair_recursion_kernel, recursion_kernel

__all__ = ["COND_MAX", "GROWTH_MAX", "ROUNDING_MAX", "ScanPlan", "run_scan", "run_scan_split",
           "scan_plan"]

#: Largest growth ``|lam|^-L`` of the scaled inputs inside a block.
GROWTH_MAX = 1e4
#: Largest condition number of the eigenvector matrix ``V``.
COND_MAX = 1e5
#: Largest ``eps cond(V) / min |1 - lam|`` (over the modes not within 1e-9 of 1): a time
#: step far below the slowest period puts ``lam`` near 1, and the modal coordinates'
#: rounding, amplified by ``1 / |1 - lam|``, then shows against the loop (measured: the
#: scan's difference from the loop is 0.1–0.3 times this measure over the whole record, up
#: to 20 times on its smallest column).
ROUNDING_MAX = 1e-10
_CARRY_BYTES = 4e6     # the block-start matrix of a chunk: at most this
_BLOCK_MIN, _BLOCK_MAX = 16, 256
_CHUNK = 2048          # steps per chunk (L * nblk): the chunk's buffers stay in cache


@dataclass(frozen=True)
class ScanPlan:
    """The modal blocked scan of a recurrence (see the module docstring).

    Attributes
    ----------
    block : int
        Steps per block ``L``.
    nblk : int
        Blocks per chunk.
    modal : numpy.ndarray (k, m), complex
        Rows of ``V^-1`` of the kept eigenvalues: ``w = modal @ x``.
    load_map : numpy.ndarray (n_in or 2 n_in, 2 k)
        Real map of ``p_{i+1} + p_i`` (when ``B1 == B0``) or of ``[p_{i+1}, p_i]`` to the
        interleaved real and imaginary parts of the modal input.
    same : bool
        ``B1 == B0``.
    output_map : numpy.ndarray (2 k [+ n_in], m [+ e])
        Real map of ``[w interleaved | p]`` to the outputs ``[x | E x + F p]``.
    down, up : numpy.ndarray (L, k), complex
        ``lam^-(j+1)`` and ``lam^(j+1)``, ``j = 0 .. L-1``.
    carry : numpy.ndarray (k, nblk + 1, nblk + 1), complex
        Block starts ``c_b`` (rows ``b = 0 .. nblk``) from ``[c_0, e_0 .. e_(nblk-1)]``:
        ``lam^(L b)`` in column 0, ``lam^(L (b - b'))`` in column ``b' + 1`` for ``b' < b``
        (lower triangular Toeplitz, entries ``<= 1`` in modulus).
    extra : tuple of numpy.ndarray or None
        ``(E, F)`` of the extra outputs.

    Examples
    --------
    An undamped oscillator (``omega dt`` = 0.1, average acceleration: ``|lam| = 1``) keeps
    one eigenvalue of its pair and the longest block:

    >>> import numpy as np
    >>> from randvib.timedomain.newmark import newmark_recurrence
    >>> rec = newmark_recurrence(np.eye(1), np.zeros((1, 1)), np.array([[1.0]]), 0.1)
    >>> plan = scan_plan(rec.A, rec.B1, rec.B0)
    >>> plan.block, plan.modal.shape, plan.same
    (256, (1, 2), True)
    """

    block: int
    nblk: int
    modal: np.ndarray
    load_map: np.ndarray
    same: bool
    output_map: np.ndarray
    down: np.ndarray
    up: np.ndarray
    carry: np.ndarray
    extra: tuple[np.ndarray, np.ndarray] | None


def _kept_modes(A, eig=None):
    """Eigenvalues, eigenvectors and ``V^-1`` rows kept (one of each pair) and their
    weights, or None when ``A`` fails the precision guard (``eig``: ``np.linalg.eig(A)``
    if already made)."""
    if not np.isfinite(A).all():
        return None
    lam, V = np.linalg.eig(A) if eig is None else eig
    if not np.isfinite(lam).all() or not np.isfinite(V).all():
        return None
    cond = float(np.linalg.cond(V))
    if np.abs(lam).max() > 1.0 + 1e-12 or cond > COND_MAX:
        return None
    # lam -> 1 (dt far below a period) amplifies the modal rounding by 1 / |1 - lam|; a
    # mode within 1e-9 of 1 (a damped rigid body: exactly 1) is an accumulator over any
    # record, its rounding growing with the steps as in the loop
    gap = np.abs(1.0 - lam)
    moving = gap[gap > 1e-9]
    if moving.size and np.finfo(float).eps * cond / float(moving.min()) > ROUNDING_MAX:
        return None
    tol = 1e-12 * max(1.0, float(np.abs(lam).max()))
    up, down = lam[lam.imag > tol], lam[lam.imag < -tol]
    if up.size != down.size or not np.allclose(np.sort_complex(up),
                                               np.sort_complex(down.conj()),
                                               rtol=0, atol=1e-12):
        return None                              # the pairs do not close up
    real = np.abs(lam.imag) <= tol
    keep = real | (lam.imag > tol)
    weight = np.where(real, 1.0, 2.0)[keep]
    return lam[keep], V[:, keep], np.linalg.inv(V)[keep], weight


def _block_length(lam) -> int | None:
    """The longest power-of-two block (<= 256) whose growth ``|lam|^-L`` stays below
    :data:`GROWTH_MAX`; None below 16."""
    smallest = float(np.abs(lam).min())
    if smallest >= 1.0:
        return _BLOCK_MAX
    if smallest < GROWTH_MAX ** (-1.0 / _BLOCK_MIN):            # (0 included)
        return None
    longest = np.log(GROWTH_MAX) / -np.log(smallest)
    return int(min(_BLOCK_MAX, 2 ** int(np.floor(np.log2(longest)))))


def _interleaved(G) -> np.ndarray:
    """Real (n_in, 2 k) map to ``[Re, Im]`` interleaved of the complex (k, n_in) map ``G``."""
    R = np.empty((G.shape[1], 2 * G.shape[0]))
    R[:, 0::2] = G.T.real
    R[:, 1::2] = G.T.imag
    return R


def scan_plan(A, B1, B0, extra=None, *, chunk: int = _CHUNK,
              eig: tuple[np.ndarray, np.ndarray] | None = None) -> ScanPlan | None:
    """The :class:`ScanPlan` of ``x_{i+1} = A x_i + B1 p_{i+1} + B0 p_i``, or None when the
    scan would lose precision (see the module docstring: use another path then).

    Parameters
    ----------
    A : numpy.ndarray (m, m)
        State transition [dimensionless; units of ``x`` over units of ``x``].
    B1, B0 : numpy.ndarray (m, n_in)
        Load maps of ``p_{i+1}`` and ``p_i`` [units of ``x`` per unit of ``p``].
    extra : tuple (E, F), optional
        Extra outputs ``E x + F p`` (e.g. Newmark accelerations [m/s²] with
        ``E = -M^-1 [K, C]``, ``F = M^-1``).
    chunk : int, default 2048
        Steps per chunk (rounded to whole blocks).
    eig : tuple of numpy.ndarray, optional
        ``np.linalg.eig(A)`` when the caller has it already (shared with a fallback path).

    Returns
    -------
    ScanPlan or None

    Raises
    ------
    ValueError
        If the shapes of ``A``, ``B1``, ``B0`` or ``extra`` do not fit together.

    Examples
    --------
    Heavy damping makes ``|lam|`` small, the growth inside a 16-step block too large: None.

    >>> import numpy as np
    >>> from randvib.timedomain.newmark import newmark_recurrence
    >>> rec = newmark_recurrence(np.eye(1), np.array([[1e4]]), np.array([[1e6]]), 0.01)
    >>> scan_plan(rec.A, rec.B1, rec.B0) is None
    True
    """
    A = np.asarray(A, dtype=float)
    B1, B0 = np.asarray(B1, dtype=float), np.asarray(B0, dtype=float)
    _check_shapes(A, B1, B0, extra)
    modes = _kept_modes(A, eig)
    if modes is None:
        return None
    lam, Vk, Gk, weight = modes
    L = _block_length(lam)
    if L is None:
        return None
    # blocks per chunk: the chunk's steps, with a block-start matrix of bounded size
    nblk = max(1, min(int(chunk) // L, int(np.sqrt(_CARRY_BYTES / (16.0 * lam.size))) - 1))
    scale = np.abs(B1).max(axis=1, keepdims=True)           # per row: u and v differ
    same = bool((np.abs(B1 - B0) <= 1e-13 * scale).all())   # B1 == B0 to round-off
    load_map = _interleaved(Gk @ B1) if same else np.vstack([_interleaved(Gk @ B1),
                                                             _interleaved(Gk @ B0)])
    Vt = weight[:, None] * Vk.T                                   # (k, m)
    n_extra = 0
    if extra is not None:
        E, F = (np.asarray(a, dtype=float) for a in extra)
        Vt = np.hstack([Vt, Vt @ E.T])
        n_extra = F.shape[1]
    output_map = np.zeros((2 * lam.size + n_extra, Vt.shape[1]))
    output_map[0:2 * lam.size:2] = Vt.real                         # x = Re(sum weight V w)
    output_map[1:2 * lam.size:2] = -Vt.imag
    if extra is not None:
        output_map[2 * lam.size:, A.shape[0]:] = F.T
    # lam^(j+1), j = 0 .. L-1, by running products (a tenth of the cost of complex powers;
    # relative rounding below L eps)
    up = np.cumprod(np.broadcast_to(lam, (L, lam.size)), axis=0)
    return ScanPlan(L, nblk, Gk, load_map, same, output_map, 1.0 / up, up,
                    _carry_matrix(up[-1], nblk), None if extra is None else (E, F))


def _check_shapes(A, B1, B0, extra) -> None:
    """Raise ValueError naming the first matrix whose shape does not fit ``A`` (m, m)."""
    if A.ndim != 2 or A.shape[0] != A.shape[1]:
        raise ValueError(f"A: expected a square matrix, got shape {A.shape}")
    m = A.shape[0]
    if B1.ndim != 2 or B1.shape[0] != m:
        raise ValueError(f"B1: expected shape ({m}, n_in), got {B1.shape}")
    if B0.shape != B1.shape:
        raise ValueError(f"B0: expected the shape of B1 {B1.shape}, got {B0.shape}")
    if extra is not None:
        E, F = (np.asarray(a) for a in extra)
        if E.ndim != 2 or E.shape[1] != m:
            raise ValueError(f"extra: E expected shape (e, {m}), got {E.shape}")
        if F.shape != (E.shape[0], B1.shape[1]):
            raise ValueError(f"extra: F expected shape ({E.shape[0]}, {B1.shape[1]}), got "
                             f"{F.shape}")


def _carry_matrix(lam_block, nblk: int) -> np.ndarray:
    """(k, nblk+1, nblk+1): ``c_b = lam_L^b c_0 + sum_{b'<b} lam_L^(b-b') e_b'`` as rows
    ``b = 0 .. nblk`` applied to ``[c_0, e_0 .. e_(nblk-1)]``."""
    b = np.arange(nblk + 1)
    lag = b[:, None] - b[None, :] + 1                 # column c >= 1 holds e_(c-1)
    lag[:, 0] = b
    powers = np.where(lag >= 0, lag, 0)
    mat = lam_block[:, None, None] ** powers[None]
    mat[:, (lag < 0) | ((lag == 0) & (b[None, :] > 0))] = 0.0
    return mat


def run_scan(plan: ScanPlan, p, x0, *, compiled: bool = False,
             loads_name: str = "p") -> np.ndarray:
    """The outputs ``[x, E x + F p]`` (nt, m [+ e]) of the recurrence driven by ``p``
    (nt, n_in) from ``x0`` (m,), as one array (:func:`run_scan_split` gives column groups
    as arrays of their own).

    Parameters
    ----------
    plan : ScanPlan
        From :func:`scan_plan`.
    p : numpy.ndarray (nt, n_in)
        Loads [units of ``p``], ``p_i`` at step ``i``.
    x0 : numpy.ndarray (m,)
        State at step 0 [units of ``x``].
    compiled : bool, default False
        Run the modal coordinates through the Numba-compiled recursion
        (:mod:`randvib.timedomain.compiled`) instead of the blocked scan in numpy (same
        results to rounding; needs Numba).
    loads_name : str, default "p"
        What error messages call the loads (:func:`randvib.timedomain.newmark`: ``load``).

    The loads are checked for NaN and inf chunk by chunk, as the scan reads them (no
    separate pass over the record).

    Returns
    -------
    numpy.ndarray (nt, m [+ e])
        The states, then the extra outputs (row 0 from ``x0`` and ``p_0``).

    Raises
    ------
    ValueError
        If ``p`` has no step, holds NaN or inf, or the shapes of ``p`` or ``x0`` do not
        fit the plan.
    ImportError
        With ``compiled=True`` if Numba is not installed.

    Examples
    --------
    Free vibration of an undamped oscillator (``k = m = 1``) from ``u0 = 1`` keeps
    ``|u|`` max = 1 and its energy ``(u² + v²) / 2``:

    >>> import numpy as np
    >>> from randvib.timedomain.newmark import newmark_recurrence
    >>> rec = newmark_recurrence(np.eye(1), np.zeros((1, 1)), np.eye(1), 0.05)
    >>> x = run_scan(scan_plan(rec.A, rec.B1, rec.B0), np.zeros((5000, 1)), [1.0, 0.0])
    >>> round(float(np.abs(x[:, 0]).max()), 9), bool(np.allclose((x ** 2).sum(1), 1.0))
    (1.0, True)
    """
    return run_scan_split(plan, p, x0, (plan.output_map.shape[1],), compiled=compiled,
                          loads_name=loads_name)[0]


def run_scan_split(plan: ScanPlan, p, x0, widths: Sequence[int], *,
                   compiled: bool = False, loads_name: str = "p") -> tuple[np.ndarray, ...]:
    """The outputs of :func:`run_scan`, their columns in consecutive groups of the given
    widths, each group an array of its own (C-contiguous).

    Each group is written by a product of its own per chunk: for a Newmark record's
    ``u``, ``v`` and ``a`` three arrays of (nt, n) instead of one of (nt, 3 n), which
    glibc serves from its heap up to three times longer records (below its 32 MiB mmap
    threshold a freed array's pages are reused instead of being mapped and zeroed afresh;
    measured on the 7-DOF car with the compiled recursion: 12.5 ms instead of 19.8 ms at
    2·10⁵ steps; 76 instead of 85 ms at 10⁶ steps, where all arrays are fresh pages).

    Parameters
    ----------
    plan : ScanPlan
        From :func:`scan_plan`.
    p : numpy.ndarray (nt, n_in)
        Loads [units of ``p``], ``p_i`` at step ``i``.
    x0 : numpy.ndarray (m,)
        State at step 0 [units of ``x``].
    widths : sequence of int
        Column counts of the groups (each >= 1), summing to the plan's outputs ``m [+ e]``.
    compiled, loads_name
        As for :func:`run_scan`.

    Returns
    -------
    tuple of numpy.ndarray
        One (nt, width) array per group, in order.

    Raises
    ------
    ValueError
        If ``widths`` do not split the outputs, ``p`` has no step, holds NaN or inf, or
        the shapes of ``p`` or ``x0`` do not fit the plan.
    ImportError
        With ``compiled=True`` if Numba is not installed.

    Examples
    --------
    Positions and velocities of an undamped oscillator as two arrays, equal to the
    columns of :func:`run_scan` to rounding (the products differ in shape):

    >>> import numpy as np
    >>> from randvib.timedomain.newmark import newmark_recurrence
    >>> rec = newmark_recurrence(np.eye(1), np.zeros((1, 1)), np.eye(1), 0.05)
    >>> plan = scan_plan(rec.A, rec.B1, rec.B0)
    >>> u, v = run_scan_split(plan, np.zeros((5000, 1)), [1.0, 0.0], (1, 1))
    >>> x = run_scan(plan, np.zeros((5000, 1)), [1.0, 0.0])
    >>> u.shape, bool(np.allclose(np.hstack([u, v]), x, rtol=0, atol=1e-13))
    ((5000, 1), True)
    """
    p = np.ascontiguousarray(p, dtype=float)
    x0 = np.asarray(x0, dtype=float)
    m = plan.modal.shape[1]
    n_out = plan.output_map.shape[1]
    widths = tuple(int(w) for w in widths)
    if not widths or min(widths) < 1 or sum(widths) != n_out:
        raise ValueError(f"widths: expected column counts >= 1 summing to the plan's "
                         f"{n_out} outputs, got {widths}")
    n_in = plan.load_map.shape[0] // (1 if plan.same else 2)
    if p.ndim != 2 or p.shape[1] != n_in:
        raise ValueError(f"p: expected shape (nt, {n_in}), got {p.shape}")
    if x0.shape != (m,):
        raise ValueError(f"x0: expected shape ({m},), got {x0.shape}")
    nt = p.shape[0]
    if nt < 1:
        raise ValueError("p: needs at least one time step, got 0")
    if compiled and not available():
        raise ImportError(f"compiled=True: {INSTALL_HINT}")
    finite = _FiniteRows(p, loads_name)
    finite.check(0, 1)
    first = np.empty(n_out)
    first[:m] = x0
    if plan.extra is not None:
        E, F = plan.extra
        first[m:] = E @ x0 + F @ p[0]
    groups = list(pairwise(np.cumsum((0, *widths))))
    outs = tuple(np.empty((nt, w)) for w in widths)
    for out, (a, b) in zip(outs, groups, strict=True):
        out[0] = first[a:b]
    if nt > 1:
        kernel = None if not compiled else (pair_recursion_kernel() if plan.same
                                            else recursion_kernel())
        _scan_chunks(plan, p, plan.modal @ x0, outs, _output_blocks(plan, groups), finite,
                     kernel)
    return outs


def _output_blocks(plan: ScanPlan, groups) -> list[tuple]:
    """Per column group ``(a, b)`` of the outputs: its rows of the output map on the modal
    states (2 k, b - a), on the loads (n_in, b - a) and on both ``[w | p]`` (2 k + n_in,
    b - a); the last two None for a group of states only (their rows on the loads are
    zero)."""
    k2, m = plan.load_map.shape[1], plan.modal.shape[1]
    return [(np.ascontiguousarray(plan.output_map[:k2, a:b]),
             np.ascontiguousarray(plan.output_map[k2:, a:b]) if b > m else None,
             np.ascontiguousarray(plan.output_map[:, a:b]) if b > m else None)
            for a, b in groups]


def _scan_chunks(plan: ScanPlan, p, c0, outs, blocks, finite, kernel=None) -> None:
    """Rows 1 .. nt-1 of each of ``outs`` (its :func:`_output_blocks` in ``blocks``),
    chunk by chunk, from the modal state ``c0`` at step 0, each chunk's loads checked by
    ``finite`` (a :class:`_FiniteRows`) first (``kernel``: the compiled modal recursion,
    of pairs of load rows where ``plan.same``, else the blocked scan in numpy)."""
    L, k2 = plan.block, plan.load_map.shape[1]
    nt, n_in = p.shape
    nblk = min(plan.nblk, -(-(nt - 1) // L))
    steps = L * nblk
    with_p = any(on_p is not None for _, on_p, _ in blocks)
    pairs = kernel is not None and plan.same
    modal = np.zeros((steps + 1, k2))       # w interleaved, contiguous (+ the row q_e)
    if pairs:
        # the kernel writes w and copies p beside it: [w | p], one product per group
        joined = np.zeros((steps, k2 + (n_in if with_p else 0)))
        states, p_beside = joined[:, :k2], joined[:, k2:]
    else:
        # the loads' sums or pairs; a group with extra outputs: its product on the loads in
        # place, that on w added
        loads = np.zeros((steps, plan.load_map.shape[0]))
        states, spare = modal, [np.empty((0, 0) if on_p is None else (steps, on_p.shape[1]))
                                for _, on_p, _ in blocks]
    if kernel is not None:
        state, lam = np.array(c0, dtype=complex), np.ascontiguousarray(plan.up[0])  # lam^1
        modes = modal.view(complex)
        modes_out = states.view(complex)
    else:
        flat = modal[:steps].reshape(nblk, L, k2)
        w = modal[:steps].view(complex).reshape(nblk, L, k2 // 2)
        drive = np.zeros((k2 // 2, nblk + 1, 1), complex)  # per mode [c_0, e_0 .. e_nb-1]
        drive[:, 0, 0] = c0
        ones = np.ones((1, L))
    for s in range(1, nt, steps):
        e = min(s + steps, nt)
        k = e - s
        finite.check(s, e)
        if pairs:                   # q_i = G p_i, rows s-1 .. e-1, then w (and p) by the loop
            np.matmul(p[s - 1:e], plan.load_map, out=modal[:k + 1])
            kernel(modes[:k + 1], modes_out[:k], lam, state, p[s:e, :p_beside.shape[1]],
                   p_beside[:k])
            for out, (on_w, on_p, on_both) in zip(outs, blocks, strict=True):
                if on_p is None:
                    np.matmul(states[:k], on_w, out=out[s:e])
                else:
                    np.matmul(joined[:k], on_both, out=out[s:e])
            continue
        if plan.same:
            np.add(p[s:e], p[s - 1:e - 1], out=loads[:k])
        else:
            loads[:k, :n_in] = p[s:e]
            loads[:k, n_in:] = p[s - 1:e - 1]
        if kernel is not None:      # the recursion as one compiled loop, in place
            np.matmul(loads[:k], plan.load_map, out=modal[:k])
            kernel(modes[:k], modes[:k], lam, state)
        else:
            _blocked_chunk(plan, loads, modal, flat, w, drive, ones, k)
        for out, (on_w, on_p, _), buf in zip(outs, blocks, spare, strict=True):
            if on_p is None:
                np.matmul(modal[:k], on_w, out=out[s:e])
            else:
                np.matmul(p[s:e], on_p, out=out[s:e])
                np.matmul(modal[:k], on_w, out=buf[:k])
                out[s:e] += buf[:k]


def _blocked_chunk(plan: ScanPlan, loads, modal, flat, w, drive, ones, k: int) -> None:
    """The modal states of one chunk of ``k`` steps into ``modal[:k]`` by the blocked
    scan in numpy (``drive[:, 0]`` carries the state from chunk to chunk)."""
    L = plan.block
    nb = -(-k // L)
    rows = nb * L
    if k < rows:
        loads[k:rows] = 0.0
    np.matmul(loads[:rows], plan.load_map, out=modal[:rows])
    wb = w[:nb]
    wb *= plan.down
    # the blocks' scaled sums e_b (a GEMV each), then the block starts c_0 .. c_nb
    drive[:, 1:nb + 1, 0] = np.matmul(ones, flat[:nb])[:, 0].view(complex).T
    starts = np.matmul(plan.carry[:, :nb + 1, :nb + 1], drive[:, :nb + 1])[:, :, 0]
    wb[:, 0] += starts[:, :nb].T                     # the start enters the running sum
    drive[:, 0, 0] = starts[:, nb]
    np.cumsum(wb, axis=1, out=wb)
    wb *= plan.up


class _FiniteRows:
    """Checks rows of the loads for NaN and inf as the scan reaches them, while they are in
    cache (one bool buffer of a chunk, no pass of its own over the record); a bad row is
    reported by :func:`~randvib._validate.check_finite_array`, as every other input."""

    def __init__(self, p: np.ndarray, name: str) -> None:
        self.p, self.name = p, name
        self.mask = np.empty((0, p.shape[1]), bool)

    def check(self, start: int, stop: int) -> None:
        """Raise ValueError naming the loads and the first bad flat index in rows
        ``start .. stop - 1`` (the rows before ``start`` were checked already)."""
        rows = self.p[start:stop]
        if self.mask.shape[0] < rows.shape[0]:
            self.mask = np.empty(rows.shape, bool)
        mask = self.mask[:rows.shape[0]]
        np.isfinite(rows, out=mask)
        if not mask.all():          # (the first bad value lies in these rows)
            check_finite_array(self.name, self.p[:stop])
