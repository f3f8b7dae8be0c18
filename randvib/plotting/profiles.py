"""Profiles along a line: pavement deflection in the moving frame and road elevation.

Every function draws into ``ax`` (a new figure when None), labels both axes with units and
returns a dict of what it drew (``"ax"`` and the artists).
"""

from __future__ import annotations

import numpy as np

from .axes import legend_outside, new_axes

__all__ = ["pavement_plot", "profile_plot"]


def pavement_plot(x, mean, std, ax=None, *, k: float = 2.0) -> dict:
    """Pavement deflection under a moving vehicle: the mean (static loads) and mean ± k σ.

    Parameters
    ----------
    x : array_like
        Positions in the moving frame [m] (forward +).
    mean, std : array_like
        Mean and standard deviation of the deflection [m] (down +).
    k : float
        Width of the band in standard deviations.

    Returns
    -------
    dict
        ``"ax"``, ``"mean"`` (Line2D), ``"band"`` (PolyCollection), ``"legend"``.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> art = pavement_plot([0.0, 1.0], [1e-3, 5e-4], [1e-4, 1e-4])
    >>> art["ax"].get_ylabel()
    'deflection w [mm] (down +)'
    """
    x, m, s = (np.asarray(a, dtype=float) for a in (x, mean, std))
    ax = new_axes(ax)
    (line,) = ax.plot(x, 1e3 * m, color="C0", label="mean (static loads)")
    band = ax.fill_between(x, 1e3 * (m - k * s), 1e3 * (m + k * s), color="C0", alpha=0.25,
                           label=f"mean ± {k:g}σ")
    if not ax.yaxis_inverted():
        ax.invert_yaxis()
    ax.set_xlabel("x in the moving frame [m] (forward +)")
    ax.set_ylabel("deflection w [mm] (down +)")
    ax.grid(True, alpha=0.35)
    return {"ax": ax, "mean": line, "band": band, "legend": legend_outside(ax)}


def strain_plot(x, mean, std, ax=None, *, label: str = "strain", k: float = 2.0) -> dict:
    """A pavement strain under a moving vehicle [µε] (tension +): mean and mean ± k σ.

    Parameters
    ----------
    x : array_like
        Positions in the moving frame [m] (forward +).
    mean, std : array_like
        Mean and standard deviation of the strain [-] (tension positive).
    label : str
        What the strain is (the axis label), e.g. ``"horizontal strain, bottom of AC"``.
    k : float
        Width of the band in standard deviations.

    Returns
    -------
    dict
        ``"ax"``, ``"mean"`` (Line2D), ``"band"`` (PolyCollection), ``"legend"``.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> art = strain_plot([0.0, 1.0], [1e-4, 5e-5], [1e-5, 1e-5], label="strain_x")
    >>> art["ax"].get_ylabel()
    'strain_x [µε] (tension +)'
    """
    x, m, s = (np.asarray(a, dtype=float) for a in (x, mean, std))
    ax = new_axes(ax)
    (line,) = ax.plot(x, 1e6 * m, color="C1", label="mean (static loads)")
    band = ax.fill_between(x, 1e6 * (m - k * s), 1e6 * (m + k * s), color="C1", alpha=0.25,
                           label=f"mean ± {k:g}σ")
    ax.axhline(0.0, color="0.5", lw=0.6)
    ax.set_xlabel("x in the moving frame [m] (forward +)")
    ax.set_ylabel(f"{label} [µε] (tension +)")
    ax.grid(True, alpha=0.35)
    return {"ax": ax, "mean": line, "band": band, "legend": legend_outside(ax)}


def profile_plot(profile, ax=None, *, max_points: int = 4000) -> dict:
    """Road elevation [mm] against distance [m] of every track of a profile.

    Long profiles are decimated for drawing to about ``max_points`` points per track
    (every k-th sample: the plot shows the shape, not every sample).

    Parameters
    ----------
    profile : Profile
        A measured or synthesized profile (:class:`~randvib.road.Profile`).

    Returns
    -------
    dict
        ``"ax"``, ``"lines"`` (track name -> Line2D), ``"legend"``.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from randvib.road import ISO8608, synthesize
    >>> art = profile_plot(synthesize(ISO8608("C"), 200.0, 0.1, rng=1))
    >>> art["ax"].get_xlabel(), art["ax"].get_ylabel()
    ('distance x [m]', 'elevation [mm]')
    """
    ax = new_axes(ax, figsize=(8.0, 3.0))
    step = max(1, profile.x.size // max_points)
    lines = {}
    for j, h in enumerate(profile.heights):
        name = f"track {j + 1} (y = {profile.track_y[j]:g} m)"
        (lines[name],) = ax.plot(profile.x[::step], 1e3 * h[::step], lw=0.7, label=name)
    ax.set_xlabel("distance x [m]")
    ax.set_ylabel("elevation [mm]")
    ax.grid(True, alpha=0.35)
    return {"ax": ax, "lines": lines, "legend": legend_outside(ax)}
