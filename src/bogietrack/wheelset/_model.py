"""Natural bending and torsional vibrations of the flexible rotating wheelset, Sec. 3.1.

The wheelset axle is the stepped Euler-Bernoulli / St-Venant shaft of (3.1);
wheels and brake disks are rigid rings on massless membranes of bending
stiffness ``mu_i`` ((3.4)_5-(3.4)_8), the axle boxes are rigid bodies with mass,
diametral and polar inertia ((3.4)_1-_3, (3.4)_9-_11).  Instead of the
coefficient determinant ``det C(omega)`` of (3.9) the model is assembled from
exact member dynamic stiffnesses (:mod:`bogietrack.numerics`) at the *nodes*
= segment borders (rings and boxes are placed on nodes; segments are split
automatically where a ring or a box lies inside a segment).

Bending DOFs (real coordinate sets, per node ``i``):
``u`` (vertical displacement), ``du`` (= u'), ``w`` (longitudinal), ``dw``
(= w'); per ring with a finite membrane: ``phi``, ``psi`` (the real and
imaginary parts of ``varphi_i = phi_i + j psi_i`` of (3.4)_6-_7).
Torsion DOFs: ``theta`` per node.

For harmonic motion ``exp(j omega t)`` the bending dynamic stiffness is the
Hermitian matrix ``D(omega, Omega) = K(omega) - omega^2 M_d + j omega Omega G``
with the gyroscopic ring/box couples of (3.4)_2, _7, _10 (``G`` real skew).

DOF keys (``dof_index``): ``"<kind>@<label>"`` with kind in ``u, du, w, dw,
phi, psi`` (bending) or ``theta`` (torsion) and label ``end0, end1, box0, box1,
wheel0, wheel1, disk0, disk1, ring<k>`` (k = index in ``Wheelset.rings``) or
``n<i>`` (node number); e.g. ``"u@wheel0"``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..numerics import Assembly, DiscreteAttachment, find_roots
from ._members import (bending_member_clamped_count, bending_member_pole_factor, bending_members_shape_matrices, bending_members_stiffness, bending_shape_matrix,
                       torsion_member_clamped_count, torsion_member_stiffness, torsion_shape_matrix)
from .._validation import ParameterError, check_number
from ..numerics import compute_modes
from ..params import Wheelset

__all__ = ["WheelsetModel", "ground_springs",
           "natural_modes", "campbell"]

_BEND_KINDS = ("u", "du", "w", "dw")
_GAUSS = np.polynomial.legendre.leggauss(24)


@dataclass(frozen=True)
class _Member:
    y0: float
    L: float
    n0: int
    EI: float
    rhoA: float
    GJ: float
    rhoJ: float


class WheelsetModel:
    """Exact dynamic-stiffness model of one wheelset (Sec. 3, (3.1), (3.4), (3.7)-(3.9)).

    Parameters
    ----------
    wheelset : bogietrack.params.Wheelset
        Axle segments (left to right, y = 0 at the left axle end), rings, axle box
        and material.
    box_positions : (float, float), optional
        Axial positions of the two axle boxes; default ``(0, L)``, the axle ends of
        (3.4)_1 and (3.4)_9.  Use the journal centres for a box inside the journal.
    merge_tol : float
        Positions closer than this (m) are the same node.
    max_member_length : float, optional
        Members longer than this are split into equal parts (extra nodes).  Not
        needed for accuracy (the members are exact); it moves the member poles up
        (the first clamped-clamped pole is at ``beta L = 4.73``), which helps in
        the non-generic case of a natural frequency coinciding with a member pole
        (e.g. a single uniform member, whose free-free and clamped-clamped
        frequencies coincide), where roots can only be located by count bisection.

    Attributes
    ----------
    nodes : ndarray
        Axial positions of the global nodes (segment borders, rings, boxes).
    members : list
        Uniform members between consecutive nodes.
    labels : dict
        Label -> node index.
    """

    def __init__(self, wheelset: Wheelset, *, box_positions=None, merge_tol=1e-9,
                 max_member_length=None):
        self.wheelset = ws = wheelset
        mat = ws.material
        E = check_number("wheelset.material.E", mat.E, low=0.0, low_open=True)
        G = check_number("wheelset.material.G", mat.G, low=0.0, low_open=True)
        rho = check_number("wheelset.material.rho", mat.rho, low=0.0, low_open=True)
        if len(ws.segments) < 1:
            raise ParameterError("wheelset.segments", ws.segments, "at least one segment")
        borders = [0.0]
        for k, s in enumerate(ws.segments):
            check_number(f"wheelset.segments[{k}].length", s.length, low=0.0, low_open=True)
            check_number(f"wheelset.segments[{k}].diameter", s.diameter, low=0.0, low_open=True)
            borders.append(borders[-1] + s.length)
        L = borders[-1]
        self.length = L
        if box_positions is None:
            box_positions = (0.0, L)
        box_positions = tuple(float(check_number("box_positions", b, low=0.0, high=L))
                              for b in box_positions)
        if len(box_positions) != 2 or box_positions[0] >= box_positions[1]:
            raise ParameterError("box_positions", box_positions, "two increasing positions in [0, L]")
        self.box_positions = box_positions
        box = ws.axle_box
        self._box = (check_number("axle_box.mass", box.mass, low=0.0),
                     check_number("axle_box.diametral_inertia", box.diametral_inertia, low=0.0),
                     check_number("axle_box.polar_inertia", box.polar_inertia, low=0.0))
        rings = []
        for k, r in enumerate(ws.rings):
            y = check_number(f"wheelset.rings[{k}].position", r.position, low=0.0, high=L)
            m = check_number(f"wheelset.rings[{k}].mass", r.mass, low=0.0)
            J = check_number(f"wheelset.rings[{k}].diametral_inertia", r.diametral_inertia, low=0.0)
            I0 = check_number(f"wheelset.rings[{k}].polar_inertia", r.polar_inertia, low=0.0)
            mu = check_number(f"wheelset.rings[{k}].membrane_stiffness", r.membrane_stiffness,
                              low=0.0, low_open=True, allow_inf=True)
            if r.kind not in ("wheel", "disk"):
                raise ParameterError(f"wheelset.rings[{k}].kind", r.kind, "'wheel' or 'disk'")
            rings.append((y, m, J, I0, mu, r.kind))
        self._rings = rings

        pts = sorted(set(borders) | {r[0] for r in rings} | set(box_positions))
        nodes = [pts[0]]
        for p in pts[1:]:
            if p - nodes[-1] > merge_tol:
                nodes.append(p)
        if max_member_length is not None:
            hmax = check_number("max_member_length", max_member_length, low=0.0, low_open=True)
            fine = [nodes[0]]
            for a, b in zip(nodes[:-1], nodes[1:]):
                k = max(1, int(math.ceil((b - a) / hmax - 1e-12)))
                fine += list(a + (b - a) * np.arange(1, k + 1) / k)
            nodes = fine
        self.nodes = np.array(nodes)
        nn = len(nodes)

        def node_of(y):
            i = int(np.argmin(np.abs(self.nodes - y)))
            return i

        self.labels = {f"n{i}": i for i in range(nn)}
        self.labels["end0"], self.labels["end1"] = 0, nn - 1
        self.labels["box0"], self.labels["box1"] = node_of(box_positions[0]), node_of(box_positions[1])
        counts = {"wheel": 0, "disk": 0}
        self.ring_nodes = []
        for k, r in enumerate(rings):
            i = node_of(r[0])
            self.ring_nodes.append(i)
            self.labels[f"ring{k}"] = i
            self.labels[f"{r[5]}{counts[r[5]]}"] = i
            counts[r[5]] += 1
        # members
        self.members = []
        for i in range(nn - 1):
            ym = 0.5 * (self.nodes[i] + self.nodes[i + 1])
            k = min(int(np.searchsorted(borders, ym) - 1), len(ws.segments) - 1)
            d = ws.segments[k].diameter
            A, I, J0 = math.pi * d ** 2 / 4, math.pi * d ** 4 / 64, math.pi * d ** 4 / 32
            self.members.append(_Member(self.nodes[i], self.nodes[i + 1] - self.nodes[i], i,
                                        E * I, rho * A, G * J0, rho * J0))
        # bending dof numbering: 4 per node, then (phi, psi) per ring with finite mu
        self.ring_dofs = {}
        n = 4 * nn
        for k, r in enumerate(rings):
            if math.isfinite(r[4]):
                self.ring_dofs[k] = (n, n + 1)
                n += 2
        self.n_bending = n
        self.n_torsion = nn
        self._discrete_bending()
        self._discrete_torsion()

    # ------------------------------------------------------------------ dof maps
    def node_index(self, label):
        """Node number of a label (``"wheel0"``, ``"box1"``, ``"n3"``) or an int."""
        if isinstance(label, (int, np.integer)):
            if not 0 <= label < len(self.nodes):
                raise ParameterError("node", label, f"0..{len(self.nodes) - 1}")
            return int(label)
        if label not in self.labels:
            raise ParameterError("node label", label, f"one of {sorted(self.labels)}")
        return self.labels[label]

    def dof_index(self, key, where=None):
        """Index of a DOF in the bending or torsion vector.

        Parameters
        ----------
        key : str
            ``"kind@label"`` or just the kind when ``where`` is given.
            Kinds: ``u, du, w, dw`` (node bending), ``phi, psi`` (ring rotation
            through a finite membrane; for a rigid fit the node slopes ``du, dw``),
            ``theta`` (torsion).
        where : str or int, optional
            Node label or node number.

        Returns
        -------
        int
            Index in the bending vector (kinds u..psi) or the torsion vector.
        """
        if where is None:
            if not isinstance(key, str) or "@" not in key:
                raise ParameterError("dof key", key, "'kind@label'")
            key, where = key.split("@", 1)
        if key == "theta":
            return self.node_index(where)
        if key in _BEND_KINDS:
            return 4 * self.node_index(where) + _BEND_KINDS.index(key)
        if key in ("phi", "psi"):
            i = self.node_index(where)
            for k, ni in enumerate(self.ring_nodes):
                if ni == i:
                    if k in self.ring_dofs:
                        return self.ring_dofs[k][0 if key == "phi" else 1]
                    return 4 * i + (1 if key == "phi" else 3)
            raise ParameterError("dof key", f"{key}@{where}", "no ring at this node")
        raise ParameterError("dof kind", key, "u, du, w, dw, phi, psi or theta")

    @property
    def bending_dof_names(self):
        """Names of the bending DOFs, ``"u@n0", "du@n0", ... "phi@ring0"``."""
        names = [f"{k}@n{i}" for i in range(len(self.nodes)) for k in _BEND_KINDS]
        for k, (a, b) in self.ring_dofs.items():
            names += [f"phi@ring{k}", f"psi@ring{k}"]
        return names

    @property
    def torsion_dof_names(self):
        """Names of the torsion DOFs, ``"theta@n<i>"``."""
        return [f"theta@n{i}" for i in range(len(self.nodes))]

    def bending_plane(self):
        """+1 for vertical-plane (u) DOFs, -1 for longitudinal (w) DOFs."""
        p = np.zeros(self.n_bending)
        p[0::4][:len(self.nodes)] = 1
        p[1::4][:len(self.nodes)] = 1
        p[2:4 * len(self.nodes):4] = -1
        p[3:4 * len(self.nodes):4] = -1
        for a, b in self.ring_dofs.values():
            p[a], p[b] = 1, -1
        return p

    # ------------------------------------------------------------------ discrete parts
    def _discrete_bending(self):
        n = self.n_bending
        K, M, G = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
        mb, Jb, I0b = self._box
        for lab in ("box0", "box1"):
            i = self.labels[lab]
            for kind, val in (("u", mb), ("w", mb), ("du", Jb), ("dw", Jb)):
                M[4 * i + _BEND_KINDS.index(kind)] [4 * i + _BEND_KINDS.index(kind)] += val
            a, b = 4 * i + 1, 4 * i + 3
            G[a, b] += I0b          # (3.4)_2, _10: J v'' - j I0 Omega v' (complex form)
            G[b, a] -= I0b
        for k, (y, m, J, I0, mu, kind) in enumerate(self._rings):
            i = self.ring_nodes[k]
            M[4 * i, 4 * i] += m          # (3.4)_5: ring translates with the axle
            M[4 * i + 2, 4 * i + 2] += m
            if k in self.ring_dofs:
                a, b = self.ring_dofs[k]
                for r, s in ((a, 4 * i + 1), (b, 4 * i + 3)):     # mu (phi - u')^2 / 2
                    K[r, r] += mu
                    K[s, s] += mu
                    K[r, s] -= mu
                    K[s, r] -= mu
            else:
                a, b = 4 * i + 1, 4 * i + 3
            M[a, a] += J
            M[b, b] += J
            G[a, b] += I0                 # (3.4)_7: J phi'' + mu(..) - j I0 Omega phi' = 0
            G[b, a] -= I0
        self.bending_K_discrete, self.bending_M_discrete, self.bending_G = K, M, G

    def _discrete_torsion(self):
        n = self.n_torsion
        M = np.zeros((n, n))
        for lab in ("box0", "box1"):
            M[self.labels[lab], self.labels[lab]] += self._box[2]      # (3.4)_3, _11
        for k, r in enumerate(self._rings):
            M[self.ring_nodes[k], self.ring_nodes[k]] += r[3]          # (3.4)_8
        self.torsion_M_discrete = M

    # ------------------------------------------------------------------ dynamic stiffness
    def bending_dynamic_stiffness(self, omega, Omega=0.0, voigt=False):
        """Hermitian bending dynamic stiffness ``D(omega, Omega)`` of the free wheelset.

        ``D = sum_members K_e(omega) (both planes) + K_mu - omega^2 M_d
        + j omega Omega G``, the exact counterpart of (3.4)_1-_7, _9, _10 without
        supports.  Real symmetric for ``Omega = 0``, complex Hermitian otherwise.

        With ``voigt=True`` the axle members carry the Voigt damping of (3.1)_1,
        ``EI (1 + j omega e)`` with ``e = wheelset.bending_viscosity``: the
        harmonic response of the damped axle (complex, not Hermitian; for the
        frequency response only).
        """
        D = self.bending_K_discrete - omega * omega * self.bending_M_discrete
        flat, EI, rhoA, L = self._bending_scatter()
        if voigt:
            EI = EI * (1.0 + 1j * omega * self.wheelset.bending_viscosity)
        Ke = bending_members_stiffness(EI, rhoA, L, omega)      # (members, 4, 4)
        n = self.n_bending
        # both planes of every member summed into D in one pass (shared nodes add up)
        w = np.concatenate([Ke.ravel(), Ke.ravel()])
        D = D + np.bincount(flat, w.real, minlength=n * n).reshape(n, n)
        if voigt:
            D = D + 1j * np.bincount(flat, w.imag, minlength=n * n).reshape(n, n)
        if Omega != 0.0:
            D = D + 1j * omega * Omega * self.bending_G
        return D

    def _bending_scatter(self):
        """Flat indices of the member stiffness entries in ``D`` (both planes) and member data."""
        if getattr(self, "_scatter", None) is None:
            n = self.n_bending
            flat = []
            for off in (0, 2):
                for m in self.members:
                    idx = np.array([4 * m.n0 + off, 4 * m.n0 + off + 1,
                                    4 * m.n0 + 4 + off, 4 * m.n0 + 5 + off])
                    flat.append((idx[:, None] * n + idx[None, :]).ravel())
            self._scatter = (np.concatenate(flat), np.array([m.EI for m in self.members]),
                             np.array([m.rhoA for m in self.members]),
                             np.array([m.L for m in self.members]))
        return self._scatter

    def bending_clamped_count(self, omega):
        """``J0``: clamped-clamped member frequencies below omega, both planes."""
        return 2 * sum(bending_member_clamped_count(m.EI, m.rhoA, m.L, omega) for m in self.members)

    def torsion_dynamic_stiffness(self, omega, voigt=False):
        """Torsion dynamic stiffness (real symmetric), counterpart of (3.4)_3, _8, _11.

        With ``voigt=True`` the members carry the Voigt damping of (3.1)_2,
        ``GJ (1 + j omega tau)`` with ``tau = wheelset.torsion_viscosity``, and the
        bearing damping ``D_1`` of (3.2)_3 acts at both boxes (complex; for the
        frequency response only).
        """
        D = -omega * omega * self.torsion_M_discrete
        if voigt:
            D = D.astype(complex)
            f = 1.0 + 1j * omega * self.wheelset.torsion_viscosity
            for box in ("box0", "box1"):
                i = self.node_index(box)
                D[i, i] += 1j * omega * self.wheelset.axle_box.bearing_damping
        for m in self.members:
            idx = np.array([m.n0, m.n0 + 1])
            GJ = m.GJ * f if voigt else m.GJ
            D[np.ix_(idx, idx)] += torsion_member_stiffness(GJ, m.rhoJ, m.L, omega)
        return D

    def torsion_clamped_count(self, omega):
        """``J0`` of the torsion members."""
        return sum(torsion_member_clamped_count(m.GJ, m.rhoJ, m.L, omega) for m in self.members)

    def bending(self, Omega=0.0, voigt=False):
        """Bending component (for :class:`bogietrack.numerics.Assembly`) at spin ``Omega`` (rad/s).

        ``voigt=True``: with the axle's Voigt damping (:meth:`bending_dynamic_stiffness`);
        such a component has a frequency response but no natural frequencies.
        """
        return _BendingComponent(self, float(check_number("Omega", Omega)), bool(voigt))

    def torsion(self, voigt=False):
        """Torsion component for :class:`bogietrack.numerics.Assembly`.

        ``voigt=True``: with the Voigt and bearing damping
        (:meth:`torsion_dynamic_stiffness`); frequency response only.
        """
        return _TorsionComponent(self, bool(voigt))

    # ------------------------------------------------------------------ shapes
    def locate(self, y):
        y = np.atleast_1d(np.asarray(y, dtype=float))
        if np.any(y < -1e-12) or np.any(y > self.length + 1e-12):
            raise ParameterError("y", y, f"within [0, {self.length}]")
        k = np.clip(np.searchsorted(self.nodes, y, side="right") - 1, 0, len(self.members) - 1)
        return y, k

    def bending_shape(self, x, omega, y, nder=0):
        """Eigenfunctions ``U(y)``, ``W(y)`` from a bending vector (exact shape functions).

        Parameters
        ----------
        x : ndarray
            Bending DOF vector of this wheelset (length ``n_bending``), real or complex.
        omega : float
            Natural frequency (rad/s) the vector belongs to.
        y : array_like
            Axial positions (m).
        nder : int
            Highest y-derivative.

        Returns
        -------
        U, W : ndarray, shape (nder+1, len(y))
            Vertical and longitudinal displacement functions (3.8)_1 and derivatives.
        """
        y, k = self.locate(y)
        x = np.asarray(x)
        U = np.zeros((nder + 1, len(y)), dtype=x.dtype)
        W = np.zeros_like(U)
        for e in np.unique(k):
            m = self.members[e]
            sel = k == e
            N = bending_shape_matrix(m.EI, m.rhoA, m.L, omega, y[sel] - m.y0, nder)
            b = 4 * m.n0
            du = x[[b, b + 1, b + 4, b + 5]]
            dw = x[[b + 2, b + 3, b + 6, b + 7]]
            U[:, sel] = N @ du
            W[:, sel] = N @ dw
        return U, W

    def torsion_shape(self, x, omega, y, nder=0):
        """Eigenfunction ``Theta(y)`` (3.8)_2 from a torsion vector; shape (nder+1, len(y))."""
        y, k = self.locate(y)
        x = np.asarray(x)
        T = np.zeros((nder + 1, len(y)), dtype=x.dtype)
        for e in np.unique(k):
            m = self.members[e]
            sel = k == e
            N = torsion_shape_matrix(m.GJ, m.rhoJ, m.L, omega, y[sel] - m.y0, nder)
            T[:, sel] = N @ x[[m.n0, m.n0 + 1]]
        return T

    def ring_rotations(self, x):
        """Ring rotations ``(Phi_i, Psi_i)`` per ring from a bending vector (APPENDIX)."""
        out = []
        for k in range(len(self._rings)):
            out.append((x[self.dof_index("phi", self.ring_nodes[k])],
                        x[self.dof_index("psi", self.ring_nodes[k])]))
        return np.array(out)

    # ------------------------------------------------------------------ energy products
    def bending_quadrature(self, x, omega):
        """Weighted eigenfunction samples for the energy integrals (Gauss-Legendre).

        Returns ``(mv, sv)``: ``mv = sqrt(w rhoA) [U, W]`` and
        ``sv = sqrt(w EI) [U'', W'']`` at 24 Gauss points per member, so that
        ``int rhoA conj(U_a) U_b dy + (W) = sum conj(mv_a) mv_b``.
        """
        Nm, Ns, iu, iw = self._bending_quadrature_operators(omega)
        x = np.asarray(x)
        xu, xw = x[iu], x[iw]                     # (members, 4) end values per plane
        mv = np.stack([np.einsum("mqk,mk->mq", Nm, xu), np.einsum("mqk,mk->mq", Nm, xw)], 1)
        sv = np.stack([np.einsum("mqk,mk->mq", Ns, xu), np.einsum("mqk,mk->mq", Ns, xw)], 1)
        return mv.ravel(), sv.ravel()

    def _bending_quadrature_operators(self, omega):
        """Weighted shape functions at the Gauss points for :meth:`bending_quadrature`.

        ``Nm[e] = sqrt(w rhoA) N(y_q)``, ``Ns[e] = sqrt(w EI) N''(y_q)`` per member
        ``e`` and the indices of its end values in the bending vector (u and w
        planes).  They depend on ``omega`` only and are kept for the last few
        frequencies: the products of the modes of one root reuse them.
        """
        cache = self.__dict__.setdefault("_quad_ops", {})
        ops = cache.get(omega)
        if ops is None:
            ga, gw = _GAUSS
            _, EI, rhoA, L = self._bending_scatter()
            xi, wm, ws, iu, iw = [], [], [], [], []
            for m in self.members:
                yq = m.y0 + 0.5 * m.L * (ga + 1.0)
                wq = 0.5 * m.L * gw
                xi.append((yq - m.y0) / m.L)
                wm.append(np.sqrt(wq * m.rhoA))
                ws.append(np.sqrt(wq * m.EI))
                b = 4 * m.n0
                iu.append([b, b + 1, b + 4, b + 5])
                iw.append([b + 2, b + 3, b + 6, b + 7])
            N = bending_members_shape_matrices(EI, rhoA, L, omega, np.array(xi), 2)
            ops = (np.array(wm)[:, :, None] * N[:, 0], np.array(ws)[:, :, None] * N[:, 2],
                   np.array(iu), np.array(iw))
            if len(cache) >= 256:
                cache.pop(next(iter(cache)))
            cache[omega] = ops
        return ops

    def torsion_quadrature(self, x, omega):
        """As :meth:`bending_quadrature` for torsion: ``sqrt(w rhoJ) Theta``, ``sqrt(w GJ) Theta'``."""
        ga, gw = _GAUSS
        mv, sv = [], []
        for m in self.members:
            yq = m.y0 + 0.5 * m.L * (ga + 1.0)
            wq = 0.5 * m.L * gw
            T = self.torsion_shape(x, omega, yq, 1)
            mv.append(np.sqrt(wq * m.rhoJ) * T[0])
            sv.append(np.sqrt(wq * m.GJ) * T[1])
        return np.concatenate(mv), np.concatenate(sv)

    def bending_products(self, xa, wa, xb, wb):
        """Mass and stiffness products of two bending vectors (APPENDIX, gamma_V, gamma_H).

        ``M_ab = sum rhoA int conj(U_a) U_b + conj(W_a) W_b dy + x_a^H M_d x_b``
        (boxes, rings, ring rotations), ``K_ab = sum EI int conj(U_a'') U_b'' + ...
        + x_a^H K_mu x_b``.  For ``a = b`` at Omega = 0, ``M_aa`` is ``gamma_m^2``
        of the APPENDIX (one wheelset, no track/frame terms).
        """
        ma, sa = self.bending_quadrature(xa, wa)
        mb, sb = self.bending_quadrature(xb, wb)
        xa_c = np.conj(xa)
        return (np.conj(ma) @ mb + xa_c @ self.bending_M_discrete @ xb,
                np.conj(sa) @ sb + xa_c @ self.bending_K_discrete @ xb)

    def torsion_products(self, xa, wa, xb, wb):
        """Mass and stiffness products of two torsion vectors (APPENDIX, gamma_T)."""
        ma, sa = self.torsion_quadrature(xa, wa)
        mb, sb = self.torsion_quadrature(xb, wb)
        return np.conj(ma) @ mb + np.conj(xa) @ self.torsion_M_discrete @ xb, np.conj(sa) @ sb

    # ------------------------------------------------------------------ misc
    @property
    def axle_mass(self):
        """Mass of the axle alone (kg)."""
        return float(sum(m.rhoA * m.L for m in self.members))

    @property
    def total_mass(self):
        """Axle + rings + boxes (kg)."""
        return self.axle_mass + sum(r[1] for r in self._rings) + 2 * self._box[0]


