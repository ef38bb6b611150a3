"""Identification of the dynamic-cushion parameters after (2.1).

For every track type, direction (vertical, lateral) and position (over the
sleeper ``s``, between the sleepers ``b``) the cushion masses, stiffnesses and
damping are fitted with :func:`scipy.optimize.least_squares` so that the
cushion reproduces the reference model (:mod:`bogietrack.track.reference`: a UIC60
Timoshenko rail on discrete pad-sleeper-ballast supports, into which no cushion
parameter is fitted):

* its three resonances (in-phase, anti-phase, pinned-pinned): the slope of
  ``log|alpha|`` of the cushion vanishes at each reference peak (a smooth
  condition for a peak at that frequency); where the reference shows no
  pinned-pinned peak (over a sleeper) the cushion's third natural frequency is
  put at the reference pinned-pinned frequency instead;
* its modal energies: the drive-point receptance ``log|alpha|`` and phase on a
  logarithmic frequency grid 5-1300 Hz -- the drive-point modal constants
  (equivalently the kinetic, potential and dissipation eigenenergies of (2.1)
  for a unit rail-head amplitude) are what fix the receptance level between the
  peaks;
* its static stiffness.

The reference support (ballast stiffness) is first tuned so that the mean of the
over-sleeper and mid-span static stiffness of the reference equals the paper's
static track stiffness.  The lateral cushion is fitted with the rail roll locked
(the bending reference has no rail roll); its roll stiffness and damping ``k4, d4`` and
the torsional coupling ``k_ct`` come from the rail in torsion on its roll supports
(:func:`roll_parameters`, :func:`bogietrack.track.reference.torsion_receptance`), its
roll inertia ``m4`` from the rail section.  The couplings ``k_cy, k_cl`` are fitted to
the reference transfer receptance at the wheelbase distance 2b.

Everything here is deterministic; ``bogietrack identify-track`` runs it and
rewrites the track presets ``<name>_reference`` (the presets ``<name>`` carry the
set identified to the paper's forced response, :mod:`bogietrack.studies`).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy.optimize import least_squares, minimize_scalar

from . import reference
from .._progress import Reporter
from ..params import Coupling, Cushion, LateralCushion, RailSection, Support, Track, VerticalCushion
from ._cushion import TrackModel, symmetric_matrices, symmetric_receptance

__all__ = ["TRACK_DATA", "RAIL_UIC60", "base_support", "identify_track", "fit_cushion", "fit_coupling", "roll_parameters",
           "FIT_FREQS", "IDENTIFIED_TAG", "fit_cushion_pair", "BOUNDS",
           "peak_modal_energies"]

#: Start of the ``source`` text of every number :func:`identify_track` writes into a
#: ``*_reference`` track preset (marks the number as identified, not measured).
IDENTIFIED_TAG = "[ID] bogietrack identify-track (src/bogietrack/track/_identify.py), fitted to the reference model"

#: UIC60 (60E1) rail, with sources.
RAIL_UIC60 = {
    "E": (2.1e11, "[SRC] common steel value, parameters.md (shared)"),
    "G": (8.1e10, "[SRC] common steel value, parameters.md (shared)"),
    "nu": (0.28, "[SRC] common steel value, parameters.md (shared)"),
    "mass_per_length": (60.2, "[SRC] EN 13674-1 60E1, parameters.md (shared)"),
    "area": (76.7e-4, "[SRC] EN 13674-1 60E1, parameters.md (shared)"),
    "I_vertical": (3038e-8, "[SRC] EN 13674-1 60E1 I_y, parameters.md (shared)"),
    "I_lateral": (512e-8, "[SRC] EN 13674-1 60E1 I_z, parameters.md (shared)"),
    "torsion_constant": (209e-8, "[SRC] 60E1 torsion constant, parameters.md (shared)"),
    "shear_coefficient_vertical": (0.4, "[SRC] Timoshenko kappa of UIC60 0.38-0.4, parameters.md (shared)"),
    "shear_coefficient_lateral": (0.5, "[EST] lateral shear coefficient of the rail (head and foot carry the shear)"),
    "head_radius": (0.3, "[SRC] UIC60 rail head crown radius 300 mm, parameters.md (shared)"),
}

_S0 = (0.1025, "[DER] sqrt(I_foot/A) of 60E1: I_foot = I_y + A*0.08095^2 (neutral axis 80.95 mm above the foot, EN 13674-1)")

#: Per-track input data (value, source) that is not identified.
TRACK_DATA = {
    "soft": {
        "description": "Polish 'soft' track with wooden sleepers (paper Sec. 2, Fig. 2)",
        "nominal_static_stiffness": (0.82e8, "[PAPER] Sec. 2: static average vertical stiffness of the soft track"),
        "pad_k_vertical": (1.5e8, "[EST] tie-plate pad on a wooden sleeper, within 50-150 MN/m of parameters.md (shared)"),
        "pad_d_vertical": (5.0e4, "[EST] within 15-75 kN s/m of parameters.md (shared)"),
        "sleeper_mass": (45.0, "[EST] half of a wooden sleeper of 80-100 kg, parameters.md (shared)"),
        "ballast_d_vertical": (4.0e4, "[SRC] ballast 30-60 kN s/m, parameters.md (shared)"),
        "friction_coefficient": (0.3, "[EST] dry rail"),
    },
    "hard": {
        "description": "Polish 'hard' track with concrete sleepers (paper Sec. 2, Fig. 3)",
        "nominal_static_stiffness": (2.03e8, "[PAPER] Sec. 2: static average vertical stiffness of the hard track"),
        "pad_k_vertical": (4.0e8, "[EST] stiff pad on a concrete sleeper, within 300-1000 MN/m of parameters.md (shared)"),
        "pad_d_vertical": (4.0e4, "[EST] within 15-75 kN s/m of parameters.md (shared)"),
        "sleeper_mass": (145.0, "[SRC] half of a B70 concrete sleeper of 280-300 kg, parameters.md (shared)"),
        "ballast_d_vertical": (4.0e4, "[SRC] ballast 30-60 kN s/m, parameters.md (shared)"),
        "friction_coefficient": (0.3, "[EST] dry rail"),
    },
    "very_hard": {
        "description": "German Neubaustrecke 'very hard' track (paper Sec. 4, Fig. 5)",
        "nominal_static_stiffness": (3.0e8, "[PAPER] Sec. 4: static average vertical stiffness of the very hard track"),
        "pad_k_vertical": (8.0e8, "[EST] stiff pad, within 300-1000 MN/m of parameters.md (shared)"),
        "pad_d_vertical": (6.0e4, "[EST] within 15-75 kN s/m; the paper (Sec. 4.2) reports stronger damping for this track"),
        "sleeper_mass": (150.0, "[SRC] half of a B70 concrete sleeper of 280-300 kg, parameters.md (shared)"),
        "ballast_d_vertical": (6.0e4, "[SRC] upper end of 30-60 kN s/m, parameters.md (shared); stronger damping per paper Sec. 4.2"),
        "friction_coefficient": (0.3, "[EST] dry rail"),
    },
}

#: Lateral support as fractions of the vertical values (the same for all tracks).
_LATERAL = {
    "pad_k_lateral": (0.25, "[EST] lateral pad/fastening stiffness ~ 1/4 of the vertical pad stiffness"),
    "pad_d_lateral": (0.5, "[EST] lateral pad damping ~ 1/2 of the vertical"),
    "ballast_k_lateral": (0.4, "[EST] lateral ballast resistance ~ 0.3-0.5 of the vertical ballast stiffness"),
    "ballast_d_lateral": (0.5, "[EST] ~ 1/2 of the vertical ballast damping"),
}

#: Frequency grid of the receptance fit (Hz).
FIT_FREQS = np.geomspace(5.0, 1300.0, 160)


def _rail():
    return RailSection(**{k: v for k, (v, _) in RAIL_UIC60.items()})


def base_support(name, rail=None, sleeper_spacing=0.6):
    """Reference support of track ``name`` with its ballast stiffness tuned.

    The vertical ballast stiffness is chosen so that the mean of the reference
    static stiffness over a sleeper and at mid-span equals the paper's value.

    Parameters
    ----------
    name : {"soft", "hard", "very_hard"}
        Track type (key of :data:`TRACK_DATA`).
    rail : RailSection, optional
        Default: UIC60.
    sleeper_spacing : float
        l_s (m).

    Returns
    -------
    support : Support
    sources : dict
        ``{field: source}``.
    """
    d = TRACK_DATA[name]
    rail = rail or _rail()
    target = d["nominal_static_stiffness"][0]
    kp = d["pad_k_vertical"][0]

    def support(kb):
        return Support(
            pad_k_vertical=kp, pad_d_vertical=d["pad_d_vertical"][0],
            pad_k_lateral=_LATERAL["pad_k_lateral"][0] * kp,
            pad_d_lateral=_LATERAL["pad_d_lateral"][0] * d["pad_d_vertical"][0],
            sleeper_mass=d["sleeper_mass"][0],
            ballast_k_vertical=kb, ballast_d_vertical=d["ballast_d_vertical"][0],
            ballast_k_lateral=_LATERAL["ballast_k_lateral"][0] * kb,
            ballast_d_lateral=_LATERAL["ballast_d_lateral"][0] * d["ballast_d_vertical"][0])

    def mean_static(kb):
        s = support(kb)
        return 0.5 * sum(reference.static_stiffness(rail, s, sleeper_spacing, direction="vertical",
                                                   position=p) for p in ("over_sleeper", "between_sleepers"))

    lo, hi = 1e6, 1e10
    # bisection on log kb: mean_static is monotone increasing in kb
    for _ in range(80):
        mid = np.sqrt(lo * hi)
        if mean_static(mid) < target:
            lo = mid
        else:
            hi = mid
    kb = float(np.sqrt(lo * hi))
    src = {k: v[1] for k, v in d.items() if k in ("pad_k_vertical", "pad_d_vertical", "sleeper_mass",
                                                  "ballast_d_vertical")}
    src["ballast_k_vertical"] = ("[ID] tuned by bogietrack identify-track so that the reference static "
                                 "stiffness (mean of over-sleeper and mid-span) equals nominal_static_stiffness")
    for k, (_, s) in _LATERAL.items():
        src[k] = s
    return support(kb), src


# --------------------------------------------------------------------------- fitting
_V_FIELDS = [f.name for f in dataclasses.fields(VerticalCushion)]
_L_FIELDS = [f.name for f in dataclasses.fields(LateralCushion)]


def _cushion_receptance(direction, values, freqs, s0=_S0[0]):
    c = VerticalCushion(**values) if direction == "vertical" else LateralCushion(**values)
    return symmetric_receptance(c, freqs, s0, lock_roll=True)


def _cushion_modes(direction, values, s0=_S0[0]):
    import scipy.linalg as sla

    c = VerticalCushion(**values) if direction == "vertical" else LateralCushion(**values)
    M, _, K, _ = symmetric_matrices(c, s0, lock_roll=True)
    return {"f_hz": np.sqrt(sla.eigh(K, M, eigvals_only=True)) / (2 * np.pi)}


def _initial_guesses(ref_f, k_static, rail, ls):
    """Physically motivated starts: rail masses per bay, stiffnesses from the peaks.

    A small grid over the participating sleeper/ballast mass, the split of the rail
    mass between bodies 2 and 3, and the damping ratio; the fit keeps the best.
    """
    mrail = rail.mass_per_length * ls
    f1, f2, f3 = ref_f
    out = []
    for m1_factor in (2.0, 5.0, 12.0):
        for share3 in (0.25, 0.5):
            for zeta in (0.1, 0.35):
                m3 = share3 * mrail
                m2 = (1 - share3) * mrail
                m1 = m1_factor * mrail
                k3 = m3 * (2 * np.pi * f3) ** 2
                k2 = 0.5 * (m2 + m3) * (2 * np.pi * f2) ** 2
                k1 = max(k_static * 1.5, (m1 + 2 * m2 + 2 * m3) * (2 * np.pi * f1) ** 2)
                x = dict(m1=m1, m2=m2, m3=m3, k1=k1, k2=k2, k3=k3)
                for i, (k, m) in enumerate(((k1, m1 + 2 * m2 + 2 * m3), (k2, m2 + m3), (k3, m3)), 1):
                    x[f"d{i}"] = 2 * zeta * np.sqrt(k * m)
                out.append(x)
    return out


#: Documented bounds of the identified cushion parameters (log-parameter box of the fit).
BOUNDS = {"m": (1.0, 5000.0), "k": (1e5, 1e11), "d": (1.0, 1e7)}
_NAMES = ["m1", "m2", "m3", "k1", "k2", "k3", "d1", "d2", "d3"]
_LO = np.log([BOUNDS[n[0]][0] for n in _NAMES])
_HI = np.log([BOUNDS[n[0]][1] for n in _NAMES])


def _problem(rail, support, sleeper_spacing, direction, position, freqs, roll):
    """Reference data and the residual function of one cushion fit."""
    ref_alpha = reference.receptance(rail, support, sleeper_spacing, freqs, direction=direction,
                                     position=position)
    res = reference.resonances(rail, support, sleeper_spacing, direction=direction)
    ref_f = np.asarray(res[position], dtype=float)
    prom = np.asarray(res["prominence"][position], dtype=float)
    k_ref = reference.static_stiffness(rail, support, sleeper_spacing, direction=direction,
                                       position=position)
    extra = dict(roll or {}) if direction == "lateral" else {}
    peak_ok = prom > 1.0
    la_ref = np.log(np.abs(ref_alpha))
    ph_ref = np.unwrap(np.angle(ref_alpha))
    eps = 0.01

    def unpack(z):
        v = dict(zip(_NAMES, np.exp(z)))
        v.update(extra)
        return v

    def resid(z):
        v = unpack(z)
        a = _cushion_receptance(direction, v, freqs)
        r = [(np.log(np.abs(a)) - la_ref) / np.sqrt(len(freqs)),
             0.5 * (np.unwrap(np.angle(a)) - ph_ref) / np.sqrt(len(freqs))]
        fp = ref_f[peak_ok]
        if fp.size:  # a peak of the cushion at each reference peak: zero slope of log|alpha|
            lo = np.log(np.abs(_cushion_receptance(direction, v, fp * (1 - eps))))
            hi = np.log(np.abs(_cushion_receptance(direction, v, fp * (1 + eps))))
            r.append(3.0 * (hi - lo) / (2 * eps))
        fn = _cushion_modes(direction, v)["f_hz"]
        for m in np.flatnonzero(~peak_ok):  # no reference peak: natural frequency instead
            r.append(np.atleast_1d(5.0 * np.log(fn[m] / ref_f[m])))
        kc = 1.0 / _cushion_receptance(direction, v, np.array([0.0]))[0].real
        r.append(np.atleast_1d(10.0 * np.log(kc / k_ref)))
        return np.concatenate(r)

    return {"resid": resid, "unpack": unpack, "ref_f": ref_f, "prom": prom, "k_ref": k_ref,
            "la_ref": la_ref, "starts": _initial_guesses(ref_f, k_ref, rail, sleeper_spacing)}


def _report(pb, direction, values, freqs, sol):
    alpha = _cushion_receptance(direction, values, freqs)
    kc = 1.0 / _cushion_receptance(direction, values, np.array([0.0]))[0].real
    return {"reference_resonances_hz": pb["ref_f"].tolist(), "reference_prominence": pb["prom"].tolist(),
            "natural_frequencies_hz": _cushion_modes(direction, values)["f_hz"].tolist(),
            "reference_static_stiffness": pb["k_ref"], "static_stiffness": float(kc),
            "rms_log_magnitude_error": float(np.sqrt(np.mean((np.log(np.abs(alpha)) - pb["la_ref"]) ** 2))),
            "cost": float(sol.cost), "nfev": int(sol.nfev)}


def _multistart(pb):
    sol = None
    for x0 in pb["starts"]:
        z0 = np.clip(np.log([x0[n] for n in _NAMES]), _LO + 1e-9, _HI - 1e-9)
        trial = least_squares(pb["resid"], z0, method="trf", max_nfev=2000, bounds=(_LO, _HI))
        if sol is None or trial.cost < sol.cost:
            sol = trial
    return sol


def fit_cushion(rail, support, sleeper_spacing, direction, position, freqs=FIT_FREQS,
                roll=None):
    """Fit one cushion parameter set to the reference model.

    Parameters
    ----------
    rail : RailSection
    support : Support
    sleeper_spacing : float
    direction : {"vertical", "lateral"}
    position : {"over_sleeper", "between_sleepers"}
    freqs : array_like
        Fit grid (Hz).
    roll : dict, optional
        Lateral only: fixed ``m4, k4, d4``.

    Returns
    -------
    values : dict
        Fitted cushion fields, within :data:`BOUNDS`.
    report : dict
        Reference and cushion resonances, static stiffnesses, fit residual.
    """
    freqs = np.asarray(freqs, dtype=float)
    pb = _problem(rail, support, sleeper_spacing, direction, position, freqs, roll)
    sol = _multistart(pb)
    values = pb["unpack"](sol.x)
    return values, _report(pb, direction, values, freqs, sol)


def fit_cushion_pair(rail, support, sleeper_spacing, direction, freqs=FIT_FREQS, roll=None,
                     target_mean_stiffness=None):
    """Fit the over-sleeper and between-sleeper sets together.

    Each set is first fitted alone (:func:`fit_cushion`); a joint refinement
    then adds one residual: the static stiffness of the mean cushion
    ``(p_s + p_b)/2`` -- the one used by (3.5), (3.6)_1 -- equal to
    ``target_mean_stiffness`` (default: the mean of the two reference static
    stiffnesses).

    Parameters
    ----------
    rail : RailSection
    support : Support
    sleeper_spacing : float
    direction : {"vertical", "lateral"}
    freqs : array_like
        Fit grid (Hz).
    roll : dict, optional
        Lateral only: fixed ``m4, k4, d4``.
    target_mean_stiffness : float, optional
        Static stiffness (N/m) wanted for the mean cushion.

    Returns
    -------
    values : dict
        ``{"over_sleeper": {...}, "between_sleepers": {...}}``.
    report : dict
        Per position as :func:`fit_cushion`, plus ``mean_static_stiffness``.
    """
    freqs = np.asarray(freqs, dtype=float)
    pos = ("over_sleeper", "between_sleepers")
    pbs = [_problem(rail, support, sleeper_spacing, direction, p, freqs, roll) for p in pos]
    z = np.concatenate([_multistart(pb).x for pb in pbs])
    target = target_mean_stiffness or 0.5 * (pbs[0]["k_ref"] + pbs[1]["k_ref"])

    def mean_stiffness(zz):
        vs, vb = pbs[0]["unpack"](zz[:9]), pbs[1]["unpack"](zz[9:])
        vm = {k: 0.5 * (vs[k] + vb[k]) for k in vs}
        return 1.0 / _cushion_receptance(direction, vm, np.array([0.0]))[0].real

    def resid(zz):
        return np.concatenate([pbs[0]["resid"](zz[:9]), pbs[1]["resid"](zz[9:]),
                               [20.0 * np.log(mean_stiffness(zz) / target)]])

    sol = least_squares(resid, z, method="trf", max_nfev=3000,
                        bounds=(np.tile(_LO, 2), np.tile(_HI, 2)))
    values, report = {}, {}
    for i, (p, pb) in enumerate(zip(pos, pbs)):
        values[p] = pb["unpack"](sol.x[9 * i:9 * (i + 1)])
        report[p] = _report(pb, direction, values[p], freqs, sol)
    report["mean_static_stiffness"] = float(mean_stiffness(sol.x))
    report["target_mean_static_stiffness"] = float(target)
    return values, report


#: Frequency (Hz) of the low-frequency limit of the roll damping in :func:`roll_parameters`.
_F_DAMPING = 1e-3


def roll_parameters(rail, support, sleeper_spacing, half_wheelbase=1.25, foot_width=reference.FOOT_WIDTH):
    """Rail-roll parameters of the lateral cushions and their torsional coupling ``k_ct``.

    The reference for the roll is the rail in torsion on its roll supports
    (:func:`bogietrack.track.reference.torsion_receptance`; the bending reference has no
    roll).  Its static point roll stiffness ``K_p`` over a sleeper and at mid-span and its
    static transfer ratio ``r_p`` = roll at ``2b`` / roll at the load give the two-cushion
    model's values: for two cushions joined by ``k_ct``, a moment on one gives the ratio
    ``k_ct / (k4 + k_ct)`` and the point stiffness ``k4 (k4 + 2 k_ct) / (k4 + k_ct)``.  With
    the mean ratio ``r`` and the mean ``K``: ``k4 = K / (1 + r)``, ``k_ct = r k4 / (1 - r)``;
    each position's ``k4`` then solves its own ``K_p``.  ``d4`` is the damping of the point
    roll impedance in the low-frequency limit, ``Im(1/alpha(f)) / (2 pi f)`` at ``f`` = 1 mHz
    (the rod's inertia changes it by O(f^2), 1e-12 there), without the rail's
    hysteretic loss (the supports' dampers spread by the rail, as its stiffness).  ``m4 = rho
    I_lateral l_s`` (the part of the rail's polar inertia not carried by the translating
    bodies at lever ``s0``) is derived, not identified.

    Parameters
    ----------
    rail : RailSection
    support : Support
    sleeper_spacing : float
        l_s (m).
    half_wheelbase : float
        b (m): the cushions are ``2b`` apart.
    foot_width : float
        Rail-foot (pad) width w (m) of the roll supports.

    Returns
    -------
    dict
        ``{"over_sleeper": {"m4", "k4", "d4"}, "between_sleepers": {...}, "k_ct": float,
        "report": {...}}`` (the reference's point stiffnesses and transfer ratios).
    """
    rho = rail.mass_per_length / rail.area
    pos = ("over_sleeper", "between_sleepers")
    # no rail loss factor: a hysteretic loss is no damper at low frequency (Im / omega diverges)
    point = {p: reference.torsion_receptance(rail, support, sleeper_spacing, [0.0, _F_DAMPING], position=p,
                                             foot_width=foot_width, rail_loss_factor=0.0) for p in pos}
    K = {p: 1.0 / point[p][0].real for p in pos}
    r = {p: float((reference.torsion_receptance(rail, support, sleeper_spacing, [0.0], position=p,
                                                transfer_distance=2 * half_wheelbase,
                                                foot_width=foot_width)[0] / point[p][0]).real) for p in pos}
    r_mean = 0.5 * (r[pos[0]] + r[pos[1]])
    k4_mean = 0.5 * (K[pos[0]] + K[pos[1]]) / (1.0 + r_mean)
    k_ct = r_mean * k4_mean / (1.0 - r_mean)
    out = {"k_ct": float(k_ct)}
    for p in pos:
        # k4^2 + (2 k_ct - K) k4 - K k_ct = 0
        bq = 2.0 * k_ct - K[p]
        k4 = 0.5 * (-bq + math.sqrt(bq * bq + 4.0 * K[p] * k_ct))
        out[p] = {"m4": rho * rail.I_lateral * sleeper_spacing, "k4": float(k4),
                  "d4": float((1.0 / point[p][1]).imag / (2.0 * np.pi * _F_DAMPING))}
    out["report"] = {"point_roll_stiffness": {p: float(K[p]) for p in pos},
                     "transfer_ratio": r, "transfer_distance_m": 2.0 * half_wheelbase}
    return out


_ROLL_SRC = {
    "m4": "[DER] rho*I_lateral*l_s of 60E1 (identify.roll_parameters)",
    "k4": "[ID] static point roll stiffness of the rail in torsion on its roll supports k_pad*w^2/12, w = 150 mm "
          "(reference.torsion_receptance), less the coupling (identify.roll_parameters)",
    "d4": "[ID] low-frequency damping of the same point roll impedance, supports d_pad*w^2/12 "
          "(identify.roll_parameters)",
}


def fit_coupling(track, rail, support, direction, half_wheelbase, freqs=FIT_FREQS):
    """Coupling stiffness (k_cy or k_cl) fitted to the reference transfer receptance at 2b.

    A spring between the cushions cannot carry the bending waves that dominate
    the reference transfer receptance above the track's in-phase resonance, so
    the fit (least squares on ``log|alpha_12|``) uses the band from the lowest
    fit frequency to twice the reference in-phase resonance, where the two
    wheelsets interact through the quasi-static deflection bowl of the track.

    Parameters
    ----------
    track : Track
        Track with the identified cushions (its coupling is replaced).
    rail : RailSection
    support : Support
    direction : {"vertical", "lateral"}
    half_wheelbase : float
        b (m); the transfer distance is 2b.
    freqs : array_like
        Fit grid (Hz), cut at twice the in-phase resonance.

    Returns
    -------
    k : float
    report : dict
    """
    freqs = np.asarray(freqs, dtype=float)
    f1 = reference.resonances(rail, support, track.sleeper_spacing, direction=direction)["over_sleeper"][0]
    freqs = freqs[freqs <= 2.0 * f1]
    ref = reference.receptance(rail, support, track.sleeper_spacing, freqs, direction=direction,
                               position="over_sleeper", transfer_distance=2 * half_wheelbase)
    la_ref = np.log(np.abs(ref))
    name = "k_cy" if direction == "vertical" else "k_cl"

    def cost(logk):
        trk = dataclasses.replace(track, coupling=dataclasses.replace(track.coupling, **{name: np.exp(logk)}))
        a = TrackModel(trk).transfer_receptance(freqs, direction, "over_sleeper", lock_roll=True)
        return float(np.mean((np.log(np.abs(a)) - la_ref) ** 2))

    sol = minimize_scalar(cost, bounds=(np.log(1e3), np.log(1e10)), method="bounded",
                          options={"xatol": 1e-4})
    return float(np.exp(sol.x)), {"rms_log_error": float(np.sqrt(sol.fun)), "band_hz": [float(freqs[0]), float(freqs[-1])]}


def identify_track(name, half_wheelbase=1.25, freqs=FIT_FREQS, progress=None):
    """Identify all cushion parameters and couplings of track ``name``.

    Parameters
    ----------
    name : {"soft", "hard", "very_hard"}
    half_wheelbase : float
        b of the bogie (m) for the couplings (25ANa: 1.25 m).
    freqs : array_like
        Fit grid (Hz).
    progress : callable, optional
        ``progress(event)`` after each of the four fits (vertical cushions,
        lateral cushions, vertical and lateral coupling), task
        ``"identify-track"``; nothing is printed.

    Returns
    -------
    track : Track
    sources : dict
        ``{key path: source}`` for every number.
    report : dict
        Per direction and position: reference and cushion resonances, static
        stiffnesses, fit errors.
    """
    if name not in TRACK_DATA:
        from .._validation import ParameterError
        raise ParameterError("track", name, f"must be one of {', '.join(TRACK_DATA)}")
    tell = Reporter(progress, "identify-track", total=4)
    d = TRACK_DATA[name]
    rail = _rail()
    ls = 0.6
    support, sup_src = base_support(name, rail, ls)
    roll = roll_parameters(rail, support, ls, half_wheelbase)
    sets, report, src = {}, {"roll": roll["report"]}, {}
    for direction in ("vertical", "lateral"):
        pair, rep_pair = fit_cushion_pair(rail, support, ls, direction, freqs,
                                          roll=roll["over_sleeper"] if direction == "lateral" else None)
        report[f"{direction}_mean_static_stiffness"] = {
            "cushion": rep_pair["mean_static_stiffness"],
            "target": rep_pair["target_mean_static_stiffness"]}
        for position in ("over_sleeper", "between_sleepers"):
            vals, rep = pair[position], rep_pair[position]
            if direction == "lateral":  # the fit holds the roll: each position's own roll values
                vals = dict(vals, **roll[position])
            key = f"{direction}_{position}"
            sets[key] = (VerticalCushion if direction == "vertical" else LateralCushion)(**vals)
            report[key] = rep
            for f in vals:
                src[f"track.cushion.{key}.{f}"] = _ROLL_SRC.get(f, IDENTIFIED_TAG) \
                    if direction == "lateral" else IDENTIFIED_TAG
        tell(f"{name}: {direction} cushions", detail="rms log|alpha| error " + ", ".join(
            f"{p.replace('_', ' ')} {rep_pair[p]['rms_log_magnitude_error']:.3f}"
            for p in ("over_sleeper", "between_sleepers")))
    cushion = Cushion(**sets)
    k_ct = roll["k_ct"]
    trk = Track(name=name, sleeper_spacing=ls, rail_spacing=1.5, s0=_S0[0],
                friction_coefficient=d["friction_coefficient"][0],
                nominal_static_stiffness=d["nominal_static_stiffness"][0], cushion=cushion,
                coupling=Coupling(k_cy=0.0, k_cl=0.0, k_ct=k_ct), rail=rail, support=support)
    k_cy, rep_cy = fit_coupling(trk, rail, support, "vertical", half_wheelbase, freqs)
    trk = dataclasses.replace(trk, coupling=dataclasses.replace(trk.coupling, k_cy=k_cy))
    tell(f"{name}: vertical coupling", detail=f"k_cy = {k_cy:.3e} N/m")
    k_cl, rep_cl = fit_coupling(trk, rail, support, "lateral", half_wheelbase, freqs)
    trk = dataclasses.replace(trk, coupling=dataclasses.replace(trk.coupling, k_cl=k_cl))
    tell(f"{name}: lateral coupling", detail=f"k_cl = {k_cl:.3e} N/m")
    report["coupling"] = {"k_cy": k_cy, "k_cl": k_cl, "k_ct": k_ct, "vertical": rep_cy, "lateral": rep_cl}
    src.update({
        "track.sleeper_spacing": "[PAPER] l_s = 0.6 m, Sec. 4.3",
        "track.rail_spacing": "[EST] nominal distance a of the contact points, 1.5 m, parameters.md (shared)",
        "track.s0": _S0[1],
        "track.friction_coefficient": d["friction_coefficient"][1],
        "track.nominal_static_stiffness": d["nominal_static_stiffness"][1],
        "track.coupling.k_cy": f"[ID] fitted to the reference transfer receptance at 2b = {2 * half_wheelbase} m up to twice the in-phase resonance",
        "track.coupling.k_cl": f"[ID] fitted to the reference transfer receptance at 2b = {2 * half_wheelbase} m up to twice the in-phase resonance",
        "track.coupling.k_ct": (f"[ID] static roll transfer ratio at 2b = {2 * half_wheelbase} m of the rail in "
                                "torsion on its roll supports (reference.torsion_receptance, identify.roll_parameters)"),
    })
    for k, (_, s) in RAIL_UIC60.items():
        src[f"track.rail.{k}"] = s
    for k, s in sup_src.items():
        src[f"track.support.{k}"] = s
    return trk, src, report


def peak_modal_energies(freqs, alpha, f_peak, band=1.15):
    """Drive-point modal energies of one resonance, estimated from a receptance.

    A single-mode rational fraction with a background,
    ``alpha(s) = (n0 + n1 s + n2 s^2) / (d0 + d1 s + s^2)`` with ``s = j omega``,
    all coefficients real (a real residual flexibility and mass), is fitted by linear least
    squares (Levy's linearisation) on
    ``f_peak/band .. f_peak*band``.  With ``omega_r^2 = d0``, modal damping
    per unit modal mass ``c = d1`` and modal constant ``R = n0 - n2 d0``, the
    modal mass for a unit drive-point (rail-head) amplitude is ``M = 1/R`` and
    the eigenenergies of (2.1) are ``E_K = E_P = omega_r^2 M / 2`` and
    ``E_D = omega_r^2 c M / 2`` (per m^2 of rail-head amplitude).  The same
    estimator applied to the cushion and to the reference compares their modal
    energies without needing modes of the infinite reference track.

    Parameters
    ----------
    freqs : array_like
        Frequencies (Hz) of ``alpha``.
    alpha : array_like
        Complex receptance (m/N).
    f_peak : float
        Resonance (Hz).
    band : float
        Half-width factor of the fit band (> 1).

    Returns
    -------
    dict
        ``{"f_hz", "kinetic", "potential", "dissipation", "zeta", "rms"}``
        (``rms``: relative fit residual).

    Raises
    ------
    ParameterError
        Fewer than 8 samples in the band, or no resonance there (the fitted
        ``omega_r^2``, modal constant or damping not positive, or the fitted
        natural frequency not within a factor 2 of ``f_peak``).
    """
    from .._validation import ParameterError

    freqs = np.asarray(freqs, dtype=float)
    alpha = np.asarray(alpha, dtype=complex)
    sel = (freqs >= f_peak / band) & (freqs <= f_peak * band)
    if sel.sum() < 8:
        raise ParameterError("freqs", int(sel.sum()), f"need >= 8 samples within {f_peak / band:.1f}"
                             f"-{f_peak * band:.1f} Hz")
    w = 2 * np.pi * freqs[sel]
    a = alpha[sel]
    s = 1j * w
    scale = 2 * np.pi * f_peak
    t = s / scale
    # real unknowns: d0', d1' of the denominator, n0', n1', n2' of the numerator
    A = np.column_stack([a, a * t, -np.ones_like(a), -t, -t**2]) / np.abs(a)[:, None]
    rhs = -(a * t**2) / np.abs(a)
    x, *_ = np.linalg.lstsq(np.vstack([A.real, A.imag]), np.concatenate([rhs.real, rhs.imag]),
                            rcond=None)
    d0, d1 = x[0] * scale**2, x[1] * scale
    n0, n1, n2 = x[2] * scale**2, x[3] * scale, x[4]
    fit = (n0 + n1 * s + n2 * s**2) / (d0 + d1 * s + s**2)
    R = n0 - n2 * d0
    f_r = np.sqrt(max(d0, 0.0)) / (2 * np.pi)
    if not (d0 > 0.0 and R > 0.0 and d1 >= 0.0 and 0.5 * f_peak <= f_r <= 2.0 * f_peak):
        # no damped resonance with a positive modal mass near f_peak: not an estimate.  A
        # receptance peak lies at f_r sqrt(1 - 2 zeta^2), so f_r is within a factor 2 of it for
        # zeta <= 0.61; a free mass fits exactly with d0 = d1 = 0, whose round-off sign is the
        # machine's (numpy 2.4 gives d0 > 0, f_r = 2e-5 Hz)
        raise ParameterError("alpha", f"fit omega_r^2 = {d0:.3g}, modal constant {R:.3g}, damping {d1:.3g}",
                             f"a resonance near {f_peak:g} Hz (positive omega_r^2, modal constant and damping, "
                             "natural frequency within a factor 2)")
    M = 1.0 / R
    return {"f_hz": float(np.sqrt(d0) / (2 * np.pi)), "kinetic": float(0.5 * d0 * M),
            "potential": float(0.5 * d0 * M), "dissipation": float(0.5 * d0 * d1 * M),
            "zeta": float(d1 / (2 * np.sqrt(d0))),
            "rms": float(np.sqrt(np.mean(np.abs(fit / a - 1) ** 2)))}
