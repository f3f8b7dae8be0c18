"""Library of vehicle models assembled from documented parameter sets (SI units throughout).

Each function returns a :class:`~randvib.vehicle.model.VehicleModel` built with
:class:`~randvib.vehicle.assembly.Assembly`; ``vehicle.parameters`` records the values used.
Where a paper's table is incomplete or ambiguous, the reading is stated in the docstring.

Every library function also has an ``.assembly(**params)`` twin that returns the
:class:`~randvib.vehicle.assembly.Assembly` *before* it is built, so that a model can be
extended (a seat, a cab on its mounts, an engine on its mounts) and then built::

    def car_with_engine(**params):
        asm = rv.vehicles.passenger_car.assembly(**params)
        asm.add_body("engine", mass=180.0, x=1.3)
        asm.add_spring_damper("engine.mount", "engine", ("body", 1.3, 0.0), k=3e5, c=1.5e3)
        return asm.build()

(a module-level function like this one is a factory :func:`randvib.sweep` and
:class:`randvib.Evaluator` accept).
"""

from __future__ import annotations

import functools
import inspect

from .._validate import check_positive
from .assembly import G_ACCEL, Assembly
from .model import VehicleModel
from .seat import add_seat

__all__ = [
    "MODELS",
    "full_car",
    "half_car",
    "passenger_car",
    "quarter_car",
    "tandem_truck",
    "walking_beam",
]

TONNE_FORCE_PER_M = 1000.0 * G_ACCEL  # 1 t/m = 9806.65 N/m (the units of Kim et al. 1997)


#: Lengths of the library models' geometry [m]: each must be > 0 (a negative ``a`` put the
#: body behind its rear axle, a negative track mirrored the wheels).
_LENGTHS = frozenset({"a", "b", "track_f", "track_r", "damper_track_f", "damper_track_r",
                      "s", "wheelbase", "tandem_spread", "spring_track"})


def library_model(assemble):
    """Turn ``assemble(**params) -> Assembly`` into a library function.

    The function returned builds the model (recording its parameters, defaults included, and
    itself as the factory, so that :meth:`VehicleModel.replace` works) and keeps
    ``assemble`` as its ``.assembly`` attribute."""
    signature = inspect.signature(assemble)

    @functools.wraps(assemble)
    def build(*args, **kwargs) -> VehicleModel:
        bound = signature.bind(*args, **kwargs)
        bound.apply_defaults()
        for name in _LENGTHS & set(bound.arguments):   # (before the assembly's own checks,
            value = bound.arguments[name]              # which would blame a tire's load)
            if value is not None:
                check_positive(name, value)
        asm = assemble(*bound.args, **bound.kwargs)
        return asm.build(parameters=dict(bound.arguments), factory=build)

    build.__annotations__ = {**assemble.__annotations__, "return": VehicleModel}
    build.assembly = assemble
    return build


@library_model
def quarter_car(ms: float = 4450.0, mu: float = 550.0, ks: float = 1000e3, cs: float = 15e3,
                kt: float = 1750e3, ct: float = 2e3) -> Assembly:
    """2-DOF quarter car (Xia et al. 2015, eq. 1–2 [xia2015]); wheel tag ``W``.

    Defaults are Xia et al.'s truck: sprung mass ``ms`` 4450 kg, unsprung ``mu`` 550 kg,
    suspension ``ks`` 1000 kN/m and ``cs`` 15 kN·s/m, tire ``kt`` 1750 kN/m and ``ct``
    2 kN·s/m.

    Outputs: ``body.disp/vel/accel``, ``wheel.W.disp/vel/accel``, ``stroke.W``,
    ``tire.W.force`` [N], ``tire.W.rel_load``, ``tire.W.deflection``.

    Parameters
    ----------
    ms, mu : float
        Sprung and unsprung mass [kg].
    ks, cs : float
        Suspension stiffness [N/m] and damping [N s/m].
    kt, ct : float
        Tire stiffness [N/m] and damping [N s/m].

    Returns
    -------
    VehicleModel
        The built model (``vehicle.parameters`` records the arguments, defaults included);
        ``quarter_car.assembly(...)`` takes the same arguments and returns the
        :class:`~randvib.vehicle.assembly.Assembly` before it is built.

    Examples
    --------
    >>> car = quarter_car()
    >>> round(car.static_loads["W"] / 1e3, 2)       # (ms + mu) g [kN]
    49.03
    >>> [round(float(f), 2) for f in car.modes().frequency_hz]   # body, wheel hop [Hz]
    [1.89, 11.31]
    """
    asm = Assembly("quarter car", description="2-DOF quarter car, truck parameters of Xia et "
                                              "al. (2015)")
    asm.add_body("body", mass=ms)
    asm.add_body("wheel.W", mass=mu)
    asm.add_spring_damper("stroke.W", "body", "wheel.W", k=ks, c=cs)
    asm.add_tire("W", "wheel.W", k=kt, c=ct)
    return asm


