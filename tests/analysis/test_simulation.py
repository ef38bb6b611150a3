"""Time simulation of the modal equations (3.13), straight track.

Independent checks: the frequency-domain solution (the time integration started
on the harmonic steady state must stay on it), energy conservation of the
undamped nonlinear (unilateral Hertz) system, the exact static solution of the
assembly with the track frozen at a sleeper position, the left/right symmetry of
the straight track, and the unilateral contact.
"""

import math

import numpy as np
import pytest

import bogietrack as bt
from bogietrack.bogie import BogieModel
from bogietrack.bogie import TrackBlock
from bogietrack.analysis import ModalModel
from bogietrack.analysis import Simulation
from bogietrack.track import DOF_NAMES

BOGIE = bt.presets.bogie("25ANa")
HARD = bt.presets.track("hard")
# the vertical-longitudinal-torsional part (lateral subsystem: tests/test_lateral.py)
VERT = dict(lateral=False)
LINEAR = dict(hertz="linear", creep="linear", parametric=False, unbalance=False, lateral=False)


@pytest.fixture(scope="module")
def modal():
    return ModalModel(BOGIE, HARD, v0=75.6, basis_f_max=1000.0)


def _steady_state(mm, h, omega):
    R = np.linalg.solve(mm.dynamic_matrix(omega), h)
    return R, np.concatenate([R.real, (1j * omega * R).real])


def test_harmonic_force_stays_on_frf_steady_state(modal):
    """Linear limit: integrating from the FRF steady state reproduces Re(R e^{j w t})."""
    f0, F = 83.0, 5e3
    w = 2 * math.pi * f0
    pair = {"ws1/u@wheel1": 1.0, "track/z3R_1": -1.0}
    h = F * modal.combination(pair, "force")
    R, y0 = _steady_state(modal, h, w)
    sim = Simulation(modal, force=lambda t: {"ws1/u@wheel1": F * math.cos(w * t),
                                             "track/z3R_1": -F * math.cos(w * t)}, **LINEAR)
    res = sim.run(0.03, y0=y0, rtol=1e-9, n_out=301)
    assert res.success
    exact = np.real(np.outer(sim.Eu @ R, np.exp(1j * w * res.t)))
    assert np.max(np.abs(res.u - exact)) < 1e-5 * np.max(np.abs(exact))
    q = sim.Q0 + sim.k_c * np.real(np.outer(sim.Erel @ R, np.exp(1j * w * res.t)))
    assert np.max(np.abs(res.Q - q)) < 1e-5 * np.max(np.abs(q - sim.Q0))


def test_unbalance_forces_match_frequency_domain(modal):
    """Unbalance only (linear contact): the response at Omega is the FRF of the rotating forces.

    The forces m eps Omega^2 (sin, cos)(Omega t + Delta) on u, w are the phasors
    (-j, 1) m eps Omega^2 e^{j Delta}; the mass coupling M_u(Omega t) to the
    torsion is second order (relative size ~1e-4), so the bound is 1e-2.
    """
    sim = Simulation(modal, hertz="linear", creep="linear", parametric=False, unbalance=True, lateral=False)
    Om = modal.Omega
    h = np.zeros(modal.N, dtype=complex)
    for me, ph, eu, ew in zip(sim.U_me, sim.U_ph, sim.U_u, sim.U_w):
        h += me * Om ** 2 * np.exp(1j * ph) * (-1j * eu + ew)
    R, y0 = _steady_state(modal, h, Om)
    res = sim.run(0.05, y0=y0, rtol=1e-8, n_out=251)
    exact = np.real(np.outer(sim.Ew @ R, np.exp(1j * Om * res.t)))
    err = np.max(np.abs(res.w - exact)) / np.max(np.abs(exact))
    assert err < 1e-2, err
    ex_u = np.real(np.outer(sim.Eu @ R, np.exp(1j * Om * res.t)))
    assert np.max(np.abs(res.u - ex_u)) / np.max(np.abs(ex_u)) < 1e-2


