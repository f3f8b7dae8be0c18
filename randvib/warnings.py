"""Warning categories raised by randvib (filter them with :mod:`warnings`).

Every randvib warning is issued through :func:`warn`, which attributes it to the first caller
outside the package — the user's line — however deep inside randvib it was raised.
"""

from __future__ import annotations

import inspect
import os
import warnings as _warnings

__all__ = [
    "GridResolutionWarning",
    "InfiniteVarianceWarning",
    "NumericalStabilityWarning",
    "PhysicsWarning",
    "RandvibWarning",
    "VarianceTruncationWarning",
    "deprecate",
    "warn",
]

_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__)) + os.sep


def warn(message: str, category: type[Warning]) -> None:
    """``warnings.warn(message, category)`` attributed to the first frame outside randvib.

    Parameters
    ----------
    message : str
        The warning text; it names the quantity and the value concerned.
    category : type of Warning
        A randvib category (:class:`RandvibWarning` or a subclass), or
        ``DeprecationWarning``.

    Examples
    --------
    >>> import warnings
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     warn("grid: 3 points across the 1.2 Hz mode", GridResolutionWarning)
    >>> caught[0].category.__name__, str(caught[0].message)
    ('GridResolutionWarning', 'grid: 3 points across the 1.2 Hz mode')
    """
    here = inspect.currentframe()
    level, frame = 2, (here.f_back if here is not None else None)  # 1: this function, 2: caller
    while frame is not None and frame.f_code.co_filename.startswith(_PACKAGE_DIR):
        level += 1
        frame = frame.f_back
    _warnings.warn(message, category, stacklevel=level)


def deprecate(message: str) -> None:
    """A ``DeprecationWarning`` for an old public name, attributed to the user's line.

    Parameters
    ----------
    message : str
        Names the old and the new name; " (the old name goes in a later release)" is
        appended.

    Examples
    --------
    >>> import warnings
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     deprecate("n_l is deprecated; use n_min")
    >>> str(caught[0].message)
    'n_l is deprecated; use n_min (the old name goes in a later release)'
    """
    warn(message + " (the old name goes in a later release)", DeprecationWarning)


class RandvibWarning(UserWarning):
    """Base class of every warning randvib emits."""


class GridResolutionWarning(RandvibWarning):
    """A frequency (or wavenumber, or time-step) grid does not resolve a resonance."""


class VarianceTruncationWarning(RandvibWarning):
    """A finite frequency grid leaves a meaningful share of a variance outside its range."""


class InfiniteVarianceWarning(RandvibWarning):
    """A variance that is infinite in theory (an undamped mode, a white-noise limit): the
    value returned is ``inf`` and the message says why."""


class NumericalStabilityWarning(RandvibWarning):
    """A time step beyond the stability limit of a conditionally stable integration scheme."""


class PhysicsWarning(RandvibWarning):
    """The inputs are valid but the physics is doubtful (near-critical speed, lift-off, ...)."""
