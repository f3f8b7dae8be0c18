"""Digital ISO 2631-1 weighting filters realised from the standard's analogue definitions.

Method (:func:`weighting_sos`): each analogue section of ``W = Hh Hl Ht Hs``
(ISO 2631-1:1997 Annex A) is mapped to the z-plane by the matched-z transform (every pole and
finite zero ``s_i`` to ``exp(s_i / fs)``, exact in position); the section's zeros at infinity,
which that mapping loses, are replaced by a third-order minimum-phase FIR factor fitted by
least squares so that the section's magnitude matches the analogue one over 0..fs/2 (weight 1
up to fs/4, 0.1 above). The cascade then leads the analogue filter by an almost constant
0.2–1.5 samples (the minimum-phase response cannot know the analogue roll-off above fs/2);
a first-order Thiran all-pass plus whole samples of delay removes that lead. Bilinear
transformation with pre-warping was rejected: it compresses the frequency axis, so with the
weighting's f^-3 roll-off its magnitude is 15–50 % low at fs/4 for any fs.

Measured accuracy (``|W_d|/|W| - 1`` and phase against :func:`randvib.iso2631.weighting`
for Wk, Wd, Wc, We and Wf at fs = 20 Hz ... 5 kHz): magnitude within 0.5 % up to fs/4; the
cost near Nyquist is up to 7 % at 0.4 fs and 19 % just below fs/2 (the digital response is
periodic, the analogue one keeps falling). Phase within 6.6° up to min(fs/4, 80 Hz), within
3° for fs >= 256 Hz. ``method="fft"`` in :func:`apply_weighting` instead
multiplies the record's spectrum by the exact complex weighting: exact up to fs/2, at the
price of a non-causal ringing of relative size ~|W(fs/2)| from the jump at Nyquist.
"""

from __future__ import annotations

import functools
import math
from typing import Any

import numpy as np
from scipy import fft as sp_fft
from scipy import signal

from .._validate import check_finite_array, check_positive
from ..iso2631 import WEIGHTINGS, weighting

__all__ = ["analog_sections", "apply_weighting", "weighting_sos"]

_CORRECTION_ORDER = 3
_GRID = 512


def _check_name(name: str) -> dict:
    if name not in WEIGHTINGS:
        raise ValueError(f"weighting: unknown weighting {name!r}; choose from "
                         f"{list(WEIGHTINGS)}")
    return WEIGHTINGS[name]


def analog_sections(name: str) -> list[tuple[np.ndarray, np.ndarray]]:
    """The analogue sections ``(b, a)`` (polynomials in s, highest power first) of ``name``.

    Their product is :func:`randvib.iso2631.weighting`: band-limiting high pass ``Hh`` and
    low pass ``Hl``, the acceleration–velocity transition ``Ht`` and, where present, the
    upward step ``Hs`` (ISO 2631-1:1997 Annex A).

    Parameters
    ----------
    name : str
        ISO 2631-1 weighting (Wk, Wd, ...).

    Returns
    -------
    list of (numpy.ndarray, numpy.ndarray)
        Numerator and denominator coefficients of each section.

    Examples
    --------
    >>> [len(a) - 1 for b, a in analog_sections("Wk")]   # four second-order sections
    [2, 2, 2, 2]
    """
    p = _check_name(name)
    w = {k: 2 * np.pi * v for k, v in p.items() if k.startswith("f") and v is not None}
    root2 = math.sqrt(2.0)
    secs = [(np.array([1.0, 0.0, 0.0]), np.array([1.0, root2 * w["f1"], w["f1"] ** 2])),
            (np.array([w["f2"] ** 2]), np.array([1.0, root2 * w["f2"], w["f2"] ** 2]))]
    num_t = np.array([1.0]) if "f3" not in w else np.array([1.0 / w["f3"], 1.0])
    secs.append((num_t * w["f4"] ** 2, np.array([1.0, w["f4"] / p["Q4"], w["f4"] ** 2])))
    if "f5" in w:
        secs.append((np.array([1.0, w["f5"] / p["Q5"], w["f5"] ** 2]),
                     np.array([1.0, w["f6"] / p["Q6"], w["f6"] ** 2])))
    return secs


