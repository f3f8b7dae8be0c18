"""Which response variances are infinite in theory, and grids that miss the road.

A response PSD on a finite grid is always finite, but its integral over all frequencies
need not be. Two causes are decided here from the model itself, never from the user's grid:

* **a white-noise (or red-noise) limit at an end of the spectrum**. Where the road has no
  band limit its temporal PSD keeps a power law ``G(f) ~ f^s`` (:meth:`RoadPSD.tail_slopes`).
  The response ``Y = H L`` (the FRF times the road factor, with the wheelbase delays and the
  coherence between tracks) then behaves as ``|Y|² ~ f^(2k) G(f)``, and its variance
  diverges at high frequency when ``2k + s >= -1`` (a tire force with tire damping, ``k = 1``,
  on a ``w = 2`` road) and at low frequency when ``2k + s <= -1`` (a body displacement,
  ``k = 0``, on a road without ``n_min``). The effective order ``k`` — in which delays and
  coherence may cancel wheel inputs against each other, making it larger than any single
  wheel's — is read off the exact response far outside the model's dynamics: a decade below
  a hundredth of the slowest mode (and of ``v / span``, where delays and coherence are in
  their asymptotic regime) and a decade above twenty times the fastest mode, the
  band-averaged log-log slope of ``|Y|²`` minus that of ``G``; on one profile or on fully
  correlated or independent tracks also three decades further down, the lower reading
  kept (wheel inputs that nearly cancel, e.g. front and rear tracks of slightly different
  widths, hand the low end to a lower order only there).
* **an undamped mode** (damping ratio 0) that the road excites and the output observes.

Both are reported as :class:`~randvib.spectra.Divergence` entries, which make the
:class:`~randvib.spectra.Spectrum` return ``inf`` with the reason.
"""

from __future__ import annotations

import math
from typing import cast

import numpy as np

from .road.excitation import excitation
from .spectra import Divergence
from .vehicle.frf import UNDAMPED
from .warnings import GridResolutionWarning, VarianceTruncationWarning, warn

__all__ = ["DEEP_DECADES", "EndBehaviour", "check_input_coverage", "check_modes_on_grid",
           "divergent_outputs",
           "effective_order", "end_behaviour", "reads_deep_band",
           "response_divergences"]

_EXCITED = 1e-12        # relative size below which a residue cancels
_ZERO = 1e-14           # far PSD below this share of the uncancelled one: it vanishes
#: ... or below this multiple of the rounding floor of its modal sum, (eps sum |terms|)²:
#: an output that is zero in theory (a roll on a single-profile road) can be a sum of
#: terms that cancel far below the dynamics, leaving rounding noise (measured on the library
#: vehicles: such noise at <= 0.12 times the floor, genuine outputs at >= 1.7e4 times it)
_NOISE = 1e2 * np.finfo(float).eps ** 2
_POINTS = 17            # a far band (a decade) is a 17-point log grid ...
_ENDS = _POINTS // 3    # ... of which only the first and last 5 are evaluated
#: Decades between the low band and a second one below it, read where the road factor is
#: exact that far down (``Coherence.exact_mixing``: one profile, fully correlated or
#: independent tracks). Terms of an FRF may nearly cancel down to far below the dynamics
#: (the body's warp when the front and rear tracks differ by 0.8 %, on independent
#: tracks: a stroke follows the road height below ~3e-4 cycles/m, its velocity above), so
#: the low end's order is the lower of the two bands' readings (a sum of powers of f only
#: flattens towards 0 Hz; the deeper band may vanish into rounding, never gain a term).
DEEP_DECADES = 3.0
#: ... where a reading counts only above this multiple of the rounding floor times the
#: square of the design's pole spread ``max |lambda| / min |lambda|``: that far down the
#: rounding of the modal residues and of the slow poles shows (library vehicles, spread
#: 6-12: up to 12 % apart from stacked solves below 4e10 eps² floor, within 1e-6 above
#: 1e12; a half car with 100 times its damping, spread 4e4: pure rounding at 3e14; a
#: genuine lower order, the stroke of tracks of unequal widths, at 1e25)
_TRUST = 1e12 * np.finfo(float).eps ** 2


