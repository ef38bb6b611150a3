"""Defaults of every analysis, in one place.

Every default value used by :class:`bogietrack.System`, the analyses and the
command line is defined here once (SI units; frequencies in Hz, spin in rad/s).
"""

from __future__ import annotations

__all__ = ["V0", "BENDING_F_MAX", "TORSION_F_MAX", "BASIS_F_MAX", "FRF_F_MIN", "FRF_F_MAX",
           "FRF_DF", "FRF_WHEEL", "WHEELS", "WHEEL_RINGS", "CAMPBELL_SPIN_MAX", "CAMPBELL_POINTS",
           "T_END", "OUTPUT_INTERVAL", "RECEPTANCE_F_MIN", "RECEPTANCE_F_MAX", "RECEPTANCE_POINTS", "PAPER_SPIN"]

#: Train speed v0 (m/s): the design speed of 200 km/h, rounded as in the paper's
#: examples to 55.6 m/s; the wheelset spin is Omega = v0 / r0 (120.87 rad/s for r0 = 0.46 m).
V0 = 55.6

#: Upper end of the bending natural-mode search (Hz), Sec. 4.1 (Fig. 6: 0-250 Hz).
BENDING_F_MAX = 250.0
#: Upper end of the torsion natural-mode search (Hz), Sec. 4.1 (Fig. 7: 0-1300 Hz).
TORSION_F_MAX = 1300.0
#: Modal basis of (3.10)-(3.13): every bending and torsion mode below this (Hz).
#: 2000 Hz keeps the rail-on-pad modes at 1.3-1.8 kHz that the 0-1300 Hz response
#: needs (docs/model.md, "Modal basis").
BASIS_F_MAX = 2000.0

#: Lowest frequency of the FRF grid (Hz); the grid is FRF_F_MIN, FRF_F_MIN + FRF_DF,
#: ..., FRF_F_MAX (Fig. 8).
FRF_F_MIN = 1.0
#: Highest frequency of the FRF grid (Hz), the paper's 1300 Hz.
FRF_F_MAX = 1300.0
#: Step of the FRF grid (Hz).
FRF_DF = 1.0

#: The four wheels, in the order of every per-wheel array: wheelset 1 (leading)
#: left and right, wheelset 2 left and right.  Used by every result, the JSON and
#: the plots.
WHEELS = ("ws1/left", "ws1/right", "ws2/left", "ws2/right")
#: The wheel ring of the wheelset model under each name (ring 0 is the left wheel).
WHEEL_RINGS = {"ws1/left": "ws1/wheel0", "ws1/right": "ws1/wheel1",
               "ws2/left": "ws2/wheel0", "ws2/right": "ws2/wheel1"}
#: Excited wheel of the FRF (Sec. 4.2): the right wheel of the leading wheelset.
FRF_WHEEL = "ws1/right"

#: Highest spin of the Campbell diagram (rad/s).
CAMPBELL_SPIN_MAX = 250.0
#: Number of spins of the Campbell diagram, from 0 to :data:`CAMPBELL_SPIN_MAX`.
CAMPBELL_POINTS = 11

#: End time of a simulation (s) when none is given.
T_END = 0.5

#: Spacing of a simulation's output times (s) when no number of them is given.
OUTPUT_INTERVAL = 1e-4

#: Lowest frequency of the track receptance grid (Hz), Figs. 2, 3, 5.
RECEPTANCE_F_MIN = 2.0
#: Highest frequency of the track receptance grid (Hz).
RECEPTANCE_F_MAX = 1300.0
#: Number of points of the track receptance grid, from RECEPTANCE_F_MIN to RECEPTANCE_F_MAX.
RECEPTANCE_POINTS = 650

#: Wheelset spin (rad/s) of the paper's natural frequencies f1-f12 (Sec. 4.1, hard
#: track), the target of the bogie identification.
PAPER_SPIN = 120.8
