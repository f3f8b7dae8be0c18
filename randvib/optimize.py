"""Constrained minimisation of a ride index with :func:`scipy.optimize.minimize`.

:func:`minimize_index` (also :meth:`randvib.Evaluator.minimize`) minimises one index of an
:class:`~randvib.Evaluator` subject to constraints on other indices
(:mod:`randvib.constraints`) and bounds on the parameters, with the evaluator's exact
gradients. The problem is scaled so that the optimiser sees numbers of order one: each
parameter by its reference value, the objective by its value at the start, each constraint
by its bound. Values and gradients of a design are computed together once and reused for the
objective and every constraint.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import minimize

from .constraints import Constraint, parse_constraints

__all__ = ["OptimumResult", "minimize_index", "scipy_problem"]


@dataclass(frozen=True)
class OptimumResult:
    """The result of :func:`minimize_index`.

    Attributes
    ----------
    design : dict of float
        The optimum ``{parameter: value}`` (SI units).
    x : ndarray, (P,)
        The same as a vector in the evaluator's parameter order.
    values : dict of float
        Every index of the evaluator at the optimum.
    gradient : dict of ndarray
        Their gradients there ``{index: (P,)}`` [index unit per parameter unit]; empty for
        an evaluator without exact gradients (closed loops, nonlinear models).
    objective : str
    constraints : list of Constraint
    feasible : bool
        Whether every constraint holds at the optimum (to ``1e-6`` of its bound).
    success : bool
        scipy's convergence flag (and ``feasible``).
    message : str
    evaluations : int
        Designs evaluated for this minimisation (values and gradients computed together).
    elapsed : float
        Wall time of the minimisation [s].
    scipy : object
        The :class:`scipy.optimize.OptimizeResult` (on the scaled problem).

    Examples
    --------
    The damper that minimises the heavy quarter car's body acceleration lies inside the
    bounds, so the gradient vanishes there:

    >>> import randvib as rv
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    >>> ev = rv.Evaluator("quarter_car", road, 20.0, ["body_accel_rms"], parameters=["cs"])
    >>> opt = ev.minimize("body_accel_rms", bounds=[(5e3, 100e3)])
    >>> opt.success, opt.design == {"cs": float(opt.x[0])}, round(opt.design["cs"] / 1e3)
    (True, True, 54)
    >>> slope = opt.gradient["body_accel_rms"][0] * opt.x[0] / opt.values["body_accel_rms"]
    >>> bool(abs(slope) < 1e-3)                      # d ln(a) / d ln(cs) at the optimum
    True
    """

    design: dict[str, float]
    x: np.ndarray
    values: dict[str, float]
    gradient: dict[str, np.ndarray]
    objective: str
    constraints: list[Constraint]
    feasible: bool
    success: bool
    message: str
    evaluations: int
    elapsed: float
    scipy: object = field(repr=False)


class _Scaled:
    """Values (and, with ``exact``, gradients) of the scaled problem, one evaluator call per
    design."""

    def __init__(self, ev, objective, constraints, scale, exact: bool = True, box=None):
        self.ev, self.objective, self.constraints, self.scale = ev, objective, constraints, scale
        self.exact = exact
        # derivative-free methods (COBYLA) step outside the bounds: evaluate at the nearest
        # point of the box instead (a design out of bounds may be unstable or meaningless)
        self.low = None if box is None else np.array([-np.inf if b[0] is None else b[0]
                                                      for b in box])
        self.high = None if box is None else np.array([np.inf if b[1] is None else b[1]
                                                       for b in box])
        self.key = None
        self.count = 0
        self.f0 = 1.0

    def at(self, u):
        u = np.asarray(u, dtype=float)
        if self.low is not None:
            u = np.clip(u, self.low, self.high)
        if self.key is None or not np.array_equal(self.key, u):
            x = u * self.scale
            if self.exact:
                g = self.ev.gradients(x)
                self.values, self.grad = g.values, g.gradient
            else:                      # closed loops, nonlinear models: values only
                self.values, self.grad = self.ev(x), None
            self.key, self.count = u.copy(), self.count + 1
        return self.values

    def fun(self, u):
        return self.at(u)[self.objective] / self.f0

    def jac(self, u):
        self.at(u)
        return self.grad[self.objective] * self.scale / self.f0

    def constraint_functions(self) -> list[dict]:
        """scipy's inequality constraints ``g(u) >= 0``, each scaled by its bound."""
        out = []
        for c in self.constraints:
            for bound, sign in ((c.upper, -1.0), (c.lower, 1.0)):
                if bound is None:
                    continue
                norm = abs(bound) if bound else 1.0

                def fun(u, c=c, bound=bound, sign=sign, norm=norm):
                    return sign * (self.at(u)[c.index] - bound) / norm

                def jac(u, c=c, sign=sign, norm=norm):
                    self.at(u)
                    return sign * self.grad[c.index] * self.scale / norm

                out.append({"type": "ineq", "fun": fun, "jac": jac} if self.exact else
                           {"type": "ineq", "fun": fun})
        return out


