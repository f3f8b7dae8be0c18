"""Wavenumber–frequency stiffness of a layered medium (Kausel–Roesset form, no growing terms).

A vertical surface traction ``p e^{i (k x + Omega t)}`` (plane strain in the direction of the
horizontal wavenumber ``k``; the 3-D response follows by rotation) excites P–SV motion only.
With ``u = i u~`` the horizontal and ``w`` the vertical (downward) displacement, and
``s~ = -i sigma_xz``, ``sigma_zz`` the tractions on a horizontal plane, every quantity is
real in the static elastic case.

Inside a layer the field is spanned by four solutions: two decaying downward from the
layer's top and their mirror images decaying upward from its bottom. Each is normalised at
the boundary it decays from, so every entry of the layer matrices is bounded by one for any
``k h`` — no ``e^{+nu h}`` appears (the stiffness-matrix formulation of E. Kausel,
J. M. Roesset, Bull. Seismol. Soc. Am. 71 (1981) 1743-1761, in its numerically stable
form). The pair P/SV is replaced by ``S`` (the SV wave) and ``R = (P - S) / (nu_p - nu_s)``,
evaluated with ``expm1``: it tends to the static ``(2(1-nu) - k z, (1 - 2 nu) + k z) e^{-kz}``
solution as ``Omega -> 0`` instead of becoming degenerate, so one formula serves the static
and the dynamic problem. The layers are assembled by condensing impedances from the bottom
up (a Riccati-type recursion, stable for any number of layers) and the interface
displacements are recovered top down.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["StackSolution", "layer_field", "solve_stack"]


# --------------------------------------------------------------------------- 2x2 algebra
# a 2x2 matrix is a tuple (a, b, c, d) = [[a, b], [c, d]] of arrays (N,); a vector (x, y)

def _mm(A, B):
    a, b, c, d = A
    e, f, g, h = B
    return (a * e + b * g, a * f + b * h, c * e + d * g, c * f + d * h)


def _mv(A, x):
    return (A[0] * x[0] + A[1] * x[1], A[2] * x[0] + A[3] * x[1])


def _inv(A):
    a, b, c, d = A
    r = 1.0 / (a * d - b * c)
    return (d * r, -b * r, -c * r, a * r)


def _add(A, B):
    return tuple(x + y for x, y in zip(A, B, strict=True))


def _sub(A, B):
    return tuple(x - y for x, y in zip(A, B, strict=True))


def _neg(A):
    return tuple(-x for x in A)


def _rows(A, s0, s1):
    """diag(s0, s1) @ A."""
    return (s0 * A[0], s0 * A[1], s1 * A[2], s1 * A[3])


def _phi1(x):
    """``(e^x - 1) / x``, 1 at 0."""
    small = x == 0
    safe = np.where(small, 1.0, x)
    return np.where(small, 1.0, np.expm1(safe) / safe)


class _Medium:
    """Wavenumbers and the downward-decaying basis of one material at (k, Omega)."""

    def __init__(self, k, M, mu, rho, Om2):
        self.k, self.M, self.mu = k, M, mu
        self.lam = M - 2.0 * mu
        s2 = (rho * Om2 / mu) if rho is not None else 0.0 * k
        p2 = (rho * Om2 / M) if rho is not None else 0.0 * k
        self.nu_s = np.sqrt(k * k - s2 + 0j)
        self.nu_p = np.sqrt(k * k - p2 + 0j)
        ks = k + self.nu_s
        r = (mu / M) * ks / (k + self.nu_p)               # alpha_p / alpha_s, regular
        self.A = 1.0 / (1.0 - r)
        self.B = r / (1.0 - r)
        self.delta = s2 / ks * (1.0 - r)                  # nu_p - nu_s without cancellation
        self.ks = ks

    def down(self, zeta):
        """Displacement and traction matrices (2x2 tuples, rows (u~, w) / (s~, sigma_zz),
        columns (S, R)) at distance ``zeta`` below the reference boundary."""
        k, nu_s, nu_p, mu, M, lam = self.k, self.nu_s, self.nu_p, self.mu, self.M, self.lam
        E = np.exp(-nu_s * zeta)
        x = -self.delta * zeta
        ph = _phi1(x)
        eP = E * np.exp(x)                                 # e^{-nu_p zeta}
        uS, wS = nu_s / self.ks * E, -k / self.ks * E
        uR = E * (self.A - k * zeta * ph)
        wR = E * (self.B + nu_p * zeta * ph)
        du_R = -nu_s * uR - k * eP
        dw_R = -nu_s * wR + nu_p * eP
        sS = mu * (-nu_s * uS + k * wS)
        zS = -lam * k * uS - M * nu_s * wS
        sR = mu * (du_R + k * wR)
        zR = -lam * k * uR + M * dw_R
        return (uS, uR, wS, wR), (sS, sR, zS, zR)

    def field(self, zeta, coef_down, coef_up, h):
        """(u~, w, w') at ``zeta`` below the top of a layer of thickness ``h`` for basis
        coefficients of the downward and upward families (``h`` None: half-space)."""
        d, t = self.down(zeta)
        u, w = _mv(d, coef_down)
        sz = _mv(t, coef_down)[1]
        if h is not None:
            du, tu = self.down(h - zeta)
            vu = _mv(du, coef_up)
            u = u + vu[0]
            w = w - vu[1]                                  # mirror: w -> -w
            sz = sz + _mv(tu, coef_up)[1]                  # sigma_zz unchanged
        dw = (sz + self.lam * self.k * u) / self.M
        return u, w, dw


def _layer_matrices(med: _Medium, h: float):
    """Blocks of the layer's displacement basis matrix D and traction matrix T; the upward
    family is the mirror image (u~, w, s~, sigma_zz) -> (u~, -w, -s~, sigma_zz)."""
    d0, t0 = med.down(0.0)
    dh, th = med.down(h)
    D = ((d0, _rows(dh, 1.0, -1.0)), (dh, _rows(d0, 1.0, -1.0)))
    T = ((t0, _rows(th, -1.0, 1.0)), (th, _rows(t0, -1.0, 1.0)))
    return D, T


def _block_inverse(D):
    (D11, D12), (D21, D22) = D
    P = _inv(D11)
    D21P = _mm(D21, P)
    Si = _inv(_sub(D22, _mm(D21P, D12)))
    PD12Si = _mm(_mm(P, D12), Si)
    X11 = _add(P, _mm(PD12Si, D21P))
    X21 = _neg(_mm(Si, D21P))
    return (X11, _neg(PD12Si)), (X21, Si)


def _layer_stiffness(med: _Medium, h: float):
    """Nodal forces (on the layer) = K [d_top; d_bot]; blocks (Ktt, Ktb, Kbt, Kbb)."""
    D, T = _layer_matrices(med, h)
    (X11, X12), (X21, X22) = _block_inverse(D)
    (T11, T12), (T21, T22) = T
    Ktt = _neg(_add(_mm(T11, X11), _mm(T12, X21)))
    Ktb = _neg(_add(_mm(T11, X12), _mm(T12, X22)))
    Kbt = _add(_mm(T21, X11), _mm(T22, X21))
    Kbb = _add(_mm(T21, X12), _mm(T22, X22))
    return Ktt, Ktb, Kbt, Kbb


def _half_space_stiffness(med: _Medium):
    d0, t0 = med.down(0.0)
    return _neg(_mm(t0, _inv(d0)))


def _slip(Z):
    """Impedance seen through a frictionless interface: the shear force vanishes, so only
    the condensed vertical stiffness remains."""
    a, b, c, d = Z
    zero = np.zeros_like(a)
    return (zero, zero, zero, d - c * b / a)


@dataclass
class StackSolution:
    """Response of the stack to a unit downward surface traction at (k, Omega).

    ``top[i]`` and ``bottom[i]`` hold ``(u~, w)`` (each (N,)) at the top and the bottom of
    layer ``i`` on that layer's side (``bottom`` is None for the half-space);
    ``sigma_top[i]`` is ``sigma_zz`` at the top of layer ``i`` (-1 at the surface: the
    unit load is compressive). ``media[i]`` keeps the wavenumbers for field evaluation.
    """

    k: np.ndarray
    top: list
    bottom: list
    sigma_top: list
    media: list
    thicknesses: list

    @property
    def surface_deflection(self) -> np.ndarray:
        """``w`` at the surface per unit traction amplitude."""
        return self.top[0][1]


def solve_stack(model, k, Omega) -> StackSolution:
    """Solve the stack for wavenumbers ``k`` > 0 [rad/m] and frequencies ``Omega`` >= 0
    [rad/s] (1-D arrays of equal length)."""
    k = np.asarray(k, dtype=float)
    Oa = np.asarray(Omega, dtype=float)
    if np.any(Oa < 0):
        raise ValueError("Omega: solve_stack takes |Omega|; use conj for negative Omega")
    if np.any(Oa > 0):
        model.require_density()
    n = model.n_layers
    media: list[Any] = []
    hs: list[Any] = []
    for i, (M, mu, rho) in enumerate(model.lame(Oa)):
        media.append(_Medium(k, M, mu, rho, Oa * Oa))
        hs.append(model.layers[i].thickness if i < model.n_finite else None)
    Ks: list[Any] = [None] * n
    transfer: list[Any] = [None] * n
    Z: list[Any] = [None] * n
    Z_below: Any = None
    if not model.bedrock:
        Z_below = Z[n - 1] = _half_space_stiffness(media[-1])
    for i in range(model.n_finite - 1, -1, -1):         # bottom-up condensation
        Ktt, Ktb, Kbt, Kbb = Ks[i] = _layer_stiffness(media[i], hs[i])
        if Z_below is None:                                # fixed bottom
            Z[i] = Ktt
        else:
            Zb = Z_below if model.interfaces[i] == "bonded" else _slip(Z_below)
            transfer[i] = _neg(_mm(_inv(_add(Kbb, Zb)), Kbt))
            Z[i] = _add(Ktt, _mm(Ktb, transfer[i]))
        Z_below = Z[i]
    zero = np.zeros(k.shape, dtype=complex)
    d = _mv(_inv(Z[0]), (zero, zero + 1.0))             # unit downward traction
    top: list[Any] = [None] * n
    bottom: list[Any] = [None] * n
    sig: list[Any] = [None] * n
    for i in range(n):                                     # top-down recovery
        top[i] = d
        if i == model.n_finite:                           # the half-space
            sig[i] = -_mv(Z[i], d)[1]
            break
        Ktt, Ktb, Kbt, Kbb = Ks[i]
        db = _mv(transfer[i], d) if transfer[i] is not None else (zero, zero)
        bottom[i] = db
        sig[i] = -(_mv(Ktt, d)[1] + _mv(Ktb, db)[1])
        if i + 1 < n:
            if model.interfaces[i] == "frictionless":
                Zn = Z[i + 1]
                d = (-Zn[1] * db[1] / Zn[0], db[1])
            else:
                d = db
    return StackSolution(k, top, bottom, sig, media, hs)


def layer_field(sol: StackSolution, i: int, zeta):
    """``(u~, w, w')`` at depth ``zeta`` [m] below the top of layer ``i`` (arrays (N,))."""
    med = sol.media[i]
    h = sol.thicknesses[i]
    if h is None:
        d0, _ = med.down(0.0)
        return med.field(zeta, _mv(_inv(d0), sol.top[i]), None, h)
    D, _ = _layer_matrices(med, h)
    (X11, X12), (X21, X22) = _block_inverse(D)
    top, bot = sol.top[i], sol.bottom[i]
    c_down = tuple(a + b for a, b in zip(_mv(X11, top), _mv(X12, bot), strict=True))
    c_up = tuple(a + b for a, b in zip(_mv(X21, top), _mv(X22, bot), strict=True))
    return med.field(zeta, c_down, c_up, h)
