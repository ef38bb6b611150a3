"""The Wittrick-Williams root search of the natural vibrations of Sec. 3.1, (3.9).

The natural bending and torsional vibrations of the wheelset axles (3.7)-(3.9)
are computed with the *exact dynamic-stiffness* method instead of the raw
coefficient determinant ``det C(omega) = 0`` of (3.9).  Natural frequencies are
counted with the Wittrick-Williams theorem

    J(omega) = J0(omega) + s{D(omega)},

``J0`` = number of clamped-clamped member natural frequencies below omega,
``s`` = number of negative eigenvalues of the assembled (Hermitian) dynamic
stiffness ``D``; see ``docs/wheelset.md`` for the proof that it also holds for the
gyroscopic (Omega != 0) Hermitian matrices of the rotating wheelset.

Public objects
--------------
negative_count, inertia_and_determinant
    inertia (number of negative eigenvalues) and determinant of a Hermitian
    matrix via LDL^H.
WWCount
    the count J(omega) of any system with ``dynamic_stiffness`` and ``clamped_count``.
find_roots, RootResult
    the roots below omega_max: count-isolated brackets solved on the determinant.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg
from scipy.linalg.lapack import _compute_lwork

from .._threads import limited
from .._validation import check_number

__all__ = ["negative_count", "inertia_and_determinant", "WWCount", "find_roots", "RootResult"]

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

    def clusters(self):
        """The distinct natural frequencies, each with its multiplicity.

        Returns
        -------
        list of (float, int)
            ``(omega, m)``: the mean of a cluster of ``m`` equal roots (rad/s), in
            ascending order; a multiple root once.
        """
        out, i = [], 0
        while i < len(self.omega):
            m = int(self.multiplicity[i])
            out.append((float(np.mean(self.omega[i:i + m])), m))
            i += m
        return out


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
