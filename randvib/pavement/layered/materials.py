"""Complex moduli E*(omega) of pavement materials (elastic, hysteretic, viscoelastic asphalt).

Every model is a callable ``E(omega)`` returning the complex Young's modulus [Pa] for angular
frequencies ``omega >= 0`` [rad/s] under the package's ``e^{+i omega t}`` convention (so the
loss modulus, the imaginary part, is >= 0); ``omega == 0`` gives the static (fully relaxed)
modulus. Negative frequencies follow from ``E(-omega) = conj(E(omega))`` (a real material);
the layered solver applies that rule itself. Poisson's ratio is taken frequency independent,
so ``lambda*`` and ``mu*`` scale with ``E*`` (the correspondence principle).

References
----------
* Ferry (1980) [ferry1980]: the Williams–Landel–Ferry shift.
* Witczak & Fonseca (1996) [witczak1996]: the sigmoidal master curve.
* Booij & Thoone (1982) [booij1982]: the phase angle from the slope of the modulus.
* Park & Schapery (1999) [park1999]: Prony-series fits.
* Levenberg (2016) [levenberg2016]: the sigmoidal creep compliance of
  :class:`PowerLawCreep`.
"""

from __future__ import annotations

import numpy as np
from scipy import optimize

from ..._validate import check_finite_array, check_nonnegative, check_positive

__all__ = ["WLF", "Arrhenius", "ComplexModulus", "Hysteretic", "KelvinVoigt", "PowerLawCreep",
           "PronySeries", "SigmoidalMasterCurve"]

_GAS_CONSTANT = 8.314462618  # J/(mol K)


def _omega(omega) -> np.ndarray:
    w = np.asarray(omega, dtype=float)
    if np.any(w < 0) or not np.all(np.isfinite(w)):
        raise ValueError("omega: must be finite and >= 0 (use E(-w) = conj(E(w)))")
    return w


class ComplexModulus:
    """Base class: ``E(omega)`` [Pa] for ``omega >= 0`` [rad/s]; ``static`` = ``E(0)``.

    Examples
    --------
    >>> E = Hysteretic(3e9, 0.1)
    >>> isinstance(E, ComplexModulus), E.static, E([0.0, 1.0]).tolist()
    (True, 3000000000.0, [(3000000000+0j), (3000000000+300000000j)])
    """

    def __call__(self, omega) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    @property
    def static(self) -> float:
        """Relaxed (zero-frequency) modulus [Pa]."""
        return float(np.real(self(np.array([0.0]))[0]))

    @property
    def is_elastic(self) -> bool:
        """True when the modulus is real at every frequency (no material damping)."""
        return False


class Hysteretic(ComplexModulus):
    """Constant modulus with a frequency-independent loss factor: ``E (1 + i eta)`` for
    ``omega > 0`` and ``E`` at ``omega = 0`` (the form of L. Sun (2013), eq. 125).

    Parameters
    ----------
    E : float
        Young's modulus [Pa], > 0.
    loss_factor : float
        Hysteretic loss factor ``eta`` [-], >= 0.

    Examples
    --------
    >>> Hysteretic(100e6, 0.1)([0.0, 10.0]) / 1e6
    array([100. +0.j, 100.+10.j])
    """

    def __init__(self, E: float, loss_factor: float = 0.0):
        self.E = check_positive("E", E)
        self.loss_factor = check_nonnegative("loss_factor", loss_factor)

    def __repr__(self) -> str:
        return f"Hysteretic(E={self.E:.4g}, loss_factor={self.loss_factor:.3g})"

    def __call__(self, omega) -> np.ndarray:
        w = _omega(omega)
        return self.E * (1.0 + 1j * self.loss_factor * np.sign(w))

    @property
    def is_elastic(self) -> bool:
        """True without a loss factor."""
        return self.loss_factor == 0.0


class KelvinVoigt(ComplexModulus):
    """Spring and dashpot in parallel: ``E* = E (1 + i omega tau)`` (causal, damping that
    grows with frequency; a common soil model).

    Parameters
    ----------
    E : float
        Static modulus [Pa].
    tau : float
        Retardation time ``eta / E`` [s], >= 0.

    Examples
    --------
    >>> KelvinVoigt(50e6, 1e-3)([0.0, 100.0]) / 1e6
    array([50.+0.j, 50.+5.j])
    """

    def __init__(self, E: float, tau: float):
        self.E = check_positive("E", E)
        self.tau = check_nonnegative("tau", tau)

    def __repr__(self) -> str:
        return f"KelvinVoigt(E={self.E:.4g}, tau={self.tau:.4g})"

    def __call__(self, omega) -> np.ndarray:
        return self.E * (1.0 + 1j * _omega(omega) * self.tau)

    @property
    def is_elastic(self) -> bool:
        """True without a retardation time."""
        return self.tau == 0.0


