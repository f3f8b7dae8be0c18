"""Vehicle response to a periodic road (slab joints): line spectra at ``f_n = n v / d``.

The joint profile of :class:`~randvib.road.joints.Joints` is ``xi(s) = a_0/2 +
sum_n a_n cos(2 pi n s / d)``. Wheel ``j`` at ``x_j`` sees ``xi(v t + x_j)``, i.e. lines of
complex amplitude ``a_n e^{i w_n x_j / v}`` at ``w_n = 2 pi n v / d``; output ``y`` has the line
amplitudes ``Y_n = sum_j H_yj(w_n) a_n e^{i w_n x_j / v}`` and the mean square
``sum_n |Y_n|² / 2``. Being deterministic and independent of the random roughness, these
variances add to the random ones in :func:`randvib.ride.ride_indices` (``joints=``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ._validate import check_positive, check_speed
from .analysis import default_f_max
from .road.joints import Joints
from .vehicle.frf import frf
from .vehicle.model import VehicleModel
from .warnings import VarianceTruncationWarning
from .warnings import warn as emit_warning

__all__ = ["LineSpectrum", "periodic_response"]


@dataclass(frozen=True)
class LineSpectrum:
    """Line spectrum: frequencies ``f`` [Hz] and complex amplitudes ``amplitude[n, i]`` of
    output ``labels[i]`` (e^{+i w t} convention).

    Parameters
    ----------
    f : numpy.ndarray
        Line frequencies [Hz], shape (nl,).
    amplitude : numpy.ndarray
        Complex line amplitudes ``Y_n`` [unit], shape (nl, p): the response is
        ``sum_n Re(Y_n e^{i 2 pi f_n t})``.
    labels : tuple of str
        Output names, one per column.
    units : tuple of str
        Output units, one per column.

    Examples
    --------
    Two lines, 1 m at 2 Hz and 0.5i m at 4 Hz:

    >>> import numpy as np
    >>> lines = LineSpectrum(np.array([2.0, 4.0]), np.array([[1.0 + 0j], [0.5j]]), ("y",),
    ...                      ("m",))
    >>> lines.variance("y"), round(lines.rms("y"), 4)        # (1 + 0.25) / 2
    (0.625, 0.7906)
    """

    f: np.ndarray
    amplitude: np.ndarray
    labels: tuple[str, ...]
    units: tuple[str, ...]

    def _i(self, label: str) -> int:
        try:
            return self.labels.index(label)
        except ValueError:
            raise KeyError(f"label: unknown output {label!r}") from None

    def variance(self, label: str) -> float:
        """Mean square of the periodic response ``sum |Y_n|²/2`` [unit²].

        Parameters
        ----------
        label : str
            Output name.

        Returns
        -------
        float
            Mean square [unit²].

        Examples
        --------
        >>> import numpy as np
        >>> LineSpectrum(np.array([1.0]), np.array([[2.0 + 0j]]), ("y",), ("m",)).variance("y")
        2.0
        """
        return float(np.sum(np.abs(self.amplitude[:, self._i(label)]) ** 2) / 2)

    def rms(self, label: str) -> float:
        """RMS of the periodic response [unit].

        Parameters
        ----------
        label : str
            Output name.

        Returns
        -------
        float
            ``sqrt(variance(label))`` [unit].

        Examples
        --------
        >>> import numpy as np
        >>> LineSpectrum(np.array([1.0]), np.array([[2.0 + 0j]]), ("y",), ("m",)).rms("y")
        1.4142135623730951
        """
        return float(np.sqrt(self.variance(label)))

    def weighted_variance(self, label: str, weights) -> float:
        """``sum |W(f_n)|² |Y_n|² / 2`` for a frequency weighting ``weights(f)``.

        Parameters
        ----------
        label : str
            Output name.
        weights : callable
            ``W(f)`` [-] at frequencies [Hz], complex or real (e.g.
            ``lambda f: rv.iso2631.weighting("Wk", f)``).

        Returns
        -------
        float
            Weighted mean square [unit²].

        Examples
        --------
        >>> import numpy as np
        >>> lines = LineSpectrum(np.array([2.0, 4.0]), np.array([[1.0 + 0j], [0.5j]]), ("y",),
        ...                      ("m",))
        >>> lines.weighted_variance("y", lambda f: 2.0 * np.ones_like(f))   # 4 x 0.625
        2.5
        """
        w = np.abs(weights(self.f)) ** 2
        return float(np.sum(w * np.abs(self.amplitude[:, self._i(label)]) ** 2) / 2)

    def history(self, label: str, t) -> np.ndarray:
        """The periodic response ``sum Re(Y_n e^{i w_n t})`` at times ``t`` [s].

        Parameters
        ----------
        label : str
            Output name.
        t : array_like
            Times [s].

        Returns
        -------
        numpy.ndarray
            The response [unit] at ``t``, shape of ``t``.

        Examples
        --------
        >>> import numpy as np
        >>> lines = LineSpectrum(np.array([2.0, 4.0]), np.array([[1.0 + 0j], [0.5j]]), ("y",),
        ...                      ("m",))
        >>> np.round(lines.history("y", [0.0, 0.125]), 12)      # cos 0, then Re(i) + Re(-0.5i)
        array([1., 0.])
        """
        t = np.asarray(t, dtype=float)
        Y = self.amplitude[:, self._i(label)]
        return np.real(np.exp(2j * np.pi * np.outer(t, self.f)) @ Y)


def periodic_response(vehicle: VehicleModel, joints: Joints, speed: float, *,
                      f_max: float | None = None, outputs: Sequence[str] | None = None,
                      numeric: bool | None = None, warn: bool = True) -> LineSpectrum:
    """Line spectrum of the vehicle's outputs on a jointed road at ``speed`` [m/s].

    Lines ``f_n = n v / d`` for ``n = 1 ... floor(f_max d / v)``; ``f_max`` defaults to the
    larger of 80 Hz and four times the highest natural frequency. A
    :class:`~randvib.warnings.VarianceTruncationWarning` is raised for outputs whose top 10 %
    of lines still carry more than 1 % of the periodic variance (e.g. tire forces with tire
    damping on sharp-edged joints).

    Parameters
    ----------
    vehicle : VehicleModel
        The vehicle.
    joints : randvib.road.Joints
        The periodic joint profile (spacing ``d`` [m], width, depth, shape).
    speed : float
        Speed [m/s], > 0.
    f_max : float, optional
        Highest line [Hz] (default: as above).
    outputs : sequence of str, optional
        Output names (default: all of the vehicle's outputs).
    numeric : bool, optional
        Joint Fourier coefficients by quadrature instead of their closed forms.
    warn : bool
        Warn when the top lines still carry a meaningful share of the variance.

    Returns
    -------
    LineSpectrum
        Lines ``f_n`` [Hz] and complex amplitudes of each output [unit].

    Raises
    ------
    TypeError
        If ``joints`` is not a :class:`~randvib.road.Joints`.
    ValueError
        If ``f_max`` lies below the first line ``v / d``.

    Examples
    --------
    A quarter car at 20 m/s over cosine joints every 5 m (lines at 4, 8, 12, ... Hz):

    >>> import randvib as rv
    >>> joints = rv.road.Joints(d=5.0, width=0.3, depth=0.01, shape="cosine")
    >>> lines = periodic_response(rv.vehicles.quarter_car(), joints, 20.0,
    ...                           outputs=["body.accel"])
    >>> lines.f[:3].tolist(), round(lines.rms("body.accel"), 4)          # [Hz], [m/s²]
    ([4.0, 8.0, 12.0], 0.3413)
    """
    if not isinstance(joints, Joints):
        raise TypeError(f"joints: must be a randvib.road.Joints, got {joints!r}")
    v = check_speed(speed)
    if f_max is None:
        f_max = default_f_max(vehicle)
    f_max = check_positive("f_max", f_max)
    n = np.arange(1, int(np.floor(f_max * joints.d / v)) + 1)
    if n.size == 0:
        raise ValueError(f"f_max: {f_max} Hz is below the first line v/d = {v / joints.d:.4g} Hz")
    f = n * v / joints.d
    a = joints.coefficients(n, numeric=numeric)                      # (nl,)
    H = frf(vehicle, f, outputs=outputs)                             # (nl, p, N)
    x = np.array([w.x for w in vehicle.wheels])
    phase = np.exp(2j * np.pi * f[:, None] * x[None, :] / v)         # (nl, N)
    Y = np.einsum("lpj,lj->lp", H.H, phase) * a[:, None]
    lines = LineSpectrum(f, Y, H.outputs, H.units)
    if warn and n.size >= 10:
        top = int(np.ceil(0.9 * n.size))
        p = np.abs(Y) ** 2
        share = p[top:].sum(axis=0) / np.maximum(p.sum(axis=0), 1e-300)
        bad = [H.outputs[i] for i in np.flatnonzero(share > 0.01)]
        if bad:
            emit_warning(
                f"periodic_response: the top 10 % of lines below f_max = {f_max:.4g} Hz still "
                f"carry more than 1 % of the variance of {bad[:4]}{'...' if len(bad) > 4 else ''}"
                "; the joint spectrum decays too slowly for these outputs (raise f_max, or use "
                "a smoother joint shape)", VarianceTruncationWarning)
    return lines
