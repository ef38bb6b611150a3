"""The lateral subsystem of the time simulation: (3.6) modes, creepages of Sec. 3, flange (2.3).

Independent checks (issue: whole model in the time simulation):
(a) mirror: a right curve is the mirror image of the left curve;
(b) quasi-static curving: the wheel-rail lateral forces balance the curving load;
(c) linear creep, no flange, frozen track: steady response to a harmonic lateral
    force = the frequency-domain solution of the same linear system, built here
    from the modal matrices and Kalker's coefficients;
(d) undamped, creep off, flange contact: energy (with the flange potential from a
    quadrature of the contact module's k_A) is conserved;
(e) the flange force is the integral of k_A of (2.3);
(f) kinematic coupling on: a free wheelset oscillates with Klingel's wavelength.
"""

import dataclasses
import math

import numpy as np
import pytest
import scipy.integrate

import bogietrack as bt
from bogietrack import ParameterError
from bogietrack.analysis import ModalModel, Simulation
from bogietrack.bogie import LATERAL_BOGIE_NAMES, lateral_bogie_matrices
from bogietrack.contact import (flange_force, hertz, kalker_coefficients, klingel_wavelength,
                                lateral_contact_stiffness)

BOGIE = bt.presets.bogie("25ANa")
HARD = bt.presets.track("hard")
W = BOGIE.wheel
DY0 = -(W.y_0 - W.y_f)


@pytest.fixture(scope="module")
def modal():
    return ModalModel(BOGIE, HARD, v0=75.6, basis_f_max=600.0, lateral=True)


# ---------------------------------------------------------------- modal set
def test_lateral_modes_in_the_basis(modal):
    """Mass-normalised lateral modes: M = I, K = diag(omega^2) of the physical matrices (3.6)."""
    assert modal.n_lateral_bogie == 7 and 0 < modal.n_lateral_track <= 14
    Mb, Db, Kb = lateral_bogie_matrices(modal.bm.wheelset, BOGIE)
    P = modal.Phi_lb
    assert np.allclose(P.T @ Mb @ P, np.eye(7), atol=1e-10)
    o = modal.lateral_offset + modal.n_lateral_track
    assert np.allclose(P.T @ Kb @ P, np.diag(modal.omega_m[o:] ** 2), rtol=1e-9,
                       atol=1e-6 * modal.omega_m[o:].max() ** 2)
    # the frame on the secondary springs alone moves the wheelsets with it: statics
    f = np.zeros(7)
    f[0] = 1e4
    y = np.linalg.solve(Kb, f)
    assert y[0] == pytest.approx(1e4 / (2 * BOGIE.secondary.ky), rel=1e-12)
    assert np.allclose(y[1:], y[0], rtol=1e-12)
    # without lateral=True the vertical model is untouched
    vert = ModalModel(BOGIE, HARD, v0=75.6, basis_f_max=300.0)
    assert vert.n_lateral == 0 and vert.with_lateral().n_lateral == 9 and vert.n_lateral == 0
    with pytest.raises(ParameterError, match="bogie/y_5B"):
        vert.shape("bogie/y_5B")
    assert LATERAL_BOGIE_NAMES[0] == "y_5B"


# ---------------------------------------------------------------- (e) flange
def test_flange_force_is_the_integral_of_k_A():
    """(e) F_A(dy) = int_dy^dy0 k_A; dF/d(dy) = -k_A; F continuous (0) and k_A ~ 0 at dy0."""
    kc = 1.2e9
    for dy in (DY0 - 1e-4, DY0 - 1e-3, DY0 - 2.5e-3, DY0 - 3.9e-3):
        ref, _ = scipy.integrate.quad(
            lambda v: lateral_contact_stiffness(kc, v, DY0, W.cone_angle, W.a_p, W.b_p),
            dy, DY0, epsabs=0, epsrel=1e-12, limit=200)
        got = flange_force(kc, dy, DY0, W.cone_angle, W.a_p, W.b_p)
        assert got == pytest.approx(ref, rel=1e-9)
        h = 1e-8
        dF = (flange_force(kc, dy + h, DY0, W.cone_angle, W.a_p, W.b_p)
              - flange_force(kc, dy - h, DY0, W.cone_angle, W.a_p, W.b_p)) / (2 * h)
        kA = lateral_contact_stiffness(kc, dy, DY0, W.cone_angle, W.a_p, W.b_p)
        assert -dF == pytest.approx(kA, rel=1e-5)
    # at the start of the fillet: force 0, k_A = k_C sin(arctan(delta - tan delta)) ~ -k_C delta^3/3
    assert flange_force(kc, DY0, DY0, W.cone_angle, W.a_p, W.b_p) == 0.0
    assert flange_force(kc, DY0 + 1e-3, DY0, W.cone_angle, W.a_p, W.b_p) == 0.0
    k_in = lateral_contact_stiffness(kc, DY0 - 1e-12, DY0, W.cone_angle, W.a_p, W.b_p)
    assert abs(k_in) < 1.01 * kc * W.cone_angle ** 3 / 3
    # the force grows monotonically into the flange (beyond its tiny negative entry)
    F = flange_force(kc, DY0 - np.linspace(2e-4, 6e-3, 50), DY0, W.cone_angle, W.a_p, W.b_p)
    assert np.all(np.diff(F) > 0)
    with pytest.raises(ParameterError, match="dy0"):
        flange_force(kc, -0.02, 0.01, W.cone_angle, W.a_p, W.b_p)


