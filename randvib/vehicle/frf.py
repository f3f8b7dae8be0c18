"""Frequency-response matrices of vehicle models, batched over frequency (no Python loop).

``H_q(w) = [K - w² M + i w C]^-1 [Kf + i w Cf]`` (seed 003 eq. 69) is solved for all
frequencies at once with a stacked LAPACK solve; output FRFs follow from the output maps.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .._validate import as_frequency_grid
from ..warnings import GridResolutionWarning
from .realmodal import ResponseEvaluator, real_modal_maps

__all__ = ["FRF", "check_grid_resolution", "coordinate_frf", "frf"]

_TWO_PI = 2.0 * np.pi


@dataclass(frozen=True)
class FRF:
    """Frequency response ``H`` (nf, p, N) from N road heights [m] to p named outputs.

    ``H[k, i, j]`` is the complex amplitude of output ``i`` (its unit per metre) for a unit
    harmonic road height ``xi_j = e^{i w t}`` under wheel ``j``.
    """

    f: np.ndarray
    H: np.ndarray
    outputs: tuple[str, ...]
    inputs: tuple[str, ...]
    units: tuple[str, ...]

    def __call__(self, output: str, wheel: str | None = None) -> np.ndarray:
        """``H`` of one output, shape (nf, N), or (nf,) for one wheel."""
        i = self.outputs.index(output) if output in self.outputs else None
        if i is None:
            raise KeyError(f"output: unknown {output!r}; available {list(self.outputs)[:10]}...")
        if wheel is None:
            return self.H[:, i, :]
        if wheel not in self.inputs:
            raise KeyError(f"wheel: unknown {wheel!r}; wheels are {list(self.inputs)}")
        return self.H[:, i, self.inputs.index(wheel)]

    def magnitude(self, output: str, wheel: str) -> np.ndarray:
        """``|H|`` of one output to one wheel."""
        return np.abs(self(output, wheel))


def modal_factors(vehicle):
    """Pole–residue factors of the coordinate FRF, or None if the modes are ill-conditioned.

    With ``A = [[0, I], [-M^-1 K, -M^-1 C]] = V diag(lam) V^-1``,
    ``H_q(w) = V_top diag(1/(i w - lam)) (P + i w R)`` where ``P = W Kf``, ``R = W Cf`` and
    ``W = (V^-1)[:, n:] M^-1``.
    """
    cache = getattr(vehicle, "_modal_cache", None)
    if not isinstance(cache, dict):
        cache = vehicle._modal_cache = {}
    if "factors" in cache:
        return cache["factors"]
    n = vehicle.n_dof
    lam, V = np.linalg.eig(vehicle.state_matrix())
    if np.linalg.cond(V) > 1e8:
        result = None
    else:
        W = np.linalg.inv(V)[:, n:] @ np.linalg.inv(vehicle.M)
        result = (lam, V[:n], W @ vehicle.Kf, W @ vehicle.Cf)
    cache["factors"] = result
    return result


def coordinate_frf(vehicle, f, *, method: str = "auto") -> np.ndarray:
    """``H_q`` (nf, n, N): coordinate response per metre of road height at each wheel.

    ``method="solve"`` solves ``[K - w² M + i w C] H = Kf + i w Cf`` for all frequencies at
    once (stacked LAPACK); ``"modal"`` evaluates the pole–residue form of
    :func:`modal_factors` (a few matrix products, much faster for many frequencies);
    ``"auto"`` uses the modal form unless the eigenvectors are ill-conditioned.
    """
    f = as_frequency_grid(f)
    if method not in ("auto", "modal", "solve"):
        raise ValueError(f"method: must be 'auto', 'modal' or 'solve', got {method!r}")
    if method != "solve":
        fac = modal_factors(vehicle)
        if fac is not None:
            return _modal_eval(fac, f)
        if method == "modal":
            raise ValueError("method: the modal form is ill-conditioned for this model")
    return _solve(vehicle, f)


def _modal_eval(fac, f) -> np.ndarray:
    lam, Vt, P, R = fac
    iw = 1j * _TWO_PI * f
    Z = (P[None] + iw[:, None, None] * R[None]) / (iw[:, None] - lam[None, :])[:, :, None]
    return np.einsum("nr,frj->fnj", Vt, Z, optimize=True)


def _solve(vehicle, f) -> np.ndarray:
    w = _TWO_PI * f
    A = (vehicle.K[None] - (w ** 2)[:, None, None] * vehicle.M[None]
         + 1j * w[:, None, None] * vehicle.C[None])
    Q = vehicle.Kf[None] + 1j * w[:, None, None] * vehicle.Cf[None]
    try:
        return np.linalg.solve(A, Q)
    except np.linalg.LinAlgError:
        raise ValueError(
            "f: the dynamic stiffness is singular on the grid (an undamped resonance or a "
            "rigid-body mode at 0 Hz); move the grid off it or add damping"
        ) from None


def frf(vehicle, f, outputs: Sequence[str] | None = None, *, method: str = "auto") -> FRF:
    """FRF of named outputs (default all) of ``vehicle`` on the grid ``f`` [Hz].

    ``method`` as for :func:`coordinate_frf`; the output maps are applied as three matrix
    products over all frequencies at once.
    """
    f = as_frequency_grid(f)
    w = _TWO_PI * f
    Hq = coordinate_frf(vehicle, f, method=method)
    o = vehicle.outputs
    idx = o.index(outputs)
    Dq, Dv, Da, Ex, Ev = (m[idx] for m in (o.Dq, o.Dv, o.Da, o.Ex, o.Ev))
    nf, n, N = Hq.shape
    Hflat = np.ascontiguousarray(np.moveaxis(Hq, 1, 0)).reshape(n, nf * N)
    p = len(idx)
    Yq = (Dq @ Hflat).reshape(p, nf, N)
    Yv = (Dv @ Hflat).reshape(p, nf, N)
    Ya = (Da @ Hflat).reshape(p, nf, N)
    iw = (1j * w)[None, :, None]
    H = Yq + iw * Yv + iw ** 2 * Ya + Ex[:, None, :] + iw * Ev[:, None, :]
    H = np.ascontiguousarray(np.moveaxis(H, 0, 1))
    return FRF(f, H, tuple(o.labels[i] for i in idx), vehicle.wheel_names,
               tuple(o.units[i] for i in idx))


def real_modal_maps_of(vehicle, outputs: Sequence[str] | None = None):
    """The real block-diagonal modal form (:mod:`randvib.vehicle.realmodal`) of the named
    outputs of ``vehicle`` (cached on the model), or None when it is ill-conditioned."""
    cache = getattr(vehicle, "_modal_cache", None)
    if not isinstance(cache, dict):
        cache = vehicle._modal_cache = {}
    o = vehicle.outputs
    idx = tuple(o.index(outputs))
    if idx not in cache:
        mats = [vehicle.M, vehicle.C, vehicle.K, vehicle.Kf, vehicle.Cf]
        mats += [m[list(idx)] for m in (o.Dq, o.Dv, o.Da, o.Ex, o.Ev)]
        cache[idx] = real_modal_maps(*(m[None] for m in mats))
    return cache[idx]


def modal_response_factor(vehicle, f, input_factor, outputs=None) -> np.ndarray | None:
    """``Y = H_y L`` (p, T, nf) for an input factor ``L`` (N, T, nf) without forming H.

    Evaluated in the real modal form (two real-times-complex matrix products over all
    frequencies, :class:`~randvib.vehicle.realmodal.ResponseEvaluator`); None when that
    form is ill-conditioned (then use :func:`frf`)."""
    maps = real_modal_maps_of(vehicle, outputs)
    if maps is None:
        return None
    f = np.asarray(f, dtype=float)
    _, T, nf = input_factor.shape
    p = maps.G.shape[1]
    Y = np.empty((1, p, 2 * T * nf))
    with ResponseEvaluator(_TWO_PI * f, input_factor, vehicle.n_dof, p) as evaluate:
        evaluate(maps, out=Y)
    return Y[0].view(complex).reshape(p, T, nf)


def check_grid_resolution(vehicle, f, *, min_points: int = 5, stacklevel: int = 3) -> list[str]:
    """Warn for every mode inside the grid whose half-power band holds < ``min_points``.

    The half-power band of a mode with frequency ``f_n`` and damping ratio ``zeta`` is
    ``f_n (1 +- zeta)``. Returns the warning messages (also emitted as
    :class:`~randvib.warnings.GridResolutionWarning`).
    """
    f = np.asarray(f, dtype=float)
    modes = vehicle.modes()
    messages = []
    for fn, zeta, dom in zip(modes.frequency_hz, modes.damping_ratio, modes.dominant,
                             strict=True):
        if zeta >= 1.0 or not (f[0] <= fn <= f[-1]):
            continue
        lo, hi = fn * (1.0 - zeta), fn * (1.0 + zeta)
        count = int(np.count_nonzero((f >= lo) & (f <= hi)))
        if count < min_points:
            msg = (f"f: the grid has {count} point(s) across the half-power band "
                   f"{lo:.4g}–{hi:.4g} Hz of the {fn:.4g} Hz mode ({dom}, zeta={zeta:.3g}); "
                   f"use at least {min_points} (e.g. a finer or geometric grid)")
            warnings.warn(msg, GridResolutionWarning, stacklevel=stacklevel)
            messages.append(msg)
    return messages
