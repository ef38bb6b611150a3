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

* **Curves**: the longitudinal creepage ``zeta a / (2 R_0)`` of a rigid wheelset
  (3.2)_5 and the quasi-static load transfer of the unbalanced lateral acceleration,
  from the steady curving state (:meth:`Simulation.static_state`).

The lateral subsystem (3.6), the spin/lateral creep, the flange and the lateral
curving forces are not in this model yet (docs/simulation.md).  Integration:
:func:`scipy.integrate.solve_ivp`.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.integrate
from scipy.linalg.lapack import dposv as _dposv

from ..contact import WheelRailContact
from .._faults import contact_fault
from ..defaults import WHEELS as WHEEL_NAMES
from .._validation import (ParameterError, check_bool, check_curve, check_number, check_run, checked_function,
                           checked_loads)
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
        ``h(t) -> array (4,)`` (m) per wheel (order of :data:`bogietrack.analysis.WHEELS`),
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
                 curve_radius=math.inf, cant=0.0):
        if not isinstance(modal, ModalModel):
            raise ParameterError("modal", type(modal).__name__, "a bogietrack.analysis.ModalModel")
        for name, val, allowed in (("hertz", hertz, _HERTZ), ("creep", creep, _CREEP),
                                   ("creep_law", creep_law, ("strip", "polach", "she"))):
            if val not in allowed:
                raise ParameterError(name, val, f"one of {', '.join(allowed)}")
        for name, fn in (("roughness", roughness), ("force", force)):
            if fn is not None and not callable(fn):
                raise ParameterError(name, type(fn).__name__, "a callable of time t (s)")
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
        self._setup_curve(curve_radius, cant)
        self._setup_track()
        self._setup_unbalance()
        self._setup_outputs()
        self._stack()

    def _stack(self):
        """Stacked sensing and load rows, so that one RHS evaluation does few products."""
        N = self.N
        ut = self.U_t if self._unb else np.zeros((0, N))
        self._Sr = np.vstack([self.Erel, ut])
        self._Sv = np.vstack([self.Ec, ut])
        uu = self.U_u if self._unb else np.zeros((0, N))
        uw = self.U_w if self._unb else np.zeros((0, N))
        self._G = np.vstack([self.Erel, self.Ec, uu, uw])
        self._ng = self._G.shape[0]
        if self._unb:
            # P = sum_k m_k eps_k (c_k U_u,k - s_k U_w,k)^T U_t,k as a contraction over k
            self._UuUt = np.einsum("ki,kj->kij", self.U_u, self.U_t).reshape(len(self._unb), -1)
            self._UwUt = np.einsum("ki,kj->kij", self.U_w, self.U_t).reshape(len(self._unb), -1)
        self._eye = np.eye(N)
        self._z4 = np.zeros(4)             # lateral creepage and spin: not in this model yet
        self._lin_curve = -self.modal.creep_coefficient * self.v0 * self.xi_curve
        tm = self._tm
        ls = tm.track.sleeper_spacing
        from ..track import sleeper_phase_shift

        dt1, dt2 = sleeper_phase_shift(tm.half_wheelbase, ls, tm.v0)
        self._px = 2 * math.pi * tm.v0 / ls
        self._ph1, self._ph2 = self._px * dt1, self._px * dt2

    # ------------------------------------------------------------------ set-up
    def _setup_curve(self, curve_radius, cant):
        """Curving terms: the creepage ``zeta a / (2 R_0)`` of (3.2)_5 and the load transfer."""
        mm = self.modal
        R0, self.cant = check_curve(curve_radius, cant, self.v0, mm.track.rail_spacing, mm.bogie.cg_height)
        self.curve_radius = R0
        a = mm.track.rail_spacing
        zeta = np.array([-1.0, 1.0, -1.0, 1.0])          # wheel0 = left (i = 2), wheel1 = right
        straight = math.isinf(R0)
        self.xi_curve = np.zeros(4) if straight else zeta * a / (2.0 * R0)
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
        self.f_const = f

    def _creep_force(self, Q, xi):
        if self.creep == "nonlinear":
            return self.contact.creep_forces(Q, xi, self._z4, self._z4)[0]
        if self.creep == "linear":
            return -self.modal.creep_coefficient * self.v0 * xi
        return np.zeros(4)

    def static_state(self, iterations=60, tol=1e-12):
        """Steady state on the mean track (straight: rest; curve: steady curving).

        On a curve the constant creepages ``zeta a/(2 R_0)`` and the load transfer
        give static creep forces, axle twist and Hertz deflections; each wheelset
        then turns at a constant extra rate (rigid torsion velocity) that makes its
        two longitudinal creep forces cancel.  Solved by fixed-point iteration on
        the elastic coordinates with the nonlinear Hertz and creep laws.

        Parameters
        ----------
        iterations : int
            Maximum iterations.
        tol : float
            Convergence bound on the relative change of the state.

        Returns
        -------
        ndarray (2N,)
            ``[r, r']`` to start :meth:`run` from.
        """
        import scipy.optimize

        N, mm = self.N, self.modal
        rigid = [mm.n_bending, mm.n_bending + mm.n_torsion_per_wheelset]
        el = np.ones(N, dtype=bool)
        el[rigid] = False
        r = np.zeros(N)
        rd = np.zeros(N)
        if math.isinf(self.curve_radius) and not np.any(self.f_const):
            return np.zeros(2 * N)
        for _ in range(iterations):
            dl = self.Erel @ r
            Q = self._hertz_law(dl)                 # the mean track, no roughness
            xi = self.xi_curve.copy()
            for w in (0, 2):                        # the wheelset's common creepage shift
                def net(sft, w=w):
                    return float(np.sum(self._creep_force(Q, np.where(
                        np.isin(np.arange(4), (w, w + 1)), self.xi_curve + sft, self.xi_curve))[w:w + 2]))
                lim = 10.0 * max(abs(self.xi_curve[w]), 1e-9)
                sft = 0.0 if abs(net(0.0)) < 1e-9 * self.Q0 else scipy.optimize.brentq(net, -lim, lim,
                                                                                           xtol=1e-16)
                xi[w:w + 2] = self.xi_curve[w:w + 2] + sft
                # rigid rotation rate giving r0 theta' = sft v0
                k = rigid[w // 2]
                rd[k] = sft * self.v0 / (self.r0 * self.Et[w, k])
            F = self._creep_force(Q, xi)
            # F is the whole creep force (its linear part included), so C without creep
            gen = self.f_const + F @ self.Ec - (Q - self.Q0 - self.k_c * dl) @ self.Erel \
                - self.C_nc @ rd
            new = np.zeros(N)
            new[el] = gen[el] / self.Kd[el]
            done = np.max(np.abs(new - r)) <= tol * max(np.max(np.abs(new)), 1e-30)
            r = new
            if done:
                break
        return np.concatenate([r, rd])

    def _setup_track(self):
        tm = self.modal.track_model
        iv = tm.vertical_indices()
        B = np.array([self.modal.shape(f"track/{DOF_NAMES[i]}") for i in iv])   # (12, N)
        A0, A1, A2 = tm.assemble(0.0, 0.0), tm.assemble(1.0, 0.0), tm.assemble(0.0, 1.0)
        ix = np.ix_(iv, iv)
        d1 = [(A1[k] - A0[k])[ix] for k in range(3)]
        d2 = [(A2[k] - A0[k])[ix] for k in range(3)]
        self._tm = tm
        self.dM = [B.T @ d[0] @ B for d in (d1, d2)]
        self.dD = [B.T @ d[1] @ B for d in (d1, d2)]
        self.dK = [B.T @ d[2] @ B for d in (d1, d2)]
        # static wheel loads on the mean track: z_static = K_mean^-1 f0
        _, _, Km = tm.mean_matrices()
        names = [DOF_NAMES[i] for i in iv]
        f0 = np.zeros(len(iv))
        for w in WHEELS:
            f0[names.index(RAIL_UNDER[w].split("/")[1])] += self.Q0
        zs = np.linalg.solve(Km[ix], f0)
        self.z_static = zs
        self.fK = [-(B.T @ (d[2] @ zs)) for d in (d1, d2)]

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
        """Normal forces, creepages and creep forces of the four wheels.

        Parameters
        ----------
        t : float
            Time (s).
        r, rd : ndarray (N,)
            Modal displacements and velocities.

        Returns
        -------
        dict
            ``Q, delta, xi, Fx, slip`` (arrays of 4).
        """
        dlt = self.Erel @ r
        Q = self._normal_force(t, dlt)
        vc = self.Ec @ rd
        xi = vc / self.v0 + self.xi_curve
        Fx = self._creep_force(Q, xi)
        qq = np.maximum(Q, 0.0)
        lin = self.contact.kx * np.cbrt(qq) ** 2 * np.abs(xi)
        slip = np.where(qq > 0, lin / (3.0 * self.contact.mu * np.maximum(qq, 1e-300)), 0.0)
        return {"Q": Q, "delta": dlt, "xi": xi, "Fx": Fx, "slip": slip}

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
        sr = self._Sr @ r                    # Erel r (4), theta at the rings (n_u)
        sv = self._Sv @ rd                   # Ec r' (4), theta' at the rings (n_u)
        Q = self._normal_force(t, sr[:4])
        coef = np.zeros(self._ng)
        coef[:4] = -(Q - self.Q0 - self.k_c * sr[:4])
        if self.creep == "nonlinear":
            f = self.f_const - self.Kd * r - self.C_nc @ rd
            coef[4:8] = self.contact.creep_forces(Q, sv[:4] / self.v0 + self.xi_curve, self._z4,
                                                  self._z4)[0]
        elif self.creep == "linear":
            f = self.f_const - self.Kd * r - self.C_lin @ rd
            coef[4:8] = self._lin_curve
        else:
            f = self.f_const - self.Kd * r - self.C_nc @ rd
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
            ang = self.Omega * t + sr[4:] + self.U_ph
            s, c = np.sin(ang), np.cos(ang)
            w2 = self.U_me * (self.Omega + sv[4:]) ** 2
            coef[8:8 + nu] = w2 * s
            coef[8 + nu:] = w2 * c
            P = ((self.U_me * c) @ self._UuUt - (self.U_me * s) @ self._UwUt).reshape(N, N)
            M = (self._eye if M is None else M) + P + P.T
        f += coef @ self._G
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

    def _nonfinite(self, t, y):
        if self._nonfinite_t is None:
            self._nonfinite_t = float(t)
        return np.full_like(y, np.nan)

    # ------------------------------------------------------------------ run
    def run(self, t_end, *, t_start=0.0, y0=None, n_out=None, method="RK45", rtol=1e-6,
            atol=None, max_step=None):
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
            Number of output times (default one per 0.1 ms).
        method : str
            A :func:`solve_ivp` method (explicit ``"RK45"``, ``"DOP853"`` or implicit
            ``"Radau"``, ``"BDF"``, ``"LSODA"``).
        rtol, atol : float, optional
            Tolerances (``atol`` default ``1e-9 rtol`` scaled per coordinate).
        max_step : float, optional
            Largest step (s).

        Returns
        -------
        bogietrack.results.SimulationResult
            Always returned; ``success`` is False (with ``message`` giving the time
            and the reason) if the integration stopped early, and the arrays hold
            what was computed up to then.
        """
        from ..results import SimulationResult

        ck = check_run(t_end, t_start, method, rtol, atol, n_out, max_step)
        t_end, t_start, method, rtol, atol, n_out = (ck[k] for k in ("t_end", "t_start", "method", "rtol",
                                                                    "atol", "n_out"))
        N = self.N
        y0 = self.static_state() if y0 is None else np.asarray(y0, dtype=float)
        if y0.shape != (2 * N,) or not np.all(np.isfinite(y0)):
            raise ParameterError("y0", y0.shape, f"finite array of length {2 * N}")
        n = int(n_out) if n_out is not None else max(2, int(round((t_end - t_start) / 1e-4)) + 1)
        t_eval = np.linspace(t_start, t_end, n)
        if atol is None:
            # modal displacements of interest ~1e-6 m kg^1/2 and more; velocities ~ omega x that
            atol = np.concatenate([np.full(N, 1e-9), 1e-9 * np.maximum(self.modal.omega_m, 20.0)]) \
                * (rtol / 1e-6)
        finite = _FiniteEvent()
        self._nonfinite_t = None
        kw = {} if max_step is None else {"max_step": check_number("max_step", max_step, low=0.0,
                                                                   low_open=True)}
        sol = scipy.integrate.solve_ivp(self.rhs, (t_start, t_end), y0, method=method, t_eval=t_eval,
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
        return res


class _FiniteEvent:
    terminal = True
    direction = 0

    def __call__(self, t, y):
        return 1.0 if np.all(np.isfinite(y)) else -1.0
