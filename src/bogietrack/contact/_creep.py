"""Tangential wheel-rail contact: Kalker's linear creep forces, FASTSIM and fast laws.

The creep-force part of the contact interface of the paper (Szolc, Sec. 3),
for a Hertzian contact ellipse of given semi-axes (:mod:`bogietrack.contact`
computes the ellipse):

* Kalker's linear creep forces and spin moment with the coefficients of
  :mod:`bogietrack.contact`;
* FASTSIM (Kalker's simplified theory, elliptic or parabolic traction bound),
  the reference for the nonlinear range;
* closed-form laws for time integration: the simplified theory solved in
  closed form strip by strip with spin (``"strip"``, default), and Polach's
  and Shen-Hedrick-Elkins' saturation of the linear resultant; the
  coefficient :math:`\\sigma` of the paper's Sec. 3.

The public names are those of :mod:`bogietrack.contact` (``bogietrack.contact.fastsim`` etc.).

Conventions (Kalker): contact-fixed axes, ``x`` in the rolling direction,
``y`` lateral; creepages :math:`\\xi, \\eta` (dimensionless) and spin
:math:`\\varphi` (1/m); the forces returned are those acting on the wheel and
oppose the creepage, e.g. :math:`F_x = -G ab C_{11} \\xi` in the linear range.
All quantities are SI.  See ``docs/contact.md``.
"""

from __future__ import annotations

import math

import numpy as np

from .._validation import ParameterError, check_number
from ._kalker import kalker_coefficients

__all__ = [
    "linear_creep_forces", "fastsim", "fast_creep_forces", "creep_forces",
    "saturation_coefficient",
]


def check_poisson(name, value):
    """Poisson's ratio check: [0, 0.5) (incompressible excluded, see docs)."""
    return check_number(name, value, low=0.0, high=0.5, high_open=True)


def as_float_array(x):
    return np.asarray(x, dtype=float)


def scalar_or_array(x, scalar):
    return float(np.asarray(x).ravel()[0]) if scalar else x


def _check_tangential(a, b, load, xi, eta, phi, mu, G, nu):
    return (check_number("a", a, low=0.0, low_open=True),
            check_number("b", b, low=0.0, low_open=True),
            check_number("load", load, low=0.0),
            check_number("xi", xi), check_number("eta", eta), check_number("phi", phi),
            check_number("mu", mu, low=0.0),
            check_number("G", G, low=0.0, low_open=True),
            check_poisson("nu", nu))


def linear_creep_forces(a, b, xi, eta, phi, G, nu):
    """Kalker's linear creep forces and spin moment (no saturation).

    Parameters
    ----------
    a, b : float or array_like
        Semi-axes in the rolling / lateral direction (m).
    xi, eta : float or array_like
        Longitudinal and lateral creepage (-).
    phi : float or array_like
        Spin creepage (1/m).
    G : float or array_like
        Shear modulus (Pa).
    nu : float or array_like
        Poisson's ratio, ``0 <= nu < 0.5``.

    Returns
    -------
    Fx, Fy, Mz : numpy.ndarray or float
        :math:`F_x = -Gc^2C_{11}\\xi`, :math:`F_y = -Gc^2C_{22}\\eta - Gc^3C_{23}\\varphi`,
        :math:`M_z = Gc^3C_{23}\\eta - Gc^4C_{33}\\varphi`, :math:`c^2 = ab`
        (Kalker 1990, linear theory); these are the bracketed terms of the
        paper's :math:`F_{10}, F_{11}, F_{22}, F_{23}` with :math:`\\sigma = 1`.
    """
    a, b, _, xi, eta, phi, _, G, nu = _check_tangential(a, b, 0.0, xi, eta, phi, 0.0, G, nu)
    fx, fy_eta, fy_phi, mz = _linear_parts(a, b, xi, eta, phi, G, nu)
    return fx, fy_eta + fy_phi, mz


def _linear_parts(a, b, xi, eta, phi, G, nu):
    """Kalker's linear Fx, the lateral forces of eta and of phi separately, and Mz."""
    c11, c22, c23, c33 = kalker_coefficients(as_float_array(a) / as_float_array(b), nu)
    c2 = as_float_array(a) * as_float_array(b)
    c = np.sqrt(c2)
    fx = -G * c2 * c11 * xi
    mz = G * c2 * c * c23 * eta - G * c2 * c2 * c33 * phi
    return fx, -G * c2 * c22 * eta, -G * c2 * c * c23 * phi, mz


