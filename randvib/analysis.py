"""Frequency-domain analysis of a vehicle on a rough road: ``rv.analyze`` and its result.

Pipeline: road PSD + coherence + wheel layout -> excitation ``G_in(f)``; vehicle FRF
``H(f)``; response spectra ``G_y = H G_in H^H`` for every named output, including the
contact-force cross-spectra of Sun (2013) eq. 89–92 [sun2013] (mean contact force = static
load, eq. 80).
"""

from __future__ import annotations

import abc
from collections.abc import Sequence

import numpy as np

from ._budget import check_memory
from ._threads import limited
from ._validate import as_frequency_grid, check_speed
from .divergence import check_input_coverage, check_modes_on_grid, response_divergences
from .road.coherence import Coherence, FullyCorrelated
from .road.excitation import excitation
from .road.psd import RoadPSD
from .spectra import Divergence, Spectrum
from .vehicle.frf import FRF, check_grid_resolution, frf, modal_response_factor
from .vehicle.model import VehicleModel

__all__ = ["AnalysableModel", "Analysis", "analysis_bytes", "analyze", "default_f_max",
           "default_frequency_grid", "default_road_grid"]


def default_f_max(vehicle: VehicleModel) -> float:
    """The default top of a frequency grid [Hz]: the larger of 80 Hz (ISO 2631-1's
    weightings end there) and four times the vehicle's highest natural frequency (so that
    every resonance's tail is on the grid).

    Parameters
    ----------
    vehicle : VehicleModel
        The model (its undamped natural frequencies [Hz] are read).

    Returns
    -------
    float
        ``max(80, 4 max f_n)`` [Hz] (80 Hz for a model without modes).

    Examples
    --------
    >>> from randvib.vehicles import quarter_car
    >>> round(default_f_max(quarter_car()), 2)          # 4 x the 11.31 Hz wheel hop
    80.0
    """
    fn = vehicle.modes().frequency_hz
    return max(80.0, 4.0 * float(fn.max())) if fn.size else 80.0


def default_frequency_grid(vehicle: VehicleModel, *, f_min: float = 0.05,
                           f_max: float | None = None, points_per_band: int = 10,
                           min_points: int = 1000) -> np.ndarray:
    """A geometric grid [Hz] that resolves every mode of ``vehicle``.

    From ``f_min`` (0.05 Hz) to ``f_max`` (default: the larger of 80 Hz and 4x the highest
    natural frequency), with at least ``points_per_band`` points across the half-power band
    ``2 zeta f_n`` of the most lightly damped mode.

    Parameters
    ----------
    vehicle : VehicleModel
        The model (its modal damping ratios [1] set the step).
    f_min : float, default 0.05
        Lowest frequency [Hz].
    f_max : float, optional
        Highest frequency [Hz]; default :func:`default_f_max`.
    points_per_band : int, default 10
        Points across the half-power band of the least damped under-damped mode
        (``zeta`` floored at 1e-3; 0.5 if no mode is under-damped).
    min_points : int, default 1000
        The grid has at least this many points.

    Returns
    -------
    ndarray
        ``np.geomspace(f_min, f_max, num)`` [Hz] with ratio ``1 + 2 zeta_min /
        points_per_band`` or finer.

    Examples
    --------
    The quarter car's least damped mode (body bounce) has ``zeta = 0.0573``: the step ratio
    is ``1 + 2 zeta / 10`` when ``min_points`` does not force a finer grid:

    >>> from randvib.vehicles import quarter_car
    >>> car = quarter_car()
    >>> zeta = float(car.modes().damping_ratio.min())
    >>> f = default_frequency_grid(car, min_points=10)
    >>> float(f[0]), float(f[-1]), f.size                 # Hz, Hz, points
    (0.05, 80.0, 649)
    >>> bool(f[1] / f[0] <= 1 + 2 * zeta / 10), round(float(f[1] / f[0]), 4)
    (True, 1.0115)
    """
    modes = vehicle.modes()
    f_max = default_f_max(vehicle) if f_max is None else float(f_max)
    zetas = modes.damping_ratio[modes.damping_ratio < 1.0]
    zeta_min = float(max(zetas.min(), 1e-3)) if zetas.size else 0.5
    ratio = 1.0 + 2.0 * zeta_min / points_per_band  # geometric step
    num = int(np.ceil(np.log(f_max / f_min) / np.log(ratio))) + 1
    return np.geomspace(f_min, f_max, max(num, min_points))


