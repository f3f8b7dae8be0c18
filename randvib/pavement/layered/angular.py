"""Angular (theta) coefficients of the moving-frame integrand of a layered pavement.

For each wavenumber ``k`` and load frequency ``omega`` the integrand
``G(theta) = q(k, theta) F(k, theta) K(k, omega - k v cos theta)`` is even in ``theta``;
its cosine coefficients ``c_m = (1/pi) int_0^pi G cos(m theta) d theta`` feed the
Jacobi–Anger sum of :mod:`~randvib.pavement.layered.moving`. They come from the midpoint
rule (a DCT), which converges spectrally for smooth ``G``. A damped material is not smooth
where the material frequency changes sign (``cos theta* = omega / (k v)``): a hysteretic
loss factor jumps there (the step is integrated exactly, leaving a continuous integrand),
and a viscoelastic modulus behaves like a power of ``|Omega|`` over many decades (those
coefficients are recomputed with Gauss rules graded geometrically towards ``theta*``). The
kernel at the Doppler-shifted frequencies is interpolated from :class:`KernelTable`.
"""

from __future__ import annotations

import functools
import itertools

import numpy as np
from scipy import fft

from .materials import Hysteretic

__all__ = ["KernelTable", "angular_coefficients", "direct_kernel"]

def _has_viscoelastic(model) -> bool:
    return not all(isinstance(layer.modulus, Hysteretic) for layer in model.layers)