class WLF:
    """Williams–Landel–Ferry shift ``log10 a_T = -C1 (T - T_ref) / (C2 + T - T_ref)``
    (Ferry (1980) [ferry1980]).

    Parameters
    ----------
    C1 : float
        [-].
    C2 : float
        [°C (= K)].
    reference_temperature : float
        [°C].

    References
    ----------
    Ferry (1980) [ferry1980].

    Examples
    --------
    >>> shift = WLF(19.0, 92.0, 21.0)
    >>> abs(shift.log10_shift(21.0)), bool(shift.log10_shift(31.0) < 0)
    (0.0, True)
    """

    def __init__(self, C1: float, C2: float, reference_temperature: float):
        self.C1 = check_positive("C1", C1)
        self.C2 = check_positive("C2", C2)
        self.reference_temperature = float(reference_temperature)

    def log10_shift(self, temperature: float) -> float:
        """``log10 a_T`` at ``temperature`` [°C]; the reduced frequency is ``f a_T``.

        Parameters
        ----------
        temperature : float
            Temperature [°C], above ``T_ref - C2``.

        Returns
        -------
        float
            ``log10 a_T`` [-] (negative above the reference temperature).

        Examples
        --------
        >>> round(WLF(19.0, 92.0, 21.0).log10_shift(31.0), 4)    # -19 x 10 / 102
        -1.8627
        """
        dT = float(temperature) - self.reference_temperature
        if self.C2 + dT <= 0:
            raise ValueError(f"temperature: must exceed T_ref - C2 = "
                             f"{self.reference_temperature - self.C2:.4g} °C, got {temperature!r}")
        return -self.C1 * dT / (self.C2 + dT)


class Arrhenius:
    """Arrhenius shift ``log10 a_T = (Ea / (R ln 10)) (1/T - 1/T_ref)`` (T in kelvin).

    Parameters
    ----------
    activation_energy : float
        ``Ea`` [J/mol].
    reference_temperature : float
        [°C].

    Examples
    --------
    >>> bool(Arrhenius(200e3, 20.0).log10_shift(30.0) < 0)
    True
    """

    def __init__(self, activation_energy: float, reference_temperature: float):
        self.activation_energy = check_positive("activation_energy", activation_energy)
        self.reference_temperature = float(reference_temperature)

    def log10_shift(self, temperature: float) -> float:
        """``log10 a_T`` at ``temperature`` [°C].

        Parameters
        ----------
        temperature : float
            Temperature [°C], above absolute zero.

        Returns
        -------
        float
            ``log10 a_T`` [-].

        Examples
        --------
        >>> round(float(Arrhenius(200e3, 20.0).log10_shift(30.0)), 4)
        -1.1755
        """
        T, T0 = float(temperature) + 273.15, self.reference_temperature + 273.15
        if T <= 0:
            raise ValueError(f"temperature: must be above absolute zero, got {temperature!r}")
        return self.activation_energy / (_GAS_CONSTANT * np.log(10.0)) * (1.0 / T - 1.0 / T0)


def _shift(shift, temperature) -> float:
    if shift is None:
        if temperature is not None:
            raise ValueError("temperature: needs a shift (WLF or Arrhenius)")
        return 1.0
    if not isinstance(shift, WLF | Arrhenius):
        raise TypeError(f"shift: must be WLF or Arrhenius, got {shift!r}")
    T = shift.reference_temperature if temperature is None else float(temperature)
    return 10.0 ** shift.log10_shift(T)