def default_road_grid(vehicles: Sequence[VehicleModel], road: RoadPSD,
                      speed: float) -> np.ndarray:
    """:func:`analyze`'s default grid [Hz]: it resolves every mode of every one of
    ``vehicles`` and covers ``road``'s band at ``speed``.

    The grid is :func:`default_frequency_grid` from ``min(0.05, 0.95 n_min v)`` to the
    larger of every model's :func:`default_f_max` and ``min(1.05 n_max v, 1000)`` [Hz],
    with the finest step any of the models asks for. A study of several designs passes
    them all, so that one shared grid resolves the most lightly damped of them.

    Parameters
    ----------
    vehicles : sequence of VehicleModel
        One model, or the designs that will share the grid.
    road : RoadPSD
        Its band ``n_min``, ``n_max`` [cycles/m] (either may be ``None``).
    speed : float
        [m/s].

    Returns
    -------
    ndarray
        Geometric grid [Hz].

    Examples
    --------
    A softer damper halves the quarter car's body damping ratio: the shared grid is the
    soft design's, finer than the stiff one's.

    >>> import randvib as rv
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    >>> soft, firm = rv.vehicles.quarter_car(cs=3e3), rv.vehicles.quarter_car()
    >>> both = default_road_grid([firm, soft], road, 20.0)
    >>> both.size == default_road_grid([soft], road, 20.0).size > default_road_grid(
    ...     [firm], road, 20.0).size
    True
    >>> float(both[0]), float(both[-1])              # Hz: 0.95 n_min v, 1.05 n_max v
    (0.05, 80.0)
    """
    vehicles = list(vehicles)
    if not vehicles:
        raise ValueError("vehicles: give at least one model")
    v = check_speed(speed)
    top = max(default_f_max(vehicle) for vehicle in vehicles)
    if road.n_max is not None:          # cover the road's band at this speed (to 1 kHz)
        top = max(top, min(1.05 * road.n_max * v, 1000.0))
    bottom = 0.05 if road.n_min is None else min(0.05, 0.95 * road.n_min * v)
    grids = [default_frequency_grid(vehicle, f_min=bottom, f_max=top) for vehicle in vehicles]
    return max(grids, key=len)          # same ends: the most points is the finest step


