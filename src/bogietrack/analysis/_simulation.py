"""Nonlinear, parametric forced vibration of the modal equations (3.13).

The state is the modal vector ``r`` of :class:`bogietrack.analysis.ModalModel`
(bending of the bogie on the mean vertical track, torsion of both wheelsets),
measured from the static equilibrium on the mean track.  The terms that the
linear modal model leaves out are added as generalized forces (3.12) and as
time-varying mass, damping and stiffness ((3.13): ``M_r, C_r, K_r, M_u``):

* **Hertz contact, unilateral** (3.2)_5: ``Q = Q_0 ((delta_0 + Delta + h)/delta_0)^{3/2}``
  for a positive approach, 0 otherwise; ``Delta = u_wheel - z_3`` (both downwards)
  and ``h(t)`` an optional roughness (positive: more compression).  The modes
  contain ``k_C Delta`` already, so the force added is ``-(Q - Q_0 - k_C Delta)``
  on the relative displacement.
* **Longitudinal creep** (3.2)_5, _8: ``xi = (w' + r_0 theta')/v_0`` at each
  wheel, force from the closed-form saturation law at the current ``Q``
  (:class:`bogietrack.contact.WheelRailContact`); the linear creep damping of the
  modal model is removed first.
* **Parametric track** (2.2), (3.3): the vertical track matrices are exactly affine
  in the passing weights ``lambda_1(t), lambda_2(t)``, so
  ``M_T(t) - M_mean = (lambda_1 - 1/2) dM_1 + (lambda_2 - 1/2) dM_2`` (and D, K);
  projected once.  The static wheel loads on the varying track give the
  excitation ``-dK(t) z_static``.
* **Static unbalance** (3.2)_5, _8 of every ring (``eps``, ``Delta`` of the preset,
  wheelset 2 shifted by ``unbalance_phase_offset``): forces
  ``m eps (Omega + theta')^2 (sin, cos) Theta`` on ``u, w`` with
  ``Theta = Omega t + theta + Delta``, and the symmetric mass coupling
  ``M_u(Omega t)`` between ``u, w`` and ``theta`` from the kinetic energy of the
  eccentric mass.

* **Dynamic unbalance** (3.2)_7: the rotating moments of the products of inertia
  ``I_xy, I_yz`` of the rings (zero in the presets, as in Sec. 4).
* **Lateral subsystem** (``lateral=True``, default): the lateral modes of (3.6)
  (track (3.6)_1 and bogie (3.6)_2, :meth:`bogietrack.analysis.ModalModel.with_lateral`),
  parametric like the vertical track; the creepages of Sec. 3 at each wheel,
  ``nu_y = Delta y'/v_0``, ``nu_0z = -delta(Delta y) zeta / r_0`` with
  ``Delta y = y_6 - r_0 phi - y_3 - s_0 y_4``; the lateral creep force on
  ``Delta y`` and the spin moment on the ring rotation psi (F22, F23 with the
  nonlinear sigma of the creep law); the flange-fillet force, the integral of
  ``k_A`` of (2.3) (:func:`bogietrack.contact.flange_force`); optionally the
  kinematic coupling (wheelset yaw, rolling-radius difference).
* **Curves**: the longitudinal creepage ``zeta a / (2 R_0)`` of a rigid wheelset
  (3.2)_5, the quasi-static load transfer of the unbalanced lateral acceleration
  and the lateral load ``F(v_0, R_0) - G_c`` of (3.3) on half the car body and the
  frame, from the solved quasi-static curving state (:meth:`Simulation.static_state`).

Integration: :func:`scipy.integrate.solve_ivp`.
"""

from __future__ import annotations

import math
import time

import numpy as np
import scipy.integrate
from scipy.linalg.lapack import dposv as _dposv

from ..contact import WheelRailContact, fillet_nodes, strip_kernel
from .._faults import contact_fault
from .._progress import Reporter
from ..defaults import WHEELS as WHEEL_NAMES
from .._threads import limited
from .._validation import (ParameterError, check_bool, check_consistency, check_curve, check_number,
                           check_run, checked_function, checked_loads)
from ._modal_equations import RAIL_UNDER, WHEELS, ModalModel
from ..track import DOF_NAMES

__all__ = ["Simulation"]

_HERTZ = ("nonlinear", "linear")
_CREEP = ("nonlinear", "linear", "none")