@library_model
def half_car(ms: float = 1200.0, Iy: float = 2100.0, a: float = 1.2, b: float = 1.5,
             muf: float = 80.0, mur: float = 70.0, ksf: float = 40e3, ksr: float = 35e3,
             csf: float = 3.0e3, csr: float = 2.8e3, ktf: float = 400e3, ktr: float = 400e3,
             ctf: float = 0.0, ctr: float = 0.0) -> Assembly:
    """4-DOF pitch-plane ("bicycle") car: body heave and pitch, front and rear wheel hop.

    Wheel tags ``F`` (at ``x = a``) and ``R`` (at ``x = -b``) [m]. Both wheels of an axle are
    lumped, so masses, stiffnesses and damping are per axle. Defaults: a generic mid-size
    passenger car (body 1200 kg, pitch inertia 2100 kg·m², unsprung 80/70 kg, springs
    40/35 kN/m, dampers 3.0/2.8 kN·s/m, tires 400 kN/m per axle) — textbook-typical values,
    not from a paper.

    Outputs include ``body.accel``, ``body.pitch_accel``, ``stroke.F``, ``tire.R.force``.

    Parameters
    ----------
    ms : float
        Body mass [kg].
    Iy : float
        Body pitch inertia about the CG [kg m²].
    a, b : float
        CG to the front and to the rear axle [m].
    muf, mur : float
        Unsprung mass of the front and rear axle [kg].
    ksf, ksr, csf, csr : float
        Suspension stiffness [N/m] and damping [N s/m] per axle, front and rear.
    ktf, ktr, ctf, ctr : float
        Tire stiffness [N/m] and damping [N s/m] per axle, front and rear.

    Returns
    -------
    VehicleModel
        The built model (``vehicle.parameters`` records the arguments, defaults included);
        ``half_car.assembly(...)`` takes the same arguments and returns the
        :class:`~randvib.vehicle.assembly.Assembly` before it is built.

    Examples
    --------
    The static axle loads follow the lever rule, ``P_F = (ms b / (a + b) + muf) g``:

    >>> car = half_car()
    >>> car.dofs
    ('body.z', 'body.pitch', 'wheel.F.z', 'wheel.R.z')
    >>> round(car.static_loads["F"], 3), round((1200.0 * 1.5 / 2.7 + 80.0) * 9.80665, 3)
    (7322.299, 7322.299)
    """
    asm = Assembly("half car", description="4-DOF half car (pitch plane)")
    asm.add_body("body", mass=ms, pitch_inertia=Iy)
    for tag, x, mu, ks, cs, kt, ct in (("F", a, muf, ksf, csf, ktf, ctf),
                                       ("R", -b, mur, ksr, csr, ktr, ctr)):
        asm.add_body(f"wheel.{tag}", mass=mu, x=x)
        asm.add_spring_damper(f"stroke.{tag}", ("body", x, 0.0), f"wheel.{tag}", k=ks, c=cs)
        asm.add_tire(tag, f"wheel.{tag}", k=kt, c=ct)
    return asm


_TABLE_A1_FRONT_TIRE_K = 2400e3


