"""Pavement damage laws evaluated on the random critical strains under moving wheels.

Transfer functions (Huang 2004, ch. 3 [huang2004], who tabulates the published constants):

* asphalt fatigue cracking:  ``N_f = f1 eps_t^-f2 |E*|^-f3``, ``eps_t`` the horizontal tensile
  strain at the bottom of the asphalt layer, ``|E*|`` its modulus IN PSI (the unit the
  constants were fitted in; give it in Pa here, it is converted);
* subgrade rutting:  ``N_d = f4 eps_c^-f5``, ``eps_c`` the vertical compressive strain on top
  of the subgrade (given positive).

The constants and their units (checked against sources other than the tabulation):

* Asphalt Institute (1982) [asphaltinstitute1982]: ``f1, f2, f3 = 0.0796, 3.291, 0.854``
  with ``|E*|`` in psi, ``f4, f5 = 1.365e-9, 4.477``.
* Shell fatigue ``f1, f2, f3 = 0.0685, 5.671, 2.363``, ``|E*|`` in psi: Huang's (2004) power-
  law form of the Shell criterion, which the Shell Pavement Design Manual (Shell 1978
  [shell1978]; reprinted by Wang 2011, eq. 7-77 [wang2011]) states as
  ``N_f = [eps_t / ((0.856 V_b + 1.08) S_mix^-0.36)]^-5`` with the mix stiffness ``S_mix`` in
  N/m² (Pa). With ``V_b = 11 %`` binder by volume the two agree within a factor 3.3 (mean
  ratio 1.0) over 70–300 microstrain and 1–12 GPa; read with ``|E*|`` in MPa or ksi instead
  of psi, the power-law form would be 10^5 and 10^7 times off (tests/test_pavement_damage.py).
* Shell rutting: the subgrade strain criterion ``eps_c = k_s N^-0.25`` (Claussen et al. 1977
  [claussen1977]; Shell 1978 [shell1978]) with ``k_s = 2.8e-2, 2.1e-2, 1.8e-2`` at 50, 85
  and 95 % reliability, i.e. ``f4 = k_s^4 = 6.15e-7, 1.94e-7, 1.05e-7`` and ``f5 = 4``.

Under a vehicle whose wheel loads are a static part plus a stationary Gaussian dynamic part,
the critical strain at each wheel pass is ``eps = mu + X`` with ``mu`` the mean (static-load)
strain and ``X ~ N(0, s²)`` the dynamic strain in the follow-up frame
(:func:`~randvib.pavement.moving.moving_response`). Miner's rule then gives the expected damage
of one pass ``E[1/N] = E[eps_+^b] / f`` (``eps_+ = max(eps, 0)``: only the damaging sense
counts), evaluated exactly by :func:`gaussian_positive_moment`. Each wheel is one load
repetition; a vehicle does the sum over its wheels.

The fourth-power law (AASHO Road Test) is the special case ``b = 4`` with the strain
proportional to the load: ``E[P⁴] / P0⁴ = 1 + 6 s² + 3 s⁴`` for a dynamic load coefficient
``s`` (:func:`power_law_factor`).

References
----------
* Huang (2004) [huang2004], ch. 3: failure criteria; the constant sets of the Asphalt
  Institute and Shell.
* The Asphalt Institute (1982) [asphaltinstitute1982].
* Claussen et al. (1977) [claussen1977]: the Shell method.
* Shell (1978) [shell1978]: the Shell Pavement Design Manual (fatigue and subgrade strain
  criteria).
* Wang (2011) [wang2011], eq. 7-77: the Shell fatigue model as printed in the manual.
* Winkelbauer (2012) [winkelbauer2012]: moments of the normal distribution.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .._validate import check_finite_array, check_positive
from ..gaussian import gaussian_abs_moment, gaussian_positive_moment
from ..spectra import Spectrum
from .layered import LayeredPavement
from .models import PlateOnFoundation
from .moving import loading_wheels, moving_response

__all__ = ["ASPHALT_INSTITUTE_FATIGUE", "ASPHALT_INSTITUTE_RUTTING", "SHELL_FATIGUE",
           "SHELL_RUTTING", "FatigueCrackingLaw", "PassDamage", "RuttingLaw", "damage_law",
           "expected_damage_per_pass", "gaussian_abs_moment", "gaussian_positive_moment",
           "pass_damage", "power_law_factor"]

_PA_PER_PSI = 6894.757293168361


@dataclass(frozen=True)
class FatigueCrackingLaw:
    """Asphalt fatigue ``N_f = f1 eps_t^-f2 |E*|^-f3`` with ``|E*|`` in psi.

    Parameters
    ----------
    f1, f2, f3 : float
        Published constants (dimensionless strain, modulus in psi).
    name : str
        Source of the constants.

    Examples
    --------
    >>> law = FatigueCrackingLaw(0.0796, 3.291, 0.854, "Asphalt Institute (1982) fatigue")
    >>> law == ASPHALT_INSTITUTE_FATIGUE, law.exponent
    (True, 3.291)
    """

    f1: float
    f2: float
    f3: float
    name: str = ""

    @property
    def exponent(self) -> float:
        """Strain exponent ``f2``."""
        return self.f2

    def cycles(self, strain, modulus: float) -> np.ndarray:
        """Allowable repetitions ``N_f`` at tensile strains ``strain`` [-] for an asphalt
        modulus ``modulus`` [Pa] (converted to psi).

        Parameters
        ----------
        strain : array_like
            Tensile strains [-], >= 0 (0: no damage, ``inf`` repetitions).
        modulus : float
            Asphalt modulus ``|E*|`` [Pa].

        Returns
        -------
        numpy.ndarray
            Allowable repetitions [-].

        Examples
        --------
        >>> round(float(ASPHALT_INSTITUTE_FATIGUE.cycles(200e-6, 3.0e9)) / 1e6, 3)
        1.815
        """
        eps = _strain_array(strain)
        E_psi = check_positive("modulus", modulus) / _PA_PER_PSI
        with np.errstate(divide="ignore"):
            return np.where(eps > 0, self.f1 * np.where(eps > 0, eps, 1.0) ** -self.f2
                            * E_psi ** -self.f3, np.inf)

    def coefficient(self, modulus: float | None) -> float:
        """``1 / (f1 |E*|^-f3)``: damage per pass is this times ``E[eps_+^f2]``.

        Parameters
        ----------
        modulus : float
            Asphalt modulus ``|E*|`` [Pa] (required).

        Returns
        -------
        float
            The coefficient [-].

        Raises
        ------
        ValueError
            Without a modulus.

        Examples
        --------
        >>> law = ASPHALT_INSTITUTE_FATIGUE
        >>> bool(np.isclose(law.coefficient(3e9), 1 / float(law.cycles(1.0, 3e9))))
        True
        """
        if modulus is None:
            raise ValueError(f"modulus: the {self.name or 'fatigue'} law needs the asphalt "
                             "modulus |E*| [Pa]")
        E_psi = check_positive("modulus", modulus) / _PA_PER_PSI
        return E_psi ** self.f3 / self.f1


@dataclass(frozen=True)
class RuttingLaw:
    """Subgrade rutting ``N_d = f4 eps_c^-f5`` (``eps_c`` compressive, given positive).

    Parameters
    ----------
    f4, f5 : float
        Published constants (dimensionless strain).
    name : str
        Source of the constants.

    Examples
    --------
    >>> round(float(ASPHALT_INSTITUTE_RUTTING.cycles(200e-6)) / 1e6, 3)    # million
    49.593
    """

    f4: float
    f5: float
    name: str = ""

    @property
    def exponent(self) -> float:
        """Strain exponent ``f5``."""
        return self.f5

    def cycles(self, strain, modulus: float | None = None) -> np.ndarray:
        """Allowable repetitions ``N_d`` at compressive strains ``strain`` [-].

        Parameters
        ----------
        strain : array_like
            Compressive strains [-], given positive.
        modulus : float, optional
            Not used (the signature of every law).

        Returns
        -------
        numpy.ndarray
            Allowable repetitions [-].

        Examples
        --------
        >>> round(float(RuttingLaw(1e-9, 4.0).cycles(1e-3)))       # 1e-9 x 1e12
        1000
        """
        eps = _strain_array(strain)
        with np.errstate(divide="ignore"):
            return np.where(eps > 0, self.f4 * np.where(eps > 0, eps, 1.0) ** -self.f5,
                            np.inf)

    def coefficient(self, modulus: float | None = None) -> float:
        """``1 / f4``: damage per pass is this times ``E[eps_+^f5]``.

        Parameters
        ----------
        modulus : float, optional
            Not used.

        Returns
        -------
        float
            ``1 / f4`` [-].

        Examples
        --------
        >>> round(RuttingLaw(1e-9, 4.0).coefficient())
        1000000000
        """
        return 1.0 / self.f4


ASPHALT_INSTITUTE_FATIGUE = FatigueCrackingLaw(0.0796, 3.291, 0.854,
                                               "Asphalt Institute (1982) fatigue")
SHELL_FATIGUE = FatigueCrackingLaw(0.0685, 5.671, 2.363, "Shell fatigue")
ASPHALT_INSTITUTE_RUTTING = RuttingLaw(1.365e-9, 4.477, "Asphalt Institute (1982) rutting")
SHELL_RUTTING = RuttingLaw(6.15e-7, 4.0, "Shell rutting (50 % reliability)")

_LAWS: dict[str, FatigueCrackingLaw | RuttingLaw] = {
         "asphalt_institute_fatigue": ASPHALT_INSTITUTE_FATIGUE,
         "shell_fatigue": SHELL_FATIGUE,
         "asphalt_institute_rutting": ASPHALT_INSTITUTE_RUTTING,
         "shell_rutting": SHELL_RUTTING,
         "shell_rutting_85": RuttingLaw(1.94e-7, 4.0, "Shell rutting (85 % reliability)"),
         "shell_rutting_95": RuttingLaw(1.05e-7, 4.0, "Shell rutting (95 % reliability)")}


def damage_law(name: str) -> FatigueCrackingLaw | RuttingLaw:
    """A published law by name: ``"asphalt_institute_fatigue"``, ``"shell_fatigue"``,
    ``"asphalt_institute_rutting"``, ``"shell_rutting"`` (50 % reliability),
    ``"shell_rutting_85"``, ``"shell_rutting_95"``.

    Parameters
    ----------
    name : str
        The law's name (case-insensitive).

    Returns
    -------
    FatigueCrackingLaw or RuttingLaw
        The law with its published constants.

    Raises
    ------
    ValueError
        Naming the known laws, for an unknown name.

    Examples
    --------
    >>> law = damage_law("asphalt_institute_fatigue")
    >>> E = 3.0e9                                    # Pa (435 000 psi)
    >>> round(float(law.cycles(200e-6, E)) / 1e6, 3)  # million repetitions
    1.815
    """
    try:
        return _LAWS[str(name).lower()]
    except KeyError:
        raise ValueError(f"name: unknown damage law {name!r}; known: {sorted(_LAWS)}") from None


def _strain_array(strain) -> np.ndarray:
    eps = check_finite_array("strain", strain)
    if np.any(eps < 0):
        raise ValueError(f"strain: must be >= 0 (the damaging sense positive), got min "
                         f"{eps.min()!r}")
    return eps


def expected_damage_per_pass(mean, std, law: FatigueCrackingLaw | RuttingLaw, *,
                             modulus: float | None = None) -> np.ndarray:
    """Expected Miner damage of one load repetition with a Gaussian critical strain.

    Parameters
    ----------
    mean, std : array_like
        Mean and standard deviation of the critical strain [-] at the pass (damaging sense
        positive: tension at the bottom of the asphalt, compression on the subgrade).
    law : FatigueCrackingLaw or RuttingLaw
        E.g. :data:`ASPHALT_INSTITUTE_FATIGUE`.
    modulus : float, optional
        Asphalt modulus ``|E*|`` [Pa] (fatigue laws).

    Returns
    -------
    ndarray
        ``E[eps_+^b] / f`` (``b``, ``f`` of the law).

    Examples
    --------
    Shell's rutting law has ``b = 4``: ``(mu⁴ + 6 mu² s² + 3 s⁴) / f4``:

    >>> mu, s = 300e-6, 60e-6
    >>> d = expected_damage_per_pass(mu, s, SHELL_RUTTING)
    >>> bool(abs(d * SHELL_RUTTING.f4 / (mu**4 + 6 * mu**2 * s**2 + 3 * s**4) - 1) < 1e-9)
    True
    """
    if not isinstance(law, FatigueCrackingLaw | RuttingLaw):
        raise TypeError(f"law: must be a FatigueCrackingLaw or RuttingLaw, got {law!r}")
    return law.coefficient(modulus) * gaussian_positive_moment(mean, std, law.exponent)


def power_law_factor(dlc, exponent: float = 4.0) -> np.ndarray:
    """``E[|P/P0|^n]`` for a Gaussian load with dynamic load coefficient ``dlc = std/P0``:
    the damage amplification of an ``n``-th power law (``1 + 6 s² + 3 s⁴`` for ``n = 4``).

    Parameters
    ----------
    dlc : array_like
        Dynamic load coefficients [-], >= 0.
    exponent : float
        Power of the law.

    Returns
    -------
    numpy.ndarray
        The amplification [-], shape of ``dlc``.

    Examples
    --------
    >>> round(float(power_law_factor(0.2)), 6)        # 1 + 6 (0.04) + 3 (0.0016)
    1.2448
    """
    s = check_finite_array("dlc", dlc)
    if np.any(s < 0):
        raise ValueError(f"dlc: must be >= 0, got min {s.min()!r}")
    return gaussian_abs_moment(1.0, s, exponent)


@dataclass(frozen=True)
class PassDamage:
    """Expected damage of one vehicle pass, wheel by wheel.

    Attributes
    ----------
    law : str
        Name of the damage law.
    wheels : tuple of str
        Wheel names (or indices of the force spectrum).
    x : ndarray (nw,)
        Observation points [m] in the moving frame (under each wheel).
    mean_strain, std_strain : ndarray (nw,)
        Mean and standard deviation of the critical strain under each wheel [-], in the
        law's damaging sense: tension-positive for fatigue cracking, compression-positive
        for rutting on a LayeredPavement.
    per_wheel : ndarray (nw,)
        Expected damage of each wheel's pass.
    static_per_wheel : ndarray (nw,)
        Damage of the mean strains alone (no road roughness).
    load_dlc : ndarray (nw,)
        Dynamic load coefficients ``std(P)/P0`` of the wheel loads.
    exponent : float
        Strain exponent of the law.

    Examples
    --------
    See :func:`pass_damage`.

    >>> import numpy as np, randvib as rv
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    >>> res = rv.analyze(rv.vehicles.quarter_car(), road, 20.0, np.geomspace(0.3, 60, 300))
    >>> beam = rv.pavement.BeamOnFoundation(EI=2e7, m=500.0, k=5e7, c=1e5, fibre=0.1)
    >>> r = pass_damage(beam, res, "asphalt_institute_fatigue", modulus=3e9)
    >>> r.wheels, r.exponent
    (('W',), 3.291)
    """

    law: str
    wheels: tuple
    x: np.ndarray
    mean_strain: np.ndarray
    std_strain: np.ndarray
    per_wheel: np.ndarray
    static_per_wheel: np.ndarray
    load_dlc: np.ndarray
    exponent: float

    @property
    def per_vehicle(self) -> float:
        """Expected damage of one pass of the vehicle (sum over its wheels)."""
        return float(np.sum(self.per_wheel))

    @property
    def passes_to_failure(self) -> float:
        """Expected number of vehicle passes to failure ``1 / per_vehicle``."""
        d = self.per_vehicle
        return np.inf if d == 0 else 1.0 / d

    @property
    def dynamic_factor(self) -> float:
        """Damage of the vehicle over that of its static loads (>= 1 in practice)."""
        return self.per_vehicle / float(np.sum(self.static_per_wheel))

    @property
    def fourth_power_factor(self) -> float:
        """The fourth-power law's amplification ``sum P0_j⁴ (1 + 6 s_j² + 3 s_j⁴) / sum
        P0_j⁴``, weighted by the static damage of each wheel, for comparison with
        :attr:`dynamic_factor`."""
        w = self.static_per_wheel
        return float(np.sum(w * power_law_factor(self.load_dlc, 4.0)) / np.sum(w))


def pass_damage(model, source, law: FatigueCrackingLaw | RuttingLaw | str, *,
                modulus: float | None = None, wheels: Sequence[str] | None = None,
                quantity: str | None = None, speed: float | None = None,
                static_loads=None, offsets=None, n_kappa: int | None = None,
                check: bool = True, layer: int | str | None = None) -> PassDamage:
    """Expected pavement damage per wheel pass and per vehicle under random wheel loads.

    The critical strain under wheel ``j`` is taken in the follow-up frame at the wheel
    (``xi = x_j``), from all the wheels' mean loads and the cross-spectra of their dynamic
    loads (:func:`~randvib.pavement.moving.moving_response`); each wheel is one repetition.

    Parameters
    ----------
    model : BeamOnFoundation or LayeredPavement
        A beam with ``fibre`` (the bottom fibre of the asphalt). A PlateOnFoundation is
        refused: its strain under a point wheel load is infinite in theory.
    source : Analysis or Spectrum
        A vehicle analysis, or a contact-force Spectrum [N²/Hz] with ``static_loads`` [N],
        ``offsets`` [m] and ``speed`` [m/s].
    law : FatigueCrackingLaw, RuttingLaw or str
        See :func:`damage_law`.
    modulus : float, optional
        Asphalt modulus ``|E*|`` [Pa] for fatigue laws.
    wheels : sequence of str, optional
        Wheels of an Analysis that load this pavement line. Default: on a beam (one wheel
        path) the left side, one wheel per axle
        (:func:`~randvib.pavement.moving.track_wheels`, e.g. ``["FL", "RL"]``); on a
        LayeredPavement all.
    quantity : str, optional
        Model quantity giving the critical strain. Default: ``"strain"`` on a beam; on a
        LayeredPavement ``"strain_x"`` for a fatigue law and ``"strain_z"`` for a rutting
        law.
    layer : int or str, optional
        LayeredPavement only: the layer of the critical strain (the bottom of it for
        ``strain_x``/``strain_y``, the top for ``strain_z``). Default: the first layer (the
        asphalt) for a fatigue law, the last (the subgrade) for a rutting law. Its strains
        are tension-positive; a rutting law's damaging sense is compression, so their sign
        is turned for it (the result's ``mean_strain`` is then compression-positive).

    Returns
    -------
    PassDamage

    Examples
    --------
    >>> import numpy as np, randvib as rv
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
    >>> res = rv.analyze(rv.vehicles.quarter_car(), road, 20.0, np.geomspace(0.3, 60, 300))
    >>> beam = rv.pavement.BeamOnFoundation(EI=2e7, m=500.0, k=5e7, c=1e5, fibre=0.1)
    >>> r = pass_damage(beam, res, "asphalt_institute_fatigue", modulus=3e9)
    >>> bool(1.0 < r.dynamic_factor < r.fourth_power_factor)   # b = 3.291 < 4
    True
    """
    if isinstance(model, PlateOnFoundation):
        raise ValueError("model: the strain under a point wheel load on a PlateOnFoundation "
                         "is infinite in theory (it grows as ln(1/r) towards the load); use a "
                         "BeamOnFoundation (finite under a point load) or a LayeredPavement "
                         "(each wheel load spread over its contact area)")
    law = damage_law(law) if isinstance(law, str) else law
    rutting = isinstance(law, RuttingLaw)
    layered = isinstance(model, LayeredPavement)
    if quantity is None:
        quantity = ("strain_z" if rutting else "strain_x") if layered else "strain"
    sense = 1.0
    if layered:
        layer = (len(model.layers) - 1 if rutting else 0) if layer is None else layer
        sense = -1.0 if rutting else 1.0          # (tension + -> compression + for rutting)
    elif layer is not None:
        raise ValueError(f"layer: only a LayeredPavement has layers, got {layer!r}")
    spec, P0, pos, names, v = _wheel_loads(model, source, wheels, static_loads, offsets,
                                           speed)
    mean = np.empty(len(names))
    std = np.empty(len(names))
    xs = pos[:, 0]
    if model.dims == 1:
        r = moving_response(model, spec, xs, speed=v, quantity=quantity, static_loads=P0,
                            offsets=pos, n_kappa=n_kappa, check=check)
        mean[:], std[:] = r.mean, r.std
    else:
        for j, (xj, yj) in enumerate(pos):
            r = moving_response(model, spec, [xj], speed=v, y=yj, quantity=quantity,
                                static_loads=P0, offsets=pos, n_kappa=n_kappa, check=check,
                                layer=layer)
            mean[j], std[j] = sense * r.mean[0], r.std[0]
    var_P = np.array(list(spec.variances(spec.labels, warn=False).values()))
    dlc = np.sqrt(var_P) / P0
    per = expected_damage_per_pass(mean, std, law, modulus=modulus)
    static = expected_damage_per_pass(mean, np.zeros_like(std), law, modulus=modulus)
    return PassDamage(law.name, tuple(names), xs, mean, std, per, static, dlc, law.exponent)


def _wheel_loads(model, source, wheels, static_loads, offsets, speed):
    """(force Spectrum, P0 (N,), positions (N, 2), names, speed) of the loading wheels."""
    if isinstance(source, Spectrum):
        if static_loads is None or offsets is None or speed is None:
            raise ValueError("static_loads, offsets, speed: required with a force Spectrum")
        if wheels is not None:
            raise ValueError("wheels: selects the wheels of an Analysis; a force Spectrum's "
                             "forces all load the pavement (select them from the Spectrum)")
        P0 = check_finite_array("static_loads", np.atleast_1d(static_loads), ndim=1)
        pos = np.asarray(offsets, dtype=float)
        pos = np.column_stack([pos, np.zeros(pos.size)]) if pos.ndim == 1 else pos
        return source, P0, pos, list(source.labels), check_positive("speed", speed)
    vehicle = getattr(source, "vehicle", None)
    if vehicle is None or not isinstance(getattr(source, "spectrum", None), Spectrum):
        raise TypeError(f"source: must be an Analysis or a force Spectrum, got {source!r}")
    names = loading_wheels(vehicle, model, 0.0, wheels)
    spec = source.spectrum.select([f"tire.{w}.force" for w in names])
    by_name = dict(zip(vehicle.wheel_names, vehicle.wheels, strict=True))
    P0 = np.array([vehicle.static_loads[w] for w in names])
    pos = np.array([(by_name[w].x, by_name[w].y) for w in names], dtype=float)
    v = source.speed if speed is None else check_positive("speed", speed)
    return spec, P0, pos, names, v