def fastsim(a, b, load, xi, eta, phi, mu, G, nu, n_grid=(40, 40), bound="elliptic"):
    """Kalker's FASTSIM (simplified theory of rolling contact).

    Parameters
    ----------
    a, b : float or array_like
        Contact semi-axes in the rolling and lateral direction (m).
    load : float or array_like
        Normal force :math:`Q \\ge 0` (N).
    xi, eta, phi : float or array_like
        Longitudinal and lateral creepage (-), spin (1/m).
    mu : float or array_like
        Coefficient of friction.
    G : float or array_like
        Shear modulus (Pa).
    nu : float or array_like
        Poisson's ratio, ``0 <= nu < 0.5``.
    n_grid : int or (int, int), optional
        Number of cells per strip in the rolling direction and number of
        strips across the ellipse (default ``(40, 40)``).
    bound : {"elliptic", "parabolic"}, optional
        Traction bound :math:`\\mu p_n` with the Hertzian (elliptic) pressure
        (recommended, default) or Kalker's original parabolic pressure
        :math:`2Q/(\\pi ab)(1 - x^2/a^2 - y^2/b^2)`.

    Returns
    -------
    Fx, Fy, Mz : numpy.ndarray or float
        Tangential forces (N) and spin moment (N m) on the wheel.

    Notes
    -----
    Kalker, "A fast algorithm for the simplified theory of rolling contact",
    Vehicle System Dynamics 11 (1982) 1-13.  Flexibilities
    :math:`L_1 = 8a/(3GC_{11})`, :math:`L_2 = 8a/(3GC_{22})`,
    :math:`L_3 = \\pi a\\sqrt{a/b}/(4GC_{23})`, so that the linear limit equals
    Kalker's exact linear theory for :math:`F_x, F_y`.  Tractions are marched
    from the leading edge of each strip to the cell centres and projected on
    the traction bound there; forces are midpoint sums over the cells.  The
    discrete pressure is normalised so that its integral is exactly ``load``,
    hence full sliding gives exactly :math:`\\mu Q`.  Used as the reference for
    the nonlinear coefficient :math:`\\sigma` of the paper's Sec. 3.
    """
    args = _check_tangential(a, b, load, xi, eta, phi, mu, G, nu)
    if bound not in ("elliptic", "parabolic"):
        raise ParameterError("bound", bound, "'elliptic' or 'parabolic'")
    grid = (n_grid, n_grid) if np.ndim(n_grid) == 0 else tuple(n_grid)
    if len(grid) != 2 or any(int(v) != v or v < 2 for v in grid):
        raise ParameterError("n_grid", n_grid, "int or pair of ints >= 2")
    nx, ny = int(grid[0]), int(grid[1])
    scalar = all(np.ndim(v) == 0 for v in args)
    arrs = np.broadcast_arrays(*(as_float_array(v) for v in args))
    shape = arrs[0].shape
    a, b, q, xi, eta, phi, mu, G, nu = (v.reshape(-1, 1) for v in arrs)
    c11, c22, c23, _ = kalker_coefficients(a / b, nu)
    inv_l1 = 3.0 * G * c11 / (8.0 * a)
    inv_l2 = 3.0 * G * c22 / (8.0 * a)
    inv_l3 = 4.0 * G * c23 / (np.pi * a * np.sqrt(a / b))
    s = -1.0 + (2.0 * np.arange(ny) + 1.0) / ny            # y/b at strip centres
    y = b * s                                              # (N, ny)
    frac = np.sqrt(1.0 - s * s)                            # half/a
    half = a * frac                                        # strip half-lengths
    dx = 2.0 * half / nx
    dy = 2.0 * b / ny
    # cell centres along each strip, x/half = tc (leading edge x = +half)
    tc = 1.0 - (2.0 * np.arange(1, nx + 1) - 1.0) / nx
    prof = np.sqrt(1.0 - tc * tc) if bound == "elliptic" else (1.0 - tc * tc)
    fac = frac if bound == "elliptic" else frac * frac     # strip amplitude
    total = np.sum(fac * dx * dy, axis=-1, keepdims=True) * np.sum(prof)
    with np.errstate(invalid="ignore", divide="ignore"):
        amp = np.where(total > 0, q / total, 0.0) * fac    # pressure = amp * prof
    ax_ = xi * inv_l1 - phi * y * inv_l3                   # d(px)/dx source
    px = np.zeros_like(y)
    py = np.zeros_like(y)
    fx = np.zeros_like(y)
    fy = np.zeros_like(y)
    mzx = np.zeros_like(y)
    x_prev, step = half, 0.5 * dx                          # leading edge -> first centre
    for i in range(nx):
        x = half * tc[i]
        xm = 0.5 * (x + x_prev)
        px = px - ax_ * step
        py = py - (eta * inv_l2 + phi * xm * inv_l3) * step
        g = mu * amp * prof[i]
        tau = np.hypot(px, py)
        red = np.where(tau > g, g / np.maximum(tau, 1e-300), 1.0)
        px = px * red
        py = py * red
        fx = fx + px
        fy = fy + py
        mzx = mzx + x * py
        x_prev, step = x, dx
    fx_t = np.sum(fx * dx * dy, axis=-1)
    fy_t = np.sum(fy * dx * dy, axis=-1)
    mz_t = np.sum((mzx - y * fx) * dx * dy, axis=-1)
    res = tuple(v.reshape(shape) for v in (fx_t, fy_t, mz_t))
    return tuple(scalar_or_array(v, scalar) for v in res)


