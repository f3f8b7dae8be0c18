"""Duty cycles: indices weighted over the roads and speeds a vehicle meets, and the worst one.

A duty cycle is a list of :class:`Condition` (a road, a speed and the share of the distance
driven in it). An index over the cycle combines the conditions by its registry rule
(:data:`randvib.indices.REGISTRY`, ``combine``), with the time shares
``t_i = (d_i / v_i) / sum_j (d_j / v_j)`` of the distance shares ``d_i``:

* ``"rms"`` (RMS accelerations, strokes, forces, DLC): ``sqrt(sum_i t_i x_i²)``, the RMS of
  the whole record (ISO 2631-1 energy-equivalent a_w for ``weighted_accel_rms``);
* ``"time"`` (lift-off probability: a share of time; the speed, whose time-weighted mean is
  the cycle's distance over its time): ``sum_i t_i x_i``;
* ``"distance"`` (road-damage factor: per axle pass, i.e. per metre): ``sum_i d_i x_i``;
* ``"max"``: the worst condition; ``"same"`` (statics, ride frequencies): independent of the
  road and speed (the first condition's value).

:func:`duty_cycle` does this for the tables of a study (one :func:`randvib.sweep` per
condition, same designs) and also returns the worst condition per index (robustness);
:class:`DutyCycleEvaluator` does it for one design at a time, with exact gradients, so that
:func:`randvib.optimize.minimize_index` finds the optimum over the whole cycle.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ._validate import check_positive
from .evaluator import Evaluator
from .gradients import IndexGradients
from .indices import REGISTRY, parse_index_name
from .road.psd import RoadPSD
from .sweep import sweep
from .sweep_result import SweepResult

__all__ = ["Condition", "DutyCycleEvaluator", "DutyCycleResult", "combine", "duty_cycle"]


@dataclass(frozen=True)
class Condition:
    """One condition of a duty cycle.

    Attributes
    ----------
    road : RoadPSD
        The road (one-sided PSD per cycle/m).
    speed : float
        [m/s].
    share : float
        Share of the distance driven in this condition (> 0; shares are normalised).
    label : str, optional
        A name for tables and plots (default ``"<road> @ <speed> km/h"``).

    Examples
    --------
    >>> import randvib as rv
    >>> Condition(rv.road.ISO8608("B"), 25.0, 0.7).name()      # 25 m/s = 90 km/h
    "ISO8608('B') @ 90 km/h"
    """

    road: RoadPSD
    speed: float
    share: float
    label: str | None = None

    def name(self) -> str:
        """The condition's name in tables and plots: its ``label``, else
        ``"<road> @ <speed> km/h"``.

        Returns
        -------
        str

        Examples
        --------
        >>> import randvib as rv
        >>> Condition(rv.road.ISO8608("B"), 25.0, 0.7, label="motorway").name()
        'motorway'
        """
        return self.label or f"{self.road!r} @ {3.6 * self.speed:.0f} km/h"


def _shares(conditions: Sequence[Condition]) -> tuple[np.ndarray, np.ndarray]:
    """(distance shares, time shares), each summing to 1."""
    if not conditions:
        raise ValueError("conditions: give at least one condition")
    d = np.array([check_positive(f"conditions[{i}].share", c.share)
                  for i, c in enumerate(conditions)])
    v = np.array([check_positive(f"conditions[{i}].speed", c.speed)
                  for i, c in enumerate(conditions)])
    d = d / d.sum()
    t = d / v
    return d, t / t.sum()


def _rule(index: str) -> str:
    return REGISTRY[parse_index_name(index).index.field].combine


def combine(index: str, values, distance_shares, time_shares) -> np.ndarray:
    """An index over a duty cycle from its values per condition (axis 0) by its rule.

    Parameters
    ----------
    index : str
        An index name (e.g. ``"weighted_accel_rms"``, ``"dlc.FL"``); its registry entry's
        ``combine`` rule (module docstring) decides how conditions combine.
    values : array_like (C, ...)
        The index in each of the C conditions (axis 0), in the index's unit.
    distance_shares, time_shares : array_like (C,)
        Shares of the distance and of the time driven in each condition, each summing to 1.

    Returns
    -------
    ndarray (...)
        The index over the cycle, in its unit (the shape of ``values[0]``).

    Examples
    --------
    >>> import numpy as np
    >>> d, t = np.array([0.5, 0.5]), np.array([2 / 3, 1 / 3])     # 20 and 40 m/s
    >>> float(combine("weighted_accel_rms", [[0.3], [0.6]], d, t)[0]) ** 2   # 0.3² 2/3 + 0.6² 1/3
    0.18
    >>> float(combine("damage_factor.FL", [[1.2], [1.6]], d, t)[0])
    1.4
    """
    x = np.asarray(values, dtype=float)
    rule = _rule(index)
    shape = (-1,) + (1,) * (x.ndim - 1)
    if rule == "rms":
        return np.sqrt(np.sum(np.reshape(time_shares, shape) * x ** 2, axis=0))
    if rule == "time":
        return np.sum(np.reshape(time_shares, shape) * x, axis=0)
    if rule == "distance":
        return np.sum(np.reshape(distance_shares, shape) * x, axis=0)
    if rule == "max":
        return np.max(x, axis=0)
    return x[0]


def _combine_gradient(index, values, gradients, d, t) -> np.ndarray:
    """Gradient (P,) of the combined index from per-condition values (C,) and gradients
    (C, P)."""
    rule = _rule(index)
    x, g = np.asarray(values), np.asarray(gradients)
    if rule == "rms":
        y = np.sqrt(np.sum(t * x ** 2))
        return (t * x) @ g / y if y > 0 else np.zeros(g.shape[1])
    if rule == "time":
        return t @ g
    if rule == "distance":
        return d @ g
    if rule == "max":
        return g[int(np.argmax(x))]
    return g[0]


@dataclass(frozen=True)
class DutyCycleResult:
    """A study over a duty cycle.

    Attributes
    ----------
    combined : SweepResult
        Every index over the cycle (module docstring), per design.
    worst : SweepResult
        The largest value of each index over the conditions (robustness: how bad it gets).
    studies : list of SweepResult
        One per condition, in order.
    conditions : list of Condition

    Examples
    --------
    The dynamic load coefficient is an RMS ratio: over the cycle it is
    ``sqrt(sum_i t_i DLC_i²)`` with the time shares ``t_i``:

    >>> import numpy as np
    >>> import randvib as rv
    >>> from randvib.duty_cycle import Condition, duty_cycle
    >>> cycle = [Condition(rv.road.ISO8608("B", n_min=0.011, n_max=2.83), 25.0, 0.7),
    ...          Condition(rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 15.0, 0.3)]
    >>> out = duty_cycle("quarter_car", cycle, {"cs": [5e3, 15e3]}, indices=["dlc.W"],
    ...                  progress=False)
    >>> t = np.array(out.combined.meta["time_share"])          # (0.7/25, 0.3/15), normalised
    >>> per = np.array([s.column("dlc.W") for s in out.studies])
    >>> bool(np.allclose(out.combined.column("dlc.W"), np.sqrt(t @ per ** 2)))
    True
    >>> bool(np.allclose(out.worst.column("dlc.W"), per.max(axis=0)))
    True
    """

    combined: SweepResult
    worst: SweepResult
    studies: list[SweepResult]
    conditions: list[Condition]


def duty_cycle(vehicle, conditions: Sequence[Condition], parameters=None, *, designs=None,
               indices: Sequence[str] = ("weighted_accel_rms",), **sweep_kw) -> DutyCycleResult:
    """Sweep the same designs in every condition and combine the tables.

    Parameters
    ----------
    vehicle, parameters, designs, indices
        As for :func:`randvib.sweep` (``speed`` and ``road`` come from the conditions).
    conditions : sequence of Condition
    **sweep_kw
        Further keywords of :func:`randvib.sweep` (``base``, ``coherence``, ``f``, ...).

    Returns
    -------
    DutyCycleResult
        The combined and worst-condition tables and the per-condition studies.

    Examples
    --------
    >>> import randvib as rv
    >>> from randvib.duty_cycle import Condition, duty_cycle
    >>> cycle = [Condition(rv.road.ISO8608("B", n_min=0.011, n_max=2.83), 25.0, 0.7),
    ...          Condition(rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 15.0, 0.3)]
    >>> out = duty_cycle("quarter_car", cycle, {"cs": [5e3, 15e3]}, indices=["dlc.W"],
    ...                  progress=False)
    >>> bool((out.worst.column("dlc.W") >= out.combined.column("dlc.W")).all())
    True
    """
    conditions = list(conditions)
    d, t = _shares(conditions)
    studies = [sweep(vehicle, parameters, c.road, c.speed, designs=designs, indices=indices,
                     **sweep_kw) for c in conditions]
    first = studies[0]
    combined = {i: combine(i, [s.column(i) for s in studies], d, t) for i in first.indices}
    worst = {i: np.max([s.column(i) for s in studies], axis=0) for i in first.indices}
    meta = {**first.meta, "road": [repr(c.road) for c in conditions],
            "speed": [c.speed for c in conditions], "distance_share": d.tolist(),
            "time_share": t.tolist(), "conditions": [c.name() for c in conditions]}
    extra = {} if first.grid is not None else {p: first.column(p) for p in first.parameters}

    def table(columns, how):
        return SweepResult(first.parameters, first.indices, {**columns, **extra}, first.grid,
                           {**meta, "combined": how}, first.f, first.units)

    return DutyCycleResult(table(combined, "duty cycle"), table(worst, "worst condition"),
                           studies, conditions)


class DutyCycleEvaluator:
    """Indices of one design over a duty cycle, with exact gradients (an optimiser's view).

    One :class:`~randvib.Evaluator` per condition (each with its road input prepared once);
    values and gradients are combined by the rules of the module docstring. It has the
    interface :func:`randvib.optimize.minimize_index` needs (``indices``, ``parameters``,
    ``reference``, ``vector``, ``design``, ``gradients``) and :meth:`minimize`.

    Parameters
    ----------
    vehicle, indices, parameters, base, coherence, f
        As for :class:`~randvib.Evaluator` (one ``f`` for every condition if given).
    conditions : sequence of Condition

    Examples
    --------
    >>> import randvib as rv
    >>> from randvib.duty_cycle import Condition, DutyCycleEvaluator
    >>> cycle = [Condition(rv.road.ISO8608("B", n_min=0.011, n_max=2.83), 25.0, 0.7),
    ...          Condition(rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 15.0, 0.3)]
    >>> ev = DutyCycleEvaluator("quarter_car", cycle, ["dlc.W"], parameters=["cs"])
    >>> bool(ev.gradients([15e3]).gradient["dlc.W"][0] < 0)
    True
    """

    def __init__(self, vehicle, conditions: Sequence[Condition], indices: Sequence[str], *,
                 parameters, base: dict | None = None, coherence=None, f=None):
        self.conditions = list(conditions)
        self.distance_share, self.time_share = _shares(self.conditions)
        self.evaluators = [Evaluator(vehicle, c.road, c.speed, indices, f, coherence=coherence,
                                     parameters=parameters, base=base)
                           for c in self.conditions]
        first = self.evaluators[0]
        self.indices, self.parameters = first.indices, first.parameters
        self.reference = first.reference

    def vector(self, design) -> np.ndarray:
        """The design as a parameter vector in :attr:`parameters` order.

        Parameters
        ----------
        design : dict or array_like
            ``{parameter: value}`` (missing parameters at the reference) or one value per
            parameter, in the parameters' SI units.

        Returns
        -------
        ndarray (P,)

        Examples
        --------
        >>> import randvib as rv
        >>> from randvib.duty_cycle import Condition, DutyCycleEvaluator
        >>> cycle = [Condition(rv.road.ISO8608("B", n_min=0.011, n_max=2.83), 25.0, 0.7),
        ...          Condition(rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 15.0, 0.3)]
        >>> ev = DutyCycleEvaluator("quarter_car", cycle, ["dlc.W"], parameters=["ks", "cs"])
        >>> ev.vector({"cs": 12e3}).tolist()         # ks at the reference, 1e6 N/m
        [1000000.0, 12000.0]
        """
        return self.evaluators[0].vector(design)

    def design(self, x) -> dict[str, float]:
        """A parameter vector as a dict.

        Parameters
        ----------
        x : dict or array_like
            One value per parameter in :attr:`parameters` order (or a dict, completed at the
            reference), in the parameters' SI units.

        Returns
        -------
        dict of str to float

        Examples
        --------
        >>> import randvib as rv
        >>> from randvib.duty_cycle import Condition, DutyCycleEvaluator
        >>> cycle = [Condition(rv.road.ISO8608("B", n_min=0.011, n_max=2.83), 25.0, 0.7),
        ...          Condition(rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 15.0, 0.3)]
        >>> ev = DutyCycleEvaluator("quarter_car", cycle, ["dlc.W"], parameters=["ks", "cs"])
        >>> ev.design([8e5, 12e3])
        {'ks': 800000.0, 'cs': 12000.0}
        """
        return self.evaluators[0].design(x)

    def check_designs(self, designs) -> None:
        """Raise the factory's error unless it accepts every design
        (:meth:`randvib.evaluator.Evaluator.check_designs`; the conditions share the
        factory).

        Parameters
        ----------
        designs : array_like (B, P) or dict of array_like

        Examples
        --------
        >>> import randvib as rv
        >>> from randvib.duty_cycle import Condition, DutyCycleEvaluator
        >>> cycle = [Condition(rv.road.ISO8608("B", n_min=0.011, n_max=2.83), 25.0, 1.0)]
        >>> ev = DutyCycleEvaluator("quarter_car", cycle, ["dlc.W"], parameters=["ks"])
        >>> ev.check_designs({"ks": [-1e4]})
        Traceback (most recent call last):
        ...
        ValueError: design {'ks': -10000.0}: stroke.W.k: must be >= 0, got -10000.0
        """
        self.evaluators[0].check_designs(designs)

    def __call__(self, design) -> dict[str, float]:
        """Indices of one design over the cycle."""
        per = [ev(design) for ev in self.evaluators]
        return {i: float(combine(i, [p[i] for p in per], self.distance_share,
                                 self.time_share)) for i in self.indices}

    def gradients(self, design) -> IndexGradients:
        """Values and exact gradients over the cycle at one design.

        Parameters
        ----------
        design : dict or array_like
            The design (see :meth:`vector`), in the parameters' SI units.

        Returns
        -------
        IndexGradients
            The indices over the cycle and their derivatives [index unit per parameter
            unit], combined from the conditions by the rules of the module docstring.

        Examples
        --------
        The exact gradient agrees with a central difference of the combined index:

        >>> import randvib as rv
        >>> from randvib.duty_cycle import Condition, DutyCycleEvaluator
        >>> cycle = [Condition(rv.road.ISO8608("B", n_min=0.011, n_max=2.83), 25.0, 0.7),
        ...          Condition(rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 15.0, 0.3)]
        >>> ev = DutyCycleEvaluator("quarter_car", cycle, ["dlc.W"], parameters=["cs"])
        >>> exact = ev.gradients([15e3]).gradient["dlc.W"][0]          # [1 / (N s/m)]
        >>> central = (ev([15.01e3])["dlc.W"] - ev([14.99e3])["dlc.W"]) / 20.0
        >>> round(float(central / exact), 6)
        1.0
        """
        per = [ev.gradients(design) for ev in self.evaluators]
        d, t = self.distance_share, self.time_share
        values = {i: float(combine(i, [p.values[i] for p in per], d, t)) for i in self.indices}
        grads = {i: _combine_gradient(i, [p.values[i] for p in per],
                                      [p.gradient[i] for p in per], d, t)
                 for i in self.indices}
        return IndexGradients(values, grads, list(self.parameters))

    def minimize(self, objective: str, x0=None, **kw):
        """Minimise an index over the cycle (:func:`randvib.optimize.minimize_index`).

        Parameters
        ----------
        objective : str
            The index to minimise (one of :attr:`indices`).
        x0 : dict or array_like, optional
            Start design (default the reference), in the parameters' SI units.
        **kw
            ``constraints``, ``bounds``, ``method``, ``options`` of
            :func:`~randvib.optimize.minimize_index`.

        Returns
        -------
        OptimumResult

        Examples
        --------
        The static sag is the same in every condition; with it limited to 80 mm the spring
        settles at ``ks = ms g / 0.08 = 4450 * 9.80665 / 0.08`` N/m:

        >>> import randvib as rv
        >>> from randvib.duty_cycle import Condition, DutyCycleEvaluator
        >>> cycle = [Condition(rv.road.ISO8608("B", n_min=0.011, n_max=2.83), 25.0, 0.7),
        ...          Condition(rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 15.0, 0.3)]
        >>> ev = DutyCycleEvaluator("quarter_car", cycle, ["body_accel_rms", "static_sag.W"],
        ...                         parameters=["ks", "cs"])
        >>> opt = ev.minimize("body_accel_rms", constraints="static_sag.W <= 0.08",
        ...                   bounds=[(200e3, 3000e3), (5e3, 30e3)])
        >>> opt.success, round(opt.design["ks"] / (4450 * 9.80665 / 0.08), 6)
        (True, 1.0)
        """
        from .optimize import minimize_index

        return minimize_index(self, objective, x0, **kw)
