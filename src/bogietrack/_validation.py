"""Validation of every input: :class:`ParameterError` and the checks that raise it.

One module for all argument checks, so that every message names the parameter,
its value and the allowed range the same way."""

from __future__ import annotations

import math

__all__ = ["ParameterError", "check_number", "check_int", "check_bool", "check_choice", "check_freqs",
           "check_quantity", "check_parameters", "check_consistency", "check_options", "check_output_path",
           "check_output_dir", "checked_function", "checked_loads", "count_check", "check_run", "check_curve",
           "check_progress", "SOLVER_METHODS"]

#: The :func:`scipy.integrate.solve_ivp` methods a simulation accepts.
SOLVER_METHODS = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")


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
        shown = " ".join(repr(value).split())  # one line, also for arrays
        if len(shown) > 80:
            shown = shown[:60] + " ... " + shown[-15:]
        super().__init__(" ".join(f"{name} = {shown}: {allowed}".split()))


def check_number(name, value, *, low=None, high=None, low_open=False, high_open=False,
                 allow_inf=False, scalar=False):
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
    scalar : bool
        Refuse arrays and lists (a single number is expected).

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
    if scalar and arr.ndim != 0:
        raise ParameterError(name, value, "must be a single real number")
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
        shown = value if arr.ndim == 0 else float(arr[bad].ravel()[0])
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


def check_quantity(path, value, meta):
    """Check one parameter value against the metadata of its dataclass field.

    The field metadata (:mod:`bogietrack.params`) gives the unit, the allowed
    range (``low``, ``low_open``, ``inf``) and the physically plausible range
    ``plausible = (low, high)`` with its ``plausible_source``.

    Parameters
    ----------
    path : str
        Key path used in the message (``"bogie.wheel.radius"``).
    value : object
        The value.
    meta : mapping
        The field metadata.

    Returns
    -------
    float

    Raises
    ------
    ParameterError
        If the value is not a real number, not finite (``+inf`` only where
        allowed), outside the allowed range or outside the plausible range.
    """
    unit = meta["unit"]
    if isinstance(value, bool) or not isinstance(value, (int, float)) and not _is_real_scalar(value):
        raise ParameterError(path, value, f"must be a number in {unit}")
    val = float(value)
    low, low_open, allow_inf = meta["low"], meta["low_open"], meta["inf"]
    rng = f"{'(' if low_open else '['}{low:g}, {'inf]' if allow_inf else 'inf)'} {unit}"
    if math.isnan(val) or (math.isinf(val) and not (allow_inf and val > 0)):
        raise ParameterError(path, val, f"must be finite, allowed {rng}")
    if (val <= low) if low_open else (val < low):
        what = "positive" if low_open else "non-negative"
        raise ParameterError(path, val, f"must be {what}, allowed {rng}")
    plaus = meta.get("plausible")
    if plaus is not None and not (allow_inf and math.isinf(val)) and not plaus[0] <= val <= plaus[1]:
        hint = ""
        if unit == "m" and plaus[0] <= val / 1000.0 <= plaus[1]:
            hint = " (a length in mm? give metres)"
        raise ParameterError(path, val, f"outside the plausible range [{plaus[0]:g}, {plaus[1]:g}] {unit}"
                             f"{' or inf' if allow_inf else ''}{hint}; source: {meta.get('plausible_source', '')}")
    return val


def _is_real_scalar(value):
    import numpy as np

    return isinstance(value, (np.integer, np.floating)) and not isinstance(value, np.bool_)


def check_parameters(obj, path):
    """Check every number of a parameter dataclass (recursively) with :func:`check_quantity`.

    Parameters
    ----------
    obj : dataclass instance
        A :class:`bogietrack.params.Bogie`, :class:`bogietrack.params.Track` or one
        of their parts.
    path : str
        Key path of ``obj`` (``"bogie"``, ``"track"``).

    Returns
    -------
    object
        ``obj`` itself.
    """
    import dataclasses

    for f in dataclasses.fields(obj):
        v = getattr(obj, f.name)
        p = f"{path}.{f.name}"
        if "unit" in f.metadata:
            check_quantity(p, v, f.metadata)
        elif isinstance(v, tuple):
            for i, it in enumerate(v):
                if dataclasses.is_dataclass(it):
                    check_parameters(it, f"{p}[{i}]")
        elif dataclasses.is_dataclass(v) and not isinstance(v, type):
            check_parameters(v, p)
    check_consistency(obj, path)
    return obj


