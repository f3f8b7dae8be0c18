"""Road-roughness PSD models Gd(n): one-sided, per cycle/m, with the temporal form G(f).

The analytic forms of Sun (2013) §2.1.1 are in :mod:`randvib.road.psd_forms`. Every model
here is a callable ``Gd(n)`` returning the one-sided displacement PSD in
m³ (= m²/(cycle/m)) at spatial frequencies ``n`` [cycles/m], so that the profile variance is
``integral_0^inf Gd(n) dn``. Models published in another form are converted in their
constructors (see each class): one-sided per rad/m ``Phi(Omega)`` gives ``Gd = 2 pi Phi``;
two-sided per rad/m ``S(Omega)`` (Sun 2013, eq. 2 [sun2013]) gives ``Gd = 4 pi S``.

At a constant speed ``v`` [m/s] the road seen by a wheel has the one-sided temporal PSD per Hz
``G(f) = Gd(f / v) / v`` [m²/Hz] (:meth:`RoadPSD.temporal`).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .._validate import check_finite_array, check_positive, check_speed, reject_unknown, renamed

__all__ = [
    "GBT7031",
    "ISO8608",
    "ISO_CLASS_MEANS",
    "BandLimitedPowerLaw",
    "FilteredWhiteNoise",
    "KimKawatani",
    "PowerLaw",
    "RoadPSD",
    "iso_class",
]

_TWO_PI = 2.0 * np.pi

#: ISO 8608 class means Gd(n0 = 0.1 cycle/m) [m³]; class bounds are x0.5 and x2.
ISO_CLASS_MEANS: dict[str, float] = {
    c: 16e-6 * 4.0 ** i for i, c in enumerate("ABCDEFGH")
}

def _check_level(name: str, value) -> float:
    """A PSD level [m³]: > 0 and at most 10 m³ (ISO 8608's roughest class H has 0.26 m³ at
    0.1 cycle/m; larger numbers are a unit slip, and overflow the response spectra)."""
    v = check_positive(name, value)
    if v > 10.0:
        raise ValueError(f"{name}: must be <= 10 m³ (a road; ISO 8608 class H is 0.26 m³), "
                         f"got {value!r}")
    return v


def _check_exponent(name: str, value) -> float:
    """A spectral exponent: in (0, 10] (roads have 1.5–3.5)."""
    v = check_positive(name, value)
    if v > 10.0:
        raise ValueError(f"{name}: must be <= 10 (road spectra decay as n^-1.5 to n^-3.5), "
                         f"got {value!r}")
    return v


def iso_class(Gd_n0: float) -> str:
    """ISO 8608 class letter of a road with ``Gd(0.1 cycle/m) = Gd_n0`` [m³].

    Class X covers ``[mean_X / 2, 2 mean_X)``; values below class A's range are reported as
    ``"A"`` and above class H's as ``"H"``.

    Parameters
    ----------
    Gd_n0 : float
        Displacement PSD at 0.1 cycle/m [m³], > 0.

    Returns
    -------
    str
        The class letter ``"A"`` … ``"H"``.

    Examples
    --------
    >>> iso_class(256e-6), iso_class(93e-6)
    ('C', 'B')
    """
    g = check_positive("Gd_n0", Gd_n0)
    k = int(np.floor(np.log(g / (16e-6 / 2.0)) / np.log(4.0)))
    return "ABCDEFGH"[min(max(k, 0), 7)]


class RoadPSD:
    """Base class of road PSD models: ``Gd(n)`` one-sided per cycle/m [m³].

    Subclasses implement :meth:`_gd` for ``n > 0``; the base class applies the optional band
    limits ``n_min <= n <= n_max`` [cycles/m] (zero outside) and validates input. Call a
    model with spatial frequencies to evaluate ``Gd``.

    Examples
    --------
    >>> road = ISO8608("C", n_min=0.011, n_max=2.83)
    >>> road(0.1), road(0.005), road.band_limits()
    (0.000256, 0.0, (0.011, 2.83))
    """

    n_min: float | None = None
    n_max: float | None = None
    #: whether Gd(0) is finite (rational forms); power laws return 0 at n = 0
    finite_at_zero: bool = False

    def _set_band(self, n_min, n_max) -> None:
        self.n_min = None if n_min is None else check_positive("n_min", n_min)
        self.n_max = None if n_max is None else check_positive("n_max", n_max)
        if self.n_min is not None and self.n_max is not None and self.n_min >= self.n_max:
            raise ValueError(f"n_min: must be < n_max={self.n_max!r}, got {self.n_min!r}")

    def _gd(self, n: np.ndarray) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    def shape_key(self) -> object:
        """A value equal for road models that differ only by a constant factor.

        Quantities that depend on the PSD's shape but not its level (the coherence of an
        isotropic surface) are cached under it. By default the model itself (compared by
        value); a power law of the library's formula answers ``("power law", w, n_min,
        n_max)``: ``Gd0 (n/n0)^-w = (Gd0 n0^w) n^-w`` at any level and ``n0``.

        Returns
        -------
        object
            Hashable by :func:`randvib._memo.value_key` (a tuple or the model).

        Examples
        --------
        >>> ISO8608("A").shape_key() == ISO8608("H").shape_key()
        True
        >>> ISO8608("A", n_max=2.83).shape_key() == ISO8608("A").shape_key()
        False
        """
        return self

    def __call__(self, n) -> Any:
        """One-sided PSD Gd(n) [m³] at spatial frequencies ``n`` [cycles/m] (n >= 0): an
        array, or a float for a scalar ``n``."""
        n_arr = check_finite_array("n", n)
        if np.any(n_arr < 0):
            raise ValueError(f"n: spatial frequencies must be >= 0, got min {n_arr.min()!r}")
        out = np.zeros(n_arr.shape)
        mask = n_arr >= 0 if self.finite_at_zero else n_arr > 0
        if self.n_min is not None:
            mask &= n_arr >= self.n_min
        if self.n_max is not None:
            mask &= n_arr <= self.n_max
        if np.any(mask):
            with np.errstate(over="ignore"):
                out[mask] = self._gd(n_arr[mask])
        return out if out.ndim else float(out)

    # conversions ----------------------------------------------------------------
    def temporal(self, f, speed: float) -> np.ndarray:
        """One-sided temporal PSD per Hz seen at ``speed`` [m/s]: ``G(f) = Gd(f/v)/v`` [m²/Hz].

        Parameters
        ----------
        f : array_like
            Frequencies [Hz], >= 0.
        speed : float
            Speed [m/s], > 0.

        Returns
        -------
        numpy.ndarray
            ``G(f)`` [m²/Hz].

        Examples
        --------
        >>> ISO8608("C").temporal([1.0, 2.0], 20.0)        # Gd0 n0² v / f²
        array([5.12e-05, 1.28e-05])
        """
        v = check_speed(speed)
        return self(np.asarray(f, dtype=float) / v) / v

    def angular_psd(self, Omega) -> np.ndarray:
        """One-sided PSD per rad/m ``Phi(Omega) = Gd(Omega/2pi)/(2pi)`` [m³/rad].

        Parameters
        ----------
        Omega : array_like
            Angular spatial frequencies [rad/m], >= 0.

        Returns
        -------
        numpy.ndarray
            ``Phi(Omega)`` [m³/rad].

        Examples
        --------
        >>> import numpy as np
        >>> bool(np.isclose(ISO8608("C").angular_psd(2 * np.pi * 0.1), 256e-6 / (2 * np.pi)))
        True
        """
        return self(np.asarray(Omega, dtype=float) / _TWO_PI) / _TWO_PI

    def two_sided_angular_psd(self, Omega) -> np.ndarray:
        """Two-sided PSD per rad/m ``S(Omega) = Gd(|Omega|/2pi)/(4pi)`` (the convention of
        Sun 2013 [sun2013]).

        Parameters
        ----------
        Omega : array_like
            Angular spatial frequencies [rad/m] (negative ones mirror the positive).

        Returns
        -------
        numpy.ndarray
            ``S(Omega)`` [m³/rad].

        Examples
        --------
        >>> import numpy as np
        >>> bool(np.isclose(ISO8608("C").two_sided_angular_psd(-2 * np.pi * 0.1),
        ...                 256e-6 / (4 * np.pi)))
        True
        """
        return self(np.abs(np.asarray(Omega, dtype=float)) / _TWO_PI) / (4.0 * np.pi)

    def variance(self, n_min: float, n_max: float, num: int = 20001) -> float:
        """Profile variance [m²] between ``n_min`` and ``n_max`` [cycles/m] (log-grid rule).

        Parameters
        ----------
        n_min, n_max : float
            Band [cycles/m], ``0 < n_min < n_max``.
        num : int
            Points of the geometric trapezoid grid.

        Returns
        -------
        float
            The variance [m²].

        Examples
        --------
        The class C mean over ISO 8608's band, ``Gd0 n0² (1/n_min - 1/n_max)``:

        >>> round(ISO8608("C").variance(0.011, 2.83) * 1e6, 1)      # mm²
        231.8
        """
        lo, hi = check_positive("n_min", n_min), check_positive("n_max", n_max)
        if lo >= hi:
            raise ValueError(f"n_min: must be < n_max={hi!r}, got {lo!r}")
        n = np.geomspace(lo, hi, num)
        return float(np.trapezoid(self(n), n))

    def band_limits(self) -> tuple[float | None, float | None]:
        """``(n_min, n_max)`` [cycles/m]; ``None`` where the model is unbounded.

        Returns
        -------
        tuple of (float or None, float or None)
            The band limits.

        Examples
        --------
        >>> ISO8608("C", n_min=0.011).band_limits()
        (0.011, None)
        """
        return self.n_min, self.n_max

    def tail_slopes(self) -> tuple[float | None, float | None]:
        """Log-log slopes of ``Gd`` as ``n -> 0`` and ``n -> inf`` (``None`` at a band limit).

        ``Gd ~ n^slope`` at each unbounded end, read off the model between 1e-9 and 1e-8
        cycles/m and between 1e6 and 1e7 cycles/m (far beyond every physical transition);
        a PSD that vanishes faster than any power there reports ``-inf`` (high end) or
        ``+inf`` (low end). The temporal PSD ``G(f) = Gd(f/v)/v`` has the same slopes, which
        decide whether a response variance is finite (:mod:`randvib.divergence`).

        Returns
        -------
        tuple of (float or None, float or None)
            Slopes at the low and the high end.

        Examples
        --------
        >>> PowerLaw(256e-6, w=2.0).tail_slopes()
        (-2.0, -2.0)
        >>> PowerLaw(256e-6, n_min=0.011).tail_slopes()
        (None, -2.0)
        """
        def slope(n1, n2, vanish):
            with np.errstate(all="ignore"):
                g1, g2 = (float(self._gd(np.array([n]))[0]) for n in (n1, n2))
            if not (np.isfinite(g1) and np.isfinite(g2)) or g1 <= 0 or g2 <= 0:
                return vanish
            return float(np.log(g2 / g1) / np.log(n2 / n1))

        low = None if self.n_min is not None else slope(1e-9, 1e-8, np.inf)
        high = None if self.n_max is not None else slope(1e6, 1e7, -np.inf)
        return (None if low is None else round(low, 9) + 0.0,
                None if high is None else round(high, 9) + 0.0)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self._describe()})"

    def _describe(self) -> str:
        return ""


class PowerLaw(RoadPSD):
    """Power law ``Gd(n) = Gd0 (n/n0)^-w`` [m³], one-sided per cycle/m.

    Parameters
    ----------
    Gd0 : float
        PSD at the reference spatial frequency ``n0`` [m³].
    w : float
        Waviness exponent (2 for ISO 8608).
    n0 : float
        Reference spatial frequency [cycles/m], 0.1 by default.
    n_min, n_max : float, optional
        Band limits [cycles/m]; the PSD is zero outside. Default: unbounded.

    Examples
    --------
    >>> road = PowerLaw(Gd0=256e-6)
    >>> float(road(0.1)), float(road(1.0))
    (0.000256, 2.56e-06)
    """

    def __init__(self, Gd0: float, w: float = 2.0, n0: float = 0.1, *, n_min=None, n_max=None):
        self.Gd0 = _check_level("Gd0", Gd0)
        self.w = _check_exponent("w", w)
        self.n0 = check_positive("n0", n0)
        self._set_band(n_min, n_max)

    @classmethod
    def angular(cls, Phi0: float, w: float = 2.0, Omega0: float = 1.0, *, n_min=None,
                n_max=None) -> PowerLaw:
        """From the one-sided per rad/m form ``Phi(Omega) = Phi0 (Omega/Omega0)^-w``.

        ``Phi0`` [m³/rad] at ``Omega0`` [rad/m]. Converted with ``Gd(n) = 2 pi Phi(2 pi n)``.

        Parameters
        ----------
        Phi0 : float
            Level at ``Omega0`` [m³/rad], > 0.
        w : float
            Waviness (exponent).
        Omega0 : float
            Reference angular spatial frequency [rad/m].
        n_min, n_max : float, optional
            Band limits [cycles/m].

        Returns
        -------
        PowerLaw
            The same road, one-sided per cycle/m.

        Examples
        --------
        >>> round(PowerLaw.angular(Phi0=1e-6).Gd0 / 1e-6, 6)       # 2 pi
        6.283185
        """
        check_positive("Phi0", Phi0)
        check_positive("Omega0", Omega0)
        n0 = Omega0 / _TWO_PI
        return cls(_TWO_PI * Phi0, w, n0, n_min=n_min, n_max=n_max)

    @classmethod
    def two_sided(cls, S0: float, w: float = 2.0, Omega0: float = 1.0, *, n_min=None,
                  n_max=None) -> PowerLaw:
        """From the two-sided per rad/m form ``S(Omega) = S0 (|Omega|/Omega0)^-w`` (Sun 2013
        [sun2013]).

        ``S0`` [m³/rad] at ``Omega0`` [rad/m]. Converted with ``Gd(n) = 4 pi S(2 pi n)``.

        Parameters
        ----------
        S0 : float
            Level at ``Omega0`` [m³/rad], > 0.
        w : float
            Waviness (exponent).
        Omega0 : float
            Reference angular spatial frequency [rad/m].
        n_min, n_max : float, optional
            Band limits [cycles/m].

        Returns
        -------
        PowerLaw
            The same road, one-sided per cycle/m.

        Examples
        --------
        >>> round(PowerLaw.two_sided(S0=1e-6).Gd0 / 1e-6, 6)       # 4 pi
        12.566371
        """
        check_positive("S0", S0)
        check_positive("Omega0", Omega0)
        return cls(4.0 * np.pi * S0, w, Omega0 / _TWO_PI, n_min=n_min, n_max=n_max)

    def _gd(self, n):
        return self.Gd0 * (n / self.n0) ** (-self.w)

    _formula = _gd          # (what shape_key compares a subclass's _gd with)

    def shape_key(self) -> object:
        """``("power law", w, n_min, n_max)`` when the PSD is this class's formula (a
        subclass that changes ``_gd`` or ``__call__`` is keyed by its value); see
        :meth:`RoadPSD.shape_key`.

        Returns
        -------
        object
            The key.

        Examples
        --------
        >>> PowerLaw(1e-6, w=2.5, n0=0.1).shape_key() == PowerLaw(3e-4, w=2.5, n0=1.0).shape_key()
        True
        """
        cls = type(self)
        if cls._gd is cls._formula and cls.__call__ is RoadPSD.__call__:
            return ("power law", float(self.w), self.n_min, self.n_max)
        return self

    def _describe(self):
        band = "" if self.n_min is None and self.n_max is None else \
            f", n_min={self.n_min}, n_max={self.n_max}"
        return f"Gd0={self.Gd0:.4g} m^3, w={self.w}, n0={self.n0}{band}"


class ISO8608(PowerLaw):
    """ISO 8608 [iso8608] road class A–H: ``Gd(n) = Gd(n0) (n/n0)^-2`` with n0 = 0.1 cycle/m.

    Parameters
    ----------
    road_class : str
        ``"A"`` … ``"H"``.
    bound : {"mean", "lower", "upper"}
        Class mean (default; A: 16e-6 m³, each class x4) or its lower (x1/2) / upper (x2)
        bound. Note that some published code uses the upper bound as "the" class value.
    n_min, n_max : float, optional
        Band limits [cycles/m]; default none (a pure power law). ISO 8608 fits over
        0.011–2.83 cycles/m.

    Examples
    --------
    >>> ISO8608("C").Gd0
    0.000256
    >>> ISO8608("B", bound="upper").Gd0
    0.000128
    """


    def __init__(self, road_class: str = "C", *, bound: str = "mean", n_min=None, n_max=None):
        key = str(road_class).strip().upper()
        if key not in ISO_CLASS_MEANS:
            raise ValueError(f"road_class: must be one of A–H, got {road_class!r}")
        factors = {"mean": 1.0, "lower": 0.5, "upper": 2.0}
        if bound not in factors:
            raise ValueError(f"bound: must be 'mean', 'lower' or 'upper', got {bound!r}")
        self.road_class = key
        self.bound = bound
        super().__init__(ISO_CLASS_MEANS[key] * factors[bound], 2.0, 0.1,
                         n_min=n_min, n_max=n_max)

    def _describe(self):
        extra = "" if self.bound == "mean" else f", bound={self.bound!r}"
        return f"{self.road_class!r}{extra}"


class GBT7031(ISO8608):
    """Chinese standard GB/T 7031 road class A–H (same class values as ISO 8608).

    Parameters
    ----------
    road_class : str
        ``"A"`` … ``"H"``.
    bound : {"mean", "lower", "upper"}
        Class mean or bound.
    n_min, n_max : float, optional
        Band limits [cycles/m].

    Examples
    --------
    >>> GBT7031("C").Gd0 == ISO8608("C").Gd0
    True
    """



class BandLimitedPowerLaw(PowerLaw):
    """Band-limited power law of Chen et al. (2019) eq. 7–8 [chen2019].

    ``Gq(n) = Gq(n0) (n/n0)^-W`` for ``n_min <= n <= n_max`` [cycles/m] (the paper's
    ``n_l``, ``n_u``, accepted as deprecated names), zero outside; for ``W = 2`` the temporal
    form is ``G(f) = Gq(n0) n0² v / f²`` (eq. 8, per Hz).

    Parameters
    ----------
    Gd0 : float
        ``Gq(n0)`` [m³].
    w : float
        Waviness ``W``.
    n0 : float
        Reference spatial frequency [cycles/m].
    n_min, n_max : float
        Band limits [cycles/m] (default 0.011 and 2.83).

    Examples
    --------
    >>> BandLimitedPowerLaw(256e-6)([0.005, 0.1, 3.0]).tolist()
    [0.0, 0.000256, 0.0]
    """

    def __init__(self, Gd0: float, w: float = 2.0, n0: float = 0.1, *, n_min: float = 0.011,
                 n_max: float = 2.83, **renamed_keywords):
        n_min = renamed(renamed_keywords, "n_l", "n_min", None) or n_min
        n_max = renamed(renamed_keywords, "n_u", "n_max", None) or n_max
        reject_unknown(renamed_keywords)
        super().__init__(Gd0, w, n0, n_min=n_min, n_max=n_max)


class KimKawatani(RoadPSD):
    """Kim–Kawatani–Lee road spectrum ``S(n) = alpha / (n^k + beta^k)`` (Kim et al. 1997,
    eq. 41 [kim1997]).

    The paper's roughness frequency is in cycles/m, its PSD one-sided per cycle/m, and its
    ``alpha`` in cm²/(m/cycle); here ``Gd(n) = 1e-4 alpha / (n^k + beta^k)`` [m³].

    Parameters
    ----------
    alpha : float
        Spectral roughness coefficient [cm²/(m/cycle)] (0.003 "good", 0.01 "average",
        0.03 "poor").
    beta : float
        Spectral shape coefficient [cycles/m] (0.02 in the paper).
    exponent : float
        Spectral roughness exponent ``n`` of the paper (2.5 there).

    Examples
    --------
    >>> road = KimKawatani(0.003, 0.02, 2.5)
    >>> iso_class(road(0.1))      # "Good" in the paper = ISO class B
    'B'
    """

    def __init__(self, alpha: float, beta: float = 0.02, exponent: float = 2.5, *, n_min=None,
                 n_max=None):
        self.alpha = check_positive("alpha", alpha)
        self.beta = check_positive("beta", beta)
        self.exponent = _check_exponent("exponent", exponent)
        self._set_band(n_min, n_max)

    def _gd(self, n):
        return 1e-4 * self.alpha / (n ** self.exponent + self.beta ** self.exponent)

    def _describe(self):
        return f"alpha={self.alpha} cm^2/(m/cycle), beta={self.beta}, n={self.exponent}"


class FilteredWhiteNoise(RoadPSD):
    """First-order filtered white noise ``Gd(n) = Gd0 n0² / (n² + n00²)`` (Xia et al. 2015,
    eq. 3 [xia2015]).

    The road of ``xi' = -2 pi n00 xi + 2 pi n0 sqrt(Gd0) w(x)`` (``w`` unit white noise in
    space; the prime is d/dx): the ``w = 2`` power law ``Gd0 (n/n0)^-2`` above the cut-off
    ``n00`` [cycles/m], levelling off below it. At speed ``v`` the temporal cut-off is
    ``f0 = n00 v`` and ``G(f) = Gd0 n0² v / (f² + f0²)``, Xia et al.'s
    ``x' = -2 pi f0 x + 2 pi n0 sqrt(Gd0 v) w(t)``. Its variance is ``pi Gd0 n0² / (2 n00)``.

    Parameters
    ----------
    Gd0 : float
        Level of the power-law part at ``n0`` [m³] (e.g. an ISO class mean).
    n00 : float
        Cut-off spatial frequency [cycles/m]; 0.011 (ISO 8608's lowest) by default.
    n0 : float
        Reference spatial frequency [cycles/m], 0.1.
    n_min, n_max : float, optional
        Band limits [cycles/m].

    Examples
    --------
    >>> road = FilteredWhiteNoise(Gd0=256e-6, n00=0.05)
    >>> round(road(0.0) * 1e3, 6), round(road.variance_total * 1e6, 2)   # m³ x1e3, mm²
    (1.024, 80.42)
    """

    finite_at_zero = True

    def __init__(self, Gd0: float, n00: float = 0.011, n0: float = 0.1, *, n_min=None,
                 n_max=None):
        self.Gd0 = _check_level("Gd0", Gd0)
        self.n00 = check_positive("n00", n00)
        self.n0 = check_positive("n0", n0)
        self._set_band(n_min, n_max)

    def _gd(self, n):
        return self.Gd0 * self.n0 ** 2 / (n ** 2 + self.n00 ** 2)

    @property
    def variance_total(self) -> float:
        """Profile variance over all n >= 0 without band limits [m²]."""
        return np.pi * self.Gd0 * self.n0 ** 2 / (2.0 * self.n00)

    def _describe(self):
        return f"Gd0={self.Gd0:.4g} m^3, n00={self.n00}, n0={self.n0}"
