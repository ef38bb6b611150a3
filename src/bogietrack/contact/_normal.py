"""Hertz normal contact of wheel and rail (Sec. 2): the ellipse from the exact elliptic
integrals, the unilateral law :math:`Q(\\delta)` with stiffness :math:`k_C(Q)` that is zero
for a negative force, and the static contact of a bogie's wheel on a track's rail."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.special import ellipe, ellipk

from ._creep import as_float_array, check_poisson, scalar_or_array
from .._validation import ParameterError, check_number

__all__ = ["HertzContact", "hertz", "hertz_normal_force", "unilateral_hertz", "static_hertz"]


# ---------------------------------------------------------------------------
# Normal contact (Hertz), exact solution with complete elliptic integrals
# ---------------------------------------------------------------------------

def _ratio_function(k):
    """B/A of the Hertz ellipse with axis ratio k = minor/major (A along major)."""
    m = 1.0 - k * k
    kk, ee = ellipk(m), ellipe(m)
    return (ee / (k * k) - kk) / (kk - ee)


def _shape(r):
    """Axis ratio k in (0, 1] for half-curvature ratio r = B/A >= 1 (vectorised bisection)."""
    r = np.asarray(r, dtype=float)
    lo = np.full(r.shape, np.log(1e-7))
    hi = np.zeros(r.shape)
    circ = r <= 1.0 + 1e-12
    for _ in range(64):  # bisection in log k; f decreases with k
        mid = 0.5 * (lo + hi)
        kmid = np.exp(mid)
        with np.errstate(invalid="ignore", divide="ignore"):
            f = _ratio_function(np.minimum(kmid, 1.0 - 1e-15))
        big = f > r
        lo = np.where(big, mid, lo)
        hi = np.where(big, hi, mid)
    k = np.exp(0.5 * (lo + hi))
    return np.where(circ, 1.0, k)


def _k_minus_e_over_m(m):
    """(K(m) - E(m)) / m, with its series near the circle m -> 0."""
    m = np.asarray(m, dtype=float)
    small = m < 1e-6
    ms = np.where(small, 1.0, m)
    direct = (ellipk(ms) - ellipe(ms)) / ms
    series = np.pi / 4.0 * (1.0 + 3.0 * m / 8.0 + 15.0 * m * m / 64.0)
    return np.where(small, series, direct)


@dataclass(frozen=True)
class HertzContact:
    """Result of :func:`hertz` (SI units, arrays broadcast like the inputs).

    Attributes
    ----------
    a, b : semi-axes in the rolling and the lateral direction (m).
    approach : normal approach (mutual compression) :math:`\\delta` (m).
    p0 : peak pressure :math:`3Q/(2\\pi ab)` (Pa).
    stiffness : normal contact stiffness :math:`k_C = dQ/d\\delta = 3Q/(2\\delta)` (N/m).
    m, n : Hertz coefficients of the paper's Sec. 3,
        :math:`a = m\\,[3(1-\\nu^2)Q/(E\\Sigma\\rho)]^{1/3}`, ``b`` likewise with ``n``,
        :math:`\\Sigma\\rho` the sum of the four principal curvatures.
    a_over_b : ratio a/b (independent of the load).
    """

    a: np.ndarray
    b: np.ndarray
    approach: np.ndarray
    p0: np.ndarray
    stiffness: np.ndarray
    m: np.ndarray
    n: np.ndarray
    a_over_b: np.ndarray


def hertz_unit(wheel_radius, rail_radius, E, nu, wheel_transverse_radius):
    """Shape constants at unit load: a1, b1 (m N^-1/3), delta1 (m N^-2/3), e_star, rho_sum."""
    ax = 0.5 / wheel_radius                         # half-curvature, rolling direction
    by = 0.5 * (1.0 / rail_radius + 1.0 / wheel_transverse_radius)  # lateral
    e_star = E / (2.0 * (1.0 - nu * nu))            # identical materials
    small, large = np.minimum(ax, by), np.maximum(ax, by)
    k = _shape(large / small)
    m = 1.0 - k * k
    major = (3.0 * _k_minus_e_over_m(m) / (2.0 * np.pi * e_star * small)) ** (1.0 / 3.0)
    minor = k * major
    p01 = 3.0 / (2.0 * np.pi * major * minor)
    delta1 = p01 * minor * ellipk(m) / e_star
    x_is_major = ax <= by                          # smaller curvature -> longer axis
    a1 = np.where(x_is_major, major, minor)
    b1 = np.where(x_is_major, minor, major)
    return a1, b1, delta1, e_star, 2.0 * (ax + by)


def check_geometry(wheel_radius, rail_radius, E, nu, wheel_transverse_radius):
    r0 = check_number("wheel_radius", wheel_radius, low=0.0, low_open=True)
    rr = check_number("rail_radius", rail_radius, low=0.0, low_open=True)
    e = check_number("E", E, low=0.0, low_open=True)
    n = check_poisson("nu", nu)
    rw = check_number("wheel_transverse_radius", wheel_transverse_radius, allow_inf=True)
    rw_a = as_float_array(rw)
    if np.any(rw_a == 0.0):
        raise ParameterError("wheel_transverse_radius", 0.0,
                             "must be nonzero (inf for a conical tread, < 0 if concave)")
    with np.errstate(divide="ignore"):
        lat = 1.0 / as_float_array(rr) + 1.0 / rw_a
    if np.any(lat <= 0.0):
        raise ParameterError("wheel_transverse_radius", rw,
                             "concave wheel radius must exceed the rail radius in magnitude")
    return r0, rr, e, n, rw


def hertz(load, wheel_radius, rail_radius, E, nu, wheel_transverse_radius=np.inf):
    """Hertzian contact ellipse of a wheel on a rail head (exact elliptic-integral solution).

    Parameters
    ----------
    load : float or array_like
        Normal force :math:`Q \\ge 0` (N).
    wheel_radius : float or array_like
        Rolling radius :math:`r_0 > 0` (m); curvature in the rolling direction.
    rail_radius : float or array_like
        Transverse radius of the rail head :math:`r_r > 0` (m).
    E : float or array_like
        Young's modulus of wheel and rail (Pa), same material for both.
    nu : float or array_like
        Poisson's ratio, ``0 <= nu < 0.5``.
    wheel_transverse_radius : float or array_like, optional
        Transverse radius of the wheel profile (m); ``inf`` for the conical
        tread of the paper (default), negative for a concave (worn) profile.

    Returns
    -------
    HertzContact
        ``a`` (rolling direction), ``b``, ``approach``, ``p0``, ``stiffness``,
        ``m``, ``n``, ``a_over_b``.

    Notes
    -----
    Half-curvatures :math:`A = 1/(2r_0)`, :math:`B = (1/r_r + 1/R_w)/2`,
    :math:`E^* = E/(2(1-\\nu^2))`.  With :math:`k` the minor/major axis ratio
    and :math:`e^2 = 1 - k^2`, :math:`k` solves
    :math:`B/A = (E(e)/k^2 - K(e))/(K(e) - E(e))` (for :math:`A \\le B`), the
    major semi-axis is :math:`[3Q(K-E)/(2\\pi E^* A e^2)]^{1/3}` and the approach
    :math:`\\delta = p_0 b K(e)/E^*` (K. L. Johnson, *Contact Mechanics*,
    1985, Sec. 4.2, Hertz theory of elliptical contact).  The stiffness
    :math:`k_C = dQ/d\\delta = 3Q/(2\\delta)` is the
    :math:`k_{Cp}(Q)` of the paper (Sec. 2, eqs. (2.3), (3.2)).
    """
    q = check_number("load", load, low=0.0)
    r0, rr, e, n, rw = check_geometry(wheel_radius, rail_radius, E, nu, wheel_transverse_radius)
    q, r0, rr, e, n, rw = np.broadcast_arrays(*(as_float_array(v) for v in (q, r0, rr, e, n, rw)))
    a1, b1, d1, _, rho = hertz_unit(r0, rr, e, n, rw)
    q13 = np.cbrt(q)
    a, b = a1 * q13, b1 * q13
    approach = d1 * q13 * q13
    with np.errstate(invalid="ignore", divide="ignore"):
        p0 = np.where(q > 0, 3.0 * q / (2.0 * np.pi * a * b), 0.0)
    stiffness = 1.5 * q13 / d1
    scale = (3.0 * (1.0 - n * n) / (e * rho)) ** (1.0 / 3.0)
    vals = (a, b, approach, p0, stiffness, a1 / scale, b1 / scale, a1 / b1)
    if q.ndim == 0:
        vals = tuple(float(v) for v in vals)
    return HertzContact(*vals)


def hertz_normal_force(approach, wheel_radius, rail_radius, E, nu,
                       wheel_transverse_radius=np.inf):
    """Unilateral Hertz law: normal force and stiffness from the approach.

    Parameters
    ----------
    approach : float or array_like
        Mutual compression :math:`\\delta` (m); ``<= 0`` means separation.
    wheel_radius, rail_radius, E, nu, wheel_transverse_radius
        As in :func:`hertz`.

    Returns
    -------
    Q, k_C : numpy.ndarray or float
        :math:`Q = (\\delta/\\delta_1)^{3/2}` and :math:`k_C = dQ/d\\delta`;
        both are exactly 0 when the wheel separates from the rail
        (:math:`\\delta \\le 0`), the unilateral constraint of the paper, Sec. 2.
    """
    d = check_number("approach", approach)
    r0, rr, e, n, rw = check_geometry(wheel_radius, rail_radius, E, nu, wheel_transverse_radius)
    scalar = all(np.ndim(v) == 0 for v in (d, r0, rr, e, n, rw))
    d, r0, rr, e, n, rw = np.broadcast_arrays(*(as_float_array(v) for v in (d, r0, rr, e, n, rw)))
    _, _, d1, _, _ = hertz_unit(r0, rr, e, n, rw)
    q, k = unilateral_hertz(d, d1)
    return scalar_or_array(q, scalar), scalar_or_array(k, scalar)


def unilateral_hertz(approach, approach_coefficient, stiffness=True):
    """The unilateral Hertz law, the one implementation every part uses.

    Parameters
    ----------
    approach : float or numpy.ndarray
        Mutual compression :math:`\\delta` (m); ``<= 0`` is separation.
    approach_coefficient : float or numpy.ndarray
        :math:`\\delta_1` (m N^(-2/3)) of :func:`hertz`: :math:`\\delta = \\delta_1 Q^{2/3}`.
    stiffness : bool
        Also return :math:`k_C = dQ/d\\delta`.

    Returns
    -------
    Q : numpy.ndarray or float
        :math:`Q = (\\delta^+/\\delta_1)^{3/2}` (N), 0 on separation.
    k_C : numpy.ndarray or float
        Only with ``stiffness``: :math:`\\tfrac32 \\sqrt{\\delta^+}/\\delta_1^{3/2}` (N/m).
    """
    dp = np.maximum(approach, 0.0)
    q = (dp / approach_coefficient) ** 1.5
    if not stiffness:
        return q
    return q, 1.5 * np.sqrt(dp) / approach_coefficient ** 1.5


def static_hertz(bogie, track, load=None):
    """Hertz contact of a wheel of ``bogie`` on the rail of ``track`` at the static wheel load.

    Parameters
    ----------
    bogie : Bogie
        Supplies the rolling radius, the tread's transverse radius and the
        static wheel load.
    track : Track
        Supplies the rail head radius and the rail material (E, nu).
    load : float, optional
        Normal load (N) instead of ``bogie.static_wheel_load``.

    Returns
    -------
    HertzContact
        Its ``stiffness`` is the mean Hertz stiffness :math:`\\hat k_C` of (3.5).
    """
    q = bogie.static_wheel_load if load is None else load
    return hertz(q, bogie.wheel.radius, track.rail.head_radius, track.rail.E, track.rail.nu,
                 bogie.wheel.transverse_radius)
