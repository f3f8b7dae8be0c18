"""Figures of measured acceleration records: the unweighted and ISO 2631-1 weighted Welch PSDs
of a record, on log axes with the legend beside them (a Welch floor of a clean record is cut
off rather than stretching the axis over tens of decades)."""

from __future__ import annotations

import numpy as np

from .axes import legend_outside, log_axes, new_axes

__all__ = ["weighted_psd_plot"]

#: Decades below the largest PSD value that are still drawn.
DYNAMIC_RANGE_DECADES = 10


def _weighted_psd_of(data, weighting: str):
    from ..comfort import WeightedPSD, weighted_psd

    if isinstance(data, WeightedPSD):
        return data
    psd = getattr(data, "psd", None)
    if isinstance(psd, WeightedPSD):
        return psd
    if hasattr(data, "a") and hasattr(data, "fs"):
        return weighted_psd(data.a, data.fs, weighting)
    raise TypeError("result: expected a ComfortResult, Record or WeightedPSD, got "
                    f"{type(data).__name__}")


def weighted_psd_plot(result, ax=None, *, weighting: str = "Wk") -> dict:
    """Unweighted and weighted one-sided acceleration PSDs [(m/s²)²/Hz] of a record.

    Parameters
    ----------
    result : ComfortResult, Record or WeightedPSD
        From :func:`randvib.comfort.evaluate` (its Welch PSD), a record (analysed here with
        ``weighting``) or :func:`randvib.comfort.weighted_psd` itself.
    ax : matplotlib.axes.Axes, optional
    weighting : str
        ISO 2631-1 weighting for a bare record (Wk, Wd, Wc, We, Wf).

    Returns
    -------
    dict
        ``"ax"``, ``"psd"`` and ``"weighted"`` (Line2D), ``"band"`` (the shaded 0.5–80 Hz
        band of ISO 2631-1 clause 6.4), ``"legend"``.

    References
    ----------
    ISO 2631-1:1997 clauses 6.1 and 6.4 [iso2631].

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import numpy as np
    >>> from randvib.comfort import Record
    >>> rec = Record(np.random.default_rng(0).standard_normal(20_000), fs=200.0)
    >>> art = weighted_psd_plot(rec)
    >>> art["ax"].get_xlabel(), art["ax"].get_ylabel()
    ('frequency f [Hz]', 'acceleration PSD [(m/s²)²/Hz]')
    """
    p = _weighted_psd_of(result, weighting)
    ax = new_axes(ax, figsize=(7.5, 4.0))
    keep = p.f > 0
    f = p.f[keep]
    top = float(np.nanmax(p.psd[keep], initial=0.0))
    floor = top * 10.0 ** -DYNAMIC_RANGE_DECADES if top > 0 else 0.0

    def shown(g):
        g = np.asarray(g, dtype=float)
        return np.where(np.isfinite(g) & (g > floor), g, np.nan)

    (line,) = ax.plot(f, shown(p.psd[keep]), color="0.55", lw=1.0, label="unweighted")
    (wline,) = ax.plot(f, shown(p.weighted_psd[keep]), color="C0", lw=1.4,
                       label=f"{p.weighting}-weighted,\na_w = {p.weighted_rms():.3g} m/s²")
    band = ax.axvspan(0.5, 80.0, color="C2", alpha=0.08, lw=0,
                      label="ISO 2631-1 band\n0.5–80 Hz")
    log_axes(ax)
    if top > 0:
        ax.set_ylim(floor, 3.0 * top)
    ax.set_xlabel("frequency f [Hz]")
    ax.set_ylabel("acceleration PSD [(m/s²)²/Hz]")
    return {"ax": ax, "psd": line, "weighted": wline, "band": band,
            "legend": legend_outside(ax)}
