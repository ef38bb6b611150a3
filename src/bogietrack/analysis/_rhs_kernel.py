"""Optional compiled right-hand side of the time simulation (3.13), and a compiled RK45 step.

The numpy right-hand side :meth:`bogietrack.analysis.Simulation.rhs` is the
reference.  This module holds the same formulas in plain loops over arrays and
floats, compiled by numba when the optional extra ``bogietrack[fast]`` is
installed (nothing is imported or compiled before the first call of
:func:`rhs_kernels`; ``BOGIETRACK_NO_NUMBA=1`` disables it).  It uses the
structure of (3.13) instead of a dense solve:

* the parametric track terms are ``B^T d B`` with ``B`` the few track rows, so
  they are applied as ``B^T (d (B r))``;
* the time-varying mass ``M(t)`` is a low-rank change of the identity.  The
  unbalance couples only the bending rows ``a_k = cos(Theta) U_u - sin(Theta) U_w``
  of each eccentric ring with its rotation ``U_t`` (torsion coordinates, where
  ``M`` is the identity), so the torsion block is eliminated exactly (Schur
  complement); what remains is ``I + W^T D W`` with ``W`` the eigen-rows of the two
  track mass changes (weights ``lambda_k - 1/2``, diagonal in ``D``) and the rows
  ``a_k`` (``-H``, ``H = diag(m eps) U_t U_t^T diag(m eps)``).  The Woodbury form
  ``f - W^T D (I + G D)^-1 W f``, ``G = W W^T``, needs one small LU solve; ``G``
  comes from the precomputed Gram matrix of the constant rows.

The creep law is the compiled one-contact strip law of :mod:`bogietrack.contact`
(one source of its formulas with the float path).
"""

from __future__ import annotations

import math
import os

import numpy as np

__all__ = []   # used by the simulation only (bogietrack.analysis.Simulation, kernel="auto")

_CACHE = {}


def _fillet(u, cone, ap, bp, gx, gw):
    """The fillet integral of (2.3) for one wheel, as :func:`bogietrack.contact.fillet_integral`."""
    pole = -min(ap, bp)
    lo = u if u > pole else pole
    tt = math.tan(cone)
    half = -0.5 * lo
    acc = 0.0
    for j in range(gx.shape[0]):
        v = half * (gx[j] + 1.0) + lo
        alpha = cone * ap * bp / ((v + ap) * (v + bp))
        x = alpha - tt
        acc += x / math.sqrt(1.0 + x * x) * gw[j]
    extra = pole - u
    return half * acc + (extra if extra > 0.0 else 0.0)


def _lu_solve(A, b):
    """Solve ``A x = b`` in place (LU with partial pivoting); returns x (``b`` overwritten)."""
    n = A.shape[0]
    for k in range(n):
        p = k
        big = abs(A[k, k])
        for i in range(k + 1, n):
            if abs(A[i, k]) > big:
                big = abs(A[i, k])
                p = i
        if p != k:
            for j in range(n):
                tmp = A[k, j]
                A[k, j] = A[p, j]
                A[p, j] = tmp
            tmp = b[k]
            b[k] = b[p]
            b[p] = tmp
        piv = A[k, k]
        for i in range(k + 1, n):
            m = A[i, k] / piv
            if m != 0.0:
                A[i, k] = m
                for j in range(k + 1, n):
                    A[i, j] -= m * A[k, j]
                b[i] -= m * b[k]
    for i in range(n - 1, -1, -1):
        s = b[i]
        for j in range(i + 1, n):
            s -= A[i, j] * b[j]
        b[i] = s / A[i, i]
    return b


