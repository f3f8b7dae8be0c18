"""Ride frequencies of the body: the undamped modes dominated by its bounce, pitch and roll.

The undamped modes of ``K phi = lambda M phi`` are computed for a batch of designs at once
(one batched symmetric eigen-decomposition of ``L^-1 K L^-T``, ``M = L L^T``). The
*bounce*, *pitch* and *roll* modes are the modes with the largest share of their kinetic
energy ``phi_c (M phi)_c`` in the body's heave, pitch and roll coordinate (``body.z``,
``body.pitch``, ``body.roll``), assigned greedily by that share so that no mode is counted
twice. Their frequencies are the *ride frequencies* of ride-comfort practice; the ratio of
the pitch to the bounce frequency is the quantity of Olley's flat-ride guidelines (Gillespie
1992, ch. 5 [gillespie1992]).

Eigenvalue sensitivities (M-normalised ``phi``): ``d lambda = phi^T (dK - lambda dM) phi``,
exact for distinct eigenvalues.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

__all__ = ["BODY_MODES", "BodyModes", "body_modes"]

#: Body mode -> the coordinate that dominates it (and the output label that marks it).
BODY_MODES = {"bounce": ("body.z", "body.disp"), "pitch": ("body.pitch", "body.pitch"),
              "roll": ("body.roll", "body.roll")}


@dataclass(frozen=True)
class BodyModes:
    """Undamped body modes of B designs.

    Attributes
    ----------
    frequency : dict of ndarray
        ``{"bounce"/"pitch"/"roll": (B,)}`` natural frequencies [Hz] (the modes the model
        has).
    eigenvalue : dict of ndarray
        ``{mode: (B,)}`` ``lambda = omega²`` [1/s²].
    shape : dict of ndarray
        ``{mode: (B, n)}`` M-normalised mode shapes.
    """

    frequency: dict[str, np.ndarray]
    eigenvalue: dict[str, np.ndarray]
    shape: dict[str, np.ndarray]

    def eigenvalue_derivative(self, mode: str, dK: np.ndarray, dM: np.ndarray) -> np.ndarray:
        """``d lambda`` (B, P) of one mode for matrix derivatives ``dK``, ``dM`` (B, P, n, n)."""
        phi = self.shape[mode]
        lam = self.eigenvalue[mode]
        dA = dK - lam[:, None, None, None] * dM
        return np.einsum("bi,bpij,bj->bp", phi, dA, phi)

    def frequency_derivative(self, mode: str, dK: np.ndarray, dM: np.ndarray) -> np.ndarray:
        """``d f`` [Hz per unit of each parameter] (B, P): ``d lambda / (8 pi² f)``."""
        f = self.frequency[mode]
        return self.eigenvalue_derivative(mode, dK, dM) / (8.0 * np.pi ** 2 * f[:, None])


def body_modes(M: np.ndarray, K: np.ndarray, dofs: Sequence[str]) -> BodyModes:
    """The bounce, pitch and roll modes of designs with matrices ``M``, ``K`` (B, n, n).

    Parameters
    ----------
    M, K : ndarray, (B, n, n) or (n, n)
        Mass and stiffness matrices (SI).
    dofs : sequence of str
        Coordinate names; ``body.z``, ``body.pitch``, ``body.roll`` mark the body's.

    Returns
    -------
    BodyModes
        With the modes whose coordinate the model has.

    Examples
    --------
    >>> import numpy as np
    >>> m, k = 400.0, 1600.0 * np.pi ** 2               # sqrt(k/m)/(2 pi) = 1 Hz
    >>> modes = body_modes(np.diag([m]), np.diag([k]), ["body.z"])
    >>> round(float(modes.frequency["bounce"][0]), 12)
    1.0
    """
    M = np.asarray(M, dtype=float)
    K = np.asarray(K, dtype=float)
    if M.ndim == 2:
        M, K = M[None], K[None]
    dofs = list(dofs)
    coords = {mode: dofs.index(c) for mode, (c, _) in BODY_MODES.items() if c in dofs}
    if not coords:
        return BodyModes({}, {}, {})
    Lc = np.linalg.cholesky(M)
    Linv = np.linalg.inv(Lc)
    A = Linv @ K @ np.swapaxes(Linv, 1, 2)
    lam, U = np.linalg.eigh(0.5 * (A + np.swapaxes(A, 1, 2)))
    phi = np.swapaxes(Linv, 1, 2) @ U                                   # (B, n, n) columns
    share = phi * (M @ phi)                                             # (B, n dofs, n modes)
    B = M.shape[0]
    rows = np.arange(B)
    taken = np.zeros((B, lam.shape[1]), dtype=bool)
    picked: dict[str, np.ndarray] = {}
    # greedy: the (coordinate, mode) pair with the largest share first, per design
    names = list(coords)
    pair_share = np.stack([share[:, coords[m], :] for m in names], axis=1)   # (B, c, modes)
    done = np.zeros((B, len(names)), dtype=bool)
    for _ in names:
        masked = np.where(done[:, :, None] | taken[:, None, :], -np.inf, pair_share)
        flat = masked.reshape(B, -1).argmax(axis=1)
        c, k = np.divmod(flat, lam.shape[1])
        done[rows, c] = True
        taken[rows, k] = True
        for j, name in enumerate(names):
            sel = c == j
            picked.setdefault(name, np.zeros(B, dtype=int))[sel] = k[sel]
    eig = {m: lam[rows, picked[m]] for m in names}
    freq = {m: np.sqrt(np.maximum(eig[m], 0.0)) / (2.0 * np.pi) for m in names}
    shape = {m: phi[rows, :, picked[m]] for m in names}
    return BodyModes(freq, eig, shape)
