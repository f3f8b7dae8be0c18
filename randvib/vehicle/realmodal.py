"""Real block-diagonal modal form of output FRFs, batched over designs (a leading axis).

The state matrix ``A = [[0, I], [-M^-1 K, -M^-1 C]]`` of a real model has its eigenvalues in
complex-conjugate pairs and an even number of real ones. Taking, for each pair, the real and
imaginary parts of one eigenvector (and, for two real eigenvalues, their two real
eigenvectors) gives a real basis ``V_R`` with ``A V_R = V_R J``, ``J`` block diagonal with
2x2 blocks ``J_k``. With ``s = i w`` and the road factor ``L`` (N wheels x T columns),

    z_k = (Q0_k + s Q1_k + s² Q2_k) L / det_k(s),      det_k(s) = s² + c1_k s + c0_k,
    Y   = C_eff z + (D0 + s D1) L,

where ``Q0 = J_adj P``, ``Q1 = P + J_adj R``, ``Q2 = R`` (``P = W Kf``, ``R = W Cf``,
``W = (V_R^-1)[:, n:] M^-1``, ``J_adj`` the adjugate part of ``(sI - J_k)^-1``),
``C_eff = Dq V_top + Dv V_bot + Da V_bot J``, ``D0 = Da M^-1 Kf + Ex`` and
``D1 = Da M^-1 Cf + Ev``. Every coefficient matrix is real, so the two matrix products over
all frequencies are real-times-complex (half the work of the complex pole–residue form), and
one complex reciprocal per 2x2 block (not per mode) is formed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._threads import limited
from .._workspace import borrow, give_back

__all__ = ["RealModalMaps", "ResponseEvaluator", "real_modal_maps"]

_COND_MAX = 1e8
SINGULAR_ON_GRID = ("f: the dynamic stiffness is singular on the grid (an undamped resonance or "
                    "a rigid-body mode at 0 Hz); move the grid off it or add damping")


@dataclass(frozen=True)
class RealModalMaps:
    """Coefficients of the real modal form for B designs (see the module docstring).

    Attributes
    ----------
    Q : ndarray, (B, 2n, 3N)
        ``[Q0 | Q1 | Q2]``, real.
    c0, c1 : ndarray, (B, n)
        Block denominators ``det_k(s) = s² + c1 s + c0`` [1/s², 1/s].
    G : ndarray, (B, p, 2n + 2N)
        ``[C_eff | D0 | D1]``, real.
    """

    Q: np.ndarray
    c0: np.ndarray
    c1: np.ndarray
    G: np.ndarray

    def rows(self, outputs: np.ndarray) -> RealModalMaps:
        """The maps of the outputs ``outputs`` (indices into the p outputs) only.

        Parameters
        ----------
        outputs : ndarray of int
            Output rows to keep, in the order wanted.

        Returns
        -------
        RealModalMaps
            The same ``Q``, ``c0``, ``c1``; ``G`` (B, len(outputs), 2n + 2N).

        Examples
        --------
        >>> import numpy as np
        >>> one = lambda x: np.array([[[x]]])
        >>> maps = real_modal_maps(one(1.0), one(0.2), one(4.0), one(4.0), one(0.0),
        ...                        np.array([[[1.0], [2.0]]]), np.zeros((1, 2, 1)),
        ...                        np.zeros((1, 2, 1)), np.zeros((1, 2, 1)), np.zeros((1, 2, 1)))
        >>> bool(np.array_equal(maps.rows(np.array([1])).G[:, 0], maps.G[:, 1]))
        True
        """
        return RealModalMaps(self.Q, self.c0, self.c1, np.ascontiguousarray(self.G[:, outputs]))

    def eigenvalues(self) -> np.ndarray:
        """The eigenvalues of every design (B, 2n) [1/s]: the roots of its blocks
        ``s² + c1 s + c0``."""
        root = np.sqrt((self.c1 * self.c1 - 4.0 * self.c0).astype(complex))
        return np.concatenate([0.5 * (-self.c1 + root), 0.5 * (-self.c1 - root)], axis=-1)

    def unstable(self) -> tuple[np.ndarray, np.ndarray]:
        """Which designs are unstable (B,) of bool, and each design's eigenvalue with the
        largest real part (B,) [1/s].

        Unstable: ``Re(lambda) > 1e-9 max|lambda|`` (an undamped or rigid-body mode, real
        part zero to round-off, is not).

        Examples
        --------
        Blocks ``s² + c1 s + 4``: damped, undamped, negatively damped.

        >>> maps = RealModalMaps(np.zeros((3, 2, 0)), np.full((3, 1), 4.0),
        ...                      np.array([[0.4], [0.0], [-0.4]]), np.zeros((3, 0, 2)))
        >>> bad, worst = maps.unstable()
        >>> bad.tolist(), worst.real.round(2).tolist()
        ([False, False, True], [-0.2, 0.0, 0.2])
        """
        return instability(self.eigenvalues())

    def modal_parameters(self) -> tuple[np.ndarray, np.ndarray]:
        """Natural frequency [Hz] and damping ratio of every block, each (B, n): for a
        complex pair ``sqrt(c0) / 2 pi`` and ``c1 / (2 sqrt(c0))``; a block of two real
        (overdamped) eigenvalues has damping ratio ``inf``."""
        under = self.c1 * self.c1 < 4.0 * self.c0
        wn = np.sqrt(np.where(under, self.c0, 1.0))
        return wn / (2.0 * np.pi), np.where(under, self.c1 / (2.0 * wn), np.inf)


def _real_basis(lam: np.ndarray, V: np.ndarray):
    """Pair the eigenvalues into real 2x2 blocks; None if they do not pair up."""
    B, m = lam.shape
    lam = lam.astype(complex, copy=False)
    V = V.astype(complex, copy=False)
    is_real = lam.imag == 0.0
    # LAPACK returns conjugate pairs next to each other; a stable sort keeps them so and
    # collects the real eigenvalues (an even number) at the end
    order = np.argsort(is_real, axis=1, kind="stable")
    lam = np.take_along_axis(lam, order, axis=1)
    V = np.take_along_axis(V, order[:, None, :], axis=2)
    first, second = lam[:, 0::2], lam[:, 1::2]
    cplx = first.imag != 0.0
    if np.any(cplx != (second.imag != 0.0)):
        return None
    if np.any(np.abs(second[cplx] - np.conj(first[cplx])) > 1e-12 * np.abs(first[cplx])):
        return None
    VR = np.empty((B, m, m))
    VR[:, :, 0::2] = V[:, :, 0::2].real
    VR[:, :, 1::2] = np.where(cplx[:, None, :], V[:, :, 0::2].imag, V[:, :, 1::2].real)
    # J_k = [[a, b], [-b, a]] for lam = a + ib; diag(lam1, lam2) for two real ones
    J11 = first.real
    J22 = np.where(cplx, first.real, second.real)
    J12 = np.where(cplx, first.imag, 0.0)
    J21 = -J12
    return VR, J11, J12, J21, J22


def _apply_block(J11, J12, J21, J22, X: np.ndarray) -> np.ndarray:
    """``J X`` for block-diagonal ``J`` and X (B, 2n, k)."""
    X1, X2 = X[:, 0::2], X[:, 1::2]
    out = np.empty_like(X)
    out[:, 0::2] = J11[:, :, None] * X1 + J12[:, :, None] * X2
    out[:, 1::2] = J21[:, :, None] * X1 + J22[:, :, None] * X2
    return out


@limited
def instability(lam: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Which rows of eigenvalues ``lam`` (B, m) [1/s] are unstable, ``Re(lambda) > 1e-9
    max|lambda|`` (an undamped or rigid-body mode, real part zero to round-off, is not),
    and each row's eigenvalue with the largest real part: ((B,) bool, (B,) complex).

    Examples
    --------
    >>> bad, worst = instability(np.array([[-1 + 2j, -1 - 2j], [1e-12 + 3j, 1e-12 - 3j]]))
    >>> bad.tolist(), worst.real.tolist()
    ([False, False], [-1.0, 1e-12])
    """
    lam = np.atleast_2d(lam)
    worst = lam[np.arange(lam.shape[0]), np.argmax(lam.real, axis=-1)]
    return worst.real > 1e-9 * np.abs(lam).max(axis=-1, initial=0.0), worst