def check_consistency(obj, path):
    """Check the relations between the numbers of a bogie.

    A bogie's axle segments add up to its axle length, its rings lie on the axle,
    exactly two of them are wheels, the wheel profile is ordered
    ``y_f < y_0 < y_e`` (fillet start, nominal contact, outer edge of the tread,
    Fig. 4: the nominal contact lies on the conical tread).  Single numbers
    (Poisson's ratios below 0.5 among them, by their plausible range) are
    :func:`check_quantity`'s.  Anything else passes unchanged.

    Parameters
    ----------
    obj : object
        A :class:`bogietrack.params.Bogie`; any other object passes unchecked.
    path : str
        Key path of ``obj`` for the messages (``"bogie"``, ``"track"``).

    Returns
    -------
    object
        ``obj`` itself.
    """
    from .params import Bogie

    if isinstance(obj, Bogie):
        ws = obj.wheelset
        total = sum(s.length for s in ws.segments)
        if not math.isclose(total, ws.axle_length, rel_tol=1e-9, abs_tol=1e-12):
            raise ParameterError(f"{path}.wheelset.segments", f"sum of lengths {total:.6g} m",
                                 f"must add up to {path}.wheelset.axle_length = {ws.axle_length:.6g} m")
        for i, r in enumerate(ws.rings):
            if not 0.0 < r.position < ws.axle_length:
                raise ParameterError(f"{path}.wheelset.rings[{i}].position", r.position,
                                     f"ring outside the axle, allowed (0, {ws.axle_length:g}) m")
        if sum(r.kind == "wheel" for r in ws.rings) != 2:
            raise ParameterError(f"{path}.wheelset.rings", [r.kind for r in ws.rings],
                                 "a wheelset needs exactly two rings of kind 'wheel'")
        w = obj.wheel
        if not w.y_f < w.y_0:
            raise ParameterError(f"{path}.wheel.y_0", w.y_0, f"> {path}.wheel.y_f = {w.y_f} m (the nominal "
                                 "contact lies on the conical tread, outside the flange fillet)")
        if not w.y_0 < w.y_e:
            raise ParameterError(f"{path}.wheel.y_0", w.y_0, f"< {path}.wheel.y_e = {w.y_e} m (the nominal "
                                 "contact lies on the tread, inside its outer edge)")
    return obj


def check_options(where, given, allowed):
    """Refuse keyword options that ``where`` does not know (instead of a bare ``TypeError``).

    Parameters
    ----------
    where : str
        The function, for the message (``"System.frf"``).
    given : mapping
        The options received.
    allowed : sequence of str
        The option names it accepts.
    """
    for key in given:
        if key not in allowed:
            import difflib

            close = difflib.get_close_matches(key, allowed, n=1)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            raise ParameterError(key, given[key], f"not an option of {where}, which takes "
                                 f"{', '.join(allowed)}{hint}")


def check_output_path(name, path, suffixes=None):
    """Check, before any work, that a result can be written to ``path``.

    Parameters
    ----------
    name : str
        Option name for the message (``"--save"``).
    path : str or path-like
        Destination file.
    suffixes : sequence of str, optional
        Allowed suffixes (``(".json", ".npz")``).

    Returns
    -------
    pathlib.Path
    """
    import os
    from pathlib import Path

    p = Path(path)
    if suffixes is not None and p.suffix.lower() not in suffixes:
        raise ParameterError(name, str(path), f"must end in {' or '.join(suffixes)}")
    if p.is_dir():
        raise ParameterError(name, str(path), "is a directory, expected a file name")
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise ParameterError(name, str(path), f"directory {str(parent)!r} does not exist")
    if not os.access(parent, os.W_OK):
        raise ParameterError(name, str(path), f"directory {str(parent)!r} is not writable")
    return p


