"""Vehicle simulation over a road profile (Newmark-beta) in the time domain.

The same :class:`~randvib.vehicle.model.VehicleModel` matrices and output maps as the frequency
path are used: ``M q'' + C q' + K q = Kf xi + Cf xi'`` is integrated with
:func:`~randvib.timedomain.newmark.newmark`, and every named output is
``y = Dq q + Dv q' + Da q'' + Ex xi + Ev xi'``. Wheel ``j`` at ``x_j`` on the track at ``y_j``
sees the height of its track at ``s = v t + x_j``.

Without a given profile the road inputs are synthesized *at the wheels*
(:func:`randvib.road.wheel_inputs`): exact wheelbase delays and slopes ``xi' = v d xi/ds``,
no interpolation. A given profile is sampled by :func:`randvib.road.profile_inputs`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from .._budget import check_memory
from .._validate import check_positive, check_speed
from ..estimate import default_nperseg, welch_spectrum
from ..road.coherence import Coherence
from ..road.profile import Profile
from ..road.psd import RoadPSD
from ..road.wheels import WheelInputs, profile_inputs, wheel_inputs
from ..spectra import Spectrum
from ..vehicle.model import VehicleModel
from ..warnings import GridResolutionWarning, warn
from .newmark import newmark

__all__ = ["Simulation", "simulate"]

_TWO_PI = 2.0 * np.pi


@dataclass
class Simulation:
    """Time histories of a vehicle's named outputs.

    Attributes
    ----------
    t : ndarray
        Times [s] (after the discarded warm-up).
    vehicle : VehicleModel
    speed : float
        [m/s].
    histories : dict
        Output name -> time history (dynamic parts, as in the frequency path). Each tire also
        has ``tire.<w>.load``: the total contact force ``P0 + P`` [N].
    road_inputs : ndarray (nt, N)
        Road heights under the wheels [m].
    n_band : tuple
        Spatial-frequency band of the road input [cycles/m].
    profile : Profile or None
        The track profiles (synthesized or given).
    meta : dict
        How it was run: ``dt`` [s], ``warmup`` [s] and the Newmark ``scheme``.

    Examples
    --------
    >>> import randvib as rv
    >>> sim = rv.timedomain.simulate(rv.vehicles.quarter_car(), rv.road.ISO8608("C"),
    ...                              speed=20.0, duration=20.0, dt=0.004, rng=1)
    >>> round(sim.dt, 6), round(float(sim.t[-1]), 6), sim.road_inputs.shape
    (0.004, 20.0, (5001, 1))
    """

    t: np.ndarray
    vehicle: VehicleModel
    speed: float
    histories: dict[str, np.ndarray]
    road_inputs: np.ndarray
    n_band: tuple[float, float]
    profile: Profile | None = None
    meta: dict = field(default_factory=dict)

    @property
    def dt(self) -> float:
        """Time step [s]."""
        return float(self.t[1] - self.t[0])

    def history(self, name: str) -> np.ndarray:
        """Time history of output ``name`` (its unit, see ``vehicle.outputs``).

        Parameters
        ----------
        name : str
            An output of the vehicle (``vehicle.outputs.labels``) or a total tire load
            ``"tire.<wheel>.load"`` [N].

        Returns
        -------
        ndarray (nt,)
            The history over :attr:`t`, in the output's unit.

        Raises
        ------
        KeyError
            If ``name`` was not simulated.

        Examples
        --------
        The total tire load is the static load ``(ms + mu) g`` plus the dynamic tire force:

        >>> import randvib as rv
        >>> car = rv.vehicles.quarter_car()
        >>> road = rv.road.ISO8608("E", n_min=0.011, n_max=2.83)
        >>> sim = rv.timedomain.simulate(car, road, speed=20.0, duration=60.0, dt=0.004, rng=1)
        >>> load = sim.history("tire.W.load") - sim.history("tire.W.force")
        >>> round(float(load.min()), 2), round(float(load.max()), 2)
        (49033.25, 49033.25)
        """
        try:
            return self.histories[name]
        except KeyError:
            raise KeyError(f"name: no history {name!r}; simulated: "
                           f"{sorted(self.histories)[:12]}...") from None

    def rms(self, name: str) -> float:
        """Root mean square ``sqrt(mean(y²))`` of output ``name`` [its unit].

        Parameters
        ----------
        name : str
            A simulated output (see :meth:`history`).

        Returns
        -------
        float
            The RMS over the record, in the output's unit.

        Examples
        --------
        A minute of road agrees with the frequency-domain RMS to a few per cent:

        >>> import randvib as rv
        >>> car = rv.vehicles.quarter_car()
        >>> road = rv.road.ISO8608("E", n_min=0.011, n_max=2.83)
        >>> sim = rv.timedomain.simulate(car, road, speed=20.0, duration=60.0, dt=0.004, rng=1)
        >>> exact = rv.analyze(car, road, speed=20.0).rms("body.accel")
        >>> round(sim.rms("body.accel") / exact, 2)
        1.04
        """
        y = self.history(name)
        return float(np.sqrt(np.mean(y ** 2)))

    def std(self, name: str) -> float:
        """Standard deviation of output ``name`` [its unit].

        Parameters
        ----------
        name : str
            A simulated output (see :meth:`history`).

        Returns
        -------
        float
            ``sqrt(mean((y - mean(y))²))`` over the record, in the output's unit.

        Examples
        --------
        The static load shifts the tire load's mean, not its spread:

        >>> import randvib as rv
        >>> car = rv.vehicles.quarter_car()
        >>> road = rv.road.ISO8608("E", n_min=0.011, n_max=2.83)
        >>> sim = rv.timedomain.simulate(car, road, speed=20.0, duration=60.0, dt=0.004, rng=1)
        >>> round(sim.std("tire.W.load") / sim.std("tire.W.force"), 9)
        1.0
        >>> mean = float(sim.history("tire.W.load").mean())          # rms² = std² + mean²
        >>> round(sim.rms("tire.W.load") ** 2 / (sim.std("tire.W.load") ** 2 + mean ** 2), 9)
        1.0
        """
        return float(np.std(self.history(name)))

    def liftoff_fraction(self, wheel: str) -> float:
        """Share of the time in which wheel ``wheel``'s total contact force is negative.

        Parameters
        ----------
        wheel : str
            A wheel name (``vehicle.wheel_names``).

        Returns
        -------
        float
            Fraction of the record (0 to 1) with ``P0 + P < 0`` (the linear model does not
            let the wheel leave the road; this is where it would).

        Examples
        --------
        Close to the Gaussian estimate ``Phi(-P0 / sigma_P)`` of the frequency domain:

        >>> import randvib as rv
        >>> car = rv.vehicles.quarter_car()
        >>> road = rv.road.ISO8608("E", n_min=0.011, n_max=2.83)
        >>> sim = rv.timedomain.simulate(car, road, speed=20.0, duration=60.0, dt=0.004, rng=1)
        >>> from scipy.stats import norm
        >>> sigma = rv.analyze(car, road, speed=20.0).rms("tire.W.force")
        >>> round(sim.liftoff_fraction("W"), 2), round(float(norm.cdf(-49033.25 / sigma)), 2)
        (0.21, 0.19)
        """
        return float(np.mean(self.history(f"tire.{wheel}.load") < 0))

    def welch(self, outputs: Sequence[str] | None = None, nperseg: int | None = None) -> Spectrum:
        """Welch estimate (Hann, 50 % overlap) of the outputs' spectral matrix [unit²/Hz].

        One-sided per Hz with randvib's ``E[A conj(B)]`` cross-spectra (the conjugate of
        ``scipy.signal.csd``).

        Parameters
        ----------
        outputs : sequence of str, optional
            Outputs to include (default every simulated output but the ``.load`` totals).
        nperseg : int, optional
            Samples per segment (default the largest power of two not above 1/64 of the
            record: choose more for a finer resolution ``1 / (nperseg dt)`` [Hz]).

        Returns
        -------
        Spectrum
            One-sided per Hz, frequencies from 0 to ``1 / (2 dt)`` [Hz].

        Examples
        --------
        The estimate's variance is the record's (Parseval, to the window's leakage):

        >>> import randvib as rv
        >>> car = rv.vehicles.quarter_car()
        >>> road = rv.road.ISO8608("E", n_min=0.011, n_max=2.83)
        >>> sim = rv.timedomain.simulate(car, road, speed=20.0, duration=60.0, dt=0.004, rng=1)
        >>> S = sim.welch(["body.accel"], nperseg=1024)
        >>> round(float(S.f[1]), 4), round(S.variance("body.accel") / sim.std("body.accel") ** 2, 2)
        (0.2441, 1.0)
        """
        names = list(outputs) if outputs is not None else [
            k for k in self.histories if not k.endswith(".load")]
        o = self.vehicle.outputs
        units = [o.units[o.labels.index(k)] for k in names]
        nperseg = nperseg or default_nperseg(self.t.size, fraction=64, minimum=64)
        return welch_spectrum(np.array([self.history(k) for k in names]), 1.0 / self.dt,
                              names, units, nperseg=nperseg)

    def plot(self, names: Sequence[str] = ("body.accel",), ax=None):
        """Plot time histories against time [s].

        Parameters
        ----------
        names : sequence of str
            Simulated outputs to draw (default ``("body.accel",)``), each in its unit.
        ax : matplotlib Axes, optional
            Where to draw (default a new figure).

        Returns
        -------
        list of matplotlib.lines.Line2D
            One line per name, labelled by the name.

        Examples
        --------
        >>> import matplotlib
        >>> matplotlib.use("Agg")
        >>> import randvib as rv
        >>> car = rv.vehicles.quarter_car()
        >>> road = rv.road.ISO8608("E", n_min=0.011, n_max=2.83)
        >>> sim = rv.timedomain.simulate(car, road, speed=20.0, duration=60.0, dt=0.004, rng=1)
        >>> lines = sim.plot(["body.accel", "wheel.W.accel"])
        >>> [line.get_label() for line in lines], len(lines[0].get_xdata()) == sim.t.size
        (['body.accel', 'wheel.W.accel'], True)
        >>> import matplotlib.pyplot as plt
        >>> plt.close("all")
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots()
        lines = []
        for name in names:
            lines += ax.plot(self.t, self.history(name), label=name, lw=0.8)
        ax.set_xlabel("t [s]")
        ax.legend()
        return lines


def settling_time(vehicle: VehicleModel) -> float:
    """Time [s] for the slowest-decaying mode of ``vehicle`` to decay by ``e^-7`` (capped at
    120 s): the default warm-up before a record, and the default rigid approach of a crossing
    (the start-up transient from rest has then died out)."""
    m = vehicle.modes()
    tau = 1.0 / np.maximum(m.damping_ratio * _TWO_PI * m.frequency_hz, 1e-9)
    return float(min(7.0 * tau.max(), 120.0))


def default_step(vehicle: VehicleModel) -> float:
    """``min(5 ms, 1/(25 f_max))`` [s], with ``f_max`` the highest mode of ``vehicle``."""
    f_top = float(vehicle.modes().frequency_hz.max())
    return float(min(0.005, 1.0 / (25.0 * f_top)))


def _check_step(vehicle: VehicleModel, dt: float) -> None:
    f_top = float(vehicle.modes().frequency_hz.max())
    steps = 1.0 / (f_top * dt)
    if steps < 10:
        warn(
            f"dt: {dt:.4g} s resolves the highest mode ({f_top:.3g} Hz) with {steps:.1f} steps "
            f"per period; use at least about 10 (dt <= {0.1 / f_top:.3g} s)",
            GridResolutionWarning)


def _check_profile_spacing(vehicle: VehicleModel, profile: Profile, v: float, dt: float):
    """Warn when the profile is too coarse for the shortest wavelength the run excites."""
    f_need = min(0.5 / dt, 3.0 * float(vehicle.modes().frequency_hz.max()))
    lam_min = v / f_need
    if profile.dx > lam_min / 2:
        warn(
            f"profile: spacing {profile.dx:.4g} m is coarser than half the shortest "
            f"wavelength the run needs ({lam_min:.4g} m at {f_need:.3g} Hz and {v} m/s)",
            GridResolutionWarning)


def simulation_bytes(vehicle: VehicleModel, nt: int, n_outputs: int | None = None) -> float:
    """Upper estimate of the memory [bytes] of a simulation of ``nt`` steps: road heights,
    slopes and loads per wheel, Newmark states and the output histories, plus the FFT
    synthesis (about twice the record, per wheel)."""
    n, N = vehicle.n_dof, len(vehicle.wheels)
    p = len(vehicle.outputs) if n_outputs is None else n_outputs
    return 8.0 * nt * (4 * N + 6 * n + 2 * p + 12) + 16.0 * 4 * nt * 3


def _check_simulation_memory(vehicle, nt, outputs) -> None:
    p = len(vehicle.outputs) if outputs is None else len(outputs)
    check_memory(simulation_bytes(vehicle, nt, p), "duration",
                 f"a simulation of {nt} time steps (warm-up + duration over dt) x {p} outputs")


def _road_inputs(vehicle, road, profile, v, nt, dt, coherence, rng, n_min,
                 n_max) -> WheelInputs:
    """The road under the wheels: sampled from ``profile`` if given, else synthesized."""
    if profile is not None:
        if not isinstance(profile, Profile):
            raise TypeError(f"profile: must be a randvib Profile, got {type(profile).__name__}")
        _check_profile_spacing(vehicle, profile, v, dt)
        return profile_inputs(profile, vehicle.wheels, v, nt, dt)
    if road is None:
        raise ValueError("road: give a road PSD model or a profile")
    shortest = 2.0 * v * dt                    # the shortest wavelength the steps represent
    longest = v * dt * nt                      # and the longest the run covers
    lo = n_min if n_min is not None else road.n_min
    hi = n_max if n_max is not None else road.n_max
    if lo is not None and 1.0 / lo <= shortest:
        raise ValueError(f"dt: {dt:.4g} s at {v:.4g} m/s represents wavelengths down to "
                         f"{shortest:.4g} m only, but the road's longest is {1 / lo:.4g} m "
                         "(n_min): use a smaller dt")
    if hi is not None and 1.0 / hi >= longest:
        raise ValueError(f"duration: the run covers {longest:.4g} m of road at {v:.4g} m/s, "
                         f"shorter than the road's shortest wavelength {1 / hi:.4g} m "
                         "(n_max): run longer or faster")
    return wheel_inputs(road, vehicle.wheels, v, nt, dt, coherence=coherence, rng=rng,
                        n_min=n_min, n_max=n_max)


def _histories(vehicle, res, keep, xi, xidot, outputs) -> dict[str, np.ndarray]:
    """Named outputs ``y = Dq q + Dv q' + Da q'' + Ex xi + Ev xi'`` over the steps ``keep``,
    and the total tire loads."""
    o = vehicle.outputs
    idx = o.index(outputs)
    u, v, a, xi, xidot = res.u[keep], res.v[keep], res.a[keep], xi[keep], xidot[keep]
    Y = u @ o.Dq[idx].T + v @ o.Dv[idx].T + a @ o.Da[idx].T + xi @ o.Ex[idx].T \
        + xidot @ o.Ev[idx].T
    hist = {o.labels[i]: Y[:, c] for c, i in enumerate(idx)}
    for w in vehicle.wheels:
        key = f"tire.{w.name}.force"
        if key in hist:
            hist[f"tire.{w.name}.load"] = w.static_load + hist[key]
    return hist


def simulate(vehicle: VehicleModel, road: RoadPSD | None = None, speed: float = 20.0,
             duration: float = 60.0, dt: float | None = None, rng=None, *,
             coherence: Coherence | None = None, profile: Profile | None = None,
             warmup: float | None = None, outputs: Sequence[str] | None = None,
             n_min: float | None = None, n_max: float | None = None,
             scheme: str = "average") -> Simulation:
    """Drive ``vehicle`` at ``speed`` over a random road (or a given profile) in the time domain.

    Parameters
    ----------
    vehicle : VehicleModel
    road : RoadPSD, optional
        Road PSD to synthesize from (required unless ``profile`` is given).
    speed : float
        [m/s], > 0.
    duration : float
        Length of the returned record [s], > 0 (after ``warmup``).
    dt : float, optional
        Time step [s]; default ``min(5 ms, 1/(25 f_max))`` with ``f_max`` the highest mode.
        A step with fewer than about 10 steps per period of the highest mode warns.
    rng : numpy.random.Generator or int, optional
        Random source for the synthesized road.
    coherence : Coherence, optional
        Coherence between tracks (default fully correlated).
    profile : Profile, optional
        A given profile (one track for all wheels, or one per track; wheels use the nearest
        track). Heights are linearly interpolated and slopes taken by central differences; a
        spacing coarser than half the shortest wavelength the run needs warns.
    warmup : float, optional
        Simulated time discarded before the record so that the start-up transient has died
        out [s]; default: seven time constants of the slowest-decaying mode (<= 120 s).
    outputs : sequence of str, optional
        Outputs to keep (default all).
    n_min, n_max : float, optional
        Synthesis band [cycles/m] (default the road's band limits, capped at the time grid's
        Nyquist ``1/(2 v dt)``).
    scheme : {"average", "linear"}
        Newmark scheme.

    Returns
    -------
    Simulation
        For a :class:`randvib.nonlinear.NonlinearVehicle`, the
        :class:`~randvib.nonlinear.NonlinearSimulation` of
        :func:`randvib.nonlinear.simulate_nonlinear` (Newmark with Newton iterations).

    Examples
    --------
    >>> import randvib as rv
    >>> sim = rv.timedomain.simulate(rv.vehicles.quarter_car(), rv.road.ISO8608("C"),
    ...                              speed=20.0, duration=20.0, dt=0.004, rng=1)
    >>> sim.t.size, sorted(sim.histories)[:2]
    (5001, ['body.accel', 'body.disp'])
    """
    if getattr(vehicle, "is_nonlinear", False):     # randvib.nonlinear.NonlinearVehicle
        if profile is not None or scheme != "average" or n_min is not None or n_max is not None:
            raise ValueError("simulate: a vehicle with nonlinear elements runs on a synthesized "
                             "road with the average-acceleration scheme (Newton iterations); "
                             "profile, scheme, n_min and n_max are not supported")
        stepper = getattr(vehicle, "simulate", None)   # (not a VehicleModel: duck-typed)
        if stepper is None:
            raise TypeError(f"vehicle: {type(vehicle).__name__} has no time-domain model in "
                            "randvib (semi-active clipping is linearized in the frequency "
                            "domain only); simulate a NonlinearVehicle or a VehicleModel")
        return stepper(road, speed, duration, dt, rng, coherence=coherence, warmup=warmup,
                       outputs=outputs)
    if not isinstance(vehicle, VehicleModel):
        raise TypeError(f"vehicle: must be a VehicleModel, got {type(vehicle).__name__}")
    v = check_speed(speed)
    vehicle.check_stable()     # (an unstable model's record grows without bound)
    duration = check_positive("duration", duration)
    dt = default_step(vehicle) if dt is None else check_positive("dt", dt)
    _check_step(vehicle, dt)
    warmup = settling_time(vehicle) if warmup is None else float(warmup)
    if warmup < 0 or not np.isfinite(warmup):
        raise ValueError(f"warmup: must be >= 0, got {warmup!r}")
    n_warm = round(warmup / dt)
    nt = n_warm + round(duration / dt) + 1
    if round(duration / dt) + 1 < 2:
        raise ValueError(f"duration: {duration:.4g} s is shorter than two time steps of "
                         f"{dt:.4g} s")
    _check_simulation_memory(vehicle, nt, outputs)
    inputs = _road_inputs(vehicle, road, profile, v, nt, dt, coherence,
                          np.random.default_rng(rng), n_min, n_max)
    xi, xidot = inputs.heights, inputs.rates
    load = xi @ vehicle.Kf.T + xidot @ vehicle.Cf.T
    res = newmark(vehicle.M, vehicle.C, vehicle.K, load, dt, scheme=scheme)
    keep = slice(n_warm, nt)
    hist = _histories(vehicle, res, keep, xi, xidot, outputs)
    t = inputs.t[keep] - inputs.t[n_warm]
    return Simulation(t, vehicle, v, hist, xi[keep], (inputs.n_band[0], inputs.n_band[1]),
                      inputs.profile, {"dt": dt, "warmup": warmup, "scheme": scheme})