def test_energy_conserved_undamped_unilateral_hertz():
    """No damping, nonlinear unilateral Hertz, a wheel kicked off the rail: energy is conserved."""
    mm = ModalModel(BOGIE, HARD, v0=75.6, basis_f_max=600.0, creep=False)
    mm.C[:] = 0.0                                     # gyroscopic G kept: it does no work
    sim = Simulation(mm, hertz="nonlinear", creep="none", parametric=False, unbalance=False, lateral=False)
    y0 = np.zeros(2 * mm.N)
    y0[mm.N:] = -0.4 * sim.Eu[1] / np.dot(sim.Eu[1], sim.Eu[1])   # upward kick of 0.4 m/s, wheel 2
    res = sim.run(0.02, y0=y0, rtol=1e-10, n_out=401)
    assert res.success
    assert np.min(res.Q[1]) == 0.0                    # the wheel leaves the rail
    sol_r = res.r
    # velocities from a second run output: recompute with dense sampling of the ODE
    import scipy.integrate
    sol = scipy.integrate.solve_ivp(sim.rhs, (0, 0.02), y0, rtol=1e-10, atol=1e-14,
                                    t_eval=res.t, method="DOP853")
    r, rd = sol.y[:mm.N], sol.y[mm.N:]
    d0, Q0, k = sim.delta0, sim.Q0, sim.k_c
    dl = sim.Erel @ r
    d = np.maximum(d0 + dl, 0.0)
    U = 0.4 * Q0 * d0 * (d / d0) ** 2.5 - 0.4 * Q0 * d0 - Q0 * dl - 0.5 * k * dl ** 2
    E = 0.5 * np.sum(rd ** 2, axis=0) + 0.5 * np.sum(mm.omega_m[:, None] ** 2 * r ** 2, axis=0) \
        + U.sum(axis=0)
    assert np.max(np.abs(E - E[0])) < 1e-6 * E[0]
    assert np.allclose(sol_r, r, rtol=0, atol=1e-6 * np.abs(r).max())


def test_parametric_static_response_matches_exact_assembly():
    """Track frozen at lambda = (1, 0): modal static response vs the exact assembly's D(0)."""
    modal = ModalModel(BOGIE, HARD, v0=75.6, basis_f_max=2000.0)
    sim = Simulation(modal, hertz="linear", creep="linear", parametric=True, unbalance=False, lateral=False)
    a1, a2 = 0.5, -0.5
    nb = modal.n_bending                     # statics: bending only (the torsion has rigid modes)
    K = (np.diag(sim.Kd) + a1 * sim.dK[0] + a2 * sim.dK[1])[:nb, :nb]
    r = np.zeros(modal.N)
    r[:nb] = np.linalg.solve(K, (a1 * sim.fK[0] + a2 * sim.fK[1])[:nb])
    # exact: Delta x = -D_lambda(0)^-1 dK z_static on the track DOFs
    tm = modal.track_model
    iv = tm.vertical_indices()
    _, _, K1 = tm.assemble(1.0, 0.0)
    _, _, Km = tm.mean_matrices()
    names = [DOF_NAMES[i] for i in iv]
    bm = BogieModel(BOGIE, HARD)
    block = TrackBlock(K1[np.ix_(iv, iv)], np.zeros((12, 12)),
                       [names.index(n) for n in ("z3L_1", "z3R_1", "z3L_2", "z3R_2")], names)
    from bogietrack.bogie import bogie_bending_assembly
    asm = bogie_bending_assembly(bm.wheelset, BOGIE, track=block, hertz=bm.hertz)
    rhs = np.zeros(asm.ndof)
    gl = [asm.dof_index(f"track/{n}") for n in names]
    rhs[gl] = -(K1 - Km)[np.ix_(iv, iv)] @ sim.z_static
    x = np.linalg.solve(asm.dynamic_stiffness(0.0), rhs)
    for ref in ("ws1/u@wheel1", "track/z3R_1", "ws2/u@wheel0", "track/z3L_2"):
        exact = x[asm.dof_index(ref)]
        got = modal.shape(ref) @ r
        assert got == pytest.approx(exact, rel=1e-3), ref
    assert abs(x[asm.dof_index("track/z3R_1")]) > 1e-6       # a real effect (micrometres)


def test_straight_track_left_right_symmetry_and_periodicity():
    """Parametric + unbalance excitation, symmetric about the track axis: left = right."""
    sim = bt.System(BOGIE, HARD, v0=75.6).simulation(basis_f_max=600.0)
    res = sim.run(0.06, n_out=601)
    assert res.success
    assert np.allclose(res.Q[0], res.Q[1], rtol=1e-8, atol=1e-6)
    assert np.allclose(res.Q[2], res.Q[3], rtol=1e-8, atol=1e-6)
    assert np.allclose(res.torque[0], -res.torque[1], rtol=1e-6, atol=1e-6)
    assert np.all(res.Q > 0)


