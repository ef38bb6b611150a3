"""A polygonal wheel: contact-force response to an N-th order out-of-round wheel.

The leading wheelset's right wheel carries a radial deviation h0 cos(N theta)
(N-th order polygon), seen by the contact as the roughness h(t) = h0 cos(N Omega t).
Prints the excitation frequency, the contact-force fluctuation of the time
simulation and the linear prediction |Q/r| h0 of the FRF, and writes
wheel_polygonisation.png.

Run:  OPENBLAS_NUM_THREADS=1 python examples/wheel_polygonisation.py [N] [h0_mm] [v0]
"""

import math
import sys

import numpy as np

import bogietrack as bt
from bogietrack.analysis import frf


def main(order=20, h0=0.05e-3, v0=55.6):
    bogie, track = bt.presets.bogie("25ANa"), bt.presets.track("hard")
    system = bt.System(bogie, track, v0=v0)
    Om = system.Omega
    f_exc = order * Om / (2 * math.pi)

    def rough(t):
        return np.array([0.0, h0 * math.cos(order * Om * t), 0.0, 0.0])

    sim = system.simulation(roughness=rough, parametric=False, unbalance=False)
    res = sim.run(0.3)
    m = res.t > 0.15
    q = res.Q[1, m]
    lin = frf(sim.modal, freqs=[f_exc], wheel="ws1/right").contact_force_per_roughness[0] * h0
    print(f"{order}th-order polygon, h0 = {1e3 * h0:g} mm, v0 = {v0:g} m/s: excitation {f_exc:.1f} Hz")
    print(f"contact force ws1 right: mean {q.mean() / 1e3:.2f} kN, min {q.min() / 1e3:.2f} kN, "
          f"max {q.max() / 1e3:.2f} kN; amplitude {(q.max() - q.min()) / 2e3:.2f} kN "
          f"(linear FRF prediction {lin / 1e3:.2f} kN)")
    res.plot("wheel_polygonisation.png", wheels=(1, 3), t_from=0.25)
    print("figure written to wheel_polygonisation.png")


if __name__ == "__main__":
    args = [float(a) for a in sys.argv[1:]]
    main(int(args[0]) if args else 20, (args[1] * 1e-3) if len(args) > 1 else 0.05e-3,
         args[2] if len(args) > 2 else 55.6)
