"""A seat on a vehicle body: cushion spring–damper, seated mass, optional biodynamic occupant.

ISO 2631-1 evaluates whole-body vibration at the interface between the seat and the occupant
(Griffin's seat pad), not at the floor. :func:`add_seat` adds to an
:class:`~randvib.vehicle.assembly.Assembly` the seat that makes that point a coordinate:

* ``occupant="rigid"``: a seated mass ``mass`` on the cushion (stiffness ``k``, damping
  ``c``) above a floor point; ``seat.accel`` is the acceleration of that mass (the occupant
  moves with the seat surface);
* ``occupant="biodynamic"``: the seated body as an apparent-mass model in the style of
  ISO 5982:2001 [iso5982], which characterises the seated human by the driving-point apparent
  mass it presents to the seat: a fraction ``rigid_fraction`` of the seated mass moves with
  the seat surface (with the seat pan's own mass ``pan_mass``), the rest rides on a
  spring–damper of natural frequency ``occupant_frequency`` and damping ratio
  ``occupant_damping`` — the single-degree-of-freedom form with which Fairley & Griffin
  (1989) [fairley1989] fitted the vertical apparent mass of seated subjects, whose principal
  resonance lies near 5 Hz. ``seat.accel`` is then the acceleration of the seat surface (the
  pan), where ISO 2631-1 measures, and ``occupant.accel`` that of the moving part of the body.

The floor point is named ``seat_floor`` (outputs ``seat_floor.accel`` ...), the cushion
travel is the output ``seat.cushion`` [m] and the occupant's relative motion
``occupant.travel`` [m].
"""

from __future__ import annotations

import numpy as np

from .._validate import check_nonnegative, check_positive

__all__ = ["OCCUPANTS", "add_seat", "apparent_mass"]

#: Occupant models of :func:`add_seat`.
OCCUPANTS = ("rigid", "biodynamic")


def add_seat(asm, floor, *, k: float, c: float, mass: float = 60.0, occupant: str = "rigid",
             pan_mass: float = 3.0, rigid_fraction: float = 0.12,
             occupant_frequency: float = 5.0, occupant_damping: float = 0.5) -> None:
    """Add a seat (cushion, seated mass, optional biodynamic occupant) to ``asm``.

    Parameters
    ----------
    asm : Assembly
        The vehicle being built (its bodies and the floor point must exist).
    floor : tuple or str
        Where the seat is mounted: ``(body, x, y)`` [m] or a point name.
    k, c : float
        Cushion stiffness [N/m] (> 0) and damping [N s/m] (>= 0), between the floor point and
        the seat surface.
    mass : float
        Seated mass carried by the cushion [kg] (> 0). Default 60 kg: about 80 % of a 75 kg
        occupant (the feet carry the rest) — an assumption.
    occupant : {"rigid", "biodynamic"}
        See the module docstring.
    pan_mass : float
        Biodynamic occupant: the seat pan and cushion top that move with the seat surface
        [kg] (> 0).
    rigid_fraction : float
        Biodynamic occupant: share of ``mass`` that moves with the seat surface, in [0, 1).
    occupant_frequency : float
        Biodynamic occupant: natural frequency of the moving part on the seat surface [Hz].
    occupant_damping : float
        Biodynamic occupant: its damping ratio.

    Examples
    --------
    >>> from randvib.vehicle.assembly import Assembly
    >>> asm = Assembly("quarter car with a seat")
    >>> asm.add_body("body", mass=400.0)
    >>> asm.add_body("wheel.W", mass=40.0)
    >>> asm.add_spring_damper("stroke.W", "body", "wheel.W", k=20e3, c=1.5e3)
    >>> asm.add_tire("W", "wheel.W", k=200e3)
    >>> add_seat(asm, ("body", 0.0, 0.0), k=30e3, c=600.0, mass=60.0)
    >>> car = asm.build()
    >>> car.dofs, "seat.accel" in car.outputs, "seat_floor.accel" in car.outputs
    (('body.z', 'wheel.W.z', 'seat.z'), True, True)
    """
    if occupant not in OCCUPANTS:
        raise ValueError(f"occupant: must be one of {OCCUPANTS}, got {occupant!r}")
    check_positive("seat k", k)
    check_nonnegative("seat c", c)
    mass = check_positive("seat mass", mass)
    asm.add_point("seat_floor", *_floor(asm, floor))
    if occupant == "rigid":
        asm.add_body("seat", mass=mass)
        asm.add_spring_damper("seat.cushion", "seat", "seat_floor", k=k, c=c)
        return
    share = float(rigid_fraction)
    if not 0.0 <= share < 1.0:
        raise ValueError(f"rigid_fraction: must be in [0, 1), got {rigid_fraction!r}")
    moving = (1.0 - share) * mass
    wn = 2.0 * np.pi * check_positive("occupant_frequency", occupant_frequency)
    zeta = check_nonnegative("occupant_damping", occupant_damping)
    asm.add_body("seat", mass=check_positive("pan_mass", pan_mass) + share * mass)
    asm.add_spring_damper("seat.cushion", "seat", "seat_floor", k=k, c=c)
    asm.add_body("occupant", mass=moving)
    asm.add_spring_damper("occupant.travel", "occupant", "seat", k=moving * wn ** 2,
                          c=2.0 * zeta * moving * wn)


def _floor(asm, floor) -> tuple[str, float, float]:
    if isinstance(floor, str):
        if floor not in asm.points:
            raise ValueError(f"floor: unknown point {floor!r}; points are {list(asm.points)}")
        return asm.points[floor]
    try:
        body, x, y = floor
    except (TypeError, ValueError):
        raise ValueError(f"floor: expected (body, x, y) or a point name, got {floor!r}") \
            from None
    return str(body), float(x), float(y)


def apparent_mass(f, *, mass: float = 60.0, pan_mass: float = 3.0,
                  rigid_fraction: float = 0.12, occupant_frequency: float = 5.0,
                  occupant_damping: float = 0.5) -> np.ndarray:
    """Driving-point apparent mass [kg] of the seat surface with the biodynamic occupant.

    ``M(w) = m_0 + m_1 (k + i w c) / (k - w² m_1 + i w c)`` with ``m_0`` the pan and rigid
    share and ``m_1`` the moving part (the force the surface needs per unit acceleration).

    Examples
    --------
    >>> import numpy as np
    >>> m = apparent_mass(np.array([0.01, 5.0, 40.0]))
    >>> [round(float(x), 1) for x in np.abs(m)]     # static mass, resonance, high frequency
    [63.0, 82.2, 12.2]
    """
    w = 2.0 * np.pi * np.asarray(f, dtype=float)
    share = float(rigid_fraction)
    m1 = (1.0 - share) * mass
    wn = 2.0 * np.pi * occupant_frequency
    k, c = m1 * wn ** 2, 2.0 * occupant_damping * m1 * wn
    return pan_mass + share * mass + m1 * (k + 1j * w * c) / (k - w ** 2 * m1 + 1j * w * c)