def _she_factor(beta):
    """Shen-Hedrick-Elkins f(beta)/beta, f = beta - beta^2/3 + beta^3/27 (beta < 3), 1 beyond."""
    return np.where(beta < 3.0, 1.0 - beta / 3.0 + beta * beta / 27.0, 1.0 / np.maximum(beta, 3.0))


def _polach_factor(beta):
    """Polach f(beta)/beta, f = 2/pi (eps/(1+eps^2) + arctan eps), eps = pi beta/4."""
    eps = np.maximum(0.7853981633974483 * beta, 1e-12)
    return 0.5 * (1.0 / (1.0 + eps * eps) + np.arctan(eps) / eps)


#: Saturation functions of the resultant laws, sigma = f(beta)/beta.
FAST_LAWS = {"she": _she_factor, "polach": _polach_factor}
#: All closed-form laws; "strip" (default) is the strip solution below.
CLOSED_LAWS = ("strip", "polach", "she")
METHODS_TEXT = "'strip', 'polach', 'she' or 'fastsim'"


# ---------------------------------------------------------------------------
# The "strip" law: the simplified theory solved in closed form, strip by strip
# ---------------------------------------------------------------------------
# Strips y/b = Y_i at the 4 Gauss-Legendre nodes; force weights (6/pi) w_i (1 - Y_i^2)
# (they sum to 8/pi: full sliding gives mu Q).  Along a strip, u in [0, 1] from the
# leading edge; tractions in units of (mu p0/a) 2h, bound sqrt(u(1 - u)).  The spin dome
# is scaled by kappa (= 1 + 1.6e-3) so that the 4-strip sum of its linear lateral force
# equals Kalker's C23 force exactly: kappa sum w (1 - Y^2)^(3/2) = 3 pi/8.
_N_STRIPS = 4
_STRIP_Y, _STRIP_W = np.polynomial.legendre.leggauss(_N_STRIPS)
_STRIP_H = np.sqrt(1.0 - _STRIP_Y ** 2)
_STRIP_KAPPA = 0.375 * np.pi / float(np.sum(_STRIP_W * _STRIP_H ** 3))
_STRIP_SW = (6.0 / np.pi / 8.0) * _STRIP_W * _STRIP_H ** 2    # /8: strip_sums works with 8 Phi
_C = {k: np.array(v) for k, v in (("1", 1.0), ("4", 4.0), ("8/3", 8.0 / 3.0), ("tiny", 1e-12),
                                  ("tiny2", 1e-300), ("1/2", 0.5), ("16", 16.0),
                                  ("-1/16", -1.0 / 16.0))}


