"""Benchmark: the time simulation (3.13), one right-hand-side evaluation and one simulated second.

* one RHS evaluation of the numpy reference path (whole model, its variants) and the
  share of the fast creep law in it (issue "contact": well under 10 %);
* the compiled path of the extra ``bogietrack[fast]`` (numba): one RHS evaluation and
  the share of its parts (switches of the kernel);
* one simulated second of the whole model (lateral subsystem on) on the hard track at
  75.6 m/s with ``solve_ivp`` driving: the compiled path (RK45 steps compiled) against
  the numpy path with RK45 in the same run, the largest difference of Q(t) between
  them, and between the default accuracy (rtol 1e-6) and a tight run (rtol 1e-9).

``--sizes`` adds the cost per simulated second against the number of modal
coordinates (basis_f_max 600/1000/1300/2000 Hz), ``--methods`` the integrators and
tolerances against the tight run, ``--parts`` the statement groups of the numpy RHS.  The last line is
``wall_s_per_sim_s=X baseline_wall_s_per_sim_s=Y n_coordinates=N``.

Run with ``OPENBLAS_NUM_THREADS=1 python benchmarks/simulate.py [--sizes] [--methods] [--parts]``.
"""

import sys
import time

import numpy as np

import bogietrack as bt


def _per_call(fn, n, repeat=5):
    fn()
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(n):
            fn()
        best = min(best, (time.perf_counter() - t0) / n)
    return best


def _run(sim, t_end, repeat=1, **kw):
    best, res = np.inf, None
    for _ in range(repeat):
        t0 = time.perf_counter()
        res = sim.run(t_end, **kw)
        best = min(best, time.perf_counter() - t0)
    return best / t_end, res


def _kernel_parts(sim, n=2000):
    """Cost of the compiled RHS with parts switched off (min of repeats), in us."""
    import numba

    rhs = bt.analysis.Simulation.compiled_kernels()[0]

    @numba.njit
    def loop(n, y, h, P, out):
        for i in range(n):
            rhs(0.0123 + 1e-9 * i, y, h, P, out)

    P = sim.kernel_data()
    y = sim.static_state() + 1e-7
    out, h = np.empty_like(y), np.zeros(4)
    res = {}
    for name, off in (("whole", ()), ("without unbalance", (5,)), ("without parametric track", (4,)),
                      ("without both", (4, 5))):
        ints = P[0].copy()
        for k in off:
            ints[k] = 0
        Q = (ints, P[1], P[2])
        res[name] = 1e6 * _per_call(lambda: loop(n, y, h, Q, out), 1, repeat=30) / n
    return res


def _numpy_parts(sim, t=0.0123):
    """Each statement group of the numpy ``Simulation.rhs`` timed alone on one state (us).

    Mirrors the statements of ``rhs`` (it reads the simulation's internal arrays, as a
    line profile would).
    """
    from scipy.linalg.lapack import dposv

    s, N = sim, sim.N
    rng = np.random.default_rng(0)
    y = s.static_state() + np.concatenate([1e-6 * rng.standard_normal(N), 1e-4 * rng.standard_normal(N)])
    r, rd = y[:N], y[N:]
    sr, sv = s._Sr @ r, s._Sv @ rd
    Q = s._normal_force(t, sr[:4])
    xi, eta, phi, u = s._kinematics(sr, sv)
    a1, a2 = 0.1, -0.2
    M = s._eye + a1 * s.dM[0] + a2 * s.dM[1]
    coef = np.zeros(s._ng)

    def param_f():
        f = np.zeros(N)
        f -= a1 * (s.dD[0] @ rd + s.dK[0] @ r) + a2 * (s.dD[1] @ rd + s.dK[1] @ r)
        f += a1 * s.fK[0] + a2 * s.fK[1]

    def unb():
        ang = s.Omega * t + sr[s._ir:] + s.U_ph
        sn, c = np.sin(ang), np.cos(ang)
        P = ((s.U_me * c) @ s._UuUt - (s.U_me * sn) @ s._UwUt).reshape(N, N)
        return M + P + P.T

    M2 = unb()
    parts = {
        "sensing (Sr r, Sv r')": lambda: (s._Sr @ r, s._Sv @ rd),
        "Hertz law": lambda: s._normal_force(t, sr[:4]),
        "creepages and spin": lambda: s._kinematics(sr, sv),
        "creep law (4 wheels)": lambda: s.contact.creep_forces(Q, xi, eta, phi),
        "flange": lambda: s._flange(Q, u),
        "modal stiffness and damping": lambda: s.f_const - s.Kd * r - s.C_nc @ rd,
        "parametric track forces (dD, dK, fK)": param_f,
        "parametric track mass M(t)": lambda: s._eye + a1 * s.dM[0] + a2 * s.dM[1],
        "unbalance mass coupling P + P^T": unb,
        "generalized forces coef @ G": lambda: coef @ s._G,
        "dense solve of M(t) (dposv)": lambda: dposv(M2, rd),
    }
    whole = _per_call(lambda: s.rhs(t, y), 300, repeat=7)
    out = {k: _per_call(fn, 300, repeat=7) for k, fn in parts.items()}
    return whole, out