_CAR_PARAMETERS_DOC = """
    Parameters
    ----------
    ms : float
        Body (sprung) mass [kg].
    Ix, Iy : float
        Body roll and pitch inertia about the CG [kg m²].
    muf, mur : float
        Unsprung mass per corner, front and rear [kg].
    ksf, ksr, csf, csr : float
        Suspension spring [N/m] and damper [N s/m] rates per corner, front and rear (the
        wheel rates when the motion ratio is 1).
    ktf, ktr, ctf, ctr : float
        Tire stiffness [N/m] and damping [N s/m] per corner, front and rear.
    a, b : float
        CG to the front and to the rear axle [m].
    track_f, track_r : float
        Front and rear track [m].
    damper_track_f, damper_track_r : float, optional
        Lateral spacing of the dampers [m] (None: at the springs).
    seat : (float, float) or None
        Driver-seat position ``(x, y)`` on the body from the CG [m] (None: no seat).
    mrf, mrr : float
        Motion ratios [-] (spring and damper travel per unit of wheel travel) of the front
        and rear springs and dampers: the wheel rates are ``ks MR²`` and ``cs MR²``
        (``ks``, ``cs`` are then the rates of the spring and damper themselves). Like the
        bars and the seat cushion below, an optional element: the defaults leave the model
        as published.
    karf, karr : float, optional
        Anti-roll bars [N m/rad] between the two wheels of the front and rear axle (None:
        none), each adding its rate to the axle's roll stiffness with the wheels held
        (:meth:`~randvib.vehicle.assembly.Assembly.add_anti_roll_bar`).
    seat_k, seat_c : float, optional
        A seat cushion [N/m, N s/m] at the ``seat`` floor point
        (:func:`~randvib.vehicle.seat.add_seat`). ``seat.accel`` is then the seat surface,
        ``seat_floor.accel`` the floor point. Without ``seat_k`` the ``seat`` point is on
        the floor.
    seat_mass : float
        Seated mass on the cushion [kg]; it adds to the static wheel loads.
    occupant : {"rigid", "biodynamic"}
        ``"rigid"``: the seated mass moves with the cushion; ``"biodynamic"``: an
        apparent-mass occupant in the style of ISO 5982:2001 [iso5982].
"""


def _car_extras(asm, a, b, track_f, track_r, karf, karr, seat, seat_k, seat_c, seat_mass,
                occupant) -> None:
    """Anti-roll bars and the seat of :func:`full_car` (the body and wheels exist)."""
    for axle, x, track, k in (("F", a, track_f, karf), ("R", -b, track_r, karr)):
        if k is not None:
            asm.add_anti_roll_bar(f"arb.{axle}", (("body", x, track / 2), f"wheel.{axle}L"),
                                  (("body", x, -track / 2), f"wheel.{axle}R"), k=k)
    if seat is None:
        if seat_k is not None:
            raise ValueError("seat_k: a seat cushion needs the seat position (seat=(x, y))")
        return
    if seat_k is None:
        asm.add_point("seat", "body", float(seat[0]), float(seat[1]))
        return
    if seat_c is None:
        raise ValueError("seat_c: give the cushion damping [N s/m] with seat_k")
    add_seat(asm, ("body", float(seat[0]), float(seat[1])), k=seat_k, c=seat_c,
             mass=seat_mass, occupant=occupant)


