"""Independent finite-element model of the wheelset, for verification only.

Euler-Bernoulli beam elements (Hermite cubic shape functions, consistent mass)
in the two bending planes u, w; linear torsion elements; the same rigid rings
on membranes, axle boxes and gyroscopic couples as (3.4), and the same
:class:`bogietrack.numerics.DiscreteAttachment` objects as the exact model.
The geometry (node placement, segment splitting) is re-derived here from the
parameters, not taken from :mod:`bogietrack.wheelset`.

The DOF keys are those of :class:`bogietrack.wheelset.WheelsetModel`
(``"u@wheel0"``, ``"theta@box1"``...), so an :class:`~bogietrack.numerics.Assembly`
can be built with either model and the same attachments.

Solvers: :func:`scipy.linalg.eigh` for ``Omega = 0``; for ``Omega != 0`` the
quadratic eigenproblem ``(K - omega^2 M + j omega G) x = 0`` is linearised to a
first-order form with a real skew matrix and solved as a Hermitian problem with
:func:`scipy.linalg.eigh` (see :func:`fe_natural_frequencies`).
"""

from __future__ import annotations

import math

import numpy as np
import scipy.linalg

from ..defaults import V0
from .._validation import ParameterError, check_number

__all__ = ["WheelsetFE", "fe_natural_frequencies", "FESystemFRF", "beam_matrices"]

_BEND = ("u", "du", "w", "dw")


def beam_matrices(EI, rhoA, h):
    """Stiffness and consistent mass of a cubic Euler-Bernoulli beam element.

    Parameters
    ----------
    EI : float
        Bending stiffness (N m^2).
    rhoA : float
        Mass per length (kg/m).
    h : float
        Element length (m).

    Returns
    -------
    k, m : numpy.ndarray (4, 4)
        For the DOFs ``(w_1, w'_1, w_2, w'_2)``.
    """
    k = EI / h ** 3 * np.array([[12, 6 * h, -12, 6 * h],
                                [6 * h, 4 * h * h, -6 * h, 2 * h * h],
                                [-12, -6 * h, 12, -6 * h],
                                [6 * h, 2 * h * h, -6 * h, 4 * h * h]])
    m = rhoA * h / 420.0 * np.array([[156, 22 * h, 54, -13 * h],
                                     [22 * h, 4 * h * h, 13 * h, -3 * h * h],
                                     [54, 13 * h, 156, -22 * h],
                                     [-13 * h, -3 * h * h, -22 * h, 4 * h * h]])
    return k, m


class WheelsetFE:
    """Finite-element wheelset (verification model).

    Parameters
    ----------
    wheelset : bogietrack.params.Wheelset
    box_positions : (float, float), optional
        As in :class:`bogietrack.wheelset.WheelsetModel`; default the axle ends.
    h_max : float
        Maximum element length (m) for bending.
    h_max_torsion : float, optional
        Maximum element length for torsion (linear elements); default ``h_max/4``.
    """

    def __init__(self, wheelset, *, box_positions=None, h_max=0.02, h_max_torsion=None):
        ws = wheelset
        h_max = check_number("h_max", h_max, low=0.0, low_open=True)
        ht = h_max / 4 if h_max_torsion is None else check_number("h_max_torsion", h_max_torsion,
                                                                   low=0.0, low_open=True)
        E, G, rho = ws.material.E, ws.material.G, ws.material.rho
        ends = np.cumsum([0.0] + [s.length for s in ws.segments])
        L = float(ends[-1])
        boxes = (0.0, L) if box_positions is None else tuple(map(float, box_positions))
        key_pts = sorted(set(np.round(np.concatenate([ends, [r.position for r in ws.rings], boxes]), 12)))
        self.rings = ws.rings
        self.box = ws.axle_box
        self.boxes = boxes

        def mesh(hm):
            pts = [key_pts[0]]
            for a, b in zip(key_pts[:-1], key_pts[1:]):
                n = max(1, int(math.ceil((b - a) / hm - 1e-9)))
                pts += list(a + (b - a) * np.arange(1, n + 1) / n)
            return np.array(pts)

        def props(y):
            k = min(int(np.searchsorted(ends, y) - 1), len(ws.segments) - 1)
            d = ws.segments[max(k, 0)].diameter
            return (E * math.pi * d ** 4 / 64, rho * math.pi * d ** 2 / 4,
                    G * math.pi * d ** 4 / 32, rho * math.pi * d ** 4 / 32)

        self.key_points = np.array(key_pts)
        self.x_bend = mesh(h_max)
        self.x_tors = mesh(ht)
        self.properties = props

        def labels(x):
            lab = {"end0": 0, "end1": len(x) - 1,
                   "box0": int(np.argmin(abs(x - boxes[0]))), "box1": int(np.argmin(abs(x - boxes[1])))}
            cnt = {"wheel": 0, "disk": 0}
            for k, r in enumerate(ws.rings):
                i = int(np.argmin(abs(x - r.position)))
                lab[f"ring{k}"] = i
                lab[f"{r.kind}{cnt[r.kind]}"] = i
                cnt[r.kind] += 1
            for j, p in enumerate(key_pts):      # n<j>: the j-th exact-model node
                lab[f"n{j}"] = int(np.argmin(abs(x - p)))
            return lab

        self.labels_bend = labels(self.x_bend)
        self.labels_tors = labels(self.x_tors)

    # ------------------------------------------------------------------ bending
    def bending(self, Omega=0.0):
        """Bending FE component (``matrices()``, ``dof_index``) at spin ``Omega``."""
        return _FEBending(self, float(Omega))

    def torsion(self):
        """Torsion FE component."""
        return _FETorsion(self)


