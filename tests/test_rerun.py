"""`bogietrack rerun FILE` reproduces the run that wrote FILE, from the file alone."""

import json
import subprocess
import sys

import numpy as np
import pytest

import bogietrack as bt
from bogietrack.analysis import Corrugation, WheelPolygon, roughness_input
from bogietrack.cli import main

FIELDS = ("t", "Q", "Fx", "slip", "torque", "u", "w", "r")


@pytest.fixture(scope="module")
def sim_file(tmp_path_factory, bogie, hard):
    system = bt.System(bogie, hard, v0=70.0)
    rough = roughness_input(system, [Corrugation(0.3, 5e-6, rail="left"), WheelPolygon(4, 2e-6)])
    res = system.simulate(0.008, basis_f_max=150.0, run={"rtol": 1e-5, "method": "DOP853"},
                          curve_radius=-3000.0, cant=0.05, roughness=rough, parametric=True)
    d = tmp_path_factory.mktemp("rerun")
    return res, d, res.save(d / "run.npz")


def test_rerun_in_a_fresh_process_to_the_last_bit(sim_file):
    res, d, path = sim_file
    out = subprocess.run([sys.executable, "-m", "bogietrack.cli", "rerun", str(path), "--save",
                          str(d / "again.npz"), "--json"], capture_output=True, text=True, check=True)
    rep = json.loads(out.stdout)
    assert rep["identical"] is True and rep["differences"] == []
    again = bt.load(d / "again.npz")
    for k in FIELDS:
        a, b = getattr(res, k), getattr(again, k)
        assert a.dtype == b.dtype and a.tobytes() == b.tobytes(), k
    assert again.meta["settings"] == res.meta["settings"]


@pytest.mark.parametrize("suffix", [".mat", ".csv"])
def test_rerun_from_every_format(sim_file, suffix, capsys):
    res, d, _ = sim_file
    path = res.save(d / f"run{suffix}")
    assert main(["rerun", str(path), "--save", str(d / f"again{suffix}.npz")]) == 0
    assert "identical to the file" in capsys.readouterr().out
    again = bt.load(d / f"again{suffix}.npz")
    assert all(np.array_equal(getattr(res, k), getattr(again, k)) for k in FIELDS)


def test_rerun_frf(tmp_path, bogie, hard):
    res = bt.System(bogie, hard, v0=50.0).frf(np.arange(10.0, 60.0, 10.0), basis_f_max=150.0)
    assert bt.same_result(res, bt.rerun(res.save(tmp_path / "frf.npz"))) == []


@pytest.mark.slow
def test_rerun_track(tmp_path, bogie, hard):
    res = bt.System(bogie, hard).track_receptance(np.linspace(2.0, 1300.0, 30))
    assert bt.same_result(res, bt.rerun(res.save(tmp_path / "track.npz"))) == []


def test_same_result_sees_one_changed_bit(sim_file):
    res, d, path = sim_file
    other = bt.load(path)
    other.Q[2, 5] = np.nextafter(other.Q[2, 5], np.inf)
    assert bt.same_result(res, other) == ["result.Q"]


def test_rerun_refuses_a_python_callable(sim_file):
    res = bt.load(sim_file[2])
    res.meta["settings"]["options"]["roughness"] = "<function <lambda> at 0x7f>"   # how one is recorded
    with pytest.raises(bt.ParameterError, match="roughness"):
        bt.rerun(res)
