"""How much of a variance lies outside a finite frequency grid: power-law tail estimates.

Each end of a PSD is extrapolated as a power law fitted (least squares in log–log, which
averages out ripple such as wheelbase filtering) to the points within a factor 1.5 of that
end (at least 4 points): beyond ``f_max`` a decay ``f^-a`` with ``a > 1`` contributes
``G(f_max) f_max/(a-1)``; below ``f_min > 0`` a trend ``f^b`` with ``b > -1`` contributes
``G(f_min) f_min/(b+1)``. A trend that does not integrate counts as fully truncated (1).
(Variances that are infinite in theory are decided analytically, :mod:`randvib.divergence`;
this estimate is for finite variances that a grid cuts short.)
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["GridTails", "truncation_message"]


class GridTails:
    """The tail fits of one frequency grid ``f`` [Hz], for any number of PSDs on it.

    Parameters
    ----------
    f : numpy.ndarray
        Increasing frequency grid [Hz], shape (nf,); the points within a factor 1.5 of each
        end (at least 4) carry that end's power-law fit.

    Examples
    --------
    ``G = f / (1 + (f/3)^4)`` on 0.1–30 Hz: the exact share outside is 0.704 % (scipy quad)

    >>> import numpy as np
    >>> f = np.geomspace(0.1, 30.0, 400)
    >>> g = f / (1 + (f / 3.0) ** 4)
    >>> share, upper, lower = GridTails(f).shares(g[:, None], np.array([np.trapezoid(g, f)]))
    >>> round(100 * float(share[0]), 2), round(float(upper[0]), 2), round(float(lower[0]), 2)
    (0.71, -3.0, 1.0)
    """

    def __init__(self, f: np.ndarray):
        self.f = f
        up = np.flatnonzero(f >= f[-1] / 1.5)
        if up.size < 4:
            up = np.arange(max(f.size - 4, 0), f.size)
        low = np.flatnonzero(f <= 1.5 * f[0])
        if low.size < 4:
            low = np.arange(min(4, f.size))
        self.ends: list[tuple[Any, ...]] = []
        for sel in (up, low):
            ff = f[sel]
            ok = bool(np.all(ff > 0)) and ff.size >= 2 and ff[-1] / ff[0] >= 1.0001
            lx: Any = np.log(ff) if ok else None
            lxc: Any = lx - lx.mean() if ok else None
            self.ends.append((sel, ok, lx, lxc, float((lxc ** 2).sum()) if ok else 0.0))

    def shares(self, G: np.ndarray, total: np.ndarray):
        """Share of each column's variance outside the grid, and the fitted tail slopes.

        Parameters
        ----------
        G : numpy.ndarray
            One-sided PSDs on the grid, shape (nf, k) [unit²/Hz].
        total : numpy.ndarray
            Their variances integrated on the grid, shape (k,) [unit²].

        Returns
        -------
        share : numpy.ndarray
            Share of each variance outside the grid, in [0, 1], shape (k,) (1 when a tail
            does not integrate).
        upper, lower : numpy.ndarray
            Fitted log-log slopes at the top and bottom ends, shape (k,) (NaN where no
            trend was fitted).

        Examples
        --------
        A PSD rising as ``f`` below 5 Hz and decaying as ``f^-3`` above, on 1–20 Hz: the
        tails ``G(20) 20 / 2 = 0.78`` and ``G(1) 1 / 2 = 0.5`` are 5.4 % of the 23.7 on the
        grid:

        >>> import numpy as np
        >>> f = np.geomspace(1.0, 20.0, 200)
        >>> G = np.where(f < 5.0, f, 5.0 * (f / 5.0) ** -3.0)[:, None]
        >>> share, up, low = GridTails(f).shares(G, np.array([np.trapezoid(G[:, 0], f)]))
        >>> round(float(share[0]), 4), round(float(up[0]), 3), round(float(low[0]), 3)
        (0.054, -3.0, 1.0)
        """
        f = self.f
        k = G.shape[1]
        tails = np.zeros(k)
        slopes = np.full((2, k), np.nan)
        ends = [True] + ([False] if f[0] > 0 else [])
        for upper in ends:
            sel, ok, lx, lxc, sxx = self.ends[0 if upper else 1]
            if not ok:
                continue
            gg = G[sel]
            good = np.all(gg > 0, axis=0)
            ly = np.log(np.where(gg > 0, gg, 1.0))
            my = ly.mean(axis=0)
            slope = lxc @ (ly - my) / sxx
            icpt = my - slope * (lx[0] - lxc[0])
            # no trend (e.g. round-off of an analytically vanishing PSD): no estimate
            good &= np.std(ly - (icpt + np.outer(lx, slope)), axis=0) <= 1.5
            edge_f = f[-1] if upper else f[0]
            edge_g = np.exp(icpt + slope * np.log(edge_f))
            with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
                if upper:
                    t = np.where(slope < -1.0, edge_g * edge_f / (-slope - 1.0), np.inf)
                else:
                    t = np.where(slope > -1.0, edge_g * edge_f / (slope + 1.0), np.inf)
            tails += np.where(good, t, 0.0)
            slopes[0 if upper else 1] = np.where(good, slope, np.nan)
        with np.errstate(divide="ignore", invalid="ignore"):
            frac = np.where(total > 0, np.minimum(tails / np.where(total > 0, total, 1.0), 1.0),
                            0.0)
        frac[~np.isfinite(frac)] = 1.0
        return frac, slopes[0], slopes[1]


def truncation_message(label: str, f: np.ndarray, share: float, upper: float,
                       lower: float) -> str:
    """The warning text for a variance of which ``share`` lies outside the grid ``f``.

    Parameters
    ----------
    label : str
        The output the variance belongs to.
    f : numpy.ndarray
        The frequency grid [Hz].
    share : float
        Share of the variance outside the grid, in [0, 1] (1: a tail that does not
        integrate, or a tail estimate at least the variance on the grid).
    upper, lower : float
        Fitted log-log slopes at the top and bottom of the grid (NaN: no trend fitted);
        a tail does not integrate where ``upper >= -1`` or ``lower <= -1``.

    Returns
    -------
    str
        One sentence naming the output, the grid and the share (or the slope that does not
        integrate), and what to do.

    Examples
    --------
    >>> import numpy as np
    >>> print(truncation_message("body.accel", np.array([0.5, 20.0]), 0.03, -4.0, 1.0))
    ... # doctest: +NORMALIZE_WHITESPACE
    body.accel: the frequency grid 0.5–20 Hz covers about 97.0 % of its variance (3.0 %
    lies outside), judged by the trend of its PSD at the ends (log-log slope -4.00 at the
    top, 1.00 at the bottom; a resonance beyond the grid would add to that); widen the grid

    A tail estimate larger than the variance on the grid is not a tail that does not
    integrate (it was reported as "does not integrate below the grid (slope nan)"):

    >>> print(truncation_message("tire.W.force", np.array([0.05, 15.0]), 1.0, -1.05,
    ...                          float("nan")))  # doctest: +NORMALIZE_WHITESPACE
    tire.W.force: by the trend of its PSD at the ends of the frequency grid 0.05–15 Hz
    (log-log slope -1.05 at the top), more of its variance lies outside the grid than on
    it; widen the grid
    """
    grid = f"{f[0]:.3g}–{f[-1]:.3g} Hz"
    diverges = {"above": bool(upper >= -1.0), "below": bool(lower <= -1.0)}   # (NaN: no)
    if any(diverges.values()):
        which = "above" if diverges["above"] else "below"
        slope = upper if which == "above" else lower
        return (f"{label}: its PSD does not integrate {which} the grid {grid} (log-log "
                f"slope {slope:.2f} there), so the variance depends on where the grid ends; "
                "widen the grid or, for a road without band limits, band-limit the road "
                "(n_min/n_max)")
    ends = ", ".join(f"{s:.2f} at the {w}" for s, w in ((upper, "top"), (lower, "bottom"))
                     if np.isfinite(s)) or "no trend fitted"
    if share >= 1.0:
        return (f"{label}: by the trend of its PSD at the ends of the frequency grid {grid} "
                f"(log-log slope {ends}), more of its variance lies outside the grid than "
                "on it; widen the grid")
    return (f"{label}: the frequency grid {grid} covers about {100 * (1 - share):.1f} % of "
            f"its variance ({100 * share:.1f} % lies outside), judged by the trend of its PSD "
            f"at the ends (log-log slope {ends}; a resonance beyond the grid would add to "
            "that); widen the grid")