def rhs_core(t, y, h, P, out):
    """``dy/dt`` of (3.13) into ``out``; returns False if it is not finite.

    Parameters
    ----------
    t : float
    y : ndarray (2N,)
    h : ndarray (4,)
        Roughness of the four wheels at ``t`` (m), zeros without.
    P : tuple
        The packed model of :meth:`bogietrack.analysis.Simulation.kernel_data`.
    out : ndarray (2N,)

    Notes
    -----
    ``contact`` is the one-contact strip law of :mod:`bogietrack.contact`
    (bound when compiled).
    """
    ints, fl, buf = P
    N, lateral, nonlin, kin, param, unb, nu, ir, iv, iu, nt1 = (
        ints[0], ints[1], ints[2], ints[3], ints[4], ints[5], ints[6], ints[7], ints[8], ints[9],
        ints[10])
    (Q0, k_c, delta0, d1, v0, r0, cone, ap, bp, dy0p, Omega, px, ph1, ph2,
     lx, ly, ls, mu, ks, km) = (fl[0], fl[1], fl[2], fl[3], fl[4], fl[5], fl[6], fl[7], fl[8],
                                fl[9], fl[10], fl[11], fl[12], fl[13], fl[14], fl[15], fl[16],
                                fl[17], fl[18], fl[19])
    # bending coordinates [0, jb1) carry U_u, U_w; torsion [jt0, jt1) carries U_t
    jb1, jt0, jt1 = int(fl[20]), int(fl[20]), int(fl[21])
    Sr, Sv, C_nc, G, Bt, fK, Wc, Gc, R = (_a2(buf, ints, 0), _a2(buf, ints, 1), _a2(buf, ints, 7),
                                          _a2(buf, ints, 8), _a2(buf, ints, 9), _a2(buf, ints, 11),
                                          _a2(buf, ints, 12), _a2(buf, ints, 13),
                                          _a2(buf, ints, 19))
    xi_c, eta_c, zeta, f_const, Kd = (_a1(buf, ints, 2), _a1(buf, ints, 3), _a1(buf, ints, 4),
                                      _a1(buf, ints, 5), _a1(buf, ints, 6))
    dDK = _a3(buf, ints, 10)
    Lw, U_me, U_ph, gx, gw = (_a1(buf, ints, 14), _a1(buf, ints, 15), _a1(buf, ints, 16),
                              _a1(buf, ints, 17), _a1(buf, ints, 18))
    rows = ((R[0, 0], R[0, 1], R[0, 2], R[0, 3], R[0, 4]), (R[1, 0], R[1, 1], R[1, 2], R[1, 3], R[1, 4]),
            (R[2, 0], R[2, 1], R[2, 2], R[2, 3], R[2, 4]), (R[3, 0], R[3, 1], R[3, 2], R[3, 3], R[3, 4]))
    tot = 0.0
    for j in range(2 * N):
        tot += y[j]
    if not math.isfinite(tot):
        for j in range(2 * N):
            out[j] = np.nan
        return False
    nsr = Sr.shape[0]
    nsv = Sv.shape[0]
    sr = np.zeros(nsr)
    sv = np.zeros(nsv)
    for i in range(nsr):
        s = 0.0
        for j in range(N):
            s += Sr[i, j] * y[j]
        sr[i] = s
    for i in range(nsv):
        s = 0.0
        for j in range(N):
            s += Sv[i, j] * y[N + j]
        sv[i] = s
    ng = G.shape[0]
    coef = np.zeros(ng)
    Q = np.zeros(4)
    for w in range(4):
        dl = sr[w] + h[w]
        if nonlin:
            a = delta0 + dl
            a = a if a > 0.0 else 0.0
            Q[w] = (a / d1) ** 1.5
        else:
            Q[w] = Q0 + k_c * dl
        coef[w] = -(Q[w] - Q0 - k_c * sr[w])
    # creepages, creep forces and the flange
    anyfl = False
    u = np.ones(4)
    for w in range(4):
        xi = sv[w] / v0 + xi_c[w]
        eta = 0.0
        phi = 0.0
        if lateral:
            dyg = sr[4 + w]
            eta = sv[4 + w] / v0
            if kin:
                eta = eta + sr[8 + w] + eta_c[w]
                xi = xi - zeta[w] * cone * dyg / r0
            u[w] = -zeta[w] * dyg - dy0p
            if u[w] < 0.0:
                anyfl = True
        Fx, Fy, Mz, _ = contact(Q[w], xi, eta, phi, rows, lx, ly, ls, mu, ks, km) if not lateral \
            else (0.0, 0.0, 0.0, 0.0)
        if lateral:
            coef[4 + w] = xi                 # held until the spin is known
            coef[8 + w] = eta
        else:
            coef[4 + w] = Fx
    if lateral:
        mn = ap if ap < bp else bp
        for w in range(4):
            if not anyfl or u[w] >= 0.0:
                d = cone
            else:
                uu = u[w] if u[w] > -mn * (1.0 - 1e-12) else -mn * (1.0 - 1e-12)
                d = math.atan(cone * ap * bp / ((uu + ap) * (uu + bp)))
            phi = -d * zeta[w] / r0
            Fx, Fy, Mz, _ = contact(Q[w], coef[4 + w], coef[8 + w], phi, rows, lx, ly, ls, mu,
                                    ks, km)
            Ffl = 0.0
            if anyfl:
                if nonlin:
                    qq = Q[w] if Q[w] > 0.0 else 0.0
                    kc = k_c * np.cbrt(qq / Q0)
                else:
                    kc = k_c
                uw = u[w] if u[w] < 0.0 else 0.0
                Ffl = -zeta[w] * (kc * _fillet(uw, cone, ap, bp, gx, gw))
            coef[4 + w] = Fx
            coef[8 + w] = Fy + Ffl
            coef[12 + w] = Mz
    # the generalized force
    f = np.empty(N)
    for i in range(N):
        s = f_const[i] - Kd[i] * y[i]
        for j in range(N):
            s -= C_nc[i, j] * y[N + j]
        f[i] = s
    a1 = 0.0
    a2 = 0.0
    if param:
        x = px * t
        l1 = 0.5 + 0.5 * (math.cos(x - ph1) + 0.25 * (1.0 - math.cos(2.0 * (x - ph1))))
        l2 = 0.5 + 0.5 * (math.cos(x - ph2) + 0.25 * (1.0 - math.cos(2.0 * (x - ph2))))
        a1, a2 = l1 - 0.5, l2 - 0.5
        nb = Bt.shape[0]
        br = np.zeros(nb)
        bv = np.zeros(nb)
        for i in range(nb):
            s = 0.0
            sd = 0.0
            for j in range(N):
                s += Bt[i, j] * y[j]
                sd += Bt[i, j] * y[N + j]
            br[i] = s
            bv[i] = sd
        g = np.zeros(nb)
        for i in range(nb):
            s1 = 0.0
            s2 = 0.0
            for j in range(nb):
                s1 += dDK[0, i, j] * bv[j] + dDK[2, i, j] * br[j]
                s2 += dDK[1, i, j] * bv[j] + dDK[3, i, j] * br[j]
            g[i] = a1 * s1 + a2 * s2
        for j in range(N):
            f[j] += a1 * fK[0, j] + a2 * fK[1, j]
        for i in range(nb):
            gi = g[i]
            for j in range(N):
                f[j] -= gi * Bt[i, j]
    cs = np.zeros(nu)
    sn = np.zeros(nu)
    if unb:
        for k in range(nu):
            ang = Omega * t + sr[ir + k] + U_ph[k]
            sn[k] = math.sin(ang)
            cs[k] = math.cos(ang)
            w2 = U_me[k] * (Omega + sv[iv + k]) ** 2
            coef[iu + k] = w2 * sn[k]
            coef[iu + nu + k] = w2 * cs[k]
    for i in range(ng):
        c = coef[i]
        if c != 0.0:
            for j in range(N):
                f[j] += c * G[i, j]
    # acceleration: M(t)^-1 f.  M = [[S_0, X], [X^T, I]] on (other, torsion) coordinates,
    # X = sum_k m eps_k a_k^T U_t,k; the Schur complement S = S_0 - X X^T = I + W^T D W with
    # W = [track eigen-rows; a_k], D = [diag(cdiag); -H], H = diag(m eps) U_t U_t^T diag(m eps),
    # solved by the Woodbury form S^-1 = I - W^T D (I + G D)^-1 W
    if param or unb:
        ntr = Lw.shape[0]
        it = ntr + 2 * nu                          # first U_t row of Wc
        nr = ntr + nu if unb else ntr
        cdiag = np.zeros(ntr)
        for i in range(ntr):
            cdiag[i] = (a1 if i < nt1 else a2) * Lw[i]
        if unb:                                    # b = f - X f_T
            for k in range(nu):
                zt = 0.0
                for j in range(jt0, jt1):
                    zt += Wc[it + k, j] * f[j]
                gz = U_me[k] * zt
                cu = gz * cs[k]
                cw = -gz * sn[k]
                for j in range(jb1):
                    f[j] -= cu * Wc[ntr + k, j] + cw * Wc[ntr + nu + k, j]
        nz = ntr + 2 * nu if unb else ntr
        z = np.zeros(nz)
        for i in range(nz):
            s = 0.0
            for j in range(N if i < ntr else jb1):
                s += Wc[i, j] * f[j]
            z[i] = s
        zr = np.zeros(nr)
        for i in range(ntr):
            zr[i] = z[i]
        for k in range(nu if unb else 0):
            zr[ntr + k] = cs[k] * z[ntr + k] - sn[k] * z[ntr + nu + k]
        # G = W W^T from the Gram matrix of the constant rows (track, U_u, U_w)
        Gr = np.empty((nr, nr))
        for i in range(ntr):
            for j in range(ntr):
                Gr[i, j] = Gc[i, j]
        for k in range(nr - ntr):
            ck, sk = cs[k], sn[k]
            iu_, iw_ = ntr + k, ntr + nu + k
            for i in range(ntr):
                g = ck * Gc[i, iu_] - sk * Gc[i, iw_]
                Gr[i, ntr + k] = g
                Gr[ntr + k, i] = g
            for l in range(nr - ntr):
                cl, sl = cs[l], sn[l]
                ju, jw = ntr + l, ntr + nu + l
                Gr[ntr + k, ntr + l] = ck * (cl * Gc[iu_, ju] - sl * Gc[iu_, jw]) \
                    - sk * (cl * Gc[iw_, ju] - sl * Gc[iw_, jw])
        H = np.empty((nu, nu))
        for k in range(nu if unb else 0):
            for l in range(nu):
                H[k, l] = U_me[k] * U_me[l] * Gc[it + k, it + l]
        # A = I + G D
        A = np.empty((nr, nr))
        for i in range(nr):
            for j in range(ntr):
                A[i, j] = Gr[i, j] * cdiag[j]
            for l in range(nr - ntr):
                s = 0.0
                for k in range(nr - ntr):
                    s -= Gr[i, ntr + k] * H[k, l]
                A[i, ntr + l] = s
            A[i, i] += 1.0
        yv = _lu_solve(A, zr)
        # x = b - W^T D y
        for i in range(ntr):
            vi = cdiag[i] * yv[i]
            if vi != 0.0:
                for j in range(N):
                    f[j] -= Wc[i, j] * vi
        for k in range(nr - ntr):
            s = 0.0
            for l in range(nr - ntr):
                s -= H[k, l] * yv[ntr + l]
            cu = cs[k] * s
            cw = -sn[k] * s
            for j in range(jb1):
                f[j] -= cu * Wc[ntr + k, j] + cw * Wc[ntr + nu + k, j]
        if unb:                                    # x_T = f_T - X^T x
            for k in range(nu):
                su = 0.0
                sw = 0.0
                for j in range(jb1):
                    su += Wc[ntr + k, j] * f[j]
                    sw += Wc[ntr + nu + k, j] * f[j]
                c = U_me[k] * (cs[k] * su - sn[k] * sw)
                for j in range(jt0, jt1):
                    f[j] -= c * Wc[it + k, j]
    tot = 0.0
    for j in range(N):
        tot += f[j]
    if not math.isfinite(tot):
        for j in range(2 * N):
            out[j] = np.nan
        return False
    for j in range(N):
        out[j] = y[N + j]
        out[N + j] = f[j]
    return True


