"""Assembly of discrete attachments and the Wittrick-Williams root search used for
the natural vibrations of Sec. 3.1.

The natural bending and torsional vibrations of the wheelset axles (3.7)-(3.9)
are computed with the *exact dynamic-stiffness* method instead of the raw
coefficient determinant ``det C(omega) = 0`` of (3.9).  The exact members
(uniform axle segments, Euler-Bernoulli bending and St-Venant torsion) are in
:mod:`bogietrack.wheelset` (the components supply them to the assembly).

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
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.optimize

from .._validation import ParameterError, check_number

__all__ = [
    "negative_count", "WWCount", "DiscreteAttachment", "Assembly", "find_roots", "RootResult",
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
    A = np.asarray(A)
    herm = np.iscomplexobj(A)
    _, B, _ = scipy.linalg.ldl(A, lower=True, hermitian=herm, check_finite=False)
    n = B.shape[0]
    neg, i = 0, 0
    while i < n:
        if i + 1 < n and B[i + 1, i] != 0:
            a, b, c = B[i, i].real, B[i + 1, i], B[i + 1, i + 1].real
            det = a * c - abs(b) ** 2
            if det < 0:
                neg += 1
            elif a + c < 0:
                neg += 2
            i += 2
        else:
            neg += B[i, i].real < 0
            i += 1
    return int(neg)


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
    * ``matrices() -> (K, M, G)`` (finite-element components, :mod:`bogietrack.verification`).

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
        self.offsets = {}
        n = 0
        for name, c in self.components.items():
            if "/" in name:
                raise ParameterError("component name", name, "must not contain '/'")
            self.offsets[name] = n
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
        self.attachment_indices = [np.array([self.dof_index(r) for r in a.dofs] +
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
        return self.offsets[comp] + self.components[comp].dof_index(key)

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
        o = self.offsets[name]
        return slice(o, o + self.components[name].ndof)

    # -- exact dynamic stiffness
    def dynamic_stiffness(self, omega):
        """Assembled ``D(omega)`` (real symmetric or complex Hermitian)."""
        blocks = [c.dynamic_stiffness(omega) for c in self.components.values()]
        atts = [a.dynamic_stiffness(omega) for a in self.attachments]
        cplx = any(np.iscomplexobj(b) for b in blocks + atts)
        D = np.zeros((self.ndof, self.ndof), dtype=complex if cplx else float)
        for (name, c), B in zip(self.components.items(), blocks):
            s = self.component_slice(name)
            D[s, s] += B
        for idx, B in zip(self.attachment_indices, atts):
            D[np.ix_(idx, idx)] += B
        return D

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
        for idx, a in zip(self.attachment_indices, self.attachments):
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


def find_roots(system, omega_max, omega_min=None, rtol=1e-12, cluster_rtol=1e-9,
               pole_band=1e-7):
    """Find every natural frequency of ``system`` in ``(omega_min, omega_max)``.

    Algorithm: Wittrick-Williams count ``J = J0 + s{D}`` (``system.count``) at
    the interval ends; intervals are bisected until they contain no member pole
    (``J0(a) = J0(b)``).  In such an interval with ``n = J(b) - J(a)`` roots the
    ascending eigenvalues ``e_k(omega)`` of the scaled ``D`` are continuous and,
    because every zero crossing is downward (docs/wheelset.md), ``e_{s(a)+i}``
    is negative exactly after the (i+1)-th root: each of these ``n`` functions
    has one sign change in ``[a, b]`` and is solved with Brent's method.  Close
    roots (in-/anti-phase pairs) and exact doubles (u/w at Omega = 0) are thus
    found to full precision; roots closer than ``cluster_rtol`` are merged and
    reported with their multiplicity.  No root can be missed and no member pole
    can be reported as a root, because the count is exact.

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

    def J(w):
        if w not in cache:
            nev[0] += 1
            cache[w] = system.count(w)
        return cache[w]

    s = system.scaling()

    def crossing(w, k):
        nev[0] += 1
        D = system.dynamic_stiffness(w) * s[:, None] * s[None, :]
        return scipy.linalg.eigh(D, eigvals_only=True, subset_by_index=[k, k])[0]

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
            k = na - j0a
            for i in range(n):
                if crossing(a, k + i) > 0 > crossing(b, k + i):
                    r = scipy.optimize.brentq(crossing, a, b, args=(k + i,), xtol=rtol * a,
                                              rtol=4 * np.finfo(float).eps, maxiter=200)
                else:
                    r = bisect_count(a, b, na + i + 1)
                roots.append(r)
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