def main(argv):
    b, t = bt.presets.bogie("25ANa"), bt.presets.track("hard")
    system = bt.System(b, t, v0=75.6)
    t0 = time.perf_counter()
    sim = system.simulation(basis_f_max=2000.0)
    print(f"set-up (modal basis below 2000 Hz, {sim.N} coordinates, lateral included): "
          f"{time.perf_counter() - t0:.2f} s")
    rng = np.random.default_rng(0)
    y = np.concatenate([1e-5 * rng.standard_normal(sim.N), 1e-3 * rng.standard_normal(sim.N)])
    n = 2000
    rhs = _per_call(lambda: sim.rhs(0.0123, y), n)
    Q = np.full(4, b.static_wheel_load) * (1 + 0.1 * rng.standard_normal(4))
    xi = 1e-4 * rng.standard_normal(4)
    eta = 1e-4 * rng.standard_normal(4)
    phi = 0.05 * rng.standard_normal(4)
    print(f"one RHS evaluation, numpy path, whole model (Hertz, creep with spin, lateral, flange, "
          f"parametric track, unbalance): {1e6 * rhs:.1f} us")
    for name in ("strip", "polach", "she"):
        c = bt.contact.WheelRailContact(b.wheel.radius, t.rail.head_radius, t.rail.E, t.rail.nu,
                                        t.friction_coefficient, G=t.rail.G, method=name)
        law = _per_call(lambda: c.creep_forces(Q, xi, eta, phi), n)
        how = ""
        if name == "strip":
            how = " (compiled kernel, bogietrack[fast])" if c.kernel else " (float path, numba absent)"
        print(f"creep law {name!r}{how}, four wheels (xi, eta, phi): {1e6 * law:.1f} us = "
              f"{100 * law / rhs:.1f} % of one RHS evaluation")
        if name == "strip" and c.kernel:
            law = _per_call(lambda: c.strip_few(Q, xi, eta, phi), n)
            print(f"creep law 'strip' without numba (float path): {1e6 * law:.1f} us = "
                  f"{100 * law / rhs:.1f} % of one RHS evaluation")
    for name, opts in (("vertical-only model (lateral=False)", {"lateral": False}),
                       ("without unbalance", {"unbalance": False}),
                       ("without parametric track", {"parametric": False}),
                       ("linear contact, no parametric, no unbalance",
                        {"hertz": "linear", "creep": "linear", "parametric": False, "unbalance": False})):
        s2 = system.simulation(basis_f_max=2000.0, **opts)
        y2 = y if s2.N == sim.N else np.concatenate([1e-5 * rng.standard_normal(s2.N),
                                                      1e-3 * rng.standard_normal(s2.N)])
        print(f"  RHS {name}: {1e6 * _per_call(lambda: s2.rhs(0.0123, y2), n):.1f} us")
    if "--parts" in argv:
        whole, parts = _numpy_parts(sim)
        print(f"numpy RHS by statement groups (each timed alone), whole {1e6 * whole:.0f} us:")
        for k, v in parts.items():
            print(f"| {k} | {1e6 * v:.0f} us | {100 * v / whole:.0f} % |")
        rest = whole - sum(parts.values())
        print(f"| the rest (Python statements, temporaries, checks) | {1e6 * rest:.0f} us | "
              f"{100 * rest / whole:.0f} % |")
    fast = sim.kernel_data() is not None
    if fast:
        one = _per_call(lambda: sim.rhs_compiled(0.0123, y), n)
        print(f"one RHS evaluation, compiled path (called from Python): {1e6 * one:.1f} us")
        parts = _kernel_parts(sim)
        w = parts["whole"]
        print("compiled RHS inside the compiled solver: " + ", ".join(
            f"{k} {v:.1f} us" for k, v in parts.items()))
        c = sim.contact
        law = bt.contact.strip_contact_kernel()
        import numba

        @numba.njit
        def four(n, rows, lx, ly, ls, mu, ks, km):
            s = 0.0
            for i in range(n):
                for k in range(4):
                    s += law(1e5 * (1 + 0.01 * k), 1e-4 * (1 + 1e-9 * i), 2e-4, 0.05, rows, lx, ly,
                             ls, mu, ks, km)[0]
            return s

        cl = 1e6 * _per_call(lambda: four(n, *c.strip_arguments), 1, repeat=30) / n
        print(f"  shares of one compiled RHS: creep law (4 wheels) {100 * cl / w:.0f} %, "
              f"unbalance (forces, mass coupling) {100 * (w - parts['without unbalance']) / w:.0f} %, "
              f"parametric track (stiffness, damping, mass) "
              f"{100 * (w - parts['without parametric track']) / w:.0f} %, rest (sensing, contact, "
              f"modal damping, generalized forces) {100 * (parts['without both'] - cl) / w:.0f} %")
    else:
        print("compiled path not available (numba missing or disabled): the numpy path is used")
    # one simulated second, whole model, vertical-only for comparison
    base, ref = _run(sim, 1.0, kernel="numpy")
    print(f"whole model ({sim.N} coordinates), numpy path, RK45 rtol 1e-6, 1 s from the static "
          f"state: {base:.1f} s wall per simulated second, {ref.info['rhs_evaluations']} RHS "
          f"evaluations")
    sv = system.simulation(basis_f_max=2000.0, lateral=False)
    vb, rv = _run(sv, 1.0, kernel="numpy")
    print(f"vertical-only model ({sv.N} coordinates), numpy path: {vb:.1f} s per simulated second, "
          f"{rv.info['rhs_evaluations']} RHS evaluations")
    wall, res = _run(sim, 1.0, repeat=3)
    print(f"whole model, default path ({'compiled' if fast else 'numpy'}), RK45 rtol 1e-6: "
          f"{wall:.3f} s wall per simulated second (min of 3), {res.info['rhs_evaluations']} RHS "
          f"evaluations")
    if fast:
        vw, _ = _run(sv, 1.0, repeat=3)
        print(f"vertical-only model, compiled path: {vw:.3f} s per simulated second")
    dq = np.max(np.abs(res.Q - ref.Q))
    print(f"max |Q_fast - Q_reference| over 1 s: {dq:.3g} N (static wheel load {sim.Q0:.0f} N)")
    _, tight = _run(sim, 1.0, rtol=1e-9)
    dt = np.max(np.abs(res.Q - tight.Q))
    print(f"max |Q(rtol 1e-6) - Q(rtol 1e-9)| over 1 s: {dt:.3g} N; slip: "
          f"{np.max(np.abs(res.slip - tight.slip)):.3g}; tight run {tight.info['rhs_evaluations']} "
          f"RHS evaluations")
    if "--methods" in argv:
        print("method, rtol, s per simulated second (0.2 s run), RHS evaluations per s, "
              "max |dQ| and |d slip| against rtol 1e-9 (0.2 s)")
        _, tr = _run(sim, 0.2, rtol=1e-9)
        for m, rt in (("RK45", 1e-5), ("RK45", 1e-6), ("RK45", 1e-7), ("DOP853", 1e-6),
                      ("RK23", 1e-6), ("LSODA", 1e-6)):
            wm, rm = _run(sim, 0.2, method=m, rtol=rt)
            print(f"| {m} | {rt:g} | {wm:.2f} | {rm.info['rhs_evaluations'] / 0.2:.0f} | "
                  f"{np.max(np.abs(rm.Q - tr.Q)):.3g} N | {np.max(np.abs(rm.slip - tr.slip)):.2g} |")
    if "--sizes" in argv:
        print("basis_f_max, coordinates, compiled s per simulated second (0.2 s run), numpy s per "
              "simulated second (0.05 s run), compiled RHS evaluations per s")
        for fb in (600.0, 1000.0, 1300.0, 2000.0):
            s4 = system.simulation(basis_f_max=fb)
            wf, rf = _run(s4, 0.2, repeat=2)
            wn, _ = _run(s4, 0.05, kernel="numpy")
            print(f"| {fb:.0f} | {s4.N} | {wf:.3f} | {wn:.1f} | {rf.info['rhs_evaluations'] / 0.2:.0f} |")
    print(f"wall_s_per_sim_s={wall:.3f} baseline_wall_s_per_sim_s={base:.2f} n_coordinates={sim.N}")


if __name__ == "__main__":
    main(sys.argv[1:])