def _a1(buf, ints, k):
    o = ints[11 + 4 * k]
    return buf[o:o + ints[12 + 4 * k]]


def _a2(buf, ints, k):
    o, n, m = ints[11 + 4 * k], ints[12 + 4 * k], ints[13 + 4 * k]
    return buf[o:o + n * m].reshape((n, m))



def _a3(buf, ints, k):
    o, n, m, q = ints[11 + 4 * k], ints[12 + 4 * k], ints[13 + 4 * k], ints[14 + 4 * k]
    return buf[o:o + n * m * q].reshape((n, m, q))


def pack(ints, floats, arrays):
    """Pack the model for :func:`rhs_core`: ``(ints, floats, buffer)``.

    ``ints`` are the 11 integer switches, ``floats`` the 22 constants, ``arrays``
    the 20 arrays in the order :func:`rhs_core` reads them; each array's offset
    and shape follow the switches in the integer vector.
    """
    meta, parts, o = [], [], 0
    for a in arrays:
        a = np.ascontiguousarray(a, dtype=float)
        sh = list(a.shape) + [1] * (3 - a.ndim)
        if a.ndim == 1:
            sh = [a.shape[0], 1, 1]
        meta += [o] + sh
        parts.append(a.ravel())
        o += a.size
    iv = np.array(list(ints) + meta, dtype=np.int64)
    return iv, np.array(floats, dtype=float), np.concatenate(parts)