@library_model
def full_car(ms: float = 180e3 / G_ACCEL, Ix: float = 7_200.0, Iy: float = 20_000.0,
             muf: float = (3.85e3 / 2 + 0.15e3) / G_ACCEL,
             mur: float = (15.55e3 / 2 + 0.15e3) / G_ACCEL,
             ksf: float = 1200e3, ksr: float = 4800e3, csf: float = 5e3, csr: float = 20e3,
             ktf: float = _TABLE_A1_FRONT_TIRE_K, ktr: float = 9600e3, ctf: float = 6e3,
             ctr: float = 24e3, a: float = 2.5, b: float = 1.5, track_f: float = 1.8,
             track_r: float = 1.8, damper_track_f: float | None = None,
             damper_track_r: float | None = None,
             seat: tuple[float, float] | None = (2.0, 0.5), mrf: float = 1.0,
             mrr: float = 1.0, karf: float | None = None, karr: float | None = None,
             seat_k: float | None = None, seat_c: float | None = None,
             seat_mass: float = 60.0, occupant: str = "rigid") -> Assembly:
    """7-DOF full vehicle: body heave, pitch, roll and four wheel hops (the eleven-DOF
    vehicle–pavement paper [elevendof]; Chen et al. 2019 [chen2019]).

    Wheel tags ``FL FR RL RR`` at ``x = a`` (front) / ``-b`` (rear) and ``y = +-track/2``
    (left +). Per-corner springs ``ks*``, dampers ``cs*`` (optionally at their own lateral
    spacing ``damper_track_*``, as in Chen et al.'s C matrix with ``Ld1, Ld2``), tires ``kt*``,
    ``ct*``; ``seat`` is a driver-seat point ``(x, y)`` on the body [m] (``None`` to omit),
    giving ``seat.accel``.

    Defaults: Table A1 of the eleven-DOF paper (a heavy vehicle of 200 kN). Reading of the
    table:

    * masses are printed as weights in kN: body 180 kN -> 18 355 kg; the unsprung weights
      3.85 kN (front) and 15.55 kN (rear) are per axle and split between its two wheels, each
      wheel adding its own 0.15 kN ("wheel weight"): 211.6 kg front, 808.1 kg rear per
      corner. With this reading the weights add up to the table's net weight G = 200 kN.
    * inertias are printed in "kN·m²"; read as kg·m² (a weight reading would give a 10 m
      radius of gyration for an 18 t body). The table calls 20 000 the "x-axis" inertia, but
      the paper's own mass matrix (eq. 21) applies it to psi, which its stiffness matrix
      couples with the axle distances lambda1, lambda2 — the pitch. In ISO 8855 axes (x
      forward) that is ``Iy = 20 000`` (pitch) and ``Ix = 7 200`` (roll).
    * springs, dampers and tires are per corner (the paper's eq. 1–7 index them per corner).
    * the front tire stiffness is missing from the table. **Assumption**: 2400 kN/m, a quarter
      of the rear 9600 kN/m, the front/rear ratio that every other pair in the table has
      (1200/4800, 5/20, 6/24).
    * lambda1 = 2.5 m, lambda2 = 1.5 m, lambda3 = lambda4 = 0.9 m (track 1.8 m).
    {parameters}
    Returns
    -------
    VehicleModel
        The built model (``vehicle.parameters`` records the arguments, defaults included);
        ``full_car.assembly(...)`` takes the same arguments and returns the
        :class:`~randvib.vehicle.assembly.Assembly` before it is built.

    Examples
    --------
    >>> car = full_car()
    >>> round(sum(car.static_loads.values()) / 1e3, 3)   # = G of Table A1 [kN]
    200.0
    """
    asm = Assembly("full car (7 DOF)", description="7-DOF full vehicle, Table A1 of the "
                                                   "eleven-DOF vehicle–pavement paper")
    asm.add_body("body", mass=ms, pitch_inertia=Iy, roll_inertia=Ix)
    corners = (("FL", a, track_f / 2, damper_track_f), ("FR", a, -track_f / 2, damper_track_f),
               ("RL", -b, track_r / 2, damper_track_r), ("RR", -b, -track_r / 2,
                                                          damper_track_r))
    for tag, x, y, dtrack in corners:
        front = tag[0] == "F"
        asm.add_body(f"wheel.{tag}", mass=muf if front else mur, x=x, y=y)
        ks, cs, mr = (ksf, csf, mrf) if front else (ksr, csr, mrr)
        if dtrack is None:
            asm.add_spring_damper(f"stroke.{tag}", ("body", x, y), f"wheel.{tag}", k=ks, c=cs,
                                  motion_ratio=mr)
        else:
            yd = (dtrack / 2) * (1 if y > 0 else -1)
            asm.add_spring_damper(f"stroke.{tag}", ("body", x, y), f"wheel.{tag}", k=ks,
                                  motion_ratio=mr)
            asm.add_spring_damper(f"damper.{tag}", ("body", x, yd), f"wheel.{tag}", k=0.0, c=cs,
                                  motion_ratio=mr)
        asm.add_tire(tag, f"wheel.{tag}", k=ktf if front else ktr, c=ctf if front else ctr)
    _car_extras(asm, a, b, track_f, track_r, karf, karr, seat, seat_k, seat_c, seat_mass,
                occupant)
    return asm


