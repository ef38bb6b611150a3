"""Assembly of the dynamic stiffness of Sec. 3.1: components (wheelset members, FE
models) coupled by discrete attachments ``K_d - omega^2 M_d + j omega G_d`` (axle boxes,
suspension, frame, the mean track through the Hertz springs, (3.4), (3.5)).

The exact members (uniform axle segments, Euler-Bernoulli bending and St-Venant
torsion) are in :mod:`bogietrack.wheelset`; the components supply them to the
assembly.  Its natural frequencies are counted and found by the Wittrick-Williams
search of this subpackage (:func:`bogietrack.numerics.find_roots`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from .._validation import ParameterError
from ._wittrick_williams import WWCount, find_roots

__all__ = ["DiscreteAttachment", "Assembly"]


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
            for idx, a in zip(self.attachment_indices, self.attachments):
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
        Ka, Ma, Ga = self._attachment_matrices()
        K += Ka
        M += Ma
        if Ga is not None:
            G += Ga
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
