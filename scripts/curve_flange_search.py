"""Search over the flange fillet and the lateral suspension: do the outer wheels' slips peak?

Figs. 11 and 12 of the paper show the outer (right) wheels' resultant slip with "quite
regular successive large peaks" reaching ≈ 0.25 (R0 = 4000 m, cant 0.06 m, 75.6 m/s)
and ≈ 0.45 (R0 = 1800 m, cant 0.08 m, 49.2 m/s), which the paper attributes to a
stick–slip-like lateral interaction.  With the preset values the outer wheels run in
steady flange contact (docs/simulation.md, "Curves").  The parameters that shape that
contact and that the paper does not publish are the fillet of (2.3) (``a_p``, ``b_p``
and its start ``Delta y_0 = y_0 - y_f``) and the lateral suspension (primary ``ky``,
``dy``; secondary ``dy``).  This script samples them (scrambled Sobol points, fixed seed,
log scale for the lengths and the stiffness) and runs the whole model on the hard track
for each point.

Ranges: ``a_p``, ``b_p`` 0.5-30 mm and ``Delta y_0`` 4-15 mm (EN 13715 treads and
fillets on a 1435 mm gauge; inside the documented ranges of ``WheelProfile``),
primary ``ky`` 1-20 MN/m, primary ``dy`` 0-20 kN s/m, secondary ``dy`` 0-100 kN s/m
(Iwnicki, Handbook of Railway Vehicle Dynamics, ch. 4; inside the ``Suspension`` ranges).

Per run it prints one JSON line (the sample, the slip maxima and means of the four
wheels in the window, the fraction of the window in flange contact and the range of
``Delta y``), then a summary.

Run:  python scripts/curve_flange_search.py 4000 --n 128      (about 4 minutes)
      python scripts/curve_flange_search.py 1800 --n 128
"""

import argparse
import dataclasses
import json

import numpy as np
from scipy.stats import qmc

import bogietrack as bt

CASES = {"4000": (75.6, 4000.0, 0.06), "1800": (49.2, 1800.0, 0.08)}
# a_p, b_p, Delta y_0 (m), primary ky (N/m): log scale; primary dy, secondary dy (N s/m): linear
LOG_LOW = np.log([5e-4, 5e-4, 4e-3, 1e6])
LOG_HIGH = np.log([3e-2, 3e-2, 1.5e-2, 2e7])
DAMPER_HIGH = (2e4, 1e5)


def sample_bogie(base, x):
    """The bogie of one sample ``x`` in the unit cube [0, 1)^6."""
    a_p, b_p, dy0, ky = np.exp(LOG_LOW + x[:4] * (LOG_HIGH - LOG_LOW))
    w = dataclasses.replace(base.wheel, a_p=float(a_p), b_p=float(b_p), y_f=base.wheel.y_0 - float(dy0))
    p = dataclasses.replace(base.primary, ky=float(ky), dy=DAMPER_HIGH[0] * float(x[4]))
    s = dataclasses.replace(base.secondary, dy=DAMPER_HIGH[1] * float(x[5]))
    return dataclasses.replace(base, wheel=w, primary=p, secondary=s), dict(
        a_p=float(a_p), b_p=float(b_p), dy0=float(dy0), ky=float(ky), primary_dy=p.dy, secondary_dy=s.dy)


def run_sample(base, track, case, x, t_end):
    """Simulate one sample; the window is the second half of the run."""
    v0, radius, cant = CASES[case]
    bogie, row = sample_bogie(base, x)
    res = bt.System(bogie, track, v0=v0).simulate(t_end, curve_radius=radius, cant=cant)
    m = res.window(0.5 * t_end)
    row.update(success=bool(res.success),
               slip_max=[float(v) for v in res.slip[:, m].max(axis=1)],
               slip_mean=[float(v) for v in res.slip[:, m].mean(axis=1)],
               flange=[float(v) for v in res.flange[:, m].mean(axis=1)],
               dy_range_mm=[float(v) for v in 1e3 * np.ptp(res.dy[:, m], axis=1)])
    return row


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("case", choices=sorted(CASES), help="curve radius of the paper's case (m)")
    p.add_argument("--n", type=int, default=128, help="number of samples (a power of 2)")
    p.add_argument("--t-end", type=float, default=0.6, help="simulated time per run (s)")
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args(argv)
    base, track = bt.presets.bogie("25ANa"), bt.presets.track("hard")
    rows = []
    for x in qmc.Sobol(6, seed=a.seed).random(a.n):
        row = run_sample(base, track, a.case, x, a.t_end)
        rows.append(row)
        print(json.dumps(row), flush=True)
    outer = [1, 3]                      # left curve: the right wheels are outer
    ok = [r for r in rows if r["success"]]
    smax = [max(r["slip_max"][k] for k in outer) for r in ok]
    best = ok[int(np.argmax(smax))] if ok else None
    print(f"case R0 = {a.case} m: {len(ok)} of {len(rows)} runs succeeded")
    if best is not None:
        print(f"  outer wheels in flange contact: {min(min(r['flange'][k] for k in outer) for r in ok):.0%}"
              f" of the window at least; inner wheels: {max(max(r['flange'][k] for k in (0, 2)) for r in ok):.0%}"
              " at most")
        print(f"  largest Delta y range in the window: {max(max(r['dy_range_mm']) for r in ok):.3f} mm")
        print(f"  largest outer-wheel slip: {max(smax):.3f} (mean {max(best['slip_mean'][k] for k in outer):.3f})"
              f" at a_p = {1e3 * best['a_p']:.2f} mm, b_p = {1e3 * best['b_p']:.2f} mm,"
              f" Delta y_0 = {1e3 * best['dy0']:.2f} mm")


if __name__ == "__main__":
    main()