def _undamped_only(voigt):
    """Refuse the Wittrick-Williams count of a damped component (it has no real roots)."""
    if voigt:
        raise ParameterError("voigt", True, "False: natural frequencies are those of the "
                             "undamped wheelset (Sec. 3.1); the damped component is for "
                             "the frequency response only")


class _BendingComponent:
    """Bending of one wheelset as an Assembly component (exact dynamic stiffness)."""

    def __init__(self, model, Omega, voigt=False):
        self.model, self.Omega, self.voigt = model, Omega, voigt
        self.ndof = model.n_bending
        self.dof_names = model.bending_dof_names
        self.plane = model.bending_plane()

    def dof_index(self, key):
        return self.model.dof_index(key)

    def dynamic_stiffness(self, omega):
        return self.model.bending_dynamic_stiffness(omega, self.Omega, self.voigt)

    def real_dynamic_stiffness(self, omega):
        """``D`` without the gyroscopic part ``j omega Omega G`` (see :meth:`gyroscopic`)."""
        return self.model.bending_dynamic_stiffness(omega, 0.0, self.voigt)

    def clamped_count(self, omega):
        _undamped_only(self.voigt)
        return self.model.bending_clamped_count(omega)

    def products(self, xa, wa, xb, wb):
        return self.model.bending_products(xa, wa, xb, wb)

    def quadrature(self, x, omega):
        return self.model.bending_quadrature(x, omega)

    def discrete_matrices(self):
        return self.model.bending_M_discrete, self.model.bending_K_discrete

    def pole_factor(self, omega):
        """``prod_e Delta_e^2`` (two planes) as (sign, log|.|); see Assembly.pole_free_determinant."""
        _undamped_only(self.voigt)
        lg = 0.0
        for m in self.model.members:
            lg += 2.0 * math.log(abs(bending_member_pole_factor(m.EI, m.rhoA, m.L, omega)))
        return 1.0, lg

    def gyroscopic(self):
        """Real skew ``Omega G`` of this component (for the orthogonality relations)."""
        return self.Omega * self.model.bending_G


