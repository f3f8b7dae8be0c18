"""Weighted acceleration PSD of a record (Welch) and its figure.

The PSDs are one-sided per Hz, so ``a_w = sqrt(integral |W(f)|² G(f) df)`` over the Welch
estimate ``G`` reproduces the time-domain weighted RMS (ISO 2631-1 clause 6.1).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import signal

from .._validate import check_finite_array, check_positive
from ..iso2631 import weighting as iso_weighting

__all__ = ["WeightedPSD", "plot_weighted_psd", "weighted_psd"]

_RESOLUTION_HZ = 0.1


@dataclass(frozen=True)
class WeightedPSD:
    """Welch PSD of a record and its ISO 2631-1 weighted version.

    ``f`` [Hz]; ``psd`` and ``weighted_psd`` one-sided [(m/s²)²/Hz]; ``nperseg`` samples per
    Hann-windowed segment (50 % overlap).

    Parameters
    ----------
    f : numpy.ndarray
        Frequencies [Hz].
    psd, weighted_psd : numpy.ndarray
        One-sided PSD of the record and its weighted version [(m/s²)²/Hz].
    weighting : str
        The ISO 2631-1 weighting.
    nperseg : int
        Samples per segment.

    Examples
    --------
    >>> import numpy as np
    >>> p = weighted_psd(np.random.default_rng(1).standard_normal(60_000), 500.0)
    >>> p.weighting, p.f.shape == p.weighted_psd.shape
    ('Wk', True)
    """

    f: np.ndarray
    psd: np.ndarray
    weighted_psd: np.ndarray
    weighting: str
    nperseg: int

    def weighted_rms(self) -> float:
        """``sqrt(integral |W|² G df)`` [m/s²].

        Returns
        -------
        float
            The weighted RMS [m/s²] (trapezoid rule on ``f``).

        Examples
        --------
        >>> import numpy as np
        >>> p = weighted_psd(np.random.default_rng(1).standard_normal(60_000), 500.0)
        >>> round(p.weighted_rms(), 3)              # Wk keeps ~28 % of a 0-250 Hz white RMS
        0.284
        """
        return float(np.sqrt(np.trapezoid(self.weighted_psd, self.f)))

    def rms(self) -> float:
        """``sqrt(integral G df)`` [m/s²] (unweighted).

        Returns
        -------
        float
            The RMS [m/s²] (trapezoid rule on ``f``).

        Examples
        --------
        >>> import numpy as np
        >>> p = weighted_psd(np.random.default_rng(1).standard_normal(60_000), 500.0)
        >>> round(p.rms(), 2)                       # unit-variance white noise
        1.0
        """
        return float(np.sqrt(np.trapezoid(self.psd, self.f)))


def weighted_psd(a, fs: float, weighting: str = "Wk", *,
                 nperseg: int | None = None) -> WeightedPSD:
    """Welch PSD of ``a`` [m/s²] sampled at ``fs`` [Hz], and ``|W(f)|²`` times it.

    ``nperseg`` defaults to 10 s of samples (0.1 Hz resolution), or a quarter of the record
    when it is shorter than 40 s (but at least 256 samples, or the whole record).

    Parameters
    ----------
    a : array_like
        Acceleration samples [m/s²], 1-D.
    fs : float
        Sample rate [Hz].
    weighting : str
        ISO 2631-1 weighting.
    nperseg : int, optional
        Samples per Hann segment.

    Returns
    -------
    WeightedPSD
        Frequencies, the PSD and the weighted PSD.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.random.default_rng(1).standard_normal(60_000)
    >>> p = weighted_psd(x, 500.0)
    >>> round(p.rms(), 2), p.nperseg
    (1.0, 5000)
    """
    x = check_finite_array("a", a, ndim=1)
    fs = check_positive("fs", fs)
    if nperseg is None:
        nperseg = max(min(round(fs / _RESOLUTION_HZ), x.size // 4), min(x.size, 256))
    if isinstance(nperseg, bool) or not isinstance(nperseg, int | np.integer) or \
            not 2 <= nperseg <= x.size:
        raise ValueError(f"nperseg: must be an integer in [2, {x.size}], got {nperseg!r}")
    f, g = signal.welch(x, fs=fs, window="hann", nperseg=int(nperseg), detrend="constant",
                        scaling="density")
    return WeightedPSD(f, g, np.abs(iso_weighting(weighting, f)) ** 2 * g, weighting,
                       int(nperseg))


def plot_weighted_psd(result_or_record, ax=None, *, weighting: str = "Wk") -> dict:
    """Log-log figure of the unweighted and weighted acceleration PSDs.

    Parameters
    ----------
    result_or_record : ComfortResult, Record or WeightedPSD
        What to draw (a :class:`~randvib.comfort.Record` is analysed with ``weighting``).
    ax : matplotlib.axes.Axes, optional
        Axes to draw into (default: a new figure).

    Returns
    -------
    dict
        The artists: ``"psd"`` and ``"weighted"`` (Line2D), ``"band"`` (the shaded
        0.5–80 Hz ISO 2631-1 band), ``"legend"``, and ``"ax"``.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import numpy as np
    >>> from randvib.comfort import Record
    >>> rec = Record(np.random.default_rng(0).standard_normal(20_000), fs=200.0)
    >>> art = plot_weighted_psd(rec)
    >>> art["ax"].get_xlabel(), art["ax"].get_ylabel()
    ('Frequency [Hz]', 'Acceleration PSD [(m/s²)²/Hz]')
    """
    p = result_or_record
    if not isinstance(p, WeightedPSD):
        p = getattr(result_or_record, "psd", None)
    if not isinstance(p, WeightedPSD):
        if not hasattr(result_or_record, "a"):
            raise TypeError("result_or_record: expected a ComfortResult, Record or "
                            f"WeightedPSD, got {type(result_or_record).__name__}")
        p = weighted_psd(result_or_record.a, result_or_record.fs, weighting)
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(7.0, 4.2), layout="constrained")
    keep = p.f > 0
    f = p.f[keep]
    (line,) = ax.loglog(f, p.psd[keep], color="0.55", lw=1.0, label="unweighted")
    (wline,) = ax.loglog(f, p.weighted_psd[keep], color="C0", lw=1.4,
                         label=f"{p.weighting}-weighted, a_w = {p.weighted_rms():.3g} m/s²")
    band = ax.axvspan(0.5, 80.0, color="C2", alpha=0.08, lw=0,
                      label="ISO 2631-1 band 0.5–80 Hz")
    ax.set_xlabel("Frequency [Hz]")
    ax.set_ylabel("Acceleration PSD [(m/s²)²/Hz]")
    ax.set_title(f"Welch PSD ({p.nperseg} samples per segment)")
    ax.grid(True, which="both", alpha=0.3)
    legend = ax.legend(loc="lower left", fontsize="small")
    return {"psd": line, "weighted": wline, "band": band, "legend": legend, "ax": ax}