# Dormand-Prince 5(4) of scipy.integrate.RK45, same tableau and step control
_SAFETY, _MIN_FACTOR, _MAX_FACTOR = 0.9, 0.2, 10.0


def rk_step_core(t, y, f, h_abs, direction, t_bound, max_step, min_step, rtol, atol, A, B, C, E,
                 K, P, h0, out):
    """One accepted step of :class:`scipy.integrate.RK45` (same formulas and step control).

    Returns ``(status, t_new, h, h_abs, nfev, bad_t)``: status 1 accepted, 0 step
    too small; the new state in ``out[0]`` and its derivative in ``out[1]``;
    ``bad_t`` the first time the right-hand side was not finite (NaN if never).
    """
    n = y.shape[0]
    ns = B.shape[0]
    nfev = 0
    bad_t = np.nan
    if h_abs > max_step:
        h_abs = max_step
    elif h_abs < min_step:
        h_abs = min_step
    rejected = False
    ynew = out[0]
    fnew = out[1]
    yy = np.empty(n)
    expo = -1.0 / 5.0
    while True:
        if h_abs < min_step:
            return 0, t, 0.0, h_abs, nfev, bad_t
        h = h_abs * direction
        t_new = t + h
        if direction * (t_new - t_bound) > 0:
            t_new = t_bound
        h = t_new - t
        h_abs = abs(h)
        for j in range(n):
            K[0, j] = f[j]
        for s in range(1, ns):
            for j in range(n):
                yy[j] = 0.0
            for q in range(s):
                a = A[s, q]
                for j in range(n):
                    yy[j] += K[q, j] * a
            for j in range(n):
                yy[j] = y[j] + yy[j] * h
            ok = rhs(t + C[s] * h, yy, h0, P, K[s])
            nfev += 1
            if not ok and bad_t != bad_t:
                bad_t = t + C[s] * h
        for j in range(n):
            ynew[j] = 0.0
        for q in range(ns):
            b = B[q]
            for j in range(n):
                ynew[j] += K[q, j] * b
        for j in range(n):
            ynew[j] = y[j] + h * ynew[j]
        ok = rhs(t + h, ynew, h0, P, fnew)
        nfev += 1
        if not ok and bad_t != bad_t:
            bad_t = t + h
        for j in range(n):
            K[ns, j] = fnew[j]
        for j in range(n):
            yy[j] = 0.0
        for q in range(ns + 1):
            eq = E[q]
            for j in range(n):
                yy[j] += K[q, j] * eq
        err = 0.0
        for j in range(n):
            e = yy[j] * h
            ay = abs(y[j])
            an = abs(ynew[j])
            sc = atol[j] + (ay if ay > an else an) * rtol
            e /= sc
            err += e * e
        err = math.sqrt(err / n)
        if err < 1.0:
            if err == 0.0:
                factor = _MAX_FACTOR
            else:
                factor = min(_MAX_FACTOR, _SAFETY * err ** expo)
            if rejected:
                factor = min(1.0, factor)
            h_abs *= factor
            return 1, t_new, h, h_abs, nfev, bad_t
        h_abs *= max(_MIN_FACTOR, _SAFETY * err ** expo)
        rejected = True


