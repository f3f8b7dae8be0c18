"""Statistical (equivalent) linearization with Gaussian closure, iterated to a fixed point.

Each nonlinear element is replaced by the linear spring and damper that minimise the mean
square difference of the forces for the Gaussian response the linear model predicts; the
response of that model gives new variances, and so on until the standard deviations of every
element's coordinate and rate change by less than ``tol`` (relative) from one iteration to the
next. The mean of each coordinate (moved by laws that are not odd: asymmetric dampers, one-sided
stops, a tire that lifts off) is updated in the same loop by a Newton step on the static
equilibrium of the mean forces.

References: Caughey (1963) [caughey1963]; Roberts & Spanos (1990) [roberts1990], ch. 5-6.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..analysis import Analysis, analyze
from ..warnings import InfiniteVarianceWarning, NumericalStabilityWarning, warn
from .elements import Equivalent
from .vehicle import NonlinearVehicle

__all__ = ["LinearizationDidNotConverge", "LinearizationStep", "LinearizedAnalysis",
           "linearize"]


class LinearizationDidNotConverge(RuntimeError):
    """The equivalent-gain iteration reached ``max_iter`` without meeting ``tol``; its
    ``history`` attribute holds every step."""

    def __init__(self, message: str, history):
        super().__init__(message)
        self.history = history


@dataclass(frozen=True)
class LinearizationStep:
    """One iteration: per element (in attachment order) the gains used and the response.

    Attributes
    ----------
    gains : tuple of Equivalent
    std : ndarray
        Standard deviation of each element's coordinate [m].
    std_rate : ndarray
        Standard deviation of each element's rate [m/s].
    mean : ndarray
        Mean of each element's coordinate [m].
    change : float
        Largest relative change of ``std``/``std_rate`` from the previous step.

    Examples
    --------
    >>> import randvib as rv
    >>> from randvib.nonlinear import AsymmetricDamper, NonlinearVehicle
    >>> car = NonlinearVehicle(rv.vehicles.quarter_car(),
    ...                        {"stroke.W": AsymmetricDamper(compression=10e3, rebound=20e3)})
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    >>> step = car.linearize(road, 20.0).history[-1]
    >>> step.gains[0].c, bool(step.change < 1e-8)
    (15000.0, True)
    """

    gains: tuple[Equivalent, ...]
    std: np.ndarray
    std_rate: np.ndarray
    mean: np.ndarray
    change: float


class LinearizedAnalysis(Analysis):
    """An :class:`~randvib.analysis.Analysis` of the equivalent linear model, with the
    linearization that produced it.

    Attributes
    ----------
    nonlinear_vehicle : NonlinearVehicle
    gains : dict
        Element label -> :class:`~randvib.nonlinear.elements.Equivalent` at the fixed point.
    mean : dict
        Element label -> mean of its coordinate [m] (0 for odd laws).
    history : list of LinearizationStep
    iterations : int

    Examples
    --------
    >>> import randvib as rv
    >>> from randvib.nonlinear import AsymmetricDamper, NonlinearVehicle
    >>> car = NonlinearVehicle(rv.vehicles.quarter_car(),
    ...                        {"stroke.W": AsymmetricDamper(compression=10e3, rebound=20e3)})
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    >>> res = rv.analyze(car, road, 20.0, linearize="statistical")
    >>> type(res).__name__, bool(res.mean["stroke.W"] < 0.0)     # the damper jacks down
    ('LinearizedAnalysis', True)
    """

    nonlinear_vehicle: NonlinearVehicle
    gains: dict
    mean: dict
    history: list

    def __repr__(self) -> str:
        return (f"LinearizedAnalysis({self.nonlinear_vehicle!r}, {self.iterations} iterations, "
                f"{self.f.size} frequencies)")

    @property
    def iterations(self) -> int:
        """Number of fixed-point iterations taken."""
        return len(self.history)


def _rate_diverges(f: np.ndarray, G: np.ndarray) -> bool:
    """Whether ``omega² G`` decays no faster than ``1/f`` over the grid's top decade, i.e.
    the rate variance grows without bound as the grid is extended (band-unlimited road)."""
    top = f >= f[-1] / 10.0
    g = (2 * np.pi * f[top]) ** 2 * G[top]
    if top.sum() < 4 or np.any(g <= 0):
        return False
    slope = np.polyfit(np.log(f[top]), np.log(g), 1)[0]
    return bool(slope > -1.2)


def _element_statistics(ana: Analysis, labels: Sequence[str]) -> tuple[np.ndarray, np.ndarray]:
    sp = ana.spectrum
    with warnings.catch_warnings():           # an infinite variance is refused just below
        warnings.simplefilter("ignore", InfiniteVarianceWarning)
        var = np.array([sp.moment(lab, 0) for lab in labels])
        var_rate = np.array([sp.moment(lab, 2) for lab in labels])
    bad = [lab for lab, a, b in zip(labels, var, var_rate, strict=True)
           if not (np.isfinite(a) and np.isfinite(b))]
    if ana.road.n_max is None:
        bad += [lab for lab in labels if lab not in bad and _rate_diverges(sp.f, sp.psd(lab))]
    if bad:
        raise ValueError(f"linearize: the variance of {bad} or of its rate is infinite on "
                         "this road (it grows with the frequency grid); band-limit the road "
                         "(n_min/n_max) so that the Gaussian closure has finite statistics")
    return np.sqrt(var), np.sqrt(var_rate)


def _mean_step(nl: NonlinearVehicle, gains, mean_q: np.ndarray) -> np.ndarray:
    """One Newton step on ``K_base q + sum_e r_e E[F_e] = 0`` (``dE[F]/dm = k_eq``)."""
    K = np.array(nl.vehicle.K)
    residual = K @ mean_q
    for att, g in zip(nl.attachments, gains, strict=True):
        k_lin, _ = att.linear_part()
        K += (g.k - k_lin) * np.outer(att.r, att.r)
        residual += att.r * (g.mean_force - k_lin * (att.r @ mean_q))
    return mean_q - np.linalg.solve(K, residual)


def linearize(vehicle: NonlinearVehicle, road, speed: float = 20.0, f=None, *,
              coherence=None, outputs: Sequence[str] | None = None, check_grid: bool = True,
              tol: float = 1e-8, max_iter: int = 200, relaxation: float = 1.0
              ) -> LinearizedAnalysis:
    """Response spectra of a vehicle with nonlinear elements by statistical linearization.

    Parameters
    ----------
    vehicle : NonlinearVehicle
    road, speed, f, coherence, outputs, check_grid
        As for :func:`randvib.analyze` (speed in m/s, f in Hz).
    tol : float
        Convergence: the largest change between two iterations of the elements' standard
        deviations (coordinate and rate, relative) and of their means (relative to the
        coordinate's standard deviation); default 1e-8.
    max_iter : int
        Iterations before :class:`LinearizationDidNotConverge` is raised (default 200).
    relaxation : float
        Under-relaxation of the gains, ``g <- (1 - a) g + a g_new``, in (0, 1] (default 1: plain
        fixed point). Lower it when the iteration oscillates (stiff stops engaging often).

    Returns
    -------
    LinearizedAnalysis
        The analysis of the equivalent linear model at the fixed point, with ``gains``,
        ``mean`` and ``history``.

    Raises
    ------
    LinearizationDidNotConverge
        With the history, naming the last change and the element that moved most.

    Examples
    --------
    An asymmetric damper linearizes to the mean of its two coefficients:

    >>> import randvib as rv
    >>> from randvib.nonlinear import AsymmetricDamper, NonlinearVehicle
    >>> car = NonlinearVehicle(rv.vehicles.quarter_car(),
    ...                        {"stroke.W": AsymmetricDamper(compression=10e3, rebound=20e3)})
    >>> res = rv.analyze(car, rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 20.0,
    ...                  linearize="statistical")
    >>> res.gains["stroke.W"].c
    15000.0
    """
    if not isinstance(vehicle, NonlinearVehicle):
        raise TypeError(f"vehicle: must be a NonlinearVehicle, got {type(vehicle).__name__}")
    tol = float(tol)
    if not (np.isfinite(tol) and tol > 0):
        raise ValueError(f"tol: must be > 0, got {tol!r}")
    if int(max_iter) < 1:
        raise ValueError(f"max_iter: must be >= 1, got {max_iter!r}")
    a = float(relaxation)
    if not (0.0 < a <= 1.0):
        raise ValueError(f"relaxation: must be in (0, 1], got {relaxation!r}")
    labels = vehicle.labels
    # start from the linear model's own coefficients (the elements' linear parts)
    gains = [Equivalent(*att.linear_part(), 0.0) if att.element.replaces else
             Equivalent(0.0, 0.0, 0.0) for att in vehicle.attachments]
    mean_q = np.zeros(vehicle.vehicle.n_dof)
    prev = None
    history: list[LinearizationStep] = []
    kw = dict(coherence=coherence)
    for _ in range(int(max_iter)):
        model = vehicle.equivalent_model(gains)
        # (without a given grid each model gets its own default grid: the modes move)
        ana = analyze(model, road, speed, f, outputs=list(labels), check_grid=False, **kw)
        std, std_rate = _element_statistics(ana, labels)
        means = np.array([att.r @ mean_q for att in vehicle.attachments])
        new = [att.element.equivalent(m, s, sv) for att, m, s, sv in
               zip(vehicle.attachments, means, std, std_rate, strict=True)]
        now = np.concatenate([std, std_rate, means])
        scale = np.maximum(np.concatenate([std, std_rate, std]), np.finfo(float).tiny)
        change = np.inf if prev is None else float(np.max(np.abs(now - prev) / scale))
        history.append(LinearizationStep(tuple(gains), std, std_rate, means, change))
        if change < tol:
            break
        prev = now
        gains = [Equivalent(*(float((1 - a) * x + a * y) for x, y in
                              zip((g.k, g.c, g.mean_force), (n.k, n.c, n.mean_force),
                                  strict=True)))
                 for g, n in zip(gains, new, strict=True)]
        mean_q = _mean_step(vehicle, gains, mean_q)
    else:
        moved = (np.abs(now - prev) / scale).reshape(3, len(labels)).max(axis=0)
        worst = labels[int(np.argmax(moved))]
        raise LinearizationDidNotConverge(
            f"linearize: no fixed point within {max_iter} iterations (last relative change "
            f"{change:.3g} > tol {tol:g}, largest at {worst!r}); lower relaxation (now {a:g}) "
            "or raise max_iter", history)
    if not np.all(np.linalg.eigvalsh(np.array(model.K)) > 0):
        warn("linearize: the equivalent stiffness matrix is not positive definite at the "
             "fixed point (an element has lost all its stiffness)", NumericalStabilityWarning)
    final = analyze(model, road, speed, f, outputs=outputs, check_grid=check_grid, **kw)
    res = LinearizedAnalysis(final.vehicle, final.road, final.coherence, final.speed, final.f,
                             final.frf, final.excitation, final.spectrum, outputs)
    res.nonlinear_vehicle = vehicle
    res.gains = dict(zip(labels, gains, strict=True))
    res.mean = dict(zip(labels, history[-1].mean, strict=True))
    res.history = history
    return res