class _TorsionComponent:
    """Torsion of one wheelset as an Assembly component."""

    def __init__(self, model, voigt=False):
        self.model, self.voigt = model, voigt
        self.ndof = model.n_torsion
        self.dof_names = model.torsion_dof_names
        self.plane = np.zeros(self.ndof)

    def dof_index(self, key):
        if "@" in key and key.split("@")[0] != "theta":
            raise ParameterError("torsion dof", key, "'theta@label'")
        return self.model.dof_index(key if "@" in key else f"theta@{key}")

    def dynamic_stiffness(self, omega):
        return self.model.torsion_dynamic_stiffness(omega, self.voigt)

    def clamped_count(self, omega):
        _undamped_only(self.voigt)
        return self.model.torsion_clamped_count(omega)

    def products(self, xa, wa, xb, wb):
        return self.model.torsion_products(xa, wa, xb, wb)

    def quadrature(self, x, omega):
        return self.model.torsion_quadrature(x, omega)

    def discrete_matrices(self):
        return self.model.torsion_M_discrete, np.zeros_like(self.model.torsion_M_discrete)

    def pole_factor(self, omega):
        """``prod_e sin(lam_e)/lam_e``, ``lam_e = k L_e``, as (sign, log|.|)."""
        _undamped_only(self.voigt)
        sg, lg = 1.0, 0.0
        for m in self.model.members:
            lam = omega * m.L * math.sqrt(m.rhoJ / m.GJ)
            v = math.sin(lam) / lam if lam > 0 else 1.0
            if v == 0.0:
                return 0.0, -np.inf
            sg, lg = sg * math.copysign(1.0, v), lg + math.log(abs(v))
        return sg, lg

    def gyroscopic(self):
        return np.zeros((self.ndof, self.ndof))