def rk_chunk_core(t, y, f, h_abs, direction, t_bound, max_step, rtol, atol, A, B, C, E, Pd,
                  K, P, h0, ts, ys, Qs, work):
    """Up to ``ts.size - 1`` accepted RK45 steps (:func:`rk_step_core`) with their dense output.

    Step ``m`` goes from ``ts[m]`` to ``ts[m + 1]`` with the start state ``ys[m]`` and
    the dense-output coefficients ``Qs[m] = (K^T P)^T`` of :class:`scipy.integrate.RK45`.
    Stops at ``t_bound``, on a step that became too small or after a non-finite
    right-hand side.  Returns ``(status, m, h_abs, nfev, bad_t)``, status 1 or 0 (too
    small); the last state in ``y`` and its derivative in ``f`` (both overwritten).
    """
    n = y.shape[0]
    nfev = 0
    bad_t = np.nan
    m = 0
    ts[0] = t
    mmax = ts.shape[0] - 1
    while m < mmax:
        min_step = 10.0 * abs(np.nextafter(t, direction * np.inf) - t)
        st, t_new, h, h_abs, nf, bad = rk_step_core(t, y, f, h_abs, direction, t_bound, max_step,
                                                    min_step, rtol, atol, A, B, C, E, K, P, h0,
                                                    work)
        nfev += nf
        if bad == bad and bad_t != bad_t:
            bad_t = bad
        if st == 0:
            return 0, m, h_abs, nfev, bad_t
        for c in range(Pd.shape[1]):
            for j in range(n):
                Qs[m, c, j] = 0.0
            for q in range(K.shape[0]):
                pq = Pd[q, c]
                if pq != 0.0:
                    for j in range(n):
                        Qs[m, c, j] += K[q, j] * pq
        for j in range(n):
            ys[m, j] = y[j]
            y[j] = work[0, j]
            f[j] = work[1, j]
        t = t_new
        m += 1
        ts[m] = t
        if bad_t == bad_t or direction * (t - t_bound) >= 0:
            break
    return 1, m, h_abs, nfev, bad_t