class Analysis:
    """Result of :func:`analyze`: the vehicle's response spectra on one road at one speed.

    Attributes
    ----------
    vehicle, road, coherence, speed
        The inputs (speed in m/s).
    f : ndarray
        Frequencies [Hz].
    frf : FRF
        ``H`` (nf, p, N) from road heights to every named output.
    excitation : Spectrum
        Input spectral matrix of the road heights under the wheels [m²/Hz].
    spectrum : Spectrum
        One-sided response spectra of all named outputs (computed lazily per entry).

    Examples
    --------
    The RMS is the square root of the trapezoidal integral of the one-sided PSD over the
    grid:

    >>> import numpy as np
    >>> import randvib as rv
    >>> res = rv.analyze(rv.vehicles.quarter_car(),
    ...                  rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 20.0)
    >>> res
    Analysis('quarter car' on ISO8608('C') at 20.0 m/s, 1000 frequencies, 10 outputs)
    >>> G = res.psd("body.accel")                       # (m/s²)²/Hz
    >>> bool(np.isclose(np.sqrt(np.trapezoid(G, res.f)), res.rms("body.accel"), rtol=1e-12))
    True
    """

    def __init__(self, vehicle, road, coherence, speed, f, frf, excitation, spectrum,
                 outputs=None):
        self.vehicle = vehicle
        self.road = road
        self.coherence = coherence
        self.speed = speed
        self.f = f
        self._frf = frf
        self._outputs = outputs
        self.excitation = excitation
        self.spectrum = spectrum

    def __repr__(self) -> str:
        return (f"Analysis({self.vehicle.name!r} on {self.road!r} at {self.speed} m/s, "
                f"{self.f.size} frequencies, {len(self.spectrum)} outputs)")

    @property
    def frf(self) -> FRF:
        """``H`` (nf, p, N) from road heights to the outputs (computed on first access)."""
        if self._frf is None:
            self._frf = frf(self.vehicle, self.f, outputs=self._outputs)
        return self._frf

    def psd(self, output: str) -> np.ndarray:
        """One-sided PSD of ``output`` [unit²/Hz].

        Parameters
        ----------
        output : str
            An output name of :attr:`outputs` (e.g. ``"body.accel"``, unit m/s²).

        Returns
        -------
        ndarray (nf,)
            ``G(f)`` on :attr:`f` [unit²/Hz], one-sided (variance = integral over f >= 0).

        Examples
        --------
        >>> import randvib as rv
        >>> res = rv.analyze(rv.vehicles.quarter_car(), rv.road.ISO8608("C"), 20.0)
        >>> G = res.psd("tire.W.force")                        # N²/Hz
        >>> G.shape == res.f.shape, bool((G >= 0).all())
        (True, True)
        >>> bool((res.contact_force_spectrum().psd("tire.W.force") == G).all())
        True
        """
        return self.spectrum.psd(output)

    def rms(self, output: str) -> float:
        """RMS of ``output`` [unit] (trapezoidal integral over the grid).

        Parameters
        ----------
        output : str
            An output name of :attr:`outputs`.

        Returns
        -------
        float
            ``sqrt(integral G df)`` [unit of the output] (``inf`` where the variance is
            infinite in theory).

        Examples
        --------
        The ride index of the registry is this RMS (to rounding: the index sums the
        same trapezoid):

        >>> import randvib as rv
        >>> res = rv.analyze(rv.vehicles.quarter_car(),
        ...                  rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 20.0)
        >>> round(res.rms("body.accel"), 2)                    # m/s²
        2.95
        >>> index = rv.RideIndices.from_analysis(res).body_accel_rms
        >>> bool(abs(index - res.rms("body.accel")) < 1e-12)
        True
        """
        return self.spectrum.rms(output)

    @property
    def static_loads(self) -> dict[str, float]:
        """Static wheel loads P0 [N]: the mean contact forces (Sun 2013, eq. 80 [sun2013])."""
        return self.vehicle.static_loads

    def contact_force_spectrum(self) -> Spectrum:
        """Spectral matrix of the dynamic contact forces of all wheels [N²/Hz] (eq. 89–92).

        Returns
        -------
        Spectrum
            The outputs ``tire.<w>.force`` of every wheel, one-sided [N²/Hz], with their
            cross-spectra.

        Examples
        --------
        The dynamic load coefficient of a wheel is its contact-force RMS over its static
        load:

        >>> import randvib as rv
        >>> res = rv.analyze(rv.vehicles.quarter_car(),
        ...                  rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 20.0)
        >>> forces = res.contact_force_spectrum()
        >>> forces.labels, round(forces.rms("tire.W.force"))          # N
        (('tire.W.force',), 14097)
        >>> dlc = forces.rms("tire.W.force") / res.static_loads["W"]
        >>> bool(abs(dlc - rv.RideIndices.from_analysis(res).dlc["W"]) < 1e-12)
        True
        """
        return self.spectrum.select([f"tire.{w}.force" for w in self.vehicle.wheel_names])

    @property
    def outputs(self) -> tuple[str, ...]:
        """Names of the available outputs."""
        return self.spectrum.labels

    def infinite_moments(self, output: str, orders=(0, 1, 2, 4)) -> dict[float, str]:
        """Which of the spectral moments ``lambda_k`` of one output are infinite in theory,
        with the reason: the variance's divergences (an end where even ``lambda_0``
        diverges: the low end is worst at order 0) and those of the highest order asked (the
        high end is worst at the highest order) decide every order between.

        Parameters
        ----------
        output : str
            An output of the analysis.
        orders : sequence of float, default (0, 1, 2, 4)
            The orders asked about (spectral fatigue reads 0, 1, 2 and 4; narrow band 0, 2).

        Returns
        -------
        dict of float to str
            ``{order: reason}`` for the infinite ones (empty when all are finite).

        Examples
        --------
        On a road without ``n_min`` the body displacement's PSD grows as ``f^-2`` towards
        0 Hz (``lambda_0``, ``lambda_1`` infinite); without ``n_max`` the stroke's decays
        as ``f^-4`` (``lambda_4`` infinite):

        >>> import randvib as rv
        >>> res = rv.analyze(rv.vehicles.quarter_car(), rv.road.ISO8608("C"), 20.0)
        >>> sorted(res.infinite_moments("body.disp")), sorted(res.infinite_moments("stroke.W"))
        ([0, 1], [4])
        """
        known = [self.spectrum.divergences, self.moment_divergences(max(orders), [output])]
        out: dict[float, str] = {}
        for order in orders:
            for divergences in known:
                div = divergences.get(output)
                if div is not None and div.diverges(order):
                    out[order] = div.reason
                    break
        return out

    def moment_divergences(self, order: float, labels=None) -> dict[str, Divergence]:
        """The outputs whose spectral moment ``lambda_order = integral omega^order G df`` is
        infinite in theory (decided from the model and the road, never from the grid).

        The variance (``order=0``) is :attr:`spectrum`'s ``divergences``; spectral fatigue
        reads ``lambda_2`` (zero crossings) and ``lambda_4`` (peaks), which diverge earlier:
        a displacement whose PSD decays as ``f^-4`` has a finite variance and an infinite
        ``lambda_4``.

        Parameters
        ----------
        order : float
            The moment's order (>= 0).
        labels : sequence of str, optional
            The outputs asked about (default: all of :attr:`outputs`).

        Returns
        -------
        dict of str to Divergence
            ``{label: Divergence}`` with the reason; each entry's
            :meth:`~randvib.spectra.Divergence.diverges` answers lower orders at its end.

        Examples
        --------
        >>> import randvib as rv
        >>> res = rv.analyze(rv.vehicles.quarter_car(), rv.road.ISO8608("C"), 20.0)
        >>> "stroke.W" in res.spectrum.divergences, "stroke.W" in res.moment_divergences(4)
        (False, True)
        """
        labels = list(self.outputs if labels is None else labels)
        if order == 0:
            every = self.spectrum.divergences
        else:      # decided once per order for every output (one far-band evaluation)
            cache = self.__dict__.setdefault("_moment_divergences", {})
            if order not in cache:
                cache[order] = self._decide_moments(order)
            every = cache[order]
        return {k: d for k, d in every.items() if k in labels}

    def _decide_moments(self, order: float) -> dict[str, Divergence]:
        labels = list(self.outputs)
        if isinstance(self.vehicle, VehicleModel):
            return response_divergences(self.vehicle, self.road, self.coherence, self.speed,
                                        labels, order=order)
        if not isinstance(self.vehicle, AnalysableModel):
            raise TypeError(f"vehicle: {type(self.vehicle).__name__} cannot tell which "
                            "spectral moments are infinite")
        return self.vehicle.moment_divergences(self.road, self.coherence, self.speed, labels,
                                               order)