def test_klingel_wavelength_formula():
    assert klingel_wavelength(0.46, 1.5, 0.045) == pytest.approx(
        2 * math.pi * math.sqrt(0.46 * 1.5 / (2 * math.tan(0.045))))
    with pytest.raises(ParameterError, match="cone_angle"):
        klingel_wavelength(0.46, 1.5, 0.0)


# ---------------------------------------------------------------- (a), (b) curves
CURVE = dict(curve_radius=4000.0, cant=0.06)


def _outputs(res):
    return {k: getattr(res, k) for k in ("Q", "Fx", "Fy", "F_flange", "dy", "slip", "Mz", "y_rail")}


@pytest.fixture(scope="module")
def left_right(modal):
    out = []
    for sgn in (1.0, -1.0):
        sim = Simulation(modal, curve_radius=sgn * 4000.0, cant=0.06)
        out.append((sim, sim.run(0.008, n_out=81)))
    return out


def test_right_curve_is_the_mirror_of_the_left_curve(left_right):
    """(a) R0 -> -R0: left and right wheels swap; lateral quantities change sign (1e-8)."""
    (sl, left), (sr, right) = left_right
    assert left.success and right.success
    swap = [1, 0, 3, 2]
    sign = {"Q": 1, "Fx": 1, "slip": 1, "Fy": -1, "F_flange": -1, "dy": -1, "Mz": -1, "y_rail": -1}
    a, b = _outputs(left), _outputs(right)
    for k, s in sign.items():
        scale = np.max(np.abs(a[k]))
        assert scale > 0, k
        assert np.max(np.abs(a[k] - s * b[k][swap])) < 1e-8 * scale, k
    assert np.array_equal(left.flange, right.flange[swap])
    assert left.flange[1].all() and not left.flange[0].any()      # outer (right) wheel flanging


def test_quasi_static_curving_equilibrium(left_right):
    """(b) Static state: wheel-rail lateral forces + curving load = 0 (1e-3 of the car-half weight)."""
    g = 9.81
    for sim, _ in left_right:
        y0 = sim.static_state()
        cs = sim.contact_state(0.0, y0[:sim.N], y0[sim.N:])
        b = BOGIE
        load = (b.car_body_half_mass + b.frame.mass) * (
            sim.v0 ** 2 / sim.curve_radius - math.copysign(g * sim.cant / HARD.rail_spacing,
                                                           sim.curve_radius))
        assert abs(load) > 1e4
        total = np.sum(cs["Fy"] + cs["F_flange"])
        assert abs(total + load) < 1e-3 * b.car_body_half_mass * g
        # the flange carries most of it, on the outer wheels of both wheelsets
        outer = [1, 3] if sim.curve_radius > 0 else [0, 2]
        assert np.all(cs["flange"][outer]) and not np.any(cs["flange"][[1, 3] if outer == [0, 2]
                                                                      else [0, 2]])
        assert abs(np.sum(cs["F_flange"])) > 0.3 * abs(load)
        # flange force of the simulation = k_C(Q) times the integral of (2.3)
        for k in outer:
            kc = 1.5 * sim.Q0 ** (2 / 3) * cs["Q"][k] ** (1 / 3) / sim.delta0
            dyp = -sim.zeta[k] * cs["dy"][k]
            ref, _ = scipy.integrate.quad(lambda v: lateral_contact_stiffness(
                kc, v, DY0, W.cone_angle, W.a_p, W.b_p), dyp, DY0, epsrel=1e-12)
            assert abs(cs["F_flange"][k]) == pytest.approx(ref, rel=1e-8)


def test_curving_state_stays_put(modal):
    """The solved quasi-static curving state is an equilibrium of the RHS (no excitation, 20 ms)."""
    sim = Simulation(modal, curve_radius=-1800.0, cant=0.08, parametric=False, unbalance=False)
    res = sim.run(0.02, n_out=21)
    assert res.success
    assert np.max(np.abs(res.Q - res.Q[:, :1])) < 1e-4 * sim.Q0
    assert np.max(np.abs(res.dy - res.dy[:, :1])) < 1e-7
    assert res.flange[[0, 2]].all()                                   # right curve: left wheels


