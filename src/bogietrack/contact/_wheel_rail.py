"""Wheel-rail contact as the time simulation sees it: the paper's contact functions and the contact object.

Implements the contact interface of the paper (Szolc, Sec. 2 and Sec. 3):

* the unilateral Hertzian normal contact with stiffness :math:`k_C(Q)`
  (paper, Sec. 2: ":math:`k_{Cp}` ... nonlinear function of the temporary
  normal positive contact force ... equal to zero for negative force");
* the lateral stiffness of the flange-fillet transition, eq. (2.3);
* the paper's contact functions :math:`F_{10}, F_{11}, F_{22}, F_{23}` of
  Sec. 3 with :math:`K_1, K_2, K_3` computed from the exact Hertz solution;
* :class:`WheelRailContact`, geometry and material fixed, for time integration.

The tangential contact (Kalker's linear creep forces, FASTSIM, the fast
saturation laws and the coefficient :math:`\\sigma` of Sec. 3) and Kalker's
coefficients live in sibling modules; ``bogietrack.contact`` is the one public
entry point (``contact.fastsim``, ``contact.fast_creep_forces``,
``contact.kalker_coefficients``, ...).

Conventions (Kalker): contact-fixed axes, ``x`` in the rolling direction,
``y`` lateral; creepages :math:`\\xi, \\eta` (dimensionless) and spin
:math:`\\varphi` (1/m); the forces returned are those acting on the wheel and
oppose the creepage, e.g. :math:`F_x = -G ab C_{11} \\xi` in the linear range.
All quantities are SI.  See ``docs/contact.md``.
"""

from __future__ import annotations

import math

import numpy as np

from ._creep import CLOSED_LAWS, FAST_LAWS, METHODS_TEXT, as_float_array, strip_matrix, strip_contact, strip_rows, strip_sums, fastsim, saturation_coefficient
from .._validation import ParameterError, check_number
from ._kalker import kalker_coefficients
from ._normal import check_geometry, hertz, hertz_unit, unilateral_hertz
from ._flange import contact_angle, lateral_contact_stiffness

__all__ = ["paper_constants", "paper_contact_functions", "WheelRailContact"]


# ---------------------------------------------------------------------------
# The paper's contact functions, Sec. 3
# ---------------------------------------------------------------------------

def paper_constants(wheel_radius, rail_radius, E, nu):
    """Constants :math:`K_1, K_2, K_3` and Hertz coefficients ``m, n`` of the paper, Sec. 3.

    :math:`K_1 = mn[3(1-\\nu^2)/(E(A+B))]^{2/3}`, :math:`K_2 = (mn)^{3/2}[\\,]`,
    :math:`K_3 = (mn)^2[\\,]^{4/3}`, :math:`A = 1/r_r`, :math:`B = 1/r_0`, with
    ``m, n`` from the exact Hertz solution instead of Kalker's tabulation, so
    that :math:`K_1Q^{2/3} = ab`, :math:`K_2Q = (ab)^{3/2}`,
    :math:`K_3Q^{4/3} = (ab)^2`.

    Parameters
    ----------
    wheel_radius, rail_radius, E, nu
        :math:`r_0, r_r, E, \\bar\\nu` as in :func:`hertz` (conical tread).

    Returns
    -------
    dict
        ``K1`` (m^2 N^-2/3), ``K2`` (m^3 N^-1), ``K3`` (m^4 N^-4/3), ``m``, ``n``,
        ``a_over_b``.
    """
    h = hertz(1.0, wheel_radius, rail_radius, E, nu)
    curv = 1.0 / as_float_array(rail_radius) + 1.0 / as_float_array(wheel_radius)     # A + B of the paper
    base = 3.0 * (1.0 - as_float_array(nu) ** 2) / (as_float_array(E) * curv)
    mn = h.m * h.n
    return {"K1": mn * base ** (2.0 / 3.0), "K2": mn ** 1.5 * base,
            "K3": mn ** 2 * base ** (4.0 / 3.0), "m": h.m, "n": h.n, "a_over_b": h.a_over_b}


