"""Sweeps: the same numbers on a Dask cluster as in one process, and a killed sweep
resumes without redoing its finished cases."""

import json
import math
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import bogietrack as bt
import bogietrack.studies
from bogietrack.cli import main
from bogietrack.studies import run_sweep, sweep_grid

# cheap cases: a 60 Hz modal basis and 10 ms of simulation
ARGS = ["--t-end", "0.01", "--basis-fmax", "60", "--no-plot", "--rtol", "1e-5"]


@pytest.fixture(scope="module")
def sequential(tmp_path_factory):
    out = tmp_path_factory.mktemp("seq")
    assert main(["sweep", "--out", str(out), "--v0", "40:75:8", *ARGS, "-q"]) == 0
    return out, bt.load(out / "sweep.npz")


def _case_arrays(path):
    r = bt.load(path)
    return {k: getattr(r, k) for k in ("t", "Q", "torque", "slip", "r")}


@pytest.mark.slow
def test_dask_local_cluster_equals_sequential(sequential, tmp_path):
    distributed = pytest.importorskip("distributed")
    seq_dir, seq = sequential
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        assert main(["sweep", "--out", str(tmp_path), "--v0", "40:75:8", *ARGS, "-q",
                     "--scheduler", cluster.scheduler_address]) == 0
    par = bt.load(tmp_path / "sweep.npz")
    assert len(par.cases) == 8 and [c["key"] for c in par.cases] == [c["key"] for c in seq.cases]
    for k, v in seq.table.items():
        assert np.array_equal(par.table[k], v), k
    assert np.array_equal(par.cfr, seq.cfr) and par.peaks_hz == seq.peaks_hz
    for c in seq.cases:
        a, b = _case_arrays(seq_dir / c["file"]), _case_arrays(tmp_path / c["file"])
        assert all(np.array_equal(a[k], b[k]) for k in a), c["key"]
    assert np.all(seq.table["success"] == 1.0) and np.all(seq.table["Q_amplitude"] > 0)


def test_killed_sweep_resumes_without_redoing_finished_cases(tmp_path, capsys):
    cmd = [sys.executable, "-m", "bogietrack.cli", "sweep", "--out", str(tmp_path), "--v0", "40:55:4",
           *ARGS, "-q"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    cases = tmp_path / "cases"
    t0 = time.monotonic()
    while len(list(cases.glob("*.json")) if cases.is_dir() else []) < 2:
        assert proc.poll() is None, "the sweep ended before it could be killed"
        assert time.monotonic() - t0 < 120
        time.sleep(0.02)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    finished = {p.stem: p.stat().st_mtime_ns for p in cases.glob("*.json")}
    assert 2 <= len(finished) < 4
    assert not (tmp_path / "sweep.npz").exists()
    assert main(["sweep", "--out", str(tmp_path), "--v0", "40:55:4", *ARGS, "-v"]) == 0
    err = capsys.readouterr().err
    skipped = {ln.split()[1] for ln in err.splitlines() if "skipped" in ln}
    assert skipped == set(finished)
    for k, m in finished.items():
        assert (cases / f"{k}.json").stat().st_mtime_ns == m      # not rewritten
    res = bt.load(tmp_path / "sweep.npz")
    assert len(res.cases) == 4 and np.all(res.table["success"] == 1.0)
    assert sorted(p.stem for p in cases.glob("*.npz")) == sorted(c["key"] for c in res.cases)
    assert not list(cases.glob(".*.tmp"))
    # a finished case read back equals a fresh run of the same case (what was kept is right)
    first = res.cases[0]
    fresh = run_sweep(tmp_path / "fresh", [first["v0"]], t_end=0.01, basis_f_max=60.0,
                      run={"method": "RK45", "rtol": 1e-5},
                      options={"parametric": True, "unbalance": True, "hertz": "nonlinear",
                               "creep": "nonlinear"})
    assert fresh.cases[0]["Q_amplitude"] == first["Q_amplitude"]


def test_other_settings_refused_in_the_same_directory(tmp_path):
    (tmp_path / "manifest.json").write_text(json.dumps({"format": bt.studies.MANIFEST, "settings": {}}))
    with pytest.raises(bt.ParameterError, match="different sweep"):
        run_sweep(tmp_path, [40.0], t_end=0.02, basis_f_max=60.0)


def test_grid_and_bad_input():
    cases = sweep_grid([50.0, 60.0], track=["hard", "soft"], curve_radius=[math.inf, 3000.0], cant=0.05)
    assert len(cases) == 8 and len({c["key"] for c in cases}) == 8
    with pytest.raises(bt.ParameterError, match="v0"):
        sweep_grid([-1.0])
    with pytest.raises(bt.ParameterError, match="curve_radius"):
        sweep_grid([50.0], curve_radius=[10.0])
    assert main(["sweep", "--out", "x", "--v0", "30:90"]) == 2
