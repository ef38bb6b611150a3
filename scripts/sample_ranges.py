"""Sample bogie and track sets inside the plausible ranges and run every analysis on each.

Every analysis must end in a result (strict-JSON ``to_dict()``, no non-finite number
in the result's arrays but those it marks itself -- a reference resonance "not found";
a simulation may end marked failed, with its message) or in a one-line
``ParameterError`` -- never another exception, a hang or a warning.  Each set
starts from the presets (``25ANa`` and in turn ``soft``, ``hard``, ``very_hard``)
and multiplies every positive number with a plausible range by ``exp(u)``, ``u``
uniform in ``[-spread, spread]``, clipped to its range; the axle segments keep
adding up to the axle length (the rings move with it) and the wheel profile
``y_f < y_0 < y_e`` is kept.  The speed is uniform in 20-90 m/s.

Per set it prints one JSON line (each analysis: ``ok``, ``failed: <message>``,
``ParameterError: <message>``, ``HANG`` or ``EXCEPTION: ...``, with its time), then
a count of the outcomes.  Warnings are turned into exceptions.

Run:  python scripts/sample_ranges.py --n 40 --spread 0.3 --seed 2
      python scripts/sample_ranges.py --n 80 --spread 1.0 --seed 6   (about 5 minutes)
"""

import argparse
import collections
import dataclasses
import json
import math
import signal
import time
import warnings

import numpy as np

import bogietrack as bt

KEPT = ("position", "axle_length", "y_e", "y_f", "y_0")     # set by the relations, not sampled
TRACKS = ("soft", "hard", "very_hard")


class Hang(BaseException):
    """An analysis ran past its time limit."""


def _alarm(signum, frame):
    raise Hang()


def perturb(obj, rng, spread):
    """A copy of a parameter dataclass with every sampled number multiplied by ``exp(u)``."""
    if isinstance(obj, tuple):
        return tuple(perturb(o, rng, spread) for o in obj)
    if not dataclasses.is_dataclass(obj):
        return obj
    kw = {}
    for f in dataclasses.fields(obj):
        v = getattr(obj, f.name)
        if dataclasses.is_dataclass(v) or isinstance(v, tuple):
            kw[f.name] = perturb(v, rng, spread)
        elif "plausible" in f.metadata and isinstance(v, float) and math.isfinite(v) and v > 0 \
                and f.name not in KEPT:
            lo, hi = f.metadata["plausible"]
            kw[f.name] = float(min(max(v * math.exp(rng.uniform(-spread, spread)), lo), hi))
    return dataclasses.replace(obj, **kw)


def sample(rng, spread, k):
    """The ``k``-th set: a bogie, a track and a speed."""
    b = perturb(bt.presets.bogie("25ANa"), rng, spread)
    t = perturb(bt.presets.track(TRACKS[k % 3]), rng, spread)
    ws = b.wheelset
    length = sum(s.length for s in ws.segments)
    rings = tuple(dataclasses.replace(r, position=r.position * length / ws.axle_length) for r in ws.rings)
    b = dataclasses.replace(b, wheelset=dataclasses.replace(ws, axle_length=length, rings=rings))
    return b, t, float(rng.uniform(20.0, 90.0))


def nonfinite(obj):
    """Whether a result holds a non-finite number in its arrays or numbers.

    Read from the result's own fields (``to_dict()`` already writes non-finite
    numbers as ``null``, so it cannot show them).
    """
    if dataclasses.is_dataclass(obj):
        return any(nonfinite(getattr(obj, f.name)) for f in dataclasses.fields(obj))
    if isinstance(obj, dict):
        return any(nonfinite(v) for v in obj.values())
    if isinstance(obj, (list, tuple)):
        return any(nonfinite(v) for v in obj)
    if isinstance(obj, np.ndarray) and obj.dtype.kind in "fc":
        return not bool(np.all(np.isfinite(obj)))
    if isinstance(obj, (float, complex, np.floating, np.complexfloating)):
        return not bool(np.isfinite(obj))
    return False


def unexplained_nonfinite(r):
    """:func:`nonfinite` of a result, leaving out the reference resonances that the result
    itself marks ``"not found"`` (NaN by design, ``extra["reference_method"]``)."""
    method = r.extra.get("reference_method") if isinstance(getattr(r, "extra", None), dict) else None
    if method and r.reference_resonances_hz:
        def known(d):
            return {di: {p: [0.0 if m == "not found" else f for f, m in zip(fs, method[di][p])]
                         for p, fs in dd.items()} for di, dd in d.items()}
        r = dataclasses.replace(r, reference_resonances_hz=known(r.reference_resonances_hz),
                                reference_prominence=known(r.reference_prominence))
    return nonfinite(r)


def outcome(call, limit):
    """Run one analysis with a time limit; its outcome as a short string."""
    signal.alarm(limit)
    try:
        r = call()
        json.dumps(r.to_dict(), allow_nan=False)        # strict JSON, as every result promises
        if unexplained_nonfinite(r):
            return "NONFINITE"
        if getattr(r, "success", True) is False:
            return "failed: " + r.message[:100]
        return "ok"
    except bt.ParameterError as exc:
        return "ParameterError: " + str(exc)[:140]
    except Hang:
        return "HANG"
    except Exception as exc:  # noqa: BLE001  anything else is what the search looks for
        return f"EXCEPTION: {type(exc).__name__}: {str(exc)[:140]}"
    finally:
        signal.alarm(0)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--n", type=int, default=40, help="number of sets")
    p.add_argument("--spread", type=float, default=0.5, help="half-width of u (the log factor)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--t-end", type=float, default=0.1, help="simulated time (s)")
    a = p.parse_args(argv)
    rng = np.random.default_rng(a.seed)
    signal.signal(signal.SIGALRM, _alarm)
    count = collections.Counter()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for k in range(a.n):
            b, t, v0 = sample(rng, a.spread, k)
            row = {"set": k, "track_preset": t.name, "v0": round(v0, 2)}
            try:
                s = bt.System(b, t, v0=v0)
            except bt.ParameterError as exc:
                row["System"] = "ParameterError: " + str(exc)[:140]
            else:
                for name, call, limit in (
                        ("modes", s.modes, 120), ("track_receptance", s.track_receptance, 120),
                        ("wheelset_modes", s.wheelset_modes, 120),
                        ("frf", lambda: s.frf(np.array([30.0, 100.0, 500.0])), 120),
                        ("simulate", lambda: s.simulate(a.t_end), 300),
                        ("curve", lambda: s.simulate(a.t_end, curve_radius=-1500.0, cant=0.05), 300)):
                    t0 = time.perf_counter()
                    row[name] = outcome(call, limit)
                    row[name + "_s"] = round(time.perf_counter() - t0, 1)
            for key, val in row.items():
                if isinstance(val, str) and key != "track_preset":
                    count[val.split(":")[0]] += 1
            print(json.dumps(row), flush=True)
    print("outcomes:", dict(sorted(count.items())))
    return 1 if count["EXCEPTION"] or count["HANG"] or count["NONFINITE"] else 0


if __name__ == "__main__":
    raise SystemExit(main())
