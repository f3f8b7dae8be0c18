"""Welch estimate of the spectral matrix of sampled records (time histories or road profiles).

The estimate averages modified periodograms over Hann-windowed segments overlapping by half,
each segment's mean removed (Welch 1967; the defaults of ``scipy.signal.welch``/``csd``)::

    G_ab(f_k) = (2 / (fs sum_m w_m²)) mean_s X_a,s(f_k) conj(X_b,s(f_k)),

one-sided (the factor 2 is not applied at zero frequency nor at the Nyquist bin), in randvib's
cross-spectrum convention ``E[A conj(B)]`` — the complex conjugate of ``scipy.signal.csd(a, b)``.
Every record is Fourier transformed once and all ``p²`` products are formed from those
transforms, instead of one ``csd`` call (two transforms) per pair: for ten outputs of a
150 000-step simulation that is about ten times faster than the pairwise loop and four times
faster than one broadcast ``csd`` call, with the same result to round-off.

References
----------
Welch (1967) [welch1967].
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ._validate import check_finite_array, check_positive
from .spectra import Spectrum

__all__ = ["default_nperseg", "welch_spectrum"]


def default_nperseg(n: int, fraction: int = 8, minimum: int = 16) -> int:
    """The largest power of two not above ``n / fraction`` (at least ``minimum``), capped at
    ``n``: segments short enough for about ``2 fraction - 1`` averages.

    Parameters
    ----------
    n : int
        Number of samples of the record.
    fraction : int
        The segment is at most ``n / fraction`` samples long.
    minimum : int
        Shortest segment [samples] (unless the record itself is shorter).

    Returns
    -------
    int
        Segment length [samples] for Welch's method.

    Examples
    --------
    >>> default_nperseg(100_000), default_nperseg(100), default_nperseg(10)
    (8192, 16, 10)
    """
    return min(int(2 ** np.floor(np.log2(max(n // fraction, minimum)))), int(n))


def welch_spectrum(records, fs: float, labels: Sequence[str] | None = None,
                   units: str | Sequence[str] | None = None, *,
                   nperseg: int | None = None) -> Spectrum:
    """Welch estimate (Hann window, 50 % overlap) of the spectral matrix of ``p`` records.

    Parameters
    ----------
    records : array_like (p, n) or (n,)
        ``p`` records of ``n`` samples each, sampled uniformly at ``fs``.
    fs : float
        Sampling rate: samples per second [Hz] for time histories, samples per metre
        [1/m] (``1/dx``) for road profiles; > 0.
    labels : sequence of str, optional
        One name per record (default ``"x0"``, ``"x1"``, ...).
    units : str or sequence of str, optional
        Unit of the records' values (one for all, or one per record).
    nperseg : int, optional
        Segment length [samples], 2 <= nperseg; at most ``n`` (a longer request is cut to
        ``n``). Default: :func:`default_nperseg` of ``n``.

    Returns
    -------
    Spectrum
        One-sided spectral matrix per Hz (per cycle/m for spatial records) on the frequencies
        ``k fs / nperseg``, ``k = 0 .. nperseg // 2`` [Hz or cycles/m]; cross-spectra
        ``E[A conj(B)]``, Hermitian at every frequency.

    References
    ----------
    Welch (1967), see the module docstring.

    Examples
    --------
    A unit-amplitude cosine with 32 periods per segment carries its mean square, 1/2, in the
    estimate; the copy delayed by a quarter period lags: the phase of ``G_ab`` is +90°.

    >>> import numpy as np
    >>> t = np.arange(4096) / 256.0
    >>> x = np.cos(2 * np.pi * 8.0 * t)
    >>> y = np.cos(2 * np.pi * 8.0 * (t - 1 / 32))
    >>> S = welch_spectrum([x, y], fs=256.0, labels=["x", "y"], nperseg=1024)
    >>> df = S.f[1] - S.f[0]
    >>> round(float(np.sum(S.psd("x")) * df), 12)
    0.5
    >>> round(float(np.degrees(np.angle(S.csd("x", "y")[S.f == 8.0][0]))), 6)
    90.0
    """
    x = check_finite_array("records", records)
    if x.ndim == 1:
        x = x[None, :]
    if x.ndim != 2:
        raise ValueError(f"records: expected shape (p, n) or (n,), got {x.shape}")
    p, n = x.shape
    if n < 2:
        raise ValueError(f"records: need at least 2 samples per record, got {n}")
    fs = check_positive("fs", fs)
    labels = [f"x{j}" for j in range(p)] if labels is None else list(labels)
    if len(labels) != p:
        raise ValueError(f"labels: expected {p} names (one per record), got {len(labels)}")
    if nperseg is None:
        nperseg = default_nperseg(n)
    elif int(nperseg) != nperseg or nperseg < 2:
        raise ValueError(f"nperseg: must be an integer >= 2, got {nperseg!r}")
    nperseg = min(int(nperseg), n)
    f, data = _welch_matrix(x, fs, nperseg)
    return Spectrum(f, data, labels, units, check=False)


def _welch_matrix(x: np.ndarray, fs: float, nperseg: int) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies and the (nf, p, p) one-sided Welch matrix of the rows of ``x``."""
    hop = nperseg - nperseg // 2
    n_seg = (x.shape[1] - nperseg // 2) // hop               # segments that fit, as scipy
    from scipy import signal  # deferred: ~0.3 s to import

    window = signal.get_window("hann", nperseg)              # periodic Hann (DFT-even)
    segments = np.lib.stride_tricks.sliding_window_view(x, nperseg, axis=1)[:, ::hop][:, :n_seg]
    segments = segments - segments.mean(axis=2, keepdims=True)
    X = np.fft.rfft(segments * window, axis=2)               # (p, n_seg, nf)
    data = np.einsum("asf,bsf->fab", X, X.conj(), optimize=True)
    data *= 1.0 / (fs * np.sum(window ** 2) * n_seg)
    data[1:None if nperseg % 2 else -1] *= 2.0               # one-sided: all but DC, Nyquist
    return np.fft.rfftfreq(nperseg, 1.0 / fs), data
