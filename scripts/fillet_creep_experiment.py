"""Experiment (not a model option): the lateral creep force blended out in the flange fillet.

Sec. 2 of the paper says that in the fillet "the lateral tangential wheel-rail contact
forces expressed as micro-slip functions are gradually transformed into lateral forces of
the elastic type".  The model keeps the creep force and adds the elastic flange force of
(2.3) (docs/model.md).  This script runs a curve case with the lateral creep force
multiplied by ``1 - w(u)`` in the fillet, ``w = clip(-u / width, 0, 1)`` with ``u`` the
depth into the fillet (``width = 0``: removed at once; ``width < 0``: the model as it is),
to see whether that reading gives the outer wheels' "regular large peaks" of Figs. 11, 12
(docs/simulation.md, "Curves").

Run:  python scripts/fillet_creep_experiment.py 75.6 4000 0.06 0
      python scripts/fillet_creep_experiment.py 49.2 1800 0.08 0      (about a minute each)
      python scripts/fillet_creep_experiment.py 49.2 1800 0.08 -1     (the model as it is)

It wraps two methods of one Simulation instance (numpy right-hand side), so it reads
internals on purpose; nothing in the package depends on it.
"""

import argparse

import numpy as np

import bogietrack as bt
from bogietrack.analysis import Simulation


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("v0", type=float, help="speed (m/s)")
    p.add_argument("radius", type=float, help="curve radius R0 (m), > 0 left curve")
    p.add_argument("cant", type=float, help="cant (m)")
    p.add_argument("width", type=float, help="blend width (m); 0: creep force off in the fillet; < 0: unchanged")
    p.add_argument("--t-end", type=float, default=0.6)
    a = p.parse_args(argv)
    system = bt.System(bt.presets.bogie("25ANa"), bt.presets.track("hard"), v0=a.v0)
    sim = Simulation(system.modal_model(), curve_radius=a.radius, cant=a.cant)
    kinematics, creep_forces = sim._kinematics, sim.contact.creep_forces
    depth = {}

    def kin(sr, sv=None):
        out = kinematics(sr, sv)
        depth["u"] = out[3]
        return out

    def creep(Q, xi, eta, phi):
        out = list(creep_forces(Q, xi, eta, phi))
        u = depth.get("u")
        if u is not None and a.width >= 0:
            w = np.ones_like(u) if a.width == 0 else np.clip(-u / a.width, 0.0, 1.0)
            out[1] = out[1] * (1.0 - np.where(u < 0, w, 0.0))
        return tuple(out)

    sim._kinematics, sim.contact.creep_forces = kin, creep
    res = sim.run(a.t_end, kernel="numpy")
    m = res.window(0.5 * a.t_end)
    print(res.message)
    for k, name in enumerate(bt.defaults.WHEELS):
        q = res.Q[k, m]
        print(f"{name:9s} slip mean {res.slip[k, m].mean():.3f} max {res.slip[k, m].max():.3f}  "
              f"Delta y {1e3 * res.dy[k, m].min():.2f}..{1e3 * res.dy[k, m].max():.2f} mm  "
              f"flange {100 * res.flange[k, m].mean():3.0f} %  Q {q.mean() / 1e3:.1f} +- "
              f"{(q.max() - q.min()) / 2e3:.1f} kN")


if __name__ == "__main__":
    main()
