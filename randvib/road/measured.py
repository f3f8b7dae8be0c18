"""Measured roads: per-section Welch PSD with confidence bands, ISO 8608 class per section, and
a road PSD model built from a measured spectrum for :func:`randvib.analyze`.

The PSD of a measured profile is estimated by Welch's method (Hann window, 50 % overlap),
one-sided per cycle/m [m³]. Its scatter is that of a chi-square variable with ``nu`` effective
degrees of freedom (Welch 1967; Percival & Walden 1993, eq. 292b)::

    nu = 2 K / (1 + 2 sum_{m=1}^{K-1} (1 - m/K) rho(m)²),
    rho(m) = sum_t w_t w_{t+mS} / sum_t w_t²

(``K`` segments of length ``N`` stepped by ``S``; about ``1.89 K`` for Hann at 50 %), so a
``(1 - alpha)`` confidence band of the true PSD is
``[nu G / chi2_{nu, 1-alpha/2}, nu G / chi2_{nu, alpha/2}]``.

:class:`MeasuredRoad` interpolates a measured PSD (log–log, between its bins) on the band it
covers and is zero outside; it states that band, and warns
(:class:`~randvib.warnings.VarianceTruncationWarning`) when an analysis grid at some speed
reaches frequencies ``f = n v`` outside it.

References
----------
Welch (1967) [welch1967]; Percival & Walden (1993) [percival1993], §6.17; ISO 8608:2016
[iso8608].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validate import check_finite_array, check_positive, check_speed
from ..warnings import VarianceTruncationWarning, warn
from .profile import ISOClassEstimate, Profile, estimate_iso_class
from .psd import RoadPSD

__all__ = ["MeasuredRoad", "SectionPSD", "section_psd", "welch_dof"]


def _default_nperseg(nx: int) -> int:
    return int(2 ** np.floor(np.log2(max(nx // 8, 16))))


def welch_dof(nx: int, nperseg: int, noverlap: int | None = None) -> float:
    """Equivalent chi-square degrees of freedom of a Hann-window Welch estimate.

    ``nx`` samples in segments of ``nperseg`` overlapping by ``noverlap`` (default half);
    see the module docstring (Percival & Walden 1993, eq. 292b [percival1993]).

    Parameters
    ----------
    nx : int
        Number of samples.
    nperseg : int
        Samples per segment.
    noverlap : int, optional
        Overlap [samples] (default half a segment).

    Returns
    -------
    float
        Equivalent degrees of freedom.

    Examples
    --------
    >>> round(welch_dof(2048 * 20 + 1024, 2048), 3)    # 40 half-overlapping segments
    75.889
    """
    N = int(nperseg)
    S = N - (N // 2 if noverlap is None else int(noverlap))
    K = (int(nx) - N) // S + 1
    if N < 2 or S < 1 or K < 1:
        raise ValueError(f"nperseg: need 2 <= nperseg <= nx={nx} and a positive step, got "
                         f"nperseg={nperseg}, noverlap={noverlap}")
    from scipy import signal  # deferred: ~0.3 s to import
    w = signal.get_window("hann", N)
    m = np.arange(1, K)
    m = m[m * S < N]
    rho = np.array([np.dot(w[:N - j * S], w[j * S:]) for j in m]) / np.dot(w, w)
    return float(2.0 * K / (1.0 + 2.0 * np.sum((1.0 - m / K) * rho ** 2)))


@dataclass(frozen=True)
class SectionPSD:
    """Welch PSD of one section ``[start, end)`` [m] of a profile.

    ``psd``, ``lower`` and ``upper`` [m³] (one-sided per cycle/m) at ``n`` [cycles/m];
    ``lower``/``upper`` bound the true PSD with probability ``confidence`` per bin;
    ``dof`` is the effective chi-square degrees of freedom; ``iso`` the ISO 8608 class.

    Parameters
    ----------
    start, end : float
        Section limits [m].
    n : numpy.ndarray
        Spatial frequencies [cycles/m].
    psd, lower, upper : numpy.ndarray
        Estimate and confidence band [m³].
    dof : float
        Equivalent degrees of freedom.
    confidence : float
        Confidence level of the band.
    iso : ISOClassEstimate
        The section's ISO 8608 class.

    Examples
    --------
    >>> import randvib as rv
    >>> prof = rv.road.synthesize(rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 2000.0, 0.05,
    ...                           rng=1)
    >>> sec = section_psd(prof.heights[0], prof.dx, 1000.0)[0]
    >>> sec.start, sec.end, sec.iso.road_class, round(sec.dof, 1)
    (0.0, 1000.0, 'C', 34.2)
    """

    start: float
    end: float
    n: np.ndarray
    psd: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    dof: float
    confidence: float
    iso: ISOClassEstimate

    def road(self, n_band: tuple[float, float] | None = None) -> MeasuredRoad:
        """The section's PSD as a road model (:class:`MeasuredRoad`).

        Parameters
        ----------
        n_band : tuple of float, optional
            Band to use [cycles/m] (default: the resolved band).

        Returns
        -------
        MeasuredRoad
            A road model to analyse vehicles on.

        Examples
        --------
        >>> import randvib as rv
        >>> prof = rv.road.synthesize(rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 2000.0,
        ...                           0.05, rng=1)
        >>> road = section_psd(prof.heights[0], prof.dx, 1000.0)[0].road()
        >>> tuple(round(b, 4) for b in road.band)                # cycles/m
        (0.0195, 9.9902)
        """
        return MeasuredRoad(self.n, self.psd, n_band=n_band,
                            label=f"section {self.start:.6g}–{self.end:.6g} m")


def section_psd(heights, dx: float, section_length: float | None = None, *,
                nperseg: int | None = None, confidence: float = 0.9,
                x0: float = 0.0) -> list[SectionPSD]:
    """Welch PSD, confidence band and ISO 8608 class of each section of a profile.

    Parameters
    ----------
    heights : array_like, shape (nx,)
        Elevations [m] every ``dx`` [m].
    dx : float
        Sample spacing [m].
    section_length : float, optional
        Length of consecutive sections [m] (default: the whole profile as one section); a
        trailing piece shorter than one Welch segment is dropped.
    nperseg : int, optional
        Welch segment length in samples (default: the largest power of two not above an
        eighth of the section).
    confidence : float
        Probability of the per-bin band (0 < confidence < 1).
    x0 : float
        Position of the first sample [m].

    Returns
    -------
    list of SectionPSD

    Examples
    --------
    >>> from randvib.road import ISO8608, synthesize
    >>> prof = synthesize(ISO8608("C"), 1000.0, 0.1, rng=2)
    >>> [s.iso.road_class for s in section_psd(prof.heights[0], 0.1, 500.0)]
    ['C', 'C']
    """
    y = check_finite_array("heights", heights, ndim=1)
    dx = check_positive("dx", dx)
    conf = float(confidence)
    if not 0.0 < conf < 1.0:
        raise ValueError(f"confidence: must be between 0 and 1, got {confidence!r}")
    per = y.size if section_length is None else \
        max(2, round(check_positive("section_length", section_length) / dx))
    out = []
    for s in range(0, y.size, per):
        piece = y[s:s + per + (1 if section_length is not None else 0)]
        nseg = _default_nperseg(piece.size) if nperseg is None else int(nperseg)
        if piece.size < max(nseg, 16) or (s > 0 and piece.size < per // 2):
            continue
        out.append(_one_section(piece, dx, nseg, conf, x0 + s * dx))
    if not out:
        raise ValueError(f"section_length: no section holds one Welch segment of {nperseg} "
                         f"samples, got section_length={section_length!r}")
    return out


def _one_section(y, dx, nperseg, conf, start) -> SectionPSD:
    from scipy import signal, stats  # deferred: ~0.3 s to import
    n, g = signal.welch(y, fs=1.0 / dx, window="hann", nperseg=nperseg)
    nu = welch_dof(y.size, nperseg)
    a = 1.0 - conf
    lower = nu * g / stats.chi2.ppf(1.0 - a / 2.0, nu)
    upper = nu * g / stats.chi2.ppf(a / 2.0, nu)
    iso = estimate_iso_class(y, dx, nperseg=nperseg)
    return SectionPSD(start, start + (y.size - 1) * dx, n, g, lower, upper, nu, conf, iso)


class MeasuredRoad(RoadPSD):
    """Road PSD model from a measured spectrum, for :func:`randvib.analyze` and the rest.

    ``Gd(n)`` is interpolated linearly in log–log between the measured bins inside the
    covered band ``[n_min, n_max]`` [cycles/m] and is zero outside (as any band-limited
    :class:`~randvib.road.psd.RoadPSD`). :meth:`temporal` warns
    (:class:`~randvib.warnings.VarianceTruncationWarning`) when the frequencies asked for at a
    speed fall outside ``[n_min v, n_max v]``: there the road is unknown, not smooth.

    Parameters
    ----------
    n : array_like
        Spatial frequencies of the measured PSD [cycles/m], increasing.
    psd : array_like
        One-sided PSD [m³] at ``n``.
    n_band : (float, float), optional
        Covered band [cycles/m]; default from the second bin (the first above the
        lowest resolved frequency) to the last but one below the Nyquist frequency.
    label : str
        Description (shown in ``repr``).

    Examples
    --------
    >>> import numpy as np
    >>> n = np.linspace(0.0, 5.0, 501)
    >>> road = MeasuredRoad(n, 256e-6 * (np.maximum(n, 1e-3) / 0.1) ** -2, n_band=(0.05, 3.0))
    >>> road.band, round(float(road(0.1)), 12), float(road(4.0))
    ((0.05, 3.0), 0.000256, 0.0)
    """

    n_min: float    # always set (a measured road has a covered band)
    n_max: float

    def __init__(self, n, psd, *, n_band: tuple[float, float] | None = None,
                 label: str = "measured"):
        n = check_finite_array("n", n, ndim=1)
        g = check_finite_array("psd", psd, ndim=1)
        if n.size != g.size or n.size < 3:
            raise ValueError(f"psd: expected {n.size} values (one per n, at least 3), got {g.size}")
        if np.any(np.diff(n) <= 0) or n[0] < 0:
            raise ValueError("n: spatial frequencies must be >= 0 and strictly increasing")
        if np.any(g < 0):
            raise ValueError(f"psd: must be >= 0, got min {g.min()!r}")
        if n_band is None:
            lo, hi = float(n[2] if n[0] == 0 else n[1]), float(n[-2])
        else:
            lo, hi = (check_positive("n_band", v) for v in n_band)
            if lo < n[n > 0][0] or hi > n[-1] or lo >= hi:
                raise ValueError(f"n_band: must lie inside the measured {n[n > 0][0]:.4g}–"
                                 f"{n[-1]:.4g} cycles/m and be increasing, got {n_band!r}")
        keep = (n > 0) & (g > 0)
        inside = np.flatnonzero(keep & (n >= lo) & (n <= hi))
        idx = np.flatnonzero(keep)
        first = idx[max(np.searchsorted(idx, inside[0]) - 1, 0)] if inside.size else idx[0]
        last = idx[min(np.searchsorted(idx, inside[-1]) + 1, idx.size - 1)] if inside.size \
            else idx[-1]
        sel = idx[(idx >= first) & (idx <= last)]
        if sel.size < 2:
            raise ValueError("psd: fewer than two positive values cover the band")
        self._logn, self._logg = np.log(n[sel]), np.log(g[sel])
        self.label = label
        self._set_band(lo, hi)

    @property
    def band(self) -> tuple[float, float]:
        """Covered band ``(n_min, n_max)`` [cycles/m]."""
        return float(self.n_min), float(self.n_max)

    def _gd(self, n):
        return np.exp(np.interp(np.log(n), self._logn, self._logg))

    @classmethod
    def from_profile(cls, profile, dx: float | None = None, *, track: int = 0,
                     nperseg: int | None = None,
                     n_band: tuple[float, float] | None = None) -> MeasuredRoad:
        """From a :class:`~randvib.road.profile.Profile` (or heights [m] and ``dx`` [m]):
        the Welch PSD of one track (Hann, 50 %, ``nperseg`` samples per segment).

        Parameters
        ----------
        profile : Profile or array_like
            The profile, or one track's heights [m].
        dx : float, optional
            Sample spacing [m] (with a heights array).
        track : int
            Track of a :class:`Profile`.
        nperseg : int, optional
            Welch segment length [samples].
        n_band : tuple of float, optional
            Band to use [cycles/m].

        Returns
        -------
        MeasuredRoad
            The measured road model.

        Examples
        --------
        >>> import randvib as rv
        >>> prof = rv.road.synthesize(rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 2000.0,
        ...                           0.05, rng=1)
        >>> road = MeasuredRoad.from_profile(prof)
        >>> round(float(road(0.1)) * 1e6)                         # ~ the class C mean 256
        257
        """
        if isinstance(profile, Profile):
            y, dx = profile.heights[track], profile.dx
            label = str(profile.meta.get("source", "measured profile"))
        else:
            y = check_finite_array("profile", profile, ndim=1)
            if dx is None:
                raise TypeError("dx: give the sample spacing [m] with a heights array")
            dx = check_positive("dx", dx)
            label = "measured profile"
        sec = section_psd(y, dx, nperseg=nperseg)[0]
        return cls(sec.n, sec.psd, n_band=n_band, label=label)

    def temporal(self, f, speed: float) -> np.ndarray:
        """``G(f) = Gd(f/v)/v`` [m²/Hz]; warns when ``f`` leaves the covered band.

        Parameters
        ----------
        f : array_like
            Frequencies [Hz].
        speed : float
            Speed [m/s].

        Returns
        -------
        numpy.ndarray
            ``G(f)`` [m²/Hz] (0 outside the covered band, with a
            :class:`~randvib.warnings.VarianceTruncationWarning`).

        Examples
        --------
        >>> import randvib as rv
        >>> prof = rv.road.synthesize(rv.road.ISO8608("C", n_min=0.011, n_max=2.83), 2000.0,
        ...                           0.05, rng=1)
        >>> road = MeasuredRoad.from_profile(prof)
        >>> round(float(road.temporal([2.0], 20.0)[0]) * 1e6, 2)  # ~ Gd0 n0² v / f² = 12.8
        12.84
        """
        v = check_speed(speed)
        fa = np.asarray(f, dtype=float)
        fp = fa[fa > 0]
        if fp.size and (fp.min() < self.n_min * v * (1 - 1e-9)
                        or fp.max() > self.n_max * v * (1 + 1e-9)):
            warn(f"road: the measured road covers {self.n_min:.4g}–{self.n_max:.4g} cycles/m, "
                 f"i.e. {self.n_min * v:.4g}–{self.n_max * v:.4g} Hz at {v:.4g} m/s, but the "
                 f"grid spans {fp.min():.4g}–{fp.max():.4g} Hz; outside the covered band its "
                 "PSD is taken as zero (restrict f, or measure a longer or finer profile)",
                 VarianceTruncationWarning)
        return super().temporal(fa, v)

    def _describe(self):
        return f"{self.label!r}, band {self.n_min:.4g}–{self.n_max:.4g} cycles/m"
