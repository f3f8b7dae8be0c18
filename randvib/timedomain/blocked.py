"""A linear recurrence ``x_{i+1} = A x_i + B1 p_{i+1} + B0 p_i`` by blocks of steps: GEMMs.

The fast path of :func:`randvib.timedomain.newmark`. Within a block of ``b`` steps starting at
``s`` the recurrence is exact superposition,

    x_{s+j} = A^j x_s + sum_{l=0..j} T_{j,l} p_{s+l},        j = 1 .. b,

with ``T_{j,l} = A^{j-l} B1 + A^{j-l-1} B0`` (``T_{j,0} = A^{j-1} B0``, ``T_{j,j} = B1``): a
block lower-triangular Toeplitz matrix. The time series reshaped to one row per block
(``p`` is C-ordered, so this is a view), all blocks at once are three real GEMMs — the block's
own loads, the first load of the next block, and the free response ``A^j`` of the block's
starting state. The starting states themselves obey the same kind of recurrence over blocks,
``x_{s+b} = A^b x_s + z_b`` (``z_b`` the zero-state end of block ``b``), which is
``nt / b`` steps long and run by blocks in turn (down to a short plain loop): no
eigen-decomposition anywhere, only powers of ``A``, so defective or degenerate modes (an
undamped oscillator whose ``A^b`` is the identity) are exact too. The work per step grows
with the model as ``6 n² b`` (against ``~4 n²`` for a loop), so this path is for small
models (:data:`MAX_DOF`). Rows ``E x_i + F p_i`` (e.g. the
accelerations of a Newmark recurrence) are folded into the same products. The GEMMs
accumulate in place (BLAS ``dgemm`` with ``beta = 1``).
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import blas

__all__ = ["MAX_DOF", "BlockPlan", "block_plan", "run_blocked"]

BLOCK = 16         # steps per block: GEMM work ~ b per step, the block recurrence ~ 1/b
#: Largest model (DOFs) run by blocks; larger ones are run as modal sections.
MAX_DOF = 24


class BlockPlan:
    """The block matrices of a recurrence (see the module docstring) with ``r`` output rows
    per step: the state and, optionally, ``E x + F p``."""

    def __init__(self, A, B1, B0, extra=None, block: int = BLOCK):
        m, n_in = B1.shape
        b = self.b = int(block)
        R = np.eye(m) if extra is None else np.vstack([np.eye(m), extra[0]])
        Fp = None if extra is None else np.vstack([np.zeros((m, n_in)), extra[1]])
        r = self.rows = R.shape[0]
        powers = [np.eye(m)]
        for _ in range(b):
            powers.append(A @ powers[-1])
        # T_main: outputs of steps 1..b from loads 0..b-1; T_next: from load b
        T = np.zeros((b, r, b + 1, n_in))
        for j in range(1, b + 1):
            for k in range(0, j + 1):
                Tx = (powers[j - k] @ B1 if k >= 1 else 0.0) + (
                    powers[j - k - 1] @ B0 if k <= j - 1 else 0.0)
                T[j - 1, :, k] = R @ Tx
            if Fp is not None:
                T[j - 1, :, j] += Fp
        T = T.reshape(b * r, (b + 1) * n_in)
        self.main = np.asfortranarray(T[:, :b * n_in])        # (b r, b n_in)
        self.next = np.asfortranarray(T[:, b * n_in:])        # (b r, n_in)
        self.free = np.asfortranarray(np.vstack([R @ powers[j] for j in range(1, b + 1)]))
        # the zero-state end of a block (state rows only, step b) and the block recurrence
        self.end_main = np.ascontiguousarray(T[(b - 1) * r:(b - 1) * r + m, :b * n_in].T)
        self.end_next = np.ascontiguousarray(T[(b - 1) * r:(b - 1) * r + m, b * n_in:].T)
        self.Ab = powers[b]
        self._carry = None
        self.R, self.Fp, self.A, self.B1, self.B0 = R, Fp, A, B1, B0

    def carry(self) -> BlockPlan:
        """The plan of the recurrence over blocks, ``c_{k+1} = A^b c_k + z_k`` (made on
        first use)."""
        if self._carry is None:
            m = self.A.shape[0]
            self._carry = BlockPlan(self.Ab, np.zeros((m, m)), np.eye(m), None, self.b)
        return self._carry


def block_plan(A, B1, B0, extra=None, block: int = BLOCK) -> BlockPlan:
    """The :class:`BlockPlan` of ``x_{i+1} = A x_i + B1 p_{i+1} + B0 p_i``."""
    return BlockPlan(A, B1, B0, extra, block)


def _starts(plan: BlockPlan, ends: np.ndarray, x0: np.ndarray) -> np.ndarray:
    """Block starting states ``c_0 = x0``, ``c_{k+1} = A^b c_k + z_k`` (nb + 1, m)."""
    nb, m = ends.shape
    if plan.b > 1 and nb >= 4 * plan.b:  # by blocks again: a recurrence b times shorter
        drive = np.vstack([ends, np.zeros((1, m))])           # z_k drives c_{k+1}
        return run_blocked(plan.carry(), drive, x0)
    c = np.empty((nb + 1, m))
    c[0] = x0
    for k in range(nb):
        c[k + 1] = plan.Ab @ c[k] + ends[k]
    return c


def run_blocked(plan: BlockPlan, p: np.ndarray, x0: np.ndarray) -> np.ndarray:
    """Output rows ``Y`` (nt, r) of the recurrence driven by ``p`` (nt, n_in) from ``x0``:
    ``Y[i, :m] = x_i`` and, with ``extra``, ``Y[i, m:] = E x_i + F p_i``."""
    p = np.ascontiguousarray(p, dtype=float)
    nt, n_in = p.shape
    b, r = plan.b, plan.rows
    nb = (nt - 1) // b
    Y = np.empty((nt, r))
    Y[0] = plan.R @ x0 + (0.0 if plan.Fp is None else plan.Fp @ p[0])
    if nb:
        P = p[:nb * b].reshape(nb, b * n_in)                  # block k: loads kb .. kb+b-1
        Pn = np.ascontiguousarray(p[b:nb * b + 1:b])           # load (k+1) b
        C = _starts(plan, P @ plan.end_main + Pn @ plan.end_next, x0)
        Yb = Y[1:nb * b + 1].reshape(nb, b * r)
        # Yb^T = main P^T + next Pn^T + free C^T, accumulated in place (Fortran views)
        np.matmul(P, plan.main.T, out=Yb)
        blas.dgemm(1.0, plan.next, Pn.T, beta=1.0, c=Yb.T, overwrite_c=True)
        blas.dgemm(1.0, plan.free, C[:nb].T, beta=1.0, c=Yb.T, overwrite_c=True)
        x = C[nb]
    else:
        x = x0
    for i in range(nb * b, nt - 1):                           # the last < b steps
        x = plan.A @ x + plan.B1 @ p[i + 1] + plan.B0 @ p[i]
        Y[i + 1] = plan.R @ x + (0.0 if plan.Fp is None else plan.Fp @ p[i + 1])
    return Y
