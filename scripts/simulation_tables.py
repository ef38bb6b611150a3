"""Measure the whole-model simulation tables of docs/simulation.md on the shipped presets.

Run:  python scripts/simulation_tables.py            (the six cases, about 15 seconds)
      python scripts/simulation_tables.py hard-75.6  (one case)

Each case is ``bt.System(bogie, track, v0).simulate(0.6, curve_radius=R, cant=c)`` with the
lateral subsystem on (the default), evaluated on the window 0.3-0.6 s; wheels ws1 left, ws1
right, ws2 left, ws2 right.  Prints one JSON object per case: slip max / mean per wheel and
the mean magnitudes of its longitudinal, lateral and spin parts, the spectral lines of the
resultant slip (Kalker's ``slip`` and ``slip_translational``) at Omega/2pi, 2 Omega/2pi and
v0/l_s, the Q mean and amplitude (half peak-to-peak), the torque mean and amplitude, the
fraction of the window in flange contact, the flange force and the wheel-rail lateral
displacement.
"""

import json
import math
import sys

import numpy as np

import bogietrack as bt

#: name -> (track, v0 m/s, curve radius m, cant m)
CASES = {
    "hard-75.6": ("hard", 75.6, math.inf, 0.0),
    "hard-49.2": ("hard", 49.2, math.inf, 0.0),
    "hard-R4000": ("hard", 75.6, 4000.0, 0.06),
    "hard-R1800": ("hard", 49.2, 1800.0, 0.08),
    "soft-58.2": ("soft", 58.2, math.inf, 0.0),
    "very_hard-67.2": ("very_hard", 67.2, math.inf, 0.0),
}


def measure(name):
    """The numbers of one case (a dict of lists per wheel, rounded for the tables)."""
    track, v0, R, cant = CASES[name]
    bogie = bt.presets.bogie("25ANa")
    s = bt.System(bogie, bt.presets.track(track), v0=v0)
    res = s.simulate(0.6, curve_radius=R, cant=cant)
    m = res.window(0.3)
    q0 = float(bogie.static_wheel_load)
    f_om = s.Omega / (2 * math.pi)
    freqs = [f_om, 2 * f_om, v0 / s.track.sleeper_spacing]

    def r(a, n=4):
        return [round(float(x), n) for x in np.atleast_1d(a)]

    sm = res.summary(t_from=0.3)
    q, tq = sm["Q"], sm["torque"]
    out = {"case": name, "success": bool(res.success), "message": res.message,
           "slip_max": r(sm["slip"]["max"]), "slip_mean": r(sm["slip"]["mean"]),
           "slip_parts_mean": {k: r(np.abs(getattr(res, k)[:, m]).mean(axis=1))
                               for k in ("slip_x", "slip_y", "slip_spin")},
           "slip_lines_1e-3 (Omega, 2 Omega, v0/l_s)": {
               k: r(1e3 * res.line_amplitudes(k, freqs, t_from=0.3).mean(axis=0), 1)
               for k in ("slip", "slip_translational")},
           "Q_amplitude_over_static": r(q["amplitude"] / q0, 3),
           "Q_mean_kN": r(q["mean"] / 1e3, 1), "Q_amplitude_kN": r(q["amplitude"] / 1e3, 2),
           "torque_mean": r(tq["mean"], 0), "torque_amplitude": r(tq["amplitude"], 0),
           "flange_fraction": r(sm["flange"]["fraction"], 3),
           "flange_force_kN": r(sm["F_flange"]["mean"] / 1e3, 1),
           "dy_mm": r(1e3 * sm["dy"]["mean"], 1)}
    return out


def main(argv=None):
    names = (sys.argv[1:] if argv is None else argv) or list(CASES)
    for n in names:
        if n not in CASES:
            print(f"unknown case {n!r}; one of {', '.join(CASES)}", file=sys.stderr)
            return 2
        print(json.dumps(measure(n)), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
