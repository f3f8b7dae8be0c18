"""Time-domain simulation of a vehicle with nonlinear elements over random roads (the referee
of the statistical linearization): the road under the wheels as in
:func:`randvib.timedomain.simulate`, the equations stepped by
:func:`~randvib.nonlinear.integrate.newmark_newton`."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .._validate import check_positive, check_speed
from ..road.wheels import wheel_inputs
from ..timedomain.simulate import default_step, settling_time
from .elements import Equivalent
from .integrate import newmark_newton
from .vehicle import NonlinearVehicle

__all__ = ["NonlinearSimulation", "simulate_nonlinear"]


@dataclass(frozen=True)
class NonlinearSimulation:
    """Time histories of a nonlinear vehicle over ``R`` independent roads.

    Attributes
    ----------
    t : ndarray (nt,)
        Times [s] after the warm-up.
    histories : dict
        Output label -> (R, nt) array in the output's unit: the vehicle's named outputs, and
        ``"<element label>.force"`` [N] for every element. A unilateral tire's ``force`` and
        ``rel_load`` outputs are its actual (clipped) force.
    speed : float
        [m/s].
    newton_iterations : int
        Largest number of Newton iterations a step needed.

    Examples
    --------
    >>> import randvib as rv
    >>> from randvib.nonlinear import AsymmetricDamper, NonlinearVehicle
    >>> car = NonlinearVehicle(rv.vehicles.quarter_car(),
    ...                        {"stroke.W": AsymmetricDamper(compression=10e3, rebound=20e3)})
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    >>> sim = car.simulate(road, 20.0, duration=10.0, rng=1)
    >>> sim.histories["stroke.W"].shape[1] == sim.t.size
    True
    """

    t: np.ndarray
    histories: dict
    speed: float
    newton_iterations: int

    def rms(self, label: str) -> float:
        """RMS over all realizations and times (in the output's unit).

        Parameters
        ----------
        label : str
            An output or ``"<element label>.force"``.

        Returns
        -------
        float
            The RMS [unit of the output].

        Examples
        --------
        >>> import randvib as rv
        >>> from randvib.nonlinear import AsymmetricDamper, NonlinearVehicle
        >>> car = NonlinearVehicle(rv.vehicles.quarter_car(),
        ...                        {"stroke.W": AsymmetricDamper(compression=10e3, rebound=20e3)})
        >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
        >>> round(car.simulate(road, 20.0, duration=10.0, rng=1).rms("stroke.W"), 5)
        0.00883
        """
        return float(np.sqrt(np.mean(self.histories[label] ** 2)))


def _base_system(nl: NonlinearVehicle):
    """The linear part without the coefficients the elements replace."""
    zero = [Equivalent(0.0, 0.0, 0.0)] * len(nl.attachments)
    return nl.equivalent_model(zero)


def simulate_nonlinear(vehicle: NonlinearVehicle, road, speed: float = 20.0,
                       duration: float = 60.0, dt: float | None = None, rng=None, *,
                       n_realizations: int = 1, coherence=None, warmup: float | None = None,
                       outputs: Sequence[str] | None = None) -> NonlinearSimulation:
    """Drive a vehicle with nonlinear elements over ``n_realizations`` random roads.

    Parameters
    ----------
    vehicle : NonlinearVehicle
    road : RoadPSD
        Road PSD ``Gd(n)`` (one-sided per cycle/m); synthesized at the wheels (exact wheelbase
        delays) within its band, capped at the step's Nyquist ``1 / (2 v dt)``.
    speed : float
        [m/s], > 0.
    duration : float
        Record length per realization after the warm-up [s].
    dt : float, optional
        Step [s] (default as :func:`randvib.timedomain.simulate`).
    rng : numpy.random.Generator or int, optional
        Random source (each realization draws its own road from it).
    n_realizations : int
        Independent roads integrated side by side (default 1).
    coherence : Coherence, optional
        Left/right coherence (default fully correlated).
    warmup : float, optional
        Discarded start [s] (default: seven time constants of the slowest mode, <= 120 s).
    outputs : sequence of str, optional
        Outputs to keep (default all).

    Returns
    -------
    NonlinearSimulation

    Examples
    --------
    >>> import randvib as rv
    >>> from randvib.nonlinear import AsymmetricDamper, NonlinearVehicle
    >>> car = NonlinearVehicle(rv.vehicles.quarter_car(),
    ...                        {"stroke.W": AsymmetricDamper(compression=10e3, rebound=20e3)})
    >>> sim = simulate_nonlinear(car, rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 20.0,
    ...                          duration=2.0, dt=0.005, rng=1, warmup=1.0)
    >>> sim.histories["body.accel"].shape
    (1, 401)
    """
    if not isinstance(vehicle, NonlinearVehicle):
        raise TypeError(f"vehicle: must be a NonlinearVehicle, got {type(vehicle).__name__}")
    v = check_speed(speed)
    duration = check_positive("duration", duration)
    lin = vehicle.vehicle
    dt = default_step(lin) if dt is None else check_positive("dt", dt)
    warmup = settling_time(lin) if warmup is None else float(warmup)
    if not (np.isfinite(warmup) and warmup >= 0):
        raise ValueError(f"warmup: must be >= 0, got {warmup!r}")
    R = int(n_realizations)
    if R < 1:
        raise ValueError(f"n_realizations: must be >= 1, got {n_realizations!r}")
    n_warm = round(warmup / dt)
    nt = n_warm + round(duration / dt) + 1
    rng = np.random.default_rng(rng)
    inputs = [wheel_inputs(road, lin.wheels, v, nt, dt, coherence=coherence, rng=rng)
              for _ in range(R)]
    xi = np.stack([w.heights for w in inputs])            # (R, nt, N)
    xid = np.stack([w.rates for w in inputs])
    base = _base_system(vehicle)
    load = xi @ base.Kf.T + xid @ base.Cf.T
    rows = np.array([att.r for att in vehicle.attachments])
    e = np.array([att.e for att in vehicle.attachments])
    res = newmark_newton(base.M, base.C, base.K, load, dt, rows,
                         [att.element for att in vehicle.attachments],
                         offsets=xi @ e.T, offset_rates=xid @ e.T)
    keep = slice(n_warm, nt)
    hist = _histories(vehicle, lin, res, keep, xi, xid, outputs)
    t = np.arange(nt - n_warm) * dt
    return NonlinearSimulation(t, hist, v, res.newton_iterations)


def _histories(vehicle, lin, res, keep, xi, xid, outputs) -> dict:
    o = lin.outputs
    idx = o.index(outputs)
    u, vel, acc = res.u[:, keep], res.v[:, keep], res.a[:, keep]
    x, xd = xi[:, keep], xid[:, keep]
    Y = u @ o.Dq[idx].T + vel @ o.Dv[idx].T + acc @ o.Da[idx].T + x @ o.Ex[idx].T \
        + xd @ o.Ev[idx].T
    hist = {o.labels[i]: Y[..., c] for c, i in enumerate(idx)}
    for j, att in enumerate(vehicle.attachments):
        force = res.forces[:, keep, j]
        hist[f"{att.label}.force"] = force
        if att.label.startswith("tire.") and att.element.replaces == "kc":
            name = att.label.split(".")[1]
            w = lin.wheels[lin.wheel_names.index(name)]
            for suffix, scale in (("force", 1.0), ("rel_load", 1.0 / w.static_load)):
                if f"tire.{name}.{suffix}" in hist:
                    hist[f"tire.{name}.{suffix}"] = scale * force
    return hist