@library_model
def passenger_car(ms: float = 1460.0, Ix: float = 460.0, Iy: float = 2460.0,
                  muf: float = 40.0, mur: float = 35.5, ksf: float = 19960.0,
                  ksr: float = 17500.0, csf: float = 1290.0, csr: float = 1620.0,
                  ktf: float = 175500.0, ktr: float = 175500.0, ctf: float = 0.0,
                  ctr: float = 0.0, a: float = 1.011, b: float = 1.803,
                  track_f: float = 1.522, track_r: float = 1.510,
                  seat: tuple[float, float] | None = (0.1, 0.37), mrf: float = 1.0,
                  mrr: float = 1.0, karf: float | None = None, karr: float | None = None,
                  seat_k: float | None = None, seat_c: float | None = None,
                  seat_mass: float = 60.0, occupant: str = "rigid") -> Assembly:
    """7-DOF passenger car of Ikenaga et al. (2000) [ikenaga2000]; wheel tags ``FL FR RL RR``.

    The same 7-DOF layout as :func:`full_car` (body heave, pitch, roll; four wheel hops),
    with the mid-size sedan of Ikenaga et al.: body 1460 kg, roll and pitch inertia 460 and
    2460 kg·m², unsprung 40 kg front and 35.5 kg rear per corner, springs 19.96 / 17.5 kN/m
    and dampers 1.29 / 1.62 kN·s/m per corner, tires 175.5 kN/m, CG 1.011 m behind the front
    axle and 1.803 m ahead of the rear one, tracks 1.522 / 1.510 m. Body modes near 1.0 Hz
    (front) and 1.2 Hz (rear), wheel hop near 11 Hz.

    ``seat`` is the driver's seat position on the body, ``(x, y)`` [m] from the CG (forward,
    left): an **assumption** (the paper gives none) of a left-hand-drive driver near the CG;
    ``None`` omits it. Without ``seat_k`` it is a floor point; with ``seat_k`` and ``seat_c``
    a cushion and seated mass stand on it (below).
    {parameters}
    Returns
    -------
    VehicleModel
        The built model (``vehicle.parameters`` records the arguments, defaults included);
        ``passenger_car.assembly(...)`` takes the same arguments and returns the
        :class:`~randvib.vehicle.assembly.Assembly` before it is built.

    Examples
    --------
    >>> car = passenger_car()
    >>> round(sum(car.static_loads.values()) / 9.80665)     # total mass [kg]
    1611
    >>> seated = passenger_car(seat_k=40e3, seat_c=800.0, seat_mass=60.0)
    >>> round(sum(seated.static_loads.values()) / 9.80665), seated.dofs[-1]
    (1671, 'seat.z')
    """
    asm = full_car.assembly(ms=ms, Ix=Ix, Iy=Iy, muf=muf, mur=mur, ksf=ksf, ksr=ksr, csf=csf,
                            csr=csr, ktf=ktf, ktr=ktr, ctf=ctf, ctr=ctr, a=a, b=b,
                            track_f=track_f, track_r=track_r, seat=seat, mrf=mrf, mrr=mrr,
                            karf=karf, karr=karr, seat_k=seat_k, seat_c=seat_c,
                            seat_mass=seat_mass, occupant=occupant)
    asm.name = "passenger car (7 DOF)"
    asm.description = "7-DOF passenger car, Ikenaga et al. (2000)"
    return asm


for _car in (full_car, passenger_car):
    _car.__doc__ = _car.assembly.__doc__ = _car.__doc__.replace("{parameters}",
                                                                _CAR_PARAMETERS_DOC)