# ---------------------------------------------------------------- (c) frequency domain
def test_harmonic_lateral_force_matches_frequency_domain(modal):
    """(c) Linear creep (coefficients at Q0), linear Hertz, frozen track, no flange.

    The linear system is rebuilt here: lateral creep damping ``G a b C22 / v0``
    on ``Delta y'``, the spin moment of the lateral creepage ``G (ab)^{3/2} C23 / v0``
    on the ring rotation psi (imaginary part of (3.2)_7), Kalker's coefficients at
    the static load; the modal K, C, G of the basis.
    """
    sim = Simulation(modal, hertz="linear", creep="linear", parametric=False, unbalance=False,
                     force=lambda t: {"bogie/y_71W": F * math.cos(w * t)})
    F, f0 = 2e3, 14.0
    w = 2 * math.pi * f0
    rail = HARD.rail
    h = hertz(sim.Q0, W.radius, rail.head_radius, rail.E, rail.nu, W.transverse_radius)
    c11, c22, c23, _ = kalker_coefficients(float(h.a / h.b), rail.nu)
    ab = float(h.a * h.b)
    cy = rail.G * ab * c22 / sim.v0
    cs = rail.G * ab ** 1.5 * c23 / sim.v0
    C = modal.C + modal.G + cy * sim.Edy.T @ sim.Edy - cs * sim.Epsi.T @ sim.Edy
    H = modal.K - w ** 2 * np.eye(modal.N) + 1j * w * C
    R = np.linalg.solve(H, F * modal.shape("bogie/y_71W"))
    ys = sim.static_state()
    y0 = ys + np.concatenate([R.real, (1j * w * R).real])
    res = sim.run(0.04, y0=y0, rtol=1e-10, n_out=161)
    assert res.success and not res.flange.any()
    ex = np.real(np.outer(sim.Edy @ R, np.exp(1j * w * res.t)))
    dy = res.dy - (sim.Edy @ ys[:sim.N])[:, None]
    assert np.max(np.abs(ex)) > 1e-5
    assert np.max(np.abs(dy - ex)) < 1e-4 * np.max(np.abs(ex))
    # the lateral creep force is a damper on Delta y'
    fy = np.real(np.outer(sim.Edy @ (1j * w * R), np.exp(1j * w * res.t))) * (-cy)
    fy0 = sim.contact_state(0.0, ys[:sim.N], ys[sim.N:])["Fy"][:, None]   # static spin part
    assert np.max(np.abs(res.Fy - fy0 - fy)) < 1e-4 * np.max(np.abs(fy))


# ---------------------------------------------------------------- (d) energy
def test_energy_conserved_undamped_with_flange():
    """(d) No damping, creep off, linear Hertz: modal energy + flange potential conserved.

    The flange potential ``k_C int_u^0 (v - u) k_A(v)/k_C dv`` is computed by
    quadrature of the contact module's k_A of (2.3).
    """
    mm = ModalModel(BOGIE, HARD, v0=75.6, basis_f_max=400.0, creep=False, lateral=True)
    mm.C[:] = 0.0
    sim = Simulation(mm, hertz="linear", creep="none", parametric=False, unbalance=False)
    N = mm.N
    e = mm.shape("bogie/y_71W")
    y0 = np.zeros(2 * N)
    y0[N:] = 2.0 * e / np.dot(e, e)            # lateral kick of wheelset 1, 2 m/s to the right
    t_end = 0.04
    sol = scipy.integrate.solve_ivp(sim.rhs, (0, t_end), y0, rtol=1e-10, atol=1e-13,
                                    t_eval=np.linspace(0, t_end, 401), method="DOP853")
    assert sol.status == 0
    r, rd = sol.y[:N], sol.y[N:]
    dyp = -sim.zeta[:, None] * (sim.Edy @ r)
    assert np.min(dyp[1]) < DY0 - 5e-4          # the right wheel runs into the fillet

    def pot(d):
        if d >= DY0:
            return 0.0
        return scipy.integrate.quad(lambda v: (v - d) * lateral_contact_stiffness(
            sim.k_c, v, DY0, W.cone_angle, W.a_p, W.b_p), d, DY0, epsrel=1e-12)[0]

    V = np.array([[pot(d) for d in row] for row in dyp]).sum(axis=0)
    E = 0.5 * np.sum(rd ** 2, axis=0) + 0.5 * np.sum(mm.omega_m[:, None] ** 2 * r ** 2, axis=0) + V
    assert V.max() > 0.02 * E[0]                 # the flange stores part of the energy
    assert np.max(np.abs(E - E[0])) < 1e-6 * E[0]


# ---------------------------------------------------------------- straight track
def test_straight_track_left_equals_right_and_static_spin(modal):
    """Straight track: wheels mirror each other; the cone's spin gives the constant slip part."""
    sim = Simulation(modal)
    res = sim.run(0.01, n_out=101)
    assert res.success
    for k in ("Q", "slip", "slip_spin"):
        x = getattr(res, k)
        assert np.max(np.abs(x[0] - x[1])) < 1e-8 * np.max(np.abs(x)), k
    assert np.max(np.abs(res.Fy[0] + res.Fy[1])) < 1e-8 * np.max(np.abs(res.Fy))
    # static spin slip |ks Q phi|/(3 mu Q) with Kalker's C23 at the static load
    rail = HARD.rail
    h = hertz(sim.Q0, W.radius, rail.head_radius, rail.E, rail.nu)
    c23 = kalker_coefficients(float(h.a / h.b), rail.nu)[2]
    s_spin = rail.G * float(h.a * h.b) ** 1.5 * c23 * (W.cone_angle / W.radius) / (
        3 * HARD.friction_coefficient * sim.Q0)
    y0 = sim.static_state()
    cs = sim.contact_state(0.0, y0[:sim.N], y0[sim.N:])
    assert cs["slip_spin"] == pytest.approx(np.full(4, s_spin), rel=1e-3)
    assert not res.flange.any()


