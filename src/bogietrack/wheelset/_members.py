"""Exact dynamic-stiffness members of the wheelset axles (Sec. 3.1, (3.1), (3.7)-(3.9)).

Each uniform axle segment is a member whose end forces are exact
transcendental functions of omega: Euler-Bernoulli bending (3.1)_1 and
St-Venant torsion (3.1)_2, without damping, or with the Voigt damping of (3.1)
as a complex stiffness (``bending_members_stiffness``, ``torsion_member_stiffness``;
only for the frequency response: the root search is undamped).  The member relations are
written with *scaled* hyperbolic functions (``cosh x, sinh x`` multiplied by
``2 exp(-x)``) and with cancellation-free power series for small arguments, so
nothing overflows and nothing loses precision.  The clamped-clamped member
counts ``J0`` are the member part of the Wittrick-Williams count; the assembly
and the root search are in :mod:`bogietrack.numerics`; the names of this module
are public as ``bogietrack.wheelset.*``.

Public objects
--------------
bending_member_stiffness, torsion_member_stiffness
    4x4 / 2x2 exact member dynamic stiffness.
bending_member_pole_factor
    scaled clamped-clamped characteristic function (poles of the bending member).
bending_member_clamped_count, torsion_member_clamped_count
    ``J0`` contribution of one member.
bending_shape_matrix, torsion_shape_matrix
    exact shape functions inside a member (for the eigenfunctions U, W, Theta).
"""

from __future__ import annotations

import cmath
import math

import numpy as np

__all__ = [
    "bending_member_stiffness", "bending_member_clamped_count", "bending_shape_matrix",
    "bending_member_pole_factor", "bending_members_stiffness", "bending_members_shape_matrices",
    "torsion_member_stiffness", "torsion_member_clamped_count", "torsion_shape_matrix",
]

# ----------------------------------------------------------------------------- series
_NTERMS = 14
# 1/(4k+r)! for r = 0..3, k = 0.._NTERMS-1
_INVFACT = np.array([[1.0 / math.factorial(4 * k + r) for k in range(_NTERMS)] for r in range(4)])
_M4 = np.array([(-4.0) ** k for k in range(_NTERMS)])
_SERIES_LIMIT = 2.0   # member argument below which the power series are used


def _pow4(lam):
    return (lam ** 4) ** np.arange(_NTERMS)


def _bending_combos(lam):
    """Numerators and denominator of the exact bending member stiffness.

    Returns ``(delta, n11, n12, n13, n14, n22, n24)``, all multiplied by the same
    positive factor (1 for the series branch, ``2 exp(-lam)`` otherwise), where

    ``delta = 1 - cos*cosh``, ``n11 = cos*sinh + sin*cosh``, ``n12 = sin*sinh``,
    ``n13 = sin + sinh``, ``n14 = cosh - cos``, ``n22 = sin*cosh - cos*sinh``,
    ``n24 = sinh - sin`` (all of argument ``lam``).
    """
    if lam <= _SERIES_LIMIT:
        p = _pow4(lam)
        delta = -np.dot(_M4[1:] * _INVFACT[0, 1:], p[1:])
        n11 = 2.0 * lam * np.dot(_M4 * _INVFACT[1], p)
        n12 = 2.0 * lam ** 2 * np.dot(_M4 * _INVFACT[2], p)
        n22 = 4.0 * lam ** 3 * np.dot(_M4 * _INVFACT[3], p)
        n13 = 2.0 * lam * np.dot(_INVFACT[1], p)
        n14 = 2.0 * lam ** 2 * np.dot(_INVFACT[2], p)
        n24 = 2.0 * lam ** 3 * np.dot(_INVFACT[3], p)
        return delta, n11, n12, n13, n14, n22, n24
    t = math.exp(-lam)
    c, s = math.cos(lam), math.sin(lam)
    ch, sh = 1.0 + t * t, 1.0 - t * t          # 2 e^{-lam} cosh, 2 e^{-lam} sinh
    delta = 2.0 * t - c * ch
    return (delta, c * sh + s * ch, s * sh, 2.0 * t * s + sh, ch - 2.0 * t * c,
            s * ch - c * sh, sh - 2.0 * t * s)


