"""Modal equations of motion (3.10)-(3.13), linear part, and the modal FRF (3.14)-(3.17).

Following Sec. 3.2 of the paper, the axle displacements are expanded in the
eigenfunctions of the *non-rotating* (Omega = 0) system (3.10): the bending modes
of the two wheelsets coupled with the frame and the mean vertical track ((3.4),
(3.5), :class:`bogietrack.bogie.BogieModel`) and the torsion modes of each
wheelset ((3.4)_3, _8, _11).  With ``gamma_m^2 = 1`` (APPENDIX) the Lagrange
equations (3.13) without the parametric, unbalance and nonlinear terms read

    r'' + (C_0 + C_g(Omega)) r' + K_0 r = H(t),     H_m = E_m P   (3.12),

with ``K_0 = diag(omega_m^2)`` and

* ``C_0``: the projection of every damping term of (3.2) and (3.3) that the
  natural-vibration analysis drops: the Voigt damping ``e EI v''''`` and
  ``tau GJ theta''`` of (3.1), the primary and secondary dampers ``d_V1, d_H1``
  (3.2)_1, _9, the bearing damping ``D_1, D_{n+4}`` (3.2)_3, _11, the mean track
  damping of (2.2) and the linearised longitudinal creep of (3.2)_5, _8,
  ``F_11 (w' + r_0 theta')`` at every wheel with ``F_11 = G a b C_11 / v_0``
  (Kalker's linear theory at the static wheel load; it couples the
  longitudinal bending with the torsion);
* ``C_g(Omega)``: the projection of the gyroscopic couples ``I_0 Omega`` of the
  rings and axle boxes ((3.2)_2, _7, _10), skew-symmetric.

The rigid rotation of each wheelset (natural frequency 0) is part of the
torsion basis: the creep forces act on it (docs/model.md).

The FRF of (3.14)-(3.16) is solved in complex form, ``[K_0 - omega^2 I + j omega
(C_0 + C_g)] R = H``, which is the 2N-dimensional real system (3.16) written with
``r = Re(R e^{j omega t})`` (a test builds (3.16) literally and compares).
"""

from __future__ import annotations

import copy
import math

import numpy as np
import scipy.linalg

from ..bogie import BogieModel
from ..bogie import suspension_matrix
from ..contact import static_hertz
from .._threads import limited
from .._validation import ParameterError, check_number
from ..contact import kalker_coefficients
from ..numerics import Mode
from ..numerics import gyroscopic_matrix, ModeData
from ..params import Bogie, Track
from .._validation import check_freqs
from ..defaults import V0, WHEEL_RINGS
from ..track import DOF_NAMES, TrackModel

__all__ = ["ModalModel", "creep_damping_coefficient", "discrete_damping", "RAIL_UNDER"]

#: Wheel rings of the four wheels, in the order of :data:`bogietrack.defaults.WHEELS`.
WHEELS = tuple(WHEEL_RINGS.values())
#: Rail contact coordinate of the track under each wheel ring (``{ring: "track/z3s_c"}``,
#: track z downwards like the wheel u of (3.4)_5).
RAIL_UNDER = {"ws1/wheel0": "track/z3L_1", "ws1/wheel1": "track/z3R_1",
              "ws2/wheel0": "track/z3L_2", "ws2/wheel1": "track/z3R_2"}


def creep_damping_coefficient(bogie, track, v0):
    """Linearised longitudinal creep coefficient ``F_11 = G a b C_11 / v_0`` (N s/m).

    Kalker's linear theory at the static wheel load (contact ellipse from
    :func:`bogietrack.contact.hertz`); the longitudinal creep force of one
    wheel is ``-F_11 (w' + r_0 theta')`` ((3.2)_5, _8 with constant ``Q``).

    Parameters
    ----------
    bogie, track : Bogie, Track
    v0 : float
        Train speed (m/s).

    Returns
    -------
    float
    """
    v0 = check_number("v0", v0, low=0.0, low_open=True, high=120.0)
    rail = track.rail
    h = static_hertz(bogie, track)
    c11 = kalker_coefficients(float(h.a / h.b), rail.nu)[0]
    return float(rail.G * h.a * h.b * c11 / v0)