def _far_grids(fn: np.ndarray, speed: float,
               wheel_positions) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The far bands [Hz], (10,) each: a decade below ``f_lo``, a decade above ``f_hi`` and
    a decade :data:`DEEP_DECADES` decades below the first, each the first and last ``_ENDS``
    points of a ``_POINTS``-point log grid (the slope is read off the means of these two
    ends; the points between them are not evaluated)."""
    fn = fn[np.isfinite(fn) & (fn > 0)]
    xs = [float(w[1]) for w in wheel_positions]
    ys = [float(w[2]) for w in wheel_positions]
    scale = max(max(xs) - min(xs), max(ys) - min(ys), 0.1)
    f_lo = 0.01 * min(float(fn.min()) if fn.size else 1.0, speed / scale)
    f_hi = 20.0 * (float(fn.max()) if fn.size else 1.0)
    # snapped outwards to quarter decades: only further into the asymptotic regime, and
    # designs of a sweep share a few grids (their excitations are cached by value)
    f_lo = 10.0 ** (math.floor(4.0 * math.log10(f_lo)) / 4.0)
    f_hi = 10.0 ** (math.ceil(4.0 * math.log10(f_hi)) / 4.0)
    # (a decade each: exp of a linear grid is geomspace without its per-call overhead)
    decade = np.linspace(-np.log(10.0), 0.0, _POINTS)
    decade = np.concatenate([decade[:_ENDS], decade[-_ENDS:]])
    low = np.exp(np.log(f_lo) + decade)
    return low, np.exp(np.log(10.0 * f_hi) + decade), low * 10.0 ** -DEEP_DECADES


def effective_order(measured: np.ndarray) -> np.ndarray:
    """The effective FRF order ``k`` from a measured ``2k`` (the log-log slope of a far
    response PSD less that of the road): snapped to an integer within 0.1 (the asymptotic
    regime is only approached), fractional orders (coherence) kept.

    Parameters
    ----------
    measured : numpy.ndarray
        ``2k`` [dimensionless].

    Returns
    -------
    numpy.ndarray
        ``k`` [dimensionless], the shape of ``measured``.

    Examples
    --------
    >>> import numpy as np
    >>> effective_order(np.array([1.9, 2.3, -4.05])).tolist()
    [1.0, 1.15, -2.0]
    """
    k = measured / 2.0
    snapped = np.round(k)
    return np.where(np.abs(k - snapped) < 0.1, snapped, k)


def reads_deep_band(coherence) -> bool:
    """Whether the low end is read again :data:`DEEP_DECADES` decades further down: on one
    profile (``coherence`` None) or tracks fully correlated or independent
    (``Coherence.exact_mixing``), where the road factor stays exact that far down.

    Parameters
    ----------
    coherence : Coherence or None
        The coherence between the tracks (None: one profile).

    Returns
    -------
    bool
        True where the deep band is read.

    Examples
    --------
    >>> import randvib as rv
    >>> [reads_deep_band(c) for c in (None, rv.road.Uncorrelated(), rv.road.Isotropic())]
    [True, True, False]
    """
    return coherence is None or bool(getattr(coherence, "exact_mixing", False))


class EndBehaviour:
    """The exponents ``e`` of ``G_y ~ f^e`` at the unbounded ends of the road, per design
    and output (NaN where the end is band-limited or the output vanishes there).

    Attributes
    ----------
    low, high : ndarray (B, p)
        Exponents below the model's dynamics and above them.
    orders : dict
        ``{"low"/"high": (B, p)}`` effective FRF orders ``k`` (for the messages).
    slopes : dict
        ``{"low"/"high": s}`` the road's tail slopes.

    Examples
    --------
    An output with ``G_y ~ f^-1`` at the top does not integrate (its variance is infinite);
    ``f^-4`` does, and so does ``f^0`` at the bottom:

    >>> import numpy as np
    >>> ends = EndBehaviour(np.array([[0.0, -2.0]]), np.array([[-4.0, -1.0]]), {}, {})
    >>> ends.diverging().tolist()
    [[False, True]]
    """

    def __init__(self, low, high, orders, slopes):
        self.low, self.high, self.orders, self.slopes = low, high, orders, slopes

    def diverging(self, order: float = 0.0) -> np.ndarray:
        """Boolean (B, p): the spectral moment of ``order`` is infinite at one end.

        Parameters
        ----------
        order : float, default 0
            The moment ``lambda_order = integral omega^order G df``: 0 is the variance,
            2 the velocity variance (zero-crossing rate), 4 the acceleration variance
            (peak rate).

        Returns
        -------
        numpy.ndarray
            True where ``high + order >= -1`` or ``low + order <= -1`` (``omega^order G``
            does not integrate there).

        Examples
        --------
        >>> import numpy as np
        >>> ends = EndBehaviour(np.array([[-1.0, 0.0]]), np.array([[-3.0, -4.0]]), {}, {})
        >>> ends.diverging().tolist(), ends.diverging(2).tolist()
        ([[True, False]], [[True, False]])
        >>> ends.diverging(4).tolist()               # -4 + 4 >= -1 at the top
        [[True, True]]
        """
        with np.errstate(invalid="ignore"):
            return (self.high + order >= -1.0 - 1e-9) | (self.low + order <= -1.0 + 1e-9)


def _far_responses(maps, f: np.ndarray, L: np.ndarray):
    """``(G_road, G_y, reference, floor)`` on the few far frequencies ``f`` [Hz]:

    * ``G_road`` (nf,): the road PSD per wheel, ``sum_jt |L_jt|² / N`` [m²/Hz];
    * ``G_y`` (B, p, nf): the far PSDs ``sum_t |(H L)_pt|²`` [unit²/Hz];
    * ``reference`` (B, p, nf): those of independent wheel inputs of the same level,
      ``sum_j |H_pj|² G_road`` [unit²/Hz];
    * ``floor`` (B, p, nf): ``sum_t (sum_j M_pj |L_jt|)²`` with ``M_pj`` the sum of the
      magnitudes of the terms that make ``H_pj`` [unit²/Hz]: ``eps² floor`` is the
      rounding floor of ``G_y``.

    ``H`` (B, p, N, nf) is the FRF of the real modal form (module
    :mod:`randvib.vehicle.realmodal`), ``z = (Q0 + s Q1 + s² Q2) / det_k(s)``,
    ``H = C_eff z + D0 + s D1``: one real-times-complex product over the basis
    ``s^i / det_k(s)`` (i = 0, 1, 2 for every block k) and ``1, s``, whose coefficients are
    the residues ``(C_eff Q_i)_k`` per block and ``D0, D1``."""
    N, _, nf = L.shape
    G_road = np.einsum("jtf,jtf->f", L.real, L.real) + np.einsum("jtf,jtf->f", L.imag, L.imag)
    G_road /= N
    B, m, _ = maps.Q.shape
    n, G = m // 2, maps.G
    p = G.shape[1]
    w = 2.0 * np.pi * f
    q = 3 * n + 2                                        # basis functions
    R = np.empty((B, p, N, q))                           # their real coefficients
    C_blocks = G[:, :, :m].reshape(B, p, n, 2).transpose(0, 2, 1, 3)      # (B, n, p, 2)
    residues = (C_blocks @ maps.Q.reshape(B, n, 2, 3 * N)).reshape(B, n, p, 3, N)
    R[..., :3 * n].reshape(B, p, N, 3, n)[...] = residues.transpose(0, 2, 4, 3, 1)
    R[..., 3 * n] = G[:, :, m:m + N]
    R[..., 3 * n + 1] = G[:, :, m + N:]
    basis = np.empty((B, q, nf), complex)
    poles = basis[:, :3 * n].reshape(B, 3, n, nf)
    np.reciprocal(maps.c0[..., None] + w * (1j * maps.c1[..., None] - w), out=poles[:, 0])
    np.multiply(poles[:, 0], 1j * w, out=poles[:, 1])
    np.multiply(poles[:, 0], -(w * w), out=poles[:, 2])
    basis[:, 3 * n] = 1.0
    basis[:, 3 * n + 1] = 1j * w
    # real coefficients times complex columns: one real product on the float view
    H = (R.reshape(B, p * N, q) @ basis.view(float)).view(complex).reshape(B, p, N, nf)
    Y = H[:, :, 0, None] * L[0]
    for j in range(1, N):                                                  # (few wheels)
        Y += H[:, :, j, None] * L[j]                                       # (B, p, T, nf)
    G_y = (Y.real ** 2 + Y.imag ** 2).sum(axis=2)
    reference = (H.real ** 2 + H.imag ** 2).sum(axis=2)
    reference *= G_road
    # the same sums over the magnitudes of their terms: the scale of their rounding
    M = (np.abs(R).reshape(B, p * N, q) @ np.abs(basis)).reshape(B, p, N, nf)
    L_abs = np.abs(L)
    Y_abs = M[:, :, 0, None] * L_abs[0]
    for j in range(1, N):
        Y_abs += M[:, :, j, None] * L_abs[j]
    floor = (Y_abs * Y_abs).sum(axis=2)
    return G_road, G_y, reference, floor


def end_behaviour(maps, road, coherence, speed: float, wheel_positions) -> EndBehaviour:
    """The end exponents (:class:`EndBehaviour`) of B designs given by their real modal
    forms ``maps`` (:class:`~randvib.vehicle.realmodal.RealModalMaps`).

    An output whose far PSD is below ``1e-14`` of what its wheels would give with
    independent inputs cancels to round-off there (e.g. a roll on a single-profile road), and
    so does one within 100 ``eps²`` of the rounding floor of its modal sum (the same roll
    far below the dynamics, at a walking speed, where each wheel's FRF is itself a sum of
    cancelling terms): it vanishes, it has no trend. The low end is read a second time
    three decades further down where the road factor is exact there (one profile, fully
    correlated or independent tracks), the lower order kept; all far bands are evaluated
    in one excitation and one modal evaluation.

    Parameters
    ----------
    maps : RealModalMaps
        The real modal forms of the B designs (``VehicleModel.real_modal_form(outputs)``),
        p outputs each.
    road : RoadPSD
        The road; its spatial PSD is one-sided per cycle/m, and its tail slopes
        (:meth:`~randvib.road.RoadPSD.tail_slopes`, None where band-limited) decide which
        ends are looked at.
    coherence : Coherence or None
        Coherence between distinct tracks (None: one profile, fully correlated).
    speed : float
        Vehicle speed [m/s], > 0.
    wheel_positions : sequence of (name, x, y)
        Wheel layout in the vehicle frame [m].

    Returns
    -------
    EndBehaviour
        Exponents ``e`` of ``G_y ~ f^e`` (G_y one-sided per Hz) at each unbounded end
        [dimensionless], (B, p) each, with the effective FRF orders and the road slopes.

    Examples
    --------
    A quarter car on an ISO 8608 road without band limits (temporal slope ``s = -2`` at
    both ends): ``G_y ~ f^(2k + s)`` with ``|H| ~ f^k``. The body follows the road at low
    frequency (displacement ``k = 0``, acceleration ``k = 2``) and is isolated from it at
    high frequency (``k = -2`` and ``0``); the damped tire passes the road velocity to the
    tire force at high frequency (``k = 1``: ``e = 0``, an infinite variance):

    >>> import randvib as rv
    >>> car = rv.vehicles.quarter_car()
    >>> maps = car.real_modal_form(["body.disp", "body.accel", "tire.W.force"])
    >>> ends = end_behaviour(maps, rv.road.ISO8608("C"), None, 20.0, car.wheel_positions)
    >>> ends.slopes
    {'low': -2.0, 'high': -2.0}
    >>> ends.low.tolist(), ends.high.tolist()
    ([[-2.0, 2.0, 2.0]], [[-6.0, -2.0, 0.0]])
    >>> ends.diverging().tolist()            # variance: body.disp at 0 Hz, the force at inf
    [[True, False, True]]
    """
    B, p = maps.G.shape[:2]
    s_low, s_high = road.tail_slopes()
    fn = np.sqrt(np.abs(maps.c0)).ravel() / (2.0 * np.pi)
    out = {"low": np.full((B, p), np.nan), "high": np.full((B, p), np.nan)}
    orders = {"low": np.full((B, p), np.nan), "high": np.full((B, p), np.nan)}
    low, high, deep = _far_grids(fn, speed, wheel_positions)
    deep_too = reads_deep_band(coherence)
    ends = [(where, slope, f) for where, slope, f in zip(       # (increasing f)
        ("deep", "low", "high"), (s_low, s_low, s_high), (deep, low, high), strict=True)
        if slope is not None and np.isfinite(slope) and (where != "deep" or deep_too)]
    if not ends:
        return EndBehaviour(out["low"], out["high"], orders, {"low": s_low, "high": s_high})
    f_all = np.concatenate([f for _, _, f in ends])
    L = cast(np.ndarray, excitation(road, f_all, speed, wheel_positions,
                                    coherence=coherence).factor)
    G_road, G_y, reference, floor = _far_responses(maps, f_all, L)
    # every band at once: (..., band, end, point), the ends the first and last _ENDS points
    nb, k = len(ends), _ENDS
    y = G_y.reshape(B, p, nb, 2, k).sum(axis=-1)
    road_sums = G_road.reshape(nb, 2, k).sum(axis=-1)
    log_f = np.log(f_all).reshape(nb, 2, k).sum(axis=-1)
    span = (log_f[:, 1] - log_f[:, 0]) / k            # mean log f of the top end less the bottom's
    with np.errstate(divide="ignore", invalid="ignore"):
        # log-log slopes between the ends' means (k cancels), the road's taken off
        k_order = effective_order((np.log(y[..., 1] / y[..., 0])
                          - np.log(road_sums[:, 1] / road_sums[:, 0])) / span)
    y_band = y.sum(axis=-1)
    floor_band = floor.reshape(B, p, nb, 2 * k).sum(axis=-1)
    vanishes = (y_band <= _ZERO * reference.reshape(B, p, nb, 2 * k).sum(axis=-1)) \
        | (y_band <= _NOISE * floor_band)
    if ends[0][0] == "deep":                 # (read there only far above the rounding)
        spread = _pole_spread(maps.c0, maps.c1)[:, None]
        with np.errstate(over="ignore", invalid="ignore"):
            vanishes[..., 0] |= ~(y_band[..., 0] > _TRUST * spread * spread * floor_band[..., 0])
    k_order = np.where(vanishes, np.nan, k_order)
    excited = np.all(G_road.reshape(nb, 2 * k) > 0, axis=-1)
    read = {where: k_order[..., i] for i, (where, _, _) in enumerate(ends) if excited[i]}
    if "deep" in read:          # the lower reading of the two low bands (NaN: vanished)
        read["low"] = np.fmin(read.get("low", np.nan), read.pop("deep"))
    for where, slope in (("low", s_low), ("high", s_high)):
        if where in read:
            orders[where] = read[where]
            out[where] = 2.0 * read[where] + slope
    return EndBehaviour(out["low"], out["high"], orders, {"low": s_low, "high": s_high})


def _pole_spread(c0: np.ndarray, c1: np.ndarray) -> np.ndarray:
    """``max |lambda| / min |lambda|`` of each design's eigenvalues (B,), from its blocks
    ``s² + c1 s + c0`` (B, n): ``sqrt(c0)`` for a complex pair, the two real roots'
    magnitudes for an overdamped block; inf with a zero eigenvalue (a rigid-body mode)."""
    disc = np.sqrt(np.maximum(c1 * c1 - 4.0 * c0, 0.0))
    big = np.maximum(0.5 * (np.abs(c1) + disc), np.sqrt(np.abs(c0)))   # the larger root
    with np.errstate(divide="ignore", invalid="ignore"):
        small = np.abs(c0) / big                             # the product of the roots is c0
        return np.where(small.min(axis=1) > 0, big.max(axis=1) / small.min(axis=1), np.inf)


def _end_reason(label, where, order, slope, exponent, moment: float = 0.0) -> str:
    follows = {1.0: "the road velocity", 0.0: "the road height"}.get(
        float(order), f"the road height times f^{order:.3g}")
    what = "infinite variance" if moment == 0 else (
        f"infinite spectral moment lambda_{moment:g} (omega^{moment:g} G does not integrate)")
    if where == "high":
        return (f"{label}: {what} — the road PSD (~ n^{slope:.3g}) has no upper "
                f"band limit and {label} follows {follows} at high frequency, so its PSD "
                f"decays only as f^{exponent:.3g} (with a point-contact tire, tire damping "
                "passes the road velocity to the tire force); band-limit the road (n_max)")
    return (f"{label}: {what} — the road PSD (~ n^{slope:.3g}) has no lower band "
            f"limit and {label} follows {follows} at low frequency, so its PSD grows as "
            f"f^{exponent:.3g} towards 0 Hz; band-limit the road (n_min)")


def _undamped(c0: np.ndarray, c1: np.ndarray) -> np.ndarray:
    """Boolean, the shape of ``c0``: the blocks that are undamped oscillators."""
    under = (c0 > 0) & (c1 * c1 < 4.0 * c0)
    zeta = np.where(under, c1 / (2.0 * np.sqrt(np.where(under, c0, 1.0))), np.inf)
    return under & (np.abs(zeta) < UNDAMPED)


def _mode_excitations(maps, b: int, road, coherence, speed, wheel_positions):
    """``(frequency [Hz], seen (p,) bool)`` for each undamped block of design ``b`` that the
    road excites at its natural frequency and an output observes."""
    Q, G = maps.Q[b], maps.G[b, :, :maps.Q.shape[1]]
    for k in np.flatnonzero(_undamped(maps.c0[b], maps.c1[b])):
        fn = float(np.sqrt(maps.c0[b, k]) / (2.0 * np.pi))
        L = cast(np.ndarray, excitation(road, [fn], speed, wheel_positions,
                                        coherence=coherence).factor)[:, :, 0]
        if not np.any(L):
            continue
        N = L.shape[0]
        s = 2j * np.pi * fn
        blk = slice(2 * k, 2 * k + 2)
        num = (Q[blk, :N] + s * Q[blk, N:2 * N] + s * s * Q[blk, 2 * N:]) @ L     # (2, T)
        g = G[:, blk]                                                             # (p, 2)
        seen = np.sum(np.abs(g @ num) ** 2, axis=1) > _EXCITED * np.sum(g ** 2, axis=1) \
            * np.sum(np.abs(num) ** 2)
        yield fn, seen


def divergent_outputs(maps, road, coherence, speed: float, wheel_positions,
                      orders=(0,)) -> tuple[np.ndarray, np.ndarray]:
    """Which outputs of each of B designs have infinite spectral moments (the batched form
    of :func:`response_divergences`, for a sweep's chunk of designs).

    Parameters
    ----------
    maps : RealModalMaps
        The real modal forms of the B designs.
    road, coherence, speed, wheel_positions
        The excitation (speed in m/s, wheel positions in m).
    orders : sequence of float, default (0,)
        The moments ``lambda_k`` asked about (0: the variance).

    Returns
    -------
    at_ends : ndarray of bool, (B, p, len(orders))
        Infinite because of an end of the spectrum, per order.
    at_modes : ndarray of bool, (B, p)
        Infinite (every order) because of an undamped mode the road excites.

    Examples
    --------
    A quarter car on an ISO 8608 road without band limits (temporal PSD ``~ f^-2`` at
    both ends, see :func:`end_behaviour`): the body displacement ``~ f^-2`` at 0 Hz has an
    infinite variance but a finite ``lambda_2``; the body acceleration ``~ f^-2`` at high
    frequency has a finite variance and an infinite ``lambda_2``; the car is damped, so no
    mode diverges:

    >>> import randvib as rv
    >>> car = rv.vehicles.quarter_car()
    >>> maps = car.real_modal_form(["body.disp", "body.accel"])
    >>> at_ends, at_modes = divergent_outputs(maps, rv.road.ISO8608("C"), None, 20.0,
    ...                                       car.wheel_positions, orders=(0, 2))
    >>> at_ends.tolist(), at_modes.tolist()
    ([[[True, False], [False, True]]], [[False, False]])
    """
    ends = end_behaviour(maps, road, coherence, speed, wheel_positions)
    at_ends = np.stack([ends.diverging(k) for k in orders], axis=-1)
    at_modes = np.zeros(at_ends.shape[:2], dtype=bool)
    for b in np.flatnonzero(np.any(_undamped(maps.c0, maps.c1), axis=1)):  # (few, if any)
        for _, seen in _mode_excitations(maps, int(b), road, coherence, speed,
                                         wheel_positions):
            at_modes[b] |= seen
    return at_ends, at_modes


def response_divergences(vehicle, road, coherence, speed: float,
                         labels, order: float = 0.0) -> dict[str, Divergence]:
    """The outputs among ``labels`` whose variance (or spectral moment ``lambda_order``) is
    infinite in theory, with the reason.

    Parameters
    ----------
    vehicle : VehicleModel
    road : RoadPSD
    coherence : Coherence or None
    speed : float
        [m/s].
    labels : sequence of str
        Output names.
    order : float, default 0
        The moment ``lambda_order = integral omega^order G df`` asked about: 0 the variance,
        2 and 4 those a spectral fatigue method needs (rates of zero crossings and peaks).

    Returns
    -------
    dict
        ``{label: Divergence}``; an undamped mode takes precedence over an end. Each entry
        answers :meth:`~randvib.spectra.Divergence.diverges` for lower orders at its end.

    Examples
    --------
    >>> import randvib as rv
    >>> car = rv.vehicles.quarter_car()          # with tire damping
    >>> road = rv.road.ISO8608("C")              # no band limits
    >>> res = rv.analyze(car, road, 20.0, outputs=["body.accel", "tire.W.force",
    ...                                            "body.disp"])
    >>> sorted((k, d.where) for k, d in res.spectrum.divergences.items())
    [('body.disp', 'low'), ('tire.W.force', 'high')]

    The stroke's PSD decays as ``f^-4`` at high frequency: its variance and ``lambda_2``
    are finite, but ``lambda_4`` (the variance of its acceleration, which sets the rate of
    peaks a spectral fatigue method counts) is infinite:

    >>> from randvib.divergence import response_divergences
    >>> d = response_divergences(car, road, None, 20.0, ["stroke.W"], order=4)
    >>> d["stroke.W"].exponent, d["stroke.W"].diverges(2), d["stroke.W"].diverges(4)
    (-4.0, False, True)
    """
    labels = list(labels)
    maps = vehicle.real_modal_form(labels)
    if maps is None:      # near-defective damping: no modal form to evaluate far out
        return {}
    ends = end_behaviour(maps, road, coherence, speed, vehicle.wheel_positions)
    out = {}
    for where, exponents in (("low", ends.low), ("high", ends.high)):
        for row, label in enumerate(labels):
            e = exponents[0, row]
            if np.isfinite(e) and ((where == "high" and e + order >= -1.0 - 1e-9) or
                                   (where == "low" and e + order <= -1.0 + 1e-9)):
                out[label] = Divergence(_end_reason(label, where, ends.orders[where][0, row],
                                                    ends.slopes[where], e, order),
                                        where, float(e))
    modes = None
    for fn, seen in _mode_excitations(maps, 0, road, coherence, speed,
                                      vehicle.wheel_positions):
        modes = modes or vehicle.modes()
        dom = modes.dominant[int(np.argmin(np.abs(modes.frequency_hz - fn)))]
        for hit in np.flatnonzero(seen):
            out[labels[hit]] = Divergence(
                f"{labels[hit]}: infinite variance — the {fn:.4g} Hz mode ({dom}) is "
                "undamped (damping ratio 0) and the road excites it; add damping", "mode",
                frequency=fn)
    return out


def _band_hz(road, speed: float) -> tuple[float, float]:
    """The road's band seen at ``speed``: ``[n_min v, n_max v]`` [Hz], 0 and inf where it
    has no limit."""
    lo, hi = road.band_limits()
    return (lo * speed if lo else 0.0), (hi * speed if hi else np.inf)


def check_modes_on_grid(vehicle, road, f: np.ndarray, speed: float) -> list[str]:
    """Warn for every resonance of ``vehicle`` the road excites but the grid ``f`` leaves out.

    A mode below ``f[0]`` or above ``f[-1]`` whose frequency lies inside the road's band at
    ``speed`` (``[n_min v, n_max v]``, unbounded where the road is) puts variance outside
    the grid that no extrapolation of the PSD's trend at the grid's ends can see (a quarter
    car's 11.3 Hz wheel hop on a grid to 5 Hz: 16 % of the tire force's variance missed,
    1 % estimated from the trend). Over-damped (real) modes have no resonance to miss.

    Parameters
    ----------
    vehicle : VehicleModel
        The linear model.
    road : RoadPSD
        The road (its band limits [cycles/m]).
    f : numpy.ndarray
        The frequency grid [Hz], increasing.
    speed : float
        Speed [m/s].

    Returns
    -------
    list of str
        One message per mode left out (also emitted as
        :class:`~randvib.warnings.GridResolutionWarning`).

    Examples
    --------
    >>> import warnings
    >>> import numpy as np
    >>> import randvib as rv
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)      # 0.22–56.6 Hz at 20 m/s
    >>> car = rv.vehicles.quarter_car()
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore")
    ...     left_out = check_modes_on_grid(car, road, np.geomspace(0.1, 5.0, 400), 20.0)
    >>> print(left_out[0][:76])
    f: the 11.31 Hz mode (wheel.W.z) lies above the grid 0.1–5 Hz, inside the ro
    >>> check_modes_on_grid(car, road, np.geomspace(0.1, 30.0, 400), 20.0)
    []
    """
    fn, zeta = vehicle.modal_parameters()
    f_lo, f_hi = _band_hz(road, speed)
    out = (zeta < 1.0) & (fn >= f_lo) & (fn <= f_hi) & ((fn < f[0]) | (fn > f[-1]))
    if not np.any(out):
        return []
    modes = vehicle.modes()
    band = f"{f_lo:.3g}–{f_hi:.3g} Hz at {speed:.4g} m/s"
    messages = []
    for fk, zk, dom in zip(modes.frequency_hz, modes.damping_ratio, modes.dominant,
                           strict=True):
        if zk < 1.0 and f_lo <= fk <= f_hi and (fk < f[0] or fk > f[-1]):
            side = "above" if fk > f[-1] else "below"
            msg = (f"f: the {fk:.4g} Hz mode ({dom}) lies {side} the grid "
                   f"{f[0]:.4g}–{f[-1]:.4g} Hz, inside the road's band {band}: the variances "
                   "miss its resonance (no trend at the grid's end shows it); extend the grid "
                   "past it, or leave f to the default (in a spec: [analysis] f_min and "
                   "f_max, or neither)")
            warn(msg, GridResolutionWarning)
            messages.append(msg)
    return messages


def check_input_coverage(road, f: np.ndarray, speed: float, *, min_points: int = 3,
                         default_grid: bool = False, advice: str | None = None) -> None:
    """Raise if the grid has fewer than ``min_points`` frequencies inside a band-limited
    road's band; warn if it covers < 1 % of its input variance.

    The road seen at ``speed`` has content in ``[n_min v, n_max v]`` [Hz]; a grid outside
    that band would make every response exactly 0.

    Parameters
    ----------
    road : RoadPSD
        The road model.
    f : numpy.ndarray
        The frequency grid [Hz].
    speed : float
        Speed [m/s].
    min_points : int
        Fewest grid points required inside the road's band.
    default_grid : bool
        ``f`` is the default grid (the message then says so: the user gave none).
    advice : str, optional
        What the error advises instead of the API's (e.g. a spec's keys to change).

    Raises
    ------
    ValueError
        If the grid has fewer than ``min_points`` points in the road's band.

    Examples
    --------
    >>> import numpy as np
    >>> import randvib as rv
    >>> road = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)     # 0.22–56.6 Hz at 20 m/s
    >>> check_input_coverage(road, np.geomspace(0.5, 50.0, 100), 20.0)     # fine
    >>> check_input_coverage(road, np.geomspace(100.0, 200.0, 10), 20.0)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: f: the grid 100–200 Hz lies outside the road's band 0.22–56.6 Hz at 20 m/s ...
    """
    lo, hi = road.band_limits()
    if lo is None and hi is None:
        return
    f_lo, f_hi = _band_hz(road, speed)
    band = f"{f_lo:.3g}–{f_hi:.3g} Hz at {speed:.4g} m/s"
    inside = int(np.count_nonzero((f >= f_lo) & (f <= f_hi)))
    if inside < min(min_points, f.size):
        apart = f[-1] < f_lo or f[0] > f_hi
        where = "lies outside" if apart else f"has {inside} point(s) inside"
        grid = "the default grid" if default_grid else "the grid"
        if advice is None and not default_grid:
            advice = "give a grid with points across the band (or leave f to the default)"
        elif advice is None:
            advice = ("the default grid starts at 0.05 Hz on a road without n_min: give a "
                      "grid that reaches down into the band, or check the speed"
                      if f[0] > f_hi else
                      "the default grid stops at 1 kHz: give a grid that covers the band, "
                      "or check the speed")
        raise ValueError(f"f: {grid} {f[0]:.4g}–{f[-1]:.4g} Hz {where} the road's band "
                         f"{band} (n = {lo or 0}–{hi or 'inf'} cycles/m): the responses "
                         "would be 0 or "
                         f"meaningless; {advice}")
    if lo is None or hi is None or f.size < 2:
        return
    covered = road.variance(max(lo, f[0] / speed), min(hi, f[-1] / speed)) if \
        f[0] / speed < hi and f[-1] / speed > lo else 0.0
    share = covered / road.variance(lo, hi)
    if share < 0.01:
        warn(f"f: the grid {f[0]:.4g}–{f[-1]:.4g} Hz covers only {100 * share:.2g} % of the "
             f"road's input variance (band {band}); the responses are those of a sliver of "
             "the road", VarianceTruncationWarning)
