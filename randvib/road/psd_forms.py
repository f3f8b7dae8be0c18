"""The analytic road-PSD forms collected by Sun (2013) §2.1.1 [sun2013] (eq. 5–12).

They are published in the angular wavenumber ``Omega`` [rad/m], most as two-sided spectra
``S(Omega)``; each converts to randvib's one-sided per-cycle/m ``Gd(n)`` in its constructor
(``convention="two-sided"``: ``Gd = 4 pi S``; ``"one-sided"`` per rad/m: ``Gd = 2 pi S``).
"""

from __future__ import annotations

import numpy as np

from .._validate import check_positive, reject_unknown, renamed
from .psd import RoadPSD

__all__ = ["DampedCosine", "ExponentialPiecewise", "FirstOrderRational", "Gillespie",
           "PiecewisePowerLaw", "SayersPower", "SecondOrderRational", "SecondOrderResonant"]

_TWO_PI = 2.0 * np.pi
_CONVENTION_FACTOR = {"two-sided": 4.0 * np.pi, "one-sided": _TWO_PI}


def _convention_factor(convention: str) -> float:
    try:
        return _CONVENTION_FACTOR[convention]
    except KeyError:
        raise ValueError(
            f"convention: must be 'two-sided' or 'one-sided' (per rad/m), got {convention!r}"
        ) from None


class _SunForm(RoadPSD):
    """Analytic forms of Sun (2013) §2.1.1 [sun2013] written in S(Omega), Omega in rad/m.

    ``convention`` states how the published S is normalised: ``"two-sided"`` per rad/m (the
    convention of Sun (2013) eq. 2, default) or ``"one-sided"`` per rad/m.
    """

    def __init__(self, convention: str, n_min, n_max):
        self.convention = convention
        self._factor = _convention_factor(convention)
        self._set_band(n_min, n_max)

    def S(self, Omega) -> np.ndarray:
        """The published form S(Omega) in its own convention (Omega in rad/m)."""
        return self(np.abs(np.asarray(Omega, dtype=float)) / _TWO_PI) / self._factor

    def _gd(self, n):
        return self._factor * self._s(_TWO_PI * n)


class SayersPower(_SunForm):
    """Sayers' power form, Sun (2013) eq. 5 [sun2013]: ``S(Omega) = A Omega^a`` (a < 0, e.g. -2).

    Parameters
    ----------
    A : float
        Level [m^(3+a)], > 0.
    a : float
        Exponent (dimensionless), e.g. -2.
    convention : {"two-sided", "one-sided"}
        How the published S is normalised (per rad/m).
    n_min, n_max : float, optional
        Band limits [cycles/m].

    Examples
    --------
    >>> SayersPower(A=1e-6, a=-2.0).S(0.5)                 # 1e-6 / 0.5²
    4e-06
    """

    def __init__(self, A: float, a: float = -2.0, *, convention: str = "two-sided", n_min=None,
                 n_max=None):
        self.A = check_positive("A", A)
        self.a = float(a)
        super().__init__(convention, n_min, n_max)

    def _s(self, Om):
        return self.A * Om ** self.a


class DampedCosine(_SunForm):
    """Sussman's form, Sun (2013) eq. 6 [sun2013]:
    ``S = S0 (O² + a² + b²) / ((O² - a² - b²)² + 4 a² O²)``.

    This is the transform of the damped-cosine correlation ``R(X) = sigma² e^{-a|X|} cos bX``
    with ``S0 = sigma² a / pi`` (two-sided per rad/m), so the variance is ``pi S0 / a``.
    (The denominator is ``(O² - a² - b²)²``: the Fourier transform of that correlation; the
    sign of ``b²`` in some printings does not give it.)

    Parameters
    ----------
    S0 : float
        Level [m³/rad], > 0.
    a, b : float
        Decay and oscillation wavenumbers of the correlation [rad/m] (``a > 0``).
    convention : {"two-sided", "one-sided"}
        How the published S is normalised (per rad/m).
    n_min, n_max : float, optional
        Band limits [cycles/m].

    Examples
    --------
    >>> round(DampedCosine(S0=2e-6, a=0.3, b=0.8).S(0.0) * 1e6, 6)   # S0/(a² + b²)
    2.739726
    """

    finite_at_zero = True

    def __init__(self, S0: float, a: float, b: float, *, convention: str = "two-sided",
                 n_min=None, n_max=None):
        self.S0 = check_positive("S0", S0)
        self.a = check_positive("a", a)
        self.b = float(b)
        super().__init__(convention, n_min, n_max)

    def _s(self, Om):
        a2, b2, O2 = self.a ** 2, self.b ** 2, Om ** 2
        return self.S0 * (O2 + a2 + b2) / ((O2 - a2 - b2) ** 2 + 4.0 * a2 * O2)


