"""Pavement models defined by their wavenumber–frequency dynamic stiffness D(kappa, Omega).

Convention: deflection ``w`` positive downward (the direction of the wheel load), fields
``~ e^{i (kappa x + Omega t)}`` with ``Omega`` the frequency seen by the material (in the fixed
frame). A unit point load then gives ``W = 1 / D``. Quantities other than deflection are
``Q = q(kappa) W``: bending moment (sagging +) ``M = EI kappa² W`` and the strain at a fibre a
distance ``e`` below the neutral axis (tension +) ``eps = e kappa² W``.

Hysteretic (loss-factor) damping enters as ``EI (1 + i eta sign(Omega))``: the ``sign`` keeps
the response causal for the negative frequencies a moving observer sees.
"""

from __future__ import annotations

import numpy as np

from .._validate import check_nonnegative, check_positive, reject_unknown, renamed

__all__ = ["BeamOnFoundation", "PlateOnFoundation"]


class BeamOnFoundation:
    """Euler–Bernoulli beam on a Kelvin (spring + dashpot) foundation, optionally Pasternak.

    ``EI w'''' - G w'' + m w'' (time) + c w' (time) + k w = p``, per unit length.

    Parameters
    ----------
    EI : float
        Bending stiffness [N m²].
    m : float
        Mass per unit length [kg/m].
    k : float
        Foundation (Winkler) modulus [N/m²].
    c : float
        Foundation viscous damping [N s/m²].
    eta_beam, eta_foundation : float
        Hysteretic loss factors of the beam and the foundation (0 by default).
    shear : float
        Pasternak shear-layer stiffness ``G`` [N] (0: pure Winkler).
    fibre : float, optional
        Distance [m] from the neutral axis to the fibre where ``quantity="strain"`` is taken
        (e.g. the bottom of the asphalt layer).

    Examples
    --------
    >>> beam = BeamOnFoundation(EI=2e7, m=500.0, k=5e7, c=1e5)
    >>> round(beam.beta, 4), round(beam.critical_speed, 1)     # 1/m, m/s
    (0.8891, 355.7)
    """

    def __init__(self, EI: float, m: float, k: float, c: float = 0.0, *,
                 eta_beam: float = 0.0, eta_foundation: float = 0.0, shear: float = 0.0,
                 fibre: float | None = None):
        self.EI = check_positive("EI", EI)
        self.m = check_positive("m", m)
        self.k = check_positive("k", k)
        self.c = check_nonnegative("c", c)
        self.eta_beam = check_nonnegative("eta_beam", eta_beam)
        self.eta_foundation = check_nonnegative("eta_foundation", eta_foundation)
        self.shear = check_nonnegative("shear", shear)
        self.fibre = None if fibre is None else check_positive("fibre", fibre)

    def __repr__(self) -> str:
        return (f"BeamOnFoundation(EI={self.EI:.4g}, m={self.m:.4g}, k={self.k:.4g}, "
                f"c={self.c:.4g})")

    @property
    def beta(self) -> float:
        """Characteristic wavenumber ``(k / 4 EI)^(1/4)`` [1/m]."""
        return (self.k / (4.0 * self.EI)) ** 0.25

    @property
    def critical_speed(self) -> float:
        """Critical speed of the undamped Winkler beam ``(4 k EI / m²)^(1/4)`` [m/s]
        (with a Pasternak layer: the minimum phase velocity, computed numerically)."""
        if self.shear == 0:   # (4 k EI)^(1/4) / sqrt(m): no under- or overflow of m²
            return float((4.0 * self.k * self.EI) ** 0.25 / np.sqrt(self.m))
        kap = np.geomspace(1e-3, 1e3, 200001) * self.beta
        c2 = (self.EI * kap ** 4 + self.shear * kap ** 2 + self.k) / (self.m * kap ** 2)
        return float(np.sqrt(c2.min()))

    @property
    def dims(self) -> int:
        """Number of horizontal dimensions (1)."""
        return 1

    @property
    def undamped(self) -> bool:
        """True without any damping (``c``, ``eta_beam`` and ``eta_foundation`` all 0)."""
        return self.c == 0 and self.eta_beam == 0 and self.eta_foundation == 0

    def dynamic_stiffness(self, kappa, Omega) -> np.ndarray:
        """``D(kappa, Omega)`` [N/m²] for wavenumbers ``kappa`` [rad/m] and material
        frequencies ``Omega`` [rad/s] (broadcast).

        Parameters
        ----------
        kappa : array_like
            Wavenumbers [rad/m].
        Omega : array_like
            Angular frequencies a material point sees [rad/s].

        Returns
        -------
        numpy.ndarray
            Complex dynamic stiffness [N/m²].

        Examples
        --------
        >>> beam = BeamOnFoundation(EI=2e7, m=500.0, k=5e7, c=1e5, fibre=0.1)
        >>> complex(beam.dynamic_stiffness(1.0, 0.0))          # EI kappa⁴ + k
        (70000000+0j)
        """
        kappa = np.asarray(kappa, dtype=float)
        Omega = np.asarray(Omega, dtype=float)
        s = np.sign(Omega)
        EI = self.EI * (1.0 + 1j * self.eta_beam * s)
        k = self.k * (1.0 + 1j * self.eta_foundation * s)
        return EI * kappa ** 4 + self.shear * kappa ** 2 + k - self.m * Omega ** 2 \
            + 1j * self.c * Omega

    def quantity_factor(self, quantity: str, kappa) -> np.ndarray:
        """``q(kappa)`` turning deflection into ``quantity`` (see module docstring).

        Parameters
        ----------
        quantity : str
            ``"deflection"``, ``"moment"`` or ``"strain"`` (needs ``fibre``).
        kappa : array_like
            Wavenumbers [rad/m].

        Returns
        -------
        numpy.ndarray
            The factor: 1, ``EI kappa²`` [N m²] or ``fibre kappa²`` [m].

        Examples
        --------
        >>> beam = BeamOnFoundation(EI=2e7, m=500.0, k=5e7, c=1e5, fibre=0.1)
        >>> beam.quantity_factor("strain", [0.0, 2.0]).tolist()   # fibre kappa²
        [0.0, 0.4]
        """
        kappa = np.asarray(kappa, dtype=float)
        if quantity == "deflection":
            return np.ones_like(kappa)
        if quantity == "moment":
            return self.EI * kappa ** 2
        if quantity == "strain":
            if self.fibre is None:
                raise ValueError("fibre: give the fibre distance [m] to compute strain")
            return self.fibre * kappa ** 2
        raise ValueError(f"quantity: must be 'deflection', 'moment' or 'strain', got {quantity!r}")

    def units(self, quantity: str) -> str:
        """Unit of ``quantity`` per newton of load.

        Parameters
        ----------
        quantity : str
            ``"deflection"``, ``"moment"`` or ``"strain"``.

        Returns
        -------
        str
            The unit of the follow-up FRF of ``quantity``.

        Examples
        --------
        >>> beam = BeamOnFoundation(EI=2e7, m=500.0, k=5e7, c=1e5, fibre=0.1)
        >>> beam.units("moment")
        'N m/N'
        """
        return {"deflection": "m/N", "moment": "N m/N", "strain": "1/N"}[quantity]

    def static_deflection(self, x, P: float = 1.0) -> np.ndarray:
        """The static deflection [m] under a point load ``P``: Hetényi's [hetenyi1946]
        ``(P beta / 2k) e^{-beta|x|}(cos beta|x| + sin beta|x|)`` on a Winkler foundation;
        with a shear layer ``G`` (Pasternak), the inverse Fourier transform of
        ``P / (EI kappa⁴ + G kappa² + k)`` by partial fractions,
        ``P (e^{-a|x|}/a - e^{-b|x|}/b) / (2 EI (b² - a²))`` with ``a², b²`` the roots of
        ``EI s² - G s + k`` (complex conjugates when ``G² < 4 EI k``; Re a, Re b > 0).

        Parameters
        ----------
        x : array_like
            Distances from the load [m].
        P : float
            Load [N].

        Returns
        -------
        numpy.ndarray
            Deflection [m], downward positive.

        Examples
        --------
        >>> beam = BeamOnFoundation(EI=2e7, m=500.0, k=5e7, c=1e5, fibre=0.1)
        >>> bool(np.isclose(beam.static_deflection([0.0])[0], beam.beta / (2 * 5e7)))
        True
        >>> sheared = BeamOnFoundation(EI=2e7, m=500.0, k=5e7, c=1e5, shear=5e7)
        >>> round(float(sheared.static_deflection([0.0])[0]) * 1e9, 4)     # nm per N
        6.6447
        """
        ax = np.abs(np.asarray(x, dtype=float))
        EI, G, k = self.EI, self.shear, self.k
        if G == 0:
            b = self.beta
            return P * b / (2 * k) * np.exp(-b * ax) * (np.cos(b * ax) + np.sin(b * ax))
        root = np.sqrt(complex(G * G - 4.0 * EI * k))
        s2 = (G + root) / (2.0 * EI)
        s1 = 2.0 * k / (G + root)          # = (G - root) / 2EI, without its cancellation
        a, b = np.sqrt(s1), np.sqrt(s2)
        if abs(s2 - s1) <= 1e-7 * abs(s1):        # a double root: the limit a -> b
            w = (1.0 + a * ax) * np.exp(-a * ax) / (4.0 * EI * a ** 3)
        else:
            w = (np.exp(-a * ax) / a - np.exp(-b * ax) / b) / (2.0 * EI * (s2 - s1))
        return P * w.real

    def length_scale(self) -> float:
        """Characteristic length 1/beta [m] (used to choose wavenumber grids).

        Returns
        -------
        float
            ``1 / beta = (4 EI / k)^¼`` [m].

        Examples
        --------
        >>> beam = BeamOnFoundation(EI=2e7, m=500.0, k=5e7, c=1e5, fibre=0.1)
        >>> round(beam.length_scale(), 4)
        1.1247
        """
        return 1.0 / self.beta


