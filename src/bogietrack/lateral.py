"""Lateral subsystem of the time simulation: (3.6)_2 matrices, the flange force of (2.3).

* :func:`lateral_bogie_matrices`: mass, damping and stiffness of the bogie's
  lateral coordinates of (3.3)/(3.6)_2, ``y_5B, y_6lL, y_6lR, y_7lW`` (l = 1, 2),
  exactly the set printed in the state vector of (3.3) (no frame yaw: it belongs to
  the bending problem, :mod:`bogietrack.bogie_modes`).
* :func:`flange_force`: the elastic lateral force of the flange fillet, the
  integral over the lateral displacement of the stiffness ``k_A`` of (2.3).
* :func:`klingel_wavelength`: Klingel's kinematic wavelength of a free wheelset.

Profile coordinate: on each wheel the fillet of (2.3) is entered for
``Delta y_p <= Delta y_0p < 0`` (docs/contact.md), where ``Delta y_p`` is the
contact-point shift across the wheel profile towards its outer edge.  With the
paper's global ``Delta y`` of Sec. 3 (wheel minus rail, along +y, to the right)
``Delta y_p = -zeta Delta y`` (``zeta = -1`` left wheel, ``+1`` right wheel), and
``Delta y_0p = -(y_0 - y_f)`` of the wheel profile preset.
"""

from __future__ import annotations

import math

import numpy as np

from .errors import ParameterError, check_number

__all__ = ["LATERAL_BOGIE_NAMES", "lateral_bogie_matrices", "flange_force", "klingel_wavelength"]

LATERAL_BOGIE_NAMES = ("y_5B", "y_61L", "y_61R", "y_71W", "y_62L", "y_62R", "y_72W")

# Gauss-Legendre rule for the integral of (2.3) over the fillet
_GL_X, _GL_W = np.polynomial.legendre.leggauss(24)


def _spring(K, k, pairs):
    e = np.zeros(K.shape[0])
    for i, c in pairs:
        e[i] += c
    K += k * np.outer(e, e)


def lateral_bogie_matrices(model, bogie, *, include_boxes=True):
    """``M_W, D_W, K_W`` of the bogie's lateral coordinates, (3.3) and (3.6)_2.

    Coordinates :data:`LATERAL_BOGIE_NAMES`: frame ``y_5B``; per wheelset l the
    wheels ``y_6lL, y_6lR`` on their axial membrane stiffness
    (``Ring.axial_stiffness``) and the axle with the brake disks (axially rigid
    membranes, Sec. 2) and the axle boxes, ``y_7lW``.  Primary lateral spring and
    damper ``ky, dy`` per axle box between axle and frame; secondary ``ky, dy`` per
    side between frame and the car body of infinite inertia (Sec. 2).

    Parameters
    ----------
    model : bogietrack.wheelset.WheelsetModel
    bogie : bogietrack.params.Bogie
    include_boxes : bool
        Add the axle-box masses to ``y_7lW``.

    Returns
    -------
    M, D, K : ndarray (7, 7)
        Symmetric; ``M`` positive definite, ``K`` positive definite (the
        secondary springs hold the frame).

    Raises
    ------
    ParameterError
        If a wheel is axially rigid (the paper's wheels are on membranes) or
        the wheelset has not exactly two wheels.
    """
    pri, sec = bogie.primary, bogie.secondary
    wheels = [r for r in model.wheelset.rings if r.kind == "wheel"]
    disks = [r for r in model.wheelset.rings if r.kind == "disk"]
    if len(wheels) != 2:
        raise ParameterError("wheelset.rings", len(wheels), "exactly two wheels")
    for w in wheels:
        check_number("wheel.axial_stiffness", w.axial_stiffness, low=0.0, low_open=True)
    m7 = model.axle_mass + sum(d.mass for d in disks) + (2 * model.wheelset.axle_box.mass
                                                         if include_boxes else 0.0)
    n = len(LATERAL_BOGIE_NAMES)
    M, D, K = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
    M[0, 0] = bogie.frame.mass
    for l in (0, 1):
        iL, iR, iW = 1 + 3 * l, 2 + 3 * l, 3 + 3 * l
        M[iW, iW] = m7
        for i, wh in ((iL, wheels[0]), (iR, wheels[1])):
            M[i, i] = wh.mass
            _spring(K, wh.axial_stiffness, [(i, 1.0), (iW, -1.0)])
        for _ in ("box0", "box1"):
            _spring(K, pri.ky, [(iW, 1.0), (0, -1.0)])
            _spring(D, pri.dy, [(iW, 1.0), (0, -1.0)])
    for _ in ("left", "right"):
        _spring(K, sec.ky, [(0, 1.0)])
        _spring(D, sec.dy, [(0, 1.0)])
    return M, D, K


def _fillet_integral(u, cone_angle, a_p, b_p):
    """``int_u^0 sin(arctan(alpha_p(v) - tan delta)) dv`` for ``u <= 0`` (m), vectorised.

    Beyond the pole of the fitted trajectory (``u <= -min(a_p, b_p)``) the flange
    is vertical: the integrand is 1 there.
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
        Force magnitude (N), >= -k_C delta^3 |u| / 3 (the printed ``k_A`` is very
        slightly negative at the entry).
    """
    dy0 = check_number("dy0", dy0, high=0.0, high_open=True)
    kc = np.asarray(normal_stiffness, dtype=float)
    u = np.minimum(np.asarray(dy, dtype=float) - dy0, 0.0)
    return kc * _fillet_integral(u, cone_angle, a_p, b_p)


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