def check_output_dir(name, path, create=False):
    """Check, before any work, that ``path`` is (or, with ``create``, can become) a writable directory.

    Parameters
    ----------
    name : str
        Option name for the message.
    path : str or path-like
    create : bool
        Accept a missing directory whose parent exists (it is made when written).

    Returns
    -------
    pathlib.Path
    """
    import os
    from pathlib import Path

    p = Path(path)
    if p.exists() and not p.is_dir():
        raise ParameterError(name, str(path), "exists and is not a directory")
    if not p.exists():
        if not (create and p.parent.is_dir()):
            raise ParameterError(name, str(path), "directory does not exist")
        return p
    if not os.access(p, os.W_OK):
        raise ParameterError(name, str(path), "directory is not writable")
    return p


def checked_function(name, fn, size):
    """Wrap a user function of time so that a wrong or non-finite return value is named.

    Parameters
    ----------
    name : str
        Name for the message (``"roughness"``).
    fn : callable
        ``fn(t) -> array_like`` of ``size`` numbers.
    size : int
        Number of values expected.

    Returns
    -------
    callable
        ``g(t)`` returning a float array of shape ``(size,)``; raises
        :class:`ParameterError` naming ``name(t)`` if ``fn`` returns anything else.
    """
    import numpy as np

    def g(t):
        v = fn(t)
        try:
            a = np.asarray(v, dtype=float).reshape(-1)
        except (TypeError, ValueError):
            raise ParameterError(f"{name}(t = {t:.6g} s)", v, f"must return {size} real numbers") from None
        if a.size != size or not np.all(np.isfinite(a)):
            raise ParameterError(f"{name}(t = {t:.6g} s)", a.tolist() if a.size <= 8 else f"array {a.shape}",
                                 f"must return {size} finite numbers")
        return a

    return g


def check_progress(progress):
    """Check a progress callback: ``None`` or a callable ``progress(event)``.

    Parameters
    ----------
    progress : object

    Returns
    -------
    callable or None
    """
    if progress is not None and not callable(progress):
        raise ParameterError("progress", type(progress).__name__, "a callable progress(event), or None")
    return progress


def count_check(name, value, low, high):
    """Check a count given on the command line or in the API (an integer in ``[low, high]``).

    Parameters
    ----------
    name : str
    value : object
    low, high : int

    Returns
    -------
    int
    """
    if isinstance(value, float) and value.is_integer():
        value = int(value)
    return check_int(name, value, low, high=high)


def check_run(t_end, t_start=0.0, method="RK45", rtol=1e-6, atol=None, n_out=None, max_step=None):
    """Check the options of a simulation run (before any model is built).

    Parameters
    ----------
    t_end, t_start : float
        End and start time (s), ``0 <= t_start < t_end <= 100``.
    method : str
        One of :data:`SOLVER_METHODS`.
    rtol : float
        Relative tolerance in ``[1e-10, 1e-3]``: below, the steps approach
        round-off and the run crawls; above, the error control lets the stiff
        contact modes blow up (``Q ~ 1e17 N`` at ``rtol = 1``).
    atol : float, optional
        Absolute tolerance, ``(0, 1]``.
    n_out : int, optional
        Number of output times, ``[2, 1e7]``.
    max_step : float, optional
        Largest step (s), ``> 0``.

    Returns
    -------
    dict
        The checked values, and ``n_times``: the number of output times of the
        run (``n_out``, or one every :data:`bogietrack.defaults.OUTPUT_INTERVAL`).
    """
    from .defaults import OUTPUT_INTERVAL

    t_start = check_number("t_start", t_start, low=0.0, high=100.0, scalar=True)
    t_end = check_number("t_end", t_end, low=t_start, low_open=True, high=100.0, scalar=True)
    method = check_choice("method", method, SOLVER_METHODS)
    rtol = check_number("rtol", rtol, low=1e-10, high=1e-3, scalar=True)
    if atol is not None and not hasattr(atol, "__len__"):
        atol = check_number("atol", atol, low=0.0, low_open=True, high=1.0, scalar=True)
    if n_out is not None:
        n_out = count_check("n_out", n_out, 2, 10_000_000)
    if max_step is not None:
        max_step = check_number("max_step", max_step, low=0.0, low_open=True, scalar=True)
    n_times = n_out if n_out is not None else max(2, int(round((t_end - t_start) / OUTPUT_INTERVAL)) + 1)
    return {"t_end": t_end, "t_start": t_start, "method": method, "rtol": rtol, "atol": atol,
            "n_out": n_out, "max_step": max_step, "n_times": n_times}