def strip_matrix(b_over_a=None):
    """Matrix (3 x strips, k) from the linear forces over mu Q to ``z = [ex; ey; sy]``.

    Columns: ``F_x``, ``F_y(eta)``, ``F_y(phi)`` over ``mu Q`` and, without
    ``b_over_a``, a fourth one ``(b/a) F_y(phi)/(mu Q)`` (per-contact ellipse shape).
    Rows: the creepage vector ``E = (ex, ey)`` of each strip, including the spin's
    longitudinal creepage ``-(8/3)(b/a) Y F_y(phi)/(mu Q)``, and the spin dome
    ``sy = (8/3) kappa sqrt(1 - Y^2) F_y(phi)/(mu Q)``.
    """
    n = _N_STRIPS
    m = np.zeros((3 * n, 3 if b_over_a is not None else 4))
    m[:n, 0] = 0.25 * np.pi
    twist = -(8.0 / 3.0) * _STRIP_Y
    if b_over_a is not None:
        m[:n, 2] = twist * b_over_a
    else:
        m[:n, 3] = twist
    m[n:2 * n, 1] = 0.25 * np.pi
    m[2 * n:, 2] = (8.0 / 3.0) * _STRIP_KAPPA * _STRIP_H
    return m


def strip_sums(z, sqrt=np.sqrt, hypot=np.hypot, arccos=np.arccos, exp=np.exp, sin=np.sin,
                cos=np.cos, absolute=np.absolute, one=_C["1"], four=_C["4"], c83=_C["8/3"],
                tiny=_C["tiny"], tiny2=_C["tiny2"], half=_C["1/2"], p16=_C["16"],
                m16=_C["-1/16"]):
    """``(Fx, Fy)/(mu Q)`` of the strip law from ``z`` (see :func:`strip_matrix`).

    Hot path of ``fast_creep_forces(law="strip")`` and ``WheelRailContact``: plain
    array operations, the strips along the first axis of each block of ``z``.
    """
    ex, ey, sy = z.reshape((3, _N_STRIPS) + z.shape[1:])
    sy = sy * (one + (half * absolute(sy)) ** p16) ** m16    # dome kept below the bound, |S| < 2
    ex2 = ex * ex
    m = hypot(ex, ey) + tiny                      # |E|
    c1 = one + m * m
    c2 = ey + sy
    c3 = one + ex2
    u = one / (c3 + c2 * c2)                      # onset u* = 1/(1 + |E + S(1 - u*) e_y|^2):
    w = c2 - sy * u                               # a Newton step from the leading edge, then
    u = one / (c3 + w * w)                        # fixed-point steps, rising to the first
    w = c2 - sy * u                               # crossing of the bound
    u = one / (c3 + w * w)
    w = c2 - sy * u
    u = one / (c3 + w * w)
    r = one - u
    sa = u - r                                    # u = (1 + sin A)/2: sin, cos of the onset A*
    ca2 = four * (u * r)
    ca = sqrt(ca2)
    T = arccos(sa)                                # slip zone A* .. pi/2, span T
    g8 = T - sa * ca                              # 8 x its force (the integral of the bound)
    tau = half * (g8 + ca2 * ca2 / (g8 + tiny2))  # pi/2 - its cos^2-weighted centroid
    zi = ey + sy * r                              # onset traction direction (ex, zi)
    D = exp(m * (tau - T))                        # its memory at the centroid (relaxation |E|)
    a1 = D / (hypot(ex, zi) + tiny2)
    a2 = (one - D) / m
    vx = ex * (a1 + a2)                           # D e_onset + (1 - D) e_E
    vy = zi * a1 + ey * a2
    rot = (sy * vx / c1) * ((m * sa - ca) * D + sin(tau) - m * cos(tau))   # spin-driven turn
    cr, sr = cos(rot), sin(rot)
    u2 = u * u
    a4 = four * u2
    phx = ex * a4 + g8 * (vx * cr - vy * sr)      # 8 x (adhesion + slip zone)
    phy = ey * a4 + g8 * (vx * sr + vy * cr) + (u2 * (four - c83 * u)) * sy
    return _STRIP_SW.dot(phx), _STRIP_SW.dot(phy)


def strip_rows(m):
    """Per-strip scalars ``(rx, rt, ry, rs, w)`` of a 3-column strip matrix, for strip_point."""
    n = _N_STRIPS
    return tuple((float(m[i, 0]), float(m[i, 2]), float(m[n + i, 1]), float(m[2 * n + i, 2]),
                  float(_STRIP_SW[i])) for i in range(n))


