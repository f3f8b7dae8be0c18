"""Pavement response to moving stochastic wheel loads in the follow-up (moving) frame.

A load ``P(t) = P0 + P_dyn(t)`` moving at speed ``v`` is fixed in the follow-up coordinate
``xi = x - v t`` (Sun 2013, eq. 110 [sun2013]), where the response is stationary (eq. 111–115). Its
frequency response (eq. 119) in Fourier form, for a model with dynamic stiffness
``D(kappa, Omega)``, is

    H(xi, w) = (1/2 pi) integral e^{i kappa xi} q(kappa) / D(kappa, w - kappa v) d kappa,

(2-D for a plate, with ``e^{i (kx xi + ky y)}`` and ``1/(2 pi)²``), since a material point sees
the moving harmonic load at the Doppler-shifted frequency ``w - kappa v``. It is evaluated as
a trapezoidal sum on a uniform wavenumber grid, directly at the requested points (a matrix
product over all frequencies at once); the grid is chosen from the model's length scale and
checked by repeating the sum on a grid twice as fine (a :class:`GridResolutionWarning` when
they disagree).

With several wheels at offsets ``x_j`` (and ``y_j``), ``H_j(xi) = H(xi - x_j)`` and

* mean (eq. 112): ``E[u(xi)] = sum_j P0_j H_j(xi, 0)``;
* PSD (eq. 120): ``G_u(xi, f) = sum_jk H_j G_P,jk conj(H_k)``;
* variance (eq. 122): ``integral G_u df``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import special

from .._budget import check_memory
from .._validate import as_frequency_grid, check_finite_array, check_speed
from ..spectra import Spectrum
from ..warnings import GridResolutionWarning, PhysicsWarning, warn
from .layered import LayeredPavement
from .layered import follow_up as _layered
from .models import BeamOnFoundation, PlateOnFoundation

__all__ = ["MovingResponse", "follow_up_frf", "loading_wheels", "moving_response", "track_wheels",
           "wavenumber_grid"]

_TWO_PI = 2.0 * np.pi


def wavenumber_grid(model, n: int | None = None, kappa_max: float | None = None,
                    x_extent: float = 0.0) -> np.ndarray:
    """A symmetric uniform wavenumber grid [rad/m] for ``model``.

    Default ``kappa_max = 40 / L`` with ``L`` the model's length scale (1/beta for the beam,
    the radius of relative stiffness for the plate), and ``n`` points (4096 for the beam, 512
    per axis for the plate) — the implied spatial period ``2 pi / d kappa`` is also made at
    least twice the extent of the requested points plus 30 L (the response must have decayed
    within half a period; :func:`follow_up_frf` checks it).

    Parameters
    ----------
    model : BeamOnFoundation or PlateOnFoundation
        The pavement.
    n : int, optional
        Number of points (per axis for the plate).
    kappa_max : float, optional
        Half-width of the grid [rad/m].
    x_extent : float
        Extent of the observation points [m] (lengthens the implied period).

    Returns
    -------
    numpy.ndarray
        Wavenumbers [rad/m], symmetric about 0 (no point at 0).

    Examples
    --------
    >>> import numpy as np
    >>> beam = BeamOnFoundation(EI=2e7, m=500.0, k=5e7, c=1e5)
    >>> k = wavenumber_grid(beam)
    >>> k.size, bool(np.allclose(k, -k[::-1])), round(float(k.max()) * beam.length_scale(), 3)
    (4096, True, 39.99)
    """
    kmax, n = _wavenumber_count(model, n, kappa_max, x_extent)
    return (np.arange(n) - n / 2 + 0.5) * (2 * kmax / n)


def _wavenumber_count(model, n, kappa_max, x_extent) -> tuple[float, int]:
    """The half-width [rad/m] and point count of :func:`wavenumber_grid` (checked against
    the memory limit before anything is allocated)."""
    L = model.length_scale()
    if not (np.isfinite(L) and L > 0):
        raise ValueError(f"model: {model!r} has no finite length scale ({L!r} m)")
    kmax = 40.0 / L if kappa_max is None else float(kappa_max)
    n = (4096 if model.dims == 1 else 512) if n is None else int(n)
    dk_needed = _TWO_PI / (2.0 * x_extent + 30.0 * L)
    if 2 * kmax / n > dk_needed:
        need = np.ceil(2 * kmax / dk_needed)
        check_memory(16.0 * need * (1 if model.dims == 1 else need), "x",
                     f"a wavenumber grid of {need:.3g} points (the points span "
                     f"{2 * x_extent:.4g} m against the pavement's length scale {L:.4g} m)")
        n = int(need)
        n += n % 2
    return kmax, n


def _beam_frf(model, x, omega, v, quantity, kap):
    dk = kap[1] - kap[0]
    q = model.quantity_factor(quantity, kap)
    G = q[None, :] / model.dynamic_stiffness(kap[None, :], omega[:, None] - kap[None, :] * v)
    E = np.exp(1j * np.outer(kap, x))                                  # (nk, nx)
    H = (dk / _TWO_PI) * (G @ E)                                        # (nf, nx)
    if quantity in ("moment", "strain"):
        # q/D -> (q/EI) kappa^-4 ~ kappa^-2 beyond the grid: add the tail analytically,
        # (1/pi) int_K^inf cos(kappa x)/kappa² d kappa = cos(K x)/K - |x| (pi/2 - Si(K|x|))
        K = kap[-1] + dk / 2
        scale = float(model.quantity_factor(quantity, 1.0)) / model.EI
        ax = np.abs(x)
        si, _ = special.sici(K * ax)
        H = H + scale / np.pi * (np.cos(K * ax) / K - ax * (np.pi / 2 - si))[None, :]
    return H


def _plate_frf(model, x, y, omega, v, quantity, kx, ky):
    dkx, dky = kx[1] - kx[0], ky[1] - ky[0]
    out = np.empty((omega.size, x.size), complex)
    Ex = np.exp(1j * np.outer(kx, x))
    ey = np.exp(1j * ky * y)
    q = model.quantity_factor(quantity, kx[:, None], ky[None, :])     # (nkx, nky)
    # one (nkx, nky) slab per frequency: its 512² divisions dwarf the loop's overhead, and all
    # frequencies at once would hold nf x 4 MB
    for i, w in enumerate(omega):
        Om = w - kx * v
        G = q / model.dynamic_stiffness(kx[:, None], ky[None, :], Om[:, None])
        a = G @ ey                                                      # sum over ky
        out[i] = (a @ Ex) * dkx * dky / _TWO_PI ** 2
    return out


def follow_up_frf(model, x, f, speed: float, *, y: float = 0.0, quantity: str = "deflection",
                  n_kappa: int | None = None, kappa_max: float | None = None,
                  check: bool = True, layer=None) -> np.ndarray:
    """Follow-up-frame FRF ``H(xi, f)`` of a pavement to a unit load moving at ``speed``.

    Parameters
    ----------
    model : BeamOnFoundation, PlateOnFoundation or LayeredPavement
        (a :class:`~randvib.pavement.layered.LayeredPavement` is handled by
        :func:`randvib.pavement.layered.follow_up.follow_up_frf`: quantities
        ``"deflection"`` [m/N, downward +], ``"strain_x"``, ``"strain_y"`` at the bottom
        and ``"strain_z"`` at the top of ``layer`` [1/N, tension +]).
    x : array_like
        Positions ``xi`` [m] in the moving frame, relative to the load (ahead of it > 0).
    f : array_like
        Frequencies [Hz] of the load's fluctuation (0 = the moving constant load).
    speed : float
        [m/s], >= 0 (0 gives the fixed-load receptance).
    y : float
        Lateral offset [m] of the observation line (plate only).
    quantity : str
        ``"deflection"`` [m/N]; beam: ``"moment"`` [N m/N], ``"strain"`` [1/N] (needs the
        model's ``fibre``); plate: ``"moment_x"``, ``"moment_y"``, ``"strain_x"``,
        ``"strain_y"`` (bottom fibre, needs ``h``).
    n_kappa, kappa_max : optional
        Override the wavenumber grid (points per axis, half-width [rad/m]).
    check : bool
        Repeat on a grid with half the wavenumber step and warn when the results differ by
        more than 0.1 % of their maximum.

    Returns
    -------
    ndarray, shape (nf, nx), complex

    Examples
    --------
    The static limit is Hetényi's solution:

    >>> import numpy as np
    >>> beam = BeamOnFoundation(EI=2e7, m=500.0, k=5e7)
    >>> H = follow_up_frf(beam, [0.0, 1.0], [0.0], 0.0)
    >>> np.allclose(H[0].real, beam.static_deflection([0.0, 1.0]), rtol=1e-5)
    True
    """
    if isinstance(model, LayeredPavement):
        return _layered.follow_up_frf(model, x, f, speed, y=y, quantity=quantity,
                                      layer=layer, check=check)
    if not isinstance(model, BeamOnFoundation | PlateOnFoundation):
        raise TypeError(f"model: must be a BeamOnFoundation, PlateOnFoundation or "
                        f"LayeredPavement, got {model!r}")
    if layer is not None:
        raise ValueError(f"layer: only a LayeredPavement has layers, got {layer!r}")
    x = check_finite_array("x", np.atleast_1d(x), ndim=1)
    f = as_frequency_grid(f)
    v = float(speed)
    if not np.isfinite(v) or v < 0:
        raise ValueError(f"speed: must be >= 0, got {speed!r}")
    _check_undamped(model, f, v)
    _near_critical(model, v)
    omega = _TWO_PI * f
    extent = float(np.abs(x).max())
    if model.dims == 2 and quantity != "deflection":
        _check_off_the_load(x, float(y), quantity,
                            float(wavenumber_grid(model, n_kappa, kappa_max, extent)[-1]))

    def run(refine: int):
        if model.dims == 1:
            kap = wavenumber_grid(model, n_kappa, kappa_max, extent)
            if refine > 1:
                kap = _refined(kap, refine)
            return _beam_frf(model, x, omega, v, quantity, kap)
        kx = wavenumber_grid(model, n_kappa, kappa_max, extent)
        ky = wavenumber_grid(model, n_kappa, kappa_max, abs(y))
        if refine > 1:
            kx, ky = _refined(kx, refine), _refined(ky, refine)
        return _plate_frf(model, x, float(y), omega, v, quantity, kx, ky)

    nk = _wavenumber_count(model, n_kappa, kappa_max, extent)[1] * (2 if check else 1)
    per_f = nk * (3 if model.dims == 1 else nk) + x.size
    check_memory(16.0 * (omega.size * per_f if model.dims == 1 else per_f + omega.size * x.size)
                 + 16.0 * nk * x.size, "f", f"a moving-frame FRF of {omega.size} frequencies x "
                 f"{nk} wavenumbers x {x.size} points")
    H = run(1)
    if check:
        H2 = run(2)
        err = np.abs(H2 - H).max()
        scale = np.abs(H2).max()
        if err > 1e-3 * scale:
            warn(
                f"follow_up_frf: the wavenumber grid does not resolve the response (halving "
                f"the step changes it by {err / scale:.2%} of its maximum); increase n_kappa "
                "or add damping", GridResolutionWarning)
        H = H2
    return H


def _check_off_the_load(x: np.ndarray, y: float, quantity: str, kappa_max: float) -> None:
    """Refuse a plate's moment or strain at points nearer a point load than ``4 /
    kappa_max``: infinite in theory at the load (it grows as ``ln(1/r)``), it would be a
    number set by the grid's range."""
    r = np.hypot(x, y)
    near = r < 4.0 / kappa_max
    if np.any(near):
        raise ValueError(
            f"x, y: {quantity} at {int(near.sum())} point(s) within {4.0 / kappa_max:.3g} m of "
            f"a point load (nearest {float(r.min()):.3g} m): on a Kirchhoff plate it is "
            "infinite under the load (it grows as ln(1/r)), and the wavenumber grid "
            f"(kappa_max = {kappa_max:.4g} rad/m) resolves it from 4/kappa_max on; evaluate "
            "farther from the wheels, raise kappa_max, or use a LayeredPavement (it spreads "
            "each wheel load over its contact area)")


def _refined(kap: np.ndarray, factor: int) -> np.ndarray:
    n = kap.size * factor
    kmax = (kap[-1] - kap[0] + (kap[1] - kap[0])) / 2
    return (np.arange(n) - n / 2 + 0.5) * (2 * kmax / n)


def _check_undamped(model, f, v: float) -> None:
    """An undamped model has poles on the real wavenumber axis (free waves) wherever the
    load fluctuates, and for the constant load from the critical speed on: its
    moving-frame integral is then not a number the wavenumber grid can give."""
    if not model.undamped:
        return
    if v >= model.critical_speed:
        raise ValueError(
            f"model: {model!r} is undamped and {v:.4g} m/s is at or above its critical speed "
            f"{model.critical_speed:.4g} m/s: the response to the moving load is unbounded "
            "(or needs a radiation condition); add damping (c or a loss factor)")
    if np.any(np.asarray(f) > 0):
        raise ValueError(
            f"model: {model!r} is undamped: its response to a fluctuating moving load has "
            "poles on the real wavenumber axis (free bending waves), which no wavenumber grid "
            "resolves; add damping (c or a loss factor) — f = 0 alone (the constant load "
            "below the critical speed) is fine")


def _near_critical(model, v: float) -> None:
    vcr = model.critical_speed
    damping, m, k = model.c, model.m, model.k
    zeta = damping / (2.0 * np.sqrt(k * m))
    if abs(v - vcr) < 0.05 * vcr and zeta < 0.1:
        warn(
            f"speed: {v:.4g} m/s is within 5 % of the critical speed {vcr:.4g} m/s with little "
            f"damping (foundation damping ratio {zeta:.3g}); the steady state hardly exists "
            "there and the response is very sensitive to damping", PhysicsWarning)


@dataclass
class MovingResponse:
    """Pavement response in the follow-up frame under a vehicle's wheels.

    ``x`` [m] (and ``y``) are the observation points relative to the vehicle's reference;
    ``mean`` (nx,) from the static loads (eq. 112), ``std`` (nx,) of the dynamic part
    (eq. 122), ``psd`` (nf, nx) one-sided per Hz (eq. 120) on ``f`` [Hz]; ``unit`` of the
    quantity (per newton times N, i.e. m for deflection).

    Parameters
    ----------
    x : numpy.ndarray
        Observation points along the road, relative to the vehicle [m].
    y : float
        Lateral position of the points [m] (plates).
    f : numpy.ndarray
        Frequencies [Hz].
    mean, std : numpy.ndarray
        Mean and standard deviation at each point [unit], shape (nx,).
    psd : numpy.ndarray
        One-sided PSD per Hz [unit²/Hz], shape (nf, nx).
    quantity, unit : str
        The quantity and its unit.
    zero_crossing_rate : numpy.ndarray
        Mean up-crossing rate of the dynamic part [1/s], shape (nx,).

    Examples
    --------
    See :func:`moving_response`.

    >>> import randvib as rv
    >>> beam = BeamOnFoundation(EI=2e7, m=500.0, k=5e7, c=1e5)
    >>> res = rv.analyze(rv.vehicles.quarter_car(), rv.road.ISO8608("C", n_min=0.011,
    ...                                                              n_max=2.83), 20.0)
    >>> mr = moving_response(beam, res, x=[0.0, 1.0])
    >>> mr.psd.shape == (mr.f.size, 2), mr.unit
    (True, 'm')
    """

    x: np.ndarray
    y: float
    f: np.ndarray
    mean: np.ndarray
    std: np.ndarray
    psd: np.ndarray
    quantity: str
    unit: str
    zero_crossing_rate: np.ndarray

    def expected_maximum(self, duration: float) -> np.ndarray:
        """Expected largest value over ``duration`` [s] (Davenport's peak factor
        ``sqrt(2 ln(nu T)) + 0.5772/sqrt(2 ln(nu T))`` with the zero-crossing rate nu;
        Davenport (1964) [davenport1964]).

        Parameters
        ----------
        duration : float
            Exposure time [s].

        Returns
        -------
        numpy.ndarray
            ``mean + peak factor x std`` at each point [unit of the quantity].

        Examples
        --------
        >>> import randvib as rv
        >>> beam = BeamOnFoundation(EI=2e7, m=500.0, k=5e7, c=1e5)
        >>> res = rv.analyze(rv.vehicles.quarter_car(), rv.road.ISO8608("C", n_min=0.011,
        ...                                                              n_max=2.83), 20.0)
        >>> mr = moving_response(beam, res, x=[0.0, 1.0])
        >>> np.round(mr.expected_maximum(60.0) * 1e3, 3).tolist()   # mm
        [0.91, 0.518]
        """
        nT = np.maximum(self.zero_crossing_rate * duration, np.e)
        a = np.sqrt(2.0 * np.log(nT))
        return self.mean + self.std * (a + 0.5772 / a)

    def spectrum(self) -> Spectrum:
        """The PSDs as a :class:`Spectrum` (auto-spectra only) labelled by position.

        Returns
        -------
        Spectrum
            One output per point, labelled ``"x=<position>"``.

        Examples
        --------
        >>> import randvib as rv
        >>> beam = BeamOnFoundation(EI=2e7, m=500.0, k=5e7, c=1e5)
        >>> res = rv.analyze(rv.vehicles.quarter_car(), rv.road.ISO8608("C", n_min=0.011,
        ...                                                              n_max=2.83), 20.0)
        >>> mr = moving_response(beam, res, x=[0.0, 1.0])
        >>> mr.spectrum().labels
        ('x=0', 'x=1')
        """
        labels = [f"x={xx:.4g}" for xx in self.x]
        data = np.zeros((self.f.size, self.x.size, self.x.size))
        idx = np.arange(self.x.size)
        data[:, idx, idx] = self.psd
        return Spectrum(self.f, data, labels, units=self.unit, check=False)


def loading_wheels(vehicle, model, y: float = 0.0,
                   wheels: Sequence[str] | None = None) -> list[str]:
    """The wheels of ``vehicle`` that load ``model``: ``wheels`` (checked), else on a beam
    the wheels on the side of ``y`` (:func:`track_wheels`), else all."""
    if wheels is not None:
        names = [str(w) for w in wheels]
        unknown = [w for w in names if w not in vehicle.wheel_names]
        if unknown or not names:
            raise ValueError(f"wheels: unknown {unknown}; the vehicle has "
                             f"{list(vehicle.wheel_names)}" if unknown else
                             "wheels: name at least one wheel")
        return names
    return track_wheels(vehicle, y) if model.dims == 1 else list(vehicle.wheel_names)


def track_wheels(vehicle, y: float = 0.0) -> list[str]:
    """The wheels of ``vehicle`` on the side of its centreline where the lateral position
    ``y`` [m] lies: the wheels that load a beam (a 1-D pavement model is one wheel path).

    The left side (``y > 0``) for ``y >= 0``, the right for ``y < 0``; one wheel per axle
    whatever the axles' track widths. Wheels on the centreline (within 1 mm: a quarter
    car, a single-track model) are on both sides.

    Parameters
    ----------
    vehicle : VehicleModel
    y : float, default 0.0
        Lateral position [m] (left +).

    Returns
    -------
    list of str
        Wheel names, in the vehicle's order.

    Examples
    --------
    >>> import randvib as rv
    >>> track_wheels(rv.vehicles.full_car()), track_wheels(rv.vehicles.full_car(), -0.5)
    (['FL', 'RL'], ['FR', 'RR'])
    >>> track_wheels(rv.vehicles.passenger_car())    # front and rear tracks differ
    ['FL', 'RL']
    >>> track_wheels(rv.vehicles.quarter_car())
    ['W']
    """
    side = 1.0 if float(y) >= 0 else -1.0
    return [w.name for w in vehicle.wheels if abs(w.y) <= 1e-3 or np.sign(w.y) == side]


def moving_response(model, source, x, *, speed: float | None = None, y: float = 0.0,
                    quantity: str = "deflection", static_loads=None, offsets=None,
                    f=None, n_kappa: int | None = None, check: bool = True,
                    layer=None, wheels: Sequence[str] | None = None) -> MovingResponse:
    """Mean, standard deviation and PSD of a pavement quantity under moving random wheel loads.

    Parameters
    ----------
    model : BeamOnFoundation, PlateOnFoundation or LayeredPavement
    source : Analysis or Spectrum
        A vehicle :class:`~randvib.analysis.Analysis` (its tire-force spectra, static loads,
        wheel positions and speed are used), or a contact-force :class:`Spectrum` [N²/Hz] of
        the wheels, in which case ``static_loads`` [N], ``offsets`` ((N,) x or (N, 2) x, y [m])
        and ``speed`` are required.
    x : array_like
        Observation points [m] in the follow-up frame (vehicle reference at 0, forward +).
    y : float
        Lateral position of the observation line [m] (left +): on a plate or a layered
        pavement, where the response is observed; a beam is the wheel path of the
        vehicle's side where ``y`` lies (:func:`track_wheels`).
    wheels : sequence of str, optional
        The wheels of an Analysis that load the pavement. Default: on a beam (one wheel
        path) the wheels on the side of ``y`` (:func:`track_wheels`: the left side at
        ``y = 0``), on a plate or a layered pavement all.
    quantity : str
        See :func:`follow_up_frf`.
    layer : int or str, optional
        LayeredPavement strains (tension +): the layer (bottom of it for
        ``strain_x``/``strain_y``, top of it for ``strain_z``).
    f : array_like, optional
        Frequencies [Hz] (default: the source's).

    Returns
    -------
    MovingResponse
        Mean (static loads), standard deviation and PSD at every point.

    Examples
    --------
    >>> import randvib as rv
    >>> beam = BeamOnFoundation(EI=2e7, m=500.0, k=5e7, c=1e5)
    >>> res = rv.analyze(rv.vehicles.quarter_car(), rv.road.ISO8608("C", n_min=0.011,
    ...                                                              n_max=2.83), 20.0)
    >>> mr = moving_response(beam, res, x=[0.0, 1.0])
    >>> np.round(mr.mean * 1e3, 4).tolist(), np.round(mr.std * 1e3, 4).tolist()   # mm
    ([0.4365, 0.2468], [0.1274, 0.0725])
    """
    x = check_finite_array("x", np.atleast_1d(x), ndim=1)
    if hasattr(source, "contact_force_spectrum"):       # an Analysis (of randvib.analyze)
        vehicle = source.vehicle
        names = loading_wheels(vehicle, model, y, wheels)
        spec = source.contact_force_spectrum()
        if len(names) < len(vehicle.wheels):
            spec = spec.select([f"tire.{w}.force" for w in names])
        by_name = {w.name: w for w in vehicle.wheels}
        P0 = np.array([vehicle.static_loads[w] for w in names])
        pos = np.array([(by_name[w].x, by_name[w].y) for w in names], dtype=float)
        v = source.speed if speed is None else check_speed(speed)
    elif isinstance(source, Spectrum):
        if static_loads is None or offsets is None or speed is None:
            raise ValueError("static_loads, offsets, speed: required with a force Spectrum")
        if wheels is not None:
            raise ValueError("wheels: selects the wheels of an Analysis; a force Spectrum's "
                             "forces all load the pavement (select them from the Spectrum)")
        spec = source
        P0 = check_finite_array("static_loads", np.atleast_1d(static_loads), ndim=1)
        pos = np.asarray(offsets, dtype=float)
        pos = np.column_stack([pos, np.zeros(pos.size)]) if pos.ndim == 1 else pos
        v = check_speed(speed)
        if P0.size != len(spec) or pos.shape != (len(spec), 2):
            raise ValueError(f"static_loads, offsets: need one entry per force in the spectrum "
                             f"({len(spec)}), got {P0.size} and {pos.shape}")
    else:
        raise TypeError(f"source: must be an Analysis or a force Spectrum, got {source!r}")
    f = spec.f if f is None else as_frequency_grid(f)
    if f is not spec.f:
        raise ValueError("f: must be the source's frequency grid (resample the source)")
    N = len(spec)
    # H_j(xi) = H(xi - x_j, y - y_j)
    if isinstance(model, LayeredPavement):        # all wheels at once (shared kernels)
        Hs, H0 = _layered.wheel_frfs(model, x, y, pos, f, v, quantity=quantity,
                                     layer=layer, check=check)
    else:
        if layer is not None:
            raise ValueError(f"layer: only a LayeredPavement has layers, got {layer!r}")
        Hs, H0 = [], []
        for j in range(N):
            xj, yj = pos[j]
            kw: dict[str, Any] = dict(quantity=quantity, n_kappa=n_kappa, check=check)
            if model.dims == 2:
                kw["y"] = y - yj
            Hs.append(follow_up_frf(model, x - xj, f, v, **kw))
            H0.append(follow_up_frf(model, x - xj, [0.0], v, **kw)[0])
        Hs, H0 = np.stack(Hs, axis=2), np.stack(H0, axis=1)          # (nf, nx, N), (nx, N)
    mean = np.real(H0 @ P0)                                           # (nx,)
    S = spec.data                                                     # (nf, N, N)
    psd = np.real(np.einsum("fxj,fjk,fxk->fx", Hs, S, np.conj(Hs)))
    psd = np.maximum(psd, 0.0)
    var = np.trapezoid(psd, f, axis=0)
    lam2 = np.trapezoid((_TWO_PI * f[:, None]) ** 2 * psd, f, axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):
        nu0 = np.where(var > 0, np.sqrt(lam2 / var) / _TWO_PI, 0.0)
    unit = model.units(quantity).split("/")[0]
    return MovingResponse(x, float(y), f, mean, np.sqrt(var), psd, quantity, unit, nu0)

