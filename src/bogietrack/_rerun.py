"""Re-running the analysis that wrote a result file, from the file alone.

Every result file holds the package version, the parameter files (TOML text of
the bogie and the track), the speed and spin, and the settings of the analysis
(``meta["settings"]``).  :func:`rerun` rebuilds the :class:`bogietrack.System`
from them and calls the same analysis with the same settings;
:func:`same_result` compares two results field by field, arrays bit for bit.
"""

from __future__ import annotations

import dataclasses
import math
import struct
import tempfile
from pathlib import Path

import numpy as np

from ._validation import ParameterError

__all__ = ["rerun", "same_result", "system_from_meta"]


def _load_parameters(kind, text):
    from . import presets

    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / f"{kind}.toml"
        p.write_text(text)
        return presets.load(kind, p)


def system_from_meta(meta):
    """The :class:`bogietrack.System` described by a result's ``meta``.

    Parameters
    ----------
    meta : dict
        ``result.meta`` (``parameters``, ``v0_m_per_s``, ``Omega_rad_per_s``).

    Returns
    -------
    bogietrack.System
    """
    from ._system import System

    try:
        par = meta["parameters"]
        bogie = _load_parameters("bogie", par["bogie"])
        track = None if par.get("track") is None else _load_parameters("track", par["track"])
        return System(bogie, track, meta["v0_m_per_s"], Omega=meta["Omega_rad_per_s"])
    except (KeyError, TypeError):
        raise ParameterError("file", "meta", "holds no parameter set (written by an older bogietrack?)") \
            from None


def _inf(x):
    return math.inf if x is None else x


def rerun(source):
    """Run again the analysis that produced a result (a file or a result object).

    Parameters
    ----------
    source : str, path-like or bogietrack.results.Result
        A file written by ``save()`` (any format) or a result.

    Returns
    -------
    bogietrack.results.Result
        The new result; with the same bogietrack version and machine it equals
        the original to the last bit (:func:`same_result`).

    Raises
    ------
    ParameterError
        If the result records no parameters or settings, or an input that has
        no description (a user's Python callable).
    """
    from . import load
    from .analysis import RoughnessInput

    res = load(source) if isinstance(source, (str, Path)) else source
    meta = getattr(res, "meta", None) or {}
    st = meta.get("settings") or {}
    analysis = st.get("analysis")
    if analysis is None:
        raise ParameterError("file", "meta.settings", "records no analysis (not re-runnable)")
    system = system_from_meta(meta)
    if analysis == "track_receptance":
        return system.track_receptance(st.get("freqs_hz"), with_reference=st["with_reference"])
    if analysis == "modes":
        return system.modes(st["bending_f_max_hz"], st["torsion_f_max_hz"], campbell=st.get("campbell_rad_per_s"))
    if analysis == "wheelset_modes":
        sp = st.get("springs")
        return system.wheelset_modes(st["bending_f_max_hz"], free=st["free"],
                                     springs=None if sp is None else tuple(sp),
                                     torsion_f_max=st["torsion_f_max_hz"])
    if analysis == "frf":
        return system.frf(st.get("freqs_hz"), wheel=st["wheel"], basis_f_max=st["basis_f_max_hz"],
                          residual=st["residual"], formula=st["formula"])
    if analysis == "simulation":
        opts = dict(st.get("options") or {})
        if "curve_radius" in opts:
            opts["curve_radius"] = _inf(opts["curve_radius"])      # JSON has no infinity
        for k in ("roughness", "force"):
            v = opts.get(k)
            if isinstance(v, dict) and "excitations" in v:
                opts[k] = RoughnessInput.from_dict(v)
            elif v is not None and not callable(v):
                raise ParameterError(f"settings.options.{k}", v, "a Python callable cannot be re-run from a "
                                     "file; use the described excitations of bogietrack.analysis")
        return system.simulate(st["t_end_s"], basis_f_max=st["basis_f_max_hz"], run=st.get("run") or None,
                               **opts)
    raise ParameterError("file", analysis, "analysis kind not re-runnable")


def _bits(x):
    return struct.pack("<d", x) if isinstance(x, float) else x


def _diff(a, b, path, out):
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        if a.dtype != b.dtype or a.shape != b.shape or a.tobytes() != b.tobytes():
            out.append(path)
    elif dataclasses.is_dataclass(a) and not isinstance(a, type):
        if type(a) is not type(b):
            out.append(path)
            return
        for f in dataclasses.fields(a):
            if f.name != "meta":
                _diff(getattr(a, f.name), getattr(b, f.name), f"{path}.{f.name}", out)
    elif isinstance(a, dict) and isinstance(b, dict):
        if set(a) != set(b):
            out.append(path)
            return
        for k in a:
            _diff(a[k], b[k], f"{path}[{k!r}]", out)
    elif isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        if len(a) != len(b):
            out.append(path)
            return
        for i, (x, y) in enumerate(zip(a, b)):
            _diff(x, y, f"{path}[{i}]", out)
    elif type(a) is not type(b) or _bits(a) != _bits(b):
        out.append(path)


def same_result(a, b):
    """Fields of two results that differ (arrays compared bit for bit; ``meta`` ignored).

    Parameters
    ----------
    a, b : bogietrack.results.Result
        Two results; a summary read from ``.json``/``.csv`` compares by ``to_dict()``.

    Returns
    -------
    list of str
        Paths of the differing fields; empty when the results are identical.
    """
    if a.summary_only or b.summary_only:
        return [] if a.to_dict() == b.to_dict() else ["to_dict()"]
    out = []
    _diff(a, b, "result", out)
    return out