class _FEBending:
    def __init__(self, fe, Omega):
        x = fe.x_bend
        nn = len(x)
        self.fe, self.Omega = fe, Omega
        self.ring_dofs = {}
        n = 4 * nn
        for k, r in enumerate(fe.rings):
            if math.isfinite(r.membrane_stiffness):
                self.ring_dofs[k] = (n, n + 1)
                n += 2
        self.ndof = n
        self.dof_names = [f"{k}@n{i}" for i in range(nn) for k in _BEND] + \
            [f"{p}@ring{k}" for k in self.ring_dofs for p in ("phi", "psi")]
        self.plane = np.zeros(n)
        self.plane[0:4 * nn:4] = self.plane[1:4 * nn:4] = 1
        self.plane[2:4 * nn:4] = self.plane[3:4 * nn:4] = -1
        K, M, G = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
        for e in range(nn - 1):
            h = x[e + 1] - x[e]
            EI, rhoA, _, _ = fe.properties(0.5 * (x[e] + x[e + 1]))
            k, m = beam_matrices(EI, rhoA, h)
            for off in (0, 2):
                idx = np.array([4 * e + off, 4 * e + off + 1, 4 * e + 4 + off, 4 * e + 5 + off])
                K[np.ix_(idx, idx)] += k
                M[np.ix_(idx, idx)] += m
        self.K_beam = K.copy()            # axle bending alone (Voigt damping e K_beam)
        b = fe.box
        for lab in ("box0", "box1"):
            i = fe.labels_bend[lab]
            M[4 * i, 4 * i] += b.mass
            M[4 * i + 2, 4 * i + 2] += b.mass
            M[4 * i + 1, 4 * i + 1] += b.diametral_inertia
            M[4 * i + 3, 4 * i + 3] += b.diametral_inertia
            G[4 * i + 1, 4 * i + 3] += b.polar_inertia
            G[4 * i + 3, 4 * i + 1] -= b.polar_inertia
        for k, r in enumerate(fe.rings):
            i = fe.labels_bend[f"ring{k}"]
            M[4 * i, 4 * i] += r.mass
            M[4 * i + 2, 4 * i + 2] += r.mass
            if k in self.ring_dofs:
                a, c = self.ring_dofs[k]
                mu = r.membrane_stiffness
                for p, q in ((a, 4 * i + 1), (c, 4 * i + 3)):
                    K[np.ix_([p, q], [p, q])] += mu * np.array([[1, -1], [-1, 1]])
            else:
                a, c = 4 * i + 1, 4 * i + 3
            M[a, a] += r.diametral_inertia
            M[c, c] += r.diametral_inertia
            G[a, c] += r.polar_inertia
            G[c, a] -= r.polar_inertia
        self.K, self.M, self.G = K, M, Omega * G

    def dof_index(self, key):
        kind, where = key.split("@", 1)
        lab = self.fe.labels_bend
        if where not in lab:
            raise ParameterError("FE dof key", key, "unknown label")
        i = lab[where]
        if kind in _BEND:
            return 4 * i + _BEND.index(kind)
        if kind in ("phi", "psi"):
            for k in range(len(self.fe.rings)):
                if lab[f"ring{k}"] == i:
                    if k in self.ring_dofs:
                        return self.ring_dofs[k][kind == "psi"]
                    return 4 * i + (1 if kind == "phi" else 3)
        raise ParameterError("FE dof key", key, "unknown kind")

    def matrices(self):
        return self.K, self.M, self.G