class PlateOnFoundation:
    """Kirchhoff plate on a damped Winkler foundation (Sun 2013, eq. 124 [sun2013]).

    ``D nabla⁴ w + k w + c w_t + m w_tt = p``, per unit area — the same names as
    :class:`BeamOnFoundation`'s per unit length.

    Parameters
    ----------
    D : float, optional
        Flexural rigidity [N m]; or give ``E`` [Pa], ``h`` [m] and ``nu`` for
        ``D = E h³ / (12 (1 - nu²))``.
    m : float
        Mass per unit area [kg/m²] (density x thickness; formerly ``rho_h``).
    k : float
        Modulus of subgrade reaction [N/m³] (formerly ``K``).
    c : float
        Foundation (radiation) damping [N s/m³] (formerly ``C``).
    nu : float
        Poisson's ratio (for moments), 0.15 by default.
    h : float, optional
        Thickness [m]; the bottom-fibre strain uses ``h/2``.
    eta : float
        Hysteretic loss factor of the plate.

    Examples
    --------
    >>> plate = PlateOnFoundation(E=30e9, h=0.25, nu=0.15, m=600.0, k=8e7, c=2e5)
    >>> round(plate.radius_of_relative_stiffness, 3)   # Westergaard's (D/k)^(1/4) [m]
    0.841
    """

    def __init__(self, D: float | None = None, *, m: float | None = None,
                 k: float | None = None, c: float = 0.0, E: float | None = None,
                 h: float | None = None, nu: float = 0.15, eta: float = 0.0,
                 **renamed_keywords):
        m = renamed(renamed_keywords, "rho_h", "m", m)
        k = renamed(renamed_keywords, "K", "k", k)
        if "C" in renamed_keywords:
            c = renamed(renamed_keywords, "C", "c")
        reject_unknown(renamed_keywords)
        if m is None or k is None:
            raise TypeError("m, k: give the mass per area m [kg/m²] and the subgrade modulus k "
                            "[N/m³]")
        if not -1.0 < nu < 0.5:
            raise ValueError(f"nu: must be in (-1, 0.5), got {nu!r}")
        self.nu = float(nu)
        self.h = None if h is None else check_positive("h", h)
        if D is None:
            if E is None or h is None:
                raise ValueError("D: give the flexural rigidity D, or E, h (and nu)")
            D = check_positive("E", E) * check_positive("h", h) ** 3 / (12.0 * (1.0 - nu ** 2))
        self.D = check_positive("D", D)
        self.m = check_positive("m", m)
        self.k = check_positive("k", k)
        self.c = check_nonnegative("c", c)
        self.eta = check_nonnegative("eta", eta)

    def __repr__(self) -> str:
        return f"PlateOnFoundation(D={self.D:.4g}, m={self.m:.4g}, k={self.k:.4g}, c={self.c:.4g})"

    @property
    def dims(self) -> int:
        """Number of horizontal dimensions (2)."""
        return 2

    @property
    def undamped(self) -> bool:
        """True without any damping (``C`` and ``eta`` both 0)."""
        return self.c == 0 and self.eta == 0

    @property
    def radius_of_relative_stiffness(self) -> float:
        """Westergaard's ``l = (D / K)^(1/4)`` [m]."""
        return (self.D / self.k) ** 0.25

    @property
    def critical_speed(self) -> float:
        """Critical speed of the undamped plate ``(4 k D / m²)^(1/4)`` [m/s]."""
        return float((4.0 * self.k * self.D) ** 0.25 / np.sqrt(self.m))

    def length_scale(self) -> float:
        """Characteristic length [m] (radius of relative stiffness).

        Returns
        -------
        float
            ``(D / k)^¼`` [m].

        Examples
        --------
        >>> plate = PlateOnFoundation(D=5e7, m=500.0, k=5e7, c=1e5, h=0.25)
        >>> plate.length_scale()
        1.0
        """
        return self.radius_of_relative_stiffness

    def dynamic_stiffness(self, kx, ky, Omega) -> np.ndarray:
        """``D(kx, ky, Omega)`` [N/m³] (broadcast).

        Parameters
        ----------
        kx, ky : array_like
            Wavenumbers [rad/m] along and across the road.
        Omega : array_like
            Angular frequencies a material point sees [rad/s].

        Returns
        -------
        numpy.ndarray
            Complex dynamic stiffness [N/m³].

        Examples
        --------
        >>> plate = PlateOnFoundation(D=5e7, m=500.0, k=5e7, c=1e5, h=0.25)
        >>> complex(plate.dynamic_stiffness(1.0, 0.0, 0.0))    # D |k|⁴ + k
        (100000000+0j)
        """
        kx, ky, Omega = (np.asarray(a, dtype=float) for a in (kx, ky, Omega))
        Dc = self.D * (1.0 + 1j * self.eta * np.sign(Omega))
        return Dc * (kx ** 2 + ky ** 2) ** 2 + self.k - self.m * Omega ** 2 \
            + 1j * self.c * Omega

    def quantity_factor(self, quantity: str, kx, ky) -> np.ndarray:
        """``q(kx, ky)``: deflection 1; moments ``Mx = D (kx² + nu ky²)``,
        ``My = D (ky² + nu kx²)``; bottom strains ``eps_x = (h/2) kx²``,
        ``eps_y = (h/2) ky²``.

        Parameters
        ----------
        quantity : str
            ``"deflection"``, ``"moment_x"``, ``"moment_y"``, ``"strain_x"`` or
            ``"strain_y"``.
        kx, ky : array_like
            Wavenumbers [rad/m].

        Returns
        -------
        numpy.ndarray
            The factor turning deflection into ``quantity``.

        Examples
        --------
        >>> plate = PlateOnFoundation(D=5e7, m=500.0, k=5e7, c=1e5, h=0.25)
        >>> float(plate.quantity_factor("moment_x", 1.0, 0.0))   # D kx²
        50000000.0
        """
        kx, ky = np.asarray(kx, dtype=float), np.asarray(ky, dtype=float)
        if quantity == "deflection":
            return np.ones(np.broadcast(kx, ky).shape)
        if quantity == "moment_x":
            return self.D * (kx ** 2 + self.nu * ky ** 2)
        if quantity == "moment_y":
            return self.D * (ky ** 2 + self.nu * kx ** 2)
        if quantity in ("strain_x", "strain_y"):
            if self.h is None:
                raise ValueError("h: give the plate thickness to compute bottom strains")
            return 0.5 * self.h * (kx ** 2 if quantity == "strain_x" else ky ** 2) \
                * np.ones(np.broadcast(kx, ky).shape)
        raise ValueError("quantity: must be 'deflection', 'moment_x', 'moment_y', 'strain_x' "
                         f"or 'strain_y', got {quantity!r}")

    def units(self, quantity: str) -> str:
        """Unit of ``quantity`` per newton of load.

        Parameters
        ----------
        quantity : str
            A quantity of :meth:`quantity_factor`.

        Returns
        -------
        str
            The unit of its follow-up FRF.

        Examples
        --------
        >>> plate = PlateOnFoundation(D=5e7, m=500.0, k=5e7, c=1e5, h=0.25)
        >>> plate.units("moment_x")
        'N m/m/N'
        """
        if quantity == "deflection":
            return "m/N"
        return "N m/m/N" if quantity.startswith("moment") else "1/N"