def analysis_bytes(vehicle: VehicleModel, nf: int, n_outputs: int | None = None) -> float:
    """Upper estimate of the memory [bytes] of one analysis with ride indices on ``nf``
    frequencies (the modal work arrays, the road factor, the response factor and its PSDs;
    measured 1.7–2x the traced peak of the library models).

    Parameters
    ----------
    vehicle : VehicleModel
        The model (its degrees of freedom, wheels, outputs and distinct tracks count).
    nf : int
        Number of frequencies.
    n_outputs : int, optional
        Number of outputs asked for (default: all of ``vehicle.outputs``).

    Returns
    -------
    float
        ``8 nf (2T (2n + 3N) + 2pT + 2NT + 4p + 16)`` [bytes] for n degrees of freedom, N
        wheels, T tracks and p outputs.

    Examples
    --------
    The quarter car (n = 2, N = T = 1) with one output: ``8 * 1000 * 38`` bytes:

    >>> from randvib.vehicles import quarter_car
    >>> analysis_bytes(quarter_car(), 1000, 1)
    304000.0
    >>> analysis_bytes(quarter_car(), 2000, 1) == 2 * analysis_bytes(quarter_car(), 1000, 1)
    True
    """
    n, N = vehicle.n_dof, len(vehicle.wheels)
    p = len(vehicle.outputs) if n_outputs is None else n_outputs
    T = len({round(w.y, 6) for w in vehicle.wheels})          # distinct tracks
    return 8.0 * nf * (2 * T * (2 * n + 3 * N) + 2 * p * T + 2 * N * T + 4 * p + 16)