def strip_point(x1, e1, p1, rows):
    """:func:`strip_sums` for one contact in float arithmetic (the same formulas).

    For the few contacts of a bogie the numpy call overhead of the vectorised form
    dominates; ``WheelRailContact`` evaluates them with this (and, with the
    optional extra ``bogietrack[fast]``, with this very function compiled by numba,
    :mod:`bogietrack.contact`, so it uses only ``math`` and float arithmetic).
    Inputs: the columns of the strip matrix ``rows`` (:func:`strip_rows`) act on
    ``x1, e1, p1``.
    """
    px = 0.0
    py = 0.0
    for rx, rt, ry, rs, sw in rows:
        ex = rx * x1 + rt * p1
        ey = ry * e1
        sy = rs * p1
        t = 0.5 * abs(sy)
        sy = sy * (1.0 + t ** 16) ** -0.0625 if t < 1e3 else math.copysign(2.0, sy)
        ex2 = ex * ex
        m = math.hypot(ex, ey) + 1e-12
        c1 = 1.0 + m * m
        c2 = ey + sy
        c3 = 1.0 + ex2
        u = 1.0 / (c3 + c2 * c2)
        w = c2 - sy * u
        u = 1.0 / (c3 + w * w)
        w = c2 - sy * u
        u = 1.0 / (c3 + w * w)
        w = c2 - sy * u
        u = 1.0 / (c3 + w * w)
        r = 1.0 - u
        sa = u - r
        ca2 = 4.0 * (u * r)
        ca = math.sqrt(ca2)
        T = math.acos(sa)
        g8 = T - sa * ca
        tau = 0.5 * (g8 + ca2 * ca2 / (g8 + 1e-300))
        zi = ey + sy * r
        D = math.exp(m * (tau - T))
        a1 = D / (math.hypot(ex, zi) + 1e-300)
        a2 = (1.0 - D) / m
        vx = ex * (a1 + a2)
        vy = zi * a1 + ey * a2
        rot = (sy * vx / c1) * ((m * sa - ca) * D + math.sin(tau) - m * math.cos(tau))
        cr, sr = math.cos(rot), math.sin(rot)
        u2 = u * u
        a4 = 4.0 * u2
        px += sw * (ex * a4 + g8 * (vx * cr - vy * sr))
        py += sw * (ey * a4 + g8 * (vx * sr + vy * cr) + (u2 * (4.0 - 8.0 / 3.0 * u)) * sy)
    return px, py


def strip_contact(q, x, e, p, rows, lx, ly, ls, mu, ks, km):
    """Strip-law forces ``(Fx, Fy, Mz, sigma)`` of one contact in float arithmetic.

    ``q`` load (N), ``x, e, p`` creepages and spin; ``rows`` from
    :func:`strip_rows`; ``lx, ly, ls`` the linear-force factors over ``mu Q`` and
    ``ks, km`` the spin-moment constants of ``WheelRailContact``.  Shared by the
    float path and the compiled kernel of :mod:`bogietrack.contact`.
    """
    if q < 0.0:
        q = 0.0
    q13 = q ** (1.0 / 3.0)
    iq = 1.0 / (q13 if q13 > 1e-100 else 1e-100)
    x1 = x * iq
    e1 = e * iq
    px, py = strip_point(x1, e1, p, rows)
    s = (math.hypot(px, py) + 1e-300) / (math.hypot(lx * x1, ly * e1 + ls * p) + 1e-300)
    muq = mu * q
    return muq * px, muq * py, q * (ks * e - (km * q13) * p) * (s if s < 1.0 else 1.0), s