def real_modal_maps(M, C, K, Kf, Cf, Dq, Dv, Da, Ex, Ev) -> RealModalMaps | None:
    """The real modal form of ``B`` designs; None if the eigenvectors are ill-conditioned.

    Parameters
    ----------
    M, C, K : ndarray, (B, n, n)
        Mass [kg], damping [N s/m] and stiffness [N/m] matrices (or rotational equivalents).
    Kf, Cf : ndarray, (B, n, N)
        Road-input stiffness and damping maps (generalised force per metre / per m/s).
    Dq, Dv, Da : ndarray, (B, p, n)
        Output maps of displacements, velocities and accelerations.
    Ex, Ev : ndarray, (B, p, N)
        Output maps of the road heights and road velocities.

    Examples
    --------
    >>> import numpy as np
    >>> one = lambda x: np.array([[[x]]])
    >>> maps = real_modal_maps(one(1.0), one(0.2), one(4.0), one(4.0), one(0.0), one(1.0),
    ...                        one(0.0), one(0.0), one(0.0), one(0.0))
    >>> maps.c0.round(12), maps.c1.round(12)       # det(s) = s² + 0.2 s + 4
    (array([[4.]]), array([[0.2]]))
    """
    B, n, _ = M.shape
    Minv = np.linalg.inv(M)
    A = np.zeros((B, 2 * n, 2 * n))
    A[:, :n, n:] = np.eye(n)
    A[:, n:, :n] = -Minv @ K
    A[:, n:, n:] = -Minv @ C
    lam, V = np.linalg.eig(A)
    basis = _real_basis(lam, V)
    if basis is None:
        return None
    VR, J11, J12, J21, J22 = basis
    try:
        VRinv = np.linalg.inv(VR)
    except np.linalg.LinAlgError:
        return None
    # condition number from Frobenius norms: >= the 2-norm one, <= 2n times it (inf for
    # the parallel eigenvectors of a free undamped coordinate: then no modal form)
    with np.errstate(over="ignore"):
        cond = np.linalg.norm(VR, axis=(1, 2)) * np.linalg.norm(VRinv, axis=(1, 2))
    if not np.all(cond < _COND_MAX):
        return None
    W = VRinv[:, :, n:] @ Minv                                      # (B, 2n, n)
    P, R = W @ Kf, W @ Cf                                           # (B, 2n, N)
    # J_adj = [[-J22, J12], [J21, -J11]] per block
    JP = _apply_block(-J22, J12, J21, -J11, P)
    JR = _apply_block(-J22, J12, J21, -J11, R)
    Q = np.concatenate([JP, P + JR, R], axis=2)
    Vtop, Vbot = VR[:, :n], VR[:, n:]
    # V_bot J: columns (2k, 2k+1) of V_bot mixed by J_k (J acts from the right)
    VbJ = np.empty_like(Vbot)
    VbJ[:, :, 0::2] = Vbot[:, :, 0::2] * J11[:, None] + Vbot[:, :, 1::2] * J21[:, None]
    VbJ[:, :, 1::2] = Vbot[:, :, 0::2] * J12[:, None] + Vbot[:, :, 1::2] * J22[:, None]
    Ceff = Dq @ Vtop + Dv @ Vbot + Da @ VbJ
    DaMinv = Da @ Minv
    G = np.concatenate([Ceff, DaMinv @ Kf + Ex, DaMinv @ Cf + Ev], axis=2)
    return RealModalMaps(Q=Q, c0=J11 * J22 - J12 * J21, c1=-(J11 + J22), G=G)