def test_parametric_excitation_at_sleeper_frequency():
    """Only the sleeper passing: Q(t) periodic with l_s/v0 once the transient is gone."""
    v0 = 75.6
    mm = ModalModel(BOGIE, HARD, v0=v0, basis_f_max=600.0)
    sim = Simulation(mm, hertz="nonlinear", creep="nonlinear", parametric=True, unbalance=False, lateral=False)
    res = sim.run(0.6, n_out=6001)  # issue 10: the paper-identified hard track rings longer
    T = HARD.sleeper_spacing / v0
    m = res.t > 0.5
    t = res.t[m]
    q = res.Q[1, m]
    q_shift = np.interp(t - T, res.t, res.Q[1])
    assert np.max(np.abs(q - q_shift)) < 2e-2 * (q.max() - q.min())
    spec = np.abs(np.fft.rfft((q - q.mean()) * np.hanning(q.size)))
    f = np.fft.rfftfreq(q.size, t[1] - t[0])
    assert f[np.argmax(spec)] == pytest.approx(v0 / HARD.sleeper_spacing, abs=12.0)


def test_unilateral_contact_with_large_roughness(modal):
    """A 1 mm, 100 Hz roughness lifts the wheels: Q >= 0 and Q = 0 occurs; linear Hertz goes negative."""
    rough = lambda t: np.full(4, 1e-3 * math.sin(2 * math.pi * 100.0 * t))   # noqa: E731
    nl = Simulation(modal, roughness=rough, parametric=False, unbalance=False, lateral=False).run(0.03, n_out=301)
    li = Simulation(modal, roughness=rough, hertz="linear", parametric=False, lateral=False,
                    unbalance=False).run(0.03, n_out=301)
    assert nl.success and li.success
    assert np.min(nl.Q) == 0.0 and np.all(nl.Q >= 0.0)
    assert np.min(li.Q) < 0.0


def test_failed_integration_reports_time_and_keeps_results(modal):
    def force(t):
        return {"ws1/u@wheel1": (np.nan if t > 2e-3 else 0.0)}

    res = Simulation(modal, force=force, parametric=False, unbalance=False, lateral=False).run(0.01, n_out=101)
    assert not res.success
    assert "t = 0.002" in res.message and "non-finite" in res.message
    assert 0 < res.t.size < 101 and res.t[-1] <= 2e-3 + 1e-12
    assert res.Q.shape == (4, res.t.size)


@pytest.mark.parametrize("kwargs,name", [({"hertz": "x"}, "hertz"), ({"creep": "y"}, "creep"),
                                         ({"roughness": 3.0}, "roughness"),
                                         ({"creep_law": "z"}, "creep_law")])
def test_simulation_bad_input(modal, kwargs, name):
    with pytest.raises(bt.ParameterError, match=name):
        Simulation(modal, **kwargs)


def test_run_bad_input(modal):
    sim = Simulation(modal, lateral=False)
    with pytest.raises(bt.ParameterError, match="t_end"):
        sim.run(-1.0)
    with pytest.raises(bt.ParameterError, match="y0"):
        sim.run(0.01, y0=np.zeros(3))


def test_result_save_plot_summary(tmp_path):
    res = bt.System(BOGIE, HARD).simulate(0.02, basis_f_max=400.0)
    d = res.to_dict()
    assert d["success"] and set(d["summary"]) >= {"Q", "torque", "slip"}
    res.save(tmp_path / "s.json")
    res.save(tmp_path / "s.npz")
    res.plot(tmp_path / "s.png")
    assert (tmp_path / "s.png").exists()