def _check_analysis_memory(vehicle, nf, outputs) -> None:
    p = len(vehicle.outputs) if outputs is None else len(outputs)
    check_memory(analysis_bytes(vehicle, nf, p), "f",
                 f"an analysis of {nf} frequencies x {p} outputs")


class AnalysableModel(abc.ABC):
    """A model :func:`analyze` accepts besides a :class:`VehicleModel`: it runs its own
    pipeline (a closed loop, :class:`randvib.active.ClosedLoop`) or is statistically
    linearized (``is_nonlinear``: :class:`randvib.nonlinear.NonlinearVehicle`,
    :class:`randvib.active.SemiActive`), on top of one passive vehicle.

    Attributes
    ----------
    is_nonlinear : bool
        Whether :func:`analyze` needs ``linearize="statistical"`` for it (class attribute).

    Examples
    --------
    >>> import randvib as rv
    >>> loop = rv.active.skyhook(rv.vehicles.quarter_car(), 5000.0)
    >>> isinstance(loop, AnalysableModel), loop.is_nonlinear, loop.passive_vehicle.name
    (True, False, 'quarter car')
    """

    is_nonlinear: bool = False

    @property
    @abc.abstractmethod
    def passive_vehicle(self) -> VehicleModel:
        """The passive vehicle the model is built on (its statics and body modes are the
        model's).

        Returns
        -------
        VehicleModel
        """

    def moment_divergences(self, road: RoadPSD, coherence, speed: float, labels,
                           order: float) -> dict[str, Divergence]:
        """The outputs whose spectral moment ``lambda_order`` is infinite in theory (for
        :meth:`Analysis.moment_divergences`); models whose analyses carry a
        :class:`VehicleModel` (the linearized ones) never get here.

        Parameters
        ----------
        road : RoadPSD
        coherence : Coherence
        speed : float
            [m/s].
        labels : sequence of str
            Output names.
        order : float
            The moment's order (0: the variance).

        Returns
        -------
        dict of str to Divergence

        Raises
        ------
        TypeError
            Unless the model overrides it (:class:`randvib.active.ClosedLoop` does).

        Examples
        --------
        >>> import randvib as rv
        >>> loop = rv.active.skyhook(rv.vehicles.quarter_car(), 5000.0)
        >>> type(loop).moment_divergences is AnalysableModel.moment_divergences
        False
        """
        raise TypeError(f"vehicle: {type(self).__name__} cannot tell which spectral moments "
                        "are infinite")

    @abc.abstractmethod
    def analyze(self, road: RoadPSD, speed: float = 20.0, f=None, *,
                coherence: Coherence | None = None, outputs: Sequence[str] | None = None,
                check_grid: bool = True, **linearization) -> Analysis:
        """Response spectra on ``road`` at ``speed`` [m/s] (what :func:`analyze` returns for
        this model; ``linearization`` holds the options of a nonlinear model).

        Parameters
        ----------
        road : RoadPSD
        speed : float
            [m/s].
        f : array_like, optional
            [Hz].
        coherence, outputs, check_grid, **linearization
            As for :func:`analyze`.

        Returns
        -------
        Analysis

        Examples
        --------
        >>> import randvib as rv
        >>> loop = rv.active.skyhook(rv.vehicles.quarter_car(), 5000.0)
        >>> res = loop.analyze(rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 20.0)
        >>> res.vehicle is loop
        True
        """