class PronySeries(ComplexModulus):
    """Generalized Maxwell (Prony) model ``E(t) = E_inf + sum E_i exp(-t / tau_i)``:

    ``E*(omega) = E_inf + sum E_i (i omega a_T tau_i) / (1 + i omega a_T tau_i)``,

    with the time–temperature shift ``a_T`` of ``shift`` at ``temperature`` (Park & Schapery
    (1999) [park1999]).

    Parameters
    ----------
    E_inf : float
        Long-time (equilibrium) modulus [Pa], > 0.
    E : array_like
        Prony coefficients [Pa], >= 0.
    tau : array_like
        Relaxation times [s] at the reference temperature, > 0.
    shift : WLF or Arrhenius, optional
    temperature : float, optional
        [°C] (default: the shift's reference temperature).

    References
    ----------
    Park & Schapery (1999) [park1999].

    Examples
    --------
    >>> m = PronySeries(50e6, [1e9, 5e9], [1.0, 1e-3])
    >>> m.static, bool(abs(m(1e6)) / 1e9 > 6.04)
    (50000000.0, True)
    """

    def __init__(self, E_inf: float, E, tau, *, shift=None, temperature: float | None = None):
        self.E_inf = check_positive("E_inf", E_inf)
        self.E = check_finite_array("E", np.atleast_1d(E), ndim=1)
        self.tau = check_finite_array("tau", np.atleast_1d(tau), ndim=1)
        if self.E.shape != self.tau.shape:
            raise ValueError(f"E, tau: need the same length, got {self.E.size} and {self.tau.size}")
        if np.any(self.E < 0) or np.any(self.tau <= 0):
            raise ValueError("E, tau: Prony moduli must be >= 0 and times > 0")
        self.shift, self.temperature = shift, temperature
        self.a_T = _shift(shift, temperature)

    def __repr__(self) -> str:
        return f"PronySeries(E_inf={self.E_inf:.4g}, terms={self.E.size}, a_T={self.a_T:.4g})"

    def __call__(self, omega) -> np.ndarray:
        w = _omega(omega)
        iwt = 1j * w[..., None] * self.a_T * self.tau
        return self.E_inf + np.sum(self.E * iwt / (1.0 + iwt), axis=-1)


class SigmoidalMasterCurve(ComplexModulus):
    """Sigmoidal dynamic-modulus master curve with a time–temperature shift (Witczak &
    Fonseca (1996) [witczak1996]):

    ``log10 |E*| = delta + alpha / (1 + exp(beta - gamma log10 f_r))``, ``f_r = f a_T`` [Hz],

    (``|E*|`` in pascals; ``10^delta`` is the low-frequency and ``10^(delta + alpha)`` the
    glassy asymptote), with the phase angle from the slope of the master curve,
    ``phi = (pi/2) d log|E*| / d log f`` (Booij & Thoone (1982) [booij1982]), so
    ``E* = |E*| e^{i phi}``. The approximation is consistent with causality to first order;
    ``omega = 0`` gives the lower asymptote.

    Parameters
    ----------
    delta, alpha : float
        Asymptotes ``log10`` [Pa] (``alpha > 0``).
    beta, gamma : float
        Shape parameters (``gamma > 0``).
    shift : WLF or Arrhenius, optional
    temperature : float, optional
        [°C].

    References
    ----------
    Witczak & Fonseca (1996) [witczak1996]; Booij & Thoone (1982) [booij1982].

    Examples
    --------
    Illustrative coefficients (not a published mix):

    >>> mc = SigmoidalMasterCurve(delta=7.5, alpha=3.0, beta=-0.5, gamma=0.5)
    >>> round(mc.static / 1e6, 3), bool(0 < np.angle(mc(2 * np.pi * 10.0)) < np.pi / 2)
    (31.623, True)
    """

    def __init__(self, delta: float, alpha: float, beta: float, gamma: float, *, shift=None,
                 temperature: float | None = None):
        self.delta = float(delta)
        self.alpha = check_positive("alpha", alpha)
        self.beta = float(beta)
        self.gamma = check_positive("gamma", gamma)
        self.shift, self.temperature = shift, temperature
        self.a_T = _shift(shift, temperature)

    def __repr__(self) -> str:
        return (f"SigmoidalMasterCurve(delta={self.delta}, alpha={self.alpha}, beta={self.beta},"
                f" gamma={self.gamma}, a_T={self.a_T:.4g})")

    def __call__(self, omega) -> np.ndarray:
        w = _omega(omega)
        out = np.full(w.shape, 10.0 ** self.delta, dtype=complex)
        pos = w > 0
        x = np.log10(w[pos] / (2 * np.pi) * self.a_T)
        g = np.exp(np.clip(self.beta - self.gamma * x, -700.0, 700.0))
        log_mod = self.delta + self.alpha / (1.0 + g)
        slope = self.alpha * self.gamma * g / (1.0 + g) ** 2      # d log10|E| / d log10 f
        out[pos] = 10.0 ** log_mod * np.exp(0.5j * np.pi * slope)
        return out


