"""The flange fillet of (2.3): the slope of the contact-point trajectory, the contact
angle, the lateral elastic stiffness :math:`k_A` outside the conical range, the elastic
flange force (the integral of :math:`k_A` over the lateral displacement), and Klingel's
kinematic wavelength of a coned wheelset."""

from __future__ import annotations

import math

import numpy as np

from ._creep import as_float_array, scalar_or_array
from .._validation import ParameterError, check_number

__all__ = ["flange_slope", "lateral_contact_stiffness", "contact_angle", "fillet_integral",
           "flange_force", "klingel_wavelength", "fillet_nodes"]

# Gauss-Legendre rule for the integral of (2.3) over the fillet
_GL_X, _GL_W = np.polynomial.legendre.leggauss(24)


# ---------------------------------------------------------------------------
# Flange-fillet transition, eq. (2.3)
# ---------------------------------------------------------------------------

def flange_slope(dy, dy0, cone_angle, a_p, b_p):
    """Slope :math:`\\alpha_p(\\Delta y)` of the contact-point trajectory, paper eq. (2.3).

    Parameters
    ----------
    dy : float or array_like
        Lateral wheel-rail displacement :math:`\\Delta y_p` from the nominal position (m).
    dy0 : float or array_like
        :math:`\\Delta y_{0p} = y_{0p} - y_{fp}`, start of the flange fillet (m).
    cone_angle : float or array_like
        Nominal cone angle :math:`\\delta` (rad), ``0 <= delta < pi/2``.
    a_p, b_p : float or array_like
        Profile shape parameters of (2.3) (m), ``> 0``.

    Returns
    -------
    alpha : numpy.ndarray or float
        :math:`\\delta\\,a_p b_p/((\\Delta y - \\Delta y_0 + a_p)(\\Delta y - \\Delta y_0 + b_p))`.

    Raises
    ------
    ParameterError
        If ``dy - dy0 <= -min(a_p, b_p)`` (beyond the pole of the fitted trajectory).
    """
    dy = check_number("dy", dy)
    dy0 = check_number("dy0", dy0)
    d = check_number("cone_angle", cone_angle, low=0.0, high=np.pi / 2, high_open=True)
    ap = check_number("a_p", a_p, low=0.0, low_open=True)
    bp = check_number("b_p", b_p, low=0.0, low_open=True)
    u = as_float_array(dy) - as_float_array(dy0)
    if np.any(u + np.minimum(ap, bp) <= 0.0):
        raise ParameterError("dy", dy, "dy - dy0 > -min(a_p, b_p) (pole of eq. (2.3))")
    return d * ap * bp / ((u + ap) * (u + bp))


def lateral_contact_stiffness(normal_stiffness, dy, dy0, cone_angle, a_p, b_p):
    """Lateral elastic contact stiffness :math:`k_A(Q, \\Delta y)` of eq. (2.3).

    Parameters
    ----------
    normal_stiffness : float or array_like
        :math:`k_C(Q) \\ge 0` (N/m), e.g. ``hertz(...).stiffness``.
    dy, dy0, cone_angle, a_p, b_p
        As in :func:`flange_slope`.

    Returns
    -------
    k_A : numpy.ndarray or float
        :math:`k_C \\sin(\\arctan(\\alpha_p(\\Delta y) - \\tan\\delta))` for
        :math:`|\\Delta y| \\ge |\\Delta y_0|` and 0 for :math:`|\\Delta y| < |\\Delta y_0|`,
        as printed in eq. (2.3).
    """
    kc = check_number("normal_stiffness", normal_stiffness, low=0.0)
    alpha = flange_slope(dy, dy0, cone_angle, a_p, b_p)
    active = np.abs(as_float_array(dy)) >= np.abs(as_float_array(dy0))
    ka = np.where(active, kc * np.sin(np.arctan(alpha - np.tan(cone_angle))), 0.0)
    return scalar_or_array(ka, np.ndim(ka) == 0)


def contact_angle(dy, dy0, cone_angle, a_p, b_p):
    """Contact angle :math:`\\delta_{li}(\\Delta y)` used in the spin micro-slip (paper Sec. 3).

    Parameters
    ----------
    dy, dy0, cone_angle, a_p, b_p
        As in :func:`flange_slope`.

    Returns
    -------
    delta : numpy.ndarray or float
        ``cone_angle`` on the conical tread (:math:`|\\Delta y| < |\\Delta y_0|`),
        :math:`\\arctan\\alpha_p(\\Delta y)` in the flange fillet (continuous at
        :math:`\\Delta y_0` to :math:`O(\\delta^3)`).  Not printed in the paper:
        an interpretation (docs/contact.md).
    """
    alpha = flange_slope(dy, dy0, cone_angle, a_p, b_p)
    active = np.abs(as_float_array(dy)) >= np.abs(as_float_array(dy0))
    out = np.where(active, np.arctan(alpha), cone_angle)
    return scalar_or_array(out, np.ndim(out) == 0)