class Simulation:
    """Right-hand side and integration of the nonlinear modal equations (3.13).

    Parameters
    ----------
    modal : bogietrack.analysis.ModalModel
        Modal basis and linear matrices (speed, spin and track from it).
    hertz : {"nonlinear", "linear"}
        Unilateral Hertz law, or the linear spring ``k_C`` of the modes.
    creep : {"nonlinear", "linear", "none"}
        Longitudinal creep: saturation law, Kalker's linear law, or none.
    parametric : bool
        Sleeper-passing variation (2.2) of the track.
    unbalance : bool
        Static unbalances of the rings.
    roughness : callable, optional
        ``h(t) -> array (4,)`` (m) per wheel (order of :data:`bogietrack.defaults.WHEELS`),
        e.g. a polygonal wheel or corrugation.
    force : callable, optional
        ``f(t) -> dict {ref: N}`` external loads on physical DOFs.
    creep_law : {"strip", "polach", "she"}
        Closed-form saturation law of :class:`bogietrack.contact.WheelRailContact`
        (default the strip solution of the simplified theory).
    curve_radius : float
        Track curve radius R_0 (m), positive for left turns, negative for right
        turns, ``inf`` for straight track (default).
    cant : float
        Superelevation of the outer rail (m), >= 0.
    lateral : bool
        The lateral subsystem (default True): the lateral modes of (3.6) in the
        basis, the lateral and spin creepages of Sec. 3, the spin moment, the
        flange fillet (2.3) and the lateral curving loads (3.3).  False gives the
        vertical-longitudinal-torsional model (longitudinal creepage only).
    kinematic_coupling : bool
        Add to the paper's creepages the wheelset yaw in ``nu_y`` (on curves
        including the angle of attack ``zeta_l b / R_0`` of the wheelsets held by
        the bogie) and the rolling-radius difference ``-zeta delta Delta y / r_0``
        in ``nu_x`` (neither is in the creepages as printed); default False
        (docs/model.md).

    Examples
    --------
    >>> import bogietrack as bt
    >>> sim = bt.System(bt.presets.bogie("25ANa"), bt.presets.track("hard")).simulation(basis_f_max=400.0)
    >>> res = sim.run(0.02)
    >>> res.success
    True
    """

    def __init__(self, modal, *, hertz="nonlinear", creep="nonlinear", parametric=True,
                 unbalance=True, roughness=None, force=None, creep_law="strip",
                 curve_radius=math.inf, cant=0.0, lateral=True, kinematic_coupling=False):
        if not isinstance(modal, ModalModel):
            raise ParameterError("modal", type(modal).__name__, "a bogietrack.analysis.ModalModel")
        for name, val, allowed in (("hertz", hertz, _HERTZ), ("creep", creep, _CREEP),
                                   ("creep_law", creep_law, ("strip", "polach", "she"))):
            if val not in allowed:
                raise ParameterError(name, val, f"one of {', '.join(allowed)}")
        for name, fn in (("roughness", roughness), ("force", force)):
            if fn is not None and not callable(fn):
                raise ParameterError(name, type(fn).__name__, "a callable of time t (s)")
        self.lateral = check_bool("lateral", lateral)
        self.kinematic_coupling = bool(kinematic_coupling)
        if self.kinematic_coupling and not self.lateral:
            raise ParameterError("kinematic_coupling", True, "only with lateral=True")
        if self.lateral:
            modal = modal.with_lateral()
        self.modal = mm = modal
        self.hertz, self.creep, self.parametric, self.unbalance = hertz, creep, \
            check_bool("parametric", parametric), check_bool("unbalance", unbalance)
        self.roughness = None if roughness is None else checked_function("roughness", roughness, 4)
        self.force = None if force is None else checked_loads("force", force)
        self._nonfinite_t = None
        bogie, track = mm.bogie, mm.track
        self.v0, self.Omega, self.N = mm.v0, mm.Omega, mm.N
        self.r0 = r0 = bogie.wheel.radius
        rail = track.rail
        self.contact = WheelRailContact(r0, rail.head_radius, rail.E, rail.nu,
                                        track.friction_coefficient, G=rail.G,
                                        wheel_transverse_radius=bogie.wheel.transverse_radius,
                                        method=creep_law)
        self.Q0 = Q0 = float(bogie.static_wheel_load)
        self.delta0 = self.contact.approach_coefficient * Q0 ** (2.0 / 3.0)
        self.k_c = float(self.contact.normal(self.delta0)[1])
        # contact rows (4, N)
        row = mm.shape
        self.Eu = np.array([row(f"{w.split('/')[0]}/u@{w.split('/')[1]}") for w in WHEELS])
        self.Ez = np.array([row(RAIL_UNDER[w]) for w in WHEELS])
        self.Ew = np.array([row(f"{w.split('/')[0]}/w@{w.split('/')[1]}") for w in WHEELS])
        self.Et = np.array([row(f"{w.split('/')[0]}/theta@{w.split('/')[1]}") for w in WHEELS])
        self.Erel = self.Eu - self.Ez
        self.Ec = self.Ew + r0 * self.Et
        F11 = mm.creep_coefficient
        self.C_lin = mm.C + mm.G
        self.C_nc = self.C_lin - F11 * self.Ec.T @ self.Ec     # without the linear creep
        self.Kd = np.diag(mm.K).copy()
        self._setup_lateral()
        self._setup_curve(curve_radius, cant)
        self._setup_track()
        self._setup_unbalance()
        self._setup_outputs()
        self._stack()
        self._kernel = None
        self._static = None
        self.car_body_lateral_position = 0.0
        if self.lateral and self.lateral_force != 0.0:
            self._static = (self._solve_static(), (60, 1e-12))

    def _stack(self):
        """Stacked sensing and load rows, so that one RHS evaluation does few products.

        Sensing ``_Sr r``: ``Erel`` (4), [``Edy`` (4), ``Eyaw`` (4)], ``U_t`` (rings);
        ``_Sv r'``: ``Ec`` (4), [``Edy`` (4)], ``U_t``.  Loads ``coef @ _G``: Hertz
        excess on ``Erel``, ``F_x`` on ``Ec``, [``F_y`` + flange on ``Edy``, ``M_z`` on
        ``Epsi``], unbalance forces on ``U_u, U_w``.
        """
        N = self.N
        ut = self.U_t if self._unb else np.zeros((0, N))
        lat_r = [self.Edy, self.Eyaw] if self.lateral else []
        lat_v = [self.Edy] if self.lateral else []
        self._Sr = np.vstack([self.Erel] + lat_r + [ut])
        self._Sv = np.vstack([self.Ec] + lat_v + [ut])
        self._ir = 12 if self.lateral else 4          # first ring row in _Sr
        self._iv = 8 if self.lateral else 4           # first ring row in _Sv
        uu = self.U_u if self._unb else np.zeros((0, N))
        uw = self.U_w if self._unb else np.zeros((0, N))
        lat_g = [self.Edy, self.Epsi] if self.lateral else []
        self._G = np.vstack([self.Erel, self.Ec] + lat_g + [uu, uw])
        self._iu = 16 if self.lateral else 8          # first unbalance row in _G
        self._ng = self._G.shape[0]
        if self._unb:
            # P = sum_k m_k eps_k (c_k U_u,k - s_k U_w,k)^T U_t,k as a contraction over k
            self._UuUt = np.einsum("ki,kj->kij", self.U_u, self.U_t).reshape(len(self._unb), -1)
            self._UwUt = np.einsum("ki,kj->kij", self.U_w, self.U_t).reshape(len(self._unb), -1)
        self._eye = np.eye(N)
        self._z4 = np.zeros(4)
        self._lin_curve = -self.modal.creep_coefficient * self.v0 * self.xi_curve
        tm = self._tm
        ls = tm.track.sleeper_spacing
        from ..track import sleeper_phase_shift

        dt1, dt2 = sleeper_phase_shift(tm.half_wheelbase, ls, tm.v0)
        self._px = 2 * math.pi * tm.v0 / ls
        self._ph1, self._ph2 = self._px * dt1, self._px * dt2

    # ------------------------------------------------------------------ set-up
    def _setup_lateral(self):
        """Rows of the lateral contact kinematics of Sec. 3 and the contact constants.

        ``Delta y = y_6 - r_0 phi - y_3 - s_0 y_4`` per wheel (``Edy``), the ring
        rotation in the horizontal plane ``psi`` on which the spin moment acts
        (``Epsi``, the imaginary part of (3.2)_7), the wheelset yaw
        ``(w_right - w_left)/a`` (``Eyaw``, used with ``kinematic_coupling``), and
        the linear creep constants at the static load.
        """
        mm, N = self.modal, self.N
        wp = mm.bogie.wheel
        self.zeta = np.array([-1.0, 1.0, -1.0, 1.0])
        self.cone = float(wp.cone_angle)
        self.a_p, self.b_p = float(wp.a_p), float(wp.b_p)
        check_consistency(mm.bogie, "bogie")              # y_f < y_0: the contact on the cone
        self.dy0_p = -(wp.y_0 - wp.y_f)                 # Delta y_0p < 0, profile coordinate
        c = self.contact
        Q0 = self.Q0
        self.lin_creep = (c.kx * Q0 ** (2 / 3), c.ky * Q0 ** (2 / 3), c.ks * Q0,
                          c.km * Q0 ** (4 / 3))        # F_x, F_y / creepage; F_y, M_z / spin
        self.s0 = mm.track.s0
        self.rail_spacing = a = mm.track.rail_spacing
        if not self.lateral:
            z = np.zeros((4, N))
            self.Ey6 = self.Ephi = self.Epsi = self.Ey3 = self.Ey4 = self.Edy = self.Eyaw = z
            self.Ey5 = np.zeros(N)
            return
        row = mm.shape
        self.Ey6 = np.array([row(f"bogie/y_6{w[2]}{'LR'[int(w[-1])]}") for w in WHEELS])
        self.Ephi = np.array([row(f"{w.split('/')[0]}/phi@{w.split('/')[1]}") for w in WHEELS])
        self.Epsi = np.array([row(f"{w.split('/')[0]}/psi@{w.split('/')[1]}") for w in WHEELS])
        side = {"ws1/wheel0": "L_1", "ws1/wheel1": "R_1", "ws2/wheel0": "L_2", "ws2/wheel1": "R_2"}
        self.Ey3 = np.array([row(f"track/y3{side[w]}") for w in WHEELS])
        self.Ey4 = np.array([row(f"track/y4{side[w]}") for w in WHEELS])
        self.Edy = self.Ey6 - self.r0 * self.Ephi - self.Ey3 - self.s0 * self.Ey4
        yaw = [(self.Ew[1] - self.Ew[0]) / a, (self.Ew[3] - self.Ew[2]) / a]
        self.Eyaw = np.array([yaw[0], yaw[0], yaw[1], yaw[1]])
        self.Ey5 = row("bogie/y_5B")

    def _spin(self, u):
        """Spin creepage ``-delta(Delta y) zeta / r_0`` of Sec. 3 from the fillet coordinate ``u``.

        ``u = Delta y_p - Delta y_0p``: the cone angle on the tread (``u >= 0``),
        ``arctan alpha_p`` of (2.3) in the fillet, pi/2 beyond the pole.
        """
        if np.all(u >= 0.0):
            return -self.cone * self.zeta / self.r0
        ap, bp = self.a_p, self.b_p
        uu = np.maximum(u, -min(ap, bp) * (1.0 - 1e-12))
        al = self.cone * ap * bp / ((uu + ap) * (uu + bp))
        d = np.where(u >= 0.0, self.cone, np.arctan(al))
        return -d * self.zeta / self.r0

    def _flange(self, Q, u):
        """Flange force on each wheel along +y (N) and the contact flags, (2.3)."""
        on = u < 0.0
        if not on.any():
            return self._z4, on
        from ..contact import fillet_integral

        if self.hertz == "nonlinear":
            kc = self.k_c * np.cbrt(np.maximum(Q, 0.0) / self.Q0)
        else:
            kc = np.full(4, self.k_c)
        F = kc * fillet_integral(np.minimum(u, 0.0), self.cone, self.a_p, self.b_p)
        return -self.zeta * F, on

    def _setup_curve(self, curve_radius, cant):
        """Curving terms: the creepage ``zeta a / (2 R_0)`` of (3.2)_5 and the load transfer."""
        mm = self.modal
        R0, self.cant = check_curve(curve_radius, cant, self.v0, mm.track.rail_spacing, mm.bogie.cg_height)
        self.curve_radius = R0
        a = mm.track.rail_spacing
        zeta = np.array([-1.0, 1.0, -1.0, 1.0])          # wheel0 = left (i = 2), wheel1 = right
        straight = math.isinf(R0)
        self.xi_curve = np.zeros(4) if straight else zeta * a / (2.0 * R0)
        # kinematic coupling: the wheelsets' angle of attack zeta_l b / R0 to the rail tangent
        b = mm.bogie.frame.half_wheelbase
        self.eta_curve = np.zeros(4) if straight or not self.kinematic_coupling else \
            -np.array([b, b, -b, -b]) / R0
        g = 9.81
        a_nc = 0.0 if straight else self.v0 ** 2 / R0 - math.copysign(g * self.cant / a, R0)
        self.lateral_acceleration = a_nc                  # unbalanced, in the track plane
        dQ = (2.0 * self.Q0 / g) * a_nc * mm.bogie.cg_height / a
        self.Q_static = self.Q0 + zeta * dQ
        # the load transfer reaches each wheelset through its axle boxes as a vertical couple
        ws = mm.bm.wheelset
        span = ws.nodes[ws.node_index("box1")] - ws.nodes[ws.node_index("box0")]
        fb = dQ * a / span
        f = np.zeros(self.N)
        for name in ("ws1", "ws2"):
            f += fb * (mm.shape(f"{name}/u@box1") - mm.shape(f"{name}/u@box0"))
        # lateral curving load (3.3): F(v0, R0) - G_c on half the car body and the frame
        b = mm.bogie
        self.lateral_force = (b.car_body_half_mass + b.frame.mass) * a_nc if self.lateral else 0.0
        self._k_sec = 2.0 * b.secondary.ky
        self._f_vert = f
        self.f_const = f + b.frame.mass * a_nc * self.Ey5 if self.lateral else f

    def _creep_force(self, Q, xi, eta=None, phi=None):
        """Longitudinal creep force (4,) of the selected law."""
        return self._tangential(Q, xi, self._z4 if eta is None else eta,
                                self._z4 if phi is None else phi)[0]

    def _tangential(self, Q, xi, eta, phi):
        """``F_x, F_y, M_z`` (on the wheel, Kalker's signs) of the selected creep law.

        ``"nonlinear"``: the saturation law of :class:`WheelRailContact` at the
        current ``Q`` (the paper's F10, F11, F22, F23 with their nonlinear
        ``sigma``); ``"linear"``: Kalker's linear law with the coefficients at the
        static load ``Q_0`` (constant, as the linear creep damping of the modes).
        """
        if self.creep == "nonlinear":
            return self.contact.creep_forces(Q, xi, eta, phi)[:3]
        if self.creep == "linear":
            kx, ky, ks, km = self.lin_creep
            return -kx * xi, -ky * eta - ks * phi, ks * eta - km * phi
        return self._z4, self._z4, self._z4

    def _kinematics(self, s_r, s_v=None):
        """Creepages and flange from the sensed displacements (and velocities).

        Parameters
        ----------
        s_r : ndarray
            ``_Sr r`` (at least ``Erel``, ``Edy``, ``Eyaw`` rows).
        s_v : ndarray, optional
            ``_Sv r'``; None for the static state (no velocities).

        Returns
        -------
        xi, eta, phi, u : ndarray (4,)
            Creepages of Sec. 3 and the fillet coordinate ``u = Delta y_p - Delta y_0p``.
        """
        xi = self.xi_curve.copy() if s_v is None else s_v[..., :4] / self.v0 + self.xi_curve
        if not self.lateral:
            return xi, self._z4, self._z4, np.ones(4)
        dyg = s_r[..., 4:8]
        eta = np.zeros(4) if s_v is None else s_v[..., 4:8] / self.v0
        if self.kinematic_coupling:
            eta = eta + s_r[..., 8:12] + self.eta_curve
            xi = xi - self.zeta * self.cone * dyg / self.r0
        u = -self.zeta * dyg - self.dy0_p
        return xi, eta, self._spin(u), u

    def _set_car(self, y_car):
        """Lateral position of the car body (infinite inertia) that the secondary springs hold."""
        self.car_body_lateral_position = float(y_car)
        b = self.modal.bogie
        if self.lateral:
            self.f_const = self._f_vert + (b.frame.mass * self.lateral_acceleration
                                           + self._k_sec * self.car_body_lateral_position) * self.Ey5

    def static_state(self, iterations=60, tol=1e-12):
        """Steady state on the mean track (straight: the static spin forces; curve: steady curving).

        On a curve the constant creepages ``zeta a/(2 R_0)``, the load transfer and
        (with the lateral subsystem) the lateral curving load of (3.3) give static
        creep forces, axle twist, Hertz deflections, lateral offsets and possibly
        flange contact; each wheelset turns at a constant extra rate (rigid
        torsion velocity) that makes its two longitudinal creep forces cancel.  On
        straight track the constant spin of the cones (Sec. 3) gives static
        lateral forces, opposite on the two wheels.  The car body (infinite
        inertia, Sec. 2) sits where its secondary springs carry its share of the
        curving load, ``k_sec (y_car - y_5B) = m_car/2 a_nc``.

        Solved on the contact quantities (approach, ``Delta y``, yaw per wheel):
        the elastic modal coordinates are ``K^-1`` of the generalized forces, the
        contact quantities their projections; the fixed point is found by a
        damped Newton iteration (finite-difference Jacobian of the 12 contact
        quantities), the car position by an outer iteration.

        Parameters
        ----------
        iterations : int
            Maximum outer iterations (car-body position).
        tol : float
            Convergence bound (m) on the car-body position.

        Returns
        -------
        ndarray (2N,)
            ``[r, r']`` to start :meth:`run` from.
        """
        if self._static is not None and self._static[1] == (iterations, tol):
            return self._static[0].copy()
        out = self._solve_static(iterations, tol)
        self._static = (out, (iterations, tol))
        return out.copy()

    def _static_forces(self, sc):
        """Elastic coordinates and rigid rotation rates for the contact quantities ``sc`` (12,)."""
        import scipy.optimize

        N = self.N
        rigid = self._rigid
        dl = sc[:4]
        Q = self._hertz_law(dl)                     # the mean track, no roughness
        sr = np.concatenate([dl, sc[4:12]])
        xi0, eta, phi, u = self._kinematics(sr)
        xi = xi0.copy()
        rd = np.zeros(N)
        for w in (0, 2):                            # the wheelset's common creepage shift
            sl = slice(w, w + 2)

            def net(sft, w=w, sl=sl):
                return float(np.sum(self._tangential(Q[sl], xi0[sl] + sft, eta[sl], phi[sl])[0]))

            lim = 10.0 * max(np.max(np.abs(xi0[sl])), 1e-9)
            if abs(net(0.0)) < 1e-9 * self.Q0:
                sft = 0.0
            else:
                while net(-lim) * net(lim) > 0 and lim < 1.0:
                    lim *= 4.0
                sft = scipy.optimize.brentq(net, -lim, lim, xtol=1e-16)
            xi[sl] = xi0[sl] + sft
            k = rigid[w // 2]
            rd[k] = sft * self.v0 / (self.r0 * self.Et[w, k])
        Fx, Fy, Mz = self._tangential(Q, xi, eta, phi)
        Ffl, _ = self._flange(Q, u) if self.lateral else (self._z4, None)
        gen = self.f_const + Fx @ self.Ec - (Q - self.Q0 - self.k_c * dl) @ self.Erel \
            - self.C_nc @ rd
        if self.lateral:
            gen = gen + (Fy + Ffl) @ self.Edy + Mz @ self.Epsi
        r = np.where(self._el, gen / np.where(self._el, self.Kd, 1.0), 0.0)
        return r, rd

    def _solve_static(self, iterations=60, tol=1e-12):
        N, mm = self.N, self.modal
        self._rigid = [mm.n_bending, mm.n_bending + mm.n_torsion_per_wheelset]
        self._el = np.ones(N, dtype=bool)
        self._el[self._rigid] = False
        if not np.any(self._f_vert) and self.lateral_force == 0.0 and (
                self.creep == "none" or not self.lateral):
            return np.zeros(2 * N)
        S = np.vstack([self.Erel, self.Edy, self.Eyaw])

        def resid(sc):
            return sc - S @ self._static_forces(sc)[0]

        sc = np.zeros(12)
        a_hc = mm.bogie.car_body_half_mass * self.lateral_acceleration
        y_car = 0.0
        self._set_car(0.0)
        for _ in range(max(1, iterations) if self.lateral_force != 0.0 else 1):
            sc = _newton(resid, sc)
            if self.lateral_force == 0.0:
                break
            r, _ = self._static_forces(sc)
            new = float(self.Ey5 @ r) + a_hc / self._k_sec
            done = abs(new - y_car) <= tol
            y_car = new
            self._set_car(y_car)
            if done:
                break
        r, rd = self._static_forces(sc)
        return np.concatenate([r, rd])

    def _setup_track(self):
        tm = self.modal.track_model
        iv = tm.vertical_indices()
        # the lateral track DOFs of (3.6)_1 vary with the sleeper passing like the vertical ones
        ia = np.concatenate([iv, tm.lateral_indices()]) if self.lateral else iv
        B = np.array([self.modal.shape(f"track/{DOF_NAMES[i]}") for i in ia])   # (12 or 26, N)
        A0, A1, A2 = tm.assemble(0.0, 0.0), tm.assemble(1.0, 0.0), tm.assemble(0.0, 1.0)
        ix = np.ix_(ia, ia)
        d1 = [(A1[k] - A0[k])[ix] for k in range(3)]
        d2 = [(A2[k] - A0[k])[ix] for k in range(3)]
        self._tm = tm
        self._track_rows, self._track_d = B, (d1, d2)
        self.dM = [B.T @ d[0] @ B for d in (d1, d2)]
        self.dD = [B.T @ d[1] @ B for d in (d1, d2)]
        self.dK = [B.T @ d[2] @ B for d in (d1, d2)]
        # static wheel loads on the mean track: z_static = K_mean^-1 f0
        _, _, Km = tm.mean_matrices()
        names = [DOF_NAMES[i] for i in iv]
        f0 = np.zeros(len(iv))
        for w in WHEELS:
            f0[names.index(RAIL_UNDER[w].split("/")[1])] += self.Q0
        zs = np.linalg.solve(Km[np.ix_(iv, iv)], f0)
        self.z_static = zs
        za = np.concatenate([zs, np.zeros(len(ia) - len(iv))])
        self.fK = [-(B.T @ (d[2] @ za)) for d in (d1, d2)]

    def _setup_unbalance(self):
        bogie, mm = self.modal.bogie, self.modal
        ws = mm.bm.wheelset
        rings = []
        for l, name in enumerate(("ws1", "ws2")):
            for k, r in enumerate(bogie.wheelset.rings):
                if r.eccentricity == 0.0:
                    continue
                lab = f"n{ws.ring_nodes[k]}"
                rings.append((r.mass * r.eccentricity,
                              r.unbalance_phase + (bogie.unbalance_phase_offset if l else 0.0),
                              mm.shape(f"{name}/u@{lab}"), mm.shape(f"{name}/w@{lab}"),
                              mm.shape(f"{name}/theta@{lab}")))
        self._unb = rings
        # dynamic unbalances (3.2)_7: products of inertia I_xy, I_yz, I_xz of the rings
        dyn, xz = [], []
        for l, name in enumerate(("ws1", "ws2")):
            for k, r in enumerate(bogie.wheelset.rings):
                if r.I_xy == 0.0 and r.I_yz == 0.0 and r.I_xz == 0.0:
                    continue
                lab = f"n{ws.ring_nodes[k]}"
                dyn.append((r.I_xy, r.I_yz,
                            r.unbalance_phase + (bogie.unbalance_phase_offset if l else 0.0),
                            mm.shape(f"{name}/theta@{lab}"), mm.shape(f"{name}/phi@{lab}"),
                            mm.shape(f"{name}/psi@{lab}")))
                xz.append(r.I_xz)
        self.dynamic_unbalances = dyn
        self.D_xz = np.array(xz)
        if dyn:
            self.D_xy = np.array([d[0] for d in dyn])
            self.D_yz = np.array([d[1] for d in dyn])
            self.D_ph = np.array([d[2] for d in dyn])
            self.D_t = np.array([d[3] for d in dyn])
            self.D_phi = np.array([d[4] for d in dyn])
            self.D_psi = np.array([d[5] for d in dyn])
        if rings:
            self.U_me = np.array([r[0] for r in rings])
            self.U_ph = np.array([r[1] for r in rings])
            self.U_u = np.array([r[2] for r in rings])
            self.U_w = np.array([r[3] for r in rings])
            self.U_t = np.array([r[4] for r in rings])

    def _setup_outputs(self):
        """Rows for the axle torques between each wheel and the adjacent brake disk."""
        mm = self.modal
        ws = mm.bm.wheelset
        rings = mm.bogie.wheelset.rings
        pos = [r.position for r in rings]
        wheels = [k for k, r in enumerate(rings) if r.kind == "wheel"]
        sections = []
        for k in wheels:
            nb = k + 1 if k + 1 < len(rings) and rings[k + 1].kind == "disk" else k - 1
            sections.append(0.5 * (pos[k] + pos[nb]))
        self.torque_sections = sections
        rows = []
        for name in ("ws1", "ws2"):
            for y in sections:
                e = np.zeros(self.N)
                o = mm.n_bending + (0 if name == "ws1" else mm.n_torsion_per_wheelset)
                for j, m in enumerate(mm.torsion_modes):
                    T = ws.torsion_shape(m.vector, m.omega, np.array([y]), 1)
                    gj = ws.members[int(ws.locate(y)[1][0])].GJ
                    e[o + j] = gj * float(np.real(T[1][0]))
                rows.append(e)
        self.Etorque = np.array(rows)

    # ------------------------------------------------------------------ physics
    def contact_state(self, t, r, rd):
        """Normal forces, creepages, creep forces, flange and slips of the four wheels.

        Parameters
        ----------
        t : float
            Time (s).
        r, rd : ndarray (N,) or (N, n)
            Modal displacements and velocities; with ``n`` columns (``t`` then an
            array of ``n`` times) every quantity is evaluated at once and has the
            shape (4, n).

        Returns
        -------
        dict
            Arrays of 4 (wheel order of :data:`bogietrack.defaults.WHEELS`): ``Q,
            delta, xi, eta, phi`` (creepages of Sec. 3), ``Fx, Fy`` (creep forces on
            the wheel, N), ``Mz`` (spin moment, N m), ``F_flange`` (flange force on
            the wheel along +y, N), ``flange`` (bool, contact in the fillet),
            ``dy`` (``Delta y`` of Sec. 3), ``y_wheel``, ``y_rail`` (lateral
            displacements of the wheel ring and of the rail head, m), ``slip``
            (resultant, ``|F_lin| / (3 mu Q)``) and its parts ``slip_x, slip_y,
            slip_spin``.
        """
        batch = np.ndim(r) == 2
        if batch:                            # rows: times, columns: wheels
            sr, sv = (self._Sr @ r).T, (self._Sv @ rd).T
            dlt = sr[:, :4]
            if self.roughness is not None:
                dlt = dlt + np.array([np.asarray(self.roughness(tk), dtype=float)
                                      for tk in np.ravel(t)])
            Q = self._hertz_law(dlt)
        else:
            sr = self._Sr @ r
            sv = self._Sv @ rd
            dlt = sr[:4]
            Q = self._normal_force(t, dlt)
        xi, eta, phi, u = self._kinematics(sr, sv)
        if batch:                            # the creep law on a flat list of contacts
            shp = Q.shape
            flat = [np.ascontiguousarray(np.broadcast_to(a, shp), dtype=float).ravel()
                    for a in (Q, xi, eta, phi)]
            c = self.contact
            kern = strip_kernel() if (self.creep == "nonlinear" and c.method == "strip"
                                      and c.mu > 0.0) else None
            o = None
            if kern is not None:             # the compiled strip law, as for the four wheels
                arg = c.strip_arguments
                o = kern(*flat, arg[0], arg[1:], np.empty((4, Q.size)))
                o = o[:3] if math.isfinite(o.sum()) else None
            Fx, Fy, Mz = (np.reshape(a, shp) if np.size(a) == Q.size else a
                          for a in (self._tangential(*flat) if o is None else o))
            phi = np.broadcast_to(phi, shp)
        else:
            Fx, Fy, Mz = self._tangential(Q, xi, eta, phi)
        if self.creep == "linear":
            Fx = -self.lin_creep[0] * xi
        Ffl, on = self._flange(Q, u) if self.lateral else (self._z4, np.zeros(4, dtype=bool))
        qq = np.maximum(Q, 0.0)
        c = self.contact
        q23 = np.cbrt(qq) ** 2
        lx = c.kx * q23 * xi
        ly = c.ky * q23 * eta
        ls = c.ks * qq * phi
        den = np.where(qq > 0, 3.0 * c.mu * np.maximum(qq, 1e-300), np.inf)
        slip = np.hypot(lx, ly + ls) / den
        out = {"Q": Q, "delta": sr[..., :4], "xi": xi, "eta": eta, "phi": phi, "Fx": np.asarray(Fx),
               "Fy": np.asarray(Fy) + 0.0 * Q, "Mz": np.asarray(Mz) + 0.0 * Q, "F_flange": Ffl,
               "flange": on, "dy": sr[..., 4:8] if self.lateral else np.zeros(4),
               "slip": slip, "slip_x": np.abs(lx) / den, "slip_y": np.abs(ly) / den,
               "slip_spin": np.abs(ls) / den}
        if batch:
            out = {k: np.broadcast_to(v, Q.shape).T.copy() for k, v in out.items()}
        out["y_wheel"] = self.Ey6 @ r
        out["y_rail"] = (self.Ey3 + self.s0 * self.Ey4) @ r
        return out

    def _normal_force(self, t, dlt):
        """Wheel-rail normal forces for the relative displacements ``dlt`` (4,) at time t."""
        if self.roughness is not None:
            dlt = dlt + np.asarray(self.roughness(t), dtype=float)
        return self._hertz_law(dlt)

    def _hertz_law(self, dlt):
        if self.hertz == "nonlinear":
            return self.contact.normal_force(self.delta0 + dlt)
        return self.Q0 + self.k_c * dlt

    def rhs(self, t, y):
        """``dy/dt`` of the first-order form ``y = [r, r']`` of (3.13).

        Parameters
        ----------
        t : float
        y : ndarray (2N,)

        Returns
        -------
        ndarray (2N,)
        """
        N = self.N
        if not math.isfinite(y.sum()):
            return self._nonfinite(t, y)
        r, rd = y[:N], y[N:]
        sr = self._Sr @ r                    # Erel r (4), [Edy r, Eyaw r (8)], theta at the rings
        sv = self._Sv @ rd                   # Ec r' (4), [Edy r' (4)], theta' at the rings
        Q = self._normal_force(t, sr[:4])
        coef = np.zeros(self._ng)
        coef[:4] = -(Q - self.Q0 - self.k_c * sr[:4])
        if self.lateral:
            xi, eta, phi, u = self._kinematics(sr, sv)
        if self.creep == "nonlinear":
            f = self.f_const - self.Kd * r - self.C_nc @ rd
            if self.lateral:
                coef[4:8], Fy, coef[12:16] = self.contact.creep_forces(Q, xi, eta, phi)[:3]
            else:
                coef[4:8] = self.contact.creep_forces(Q, sv[:4] / self.v0 + self.xi_curve, self._z4,
                                                      self._z4)[0]
        elif self.creep == "linear":
            f = self.f_const - self.Kd * r - self.C_lin @ rd
            coef[4:8] = self._lin_curve
            if self.lateral:
                kx, ky, ks, km = self.lin_creep
                if self.kinematic_coupling:
                    coef[4:8] += kx * self.zeta * self.cone * sr[4:8] / self.r0
                Fy = -ky * eta - ks * phi
                coef[12:16] = ks * eta - km * phi
        else:
            f = self.f_const - self.Kd * r - self.C_nc @ rd
            Fy = self._z4
        if self.lateral:
            coef[8:12] = Fy + self._flange(Q, u)[0]
        M = None
        if self.parametric:
            x = self._px * t
            l1 = 0.5 + 0.5 * (math.cos(x - self._ph1) + 0.25 * (1.0 - math.cos(2.0 * (x - self._ph1))))
            l2 = 0.5 + 0.5 * (math.cos(x - self._ph2) + 0.25 * (1.0 - math.cos(2.0 * (x - self._ph2))))
            a1, a2 = l1 - 0.5, l2 - 0.5
            f -= a1 * (self.dD[0] @ rd + self.dK[0] @ r) + a2 * (self.dD[1] @ rd + self.dK[1] @ r)
            f += a1 * self.fK[0] + a2 * self.fK[1]
            M = self._eye + a1 * self.dM[0] + a2 * self.dM[1]
        if self.unbalance and self._unb:
            nu = len(self._unb)
            iu = self._iu
            ang = self.Omega * t + sr[self._ir:] + self.U_ph
            s, c = np.sin(ang), np.cos(ang)
            w2 = self.U_me * (self.Omega + sv[self._iv:]) ** 2
            coef[iu:iu + nu] = w2 * s
            coef[iu + nu:] = w2 * c
            P = ((self.U_me * c) @ self._UuUt - (self.U_me * s) @ self._UwUt).reshape(N, N)
            M = (self._eye if M is None else M) + P + P.T
        f += coef @ self._G
        if self.unbalance and self.dynamic_unbalances:
            fd, dM = self._dynamic_unbalance(t, r, rd)
            f += fd
            M = (self._eye if M is None else M) + dM
        if self.force is not None:
            for ref, a in self.force(t).items():
                f += float(a) * self.modal.shape(ref)
        if M is None:
            acc = f
        else:
            _, acc, info = _dposv(M, f)
            if info != 0:
                acc = np.linalg.solve(M, f)
        if not math.isfinite(acc.sum()):
            return self._nonfinite(t, y)
        return np.concatenate([rd, acc])

    def kernel_data(self):
        """The packed model for the compiled right-hand side, or None if not applicable.

        Returns
        -------
        tuple or None
            ``(ints, floats, buffer)`` for the ``rhs`` of :meth:`compiled_kernels`;
            None without numba or for a configuration it does not cover.

        Notes
        -----
        Applies to the nonlinear strip creep law (friction > 0), Hertz either way,
        with or without the lateral subsystem, the parametric track, the static
        unbalances and the kinematic coupling; not to user forces, dynamic
        unbalances or the linear and no-creep variants (those use :meth:`rhs`).
        """
        if self._kernel is not None:
            return self._kernel or None
        self._kernel = False
        from ._rhs_kernel import rhs_kernels

        c = self.contact
        if (self.creep != "nonlinear" or c.method != "strip" or not c.mu > 0.0
                or self.force is not None or (self.unbalance and self.dynamic_unbalances)
                or rhs_kernels() is None):
            return None
        N = self.N
        unb = bool(self.unbalance and self._unb)
        nu = len(self._unb) if unb else 0
        B, (d1, d2) = self._track_rows, self._track_d
        rows, Lw, nt1 = [], [], 0
        if self.parametric:
            for k, d in enumerate((d1, d2)):
                lam, V = np.linalg.eigh(0.5 * (d[0] + d[0].T))
                keep = np.abs(lam) > 1e-12 * np.max(np.abs(lam))
                rows.append(V[:, keep].T @ B)
                Lw.append(lam[keep])
                if k == 0:
                    nt1 = int(keep.sum())
        if unb:
            rows += [self.U_u, self.U_w, self.U_t]
        Wc = np.ascontiguousarray(np.vstack(rows) if rows else np.zeros((0, N)))
        tor = np.zeros(N, dtype=bool)
        tor[self.modal.n_bending:self.modal.n_bending + self.modal.n_torsion] = True
        bend = np.zeros(N, dtype=bool)
        bend[:self.modal.n_bending] = True
        if unb and (np.any(Wc[:Wc.shape[0] - nu][:, tor]) or np.any(self.U_t[:, ~tor])
                    or np.any(self.U_u[:, ~bend]) or np.any(self.U_w[:, ~bend])):
            return None                     # the elimination of the torsion block needs this
        Lw = np.concatenate(Lw) if Lw else np.zeros(0)
        dDK = np.array([d1[1], d2[1], d1[2], d2[2]])
        from ._rhs_kernel import pack

        rows = np.array(c.strip_arguments[0], dtype=float)
        if rows.shape != (4, 5):
            return None
        gx, gw = fillet_nodes()
        P = pack((N, int(self.lateral), int(self.hertz == "nonlinear"), int(self.kinematic_coupling),
                  int(self.parametric), int(unb), nu, self._ir, self._iv, self._iu, nt1),
                 (self.Q0, self.k_c, self.delta0, c.approach_coefficient, self.v0, self.r0, self.cone,
                  self.a_p, self.b_p, self.dy0_p, self.Omega, self._px, self._ph1, self._ph2)
                 + tuple(c.strip_arguments[1:])
                 + (self.modal.n_bending, self.modal.n_bending + self.modal.n_torsion),
                 (self._Sr, self._Sv, self.xi_curve, self.eta_curve, self.zeta, self.f_const,
                  self.Kd, self.C_nc, self._G, B, dDK, np.array(self.fK), Wc, Wc @ Wc.T, Lw,
                  self.U_me if unb else np.zeros(0), self.U_ph if unb else np.zeros(0), gx, gw,
                  rows))
        self._f_const_at = slice(P[0][11 + 4 * 5], P[0][11 + 4 * 5] + N)
        # verified once against the reference (guards against a stale compiled cache)
        rng = np.random.default_rng(11)
        y = np.concatenate([1e-6 * rng.standard_normal(N), 1e-4 * rng.standard_normal(N)])
        out = np.empty(2 * N)
        self._kernel = P
        self._kernel_refresh(P)
        ok = rhs_kernels()[0](0.0123, y, self._z4 if self.roughness is None else
                              np.asarray(self.roughness(0.0123), dtype=float), P, out)
        ref = self.rhs(0.0123, y)
        if not ok or not np.max(np.abs(out - ref)) <= 1e-10 * np.max(np.abs(ref)):
            self._kernel = False
            return None
        return P

    @staticmethod
    def compiled_kernels():
        """The compiled kernels of the extra ``bogietrack[fast]``, or None without numba.

        Returns
        -------
        tuple or None
            ``(rhs, rk_chunk, contact)``: ``rhs(t, y, h, P, out) -> finite`` with ``P``
            from :meth:`kernel_data` and ``h`` the roughness of the four wheels, the
            compiled RK45 steps and the compiled one-contact strip law.
        """
        from ._rhs_kernel import rhs_kernels

        return rhs_kernels()

    def rhs_compiled(self, t, y):
        """:meth:`rhs` by the compiled kernel of the extra ``bogietrack[fast]`` (numba).

        The same formulas as the numpy reference :meth:`rhs` (which it matches to
        rounding), with the low-rank structure of the time-varying mass used
        instead of a dense solve (docs/performance.md).

        Parameters
        ----------
        t : float
        y : ndarray (2N,)

        Returns
        -------
        ndarray (2N,)

        Raises
        ------
        ParameterError
            If numba is not installed or the configuration is not covered (user
            forces, dynamic unbalances, linear or no creep, other creep laws).
        """
        P = self.kernel_data()
        if P is None:
            raise ParameterError("kernel", "compiled", "numba installed and a configuration it "
                                 "covers (nonlinear strip creep, no user force, no dynamic unbalance)")
        from ._rhs_kernel import rhs_kernels

        rhs = rhs_kernels()[0]
        P = self._kernel_refresh(P)
        h = self._z4 if self.roughness is None else np.asarray(self.roughness(t), dtype=float)
        out = np.empty(2 * self.N)
        if not rhs(float(t), np.ascontiguousarray(y, dtype=float), h, P, out):
            return self._nonfinite(t, y)
        return out

    def _kernel_refresh(self, P):
        """``f_const`` changes with the car-body position (static state): keep P current."""
        P[2][self._f_const_at] = self.f_const
        return P

    def _dynamic_unbalance(self, t, r, rd):
        """Generalized force and mass of the dynamic unbalances, (3.2)_7-(3.2)_8.

        With ``Theta = Omega t + theta + Delta`` at each ring and
        ``I_y = I_yz exp(j(pi/2 - Theta)) + I_xy exp(-j Theta)``:

        * the rotating moment, ``d/dt[I_y (Omega + theta')]`` without its
          ``theta''`` part, ``-j (Omega + theta')^2 I_y`` on the ring rotation
          ``phi = phi_v + j psi``;
        * the ``theta''`` term of (3.2)_7, ``I_y theta''``, and its counterpart in
          (3.2)_8, ``Re[conj(I_y) phi'']`` on the torsion at the ring: the symmetric
          mass coupling ``-Re I_y``, ``-Im I_y`` between ``(phi_v, psi)`` and
          ``theta``.  (3.2)_8 as printed, ``-d/dt{Re I_y Re phi' + Im I_y Im phi'}``,
          also holds a velocity term ``Theta' (Im I_y phi_v' - Re I_y psi')``; the
          Lagrangian whose tilt equations are (3.2)_7, ``T = -Theta' Re[conj(I_y) phi']``,
          cancels it by ``dT/dtheta``, so it is left out (docs/model.md);
        * the ``I_xz`` term of (3.2)_7, ``d/dt[j I_xz conj(phi') exp(2j Theta)]`` =
          ``d/dt(M_xz q')`` with ``q = (phi_v, psi)`` and
          ``M_xz = I_xz [[sin 2Theta, -cos 2Theta], [-cos 2Theta, -sin 2Theta]]`` (a
          diametral inertia larger by ``I_xz`` in one direction and smaller in the
          other, turning with the ring): the mass ``M_xz`` and the velocity term
          ``(dM_xz/dt) q'``, ``dM_xz/dt = 2 Theta' I_xz [[cos 2Theta, sin 2Theta],
          [sin 2Theta, -cos 2Theta]]``.

        Returns
        -------
        f : ndarray (N,)
            Modal force (rotating moment and ``-(dM_xz/dt) q'``).
        dM : ndarray (N, N)
            Modal mass added (symmetric).
        """
        P, S, T = self.D_phi, self.D_psi, self.D_t       # (rings, N) shapes of phi_v, psi, theta
        ang = self.Omega * t + T @ r + self.D_ph
        rate = self.Omega + T @ rd
        sn, cs = np.sin(ang), np.cos(ang)
        re_i = self.D_yz * sn + self.D_xy * cs           # I_y = (j I_yz + I_xy) exp(-j Theta)
        im_i = self.D_yz * cs - self.D_xy * sn
        w2 = rate ** 2
        f = (w2 * im_i) @ P - (w2 * re_i) @ S            # -j Theta'^2 I_y on (phi_v, psi)
        A = (P.T * re_i) @ T + (S.T * im_i) @ T
        dM = -(A + A.T)
        if np.any(self.D_xz):
            a = self.D_xz
            s2, c2 = a * np.sin(2.0 * ang), a * np.cos(2.0 * ang)
            dM += (P.T * s2) @ P - (P.T * c2) @ S - (S.T * c2) @ P - (S.T * s2) @ S
            vp, vs = P @ rd, S @ rd
            f -= (2.0 * rate * (c2 * vp + s2 * vs)) @ P + (2.0 * rate * (s2 * vp - c2 * vs)) @ S
        return f, dM

    def _report_nonfinite(self, t):
        if self._nonfinite_t is None:
            self._nonfinite_t = float(t)

    def _nonfinite(self, t, y):
        if self._nonfinite_t is None:
            self._nonfinite_t = float(t)
        return np.full_like(y, np.nan)

    # ------------------------------------------------------------------ run
    @limited
    def run(self, t_end, *, t_start=0.0, y0=None, n_out=None, method="RK45", rtol=1e-6,
            atol=None, max_step=None, kernel="auto", progress=None):
        """Integrate (3.13) with :func:`scipy.integrate.solve_ivp`.

        Parameters
        ----------
        t_end : float
            End time (s).
        t_start : float
            Start time (s); the state ``y0`` is taken there.
        y0 : ndarray (2N,), optional
            Initial modal state; default :meth:`static_state` (rest on straight
            track, steady curving on a curve).
        n_out : int, optional
            Number of output times (default one every
            :data:`bogietrack.defaults.OUTPUT_INTERVAL`, 0.1 ms).
        method : str
            A :func:`scipy.integrate.solve_ivp` method (explicit ``"RK45"``, ``"DOP853"`` or implicit
            ``"Radau"``, ``"BDF"``, ``"LSODA"``).
        rtol, atol : float, optional
            Tolerances (``atol`` default ``1e-9 rtol`` scaled per coordinate).
        max_step : float, optional
            Largest step (s).
        kernel : {"auto", "compiled", "numpy"}
            Right-hand side: the compiled kernel of the extra ``bogietrack[fast]``
            (:meth:`rhs_compiled`; with ``method="RK45"`` the steps of scipy's RK45
            run compiled as well) where it applies, else the numpy reference
            :meth:`rhs` (``"auto"``, default); ``"numpy"`` forces the reference,
            ``"compiled"`` raises if the kernel does not apply.
        progress : callable, optional
            ``progress(event)`` with the events of :mod:`bogietrack` progress
            (``task`` ``"simulate"``, ``done``/``total`` in simulated seconds,
            ``elapsed_s``, ``eta_s``): once when the set-up starts, once when the
            integration starts, each time the simulated time passes another 5 %
            of the run, and at the end.  The check costs one comparison per
            solver step; nothing is printed.

        Returns
        -------
        bogietrack.results.SimulationResult
            Always returned; ``success`` is False (with ``message`` giving the time
            and the reason) if the integration stopped early, and the arrays hold
            what was computed up to then.
        """
        from ..results import SimulationResult

        ck = check_run(t_end, t_start, method, rtol, atol, n_out, max_step)
        t_end, t_start, method, rtol, atol = (ck[k] for k in ("t_end", "t_start", "method", "rtol", "atol"))
        rep = Reporter(progress, "simulate", total=t_end - t_start, unit="s")
        rep("setting up", 0.0, detail=f"{self.N} modal coordinates")
        N = self.N
        y0 = self.static_state() if y0 is None else np.asarray(y0, dtype=float)
        if y0.shape != (2 * N,) or not np.all(np.isfinite(y0)):
            raise ParameterError("y0", y0.shape, f"finite array of length {2 * N}")
        t_eval = np.linspace(t_start, t_end, ck["n_times"])
        if atol is None:
            # modal displacements of interest ~1e-6 m kg^1/2 and more; velocities ~ omega x that
            atol = np.concatenate([np.full(N, 1e-9), 1e-9 * np.maximum(self.modal.omega_m, 20.0)]) \
                * (rtol / 1e-6)
        finite = _FiniteEvent(_Ticker(rep, t_start, t_end) if rep.active else None)
        self._nonfinite_t = None
        if not math.isfinite(float(np.sum(self.rhs(t_start, y0)))):
            # solve_ivp would start from a NaN step size and never return
            msg = (f"integration failed at t = {self._nonfinite_t:.6g} s: the right-hand side "
                   "became non-finite (a user force or roughness, or a blow-up); no step taken")
            return SimulationResult.from_solution(self, np.zeros(0), np.zeros((2 * N, 0)), False, msg, 1)
        kw = {} if max_step is None else {"max_step": check_number("max_step", max_step, low=0.0,
                                                                   low_open=True)}
        fun, meth = self.rhs, method
        if kernel not in ("auto", "compiled", "numpy"):
            raise ParameterError("kernel", kernel, "one of auto, compiled, numpy")
        if kernel != "numpy" and (kernel == "compiled" or self.kernel_data() is not None):
            fun = self.rhs_compiled
            if method == "RK45" and self.roughness is None:
                from ._rhs_kernel import compiled_rk45

                meth = compiled_rk45(self._kernel_refresh(self.kernel_data()), np.zeros(4),
                                     self._report_nonfinite)
        if rep.active:
            how = ("numpy right-hand side, " + method if fun == self.rhs else
                   "compiled RK45 steps" if meth is not method else "compiled right-hand side, " + method)
            rep("integrating", 0.0, detail=how)
            finite.ticker.restart()
        sol = scipy.integrate.solve_ivp(fun, (t_start, t_end), y0, method=meth, t_eval=t_eval,
                                        rtol=rtol, atol=atol, events=finite, **kw)
        ok = sol.status == 0
        # a failure at the first step leaves sol.t, sol.y as empty lists
        sol.t = np.asarray(sol.t, dtype=float)
        sol.y = np.asarray(sol.y, dtype=float).reshape(2 * N, sol.t.size)
        if sol.status == 1:
            msg = f"integration stopped at t = {sol.t_events[0][0]:.6g} s: the state became non-finite"
        elif sol.status == -1:
            tl = sol.t[-1] if sol.t.size else t_start
            if self._nonfinite_t is not None:
                msg = (f"integration failed at t = {self._nonfinite_t:.6g} s: the right-hand side "
                       "became non-finite (a user force or roughness, or a blow-up); "
                       f"results kept up to t = {tl:.6g} s ({sol.message})")
            else:
                msg = f"integration failed after t = {tl:.6g} s: {sol.message}"
        else:
            msg = sol.message
        res = SimulationResult.from_solution(self, sol.t, sol.y, ok, msg, sol.nfev)
        fault, note = contact_fault(res.t, res.Q, self.Q0, WHEEL_NAMES)
        if fault and res.success:
            res.success, res.message = False, fault
        elif note:
            res.message = f"{res.message}; {note}"
        if rep.active:
            reached = float(res.t[-1]) - t_start if res.t.size else 0.0
            rep("finished" if res.success else "stopped", reached, eta_s=0.0,
                detail=f"{int(sol.nfev)} RHS evaluations; {res.message}", rhs_evaluations=int(sol.nfev),
                success=bool(res.success))
        return res


def _jacobian(resid, x, F):
    """Forward-difference Jacobian of ``resid`` at ``x`` (``F = resid(x)``; x in metres)."""
    n = x.size
    J = np.empty((n, n))
    for j in range(n):
        h = 1e-9 + 1e-7 * abs(x[j])
        e = np.zeros(n)
        e[j] = h
        J[:, j] = (resid(x + e) - F) / h
    return J


def _damped_newton(resid, x, tol, iterations):
    """Newton iteration with a backtracking line search on ``max|resid|``.

    Returns ``(x, F)`` at convergence or where the line search stalls.
    """
    F = resid(x)
    for _ in range(iterations):
        nf = np.max(np.abs(F))
        if nf <= tol:
            break
        dx = np.linalg.solve(_jacobian(resid, x, F), F)
        lam = 1.0
        for _ in range(30):
            xn = x - lam * dx
            Fn = resid(xn)
            if np.max(np.abs(Fn)) < nf:
                break
            lam *= 0.5
        else:
            break
        x, F = xn, Fn
    return x, F


def _pseudo_transient(resid, x, tau, tol=1e-9, iterations=400, patience=50):
    """Pseudo-transient continuation ``x <- x - (J + I/tau)^-1 resid(x)`` with a fixed ``tau``.

    It follows the relaxation ``dx/ds = -resid(x)`` with implicit steps, so it
    passes bands where ``resid`` is not monotone (where Newton's line search
    stalls) as long as ``1/tau`` exceeds their negative slope.  It stops at ``tol``,
    after ``iterations`` steps, or when ``patience`` steps have not improved on the
    smallest ``max|resid|`` (a cycle), so that a hopeless case fails in seconds.
    Returns ``(x, F)``.
    """
    F = resid(x)
    eye = np.eye(x.size) / tau
    best, since = np.inf, 0
    for _ in range(iterations):
        nf = np.max(np.abs(F))
        if not nf > tol:
            break
        if nf < best:
            best, since = nf, 0
        else:
            since += 1
            if since >= patience:
                break
        x = x - np.linalg.solve(_jacobian(resid, x, F) + eye, F)
        F = resid(x)
    return x, F


def _newton(resid, x, tol=1e-15, iterations=60):
    """Solve ``resid(x) = 0`` (x in metres): damped Newton, with a continuation where it stalls.

    The static curving problem is not monotone at the entry of the flange fillet:
    there the spin force grows with the contact angle faster than the flange
    force of (2.3), whose stiffness starts from zero, and over a band of some
    tens of micrometres the net lateral stiffness is negative.  Newton's line
    search stalls at the edge of such a band (and can wander where a first step
    overshoots); then pseudo-transient continuation (:func:`_pseudo_transient`,
    ``tau`` = 0.1, then 0.01) from the same start crosses it, and Newton finishes.
    """
    x0 = np.array(x, dtype=float)
    x, F = _damped_newton(resid, x0, tol, iterations)
    for tau in (0.1, 0.01):
        if np.max(np.abs(F)) <= 1e-11:
            break
        xp, Fp = _pseudo_transient(resid, x0, tau)
        if np.all(np.isfinite(Fp)) and np.max(np.abs(Fp)) <= 1e-9:
            x, F = _damped_newton(resid, xp, tol, iterations)
    if not np.max(np.abs(F)) <= 1e-11:
        raise ParameterError("static state", f"residual {np.max(np.abs(F)):.3g} m",
                             "a converged steady state (check the curve, the cant and the speed)")
    return x


class _Ticker:
    """Progress of the integration: an event each time ``t`` passes another ``fraction`` of the run."""

    def __init__(self, rep, t_start, t_end, fraction=0.05):
        self.rep, self.t_start = rep, t_start
        self.span = t_end - t_start
        self.step = fraction * self.span
        self.next = t_start + self.step
        self.clock = time.monotonic()

    def restart(self):
        self.clock = time.monotonic()

    def __call__(self, t):
        t = float(t)
        done = t - self.t_start
        if done >= self.span:          # the last event comes with the result
            self.next = math.inf
            return
        self.next = self.t_start + (math.floor(done / self.step + 1e-9) + 1) * self.step
        el = time.monotonic() - self.clock
        self.rep(f"t = {t:.4g} s", done, eta_s=el / done * (self.span - done) if done > 0 else None,
                 t_s=t)


class _FiniteEvent:
    """Terminal event of a non-finite state; evaluated by solve_ivp after every step, it
    also passes the time to the progress ticker (one comparison per step)."""

    terminal = True
    direction = 0

    def __init__(self, ticker=None):
        self.ticker = ticker
        self.next = math.inf if ticker is None else ticker.next

    def __call__(self, t, y):
        if t >= self.next:
            self.ticker(t)
            self.next = self.ticker.next
        return 1.0 if np.all(np.isfinite(y)) else -1.0
