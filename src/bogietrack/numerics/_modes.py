"""Natural modes of an :class:`bogietrack.numerics.Assembly`: vectors, normalisation,
orthogonality (APPENDIX of the paper) and whirl classification.

The mode vectors are null vectors of the exact dynamic stiffness at the roots
found by :func:`bogietrack.numerics.find_roots`; the continuous eigenfunctions are
evaluated by the components (e.g. :meth:`bogietrack.wheelset.WheelsetModel.bending_shape`).
Normalisation: ``gamma_m^2 = 1`` (1 kg in bending, 1 kg m^2 in torsion).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg

__all__ = ["Mode", "compute_modes", "modal_matrices", "gyroscopic_orthogonality", "mass_gram_schmidt",
           "finish_vector", "ModeData", "gyroscopic_matrix", "whirl_sense"]


@dataclass
class Mode:
    """One natural mode of an :class:`~bogietrack.numerics.Assembly`.

    Attributes
    ----------
    omega : float
        Natural circular frequency (rad/s).
    vector : ndarray
        Global DOF vector, normalised to ``gamma^2 = 1`` (kg for bending,
        kg m^2 for torsion; see docs/wheelset.md) and phased so that its
        largest component is real positive.
    gamma2 : float
        ``gamma_m^2`` of the vector before normalisation (unit-norm vector).
    multiplicity : int
        Size of the cluster of equal frequencies the mode belongs to.
    whirl : str or None
        ``"forward"``/``"backward"`` for Omega != 0 (orbit sense of the nodes
        relative to the spin), ``None`` otherwise.
    """

    omega: float
    vector: np.ndarray
    gamma2: float
    multiplicity: int = 1
    whirl: str | None = None

    @property
    def hz(self):
        """Natural frequency in Hz."""
        return self.omega / (2 * math.pi)


class ModeData:
    """Cached quadrature samples and discrete matrices for fast mass/stiffness products.

    Parameters
    ----------
    assembly : Assembly
        The assembly whose mode vectors are multiplied.
    """

    def __init__(self, assembly):
        self.asm = assembly
        self.cache = {}
        M = np.zeros((assembly.ndof, assembly.ndof))
        K = np.zeros_like(M)
        self.cont = []
        for name, c in assembly.components.items():
            s = assembly.component_slice(name)
            if hasattr(c, "quadrature"):
                md, kd = c.discrete_matrices()
                M[s, s] += md
                K[s, s] += kd
                self.cont.append((s, c))
            else:                                  # FE components: matrices only
                k, m, _ = c.matrices()
                M[s, s] += m
                K[s, s] += k
        for idx, a in zip(assembly.attachment_indices, assembly.attachments):
            M[np.ix_(idx, idx)] += a.M
            K[np.ix_(idx, idx)] += a.K
        self.M, self.K = M, K

    def quad(self, x, w, key):
        if key is None or key not in self.cache:
            q = [c.quadrature(x[s], w) for s, c in self.cont]
            mv = np.concatenate([a for a, _ in q]) if q else np.zeros(0)
            sv = np.concatenate([b for _, b in q]) if q else np.zeros(0)
            if key is None:
                return mv, sv
            self.cache[key] = (mv, sv)
        return self.cache[key]

    def products(self, xa, wa, xb, wb, ka=None, kb=None):
        ma, sa = self.quad(xa, wa, ka)
        mb, sb = self.quad(xb, wb, kb)
        xc = np.conj(xa)
        return np.conj(ma) @ mb + xc @ self.M @ xb, np.conj(sa) @ sb + xc @ self.K @ xb


def _products(assembly, xa, wa, xb, wb):
    """Mass and stiffness products of two global vectors (components + attachments)."""
    return ModeData(assembly).products(xa, wa, xb, wb)


def gyroscopic_matrix(assembly):
    """Assembled discrete gyroscopic matrix ``G`` of an assembly (components and attachments).

    Parameters
    ----------
    assembly : Assembly

    Returns
    -------
    numpy.ndarray (ndof, ndof)
    """
    G = np.zeros((assembly.ndof, assembly.ndof))
    for name, c in assembly.components.items():
        s = assembly.component_slice(name)
        G[s, s] += c.gyroscopic()
    for idx, a in zip(assembly.attachment_indices, assembly.attachments):
        if a.G is not None:
            G[np.ix_(idx, idx)] += a.G
    return G


def whirl_sense(assembly, x):
    """Orbit sense of a mode: sum over the wheelset nodes of ``m Im(U conj(W))`` times sign(Omega).

    Parameters
    ----------
    assembly : Assembly
    x : numpy.ndarray
        Complex mode vector.

    Returns
    -------
    float
        ``> 0``: forward whirl (u turns towards w with the spin), ``< 0``: backward.
    """
    tot = 0.0
    for name, c in assembly.components.items():
        if getattr(c, "Omega", 0.0) == 0.0 or not hasattr(c, "model"):
            continue
        s = assembly.component_slice(name)
        xc = x[s]
        Md = c.model.bending_M_discrete
        n = len(c.model.nodes)
        U, W = xc[0:4 * n:4], xc[2:4 * n:4]
        me = np.array([mm.rhoA * mm.L for mm in c.model.members])
        mu = np.diag(Md)[0:4 * n:4] + 0.5 * np.concatenate([me, [0.0]]) \
            + 0.5 * np.concatenate([[0.0], me])
        tot += np.sign(c.Omega) * np.sum(mu * np.imag(U * np.conj(W)))
    if tot == 0.0:
        return None
    return "forward" if tot > 0 else "backward"


def mass_gram_schmidt(md, X, w):
    """Mass-orthogonalise the columns of ``X`` (modes of one multiple root ``w``).

    Parameters
    ----------
    md : ModeData
        Continuous mass/stiffness products of the assembly.
    X : ndarray (ndof, m)
        Null vectors; changed in place and returned.
    w : float
        The root (rad/s).

    Returns
    -------
    ndarray
    """
    for a in range(X.shape[1]):
        for b in range(a):
            pab = md.products(X[:, b], w, X[:, a], w)[0]
            pbb = md.products(X[:, b], w, X[:, b], w)[0]
            X[:, a] = X[:, a] - pab / pbb * X[:, b]
    return X


def finish_vector(md, x, w, spinning, normalise=True):
    """Fix the phase of a mode vector (largest entry real positive) and normalise it.

    Parameters
    ----------
    md : ModeData
    x : ndarray
        Mode vector.
    w : float
        Its root (rad/s).
    spinning : bool
        Keep the complex vector (Omega != 0); otherwise its real part.
    normalise : bool
        Scale to ``gamma_m^2 = 1``.

    Returns
    -------
    x : ndarray
    gamma2 : float
        ``gamma_m^2`` before normalisation.
    """
    j = int(np.argmax(np.abs(x)))
    x = x * (np.abs(x[j]) / x[j])
    if not spinning:
        x = np.real(x)
    g2 = float(np.real(md.products(x, w, x, w)[0]))
    if normalise:
        x = x / math.sqrt(g2)
    return x, g2


def compute_modes(assembly, roots, normalise=True):
    """Mode vectors for the roots of :func:`bogietrack.numerics.find_roots`.

    Each vector is a null vector of ``D(omega)``; within a cluster of equal
    frequencies the basis is made plane-pure (u or w dominated) where possible
    and orthonormalised with the mass product.  With ``normalise`` the vectors
    are scaled to ``gamma^2 = 1`` (APPENDIX).

    Parameters
    ----------
    assembly : bogietrack.numerics.Assembly
        The system whose roots were found.
    roots : bogietrack.numerics.RootResult
        Output of :func:`bogietrack.numerics.find_roots`.
    normalise : bool
        Scale to ``gamma_m^2 = 1``.

    Returns
    -------
    list of Mode
    """
    modes = []
    G = gyroscopic_matrix(assembly)
    spinning = np.any(G != 0)
    md_ = ModeData(assembly)
    for w, m in roots.clusters():
        X = assembly.null_vectors(w, m)
        if m > 1:
            plane = np.concatenate([c.plane for c in assembly.components.values()]
                                   + [np.zeros(assembly.ndof - sum(c.ndof for c in
                                                                    assembly.components.values()))])
            P = np.conj(X.T) @ (np.abs(plane > 0)[:, None] * X)
            _, R = scipy.linalg.eigh(P, np.conj(X.T) @ X)
            X = X @ R
            X = mass_gram_schmidt(md_, X, w)
        for a in range(m):
            x, g2 = finish_vector(md_, X[:, a], w, spinning, normalise)
            modes.append(Mode(w, x, g2, m, whirl_sense(assembly, x) if spinning else None))
    return modes


def modal_matrices(assembly, modes):
    """Modal mass and stiffness matrices ``M_mn``, ``K_mn`` from the eigenfunctions.

    At Omega = 0 the orthogonality of the APPENDIX makes both diagonal, with
    ``M_mm = gamma_m^2`` and ``K_mm = omega_m^2 gamma_m^2``.

    Parameters
    ----------
    assembly : bogietrack.numerics.Assembly
    modes : list of Mode

    Returns
    -------
    M, K : ndarray
        Real for real (Omega = 0) modes, complex Hermitian otherwise.
    """
    n = len(modes)
    Mm = np.zeros((n, n), dtype=complex)
    Km = np.zeros_like(Mm)
    md_ = ModeData(assembly)
    for a in range(n):
        for b in range(a, n):
            m, k = md_.products(modes[a].vector, modes[a].omega,
                                modes[b].vector, modes[b].omega, a, b)
            Mm[a, b], Km[a, b] = m, k
            Mm[b, a], Km[b, a] = np.conj(m), np.conj(k)
    if all(not np.iscomplexobj(md.vector) for md in modes):
        return Mm.real, Km.real
    return Mm, Km


def gyroscopic_orthogonality(assembly, modes):
    """Orthogonality matrices of the spinning (Omega != 0) modes.

    For two modes of ``(K - omega^2 M + j omega G) x = 0`` with ``omega_m != omega_n``
    (Hermitian ``D``):

    ``A_nm = x_n^H [(omega_m + omega_n) M - j G] x_m = 0`` and
    ``B_nm = x_n^H [K + omega_m omega_n M] x_m = 0``,

    with the continuous mass/stiffness products of the eigenfunctions.  The
    diagonal ``A_mm = -d(x^H D x)/d omega > 0`` is the positive "gyroscopic modal
    mass" that makes every W-W crossing downward (docs/wheelset.md).

    Parameters
    ----------
    assembly : bogietrack.numerics.Assembly
    modes : list of Mode

    Returns
    -------
    A, B : ndarray (complex)
    """
    G = gyroscopic_matrix(assembly)
    n = len(modes)
    A = np.zeros((n, n), dtype=complex)
    B = np.zeros_like(A)
    md_ = ModeData(assembly)
    for a in range(n):
        for b in range(n):
            xa, xb = modes[a].vector, modes[b].vector
            m, k = md_.products(xa, modes[a].omega, xb, modes[b].omega, a, b)
            A[a, b] = (modes[a].omega + modes[b].omega) * m - 1j * (np.conj(xa) @ G @ xb)
            B[a, b] = k + modes[a].omega * modes[b].omega * m
    return A, B
