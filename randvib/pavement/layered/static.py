"""Static response of a layered pavement to a uniform circular load (Hankel transform).

For a pressure ``q`` on a circle of radius ``a`` the load's Hankel transform is
``q a J1(k a) / k`` and (Burmister's solution in the stiffness form of
:mod:`~randvib.pavement.layered.stiffness`)

* ``w(r, z)   = q a int  w(k, z) J1(k a) J0(k r) dk``,
* ``u_r(r, z) = -q a int u~(k, z) J1(k a) J1(k r) dk``,
* ``eps_z = d w / d z``, ``eps_r = d u_r / d r``, ``eps_t = u_r / r``,

with ``w(k, z)``, ``u~(k, z)`` the responses to a unit surface traction ``cos(k x)``. The
integrals are composite Gauss–Legendre sums on panels narrow enough for the Bessel
oscillations, up to ``k`` where ``e^{-k z}`` has killed the integrand. At the surface
(``z = 0``) the integrals converge only conditionally, so the half-space made of the top
layer's material is subtracted inside the integral and added back in closed form
(Timoshenko & Goodier): the difference decays like ``e^{-2 k h1}``. The surface vertical
strain follows from the boundary condition ``sigma_zz = -q`` (inside the circle) and
Hooke's law.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import special

from ..._validate import check_finite_array, check_positive
from ...warnings import GridResolutionWarning, warn
from .model import Layer, LayeredPavement
from .quadrature import gauss_panels
from .stiffness import layer_field, solve_stack

__all__ = ["StaticResponse", "static_response"]

_MAX_NODES = 400_000


@dataclass
class StaticResponse:
    """Static response on the grid ``z`` x ``r`` (arrays shaped (len(z), len(r))).

    Deflection and radial displacement [m] (deflection downward +, ``u_r`` outward +);
    strains [-] and stresses [Pa], tension positive; radial ``_r``, tangential ``_t``,
    vertical ``_z``. At an interface depth the values are those of the layer above.

    Parameters
    ----------
    r, z : numpy.ndarray
        Radial distances and depths of the grid [m].
    deflection, displacement_r : numpy.ndarray
        Vertical (downward +) and radial (outward +) displacement [m].
    strain_r, strain_t, strain_z : numpy.ndarray
        Radial, tangential and vertical strain [-], tension +.
    stress_r, stress_t, stress_z : numpy.ndarray
        Radial, tangential and vertical stress [Pa], tension +.
    pressure, radius : float
        The load: contact pressure [Pa] and radius [m].

    Examples
    --------
    Under the centre of a load on a half-space the vertical stress at the surface is the
    contact pressure (compression):

    >>> hs = LayeredPavement([Layer(100e6, 0.35)])
    >>> res = static_response(hs, 700e3, 0.15, [0.0], [0.0, 0.3])
    >>> res.deflection.shape, round(float(res.stress_z[0, 0]) / 700e3, 4)
    ((2, 1), -1.0)
    """

    r: np.ndarray
    z: np.ndarray
    deflection: np.ndarray
    displacement_r: np.ndarray
    strain_r: np.ndarray
    strain_t: np.ndarray
    strain_z: np.ndarray
    stress_r: np.ndarray
    stress_t: np.ndarray
    stress_z: np.ndarray
    pressure: float
    radius: float


def static_response(model: LayeredPavement, pressure: float, radius: float, r, z, *,
                    check: bool = True, order: int = 12) -> StaticResponse:
    """Static response of ``model`` to a uniform circular pressure.

    Parameters
    ----------
    model : LayeredPavement
        Static (``omega = 0``) moduli are used.
    pressure : float
        Contact pressure ``q`` [Pa], > 0 (downward).
    radius : float
        Load radius ``a`` [m].
    r : array_like
        Radial distances from the load centre [m], >= 0.
    z : array_like
        Depths [m], >= 0 (at an interface: the layer above).
    check : bool
        Repeat on panels of half the width and warn (:class:`GridResolutionWarning`) when
        the deflection moves by more than 1e-5 of its largest magnitude, or a strain by
        more than 1e-5 of the largest strain.
    order : int
        Gauss–Legendre points per panel.

    Returns
    -------
    StaticResponse
        ``deflection`` [m, downward +], ``strain_r``, ``strain_t``, ``strain_z``
        [-, tension +], stresses [Pa, tension +], each (len(z), len(r)).

    References
    ----------
    Burmister (1945) [burmister1945]; Timoshenko & Goodier (1970) [timoshenko1970], §138
    (uniform circular load on a half-space).

    Examples
    --------
    The centre deflection of a half-space, ``2 (1 - nu²) q a / E``:

    >>> hs = LayeredPavement([Layer(100e6, 0.35)])
    >>> res = static_response(hs, 700e3, 0.15, [0.0], [0.0])
    >>> boussinesq = 2 * (1 - 0.35 ** 2) * 700e3 * 0.15 / 100e6
    >>> round(float(res.deflection[0, 0]) * 1e3, 6), round(boussinesq * 1e3, 6)
    (1.84275, 1.84275)
    """
    if not isinstance(model, LayeredPavement):
        raise TypeError(f"model: must be a LayeredPavement, got {model!r}")
    q = check_positive("pressure", pressure)
    a = check_positive("radius", radius)
    r = check_finite_array("r", np.atleast_1d(r), ndim=1)
    z = check_finite_array("z", np.atleast_1d(z), ndim=1)
    if np.any(r < 0):
        raise ValueError(f"r: must be >= 0, got min {r.min()!r}")
    for zz in z:
        model.layer_index(float(zz))                       # validates the depth range
    res = _evaluate(model, q, a, r, z, 1, order)
    if check:
        fine = _evaluate(model, q, a, r, z, 2, order)
        worst = 0.0
        strain_scale = max(np.abs(getattr(fine, n)).max() for n in
                           ("strain_r", "strain_t", "strain_z"))
        for name in ("deflection", "strain_r", "strain_t", "strain_z"):
            x, y = getattr(res, name), getattr(fine, name)
            scale = np.abs(y).max() if name == "deflection" else strain_scale
            if scale > 0:
                worst = max(worst, float(np.abs(x - y).max() / scale))
        if worst > 1e-5:
            warn(f"static_response: the wavenumber panels do not resolve the integrals "
                 f"(halving them changes a result by {worst:.2e} of its maximum)",
                 GridResolutionWarning)
        res = fine
    return res


def _k_range(model, a, r, z):
    zpos = z[z > 0]
    need = []
    if zpos.size:
        need.append(40.0 / zpos.min())
    if np.any(z == 0) and model.n_finite > 0:
        need.append(40.0 / (2.0 * model.thicknesses[0]))
    k_max = max(need) if need else 40.0 / a
    width = np.pi / (r.max() + a)
    return k_max, width


def _evaluate(model, q, a, r, z, refine, order) -> StaticResponse:
    k_max, width = _k_range(model, a, r, z)
    n_est = k_max / width * order * refine
    if n_est > _MAX_NODES:
        k_max = _MAX_NODES / (order * refine) * width
        warn(f"static_response: depths this close to the surface need more than "
             f"{_MAX_NODES} wavenumber nodes; the integrals are truncated at k = {k_max:.4g} "
             "rad/m", GridResolutionWarning)
    k, wk = gauss_panels(k_max, width, order=order, refine=refine)
    sol = solve_stack(model, k, np.zeros_like(k))
    ref = None
    if np.any(z == 0):
        top = model.layers[0]
        ref = solve_stack(LayeredPavement([Layer(top.E, top.nu)]), k, np.zeros_like(k))
    J1a = special.j1(k * a) * wk * q * a                  # quadrature weight x load
    kr = np.outer(k, r)
    J0 = special.j0(kr)
    J1 = special.j1(kr)
    with np.errstate(divide="ignore", invalid="ignore"):
        J1_over_r = np.where(r > 0, J1 / r, 0.5 * k[:, None])
    shape = (z.size, r.size)
    out = {name: np.zeros(shape) for name in ("w", "ur", "er", "et", "ez")}
    for iz, zz in enumerate(z):
        i = model.layer_index(float(zz))
        u, w, dw = layer_field(sol, i, zz - model.depths[i])
        if zz == 0 and ref is not None:
            u = u - ref.top[0][0]
            w = w - ref.top[0][1]
        u, w, dw = (np.real(v) * J1a for v in (u, w, dw))
        out["w"][iz] = w @ J0
        out["ur"][iz] = -(u @ J1)
        out["et"][iz] = -(u @ J1_over_r)
        out["er"][iz] = -((u * k) @ J0) - out["et"][iz]
        out["ez"][iz] = dw @ J0
        if zz == 0:
            _add_surface_half_space(out, iz, model.layers[0], q, a, r)
    return _with_stresses(model, q, a, r, z, out)


def _add_surface_half_space(out, iz, layer, q, a, r):
    """Closed-form surface fields of a uniform circular load on a half-space, and the
    vertical strain from sigma_zz = -q inside the circle (Timoshenko & Goodier §138)."""
    E, nu = layer.E, layer.nu
    inside = r < a
    with np.errstate(divide="ignore", invalid="ignore"):
        m_in = np.where(inside, (r / a) ** 2, 0.0)
        m_out = np.where(inside, 0.0, (a / np.where(r > 0, r, 1.0)) ** 2)
        w_in = 4 * (1 - nu ** 2) * q * a / (np.pi * E) * special.ellipe(m_in)
        m_safe = np.where(m_out < 1.0, m_out, 0.0)        # (1 - m) K(m) -> 0 at the edge
        tail = np.where(m_out < 1.0, (1 - m_out) * special.ellipk(m_safe), 0.0)
        w_out = 4 * (1 - nu ** 2) * q * r / (np.pi * E) * (special.ellipe(m_out) - tail)
    c = (1 - 2 * nu) * (1 + nu) * q / (2 * E)
    rr = np.where(r > 0, r, 1.0)
    out["w"][iz] += np.where(inside, w_in, w_out)
    out["ur"][iz] += np.where(inside, -c * r, -c * a ** 2 / rr)
    out["et"][iz] += np.where(inside, -c, -c * a ** 2 / rr ** 2)
    out["er"][iz] += np.where(inside, -c, c * a ** 2 / rr ** 2)
    M = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu))
    lam = M - E / (1 + nu)
    sz = -q * np.where(r < a, 1.0, np.where(r == a, 0.5, 0.0))
    out["ez"][iz] = (sz - lam * (out["er"][iz] + out["et"][iz])) / M


def _with_stresses(model, q, a, r, z, out) -> StaticResponse:
    sr, st, sz = (np.zeros_like(out["w"]) for _ in range(3))
    for iz, zz in enumerate(z):
        layer = model.layers[model.layer_index(float(zz))]
        E, nu = layer.E, layer.nu
        lam = E * nu / ((1 + nu) * (1 - 2 * nu))
        two_mu = E / (1 + nu)
        tr = out["er"][iz] + out["et"][iz] + out["ez"][iz]
        sr[iz] = lam * tr + two_mu * out["er"][iz]
        st[iz] = lam * tr + two_mu * out["et"][iz]
        sz[iz] = lam * tr + two_mu * out["ez"][iz]
    return StaticResponse(r, z, out["w"], out["ur"], out["er"], out["et"], out["ez"],
                          sr, st, sz, q, a)
