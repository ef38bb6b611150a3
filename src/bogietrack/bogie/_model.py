"""System-level natural vibrations of the bogie-track model, Sec. 3.1 and 4.1.

:class:`BogieModel` couples the two exact wheelset models
(:class:`bogietrack.wheelset.WheelsetModel`) with the rigid frame, the primary and
secondary suspensions (:func:`bogietrack.bogie.frame_attachment`) and the
mean vertical track of (3.5) (:class:`bogietrack.track.TrackModel`, 12 vertical
DOFs) through the mean Hertz stiffness ``k_C`` of (3.4)_5
(:func:`bogietrack.contact.hertz` at the static wheel load).  It solves

* the bending problem ``C(omega, Omega) D = 0`` of (3.9), with the boundary
  conditions (3.4) and the gyroscopic couples for ``Omega != 0``, as the
  equivalent exact dynamic-stiffness problem ``D(omega) x = 0`` (docs/wheelset.md),
* the torsion problem ``E(omega) F = 0`` ((3.4)_3, _8, _11) per wheelset and for
  the bogie (two uncoupled identical wheelsets: in-phase/anti-phase pairs),
* the lateral eigenproblems (3.6)_1 (track, 14 DOF) and (3.6)_2 (bogie) with
  :func:`scipy.linalg.eigh`.

Fore-aft symmetry.  The system is invariant under the exchange of the two
wheelsets (all their DOFs unchanged) with the frame pitch ``alpha_B`` reversed and
the two track cushions exchanged (the Hertz/primary couplings contain
``zeta_l b alpha_B`` with ``zeta_1 = -zeta_2``).  This signed permutation ``P``
commutes with ``D(omega, Omega)`` for every ``Omega`` (the gyroscopic couples
are inside each wheelset), so ``D`` splits exactly into the *in-phase*
(``P x = x``: wheelsets move alike, frame bounce/roll/longitudinal/yaw) and the
*anti-phase* (``P x = -x``: wheelsets opposite, frame pitch) blocks.  Each block
is searched with the Wittrick-Williams count (``J0`` of one wheelset per block),
so the close in-phase/anti-phase pairs of Sec. 4.1 are separated exactly and
their eigenvectors are exactly orthogonal.

Mode characters (Sec. 4.1) are recognised from the eigenvectors by
:func:`bogietrack.bogie.characterise`: kinetic-energy shares of frame, wheelsets and track,
vertical/horizontal plane share, rigid-body content of each wheelset (bounce,
roll, longitudinal, yaw) against its bending, the symmetry class, the sense of
the wheelset motion relative to the frame, and the whirl.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg

from ._assembly import TrackBlock, bogie_bending_assembly, lateral_bogie_modes
from ..contact import static_hertz
from ..numerics import Assembly, WWCount, find_roots
from .._progress import Reporter
from .._threads import limited
from .._validation import ParameterError, check_number
from ._characters import phase_align, characterise, describe
from ..numerics import Mode, finish_vector, mass_gram_schmidt
from ..numerics import gyroscopic_matrix, ModeData, whirl_sense
from ..params import Bogie, Track
from ..track import DOF_NAMES, TrackModel
from ..wheelset import WheelsetModel

__all__ = ["BogieModel", "NaturalMode", "SymmetryBlock", "vertical_track_block",
           "hertz_stiffness", "single_wheelset_modes"]

_FRAME = ("z", "x", "roll", "pitch", "yaw")
_CONTACT = ("z3L_1", "z3R_1", "z3L_2", "z3R_2")


# ----------------------------------------------------------------------------- inputs
def vertical_track_block(track, half_wheelbase=1.25):
    """Mean vertical track of (3.5) as a :class:`~bogietrack.bogie.TrackBlock`.

    Parameters
    ----------
    track : Track
        Track parameters (``bogietrack.presets.track(name)``).
    half_wheelbase : float
        b (m); cushion 1 lies under wheelset 1 (x = +b), cushion 2 under wheelset 2.

    Returns
    -------
    TrackBlock
        12 DOFs (``track.VERTICAL_NAMES`` of both cushions, z downwards), contact
        DOFs ``z3L_1, z3R_1, z3L_2, z3R_2`` (bodies 3lL, 3lR).
    """
    tm = TrackModel(track, half_wheelbase=half_wheelbase)
    M, _, K = tm.mean_matrices()
    iv = tm.vertical_indices()
    names = [DOF_NAMES[i] for i in iv]
    return TrackBlock(K[np.ix_(iv, iv)], M[np.ix_(iv, iv)], [names.index(n) for n in _CONTACT],
                      names)


def hertz_stiffness(bogie, track):
    """Mean vertical Hertz stiffness ``hat k_C`` of (3.5) at the static wheel load (N/m).

    Parameters
    ----------
    bogie : Bogie
        Supplies ``static_wheel_load`` and the rolling radius ``wheel.radius``.
    track : Track
        Supplies the rail head radius and the rail material (E, nu).

    Returns
    -------
    float
    """
    return float(static_hertz(bogie, track).stiffness)


# ----------------------------------------------------------------------------- symmetry
class SymmetryBlock(WWCount):
    """One symmetry class (in-phase or anti-phase) of a fore-aft symmetric assembly.

    ``D_c(omega) = Q^T D(omega) Q`` with ``Q`` the orthonormal basis of the
    eigenspace ``P x = sign x`` of the signed permutation ``P``.  Provides the
    interface of :func:`bogietrack.numerics.find_roots`.

    Parameters
    ----------
    assembly : Assembly
        The full assembly.
    Q : ndarray (ndof, n)
        Orthonormal basis of the class.
    j0_fraction : float
        Share of the assembly's clamped count ``J0`` belonging to this class (1/2).
    """

    def __init__(self, assembly, Q, j0_fraction=0.5):
        self.asm, self.Q, self.frac = assembly, Q, j0_fraction
        self._scale = None
        self.blocks = None

    def dynamic_stiffness(self, omega):
        """``Q^T D(omega) Q``."""
        pairs = self._pairs()
        if pairs is None:
            return self.Q.T @ self.asm.dynamic_stiffness(omega) @ self.Q
        parts = self.asm.dynamic_stiffness_parts(omega)
        if parts is None:
            return self._project(self.asm.dynamic_stiffness(omega))
        R, G = parts
        if G is None:
            return self._project(R)
        if getattr(self, "_G_proj", None) is None:
            self._G_proj = self._project(G)
        return self._project(R) + (1j * omega) * self._G_proj

    def _project(self, D):
        # every column of Q is a e_i + b e_j (the fore-aft bases): Q^T D Q by
        # four gathers instead of two dense products
        i, j, aa, ab, ba, bb = self._pairs()
        Di, Dj = D[i], D[j]
        return aa * Di[:, i] + ab * Di[:, j] + ba * Dj[:, i] + bb * Dj[:, j]

    def _pairs(self):
        """Gather indices and weights of ``Q[:, c] = a_c e_{i_c} + b_c e_{j_c}``, or None if Q is denser."""
        if getattr(self, "_pair_cache", None) is None:
            Q = np.asarray(self.Q)
            nz = Q != 0
            if Q.ndim != 2 or np.any(nz.sum(axis=0) > 2) or not np.all(nz.sum(axis=0) >= 1):
                self._pair_cache = (None,)
            else:
                i = np.argmax(nz, axis=0)
                j = Q.shape[0] - 1 - np.argmax(nz[::-1], axis=0)
                cols = np.arange(Q.shape[1])
                a = Q[i, cols]
                b = np.where(j != i, Q[j, cols], 0.0)
                self._pair_cache = (i, j, np.outer(a, a), np.outer(a, b), np.outer(b, a),
                                    np.outer(b, b))
        return None if len(self._pair_cache) == 1 else self._pair_cache

    def clamped_count(self, omega):
        """``J0`` of the class: half of the assembly's (one wheelset's members)."""
        j = self.asm.clamped_count(omega) * self.frac
        return int(round(j))


    def null_vectors(self, omega, multiplicity=1):
        """Null vectors of the class at a root, as full assembly vectors (unit norm)."""
        s = self.scaling()
        D = self.dynamic_stiffness(omega) * s[:, None] * s[None, :]
        if self.blocks is None:
            import scipy.sparse.csgraph as csg
            pat = (np.abs(self.dynamic_stiffness(1.0)) + np.abs(self.dynamic_stiffness(7.389))) > 0
            nc, lab = csg.connected_components(pat, directed=False)
            self.blocks = [np.where(lab == c)[0] for c in range(nc)]
        cand = []
        for idx in self.blocks:
            w, V = scipy.linalg.eigh(D[np.ix_(idx, idx)])
            for k in np.argsort(np.abs(w))[:multiplicity]:
                y = np.zeros(D.shape[0], dtype=V.dtype)
                y[idx] = V[:, k]
                cand.append((abs(w[k]), y))
        cand.sort(key=lambda t: t[0])
        Y = np.array([c[1] for c in cand[:multiplicity]]).T * s[:, None]
        X = self.Q @ Y
        return X / np.linalg.norm(X, axis=0)


def _fore_aft_bases(asm):
    """Orthonormal bases (Q_in, Q_anti) of the fore-aft symmetry of a bogie assembly."""
    n = asm.ndof
    names = asm.dof_names
    pos = {nm: i for i, nm in enumerate(names)}
    partner = np.arange(n)
    sign = np.ones(n)
    n1 = asm.components["ws1"].ndof
    o1, o2 = asm.offsets["ws1"], asm.offsets["ws2"]
    partner[o1:o1 + n1] = np.arange(o2, o2 + n1)
    partner[o2:o2 + n1] = np.arange(o1, o1 + n1)
    for nm, i in pos.items():
        if nm == "frame/pitch":
            sign[i] = -1.0
        elif nm.startswith("track/"):
            t = nm.split("/", 1)[1]
            if t.endswith("_1") or t.endswith("_2"):
                other = t[:-1] + ("2" if t.endswith("_1") else "1")
                partner[i] = pos[f"track/{other}"]
    cols = {+1: [], -1: []}
    done = np.zeros(n, dtype=bool)
    for i in range(n):
        if done[i]:
            continue
        j = partner[i]
        done[i] = done[j] = True
        if j == i:
            v = np.zeros(n)
            v[i] = 1.0
            cols[int(sign[i])].append(v)
        else:
            for c in (+1, -1):
                v = np.zeros(n)
                v[i], v[j] = 1.0 / math.sqrt(2), c * sign[i] / math.sqrt(2)
                cols[c].append(v)
    return np.array(cols[1]).T, np.array(cols[-1]).T


# ----------------------------------------------------------------------------- modes
@dataclass
class NaturalMode:
    """A natural mode of the bogie-track system with its recognised character.

    Attributes
    ----------
    f_hz : float
        Natural frequency (Hz).
    kind : str
        ``"bending"``, ``"torsion"``, ``"lateral_track"`` or ``"lateral_bogie"``.
    description : str
        Short description of the mode character (Sec. 4.1 wording).
    code : str
        Machine-readable character (e.g. ``"frame_bounce"``, ``"bending"``).
    symmetry : str or None
        ``"in-phase"``/``"anti-phase"`` between the wheelsets (bending, torsion of
        the bogie), ``"symmetric"``/``"antisymmetric"`` about the axle centre
        (torsion of a single wheelset).
    whirl : str or None
        ``"forward"``/``"backward"`` for Omega != 0 (bending).
    mode : Mode or None
        The eigenvector (normalised to ``gamma_m^2 = 1``, APPENDIX).
    features : dict
        The numbers the character was recognised from.
    """

    f_hz: float
    kind: str
    description: str
    code: str = ""
    symmetry: str | None = None
    whirl: str | None = None
    mode: Mode | None = field(default=None, repr=False)
    features: dict = field(default_factory=dict, repr=False)

    def to_dict(self):
        """JSON-able summary ``{"f_hz", "kind", "description", "code", ...}``."""
        d = {"f_hz": float(self.f_hz), "kind": self.kind, "description": self.description,
             "code": self.code, "symmetry": self.symmetry, "whirl": self.whirl}
        d.update({k: v for k, v in self.features.items() if isinstance(v, (int, float, str))})
        return d


def _whirl_or_planar(asm, x, tol=1e-3):
    """Whirl sense of :func:`bogietrack.numerics.whirl_sense`, or ``None`` for a (nearly) planar mode.

    A mode is planar when ``|sum m Im(U conj W)| < tol sum m (|U|^2 + |W|^2)/2`` over the
    wheelset nodes (orbit ellipses degenerate to lines, e.g. the rigid modes 1-9).
    """
    num = den = 0.0
    for name, c in asm.components.items():
        if not hasattr(c, "model"):
            continue
        xc = x[asm.component_slice(name)]
        n = len(c.model.nodes)
        U, W = xc[0:4 * n:4], xc[2:4 * n:4]
        num += float(np.sum(np.imag(U * np.conj(W))))
        den += 0.5 * float(np.sum(np.abs(U) ** 2 + np.abs(W) ** 2))
    if den == 0.0 or abs(num) < tol * den:
        return None
    return whirl_sense(asm, x)


def _modes_from_block(block, asm, roots, md):
    """Mode objects (gamma^2 = 1) for the roots of one symmetry block."""
    spinning = bool(np.any(gyroscopic_matrix(asm) != 0))
    out = []
    for w, m in roots.clusters():
        X = mass_gram_schmidt(md, block.null_vectors(w, m), w)
        for a in range(m):
            x, g2 = finish_vector(md, X[:, a], w, spinning)
            out.append(Mode(w, x, g2, m, _whirl_or_planar(asm, x) if spinning else None))
    return out


def _polish(modes, block, md):
    """Rayleigh-Ritz polish of the real (Omega = 0) modes of one symmetry block.

    Null vectors of the soft suspension modes carry a round-off admixture of
    neighbouring modes of the same block (the eigenvector error of ``D`` is
    ``eps ||D|| / gap``, up to 1e-7 below 10 Hz, where the rigid-body motion of
    the stiff axles cancels in ``D x``).  The modal mass and stiffness matrices
    of the modes, computed from their eigenfunctions (APPENDIX), are
    diagonalised within each sparsity block (``R^T M R = I``, ``R^T K R`` diagonal);
    ``R`` differs from the identity only by that admixture and the Ritz
    frequencies equal the W-W roots (asserted in tests/test_bogie.py).  The
    root ``omega`` of each mode is kept.
    """
    if len(modes) < 2:
        return modes
    groups = {}
    for k, m in enumerate(modes):
        nz = np.flatnonzero(np.abs(block.Q.T @ m.vector) > 0)
        key = next(i for i, b in enumerate(block.blocks) if np.isin(nz, b).all()) \
            if block.blocks is not None else 0
        groups.setdefault(key, []).append(k)
    out = list(modes)
    for idx in groups.values():
        if len(idx) < 2:
            continue
        n = len(idx)
        Mr, Kr = np.zeros((n, n)), np.zeros((n, n))
        for a in range(n):
            for b in range(a, n):
                ma, mb = modes[idx[a]], modes[idx[b]]
                mm, kk = md.products(ma.vector, ma.omega, mb.vector, mb.omega, (id(block), idx[a]),
                                     (id(block), idx[b]))
                Mr[a, b] = Mr[b, a] = float(np.real(mm))
                Kr[a, b] = Kr[b, a] = float(np.real(kk))
        lam, R = scipy.linalg.eigh(Kr, Mr)
        order = np.argsort(lam)
        R = R[:, order]
        # keep the assignment: column a belongs to mode a (R ~ identity)
        perm = np.argmax(np.abs(R), axis=0)
        if sorted(perm) != list(range(n)):
            continue
        X = np.array([modes[i].vector for i in idx]).T
        for c in range(n):
            a = int(perm[c])
            v = X @ R[:, c]
            v = v * np.sign(v[np.argmax(np.abs(v))])
            m0 = modes[idx[a]]
            out[idx[a]] = Mode(m0.omega, v, m0.gamma2, m0.multiplicity, m0.whirl)
        for i in idx:
            md.cache.pop((id(block), i), None)
    return out


def _whirl_rows(block, asm, roots, md):
    """``(omega, whirl)`` of the roots of one block, from the null vectors only.

    The whirl sense does not depend on the phase or the scale of a vector, so
    the normalisation of :func:`_modes_from_block` (quadrature products) is not
    needed; multiple roots are still mass-orthogonalised first.
    """
    spinning = bool(np.any(gyroscopic_matrix(asm) != 0))
    out = []
    for w, m in roots.clusters():
        X = block.null_vectors(w, m)
        if m > 1:
            X = mass_gram_schmidt(md, X, w)
        for a in range(m):
            x = X[:, a]
            j = int(np.argmax(np.abs(x)))
            x = x * (np.abs(x[j]) / x[j])
            out.append((w, _whirl_or_planar(asm, x) if spinning else None))
    return out


@limited
def _campbell_rows(model, Omegas, f_max, f_min, tick=None):
    """Rows ``[(f_hz, whirl, symmetry), ...]`` of the Campbell diagram for some spins.

    Module-level so that worker processes can run it; each spin after the
    first starts from the (linearly extrapolated) roots of the previous ones.
    ``tick(Omega)`` after each spin (in this process only).
    """
    rows, hist = [], []
    for Om in Omegas:
        guesses = None
        if len(hist) >= 2 and hist[-1][0] != hist[-2][0] and all(
                len(hist[-1][1][k]) == len(hist[-2][1][k]) for k in hist[-1][1]):
            (o1, r1), (o2, r2) = hist[-2], hist[-1]
            t = (Om - o2) / (o2 - o1)
            guesses = {k: r2[k] + t * (r2[k] - r1[k]) for k in r2}
        elif hist:
            guesses = hist[-1][1]
        asm, blocks = model.bending_roots(f_max, float(Om), f_min, guesses=guesses)
        md = ModeData(asm)
        row = []
        for label, (blk, roots) in blocks.items():
            for w, whirl in _whirl_rows(blk, asm, roots, md):
                row.append((w / (2 * math.pi), whirl, label))
        row.sort()
        rows.append(row)
        hist.append((float(Om), {k: r.omega for k, (_, r) in blocks.items()}))
        if tick is not None:
            tick(float(Om))
    return rows


class BogieModel:
    """The bogie-track system of Sec. 3.1 for the natural-vibration analyses.

    Parameters
    ----------
    bogie : Bogie
        ``bogietrack.presets.bogie(name)``.
    track : Track or None
        ``bogietrack.presets.track(name)``; ``None`` for a bogie without track
        (the wheels are then free in the vertical direction).
    box_positions : (float, float), optional
        Axle-box positions (m), default the axle ends ((3.4)_1, _9).

    Examples
    --------
    >>> import bogietrack as bt
    >>> from bogietrack.bogie import BogieModel
    >>> bm = BogieModel(bt.presets.bogie("25ANa"), bt.presets.track("hard"))
    >>> modes = bm.bending(30.0, Omega=120.8)
    >>> len(modes)
    9
    """

    def __init__(self, bogie, track=None, *, box_positions=None):
        if not isinstance(bogie, Bogie):
            raise ParameterError("bogie", type(bogie).__name__, "a bogietrack Bogie")
        if track is not None and not isinstance(track, Track):
            raise ParameterError("track", type(track).__name__, "a bogietrack Track or None")
        self.bogie, self.track = bogie, track
        self.wheelset = WheelsetModel(bogie.wheelset, box_positions=box_positions)
        self.track_block = (vertical_track_block(track, bogie.frame.half_wheelbase)
                            if track is not None else None)
        self.hertz = hertz_stiffness(bogie, track) if track is not None else None

    # -- bending
    def bending_assembly(self, Omega=0.0, components=None):
        """:class:`~bogietrack.numerics.Assembly` of the coupled bending problem (3.4), (3.5).

        Parameters
        ----------
        Omega : float
            Wheelset spin (rad/s).
        components : (comp1, comp2), optional
            Replacement wheelset components (e.g. FE, :mod:`bogietrack.verification`).

        Returns
        -------
        Assembly
        """
        return bogie_bending_assembly(self.wheelset, self.bogie, Omega=float(check_number(
            "Omega", Omega, low=-1e4, high=1e4)), track=self.track_block, hertz=self.hertz,
            components=components)

    @limited
    def bending_roots(self, f_max=250.0, Omega=0.0, f_min=None, guesses=None):
        """Natural frequencies of both symmetry classes.

        Parameters
        ----------
        f_max : float
            Upper frequency (Hz).
        Omega : float
            Spin (rad/s).
        f_min : float, optional
            Lower frequency (Hz), default ``1e-4 f_max``.
        guesses : dict, optional
            ``{"in-phase": omegas, "anti-phase": omegas}`` (rad/s), expected roots
            of each class (e.g. at a neighbouring spin), see
            :func:`bogietrack.numerics.find_roots`; they only speed the search up.

        Returns
        -------
        assembly : Assembly
        blocks : dict
            ``{"in-phase": (SymmetryBlock, RootResult), "anti-phase": (...)}``.
        """
        f_max = check_number("f_max", f_max, low=0.0, low_open=True, high=2e4)
        asm = self.bending_assembly(Omega)
        Qi, Qa = _fore_aft_bases(asm)
        wmin = None if f_min is None else 2 * math.pi * check_number("f_min", f_min, low=0.0,
                                                                      low_open=True)
        out = {}
        for label, Q in (("in-phase", Qi), ("anti-phase", Qa)):
            blk = SymmetryBlock(asm, Q)
            out[label] = (blk, find_roots(blk, 2 * math.pi * f_max, wmin,
                                          guesses=(guesses or {}).get(label)))
        return asm, out

    @limited
    def bending(self, f_max=250.0, Omega=0.0, f_min=None):
        """Bending natural modes with their characters, ascending (Sec. 4.1, Figs. 6a, b).

        Parameters
        ----------
        f_max : float
            Upper frequency (Hz).
        Omega : float
            Spin (rad/s).
        f_min : float, optional
            Lower frequency (Hz).

        Returns
        -------
        list of NaturalMode
            ``mode.vector`` normalised to ``gamma_m^2 = 1`` kg (APPENDIX
            gamma_V + gamma_H with frame and track terms).  ``.assembly`` of
            the model is set to the assembly used.
        """
        asm, blocks = self.bending_roots(f_max, Omega, f_min)
        md = ModeData(asm)
        out = []
        for label, (blk, roots) in blocks.items():
            ms = _modes_from_block(blk, asm, roots, md)
            if Omega == 0.0:
                ms = _polish(ms, blk, md)
            for m in ms:
                feat = characterise(self, asm, m)
                code, text = describe(feat)
                out.append(NaturalMode(m.hz, "bending", text, code, label, m.whirl, m, feat))
        out.sort(key=lambda nm: nm.f_hz)
        self.assembly = asm
        return out

    @limited
    def campbell(self, Omegas=np.linspace(0.0, 250.0, 26), f_max=250.0, f_min=None, workers=None,
                 progress=None):
        """Campbell diagram of the bending frequencies, Omega = 0-250 rad/s.

        Each spin after the first starts its root search at the roots of the
        previous spins (extrapolated linearly), which brackets most roots
        tightly; the exact count still certifies every root.

        Parameters
        ----------
        Omegas : sequence of float
            Spin values (rad/s).
        f_max, f_min : float
            Frequency range (Hz).
        workers : int, optional
            Processes to share the spins among: ``None`` or 1 computes them in
            this process, ``-1`` uses every core (``os.cpu_count()``).  The
            result does not depend on it (beyond the root tolerance).
        progress : callable, optional
            ``progress(event)`` after each spin (with workers: after each
            worker's share), task ``"campbell"``, ``done``/``total`` in spins;
            nothing is printed.

        Returns
        -------
        dict
            ``{"Omega_rad_per_s": [...], "f_hz": [[...], ...], "whirl": [[...], ...],
            "symmetry": [[...], ...]}`` (one list per Omega).
        """
        Omegas = [float(check_number("Omegas", Om, low=-1e4, high=1e4)) for Om in Omegas]
        if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int)
                                    or workers == 0 or workers < -1):
            raise ParameterError("workers", workers, "a positive integer, -1 (every core) or None")
        n = 1 if workers is None else (os.cpu_count() or 1) if workers == -1 else workers
        n = max(1, min(n, len(Omegas)))
        rep = Reporter(progress, "campbell", total=len(Omegas))

        def tick(Om, spins=1):
            rep(f"Omega = {Om:.4g} rad/s", rep.done + spins)

        if n == 1:
            rows = _campbell_rows(self, Omegas, f_max, f_min, tick if rep.active else None)
        else:
            import concurrent.futures

            chunks = [[float(x) for x in c] for c in np.array_split(np.asarray(Omegas), n)]
            with concurrent.futures.ProcessPoolExecutor(max_workers=n) as pool:
                futs = {pool.submit(_campbell_rows, self, c, f_max, f_min): k for k, c in enumerate(chunks)}
                parts = [None] * n
                for fut in concurrent.futures.as_completed(futs):
                    k = futs[fut]
                    parts[k] = fut.result()
                    tick(chunks[k][-1], len(chunks[k]))
                rows = [r for part in parts for r in part]
        res = {"Omega_rad_per_s": [], "f_hz": [], "whirl": [], "symmetry": []}
        for Om, row in zip(Omegas, rows):
            res["Omega_rad_per_s"].append(Om)
            res["f_hz"].append([r[0] for r in row])
            res["whirl"].append([r[1] for r in row])
            res["symmetry"].append([r[2] for r in row])
        return res

    # -- torsion
    @limited
    def torsion(self, f_max=1300.0, bogie=True, f_min=None):
        """Torsional natural modes, (3.4)_3, _8, _11 (Fig. 7).

        Parameters
        ----------
        f_max : float
            Upper frequency (Hz).
        bogie : bool
            ``True``: both wheelsets (each elastic mode as an in-phase and an
            anti-phase pair of equal frequency); ``False``: a single wheelset.
        f_min : float, optional
            Lower frequency (Hz); the rigid rotation at 0 Hz is not listed.

        Returns
        -------
        list of NaturalMode
            Single-wheelset modes with ``symmetry`` symmetric/antisymmetric
            about the axle centre; vectors normalised to ``gamma_T^2 = 1`` kg m^2.
        """
        from ..numerics import compute_modes

        f_max = check_number("f_max", f_max, low=0.0, low_open=True, high=2e4)
        asm = Assembly({"ws": self.wheelset.torsion()})
        roots = find_roots(asm, 2 * math.pi * f_max,
                           None if f_min is None else 2 * math.pi * f_min)
        modes = compute_modes(asm, roots)
        y = self.wheelset.nodes
        out = []
        for m in modes:
            th = m.vector
            sym = "symmetric" if np.linalg.norm(th - th[::-1]) < np.linalg.norm(th + th[::-1]) \
                else "antisymmetric"
            # node count along the axle (sign changes)
            nz = int(np.sum(np.diff(np.sign(th[np.abs(th) > 1e-9 * np.abs(th).max()])) != 0))
            what = ("wheels in anti-phase" if sym == "antisymmetric" and nz <= 1 else
                    "brake disks in anti-phase against the wheels" if sym == "antisymmetric" else
                    "wheels in phase, axle centre and brake disks against them")
            txt = f"{sym} torsion of the wheelset ({nz} node{'s' if nz != 1 else ''}: {what})"
            if bogie:
                for ph, sg in (("in-phase", 1.0), ("anti-phase", -1.0)):
                    v = np.concatenate([th, sg * th]) / math.sqrt(2.0)
                    mm = Mode(m.omega, v, 2.0 * m.gamma2, 2, None)
                    out.append(NaturalMode(m.hz, "torsion", f"{txt}, both wheelsets {ph}",
                                           f"torsion_{sym}", ph, None, mm,
                                           {"axle_symmetry": sym, "nodes": nz}))
            else:
                out.append(NaturalMode(m.hz, "torsion", txt, f"torsion_{sym}", sym, None, m,
                                       {"axle_symmetry": sym, "nodes": nz, "y": y}))
        self.torsion_assembly = asm
        return out

    # -- lateral
    def lateral_track(self):
        """Lateral track modes of (3.6)_1 (14 DOF, mean matrices) by ``scipy.linalg.eigh``.

        Returns
        -------
        list of NaturalMode
            Vectors normalised to ``gamma_L^2 = 1`` (``y^T M_L y = 1``).
        """
        if self.track is None:
            return []
        tm = TrackModel(self.track, half_wheelbase=self.bogie.frame.half_wheelbase)
        M, _, K = tm.mean_matrices()
        il = tm.lateral_indices()
        lam, V = scipy.linalg.eigh(K[np.ix_(il, il)], M[np.ix_(il, il)])
        names = [DOF_NAMES[i] for i in il]
        out = []
        for k in range(len(lam)):
            v = V[:, k]
            f = math.sqrt(max(lam[k], 0.0)) / (2 * math.pi)
            n1, n2 = np.linalg.norm(v[:7]), np.linalg.norm(v[7:])
            ph = "in-phase" if np.dot(v[:7], v[7:]) >= 0 else "anti-phase"
            dom = names[int(np.argmax(np.abs(v * np.sqrt(np.diag(M[np.ix_(il, il)])))))]
            out.append(NaturalMode(f, "lateral_track",
                                   f"lateral track mode, cushions {ph}, dominant {dom.split('_')[0]}",
                                   "lateral_track", ph if min(n1, n2) > 1e-6 * max(n1, n2) else None,
                                   None, Mode(2 * math.pi * f, v, 1.0), {"dominant": dom}))
        return out

    def lateral_bogie(self):
        """Lateral bogie modes of (3.6)_2 by ``scipy.linalg.eigh`` (see
        :func:`bogietrack.bogie.lateral_bogie_modes`).

        Returns
        -------
        list of NaturalMode
            Vectors normalised to ``gamma_A^2 = 1`` (mass-normalised).
        """
        f, V, names, M, _ = lateral_bogie_modes(self.wheelset, self.bogie)
        out = []
        for k in range(len(f)):
            v = V[:, k]
            e = v * (M @ v)
            dom = names[int(np.argmax(e))]
            iw = [i for i, n in enumerate(names) if n.startswith("y_7")]
            ph = None
            if len(iw) == 2 and abs(v[iw[0]]) + abs(v[iw[1]]) > 1e-9:
                ph = "in-phase" if v[iw[0]] * v[iw[1]] >= 0 else "anti-phase"
            what = {"y_5B": "frame lateral", "psi_5B": "frame yaw"}.get(dom, "wheelset lateral")
            out.append(NaturalMode(float(f[k]), "lateral_bogie",
                                   f"lateral bogie mode: {what} dominant" + (f", wheelsets {ph}" if ph else ""),
                                   "lateral_bogie", ph, None, Mode(2 * math.pi * f[k], v, 1.0),
                                   {"dominant": dom}))
        return out

    # -- shapes
    def shapes(self, mode, n=81):
        """Eigenfunctions ``U(y), W(y)`` of both axles and the frame corners (Fig. 6).

        Parameters
        ----------
        mode : NaturalMode or Mode
            A bending mode of :meth:`bending`.
        n : int
            Number of points along each axle.

        Returns
        -------
        dict
            ``y`` (m), ``U1, W1, U2, W2`` (complex arrays, the vertical and
            horizontal projections of (3.8)_1 for wheelsets 1 and 2),
            ``frame`` (paper coordinates ``z_L, z_R, x_L, x_R, alpha_B`` of the
            rigid body 5B, at the box positions), ``Phi, Psi`` per ring and
            wheelset, and the track components ``track``.
        """
        md = mode.mode if isinstance(mode, NaturalMode) else mode
        asm = self.assembly
        x, w = md.vector, md.omega
        y = np.linspace(0.0, self.wheelset.length, int(n))
        out = {"y": y}
        for l, name in ((1, "ws1"), (2, "ws2")):
            xs = x[asm.component_slice(name)]
            U, W = self.wheelset.bending_shape(xs, w, y)
            out[f"U{l}"], out[f"W{l}"] = U[0], W[0]
            out[f"rings{l}"] = self.wheelset.ring_rotations(xs)
        fr = {k: x[asm.dof_index(f"frame/{k}")] for k in _FRAME}
        eta = self.wheelset.nodes[[self.wheelset.node_index("box0"),
                                   self.wheelset.node_index("box1")]] - 0.5 * self.wheelset.length
        out["frame"] = {"z_L": fr["z"] + eta[0] * fr["roll"], "z_R": fr["z"] + eta[1] * fr["roll"],
                        "x_L": fr["x"] - eta[0] * fr["yaw"], "x_R": fr["x"] - eta[1] * fr["yaw"],
                        "alpha_B": fr["pitch"], "b": self.bogie.frame.half_wheelbase}
        if self.track_block is not None:
            out["track"] = {n: x[asm.dof_index(f"track/{n}")] for n in self.track_block.names}
        return out


def single_wheelset_modes(bogie, f_max=250.0, *, Omega=0.0, free=True, springs=None,
                          torsion_f_max=1300.0):
    """A single wheelset on its own: free-free or on springs to ground (rig, hammer test).

    Parameters
    ----------
    bogie : Bogie
        Supplies the wheelset (and, for ``springs=None, free=False``, the primary
        ``kz, kx`` per box as the rig springs).
    f_max : float
        Bending range (Hz).
    Omega : float
        Spin (rad/s).
    free : bool
        Free-free wheelset (4 rigid-body bending modes and the rigid rotation at 0 Hz).
    springs : (float, float), optional
        Vertical and longitudinal ground stiffness per axle box (N/m).
    torsion_f_max : float
        Torsion range (Hz).

    Returns
    -------
    dict
        ``bending_hz``, ``torsion_hz``, ``rigid_body_modes`` (bending, at 0 Hz,
        not listed), ``modes`` (``f_hz, kind, description``), ``support``.
    """
    from ..wheelset import ground_springs, natural_modes

    model = WheelsetModel(bogie.wheelset)
    att = []
    support = "free-free"
    if not free:
        kz, kx = springs if springs is not None else (bogie.primary.kz, bogie.primary.kx)
        kz = check_number("springs kz", kz, low=0.0, low_open=True)
        kx = check_number("springs kx", kx, low=0.0, low_open=True)
        att = ground_springs(model, "rig", kz, kx)
        support = f"ground springs kz = {kz:.4g} N/m, kx = {kx:.4g} N/m per axle box"
    r, modes, asm = natural_modes(model, f_max, Omega=Omega, attachments=att)
    n = len(model.nodes)
    out = []
    for m in modes:
        x = phase_align(m.vector)
        u, w = x[0:4 * n:4], x[2:4 * n:4]
        ev, eh = float(np.sum(u ** 2)), float(np.sum(w ** 2))
        vert = ev / (ev + eh)
        plane = ("vertical" if vert > 0.8 else "horizontal" if vert < 0.2 else "vertical/horizontal")
        va, vb = np.r_[u, w], np.r_[u[::-1], w[::-1]]
        sym = "symmetric" if np.linalg.norm(va - vb) <= np.linalg.norm(va + vb) else "antisymmetric"
        eta = model.nodes - 0.5 * model.length
        A = np.stack([np.ones(n), eta], 1)
        res = sum(float(np.sum((v - A @ np.linalg.lstsq(A, v, rcond=None)[0]) ** 2)) for v in (u, w))
        if res < 0.2 * (ev + eh):
            what = {("vertical", "symmetric"): "bounce", ("vertical", "antisymmetric"): "roll",
                    ("horizontal", "symmetric"): "longitudinal motion",
                    ("horizontal", "antisymmetric"): "yaw"}.get((plane, sym), "rigid-body motion")
            txt = f"rigid-body {what} of the wheelset on the springs (axle nearly undeformed)"
        else:
            txt = f"{sym} bending in the {plane} plane"
        txt += f", {m.whirl} whirl" if m.whirl else ""
        out.append({"f_hz": m.hz, "kind": "bending", "description": txt})
    rt, tmodes, _ = natural_modes(model, torsion_f_max, torsion=True)
    for m in tmodes:
        th = m.vector
        sym = "symmetric" if np.linalg.norm(th - th[::-1]) < np.linalg.norm(th + th[::-1]) else "antisymmetric"
        out.append({"f_hz": m.hz, "kind": "torsion", "description": f"{sym} torsion"})
    return {"support": support, "Omega_rad_per_s": float(Omega), "bending_hz": [m.hz for m in modes],
            "rigid_body_modes": int(r.count_below), "torsion_hz": [m.hz for m in tmodes],
            "torsion_rigid_body_modes": int(rt.count_below), "modes": out}
