"""Benchmark: one right-hand-side evaluation of the time simulation (3.13), and the
share of the fast creep law in it (issue "contact": the fast law must cost well
under 10 % of one RHS evaluation).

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
    print(f"set-up (modal basis below 2000 Hz, {sim.N} coordinates): {time.perf_counter() - t0:.2f} s")
    rng = np.random.default_rng(0)
    y = np.concatenate([1e-5 * rng.standard_normal(sim.N), 1e-3 * rng.standard_normal(sim.N)])
    n = 5000
    rhs = _per_call(lambda: sim.rhs(0.0123, y), n)
    Q = np.full(4, b.static_wheel_load) * (1 + 0.1 * rng.standard_normal(4))
    xi = 1e-4 * rng.standard_normal(4)
    eta = 1e-4 * rng.standard_normal(4)
    phi = 0.05 * rng.standard_normal(4)
    print(f"one RHS evaluation (Hertz, creep, parametric track, unbalance): {1e6 * rhs:.1f} us")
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
    for name, opts in (("without unbalance", {"unbalance": False}),
                       ("without parametric track", {"parametric": False}),
                       ("linear contact, no parametric, no unbalance",
                        {"hertz": "linear", "creep": "linear", "parametric": False, "unbalance": False})):
        s2 = system.simulation(basis_f_max=2000.0, **opts)
        print(f"  RHS {name}: {1e6 * _per_call(lambda: s2.rhs(0.0123, y), n):.1f} us")
    t0 = time.perf_counter()
    res = sim.run(0.1)
    el = time.perf_counter() - t0
    print(f"0.1 s of simulated time (RK45, rtol 1e-6): {el:.2f} s wall, "
          f"{res.info['rhs_evaluations']} RHS evaluations ({1e6 * el / res.info['rhs_evaluations']:.0f} us each "
          "including the solver)")


if __name__ == "__main__":
    main()
