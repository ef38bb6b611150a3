"""Natural vibrations of the bogie: two flexible wheelsets, rigid frame, track blocks.

Couples two :class:`bogietrack.wheelset.WheelsetModel` bending components with

* the rigid bogie frame (5B) – here with the five coordinates that enter the
  bending problem, vertical ``z``, longitudinal ``x``, roll, pitch ``alpha_B``
  and yaw (the paper's ``z_L, z_R, alpha_B, x_L, x_R`` of (3.4)_1, (3.4)_9 and
  (3.5) are linear combinations of them),
* the primary suspension per axle box (vertical ``k_V1``, longitudinal ``k_H1``
  of (3.4)_1, _9) and the secondary suspension per side to a car body of
  infinite inertia (Sec. 2),
* a generic vertical track block ``K_T - omega^2 M_T`` (e.g. the mean matrices
  of (3.5)) attached to the four wheel nodes through Hertz springs
  ``k_C`` ((3.4)_5),

all as :class:`bogietrack.numerics.DiscreteAttachment` blocks of one
:class:`bogietrack.numerics.Assembly`, solved with the exact W-W root search.
Also the lateral rigid-body eigenproblem (3.6)_2 (``scipy.linalg.eigh``) and a
Campbell diagram of the coupled bending problem.

Geometry: wheelset 1 (leading) at ``x = +b``, wheelset 2 at ``x = -b``;
``zeta_1 = +1, zeta_2 = -1``.  Axial coordinates ``eta`` are measured from the
axle centre (``eta = y - L/2``; left = ``box0``/``wheel0`` at ``eta < 0``).
All springs act at the height of the frame centre of gravity (no height
offsets), so a frame point ``(x_p, eta_p)`` moves by
``u = z + eta_p roll - x_p pitch`` vertically and ``w = x - eta_p yaw``
longitudinally.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from ..numerics import Assembly, DiscreteAttachment
from .._validation import ParameterError, check_number

__all__ = ["TrackBlock", "frame_attachment", "suspension_matrix", "track_attachment", "bogie_bending_assembly",
           "lateral_bogie_modes", "FRAME_DOFS", "LATERAL_BOGIE_NAMES", "lateral_bogie_matrices"]

#: The five frame coordinates of the bending problem: vertical ``z``, longitudinal ``x``,
#: roll, pitch and yaw (module docstring); the last rows of :func:`frame_attachment`
#: and :func:`suspension_matrix`.
FRAME_DOFS = ("z", "x", "roll", "pitch", "yaw")


@dataclass
class TrackBlock:
    """A vertical track model given as matrices (e.g. the mean (3.5) of track.py).

    Parameters
    ----------
    K, M : ndarray (n, n)
        Stiffness and mass of the track DOFs (symmetric, ``K >= 0``, ``M >= 0``).
    contact : sequence of 4 int
        Track DOF indices of the rail contact points under wheel
        ``(ws1 left, ws1 right, ws2 left, ws2 right)`` (bodies 3lL, 3lR).
    names : sequence of str, optional
        DOF names (default ``t0, t1, ...``).
    """

    K: np.ndarray
    M: np.ndarray
    contact: tuple
    names: tuple = ()

    def __post_init__(self):
        self.K = np.asarray(self.K, dtype=float)
        self.M = np.asarray(self.M, dtype=float)
        n = self.K.shape[0]
        if self.K.shape != (n, n) or self.M.shape != (n, n):
            raise ParameterError("TrackBlock.K/M", (self.K.shape, self.M.shape), "square, same size")
        self.contact = tuple(int(c) for c in self.contact)
        if len(self.contact) != 4 or not all(0 <= c < n for c in self.contact):
            raise ParameterError("TrackBlock.contact", self.contact, f"4 indices in 0..{n - 1}")
        self.names = tuple(self.names) if self.names else tuple(f"t{i}" for i in range(n))


def _spring(K, k, pairs):
    """Add 0.5 k (sum c_i q_i)^2 for a list of (index, coefficient)."""
    e = np.zeros(K.shape[0])
    for i, c in pairs:
        e[i] += c
    K += k * np.outer(e, e)


def suspension_matrix(model, bogie, primary, secondary, names=("ws1", "ws2")):
    """Primary + secondary suspension matrix of (3.2)_1, _9 for given coefficients.

    The same geometry serves the springs (``k_V1, k_H1``, secondary ``k``) and
    the viscous dampers (``d_V1, d_H1``, secondary ``d``) of the paper.

    Parameters
    ----------
    model : WheelsetModel
        Supplies the axle-box positions.
    bogie : bogietrack.params.Bogie
        Supplies ``frame.half_wheelbase`` and ``frame.secondary_half_span``.
    primary : (float, float)
        Vertical and longitudinal coefficient per axle box (N/m or N s/m).
    secondary : (float, float)
        Vertical and longitudinal coefficient per side.
    names : (str, str)
        Component names of the two wheelsets.

    Returns
    -------
    dofs : tuple of str
        ``ws/u@box0, ws/w@box0, ws/u@box1, ws/w@box1`` of both wheelsets; the
        matrix rows are these DOFs followed by :data:`FRAME_DOFS`.
    K : ndarray (13, 13)
        Symmetric positive semi-definite coefficient matrix.
    """
    fr = bogie.frame
    b = check_number("frame.half_wheelbase", fr.half_wheelbase, low=0.0, low_open=True)
    s = check_number("frame.secondary_half_span", fr.secondary_half_span, low=0.0, low_open=True)
    dofs = [f"{n}/{k}@{box}" for n in names for box in ("box0", "box1") for k in ("u", "w")]
    nc = len(dofs)
    n = nc + len(FRAME_DOFS)
    iz, ix, ir, ip, iy = (nc + i for i in range(5))
    K = np.zeros((n, n))
    yc = 0.5 * model.length
    pz, px = primary
    sz, sx = secondary
    for l, zeta in enumerate((1.0, -1.0)):
        for j, box in enumerate(("box0", "box1")):
            eta = model.nodes[model.node_index(box)] - yc
            iu, iw = 4 * l + 2 * j, 4 * l + 2 * j + 1
            xp = zeta * b
            _spring(K, pz, [(iu, 1.0), (iz, -1.0), (ir, -eta), (ip, xp)])   # (3.4)_1
            _spring(K, px, [(iw, 1.0), (ix, -1.0), (iy, eta)])
    for eta in (-s, s):
        _spring(K, sz, [(iz, 1.0), (ir, eta)])
        _spring(K, sx, [(ix, 1.0), (iy, -eta)])
    return tuple(dofs), K


def frame_attachment(model, bogie, names=("ws1", "ws2"), name="frame"):
    """Frame (5 coordinates), primary and secondary suspension as one attachment.

    Parameters
    ----------
    model : WheelsetModel
        The wheelset model (both wheelsets identical); its ``box0/box1`` nodes
        carry the primary springs.
    bogie : bogietrack.params.Bogie
        Uses ``primary.kz, primary.kx`` (per axle box), ``secondary.kz,
        secondary.kx`` (per side), ``frame.mass, Ix, Iy, Iz, half_wheelbase,
        secondary_half_span``.
    names : (str, str)
        Component names of the two wheelsets in the assembly.

    Returns
    -------
    DiscreteAttachment
        Connected DOFs ``ws/u@box0, ws/w@box0, ws/u@box1, ws/w@box1`` of both
        wheelsets, extra DOFs :data:`FRAME_DOFS`.
    """
    fr, pri, sec = bogie.frame, bogie.primary, bogie.secondary
    dofs, K = suspension_matrix(model, bogie, (pri.kz, pri.kx), (sec.kz, sec.kx), names)
    n = K.shape[0]
    iz, ix, ir, ip, iy = (len(dofs) + i for i in range(5))
    M = np.zeros((n, n))
    M[iz, iz] = M[ix, ix] = fr.mass
    M[ir, ir], M[ip, ip], M[iy, iy] = fr.Ix, fr.Iy, fr.Iz
    return DiscreteAttachment(name, tuple(dofs), K, M, extra=FRAME_DOFS)


def track_attachment(track, hertz, names=("ws1", "ws2"), name="track"):
    """Track block coupled to the four wheel nodes by Hertz springs, (3.4)_5.

    Parameters
    ----------
    track : TrackBlock
    hertz : float or sequence of 4 float
        Mean vertical Hertz stiffness ``k_C`` per wheel (N/m).
    names : (str, str)
        Component names of the two wheelsets.
    name : str
        Attachment name (extra DOFs ``"<name>/<track dof name>"``).

    Returns
    -------
    DiscreteAttachment
    """
    kh = np.broadcast_to(np.asarray(hertz, dtype=float), (4,))
    for k in kh:
        check_number("hertz", k, low=0.0, low_open=True)
    dofs = [f"{n}/u@{w}" for n in names for w in ("wheel0", "wheel1")]
    nt = track.K.shape[0]
    n = 4 + nt
    K = np.zeros((n, n))
    M = np.zeros((n, n))
    K[4:, 4:] = track.K
    M[4:, 4:] = track.M
    for i, (c, k) in enumerate(zip(track.contact, kh)):
        _spring(K, k, [(i, 1.0), (4 + c, -1.0)])
    return DiscreteAttachment(name, tuple(dofs), K, M, extra=track.names)


def bogie_bending_assembly(model, bogie, *, Omega=0.0, track=None, hertz=None,
                           components=None):
    """Assembly of the coupled bending problem: 2 wheelsets + frame (+ track).

    Parameters
    ----------
    model : WheelsetModel
    bogie : bogietrack.params.Bogie
    Omega : float
        Wheelset spin (rad/s), both wheelsets.
    track : TrackBlock, optional
    hertz : float or sequence, optional
        Hertz stiffness (required with ``track``).
    components : (comp1, comp2), optional
        Replace the exact components (e.g. by FE components of
        :mod:`bogietrack.verification` with the same DOF keys, for verification).

    Returns
    -------
    Assembly
    """
    comps = components if components is not None else (model.bending(Omega), model.bending(Omega))
    att = [frame_attachment(model, bogie)]
    if track is not None:
        if hertz is None:
            raise ParameterError("hertz", None, "required with a track block")
        att.append(track_attachment(track, hertz))
    return Assembly({"ws1": comps[0], "ws2": comps[1]}, att)


def lateral_bogie_modes(model, bogie, *, include_boxes=True):
    """Lateral rigid-body natural vibrations of the bogie, (3.6)_2, by ``scipy.linalg.eigh``.

    DOFs ``y_5B`` (frame lateral), ``psi_5B`` (frame yaw), and per wheelset l:
    ``y_6lL, y_6lR`` (wheels on their axial membrane stiffness
    ``Ring.axial_stiffness``; omitted and lumped into the axle if it is inf) and ``y_7lW`` (axle + brake disks, whose membranes
    are axially rigid, Sec. 2; + axle boxes if ``include_boxes``).  Springs:
    primary lateral ``ky`` per box between axle and frame at ``x = zeta_l b``,
    primary longitudinal ``kx`` per box resisting the frame yaw (the wheelset
    longitudinal motion belongs to the bending problem and is held here),
    secondary lateral and longitudinal per side to the car body.  The paper's
    ``x_L, x_R`` are ``x -/+ s psi`` of the frame.  The track lateral model (3.6)_1 is
    decoupled in natural vibrations.

    Parameters
    ----------
    model : WheelsetModel
        Supplies the axle mass, the rings and the box positions.
    bogie : bogietrack.params.Bogie
    include_boxes : bool
        Add the axle-box masses to the axle body 7lW.

    Returns
    -------
    freq_hz : ndarray
    modes : ndarray (n, n)
        Mass-normalised eigenvectors (columns).
    names : list of str
    M, K : ndarray
        ``M_W``, ``K_W``.
    """
    fr, pri, sec = bogie.frame, bogie.primary, bogie.secondary
    b, s = fr.half_wheelbase, fr.secondary_half_span
    wheels = [r for r in model.wheelset.rings if r.kind == "wheel"]
    disks = [r for r in model.wheelset.rings if r.kind == "disk"]
    if len(wheels) != 2:
        raise ParameterError("wheelset.rings", len(wheels), "exactly two wheels for the lateral model")
    m7 = model.axle_mass + sum(d.mass for d in disks) + (2 * model.wheelset.axle_box.mass
                                                         if include_boxes else 0.0)
    flex = [math.isfinite(check_number("wheel.axial_stiffness", w.axial_stiffness, low=0.0,
                                       low_open=True, allow_inf=True)) for w in wheels]
    names = ["y_5B", "psi_5B"]
    idx = {}
    for l in (1, 2):
        for side, fl in zip("LR", flex):
            if fl:
                idx[(l, side)] = len(names)
                names.append(f"y_6{l}{side}")
        idx[(l, "W")] = len(names)
        names.append(f"y_7{l}W")
    n = len(names)
    K = np.zeros((n, n))
    M = np.zeros((n, n))
    M[0, 0], M[1, 1] = fr.mass, fr.Iz
    yc = 0.5 * model.length
    for l, zeta in ((1, 1.0), (2, -1.0)):
        iW = idx[(l, "W")]
        M[iW, iW] += m7
        for side, wh, fl in zip("LR", wheels, flex):
            if fl:                     # wheel on its axial membrane stiffness
                i = idx[(l, side)]
                M[i, i] = wh.mass
                _spring(K, wh.axial_stiffness, [(i, 1.0), (iW, -1.0)])
            else:                      # rigid fit: wheel moves with the axle
                M[iW, iW] += wh.mass
        for box in ("box0", "box1"):
            eta = model.nodes[model.node_index(box)] - yc
            _spring(K, pri.ky, [(iW, 1.0), (0, -1.0), (1, -zeta * b)])
            _spring(K, pri.kx, [(1, eta)])
    for eta in (-s, s):
        _spring(K, sec.ky, [(0, 1.0)])
        _spring(K, sec.kx, [(1, eta)])
    lam, V = scipy.linalg.eigh(K, M)
    return np.sqrt(np.clip(lam, 0.0, None)) / (2 * math.pi), V, names, M, K


#: Lateral coordinates of the bogie in the time simulation, (3.3)/(3.6)_2 (no frame yaw).
LATERAL_BOGIE_NAMES = ("y_5B", "y_61L", "y_61R", "y_71W", "y_62L", "y_62R", "y_72W")


def lateral_bogie_matrices(model, bogie, *, include_boxes=True):
    """``M_W, D_W, K_W`` of the bogie's lateral coordinates, (3.3) and (3.6)_2.

    Coordinates :data:`LATERAL_BOGIE_NAMES`: frame ``y_5B``; per wheelset l the
    wheels ``y_6lL, y_6lR`` on their axial membrane stiffness
    (``Ring.axial_stiffness``) and the axle with the brake disks (axially rigid
    membranes, Sec. 2) and the axle boxes, ``y_7lW``.  Primary lateral spring and
    damper ``ky, dy`` per axle box between axle and frame; secondary ``ky, dy`` per
    side between frame and the car body of infinite inertia (Sec. 2).

    Parameters
    ----------
    model : bogietrack.wheelset.WheelsetModel
    bogie : bogietrack.params.Bogie
    include_boxes : bool
        Add the axle-box masses to ``y_7lW``.

    Returns
    -------
    M, D, K : ndarray (7, 7)
        Symmetric; ``M`` positive definite, ``K`` positive definite (the
        secondary springs hold the frame).

    Raises
    ------
    ParameterError
        If a wheel is axially rigid (the paper's wheels are on membranes) or
        the wheelset has not exactly two wheels.
    """
    pri, sec = bogie.primary, bogie.secondary
    wheels = [r for r in model.wheelset.rings if r.kind == "wheel"]
    disks = [r for r in model.wheelset.rings if r.kind == "disk"]
    if len(wheels) != 2:
        raise ParameterError("wheelset.rings", len(wheels), "exactly two wheels")
    for w in wheels:
        check_number("wheel.axial_stiffness", w.axial_stiffness, low=0.0, low_open=True)
    m7 = model.axle_mass + sum(d.mass for d in disks) + (2 * model.wheelset.axle_box.mass
                                                         if include_boxes else 0.0)
    n = len(LATERAL_BOGIE_NAMES)
    M, D, K = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
    M[0, 0] = bogie.frame.mass
    for l in (0, 1):
        iL, iR, iW = 1 + 3 * l, 2 + 3 * l, 3 + 3 * l
        M[iW, iW] = m7
        for i, wh in ((iL, wheels[0]), (iR, wheels[1])):
            M[i, i] = wh.mass
            _spring(K, wh.axial_stiffness, [(i, 1.0), (iW, -1.0)])
        for _ in ("box0", "box1"):
            _spring(K, pri.ky, [(iW, 1.0), (0, -1.0)])
            _spring(D, pri.dy, [(iW, 1.0), (0, -1.0)])
    for _ in ("left", "right"):
        _spring(K, sec.ky, [(0, 1.0)])
        _spring(D, sec.dy, [(0, 1.0)])
    return M, D, K