def paper_contact_functions(load, long_velocity, dy, dy_rate, *, v0, zeta, wheel_radius,
                            rail_radius, E, nu, mu, rail_spacing, curve_radius=np.inf,
                            cone_angle, dy0, a_p, b_p, G=None, method="strip",
                            f22_imag="corrected"):
    """The paper's contact functions F10, F11, F22, F23 (Sec. 3, boundary conditions (3.2)).

    Parameters
    ----------
    load : float or array_like
        Dynamic normal force :math:`Q_{li}(t)` (N); ``<= 0`` (separation) gives 0.
    long_velocity : float or array_like
        :math:`\\partial w/\\partial t + r_0\\,\\partial\\theta/\\partial t` at the wheel (m/s).
    dy, dy_rate : float or array_like
        :math:`\\Delta y_{li}` (m) and :math:`d\\Delta y_{li}/dt` (m/s).
    v0 : float
        Train speed (m/s), ``> 0``.
    zeta : {-1, 1}
        :math:`\\zeta_i`: -1 for the left wheel (i = 2), +1 for the right one.
    wheel_radius, rail_radius, E, nu
        :math:`r_0, r_r, E, \\bar\\nu` (conical tread, ``A = 1/r_r, B = 1/r_0``).
    mu : float
        Coefficient of friction.
    rail_spacing : float
        Nominal rail spacing ``a`` of the paper (m).
    curve_radius : float, optional
        :math:`R_0` (m): > 0 left turn, < 0 right turn, ``inf`` straight track.
    cone_angle, dy0, a_p, b_p
        :math:`\\delta`, :math:`\\Delta y_0`, :math:`a_p, b_p` of eq. (2.3).
    G : float, optional
        Shear modulus; default :math:`E/(2(1+\\nu))`.
    method : {"strip", "polach", "she", "fastsim"}
        Law giving :math:`\\sigma(\\nu_x, \\nu_y, \\nu_{0z}, Q)` (default ``"strip"``,
        see :func:`fast_creep_forces`).
    f22_imag : {"corrected", "printed"}
        Imaginary part of :math:`F_{22}`: as printed,
        :math:`\\sigma GC_{22}K_1 Q/v_0\\,d\\Delta y/dt` (dimensionally inconsistent),
        or corrected to the spin moment of the lateral creepage
        :math:`\\sigma GC_{23}K_2 Q/v_0\\,d\\Delta y/dt` (default); see docs.

    Returns
    -------
    dict
        ``F10`` (N), ``F11`` (N s/m), ``F22`` (complex, N m), ``F23`` (complex,
        N m), ``sigma``, ``slip`` (relative to full slip = 1), the micro-slips
        ``nu_x, nu_y, nu_0z`` and ``k_A``.

    Notes
    -----
    Formulas, the paper's sign conventions and their relation to Kalker's
    linear theory are written out in ``docs/contact.md``.
    """
    q = check_number("load", load)
    vx = check_number("long_velocity", long_velocity)
    dyr = check_number("dy_rate", dy_rate)
    v0 = check_number("v0", v0, low=0.0, low_open=True)
    if np.any(~np.isin(as_float_array(zeta), (-1.0, 1.0))):
        raise ParameterError("zeta", zeta, "-1 (left wheel) or +1 (right wheel)")
    r0, rr, e, n_, _ = check_geometry(wheel_radius, rail_radius, E, nu, np.inf)
    mu = check_number("mu", mu, low=0.0)
    sp = check_number("rail_spacing", rail_spacing, low=0.0, low_open=True)
    rc = check_number("curve_radius", curve_radius, allow_inf=True)
    if np.any(as_float_array(rc) == 0.0):
        raise ParameterError("curve_radius", rc, "nonzero (inf for straight track)")
    if f22_imag not in ("corrected", "printed"):
        raise ParameterError("f22_imag", f22_imag, "'corrected' or 'printed'")
    g = (as_float_array(e) / (2.0 * (1.0 + as_float_array(n_))) if G is None
         else check_number("G", G, low=0.0, low_open=True))
    zeta = as_float_array(zeta)
    delta_p = contact_angle(dy, dy0, cone_angle, a_p, b_p)
    nu_x = as_float_array(vx) / v0 + zeta * sp / (2.0 * as_float_array(rc))
    nu_y = as_float_array(dyr) / v0
    nu_0z = -as_float_array(delta_p) * zeta / r0
    qp = np.maximum(as_float_array(q), 0.0)
    h = hertz(qp, r0, rr, e, n_)
    kc = paper_constants(r0, rr, e, n_)
    c11, c22, c23, c33 = kalker_coefficients(h.a_over_b, n_)
    on = qp > 0.0
    qs = np.where(on, qp, 1.0)
    a_s, b_s = np.where(on, h.a, 1.0), np.where(on, h.b, 1.0)
    sig, slip = saturation_coefficient(a_s, b_s, qs, nu_x, nu_y, nu_0z, mu, g, n_, method=method)
    sig = np.where(on, sig, 0.0)
    slip = np.where(on, slip, 0.0)
    q23 = qp ** (2.0 / 3.0)
    f11 = sig * g * c11 * kc["K1"] * q23 / v0
    f10 = zeta * sig * g * c11 * sp / (2.0 * as_float_array(rc)) * kc["K1"] * q23
    ka = lateral_contact_stiffness(h.stiffness, dy, dy0, cone_angle, a_p, b_p)
    if f22_imag == "printed":
        imag = g * c22 * kc["K1"] * qp
    else:
        imag = g * c23 * kc["K2"] * qp
    f22 = sig * (g * c22 * kc["K1"] * r0 * q23 + 1j * imag) * as_float_array(dyr) / v0 \
        + r0 * as_float_array(ka) * (as_float_array(dy) - as_float_array(dy0))
    f23 = -zeta * sig * as_float_array(delta_p) * (g * c23 * kc["K2"] * qp
                                         - 1j * g * c33 * kc["K3"] * qp ** (4.0 / 3.0) / r0)
    return {"F10": f10, "F11": f11, "F22": f22, "F23": f23, "sigma": sig, "slip": slip,
            "nu_x": nu_x, "nu_y": nu_y, "nu_0z": nu_0z, "k_A": ka}


