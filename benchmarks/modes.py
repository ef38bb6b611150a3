"""Benchmark of the natural-vibration analysis (run: python benchmarks/modes.py [--runs N]).

bogietrack runs its own dense work with one BLAS thread (bogietrack.threads), so
no OPENBLAS_NUM_THREADS is needed; the Campbell diagram runs in this process (one
core) unless --workers is given.  Each figure is the minimum (and the median) of
N runs.  The last line is ``bending_s=X campbell_s=Y`` (minima): all bending modes
0-250 Hz with vectors on the hard track at Omega = 120.8 rad/s and the 26-point
Campbell diagram over 0-250 rad/s.
"""

import argparse
import statistics
import time

import numpy as np

from bogietrack import presets
from bogietrack.bogie import BogieModel
from bogietrack.analysis import ModalModel


def _timed(f, runs):
    ts, out = [], None
    for _ in range(runs):
        t = time.perf_counter()
        out = f()
        ts.append(time.perf_counter() - t)
    return min(ts), statistics.median(ts), out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--workers", type=int, default=None, help="Campbell processes (-1: every core)")
    args = ap.parse_args()
    bogie, track = presets.bogie("25ANa"), presets.track("hard")
    bm = BogieModel(bogie, track)
    res = {}
    for Om in (0.0, 120.8):
        lo, med, modes = _timed(lambda: bm.bending(250.0, Omega=Om), args.runs)
        res[Om] = lo
        print(f"all bending modes 0-250 Hz, Omega = {Om:5.1f} rad/s ({len(modes)} modes, "
              f"with vectors and characters): min {lo:6.3f} s, median {med:6.3f} s")
    lo, med, _ = _timed(lambda: bm.bending_roots(250.0, Omega=120.8), args.runs)
    print(f"bending frequencies only 0-250 Hz, Omega = 120.8 rad/s: min {lo:6.3f} s, median {med:6.3f} s")
    Oms = np.linspace(0.0, 250.0, 26)
    kw = {} if args.workers is None else {"workers": args.workers}
    camp, med, cd = _timed(lambda: bm.campbell(Oms, f_max=250.0, **kw), args.runs)
    print(f"Campbell diagram, 26 spins in 0-250 rad/s, 0-250 Hz ({sum(map(len, cd['f_hz']))} roots, "
          f"workers={args.workers}): min {camp:6.2f} s, median {med:6.2f} s")
    lo, med, tb = _timed(lambda: bm.torsion(1300.0), args.runs)
    print(f"torsion 0-1300 Hz (bogie, {len(tb)} modes): min {lo:6.3f} s, median {med:6.3f} s")
    lo, med, mm = _timed(lambda: ModalModel(bogie, track, v0=75.6, basis_f_max=2000.0), args.runs)
    print(f"modal model, basis below 2000 Hz ({mm.n_bending} bending + {mm.n_torsion} torsion "
          f"coordinates): min {lo:6.3f} s, median {med:6.3f} s")
    print(f"bending_s={res[120.8]:.3f} campbell_s={camp:.2f}")


if __name__ == "__main__":
    main()
