"""Recognition of the mode characters of Sec. 4.1 from the eigenvectors of the bogie-track system.

:func:`characterise` reduces a bending eigenvector of
:class:`bogietrack.bogie.BogieModel` to kinetic-energy shares (frame, wheelsets,
track), the vertical/horizontal plane share, the rigid-body content of each
wheelset against its bending, the relation of the wheelsets to each other and to
the frame, and the axle symmetry; :func:`describe` turns them into a code and a
short sentence in the words of Sec. 4.1; :func:`match_paper_modes` maps the
paper's modes 1-12 to the computed modes by their characters.
"""

from __future__ import annotations

import numpy as np

__all__ = ["PAPER_HARD_120_8", "PAPER_CHARACTERS", "characterise", "describe", "match_paper_modes", "phase_align"]

_FRAME = ("z", "x", "roll", "pitch", "yaw")

#: Bending natural frequencies f1-f12 (Hz) of the paper, hard track, Omega = 120.8 rad/s (Sec. 4.1).
PAPER_HARD_120_8 = (4.441, 6.624, 6.950, 8.396, 9.403, 15.370, 21.116, 24.339, 26.911,
                    63.435, 64.249, 71.777)

#: Mode characters of Sec. 4.1 (code, words of the paper) for modes 1-12.
PAPER_CHARACTERS = (
    ("yaw_with_frame", "both wheelsets yaw in phase with the bogie frame (horizontal plane)"),
    ("frame_bounce", "bogie frame bounces, wheelsets at rest"),
    ("longitudinal_with_frame", "both wheelsets move longitudinally in phase with the frame"),
    ("frame_roll", "bogie frame rolls about the longitudinal axis, wheelsets at rest"),
    ("frame_pitch", "bogie frame pitches, wheelsets at rest"),
    ("longitudinal_anti_phase", "wheelsets move longitudinally in anti-phase, frame at rest"),
    ("yaw_anti_phase", "wheelsets yaw in anti-phase, frame at rest"),
    ("longitudinal_against_frame", "both wheelsets move longitudinally in anti-phase with the frame"),
    ("yaw_against_frame", "both wheelsets yaw in anti-phase with the frame"),
    ("bending", "first flexural mode of the wheelset axles, frame at rest"),
    ("bending", "first flexural mode of the wheelset axles, frame at rest"),
    ("bending", "first flexural mode of the wheelset axles, frame at rest"),
)

def phase_align(x):
    """Rotate a complex vector so that its real part carries the most energy.

    Parameters
    ----------
    x : numpy.ndarray
        Real or complex mode vector.

    Returns
    -------
    numpy.ndarray
        Real vector: ``Re(x exp(-j arg(sum x^2) / 2))`` (``x`` itself if real).
    """
    if not np.iscomplexobj(x):
        return x
    z = np.sum(x * x)
    return np.real(x * np.exp(-0.5j * np.angle(z)))