def fast_creep_forces(a, b, load, xi, eta, phi, mu, G, nu, law="strip"):
    """Closed-form saturated creep forces for time integration.

    Parameters
    ----------
    a, b, load, xi, eta, phi, mu, G, nu
        As in :func:`fastsim`.
    law : {"strip", "polach", "she"}, optional
        ``"strip"`` (default): Kalker's simplified theory with the elliptic
        traction bound solved in closed form strip by strip, spin included
        (see Notes).  ``"polach"``, ``"she"``: a saturation function applied
        to the resultant of Kalker's linear forces including the lateral force
        of spin.

    Returns
    -------
    Fx, Fy, Mz, sigma, slip : numpy.ndarray or float
        Forces (N), spin moment (N m), the coefficient
        :math:`\\sigma = |F|/|F_{lin}|` of the paper's Sec. 3 and the relative
        slip :math:`s = |F_{lin}|/(3\\mu Q)` ("full slip = 1", paper Sec. 4).

    Notes
    -----
    ``"strip"`` solves the theory FASTSIM discretises (Kalker, Vehicle System
    Dynamics 11 (1982) 1-13, elliptic traction bound) in closed form along each
    of 4 strips ``y = const`` (Gauss-Legendre), in the spirit of Kalker's strip
    theory with spin (Proc. KNAW B 70 (1967)).  With ``u`` the distance from the
    leading edge in strip lengths and tractions in units of the bound scale, the
    adhesion traction is :math:`E u + S u(1-u)\\,e_y` and the bound
    :math:`\\sqrt{u(1-u)}`; :math:`E = (\\pi/4)(F_x, F_{y\\eta})/(\\mu Q)` from the
    linear forces plus the spin's longitudinal creepage of the strip
    :math:`-(8/3)(b/a)(y/b)F_{y\\varphi}/(\\mu Q)`, and the spin dome
    :math:`S = (8/3)\\sqrt{1-y^2/b^2}\\,F_{y\\varphi}/(\\mu Q)`.  Per strip: slip
    onset :math:`u^* = 1/(1+|E + S(1-u^*)e_y|^2)` (rising iteration from the
    leading edge), adhesion force :math:`E u^{*2}/2 + S(u^{*2}/2 - u^{*3}/3)e_y`,
    slip zone on the bound with force :math:`(T - \\sin T\\cos T)/8`,
    :math:`T = \\arccos(2u^*-1)`, and a direction that relaxes from the onset
    traction towards the local rigid slip :math:`E + S(1-2u)e_y` (FASTSIM's
    projection, linearised and solved in closed form, evaluated at the centroid
    of the slip zone).  :math:`|S|` is held smoothly below 2, the pure-spin
    threshold above which a strip would slide in its middle first (not
    modelled).  Without spin this is exactly Polach's function (the strip
    integral of the theory for pure creepage); the linear limit is Kalker's.
    No constant is fitted.  ``Mz`` is the linear moment times
    :math:`\\min(\\sigma, 1)` (the strips do not resolve it); :math:`\\sigma` may
    exceed 1 where lateral creepage cancels the spin's linear force (FASTSIM's
    does too).

    ``"polach"`` and ``"she"`` scale the linear forces of :func:`linear_creep_forces`
    (including the lateral force of spin) by :math:`\\sigma = f(\\beta)/\\beta`,
    :math:`\\beta = |F_{lin}|/(\\mu Q)` (the combination of Shen, Hedrick and
    Elkins, Proc. 8th IAVSD Symp., 1983).  ``"she"``:
    :math:`f = \\beta - \\beta^2/3 + \\beta^3/27` (:math:`\\beta < 3`), else 1.
    ``"polach"``: :math:`f = (2/\\pi)(\\varepsilon/(1+\\varepsilon^2) + \\arctan\\varepsilon)`,
    :math:`\\varepsilon = \\pi\\beta/4`, the saturation function of O. Polach
    (Vehicle System Dynamics Suppl. 33 (1999) 728-739) with :math:`k_A = k_S = 1`.
    Largest deviation from FASTSIM over the running range (``docs/contact.md``),
    :math:`\\mu` = 0.1 / 0.2 / 0.3 / 0.4 / 0.5: ``"strip"`` 2.1 / 0.5 / 0.5 /
    0.5 / 0.5 %, ``"polach"`` 90 / 19.6 / 7.6 / 5.4 / 4.2 %, ``"she"`` 84 / 17 /
    12 / 11 / 10 %.
    """
    args = _check_tangential(a, b, load, xi, eta, phi, mu, G, nu)
    if law not in CLOSED_LAWS:
        raise ParameterError("law", law, "'strip', 'polach' or 'she'")
    a, b, q, xi, eta, phi, mu, G, nu = args
    fx, fy_eta, fy_phi, mz = _linear_parts(a, b, xi, eta, phi, G, nu)
    fy = fy_eta + fy_phi
    flin = np.hypot(fx, fy)
    muq = as_float_array(mu) * as_float_array(q)
    scalar = all(np.ndim(v) == 0 for v in args)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        beta = np.where(muq > 0, flin / np.where(muq > 0, muq, 1.0),
                        np.where(flin > 0, np.inf, 0.0))
        if law != "strip":
            sig = FAST_LAWS[law](beta)
            out = (fx * sig, fy * sig, mz * sig, sig, beta / 3.0)
            return tuple(scalar_or_array(np.asarray(v), scalar) for v in out)
        inv = np.where(muq > 0, 1.0 / np.where(muq > 0, muq, 1.0), 0.0)
        cols = np.broadcast_arrays(fx * inv, fy_eta * inv, fy_phi * inv, as_float_array(b) / as_float_array(a))
        shape = cols[0].shape
        cols = [np.ravel(v) for v in cols]
        cols[3] = cols[3] * cols[2]
        px, py = strip_sums(strip_matrix().dot(cols))
        fxs, fys = muq * px.reshape(shape), muq * py.reshape(shape)
        sig = np.where(flin > 0, np.hypot(fxs, fys) / np.where(flin > 0, flin, 1.0), 1.0)
        sig = np.where(muq > 0, sig, 0.0)
    out = (fxs, fys, mz * np.minimum(sig, 1.0), sig, beta / 3.0)
    return tuple(scalar_or_array(np.asarray(v), scalar) for v in out)


