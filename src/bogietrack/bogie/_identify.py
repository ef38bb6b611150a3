"""Identification of the 25ANa bogie numbers from the paper's bending frequencies (Sec. 4.1).

Target: on the hard track at ``Omega = 120.8 rad/s`` the coupled bending model
(:class:`bogietrack.bogie.BogieModel`) gives the paper's f1-f12 (4.441 ... 71.777
Hz, :data:`bogietrack.bogie.PAPER_HARD_120_8`) *with the mode characters of
Sec. 4.1*: each computed mode is first recognised (:func:`bogietrack.bogie.describe`)
and the paper's mode k is matched by character (:func:`bogietrack.bogie.match_paper_modes`),
not by its position in the sorted list.

Method: :func:`scipy.optimize.least_squares` (trust-region reflective, bounds)
on the residuals ``log(f_k / f_k^paper)``, k = 1..12, in the logarithms of the
parameters of :data:`PARAMETERS`.  It starts from the physically plausible
values of ``shared/parameters.md`` (column ``start``) and keeps every parameter
inside the documented bounds (columns ``low``, ``high``, with the reasons).  A
weak prior ``1e-3 log(p/p_start)`` per parameter makes the solution unique in
directions the frequencies do not fix (e.g. secondary against primary vertical
stiffness).  Parameters not listed keep their preset values.

Everything is deterministic; ``bogietrack identify-bogie`` runs it, rewrites
the identified numbers of ``presets/bogie-25ANa.toml`` with source tag
:data:`IDENTIFIED_TAG` and can write the residual table
(``docs/bogie-identification.md``).
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares

from ._characters import PAPER_CHARACTERS, PAPER_HARD_120_8, match_paper_modes
from ._model import BogieModel
from .._files import atomic_write_text
from ..defaults import PAPER_SPIN
from .._progress import Reporter
from .._threads import limited
from .._validation import ParameterError, check_number

__all__ = ["PARAMETERS", "IDENTIFIED_TAG", "apply_parameters", "paper_mode_frequencies",
           "identify_bogie", "write_preset", "residual_table", "get_parameter", "set_parameter"]

#: Start of the ``source`` text of every number :func:`identify_bogie` writes into the
#: bogie preset (marks the number as identified to the paper's f1-f12).
IDENTIFIED_TAG = "[ID] bogietrack identify-bogie (src/bogietrack/bogie/_identify.py)"

#: Identified parameters: (key path, unit, start, low, high, reason for start and bounds).
PARAMETERS = (
    ("frame.mass", "kg", 2615.0, 2000.0, 3500.0,
     "start: Manchester benchmark frame [SRC]; bounds: welded frames of 2-axle passenger bogies"),
    ("frame.Ix", "kg*m^2", 1722.0, 1000.0, 3500.0,
     "start: estimate [EST]; bounds: frame of 2.0-3.5 t, side beams at +/-1 m"),
    ("frame.Iy", "kg*m^2", 1476.0, 1000.0, 3000.0,
     "start: Manchester benchmark [SRC]; bounds: frame length 3-4 m"),
    ("frame.Iz", "kg*m^2", 3067.0, 2000.0, 5000.0,
     "start: estimate [EST]; bounds: Ix + Iy of a flat frame"),
    ("frame.secondary_half_span", "m", 1.0, 0.5, 1.1,
     "effective lateral lever arm of the secondary springs to the car body; the longitudinal "
     "stiffness is mostly a central traction link (no yaw stiffness), so the yaw/longitudinal "
     "ratio s^2 is below the air-spring half span (~1.0 m): s_eff = s_air sqrt(k_shear/k_x)"),
    ("primary.kz", "N/m", 1.2e6, 0.6e6, 2.0e6,
     "per axle box; start: Manchester benchmark [SRC]; bounds: coil springs of passenger bogies"),
    ("primary.kx", "N/m", 1.0e7, 2.0e6, 5.0e7,
     "per axle box; start: estimate [EST]; bounds: rubber-bushed guidance 2-50 MN/m"),
    ("secondary.kx", "N/m", 1.0e6, 1.0e5, 1.0e7,
     "per side; start: estimate [EST]; bounds: air-spring shear (0.1 MN/m) up to a traction "
     "link (10 MN/m)"),
    ("wheelset.rings.wheel.membrane_stiffness", "N*m/rad", 1.33e8, 2.0e7, 1.0e9,
     "mu of (3.4)_6, both wheels; start: web rocking mode at 400 Hz [EST]; bounds: 155-1100 Hz "
     "rocking mode on a fixed hub (J = 21 kg*m^2)"),
    ("wheelset.rings.wheel.mass", "kg", 350.0, 320.0, 400.0,
     "both wheels; start and bounds: 920 mm wheels, parameters.md [DER]"),
    ("wheelset.rings.wheel.diametral_inertia", "kg*m^2", 21.0, 18.0, 25.0,
     "both wheels; start: parameters.md [DER]; bounds: 350 kg wheel of radius 0.46 m, "
     "uniform disc (m r^2/4 = 18.5) up to a rim-heavy wheel"),
    ("wheelset.rings.disk.mass", "kg", 120.0, 100.0, 140.0,
     "both brake disks; start: 640 x 110 mm disk, parameters.md [DER]; bounds: with/without hub"),
    ("wheelset.axle_box.mass", "kg", 120.0, 100.0, 150.0,
     "per box; start and bounds: parameters.md [EST]"),
    ("static_wheel_load", "N", 55000.0, 55000.0, 60000.0,
     "enters the Hertz stiffness k_C of (3.5); start and bounds: coach of 42-48 t on 8 wheels, "
     "parameters.md [DER]"),
)

_PRIOR = 1e-3


def get_parameter(bogie, path):
    """Value of one identified parameter of a bogie.

    Parameters
    ----------
    bogie : Bogie
    path : str
        Dotted field path as in :data:`PARAMETERS` (``"frame.mass"``,
        ``"wheelset.rings.wheel.mass"`` for every ring of that kind).

    Returns
    -------
    float
    """
    parts = path.split(".")
    if parts[:2] == ["wheelset", "rings"]:
        kind, attr = parts[2], parts[3]
        return float(next(getattr(r, attr) for r in bogie.wheelset.rings if r.kind == kind))
    obj = bogie
    for p in parts:
        obj = getattr(obj, p)
    return float(obj)


def set_parameter(bogie, path, value):
    """A copy of the bogie with one parameter changed.

    Parameters
    ----------
    bogie : Bogie
    path : str
        Dotted field path as in :func:`get_parameter`.
    value : float
        New value (SI unit of the field).

    Returns
    -------
    Bogie
    """
    parts = path.split(".")
    if parts[:2] == ["wheelset", "rings"]:
        kind, attr = parts[2], parts[3]
        rings = tuple(dataclasses.replace(r, **{attr: value}) if r.kind == kind else r
                      for r in bogie.wheelset.rings)
        return dataclasses.replace(bogie, wheelset=dataclasses.replace(bogie.wheelset, rings=rings))

    def rec(obj, ps):
        if len(ps) == 1:
            return dataclasses.replace(obj, **{ps[0]: value})
        return dataclasses.replace(obj, **{ps[0]: rec(getattr(obj, ps[0]), ps[1:])})

    return rec(bogie, parts)


def apply_parameters(bogie, values):
    """A copy of ``bogie`` with the identified parameters set.

    Parameters
    ----------
    bogie : Bogie
    values : dict
        ``{key path of PARAMETERS: value}``; ring paths apply to all rings of the kind.

    Returns
    -------
    Bogie
    """
    known = {p[0]: p for p in PARAMETERS}
    for k, v in values.items():
        if k not in known:
            raise ParameterError("parameter", k, f"one of {sorted(known)}")
        _, unit, _, lo, hi, _ = known[k]
        check_number(k, v, low=lo, high=hi)
        bogie = set_parameter(bogie, k, float(v))
    return bogie


def paper_mode_frequencies(bogie, track, Omega=PAPER_SPIN, f_max=110.0):
    """The computed modes matched to the paper's modes 1-12 by character.

    Parameters
    ----------
    bogie : Bogie
    track : Track
    Omega : float
        Spin (rad/s).
    f_max : float
        Upper frequency of the search (Hz).

    Returns
    -------
    list of (int, NaturalMode or None)
        As :func:`bogietrack.bogie.match_paper_modes`.
    """
    modes = BogieModel(bogie, track).bending(f_max, Omega=Omega)
    return match_paper_modes(modes)


def _residuals(logp, bogie, track, Omega, names, logp0, f_max):
    b = bogie
    for n, lp in zip(names, logp):
        b = set_parameter(b, n, float(math.exp(lp)))
    match = paper_mode_frequencies(b, track, Omega, f_max)
    r = []
    for (k, m), ft in zip(match, PAPER_HARD_120_8):
        r.append(math.log(m.f_hz / ft) if m is not None else 1.0)   # missing character: penalty
    return np.r_[r, _PRIOR * (np.asarray(logp) - logp0)]


@limited
def identify_bogie(bogie, track, *, Omega=PAPER_SPIN, parameters=None, max_nfev=60, f_max=110.0,
                   progress=None):
    """Identify the bogie numbers so that the model gives the paper's f1-f12 (Sec. 4.1).

    Parameters
    ----------
    bogie : Bogie
        Preset whose non-identified numbers are kept.
    track : Track
        The hard track (``presets.track("hard")``).
    Omega : float
        Spin (rad/s), 120.8 in the paper.
    parameters : sequence of str, optional
        Subset of the key paths of :data:`PARAMETERS` (default all).
    max_nfev : int
        Maximum number of residual evaluations of the least-squares solver.
    f_max : float
        Upper frequency of the root search (Hz).
    progress : callable, optional
        ``progress(event)`` after each evaluation of the model's f1-f12 (task
        ``"identify-bogie"``; ``total`` is ``None``: the solver's finite-difference
        Jacobians take further evaluations beyond ``max_nfev``), with
        ``max_abs_residual_percent`` of that evaluation and the best so far;
        nothing is printed.

    Returns
    -------
    dict
        ``values`` (identified), ``start``, ``bounds``, ``frequencies_hz``
        (modes 1-12 by character), ``target_hz``, ``residual_percent``,
        ``characters`` (recognised descriptions), ``expected`` (the paper's
        words), ``max_abs_residual_percent``, ``nfev``, ``success``,
        ``bogie`` (the identified Bogie).
    """
    table = {p[0]: p for p in PARAMETERS}
    names = list(parameters) if parameters is not None else [p[0] for p in PARAMETERS]
    for n in names:
        if n not in table:
            raise ParameterError("parameter", n, f"one of {sorted(table)}")
    start = np.array([table[n][2] for n in names])
    lo = np.log([table[n][3] for n in names])
    hi = np.log([table[n][4] for n in names])
    x0 = np.log(start)
    tell = Reporter(progress, "identify-bogie")
    lowest = [math.inf]

    def residuals(logp, *args):
        r = _residuals(logp, *args)
        if tell.active:
            worst = 100.0 * float(np.max(np.abs(np.expm1(r[:len(PAPER_HARD_120_8)]))))
            lowest[0] = min(lowest[0], worst)
            tell(f"evaluation {tell.done + 1}", detail=f"max |f/f_paper - 1| {worst:.2f} % (best {lowest[0]:.2f} %)",
                 max_abs_residual_percent=worst, best_max_abs_residual_percent=lowest[0])
        return r

    sol = least_squares(residuals, x0, bounds=(lo, hi), x_scale=1.0, diff_step=1e-3,
                        max_nfev=int(max_nfev),
                        args=(bogie, track, Omega, names, x0, f_max))
    values = {n: float(math.exp(v)) for n, v in zip(names, sol.x)}
    best = apply_parameters(bogie, values)
    match = paper_mode_frequencies(best, track, Omega, f_max)
    freqs = [m.f_hz if m is not None else float("nan") for _, m in match]
    res = [100.0 * (f / t - 1.0) for f, t in zip(freqs, PAPER_HARD_120_8)]
    return {
        "values": values,
        "start": {n: float(table[n][2]) for n in names},
        "bounds": {n: (float(table[n][3]), float(table[n][4])) for n in names},
        "units": {n: table[n][1] for n in names},
        "reasons": {n: table[n][5] for n in names},
        "frequencies_hz": freqs,
        "target_hz": list(PAPER_HARD_120_8),
        "residual_percent": res,
        "max_abs_residual_percent": float(np.nanmax(np.abs(res))),
        "characters": [m.description if m is not None else "not found" for _, m in match],
        "codes": [m.code if m is not None else "" for _, m in match],
        "expected": [c[1] for c in PAPER_CHARACTERS],
        "Omega": float(Omega),
        "track": track.name,
        "nfev": int(sol.nfev),
        "success": bool(sol.success),
        "bogie": best,
    }


# ----------------------------------------------------------------------------- outputs
def write_preset(path, result):
    """Rewrite the identified numbers of a bogie TOML file in place (comments kept).

    Parameters
    ----------
    path : str or Path
        The preset file (``presets/bogie-25ANa.toml``).
    result : dict
        Output of :func:`identify_bogie`.

    Returns
    -------
    Path
    """
    from .. import presets

    path = Path(path)
    text = path.read_text()
    vals = result["values"]
    rings = presets.load("bogie", path).wheelset.rings
    units = {k: v[1] for k, v in presets.sources("bogie", path).items()}
    changes = {}
    for full, value in vals.items():
        if full.startswith("wheelset.rings."):
            kind, attr = full.split(".")[2:4]
            keys = [f"wheelset.rings[{i}].{attr}" for i, r in enumerate(rings) if r.kind == kind]
        else:
            keys = [full]
        lo, hi = result["bounds"][full]
        unit = units.get(f"bogie.{keys[0]}", "")
        src = (f"{IDENTIFIED_TAG}: paper f1-f12, {result['track']} track, "
               f"Omega = {result['Omega']} rad/s; start {result['start'][full]:.4g}, "
               f"bounds [{lo:.4g}, {hi:.4g}] {unit}")
        for k in keys:
            changes[k] = (value, src)
    return atomic_write_text(path, presets.update_text(text, changes))


def residual_table(result):
    """Markdown tables of the identification: frequencies/residuals/characters and parameters.

    Parameters
    ----------
    result : dict
        Output of :func:`identify_bogie`.

    Returns
    -------
    str
    """
    out = ["# Bogie identification (generated by `bogietrack identify-bogie`)", "",
           f"Hard-track model at Omega = {result['Omega']} rad/s against the paper's f1-f12 "
           "(Sec. 4.1). Modes are matched by their recognised character. "
           f"Max |residual| = {result['max_abs_residual_percent']:.2f} %, "
           f"{result['nfev']} evaluations.", "",
           "| mode | paper (Hz) | model (Hz) | residual (%) | paper character | recognised |",
           "|---|---|---|---|---|---|"]
    for k, (ft, f, r, e, c) in enumerate(zip(result["target_hz"], result["frequencies_hz"],
                                             result["residual_percent"], result["expected"],
                                             result["characters"]), 1):
        out.append(f"| {k} | {ft:.3f} | {f:.3f} | {r:+.2f} | {e} | {c} |")
    out += ["", "| parameter | start | identified | bounds | unit | reason |", "|---|---|---|---|---|---|"]
    for n, v in result["values"].items():
        lo, hi = result["bounds"][n]
        out.append(f"| `{n}` | {result['start'][n]:.4g} | {v:.4g} | [{lo:.4g}, {hi:.4g}] | "
                   f"{result['units'][n]} | {result['reasons'][n]} |")
    return "\n".join(out) + "\n"