def _beta(EI, rhoA, omega):
    return (omega * omega * rhoA / EI) ** 0.25


def bending_member_stiffness(EI, rhoA, L, omega):
    """Exact dynamic stiffness of a uniform Euler-Bernoulli member, (3.1)_1.

    Harmonic solution of ``EI V'''' - rhoA omega^2 V = 0`` (the undamped (3.7),
    ``beta = chi_i k`` of (3.8)) expressed through the end values.

    Parameters
    ----------
    EI : float
        Bending stiffness (N m^2).
    rhoA : float
        Mass per unit length (kg/m).
    L : float
        Member length (m).
    omega : float
        Circular frequency (rad/s), >= 0.

    Returns
    -------
    ndarray, shape (4, 4)
        Real symmetric ``K`` with ``[F1, M1, F2, M2] = K [v1, v1', v2, v2']``,
        the generalized end forces work-conjugate to the end displacements and
        slopes.  At ``omega = 0`` it is the static Hermite stiffness
        ``EI/L^3 [[12, 6L, -12, 6L], ...]``.  The entries have poles at the
        clamped-clamped member frequencies (``delta = 0``).
    """
    lam = _beta(EI, rhoA, omega) * L
    if lam <= _SERIES_LIMIT:
        # every numerator carries a power of lam and delta ~ lam^4/6: divide the
        # series term by term so that lam -> 0 gives the static stiffness exactly
        p = _pow4(lam)
        d4 = -np.dot(_M4[1:] * _INVFACT[0, 1:], p[:-1])   # delta / lam^4
        q11 = 2.0 * np.dot(_M4 * _INVFACT[1], p)          # n11 / lam
        q12 = 2.0 * np.dot(_M4 * _INVFACT[2], p)          # n12 / lam^2
        q22 = 4.0 * np.dot(_M4 * _INVFACT[3], p)          # n22 / lam^3
        q13 = 2.0 * np.dot(_INVFACT[1], p)                # n13 / lam
        q14 = 2.0 * np.dot(_INVFACT[2], p)                # n14 / lam^2
        q24 = 2.0 * np.dot(_INVFACT[3], p)                # n24 / lam^3
    else:
        delta, n11, n12, n13, n14, n22, n24 = _bending_combos(lam)
        d4 = delta
        q11, q13 = n11 * lam ** 3, n13 * lam ** 3
        q12, q14 = n12 * lam ** 2, n14 * lam ** 2
        q22, q24 = n22 * lam, n24 * lam
    k11 = EI / L ** 3 * q11 / d4
    k12 = EI / L ** 2 * q12 / d4
    k13 = -EI / L ** 3 * q13 / d4
    k14 = EI / L ** 2 * q14 / d4
    k22 = EI / L * q22 / d4
    k24 = EI / L * q24 / d4
    return np.array([[k11, k12, k13, k14],
                     [k12, k22, -k14, k24],
                     [k13, -k14, k11, -k12],
                     [k14, k24, -k12, k22]])