def check_curve(curve_radius, cant, v0, rail_spacing, cg_height):
    """Check a curve radius and cant: plausible, and no wheel lifted off by the load transfer.

    Parameters
    ----------
    curve_radius : float
        R_0 (m), > 0 left turn, < 0 right turn, ``inf`` straight; ``|R_0| >= 150 m``
        (TSI INF 4.2.3.4: smallest horizontal design radius).
    cant : float
        Superelevation (m) in ``[0, 0.25]``; only on a curve.
    v0 : float
        Speed (m/s).
    rail_spacing : float
        Distance a of the contact points (m).
    cg_height : float
        Height of the carried centre of gravity (m).

    Returns
    -------
    (float, float)
        ``(R0, cant)``.

    Raises
    ------
    ParameterError
        Also if the quasi-static load transfer of the unbalanced lateral
        acceleration exceeds the static wheel load (``|a| >= g a / (2 h)``): the
        inner wheels would lift off.
    """
    R0 = float(check_number("curve_radius", curve_radius, allow_inf=True, scalar=True))
    if R0 == 0.0 or (math.isinf(R0) and R0 < 0):
        raise ParameterError("curve_radius", R0, "non-zero (m), +inf for straight track")
    cant = check_number("cant", cant, low=0.0, high=0.25, scalar=True)
    if math.isinf(R0):
        if cant != 0.0:
            raise ParameterError("cant", cant, "only on a curve (a finite curve_radius); 0 on straight track")
        return R0, cant
    if abs(R0) < 150.0:
        raise ParameterError("curve_radius", R0, "allowed |R0| >= 150 m (TSI INF 4.2.3.4: smallest horizontal "
                             "design radius 150 m), +inf for straight track")
    g = 9.81
    a_nc = v0 ** 2 / R0 - math.copysign(g * cant / rail_spacing, R0)
    limit = g * rail_spacing / (2.0 * cg_height)
    if abs(a_nc) >= limit:
        r_min = v0 ** 2 / (limit + g * cant / rail_spacing)
        raise ParameterError("curve_radius", R0, f"the quasi-static load transfer lifts the inner wheels off "
                             f"at v0 = {v0:g} m/s, cant {cant:g} m: allowed |R0| > {r_min:.0f} m")
    return R0, cant


def checked_loads(name, fn):
    """Wrap a user function of time returning loads ``{ref: N}`` so that a wrong return type is named.

    Non-finite values pass through (the integration then stops and reports the
    time); a value that is not a real number, or a return value that is not a
    mapping, raises :class:`ParameterError` naming ``name(t)``.

    Parameters
    ----------
    name : str
        Name for the message (``"force"``).
    fn : callable
        ``fn(t) -> {ref: value}``.

    Returns
    -------
    callable
    """
    from collections.abc import Mapping

    def g(t):
        v = fn(t)
        if not isinstance(v, Mapping):
            raise ParameterError(f"{name}(t = {t:.6g} s)", type(v).__name__, "must return a dict {ref: N}")
        for k, a in v.items():
            if not isinstance(k, str) or isinstance(a, bool) or not isinstance(a, (int, float)) \
                    and not _is_real_scalar(a):
                raise ParameterError(f"{name}(t = {t:.6g} s)[{k!r}]", a, "must be a real number (N)")
        return v

    return g
