"""A polygonal wheel: contact-force response to an N-th order out-of-round wheel.

The leading wheelset's right wheel carries a radial deviation h0 cos(N theta)
(N-th order polygon, `bogietrack.analysis.WheelPolygon`), seen by the contact as the
roughness h(t) = h0 cos(N Omega t).  Prints the excitation frequency, the
contact-force fluctuation of the time simulation and the linear prediction |Q/r| h0
of the FRF, and writes wheel_polygonisation.png into the current directory.  The same
run from the command line: ``bogietrack simulate --v0 55.6 --t-end 0.3 --polygon 20,0.05e-3
--no-parametric --no-unbalance``
(see ``bogietrack simulate --help``).

Run:  python examples/wheel_polygonisation.py [N] [h0_mm] [v0]
"""

import math
import sys

import bogietrack as bt
from bogietrack.analysis import WheelPolygon, frf, roughness_input


def main(order=20, h0=0.05e-3, v0=55.6):
    bogie, track = bt.presets.bogie("25ANa"), bt.presets.track("hard")
    system = bt.System(bogie, track, v0=v0)
    Om = system.Omega
    f_exc = order * Om / (2 * math.pi)

    rough = roughness_input(system, [WheelPolygon(order, h0, wheel="ws1/right")])
    res = system.simulate(0.3, roughness=rough, parametric=False, unbalance=False)
    m = res.t > 0.15
    q = res.Q[1, m]
    lin = frf(system.modal_model(), freqs=[f_exc], wheel="ws1/right").contact_force_per_roughness[0] * h0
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
