"""Published layered pavement structures.

References
----------
* The heavy vehicle–pavement paper [elevendof], Appendix B, Table A2 (layers) and §4.1,
  Table 1 (deflections of its finite-element model, fixed at the bottom of the subgrade).
* Levenberg (2016) [levenberg2016]: the three-layer structure of its ELLEA1/ELLVA1 examples
  and the asphalt creep compliance of the latter, used again by Skar & Andersen (2020)
  [skar2020].
"""

from __future__ import annotations

from .materials import PowerLawCreep
from .model import Layer, LayeredPavement

__all__ = ["heavy_vehicle_paper_structure", "three_layer_asphalt"]

_MPA = 1e6


def heavy_vehicle_paper_structure(loss_factor: float = 0.05, footprint=0.15,
                                  ) -> LayeredPavement:
    """The seven-layer structure of Table A2 of the heavy vehicle–pavement paper [elevendof], on
    bedrock at the bottom of the 3 m subgrade (the paper's finite-element model is fixed
    there; its Table 1 gives 0 deflection at that depth).

    ========================================  ======  =======  =====  ===========
    layer                                     h [cm]  E [MPa]  nu     rho [kg/m³]
    ========================================  ======  =======  =====  ===========
    SAC-16 (surface course)                   5       1400     0.25   2500
    AC-20                                     6       1200     0.25   2500
    AC-25                                     7       1000     0.25   2500
    6 % cement-stabilized macadam (base)      20      1000     0.25   2400
    5 % cement-stabilized macadam (subbase)   20      900      0.25   2400
    4 % cement-stabilized macadam (bed)       20      600      0.25   2300
    subgrade                                  300     60       0.40   1900
    ========================================  ======  =======  =====  ===========

    Parameters
    ----------
    loss_factor : float
        Hysteretic loss factor given to every layer [-]. Not in the paper (its table is
        elastic); the static response does not depend on it, dynamic analyses need some
        (0 reproduces the table exactly).
    footprint : float or footprint
        Tire footprint for moving loads (radius [m] or a footprint object).

    Returns
    -------
    LayeredPavement
        Seven bonded layers on bedrock.

    References
    ----------
    The heavy vehicle–pavement paper [elevendof], Appendix B, Table A2.

    Examples
    --------
    >>> pav = heavy_vehicle_paper_structure()
    >>> pav.n_layers, round(pav.total_thickness, 2), pav.bedrock
    (7, 3.78, True)
    """
    rows = [("SAC-16", 0.05, 1400, 0.25, 2500), ("AC-20", 0.06, 1200, 0.25, 2500),
            ("AC-25", 0.07, 1000, 0.25, 2500), ("base", 0.20, 1000, 0.25, 2400),
            ("subbase", 0.20, 900, 0.25, 2400), ("bed", 0.20, 600, 0.25, 2300),
            ("subgrade", 3.00, 60, 0.40, 1900)]
    layers = [Layer(E * _MPA, nu, thickness=h, density=rho, loss_factor=loss_factor,
                    name=name) for name, h, E, nu, rho in rows]
    return LayeredPavement(layers, interface="bonded", bedrock=True, footprint=footprint)


def three_layer_asphalt(viscoelastic: bool = False, soil_loss_factor: float = 0.05,
                        asphalt_loss_factor: float = 0.1, footprint=0.15) -> LayeredPavement:
    """A typical three-layer asphalt pavement: the structure of Levenberg's ELLEA1/ELLVA1
    examples (Levenberg (2016) [levenberg2016]; also ALVA's validation cases).

    * asphalt concrete, 150 mm, ``nu = 0.30``: ``E = 3000 MPa`` (the elastic example) or,
      with ``viscoelastic=True``, the creep compliance
      ``D(t) = D0 + (D_inf - D0) / (1 + (tau / t)^n)`` with ``D0 = 2.5e-5 /MPa``,
      ``D_inf = 1e-2 /MPa``, ``n = 0.35``, ``tau = 1000 s``;
    * granular base, 600 mm, ``E = 200 MPa``, ``nu = 0.35``;
    * subgrade half-space, ``E = 40 MPa``, ``nu = 0.40``.

    The densities (2350, 2000, 1800 kg/m³) and the hysteretic loss factors are not part of
    the source (typical values, needed for the dynamic response). The viscoelastic asphalt
    creeps over many decades of time: a moving load leaves a long creep wake behind it,
    which makes the moving-frame quadrature about three times as costly and may need
    finer settings far behind the wheels.

    Parameters
    ----------
    viscoelastic : bool
        Asphalt from the creep compliance above instead of 3000 MPa with a loss factor.
    soil_loss_factor : float
        Hysteretic loss factor of the base and the subgrade [-].
    asphalt_loss_factor : float
        Hysteretic loss factor of the elastic asphalt [-] (not used if viscoelastic).
    footprint : float or footprint
        Tire footprint for moving loads.

    Returns
    -------
    LayeredPavement
        Asphalt and base on a subgrade half-space.

    References
    ----------
    Levenberg (2016) [levenberg2016].

    Examples
    --------
    >>> pav = three_layer_asphalt()
    >>> [layer.name for layer in pav.layers], round(pav.layers[0].E / 1e6, 1)
    (['AC', 'base', 'subgrade'], 3000.0)
    >>> round(three_layer_asphalt(viscoelastic=True).layers[0].E / 1e6, 1)  # relaxed
    100.0
    """
    if viscoelastic:
        ac = Layer(PowerLawCreep(D0=2.5e-5 / _MPA, D_inf=1e-2 / _MPA, n=0.35, tau=1e3), 0.30,
                   thickness=0.15, density=2350.0, name="AC")
    else:
        ac = Layer(3000 * _MPA, 0.30, thickness=0.15, density=2350.0,
                   loss_factor=asphalt_loss_factor, name="AC")
    layers = [ac,
              Layer(200 * _MPA, 0.35, thickness=0.60, density=2000.0,
                    loss_factor=soil_loss_factor, name="base"),
              Layer(40 * _MPA, 0.40, density=1800.0, loss_factor=soil_loss_factor,
                    name="subgrade")]
    return LayeredPavement(layers, footprint=footprint)
