"""Input checks shared by all modules: every error names the parameter and its value."""

from __future__ import annotations

import numbers

import numpy as np

from .warnings import deprecate

__all__ = [
    "as_frequency_grid",
    "check_finite_array",
    "check_nonnegative",
    "check_positive",
    "check_speed",
    "check_square_symmetric",
    "choice",
    "parse_number",
    "reject_unknown",
    "renamed",
]


def _fmt(value) -> str:
    arr = np.asarray(value)
    if arr.ndim == 0:
        return repr(value.item() if hasattr(value, "item") else value)
    return np.array2string(arr, threshold=6, precision=4)


def _scalar(name: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real | np.floating | np.integer):
        raise TypeError(f"{name}: must be a real number, got {value!r}")
    return float(value)


def check_positive(name: str, value) -> float:
    """Return ``value`` as float; raise ``ValueError`` unless it is finite and > 0."""
    v = _scalar(name, value)
    if not np.isfinite(v) or v <= 0:
        raise ValueError(f"{name}: must be > 0, got {_fmt(value)}")
    return v


def check_nonnegative(name: str, value) -> float:
    """Return ``value`` as float; raise ``ValueError`` unless it is finite and >= 0."""
    v = _scalar(name, value)
    if not np.isfinite(v) or v < 0:
        raise ValueError(f"{name}: must be >= 0, got {_fmt(value)}")
    return v


def check_finite_array(name: str, value, *, ndim: int | None = None, dtype=float,
                       finite: bool = True) -> np.ndarray:
    """Return ``value`` as an array; raise ``ValueError`` on NaN/inf (unless ``finite`` is
    False: the caller checks them itself) or a wrong rank."""
    if np.dtype(dtype).kind == "f" and np.iscomplexobj(value):
        # (numpy would drop the imaginary parts with only a ComplexWarning)
        raise TypeError(f"{name}: must be real, got complex values")
    try:
        arr = np.asarray(value, dtype=dtype)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name}: must be numeric, got {value!r}") from exc
    if ndim is not None and arr.ndim != ndim:
        raise ValueError(f"{name}: must be {ndim}-dimensional, got shape {arr.shape}")
    if finite and not np.all(np.isfinite(arr)):
        bad = np.flatnonzero(~np.isfinite(arr.ravel()))
        raise ValueError(
            f"{name}: contains NaN or infinite values (first at flat index {bad[0]})"
        )
    return arr


def as_frequency_grid(f, name: str = "f", *, allow_zero: bool = True) -> np.ndarray:
    """Validate a frequency grid [Hz]: 1-D, finite, >= 0 and strictly increasing."""
    arr = check_finite_array(name, np.atleast_1d(f), ndim=1)
    if arr.size == 0:
        raise ValueError(f"{name}: must contain at least one frequency")
    if np.any(arr < 0) or (not allow_zero and np.any(arr == 0)):
        bound = ">= 0" if allow_zero else "> 0"
        raise ValueError(f"{name}: frequencies must be {bound}, got min "
                         f"{float(arr.min())!r}")
    steps = np.diff(arr)
    if np.any(steps <= 0):
        i = int(np.flatnonzero(steps <= 0)[0])
        raise ValueError(
            f"{name}: must be strictly increasing, but {name}[{i}]={float(arr[i])!r} "
            f"and {name}[{i + 1}]={float(arr[i + 1])!r}"
        )
    return arr


def check_speed(speed, name: str = "speed") -> float:
    """Vehicle speed [m/s]: finite and > 0 (a standing vehicle sees no road spectrum)."""
    return check_positive(name, speed)


def check_square_symmetric(name: str, matrix, *, symmetric: bool = True,
                           rtol: float = 1e-9) -> np.ndarray:
    """Validate a real square (optionally symmetric) matrix."""
    arr = check_finite_array(name, matrix, ndim=2)
    if arr.shape[0] != arr.shape[1]:
        raise ValueError(f"{name}: must be square, got shape {arr.shape}")
    if symmetric:
        scale = max(np.abs(arr).max(), np.finfo(float).tiny)
        asym = np.abs(arr - arr.T).max()
        if asym > rtol * scale:
            i, j = np.unravel_index(np.argmax(np.abs(arr - arr.T)), arr.shape)
            raise ValueError(
                f"{name}: must be symmetric, but {name}[{i},{j}]={float(arr[i, j])!r} "
                f"!= {name}[{j},{i}]={float(arr[j, i])!r}"
            )
    return arr


def check_positive_definite(name: str, matrix: np.ndarray, why: str) -> np.ndarray:
    """Raise ``ValueError`` naming ``name``, ``why`` and the smallest eigenvalue unless the
    symmetric ``matrix`` is positive definite; returns it.

    Examples
    --------
    >>> try:
    ...     check_positive_definite("M", np.diag([1.0, -2.0]), "every coordinate has inertia")
    ... except ValueError as err:
    ...     print(err)
    M: must be positive definite (every coordinate has inertia), got a smallest eigenvalue -2
    """
    smallest = float(np.linalg.eigvalsh(matrix).min()) if matrix.size else 1.0
    if not smallest > 0.0:
        raise ValueError(f"{name}: must be positive definite ({why}), got a smallest "
                         f"eigenvalue {smallest:.4g}")
    return matrix


def parse_number(token: str, where: str) -> float:
    """A finite number read from a text file; ``ValueError`` naming ``where`` (e.g.
    ``"data.csv, line 4, column 'az'"``) and the token otherwise.

    Examples
    --------
    >>> parse_number(" 2.5 ", "f.csv, line 1, column 1")
    2.5
    """
    try:
        value = float(token)
    except ValueError:
        raise ValueError(f"{where}: cannot read {token!r} as a number") from None
    if not np.isfinite(value):
        raise ValueError(f"{where}: {token!r} is not finite")
    return value


def choice(name: str, value, choices, *, renamed_from: dict | None = None):
    """``value`` if it is one of ``choices``; an old name in ``renamed_from`` (old -> new)
    gives the new one with a ``DeprecationWarning``; anything else is a ``ValueError``."""
    if renamed_from and value in renamed_from:
        new = renamed_from[value]
        _deprecation(f"{name}={value!r} is deprecated; use {name}={new!r}")
        return new
    if value not in choices:
        raise ValueError(f"{name}: must be one of {', '.join(map(repr, choices))}, got "
                         f"{value!r}")
    return value


def renamed(kwargs: dict, old: str, new: str, value=None):
    """The value of keyword ``new``, or of its deprecated old name ``old`` popped from
    ``kwargs`` (with a ``DeprecationWarning``; both given is a ``TypeError``)."""
    if old not in kwargs:
        return value
    if value is not None:
        raise TypeError(f"{new}: give {new} or its old name {old}, not both")
    _deprecation(f"{old}= is deprecated; use {new}=")
    return kwargs.pop(old)


def _deprecation(message: str) -> None:
    deprecate(message)


def reject_unknown(kwargs: dict) -> None:
    """``TypeError`` for keyword arguments left over after the renamed ones were taken."""
    if kwargs:
        raise TypeError(f"unexpected keyword argument(s): {', '.join(sorted(kwargs))}")
