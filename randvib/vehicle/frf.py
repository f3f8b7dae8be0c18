"""Frequency-response matrices of vehicle models, batched over frequency (no Python loop).

``H_q(w) = [K - w² M + i w C]^-1 [Kf + i w Cf]`` (Sun 2013, eq. 69 [sun2013]) is solved for all
frequencies at once with a stacked LAPACK solve; output FRFs follow from the output maps.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .._threads import limited
from .._validate import as_frequency_grid, choice
from ..warnings import GridResolutionWarning, warn
from .realmodal import SINGULAR_ON_GRID, ResponseEvaluator

__all__ = ["FRF", "check_grid_resolution", "coordinate_frf", "frf", "half_power_points"]

_TWO_PI = 2.0 * np.pi


@dataclass(frozen=True)
class FRF:
    """Frequency response ``H`` (nf, p, N) from N road heights [m] to p named outputs.

    ``H[k, i, j]`` is the complex amplitude of output ``i`` (its unit per metre) for a unit
    harmonic road height ``xi_j = e^{i w t}`` under wheel ``j``.

    Made by :func:`frf`.

    Parameters
    ----------
    f : numpy.ndarray
        Frequencies [Hz], (nf,).
    H : numpy.ndarray
        Complex FRF (nf, p, N) [output unit per m of road height].
    outputs : tuple of str
        The p output labels.
    inputs : tuple of str
        The N wheel names.
    units : tuple of str
        The outputs' units (``H[:, i]`` is in ``units[i]`` per m).

    Examples
    --------
    At low frequency the body follows the road (``H -> 1`` m/m) and the tire force tends
    to the inertia of the whole car, ``-(m_s + m_u) w²`` N/m (with ``e^{+i w t}``):

    >>> import numpy as np
    >>> from randvib.vehicles import quarter_car
    >>> car = quarter_car(ms=4450.0, mu=550.0)
    >>> H = frf(car, [1e-3], ["body.disp", "tire.W.force"])
    >>> H.units, H.inputs
    (('m', 'N'), ('W',))
    >>> w = 2 * np.pi * 1e-3
    >>> bool(np.isclose(H("body.disp", "W")[0], 1.0, rtol=1e-6))
    True
    >>> bool(np.isclose(H("tire.W.force", "W")[0].real, -5000.0 * w**2, rtol=1e-6))
    True
    """

    f: np.ndarray
    H: np.ndarray
    outputs: tuple[str, ...]
    inputs: tuple[str, ...]
    units: tuple[str, ...]

    def __call__(self, output: str, wheel: str | None = None) -> np.ndarray:
        """``H`` of one output, shape (nf, N), or (nf,) for one wheel."""
        i = self.outputs.index(output) if output in self.outputs else None
        if i is None:
            raise KeyError(f"output: unknown {output!r}; available {list(self.outputs)[:10]}...")
        if wheel is None:
            return self.H[:, i, :]
        if wheel not in self.inputs:
            raise KeyError(f"wheel: unknown {wheel!r}; wheels are {list(self.inputs)}")
        return self.H[:, i, self.inputs.index(wheel)]

    def magnitude(self, output: str, wheel: str) -> np.ndarray:
        """``|H|`` of one output to one wheel.

        Parameters
        ----------
        output : str
            An output label of this FRF.
        wheel : str
            A wheel name (one of :attr:`inputs`).

        Returns
        -------
        numpy.ndarray
            ``|H|`` (nf,) [output unit per m of road height].

        Raises
        ------
        KeyError
            For an unknown output or wheel.

        Examples
        --------
        A static road height moves the body by as much (1 m/m):

        >>> from randvib.vehicles import quarter_car
        >>> H = frf(quarter_car(), [1e-4, 1.0], ["body.disp"])
        >>> H.magnitude("body.disp", "W").round(6).tolist()[0]
        1.0
        """
        return np.abs(self(output, wheel))


def coordinate_frf(vehicle, f, *, method: str = "auto") -> np.ndarray:
    """``H_q`` (nf, n, N): coordinate response per metre of road height at each wheel.

    ``method="reference"`` solves ``[K - w² M + i w C] H = Kf + i w Cf`` for all frequencies at
    once (stacked LAPACK); ``"modal"`` evaluates the real modal form
    (:mod:`randvib.vehicle.realmodal`: two matrix products over all frequencies, much faster
    for many frequencies); ``"auto"`` uses the modal form unless the eigenvectors are
    ill-conditioned.

    Parameters
    ----------
    vehicle : VehicleModel
        The linear model (``M``, ``C``, ``K``, ``Cf``, ``Kf``, SI units).
    f : array_like
        Frequencies [Hz], finite, >= 0, increasing.
    method : {"auto", "modal", "reference"}, default "auto"
        How it is evaluated (``"solve"`` is the deprecated name of ``"reference"``).

    Returns
    -------
    numpy.ndarray
        Complex ``H_q`` (nf, n, N) [m of each coordinate per m of road height; rad/m for
        rotations].

    Raises
    ------
    ValueError
        For a bad ``f`` or ``method``; with ``method="modal"`` when the modal form is
        ill-conditioned; when the dynamic stiffness is singular on the grid (an undamped
        mode exactly at a grid frequency).

    Examples
    --------
    The quarter car's body and wheel against the closed-form solution of its two equations
    ``[[m_s s² + a, -a], [-a, m_u s² + a + b]] z = [0, b] xi`` (``a = c_s s + k_s``,
    ``b = c_t s + k_t``), by both methods:

    >>> import numpy as np
    >>> from randvib.vehicles import quarter_car
    >>> ms, mu, ks, cs, kt, ct = 4450.0, 550.0, 1e6, 15000.0, 1.75e6, 2000.0
    >>> car = quarter_car(ms=ms, mu=mu, ks=ks, cs=cs, kt=kt, ct=ct)
    >>> f = np.array([0.5, 2.0, 10.0])
    >>> s = 2j * np.pi * f
    >>> a, b = cs * s + ks, ct * s + kt                   # suspension and tire
    >>> det = (ms * s**2 + a) * (mu * s**2 + a + b) - a**2
    >>> Hq = coordinate_frf(car, f)[:, :, 0]              # (nf, [body, wheel])
    >>> exact = np.stack([a * b, (ms * s**2 + a) * b], axis=1) / det[:, None]
    >>> bool(np.allclose(Hq, exact, rtol=1e-10))
    True
    >>> bool(np.allclose(coordinate_frf(car, f, method="reference")[:, :, 0], exact,
    ...                  rtol=1e-10))
    True
    """
    f = as_frequency_grid(f)
    method = _check_method(method)
    if method != "reference":
        H = _modal_frf(vehicle, vehicle.real_modal_form(coordinates=True), f, method)
        if H is not None:
            return H
    return _solve(vehicle, f)


def _check_method(method: str) -> str:
    return choice("method", method, ("auto", "modal", "reference"),
                  renamed_from={"solve": "reference"})


def _modal_frf(vehicle, maps, f, method) -> np.ndarray | None:
    """``H`` (nf, p, N) from the real modal form: the response to a unit height at each wheel
    (the road factor ``L = I``)."""
    if maps is None:
        if method == "modal":
            raise ValueError("method: the modal form is ill-conditioned for this model")
        return None
    N, nf, p = len(vehicle.wheels), f.size, maps.G.shape[1]
    unit = np.broadcast_to(np.eye(N)[:, :, None], (N, N, nf))
    Y = np.empty((1, p, 2 * N * nf))
    with ResponseEvaluator(_TWO_PI * f, unit, vehicle.n_dof, p) as evaluate:
        evaluate(maps, out=Y)
    return np.ascontiguousarray(Y[0].view(complex).reshape(p, N, nf).transpose(2, 0, 1))


@limited
def _solve(vehicle, f) -> np.ndarray:
    w = _TWO_PI * f
    A = (vehicle.K[None] - (w ** 2)[:, None, None] * vehicle.M[None]
         + 1j * w[:, None, None] * vehicle.C[None])
    Q = vehicle.Kf[None] + 1j * w[:, None, None] * vehicle.Cf[None]
    try:
        return np.linalg.solve(A, Q)
    except np.linalg.LinAlgError:
        raise ValueError(SINGULAR_ON_GRID) from None


def frf(vehicle, f, outputs: Sequence[str] | None = None, *, method: str = "auto") -> FRF:
    """FRF of named outputs (default all) of ``vehicle`` on the grid ``f`` [Hz].

    ``method`` as for :func:`coordinate_frf`: the modal form evaluates the outputs directly;
    after stacked solves the output maps are applied as three matrix products over all
    frequencies at once.

    Parameters
    ----------
    vehicle : VehicleModel
        The linear model.
    f : array_like
        Frequencies [Hz], finite, >= 0, increasing.
    outputs : sequence of str, optional
        Output labels of ``vehicle.outputs`` (default all of them).
    method : {"auto", "modal", "reference"}, default "auto"
        As for :func:`coordinate_frf`.

    Returns
    -------
    FRF
        ``H`` (nf, p, N) [each output's unit per m of road height at each wheel].

    Raises
    ------
    ValueError
        As for :func:`coordinate_frf`.
    KeyError
        For an unknown output label.

    Examples
    --------
    The quarter car's body acceleration is ``s²`` times its displacement, and both equal
    the closed form of :func:`coordinate_frf`'s example:

    >>> import numpy as np
    >>> from randvib.vehicles import quarter_car
    >>> ms, mu, ks, cs, kt, ct = 4450.0, 550.0, 1e6, 15000.0, 1.75e6, 2000.0
    >>> car = quarter_car(ms=ms, mu=mu, ks=ks, cs=cs, kt=kt, ct=ct)
    >>> f = np.array([0.5, 2.0, 10.0])
    >>> s = 2j * np.pi * f
    >>> a, b = cs * s + ks, ct * s + kt                   # suspension and tire
    >>> det = (ms * s**2 + a) * (mu * s**2 + a + b) - a**2
    >>> H = frf(car, f, ["body.disp", "body.accel"])
    >>> H.units
    ('m', 'm/s^2')
    >>> bool(np.allclose(H("body.disp", "W"), a * b / det, rtol=1e-10))
    True
    >>> bool(np.allclose(H("body.accel", "W"), s**2 * a * b / det, rtol=1e-10))
    True
    """
    f = as_frequency_grid(f)
    method = _check_method(method)
    o = vehicle.outputs
    idx = o.index(outputs)
    labels = tuple(o.labels[i] for i in idx)
    units = tuple(o.units[i] for i in idx)
    if method != "reference":
        H = _modal_frf(vehicle, vehicle.real_modal_form(outputs), f, method)
        if H is not None:
            return FRF(f, H, labels, vehicle.wheel_names, units)
    w = _TWO_PI * f
    Hq = _solve(vehicle, f)
    Dq, Dv, Da, Ex, Ev = (m[idx] for m in (o.Dq, o.Dv, o.Da, o.Ex, o.Ev))
    nf, n, N = Hq.shape
    Hflat = np.ascontiguousarray(np.moveaxis(Hq, 1, 0)).reshape(n, nf * N)
    p = len(idx)
    Yq = (Dq @ Hflat).reshape(p, nf, N)
    Yv = (Dv @ Hflat).reshape(p, nf, N)
    Ya = (Da @ Hflat).reshape(p, nf, N)
    iw = (1j * w)[None, :, None]
    H = Yq + iw * Yv + iw ** 2 * Ya + Ex[:, None, :] + iw * Ev[:, None, :]
    return FRF(f, np.ascontiguousarray(np.moveaxis(H, 0, 1)), labels, vehicle.wheel_names,
               units)


def modal_response_factor(vehicle, f, input_factor, outputs=None) -> np.ndarray | None:
    """``Y = H_y L`` (p, T, nf) for an input factor ``L`` (N, T, nf) without forming H.

    Evaluated in the real modal form (two real-times-complex matrix products over all
    frequencies, :class:`~randvib.vehicle.realmodal.ResponseEvaluator`); None when that
    form is ill-conditioned (then use :func:`frf`)."""
    maps = vehicle.real_modal_form(outputs)
    if maps is None:
        return None
    f = np.asarray(f, dtype=float)
    _, T, nf = input_factor.shape
    p = maps.G.shape[1]
    Y = np.empty((1, p, 2 * T * nf))
    with ResponseEvaluator(_TWO_PI * f, input_factor, vehicle.n_dof, p) as evaluate:
        evaluate(maps, out=Y)
    return Y[0].view(complex).reshape(p, T, nf)


def half_power_points(fn, zeta, f) -> np.ndarray:
    """Number of grid points ``f`` inside each half-power band ``fn (1 +- zeta)``.

    ``fn`` [Hz] and ``zeta`` are arrays of one shape (modes, or designs x modes); the count is
    -1 where the mode is not under-damped (``zeta >= 1``) or lies outside the grid.
    """
    fn, zeta = np.asarray(fn, dtype=float), np.asarray(zeta, dtype=float)
    f = np.asarray(f, dtype=float)
    with np.errstate(invalid="ignore"):   # (0 Hz x inf: a free pair, not counted below)
        lo, hi = fn * (1.0 - zeta), fn * (1.0 + zeta)
    count = np.searchsorted(f, hi, side="right") - np.searchsorted(f, lo, side="left")
    # (an undamped mode has no band to resolve: its variances are infinite, which
    # randvib.divergence reports)
    relevant = (zeta < 1.0) & (np.abs(zeta) >= UNDAMPED) & (fn >= f[0]) & (fn <= f[-1])
    return np.where(relevant, count, -1)


#: Grid points a half-power band must hold for its resonance to count as resolved.
MIN_POINTS_PER_BAND = 5
#: Damping ratios below this are zero (the round-off of an undamped model).
UNDAMPED = 1e-10


def check_grid_resolution(vehicle, f, *, min_points: int = MIN_POINTS_PER_BAND) -> list[str]:
    """Warn for every mode inside the grid whose half-power band holds < ``min_points``.

    The half-power band of a mode with frequency ``f_n`` and damping ratio ``zeta`` is
    ``f_n (1 +- zeta)``. Returns the warning messages (also emitted as
    :class:`~randvib.warnings.GridResolutionWarning`). An undamped mode inside the grid is
    always reported: no grid resolves it.

    Parameters
    ----------
    vehicle : VehicleModel
        The linear model.
    f : array_like
        The frequency grid [Hz], increasing.
    min_points : int, default 5
        Grid points a half-power band must hold [count].

    Returns
    -------
    list of str
        One message per under-resolved mode (empty when the grid resolves them all).

    Examples
    --------
    The quarter car's body mode (1.89 Hz, ``zeta`` = 0.057) has a half-power band of
    ``2 zeta f_n`` = 0.22 Hz, which a 0.5 Hz step misses; a geometric grid of 2000 points
    from 0.1 to 30 Hz resolves both modes:

    >>> import warnings
    >>> import numpy as np
    >>> from randvib.vehicles import quarter_car
    >>> car = quarter_car()
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore")
    ...     coarse = check_grid_resolution(car, np.linspace(0.5, 20.0, 40))
    >>> len(coarse), coarse[0][:42]
    (1, 'f: the grid has 1 point(s) across the half')
    >>> check_grid_resolution(car, np.geomspace(0.1, 30.0, 2000))
    []
    """
    f = np.asarray(f, dtype=float)
    # the real modal form's block parameters screen the grid cheaply; the named per-mode
    # messages need the eigen-analysis only when some mode is under-resolved
    fn, zeta = vehicle.modal_parameters()
    screen = half_power_points(fn, zeta, f)
    undamped = (np.abs(zeta) < UNDAMPED) & (fn >= f[0]) & (fn <= f[-1])
    if not np.any((screen >= 0) & (screen < min_points)) and not undamped.any():
        return []
    modes = vehicle.modes()
    counts = half_power_points(modes.frequency_hz, modes.damping_ratio, f)
    messages = []
    for fn, zeta, dom, count in zip(modes.frequency_hz, modes.damping_ratio, modes.dominant,
                                    counts, strict=True):
        if abs(zeta) < UNDAMPED and f[0] <= fn <= f[-1]:
            msg = (f"f: the {fn:.4g} Hz mode ({dom}) is undamped (zeta = 0): no grid resolves "
                   "its resonance, and the variances it excites are infinite; add damping")
            warn(msg, GridResolutionWarning)
            messages.append(msg)
        elif 0 <= count < min_points:
            lo, hi = fn * (1.0 - zeta), fn * (1.0 + zeta)
            msg = (f"f: the grid has {count} point(s) across the half-power band "
                   f"{lo:.4g}–{hi:.4g} Hz of the {fn:.4g} Hz mode ({dom}, zeta={zeta:.3g}); "
                   f"use at least {min_points} (e.g. a finer or geometric grid)")
            warn(msg, GridResolutionWarning)
            messages.append(msg)
    return messages