def creep_forces(a, b, load, xi, eta, phi, mu, G, nu, method="strip", n_grid=(40, 40)):
    """Nonlinear creep forces by the selected law.

    Parameters
    ----------
    a, b, load, xi, eta, phi, mu, G, nu
        As in :func:`fastsim`.
    method : {"strip", "polach", "she", "fastsim"}
        Fast closed-form law (default ``"strip"``, for time integration, see
        :func:`fast_creep_forces`) or FASTSIM (reference).
    n_grid : int or (int, int)
        FASTSIM grid (ignored otherwise).

    Returns
    -------
    Fx, Fy, Mz : numpy.ndarray or float
    """
    if method in CLOSED_LAWS:
        return fast_creep_forces(a, b, load, xi, eta, phi, mu, G, nu, law=method)[:3]
    if method == "fastsim":
        return fastsim(a, b, load, xi, eta, phi, mu, G, nu, n_grid=n_grid)
    raise ParameterError("method", method, METHODS_TEXT)


def saturation_coefficient(a, b, load, xi, eta, phi, mu, G, nu, method="strip", n_grid=(40, 40)):
    """Coefficient sigma of the nonlinear Kalker theory (paper, Sec. 3) and relative slip.

    Parameters
    ----------
    a, b, load, xi, eta, phi, mu, G, nu
        As in :func:`fastsim`; ``xi, eta, phi`` are the paper's micro-slips
        :math:`\\nu_x, \\nu_y, \\nu_{0z}`.
    method : {"strip", "polach", "she", "fastsim"}
        Law, as in :func:`creep_forces` (default ``"strip"``).
    n_grid : int or (int, int)
        FASTSIM grid (only for ``"fastsim"``).

    Returns
    -------
    sigma, slip : numpy.ndarray or float
        :math:`\\sigma = |F|/|F_{lin}|` (resultant of ``Fx, Fy``; 1 at zero
        creepage; <= 1 for ``"polach"``, ``"she"``; ``"strip"`` and FASTSIM
        exceed 1 where lateral creepage cancels the linear force of spin, and
        FASTSIM by its discretisation error, 3e-4 on 40 x 40) and
        :math:`s = |F_{lin}|/(3\\mu Q)`, the slip relative to full slip (= 1).
    """
    if method in CLOSED_LAWS:
        return fast_creep_forces(a, b, load, xi, eta, phi, mu, G, nu, law=method)[3:]
    if method != "fastsim":
        raise ParameterError("method", method, METHODS_TEXT)
    fx, fy, _ = fastsim(a, b, load, xi, eta, phi, mu, G, nu, n_grid=n_grid)
    slip = fast_creep_forces(a, b, load, xi, eta, phi, mu, G, nu)[4]
    flin = np.hypot(*linear_creep_forces(a, b, xi, eta, phi, G, nu)[:2])
    sig = np.where(flin > 0, np.hypot(fx, fy) / np.maximum(flin, 1e-300), 1.0)
    return scalar_or_array(sig, np.ndim(sig) == 0), slip
