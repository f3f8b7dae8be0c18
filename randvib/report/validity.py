"""Whether each case lies inside the linear model's validity, against stated thresholds.

The frequency-domain model is linear: it holds while every wheel stays on the road (the
tire cannot pull) and the suspension stays off its bump stops. For the Gaussian response a
case is flagged when

* its largest dynamic load coefficient ``DLC = sigma_P / P0`` exceeds ``max_dlc``,
* its largest lift-off probability ``P(P0 + P < 0) = Phi(-1/DLC)`` exceeds
  ``max_liftoff_probability`` (Sun 2013, §3.3 [sun2013]), or
* with a travel limit ``L`` (the spec's ``validity.stroke_limit``), the probability that a
  stroke leaves ``[-L, L]``, ``erfc(L / (sqrt 2 sigma_s))``, exceeds
  ``max_stroke_exceedance``.

Numerical warnings raised while the case was computed (grid resolution, variance
truncation, variances infinite in theory) are kept with the case, apart from the flags.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
from scipy import special

__all__ = ["DEFAULT_THRESHOLDS", "Validity", "assess", "stroke_exceedance"]

#: The thresholds used when a spec does not state them (``[validity]``).
DEFAULT_THRESHOLDS = {"max_dlc": 0.333, "max_liftoff_probability": 1e-3,
                      "max_stroke_exceedance": 1e-3}


def stroke_exceedance(sigma: float, limit: float) -> float:
    """``P(|s| > limit)`` of a zero-mean Gaussian stroke of RMS ``sigma`` [m].

    Examples
    --------
    >>> round(stroke_exceedance(0.01, 0.03), 6)        # 3 sigma: 2 Phi(-3)
    0.0027
    """
    if not np.isfinite(sigma):
        return 1.0
    if sigma <= 0.0:
        return 0.0
    return float(special.erfc(limit / (np.sqrt(2.0) * sigma)))


@dataclass(frozen=True)
class Validity:
    """One case against the thresholds.

    ``dlc``/``dlc_wheel``: the largest DLC [–] and its wheel; ``liftoff``/``liftoff_wheel``
    the largest lift-off probability; ``stroke_rms`` [m] and ``stroke_exceedance`` of the
    stroke with the largest RMS (``stroke``), None without strokes or without a limit;
    ``flags``: why the case is outside the validity (empty: valid); ``warnings``: the
    numerical warnings of the case.
    """

    dlc: float | None
    dlc_wheel: str | None
    liftoff: float | None
    liftoff_wheel: str | None
    stroke: str | None
    stroke_rms: float | None
    stroke_exceedance: float | None
    thresholds: dict
    flags: tuple[str, ...]
    warnings: tuple[str, ...]

    @property
    def valid(self) -> bool:
        """No threshold exceeded."""
        return not self.flags

    def to_dict(self) -> dict:
        """Plain-Python dict (JSON-serialisable; infinite values become None later)."""
        out = asdict(self)
        out["flags"], out["warnings"], out["valid"] = list(self.flags), list(self.warnings), \
            self.valid
        return out


def _largest(values: dict) -> tuple[str | None, float | None]:
    if not values:
        return None, None
    key = max(values, key=lambda k: values[k] if np.isfinite(values[k]) else np.inf)
    return key, float(values[key])


def assess(indices, thresholds: dict, warnings: tuple[str, ...] = ()) -> Validity:
    """The validity of one case from its :class:`~randvib.ride.RideIndices`.

    ``thresholds``: ``max_dlc``, ``max_liftoff_probability``, optional ``stroke_limit`` [m]
    and ``max_stroke_exceedance`` (missing keys take :data:`DEFAULT_THRESHOLDS`).

    Examples
    --------
    >>> from types import SimpleNamespace as NS
    >>> ri = NS(dlc={"FL": 0.4, "RL": 0.2}, liftoff_probability={"FL": 0.0062, "RL": 3e-7},
    ...         stroke_rms={"FL": 0.01})
    >>> v = assess(ri, {"max_dlc": 0.333, "max_liftoff_probability": 1e-3})
    >>> v.valid, v.flags
    (False, ('DLC 0.4 at FL > 0.333', 'P(lift-off) 0.0062 at FL > 0.001'))
    """
    th = {**DEFAULT_THRESHOLDS, **thresholds}
    flags = []
    wheel, dlc = _largest(indices.dlc)
    lo_wheel, liftoff = _largest(indices.liftoff_probability)
    if dlc is not None and not dlc <= th["max_dlc"]:
        flags.append(f"DLC {dlc:.3g} at {wheel} > {th['max_dlc']:.3g}")
    if liftoff is not None and not liftoff <= th["max_liftoff_probability"]:
        flags.append(f"P(lift-off) {liftoff:.3g} at {lo_wheel} > "
                     f"{th['max_liftoff_probability']:.3g}")
    stroke, sigma = _largest(indices.stroke_rms)
    exceed = None
    if sigma is not None and th.get("stroke_limit") is not None:
        limit = th["stroke_limit"]
        exceed = stroke_exceedance(sigma, limit)
        if not exceed <= th["max_stroke_exceedance"]:
            flags.append(f"P(|stroke {stroke}| > {1e3 * limit:.3g} mm) {exceed:.3g} > "
                         f"{th['max_stroke_exceedance']:.3g}")
    return Validity(dlc, wheel, liftoff, lo_wheel, stroke, sigma, exceed, th, tuple(flags),
                    tuple(warnings))
