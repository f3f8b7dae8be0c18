"""Non-dominated (Pareto-optimal) designs of a multi-objective study, minimising each index.

A design ``a`` dominates ``b`` when it is no worse in every objective and better in one
(``all(a <= b) and any(a < b)``). After a lexicographic sort every dominator of a design
precedes it, and a dominated dominator is itself dominated by an earlier front member
(transitivity), so one pass that compares each design with the front found so far is exact:
``O(n · front)`` comparisons, vectorised over the front and the objectives. Designs with a
NaN objective are never on the front; equal designs are all kept (neither dominates).
"""

from __future__ import annotations

import numpy as np

__all__ = ["pareto_mask"]


def pareto_mask(values) -> np.ndarray:
    """Boolean mask of the non-dominated rows of ``values`` (designs, objectives).

    Parameters
    ----------
    values : array_like, (n, k)
        Objective values to minimise (any units; negate a column to maximise it).

    Returns
    -------
    ndarray of bool, (n,)

    Examples
    --------
    >>> pareto_mask([[1.0, 4.0], [2.0, 2.0], [3.0, 3.0], [4.0, 1.0], [2.0, 2.0]]).tolist()
    [True, True, False, True, True]
    """
    v = np.asarray(values, dtype=float)
    if v.ndim != 2:
        raise ValueError(f"values: expected a (designs, objectives) array, got shape {v.shape}")
    ok = ~np.isnan(v).any(axis=1)
    rows = np.flatnonzero(ok)
    order = rows[np.lexsort(v[rows].T[::-1])]
    front = np.empty((0, v.shape[1]))
    keep = []
    for i in order:
        x = v[i]
        le = front <= x
        if not np.any(le.all(axis=1) & (front < x).any(axis=1)):
            keep.append(i)
            front = np.vstack([front, x])
    mask = np.zeros(len(v), dtype=bool)
    mask[keep] = True
    return mask
