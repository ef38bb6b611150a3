"""Benchmark: modal model (3.13) assembly and the FRF (3.14)-(3.16), hard track.

Prints wall times; run with ``python benchmarks/frf.py``.
"""

import time

import numpy as np

import bogietrack as bt
from bogietrack.verification import FESystemFRF
from bogietrack.analysis import ModalModel


def main():
    b, t = bt.presets.bogie("25ANa"), bt.presets.track("hard")
    t0 = time.perf_counter()
    mm = ModalModel(b, t, basis_f_max=2000.0)
    t1 = time.perf_counter()
    print(f"modal model, basis below 2000 Hz ({mm.n_bending} bending + {mm.n_torsion} torsion): "
          f"{t1 - t0:.2f} s")
    freqs = np.arange(1.0, 1301.0)
    pair = {"ws1/u@wheel1": 1.0, "track/z3R_1": -1.0}
    t0 = time.perf_counter()
    mm.receptance(freqs, pair, [{"ws1/u@wheel1": 1.0}, pair])
    t1 = time.perf_counter()
    print(f"modal FRF, 1300 frequencies: {t1 - t0:.3f} s ({1e3 * (t1 - t0) / 1300:.3f} ms each)")
    fe = FESystemFRF(b, t, h_max=0.05)
    t0 = time.perf_counter()
    fe.receptance(freqs[::26], pair, {"ws1/u@wheel1": 1.0})
    t1 = time.perf_counter()
    print(f"direct FE FRF ({fe.K.shape[0]} DOF), 50 frequencies: {t1 - t0:.2f} s "
          f"({1e3 * (t1 - t0) / 50:.1f} ms each)")


if __name__ == "__main__":
    main()
