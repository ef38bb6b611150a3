"""Assembly of discrete attachments and the Wittrick-Williams root search used for
the natural vibrations of Sec. 3.1.

The natural bending and torsional vibrations of the wheelset axles (3.7)-(3.9)
are computed with the *exact dynamic-stiffness* method instead of the raw
coefficient determinant ``det C(omega) = 0`` of (3.9).  The exact members
(uniform axle segments, Euler-Bernoulli bending and St-Venant torsion) are in
:mod:`bogietrack.members`; their names are re-exported here, so
``from bogietrack.eigen import bending_member_stiffness`` keeps working.

Natural frequencies are counted with the Wittrick-Williams theorem

    J(omega) = J0(omega) + s{D(omega)},

``J0`` = number of clamped-clamped member natural frequencies below omega,
``s`` = number of negative eigenvalues of the assembled (Hermitian) dynamic
stiffness ``D``; see ``docs/wheelset.md`` for the proof that it also holds for the
gyroscopic (Omega != 0) Hermitian matrices of the rotating wheelset.

Public objects
--------------
negative_count
    inertia (number of negative eigenvalues) of a Hermitian matrix via LDL^H.
DiscreteAttachment, Assembly
    generic coupling of components (wheelsets, FE models) with discrete blocks
    ``K_d - omega^2 M_d + j omega G_d``.
find_roots
    bisection on the W-W count plus Brent refinement on the crossing eigenvalue.
bending_member_stiffness, torsion_member_stiffness, bending_member_pole_factor,
bending_member_clamped_count, torsion_member_clamped_count, bending_shape_matrix,
torsion_shape_matrix
    re-exported from :mod:`bogietrack.members`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg
from scipy.linalg.lapack import _compute_lwork

from .errors import ParameterError, check_number
from .threads import limited
from .members import (bending_member_clamped_count, bending_member_pole_factor,
                      bending_member_stiffness, bending_members_shape_matrices,
                      bending_members_stiffness, bending_shape_matrix,
                      torsion_member_clamped_count, torsion_member_stiffness,
                      torsion_shape_matrix)

__all__ = [
    "bending_member_stiffness", "bending_member_clamped_count", "bending_shape_matrix",
    "bending_member_pole_factor", "bending_members_stiffness", "bending_members_shape_matrices",
    "torsion_member_stiffness", "torsion_member_clamped_count", "torsion_shape_matrix",
    "negative_count", "DiscreteAttachment", "Assembly", "find_roots", "RootResult",
]

# ----------------------------------------------------------------------------- inertia
def negative_count(A):
    """Number of negative eigenvalues of a Hermitian matrix (Sylvester inertia).

    Uses the Bunch-Kaufman factorisation ``A = L B L^H`` of
    :func:`scipy.linalg.ldl`; ``B`` is block diagonal with 1x1 and 2x2 blocks
    whose eigenvalues are counted.

    Parameters
    ----------
    A : array_like, shape (n, n)
        Real symmetric or complex Hermitian matrix.

    Returns
    -------
    int
    """
    return inertia_and_determinant(A)[0]


_LWORK = {}
_GUESS_BAND = 2e-3   # relative half-width of the first brackets around guessed roots


def inertia_and_determinant(A):
    """Negative count and determinant of a Hermitian matrix from one LDL^H factorisation.

    The Bunch-Kaufman factorisation ``A = P L B L^H P^T`` (LAPACK ``?sytrf`` /
    ``?hetrf``, lower, the routines and workspace of :func:`scipy.linalg.ldl`)
    gives the inertia from the 1x1 and 2x2 blocks of ``B`` (Sylvester) and
    ``det A = det B``.

    Parameters
    ----------
    A : array_like, shape (n, n)
        Real symmetric or complex Hermitian matrix.

    Returns
    -------
    negative : int
        Number of negative eigenvalues.
    sign : float
        Sign of ``det A`` (0 if singular).
    logabs : float
        ``log |det A|`` (``-inf`` if singular).
    """
    A = np.asarray(A)
    herm = np.iscomplexobj(A)
    name = "hetrf" if herm else "sytrf"
    n = A.shape[0]
    key = (name, A.dtype.char, n)
    solver, solver_lwork = scipy.linalg.get_lapack_funcs((name, name + "_lwork"), (A,))
    if key not in _LWORK:
        _LWORK[key] = _compute_lwork(solver_lwork, n, lower=1)
    ldu, piv, info = solver(A, lwork=_LWORK[key], lower=1, overwrite_a=0)
    if info < 0:
        raise ValueError(f"{name.upper()} exited with the internal error code {info}")
    d = ldu.diagonal().real.tolist()
    sub = ldu.diagonal(-1).tolist()
    piv = piv.tolist()
    neg, sign, logabs, i = 0, 1.0, 0.0, 0
    while i < n:
        if i + 1 < n and piv[i] < 0 and piv[i] == piv[i + 1]:
            a, c = d[i], d[i + 1]
            det = a * c - abs(sub[i]) ** 2
            if det < 0:
                neg += 1
            elif a + c < 0:
                neg += 2
            i += 2
        else:
            det = d[i]
            neg += det < 0
            i += 1
        if det == 0.0:
            sign, logabs = 0.0, -math.inf
        elif sign != 0.0:
            sign = -sign if det < 0 else sign
            logabs += math.log(abs(det))
    return int(neg), sign, logabs


# ----------------------------------------------------------------------------- assembly
@dataclass
class DiscreteAttachment:
    """A discrete subsystem ``K_d - omega^2 M_d + j omega G_d`` coupled to named DOFs.

    The block acts on the vector ``[x_c ; x_e]`` where ``x_c`` are DOFs of the
    components of an :class:`Assembly` (given by reference strings
    ``"component/key"``, e.g. ``"ws1/u@box0"``) and ``x_e`` are ``n_extra`` new DOFs
    owned by the attachment (e.g. the frame coordinates, the track masses).

    Parameters
    ----------
    name : str
        Unique name; its extra DOFs are referenced as ``"name/<extra_name>"``.
    dofs : sequence of str
        References of the connected component DOFs (may be empty).
    K, M : array_like, shape (m, m)
        Real symmetric stiffness and mass, ``m = len(dofs) + n_extra``; ``M``
        defaults to zero.
    G : array_like, shape (m, m), optional
        Real skew-symmetric gyroscopic matrix (already multiplied by the spin).
    extra : sequence of str
        Names of the extra DOFs.
    """

    name: str
    dofs: tuple
    K: np.ndarray
    M: np.ndarray | None = None
    G: np.ndarray | None = None
    extra: tuple = ()

    def __post_init__(self):
        self.dofs = tuple(self.dofs)
        self.extra = tuple(self.extra)
        m = len(self.dofs) + len(self.extra)
        self.K = np.asarray(self.K, dtype=float)
        self.M = np.zeros((m, m)) if self.M is None else np.asarray(self.M, dtype=float)
        self.G = None if self.G is None else np.asarray(self.G, dtype=float)
        for nm, A in (("K", self.K), ("M", self.M)):
            if A.shape != (m, m):
                raise ParameterError(f"{self.name}.{nm}", A.shape, f"must be {m}x{m}")
            if not np.allclose(A, A.T, rtol=1e-12, atol=0):
                raise ParameterError(f"{self.name}.{nm}", "non-symmetric", "must be symmetric")
        if self.G is not None:
            if self.G.shape != (m, m) or not np.allclose(self.G, -self.G.T, rtol=1e-12, atol=0):
                raise ParameterError(f"{self.name}.G", self.G.shape, f"must be skew {m}x{m}")

    def dynamic_stiffness(self, omega):
        """``K_d - omega^2 M_d (+ j omega G_d)``."""
        D = self.K - omega * omega * self.M
        if self.G is not None:
            D = D + 1j * omega * self.G
        return D


class WWCount:
    """Wittrick-Williams counting for anything with ``dynamic_stiffness`` and ``clamped_count``.

    Shared by :class:`Assembly` and the symmetry blocks of
    :mod:`bogietrack.bogie`; the subclass sets ``self._scale = None``.
    """

    def scaling(self):
        """Diagonal congruence scaling (does not change the inertia) for conditioning."""
        if self._scale is None:
            d = np.abs(np.diag(self.dynamic_stiffness(0.0)).real)
            d[d == 0] = 1.0
            self._scale = 1.0 / np.sqrt(d)
        return self._scale

    def count(self, omega):
        """Wittrick-Williams count ``J(omega) = J0 + s{D}`` of natural frequencies below omega.

        Parameters
        ----------
        omega : float
            Trial circular frequency (rad/s).

        Returns
        -------
        int
        """
        s = self.scaling()
        D = self.dynamic_stiffness(omega) * s[:, None] * s[None, :]
        return self.clamped_count(omega) + negative_count(D)


class Assembly(WWCount):
    """Global Hermitian dynamic stiffness of components plus discrete attachments.

    A *component* is any object with ``ndof``, ``dof_index(key) -> int``,
    ``dof_names`` and either

    * ``dynamic_stiffness(omega)`` and ``clamped_count(omega)`` (exact
      dynamic-stiffness components, e.g. ``WheelsetModel.bending(Omega)``), or
    * ``matrices() -> (K, M, G)`` (finite-element components, :mod:`bogietrack.fem`).

    Global DOF order: components in insertion order, then the extra DOFs of the
    attachments in insertion order.

    Parameters
    ----------
    components : dict
        ``name -> component``.
    attachments : sequence of DiscreteAttachment
    """

    def __init__(self, components, attachments=()):
        self.components = dict(components)
        self.attachments = list(attachments)
        self._offset = {}
        n = 0
        for name, c in self.components.items():
            if "/" in name:
                raise ParameterError("component name", name, "must not contain '/'")
            self._offset[name] = n
            n += c.ndof
        self._extra = {}
        for a in self.attachments:
            for e in a.extra:
                key = f"{a.name}/{e}"
                if key in self._extra:
                    raise ParameterError("attachment extra DOF", key, "duplicate")
                self._extra[key] = n
                n += 1
        self.ndof = n
        self._att_idx = [np.array([self.dof_index(r) for r in a.dofs] +
                                  [self._extra[f"{a.name}/{e}"] for e in a.extra], dtype=int)
                         for a in self.attachments]
        self._scale = None

    # -- dof bookkeeping
    def dof_index(self, ref):
        """Global index of ``"component/key"`` or ``"attachment/extra"``."""
        if ref in self._extra:
            return self._extra[ref]
        try:
            comp, key = ref.split("/", 1)
        except (AttributeError, ValueError):
            raise ParameterError("dof reference", ref, "must be 'component/key'") from None
        if comp not in self.components:
            raise ParameterError("dof reference", ref, f"unknown component {comp!r}")
        return self._offset[comp] + self.components[comp].dof_index(key)

    @property
    def dof_names(self):
        """Global DOF names, ``"component/name"``."""
        names = []
        for cname, c in self.components.items():
            names += [f"{cname}/{d}" for d in c.dof_names]
        names += list(self._extra)
        return names

    def component_slice(self, name):
        """Slice of the global vector belonging to one component."""
        o = self._offset[name]
        return slice(o, o + self.components[name].ndof)

    # -- exact dynamic stiffness
    def dynamic_stiffness(self, omega):
        """Assembled ``D(omega)`` (real symmetric or complex Hermitian)."""
        parts = self.dynamic_stiffness_parts(omega)
        if parts is not None:
            R, G = parts
            return R if G is None else R + (1j * omega) * G
        blocks = [c.dynamic_stiffness(omega) for c in self.components.values()]
        Ka, Ma, Ga = self._attachment_matrices()
        D = Ka - (omega * omega) * Ma
        if Ga is not None:
            D = D + (1j * omega) * Ga
        if any(np.iscomplexobj(b) for b in blocks) and not np.iscomplexobj(D):
            D = D.astype(complex)
        for (name, c), B in zip(self.components.items(), blocks):
            s = self.component_slice(name)
            D[s, s] += B
        return D

    def dynamic_stiffness_parts(self, omega):
        """``D(omega) = R(omega) + j omega G`` with real ``R`` and constant real skew ``G``.

        Available when every component provides ``gyroscopic()`` (its ``Omega G``)
        and a real dynamic stiffness without it (``real_dynamic_stiffness(omega)``,
        or ``dynamic_stiffness`` when that is real); the imaginary part is then
        linear in ``omega`` and assembled once.

        Returns
        -------
        (R, G) or None
            ``G`` is None for a real ``D``; None when a component does not
            support the split.
        """
        if getattr(self, "_gyro_total", None) is None:
            G = self._attachment_matrices()[2]
            G = np.zeros((self.ndof, self.ndof)) if G is None else G.copy()
            cplx = self._attachment_matrices()[2] is not None
            for name, c in self.components.items():
                if not hasattr(c, "gyroscopic"):
                    self._gyro_total = (False, None)
                    return None
                s = self.component_slice(name)
                G[s, s] += c.gyroscopic()
                cplx = cplx or np.iscomplexobj(c.dynamic_stiffness(1.0))
            self._gyro_total = (True, G if cplx else None)
        ok, G = self._gyro_total
        if not ok:
            return None
        Ka, Ma, _ = self._attachment_matrices()
        R = Ka - (omega * omega) * Ma
        for name, c in self.components.items():
            f = getattr(c, "real_dynamic_stiffness", None)
            B = f(omega) if f is not None else c.dynamic_stiffness(omega)
            if np.iscomplexobj(B):
                self._gyro_total = (False, None)
                return None
            s = self.component_slice(name)
            R[s, s] += B
        return R, G

    def _attachment_matrices(self):
        """``(K, M, G)`` of all attachments on the global DOFs (``G`` None if absent), cached.

        The attachments are linear in ``omega`` (``K - omega^2 M + j omega G``), so
        they are summed once instead of at every trial frequency.
        """
        if getattr(self, "_att_mats", None) is None:
            K = np.zeros((self.ndof, self.ndof))
            M, G = np.zeros_like(K), np.zeros_like(K)
            for idx, a in zip(self._att_idx, self.attachments):
                ix = np.ix_(idx, idx)
                K[ix] += a.K
                M[ix] += a.M
                if a.G is not None:
                    G[ix] += a.G
            gyro = any(a.G is not None for a in self.attachments)
            self._att_mats = (K, M, G if gyro else None)
        return self._att_mats

    def clamped_count(self, omega):
        """``J0(omega)``: sum over the components (attachments are discrete)."""
        return int(sum(c.clamped_count(omega) for c in self.components.values()))


    def pole_free_determinant(self, omega):
        """Pole-free characteristic function ``f(omega) = det(S D S) prod_e Delta_e(omega)``.

        ``Delta_e`` is the clamped-clamped characteristic function of member e
        (``1 - cos(lam) cosh(lam)``, scaled by ``2 exp(-lam)``, per bending plane;
        ``sin(lam)`` in torsion), supplied by the components as
        ``pole_factor(omega) -> (sign, log|.|)``.  Up to a factor that does not
        vanish, ``f`` is ``det C(omega)`` of (3.9) (docs/wheelset.md); it is
        continuous and real, and changes sign at every simple natural frequency.

        Returns
        -------
        sign : float
        logabs : float
        """
        sc = self.scaling()
        sgn, logabs = np.linalg.slogdet(self.dynamic_stiffness(omega) * sc[:, None] * sc[None, :])
        sgn = float(np.real(sgn))
        for c in self.components.values():
            if hasattr(c, "pole_factor"):
                ps, pl = c.pole_factor(omega)
                sgn, logabs = sgn * ps, logabs + pl
        return sgn, logabs

    # -- finite-element route
    def matrices(self):
        """Assembled ``(K, M, G)`` when every component provides ``matrices()``."""
        K = np.zeros((self.ndof, self.ndof))
        M = np.zeros_like(K)
        G = np.zeros_like(K)
        for name, c in self.components.items():
            s = self.component_slice(name)
            k, m, g = c.matrices()
            K[s, s] += k
            M[s, s] += m
            if g is not None:
                G[s, s] += g
        for idx, a in zip(self._att_idx, self.attachments):
            ix = np.ix_(idx, idx)
            K[ix] += a.K
            M[ix] += a.M
            if a.G is not None:
                G[ix] += a.G
        return K, M, G

    # -- roots and modes
    def natural_frequencies(self, omega_max, omega_min=None, rtol=1e-12):
        """All natural frequencies in ``(omega_min, omega_max)`` (rad/s), see :func:`find_roots`."""
        return find_roots(self, omega_max, omega_min=omega_min, rtol=rtol)

    def blocks(self):
        """Index sets of the decoupled blocks of ``D`` (exact structural zeros).

        Found from the sparsity pattern of ``D`` at two unrelated frequencies;
        e.g. the u and w planes at Omega = 0 when no attachment couples them.
        Used to compute null vectors block by block, so that exactly decoupled
        modes with close frequencies are not mixed by round-off.
        """
        if getattr(self, "_blocks", None) is None:
            w0 = 1.0
            pat = (np.abs(self.dynamic_stiffness(w0)) + np.abs(self.dynamic_stiffness(w0 * 7.389))) > 0
            import scipy.sparse.csgraph as csg
            ncomp, lab = csg.connected_components(pat, directed=False)
            self._blocks = [np.where(lab == c)[0] for c in range(ncomp)]
        return self._blocks

    def null_vectors(self, omega, multiplicity=1):
        """Unit null vector(s) of ``D(omega)`` at a natural frequency (global DOFs).

        Returns array (ndof, multiplicity): eigenvectors of the scaled ``D`` for
        the ``multiplicity`` eigenvalues of smallest modulus (searched block by
        block, see :meth:`blocks`), unscaled and normalised to unit norm.
        """
        s = self.scaling()
        D = self.dynamic_stiffness(omega) * s[:, None] * s[None, :]
        cand = []
        for idx in self.blocks():
            w, V = scipy.linalg.eigh(D[np.ix_(idx, idx)])
            for k in np.argsort(np.abs(w))[:multiplicity]:
                x = np.zeros(self.ndof, dtype=V.dtype)
                x[idx] = V[:, k]
                cand.append((abs(w[k]), x))
        cand.sort(key=lambda t: t[0])
        X = np.array([c[1] for c in cand[:multiplicity]]).T * s[:, None]
        return X / np.linalg.norm(X, axis=0)


# ----------------------------------------------------------------------------- roots
@dataclass
class RootResult:
    """Natural frequencies found by :func:`find_roots`.

    Attributes
    ----------
    omega : ndarray
        Natural circular frequencies (rad/s), ascending, repeated by multiplicity.
    multiplicity : ndarray of int
        Multiplicity of each entry's cluster (1 for simple roots, 2 for doubles).
    count_below : int
        ``J(omega_min)``: frequencies in ``[0, omega_min]`` (rigid-body modes,
        nutation modes below the range), not listed.
    count_total : int
        ``J(omega_max)``; ``count_total - count_below == len(omega)``.
    evaluations : int
        Number of W-W counts and eigenvalue evaluations used.
    """

    omega: np.ndarray
    multiplicity: np.ndarray
    count_below: int
    count_total: int
    evaluations: int = 0
    omega_min: float = 0.0
    omega_max: float = 0.0

    @property
    def hz(self):
        """Natural frequencies in Hz."""
        return self.omega / (2 * math.pi)


def _brent(f, xa, xb, fa, fb, xtol, rtol, maxiter):
    """Brent's root finder on ``[xa, xb]`` with the end values ``fa, fb`` already known.

    The algorithm and the stopping rule of :func:`scipy.optimize.brentq` (the
    same steps for the same bracket); taking the end values avoids two
    evaluations per root when the bracket comes from earlier samples.

    Parameters
    ----------
    f : callable
        ``f(x) -> float``.
    xa, xb : float
        Bracket, ``fa`` and ``fb`` of opposite sign (or one of them zero).
    fa, fb : float
        ``f(xa)``, ``f(xb)``.
    xtol, rtol : float
        The root is returned when the bracket is below ``xtol + rtol |x|``.
    maxiter : int
        Largest number of evaluations of ``f``.

    Returns
    -------
    float
    """
    xpre, xcur, fpre, fcur = float(xa), float(xb), float(fa), float(fb)
    if fpre == 0.0:
        return xpre
    if fcur == 0.0:
        return xcur
    if fpre * fcur > 0:
        raise ValueError("f(xa) and f(xb) must have opposite signs")
    xblk = fblk = spre = scur = 0.0
    for _ in range(maxiter):
        if fpre != 0.0 and fcur != 0.0 and (fpre < 0) != (fcur < 0):
            xblk, fblk = xpre, fpre
            spre = scur = xcur - xpre
        if abs(fblk) < abs(fcur):
            xpre, xcur, xblk = xcur, xblk, xcur
            fpre, fcur, fblk = fcur, fblk, fcur
        delta = 0.5 * (xtol + rtol * abs(xcur))
        sbis = 0.5 * (xblk - xcur)
        if fcur == 0.0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                stry = -fcur * (xcur - xpre) / (fcur - fpre)            # secant
            else:
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2.0 * abs(stry) < min(abs(spre), 3.0 * abs(sbis) - delta):
                spre, scur = scur, stry                                  # interpolation
            else:
                spre = scur = sbis                                      # bisection
        else:
            spre = scur = sbis
        xpre, fpre = xcur, fcur
        xcur += scur if abs(scur) > delta else (delta if sbis > 0 else -delta)
        fcur = f(xcur)
    raise RuntimeError(f"Brent's method did not converge in {maxiter} evaluations")


@limited
def find_roots(system, omega_max, omega_min=None, rtol=1e-12, cluster_rtol=1e-9,
               pole_band=1e-7, cluster_width=1e-3, guesses=None):
    """Find every natural frequency of ``system`` in ``(omega_min, omega_max)``.

    Algorithm: Wittrick-Williams count ``J = J0 + s{D}`` at the interval ends;
    intervals are bisected until they contain no member pole (``J0(a) = J0(b)``).
    In such an interval the count is bisected further until every root has an
    interval of its own; there the determinant of the scaled ``D`` (a smooth
    function without poles inside) changes sign exactly once and is solved with
    Brent's method.  Count and determinant come from the same LDL^H
    factorisation (:func:`inertia_and_determinant`).  Roots that stay together
    in an interval narrower than ``cluster_width`` (exact doubles, u/w at
    Omega = 0, and very close pairs) are solved on the ascending eigenvalues
    ``e_k(omega)`` of the scaled ``D`` instead: they are continuous and,
    because every zero crossing is downward (docs/wheelset.md), ``e_{s(a)+i}``
    is negative exactly after the (i+1)-th root, so each has one sign change.
    Roots closer than ``cluster_rtol`` are merged and reported with their
    multiplicity.  No root can be missed and no member pole can be reported as
    a root, because the count is exact; ``guesses`` only choose where the
    count is evaluated first.

    Parameters
    ----------
    system : Assembly-like
        Provides ``count(omega)``, ``clamped_count(omega)``,
        ``dynamic_stiffness(omega)`` and ``scaling()``.
    omega_max : float
        Upper end (rad/s).
    omega_min : float, optional
        Lower end (rad/s); default ``1e-4 omega_max``.
    rtol : float
        Relative tolerance of the refined roots.
    cluster_rtol : float
        Roots closer than this (relative) form one multiple root.
    pole_band : float
        Relative half-width of the band around a member pole (clamped-clamped
        member frequency) inside which roots are reported at the pole.  Roots
        there are counted exactly; they coincide with the pole when a member's
        clamped mode is a system mode (e.g. a uniform shaft cut into equal
        members), otherwise they are at most ``pole_band`` from it.
    cluster_width : float
        Relative width below which an interval that still holds several roots
        is solved on the eigenvalues instead of being bisected further.
    guesses : array_like, optional
        Expected roots (rad/s), e.g. those of a neighbouring spin in a Campbell
        diagram: the count is evaluated first at ``g (1 -+ guess_band)`` around
        each, which brackets a root that moved less than that tightly.  The
        result does not depend on them beyond the tolerance.

    Returns
    -------
    RootResult
    """
    omega_max = check_number("omega_max", omega_max, low=0.0, low_open=True)
    if omega_min is None:
        omega_min = 1e-4 * omega_max
    omega_min = check_number("omega_min", omega_min, low=0.0, low_open=True, high=omega_max,
                             high_open=True)
    nev = [0]
    cache = {}
    s = system.scaling()
    S = s[:, None] * s[None, :]

    def count_det(w):
        # J(w) and the sign and log|det| of the scaled D(w), one LDL^H factorisation
        if w not in cache:
            nev[0] += 1
            neg, sg, lg = inertia_and_determinant(system.dynamic_stiffness(w) * S)
            cache[w] = (system.clamped_count(w) + neg, sg, lg)
        return cache[w]

    def J(w):
        return count_det(w)[0]

    def window(w, lo, hi):
        # ascending eigenvalues lo..hi of the scaled D(w): one call gives the
        # crossing functions of all roots of the interval still to be refined
        nev[0] += 1
        return scipy.linalg.eigh(system.dynamic_stiffness(w) * S, eigvals_only=True,
                                 subset_by_index=[lo, hi], check_finite=False)

    def bisect_count(a, b, target):
        # fallback if the crossing eigenvalue does not bracket (never observed
        # outside a pole band): smallest omega with J(omega) >= target
        while b - a > rtol * b:
            m = 0.5 * (a + b)
            if J(m) >= target:
                b = m
            else:
                a = m
        return 0.5 * (a + b)

    def refine(a, b, na, k, n):
        # the n crossing functions e_{k+i}, i < n, of the pole-free interval [a, b]:
        # sample them all on a grid, then solve each one from its tightest sign
        # change with Brent's method; every sample also tightens the brackets of
        # the roots not yet solved
        pts = [a, b] + list(a + (b - a) * np.arange(1, n + 1) / (n + 1))
        samples = {w: window(w, k, k + n - 1) for w in pts}
        out = []
        for i in range(n):
            if not samples[a][i] > 0 > samples[b][i]:
                out.append(bisect_count(a, b, na + i + 1))
                continue
            lo, hi = a, b
            for w, e in samples.items():
                if e[i] > 0 and w > lo:
                    lo = w
                elif e[i] < 0 and w < hi:
                    hi = w

            def f(w, i=i):
                e = window(w, k + i, k + n - 1)
                samples[w] = np.concatenate([np.full(i, np.nan), e])
                return e[0]

            out.append(_brent(f, lo, hi, samples[lo][i], samples[hi][i], xtol=rtol * a,
                              rtol=4 * np.finfo(float).eps, maxiter=200))
        return out

    hints = np.sort(np.asarray([] if guesses is None else guesses, dtype=float).ravel())

    def isolate_and_solve(a, b, j0):
        # bisect with the exact count until every root has an interval of its own
        # (or a cluster of roots a relative cluster_width apart is left), then
        # solve the determinant of D, which changes sign once in such an interval
        # and has no kinks, by Brent's method; clusters by their eigenvalues
        out = []
        g = hints[(hints > a) & (hints < b)]
        cuts = np.concatenate([g * (1.0 - _GUESS_BAND), g * (1.0 + _GUESS_BAND)])
        cuts = np.unique(cuts[(cuts > a) & (cuts < b)])
        edges = [a] + cuts.tolist() + [b]
        stack = list(zip(edges[:-1], edges[1:]))[::-1]
        while stack:
            lo, hi = stack.pop()
            n = J(hi) - J(lo)
            if n == 0:
                continue
            if n == 1:
                (_, sl, ll), (_, sh, lh) = count_det(lo), count_det(hi)
                if sl * sh < 0:
                    ref = 0.5 * (ll + lh)

                    def f(w):
                        _, sg, lg = count_det(w)
                        return sg * math.exp(min(lg - ref, 700.0))

                    out.append(_brent(f, lo, hi, sl * math.exp(min(ll - ref, 700.0)),
                                      sh * math.exp(min(lh - ref, 700.0)),
                                      xtol=rtol * lo, rtol=4 * np.finfo(float).eps, maxiter=200))
                else:
                    out.append(bisect_count(lo, hi, J(hi)))
            elif hi - lo <= cluster_width * hi:
                out += refine(lo, hi, J(lo), J(lo) - j0, n)
            else:
                mid = 0.5 * (lo + hi)
                stack += [(mid, hi), (lo, mid)]
        return out

    roots = []
    stack = [(omega_min, omega_max)]
    while stack:
        a, b = stack.pop()
        na, nb = J(a), J(b)
        n = nb - na
        if n <= 0:
            continue
        j0a, j0b = system.clamped_count(a), system.clamped_count(b)
        if j0a == j0b:
            # no member pole in [a, b]: the sorted eigenvalue e_{s(a)+i} is continuous
            # and negative exactly after the (i+1)-th root -> one sign change each
            roots += isolate_and_solve(a, b, j0a)
            continue
        # locate the first member pole p in (a, b] from the analytic J0 (exact)
        lo, hi = a, b
        while hi - lo > 4 * np.finfo(float).eps * hi:
            mid = 0.5 * (lo + hi)
            if system.clamped_count(mid) > j0a:
                hi = mid
            else:
                lo = mid
        p = hi
        pl, ph = max(a, p * (1 - pole_band)), min(b, p * (1 + pole_band))
        # roots within the band around the pole: the count is exact there but the
        # eigenvalues of D are not; such roots (all nodes at rest in one member's
        # clamped mode, e.g. symmetric splits) are reported at the pole itself
        roots += [p] * (J(ph) - J(pl))
        stack += [(ph, b), (a, pl)]
    roots = np.sort(np.asarray(roots, dtype=float))
    # multiplicities: clusters of equal roots
    mult = np.ones(len(roots), dtype=int)
    i = 0
    while i < len(roots):
        j = i + 1
        while j < len(roots) and roots[j] - roots[i] <= cluster_rtol * roots[j]:
            j += 1
        mult[i:j] = j - i
        roots[i:j] = np.mean(roots[i:j])
        i = j
    return RootResult(roots, mult, J(omega_min), J(omega_max), nev[0], omega_min, omega_max)