def _make():
    import numba

    from ..contact import strip_contact_kernel

    contact = strip_contact_kernel()
    if contact is None:
        return None
    g = dict(globals())
    jit = numba.njit(fastmath={"reassoc", "contract"}, error_model="numpy", cache=True)
    helpers = {name: jit(g[name]) for name in ("_fillet", "_lu_solve", "_a1", "_a2", "_a3")}
    rhs = jit(_rebind(rhs_core, dict(g, contact=contact, **helpers)))
    step = jit(_rebind(rk_step_core, dict(g, rhs=rhs)))
    chunk = jit(_rebind(rk_chunk_core, dict(g, rk_step_core=step)))
    return rhs, chunk, contact


def _rebind(fn, g):
    import types

    return types.FunctionType(fn.__code__, g, fn.__name__, fn.__defaults__, fn.__closure__)


def rhs_kernels():
    """The compiled ``(rhs, rk_step, contact)``, or ``None`` (numba missing or disabled).

    Returns
    -------
    tuple or None
        ``rhs(t, y, h, P, out) -> finite`` (:func:`rhs_core` compiled),
        ``rk_step(...)`` (:func:`rk_step_core` compiled) and the compiled strip law.
    """
    if os.environ.get("BOGIETRACK_NO_NUMBA", "") not in ("", "0"):
        return None
    if "k" not in _CACHE:
        try:
            _CACHE["k"] = _make()
        except ImportError:
            _CACHE["k"] = None
    return _CACHE["k"]


