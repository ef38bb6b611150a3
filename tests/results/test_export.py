"""CSV, MATLAB and netCDF result files: numbers to the last bit, units, version,
parameters and settings -- read back with the generic readers (csv text, scipy.io,
xarray), not only through bogietrack.load."""

import json

import numpy as np
import pytest
import scipy.io

import bogietrack as bt
from bogietrack.results import array_unit, read_csv


@pytest.fixture(scope="module")
def system(bogie, hard):
    return bt.System(bogie, hard, v0=60.0)


@pytest.fixture(scope="module")
def sim(system):
    return system.simulate(0.005, basis_f_max=150.0, run={"rtol": 1e-5})


@pytest.fixture(scope="module")
def frf(system):
    return system.frf(np.arange(5.0, 80.0, 5.0), basis_f_max=150.0)


def _check_meta(doc, res):
    assert doc["bogietrack_version"] == bt.__version__
    assert doc["meta"]["parameters"]["bogie"] == res.meta["parameters"]["bogie"]
    assert doc["meta"]["parameters"]["track"] == res.meta["parameters"]["track"]
    assert doc["meta"]["settings"]["analysis"] == res.meta["settings"]["analysis"]


def test_csv_histories_round_trip(sim, tmp_path):
    path = sim.save(tmp_path / "run.csv")
    text = path.read_text().splitlines()
    assert text[2].startswith("t [s],Q ws1/left [N]")
    d = read_csv(path)
    _check_meta(d["description"], sim)
    assert d["description"]["meta"]["settings"]["run"]["rtol"] == 1e-5
    assert np.array_equal(d["columns"]["t"], sim.t) and d["units"]["t"] == "s"
    for k, w in enumerate(bt.defaults.WHEELS):
        assert np.array_equal(d["columns"][f"Q {w}"], sim.Q[k]) and d["units"][f"Q {w}"] == "N"
        assert np.array_equal(d["columns"][f"torque {w}"], sim.torque[k])
        assert d["units"][f"torque {w}"] == "N m" and d["units"][f"u {w}"] == "m"
    back = bt.load(path)
    assert back.summary_only and back.to_dict() == sim.to_dict()


def test_csv_complex_table(frf, tmp_path):
    d = read_csv(frf.save(tmp_path / "frf.csv"))
    assert d["units"]["freqs"] == "Hz" and d["units"]["alpha_wheel (real)"] == "m/N"
    z = d["columns"]["alpha_wheel (real)"] + 1j * d["columns"]["alpha_wheel (imag)"]
    assert np.array_equal(z, frf.receptance["wheel"])


def test_mat_round_trip(sim, frf, tmp_path):
    m = scipy.io.loadmat(sim.save(tmp_path / "run.mat"), squeeze_me=True)
    assert np.array_equal(m["Q"], sim.Q) and np.array_equal(m["t"], sim.t)
    assert str(m["units"]["Q"].item()) == "N" and str(m["units"]["t"].item()) == "s"
    doc = json.loads(str(m["bogietrack"]))
    _check_meta(doc, sim)
    back = bt.load(tmp_path / "run.mat")
    for k in ("t", "Q", "Fx", "slip", "torque", "u", "w", "r"):
        assert np.array_equal(getattr(back, k), getattr(sim, k)), k
    assert back.meta == sim.meta and back.to_dict() == sim.to_dict()
    back = bt.load(frf.save(tmp_path / "frf.mat"))
    assert np.array_equal(back.receptance["rail"], frf.receptance["rail"])


def test_netcdf_round_trip(sim, tmp_path):
    xr = pytest.importorskip("xarray")
    path = sim.save(tmp_path / "run.nc")
    with xr.open_dataset(path, engine="scipy") as ds:
        assert ds["Q"].attrs["units"] == "N" and ds["torque"].attrs["units"] == "N m"
        assert np.array_equal(ds["Q"].values, sim.Q)
        _check_meta(json.loads(ds.attrs["bogietrack"]), sim)
    back = bt.load(path)
    for k in ("t", "Q", "slip", "r"):
        assert np.array_equal(getattr(back, k), getattr(sim, k)), k
    assert back.meta == sim.meta


def test_units_and_bad_suffix(sim, tmp_path):
    assert array_unit("simulation", "slip") == "1" and array_unit("frf", "cfr") == "N/m"
    with pytest.raises(bt.ParameterError, match=r"\.csv"):
        sim.save(tmp_path / "run.xlsx")


def test_netcdf_without_xarray_says_how_to_get_it(sim, tmp_path, monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "xarray", None)          # import xarray now fails
    with pytest.raises(bt.ParameterError, match=r"bogietrack\[netcdf\]"):
        sim.save(tmp_path / "run.nc")
    assert not (tmp_path / "run.nc").exists()