class FirstOrderRational(_SunForm):
    """Sun (2013) eq. 7 [sun2013]: ``S(Omega) = S0 / (Omega² + a²)``; two-sided variance
    ``pi S0 / a``.

    Parameters
    ----------
    S0 : float
        Level, > 0 (``S0 / a²`` is ``S(0)`` [m³/rad]).
    a : float
        Corner wavenumber [rad/m], > 0.
    convention : {"two-sided", "one-sided"}
        How the published S is normalised (per rad/m).
    n_min, n_max : float, optional
        Band limits [cycles/m].

    Examples
    --------
    >>> round(FirstOrderRational(S0=2e-6, a=0.3).S(0.0) * 1e6, 4)    # S0 / a²
    22.2222
    """

    finite_at_zero = True

    def __init__(self, S0: float, a: float, *, convention: str = "two-sided", n_min=None,
                 n_max=None):
        self.S0 = check_positive("S0", S0)
        self.a = check_positive("a", a)
        super().__init__(convention, n_min, n_max)

    def _s(self, Om):
        return self.S0 / (Om ** 2 + self.a ** 2)


class SecondOrderRational(_SunForm):
    """Sun (2013) eq. 8 [sun2013]: ``S(Omega) = S0 / (Omega² + a²)²``; two-sided variance
    ``pi S0/(2a³)``.

    Parameters
    ----------
    S0 : float
        Level, > 0 (``S0 / a⁴`` is ``S(0)`` [m³/rad]).
    a : float
        Corner wavenumber [rad/m], > 0.
    convention : {"two-sided", "one-sided"}
        How the published S is normalised (per rad/m).
    n_min, n_max : float, optional
        Band limits [cycles/m].

    Examples
    --------
    >>> round(SecondOrderRational(S0=2e-6, a=0.3).S(0.0) * 1e6, 2)   # S0 / a⁴
    246.91
    """

    finite_at_zero = True

    def __init__(self, S0: float, a: float, *, convention: str = "two-sided", n_min=None,
                 n_max=None):
        self.S0 = check_positive("S0", S0)
        self.a = check_positive("a", a)
        super().__init__(convention, n_min, n_max)

    def _s(self, Om):
        return self.S0 / (Om ** 2 + self.a ** 2) ** 2


class SecondOrderResonant(_SunForm):
    """Bolotin's form, Sun (2013) eq. 9 [sun2013]:
    ``S = (4 sigma²/pi) a O0² / ((O² - O0²)² + 4 a² O²)``.

    With this normalisation ``integral_0^inf S dOmega = sigma²``: the published form is
    one-sided per rad/m, which is therefore this class's default ``convention``.

    Parameters
    ----------
    sigma : float
        Standard deviation of the profile [m], > 0.
    a : float
        Damping wavenumber [rad/m], > 0.
    Omega0 : float
        Resonant wavenumber [rad/m], > 0.
    convention : {"two-sided", "one-sided"}
        How the published S is normalised (per rad/m).
    n_min, n_max : float, optional
        Band limits [cycles/m].

    Examples
    --------
    >>> import numpy as np
    >>> road = SecondOrderResonant(sigma=0.004, a=0.2, Omega0=1.5)
    >>> bool(np.isclose(road.S(1.5), 0.004 ** 2 / (np.pi * 0.2)))    # the peak
    True
    """

    finite_at_zero = True

    def __init__(self, sigma: float, a: float, Omega0: float, *, convention: str = "one-sided",
                 n_min=None, n_max=None):
        self.sigma = check_positive("sigma", sigma)
        self.a = check_positive("a", a)
        self.Omega0 = check_positive("Omega0", Omega0)
        super().__init__(convention, n_min, n_max)

    def _s(self, Om):
        O02 = self.Omega0 ** 2
        return (4.0 * self.sigma ** 2 / np.pi) * self.a * O02 / (
            (Om ** 2 - O02) ** 2 + 4.0 * self.a ** 2 * Om ** 2)


class Gillespie(RoadPSD):
    """Gillespie's form ``Gd(n) = Gs [1 + (n_t/n)²] / (2 pi n)²`` (Sun 2013, eq. 10
    [sun2013]; Gillespie 1992 [gillespie1992]).

    Written, as Gillespie does, in cycles/m and one-sided: ``Gs`` is the slope-PSD level
    [m/cycle], ``n_transition`` (``n_t``; Gillespie's ``n0``, a deprecated keyword here, where
    ``n0`` means a reference frequency) the spatial frequency [cycles/m] below which the PSD
    steepens from ``n^-2`` to ``n^-4``.

    Parameters
    ----------
    Gs : float
        Slope-PSD level [m/cycle], > 0.
    n_transition : float
        Transition spatial frequency [cycles/m], > 0.
    n_min, n_max : float, optional
        Band limits [cycles/m].

    Examples
    --------
    At the transition the PSD is twice the slope term, ``2 Gs / (2 pi n_t)²``:

    >>> import numpy as np
    >>> road = Gillespie(Gs=1e-6, n_transition=0.05)
    >>> bool(np.isclose(road(0.05), 2e-6 / (2 * np.pi * 0.05) ** 2))
    True
    """

    def __init__(self, Gs: float, n_transition: float = 0.05, *, n_min=None, n_max=None,
                 **renamed_keywords):
        n_transition = renamed(renamed_keywords, "n0", "n_transition", None) or n_transition
        reject_unknown(renamed_keywords)
        self.Gs = check_positive("Gs", Gs)
        self.n_transition = check_positive("n_transition", n_transition)
        self._set_band(n_min, n_max)

    def _gd(self, n):
        return self.Gs * (1.0 + (self.n_transition / n) ** 2) / (_TWO_PI * n) ** 2