# ---------------------------------------------------------------------------
# Pre-computed contact for time integration
# ---------------------------------------------------------------------------

class WheelRailContact:
    """Wheel-rail contact with geometry and material fixed, for fast repeated evaluation.

    The ellipse shape (a/b), Kalker's coefficients, the Hertz constants and the
    strip matrix of the ``"strip"`` law are computed once; :meth:`creep_forces`
    then costs a fixed number of array operations (vectorised over wheels), and
    :meth:`normal` is the unilateral Hertz law.

    Parameters
    ----------
    wheel_radius, rail_radius, E, nu, wheel_transverse_radius
        As in :func:`hertz`.
    mu : float
        Coefficient of friction.
    G : float, optional
        Shear modulus; default :math:`E/(2(1+\\nu))`.
    method : {"strip", "polach", "she", "fastsim"}
        Creep law; the closed-form laws (default ``"strip"``) are meant for
        time integration, see :func:`fast_creep_forces`.
    n_grid : int or (int, int)
        FASTSIM grid.
    """

    def __init__(self, wheel_radius, rail_radius, E, nu, mu, G=None,
                 wheel_transverse_radius=np.inf, method="strip", n_grid=(40, 40)):
        r0, rr, e, n, rw = check_geometry(wheel_radius, rail_radius, E, nu, wheel_transverse_radius)
        for name, v in (("wheel_radius", r0), ("rail_radius", rr), ("E", e), ("nu", n),
                        ("wheel_transverse_radius", rw)):
            if np.ndim(v) != 0:
                raise ParameterError(name, v, "a scalar (one geometry per object)")
        self.mu = check_number("mu", mu, low=0.0)
        self.G = e / (2.0 * (1.0 + n)) if G is None else check_number("G", G, low=0.0, low_open=True)
        if method not in CLOSED_LAWS + ("fastsim",):
            raise ParameterError("method", method, METHODS_TEXT)
        self.method, self.n_grid, self.nu = method, n_grid, n
        a1, b1, d1, _, _ = hertz_unit(as_float_array(r0), as_float_array(rr), as_float_array(e), as_float_array(n), as_float_array(rw))
        self.a_coefficient, self.b_coefficient, self.approach_coefficient = float(a1), float(b1), float(d1)
        self.a_over_b = self.a_coefficient / self.b_coefficient
        self.C11, self.C22, self.C23, self.C33 = kalker_coefficients(self.a_over_b, n)
        c1 = self.a_coefficient * self.b_coefficient                  # ab = c1 Q^(2/3)
        self.kx = self.G * c1 * self.C11         # Fx = -kx Q^(2/3) xi
        self.ky = self.G * c1 * self.C22
        self.ks = self.G * c1 ** 1.5 * self.C23  # times Q
        self.km = self.G * c1 ** 2 * self.C33    # times Q^(4/3)
        # strip law: the linear forces over mu Q are -(k/mu) (xi, eta)/Q^(1/3) and -(ks/mu) phi
        mu_ = max(self.mu, 1e-300)
        lx, ly, ls = -self.kx / mu_, -self.ky / mu_, -self.ks / mu_
        self._strip_m = strip_matrix(1.0 / self.a_over_b) * np.array([lx, ly, ls])
        self._strip_r = strip_rows(self._strip_m)
        self._strip_f = (lx, ly, ls, self.mu, self.ks, self.km)
        self.kernel = False                      # looked up on first use (bogietrack.contact)
        self._k = tuple(np.array(v) for v in (lx, ly, ls, self.mu, self.ks, self.km, 1.0,
                                               1e-100, 1e-300))

    @property
    def strip_arguments(self):
        """``(rows, lx, ly, ls, mu, ks, km)``: the constants of the strip law after the
        creepages, for :func:`bogietrack.contact.strip_contact_kernel`."""
        return (self._strip_r,) + self._strip_f

    def normal(self, approach):
        """Unilateral Hertz law: ``(Q, k_C)``, both 0 for ``approach <= 0`` (separation)."""
        if not np.isfinite(np.sum(approach)):
            check_number("approach", approach)
        return unilateral_hertz(approach, self.approach_coefficient)

    def normal_force(self, approach):
        """Unilateral Hertz law, the force only: ``Q`` (N), 0 for ``approach <= 0``."""
        return unilateral_hertz(approach, self.approach_coefficient, stiffness=False)

    def semi_axes(self, load):
        """Semi-axes ``(a, b)`` (m) for load ``Q`` (N); 0 for ``Q <= 0``."""
        q13 = np.cbrt(np.maximum(check_number("load", load), 0.0))
        return self.a_coefficient * q13, self.b_coefficient * q13

    def creep_forces(self, load, xi, eta, phi):
        """Saturated creep forces ``(Fx, Fy, Mz, sigma)`` (vectorised); zero forces if ``Q <= 0``.

        A single finiteness test guards the hot path; a NaN/inf input raises
        :class:`bogietrack.ParameterError` naming the argument.  With the ``"strip"`` law, up
        to 8 contacts given as 1-D arrays of equal length (the bogie's wheels) are
        evaluated in float arithmetic, where numpy's per-call overhead would
        dominate, or by the compiled kernel of :mod:`bogietrack.contact` when the
        optional extra ``bogietrack[fast]`` (numba) is installed; same formulas
        and numbers as the vectorised form.
        """
        if (self.method == "strip" and self.mu > 0.0 and type(load) is type(xi) is type(eta)
                is type(phi) is np.ndarray and load.ndim == 1
                and load.shape == xi.shape == eta.shape == phi.shape and load.size <= 8):
            if self.kernel is False:
                from ._compiled import strip_kernel

                self.kernel = strip_kernel()
            if self.kernel is not None and load.dtype == xi.dtype == eta.dtype == phi.dtype \
                    == np.float64:
                o = self.kernel(load, xi, eta, phi, self._strip_r, self._strip_f,
                                 np.empty((4, load.size)))
                if math.isfinite(o.sum()):
                    return o[0], o[1], o[2], o[3]
            else:
                out = self.strip_few(load, xi, eta, phi)
                if out is not None:
                    return out
        q = np.maximum(load, 0.0)
        if self.method == "fastsim":
            return self._fastsim(q, xi, eta, phi)
        if self.mu == 0.0:                       # no friction: no tangential force
            fx, fy, mz = self._linear(q, xi, eta, phi)
            for name, v in (("load", load), ("xi", xi), ("eta", eta), ("phi", phi)):
                check_number(name, v)
            return 0.0 * fx, 0.0 * fy, 0.0 * mz, 0.0 * fx
        if self.method == "strip":
            return self.strip_vectorised(q, xi, eta, phi, load)
        fx, fy, mz = self._linear(q, xi, eta, phi)
        beta = np.sqrt(fx * fx + fy * fy) / np.maximum(self.mu * q, 1e-300)
        sig = FAST_LAWS[self.method](beta)
        if not np.isfinite(np.sum(sig)):
            for name, v in (("load", load), ("xi", xi), ("eta", eta), ("phi", phi)):
                check_number(name, v)
        return fx * sig, fy * sig, mz * sig, sig

    def strip_vectorised(self, q, xi, eta, phi, load, cbrt=np.cbrt, hypot=np.hypot, maximum=np.maximum,
               minimum=np.minimum):
        lx, ly, ls, mu, ks, km, one, tiny, tiny2 = self._k
        q13 = cbrt(q)
        iq = one / maximum(q13, tiny)                # F_lin/(mu Q) = -(k/mu) creepage / Q^(1/3)
        x1 = xi * iq
        e1 = eta * iq
        if np.shape(x1) == np.shape(e1) == np.shape(phi):
            z = self._strip_m.dot([x1, e1, phi])
        else:
            x1, e1, p1 = np.broadcast_arrays(x1, e1, phi)
            z = self._strip_m.dot([x1, e1, p1])
        px, py = strip_sums(z)
        muq = mu * q
        sig = (hypot(px, py) + tiny2) / (hypot(lx * x1, ly * e1 + ls * phi) + tiny2)
        if not math.isfinite((sig + muq).sum()):
            for name, v in (("load", load), ("xi", xi), ("eta", eta), ("phi", phi)):
                check_number(name, v)
        mz = q * (ks * eta - (km * q13) * phi)
        return muq * px, muq * py, mz * minimum(sig, one), sig

    def strip_few(self, load, xi, eta, phi):
        """The strip law for a few contacts (1-D arrays, <= 8) in float arithmetic."""
        args = (self._strip_r,) + self._strip_f
        out = []
        try:
            for q, x, e, p in zip(load.tolist(), xi.tolist(), eta.tolist(), phi.tolist()):
                if q != q:                       # NaN load: the vectorised path names it
                    return None
                out.append(strip_contact(q, x, e, p, *args))
        except (ValueError, OverflowError):      # inf input: same as above
            return None
        o = np.array(out).T
        if not math.isfinite(o.sum()):
            return None
        return o[0], o[1], o[2], o[3]

    def _fastsim(self, q, xi, eta, phi):
        on = q > 0
        a, b = self.semi_axes(np.where(on, q, 1.0))
        fx, fy, mz = fastsim(a, b, q, xi, eta, phi, self.mu, self.G, self.nu, n_grid=self.n_grid)
        lx, ly, _ = self._linear(q, xi, eta, phi)
        lin = np.hypot(lx, ly)
        sig = np.where(lin > 0, np.hypot(fx, fy) / np.maximum(lin, 1e-300), 1.0)
        return fx, fy, mz, sig

    def _linear(self, q, xi, eta, phi):
        q13 = np.cbrt(q)
        q23 = q13 * q13
        fx = -self.kx * q23 * xi
        fy = -self.ky * q23 * eta - self.ks * q * phi
        mz = self.ks * q * eta - self.km * q23 * q23 * phi
        return fx, fy, mz
