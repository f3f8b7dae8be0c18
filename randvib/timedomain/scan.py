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
``B1 == B0`` to round-off, as for average acceleration, of ``p_{i+1} + p_i``) and the
outputs ``[x, E x + F p]`` ONE real GEMM of ``[w | p]`` that folds ``2 Re(V w)``. Time runs
in cache-sized chunks: no series-long temporaries.

Precision is decided up front from the eigenvalues: the growth ``|lam|^-L`` inside a block
stays below :data:`GROWTH_MAX` (``L`` a power of two from the smallest ``|lam|``), and
:func:`scan_plan` returns None (the caller falls back to another path) when that forces
``L < 16``, when ``|lam| > 1`` (a growing recurrence), when the eigenvectors are
ill-conditioned (defective or nearly defective ``A``, e.g. an undamped rigid-body mode) or
the eigenvalues are not finite or do not come in conjugate pairs.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .compiled import INSTALL_HINT, available, recursion_kernel

__all__ = ["COND_MAX", "GROWTH_MAX", "ROUNDING_MAX", "ScanPlan", "run_scan", "scan_plan"]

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


def run_scan(plan: ScanPlan, p, x0, *, compiled: bool = False) -> np.ndarray:
    """The outputs ``[x, E x + F p]`` (nt, m [+ e]) of the recurrence driven by ``p``
    (nt, n_in) from ``x0`` (m,).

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

    Loads are not checked for NaN or inf here (a NaN propagates);
    :func:`randvib.timedomain.newmark` checks them before calling.

    Returns
    -------
    numpy.ndarray (nt, m [+ e])
        The states, then the extra outputs (row 0 from ``x0`` and ``p_0``).

    Raises
    ------
    ValueError
        If ``p`` has no step or the shapes of ``p`` or ``x0`` do not fit the plan.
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
    p = np.ascontiguousarray(p, dtype=float)
    x0 = np.asarray(x0, dtype=float)
    m = plan.modal.shape[1]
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
    out = np.empty((nt, plan.output_map.shape[1]))
    out[0, :m] = x0
    if plan.extra is not None:
        E, F = plan.extra
        out[0, m:] = E @ x0 + F @ p[0]
    if nt > 1:
        _scan_chunks(plan, p, plan.modal @ x0, out, recursion_kernel() if compiled else None)
    return out


def _scan_chunks(plan: ScanPlan, p, c0, out, kernel=None) -> None:
    """Rows 1 .. nt-1 of ``out``, chunk by chunk, from the modal state ``c0`` at step 0
    (``kernel``: the compiled modal recursion, else the blocked scan in numpy)."""
    L, k2 = plan.block, plan.load_map.shape[1]
    nt, n_in = p.shape
    nblk = min(plan.nblk, -(-(nt - 1) // L))
    steps = L * nblk
    modal = np.zeros((steps, k2))                       # w interleaved, contiguous
    flat = modal.reshape(nblk, L, k2)
    w = modal.view(complex).reshape(nblk, L, k2 // 2)
    # the output GEMM's input [w | p]: w itself without extra outputs, else a copy beside p
    # (the compiled recursion writes w there directly)
    gemm_in = modal if plan.extra is None else np.zeros((steps, plan.output_map.shape[0]))
    loads = np.zeros((steps, plan.load_map.shape[0]))
    drive = np.zeros((k2 // 2, nblk + 1, 1), complex)  # per mode [c_0, e_0 .. e_nb-1]
    drive[:, 0, 0] = c0
    ones = np.ones((1, L))
    if kernel is not None:
        state, lam = np.array(c0, dtype=complex), np.ascontiguousarray(plan.up[0])  # lam^1
        modes_in, modes_out = modal.view(complex), gemm_in[:, :k2].view(complex)
    for s in range(1, nt, steps):
        e = min(s + steps, nt)
        k = e - s
        nb = -(-k // L)
        rows = nb * L
        if plan.same:
            np.add(p[s:e], p[s - 1:e - 1], out=loads[:k])
        else:
            loads[:k, :n_in] = p[s:e]
            loads[:k, n_in:] = p[s - 1:e - 1]
        if kernel is not None:      # the recursion as one compiled loop, w written beside p
            np.matmul(loads[:k], plan.load_map, out=modal[:k])
            kernel(modes_in[:k], modes_out[:k], lam, state)
            if plan.extra is not None:
                gemm_in[:k, k2:] = p[s:e]
            np.matmul(gemm_in[:k], plan.output_map, out=out[s:e])
            continue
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
        if plan.extra is not None:
            gemm_in[:k, :k2] = modal[:k]
            gemm_in[:k, k2:] = p[s:e]
        np.matmul(gemm_in[:k], plan.output_map, out=out[s:e])