def _roots(poly: np.ndarray) -> np.ndarray:
    poly = np.trim_zeros(np.asarray(poly, dtype=float), "f")
    return np.roots(poly) if poly.size > 1 else np.zeros(0, dtype=complex)


def _z_poly_abs(roots: np.ndarray, w: np.ndarray) -> np.ndarray:
    """|prod (1 - r e^{-i w})| on the unit circle."""
    return np.abs(np.prod(1.0 - roots[:, None] * np.exp(-1j * w)[None, :], axis=0))


def _min_phase_fit(w: np.ndarray, target: np.ndarray, weights: np.ndarray, order: int):
    """Roots and gain of a minimum-phase FIR with |C(e^{iw})|² ~ target (least squares)."""
    dense = np.linspace(0.0, np.pi, 4097)
    for m in range(order, -1, -1):
        basis = np.cos(np.outer(w, np.arange(m + 1)))
        c, *_ = np.linalg.lstsq(basis * weights[:, None], target * weights, rcond=None)
        if np.min(np.cos(np.outer(dense, np.arange(m + 1))) @ c) > 0:
            break
    r = np.concatenate([c[:0:-1] / 2, c[:1], c[1:] / 2])
    roots = _roots(r)
    roots = roots[np.argsort(np.abs(roots))][:m]
    k = int(np.argmax(target))
    gain = math.sqrt(target[k]) / _z_poly_abs(roots, w[k:k + 1])[0]
    return roots, gain


def _digital_section(b, a, fs):
    """z^-1 roots of numerator and denominator, and gain, of one analogue section."""
    zd, pd = np.exp(_roots(b) / fs), np.exp(_roots(a) / fs)
    f = np.linspace(0.0, fs / 2, _GRID + 1)[1:]
    w = 2 * np.pi * f / fs
    s = 2j * np.pi * f
    target = (np.abs(np.polyval(b, s) / np.polyval(a, s))
              * _z_poly_abs(pd, w) / _z_poly_abs(zd, w)) ** 2
    weights = np.where(f <= fs / 4, 1.0, 0.1) / target
    croots, gain = _min_phase_fit(w, target, weights, _CORRECTION_ORDER)
    return np.concatenate([zd, croots]), pd, gain


def _lead_samples(zeros, poles, gain, name, fs) -> float:
    """Low-frequency phase lead of the digital cascade over the analogue one [samples]."""
    p: dict[str, Any] = WEIGHTINGS[name]
    f_lo = 2 * p["f1"]
    f = np.geomspace(f_lo, max(min(p["f2"], 0.05 * fs), 1.5 * f_lo), 16)
    w = 2 * np.pi * f / fs
    e = np.exp(-1j * w)
    hd = gain * np.prod(1 - zeros[:, None] * e, axis=0) / np.prod(1 - poles[:, None] * e, axis=0)
    phase = np.angle(hd / weighting(name, f))
    return float(np.sum(phase * w) / np.sum(w * w))


@functools.lru_cache(maxsize=64)
def _design(name: str, fs: float) -> np.ndarray:
    zero_list: list[np.ndarray] = []
    pole_list: list[np.ndarray] = []
    gain = 1.0
    for b, a in analog_sections(name):
        z, p, g = _digital_section(b, a, fs)
        zero_list.append(z)
        pole_list.append(p)
        gain *= g
    zeros, poles = np.concatenate(zero_list), np.concatenate(pole_list)
    lead = _lead_samples(zeros, poles, gain, name, fs)
    delay = max(0, round(lead) - 1)
    frac = lead - delay
    if frac > 1e-3 and abs(frac - 1.0) > 1e-6:   # first-order Thiran all-pass, delay frac
        a1 = (1.0 - frac) / (1.0 + frac)
        zeros, poles, gain = np.append(zeros, -1.0 / a1), np.append(poles, -a1), gain * a1
    elif abs(frac - 1.0) <= 1e-6:
        delay += 1
    # z^-1 root form -> scipy's positive-power zpk: pad with roots at the origin
    excess = poles.size - zeros.size - delay
    zeros = np.concatenate([zeros, np.zeros(max(excess, 0))])
    poles = np.concatenate([poles, np.zeros(max(-excess, 0))])
    sos = signal.zpk2sos(zeros, poles, gain)
    return sos


