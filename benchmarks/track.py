"""Benchmark of the track model: prints its figures (run: python benchmarks/track.py)."""

import time

import numpy as np

from bogietrack.track import reference
from bogietrack import presets
from bogietrack.track import TrackModel


def timeit(fn, n):
    fn()
    t = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t) / n


def main():
    trk = presets.track("hard")
    tm = TrackModel(trk, half_wheelbase=1.25, v0=55.6)
    f = np.linspace(1, 1300, 650)
    print(f"TrackModel.matrices(t) (26 x 26, (2.2)):        {timeit(lambda: tm.matrices(1e-3), 200) * 1e6:9.1f} us")
    print(f"cushion receptance, 650 frequencies:            {timeit(lambda: tm.receptance(f), 20) * 1e3:9.2f} ms")
    for d in ("vertical", "lateral"):
        t = timeit(lambda: reference.receptance(trk.rail, trk.support, 0.6, f, direction=d), 3)
        print(f"reference receptance, {d:<8}, 650 frequencies: {t * 1e3:9.1f} ms")
    t = timeit(lambda: reference.resonances(trk.rail, trk.support, 0.6, direction="vertical"), 2)
    print(f"reference resonances (vertical, both positions): {t * 1e3:9.1f} ms")


if __name__ == "__main__":
    main()
