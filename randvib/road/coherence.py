"""Coherence models between parallel wheel tracks: gamma(n; separation), real or complex.

A coherence model gives, for two tracks ``j`` and ``k`` a lateral distance
``separation = y_j - y_k`` [m] apart, the normalised cross-spectrum
``gamma_jk(n) = G_jk(n) / G(n)`` at spatial frequency ``n`` [cycles/m], with the cross-spectrum
defined as ``E[Xi_j conj(Xi_k)]``. The excitation matrix of a vehicle is built from it in
:mod:`randvib.road.excitation`. Models that describe a field which is symmetric under
exchange of the tracks are real; the shift hypothesis (Sun 2013, eq. 34 [sun2013]) is complex.

**Same track.** Every model has a documented tolerance ``same_track`` [m]: two wheels whose
lateral positions differ by less than this run on *one* track (``gamma = 1`` exactly; the
excitation groups them, :func:`randvib.road.excitation.track_layout`). Models whose
coherence tends to 1 continuously as the separation vanishes (``Isotropic``, ``Empirical``,
``RationalCoherence``, ``Parkhilovskii``, ``Shift`` with a ``width``) need no tolerance
beyond round-off (default 1e-6 m). The two idealisations that jump at zero separation —
``Uncorrelated`` (independent tracks for any separation) and ``Shift`` without a ``width``
(the full lag for any separation) — default to 0.05 m: a car's front and rear tracks differ
by a few millimetres to centimetres, and a tire's contact patch (0.15–0.25 m wide) rolls over
nearly the same strip of road either way, so treating them as independent profiles would be
an artefact of the idealisation (for a smooth, physical transition use ``Isotropic``).
"""

from __future__ import annotations

from typing import ClassVar

import numpy as np
from scipy import special

from .._budget import check_memory
from .._memo import ValueCache
from .._validate import (
    check_finite_array,
    check_nonnegative,
    check_positive,
    reject_unknown,
    renamed,
)
from .psd import PowerLaw, RoadPSD

#: Node-long float arrays alive per chunk row of the isotropic integral (its radius, the
#: PSD there and the road's temporaries: measured 82 B a node per row with one row).
_CHUNK_TEMPORARIES = 7

__all__ = [
    "ISOTROPIC_CACHE",
    "Coherence",
    "Empirical",
    "FullyCorrelated",
    "Isotropic",
    "Parkhilovskii",
    "RationalCoherence",
    "Shift",
    "Uncorrelated",
]

_TWO_PI = 2.0 * np.pi
_GL_X, _GL_W = np.polynomial.legendre.leggauss(8)

#: The isotropic coherence integrals computed last, by the values of (the road's shape,
#: the separation, the spatial frequencies, the quadrature settings): the coherence of an
#: isotropic surface depends on the PSD's shape, not its level, so roads that differ only by
#: a constant factor (ISO 8608 classes A, B, C, ...) share one entry.
ISOTROPIC_CACHE = ValueCache(max_entries=64, max_bytes=32e6)




def _n_array(n) -> np.ndarray:
    arr = check_finite_array("n", n)
    if np.any(arr < 0):
        raise ValueError(f"n: spatial frequencies must be >= 0, got min {arr.min()!r}")
    return arr


