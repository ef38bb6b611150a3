"""The 26-DOF parametric track: two coupled "dynamic cushions", (2.1), (2.2), (3.3).

Topology (see ``docs/model.md`` for the reasons):

* Vertical, per cushion ``l`` and side ``s`` in {L, R}: body 1ls (half of the
  sleeper with its participating ballast, mass ``m1/2``) on a ground spring
  ``k1/2`` (dashpot ``d1/2``); body 2ls (rail at pad level, ``m2``) on the pad
  ``k2, d2``; body 3ls (rail at the contact point, ``m3``) on ``k3, d3`` (rail
  bending between the sleepers).  6 DOF per cushion, ordered
  ``[z3L, z2L, z1L, z1R, z2R, z3R]`` as in (3.5).
* Lateral, per cushion: body 1 (sleeper, ``m1``, ``k1`` to ground) common to
  both rails; per side bodies 2s, 3s translating (``m2, m3``; ``k2`` from body 1,
  ``k3`` from body 2) and the rail roll 4s about S (inertia ``m4``, stiffness
  ``k4``), with the translating bodies displaced by ``y + s0*y4``, so that the
  kinetic energy is that of (2.1) and of the APPENDIX (gamma_L).  7 DOF per
  cushion, ordered ``[y4L, y3L, y2L, y1, y2R, y3R, y4R]`` as in (3.6)_1.
* Couplings between cushion 1 and 2: ``k_cy`` between the z2 bodies of each side,
  ``k_cl`` between the y2 bodies, ``k_ct`` between the roll coordinates y4.

The 26 coordinates are ``[vertical cushion 1 (6), vertical cushion 2 (6),
lateral cushion 1 (7), lateral cushion 2 (7)]``; :data:`DOF_NAMES` names them.
The rail-head lateral displacement at side s is ``y3s + s0*y4s``, vertical
``z3s``.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .._validation import ParameterError, check_number
from ..params import Cushion, LateralCushion, Track, VerticalCushion

__all__ = [
    "DOF_NAMES", "VERTICAL_NAMES", "LATERAL_NAMES", "sleeper_phase_shift",
    "passing_weight", "interpolate", "vertical_cushion_matrices",
    "lateral_cushion_matrices", "TrackModel", "symmetric_matrices", "symmetric_receptance",
]

#: Coordinates of one vertical cushion, in the order of (3.5): bodies 3, 2, 1 of the
#: left rail, then 1, 2, 3 of the right rail.
VERTICAL_NAMES = ("z3L", "z2L", "z1L", "z1R", "z2R", "z3R")
#: Coordinates of one lateral cushion, in the order of (3.6)_1: rail roll 4 and bodies
#: 3, 2 of the left rail, the sleeper 1, bodies 2, 3 and roll 4 of the right rail.
LATERAL_NAMES = ("y4L", "y3L", "y2L", "y1", "y2R", "y3R", "y4R")
#: The 26 track coordinates ``name_c`` (cushion ``c`` = 1, 2): vertical cushion 1, vertical
#: cushion 2, lateral cushion 1, lateral cushion 2 -- the rows of :meth:`TrackModel.matrices`.
DOF_NAMES = tuple(
    [f"{n}_{c}" for c in (1, 2) for n in VERTICAL_NAMES]
    + [f"{n}_{c}" for c in (1, 2) for n in LATERAL_NAMES]
)
_NV, _NL = len(VERTICAL_NAMES), len(LATERAL_NAMES)


def _idx(name):
    return DOF_NAMES.index(name)


# --------------------------------------------------------------------------- (2.2)
def sleeper_phase_shift(half_wheelbase, sleeper_spacing, v0):
    """Time shifts of the two cushions, Delta t_1 and Delta t_2 of (2.2).

    ``Delta t_1 = -(2b - entier(2b/l_s) l_s) / (2 v0)``, ``Delta t_2 = -Delta t_1``.

    Parameters
    ----------
    half_wheelbase : float
        b (m).
    sleeper_spacing : float
        l_s (m).
    v0 : float
        Train speed (m/s).

    Returns
    -------
    tuple of float
        (Delta t_1, Delta t_2) in s.
    """
    b = check_number("half_wheelbase", half_wheelbase, low=0, low_open=True)
    ls = check_number("sleeper_spacing", sleeper_spacing, low=0, low_open=True)
    v = check_number("v0", v0, low=0, low_open=True)
    rem = 2 * b - np.floor(2 * b / ls) * ls
    dt1 = -rem / (2 * v)
    return dt1, -dt1


def passing_weight(t, v0, sleeper_spacing, dt=0.0):
    """Weight lambda(t) in [0, 1] of the over-sleeper set in (2.2).

    ``p(t) = p_b + lambda(t) (p_s - p_b)`` with
    ``lambda = 1/2 + 1/2 [cos x + (1 - cos 2x)/4]``, ``x = 2 pi v0 (t - dt)/l_s``;
    lambda = 1 over a sleeper and 0 at mid-span, monotone in between.

    Parameters
    ----------
    t : float or array_like
        Time (s).
    v0 : float
        Train speed (m/s).
    sleeper_spacing : float
        l_s (m).
    dt : float
        The cushion's shift Delta t_l (s).

    Returns
    -------
    numpy.ndarray or float
    """
    x = 2 * np.pi * v0 * (np.asarray(t, dtype=float) - dt) / sleeper_spacing
    lam = 0.5 + 0.5 * (np.cos(x) + 0.25 * (1.0 - np.cos(2 * x)))
    return lam if np.ndim(lam) else float(lam)


def interpolate(p_s, p_b, lam):
    """Parameter set ``p_b + lam (p_s - p_b)`` of (2.2) for two cushion dataclasses.

    Parameters
    ----------
    p_s, p_b : VerticalCushion or LateralCushion
        Over-sleeper and between-sleeper sets.
    lam : float
        Weight from :func:`passing_weight`; 0.5 gives the mean set of (3.5),
        (3.6)_1 (the "first components of the sums" in (2.2)).

    Returns
    -------
    same type as ``p_s``
    """
    vals = {f.name: getattr(p_b, f.name) + lam * (getattr(p_s, f.name) - getattr(p_b, f.name))
            for f in dataclasses.fields(p_s)}
    return type(p_s)(**vals)


# --------------------------------------------------------------------------- cushions
def _spring(K, i, j, k):
    """Add a spring k between coordinates i and j (j = None: to ground)."""
    K[i, i] += k
    if j is not None:
        K[j, j] += k
        K[i, j] -= k
        K[j, i] -= k


def vertical_cushion_matrices(c: VerticalCushion):
    """Mass, damping and stiffness of one vertical cushion (6 DOF, (2.1) with t = V).

    Parameters
    ----------
    c : VerticalCushion

    Returns
    -------
    M, D, K : numpy.ndarray
        6 x 6, coordinates :data:`VERTICAL_NAMES`.
    """
    M = np.diag([c.m3, c.m2, c.m1 / 2, c.m1 / 2, c.m2, c.m3])
    D = np.zeros((_NV, _NV))
    K = np.zeros((_NV, _NV))
    for A, s1, s2, s3 in ((K, c.k1, c.k2, c.k3), (D, c.d1, c.d2, c.d3)):
        for z3, z2, z1 in ((0, 1, 2), (5, 4, 3)):
            _spring(A, z1, None, s1 / 2)
            _spring(A, z1, z2, s2)
            _spring(A, z2, z3, s3)
    return M, D, K


def lateral_cushion_matrices(c: LateralCushion, s0: float):
    """Mass, damping and stiffness of one lateral cushion (7 DOF, (2.1) with t = L).

    The translating bodies 2s, 3s move by ``y + s0*y4s``; their kinetic energy is
    ``m/2 (ydot + s0*y4dot)^2`` as in (2.1) and the APPENDIX.

    Parameters
    ----------
    c : LateralCushion
    s0 : float
        Radius of inertia of the rail section about the foot, S (m).

    Returns
    -------
    M, D, K : numpy.ndarray
        7 x 7, coordinates :data:`LATERAL_NAMES`.
    """
    M = np.zeros((_NL, _NL))
    M[3, 3] = c.m1
    for y4, y3, y2 in ((0, 1, 2), (6, 5, 4)):
        for y, m in ((y2, c.m2), (y3, c.m3)):
            M[y, y] += m
            M[y, y4] += m * s0
            M[y4, y] += m * s0
            M[y4, y4] += m * s0**2
        M[y4, y4] += c.m4
    D = np.zeros((_NL, _NL))
    K = np.zeros((_NL, _NL))
    for A, s1, s2, s3, s4 in ((K, c.k1, c.k2, c.k3, c.k4), (D, c.d1, c.d2, c.d3, c.d4)):
        _spring(A, 3, None, s1)
        for y4, y3, y2 in ((0, 1, 2), (6, 5, 4)):
            _spring(A, 3, y2, s2)
            _spring(A, y2, y3, s3)
            _spring(A, y4, None, s4)
    return M, D, K


# --------------------------------------------------------------------------- model
class TrackModel:
    """The 26-DOF parametric track of (3.3) built from a :class:`bogietrack.params.Track`.

    Parameters
    ----------
    track : Track
        Track parameters (``bogietrack.presets.track(name)``).
    half_wheelbase : float, optional
        b of the bogie (m); needed for the cushion shift of (2.2).
    v0 : float, optional
        Train speed (m/s); needed for time-dependent matrices.

    Examples
    --------
    >>> from bogietrack import presets
    >>> tm = TrackModel(presets.track("hard"), half_wheelbase=1.25, v0=55.6)
    >>> M, D, K = tm.matrices(0.0)
    >>> M.shape
    (26, 26)
    """

    n_dof = len(DOF_NAMES)

    def __init__(self, track: Track, half_wheelbase: float | None = None, v0: float | None = None):
        if not isinstance(track, Track):
            raise ParameterError("track", type(track).__name__, "must be a bogietrack Track")
        self.track = track
        self.half_wheelbase = half_wheelbase
        self.v0 = v0

    # -- parameter sets
    def cushion_sets(self, lam_vertical, lam_lateral=None):
        """Vertical and lateral parameter sets for weights lambda (1 = over sleeper)."""
        c: Cushion = self.track.cushion
        lam_lateral = lam_vertical if lam_lateral is None else lam_lateral
        return (interpolate(c.vertical_over_sleeper, c.vertical_between_sleepers, lam_vertical),
                interpolate(c.lateral_over_sleeper, c.lateral_between_sleepers, lam_lateral))

    def _position_weight(self, position):
        table = {"over_sleeper": 1.0, "s": 1.0, "between_sleepers": 0.0, "b": 0.0, "mean": 0.5}
        if isinstance(position, str):
            if position not in table:
                raise ParameterError("position", position,
                                     "must be 'over_sleeper', 'between_sleepers', 'mean' or a weight in [0, 1]")
            return table[position]
        return check_number("position", position, low=0.0, high=1.0)

    def weights(self, t):
        """lambda_1(t), lambda_2(t) of the two cushions, (2.2)."""
        if self.half_wheelbase is None or self.v0 is None:
            raise ParameterError("half_wheelbase/v0", (self.half_wheelbase, self.v0),
                                 "both are needed for time-dependent track matrices")
        dt1, dt2 = sleeper_phase_shift(self.half_wheelbase, self.track.sleeper_spacing, self.v0)
        ls = self.track.sleeper_spacing
        return passing_weight(t, self.v0, ls, dt1), passing_weight(t, self.v0, ls, dt2)

    # -- assembled matrices
    def assemble(self, lam1, lam2, couple=True):
        """M, D, K (26 x 26) for cushion weights lam1, lam2 in [0, 1]."""
        n = self.n_dof
        M, D, K = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
        s0 = self.track.s0
        for c, lam in enumerate((lam1, lam2)):
            vc, lc = self.cushion_sets(lam)
            iv = slice(c * _NV, (c + 1) * _NV)
            il = slice(2 * _NV + c * _NL, 2 * _NV + (c + 1) * _NL)
            for A, B in zip((M, D, K), vertical_cushion_matrices(vc)):
                A[iv, iv] += B
            for A, B in zip((M, D, K), lateral_cushion_matrices(lc, s0)):
                A[il, il] += B
        if couple:
            cp = self.track.coupling
            for side in "LR":
                _spring(K, _idx(f"z2{side}_1"), _idx(f"z2{side}_2"), cp.k_cy)
                _spring(K, _idx(f"y2{side}_1"), _idx(f"y2{side}_2"), cp.k_cl)
                _spring(K, _idx(f"y4{side}_1"), _idx(f"y4{side}_2"), cp.k_ct)
        return M, D, K

    def matrices(self, t):
        """M_T(t), D_T(t), K_T(t) of (3.3) at time t (s), parameters by (2.2)."""
        lam1, lam2 = self.weights(t)
        return self.assemble(lam1, lam2)

    def mean_matrices(self):
        """Mean matrices of (3.5), (3.6)_1: the parameters (p_s + p_b)/2.

        The paper takes "the first components of the sums in (2.2)", i.e.
        (p_s + p_b)/2, not the time average (5 p_s + 3 p_b)/8 of (2.2).
        """
        return self.assemble(0.5, 0.5)

    def vertical_indices(self):
        """Indices of the 12 vertical coordinates in the 26-vector."""
        return np.arange(0, 2 * _NV)

    def lateral_indices(self):
        """Indices of the 14 lateral coordinates in the 26-vector."""
        return np.arange(2 * _NV, 2 * _NV + 2 * _NL)

    # -- load vectors
    def _head_load(self, direction, cushions):
        """Generalised force vectors for unit rail-head forces on both rails."""
        if direction not in ("vertical", "lateral"):
            raise ParameterError("direction", direction, "must be 'vertical' or 'lateral'")
        if cushions not in ("one", "both"):
            raise ParameterError("cushions", cushions, "must be 'one' or 'both'")
        f = np.zeros(self.n_dof)
        which = (1,) if cushions == "one" else (1, 2)
        for c in which:
            for side in "LR":
                if direction == "vertical":
                    f[_idx(f"z3{side}_{c}")] += 1.0
                else:
                    f[_idx(f"y3{side}_{c}")] += 1.0
                    f[_idx(f"y4{side}_{c}")] += self.track.s0
        return f

    def _system(self, position, direction, cushions, lock_roll):
        lam = self._position_weight(position)
        M, D, K = self.assemble(lam, lam, couple=(cushions == "both"))
        f = self._head_load(direction, cushions)
        idx = self.vertical_indices() if direction == "vertical" else self.lateral_indices()
        if cushions == "one":
            idx = idx[: len(idx) // 2]
        if lock_roll and direction == "lateral":
            roll = {_idx(n) for n in DOF_NAMES if n.startswith("y4")}
            idx = np.array([i for i in idx if i not in roll])
        sub = np.ix_(idx, idx)
        return M[sub], D[sub], K[sub], f[idx]

    def receptance(self, freqs, direction="vertical", position="over_sleeper", cushions="one",
                   lock_roll=False):
        """Rail-head receptance under a wheel (m/N), complex.

        Both rails of the loaded cushion(s) get the same unit force (the
        symmetric "double rail" of Sec. 2); the result is the rail-head
        displacement of rail L of cushion 1 per newton.

        Parameters
        ----------
        freqs : array_like
            Frequencies in Hz, 0 to 1300.
        direction : {"vertical", "lateral"}
        position : {"over_sleeper", "between_sleepers", "mean"} or float
            Parameter set of (2.2), or the weight lambda in [0, 1].
        cushions : {"one", "both"}
            One cushion alone (couplings removed) or both loaded in phase.
        lock_roll : bool
            Lateral only: hold the rail roll y4 at zero (for comparison with a
            reference model without rail roll).

        Returns
        -------
        numpy.ndarray
            Complex receptance, shape of ``freqs``.
        """
        fr = check_number("freqs", freqs, low=0.0, high=1300.0)
        M, D, K, f = self._system(position, direction, cushions, lock_roll)
        w = 2 * np.pi * np.atleast_1d(fr)
        Z = K[None] + 1j * w[:, None, None] * D[None] - (w**2)[:, None, None] * M[None]
        x = np.linalg.solve(Z, np.broadcast_to(f, (len(w), len(f)))[..., None])[..., 0]
        out = x @ f / 2.0 if cushions == "one" else x @ f / 4.0
        # by symmetry each loaded rail head moves the same; the average is that head
        return out if np.ndim(fr) else out[0]

    def transfer_receptance(self, freqs, direction="vertical", position="over_sleeper",
                            lock_roll=False):
        """Receptance (m/N) from the rail heads of cushion 1 to those of cushion 2.

        Unit force on both rail heads of cushion 1; the result is the rail-head
        displacement of rail L of cushion 2 (coupled cushions, both at
        ``position``).
        """
        fr = check_number("freqs", freqs, low=0.0, high=1300.0)
        lam = self._position_weight(position)
        M, D, K = self.assemble(lam, lam, couple=True)
        f1 = self._head_load(direction, "one")
        f2 = self._head_load(direction, "both") - f1
        idx = self.vertical_indices() if direction == "vertical" else self.lateral_indices()
        if lock_roll and direction == "lateral":
            idx = np.array([i for i in idx if not DOF_NAMES[i].startswith("y4")])
        sub = np.ix_(idx, idx)
        w = 2 * np.pi * np.atleast_1d(fr)
        Z = K[sub][None] + 1j * w[:, None, None] * D[sub][None] - (w**2)[:, None, None] * M[sub][None]
        x = np.linalg.solve(Z, np.broadcast_to(f1[idx], (len(w), len(idx)))[..., None])[..., 0]
        out = x @ f2[idx] / 2.0
        return out if np.ndim(fr) else out[0]

    def static_stiffness(self, direction="vertical", position="mean", cushions="one", lock_roll=False):
        """Static rail-head stiffness (N/m) under a wheel: 1 / receptance(0)."""
        return float(1.0 / self.receptance(0.0, direction, position, cushions, lock_roll).real)

    def natural_frequencies(self, direction="vertical", position="mean", cushions="one",
                            lock_roll=False):
        """Undamped natural frequencies (Hz) and mode shapes, ascending.

        Returns
        -------
        f : numpy.ndarray
        modes : numpy.ndarray
            Columns mass-normalised (``modes.T @ M @ modes = I``).
        names : list of str
            Coordinate names of the rows.
        """
        import scipy.linalg as sla

        lam = self._position_weight(position)
        M, _, K = self.assemble(lam, lam, couple=(cushions == "both"))
        idx = self.vertical_indices() if direction == "vertical" else self.lateral_indices()
        if direction not in ("vertical", "lateral"):
            raise ParameterError("direction", direction, "must be 'vertical' or 'lateral'")
        if cushions == "one":
            idx = idx[: len(idx) // 2]
        if lock_roll and direction == "lateral":
            idx = np.array([i for i in idx if not DOF_NAMES[i].startswith("y4")])
        sub = np.ix_(idx, idx)
        w2, V = sla.eigh(K[sub], M[sub])
        return np.sqrt(np.clip(w2, 0, None)) / (2 * np.pi), V, [DOF_NAMES[i] for i in idx]

    def symmetric_modes(self, direction="vertical", position="mean", lock_roll=True):
        """The symmetric cushion modes of (2.1): frequencies and energies.

        Both rails move alike (the identification assumption of Sec. 2); the
        reduced coordinates are ``a1..a3`` (and ``a4``, the roll, for lateral
        without ``lock_roll``).  Energies are per rail for an eigenvector
        normalised to a unit rail-head displacement, so that they compare with
        a drive-point modal fit of a measured or reference receptance.

        Returns
        -------
        dict
            ``{"f_hz", "kinetic", "potential", "dissipation"}``: arrays over the
            modes; energies in J per (m of rail-head amplitude)^2, the kinetic and
            dissipation energies at the natural frequency as in (2.1).
        """
        import scipy.linalg as sla

        lam = self._position_weight(position)
        vc, lc = self.cushion_sets(lam)
        M, D, K, head = symmetric_matrices(vc if direction == "vertical" else lc, self.track.s0,
                                           lock_roll)
        w2, V = sla.eigh(K, M)
        V = V / (head @ V)
        w = np.sqrt(w2)
        diag = lambda A: np.einsum("im,ij,jm->m", V, A, V)  # noqa: E731
        return {"f_hz": w / (2 * np.pi),
                "kinetic": w2 * diag(M) / 2.0,
                "potential": diag(K) / 2.0,
                "dissipation": w2 * diag(D) / 2.0}


def symmetric_matrices(c, s0=0.0, lock_roll=True):
    """Reduced matrices of one cushion with both rails moving alike, per rail.

    Coordinates ``a1, a2, a3`` (``a4`` roll for a lateral cushion unless
    ``lock_roll``) of (2.1); the matrices are those of the whole cushion divided
    by two (per rail), so that ``head @ solve(K + j w D - w^2 M, head)`` is the
    rail-head receptance of one rail when both rails carry the same force.

    Parameters
    ----------
    c : VerticalCushion or LateralCushion
    s0 : float
        Lever of the rail roll (lateral only), m.
    lock_roll : bool
        Lateral only: drop the roll coordinate.

    Returns
    -------
    M, D, K : numpy.ndarray
    head : numpy.ndarray
        Rail-head displacement per unit of each coordinate.
    """
    if isinstance(c, VerticalCushion):
        M = np.diag([c.m1, 2 * c.m2, 2 * c.m3])
        K, D = np.zeros((3, 3)), np.zeros((3, 3))
        for A, p in ((K, (c.k1, c.k2, c.k3)), (D, (c.d1, c.d2, c.d3))):
            _spring(A, 0, None, p[0])
            _spring(A, 0, 1, 2 * p[1])
            _spring(A, 1, 2, 2 * p[2])
        head = np.array([0.0, 0.0, 1.0])
    else:
        M = np.zeros((4, 4))
        M[0, 0] = c.m1
        for y, m in ((1, c.m2), (2, c.m3)):
            M[y, y] += 2 * m
            M[y, 3] += 2 * m * s0
            M[3, y] += 2 * m * s0
            M[3, 3] += 2 * m * s0**2
        M[3, 3] += 2 * c.m4
        K, D = np.zeros((4, 4)), np.zeros((4, 4))
        for A, p in ((K, (c.k1, c.k2, c.k3, c.k4)), (D, (c.d1, c.d2, c.d3, c.d4))):
            _spring(A, 0, None, p[0])
            _spring(A, 0, 1, 2 * p[1])
            _spring(A, 1, 2, 2 * p[2])
            _spring(A, 3, None, 2 * p[3])
        head = np.array([0.0, 0.0, 1.0, s0])
        if lock_roll:
            M, K, D, head = M[:3, :3], K[:3, :3], D[:3, :3], head[:3]
    return M / 2.0, D / 2.0, K / 2.0, head


def symmetric_receptance(c, freqs, s0=0.0, lock_roll=True):
    """Rail-head receptance (m/N) of one cushion, both rails loaded alike.

    Equal to :meth:`TrackModel.receptance` for one cushion (tested); used where
    speed matters (identification).

    Parameters
    ----------
    c : VerticalCushion or LateralCushion
    freqs : array_like
        Frequencies (Hz).
    s0 : float
        Roll lever (m), lateral only.
    lock_roll : bool
        Lateral only: hold the roll.

    Returns
    -------
    numpy.ndarray
        Complex receptance (m/N).
    """
    M, D, K, head = symmetric_matrices(c, s0, lock_roll)
    w = 2 * np.pi * np.atleast_1d(np.asarray(freqs, dtype=float))
    Z = K[None] + 1j * w[:, None, None] * D[None] - (w**2)[:, None, None] * M[None]
    x = np.linalg.solve(Z, np.broadcast_to(head, (len(w), len(head)))[..., None])[..., 0]
    return x @ head