class _FETorsion:
    def __init__(self, fe):
        x = fe.x_tors
        n = len(x)
        self.fe = fe
        self.ndof = n
        self.dof_names = [f"theta@n{i}" for i in range(n)]
        self.plane = np.zeros(n)
        K, M = np.zeros((n, n)), np.zeros((n, n))
        for e in range(n - 1):
            h = x[e + 1] - x[e]
            _, _, GJ, rhoJ = fe.properties(0.5 * (x[e] + x[e + 1]))
            idx = np.ix_([e, e + 1], [e, e + 1])
            K[idx] += GJ / h * np.array([[1, -1], [-1, 1]])
            M[idx] += rhoJ * h / 6 * np.array([[2, 1], [1, 2]])
        for lab in ("box0", "box1"):
            i = fe.labels_tors[lab]
            M[i, i] += fe.box.polar_inertia
        for k, r in enumerate(fe.rings):
            i = fe.labels_tors[f"ring{k}"]
            M[i, i] += r.polar_inertia
        self.K, self.M = K, M

    def dof_index(self, key):
        kind, where = key.split("@", 1) if "@" in key else ("theta", key)
        if kind != "theta" or where not in self.fe.labels_tors:
            raise ParameterError("FE torsion dof", key, "'theta@label'")
        return self.fe.labels_tors[where]

    def matrices(self):
        return self.K, self.M, None


def fe_natural_frequencies(assembly, omega_max=None, return_vectors=False, zero_tol=1e-14):
    """Natural frequencies of an FE :class:`~bogietrack.numerics.Assembly`.

    Massless DOFs (zero rows of ``M``) without gyroscopic terms are condensed
    statically (exact).  ``G = 0``: :func:`scipy.linalg.eigh` of ``(K, M)``;
    otherwise the state-space pencil ``[[0, I], [-K, -G]] z = lambda [[I, 0], [0, M]] z``
    with ``lambda = j omega`` (:func:`scipy.linalg.eig`).

    Parameters
    ----------
    assembly : Assembly
        Built from FE components (``matrices()``).
    omega_max : float, optional
        Only frequencies below this (rad/s) are returned.
    return_vectors : bool
        Also return the eigenvectors (columns, global DOFs).
    zero_tol : float
        Eigenvalues ``omega^2`` of ``(K, M)`` below ``zero_tol * max`` are rigid-body
        modes (0); for the gyroscopic problem, ``|omega| < 100 zero_tol max|omega|``.

    Returns
    -------
    omega : ndarray
        Non-negative natural frequencies (rad/s), ascending, with multiplicity
        (rigid-body modes as 0).
    vectors : ndarray, optional
    """
    K, M, G = assembly.matrices()
    n = K.shape[0]
    massless = np.all(M == 0, axis=0) & np.all(G == 0, axis=0)
    keep = ~massless
    T = np.eye(n)
    if np.any(massless):
        s, m = np.where(massless)[0], np.where(keep)[0]
        T = np.zeros((n, len(m)))
        T[m, np.arange(len(m))] = 1.0
        T[np.ix_(s, np.arange(len(m)))] = -np.linalg.solve(K[np.ix_(s, s)], K[np.ix_(s, m)])
        K, M, G = T.T @ K @ T, T.T @ M @ T, T.T @ G @ T
    nk = K.shape[0]
    lam, Phi = scipy.linalg.eigh(K, M)
    lam = np.where(lam < zero_tol * lam.max(), 0.0, lam)
    if not np.any(G):
        om, V = np.sqrt(lam), Phi
    else:
        # skew first-order form in the Omega = 0 modal basis: z = [Lambda^1/2 q ; q']
        # z' = A z with A = [[0, L^1/2], [-L^1/2, -Phi^T G Phi]] real skew, so
        # -jA is Hermitian with eigenvalues +/- omega (accurate, eigh)
        sq = np.sqrt(lam)
        Gh = Phi.T @ G @ Phi
        A = np.block([[np.zeros((nk, nk)), np.diag(sq)], [-np.diag(sq), -Gh]])
        w, Z = scipy.linalg.eigh(-1j * A)
        tol = 100.0 * zero_tol * np.max(np.abs(w))
        small = np.abs(w) < tol
        pos = (w > 0) & ~small
        nzero = int(np.sum(small)) // 2
        om = np.concatenate([np.zeros(nzero), w[pos]])
        q = Z[nk:, pos] / (1j * w[pos])
        V = np.concatenate([np.zeros((nk, nzero), dtype=complex), Phi @ q], axis=1)
        V = V / np.maximum(np.linalg.norm(V, axis=0), 1e-300)
    order = np.argsort(om)
    om, V = om[order], V[:, order]
    if omega_max is not None:
        sel = om < omega_max
        om, V = om[sel], V[:, sel]
    if return_vectors:
        return om, T @ V
    return om