def characterise(model, asm, mode):
    """Features of a bending mode from which its Sec. 4.1 character is recognised.

    Parameters
    ----------
    model : BogieModel
    asm : Assembly
        The bending assembly the mode belongs to.
    mode : Mode

    Returns
    -------
    dict
        Kinetic-energy shares ``e_frame, e_ws, e_track`` (lumped masses),
        ``vertical`` (share of the wheelset energy in the vertical plane),
        ``elastic`` (share of the wheelset energy not explained by rigid-body
        motion of the axles), per-wheelset rigid components ``bounce, roll,
        long, yaw`` (in m, rad), the frame coordinates, the dominant frame
        coordinate and the dominant wheelset motion.
    """
    x = np.asarray(mode.vector)
    ws = model.wheelset
    n = len(ws.nodes)
    eta = ws.nodes - 0.5 * ws.length
    me = np.array([m.rhoA * m.L for m in ws.members])
    mu = np.diag(ws.bending_M_discrete)[0:4 * n:4] + 0.5 * np.r_[me, 0.0] + 0.5 * np.r_[0.0, me]
    feat = {}
    e_ws = e_vert = e_el = 0.0
    rig = {}
    A = np.stack([np.ones(n), eta], 1) * np.sqrt(mu)[:, None]
    for l, name in ((1, "ws1"), (2, "ws2")):
        xs = x[asm.component_slice(name)]
        for plane, off in (("u", 0), ("w", 2)):
            v = xs[off:4 * n:4]
            c, *_ = np.linalg.lstsq(A.astype(v.dtype), v * np.sqrt(mu), rcond=None)
            tot = float(np.sum(mu * np.abs(v) ** 2))
            res = float(np.sum(mu * np.abs(v - c[0] - c[1] * eta) ** 2))
            e_ws += tot
            e_el += res
            if plane == "u":
                e_vert += tot
                rig[f"bounce{l}"], rig[f"roll{l}"] = c[0], c[1]
            else:
                rig[f"long{l}"], rig[f"yaw{l}"] = c[0], -c[1]
    fr = {k: x[asm.dof_index(f"frame/{k}")] for k in _FRAME}
    f = model.bogie.frame
    inert = {"z": f.mass, "x": f.mass, "roll": f.Ix, "pitch": f.Iy, "yaw": f.Iz}
    e_fr_parts = {k: inert[k] * abs(fr[k]) ** 2 for k in _FRAME}
    e_fr = sum(e_fr_parts.values())
    e_tr = 0.0
    if model.track_block is not None:
        it = [asm.dof_index(f"track/{nm}") for nm in model.track_block.names]
        xt = x[it]
        e_tr = float(np.real(np.conj(xt) @ model.track_block.M @ xt))
    tot = e_ws + e_fr + e_tr
    # relations (complex-safe): wheelset 1 vs 2, wheelsets vs frame
    feat["ws_in_phase"] = bool(np.real(sum(rig[f"{k}1"] * np.conj(rig[f"{k}2"]) * wgt for k, wgt in
                                           (("bounce", 1.0), ("roll", 1.0), ("long", 1.0),
                                            ("yaw", 1.0)))) >= 0)
    feat["long_with_frame"] = bool(np.real((rig["long1"] + rig["long2"]) * np.conj(fr["x"])) > 0)
    feat["yaw_with_frame"] = bool(np.real((rig["yaw1"] + rig["yaw2"]) * np.conj(fr["yaw"])) > 0)
    ph = np.exp(-1j * np.angle(sum(v for v in rig.values()) + 1e-300)) if np.iscomplexobj(x) else 1.0
    feat.update({k: float(np.real(v * ph)) for k, v in rig.items()})
    feat.update({f"frame_{k}": float(np.real(v * ph)) for k, v in fr.items()})
    feat["e_frame"], feat["e_ws"], feat["e_track"] = e_fr / tot, e_ws / tot, e_tr / tot
    feat["vertical"] = e_vert / e_ws if e_ws > 0 else 0.0
    feat["elastic"] = e_el / e_ws if e_ws > 0 else 0.0
    feat["frame_dominant"] = max(e_fr_parts, key=e_fr_parts.get) if e_fr > 0 else ""
    # dominant rigid wheelset motion (energy-like weights)
    Iyaw = float(np.sum(mu * eta ** 2))
    mws = float(np.sum(mu))
    a2 = {k: abs(v) ** 2 for k, v in rig.items()}
    wsm = {"bounce": mws * (a2["bounce1"] + a2["bounce2"]),
           "roll": Iyaw * (a2["roll1"] + a2["roll2"]),
           "longitudinal": mws * (a2["long1"] + a2["long2"]),
           "yaw": Iyaw * (a2["yaw1"] + a2["yaw2"])}
    feat["ws_dominant"] = max(wsm, key=wsm.get)
    # symmetry of the axle deflection about the track centre line (u(eta) vs u(-eta))
    xs = x[asm.component_slice("ws1")]
    u, w = xs[0:4 * n:4], xs[2:4 * n:4]
    va = np.r_[u, w]
    vb = np.r_[u[::-1], w[::-1]]
    feat["axle_symmetric"] = bool(np.linalg.norm(va - vb) <= np.linalg.norm(va + vb))
    feat["has_track"] = model.track_block is not None
    feat["whirl"] = mode.whirl or ""
    return feat