def weighting_sos(name: str, fs: float) -> np.ndarray:
    """Second-order sections of the digital ISO 2631-1 weighting ``name`` at rate ``fs`` [Hz].

    See the module docstring for the method (matched-z poles and zeros, least-squares
    magnitude correction for the zeros at infinity, all-pass removal of the phase lead) and
    its measured accuracy. Use with :func:`scipy.signal.sosfilt`.

    Parameters
    ----------
    name : {"Wk", "Wd", "Wc", "We", "Wf"}
        ISO 2631-1 weighting.
    fs : float
        Sample rate [Hz].

    Returns
    -------
    numpy.ndarray, shape (n_sections, 6)

    References
    ----------
    ISO 2631-1:1997 Annex A (analogue definition). J. Thiran (1971), "Recursive digital
    filters with maximally flat group delay", IEEE Trans. Circuit Theory 18(6):659–664.

    Examples
    --------
    >>> import numpy as np
    >>> from scipy import signal
    >>> from randvib.iso2631 import weighting
    >>> sos = weighting_sos("Wk", 500.0)
    >>> f = np.array([1.0, 4.0, 31.5, 100.0])
    >>> _, h = signal.sosfreqz(sos, worN=f, fs=500.0)
    >>> bool(np.all(np.abs(np.abs(h) / np.abs(weighting("Wk", f)) - 1) < 0.005))
    True
    """
    _check_name(name)
    return _design(name, check_positive("fs", fs)).copy()


def _settling_time(name: str) -> float:
    """Time [s] for the slowest analogue pole of ``name`` to decay by 1e-7."""
    decay = min(-np.roots(a).real.min() for _, a in analog_sections(name))
    return math.log(1e7) / decay


def apply_weighting(a, fs: float, name: str = "Wk", *, method: str = "iir") -> np.ndarray:
    """Frequency-weighted acceleration ``a_w(t)`` of a uniformly sampled record ``a``.

    The record is taken as zero before its first sample (the filter starts at rest).

    Parameters
    ----------
    a : array_like, shape (n,)
        Acceleration [m/s²] (angular [rad/s²] for We).
    fs : float
        Sample rate [Hz].
    name : str
        ISO 2631-1 weighting.
    method : {"iir", "fft"}
        ``"iir"``: causal filtering with :func:`weighting_sos`; ``"fft"``: the record's
        spectrum (zero-padded by the weighting's settling time) times the exact complex
        weighting.

    Returns
    -------
    numpy.ndarray, shape (n,)
        Weighted acceleration [m/s²].

    Examples
    --------
    >>> import numpy as np
    >>> fs = 400.0
    >>> t = np.arange(0, 60, 1 / fs)
    >>> aw = apply_weighting(np.sin(2 * np.pi * 4.0 * t), fs, "Wk")
    >>> round(float(np.max(np.abs(aw[-4000:]))), 3)   # steady state: |Wk(4 Hz)| = 0.967
    0.967
    """
    x = check_finite_array("a", a, ndim=1)
    fs = check_positive("fs", fs)
    _check_name(name)
    if method == "iir":
        return signal.sosfilt(_design(name, fs), x)
    if method != "fft":
        raise ValueError(f"method: must be 'iir' or 'fft', got {method!r}")
    n = x.size
    nfft = sp_fft.next_fast_len(n + math.ceil(_settling_time(name) * fs), real=True)
    spectrum = sp_fft.rfft(x, nfft) * weighting(name, sp_fft.rfftfreq(nfft, 1.0 / fs))
    return sp_fft.irfft(spectrum, nfft)[:n]