def test_paper_creepages_as_printed(modal):
    """nu_y = Delta y'/v0 and nu_0z = -delta zeta/r0 (no yaw, no rolling radius) unless coupled."""
    sim = Simulation(modal, parametric=False, unbalance=False)
    rng = np.random.default_rng(1)
    r = 1e-5 * rng.standard_normal(sim.N)
    rd = 1e-3 * rng.standard_normal(sim.N)
    cs = sim.contact_state(0.0, r, rd)
    assert np.allclose(cs["eta"], sim.Edy @ rd / sim.v0, rtol=1e-14, atol=0)
    assert np.allclose(cs["xi"], sim.Ec @ rd / sim.v0, rtol=1e-14, atol=0)
    assert np.allclose(cs["phi"], -W.cone_angle * np.array([-1, 1, -1, 1]) / W.radius)
    kin = Simulation(modal, parametric=False, unbalance=False, kinematic_coupling=True)
    ck = kin.contact_state(0.0, r, rd)
    a = HARD.rail_spacing
    yaw1 = (kin.Ew[1] - kin.Ew[0]) @ r / a
    assert ck["eta"][0] == pytest.approx(cs["eta"][0] + yaw1, rel=1e-12)
    assert ck["xi"][1] == pytest.approx(cs["xi"][1] - W.cone_angle * cs["dy"][1] / W.radius,
                                        rel=1e-12)
    with pytest.raises(ParameterError, match="kinematic_coupling"):
        Simulation(modal, lateral=False, kinematic_coupling=True)


def test_polach_law_forces_are_the_papers_contact_functions(modal):
    """With the Polach law the forces are sigma times Kalker's linear ones: the paper's F10..F23.

    Straight track (random state, all wheels on the tread) and the curve's outer,
    flanging wheels (F10 and the fillet's contact angle); the elastic part
    ``r0 k_A (dy - dy0)`` of F22 is the flange force, compared separately.
    The curve's inner wheels are left out: they run 16 mm towards the tread's
    outer edge, where (2.3) as printed (``|dy| >= |dy0|``) would put them in a
    fillet that the conical tread does not have (docs/model.md).
    """
    from bogietrack.contact import paper_contact_functions

    rail = HARD.rail
    rng = np.random.default_rng(2)
    for curve, wheels in (({}, range(4)), (CURVE, (1, 3))):
        sim = Simulation(modal, creep_law="polach", parametric=False, unbalance=False, **curve)
        y0 = sim.static_state()
        r = y0[:sim.N] + (0.0 if curve else 1e-5 * rng.standard_normal(sim.N))
        rd = y0[sim.N:] + 2e-3 * rng.standard_normal(sim.N)
        cs = sim.contact_state(0.0, r, rd)
        for k in wheels:
            dyp = -sim.zeta[k] * cs["dy"][k]           # profile coordinate (fillet side < dy0)
            p = paper_contact_functions(cs["Q"][k], sim.Ec[k] @ rd, dyp, sim.Edy[k] @ rd, v0=sim.v0,
                                        zeta=sim.zeta[k], wheel_radius=W.radius,
                                        rail_radius=rail.head_radius, E=rail.E, nu=rail.nu,
                                        mu=HARD.friction_coefficient, rail_spacing=HARD.rail_spacing,
                                        curve_radius=sim.curve_radius, cone_angle=W.cone_angle,
                                        dy0=DY0, a_p=W.a_p, b_p=W.b_p, G=rail.G, method="polach")
            assert cs["flange"][k] == bool(curve)
            assert cs["phi"][k] == pytest.approx(p["nu_0z"], rel=1e-12)
            # F_x on the wheel = -(F11 (w' + r0 theta') + F10)
            assert cs["Fx"][k] == pytest.approx(-(p["F11"] * (sim.Ec[k] @ rd) + p["F10"]), rel=1e-9)
            # r0 F_y = -Re(F22 + F23) without the elastic part, M_z = Im(F22 + F23)
            tot = p["F22"] - W.radius * p["k_A"] * (dyp - DY0) + p["F23"]
            assert cs["Fy"][k] * W.radius == pytest.approx(-tot.real, rel=1e-9)
            assert cs["Mz"][k] == pytest.approx(tot.imag, rel=1e-9)


def test_lateral_bad_input(modal):
    import copy

    mm = copy.copy(modal)                 # same basis, a wheel profile with y_0 inside the fillet
    mm.bogie = dataclasses.replace(BOGIE, wheel=dataclasses.replace(W, y_0=0.05))
    with pytest.raises(ParameterError, match="wheel.y_0"):
        Simulation(mm)


# ---------------------------------------------------------------- (f) Klingel
def test_kinematic_coupling_klingel_wavelength():
    """(f) Free wheelsets (suspension 1e-4 of the preset's), linear creep, 20 m/s: Klingel's lambda."""
    pri = dataclasses.replace(BOGIE.primary, kx=1e3, ky=1e3, dx=0.0, dy=0.0)
    free = dataclasses.replace(BOGIE, primary=pri)
    v0 = 20.0
    mm = ModalModel(free, HARD, v0=v0, basis_f_max=120.0, lateral=True)
    sim = Simulation(mm, hertz="linear", creep="linear", parametric=False, unbalance=False,
                     kinematic_coupling=True)
    N = mm.N
    y0 = sim.static_state()
    e = mm.shape("bogie/y_71W")
    y0[:N] += 1e-3 * e / np.dot(e, e)           # 1 mm lateral offset of wheelset 1's axle
    T = klingel_wavelength(W.radius, HARD.rail_spacing, W.cone_angle) / v0
    res = sim.run(2.6 * T, y0=y0, n_out=2001)
    assert res.success
    y = 0.5 * (res.y_wheel[0] + res.y_wheel[1])
    y = y - y.mean()
    zc = res.t[:-1][np.sign(y[:-1]) != np.sign(y[1:])]
    assert zc.size >= 4
    period = 2 * np.mean(np.diff(zc[1:]))
    lam = v0 * period
    print(f"Klingel: simulated {lam:.3f} m, formula {v0 * T:.3f} m")
    assert lam == pytest.approx(v0 * T, rel=0.02)