def scipy_problem(ev, objective: str, constraints=None, *, scaled: bool = True) -> dict:
    """The keyword arguments of :func:`scipy.optimize.minimize` for minimising ``objective``
    of ``ev`` under index constraints: ``fun``, ``jac`` (exact gradients) and
    ``constraints`` (inequality dicts ``g >= 0``, each divided by its bound). Add ``x0``,
    ``method`` and ``bounds`` and call ``minimize``.

    With ``scaled`` (default) the variables are the parameters over their reference values,
    ``u = x / ev.vector(ev.reference)`` (of order one, as gradient-based optimisers need: in
    N/m a spring's gradient is ~1e-6 and SLSQP stops at the start); else the parameters
    themselves.

    Parameters
    ----------
    ev : Evaluator
        Its indices must include ``objective`` and every constrained index.
    objective : str
        The index to minimise (``fun`` returns it in its SI unit).
    constraints : str, dict, Constraint or a list of them, optional
        See :func:`randvib.constraints.parse_constraints`, in the indices' SI units.
    scaled : bool
        Variables relative to the reference design (default) or in SI units.

    Returns
    -------
    dict
        ``fun`` (u -> objective), ``jac`` (u -> its gradient (P,) with respect to ``u``)
        and ``constraints`` (a list of scipy ``{"type": "ineq", "fun", "jac"}`` dicts).

    Raises
    ------
    ValueError
        If ``objective`` or a constrained index is not an index of ``ev``.

    Examples
    --------
    >>> import randvib as rv
    >>> from scipy.optimize import minimize
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    >>> ev = rv.Evaluator("quarter_car", road, 20.0, ["body_accel_rms", "static_sag.W"],
    ...                   parameters=["ks"])
    >>> res = minimize(x0=[1.0], method="SLSQP", bounds=[(0.2, 3.0)],
    ...                **scipy_problem(ev, "body_accel_rms", "static_sag.W <= 0.08"))
    >>> round(float(res.x[0]) * ev.reference["ks"] / 1e3)      # ms g / 0.08 m [kN/m]
    545
    """
    cons = parse_constraints(constraints)
    _check_indices(ev, objective, cons)
    scale = ev.vector(ev.reference) if scaled else np.ones(len(ev.parameters))
    problem = _Scaled(ev, objective, cons, np.abs(scale) + (scale == 0))
    return {"fun": problem.fun, "jac": problem.jac,
            "constraints": problem.constraint_functions()}


def _check_indices(ev, objective: str, cons: list[Constraint]) -> None:
    if objective not in ev.indices:
        raise ValueError(f"objective: {objective!r} is not an index of the evaluator "
                         f"({ev.indices})")
    for c in cons:
        if c.index not in ev.indices:
            raise ValueError(f"constraints: {c.index!r} is not an index of the evaluator "
                             f"({ev.indices}); add it to its indices")


_DERIVATIVE_FREE = ("COBYLA", "COBYQA", "NELDER-MEAD", "POWELL")