def discrete_damping(assembly, model, bogie, track_model):
    """Physical damping of the suspensions and the mean track on an assembly's DOFs.

    Works for the exact assembly and for the finite-element one (same
    attachment names ``frame`` and ``track``): primary ``d_V1 = dz``,
    ``d_H1 = dx`` per axle box, secondary ``dz, dx`` per side, and the
    vertical block of the mean track damping ``(D_s + D_b)/2`` of (2.2).

    Parameters
    ----------
    assembly : bogietrack.numerics.Assembly
        Bending assembly of :meth:`bogietrack.bogie.BogieModel.bending_assembly`.
    model : WheelsetModel
        Supplies the axle-box positions.
    bogie : Bogie
    track_model : TrackModel or None

    Returns
    -------
    ndarray (ndof, ndof)
        Symmetric positive semi-definite.
    """
    C = np.zeros((assembly.ndof, assembly.ndof))
    names = [a.name for a in assembly.attachments]
    pri, sec = bogie.primary, bogie.secondary
    _, Cf = suspension_matrix(model, bogie, (pri.dz, pri.dx), (sec.dz, sec.dx))
    idx = assembly.attachment_indices[names.index("frame")]
    C[np.ix_(idx, idx)] += Cf
    if track_model is not None and "track" in names:
        _, D, _ = track_model.mean_matrices()
        iv = track_model.vertical_indices()
        att = assembly.attachments[names.index("track")]
        gl = [assembly.dof_index(f"track/{DOF_NAMES[i]}") for i in iv]
        if [f"{DOF_NAMES[i]}" for i in iv] != list(att.extra):
            raise ParameterError("track attachment", att.extra, "the vertical DOFs of track.py")
        C[np.ix_(gl, gl)] += D[np.ix_(iv, iv)]
    return C


