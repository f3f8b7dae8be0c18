"""Model sketches for the teaching notebooks: masses, springs, dampers and the road, drawn
with matplotlib on an axis without ticks (``ax.axis("off")``).

Every function takes the axis and coordinates in the sketch's own units and returns the
artists it drew. Used by the notebooks of this folder (executed by ``tests/test_notebooks.py``).

Examples
--------
>>> import matplotlib
>>> matplotlib.use("Agg")
>>> import matplotlib.pyplot as plt
>>> fig, ax = plt.subplots()
>>> parts = mass(ax, 0.0, 2.0, 1.0, 0.5, "m") + spring(ax, -0.2, 1.0, 2.0)
>>> len(parts + damper(ax, 0.2, 1.0, 2.0)) > 3
True
>>> plt.close(fig)
"""

from __future__ import annotations

import numpy as np
from matplotlib.patches import Rectangle

__all__ = ["damper", "finish", "ground", "mass", "spring"]


def mass(ax, x, y, width, height, label, **text):
    """A rigid mass: a rectangle centred at ``(x, y)`` with ``label`` inside."""
    box = Rectangle((x - width / 2, y - height / 2), width, height, fill=True, fc="0.92",
                    ec="k", lw=1.5)
    ax.add_patch(box)
    return [box, ax.text(x, y, label, ha="center", va="center", **text)]


def spring(ax, x, y0, y1, coils=5, width=0.12, label=None):
    """A zig-zag spring from ``(x, y0)`` to ``(x, y1)``, optionally labelled on its left."""
    lead = 0.15 * (y1 - y0)
    y = np.concatenate([[y0], np.linspace(y0 + lead, y1 - lead, 4 * coils + 1), [y1]])
    xs = np.concatenate([[x], x + width * np.tile([0, 1, 0, -1], coils + 1)[:4 * coils + 1],
                         [x]])
    artists = ax.plot(xs, y, "k", lw=1)
    if label:
        artists.append(ax.text(x - 1.8 * width, 0.5 * (y0 + y1), label, ha="right",
                               va="center"))
    return artists


def damper(ax, x, y0, y1, width=0.12, label=None):
    """A dashpot from ``(x, y0)`` to ``(x, y1)``, optionally labelled on its right."""
    ym = 0.5 * (y0 + y1)
    h = 0.2 * (y1 - y0)
    artists = ax.plot([x, x], [y0, ym - h / 2], "k", lw=1)
    artists += ax.plot([x - width, x - width, x + width, x + width],
                       [ym + h, ym - h, ym - h, ym + h], "k", lw=1)        # the cylinder
    artists += ax.plot([x - 0.7 * width, x + 0.7 * width], [ym, ym], "k", lw=2)  # piston
    artists += ax.plot([x, x], [ym, y1], "k", lw=1)
    if label:
        artists.append(ax.text(x + 1.8 * width, ym, label, ha="left", va="center"))
    return artists


def ground(ax, x0, x1, y, amplitude=0.04, label=None):
    """A rough road surface from ``x0`` to ``x1`` around height ``y``."""
    xs = np.linspace(x0, x1, 200)
    ys = y + amplitude * (np.sin(9.0 * xs) + 0.5 * np.sin(23.0 * xs + 1.0))
    artists = ax.plot(xs, ys, "k", lw=1)
    if label:
        artists.append(ax.text(x1, y, "  " + label, ha="left", va="center"))
    return artists


def finish(ax, title="model sketch"):
    """Equal aspect, no axes, a title."""
    ax.set_aspect("equal")
    ax.set_title(title)
    ax.axis("off")
    return ax