def describe(feat):
    """Short description and code of a bending mode from :func:`characterise` features.

    Rules (thresholds on shares of the lumped kinetic energy): the wheelsets
    are *at rest* if they carry < 5 % of the energy, the frame is *at rest* if
    it carries < 2 %; a mode is *flexural* if > 25 % of the wheelset energy is
    not rigid-body motion of the axles; *in phase with the frame* compares the
    sign of the wheelset's longitudinal displacement (yaw angle) with the
    frame's.

    Parameters
    ----------
    feat : dict
        Output of :func:`characterise`.

    Returns
    -------
    code : str
        One of the codes of :data:`PAPER_CHARACTERS`, ``"track"``,
        ``"wheelset_bounce"``, ``"wheelset_roll"``, ``"frame_longitudinal"``,
        ``"frame_yaw"`` or ``"other"``.
    text : str
    """
    e_fr, e_ws, e_tr = feat["e_frame"], feat["e_ws"], feat["e_track"]
    ph = "in phase" if feat["ws_in_phase"] else "in anti-phase"
    plane = ("vertical plane" if feat["vertical"] > 0.8 else "horizontal plane"
             if feat["vertical"] < 0.2 else "vertical and horizontal planes coupled")
    wh = f", {feat['whirl']} whirl" if feat.get("whirl") else ""
    if e_tr > 0.5:
        return "track", f"track mode (track carries {100 * e_tr:.0f} % of the kinetic energy)"
    if feat["elastic"] > 0.25 and e_ws > 0.3:
        sym = "symmetric" if feat["axle_symmetric"] else "antisymmetric"
        fs = ", frame at rest" if e_fr < 0.02 else ""
        return "bending", (f"{sym} bending of the wheelset axles in the {plane}, wheelsets {ph}"
                           f"{fs}{wh}")
    if e_ws < 0.05 and e_fr > 0.5:
        d = feat["frame_dominant"]
        code = {"z": "frame_bounce", "roll": "frame_roll", "pitch": "frame_pitch",
                "x": "frame_longitudinal", "yaw": "frame_yaw"}[d]
        words = {"z": "bounces", "roll": "rolls", "pitch": "pitches", "x": "moves longitudinally",
                 "yaw": "yaws"}[d]
        return code, f"bogie frame {words}, wheelsets at rest"
    d = feat["ws_dominant"]
    if d in ("longitudinal", "yaw"):
        key = "long" if d == "longitudinal" else "yaw"
        verb = "move longitudinally" if d == "longitudinal" else "yaw"
        if ph == "in anti-phase":
            if e_fr < 0.02:
                return ("longitudinal_anti_phase" if key == "long" else "yaw_anti_phase",
                        f"wheelsets {verb} in anti-phase, frame at rest")
        else:
            same = feat["long_with_frame" if key == "long" else "yaw_with_frame"]
            if e_fr >= 0.02:
                if same:
                    return ("longitudinal_with_frame" if key == "long" else "yaw_with_frame",
                            f"both wheelsets {verb} in phase with the frame")
                return ("longitudinal_against_frame" if key == "long" else "yaw_against_frame",
                        f"both wheelsets {verb} in anti-phase with the frame")
    if d in ("bounce", "roll"):
        bend = (f"with axle bending ({100 * feat['elastic']:.0f} % of the wheelset energy)"
                if feat["elastic"] >= 0.05 else "with the axles nearly rigid")
        where = "on the track" if feat.get("has_track", True) else "on the suspension"
        return f"wheelset_{d}", (f"wheelsets {'bounce' if d == 'bounce' else 'roll'} {ph} {where} "
                                 f"{bend}, frame {'at rest' if e_fr < 0.02 else 'moving'}{wh}")
    return "other", f"mixed mode ({d} of the wheelsets {ph}, frame share {100 * e_fr:.0f} %)"


def match_paper_modes(modes, n=12):
    """Map the paper's modes 1-12 (Sec. 4.1) to computed modes by their characters.

    Modes 1-9 are matched by their code (each code once, lowest frequency
    first); modes 10-12 are the three lowest modes above mode 9 whose code is
    ``"bending"`` or a wheelset bounce/roll on the track (the wheelsets'
    first flexural modes of Sec. 4.1).

    Parameters
    ----------
    modes : list of NaturalMode
        Bending modes of :meth:`BogieModel.bending`.
    n : int
        Number of paper modes to match (<= 12).

    Returns
    -------
    list of (int, NaturalMode or None)
        ``(paper mode number, matched mode)``.
    """
    out, used = [], set()
    for k, (code, _) in enumerate(PAPER_CHARACTERS[:min(n, 9)]):
        hit = next((i for i, m in enumerate(modes) if m.code == code and i not in used), None)
        if hit is not None:
            used.add(hit)
        out.append((k + 1, None if hit is None else modes[hit]))
    if n > 9:
        f9 = max([m.f_hz for _, m in out if m is not None] or [0.0])
        flex = [i for i, m in enumerate(modes) if i not in used and m.f_hz > f9
                and m.code in ("bending", "wheelset_bounce", "wheelset_roll")]
        for k in range(9, n):
            j = k - 9
            out.append((k + 1, modes[flex[j]] if j < len(flex) else None))
    return out