class Coherence:
    """Base class: ``model(n, separation, road=None)`` -> gamma(n) (same shape as ``n``).

    ``separation`` is ``y_j - y_k`` [m] (signed; most models use only its magnitude).
    ``road`` is the road PSD model, needed only by models derived from it (``Isotropic``;
    ``psd`` is its deprecated name). Separations below :attr:`same_track` [m] are one
    track: ``gamma = 1``.

    Calling a model: ``n`` [cycles/m] (array_like, >= 0), ``separation`` [m] (finite),
    ``road`` (a :class:`~randvib.road.psd.RoadPSD`, optional) -> ``gamma`` [-], real or
    complex, shape of ``n``.

    Examples
    --------
    Each model's same-track tolerance [m]; closer wheels share one track (``gamma = 1``):

    >>> import numpy as np
    >>> [m.same_track for m in (FullyCorrelated(), Uncorrelated(), Shift(0.5),
    ...                         Shift(0.5, width=1.5))]
    [1e-06, 0.05, 0.05, 1e-06]
    >>> Uncorrelated()(np.array([0.1, 1.0]), 0.02).tolist()     # 2 cm apart: one track
    [1.0, 1.0]
    """

    is_complex = False
    #: The default of :attr:`same_track` [m] (round-off for models continuous at 0).
    default_same_track: ClassVar[float] = 1e-6
    #: ``gamma`` is 0 or 1 at every ``n``: the road factor mixes the tracks exactly down to
    #: 0 Hz (models tending to 1 at long wavelengths lose their ``1 - gamma²`` to rounding
    #: there, and a far-below reading of the response would see that rounding).
    exact_mixing: ClassVar[bool] = False

    def _set_same_track(self, same_track: float | None) -> None:
        if same_track is not None:
            self._same_track = check_nonnegative("same_track", same_track)

    @property
    def same_track(self) -> float:
        """Tolerance [m]: wheels whose lateral positions differ by at most this share a track
        (``gamma = 1``); see the module docstring for each model's default."""
        return self.__dict__.get("_same_track", type(self).default_same_track)

    def __call__(self, n, separation: float, road: RoadPSD | None = None,
                 **renamed_keywords) -> np.ndarray:
        road = renamed(renamed_keywords, "psd", "road", road)
        reject_unknown(renamed_keywords)
        n_arr = _n_array(n)
        sep = float(separation)
        if not np.isfinite(sep):
            raise ValueError(f"separation: must be finite, got {separation!r}")
        if sep == 0.0 or abs(sep) < self.same_track:
            return np.ones(n_arr.shape, dtype=complex if self.is_complex else float)
        return self._gamma(n_arr, sep, road)

    def _gamma(self, n, sep, road):  # pragma: no cover - abstract
        raise NotImplementedError

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self._same_track_repr()})"

    def _same_track_repr(self, comma: bool = False) -> str:
        if "_same_track" not in self.__dict__:
            return ""
        return (", " if comma else "") + f"same_track={self.same_track}"


class FullyCorrelated(Coherence):
    """gamma = 1: all tracks see the same profile (a "single-track" road).

    Parameters
    ----------
    same_track : float, optional
        [m], default 1e-6 (irrelevant for the coherence, which is 1 anyway; it only sets
        which wheels the excitation groups into one track).

    Examples
    --------
    >>> import numpy as np
    >>> FullyCorrelated()(np.array([0.01, 0.1, 1.0]), 1.8).tolist()
    [1.0, 1.0, 1.0]
    """

    exact_mixing: ClassVar[bool] = True

    def __init__(self, *, same_track: float | None = None):
        self._set_same_track(same_track)

    def _gamma(self, n, sep, road):
        return np.ones(n.shape)


class Uncorrelated(Coherence):
    """gamma = 0: tracks farther apart than ``same_track`` are independent profiles with the
    same PSD.

    Parameters
    ----------
    same_track : float, optional
        [m], default 0.05: wheels closer than this laterally (the front and rear wheels of a
        car whose tracks differ by a few millimetres) run on one track, not on independent
        profiles.

    Examples
    --------
    >>> import numpy as np
    >>> Uncorrelated()(np.array([0.1]), 0.0001)[0], Uncorrelated()(np.array([0.1]), 1.5)[0]
    (np.float64(1.0), np.float64(0.0))
    """

    default_same_track: ClassVar[float] = 0.05

    exact_mixing: ClassVar[bool] = True

    def __init__(self, *, same_track: float | None = None):
        self._set_same_track(same_track)

    def _gamma(self, n, sep, road):
        return np.zeros(n.shape)


