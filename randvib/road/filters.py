"""Profile filters used in road-profile analysis, each documented by the wavelengths it passes.

A profile sampled every ``dx`` [m] is a signal in distance; a filter's gain is a function of
the wavelength ``lambda`` [m] (spatial frequency ``n = 1 / lambda`` cycles/m). Profile analysts
use a moving average to remove short wavelengths (e.g. the tire-footprint smoothing of the
IRI) and Butterworth filters with the cut-off given as a wavelength: a *high-pass* removes the
long wavelengths (grade, hills) and passes the short ones; a *low-pass* does the opposite.

The gains below are exact for the digital filters applied (:func:`butterworth_gain`,
:func:`moving_average_gain`); the tests measure them on sinusoids.
"""

from __future__ import annotations

import numpy as np
from scipy import signal

from .._validate import check_finite_array, check_positive

__all__ = [
    "butterworth_gain",
    "high_pass",
    "low_pass",
    "moving_average",
    "moving_average_gain",
]

_KINDS = ("highpass", "lowpass")


def _window(dx: float, base_length: float) -> int:
    """Odd number of samples nearest to ``base_length / dx`` (a centred window)."""
    return max(1, 2 * round((base_length / dx - 1) / 2) + 1)


def moving_average(heights, dx: float, base_length: float) -> np.ndarray:
    """Centred moving average of a profile (removes wavelengths near and below the base).

    The window holds ``k``, the odd number of samples nearest ``base_length / dx``, so it is
    centred and adds no phase shift; its gain at wavelength ``lambda`` is
    :func:`moving_average_gain` (zero at ``lambda = k dx / m``). The first and last
    ``(k - 1) / 2`` samples average over the samples available (a shorter window).

    Parameters
    ----------
    heights : array_like, shape (nx,) or (tracks, nx)
        Profile elevations [m] (the last axis is distance).
    dx : float
        Sample spacing [m].
    base_length : float
        Averaging length [m].

    Returns
    -------
    ndarray
        Smoothed elevations [m], same shape.

    Examples
    --------
    >>> import numpy as np
    >>> moving_average(np.array([0.0, 0.0, 3.0, 0.0, 0.0]), 0.1, 0.3).tolist()
    [0.0, 1.0, 1.0, 1.0, 0.0]
    """
    y = check_finite_array("heights", heights)
    dx = check_positive("dx", dx)
    k = _window(dx, check_positive("base_length", base_length))
    if k == 1:
        return y.copy()
    kernel = np.ones(k)
    pad = [(0, 0)] * (y.ndim - 1) + [(k // 2, k // 2)]
    total = np.apply_along_axis(np.convolve, -1, np.pad(y, pad), kernel, mode="valid")
    count = np.convolve(np.pad(np.ones(y.shape[-1]), k // 2), kernel, mode="valid")
    return total / count


def moving_average_gain(wavelength, dx: float, base_length: float) -> np.ndarray:
    """Gain of :func:`moving_average` at ``wavelength`` [m] (away from the ends).

    ``|H| = |sin(pi k dx / lambda) / (k sin(pi dx / lambda))|`` with ``k`` the window's odd
    sample count: 1 for long wavelengths, 0 at ``lambda = k dx / m`` (m = 1, 2, ...).

    Parameters
    ----------
    wavelength : array_like
        Wavelengths [m], > 0.
    dx : float
        Sample spacing [m].
    base_length : float
        Base length of the average [m] (the window has the odd sample count nearest to
        ``base_length / dx``).

    Returns
    -------
    numpy.ndarray
        Gain [-], shape of ``wavelength``.

    Examples
    --------
    A 0.3 m average (3 samples at 0.1 m) passes long waves and removes the 0.3 m wave:

    >>> g = moving_average_gain([1e4, 0.3], 0.1, 0.3)
    >>> round(float(g[0]), 6), round(float(g[1]), 12)
    (1.0, 0.0)
    """
    lam = check_finite_array("wavelength", wavelength)
    k = _window(check_positive("dx", dx), check_positive("base_length", base_length))
    t = np.pi * dx / lam
    return np.abs(np.sin(k * t) / (k * np.sin(t)))


def _design(dx: float, cutoff_wavelength: float, order: int, kind: str):
    dx = check_positive("dx", dx)
    lc = check_positive("cutoff_wavelength", cutoff_wavelength)
    if lc <= 2.0 * dx:
        raise ValueError(f"cutoff_wavelength: must exceed twice the spacing 2 dx = {2 * dx!r} m "
                         f"(the shortest wavelength sampled), got {lc!r}")
    if isinstance(order, bool) or not isinstance(order, int | np.integer) or order < 1:
        raise ValueError(f"order: must be a positive integer, got {order!r}")
    if kind not in _KINDS:
        raise ValueError(f"kind: must be one of {_KINDS}, got {kind!r}")
    return signal.butter(int(order), 2.0 * dx / lc, btype=kind, output="sos")


def _butterworth(heights, dx, cutoff_wavelength, order, zero_phase, kind) -> np.ndarray:
    y = check_finite_array("heights", heights)
    sos = _design(dx, cutoff_wavelength, order, kind)
    if zero_phase:
        return signal.sosfiltfilt(sos, y, axis=-1)
    return signal.sosfilt(sos, y, axis=-1)


def high_pass(heights, dx: float, cutoff_wavelength: float, *, order: int = 2,
              zero_phase: bool = True) -> np.ndarray:
    """Butterworth high-pass: removes wavelengths LONGER than ``cutoff_wavelength`` [m].

    A digital Butterworth filter of ``order`` designed by the bilinear transform with its
    -3 dB point at spatial frequency ``1 / cutoff_wavelength`` (``scipy.signal.butter``).
    With ``zero_phase`` (default) it runs forward and backward (``sosfiltfilt``): no phase
    shift, the gain squared (-6 dB at the cut-off), edges handled by odd extension.
    Wavelengths much shorter than the cut-off pass unchanged; the gain is
    :func:`butterworth_gain`.

    Parameters
    ----------
    heights : array_like, shape (nx,) or (tracks, nx)
        Elevations [m] sampled every ``dx`` [m].
    dx : float
        Sample spacing [m].
    cutoff_wavelength : float
        Cut-off wavelength [m] (> 2 dx).
    order : int
        Butterworth order (roll-off 20·order dB/decade, doubled when zero-phase).
    zero_phase : bool
        Forward–backward filtering (default) or a single causal pass.

    Returns
    -------
    numpy.ndarray
        The filtered elevations [m], shape of ``heights``.

    Examples
    --------
    A 100 m high-pass removes a grade and keeps a 2 m wave:

    >>> import numpy as np
    >>> x = np.arange(0.0, 1000.0, 0.1)
    >>> y = 0.02 * x / 1000 + 0.001 * np.sin(2 * np.pi * x / 2.0)
    >>> out = high_pass(y, 0.1, 100.0)
    >>> round(float(np.abs(out[2000:8000]).max()), 5)
    0.001
    """
    return _butterworth(heights, dx, cutoff_wavelength, order, zero_phase, "highpass")


def low_pass(heights, dx: float, cutoff_wavelength: float, *, order: int = 2,
             zero_phase: bool = True) -> np.ndarray:
    """Butterworth low-pass: removes wavelengths SHORTER than ``cutoff_wavelength`` [m].

    Same design and options as :func:`high_pass`; wavelengths much longer than the cut-off
    pass unchanged; the gain is :func:`butterworth_gain` with ``kind="lowpass"``.

    Parameters
    ----------
    heights : array_like, shape (nx,) or (tracks, nx)
        Elevations [m] sampled every ``dx`` [m].
    dx : float
        Sample spacing [m].
    cutoff_wavelength : float
        Cut-off wavelength [m] (> 2 dx).
    order : int
        Butterworth order.
    zero_phase : bool
        Forward–backward filtering (default) or a single causal pass.

    Returns
    -------
    numpy.ndarray
        The filtered elevations [m], shape of ``heights``.

    Examples
    --------
    >>> import numpy as np
    >>> x = np.arange(0.0, 200.0, 0.05)
    >>> y = np.sin(2 * np.pi * x / 20.0) + 0.1 * np.sin(2 * np.pi * x / 0.2)
    >>> out = low_pass(y, 0.05, 1.0)
    >>> bool(np.abs(out - np.sin(2 * np.pi * x / 20.0))[500:-500].max() < 0.01)
    True
    """
    return _butterworth(heights, dx, cutoff_wavelength, order, zero_phase, "lowpass")


def butterworth_gain(wavelength, dx: float, cutoff_wavelength: float, *, kind: str = "highpass",
                     order: int = 2, zero_phase: bool = True) -> np.ndarray:
    """Design gain of :func:`high_pass` / :func:`low_pass` at ``wavelength`` [m].

    The bilinear-transform Butterworth of order ``N`` has, with
    ``r = tan(pi dx / lambda) / tan(pi dx / lambda_c)``,
    ``|H|² = 1 / (1 + r^(-2N))`` (high-pass) or ``1 / (1 + r^(2N))`` (low-pass); the
    zero-phase (forward–backward) gain is ``|H|²``.

    Parameters
    ----------
    wavelength : array_like
        Wavelengths [m], >= 2 dx.
    dx : float
        Sample spacing [m].
    cutoff_wavelength : float
        Cut-off wavelength [m].
    kind : str
        ``"highpass"`` or ``"lowpass"``.
    order : int
        Butterworth order.
    zero_phase : bool
        The gain of forward–backward filtering (``|H|²``) or of one pass (``|H|``).

    Returns
    -------
    numpy.ndarray
        Gain [-], shape of ``wavelength``.

    Examples
    --------
    >>> float(butterworth_gain(100.0, 0.1, 100.0, zero_phase=False))   # -3 dB at the cut-off
    0.7071067811865476
    """
    _design(dx, cutoff_wavelength, order, kind)
    lam = check_finite_array("wavelength", wavelength)
    if np.any(lam < 2.0 * dx):
        raise ValueError(f"wavelength: must be >= 2 dx = {2 * dx!r} m, got min {lam.min()!r}")
    with np.errstate(divide="ignore"):
        r = np.tan(np.pi * dx / lam) / np.tan(np.pi * dx / cutoff_wavelength)
        r2n = r ** (2 * order) if kind == "lowpass" else r ** (-2 * order)
    mag2 = 1.0 / (1.0 + r2n)
    return mag2 if zero_phase else np.sqrt(mag2)
