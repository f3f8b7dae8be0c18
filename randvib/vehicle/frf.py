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


def coordinate_frf(vehicle, f) -> np.ndarray:
    """``H_q`` (nf, n, N): coordinate response per metre of road height at each wheel."""
    f = as_frequency_grid(f)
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


def frf(vehicle, f, outputs: Sequence[str] | None = None) -> FRF:
    """FRF of named outputs (default all) of ``vehicle`` on the grid ``f`` [Hz]."""
    f = as_frequency_grid(f)
    w = _TWO_PI * f
    Hq = coordinate_frf(vehicle, f)
    o = vehicle.outputs
    idx = o.index(outputs)
    Dq, Dv, Da, Ex, Ev = (m[idx] for m in (o.Dq, o.Dv, o.Da, o.Ex, o.Ev))
    D = Dq[None] + 1j * w[:, None, None] * Dv[None] - (w ** 2)[:, None, None] * Da[None]
    H = D @ Hq + (Ex[None] + 1j * w[:, None, None] * Ev[None])
    return FRF(f, H, tuple(o.labels[i] for i in idx), vehicle.wheel_names,
               tuple(o.units[i] for i in idx))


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