@library_model
def walking_beam(m1: float = 1100.0, m2: float = 3900.0, I: float = 465.0, s: float = 1.30,  # noqa: E741
                 a1: float = 0.5, a2: float = 0.5, k1: float = 1.75e6, k2: float = 1.75e6,
                 k3: float = 1.0e6, c1: float = 2.0e3, c2: float = 2.0e3,
                 c3: float = 15.0e3) -> Assembly:
    """Walking-beam suspension of Sun (2013) §3.3.3, Fig. 10, Table 2 [sun2013]; wheel tags
    ``L R``.

    A sprung mass ``m2`` (heave) on one spring–damper ``k3, c3`` to an unsprung beam of mass
    ``m1`` and roll inertia ``I`` (heave and roll), which carries the right tire (``k1, c1``)
    and the left tire (``k2, c2``) at the ends of its effective width ``s`` [m]. The suspension
    acts at the point a fraction ``a1`` of ``s`` from the right tire (``a1 + a2 = 1``), the
    point whose height is ``a2 y1 + a1 y2`` in the paper's coordinates. Defaults are the
    paper's: m1 1100 kg, m2 3900 kg, I 465 kg·m², s 1.30 m, a1 = a2 = 0.5, k1 = k2 =
    1.75 MN/m (printed "MN/s"), k3 1.0 MN/m, c3 15 kN·s/m, c1 = c2 = 2 kN·s/m.

    Outputs include ``body.accel``, ``axle.roll_accel``, ``stroke``, ``tire.L.force``,
    ``tire.R.force``.

    Parameters
    ----------
    m1 : float
        Beam (unsprung) mass [kg].
    m2 : float
        Sprung mass [kg].
    I : float
        Roll inertia of the beam about its centre [kg m²].
    s : float
        Effective width of the beam, tire to tire [m].
    a1, a2 : float
        Fractions [-] of ``s`` from the right and from the left tire to the suspension point
        (``a1 + a2 = 1``).
    k1, k2, k3 : float
        Right tire, left tire and suspension stiffness [N/m].
    c1, c2, c3 : float
        Right tire, left tire and suspension damping [N s/m].

    Returns
    -------
    VehicleModel
        The built model (``vehicle.parameters`` records the arguments, defaults included);
        ``walking_beam.assembly(...)`` takes the same arguments and returns the
        :class:`~randvib.vehicle.assembly.Assembly` before it is built.

    Raises
    ------
    ValueError
        If ``a1 + a2`` is not 1.

    Examples
    --------
    The suspension a fraction ``a1`` of the width from the right tire: the left tire carries
    ``a1`` of the weight ``(m1 + m2) g``, the right one ``a2``:

    >>> car = walking_beam(a1=0.3, a2=0.7)
    >>> car.dofs
    ('body.z', 'axle.z', 'axle.roll')
    >>> round(car.static_loads["L"], 3), round(0.3 * 5000.0 * 9.80665, 3)
    (14709.975, 14709.975)
    """
    if abs(a1 + a2 - 1.0) > 1e-9:
        raise ValueError(f"a1, a2: must add up to 1, got a1={a1!r}, a2={a2!r}")
    asm = Assembly("walking beam", description="walking-beam suspension, Sun (2013) Table 2")
    asm.add_body("body", mass=m2)
    asm.add_body("axle", mass=m1, roll_inertia=I)
    asm.add_spring_damper("stroke", "body", "axle", k=k3, c=c3)
    asm.add_tire("L", ("axle", 0.0, a2 * s), k=k2, c=c2)
    asm.add_tire("R", ("axle", 0.0, -a1 * s), k=k1, c=c1)
    return asm