class PowerLawCreep(ComplexModulus):
    """Sigmoidal creep compliance ``D(t) = D0 + (D_inf - D0) / (1 + (tau / t)^n)``
    (Levenberg (2016) [levenberg2016]).

    The complex modulus is ``1 / D*(omega)`` with ``D*`` of a generalized Kelvin–Voigt
    series fitted to ``D(t)`` (non-negative least squares at collocation times, one
    retardation time per half decade; Park & Schapery (1999) [park1999]), so it is causal and
    exact for the fitted series; the fit error is reported in ``fit_error`` (max relative, on D(t)).

    Parameters
    ----------
    D0 : float
        Instantaneous (glassy) compliance [1/Pa].
    D_inf : float
        Long-time (rubbery) compliance [1/Pa], > ``D0``.
    n : float
        Slope of the creep curve in the transition [-], in (0, 1].
    tau : float
        Retardation time [s].

    References
    ----------
    Park & Schapery (1999) [park1999]; Levenberg (2016) [levenberg2016].

    Examples
    --------
    Levenberg's example asphalt (D0 = 2.5e-5 /MPa, D_inf = 1e-2 /MPa, n = 0.35, tau = 1000 s):

    >>> ac = PowerLawCreep(D0=2.5e-11, D_inf=1e-8, n=0.35, tau=1e3)
    >>> round(ac.static / 1e6, 1), ac.fit_error < 2e-3
    (100.0, True)
    """

    def __init__(self, D0: float, D_inf: float, n: float, tau: float):
        self.D0 = check_positive("D0", D0)
        self.D_inf = check_positive("D_inf", D_inf)
        if self.D_inf <= self.D0:
            raise ValueError(f"D_inf: must exceed D0 = {D0!r}, got {D_inf!r}")
        self.n = check_positive("n", n)
        if self.n > 1:
            raise ValueError(f"n: must be in (0, 1], got {n!r}")
        self.tau = check_positive("tau", tau)
        self.retardation_times, self.D_terms, self.fit_error = self._fit()

    def __repr__(self) -> str:
        return f"PowerLawCreep(D0={self.D0:.4g}, D_inf={self.D_inf:.4g}, n={self.n}, " \
               f"tau={self.tau:.4g})"

    def creep_compliance(self, t) -> np.ndarray:
        """``D(t)`` [1/Pa] at times ``t`` [s] > 0.

        Parameters
        ----------
        t : array_like
            Times [s], > 0.

        Returns
        -------
        numpy.ndarray
            Creep compliance [1/Pa].

        Examples
        --------
        >>> ac = PowerLawCreep(D0=2.5e-11, D_inf=1e-8, n=0.35, tau=1e3)
        >>> bool(np.isclose(ac.creep_compliance([1e3])[0], (2.5e-11 + 1e-8) / 2))   # t = tau
        True
        """
        t = np.asarray(t, dtype=float)
        return self.D0 + (self.D_inf - self.D0) / (1.0 + (self.tau / t) ** self.n)

    def _fit(self):
        decades = 14.0 / self.n                          # (tau/t)^n spans ~1e-7 .. 1e7
        lo, hi = np.log10(self.tau) - decades / 2, np.log10(self.tau) + decades / 2
        taus = 10.0 ** np.arange(lo, hi + 0.25, 0.5)
        t = 10.0 ** np.linspace(lo - 1, hi + 1, 4 * taus.size)
        A = 1.0 - np.exp(-t[:, None] / taus[None, :])
        target = self.creep_compliance(t) - self.D0
        scale = 1.0 / self.creep_compliance(t)          # relative residuals
        D, _ = optimize.nnls(A * scale[:, None], target * scale)
        fitted = self.D0 + A @ D
        err = float(np.max(np.abs(fitted - self.creep_compliance(t)) / self.creep_compliance(t)))
        return taus, D, err

    def __call__(self, omega) -> np.ndarray:
        w = _omega(omega)
        iwt = 1j * w[..., None] * self.retardation_times
        Dstar = self.D0 + np.sum(self.D_terms / (1.0 + iwt), axis=-1)
        return 1.0 / Dstar

    @property
    def static(self) -> float:
        """Relaxed modulus ``1 / D(inf)`` of the fitted series [Pa]."""
        return 1.0 / (self.D0 + float(self.D_terms.sum()))