def ground_springs(model, name, kz, kx, mz=0.0, mx=0.0, where=("box0", "box1"), component="ws"):
    """Attachments: vertical/longitudinal springs (and masses) from nodes to the ground.

    Parameters
    ----------
    model : WheelsetModel
    name : str
        Attachment name prefix.
    kz, kx : float
        Vertical (u) and longitudinal (w) stiffness per node (N/m).
    mz, mx : float
        Extra lumped masses on u and w per node (kg).
    where : sequence of labels
    component : str
        Name of the wheelset bending component in the assembly.

    Returns
    -------
    list of DiscreteAttachment
    """
    out = []
    for lab in where:
        out.append(DiscreteAttachment(f"{name}_{lab}", (f"{component}/u@{lab}", f"{component}/w@{lab}"),
                                      np.diag([kz, kx]), np.diag([mz, mx])))
    return out


def natural_modes(model, f_max, *, Omega=0.0, attachments=(), torsion=False, f_min=None,
                  normalise=True):
    """Natural frequencies and modes of one wheelset with optional attachments.

    Parameters
    ----------
    model : WheelsetModel
    f_max : float
        Upper frequency (Hz).
    Omega : float
        Spin (rad/s); ignored for torsion.
    attachments : sequence of DiscreteAttachment
        Referencing the component as ``"ws/<key>"``.
    torsion : bool
        Torsion instead of bending.
    f_min : float, optional
        Lower frequency (Hz); default ``1e-4 f_max``; roots below are only counted.
    normalise : bool
        Scale the modes to ``gamma_m^2 = 1``.

    Returns
    -------
    roots : RootResult
    modes : list of Mode
    assembly : Assembly
    """
    comp = model.torsion() if torsion else model.bending(Omega)
    asm = Assembly({"ws": comp}, attachments)
    roots = find_roots(asm, 2 * math.pi * f_max,
                       None if f_min is None else 2 * math.pi * f_min)
    return roots, compute_modes(asm, roots, normalise), asm


def campbell(model, f_max, Omegas, attachments=(), f_min=None):
    """Campbell diagram: bending natural frequencies versus spin.

    Parameters
    ----------
    model : WheelsetModel
    f_max : float
        Upper frequency (Hz).
    Omegas : sequence of float
        Spin values (rad/s), e.g. ``numpy.linspace(0, 250, 11)``.
    attachments : sequence of DiscreteAttachment
    f_min : float, optional
        Lower frequency (Hz).

    Returns
    -------
    list of (Omega, list of (f_Hz, whirl))
    """
    out = []
    for Om in Omegas:
        roots, modes, _ = natural_modes(model, f_max, Omega=Om, attachments=attachments,
                                        f_min=f_min)
        out.append((float(Om), [(md.hz, md.whirl) for md in modes]))
    return out