@library_model
def tandem_truck(total_mass: float = 19.47e3, m_tire_front: float = 250.0,
                 m_tire_rear: float = 187.5, ksf: float = 161 * TONNE_FORCE_PER_M,
                 ksr: float = 482 * TONNE_FORCE_PER_M, ktf: float = 321 * TONNE_FORCE_PER_M,
                 ktr: float = 482 * TONNE_FORCE_PER_M, csf: float = 1.14 * TONNE_FORCE_PER_M,
                 csr: float = 3.41 * TONNE_FORCE_PER_M, ctf: float = 1.36 * TONNE_FORCE_PER_M,
                 ctr: float = 1.02 * TONNE_FORCE_PER_M, wheelbase: float = 4.0,
                 front_share: float = 0.30, tandem_spread: float = 1.30,
                 track_f: float = 2.0, track_r: float = 1.8, spring_track: float = 1.0,
                 body_pitch_gyration: float = 1.8, body_roll_gyration: float = 0.8,
                 axle_roll_gyration: float = 0.8) -> Assembly:
    """8-DOF three-axle dump truck with a rear tandem bogie (Kim, Kawatani & Lee 1997 [kim1997]).

    Coordinates: body heave, pitch, roll; front axle heave and roll (tramp); rear bogie heave,
    pitch (windup) and roll (tramp) — their eq. 13–20. Wheel tags ``1L 1R`` (front axle),
    ``2L 2R`` and ``3L 3R`` (front and rear axle of the bogie).

    Table 2 values (converted from t, t/m and t·s/m with g = 9.80665 m/s²): total mass
    19.47 t; unsprung mass per tire 0.25 t front, 0.1875 t rear (the bogie carries four);
    springs per side 161 t/m front, 482 t/m rear; tires 321 t/m front, 482 t/m rear per tire;
    suspension damping 1.14 / 3.41 t·s/m; tire damping 1.36 / 1.02 t·s/m.

    Fig. 7 (the geometry) is not in the paper as available, so the geometry is **assumed**:
    front axle to bogie centre ``wheelbase`` = 4.0 m with the body CG placed so that the front
    axle carries ``front_share`` = 30 % of the body weight; bogie axles ``tandem_spread`` =
    1.30 m apart; tracks 2.0 m front and 1.8 m rear; springs ``spring_track`` = 1.0 m apart
    laterally; body radii of gyration 1.8 m (pitch) and 0.8 m (roll); axle and bogie roll
    radius of gyration 0.8 m; bogie pitch inertia that of its four wheel masses at
    ``+-tandem_spread/2``.

    Parameters
    ----------
    total_mass : float
        Vehicle mass, body and axles [kg].
    m_tire_front, m_tire_rear : float
        Unsprung mass per tire, front axle and bogie [kg].
    ksf, ksr : float
        Suspension spring per side, front axle and bogie [N/m].
    ktf, ktr : float
        Tire stiffness per tire, front and rear [N/m].
    csf, csr : float
        Suspension damping per side, front and bogie [N s/m].
    ctf, ctr : float
        Tire damping per tire, front and rear [N s/m].
    wheelbase : float
        Front axle to bogie centre [m].
    front_share : float
        Share of the body weight on the front axle [-], in (0, 1).
    tandem_spread : float
        Distance between the two bogie axles [m].
    track_f, track_r : float
        Front and rear track [m].
    spring_track : float
        Lateral distance between the left and right springs [m].
    body_pitch_gyration, body_roll_gyration, axle_roll_gyration : float
        Radii of gyration [m] of the body in pitch and roll and of the axles in roll.

    Returns
    -------
    VehicleModel
        The built model (``vehicle.parameters`` records the arguments, defaults included);
        ``tandem_truck.assembly(...)`` takes the same arguments and returns the
        :class:`~randvib.vehicle.assembly.Assembly` before it is built.

    Raises
    ------
    ValueError
        If ``front_share`` is outside (0, 1) or the unsprung masses exceed ``total_mass``.

    Examples
    --------
    The front axle carries its own mass and ``front_share`` of the body's:

    >>> car = tandem_truck()
    >>> loads = car.static_loads                                   # [N]
    >>> m_body = 19.47e3 - 2 * 250.0 - 4 * 187.5
    >>> round(loads["1L"] + loads["1R"], 2), round((0.3 * m_body + 500.0) * 9.80665, 2)
    (58506.47, 58506.47)
    >>> round(sum(loads.values()) / 9.80665, 6)                      # total mass [kg]
    19470.0
    """
    if not 0.0 < front_share < 1.0:
        raise ValueError(f"front_share: must be in (0, 1), got {front_share!r}")
    m_front = 2 * m_tire_front
    m_bogie = 4 * m_tire_rear
    m_body = total_mass - m_front - m_bogie
    if m_body <= 0:
        raise ValueError(f"total_mass: must exceed the unsprung masses, got {total_mass!r}")
    a = (1.0 - front_share) * wheelbase  # CG behind the front axle
    x_front, x_bogie = a, a - wheelbase
    half = tandem_spread / 2
    asm = Assembly("tandem truck (8 DOF)", description="8-DOF 3-axle truck, Table 2 of Kim "
                                                       "et al. (1997)")
    asm.add_body("body", mass=m_body, pitch_inertia=m_body * body_pitch_gyration ** 2,
                 roll_inertia=m_body * body_roll_gyration ** 2)
    asm.add_body("axle.1", mass=m_front, x=x_front, roll_inertia=m_front * axle_roll_gyration ** 2)
    asm.add_body("bogie", mass=m_bogie, x=x_bogie, pitch_inertia=m_bogie * half ** 2,
                 roll_inertia=m_bogie * axle_roll_gyration ** 2)
    ys = spring_track / 2
    for side, sgn in (("L", 1.0), ("R", -1.0)):
        asm.add_spring_damper(f"stroke.1{side}", ("body", x_front, sgn * ys),
                              ("axle.1", x_front, sgn * ys), k=ksf, c=csf)
        asm.add_spring_damper(f"stroke.2{side}", ("body", x_bogie, sgn * ys),
                              ("bogie", x_bogie, sgn * ys), k=ksr, c=csr)
        asm.add_tire(f"1{side}", ("axle.1", x_front, sgn * track_f / 2), k=ktf, c=ctf)
    for axle, dx in (("2", half), ("3", -half)):
        for side, sgn in (("L", 1.0), ("R", -1.0)):
            asm.add_tire(f"{axle}{side}", ("bogie", x_bogie + dx, sgn * track_r / 2),
                         k=ktr, c=ctr)
    return asm


#: Built-in models by name (used by the command line and specs).
MODELS = {
    "quarter_car": quarter_car,
    "half_car": half_car,
    "full_car": full_car,
    "passenger_car": passenger_car,
    "walking_beam": walking_beam,
    "tandem_truck": tandem_truck,
}