class FESystemFRF:
    """Damped, gyroscopic finite-element bogie-track system for direct FRFs.

    The independent counterpart of :class:`bogietrack.analysis.ModalModel`: FE
    wheelsets (bending and torsion) in the same frame and mean-track
    attachments, with the same physical damping (Voigt ``e K_beam``,
    ``tau K_torsion``, bearing damping, suspension and track dampers,
    linearised longitudinal creep ``F_11 (w' + r_0 theta')`` at the wheels)
    and the gyroscopic couples at ``Omega``; the receptance is the direct
    solution of ``[K - omega^2 M + j omega (C + G)] x = f`` (no modes).

    Parameters
    ----------
    bogie, track : Bogie, Track
    v0 : float
        Train speed (m/s).
    Omega : float, optional
        Spin (rad/s), default ``v0 / r0``.
    h_max : float
        Bending element length (m); torsion elements ``h_max / 4``.
    creep : bool
        Include the creep damping.
    """

    def __init__(self, bogie, track, *, v0=V0, Omega=None, h_max=0.05, creep=True):
        from ..bogie import BogieModel
        from ..analysis import creep_damping_coefficient, discrete_damping
        from ..defaults import WHEEL_RINGS
        from ..track import TrackModel

        Om = v0 / bogie.wheel.radius if Omega is None else float(Omega)
        bm = BogieModel(bogie, track)
        fe = WheelsetFE(bogie.wheelset, h_max=h_max)
        comps = (fe.bending(Om), fe.bending(Om))
        asm = bm.bending_assembly(Om, components=comps)
        Kb, Mb, Gb = asm.matrices()
        tm = TrackModel(track, half_wheelbase=bogie.frame.half_wheelbase, v0=v0)
        Cb = discrete_damping(asm, bm.wheelset, bogie, tm)
        ws = bogie.wheelset
        for name, c in zip(("ws1", "ws2"), comps):
            s = asm.component_slice(name)
            Cb[s, s] += ws.bending_viscosity * c.K_beam
        tor = fe.torsion()
        Kt, Mt, _ = tor.matrices()
        Ct = ws.torsion_viscosity * Kt
        for box in ("box0", "box1"):
            i = tor.dof_index(f"theta@{box}")
            Ct[i, i] += ws.axle_box.bearing_damping
        nb, nt = asm.ndof, tor.ndof
        n = nb + 2 * nt
        K, M, C, G = (np.zeros((n, n)) for _ in range(4))
        K[:nb, :nb], M[:nb, :nb], C[:nb, :nb], G[:nb, :nb] = Kb, Mb, Cb, Gb
        for o in (nb, nb + nt):
            sl = slice(o, o + nt)
            K[sl, sl], M[sl, sl], C[sl, sl] = Kt, Mt, Ct
        self.asm, self.torsion, self.nb, self.nt = asm, tor, nb, nt
        F11 = creep_damping_coefficient(bogie, track, v0) if creep else 0.0
        r0 = bogie.wheel.radius
        for w in WHEEL_RINGS.values():
            name, lab = w.split("/")
            c = np.zeros(n)
            c[self.index(f"{name}/w@{lab}")] = 1.0
            c[self.index(f"{name}/theta@{lab}")] = r0
            C += F11 * np.outer(c, c)
        self.K, self.M, self.C, self.G = K, M, C, G

    def index(self, ref):
        """Global index of ``"ws1/u@wheel0"``, ``"track/z3L_1"``, ``"ws2/theta@box1"``..."""
        comp, key = ref.split("/", 1)
        if key.startswith("theta@"):
            o = self.nb + (0 if comp == "ws1" else self.nt)
            return o + self.torsion.dof_index(key)
        return self.asm.dof_index(ref)

    def receptance(self, freqs, force, response):
        """Direct complex receptance, same arguments as :meth:`bogietrack.analysis.ModalModel.receptance`.

        Parameters
        ----------
        freqs : array_like
            Frequencies (Hz).
        force : dict
            ``{ref: amplitude}``.
        response : dict or sequence of dict
            Output combinations.

        Returns
        -------
        ndarray, complex
        """
        f = np.atleast_1d(np.asarray(freqs, dtype=float))
        n = self.K.shape[0]
        h = np.zeros(n)
        for ref, a in force.items():
            h[self.index(ref)] += a
        single = isinstance(response, dict)
        outs = []
        for r in ([response] if single else response):
            e = np.zeros(n)
            for ref, a in r.items():
                e[self.index(ref)] += a
            outs.append(e)
        outs = np.array(outs)
        X = np.empty((len(outs), f.size), dtype=complex)
        for k, fk in enumerate(f):
            w = 2 * math.pi * fk
            x = np.linalg.solve(self.K - w * w * self.M + 1j * w * (self.C + self.G), h)
            X[:, k] = outs @ x
        return X[0] if single else X
