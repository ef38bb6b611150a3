"""`bogietrack config init` and `bogietrack run CONFIG.toml`."""

import tomllib

import pytest

import bogietrack as bt
from bogietrack.cli import main
from bogietrack.studies import CONFIG_TEMPLATE, load_config


def test_template_is_valid_and_commented(tmp_path, capsys):
    assert main(["config", "init", str(tmp_path / "study.toml")]) == 0
    text = (tmp_path / "study.toml").read_text()
    assert text == CONFIG_TEMPLATE and text.count("#") > 30
    cfg = load_config(tmp_path / "study.toml")
    assert cfg["system"]["track"] == "hard" and cfg["excitation"] == []
    assert main(["config", "init", str(tmp_path / "study.toml")]) == 2      # no silent overwrite


def test_run_a_small_study(tmp_path):
    cfg = tomllib.loads(CONFIG_TEMPLATE)
    cfg["system"]["v0"] = 60.0
    cfg["analyses"].update(track_receptance=False, frf=True, simulation=True)
    cfg["simulation"].update(t_end=0.01, t_from=0.005, basis_f_max=100.0)
    cfg["frf"].update(f_min=10.0, f_max=100.0, df=10.0)   # within the 100 Hz basis
    cfg["excitation"] = [{"type": "corrugation", "wavelength": 0.5, "amplitude": 2e-6, "rail": "right"}]
    cfg["output"]["formats"] = ["npz", "csv"]
    from bogietrack.studies import run_config

    rep = run_config(cfg, tmp_path)
    html = rep["report"].read_text()
    assert "data:image/png;base64," in html and "simulation" in html and "frf" in html
    sim = bt.load(tmp_path / "simulation.npz")
    assert sim.meta["settings"]["options"]["roughness"]["excitations"][0]["wavelength"] == 0.5
    assert bt.same_result(sim, bt.rerun(tmp_path / "simulation.npz")) == []
    assert (tmp_path / "simulation.csv").is_file() and (tmp_path / "frf.png").is_file()


@pytest.mark.parametrize("cfg,name", [({"system": {"v0": "fast"}}, "system.v0"),
                                      ({"sytem": {}}, "sytem"),
                                      ({"simulation": {"tend": 1.0}}, "simulation.tend"),
                                      ({"output": {"formats": ["xlsx"]}}, "formats")])
def test_bad_config(cfg, name):
    with pytest.raises(bt.ParameterError, match=name):
        load_config(cfg)


def test_sweep_from_a_config(tmp_path):
    cfg = tomllib.loads(CONFIG_TEMPLATE)
    cfg["analyses"].update(track_receptance=False, frf=False, simulation=False)
    cfg["simulation"].update(t_end=0.01, t_from=0.005, basis_f_max=60.0)
    cfg["sweep"] = {"v0": [50.0, 60.0], "cant": [0.0]}
    from bogietrack.studies import run_config

    rep = run_config(cfg, tmp_path)
    res = rep["results"]["sweep"]
    assert [c["v0"] for c in res.cases] == [50.0, 60.0]
    assert (tmp_path / "sweep" / "summary.csv").is_file() and (tmp_path / "sweep.png").is_file()
    assert "hard_v60_Rinf_c0_a1" in rep["report"].read_text()
    again = run_config(cfg, tmp_path)["results"]["sweep"]          # resumes: nothing to redo
    assert again.table["Q_amplitude"].tolist() == res.table["Q_amplitude"].tolist()