def angular_coefficients(model, quantity, k, theta, omega, v, st, n_modes):
    """Cosine coefficients c_m(k, omega) (nk, M, nf) of the angular integrand."""
    N = theta.size
    qF = quantity.angular(k[:, None], theta[None, :]) \
        * model.footprint.transform(k[:, None], theta[None, :])               # (nk, nt)
    if v == 0:                       # K does not depend on theta: c_m = K(k, w) DCT(qF)_m
        K = direct_kernel(quantity, np.repeat(k, omega.size), np.tile(omega, k.size))
        dq = fft.dct(qF, type=2, axis=1)[:, :n_modes] / (2.0 * N)
        return dq[:, :, None] * K.reshape(k.size, 1, omega.size)
    # an undamped medium has true poles and branch points in Omega: no interpolation there
    table = KernelTable(quantity, k, np.abs(omega).max() + k * v, st.table_step) \
        if st.table and not model.is_elastic else None
    graded = _has_viscoelastic(model)
    jump = None if graded else _zero_frequency_jump(quantity, k)
    out = np.empty((k.size, n_modes, omega.size), complex)
    chunk = max(1, int(2e5 // (k.size * N)))          # ~3 MB temporaries: cache-sized
    cos_t = np.cos(theta)
    for s in range(0, omega.size, chunk):
        w = omega[s: s + chunk]
        Om = w[None, None, :] - v * k[:, None, None] * cos_t[None, :, None]
        if table is not None:
            K = table(Om)
        else:
            K = direct_kernel(quantity, np.broadcast_to(k[:, None, None], Om.shape).ravel(),
                              Om.ravel()).reshape(Om.shape)
        G = qF[:, :, None] * K                                                # (nk,nt,nw)
        cm = fft.dct(G, type=2, axis=1)[:, :n_modes, :] / (2.0 * N)
        if jump is not None:
            cm += _jump_correction(quantity, model, k, w, v, jump, N, n_modes)
        if graded:
            _graded_correction(cm, G, quantity, model, k, w, v, theta, table)
        out[:, :, s: s + chunk] = cm
    return out


def _zero_frequency_jump(quantity, k):
    """``-2i Im K(k, 0+)``: the jump of a hysteretic kernel where ``Omega`` changes sign
    (None when every modulus is continuous at 0)."""
    if not any(isinstance(layer.modulus, Hysteretic) and layer.modulus.loss_factor > 0
               for layer in quantity.model.layers):
        return None
    return -2j * np.imag(direct_kernel(quantity, k, np.full(k.shape, 1e-9)))


def _jump_correction(quantity, model, k, w, v, jump, N, n_modes):
    """Replace the midpoint sum of the step ``J* [theta < theta*]`` (``Omega < 0`` there,
    ``cos theta* = omega / (k v)``) by its exact cosine coefficients, so the remaining
    integrand is continuous and the midpoint rule is second order again."""
    x = w[None, :] / (k[:, None] * v)                                       # (nk, nw)
    cross = np.abs(x) < 1.0
    ts = np.arccos(np.clip(x, -1.0, 1.0))
    T = np.clip(np.floor(ts * N / np.pi + 0.5), 0, N)
    step = jump[:, None] * quantity.angular(k[:, None], ts) \
        * model.footprint.transform(k[:, None], ts)
    m = np.arange(1, n_modes)[:, None, None]
    exact = np.concatenate([(ts / np.pi)[None], np.sin(m * ts) / (m * np.pi)])
    disc = np.concatenate([(T / N)[None],
                           np.sin(m * np.pi * T / N) / (2 * N * np.sin(m * np.pi / (2 * N)))])
    corr = np.where(cross[None], step[None] * (exact - disc), 0.0)        # (M, nk, nw)
    return corr.transpose(1, 0, 2)


@functools.lru_cache(maxsize=16)
def _graded_rule(n_modes: int):
    """Relative nodes/weights on (0, 1] for a side of length ``L <= pi`` from theta*:
    panels [4^-j-1, 4^-j] (Gauss 16 on the outermost, 8 on the next, 6 below) down to
    4^-7, each split so that ``cos(m theta)`` up to ``m = n_modes - 1`` stays within the
    degree its rule integrates exactly (``m h <= 2 n - 4`` for a sub-panel of length
    ``h`` and ``n`` points)."""
    edges = 4.0 ** -np.arange(0, 8)
    nodes, weights = [], []
    panels = [(hi, lo, 16 if j == 0 else 8 if j == 1 else 6)
              for j, (hi, lo) in enumerate(itertools.pairwise(edges))]
    panels.append((edges[-1], 0.0, 6))
    m_top = max(n_modes - 1, 1)
    for hi, lo, n in panels:
        parts = max(1, int(np.ceil(m_top * np.pi * (hi - lo) / (2 * n - 4))))
        x, w = np.polynomial.legendre.leggauss(n)
        for a, b in itertools.pairwise(np.linspace(lo, hi, parts + 1)):
            nodes.append(0.5 * (b - a) * x + 0.5 * (b + a))
            weights.append(0.5 * (b - a) * w)
    return np.concatenate(nodes), np.concatenate(weights)


_NEAR = 1.0       # |omega / (k v)| below which the graded rules replace the midpoint sum


def _graded_correction(cm, G, quantity, model, k, w, v, theta, table):
    """In place: for every (k, omega) whose zero-frequency angle ``theta*`` lies inside
    (0, pi) recompute c_m with Gauss rules graded geometrically towards ``theta*`` on both
    sides (a viscoelastic modulus makes the integrand behave like a power of
    ``|theta - theta*|`` there, a hysteretic one makes it jump)."""
    n_modes = cm.shape[1]
    x = w[None, :] / (k[:, None] * v)
    ik, iw = np.nonzero(np.abs(x) < _NEAR)
    if ik.size == 0:
        return
    ts = np.arccos(np.clip(x[ik, iw], -1.0, 1.0))
    left, right = ts, np.pi - ts
    _U, _WU = _graded_rule(n_modes)
    th = np.concatenate([ts[:, None] - left[:, None] * _U, ts[:, None] + right[:, None] * _U],
                        axis=1)
    wt = np.concatenate([left[:, None] * _WU, right[:, None] * _WU], axis=1) / np.pi
    kk = np.broadcast_to(k[ik][:, None], th.shape)
    Om = w[iw][:, None] - v * kk * np.cos(th)
    K = table.at(np.broadcast_to(ik[:, None], th.shape), Om) if table is not None \
        else direct_kernel(quantity, kk.ravel(), Om.ravel()).reshape(th.shape)
    vals = wt * quantity.angular(kk, th) * model.footprint.transform(kk, th) * K
    xc = np.cos(th)                                    # cos(m theta) by Chebyshev recurrence
    t_prev, t_cur = np.ones_like(xc), xc
    cm[ik, 0, iw] = vals.sum(axis=1)
    for m in range(1, n_modes):
        cm[ik, m, iw] = (vals * t_cur).sum(axis=1)
        t_prev, t_cur = t_cur, 2.0 * xc * t_cur - t_prev


def direct_kernel(quantity, k, Om):
    """Kernel values, the top layer's half-space alone where it is exact to 1e-20."""
    K = np.empty(k.shape, complex)
    deep = np.zeros(k.shape, bool)
    if quantity.at_surface and quantity.model.n_layers > 1:
        deep = k * quantity.model.thicknesses[0] > 23.0
    if np.any(deep):
        K[deep] = quantity.kernel(k[deep], Om[deep], half_space=True)
    if np.any(~deep):
        K[~deep] = quantity.kernel(k[~deep], Om[~deep])
    return K


class KernelTable:
    """Per-wavenumber table of K(k_j, |Omega|) on a grid uniform in
    ``s = asinh(|Omega| / (c_min k_j))`` — fine (step ``c_min k_j ds``) where the wave
    features of that wavenumber sit, relative (``ds``) beyond — with geometric refinement
    (ratio 2) below the first node when a layer is viscoelastic (its modulus keeps
    changing towards Omega = 0): 12 levels, 3 otherwise. Cubic Lagrange interpolation in
    ``s`` (or in ``log2 Omega`` below the first node). Not used for undamped media, whose
    kernels have true poles and branch points in Omega."""

    def __init__(self, quantity, k, om_max, ds):
        model = quantity.model
        hysteretic = all(isinstance(layer.modulus, Hysteretic) for layer in model.layers)
        self.n_geo = n_geo = 3 if hysteretic else 12
        self.k, self.ds = k, ds
        self.scale = float(model.shear_speeds().min()) * k + 0.2      # rad/s
        self.n = np.ceil(np.arcsinh(om_max / self.scale) / ds).astype(int) + 5
        self.offset = np.concatenate([[0], np.cumsum(self.n)])
        jj = np.repeat(np.arange(k.size), self.n)
        ii = np.arange(self.offset[-1]) - self.offset[jj]
        om_grid = self.scale[jj] * np.sinh(ii * ds)
        self.first = self.scale * np.sinh(ds)                          # node 1
        om_grid[ii == 0] = self.first[jj[ii == 0]] * 2.0 ** -40       # 0+ (unused)
        om_geo = self.first[:, None] * 2.0 ** -np.arange(n_geo, 0, -1)[None, :]
        vals = direct_kernel(quantity, np.concatenate([k[jj], np.repeat(k, n_geo)]),
                             np.concatenate([om_grid, om_geo.ravel()]))
        self.grid = vals[: om_grid.size]
        self.geo = vals[om_grid.size:].reshape(k.size, n_geo)

    def __call__(self, Om):
        """Values at ``Om`` of shape (nk, ...) (row j: wavenumber k_j)."""
        rows = np.broadcast_to(np.arange(Om.shape[0]).reshape((-1,) + (1,) * (Om.ndim - 1)),
                               Om.shape)
        return self.at(rows, Om)

    def at(self, rows, Om):
        """Values at ``Om`` for the wavenumbers ``k[rows]`` (arrays of one shape)."""
        shape = Om.shape
        j = np.asarray(rows).ravel()
        a = np.abs(Om).ravel()
        t = np.arcsinh(a / self.scale[j]) * (1.0 / self.ds)
        i0 = np.clip(t.astype(np.int64) - 1, 1, self.n[j] - 4)
        out = _lagrange4(self.grid, self.offset[j] + i0, t - i0)
        lo = t < 1.0
        if np.any(lo):
            G = self.n_geo
            jl = j[lo]
            ext = np.concatenate([self.geo, self.grid[self.offset[:-1] + 1][:, None]], axis=1)
            r = a[lo] / self.first[jl]
            u = np.clip(np.log2(np.maximum(r, 2.0 ** -(G + 1))) + G, 0.0, float(G))
            g0 = np.clip(np.floor(u).astype(int) - 1, 0, G - 3)
            out[lo] = _lagrange4(ext.ravel(), jl * (G + 1) + g0, u - g0)
        out = out.reshape(shape)
        np.conjugate(out, out=out, where=Om < 0)
        return out


def _lagrange4(values, base, x):
    """Cubic Lagrange interpolation at local coordinate ``x`` on nodes base + 0..3."""
    x1, x2, x3 = x - 1.0, x - 2.0, x - 3.0
    a, b = x * x1, x2 * x3
    out = values.take(base) * (b * x1 * (-1.0 / 6.0))
    out += values.take(base + 1) * (x * b * 0.5)
    out += values.take(base + 2) * (a * x3 * -0.5)
    out += values.take(base + 3) * (a * x2 * (1.0 / 6.0))
    return out
