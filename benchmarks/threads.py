"""Wall time of the CLI in the default environment against one BLAS thread.

Run: python benchmarks/threads.py [--runs N] [--only modes frf ...] [--unlimited]

Each command is run N times in each environment, alternating (default, one
thread, default, ...), so that both see the same load.  "default" is the
environment without OPENBLAS_NUM_THREADS / OMP_NUM_THREADS / MKL_NUM_THREADS /
BOGIETRACK_BLAS_THREADS; "one thread" adds OPENBLAS_NUM_THREADS=1; with
--unlimited also BOGIETRACK_BLAS_THREADS=none (the library's limit switched
off: the behaviour before it existed).  Prints min and median wall time (s)
and the ratio of the minima.
"""

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

COMMANDS = {
    "modes": ["modes", "--json"],
    "frf": ["frf", "--track", "hard", "--json"],
    "simulate": ["simulate", "--t-end", "0.1", "--json"],
    "identify-bogie": ["identify-bogie", "--out", "{tmp}/bogie-25ANa.toml", "--json"],
}
VARS = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS", "BOGIETRACK_BLAS_THREADS")


def _env(extra):
    env = {k: v for k, v in os.environ.items() if k not in VARS}
    env.update(extra)
    return env


def _run(argv, env):
    exe = Path(sys.executable).with_name("bogietrack")
    cmd = [str(exe)] + argv if exe.exists() else [sys.executable, "-m", "bogietrack.cli"] + argv
    t = time.perf_counter()
    subprocess.run(cmd, env=env, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - t


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--only", nargs="*", default=list(COMMANDS))
    ap.add_argument("--unlimited", action="store_true")
    args = ap.parse_args()
    envs = {"default": _env({}), "one thread": _env({"OPENBLAS_NUM_THREADS": "1"})}
    if args.unlimited:
        envs["library limit off"] = _env({"BOGIETRACK_BLAS_THREADS": "none"})
    with tempfile.TemporaryDirectory() as tmp:
        print("| command | runs | " + " | ".join(f"{e} min / median (s)" for e in envs)
              + " | default / one thread |")
        print("|---|---|" + "---|" * len(envs) + "---|")
        for name in args.only:
            argv = [a.format(tmp=tmp) for a in COMMANDS[name]]
            times = {e: [] for e in envs}
            for _ in range(args.runs):
                for e, env in envs.items():
                    times[e].append(_run(argv, env))
            cells = [f"{min(t):.2f} / {statistics.median(t):.2f}" for t in times.values()]
            ratio = min(times["default"]) / min(times["one thread"])
            shown = " ".join(COMMANDS[name]).replace("{tmp}", "DIR")
            print(f"| `bogietrack {shown}` | {args.runs} | " + " | ".join(cells)
                  + f" | {ratio:.2f} |", flush=True)


if __name__ == "__main__":
    main()
