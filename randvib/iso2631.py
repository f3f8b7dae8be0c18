"""ISO 2631-1:1997 whole-body vibration: weightings, dose values, health and comfort guidance.

Everything randvib takes from ISO 2631-1:1997 ("Mechanical vibration and shock — Evaluation
of human exposure to whole-body vibration — Part 1: General requirements") lives here [iso2631];
each function names the clause it follows.

* Frequency weightings (Annex A definition; Table 3 factors): :func:`weighting`.
* Vibration dose value relations (clause 6.3.2): :func:`estimated_vdv` (eVDV = 1.4 a_w T^¼),
  :func:`vdv_for_exposure`, :func:`combined_vdv`.
* Health guidance caution zone (Annex B, eq. B.1 and B.2): :func:`caution_zone_rms`,
  :func:`caution_zone_vdv`, :func:`health_guidance`.
* Comfort (clause 8, Annex C): :func:`comfort_reaction`, :func:`comfort_reactions`, the point
  vibration total value with the standard's multiplying factors (:data:`AXIS_FACTORS`,
  :func:`vibration_total_value`, :func:`overall_vibration_total_value`) and its evaluation from
  a randvib response spectrum (:func:`seat_vibration_total_value`).

No number here depends on ISO 2631-1:1997/Amd 1:2010.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from ._validate import check_nonnegative, check_positive

__all__ = [
    "ANNEX_C_BANDS",
    "AXIS_FACTORS",
    "CAUTION_ZONE_RMS_8H",
    "CAUTION_ZONE_VDV",
    "COMFORT_SCALE",
    "EVDV_FACTOR",
    "SEAT_AXIS_LABELS",
    "WEIGHTINGS",
    "CautionZone",
    "HealthGuidance",
    "SeatVibrationTotal",
    "caution_zone_rms",
    "caution_zone_vdv",
    "combined_vdv",
    "comfort_reaction",
    "comfort_reactions",
    "estimated_vdv",
    "health_guidance",
    "overall_vibration_total_value",
    "seat_vibration_total_value",
    "vdv_for_exposure",
    "vibration_total_value",
    "weighting",
]

_SQRT_HALF = 1.0 / np.sqrt(2.0)
_EIGHT_HOURS_S = 8.0 * 3600.0

#: ISO 2631-1:1997 Annex A filter parameters (Table 3 tabulates the resulting factors):
#: f1, f2 (band limits, Hz), f3, f4, Q4 (acceleration–velocity transition), f5, Q5, f6, Q6
#: (upward step); ``None`` = filter absent.
WEIGHTINGS: dict[str, dict[str, float | None]] = {
    "Wk": dict(f1=0.4, f2=100.0, f3=12.5, f4=12.5, Q4=0.63, f5=2.37, Q5=0.91, f6=3.35,
               Q6=0.91),
    "Wd": dict(f1=0.4, f2=100.0, f3=2.0, f4=2.0, Q4=0.63, f5=None, Q5=None, f6=None, Q6=None),
    "Wc": dict(f1=0.4, f2=100.0, f3=8.0, f4=8.0, Q4=0.63, f5=None, Q5=None, f6=None, Q6=None),
    "We": dict(f1=0.4, f2=100.0, f3=1.0, f4=1.0, Q4=0.63, f5=None, Q5=None, f6=None, Q6=None),
    "Wf": dict(f1=0.08, f2=0.63, f3=None, f4=0.25, Q4=0.86, f5=0.0625, Q5=0.80, f6=0.10,
               Q6=0.80),
}

#: ISO 2631-1 Annex C: likely reactions to the overall weighted RMS acceleration [m/s²], as
#: non-overlapping thresholds (upper limit of each band, used by :func:`comfort_reaction`).
COMFORT_SCALE = (
    (0.315, "not uncomfortable"),
    (0.63, "a little uncomfortable"),
    (1.0, "fairly uncomfortable"),
    (1.6, "uncomfortable"),
    (2.5, "very uncomfortable"),
    (np.inf, "extremely uncomfortable"),
)

#: ISO 2631-1 Annex C (C.2.3) bands as printed, which overlap: (from, to [m/s²], reaction).
ANNEX_C_BANDS = (
    (0.0, 0.315, "not uncomfortable"),
    (0.315, 0.63, "a little uncomfortable"),
    (0.5, 1.0, "fairly uncomfortable"),
    (0.8, 1.6, "uncomfortable"),
    (1.25, 2.5, "very uncomfortable"),
    (2.0, np.inf, "extremely uncomfortable"),
)

#: Multiplying factors k and weightings per measuring point and axis (clause 7.2.3 for
#: health, clause 8.2.2 for comfort of seated persons). Rotational axes (rx roll, ry pitch,
#: rz yaw) take angular accelerations [rad/s²] and k in m/rad.
AXIS_FACTORS: dict[str, dict[str, tuple[str, float]]] = {
    "seat": {"x": ("Wd", 1.0), "y": ("Wd", 1.0), "z": ("Wk", 1.0),
             "rx": ("We", 0.63), "ry": ("We", 0.40), "rz": ("We", 0.20)},
    "backrest": {"x": ("Wc", 0.8), "y": ("Wd", 0.5), "z": ("Wd", 0.4)},
    "feet": {"x": ("Wk", 0.25), "y": ("Wk", 0.25), "z": ("Wk", 0.40)},
    "health_seat": {"x": ("Wd", 1.4), "y": ("Wd", 1.4), "z": ("Wk", 1.0)},
}

#: eVDV = 1.4 a_w T^¼: the ratio VDV/(a_w T^¼) of a stationary random vibration of low crest
#: factor (clause 6.3.2 and Annex B; the same constant as BS 6841:1987).
EVDV_FACTOR = 1.4

#: Annex B, eq. B.1 (a_w T^½ = const): the caution zone's lower and upper bounds at 8 h
#: [m/s²], read off Figure B.1 (the lines pass 3 and 6 m/s² at 10 min).
CAUTION_ZONE_RMS_8H = (0.43, 0.86)

#: Annex B (B.3.1), eq. B.2 form: the VDV at the caution zone's lower and upper bound
#: [m/s^1.75].
CAUTION_ZONE_VDV = (8.5, 17.0)


def weighting(name: str, f) -> np.ndarray:
    """Complex ISO 2631-1 frequency weighting ``W(i 2 pi f)`` at frequencies ``f`` [Hz].

    ``W = Hh Hl Ht Hs`` (ISO 2631-1:1997 Annex A) with the band-limiting high- and low-pass
    Butterworth filters ``Hh(f1)``, ``Hl(f2)`` (Q = 1/sqrt 2), the acceleration–velocity
    transition ``Ht = (1 + s/w3) / (1 + s/(Q4 w4) + s²/w4²)`` and the upward step
    ``Hs = (1 + s/(Q5 w5) + s²/w5²) / (1 + s/(Q6 w6) + s²/w6²) (w5/w6)²``.

    Parameters
    ----------
    name : {"Wk", "Wd", "Wc", "We", "Wf"}
        Weighting (Wk vertical seat, Wd horizontal, Wc seat back, We rotational,
        Wf motion sickness).
    f : array_like
        Frequencies [Hz] (>= 0).

    Returns
    -------
    numpy.ndarray of complex
        The dimensionless weighting (for We: m/s² per rad/s² once multiplied by its k).

    References
    ----------
    ISO 2631-1:1997, Mechanical vibration and shock — Evaluation of human exposure to
    whole-body vibration — Part 1: General requirements, Annex A and Table 3.

    Examples
    --------
    >>> round(float(abs(weighting("Wk", 4.0))), 3), round(float(abs(weighting("Wd", 1.0))), 3)
    (0.967, 1.011)
    """
    if name not in WEIGHTINGS:
        raise ValueError(f"name: unknown weighting {name!r}; choose from {list(WEIGHTINGS)}")
    p: dict[str, Any] = WEIGHTINGS[name]
    f_arr = np.asarray(f, dtype=float)
    if np.any(~np.isfinite(f_arr)) or np.any(f_arr < 0):
        raise ValueError("f: frequencies must be finite and >= 0")
    s = 2j * np.pi * f_arr
    w1, w2, w4 = (2 * np.pi * p[k] for k in ("f1", "f2", "f4"))
    H = s ** 2 / (s ** 2 + w1 * s / _SQRT_HALF + w1 ** 2)
    H = H * w2 ** 2 / (s ** 2 + w2 * s / _SQRT_HALF + w2 ** 2)
    num_t = 1.0 if p["f3"] is None else 1.0 + s / (2 * np.pi * p["f3"])
    H = H * num_t / (1.0 + s / (p["Q4"] * w4) + (s / w4) ** 2)
    if p["f5"] is not None:
        w5, w6 = 2 * np.pi * p["f5"], 2 * np.pi * p["f6"]
        H = H * ((1.0 + s / (p["Q5"] * w5) + (s / w5) ** 2)
                 / (1.0 + s / (p["Q6"] * w6) + (s / w6) ** 2)) * (w5 / w6) ** 2
    return H


def comfort_reaction(aw: float) -> str:
    """ISO 2631-1 Annex C reaction to an overall weighted acceleration ``aw`` [m/s²].

    The annex's bands overlap; this uses the upper limit of each band as the threshold to the
    next (< 0.315 not uncomfortable, 0.315–0.63 a little, 0.63–1 fairly, 1–1.6 uncomfortable,
    1.6–2.5 very, > 2.5 extremely uncomfortable). :func:`comfort_reactions` lists every band
    that contains ``aw``.

    Parameters
    ----------
    aw : float
        Overall frequency-weighted acceleration (vibration total value) [m/s²], >= 0
        (``inf``, a variance infinite in theory, is extremely uncomfortable).

    Returns
    -------
    str
        One of the labels of :data:`COMFORT_SCALE`.

    Raises
    ------
    ValueError
        If ``aw`` is NaN or negative.

    Examples
    --------
    >>> comfort_reaction(0.9)
    'fairly uncomfortable'
    """
    if aw != math.inf:
        aw = check_nonnegative("aw", aw)
    for limit, label in COMFORT_SCALE:
        if aw < limit:
            return label
    return COMFORT_SCALE[-1][1]


def comfort_reactions(aw: float) -> tuple[str, ...]:
    """All ISO 2631-1 Annex C (C.2.3) reactions whose printed band contains ``aw`` [m/s²].

    The printed bands overlap, so 0.9 m/s² is both "fairly uncomfortable" (0.5–1) and
    "uncomfortable" (0.8–1.6).

    Parameters
    ----------
    aw : float
        Overall frequency-weighted acceleration [m/s²], >= 0.

    Returns
    -------
    tuple of str
        The labels of every band of :data:`ANNEX_C_BANDS` containing ``aw``.

    Examples
    --------
    >>> comfort_reactions(0.9)
    ('fairly uncomfortable', 'uncomfortable')
    """
    aw = check_nonnegative("aw", aw)
    return tuple(label for lo, hi, label in ANNEX_C_BANDS if lo <= aw <= hi)


def estimated_vdv(a_w: float, duration_s: float) -> float:
    """Estimated vibration dose value ``eVDV = 1.4 a_w T^¼`` [m/s^1.75].

    Parameters
    ----------
    a_w : float
        Frequency-weighted RMS acceleration [m/s²].
    duration_s : float
        Exposure duration T [s].

    Returns
    -------
    float
        eVDV [m/s^1.75].

    References
    ----------
    ISO 2631-1:1997 clause 6.3.2 and Annex B (the 1.4 factor as in BS 6841:1987, valid for
    low crest factors).

    Examples
    --------
    >>> round(estimated_vdv(0.5, 8 * 3600), 3)
    9.119
    """
    return EVDV_FACTOR * check_nonnegative("a_w", a_w) * check_positive(
        "duration_s", duration_s) ** 0.25


def vdv_for_exposure(vdv: float, measured_s: float, exposure_s: float) -> float:
    """VDV [m/s^1.75] of an exposure of ``exposure_s`` made of the measured vibration repeated.

    ``VDV_T = VDV_m (T / T_m)^¼`` — the fourth-power dose of stationary vibration grows with
    the fourth root of time (ISO 2631-1:1997 clause 6.3.2; :func:`combined_vdv` for unequal
    periods).

    Parameters
    ----------
    vdv : float
        VDV measured over ``measured_s`` [m/s^1.75], >= 0.
    measured_s : float
        Duration of the measurement [s], > 0.
    exposure_s : float
        Exposure duration [s], > 0.

    Returns
    -------
    float
        VDV of the exposure [m/s^1.75].

    Examples
    --------
    >>> round(vdv_for_exposure(2.0, 60.0, 16 * 60.0), 6)   # 16x the time: twice the VDV
    4.0
    """
    return check_nonnegative("vdv", vdv) * (
        check_positive("exposure_s", exposure_s) / check_positive("measured_s", measured_s)
    ) ** 0.25


def combined_vdv(vdvs) -> float:
    """Total VDV of consecutive periods ``(sum VDV_i⁴)^¼`` [m/s^1.75] (clause 6.3.2).

    Parameters
    ----------
    vdvs : array_like
        VDV of each period [m/s^1.75], 1-D, finite and >= 0.

    Returns
    -------
    float
        Total VDV [m/s^1.75].

    Examples
    --------
    >>> round(combined_vdv([1.0, 1.0]), 6) == round(2 ** 0.25, 6)
    True
    """
    v = np.asarray(vdvs, dtype=float)
    if v.ndim != 1 or v.size == 0 or np.any(~np.isfinite(v)) or np.any(v < 0):
        raise ValueError(f"vdvs: must be a non-empty 1-D list of finite values >= 0, got {vdvs!r}")
    return float(np.sum(v ** 4) ** 0.25)


@dataclass(frozen=True)
class CautionZone:
    """Where an exposure stands in the ISO 2631-1 Annex B health guidance caution zone.

    ``enter_s``/``leave_s`` [s]: exposure durations at which the zone is entered and left;
    ``zone`` at ``exposure_s`` [s]: "below", "within" or "above" (``None`` without an
    exposure); ``form``: "B.1" (a_w T^½) or "B.2" (VDV, T^¼); ``value``: the quantity compared
    (a_w [m/s²] for B.1, the exposure VDV [m/s^1.75] for B.2, ``None`` without an exposure).

    Parameters
    ----------
    form : str
        ``"B.1"`` or ``"B.2"``.
    enter_s, leave_s : float
        Exposure durations entering and leaving the zone [s].
    exposure_s : float, optional
        The exposure classified [s].
    zone : str, optional
        ``"below"``, ``"within"`` or ``"above"``.
    value : float, optional
        The quantity compared (see above).

    Examples
    --------
    >>> z = caution_zone_rms(0.5, 4 * 3600)
    >>> z.form, z.zone
    ('B.1', 'below')
    """

    form: str
    enter_s: float
    leave_s: float
    exposure_s: float | None = None
    zone: str | None = None
    value: float | None = None

    def to_dict(self) -> dict:
        """Plain-Python dict (JSON-serialisable).

        Returns
        -------
        dict
            The fields by name.

        Examples
        --------
        >>> sorted(caution_zone_rms(0.5, 8 * 3600).to_dict())
        ['enter_s', 'exposure_s', 'form', 'leave_s', 'value', 'zone']
        """
        return asdict(self)


def _zone(exposure_s, enter_s, leave_s):
    if exposure_s is None:
        return None
    return "below" if exposure_s < enter_s else ("within" if exposure_s <= leave_s else "above")


def caution_zone_rms(a_w: float, exposure_s: float | None = None) -> CautionZone:
    """Annex B eq. B.1 (``a_w1 T1^½ = a_w2 T2^½``): durations bounding the caution zone.

    The zone's bounds are the lines through :data:`CAUTION_ZONE_RMS_8H` at 8 h, so the zone is
    entered at ``T = 8 h (0.43 / a_w)²`` and left at ``T = 8 h (0.86 / a_w)²``.

    Parameters
    ----------
    a_w : float
        Frequency-weighted RMS acceleration [m/s²] (> 0), for health the highest of
        ``1.4 a_wx, 1.4 a_wy, a_wz`` (clause 7.2.3; :data:`AXIS_FACTORS` ``"health_seat"``).
    exposure_s : float, optional
        Daily exposure duration [s] to classify.

    Returns
    -------
    CautionZone
        The zone's bounds [s] (form ``"B.1"``) and, with ``exposure_s``, where it stands.

    References
    ----------
    ISO 2631-1:1997 Annex B (B.3.1, eq. B.1, Figure B.1). The guidance rests mainly on 4 h to
    8 h exposures; the standard asks for extreme caution with shorter ones.

    Examples
    --------
    >>> z = caution_zone_rms(0.5, 8 * 3600)
    >>> round(z.enter_s / 3600, 3), round(z.leave_s / 3600, 3), z.zone
    (5.917, 23.667, 'within')
    """
    a_w = check_positive("a_w", a_w)
    lo, hi = (_EIGHT_HOURS_S * (c / a_w) ** 2 for c in CAUTION_ZONE_RMS_8H)
    if exposure_s is not None:
        exposure_s = check_positive("exposure_s", exposure_s)
    return CautionZone("B.1", lo, hi, exposure_s, _zone(exposure_s, lo, hi),
                       None if exposure_s is None else a_w)


def caution_zone_vdv(vdv: float, measured_s: float,
                     exposure_s: float | None = None) -> CautionZone:
    """Annex B eq. B.2 form (VDV / T^¼ constant): durations bounding the caution zone.

    A vibration of dose ``vdv`` over ``measured_s`` has ``VDV(T) = vdv (T/measured_s)^¼``; the
    zone (:data:`CAUTION_ZONE_VDV`, 8.5 to 17 m/s^1.75) is entered at
    ``T = measured_s (8.5/vdv)⁴`` and left at ``T = measured_s (17/vdv)⁴``. For an a_w alone
    pass ``vdv = estimated_vdv(a_w, measured_s)``.

    Parameters
    ----------
    vdv : float
        VDV measured over ``measured_s`` [m/s^1.75], > 0.
    measured_s : float
        Duration of the measurement [s], > 0.
    exposure_s : float, optional
        Daily exposure duration [s] to classify.

    Returns
    -------
    CautionZone
        The zone's bounds [s] (form ``"B.2"``) and, with ``exposure_s``, where it stands
        (``value``: the VDV of the exposure).

    References
    ----------
    ISO 2631-1:1997 Annex B (B.3.1, eq. B.2) and clause 6.3.2.

    Examples
    --------
    >>> z = caution_zone_vdv(estimated_vdv(0.5, 3600.0), 3600.0)
    >>> round(z.enter_s, 1)        # = (8.5 / (1.4 * 0.5))^4 s
    21741.2
    """
    vdv = check_positive("vdv", vdv)
    measured_s = check_positive("measured_s", measured_s)
    lo, hi = (measured_s * (c / vdv) ** 4 for c in CAUTION_ZONE_VDV)
    value = None
    if exposure_s is not None:
        exposure_s = check_positive("exposure_s", exposure_s)
        value = vdv_for_exposure(vdv, measured_s, exposure_s)
    return CautionZone("B.2", lo, hi, exposure_s, _zone(exposure_s, lo, hi), value)


@dataclass(frozen=True)
class HealthGuidance:
    """ISO 2631-1 Annex B assessment of one daily exposure: both forms of the caution zone.

    ``rms`` follows eq. B.1 with the a_w; ``vdv`` the B.2 form with the measured VDV scaled to
    the exposure (or the eVDV when no VDV is given, ``vdv_source`` says which).

    Parameters
    ----------
    exposure_s : float
        Daily exposure duration [s].
    rms : CautionZone
        The eq. B.1 assessment.
    vdv : CautionZone
        The eq. B.2 assessment.
    vdv_source : str
        ``"eVDV"`` or ``"measured VDV"``.

    Examples
    --------
    >>> h = health_guidance(0.5, 8 * 3600)
    >>> h.rms.form, h.vdv.form
    ('B.1', 'B.2')
    """

    exposure_s: float
    rms: CautionZone
    vdv: CautionZone
    vdv_source: str

    def to_dict(self) -> dict:
        """Plain-Python dict (JSON-serialisable).

        Returns
        -------
        dict
            The fields by name.

        Examples
        --------
        >>> sorted(health_guidance(0.5, 8 * 3600).to_dict())
        ['exposure_s', 'rms', 'vdv', 'vdv_source']
        """
        return asdict(self)


def health_guidance(a_w: float, exposure_s: float, *, vdv: float | None = None,
                    measured_s: float | None = None) -> HealthGuidance:
    """Caution-zone status of a daily exposure of ``exposure_s`` [s] (ISO 2631-1 Annex B).

    ``a_w`` [m/s²] is classified with eq. B.1; the B.2 form uses ``vdv`` [m/s^1.75] measured
    over ``measured_s`` [s] when given, else the eVDV ``1.4 a_w T^¼`` (clause 6.3.2).

    Parameters
    ----------
    a_w : float
        Frequency-weighted RMS acceleration [m/s²], > 0.
    exposure_s : float
        Daily exposure duration [s], > 0.
    vdv : float, optional
        Measured VDV [m/s^1.75].
    measured_s : float, optional
        Duration the VDV was measured over [s] (required with ``vdv``).

    Returns
    -------
    HealthGuidance
        Both forms of the caution-zone assessment.

    Raises
    ------
    ValueError
        If ``vdv`` is given without ``measured_s``, or for a value out of range.

    Examples
    --------
    >>> h = health_guidance(0.5, 8 * 3600)
    >>> h.rms.zone, h.vdv.zone, h.vdv_source
    ('within', 'within', 'eVDV')
    """
    exposure_s = check_positive("exposure_s", exposure_s)
    rms = caution_zone_rms(a_w, exposure_s)
    if vdv is None:
        vdv_zone = caution_zone_vdv(estimated_vdv(a_w, exposure_s), exposure_s, exposure_s)
        source = "eVDV"
    else:
        if measured_s is None:
            raise ValueError("measured_s: required with vdv (the duration the VDV was "
                             "measured over)")
        vdv_zone = caution_zone_vdv(vdv, measured_s, exposure_s)
        source = "measured VDV"
    return HealthGuidance(exposure_s, rms, vdv_zone, source)


def vibration_total_value(a_w: Mapping[str, float], point: str = "seat") -> float:
    """Point vibration total value ``a_v = sqrt(sum k_j² a_wj²)`` [m/s²] (clause 6.5).

    Parameters
    ----------
    a_w : mapping
        Weighted RMS per axis of the point (keys among ``x y z rx ry rz``): translational
        [m/s²] weighted as :data:`AXIS_FACTORS` says, rotational [rad/s²] weighted with We.
        Axes left out contribute nothing.
    point : {"seat", "backrest", "feet", "health_seat"}
        Measuring point (and purpose) whose k factors apply: clause 8.2.2 for comfort,
        clause 7.2.3 (``"health_seat"``) for health.

    Returns
    -------
    float
        The point vibration total value ``a_v`` [m/s²].

    Examples
    --------
    >>> round(vibration_total_value({"z": 0.3, "rx": 0.4, "ry": 0.5}), 4)
    0.4399
    """
    if point not in AXIS_FACTORS:
        raise ValueError(f"point: unknown measuring point {point!r}; choose from "
                         f"{list(AXIS_FACTORS)}")
    factors = AXIS_FACTORS[point]
    total = 0.0
    for axis, value in a_w.items():
        if axis not in factors:
            raise ValueError(f"a_w: axis {axis!r} has no factor at point {point!r}; "
                             f"axes: {list(factors)}")
        total += (factors[axis][1] * check_nonnegative(f"a_w[{axis!r}]", value)) ** 2
    return math.sqrt(total)


def overall_vibration_total_value(point_values) -> float:
    """Overall vibration total value: root-sum-of-squares of point values [m/s²] (clause 8.2).

    Parameters
    ----------
    point_values : array_like
        Point vibration total values [m/s²], 1-D, finite and >= 0.

    Returns
    -------
    float
        The overall value [m/s²].

    Examples
    --------
    >>> overall_vibration_total_value([0.3, 0.4])
    0.5
    """
    v = np.asarray(point_values, dtype=float)
    if v.ndim != 1 or v.size == 0 or np.any(~np.isfinite(v)) or np.any(v < 0):
        raise ValueError(f"point_values: must be finite values >= 0, got {point_values!r}")
    return float(np.sqrt(np.sum(v ** 2)))


#: randvib output labels evaluated at the seat (clause 8.2.2 axes): the seat's vertical
#: acceleration and the body's roll (about x) and pitch (about y) accelerations, which are the
#: same at every point of the rigid body.
SEAT_AXIS_LABELS = {"z": ("seat.accel", "body.accel"), "rx": ("body.roll_accel",),
                    "ry": ("body.pitch_accel",)}


@dataclass(frozen=True)
class SeatVibrationTotal:
    """Seat point vibration total value from a model (clause 8.2.2, comfort of seated persons).

    ``a_w``: weighted RMS per axis (z [m/s²], rx/ry [rad/s²]); ``labels``: the randvib
    output each axis came from; ``k``: the factors used; ``a_v`` [m/s²]; ``missing``: the
    seat axes the model does not provide (randvib's vehicles move in heave, pitch and roll
    only: no fore-aft x, lateral y or yaw rz).

    Parameters
    ----------
    a_w : dict of str to float
        Weighted RMS per axis.
    labels : dict of str to str
        The output each axis came from.
    k : dict of str to float
        Multiplying factors of the axes.
    a_v : float
        The seat's vibration total value [m/s²].
    missing : tuple of str
        Seat axes the model does not provide.

    Examples
    --------
    >>> import randvib as rv
    >>> res = rv.analyze(rv.vehicles.half_car(), rv.road.ISO8608("B"), speed=20.0)
    >>> sv = seat_vibration_total_value(res)
    >>> sorted(sv.a_w), sv.k
    (['ry', 'z'], {'z': 1.0, 'ry': 0.4})
    """

    a_w: dict[str, float]
    labels: dict[str, str]
    k: dict[str, float]
    a_v: float
    missing: tuple[str, ...]

    def to_dict(self) -> dict:
        """Plain-Python dict (JSON-serialisable).

        Returns
        -------
        dict
            The fields by name.

        Examples
        --------
        >>> sv = SeatVibrationTotal({"z": 0.3}, {"z": "seat.accel"}, {"z": 1.0}, 0.3, ())
        >>> sorted(sv.to_dict())
        ['a_v', 'a_w', 'k', 'labels', 'missing']
        """
        return asdict(self)


def seat_vibration_total_value(spectrum) -> SeatVibrationTotal:
    """Seat point vibration total value of a randvib response (ISO 2631-1 clause 8.2.2).

    Weights ``seat.accel`` (or ``body.accel``) with Wk (z, k = 1) and ``body.roll_accel``,
    ``body.pitch_accel`` with We (rx k = 0.63, ry k = 0.40 m/rad), each
    ``a_wj = sqrt(integral |W|² G df)``, and combines them with clause 6.5.

    Parameters
    ----------
    spectrum : Spectrum or Analysis
        One-sided response PSDs (an :class:`~randvib.analysis.Analysis` gives its
        ``.spectrum``).

    Returns
    -------
    SeatVibrationTotal
        Per-axis weighted values, factors and the total ``a_v`` [m/s²].

    Raises
    ------
    ValueError
        If the spectrum has none of the seat outputs.

    Examples
    --------
    >>> import randvib as rv
    >>> res = rv.analyze(rv.vehicles.half_car(), rv.road.ISO8608("B"), speed=20.0)
    >>> sv = seat_vibration_total_value(res)
    >>> sv.labels, sv.missing
    ({'z': 'body.accel', 'ry': 'body.pitch_accel'}, ('x', 'y', 'rx', 'rz'))
    """
    sp = getattr(spectrum, "spectrum", spectrum)
    factors = AXIS_FACTORS["seat"]
    a_w, labels = {}, {}
    for axis, candidates in SEAT_AXIS_LABELS.items():
        label = next((c for c in candidates if c in sp), None)
        if label is None:
            continue
        name = factors[axis][0]
        g = np.abs(weighting(name, sp.f)) ** 2 * sp.psd(label)
        a_w[axis], labels[axis] = float(np.sqrt(np.trapezoid(g, sp.f))), label
    if not a_w:
        raise ValueError(f"spectrum: none of {sorted(sum(SEAT_AXIS_LABELS.values(), ()))} "
                         f"among its outputs {list(sp.labels)}")
    missing = tuple(axis for axis in factors if axis not in a_w)
    return SeatVibrationTotal(a_w, labels, {ax: factors[ax][1] for ax in a_w},
                              vibration_total_value(a_w, "seat"), missing)