class PiecewisePowerLaw(RoadPSD):
    """ISO split power law, Sun (2013) eq. 11 [sun2013], in cycles/m and one-sided.

    ``Gd = Gd0 (n/n0)^-w1`` for ``n <= n0``, ``Gd0 (n/n0)^-w2`` for ``n0 < n <= n_max``, and
    0 beyond the cut-off ``n_max`` [cycles/m] (the paper's ``n_b``, a deprecated name).
    ``w1 = w2 = 2`` is ISO 8608; the older ISO draft used ``w1 = 2``, ``w2 = 1.5``.

    Parameters
    ----------
    Gd0 : float
        ``Gd(n0)`` [m³], > 0.
    n0 : float
        Break spatial frequency [cycles/m].
    w1, w2 : float
        Exponents below and above ``n0``.
    n_max : float, optional
        Cut-off [cycles/m].

    Examples
    --------
    >>> road = PiecewisePowerLaw(256e-6, w2=1.5, n_max=2.83)
    >>> road(0.1), round(road(0.4) * 1e6, 6), road(3.0)           # 256e-6 x 4^-1.5 at 0.4
    (0.000256, 32.0, 0.0)
    """

    def __init__(self, Gd0: float, n0: float = 0.1, w1: float = 2.0, w2: float = 1.5,
                 n_max: float | None = None, **renamed_keywords):
        n_max = renamed(renamed_keywords, "n_b", "n_max", n_max)
        reject_unknown(renamed_keywords)
        self.Gd0 = check_positive("Gd0", Gd0)
        self.n0 = check_positive("n0", n0)
        self.w1 = check_positive("w1", w1)
        self.w2 = check_positive("w2", w2)
        self._set_band(None, n_max)

    def _gd(self, n):
        w = np.where(n <= self.n0, self.w1, self.w2)
        return self.Gd0 * (n / self.n0) ** (-w)


class ExponentialPiecewise(_SunForm):
    """Marcondes' exponential piecewise form, Sun (2013) eq. 12 [sun2013] (Omega in rad/m).

    ``S = A1 exp(-k Omega^p)`` for ``Omega <= Omega1`` and ``A2 (Omega - Omega0)^-q`` beyond.
    Every parameter is positive and the PSD decays, so the second branch's exponent is
    ``-q`` (``Omega0 < Omega1``).

    Parameters
    ----------
    A1, k, p : float
        Level, rate and exponent of the exponential branch (``Omega <= Omega1``).
    A2, q : float
        Level and exponent of the power branch.
    Omega1 : float
        Wavenumber where the branches meet [rad/m].
    Omega0 : float
        Offset of the power branch [rad/m], < ``Omega1``.
    convention : {"two-sided", "one-sided"}
        How the published S is normalised (per rad/m).
    n_min, n_max : float, optional
        Band limits [cycles/m].

    Examples
    --------
    >>> import numpy as np
    >>> road = ExponentialPiecewise(A1=1e-5, k=0.5, p=1.0, A2=2e-6, q=2.0, Omega1=1.0)
    >>> bool(np.isclose(road.S(0.5), 1e-5 * np.exp(-0.25)))
    True
    """

    def __init__(self, A1: float, k: float, p: float, A2: float, q: float, Omega1: float,
                 Omega0: float = 0.0, *, convention: str = "two-sided", n_min=None, n_max=None):
        self.A1 = check_positive("A1", A1)
        self.k = check_positive("k", k)
        self.p = check_positive("p", p)
        self.A2 = check_positive("A2", A2)
        self.q = check_positive("q", q)
        self.Omega1 = check_positive("Omega1", Omega1)
        self.Omega0 = float(Omega0)
        if self.Omega0 >= self.Omega1:
            raise ValueError(f"Omega0: must be < Omega1={self.Omega1!r}, got {Omega0!r}")
        super().__init__(convention, n_min, n_max)

    def _s(self, Om):
        low = self.A1 * np.exp(-self.k * Om ** self.p)
        with np.errstate(divide="ignore", invalid="ignore"):
            high = self.A2 * np.abs(Om - self.Omega0) ** (-self.q)
        return np.where(Om <= self.Omega1, low, high)
