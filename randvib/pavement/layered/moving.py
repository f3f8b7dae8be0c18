"""Moving-frame (follow-up) frequency response of a layered pavement to a moving tire load.

A load ``P e^{i omega t}`` spread over the footprint ``F`` and moving at speed ``v`` along x
gives, at the point ``(xi, eta)`` of the moving frame (double Fourier transform in x, y;
the material sees ``Omega = omega - kx v``, L. Sun (2013) eq. 119 in two dimensions),

    H(xi, eta, omega) = (1/4 pi²) ∫∫ q(k, theta) K(k, omega - k v cos theta) F(k, theta)
                        e^{i k (xi cos theta + eta sin theta)} k dk dtheta,

with the plane-wave kernels ``q K`` of :mod:`~randvib.pavement.layered.kernels`. The angular
integral is done by the Jacobi–Anger expansion: with ``c_m(k, omega)`` the cosine
coefficients of the (even in theta) integrand,

    H = (1/2 pi) ∫ [c_0 J_0(k rho) + 2 sum_m i^m c_m J_m(k rho) cos(m phi)] k dk,

so the oscillation ``e^{i k rho cos}`` is exact for any distance ``rho`` and only the smooth
``c_m`` are sampled (:mod:`~randvib.pavement.layered.angular`). The radial integral uses
Gauss–Legendre panels in smooth, overlapping wavenumber bands (a partition of unity in
``log k``): a band starting at ``kappa`` reaches only ``rho <~ l + 7 / (0.25 kappa)`` (``l``
the footprint size plus the depth), so the high-wavenumber bands are summed on wide panels
for the nearby points only — except the bands holding ``kx = omega / v``, where a damped
material's kernel is not smooth and leaves a long wake along the wheel path. Where the
kernel has no wave features (large ``k``) the coefficients are smooth in ``omega`` and are
interpolated from Chebyshev nodes.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy import special

from ...warnings import GridResolutionWarning, PhysicsWarning, warn
from .angular import angular_coefficients
from .kernels import Quantity
from .quadrature import bessel_table

__all__ = ["layered_frf"]

_TWO_PI = 2.0 * np.pi
_S = 0.25                      # log-k width of the band transitions
_TAIL = 4.5                    # band supports reach +-_TAIL * _S in log k (erfc ~ 3e-6)
_REACH = 7.0                   # band b reaches rho <= l + _REACH / (_S kappa_b)
_N_CHEB = 16                   # Chebyshev nodes in omega for the smooth wavenumbers


@dataclass(frozen=True)
class Settings:
    """Resolution of the moving-frame quadrature (defaults are checked by the code)."""

    n_theta: int = 64          # midpoints in theta over [0, pi] (modes: half of it)
    order: int = 12            # Gauss points per panel
    periods: float = 1.5       # Bessel periods (at the farthest point) per panel
    table_step: float = 0.025  # table step in asinh(Omega / (c_min k + 0.2 rad/s))
    reach: float = _REACH
    tail: float = 150.0        # surface quantities: k_max = tail / footprint size
    table: bool = True


def layered_frf(model, quantity: Quantity, xi, eta, f, speed: float,
                settings: Settings = Settings(), check: bool = True) -> np.ndarray:
    """``H`` (nf, P) at the points ``(xi, eta)`` (each (P,)) [m] for frequencies ``f`` [Hz];
    unit total load. See the module docstring."""
    xi = np.asarray(xi, dtype=float)
    eta = np.asarray(eta, dtype=float)
    f = np.asarray(f, dtype=float)
    v = float(speed)
    if v > 0 or np.any(f > 0):
        model.require_density()
    _critical(model, v)
    H = _frf(model, quantity, xi, eta, f, v, settings)
    if check and np.any(np.abs(H) > 0):
        _check(model, quantity, xi, eta, f, v, settings, H)
    return H


def _critical(model, v):
    if v <= 0:
        return
    vcr = model.critical_speed
    if abs(v - vcr) < 0.05 * vcr and model.is_elastic:
        warn(f"speed: {v:.4g} m/s is within 5 % of the lowest Rayleigh speed {vcr:.4g} m/s "
             "of an undamped stack; the response there is unbounded or very sensitive to "
             "damping", PhysicsWarning)


def _check(model, quantity, xi, eta, f, v, settings, H):
    """Repeat at up to three frequencies (the lowest, the highest and the peak of the
    largest point) and 48 points with every resolution parameter refined beyond both the
    given and the default settings."""
    p = int(np.argmax(np.abs(H).max(axis=0)))
    idx = sorted({int(np.argmin(f)), int(np.argmax(np.abs(H[:, p]))), int(np.argmax(f))})
    pts = np.unique(np.concatenate([[p], np.linspace(0, xi.size - 1, min(xi.size, 47))
                                    .round().astype(int)]))
    d = Settings()
    fine = replace(settings, n_theta=2 * max(settings.n_theta, d.n_theta),
                   order=max(settings.order, d.order) + 4,
                   periods=min(settings.periods, d.periods),
                   reach=1.4 * max(settings.reach, d.reach), tail=1.5 * max(settings.tail, d.tail),
                   table_step=0.5 * min(settings.table_step, d.table_step))
    H2 = _frf(model, quantity, xi[pts], eta[pts], f[idx], v, fine)
    err = np.abs(H2 - H[np.ix_(idx, pts)]).max()
    scale = np.abs(H2).max()
    if err > 1e-3 * scale:
        warn(f"follow_up_frf: the wavenumber quadrature does not resolve the layered "
             f"response (refining it changes the result by {err / scale:.2%} of its "
             "maximum); add damping or refine the settings", GridResolutionWarning)


# ------------------------------------------------------------------------------- bands

def _window(k, kappa):
    """Smooth step 1 -> 0 around ``kappa`` (Gaussian in log k); 0 for kappa = inf."""
    with np.errstate(divide="ignore"):
        return 0.5 * special.erfc(np.log(k / kappa) / (np.sqrt(2.0) * _S))


def _bands(quantity, settings):
    """List of (k_lo, k_hi, kappa_lo, kappa_hi, reach) for the partition of unity."""
    model = quantity.model
    size = model.footprint.size
    ell = size + quantity.depth
    if quantity.at_surface:
        k_max = settings.tail / size
    else:
        k_max = 36.0 / quantity.depth
    spread = np.exp(_TAIL * _S)
    kappas = [4.0 / ell]
    while kappas[-1] * spread < k_max:
        kappas.append(4.0 * kappas[-1])
    edges = [0.0, *kappas, np.inf]
    bands = []
    for b in range(len(edges) - 1):
        lo, hi = edges[b], edges[b + 1]
        k_lo = 0.0 if b == 0 else lo / spread
        k_hi = min(hi * spread, k_max)
        if k_lo >= k_hi:
            continue
        reach = np.inf if b == 0 else ell + settings.reach / (_S * lo)
        bands.append((k_lo, k_hi, lo, hi, reach))
    return bands


def _band_weight(k, lo, hi):
    upper = _window(k, hi) if np.isfinite(hi) else np.ones_like(k)
    lower = _window(k, lo) if lo > 0 else np.zeros_like(k)
    return upper - lower


def _panels(k_lo, k_hi, width, order, grade, wave_zone):
    """Gauss–Legendre nodes/weights on [k_lo, k_hi]: panels of ``width``, geometric panels
    (ratio 1.25) inside ``wave_zone`` where lightly damped waves put narrow peaks, and
    geometric grading towards k = 0 for the first band."""
    edges = [np.linspace(k_lo, k_hi, max(int(np.ceil((k_hi - k_lo) / width)), 1) + 1)]
    w0, w1 = wave_zone
    w0, w1 = max(w0, k_lo), min(w1, k_hi)
    if w1 > w0 > 0:
        edges.append(w0 * 1.25 ** np.arange(int(np.log(w1 / w0) / np.log(1.25)) + 2))
    first = min(width, w0 if w1 > w0 > 0 else width)
    e = np.unique(np.clip(np.concatenate(edges), k_lo, k_hi))
    e = e[np.concatenate([[True], np.diff(e) > 1e-9 * k_hi])]
    if grade:             # [0, first] in 8 doubling panels, order 6 below first / 8
        e = np.concatenate([[0.0], first * 2.0 ** -np.arange(8, 0, -1), e[e >= first]])
    a, b = e[:-1, None], e[1:, None]
    x, wx = np.polynomial.legendre.leggauss(order)
    nodes, weights = 0.5 * (b - a) * x + 0.5 * (b + a), 0.5 * (b - a) * wx
    if grade:
        g = min(6, order)
        xg, wg = np.polynomial.legendre.leggauss(g)
        nodes[:6, :g], weights[:6, :g] = 0.5 * (b[:6] - a[:6]) * xg + 0.5 * (b[:6] + a[:6]), \
            0.5 * (b[:6] - a[:6]) * wg
        weights[:6, g:] = 0.0
    keep = weights.ravel() != 0.0
    return nodes.ravel()[keep], weights.ravel()[keep]


def _wave_zone(model, omega, v):
    """Wavenumbers where Rayleigh-type poles can sit: ``omega / (c + v)`` for wave speeds
    ``c`` between the lowest Rayleigh speed and the highest P-wave speed (0, 0 if none)."""
    w = np.abs(omega[omega != 0])
    if w.size == 0 or (v == 0 and np.all(omega == 0)):
        return 0.0, 0.0
    cs = model.shear_speeds()
    c_lo = model.critical_speed
    c_hi = float(np.max([c * np.sqrt(2 * (1 - lay.nu) / (1 - 2 * lay.nu))
                         for c, lay in zip(cs, model.layers, strict=True)]))
    hi = 1.3 * w.max() / max(c_lo - v, 0.05 * c_lo)
    lo = max(0.8 * w.min() / (c_hi + v), 0.02 * hi)
    return lo, hi


# ------------------------------------------------------------------------------- core

def _frf(model, quantity, xi, eta, f, v, st: Settings) -> np.ndarray:
    rho = np.hypot(xi, eta)
    phi = np.arctan2(eta, xi)
    omega = _TWO_PI * f
    H = np.zeros((f.size, rho.size), complex)
    axisym = v == 0 and model.footprint.axisymmetric
    n_theta = 4 if axisym else st.n_theta
    theta = (np.arange(n_theta) + 0.5) * (np.pi / n_theta)
    n_modes = 3 if axisym else n_theta // 2
    size = model.footprint.size
    waves = _wave_zone(model, omega, v) if (v > 0 or np.any(omega > 0)) else (0.0, 0.0)
    # with material damping the kernel is not smooth where Omega = 0 (kx = omega / v):
    # that line leaves a slowly decaying wake along the wheel path, so the bands holding it
    # reach every point
    wake = 1.2 * np.abs(omega).max() / v if (v > 0 and not model.is_elastic) else 0.0
    for k_lo, k_hi, lo, hi, reach in _bands(quantity, st):
        if k_lo < wake:
            reach = np.inf
        sel = np.flatnonzero(rho <= reach)
        if sel.size == 0:
            continue
        width = st.periods * _TWO_PI / (rho[sel].max() + size)
        width = min(width, 4.0 / (size + quantity.depth + 1e-3))
        k, wk = _panels(k_lo, k_hi, width, st.order, k_lo == 0.0, waves)
        weight = _band_weight(k, lo, hi) * wk * k / _TWO_PI
        keep = np.abs(weight) > 1e-14 * np.abs(weight).max()
        k, weight = k[keep], weight[keep]
        H[:, sel] += _band_response(model, quantity, k, weight * 1.0, theta, omega, v, st,
                                    n_modes, waves, rho[sel], phi[sel])
    return H


def _project(A, k, rho, phi):
    """``sum_{k,m} A[k, m, :] J_m(k rho) cos(m phi)`` over the significant (k, m) pairs:
    (nf', P). One real matrix product per order ``m`` on its significant wavenumbers; the
    Bessel table is built for blocks of points so that it stays near 16 MB."""
    n_modes, nf = A.shape[1], A.shape[2]
    kk, mm = _significant_pairs(A, _bessel_bound(n_modes, k * rho.max()))
    rows = np.unique(kk)                                       # Bessel only where needed
    pos = np.searchsorted(rows, kk)
    m_max = int(mm.max())
    groups = []
    for m in np.unique(mm):
        sel = mm == m
        Am = A[kk[sel], m]                                                    # (n_m, nf)
        groups.append((int(m), pos[sel], np.concatenate([Am.real, Am.imag], axis=1)))
    cos_m = np.cos(np.arange(m_max + 1)[:, None] * phi[None, :])              # (M, P)
    step = max(1, int(2e6 // ((m_max + 1) * rows.size)))
    out = np.empty((nf, rho.size), complex)
    for c in range(0, rho.size, step):
        cols = slice(c, c + step)
        J = bessel_table(m_max, np.outer(k[rows], rho[cols]))                 # (M, nk', Pc)
        acc = np.zeros((2 * nf, J.shape[2]))
        for m, p_m, R in groups:
            acc += (R.T @ J[m, p_m]) * cos_m[m, cols]
        out[:, cols] = acc[:nf] + 1j * acc[nf:]
    return out


def _band_response(model, quantity, k, weight, theta, omega, v, st, n_modes, waves, rho,
                   phi):
    """Contribution (nf, P) of one band. Where the kernel has no wave features in reach
    (``k`` above the wave zone and ``k v > omega_max``) the coefficients, and so the
    contribution, are smooth in omega: that part is computed at Chebyshev nodes and
    interpolated (barycentric), which the convergence check verifies."""
    m = np.arange(n_modes)
    s_m = np.where(m == 0, 1.0, 2.0) * (1j ** m)
    smooth = (k > waves[1]) & (k * v > 1.05 * np.abs(omega).max())
    if v == 0 or omega.size <= 2 * _N_CHEB:
        smooth[:] = False
    out = np.zeros((omega.size, rho.size), complex)
    rough = ~smooth
    if np.any(rough):
        c = angular_coefficients(model, quantity, k[rough], theta, omega, v, st, n_modes)
        A = weight[rough, None, None] * s_m[None, :, None] * c
        out += _project(A, k[rough], rho, phi)
    if np.any(smooth):
        nodes, L = _chebyshev(omega)
        c = angular_coefficients(model, quantity, k[smooth], theta, nodes, v, st, n_modes)
        A = weight[smooth, None, None] * s_m[None, :, None] * c
        out += L @ _project(A, k[smooth], rho, phi)
    return out


def _chebyshev(omega):
    """Chebyshev nodes (first kind) on [min, max] of omega and the barycentric
    interpolation matrix (nf, n) back to omega."""
    lo, hi = omega.min(), omega.max()
    j = np.arange(_N_CHEB)
    nodes = 0.5 * (hi + lo) + 0.5 * (hi - lo) * np.cos((2 * j + 1) * np.pi / (2 * _N_CHEB))
    bw = (-1.0) ** j * np.sin((2 * j + 1) * np.pi / (2 * _N_CHEB))
    d = omega[:, None] - nodes[None, :]
    exact = np.abs(d) < 1e-12 * max(hi, 1.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        L = bw / d
        L = L / L.sum(axis=1, keepdims=True)
    return nodes, np.where(exact.any(axis=1, keepdims=True), exact.astype(float), L)


def _bessel_bound(n_modes, x_max):
    """``max |J_m(x)|`` for ``0 <= x <= x_max`` bounded by ``min(1, (x/2)^m / m!)``:
    (nk, M)."""
    m = np.arange(n_modes)
    with np.errstate(divide="ignore", over="ignore"):
        log_b = m[None, :] * np.log(np.maximum(x_max[:, None], 1e-300) / 2) \
            - special.gammaln(m + 1)[None, :]
    return np.exp(np.minimum(log_b, 0.0))


def _significant_pairs(A, bound=1.0, tol=1e-8):
    """(k, m) index pairs whose terms matter: the dropped ones (each ``|A| max|J_m|``)
    sum to less than ``tol`` of the total, which bounds the error."""
    mag = (np.abs(A).max(axis=2) * bound).ravel()
    order = np.argsort(mag)
    dropped = np.cumsum(mag[order]) < tol * mag.sum()
    keep = np.sort(order[~dropped])
    return np.unravel_index(keep, A.shape[:2])


_N_CHEB = 16