# ---------------------------------------------------------------- outputs
def test_outputs_summary_json_plot_and_cli(tmp_path, capsys):
    """Per-wheel lateral outputs in the result, its summary/JSON, saved files, plot and the CLI."""
    import json

    from bogietrack.cli import main

    res = bt.System(BOGIE, HARD, v0=75.6).simulate(0.005, basis_f_max=300.0, curve_radius=4000.0, cant=0.06)
    assert res.success and res.info["lateral"] and res.info["n_lateral_bogie_modes"] == 3  # < 313 Hz
    d = res.to_dict()["summary"]
    for k in ("slip_x", "slip_y", "slip_spin", "Fy", "Mz", "F_flange", "dy", "y_wheel", "y_rail"):
        assert len(d[k]["mean"]) == 4, k
    assert d["flange"]["any"] == [False, True, False, True]
    # the parts bound the resultant: max(parts) <= slip <= slip_x + slip_y + slip_spin
    parts = np.array([res.slip_x, res.slip_y, res.slip_spin])
    assert np.all(res.slip <= parts.sum(axis=0) * (1 + 1e-12))
    assert np.all(res.slip >= np.abs(res.slip_x) * (1 - 1e-12))
    p = res.save(tmp_path / "c.npz")
    z = np.load(p)
    assert z["F_flange"].shape == res.Q.shape and z["flange"].dtype == bool
    res.save(tmp_path / "c.json")
    assert "slip_spin" in json.loads((tmp_path / "c.json").read_text())["summary"]
    fig = res.plot(tmp_path / "c.png")
    assert len(fig.axes) == 6 and (tmp_path / "c.png").stat().st_size > 0
    assert main(["simulate", "--t-end", "0.004", "--basis-fmax", "300", "--curve-radius", "-4000",
                 "--cant", "0.06", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    s = out["summary"]
    assert s["flange"]["any"] == [True, False, True, False]           # right curve: left wheels
    assert all(k in s for k in ("slip_x", "slip_y", "slip_spin", "Fy"))


def test_dynamic_unbalance_moments_match_frequency_domain():
    """Products of inertia I_yz, I_xy of the wheels: the rotating moments of (3.2)_7.

    Moment phasors on (phi, psi) of each ring: Omega^2 (I_yz + j I_xy)(1, j) e^{j Delta}
    (from -j Omega^2 I_y(t)); linear contact, vertical model, started on the
    frequency-domain steady state.  The phase Theta also holds the torsion theta:
    a second-order effect, quadratic in I (measured 6e-3 for I_yz = 0.5 kg m^2,
    < 1e-3 for the 0.05 kg m^2 used here).
    """
    rings = tuple(dataclasses.replace(r, I_yz=0.05, I_xy=-0.02, eccentricity=0.0) if r.kind == "wheel"
                  else dataclasses.replace(r, eccentricity=0.0) for r in BOGIE.wheelset.rings)
    b = dataclasses.replace(BOGIE, wheelset=dataclasses.replace(BOGIE.wheelset, rings=rings))
    mm = ModalModel(b, HARD, v0=75.6, basis_f_max=400.0)
    sim = Simulation(mm, hertz="linear", creep="linear", parametric=False, unbalance=True,
                     lateral=False)
    Om = mm.Omega
    h = np.zeros(mm.N, dtype=complex)
    for ixy, iyz, ph, _, ephi, epsi in sim.dynamic_unbalances:
        h += Om ** 2 * (iyz + 1j * ixy) * np.exp(1j * ph) * (ephi + 1j * epsi)
    R = np.linalg.solve(mm.dynamic_matrix(Om), h)
    y0 = np.concatenate([R.real, (1j * Om * R).real])
    res = sim.run(0.03, y0=y0, rtol=1e-9, n_out=151)
    assert res.success and len(sim.dynamic_unbalances) == 4
    ex = np.real(np.outer(sim.Eu @ R, np.exp(1j * Om * res.t)))
    assert np.max(np.abs(ex)) > 1e-8
    assert np.max(np.abs(res.u - ex)) < 1e-3 * np.max(np.abs(ex))
    exw = np.real(np.outer(sim.Ew @ R, np.exp(1j * Om * res.t)))
    assert np.max(np.abs(res.w - exw)) < 1e-3 * np.max(np.abs(exw))


def test_rotating_inertia_I_xz_matches_harmonic_balance():
    """The I_xz term of (3.2)_7 against an independent first-order harmonic balance.

    A harmonic moment at omega on the tilt phi_v of ws1's left wheel; the wheels carry
    I_xz = 0.1 kg m^2 (J = 25 kg m^2).  The term d/dt[M_xz(t) q'] with M_xz turning at
    2 Theta moves the response to the lines 2 Omega + omega and 2 Omega - omega:
    ``R_+- = H(nu_+-)^-1 (-j nu_+- D V / 2)`` and ``(... conj(V))`` with ``V = j omega R_1``,
    ``D = sum_k I_xz B_k^T [[-j, -1], [-1, j]] B_k exp(2j Delta_k)``
    (B_k the modal rows of phi_v, psi of ring k), ``nu_+- = 2 Omega +- omega``.  Linear
    contact, vertical model, started on the predicted state: the simulated response
    minus the first-order line R_1 equals the predicted sidebands to 1 % (the rest is of
    second order: I_xz / J = 0.004, and the torsion theta in Theta; measured 0.25 %).
    """
    a = 0.1
    rings = tuple(dataclasses.replace(r, I_xz=a, eccentricity=0.0) if r.kind == "wheel"
                  else dataclasses.replace(r, eccentricity=0.0) for r in BOGIE.wheelset.rings)
    b = dataclasses.replace(BOGIE, wheelset=dataclasses.replace(BOGIE.wheelset, rings=rings))
    mm = ModalModel(b, HARD, v0=75.6, basis_f_max=400.0)
    Om, om, F0 = mm.Omega, 2 * math.pi * 30.0, 2000.0
    sim = Simulation(mm, hertz="linear", creep="linear", parametric=False, unbalance=True,
                     lateral=False, force=lambda t: {"ws1/phi@wheel1": F0 * math.cos(om * t)})
    assert len(sim.dynamic_unbalances) == 4
    D = np.zeros((mm.N, mm.N), dtype=complex)
    for _, _, ph, _, ephi, epsi in sim.dynamic_unbalances:
        B = np.vstack([ephi, epsi])
        D += a * B.T @ np.array([[-1j, -1.0], [-1.0, 1j]]) @ B * np.exp(2j * ph)
    R1 = np.linalg.solve(mm.dynamic_matrix(om), F0 * mm.shape("ws1/phi@wheel1"))
    V = 1j * om * R1
    lines = [(om, R1)]
    for nu, X in ((2 * Om + om, V), (2 * Om - om, np.conj(V))):
        lines.append((nu, np.linalg.solve(mm.dynamic_matrix(nu), -1j * nu * 0.5 * D @ X)))

    def predicted(t, which=slice(None)):
        return sum(np.real(np.outer(R, np.exp(1j * nu * t))) for nu, R in lines[which])

    def rate(t):
        return sum(np.real(np.outer(1j * nu * R, np.exp(1j * nu * t))) for nu, R in lines)

    y0 = np.concatenate([predicted(np.zeros(1))[:, 0], rate(np.zeros(1))[:, 0]])
    res = sim.run(0.05, y0=y0, rtol=1e-9, n_out=201)
    assert res.success
    side = predicted(res.t, slice(1, None))
    assert np.max(np.abs(side)) > 1e-3 * np.max(np.abs(predicted(res.t, slice(0, 1))))
    err = res.r - predicted(res.t, slice(0, 1)) - side
    assert np.max(np.abs(err)) < 0.01 * np.max(np.abs(side))


def test_dynamic_unbalance_torsion_coupling_matches_harmonic_balance():
    """I_yz, I_xy with a torsional vibration: the sidebands Omega +- omega of (3.2)_7-_8.

    A harmonic torque at omega on ws1's left wheel makes the rings turn by theta(t); with
    ``Theta = Omega t + theta + Delta`` the rotating moment ``(Omega + theta')^2 g(Theta)``,
    ``g = (I_yz - j I_xy) exp(-j Theta)``, and the mass coupling ``I_y theta''`` on the
    tilt and ``Re[conj(I_y) phi'']`` on the torsion give, to first order in the products
    of inertia, the tilt moment phasors ``(j/2) conj(c) (Omega +- omega)^2 Th (p + j s)``
    (``Th`` the ring's torsion phasor, conjugated for the lower line) and the torsion
    phasors ``(j/2) omega^2 conj(c) (P + j S) t`` at ``Omega +- omega``, with
    ``c = (I_yz - j I_xy) exp(-j Delta)`` (independent first-order harmonic balance, solved
    with H(nu) of the modal model).  Linear contact, vertical model, started on the
    predicted state.  The runs with +T0 and -T0 are halved in their difference, which
    removes the line at Omega and its second-order terms (even in T0); what is left minus
    the line at omega equals the sidebands to 1 % (the rest: second order, I / J = 4e-4;
    measured 0.04 %; without the mass coupling 25 %, without the 2 Omega theta' term 113 %).
    """
    ixy, iyz = 0.003, 0.01
    rings = tuple(dataclasses.replace(r, I_yz=iyz, I_xy=ixy, eccentricity=0.0) if r.kind == "wheel"
                  else dataclasses.replace(r, eccentricity=0.0) for r in BOGIE.wheelset.rings)
    b = dataclasses.replace(BOGIE, wheelset=dataclasses.replace(BOGIE.wheelset, rings=rings))
    mm = ModalModel(b, HARD, v0=75.6, basis_f_max=400.0)
    Om, om, T0 = mm.Omega, 2 * math.pi * 11.0, 4000.0
    ref = "ws1/theta@wheel1"
    R0 = np.linalg.solve(mm.dynamic_matrix(om), T0 * mm.shape(ref))
    dyn = Simulation(mm, hertz="linear", creep="linear", parametric=False, unbalance=True,
                     lateral=False).dynamic_unbalances
    h = np.zeros(mm.N, dtype=complex)
    up, lo = np.zeros(mm.N, dtype=complex), np.zeros(mm.N, dtype=complex)
    for ixy_k, iyz_k, ph, et, ephi, epsi in dyn:
        cc = np.conj((iyz_k - 1j * ixy_k) * np.exp(-1j * ph))
        Th, P, S = et @ R0, ephi @ R0, epsi @ R0
        h += Om ** 2 * cc * (ephi + 1j * epsi)
        up += 0.5j * cc * ((Om + om) ** 2 * Th * (ephi + 1j * epsi) + om ** 2 * (P + 1j * S) * et)
        lo += 0.5j * cc * ((Om - om) ** 2 * np.conj(Th) * (ephi + 1j * epsi)
                           + om ** 2 * (np.conj(P) + 1j * np.conj(S)) * et)
    line_om = [(Om, np.linalg.solve(mm.dynamic_matrix(Om), h))]
    side = [(Om + om, np.linalg.solve(mm.dynamic_matrix(Om + om), up)),
            (Om - om, np.linalg.solve(mm.dynamic_matrix(Om - om), lo))]

    def lines(ls, t, d=0, sign=1.0):
        return sum(np.real(np.outer((1j * nu) ** d * R, np.exp(1j * nu * t))) for nu, R in ls) * sign

    runs = []
    for sg in (1.0, -1.0):
        sim = Simulation(mm, hertz="linear", creep="linear", parametric=False, unbalance=True,
                         lateral=False, force=lambda t, sg=sg: {ref: sg * T0 * math.cos(om * t)})
        z = np.zeros(1)
        odd = [(om, R0)] + side
        y0 = np.concatenate([(lines(odd, z, 0, sg) + lines(line_om, z))[:, 0],
                             (lines(odd, z, 1, sg) + lines(line_om, z, 1))[:, 0]])
        res = sim.run(0.06, y0=y0, rtol=1e-10, n_out=241)
        assert res.success
        runs.append(res)
    t = runs[0].t
    odd_part = 0.5 * (runs[0].r - runs[1].r)
    sb = lines(side, t)
    err = odd_part - lines([(om, R0)], t) - sb
    assert np.max(np.abs(err)) < 0.01 * np.max(np.abs(sb)), np.max(np.abs(err)) / np.max(np.abs(sb))


def test_kinematic_coupling_curving_state_mirror_and_angle_of_attack(modal):
    """With the kinematic coupling the static curving state is mirrored too, and the leading
    and trailing wheelsets differ (angle of attack +-b/R0); the net load is still balanced."""
    out = []
    for sgn in (1.0, -1.0):
        sim = Simulation(modal, kinematic_coupling=True, curve_radius=sgn * 4000.0, cant=0.06)
        y0 = sim.static_state()
        out.append(sim.contact_state(0.0, y0[:sim.N], y0[sim.N:]))
    a, b = out
    swap = [1, 0, 3, 2]
    for k, s in (("Q", 1), ("Fy", -1), ("dy", -1), ("eta", -1)):
        assert np.max(np.abs(a[k] - s * b[k][swap])) < 1e-8 * np.max(np.abs(a[k])), k
    assert abs(a["eta"][0] - a["eta"][2]) > 0.5 * BOGIE.frame.half_wheelbase / 4000.0
    load = (BOGIE.car_body_half_mass + BOGIE.frame.mass) * (75.6 ** 2 / 4000.0 - 9.81 * 0.06 / 1.5)
    assert abs(np.sum(a["Fy"] + a["F_flange"]) + load) < 1e-3 * BOGIE.car_body_half_mass * 9.81


# ---------------------------------------------------------------- the paper's cases (slow)
def _paper_run(v0, R=None, cant=0.0):
    res = bt.System(BOGIE, HARD, v0=v0).simulate(0.6, curve_radius=math.inf if R is None else R,
                                                 cant=cant)
    assert res.success
    return res, res.window(0.3)


@pytest.mark.slow
def test_paper_straight_49_slip_within_30_percent():
    """Straight track, 49.2 m/s: resultant slip <= 0.08 with mean ~0.05 (each +-30 %); L = R."""
    res, m = _paper_run(49.2)
    assert np.max(res.slip[:, m]) == pytest.approx(0.08, rel=0.3)
    assert np.mean(res.slip[:, m]) == pytest.approx(0.05, rel=0.3)
    assert np.max(np.abs(res.slip[0] - res.slip[1])) < 1e-6


@pytest.mark.slow
@pytest.mark.xfail(strict=True, raises=AssertionError, reason="docs/simulation.md: mean 0.045 (spin part 0.040), max 0.062 "
                   "against the paper's 0.075 and 0.13")
def test_paper_straight_75_slip_within_30_percent():
    res, m = _paper_run(75.6)
    assert np.mean(res.slip[:, m]) == pytest.approx(0.075, rel=0.3)
    assert np.max(res.slip[:, m]) == pytest.approx(0.13, rel=0.3)


@pytest.mark.parametrize("track,v0", [("soft", 58.2), ("hard", 75.6)])
def test_paper_straight_slip_double_unbalance_line_predominant(track, v0):
    """Figs. 9, 10: 2 Omega / 2 pi the predominant line of the slip beside Omega / 2 pi and v0 / l_s.

    Holds for the translational resultant (longitudinal and lateral parts, spin left out:
    the magnitude of a creepage oscillating at Omega has its fundamental at 2 Omega);
    docs/model.md, "Resultant slip".
    """
    s = bt.System(BOGIE, bt.presets.track(track), v0=v0)
    res = s.simulate(0.6)
    assert res.success
    f_om = s.Omega / (2 * math.pi)
    lines = res.line_amplitudes("slip_translational", [f_om, 2 * f_om, v0 / 0.6], t_from=0.3)
    assert np.all(lines[:, 1] > 2.0 * lines[:, 0]) and np.all(lines[:, 1] > 2.0 * lines[:, 2]), lines


@pytest.mark.slow
@pytest.mark.parametrize("v0,R,cant,torque", [(75.6, 4000.0, 0.06, 750.0), (49.2, 1800.0, 0.08, 1500.0)])
def test_paper_curve_static_torque_within_25_percent(v0, R, cant, torque):
    """Figs. 11, 12: static axle torque ~750 and ~1500 N m (+-25 %); outer wheels on the flange."""
    res, m = _paper_run(v0, R, cant)
    assert np.all(np.abs(np.mean(res.torque[:, m], axis=1)) == pytest.approx(torque, rel=0.25))
    assert res.flange[[1, 3]][:, m].all() and not res.flange[[0, 2]][:, m].any()


@pytest.mark.slow
@pytest.mark.xfail(strict=True, raises=AssertionError, reason="docs/simulation.md: the outer wheels' slip peaks ~0.25 / ~0.45 "
                   "are not reproduced (max 0.116 / 0.165, steady flange contact)")
@pytest.mark.parametrize("v0,R,cant,peak", [(75.6, 4000.0, 0.06, 0.25), (49.2, 1800.0, 0.08, 0.45)])
def test_paper_curve_outer_wheel_slip_peaks(v0, R, cant, peak):
    res, m = _paper_run(v0, R, cant)
    assert np.max(res.slip[[1, 3]][:, m]) == pytest.approx(peak, rel=0.3)


def test_curving_state_across_the_fillet_entry():
    """The static curving state is found where the fillet entry is not monotone.

    A sharp fillet (a_p = 12 mm, b_p = 2 mm, Delta y_0 = 10.8 mm, all inside the
    documented ranges): at the entry the spin force grows with the contact angle
    faster than the flange force of (2.3), whose stiffness starts from zero, so the
    net lateral stiffness is negative over some tens of micrometres and a Newton
    line search stalls there (it did: "residual 2.3e-05 m").  The state must be the
    balance of (b) and an equilibrium of the right-hand side.
    """
    b = dataclasses.replace(
        BOGIE, wheel=dataclasses.replace(W, a_p=0.011959642864481866, b_p=0.002051157019271989,
                                         y_f=W.y_0 - 0.010774239335651014),
        primary=dataclasses.replace(BOGIE.primary, ky=8761374.240686666, dy=14517.088774591684),
        secondary=dataclasses.replace(BOGIE.secondary, dy=26610.163785517216))
    mm = ModalModel(b, HARD, v0=49.2, lateral=True)
    sim = Simulation(mm, curve_radius=1800.0, cant=0.08, parametric=False, unbalance=False)
    y0 = sim.static_state()
    cs = sim.contact_state(0.0, y0[:sim.N], y0[sim.N:])
    load = (b.car_body_half_mass + b.frame.mass) * (sim.v0 ** 2 / 1800.0 - 9.81 * 0.08 / HARD.rail_spacing)
    assert abs(np.sum(cs["Fy"] + cs["F_flange"]) + load) < 1e-3 * b.car_body_half_mass * 9.81
    assert cs["flange"][[1, 3]].all() and not cs["flange"][[0, 2]].any()
    depth = -sim.zeta[[1, 3]] * cs["dy"][[1, 3]] - (b.wheel.y_f - b.wheel.y_0)
    assert np.all(depth < -5e-5)                  # past the band of negative stiffness
    res = sim.run(0.01, n_out=11)
    assert res.success
    assert np.max(np.abs(res.dy - res.dy[:, :1])) < 1e-7


def test_curve_flange_search_samples_inside_documented_ranges():
    """``scripts/curve_flange_search.py`` (docs/simulation.md, "Curves") samples what it says.

    The corners of the unit cube map to the ends of the stated ranges, every sample
    passes the presets' range checks, and one short run reports the four wheels.
    """
    import importlib.util
    from pathlib import Path

    path = Path(__file__).resolve().parents[2] / "scripts" / "curve_flange_search.py"
    spec = importlib.util.spec_from_file_location("curve_flange_search_script", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    lo, row_lo = mod.sample_bogie(BOGIE, np.zeros(6))
    hi, row_hi = mod.sample_bogie(BOGIE, np.ones(6))
    assert [row_lo[k] for k in ("a_p", "b_p", "dy0", "ky")] == pytest.approx([5e-4, 5e-4, 4e-3, 1e6])
    assert [row_hi[k] for k in ("a_p", "b_p", "dy0", "ky")] == pytest.approx([3e-2, 3e-2, 1.5e-2, 2e7])
    assert (row_lo["primary_dy"], row_lo["secondary_dy"]) == (0.0, 0.0)
    assert (hi.primary.dy, hi.secondary.dy) == pytest.approx((2e4, 1e5))
    assert hi.wheel.y_0 - hi.wheel.y_f == pytest.approx(1.5e-2)
    assert lo.wheelset == BOGIE.wheelset and lo.frame == BOGIE.frame
    for b in (lo, hi):
        bt.System(b, HARD, v0=49.2)             # the presets' parameter checks
    row = mod.run_sample(BOGIE, HARD, "1800", np.full(6, 0.5), 0.02)
    assert row["success"] and len(row["slip_max"]) == 4 and row["flange"][1] == 1.0