class Isotropic(Coherence):
    """Coherence of a 2-D isotropic road: Heath's integral (Sun 2013, eq. 25 [sun2013];
    Heath 1987 [heath1987]).

    ``gamma(n) = 1 - (2 pi B / Gd(n)) integral_0^inf Gd(sqrt(n² + eta²)) J1(2 pi B eta) d eta``

    (eq. 25 written in cycles/m), evaluated numerically for any PSD model and vectorised over
    ``n``: composite 8-point Gauss–Legendre panels, 40 geometric ones near ``eta = 0`` and
    half a Bessel period wide beyond, up to ``eta_max`` [cycles/m], plus the leading
    asymptotic tail term ``Gd(r_max) J0(2 pi B eta_max) / (2 pi B)``. A band-limited PSD
    (``n_max``) is integrated exactly up to its edge ``eta = sqrt(n_max² - n²)``, where the
    integrand jumps to zero (no tail term). For a power law ``Gd ~ n^-w`` without ``n_max``
    the integral has the closed form

    ``gamma = 2^(1 - nu) / Gamma(nu) x^nu K_nu(x)``,  ``nu = w / 2``,  ``x = Omega B``

    (``Omega = 2 pi n``; ``K_nu`` the modified Bessel function of the second kind): the
    isotropic surface's 2-D spectrum goes as ``(n² + eta²)^-(w + 1)/2``, whose cosine
    transform across the tracks is Gradshteyn & Ryzhik's 3.771.2 [gradshteyn2007]. For
    ``w = 2`` it is ``Omega B K1(Omega B)``. An ``n_min`` does not change it where the PSD is
    not zero (Heath's integrand reads the PSD at ``sqrt(n² + eta²) >= n`` only), so it is
    used for such roads too, unless ``method="numeric"``; the numerical integral, whose
    nodes grow with the largest ``n``, is left to other shapes and to band-limited
    (``n_max``) roads. The numerical integrals are kept in
    :data:`ISOTROPIC_CACHE` by the values of the road's *shape* (gamma does not depend on the
    PSD's level: ISO 8608 classes A to H share one entry), the separation and ``n``;
    ``ISOTROPIC_CACHE.clear()`` empties it.

    Parameters
    ----------
    road : RoadPSD, optional
        The road PSD; by default the one the vehicle is driven on.
    method : {"auto", "numeric"}
        ``"auto"`` uses the closed form where it applies.
    eta_max : float, optional
        Upper limit of the numerical integral [cycles/m]; default ``max(100, 20 max(n))``.
    same_track : float, optional
        Same-track tolerance [m] (default 1e-6: gamma tends to 1 continuously).

    Examples
    --------
    >>> from randvib.road import ISO8608
    >>> g = Isotropic()(np.array([0.01, 0.1, 1.0]), 1.8, ISO8608("C"))
    >>> [round(float(x), 4) for x in g]
    [0.9821, 0.5484, 0.0001]

    A road falling as ``n^-2.5`` from ``n_min`` up: the closed form equals the numerical
    integral (to its 1e-6 accuracy):

    >>> from randvib.road import PowerLaw
    >>> road, n = PowerLaw(1e-4, w=2.5, n_min=0.011), np.array([0.05, 0.2, 1.0])
    >>> closed, numeric = Isotropic()(n, 1.8, road), Isotropic(method="numeric")(n, 1.8, road)
    >>> [round(float(x), 4) for x in closed], float(np.abs(closed - numeric).max()) < 1e-6
    ([0.8534, 0.2844, 0.0001], True)
    """

    def __init__(self, road: RoadPSD | None = None, *, method: str = "auto",
                 eta_max: float | None = None, same_track: float | None = None,
                 **renamed_keywords):
        if method not in ("auto", "numeric"):
            raise ValueError(f"method: must be 'auto' or 'numeric', got {method!r}")
        self.road = renamed(renamed_keywords, "psd", "road", road)
        reject_unknown(renamed_keywords)
        self.method = method
        self.eta_max = None if eta_max is None else check_positive("eta_max", eta_max)
        self._set_same_track(same_track)

    def __repr__(self) -> str:
        road = f"road={self.road!r}" if self.road is not None else ""
        return f"Isotropic({road}{self._same_track_repr(comma=bool(road))})"

    def _gamma(self, n, sep, road):
        model = self.road if self.road is not None else road
        if model is None:
            raise ValueError("road: Isotropic coherence needs the road PSD model")
        B = abs(sep)
        shape = model.shape_key()
        if (self.method == "auto" and isinstance(shape, tuple) and shape[0] == "power law"
                and model.n_max is None):
            return _power_law_coherence(n, B, model)
        key = (type(self), shape, float(B), self.eta_max, n)
        return np.array(ISOTROPIC_CACHE.get(key, lambda: self._numeric(n, B, model)))

    @staticmethod
    def _node_count(n_pos_min: float, B: float, eta_max: float) -> float:
        """Quadrature nodes :meth:`_nodes` will make (without making them)."""
        return 8.0 * (42 + max(eta_max - min(1.0 / B, eta_max), 0.0) / (0.5 / B))

    @staticmethod
    def _nodes(n_pos_min: float, B: float, eta_max: float):
        """Panel edges, quadrature nodes and weights on [0, eta_max] [cycles/m]."""
        lo = max(min(n_pos_min, 1.0 / B) * 1e-4, 1e-9)
        period = 1.0 / B  # J1(2 pi B eta) has period ~ 1/B in eta
        geo = np.geomspace(lo, min(period, eta_max), 40)
        lin = np.arange(geo[-1], eta_max, period / 2.0)
        edges = np.unique(np.concatenate([[0.0], geo, lin, [eta_max]]))
        a, b = edges[:-1, None], edges[1:, None]
        nodes = (0.5 * (b - a) * _GL_X + 0.5 * (b + a)).ravel()
        weights = (0.5 * (b - a) * _GL_W).ravel()
        return edges, nodes, weights

    def _numeric(self, n, B, model):
        flat = n.ravel()
        gd_n = np.asarray(model(flat), dtype=float)
        ok = (flat > 0) & (gd_n > 0)
        res = np.zeros(flat.shape)
        res[flat == 0] = 1.0
        if np.any(ok):
            c = _TWO_PI * B
            eta_max = self.eta_max or max(100.0, 20.0 * float(flat.max()))
            # a band-limited PSD vanishes for sqrt(n² + eta²) > n_max: integrate only up to
            # the band edge E(n) = sqrt(n_max² - n²), the panel holding E(n) by its own rule
            # (a jump inside a Gauss panel cost up to 0.02 in gamma near n_max)
            top = getattr(model, "n_max", None)
            if top is not None:
                eta_max = min(eta_max, float(top))
            nodes = self._node_count(float(flat[ok].min()), B, eta_max)
            rows = int(max(1, min(256, 16e6 // (8 * nodes))))       # ~16 MB of work per chunk
            # four node-long arrays (nodes, weights, J1 weights, panel ends) and a chunk's
            # temporaries (:data:`_CHUNK_TEMPORARIES` per row it holds)
            held = min(rows, int(np.count_nonzero(ok)))
            check_memory(8.0 * nodes * (4 + _CHUNK_TEMPORARIES * held), "n",
                         f"the isotropic coherence integral ({nodes:.3g} quadrature nodes "
                         f"for n up to {flat.max():.4g} cycles/m)")
            edges, eta, wts = self._nodes(float(flat[ok].min()), B, eta_max)
            j1w = special.j1(c * eta) * wts
            tail_j0 = special.j0(c * eta_max) / c
            panel_end = np.repeat(edges[1:], _GL_X.size)
            idx = np.flatnonzero(ok)
            for start in range(0, idx.size, rows):
                sub = idx[start:start + rows]
                nn = flat[sub]
                gd_r = np.asarray(model(np.hypot(nn[:, None], eta[None, :])), dtype=float)
                if top is None:
                    integral = gd_r @ j1w
                    integral += np.asarray(model(np.hypot(nn, eta_max))) * tail_j0
                else:
                    edge = np.sqrt(np.maximum(top ** 2 - nn ** 2, 0.0))
                    whole = panel_end[None, :] <= edge[:, None]
                    integral = np.where(whole, gd_r, 0.0) @ j1w
                    k = np.clip(np.searchsorted(edges, edge, side="right") - 1, 0,
                                edges.size - 2)
                    lo = edges[k]
                    half = 0.5 * (edge - lo)[:, None]
                    e = half * _GL_X[None, :] + (lo[:, None] + half)
                    g_part = np.asarray(model(np.hypot(nn[:, None], e)), dtype=float)
                    integral += (g_part * special.j1(c * e) * half * _GL_W).sum(axis=1)
                res[sub] = 1.0 - c * integral / gd_n[sub]
        return np.clip(res, -1.0, 1.0).reshape(n.shape)


def _power_law_coherence(n: np.ndarray, B: float, model: PowerLaw) -> np.ndarray:
    """Heath's integral in closed form for a power law ``Gd ~ n^-w`` without ``n_max``:
    ``gamma = 2^(1 - nu) / Gamma(nu) x^nu K_nu(x)``, ``nu = w / 2``, ``x = 2 pi n B``.

    An ``n_min`` changes nothing where the PSD is not zero: the integrand reads the PSD at
    ``sqrt(n² + eta²) >= n``, where it is the unbounded law. Below ``n_min`` (a zero PSD) the
    coherence is 0, and 1 at ``n = 0``, as the numerical integral gives."""
    nu = 0.5 * model.w
    x = _TWO_PI * n * B
    out = np.ones(n.shape)
    pos = x > 0
    xp = x[pos]
    if nu == 1.0:      # w = 2, Omega B K1(Omega B): 4x faster than the general form below
        g = xp * special.k1(xp)
    else:              # in logarithms: x^nu K_nu(x) of a tiny x
        with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
            log_g = ((1.0 - nu) * np.log(2.0) - special.gammaln(nu) + nu * np.log(xp)
                     + np.log(special.kve(nu, xp)) - xp)
        # kve overflows where x is so small that gamma is 1 to far below round-off, and
        # gives NaN above x ~ 1e9, where gamma ~ x^(nu - 1/2) e^-x underflowed long before
        g = np.where(np.isfinite(log_g), np.exp(log_g), np.where(xp < 1.0, 1.0, 0.0))
        g[xp > 800.0] = 0.0
    out[pos] = g
    if model.n_min is not None:
        out[(n > 0) & (np.asarray(model(n), dtype=float) <= 0)] = 0.0
    return np.clip(out, -1.0, 1.0)


class Parkhilovskii(Coherence):
    """Uncorrelation hypothesis of Parkhilovskii (Sun 2013, eq. 26–27 [sun2013]).

    The two tracks at ``+-B/2`` are ``xi = f(x) +- (B/2) c(x)`` with ``f`` the mean profile and
    ``c`` the cross-slope [rad], uncorrelated. Then ``G_track = G_f + (B/2)² G_c`` and the
    cross-spectrum is ``G_f - (B/2)² G_c`` (eq. 27 with the half-separation ``Y = B/2``), so
    ``gamma = (G_f - (B/2)² G_c) / (G_f + (B/2)² G_c)``.

    Parameters
    ----------
    mean_psd : RoadPSD
        PSD of the mean profile f [m³].
    slope_psd : RoadPSD
        PSD of the cross-slope c [rad²/(cycle/m)].
    same_track : float, optional
        Same-track tolerance [m] (default 1e-6: gamma tends to 1 continuously).

    Notes
    -----
    The track PSD this model implies is :meth:`track_psd`; pass :meth:`road` as the road model
    so that the auto-spectra are consistent with the coherence.

    Examples
    --------
    A cross-slope PSD a third of the mean profile's (per rad²): for tracks 2 m apart
    ``(B/2)² G_c = G_f / 3``, so ``gamma = (1 - 1/3) / (1 + 1/3) = 0.5`` at every ``n``:

    >>> import numpy as np
    >>> from randvib.road import PowerLaw
    >>> model = Parkhilovskii(PowerLaw(Gd0=256e-6), PowerLaw(Gd0=256e-6 / 3))
    >>> np.round(model(np.array([0.05, 0.1, 1.0]), 2.0), 12).tolist()
    [0.5, 0.5, 0.5]
    """

    def __init__(self, mean_psd: RoadPSD, slope_psd: RoadPSD, *,
                 same_track: float | None = None):
        if not callable(mean_psd) or not callable(slope_psd):
            raise TypeError("mean_psd, slope_psd: must be road PSD models (callables of n)")
        self.mean_psd = mean_psd
        self.slope_psd = slope_psd
        self._set_same_track(same_track)

    def track_psd(self, n, separation: float) -> np.ndarray:
        """Auto-PSD of one track ``G_f + (B/2)² G_c`` [m³].

        Parameters
        ----------
        n : array_like
            Spatial frequencies [cycles/m], >= 0.
        separation : float
            Distance ``B`` between the two tracks [m].

        Returns
        -------
        numpy.ndarray
            One-sided PSD of each track [m³] (per cycle/m), shape of ``n`` (the PSD models'
            result type: a float for a scalar ``n`` with the power laws).

        Examples
        --------
        >>> import numpy as np
        >>> from randvib.road import PowerLaw
        >>> model = Parkhilovskii(PowerLaw(Gd0=256e-6), PowerLaw(Gd0=256e-6 / 3))
        >>> g = model.track_psd([0.1, 1.0], 2.0)       # 256e-6 (4/3) (n / 0.1)^-2 [m³]
        >>> np.round(g * 1e6, 6).tolist()
        [341.333333, 3.413333]
        """
        n = _n_array(n)
        return self.mean_psd(n) + (0.5 * separation) ** 2 * self.slope_psd(n)

    def road(self, separation: float) -> RoadPSD:
        """A RoadPSD equal to :meth:`track_psd` for tracks ``separation`` [m] apart.

        Parameters
        ----------
        separation : float
            Distance between the two tracks [m].

        Returns
        -------
        RoadPSD
            The track PSD ``Gd(n)`` [m³] as a road model (to drive a vehicle on, so that the
            auto-spectra are consistent with the coherence).

        Examples
        --------
        >>> from randvib.road import PowerLaw
        >>> model = Parkhilovskii(PowerLaw(Gd0=256e-6), PowerLaw(Gd0=256e-6 / 3))
        >>> road = model.road(2.0)
        >>> bool(road(0.3) == model.track_psd(0.3, 2.0))
        True
        """
        return _ParkhilovskiiTrack(self, float(separation))

    def _gamma(self, n, sep, road):
        gf = self.mean_psd(n)
        gc = (0.5 * sep) ** 2 * self.slope_psd(n)
        den = gf + gc
        out = np.zeros(n.shape)
        np.divide(gf - gc, den, out=out, where=den > 0)
        return out


class _ParkhilovskiiTrack(RoadPSD):
    """The track PSD of a :class:`Parkhilovskii` model (its :meth:`~Parkhilovskii.road`):
    the model and the separation are attributes, so that caches keyed by value tell two
    tracks apart."""

    def __init__(self, model: Parkhilovskii, separation: float):
        self.model = model
        self.separation = separation

    def _gd(self, n):
        return self.model.track_psd(n, self.separation)

    def _describe(self):
        return f"Parkhilovskii track, B={self.separation}"


class Shift(Coherence):
    """Shift hypothesis of Sun & Su: complex coherence ``e^{i 2 pi n s}`` (Sun 2013,
    eq. 28–34 [sun2013]).

    The profile of track ``j`` equals that of track ``k`` shifted by a spatial lag ``s_jk``:
    ``xi_j(x) = xi_k(x + s_jk)``, so ``G_jk = G e^{i Omega s_jk}`` (eq. 34 with our
    ``E[Xi_j conj(Xi_k)]`` convention).

    Parameters
    ----------
    lag : float
        Spatial lag ``s`` [m] of the track on the left (larger ``y``) relative to the one on the
        right.
    width : float, optional
        Separation [m] at which ``lag`` applies; the lag then scales linearly with separation,
        ``s_jk = lag (y_j - y_k) / width``, which keeps the matrix positive semi-definite for any
        number of tracks (and tends to 1 continuously as the separation vanishes). Without it
        the lag is ``lag * sign(y_j - y_k)`` (two tracks).
    same_track : float, optional
        Same-track tolerance [m]: default 1e-6 with a ``width``, 0.05 without (where the
        full lag would apply to tracks a millimetre apart).

    Examples
    --------
    A lag of 1 m is a quarter wavelength at ``n = 0.25`` cycles/m: ``gamma = e^{i pi/2} = i``
    for the left track, ``-i`` seen from the right; with ``width=1.5`` tracks 0.75 m apart
    have half the lag, ``gamma = e^{i pi/4}``:

    >>> import numpy as np
    >>> n = np.array([0.25])
    >>> np.round(Shift(1.0)(n, 1.5), 12).tolist(), np.round(Shift(1.0)(n, -1.5), 12).tolist()
    ([1j], [-1j])
    >>> round(float(np.angle(Shift(1.0, width=1.5)(n, 0.75)[0])) / np.pi, 12)
    0.25
    """

    is_complex = True

    def __init__(self, lag: float, width: float | None = None, *,
                 same_track: float | None = None):
        self.lag = float(lag)
        if not np.isfinite(self.lag):
            raise ValueError(f"lag: must be finite, got {lag!r}")
        self.width = None if width is None else check_positive("width", width)
        self._set_same_track(same_track)

    @property
    def same_track(self) -> float:
        """Tolerance [m] (default 1e-6 with a ``width``, 0.05 without)."""
        return self.__dict__.get("_same_track", 1e-6 if self.width else 0.05)

    def __repr__(self) -> str:
        return f"Shift(lag={self.lag}, width={self.width}{self._same_track_repr(True)})"

    def _gamma(self, n, sep, road):
        s = self.lag * (sep / self.width if self.width else np.sign(sep))
        return np.exp(1j * _TWO_PI * n * s)


class Empirical(Coherence):
    """Empirical coherence of Chen et al. (2019) eq. 10, real, made consistent at small
    separations.

    Published form, for a track width (tread) ``B`` [m]: ``coh²(n) = (1 - b n)^r`` for
    ``n <= 0.1``, ``(1 - 0.1 b)^r`` for ``0.1 < n <= 2`` and 0 beyond [n in cycles/m], with
    ``r = 4 B`` and ``b = 10 (1 - 0.1^(1/r))``, so that ``coh²(0.1) = 0.1`` whatever the
    width. It was fitted for vehicle treads; used as is for two tracks a few centimetres
    apart it would make them nearly independent (and below about 1.5 cm ``1 - 0.1 b``
    cancels to 0 in floating point), while a road surface that is continuous in space is
    fully coherent at zero separation.

    randvib therefore uses the published form for separations ``|B| >= min_separation``
    (default 1 m, below every vehicle tread) and, below, scales its logarithm linearly
    with the separation, ``coh²(n; B) = coh²(n; min_separation)^(|B| / min_separation)``
    — the exponential decay with separation of a homogeneous field — which is continuous at
    ``min_separation`` and tends to 1 as ``B -> 0``. Everything is evaluated in logarithms
    (``log1p``/``expm1``), so nothing cancels. The coherence is ``gamma = sqrt(coh²)``.

    Parameters
    ----------
    min_separation : float
        Separation [m] below which the published form is replaced by the decay above.
    same_track : float, optional
        Same-track tolerance [m] (default 1e-6: gamma tends to 1 continuously).

    References
    ----------
    Y. Chen, Y. Zhang, F. Du, L. Wang, Y. Wan (2019), "Dynamic modeling and simulation of
    4X4 wheeled vehicle", J. Phys.: Conf. Ser. 1303 012060, eq. 10.

    Examples
    --------
    >>> import numpy as np
    >>> g = Empirical()
    >>> [round(float(g(np.array([0.1]), B)[0] ** 2), 4) for B in (1.8, 1.0, 0.1, 0.001)]
    [0.1, 0.1, 0.7943, 0.9977]
    """

    _LN_01 = float(np.log(0.1))

    def __init__(self, min_separation: float = 1.0, *, same_track: float | None = None):
        self.min_separation = check_positive("min_separation", min_separation)
        self._set_same_track(same_track)

    def __repr__(self) -> str:
        return (f"Empirical(min_separation={self.min_separation}"
                f"{self._same_track_repr(True)})")

    def _gamma(self, n, sep, road):
        B = abs(sep)
        width = max(B, self.min_separation)
        r = 4.0 * width
        one_minus_q = -np.expm1(self._LN_01 / r)             # 1 - 0.1^(1/r) = 0.1 b
        # log coh² = r log(1 - b min(n, 0.1)) on n <= 2; the plateau is exactly log 0.1 (for
        # a width of a few mm, 0.1^(1/r) underflows: coh² is then exactly 0 at n = 0.1)
        with np.errstate(divide="ignore"):
            log_coh2 = r * np.log1p(-one_minus_q * 10.0 * np.minimum(n, 0.1))
        log_coh2 *= B / width                                 # 1 at and above min_separation
        gamma = np.exp(0.5 * log_coh2)
        return np.where(n > 2.0, 0.0, gamma)


class RationalCoherence(Coherence):
    """Rational coherence of Project Chrono's ``RandomSurfaceTerrain`` [chrono].

    ``gamma = (1 + (Omega B^a / omega_p)^w)^(-p)`` with ``Omega = 2 pi n`` [rad/m] and ``B`` the
    track separation [m]. Chrono's presets per ISO class (with ``a = 1``, ``w = 2``):
    A (8.5, 3.5), B (5.3, 2.2), C (3.0, 1.3), D (1.6, 0.8), E (0.8, 0.5) as
    ``(omega_p, p)``; use :meth:`for_iso_class`.

    Parameters
    ----------
    omega_p : float
        Corner wavenumber [rad/m] (for ``a = 1``; in general [rad m^(a-1)]).
    p : float
        Decay exponent.
    w : float
        Waviness (the road's ``w`` in Chrono), default 2.
    a : float
        Exponent of the track width, default 1.
    same_track : float, optional
        Same-track tolerance [m] (default 1e-6: gamma tends to 1 continuously).

    Examples
    --------
    Where ``Omega B / omega_p = 1`` (``B = 1.5`` m, ``Omega = 2`` rad/m with the class C
    preset ``omega_p = 3``), ``gamma = 2^-p``:

    >>> import numpy as np
    >>> model = RationalCoherence(omega_p=3.0, p=1.3)
    >>> n = 2.0 / (2 * np.pi)                                     # [cycles/m]
    >>> round(float(model(np.array([n]), 1.5)[0]), 6), round(2 ** -1.3, 6)
    (0.406126, 0.406126)
    """

    ISO_PRESETS: ClassVar[dict[str, tuple[float, float]]] = {
        "A": (8.5, 3.5), "B": (5.3, 2.2), "C": (3.0, 1.3), "D": (1.6, 0.8), "E": (0.8, 0.5)}

    def __init__(self, omega_p: float, p: float, w: float = 2.0, a: float = 1.0, *,
                 same_track: float | None = None):
        self.omega_p = check_positive("omega_p", omega_p)
        self.p = check_positive("p", p)
        self.w = check_positive("w", w)
        self.a = check_positive("a", a)
        self._set_same_track(same_track)

    @classmethod
    def for_iso_class(cls, road_class: str) -> RationalCoherence:
        """Chrono's preset for ISO 8608 class A–E.

        Parameters
        ----------
        road_class : str
            ISO 8608 class letter, ``"A"`` to ``"E"`` (case-insensitive).

        Returns
        -------
        RationalCoherence
            With Chrono's ``(omega_p [rad/m], p)`` for that class, ``w = 2``, ``a = 1``.

        Raises
        ------
        ValueError
            For a class without a preset (F-H or not a letter).

        Examples
        --------
        >>> RationalCoherence.for_iso_class("c")
        RationalCoherence(omega_p=3.0, p=1.3, w=2.0, a=1.0)
        """
        key = str(road_class).strip().upper()
        if key not in cls.ISO_PRESETS:
            raise ValueError(
                f"road_class: Chrono defines presets for A–E only, got {road_class!r}")
        return cls(*cls.ISO_PRESETS[key])

    def __repr__(self) -> str:
        return (f"RationalCoherence(omega_p={self.omega_p}, p={self.p}, w={self.w}, a={self.a}"
                f"{self._same_track_repr(True)})")

    def _gamma(self, n, sep, road):
        x = _TWO_PI * n * abs(sep) ** self.a / self.omega_p
        return (1.0 + x ** self.w) ** (-self.p)