def compiled_rk45(P, h0, report, steps=64):
    """A :class:`scipy.integrate.RK45` whose steps run in the compiled kernel.

    Same tableau, error norm, step control, dense output and initial step as
    scipy's RK45; one solver step of :func:`scipy.integrate.solve_ivp` is up to
    ``steps`` RK45 steps taken in compiled code, with their dense output joined
    piecewise (so the Python work per RK45 step is small).  For
    :func:`scipy.integrate.solve_ivp` as ``method=``.

    Parameters
    ----------
    P : tuple
        The packed model (see :func:`rhs_core`).
    h0 : ndarray (4,)
        Constant roughness (zeros).
    report : callable
        ``report(t)`` is called with the first time the right-hand side was not finite.
    steps : int
        RK45 steps per solver step.

    Returns
    -------
    type
        A subclass of :class:`scipy.integrate.RK45`.
    """
    import scipy.integrate
    from scipy.integrate import DenseOutput

    _, chunk, _ = rhs_kernels()

    class _Piecewise(DenseOutput):
        def __init__(self, ts, ys, Qs):
            super().__init__(ts[0], ts[-1])
            self.ts, self.ys, self.Qs = ts, ys, Qs
            self.hs = np.diff(ts)

        def _call_impl(self, t):
            t = np.asarray(t, dtype=float)
            k = np.clip(np.searchsorted(self.ts, t, side="right") - 1, 0, self.hs.size - 1)
            h = self.hs[k]
            x = (t - self.ts[k]) / h
            p = np.cumprod(np.stack([x] * self.Qs.shape[1]), axis=0)    # x, x^2, x^3, x^4
            if t.ndim == 0:
                return h * (p @ self.Qs[k]) + self.ys[k]
            return (h[:, None] * np.einsum("kcn,ck->kn", self.Qs[k], p) + self.ys[k]).T

    class CompiledRK45(scipy.integrate.RK45):
        """RK45 with its steps in compiled code, ``steps`` per solver step."""

        def _step_impl(self):
            n = self.n
            ts = np.empty(steps + 1)
            ys = np.empty((steps, n))
            Qs = np.empty((steps, self.P.shape[1], n))
            y = self.y.copy()
            f = self.f.copy()
            atol = np.ascontiguousarray(np.broadcast_to(np.asarray(self.atol, dtype=float), (n,)))
            st, m, h_abs, nfev, bad = chunk(
                self.t, y, f, float(self.h_abs), float(self.direction), float(self.t_bound),
                float(self.max_step), float(self.rtol), atol, self.A, self.B, self.C, self.E,
                np.ascontiguousarray(self.P, dtype=float), self.K, P, h0, ts, ys, Qs,
                np.empty((2, n)))
            self.nfev += nfev
            if bad == bad:
                report(bad)
            if m == 0:
                return False, self.TOO_SMALL_STEP
            self.pieces = (ts[:m + 1], ys[:m], Qs[:m])
            self.h_previous = ts[m] - ts[m - 1]
            self.y_old = ys[m - 1]
            self.t = ts[m]
            self.y = y
            self.h_abs = h_abs
            self.f = f
            return True, None

        def _dense_output_impl(self):
            return _Piecewise(*self.pieces)

    return CompiledRK45