def _check_nonsingular(maps: RealModalMaps, w: np.ndarray) -> None:
    """Raise if a block's ``det_k(i w) = c0 - w² + i c1 w`` vanishes (to round-off) on the
    grid: an undamped mode on a grid point, or a rigid-body mode at 0 Hz."""
    c0, c1 = maps.c0, maps.c1
    w2 = w * w
    w2_max = w2.max()
    suspect = np.abs(c1) * w.max() <= 1e-9 * (np.abs(c0) + w2_max)
    if w[0] == 0.0:
        suspect |= np.abs(c0) <= 1e-12 * w2_max
    if suspect.any():             # (the (blocks x frequencies) check only for those few)
        c0s, c1s = c0[suspect][:, None], c1[suspect][:, None]
        det = np.abs(c0s - w2) + np.abs(c1s) * w
        if np.any(det <= 1e-9 * (np.abs(c0s) + w2)):
            raise ValueError(SINGULAR_ON_GRID)


class ResponseEvaluator:
    """Evaluates ``Y = H_y L`` of :class:`RealModalMaps` on one grid and road factor.

    Holds ``[L; s L; s² L]`` and the work arrays, reused across calls and borrowed from (and,
    by :meth:`close` or the ``with`` statement, given back to) a small pool, so that repeated
    analyses do not fault fresh pages in. Designs are evaluated one after the other in one
    work array of one design (the stack lives inside it), which stays in the CPU cache
    between the two products (measured 1.3-1.4x faster than batched products over a chunk
    of 29 designs, whose work arrays are 30 times larger).

    Parameters
    ----------
    w : ndarray, (nf,)
        Angular frequencies [rad/s].
    L : ndarray, (N, T, nf)
        Road factor [m/sqrt(Hz)] (``G_in = L L^H`` per frequency).
    n_blocks : int
        Number of 2x2 blocks (the model's DOF count ``n``).
    n_outputs : int
        Number of outputs ``p``: the most output rows (``maps.G``) a call may have.
    batch : int
        Largest number of designs per call.

    Examples
    --------
    >>> import numpy as np
    >>> one = lambda x: np.array([[[x]]])
    >>> maps = real_modal_maps(one(1.0), one(0.2), one(4.0), one(4.0), one(0.0), one(1.0),
    ...                        one(0.0), one(0.0), one(0.0), one(0.0))
    >>> w = np.array([0.0, 2.0])                      # static and resonant
    >>> with ResponseEvaluator(w, np.ones((1, 1, 2), complex), 1, 1) as evaluate:
    ...     Y = evaluate(maps).view(complex).ravel().copy()  # (its work array goes back)
    >>> Y.real.round(12).tolist(), Y.imag.round(12).tolist()  # 4/(4 - w² + 0.2 i w)
    ([1.0, 0.0], [0.0, -10.0])

    The sum of squares of each output's row, made while it is in the cache: 1 + 10²:

    >>> sums = np.empty((1, 1))
    >>> with ResponseEvaluator(w, np.ones((1, 1, 2), complex), 1, 1) as evaluate:
    ...     _ = evaluate(maps, sums=sums)
    >>> sums.round(9).tolist()
    [[101.0]]
    """

    def __init__(self, w, L, n_blocks: int, n_outputs: int, batch: int = 1):
        N, T, nf = L.shape
        self.w = np.asarray(w, dtype=float)
        self.shape = (N, T, nf)
        m = self.m = 2 * n_blocks
        k2 = 2 * T * nf
        # rows of Z: [z (m); L; s L; s² L] of one design, so that the numerator product
        # reads its input from the same array it writes z into
        self.Z: np.ndarray | None = borrow((m + 3 * N, k2))    # (None after close)
        self._own = [self.Z]
        L3 = self.Z[m:]
        stack = L3.view(complex).reshape(3, N, T, nf)
        stack[0] = L
        np.multiply(L, 1j * self.w, out=stack[1])
        np.multiply(L, -(self.w * self.w), out=stack[2])
        self.L3: np.ndarray | None = L3                                 # (3N, 2 T nf)
        self.rows = m + 2 * N
        inv = borrow((n_blocks, nf), complex)
        self.inv: np.ndarray | None = inv
        self._own.append(inv)
        self._out_shape = (batch, n_outputs, k2)
        self.Y: np.ndarray | None = None

    def __enter__(self) -> ResponseEvaluator:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        """Give the work arrays back (the evaluator cannot be called after this)."""
        give_back(*self._own)
        self._own = []
        self.Z = self.L3 = self.inv = self.Y = None

    @limited
    def __call__(self, maps: RealModalMaps, out: np.ndarray | None = None,
                 sums: np.ndarray | None = None) -> np.ndarray:
        """``Y`` as a float view (B, q, 2 T nf) of the complex (B, q, T, nf), ``q`` the
        output rows of ``maps.G`` (at most the ``n_outputs`` the evaluator was made for).

        Written to ``out`` if given (float, (>= B, >= q, 2 T nf), its first q rows), else to
        a work array that the next call overwrites and :meth:`close` gives back. With
        ``sums`` (float, (>= B, q)) each row's sum of squares ``sum |Y_q|²`` is written
        there too, while the design's rows are still in the cache (the variances, when ``L``
        carries the grid's quadrature weights)."""
        B, q = maps.Q.shape[0], maps.G.shape[1]
        _, T, nf = self.shape
        m, n = self.m, self.m // 2
        if out is None:
            if self.Y is None:
                self.Y = borrow(self._out_shape)
                self._own.append(self.Y)
            out = self.Y
        if q > out.shape[1]:
            raise ValueError(f"maps: {q} output rows, more than the {out.shape[1]} "
                             + ("of out" if out is not self.Y else "this evaluator was made "
                                "for"))
        if sums is not None and (sums.ndim != 2 or sums.shape[0] < B
                                 or sums.shape[1] != maps.G.shape[1]):
            raise ValueError(f"sums: expected shape (>= {B}, {maps.G.shape[1]}), got "
                             f"{sums.shape}")
        _check_nonsingular(maps, self.w)
        Z, L3, inv, w = self.Z, self.L3, self.inv, self.w
        if Z is None or L3 is None or inv is None:
            raise TypeError("ResponseEvaluator: called after close()")
        w2 = w * w
        z = Z[:m].view(complex).reshape(n, 2, T, nf)
        for b in range(B):            # (one design's work array stays in the cache)
            np.matmul(maps.Q[b], L3, out=Z[:m])                          # numerators
            np.subtract(maps.c0[b, :, None], w2, out=inv.real)          # 1/det_k(i w)
            np.multiply(maps.c1[b, :, None], w, out=inv.imag)
            np.reciprocal(inv, out=inv)
            z *= inv[:, None, None, :]
            np.matmul(maps.G[b], Z[:self.rows], out=out[b, :q])
            if sums is not None:
                np.vecdot(out[b, :q], out[b, :q], out=sums[b])
        return out[:B, :q]
