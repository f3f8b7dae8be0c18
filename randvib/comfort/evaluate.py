"""ISO 2631-1 evaluation of one measured acceleration record: a_w, MTVV, VDV, crest factor.

Clauses of ISO 2631-1:1997 followed: 6.1 (eq. 1, weighted RMS a_w), 6.2 (crest factor, 6.2.1,
and the limit 9 of the basic method), 6.3.1 (eq. 2 running RMS with linear integration over
tau = 1 s, or eq. 3 exponential; eq. 4 MTVV), 6.3.2 (eq. 5 VDV), 6.3.3 (eq. 6 and 7: the
ratios MTVV/a_w = 1.5 and VDV/(a_w T^¼) = 1.75), Annex B (health guidance caution zone) and
Annex C (comfort reactions).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field

import numpy as np
from scipy import signal

from .._validate import check_finite_array, check_positive
from ..iso2631 import (
    HealthGuidance,
    comfort_reaction,
    comfort_reactions,
    estimated_vdv,
    health_guidance,
    vdv_for_exposure,
)
from .filters import apply_weighting
from .psd import WeightedPSD, weighted_psd
from .record import Record, read_record

__all__ = ["ComfortResult", "evaluate", "evaluate_file", "running_rms"]

#: clause 6.2: the basic evaluation method is normally sufficient up to this crest factor.
CREST_FACTOR_LIMIT = 9.0
#: clause 6.3.3, eq. 6 and eq. 7.
MTVV_RATIO_LIMIT = 1.5
VDV_RATIO_LIMIT = 1.75
#: Seat-surface weightings with health guidance and their k (clause 7.2.3: x, y 1.4; z 1).
HEALTH_K = {"Wk": 1.0, "Wd": 1.4}
#: Weightings of seat-surface translational axes, k = 1 for comfort (clause 8.2.2), to which
#: the Annex C magnitudes apply directly.
COMFORT_WEIGHTINGS = ("Wk", "Wd")


def running_rms(aw, fs: float, tau: float = 1.0, *, integration: str = "linear") -> np.ndarray:
    """Running RMS ``a_w(t0)`` of a weighted record [m/s²] (ISO 2631-1 clause 6.3.1).

    ``"linear"`` is eq. 2, ``sqrt(1/tau integral_{t0-tau}^{t0} a_w² dt)`` (the record taken as
    zero before its start); ``"exponential"`` is eq. 3,
    ``sqrt(1/tau integral_{-inf}^{t0} a_w² exp((t - t0)/tau) dt)``.

    Parameters
    ----------
    aw : array_like
        Weighted acceleration samples [m/s²], 1-D.
    fs : float
        Sample rate [Hz].
    tau : float
        Integration time [s] (the standard's 1 s).
    integration : str
        ``"linear"`` (eq. 2) or ``"exponential"`` (eq. 3).

    Returns
    -------
    numpy.ndarray
        Running RMS [m/s²] at every sample.

    Examples
    --------
    >>> import numpy as np
    >>> r = running_rms(np.ones(300), 100.0, 1.0)
    >>> float(r[49]), float(r[-1])       # half a window, then a full one
    (0.7071067811865476, 1.0)
    """
    x = check_finite_array("aw", aw, ndim=1)
    fs, tau = check_positive("fs", fs), check_positive("tau", tau)
    power = x * x
    if integration == "linear":
        n = max(1, round(tau * fs))
        csum = np.concatenate([[0.0], np.cumsum(power)])
        lo = np.maximum(np.arange(1, x.size + 1) - n, 0)
        mean = (csum[1:] - csum[lo]) / n
    elif integration == "exponential":
        alpha = math.exp(-1.0 / (tau * fs))
        mean = signal.lfilter([1.0 - alpha], [1.0, -alpha], power)
    else:
        raise ValueError(f"integration: must be 'linear' or 'exponential', got {integration!r}")
    return np.sqrt(np.maximum(mean, 0.0))


@dataclass(frozen=True)
class ComfortResult:
    """ISO 2631-1 evaluation of one record (units: m/s², VDV in m/s^1.75, times in s).

    ``evaluation`` says which evaluation the standard asks for (clause 6.2 / 6.3.3);
    ``health`` is the Annex B caution-zone assessment for ``duration_h`` of ``health_k``
    times a_w and VDV (clause 7.2.3: 1.4 for Wd, 1 for Wk; ``None`` without a duration or for
    weightings without health guidance); ``comfort`` is the Annex C reaction for the seat
    translational weightings Wk and Wd (``None`` otherwise); ``weighted``, ``running`` and
    ``psd`` hold the weighted signal, the running RMS and the Welch PSDs (left out of
    :meth:`to_dict`).

    Attributes
    ----------
    weighting : str
        The ISO 2631-1 weighting applied (Wk, Wd, ...).
    fs, duration_s : float
        Sample rate [Hz] and record duration [s].
    a_w, peak, crest_factor : float
        Weighted RMS [m/s²], peak weighted value [m/s²] and their ratio [-] (clause 6.2.1).
    mtvv, vdv : float
        Maximum transient vibration value [m/s²] and vibration dose value [m/s^1.75].
    mtvv_ratio, vdv_ratio : float
        ``MTVV / a_w`` and ``VDV / (a_w T^¼)`` [-] against the limits 1.5 and 1.75.
    basic_method_sufficient : bool
        Whether the basic (RMS) evaluation suffices (clause 6.2.1 / 6.3.3).
    evaluation, comfort, comfort_reactions
        The evaluation asked for, the Annex C reaction and every reaction band holding a_w.
    unweighted_rms : float
        RMS of the record [m/s²].
    integration, tau_s, method
        Running-RMS integration (linear or exponential), its time [s], the filter method.
    duration_h, health_k, evdv, vdv_exposure, health
        The daily exposure [h] and its Annex B assessment (eVDV, VDV of the exposure).
    source, column
        Where the record came from.
    weighted, running, psd
        The weighted signal [m/s²], the running RMS [m/s²] and the Welch PSDs.

    Examples
    --------
    >>> import numpy as np
    >>> fs = 200.0
    >>> t = np.arange(0, 60, 1 / fs)
    >>> r = evaluate(np.sin(2 * np.pi * 4 * t), fs)
    >>> r.weighting, r.comfort, r.evaluation[:5]
    ('Wk', 'fairly uncomfortable', 'basic')
    """

    weighting: str
    fs: float
    duration_s: float
    a_w: float
    peak: float
    crest_factor: float
    mtvv: float
    vdv: float
    mtvv_ratio: float
    vdv_ratio: float
    basic_method_sufficient: bool
    evaluation: str
    comfort: str | None
    comfort_reactions: tuple[str, ...]
    unweighted_rms: float
    integration: str
    tau_s: float
    method: str
    duration_h: float | None = None
    health_k: float | None = None
    evdv: float | None = None
    vdv_exposure: float | None = None
    health: HealthGuidance | None = None
    source: str | None = None
    column: str | None = None
    weighted: np.ndarray | None = field(default=None, repr=False, compare=False)
    running: np.ndarray | None = field(default=None, repr=False, compare=False)
    psd: WeightedPSD | None = field(default=None, repr=False, compare=False)

    def to_dict(self) -> dict:
        """Scalars and the health assessment as plain Python (JSON-serialisable).

        Returns
        -------
        dict
            Every field but the arrays, ``health`` as a dict (or None).

        Examples
        --------
        >>> import numpy as np
        >>> fs = 200.0
        >>> t = np.arange(0, 60, 1 / fs)
        >>> r = evaluate(np.sin(2 * np.pi * 4 * t), fs)
        >>> d = r.to_dict()
        >>> round(d["a_w"], 3), "weighted" in d
        (0.683, False)
        """
        skip = {"weighted", "running", "psd", "health"}
        out = {k: getattr(self, k) for k in self.__dataclass_fields__ if k not in skip}
        out["comfort_reactions"] = list(self.comfort_reactions)
        out["health"] = None if self.health is None else self.health.to_dict()
        return out

    def to_json(self) -> str:
        """:meth:`to_dict` as one line of JSON.

        Returns
        -------
        str
            The JSON text.

        Examples
        --------
        >>> import numpy as np
        >>> fs = 200.0
        >>> t = np.arange(0, 60, 1 / fs)
        >>> r = evaluate(np.sin(2 * np.pi * 4 * t), fs)
        >>> r.to_json()[:17]
        '{"weighting": "Wk'
        """
        return json.dumps(self.to_dict())

    def summary(self) -> str:
        """A readable multi-line summary (what ``randvib comfort`` prints).

        Returns
        -------
        str
            One line per quantity, with the clauses of the standard.

        Examples
        --------
        >>> import numpy as np
        >>> fs = 200.0
        >>> t = np.arange(0, 60, 1 / fs)
        >>> r = evaluate(np.sin(2 * np.pi * 4 * t), fs)
        >>> r.summary().splitlines()[0]
        'record: 60.0 s at 200 Hz, weighting Wk'
        """
        src = f"{self.source} [{self.column}]" if self.source else "record"
        lines = [f"{src}: {self.duration_s:.1f} s at {self.fs:g} Hz, weighting {self.weighting}",
                 f"  {'weighted RMS a_w (6.1)':<34s}{self.a_w:10.4g} m/s^2",
                 f"  {'crest factor (6.2.1)':<34s}{self.crest_factor:10.3g}",
                 f"  {'MTVV, ' + self.integration + ' 1 s (6.3.1)':<34s}{self.mtvv:10.4g} m/s^2"
                 f"   MTVV/a_w {self.mtvv_ratio:.2f} (limit 1.5)",
                 f"  {'VDV (6.3.2)':<34s}{self.vdv:10.4g} m/s^1.75"
                 f" VDV/(a_w T^1/4) {self.vdv_ratio:.2f} (limit 1.75)",
                 f"  {'comfort (Annex C)':<34s}{self.comfort or 'n/a for ' + self.weighting}",
                 f"  evaluation: {self.evaluation}"]
        if self.duration_h is not None:
            lines.append(f"  exposure {self.duration_h:g} h: eVDV {self.evdv:.3g}, VDV "
                         f"{self.vdv_exposure:.3g} m/s^1.75")
        if self.health is not None:
            h = self.health
            lines.append(f"  caution zone (Annex B, {self.health_k:g} x a_w): eq. B.1 "
                         f"{h.rms.zone}, B.2 {h.vdv.zone}")
            for z in (h.rms, h.vdv):
                lines.append(f"    eq. {z.form}: zone entered after {z.enter_s / 3600:.3g} h, "
                             f"left after {z.leave_s / 3600:.3g} h")
        return "\n".join(lines)


def _evaluation_text(cf: float, mtvv_ratio: float, vdv_ratio: float) -> tuple[bool, str]:
    reasons = []
    if cf > CREST_FACTOR_LIMIT:
        reasons.append(f"crest factor {cf:.3g} > 9 (clause 6.2)")
    if mtvv_ratio > MTVV_RATIO_LIMIT:
        reasons.append(f"MTVV/a_w {mtvv_ratio:.3g} > 1.5 (clause 6.3.3, eq. 6)")
    if vdv_ratio > VDV_RATIO_LIMIT:
        reasons.append(f"VDV/(a_w T^1/4) {vdv_ratio:.3g} > 1.75 (clause 6.3.3, eq. 7)")
    if not reasons:
        return True, (f"basic method (a_w) sufficient: crest factor {cf:.3g} <= 9 and the "
                      "clause 6.3.3 ratios within limits")
    return False, ("basic method not sufficient, " + "; ".join(reasons)
                   + ": report the running RMS/MTVV (6.3.1) and the VDV (6.3.2) with a_w")


def _as_samples(a, fs):
    if isinstance(a, Record):
        if fs is not None and abs(check_positive("fs", fs) - a.fs) > 1e-9 * a.fs:
            raise ValueError(f"fs: {fs!r} Hz given for a record sampled at {a.fs!r} Hz")
        return a.a, a.fs, a.source, a.column
    if fs is None:
        raise ValueError("fs: the sample rate [Hz] is required for an array record")
    return check_finite_array("a", a, ndim=1), check_positive("fs", fs), None, None


def evaluate(a, fs: float | None = None, weighting: str = "Wk", duration_h: float | None = None,
             *, integration: str = "linear", tau: float = 1.0,
             method: str = "iir") -> ComfortResult:
    """ISO 2631-1 evaluation of an acceleration record.

    Parameters
    ----------
    a : array_like or Record
        Unweighted acceleration [m/s²] (a :class:`Record` brings its own ``fs``).
    fs : float
        Sample rate [Hz].
    weighting : {"Wk", "Wd", "Wc", "We", "Wf"}
        ISO 2631-1 weighting (Wk vertical seat, Wd horizontal, ...).
    duration_h : float, optional
        Daily exposure [h] for the eVDV, the exposure VDV and the Annex B caution zone.
    integration : {"linear", "exponential"}
        Running-RMS integration (clause 6.3.1 eq. 2 or eq. 3), time constant ``tau`` [s].
    method : {"iir", "fft"}
        How the weighting is applied (:func:`~randvib.comfort.apply_weighting`).

    Returns
    -------
    ComfortResult

    References
    ----------
    ISO 2631-1:1997 clauses 6.1–6.3, Annex B, Annex C.

    Examples
    --------
    >>> import numpy as np
    >>> fs = 200.0
    >>> t = np.arange(0, 60, 1 / fs)
    >>> r = evaluate(np.sin(2 * np.pi * 4 * t), fs)
    >>> round(r.a_w, 3), round(r.vdv_ratio, 2), r.basic_method_sufficient   # |Wk(4)|/sqrt 2
    (0.683, 1.11, True)
    """
    x, fs, source, column = _as_samples(a, fs)
    if x.size / fs < tau:
        raise ValueError(f"a: record of {x.size / fs:.3g} s is shorter than the running-RMS "
                         f"integration time tau = {tau!r} s")
    aw = apply_weighting(x, fs, weighting, method=method)
    T = x.size / fs
    a_w = float(np.sqrt(np.mean(aw * aw)))
    if a_w == 0.0:
        raise ValueError("a: the weighted record is identically zero")
    running = running_rms(aw, fs, tau, integration=integration)
    peak, mtvv = float(np.max(np.abs(aw))), float(np.max(running))
    vdv = float((np.sum(aw ** 4) / fs) ** 0.25)
    cf, mtvv_ratio, vdv_ratio = peak / a_w, mtvv / a_w, vdv / (a_w * T ** 0.25)
    sufficient, text = _evaluation_text(cf, mtvv_ratio, vdv_ratio)
    evdv = vdv_exposure = health = k = None
    if duration_h is not None:
        exposure = 3600.0 * check_positive("duration_h", duration_h)
        evdv, vdv_exposure = estimated_vdv(a_w, exposure), vdv_for_exposure(vdv, T, exposure)
        k = HEALTH_K.get(weighting)
        if k is not None:
            health = health_guidance(k * a_w, exposure, vdv=k * vdv, measured_s=T)
    comfort = comfort_reaction(a_w) if weighting in COMFORT_WEIGHTINGS else None
    return ComfortResult(
        weighting=weighting, fs=fs, duration_s=T, a_w=a_w, peak=peak, crest_factor=cf,
        mtvv=mtvv, vdv=vdv, mtvv_ratio=mtvv_ratio, vdv_ratio=vdv_ratio,
        basic_method_sufficient=sufficient, evaluation=text, comfort=comfort,
        comfort_reactions=comfort_reactions(a_w) if comfort else (),
        unweighted_rms=float(np.sqrt(np.mean(x * x))), integration=integration,
        tau_s=float(tau), method=method, duration_h=duration_h, health_k=k, evdv=evdv,
        vdv_exposure=vdv_exposure, health=health, source=source, column=column,
        weighted=aw, running=running, psd=weighted_psd(x, fs, weighting))


def evaluate_file(path, column: str | int | None = None, fs: float | None = None,
                  weighting: str = "Wk", duration_h: float | None = None,
                  **kwargs) -> ComfortResult:
    """:func:`read_record` then :func:`evaluate` (what ``randvib comfort FILE.csv`` runs).

    Keyword arguments beyond ``duration_h`` go to :func:`evaluate`.

    Parameters
    ----------
    path : str or os.PathLike
        CSV file with a header (see :func:`read_record`).
    column : str or int, optional
        The acceleration column (name or index).
    fs : float, optional
        Sample rate [Hz] when the file has no time column.
    weighting : str
        ISO 2631-1 weighting.
    duration_h : float, optional
        Daily exposure [h] for the health guidance.
    **kwargs
        Further keywords of :func:`evaluate`.

    Returns
    -------
    ComfortResult
        The evaluation, with ``source`` and ``column`` set.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import numpy as np
    >>> t = np.arange(0.0, 30.0, 0.005)
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "seat.csv"
    >>> np.savetxt(path, np.column_stack([t, np.sin(2 * np.pi * 4 * t)]), delimiter=",",
    ...            header="time [s],az [m/s^2]", comments="")
    >>> r = evaluate_file(path)
    >>> r.column, round(r.a_w, 3)
    ('az [m/s^2]', 0.683)
    """
    return evaluate(read_record(path, column=column, fs=fs), weighting=weighting,
                    duration_h=duration_h, **kwargs)