def minimize_index(ev, objective: str, x0=None, *, constraints=None, bounds=None,
                   method: str | None = None, options: dict | None = None) -> OptimumResult:
    """Minimise ``objective`` over the evaluator's parameters subject to index constraints.

    Parameters
    ----------
    ev : Evaluator
        Its indices must include ``objective`` and every constrained index.
    objective : str
        The index to minimise.
    x0 : dict or array_like, optional
        Start design (default the evaluator's reference design).
    constraints : str, dict, Constraint or a list of them, optional
        See :func:`randvib.constraints.parse_constraints` (e.g. ``["max.dlc <= 0.3",
        "static_sag.FL <= 0.12"]``), in the indices' SI units.
    bounds : dict or sequence of (low, high), optional
        Parameter bounds [parameter units]; a dict ``{parameter: (low, high)}`` or one pair
        per parameter. Default: 0.2 to 5 times the reference value (parameters must stay
        positive for the model to make sense).
    method : str, optional
        A :func:`scipy.optimize.minimize` method that takes gradients and inequality
        constraints (``"SLSQP"``, ``"trust-constr"``), or a derivative-free one
        (``"COBYLA"``, ``"COBYQA"``; evaluated at the nearest point of the bounds when they
        step outside). Default ``"SLSQP"`` with exact gradients; for an evaluator without
        them (``ev.exact_gradients`` False: closed loops, nonlinear models, damage indices)
        ``"COBYLA"``, and a gradient method is refused.
    options : dict, optional
        Passed to scipy.

    Returns
    -------
    OptimumResult

    Examples
    --------
    >>> import randvib as rv
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    >>> ev = rv.Evaluator("quarter_car", road, 20.0, ["body_accel_rms", "static_sag.W"],
    ...                   parameters=["ks", "cs"])
    >>> opt = ev.minimize("body_accel_rms", constraints="static_sag.W <= 0.08",
    ...                   bounds=[(200e3, 3000e3), (5e3, 30e3)])
    >>> opt.success, round(opt.values["static_sag.W"], 4)   # the sag limit is active
    (True, 0.08)
    >>> round(opt.design["ks"] / 1e3), round(opt.values["body_accel_rms"], 3)
    (545, 1.585)
    """
    cons = parse_constraints(constraints)
    _check_indices(ev, objective, cons)
    exact = getattr(ev, "exact_gradients", True)
    method = ("SLSQP" if exact else "COBYLA") if method is None else method
    gradients = method.upper() not in _DERIVATIVE_FREE
    if gradients and not exact:
        raise ValueError(f"method: {method!r} needs exact gradients, which this evaluator "
                         "does not have (closed loops and nonlinear models are evaluated design "
                         "by design; damage indices branch on the bandwidth); use "
                         "method='COBYLA' or 'COBYQA'")
    if cons and method.upper() in ("NELDER-MEAD", "POWELL"):
        raise ValueError(f"method: {method!r} takes no constraints; use 'COBYLA' or 'COBYQA'")
    scale = np.array([abs(ev.reference[p]) or 1.0 for p in ev.parameters])
    start = ev.vector(ev.reference if x0 is None else x0)
    box = _bounds(ev, bounds, scale)
    problem = _Scaled(ev, objective, cons, scale, exact=gradients,
                      box=None if gradients else box)
    u0 = start / scale
    problem.f0 = abs(problem.at(u0)[objective]) or 1.0
    t0 = time.perf_counter()
    res = minimize(problem.fun, u0, jac=problem.jac if gradients else None, bounds=box,
                   constraints=problem.constraint_functions(), method=method,
                   options=options or {})
    elapsed = time.perf_counter() - t0
    x = res.x * scale
    if problem.low is not None:
        x = np.clip(res.x, problem.low, problem.high) * scale
    if exact:
        final = ev.gradients(x)
        values, gradient = final.values, final.gradient
    else:
        values, gradient = ev(x), {}
    feasible = all(_feasible(c, values[c.index]) for c in cons)
    return OptimumResult(ev.design(x), x, dict(values), gradient, objective, cons,
                         feasible, bool(res.success) and feasible, str(res.message),
                         problem.count, elapsed, res)


def _feasible(c: Constraint, value: float, rtol: float = 1e-6) -> bool:
    """Whether ``value`` satisfies ``c`` to ``rtol`` of the size of its bounds."""
    if np.isnan(value):
        return False
    if c.lower is not None and value < c.lower - rtol * (abs(c.lower) or 1.0):
        return False
    return c.upper is None or value <= c.upper + rtol * (abs(c.upper) or 1.0)


def _bounds(ev, bounds, scale) -> list[tuple[float | None, float | None]]:
    names = ev.parameters
    if bounds is None:
        pairs = [(0.2 * ev.reference[p], 5.0 * ev.reference[p]) for p in names]
    elif isinstance(bounds, dict):
        unknown = sorted(set(bounds) - set(names))
        if unknown:
            raise ValueError(f"bounds: {unknown} are not parameters of the evaluator ({names})")
        pairs = [bounds.get(p, (0.2 * ev.reference[p], 5.0 * ev.reference[p])) for p in names]
    else:
        pairs = list(bounds)
        if len(pairs) != len(names):
            raise ValueError(f"bounds: expected {len(names)} (low, high) pairs ({names}), got "
                             f"{len(pairs)}")
    out = []
    for p, (lo, hi), s in zip(names, pairs, scale, strict=True):
        if lo is not None and hi is not None and lo > hi:
            raise ValueError(f"bounds: {p!r}: low {lo!r} > high {hi!r}")
        out.append((None if lo is None else lo / s, None if hi is None else hi / s))
    # the box's ends must be designs the factory accepts (a negative spring is no design)
    ends = [ev.vector({p: v}) for p, pair in zip(names, pairs, strict=True) for v in pair
            if v is not None and np.isfinite(v)]
    if ends:
        try:
            ev.check_designs(np.array(ends))
        except ValueError as exc:
            raise ValueError(f"bounds: {exc}") from exc
    return out