def bending_members_stiffness(EI, rhoA, L, omega):
    """Exact dynamic stiffness of many uniform bending members at one frequency.

    The vectorised form of :func:`bending_member_stiffness` (the same formulas,
    branch by branch), used by the root search where the stiffness of every
    member of a wheelset is needed at each trial frequency.

    A complex ``EI`` gives the harmonic solution of a viscoelastic member: the
    Voigt model of (3.1)_1, ``EI (V'''' + e dV''''/dt)``, is ``EI (1 + j omega e)``
    at frequency omega.  The same formulas hold for complex arguments (principal
    fourth root, branch chosen on ``|lam|``); the result is then complex
    symmetric.

    Parameters
    ----------
    EI : ndarray, shape (m,)
        Bending stiffness of each member (N m^2), real, or complex for a
        viscoelastic member.
    rhoA, L : ndarray, shape (m,)
        Mass per unit length (kg/m) and length (m) of each member.
    omega : float
        Circular frequency (rad/s), >= 0.

    Returns
    -------
    ndarray, shape (m, 4, 4)
        ``out[e]`` equals ``bending_member_stiffness(EI[e], rhoA[e], L[e], omega)``
        to round-off (real ``EI``).
    """
    rhoA, L = (np.asarray(a, dtype=float) for a in (rhoA, L))
    EI = np.asarray(EI)
    EI = EI.astype(complex if np.iscomplexobj(EI) else float)
    lam = (omega * omega * rhoA / EI) ** 0.25 * L
    ser = np.abs(lam) <= _SERIES_LIMIT
    if ser.all():
        d4, q11, q12, q22, q13, q14, q24 = _series_quotients(lam)
    elif not ser.any():
        d4, q11, q12, q22, q13, q14, q24 = _exp_quotients(lam)
    else:
        d4, q11, q12, q22, q13, q14, q24 = np.empty((7, lam.size), dtype=lam.dtype)
        for part, fun in ((ser, _series_quotients), (~ser, _exp_quotients)):
            d4[part], q11[part], q12[part], q22[part], q13[part], q14[part], q24[part] = \
                fun(lam[part])
    k11 = EI / L ** 3 * q11 / d4
    k12 = EI / L ** 2 * q12 / d4
    k13 = -EI / L ** 3 * q13 / d4
    k14 = EI / L ** 2 * q14 / d4
    k22 = EI / L * q22 / d4
    k24 = EI / L * q24 / d4
    return np.array([[k11, k12, k13, k14],
                     [k12, k22, -k14, k24],
                     [k13, -k14, k11, -k12],
                     [k14, k24, -k12, k22]]).transpose(2, 0, 1)


_SERIES_COEFFS = np.array([_M4 * _INVFACT[1], _M4 * _INVFACT[2], _M4 * _INVFACT[3],
                           _INVFACT[1], _INVFACT[2], _INVFACT[3]]).T
_SERIES_SCALE = np.array([2.0, 2.0, 4.0, 2.0, 2.0, 2.0])


def _series_quotients(lam):
    """``delta/lam^4`` and the numerators over their powers of lam (series branch), arrays."""
    P = (lam ** 4)[:, None] ** np.arange(_NTERMS)[None, :]
    d4 = -(P[:, :-1] @ (_M4[1:] * _INVFACT[0, 1:]))
    q = (P @ _SERIES_COEFFS) * _SERIES_SCALE
    return (d4,) + tuple(q.T)


def _exp_quotients(x):
    """As :func:`_series_quotients` for ``lam > 2`` (scaled trigonometric-hyperbolic form)."""
    t = np.exp(-x)
    c, s = np.cos(x), np.sin(x)
    ch, sh = 1.0 + t * t, 1.0 - t * t
    x2, x3 = x ** 2, x ** 3
    return (2.0 * t - c * ch, (c * sh + s * ch) * x3, (s * sh) * x2, (s * ch - c * sh) * x,
            (2.0 * t * s + sh) * x3, (ch - 2.0 * t * c) * x2, (sh - 2.0 * t * s) * x)


def bending_member_pole_factor(EI, rhoA, L, omega):
    """Scaled clamped-clamped characteristic function ``Delta`` of a bending member.

    ``1 - cos(lam) cosh(lam)`` divided by ``lam^4`` for ``lam <= 2`` and
    multiplied by ``2 exp(-lam)`` otherwise (positive factors only); its zeros
    are the poles of :func:`bending_member_stiffness`.

    Parameters
    ----------
    EI, rhoA, L : float
        Member data as in :func:`bending_member_stiffness`.
    omega : float
        Circular frequency (rad/s).

    Returns
    -------
    float
    """
    lam = _beta(EI, rhoA, omega) * L
    if lam <= _SERIES_LIMIT:
        return float(-np.dot(_M4[1:] * _INVFACT[0, 1:], _pow4(lam)[:-1]))
    return float(_bending_combos(lam)[0])


