"""Tire footprints: uniform vertical pressure on a circle or a rectangle, and their transforms.

A footprint carries a unit total force; its double Fourier transform
``F(kx, ky) = integral p(x, y) e^{-i (kx x + ky y)} dx dy`` is then 1 at ``k = 0``:
``2 J1(k a) / (k a)`` for a circle of radius ``a`` and ``sinc(kx L/2) sinc(ky W/2)``
(``sinc(s) = sin(s)/s``) for a rectangle of length ``L`` (along the travel direction x) and
width ``W``.
"""

from __future__ import annotations

import numpy as np
from scipy import special

from ..._validate import check_positive

__all__ = ["CircularFootprint", "RectangularFootprint", "as_footprint"]


class CircularFootprint:
    """Uniform pressure on a circle of ``radius`` [m].

    Parameters
    ----------
    radius : float
        Contact radius [m], > 0.

    Examples
    --------
    >>> fp = CircularFootprint(0.15)
    >>> round(fp.pressure(50e3) / 1e6, 4), float(fp.transform(1e-9, 0.0))
    (0.7074, 1.0)
    """

    def __init__(self, radius: float):
        self.radius = check_positive("radius", radius)

    def __repr__(self) -> str:
        return f"CircularFootprint(radius={self.radius:.4g})"

    @property
    def area(self) -> float:
        """Contact area [m²]."""
        return np.pi * self.radius ** 2

    @property
    def size(self) -> float:
        """Largest half-dimension [m] (the radius)."""
        return self.radius

    def pressure(self, force: float) -> float:
        """Contact pressure [Pa] under ``force`` [N].

        Parameters
        ----------
        force : float
            Wheel load [N].

        Returns
        -------
        float
            ``force / area`` [Pa].

        Examples
        --------
        >>> round(CircularFootprint(0.15).pressure(40e3))
        565884
        """
        return float(force) / self.area

    def transform(self, k, theta) -> np.ndarray:
        """``F`` at wavenumber magnitude ``k`` [rad/m] and direction ``theta`` [rad].

        The Fourier transform of the pressure distribution normalised to 1 at ``k = 0``:
        ``2 J1(k a) / (k a)``.

        Parameters
        ----------
        k : array_like
            Wavenumber magnitudes [rad/m].
        theta : array_like
            Directions [rad] (no effect: the circle is axisymmetric).

        Returns
        -------
        numpy.ndarray
            ``F`` [-], broadcast shape of ``k`` and ``theta``.

        Examples
        --------
        >>> CircularFootprint(0.15).transform([0.0, 10.0], 0.0).round(4).tolist()
        [1.0, 0.7439]
        """
        ka = np.asarray(k, dtype=float) * self.radius
        small = np.abs(ka) < 1e-6
        safe = np.where(small, 1.0, ka)
        out = np.where(small, 1.0 - ka ** 2 / 8.0, 2.0 * special.j1(safe) / safe)
        return out * np.ones_like(np.asarray(theta, dtype=float))

    @property
    def axisymmetric(self) -> bool:
        """True: the transform does not depend on the direction."""
        return True


class RectangularFootprint:
    """Uniform pressure on a ``length`` x ``width`` rectangle [m] (length along x).

    Parameters
    ----------
    length : float
        Contact length along the road [m], > 0.
    width : float
        Contact width [m], > 0.

    Examples
    --------
    >>> fp = RectangularFootprint(0.2, 0.3)
    >>> round(fp.pressure(30e3) / 1e6, 3), fp.size
    (0.5, 0.15)
    """

    def __init__(self, length: float, width: float):
        self.length = check_positive("length", length)
        self.width = check_positive("width", width)

    def __repr__(self) -> str:
        return f"RectangularFootprint(length={self.length:.4g}, width={self.width:.4g})"

    @property
    def area(self) -> float:
        """Contact area [m²]."""
        return self.length * self.width

    @property
    def size(self) -> float:
        """Largest half-dimension [m]."""
        return 0.5 * max(self.length, self.width)

    def pressure(self, force: float) -> float:
        """Contact pressure [Pa] under ``force`` [N].

        Parameters
        ----------
        force : float
            Wheel load [N].

        Returns
        -------
        float
            ``force / area`` [Pa].

        Examples
        --------
        >>> RectangularFootprint(0.2, 0.3).pressure(30e3)
        500000.0
        """
        return float(force) / self.area

    def transform(self, k, theta) -> np.ndarray:
        """``F`` at wavenumber magnitude ``k`` [rad/m] and direction ``theta`` [rad]:
        ``[sin(k_x L/2) / (k_x L/2)] [sin(k_y W/2) / (k_y W/2)]``, ``k_x = k cos(theta)``.

        Parameters
        ----------
        k : array_like
            Wavenumber magnitudes [rad/m].
        theta : array_like
            Directions [rad] from the x axis.

        Returns
        -------
        numpy.ndarray
            ``F`` [-], broadcast shape of ``k`` and ``theta``.

        Examples
        --------
        >>> import numpy as np
        >>> fp = RectangularFootprint(0.2, 0.3)
        >>> float(fp.transform(0.0, 0.0)), float(fp.transform(2 * np.pi / 0.2, 0.0)) < 1e-15
        (1.0, True)
        """
        k = np.asarray(k, dtype=float)
        theta = np.asarray(theta, dtype=float)
        return (np.sinc(k * np.cos(theta) * self.length / (2 * np.pi))
                * np.sinc(k * np.sin(theta) * self.width / (2 * np.pi)))

    @property
    def axisymmetric(self) -> bool:
        """False: the transform depends on the direction."""
        return False


def as_footprint(value):
    """A footprint from a footprint object or a radius [m]."""
    if isinstance(value, CircularFootprint | RectangularFootprint):
        return value
    if isinstance(value, int | float | np.floating) and not isinstance(value, bool):
        return CircularFootprint(float(value))
    raise TypeError(f"footprint: must be a radius [m], CircularFootprint or RectangularFootprint,"
                    f" got {value!r}")