@limited        # one BLAS limit for the whole analysis (its hot paths nest inside)
def analyze(vehicle: VehicleModel, road: RoadPSD, speed: float = 20.0, f=None, *,
            coherence: Coherence | None = None, outputs: Sequence[str] | None = None,
            check_grid: bool = True, linearize: str | None = None, **linearization) -> Analysis:
    """Response spectra of ``vehicle`` driven at ``speed`` over ``road``.

    Parameters
    ----------
    vehicle : VehicleModel or AnalysableModel
        A library or assembled model, an active suspension
        (:class:`randvib.active.ClosedLoop`) or a model with nonlinear elements
        (:class:`AnalysableModel` with ``is_nonlinear``).
    road : RoadPSD
        Road PSD ``Gd(n)`` (one-sided per cycle/m), e.g. ``rv.road.ISO8608("C")``.
    speed : float
        Speed [m/s] (> 0). 20 m/s = 72 km/h by default.
    f : array_like, optional
        Frequency grid [Hz]; default :func:`default_frequency_grid`, extended to cover the
        road's band limit ``n_max v`` when it has one (up to 1 kHz).
    coherence : Coherence, optional
        Coherence between left and right tracks (default :class:`FullyCorrelated`).
    outputs : sequence of str, optional
        Restrict to these outputs (default: all of ``vehicle.outputs``).
    check_grid : bool
        Warn (:class:`~randvib.warnings.GridResolutionWarning`) if the grid under-resolves a
        mode.
    linearize : {None, "statistical"}
        For a vehicle with nonlinear elements (:class:`randvib.nonlinear.NonlinearVehicle`,
        :class:`randvib.active.SemiActive`): ``"statistical"`` runs its statistical
        linearization (Gaussian-closure equivalent gains iterated to a fixed point) and
        returns its ``LinearizedAnalysis`` / ``SemiActiveAnalysis``; on a linear model it
        changes nothing (the linearization of a linear model is exact).
    **linearization
        ``tol``, ``max_iter``, ``relaxation`` for :func:`randvib.nonlinear.linearize`.

    Returns
    -------
    Analysis
        The response spectra (a ``LinearizedAnalysis`` or ``SemiActiveAnalysis`` for a
        nonlinear model).

    Examples
    --------
    >>> import randvib as rv
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)   # ISO 8608's fitting band
    >>> res = rv.analyze(rv.vehicles.quarter_car(), road, speed=20.0)
    >>> round(res.rms("body.accel"), 2)        # m/s², Xia et al.'s stiff truck suspension
    2.95
    >>> round(res.rms("tire.W.force"))         # N
    14097
    """
    if linearize not in (None, "statistical"):
        raise ValueError(f"linearize: must be None or 'statistical', got {linearize!r}")
    if linearization and linearize is None:
        raise TypeError(f"analyze: {sorted(linearization)} only apply with "
                        "linearize='statistical'")
    if isinstance(vehicle, AnalysableModel):
        # a closed loop or a model with nonlinear elements runs its own pipeline
        if vehicle.is_nonlinear and linearize is None:
            raise ValueError(f"vehicle: {vehicle!r} has nonlinear elements; pass "
                             "linearize='statistical' (or drop the elements)")
        return vehicle.analyze(road, speed, f, coherence=coherence, outputs=outputs,
                               check_grid=check_grid,
                               **(linearization if vehicle.is_nonlinear else {}))
    if not isinstance(vehicle, VehicleModel):
        raise TypeError(f"vehicle: must be a VehicleModel, got {type(vehicle).__name__}")
    if not isinstance(road, RoadPSD):
        raise TypeError(f"road: must be a road PSD model (RoadPSD), got {type(road).__name__}")
    v = check_speed(speed)
    default = f is None
    f = default_road_grid([vehicle], road, v) if f is None else as_frequency_grid(f)
    _check_analysis_memory(vehicle, f.size, outputs)
    check_input_coverage(road, f, v, default_grid=default)
    vehicle.check_stable(outputs)      # (its real modal form is the one analysed below)
    coherence = FullyCorrelated() if coherence is None else coherence
    S_in = excitation(road, f, v, vehicle.wheel_positions, coherence=coherence)
    Y = modal_response_factor(vehicle, f, S_in.factor, outputs)
    if check_grid:  # (after the modal form is cached on the model: the check reuses it)
        check_grid_resolution(vehicle, f)
        if not default and f.size > 1:     # (one frequency is no integration grid)
            check_modes_on_grid(vehicle, road, f, v)
    idx = vehicle.outputs.index(outputs)
    labels = [vehicle.outputs.labels[i] for i in idx]
    H = None
    if Y is not None:
        units = [vehicle.outputs.units[i] for i in idx]
        spectrum = Spectrum.from_factor(f, Y, labels, units, layout="prf", check=False)
    else:
        H = frf(vehicle, f, outputs=outputs)
        spectrum = Spectrum.from_frf(f, H.H, S_in, H.outputs, H.units)
    spectrum = spectrum.with_divergences(
        response_divergences(vehicle, road, coherence, v, labels))
    return Analysis(vehicle, road, coherence, v, f, H, S_in, spectrum, outputs)