def fillet_integral(u, cone_angle, a_p, b_p):
    """The fillet integral ``int_u^0 sin(arctan(alpha_p(v) - tan delta)) dv`` of (2.3), vectorised.

    The flange force is ``k_C(Q)`` times it (:func:`flange_force`).  Beyond the pole
    of the fitted trajectory (``u <= -min(a_p, b_p)``) the flange is vertical: the
    integrand is 1 there.

    Parameters
    ----------
    u : float or numpy.ndarray
        Depth into the fillet, ``Delta y_p - Delta y_0p <= 0`` (m).
    cone_angle : float
        Nominal cone angle ``delta`` (rad).
    a_p, b_p : float
        Constants of the fitted contact-point trajectory of (2.3) (m).

    Returns
    -------
    float or numpy.ndarray
        The integral (m), 0 for ``u >= 0``.
    """
    u = np.asarray(u, dtype=float)
    pole = -min(a_p, b_p)
    lo = np.maximum(u, pole)
    tt = math.tan(cone_angle)
    # nodes on [lo, 0]
    half = -0.5 * lo
    v = half[..., None] * (_GL_X + 1.0) + lo[..., None]
    alpha = cone_angle * a_p * b_p / ((v + a_p) * (v + b_p))
    x = alpha - tt
    s = x / np.sqrt(1.0 + x * x)
    out = half * (s @ _GL_W)
    return out + np.maximum(pole - u, 0.0)


def fillet_nodes():
    """Nodes and weights on [-1, 1] of the Gauss-Legendre rule of :func:`fillet_integral`.

    Returns
    -------
    x, w : ndarray
        Copies (for compiled callers that evaluate the same rule).
    """
    return _GL_X.copy(), _GL_W.copy()


def flange_force(normal_stiffness, dy, dy0, cone_angle, a_p, b_p):
    """Elastic lateral flange-fillet force ``F_A = int k_A d(Delta y)`` of (2.3) (N).

    ``F_A(Delta y) = k_C int_{Delta y}^{Delta y_0} sin(arctan(alpha_p(v) - tan delta)) dv``
    for ``Delta y < Delta y_0 < 0`` (profile coordinate, into the fillet), 0 on the
    tread.  Its derivative is ``-k_A`` of (2.3): the force pushes the wheel back
    out of the fillet and is the gradient of the potential ``int F_A``.  The side
    away from the flange (``Delta y > |Delta y_0|``, where (2.3) as printed gives a
    negative ``k_A``) carries no elastic force (docs/model.md).

    Parameters
    ----------
    normal_stiffness : float or array_like
        ``k_C(Q)`` (N/m).
    dy : float or array_like
        Profile coordinate ``Delta y_p`` (m).
    dy0 : float
        ``Delta y_0p < 0`` (m).
    cone_angle, a_p, b_p : float
        As in :func:`bogietrack.contact.flange_slope`.

    Returns
    -------
    ndarray
        Force magnitude (N), ``>= -k_C delta^3 |u| / 3`` (the printed ``k_A`` is very
        slightly negative at the entry).
    """
    dy0 = check_number("dy0", dy0, high=0.0, high_open=True)
    kc = np.asarray(normal_stiffness, dtype=float)
    u = np.minimum(np.asarray(dy, dtype=float) - dy0, 0.0)
    return kc * fillet_integral(u, cone_angle, a_p, b_p)


def klingel_wavelength(wheel_radius, rail_spacing, cone_angle):
    """Klingel's wavelength ``2 pi sqrt(r_0 a / (2 tan delta))`` of a free conical wheelset (m).

    Parameters
    ----------
    wheel_radius, rail_spacing : float
        ``r_0`` and the contact spacing ``a`` (m).
    cone_angle : float
        ``delta`` (rad).

    Returns
    -------
    float
    """
    r0 = check_number("wheel_radius", wheel_radius, low=0.0, low_open=True)
    a = check_number("rail_spacing", rail_spacing, low=0.0, low_open=True)
    d = check_number("cone_angle", cone_angle, low=0.0, low_open=True, high=math.pi / 2,
                     high_open=True)
    return 2.0 * math.pi * math.sqrt(r0 * a / (2.0 * math.tan(d)))
