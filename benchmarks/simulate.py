"""Benchmark: one right-hand-side evaluation of the time simulation (3.13), and the
share of the fast creep law in it (issue "contact": the fast law must cost well
under 10 % of one RHS evaluation); the whole model (lateral subsystem, spin, flange)
against the vertical-longitudinal-torsional one: one RHS evaluation and one
simulated second, in the same run.

Run with ``OPENBLAS_NUM_THREADS=1 python benchmarks/simulate.py``.
"""

import time

import numpy as np

import bogietrack as bt


def _per_call(fn, n):
    fn()
    t0 = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t0) / n


def main():
    b, t = bt.presets.bogie("25ANa"), bt.presets.track("hard")
    system = bt.System(b, t, v0=75.6)
    t0 = time.perf_counter()
    sim = system.simulation(basis_f_max=2000.0)
    print(f"set-up (modal basis below 2000 Hz, {sim.N} coordinates, lateral included): "
          f"{time.perf_counter() - t0:.2f} s")
    rng = np.random.default_rng(0)
    y = np.concatenate([1e-5 * rng.standard_normal(sim.N), 1e-3 * rng.standard_normal(sim.N)])
    n = 5000
    rhs = _per_call(lambda: sim.rhs(0.0123, y), n)
    Q = np.full(4, b.static_wheel_load) * (1 + 0.1 * rng.standard_normal(4))
    xi = 1e-4 * rng.standard_normal(4)
    eta = 1e-4 * rng.standard_normal(4)
    phi = 0.05 * rng.standard_normal(4)
    print(f"one RHS evaluation, whole model (Hertz, creep with spin, lateral, flange, parametric "
          f"track, unbalance): {1e6 * rhs:.1f} us")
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
    for name, s3 in (("whole model", sim), ("vertical-only model", system.simulation(basis_f_max=2000.0,
                                                                                   lateral=False))):
        y3 = np.concatenate([1e-5 * rng.standard_normal(s3.N), 1e-3 * rng.standard_normal(s3.N)])
        one = _per_call(lambda: s3.rhs(0.0123, y3), n)
        t0 = time.perf_counter()
        res = s3.run(1.0)
        el = time.perf_counter() - t0
        print(f"{name} ({s3.N} coordinates): one RHS evaluation {1e6 * one:.1f} us; one simulated "
              f"second (RK45, rtol 1e-6, from the static state): {el:.1f} s wall, "
              f"{res.info['rhs_evaluations']} RHS evaluations "
              f"({1e6 * el / res.info['rhs_evaluations']:.0f} us each including the solver)")


if __name__ == "__main__":
    main()
