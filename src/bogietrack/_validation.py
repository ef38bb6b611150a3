"""Validation of every input: :class:`ParameterError` and the checks that raise it.

One module for all argument checks, so that every message names the parameter,
its value and the allowed range the same way."""

from __future__ import annotations

import math

__all__ = ["ParameterError", "check_number", "check_int", "check_bool", "check_choice", "check_freqs"]


class ParameterError(ValueError):
    """Invalid input: names the parameter, its value and what is allowed.

    Parameters
    ----------
    name : str
        Parameter name or key path (for example ``"track.vertical.over_sleeper.k1"``).
    value : object
        The offending value.
    allowed : str
        Human-readable description of the allowed range or type.
    """

    def __init__(self, name: str, value: object, allowed: str):
        self.name = name
        self.value = value
        self.allowed = allowed
        super().__init__(f"{name} = {value!r}: {allowed}")


def check_number(name, value, *, low=None, high=None, low_open=False, high_open=False,
                 allow_inf=False):
    """Check that a scalar or array is finite (or +inf if allowed) and within bounds.

    Parameters
    ----------
    name : str
        Name used in the error message.
    value : float or array_like
        Value(s) to check.
    low, high : float, optional
        Bounds; ``None`` means unbounded.
    low_open, high_open : bool
        Whether the corresponding bound is excluded.
    allow_inf : bool
        Whether ``+inf`` is accepted (for example for a rigid fit).

    Returns
    -------
    numpy.ndarray or float
        The value as float (array if the input was an array).

    Raises
    ------
    ParameterError
        If the value is not a real number, is NaN, infinite (unless allowed) or
        outside the bounds.
    """
    import numpy as np

    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError(name, value, "must be a real number") from None
    if isinstance(value, bool) or (arr.dtype == bool):
        raise ParameterError(name, value, "must be a real number, not a boolean")
    lo = "-inf" if low is None else f"{low:g}"
    hi = "inf" if high is None else f"{high:g}"
    rng = f"allowed range {'(' if low_open or low is None else '['}{lo}, {hi}{')' if high_open or high is None else ']'}"
    bad = np.isnan(arr)
    if not allow_inf:
        bad |= np.isinf(arr)
    else:
        bad |= np.isneginf(arr)
    if low is not None:
        bad |= (arr <= low) if low_open else (arr < low)
    if high is not None:
        bad |= (arr >= high) if high_open else (arr > high)
    if np.any(bad):
        shown = value if arr.ndim == 0 else arr[bad].ravel()[0]
        if arr.ndim == 0:
            shown = float(arr)
        raise ParameterError(name, shown if not (isinstance(shown, float) and math.isnan(shown)) else float("nan"), rng + ("" if not allow_inf else ", +inf allowed") + ", finite" * (not allow_inf))
    return float(arr) if arr.ndim == 0 else arr


def check_int(name, value, low, even=False, high=None):
    """Check an integer (not a bool) ``>= low`` (and ``<= high``), optionally even.

    Parameters
    ----------
    name : str
    value : object
    low : int
    even : bool
    high : int, optional

    Returns
    -------
    int
    """
    import numpy as np

    rng = f"[{low}, {'inf' if high is None else high}]"
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise ParameterError(name, value, f"must be an {'even ' if even else ''}integer in {rng}")
    if value < low or (high is not None and value > high) or (even and value % 2):
        raise ParameterError(name, value, f"must be an {'even ' if even else ''}integer in {rng}")
    return int(value)


def check_bool(name, value):
    """Check a boolean (``True``/``False``, not a number or a string).

    Parameters
    ----------
    name : str
    value : object

    Returns
    -------
    bool
    """
    import numpy as np

    if not isinstance(value, (bool, np.bool_)):
        raise ParameterError(name, value, "must be True or False")
    return bool(value)


def check_choice(name, value, choices):
    """Check that ``value`` is one of the strings ``choices``.

    Parameters
    ----------
    name : str
    value : object
    choices : sequence of str

    Returns
    -------
    str
    """
    if not isinstance(value, str) or value not in choices:
        raise ParameterError(name, value, "must be one of " + ", ".join(repr(c) for c in choices))
    return value


def check_freqs(freqs, name="freqs", positive=False):
    """Check a non-empty 1-D array of finite frequencies (Hz), ``>= 0`` (``> 0`` if ``positive``).

    Parameters
    ----------
    freqs : array_like
    name : str
    positive : bool

    Returns
    -------
    numpy.ndarray
    """
    import numpy as np

    if isinstance(freqs, (str, bytes)):
        raise ParameterError(name, freqs, "must be a real array of frequencies in Hz")
    arr = np.atleast_1d(check_number(name, freqs, low=0.0, low_open=positive))
    if arr.ndim != 1 or arr.size == 0:
        raise ParameterError(name, freqs, "must be a non-empty 1-D array of frequencies in Hz")
    return arr.astype(float)