class ModalModel:
    """Linear modal equations (3.13) of the bogie on the mean track.

    Parameters
    ----------
    bogie : Bogie
    track : Track
    v0 : float
        Train speed (m/s); sets ``Omega = v0 / r0`` and the creep damping.
    basis_f_max : float
        Modal basis: all bending and torsion modes below ``basis_f_max`` (Hz); the
        paper used 55 bending and 6 torsion modes below 1300 Hz.
    Omega : float, optional
        Wheelset spin for the gyroscopic matrix (rad/s), default ``v0 / r0``.
    creep : bool
        Include the linearised longitudinal creep damping.
    lateral : bool
        Append the lateral modes of (3.6) below ``f_max`` to the basis (3.11):
        the mean lateral track of both coupled cushions (14 DOF, (3.6)_1) and the
        bogie's ``y_5B, y_6lL, y_6lR, y_7lW`` (:func:`bogietrack.bogie.lateral_bogie_matrices`,
        (3.6)_2).  Linearly they are decoupled from the bending and the torsion;
        the contact couples them in the time simulation.  Default False (the
        vertical FRF does not need them); see :meth:`with_lateral`.

    Attributes
    ----------
    omega_m : ndarray
        Natural circular frequencies of the basis (rad/s), bending then torsion.
    kinds : list of str
        ``"bending"``, ``"torsion"``, ``"lateral track"`` or ``"lateral bogie"``
        per coordinate.
    M, K, C, G : ndarray (N, N)
        Modal mass (identity), stiffness ``diag(omega_m^2)``, damping ``C_0``
        and gyroscopic ``C_g(Omega)`` matrices.

    Examples
    --------
    >>> import bogietrack as bt
    >>> from bogietrack.analysis import ModalModel
    >>> mm = ModalModel(bt.presets.bogie("25ANa"), bt.presets.track("hard"), basis_f_max=300.0)
    >>> mm.n_bending, mm.n_torsion
    (29, 4)
    """

    @limited
    def __init__(self, bogie, track, *, v0=V0, basis_f_max=1300.0, Omega=None, creep=True,
                 lateral=False):
        if not isinstance(bogie, Bogie):
            raise ParameterError("bogie", type(bogie).__name__, "a bogietrack Bogie")
        if not isinstance(track, Track):
            raise ParameterError("track", type(track).__name__, "a bogietrack Track")
        self.bogie, self.track = bogie, track
        self.v0 = check_number("v0", v0, low=0.0, low_open=True, high=120.0)
        self.basis_f_max = check_number("basis_f_max", basis_f_max, low=0.0, low_open=True, high=5000.0)
        self.Omega = (self.v0 / bogie.wheel.radius if Omega is None
                      else check_number("Omega", Omega, low=-1e4, high=1e4))
        self.bm = BogieModel(bogie, track)
        self.track_model = TrackModel(track, half_wheelbase=bogie.frame.half_wheelbase, v0=self.v0)
        # bending basis at Omega = 0 (3.10)
        self.bending_modes = self.bm.bending(self.basis_f_max, Omega=0.0)
        if not self.bending_modes:
            raise ParameterError("basis_f_max", self.basis_f_max, "the modal basis holds no bending mode "
                                 "below it; give a higher limit (the lowest bending modes are the suspension's)")
        self.bending_assembly = self.bm.assembly
        Pb = np.array([m.mode.vector for m in self.bending_modes]).T
        if np.iscomplexobj(Pb):
            Pb = Pb.real
        self.Phi_b = Pb
        # torsion basis per wheelset: rigid rotation + elastic modes
        tmodes = self.bm.torsion(self.basis_f_max, bogie=False)
        self.torsion_assembly = asm_t = self.bm.torsion_assembly
        mdt = ModeData(asm_t)
        ones = np.ones(asm_t.ndof)
        jp, _ = mdt.products(ones, 0.0, ones, 0.0)
        rigid = Mode(0.0, ones / math.sqrt(jp.real), jp.real)
        self.torsion_modes = [rigid] + [m.mode for m in tmodes]
        self.torsion_descriptions = ["rigid rotation"] + [m.description for m in tmodes]
        self.Phi_t = np.array([m.vector for m in self.torsion_modes]).T.real
        self.n_bending = Pb.shape[1]
        self.n_torsion = 2 * self.Phi_t.shape[1]
        nt1 = self.Phi_t.shape[1]
        self.omega_m = np.concatenate([[m.mode.omega for m in self.bending_modes],
                                       2 * [m.omega for m in self.torsion_modes]])
        self.kinds = ["bending"] * self.n_bending + ["torsion"] * self.n_torsion
        self.N = N = self.n_bending + self.n_torsion
        self.n_torsion_per_wheelset = nt1
        self.M = np.eye(N)
        self.K = np.diag(self.omega_m ** 2)
        self.creep_coefficient = (creep_damping_coefficient(bogie, track, self.v0) if creep else 0.0)
        self.n_lateral_track = self.n_lateral_bogie = 0
        self.C = self._damping()
        self.G = self._gyroscopic()
        if lateral:
            self._add_lateral()

    # -- lateral subsystem (3.6), (3.11)
    @property
    def n_lateral(self):
        """Number of lateral coordinates (track + bogie) in the basis."""
        return self.n_lateral_track + self.n_lateral_bogie

    def with_lateral(self):
        """This model with the lateral modes of (3.6) appended (a copy; self if already there)."""
        if self.n_lateral:
            return self
        new = copy.copy(self)
        new._add_lateral()
        return new

    def _add_lateral(self):
        """Append the lateral track (3.6)_1 and bogie (3.6)_2 modes below ``f_max``.

        Each set is solved with ``scipy.linalg.eigh`` (mass-normalised, so the
        modal mass stays I and the stiffness diag(omega^2)); its physical damping
        (mean lateral track damping of (2.2), lateral primary and secondary
        dampers) is projected into ``C``.
        """
        from ..bogie import LATERAL_BOGIE_NAMES, lateral_bogie_matrices

        tm = self.track_model
        Mt, Dt, Kt = tm.mean_matrices()
        il = tm.lateral_indices()
        ix = np.ix_(il, il)
        Mb, Db, Kb = lateral_bogie_matrices(self.bm.wheelset, self.bogie)
        sets = []
        for M_, D_, K_ in ((Mt[ix], Dt[ix], Kt[ix]), (Mb, Db, Kb)):
            lam, V = scipy.linalg.eigh(K_, M_)
            om = np.sqrt(np.clip(lam, 0.0, None))
            keep = om < 2 * math.pi * self.basis_f_max
            sets.append((om[keep], V[:, keep], V[:, keep].T @ D_ @ V[:, keep]))
        (omt, Vt, Ct), (omb, Vb, Cb) = sets
        self.Phi_lt, self.Phi_lb = Vt, Vb
        self.lateral_track_names = tuple(DOF_NAMES[i] for i in il)
        self.lateral_bogie_names = LATERAL_BOGIE_NAMES
        self.n_lateral_track, self.n_lateral_bogie = nt, nb = Vt.shape[1], Vb.shape[1]
        N0 = self.N
        self.N = N = N0 + nt + nb
        self.omega_m = np.concatenate([self.omega_m, omt, omb])
        self.kinds = list(self.kinds) + ["lateral track"] * nt + ["lateral bogie"] * nb
        self.M = np.eye(N)
        self.K = np.diag(self.omega_m ** 2)
        C = np.zeros((N, N))
        C[:N0, :N0] = self.C
        C[N0:N0 + nt, N0:N0 + nt] = 0.5 * (Ct + Ct.T)
        C[N0 + nt:, N0 + nt:] = 0.5 * (Cb + Cb.T)
        self.C = C
        G = np.zeros((N, N))
        G[:N0, :N0] = self.G
        self.G = G
        self.lateral_offset = N0

    # -- projections (3.12)
    def shape(self, ref):
        """Modal components ``E_m`` of a physical DOF, (3.12) with ``gamma_m^2 = 1``.

        Parameters
        ----------
        ref : str
            ``"ws1/u@wheel0"`` (bending DOFs of the assembly), ``"track/z3L_1"``,
            ``"frame/z"``, or ``"ws1/theta@wheel0"`` (torsion of wheelset 1 or 2);
            with the lateral modes also ``"track/y3L_1"`` (lateral track) and
            ``"bogie/y_61L"`` (:data:`bogietrack.bogie.LATERAL_BOGIE_NAMES`).

        Returns
        -------
        ndarray (N,)
        """
        e = np.zeros(self.N)
        if not isinstance(ref, str) or "/" not in ref:
            raise ParameterError("ref", ref, "'component/kind@label'")
        comp, key = ref.split("/", 1)
        if self.n_lateral and comp == "track" and key in self.lateral_track_names:
            o = self.lateral_offset
            e[o:o + self.n_lateral_track] = self.Phi_lt[self.lateral_track_names.index(key)]
            return e
        if comp == "bogie":
            if not self.n_lateral or key not in self.lateral_bogie_names:
                raise ParameterError("ref", ref, "a lateral bogie coordinate of a model with "
                                     "lateral=True (bogie/y_5B, bogie/y_61L, ...)")
            o = self.lateral_offset + self.n_lateral_track
            e[o:o + self.n_lateral_bogie] = self.Phi_lb[self.lateral_bogie_names.index(key)]
            return e
        if key.startswith("theta@"):
            if comp not in ("ws1", "ws2"):
                raise ParameterError("ref", ref, "torsion of ws1 or ws2")
            i = self.torsion_assembly.dof_index(f"ws/{key}")
            o = self.n_bending + (0 if comp == "ws1" else self.n_torsion_per_wheelset)
            e[o:o + self.n_torsion_per_wheelset] = self.Phi_t[i]
        else:
            e[:self.n_bending] = self.Phi_b[self.bending_assembly.dof_index(ref)]
        return e

    def _damping(self):
        asm = self.bending_assembly
        Pb, Pt = self.Phi_b, self.Phi_t
        nb, nt1 = self.n_bending, self.n_torsion_per_wheelset
        ws = self.bogie.wheelset
        C = np.zeros((self.N, self.N))
        # discrete dampers and track
        C[:nb, :nb] += Pb.T @ discrete_damping(asm, self.bm.wheelset, self.bogie, self.track_model) @ Pb
        # Voigt bending damping e * int EI V''_a V''_b (axle only, (3.1)_1)
        md = ModeData(asm)
        S = np.array([md.quad(Pb[:, k], m.mode.omega, None)[1]
                      for k, m in enumerate(self.bending_modes)]).T
        C[:nb, :nb] += ws.bending_viscosity * (S.T @ S)
        # torsion: Voigt tau * int GJ Theta'_a Theta'_b and bearing damping D at the boxes
        mdt = ModeData(self.torsion_assembly)
        St = np.array([mdt.quad(Pt[:, k], m.omega, None)[1]
                       for k, m in enumerate(self.torsion_modes)]).T
        Ct = ws.torsion_viscosity * (St.T @ St)
        D = ws.axle_box.bearing_damping
        for box in ("box0", "box1"):
            row = Pt[self.torsion_assembly.dof_index(f"ws/theta@{box}")]
            Ct += D * np.outer(row, row)
        for o in (nb, nb + nt1):
            C[o:o + nt1, o:o + nt1] += Ct
        # linearised longitudinal creep (3.2)_5, _8
        r0 = self.bogie.wheel.radius
        for w in WHEELS:
            ws_, lab = w.split("/")
            c = self.shape(f"{ws_}/w@{lab}") + r0 * self.shape(f"{ws_}/theta@{lab}")
            C += self.creep_coefficient * np.outer(c, c)
        return 0.5 * (C + C.T)

    def _gyroscopic(self):
        G1 = gyroscopic_matrix(self.bm.bending_assembly(1.0))
        G = np.zeros((self.N, self.N))
        nb = self.n_bending
        G[:nb, :nb] = self.Omega * (self.Phi_b.T @ G1 @ self.Phi_b)
        return 0.5 * (G - G.T)

    # -- frequency response (3.14)-(3.17)
    def dynamic_matrix(self, omega):
        """``H(omega) = K_0 - omega^2 M + j omega (C_0 + C_g)`` (complex form of (3.16))."""
        return self.K - omega ** 2 * self.M + 1j * omega * (self.C + self.G)

    @limited
    def receptance(self, freqs, force, response):
        """Complex receptance between physical DOFs by the modal series (3.14)-(3.16).

        Parameters
        ----------
        freqs : array_like
            Frequencies (Hz), >= 0.
        force : dict
            ``{ref: amplitude}`` of the harmonic load (N; e.g. a wheel-rail pair
            ``{"ws1/u@wheel1": 1.0, "track/z3R_1": -1.0}``).
        response : dict or sequence of dict
            Output combination(s) ``{ref: weight}`` (e.g. the relative displacement
            ``{"ws1/u@wheel1": 1.0, "track/z3R_1": -1.0}``).

        Returns
        -------
        ndarray (n_freqs,) or (n_out, n_freqs), complex, m/N
        """
        f = check_freqs(freqs)
        h = self.combination(force, "force")
        single = isinstance(response, dict)
        outs = np.array([self.combination(r, "response") for r in ([response] if single else response)])
        X = np.empty((outs.shape[0], f.size), dtype=complex)
        for k, fk in enumerate(f):
            R = np.linalg.solve(self.dynamic_matrix(2 * math.pi * fk), h)
            X[:, k] = outs @ R
        return X[0] if single else X

    def static_residual(self, force, response):
        """Static flexibility of the bending modes above ``basis_f_max`` (m/N).

        ``e_out^T D(0)^{-1} e_in`` of the exact assembly minus the modal sum
        ``sum_m E_out,m E_in,m / omega_m^2`` (bending part); added to the modal
        receptance it is the mode-acceleration correction for the truncation.

        Parameters
        ----------
        force, response : dict
            As in :meth:`receptance` (bending DOFs only).

        Returns
        -------
        float
        """
        asm = self.bending_assembly
        fi = np.zeros(asm.ndof)
        fo = np.zeros(asm.ndof)
        for vec, d, what in ((fi, force, "force"), (fo, response, "response")):
            for ref, a in d.items():
                if "theta@" in ref:
                    raise ParameterError(what, ref, "bending DOFs only")
                vec[asm.dof_index(ref)] += float(a)
        full = fo @ np.linalg.solve(asm.dynamic_stiffness(0.0), fi)
        nb = self.n_bending
        ei, eo = self.Phi_b.T @ fi, self.Phi_b.T @ fo
        return float(full - np.sum(ei * eo / self.omega_m[:nb] ** 2))

    def combination(self, d, what):
        if not isinstance(d, dict) or not d:
            raise ParameterError(what, d, "a non-empty dict {dof reference: amplitude}")
        e = np.zeros(self.N)
        for ref, a in d.items():
            e += check_number(f"{what}[{ref!r}]", a) * self.shape(ref)
        return e