def test_cli_simulate_json(capsys):
    import json

    from bogietrack.cli import main

    assert main(["simulate", "--t-end", "0.01", "--basis-fmax", "400", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["success"] is True and d["info"]["track"] == "hard"
    assert d["info"]["v0_m_per_s"] == bt.defaults.V0 and len(d["summary"]["Q"]["mean"]) == 4
    assert main(["simulate", "--track", "nope", "--json"]) == 2
    assert "nope" in capsys.readouterr().err


@pytest.mark.slow
@pytest.mark.parametrize("track,v0", [("soft", 58.2), ("hard", 75.6), ("very_hard", 67.2)])
def test_paper_cases_excitation_lines(track, v0):
    """Figs. 9, 10 (and the very hard case): Q carries the sleeper-passing line v0/l_s and the
    unbalance line Omega/2pi (paper Sec. 4.3); torques oscillate at the unbalance frequency."""
    res = bt.System(BOGIE, bt.presets.track(track), v0=v0).simulate(0.6)
    assert res.success
    s = res.summary(t_from=0.3)
    df = 1.0 / 0.3 + 0.5                                    # FFT resolution of the window
    f_sl = v0 / bt.presets.track(track).sleeper_spacing
    f_un = v0 / BOGIE.wheel.radius / (2 * math.pi)
    for k in range(4):
        lines = s["Q"]["dominant_hz"][k]
        assert min(abs(f - f_sl) for f in lines) < df, (lines, f_sl)
        assert min(abs(f - f_un) for f in lines) < df, (lines, f_un)
        assert min(abs(f - f_un) for f in s["torque"]["dominant_hz"][k]) < df
    assert np.all(s["Q"]["amplitude_percent"] < 40.0) and np.all(res.Q > 0)


@pytest.fixture(scope="module")
def curving():
    sim = bt.System(BOGIE, HARD, v0=75.6).simulation(curve_radius=4000.0, cant=0.06, lateral=False,
                                                     parametric=False, unbalance=False)
    return sim, sim.static_state()


def test_curve_steady_state_load_transfer_and_creep_torque(curving):
    """Steady curving, R0 = 4000 m, cant 0.06 m, 75.6 m/s (Fig. 11's case without excitation).

    Independent closed forms: the load transfer dQ = (2 Q0/g) a_nc h / a and the axle torque
    r0 Fx with Fx from the functional creep law at the static load and creepage
    zeta a/(2 R0) + the wheelset's common shift; the static twist and the suspension's share
    of the couple make the model differ by < 1e-3.
    """
    from bogietrack.contact import fast_creep_forces, hertz

    sim, y0 = curving
    N = sim.N
    cs = sim.contact_state(0.0, y0[:N], y0[N:])
    a_nc = 75.6 ** 2 / 4000.0 - 9.81 * 0.06 / HARD.rail_spacing
    dQ = (2 * BOGIE.static_wheel_load / 9.81) * a_nc * BOGIE.cg_height / HARD.rail_spacing
    assert (cs["Q"][1] - cs["Q"][0]) / 2 == pytest.approx(dQ, rel=1e-3)
    assert cs["Q"][3] > BOGIE.static_wheel_load > cs["Q"][2]          # outer (right) pressed
    h = hertz(cs["Q"], BOGIE.wheel.radius, HARD.rail.head_radius, HARD.rail.E, HARD.rail.nu)
    F = fast_creep_forces(h.a, h.b, cs["Q"], cs["xi"], 0 * cs["xi"], 0 * cs["xi"],
                          HARD.friction_coefficient, HARD.rail.G, HARD.rail.nu)[0]
    assert abs(F[0] + F[1]) < 1e-6 * abs(F[0])                          # forces cancel per axle
    assert np.allclose(cs["Fx"], F, rtol=1e-9)
    assert F[0] > 0 > F[1]                              # the paper: left accelerated, right braked
    torque = sim.Etorque @ y0[:N]
    assert np.allclose(np.abs(torque), BOGIE.wheel.radius * abs(F[0]), rtol=1e-3)
    assert cs["xi"][1] - cs["xi"][0] == pytest.approx(HARD.rail_spacing / 4000.0, rel=1e-12)


def test_curve_steady_state_is_an_equilibrium(curving):
    sim, y0 = curving
    res = sim.run(0.03, y0=y0, n_out=61)
    assert res.success
    assert np.max(np.abs(res.Q - res.Q[:, :1])) < 1e-4 * BOGIE.static_wheel_load
    assert np.max(np.abs(res.torque - res.torque[:, :1])) < 1e-3 * np.abs(res.torque[0, 0])


def test_curve_bad_input(modal):
    with pytest.raises(bt.ParameterError, match="curve_radius"):
        Simulation(modal, curve_radius=0.0)
    with pytest.raises(bt.ParameterError, match="cant"):
        Simulation(modal, curve_radius=1000.0, cant=-0.1)


def test_curve_steady_state_linear_creep_is_an_equilibrium(modal):
    """Same with Kalker's linear creep: the forces F11 v0 zeta a/(2 R0) cancel per wheelset."""
    sim = Simulation(modal, creep="linear", curve_radius=-1800.0, cant=0.08, parametric=False, lateral=False,
                     unbalance=False)
    y0 = sim.static_state()
    res = sim.run(0.02, y0=y0, n_out=41)
    assert res.success
    assert np.max(np.abs(res.Q - res.Q[:, :1])) < 1e-4 * BOGIE.static_wheel_load
    assert res.Q[0, 0] > res.Q[1, 0]                      # right turn: the left wheel is outer
    assert abs(res.Fx[0, 0] + res.Fx[1, 0]) < 1e-6 * abs(res.Fx[0, 0])


def test_roughness_response_matches_frf_contact_force_per_roughness(modal):
    """A harmonic roughness under one wheel (linear contact): the contact-force amplitude in the
    time domain equals |Q/r| of the FRF (bogietrack.frf, same modal basis, no residual) x h0."""
    from bogietrack.analysis import frf

    f0, h0 = 140.0, 20e-6
    w = 2 * math.pi * f0
    sim = Simulation(modal, hertz="linear", creep="linear", parametric=False, unbalance=False, lateral=False,
                     roughness=lambda t: np.array([0.0, h0 * math.cos(w * t), 0.0, 0.0]))
    # steady state: the roughness acts as the generalized force -k_C h Erel[1]
    h = -sim.k_c * h0 * sim.Erel[1]
    R, y0 = _steady_state(modal, h, w)
    res = sim.run(0.02, y0=y0, rtol=1e-9, n_out=201)
    A = np.column_stack([np.cos(w * res.t), np.sin(w * res.t), np.ones_like(res.t)])
    c = np.linalg.lstsq(A, res.Q[1], rcond=None)[0]
    amp = math.hypot(c[0], c[1])
    ref = frf(modal, freqs=[f0], wheel="ws1/right", residual=False).contact_force_per_roughness[0]
    assert amp == pytest.approx(ref * h0, rel=1e-5)


@pytest.mark.parametrize("kernel", ["numpy", "auto"])
def test_run_reports_progress_by_simulated_time(kernel):
    """Both integration paths report the simulated time (at least every 5 % of the run on the
    numpy path, whose solver steps are short), and the numbers do not depend on the reporting."""
    sim = bt.System(BOGIE, HARD, v0=75.6).simulation(basis_f_max=400.0)
    events = []
    res = sim.run(0.05, kernel=kernel, progress=events.append)
    ref = sim.run(0.05, kernel=kernel)
    assert np.array_equal(res.Q, ref.Q) and np.array_equal(res.r, ref.r)
    assert [e["key"] for e in events[:2]] == ["setting up", "integrating"]
    assert events[-1]["key"] == "finished" and events[-1]["done"] == pytest.approx(0.05)
    assert events[-1]["rhs_evaluations"] == res.info["rhs_evaluations"] and events[-1]["success"]
    assert all(e["task"] == "simulate" and e["total"] == 0.05 and e["unit"] == "s" for e in events)
    done = [e["done"] for e in events]
    assert done == sorted(done) and all(isinstance(d, float) for d in done)
    el = [e["elapsed_s"] for e in events]
    assert el == sorted(el)
    ticks = events[2:-1]
    assert ticks and all(e["key"].startswith("t = ") and 0 < e["done"] < 0.05 and e["eta_s"] >= 0
                         for e in ticks)
    if kernel == "numpy":       # one event per 5 % mark passed: 19 marks below the end
        assert np.max(np.diff(done[1:])) < 0.1 * 0.05 and len(ticks) == 19
    compiled = kernel == "auto" and sim.kernel_data() is not None
    assert events[1]["detail"].startswith("compiled" if compiled else "numpy")


def test_progress_must_be_callable():
    s = bt.System(BOGIE, HARD)
    with pytest.raises(bt.ParameterError, match="progress"):
        s.simulate(0.01, basis_f_max=400.0, progress="yes")
    with pytest.raises(bt.ParameterError, match="progress"):
        s.modes(bending_f_max=30.0, progress=1)
    assert "progress" not in bt.System(BOGIE, HARD).simulate(0.004, basis_f_max=300.0,
                                                              progress=lambda e: None).meta["settings"]["run_defaults"]