def bending_member_clamped_count(EI, rhoA, L, omega):
    """Number ``J0`` of clamped-clamped natural frequencies of a bending member below omega.

    The clamped-clamped frequencies are the roots of ``cos(lam) cosh(lam) = 1``,
    ``lam = beta L``; with ``i = floor(lam/pi)`` the count is
    ``i - (1 - (-1)^i sgn(1 - cos lam cosh lam))/2`` (Wittrick & Williams 1971).

    Parameters
    ----------
    EI, rhoA, L : float
        Bending stiffness (N m^2), mass per length (kg/m), length (m).
    omega : float
        Circular frequency (rad/s).

    Returns
    -------
    int
    """
    lam = _beta(EI, rhoA, omega) * L
    if lam < 4.0:
        return 0
    delta = _bending_combos(lam)[0]
    i = int(lam // math.pi)
    sg = 1.0 if delta > 0 else -1.0
    return i - int(round((1.0 - (-1) ** i * sg) / 2.0))


def _krylov_basis(lam, xi, nder):
    """Scaled Krylov functions psi_k(xi) = K_k(lam xi)/lam^(k-1) and xi-derivatives.

    ``psi_1 = sum (lam xi)^{4m}/(4m)!``, ``psi_2 = xi sum (lam xi)^{4m}/(4m+1)!`` ...
    (all terms positive: no cancellation).  Returns array (nder+1, len(xi), 4).
    """
    xi = np.atleast_1d(np.asarray(xi, dtype=float))
    q = (lam * xi) ** 4
    P = q[:, None] ** np.arange(_NTERMS)[None, :]
    S = [P @ _INVFACT[r] for r in range(4)]
    base = np.stack([S[0], xi * S[1], xi ** 2 * S[2], xi ** 3 * S[3]], axis=-1)
    out = [base]
    l4 = lam ** 4
    cur = base
    for _ in range(nder):
        # psi1' = lam^4 psi4, psi2' = psi1, psi3' = psi2, psi4' = psi3
        cur = np.stack([l4 * cur[:, 3], cur[:, 0], cur[:, 1], cur[:, 2]], axis=-1)
        out.append(cur)
    return np.array(out)


def _exp_basis(lam, xi, nder):
    """Basis cos z, sin z, exp(-z), exp(-(lam - z)), z = lam xi, and xi-derivatives."""
    xi = np.atleast_1d(np.asarray(xi, dtype=float))
    return _exp_basis_many(np.array([float(lam)]), xi[None, :], nder)[:, 0]


def bending_shape_matrix(EI, rhoA, L, omega, x, nder=0):
    """Exact member shape functions ``N(x)`` with ``V(x) = N(x) @ [v1, v1', v2, v2']``.

    Parameters
    ----------
    EI, rhoA, L, omega : float
        Member data and frequency as in :func:`bending_member_stiffness`.
    x : array_like
        Local coordinates in ``[0, L]``.
    nder : int
        Highest derivative (with respect to x) returned.

    Returns
    -------
    ndarray, shape (nder+1, len(x), 4)
        ``out[n]`` is the n-th x-derivative of the shape functions.  They are the
        solution (3.8)_1 restricted to the member, built with the scaled Krylov
        basis (``beta L <= 4``) or the basis ``cos, sin, exp(-z), exp(z - beta L)``
        so that the 4x4 end-value system stays well conditioned.
    """
    lam = _beta(EI, rhoA, omega) * L
    xi = np.atleast_1d(np.asarray(x, dtype=float)) / L
    basis = _krylov_basis if lam <= 4.0 else _exp_basis
    ends = basis(lam, np.array([0.0, 1.0]), 1)          # values/xi-derivatives at ends
    # end dofs scaled: [v1, L v1', v2, L v2']
    T = np.array([ends[0, 0], ends[1, 0], ends[0, 1], ends[1, 1]])
    Cinv = np.linalg.solve(T, np.diag([1.0, L, 1.0, L]))
    vals = basis(lam, xi, nder)
    return np.array([(vals[n] @ Cinv) / L ** n for n in range(nder + 1)])


def bending_members_shape_matrices(EI, rhoA, L, omega, xi, nder=0):
    """Exact shape functions of many bending members at one frequency, vectorised.

    The form of :func:`bending_shape_matrix` for arrays of members (the same
    bases and the same end-value system per member), used for the energy
    quadratures of the mode products.

    Parameters
    ----------
    EI, rhoA, L : ndarray, shape (m,)
        Member data as in :func:`bending_member_stiffness`.
    omega : float
        Circular frequency (rad/s).
    xi : ndarray, shape (m, q)
        Local coordinates divided by the member length, in ``[0, 1]``.
    nder : int
        Highest derivative (with respect to x) returned.

    Returns
    -------
    ndarray, shape (m, nder+1, q, 4)
        ``out[e]`` equals ``bending_shape_matrix(EI[e], rhoA[e], L[e], omega, xi[e] * L[e], nder)``
        to round-off.
    """
    EI, rhoA, L = (np.asarray(a, dtype=float) for a in (EI, rhoA, L))
    xi = np.asarray(xi, dtype=float)
    lam = (omega * omega * rhoA / EI) ** 0.25 * L
    out = np.empty((lam.size, nder + 1, xi.shape[1], 4))
    for part, basis in ((lam <= 4.0, _krylov_basis_many), (lam > 4.0, _exp_basis_many)):
        if not np.any(part):
            continue
        lp, Lp = lam[part], L[part]
        ends = basis(lp, np.broadcast_to([0.0, 1.0], (lp.size, 2)), 1)     # (2, g, 2, 4)
        T = np.stack([ends[0, :, 0], ends[1, :, 0], ends[0, :, 1], ends[1, :, 1]], axis=1)
        rhs = np.zeros((lp.size, 4, 4))
        rhs[:, 0, 0] = rhs[:, 2, 2] = 1.0
        rhs[:, 1, 1] = rhs[:, 3, 3] = Lp
        Cinv = np.linalg.solve(T, rhs)
        vals = basis(lp, xi[part], nder)                                     # (nder+1, g, q, 4)
        out[part] = np.stack([(vals[n] @ Cinv) / (Lp ** n)[:, None, None]
                              for n in range(nder + 1)], axis=1)
    return out


def _krylov_basis_many(lam, xi, nder):
    """:func:`_krylov_basis` for arrays: ``lam`` (g,), ``xi`` (g, q) -> (nder+1, g, q, 4)."""
    q = (lam[:, None] * xi) ** 4
    P = q[..., None] ** np.arange(_NTERMS)
    S = [P @ _INVFACT[r] for r in range(4)]
    base = np.stack([S[0], xi * S[1], xi ** 2 * S[2], xi ** 3 * S[3]], axis=-1)
    out = [base]
    l4 = (lam ** 4)[:, None]
    cur = base
    for _ in range(nder):
        cur = np.stack([l4 * cur[..., 3], cur[..., 0], cur[..., 1], cur[..., 2]], axis=-1)
        out.append(cur)
    return np.array(out)


def _exp_basis_many(lam, xi, nder):
    """:func:`_exp_basis` for arrays: ``lam`` (g,), ``xi`` (g, q) -> (nder+1, g, q, 4)."""
    lam2 = lam[:, None]
    z = lam2 * xi
    c, s, e1, e2 = np.cos(z), np.sin(z), np.exp(-z), np.exp(-(lam2 - z))
    out = []
    cs = [(c, s), (-s, c), (-c, -s), (s, -c)]
    for n in range(nder + 1):
        f = lam2 ** n
        a, b = cs[n % 4]
        out.append(np.stack([f * a, f * b, f * (-1) ** n * e1, f * e2], axis=-1))
    return np.array(out)


# ----------------------------------------------------------------------------- torsion
def torsion_member_stiffness(GJ, rhoJ, L, omega):
    """Exact dynamic stiffness of a uniform torsion member, (3.1)_2.

    A complex ``GJ`` gives the viscoelastic member: the Voigt model of (3.1)_2 is
    ``GJ (1 + j omega tau)`` at frequency omega (complex symmetric result).

    Parameters
    ----------
    GJ : float or complex
        Torsional stiffness ``G J_0`` (N m^2); complex for a viscoelastic member.
    rhoJ : float
        Polar inertia per unit length ``rho J_0`` (kg m).
    L : float
        Length (m).
    omega : float
        Circular frequency (rad/s).

    Returns
    -------
    ndarray, shape (2, 2)
        ``[T1, T2] = K [theta1, theta2]``;
        ``K = GJ k / sin(kL) [[cos kL, -1], [-1, cos kL]]``, ``k = omega/c``,
        ``c = sqrt(GJ/rhoJ)`` (``= sqrt(G/rho)``, (3.7)).
    """
    if isinstance(GJ, complex):
        lam = omega * L * cmath.sqrt(rhoJ / GJ)
        sin, cos = cmath.sin, cmath.cos
    else:
        lam = omega * L * math.sqrt(rhoJ / GJ)
        sin, cos = math.sin, math.cos
    if abs(lam) < 1e-2:
        l2 = lam * lam
        a = 1.0 - l2 / 3.0 - l2 * l2 / 45.0 - 2.0 * l2 ** 3 / 945.0          # lam cot lam
        b = 1.0 + l2 / 6.0 + 7.0 * l2 * l2 / 360.0 + 31.0 * l2 ** 3 / 15120.0  # lam / sin lam
    else:
        s = sin(lam)
        a, b = lam * cos(lam) / s, lam / s
    f = GJ / L
    return f * np.array([[a, -b], [-b, a]])


def torsion_member_clamped_count(GJ, rhoJ, L, omega):
    """``J0`` of a torsion member: clamped-clamped frequencies ``kL = n pi`` below omega.

    Parameters
    ----------
    GJ, rhoJ, L : float
        Torsional stiffness (N m^2), polar inertia per length (kg m), length (m).
    omega : float
        Circular frequency (rad/s).

    Returns
    -------
    int
    """
    lam = omega * L * math.sqrt(rhoJ / GJ)
    return int(lam // math.pi)


def torsion_shape_matrix(GJ, rhoJ, L, omega, x, nder=0):
    """Exact torsion shape functions, ``Theta(x) = N(x) @ [theta1, theta2]``, (3.8)_2.

    Parameters
    ----------
    GJ, rhoJ, L, omega : float
        Member data and frequency as in :func:`torsion_member_stiffness`.
    x : array_like
        Local coordinates in ``[0, L]``.
    nder : int
        Highest x-derivative returned.

    Returns
    -------
    ndarray, shape (nder+1, len(x), 2)
    """
    k = omega * math.sqrt(rhoJ / GJ)
    x = np.atleast_1d(np.asarray(x, dtype=float))
    lam = k * L
    out = []
    if lam < 1e-6:
        lin = [np.stack([1 - x / L, x / L], -1), np.stack([-np.ones_like(x) / L, np.ones_like(x) / L], -1)]
        for n in range(nder + 1):
            out.append(lin[n] if n < 2 else np.zeros((len(x), 2)))
        return np.array(out)
    s = math.sin(lam)
    for n in range(nder + 1):
        f = k ** n
        # sin(k(L-x))/sin(kL), sin(kx)/sin(kL) and derivatives
        ph = n * math.pi / 2
        a = f * (-1) ** n * np.sin(k * (L - x) + ph) / s
        b = f * np.sin(k * x + ph) / s
        out.append(np.stack([a, b], -1))
    return np.array(out)
