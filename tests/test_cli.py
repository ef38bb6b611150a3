"""The bogietrack command: --version, presets, preset show, track --json/--plot, errors."""

import json
import subprocess
import sys

import pytest

import bogietrack
from bogietrack import presets
from bogietrack.cli import main


def run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_version_entry_point():
    r = subprocess.run([sys.executable, "-m", "bogietrack.cli", "--version"], capture_output=True, text=True)
    assert r.returncode == 0 and bogietrack.__version__ in r.stdout


def test_presets_list(capsys):
    code, out, _ = run(capsys, "presets", "--json")
    assert code == 0
    assert json.loads(out) == presets.names()


def test_preset_show_round_trips(capsys, tmp_path):
    code, out, _ = run(capsys, "preset", "show", "hard")
    assert code == 0
    p = tmp_path / "my.toml"
    p.write_text(out)
    assert presets.track(p) == presets.track("hard")
    code, out, _ = run(capsys, "preset", "show", "25ANa")
    assert code == 0 and 'name = "25ANa"' in out


@pytest.fixture(scope="module")
def hard_json():

    import contextlib
    import io

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        assert main(["track", "--track", "hard", "--json"]) == 0
    return json.loads(buf.getvalue())


def test_track_json_shape(hard_json):
    d = hard_json
    for key in ("static_stiffness_vertical_n_per_m", "static_stiffness_lateral_n_per_m",
                "resonances_hz", "reference_resonances_hz"):
        assert key in d
    for key in ("resonances_hz", "reference_resonances_hz"):
        for di in ("vertical", "lateral"):
            for p in ("over_sleeper", "between_sleepers"):
                f = d[key][di][p]
                assert len(f) == 3 and f == sorted(f) and all(x > 0 for x in f)
    assert d["static_stiffness_vertical_n_per_m"] == pytest.approx(2.03e8, rel=0.01)


def test_track_plot(tmp_path, capsys):
    p = tmp_path / "out.png"
    code, out, _ = run(capsys, "track", "--track", "hard", "--plot", str(p))
    assert code == 0 and p.stat().st_size > 10_000


def test_invalid_edit_one_line_error(tmp_path, capsys):
    t = presets.track("hard")
    old = f"k2 = {{ value = {t.cushion.vertical_between_sleepers.k2!r}"
    text = presets.text("track", "hard")
    p = tmp_path / "bad.toml"
    p.write_text(text.replace(old, "k2 = { value = -3.0e8"))
    r = subprocess.run([sys.executable, "-m", "bogietrack.cli", "track", "--track", str(p), "--json"],
                       capture_output=True, text=True)
    assert r.returncode == 2
    assert r.stdout == ""
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert "track.cushion.vertical_between_sleepers.k2" in lines[0] and "-300000000.0" in lines[0]
    assert "Traceback" not in r.stderr


def test_unknown_preset_exit_2(capsys):
    code, out, err = run(capsys, "track", "--track", "granite")
    assert code == 2 and "granite" in err and len(err.strip().splitlines()) == 1


# ----------------------------------------------------------------------------- progress on stderr
def _progress_lines(err, task):
    return [ln for ln in err.splitlines() if ln.startswith(f"{task}: ")]


def test_simulate_progress_with_verbose_not_with_quiet_nor_off_a_terminal(capsys, monkeypatch):
    argv = ["simulate", "--t-end", "0.02", "--basis-fmax", "300", "--json"]
    code, out, err = run(capsys, *argv, "-v")
    assert code == 0 and json.loads(out)["success"]
    lines = _progress_lines(err, "simulate")
    assert lines[0].startswith("simulate: setting up  (0 % of 0.02 s)")
    assert lines[1].startswith("simulate: integrating") and lines[-1].startswith("simulate: finished  (100 % of")
    assert "RHS evaluations" in err                              # -v: the detail lines
    code, out, err = run(capsys, *argv, "--quiet")
    assert code == 0 and err == ""
    code, out, err = run(capsys, *argv, "-q", "-v")                # --quiet wins
    assert code == 0 and err == ""
    code, out, err = run(capsys, *argv)                           # stderr is not a terminal here
    assert code == 0 and err == ""
    monkeypatch.setattr(sys.stderr, "isatty", lambda: True, raising=False)
    code, out, err = run(capsys, *argv)
    lines = _progress_lines(err, "simulate")                      # a terminal: first and last at least
    assert code == 0 and lines[0].startswith("simulate: setting up") and "finished" in lines[-1]
    assert "RHS evaluations" not in err


def test_terminal_lines_are_throttled_verbose_gets_every_event(monkeypatch, capsys):
    """21 events of a fast run: a terminal gets the first and the last, -v every one; the steps
    of a study keep their format (the analyses stubbed)."""
    import bogietrack as bt
    import bogietrack.studies

    def fake_simulate(self, t_end, basis_f_max=None, run=None, progress=None, **options):
        for k in range(21):
            progress({"task": "simulate", "key": f"t = {k / 100:g} s", "done": k / 100, "total": 0.2,
                      "unit": "s", "elapsed_s": k * 0.001, "detail": "d"})
        raise KeyboardInterrupt

    def fake_sweep(out, v0, progress=None, **kw):
        progress({"done": 1, "total": 4, "key": "v0=40", "skipped": False, "elapsed_s": 10.0})
        raise KeyboardInterrupt

    monkeypatch.setattr(bt.System, "simulate", fake_simulate)
    monkeypatch.setattr(bt.studies, "run_sweep", fake_sweep)
    monkeypatch.setattr(sys.stderr, "isatty", lambda: True, raising=False)
    for flags, n in (([], 2), (["-v"], 21)):
        code, _, err = run(capsys, "simulate", "--t-end", "0.2", *flags)
        lines = _progress_lines(err, "simulate")
        assert code == 130 and len(lines) == n
        assert lines[0].startswith("simulate: t = 0 s  (0 % of 0.2 s)  0.0 s") and "(100 % of 0.2 s)" in lines[-1]
        assert ("        d" in err.splitlines()) == bool(flags)
        if not flags:                                             # the terminal's lines end in a bar
            assert lines[0].endswith("[" + "." * 20 + "]") and lines[-1].endswith("[" + "#" * 20 + "]")
    code, _, err = run(capsys, "sweep", "--out", "x", "--v0", "40")
    assert code == 130 and err == "[1/4] v0=40 done  10 s, ~30 s left\n"


def test_modes_progress(capsys):
    code, out, err = run(capsys, "modes", "--bending-fmax", "30", "--torsion-fmax", "400", "--campbell", "2",
                         "--json", "-v")
    assert code == 0 and json.loads(out)["campbell"]
    lines = _progress_lines(err, "modes")
    assert lines[0].startswith("modes: bending modes") and "[1/6]" in lines[0]
    assert lines[-1].startswith("modes: Campbell diagram, Omega = 250 rad/s  [6/6]")
    code, out, err = run(capsys, "modes", "--bending-fmax", "30", "--torsion-fmax", "400", "--json", "-q")
    assert code == 0 and err == ""


def test_identify_bogie_progress(capsys):
    code, out, err = run(capsys, "identify-bogie", "--max-nfev", "1", "--dry-run", "--json", "-v")
    assert code == 0 and json.loads(out)["file"] is None
    lines = _progress_lines(err, "identify-bogie")
    assert lines[0].startswith("identify-bogie: evaluation 1  ") and len(lines) > 14   # + the Jacobian
    assert "max |f/f_paper - 1|" in err


def test_identify_track_progress_over_all_tracks(capsys, monkeypatch, tmp_path):
    """The command counts the four fits of every track in one total (the fits stubbed)."""
    import bogietrack as bt

    def fake(name, half_wheelbase=1.25, progress=None):
        for k, w in enumerate(("vertical cushions", "lateral cushions", "vertical coupling", "lateral coupling")):
            progress({"task": "identify-track", "key": f"{name}: {w}", "done": k + 1, "total": 4, "unit": "",
                      "elapsed_s": 0.0})
        if name == "hard":
            raise KeyboardInterrupt  # stop before anything is written
        return presets.track(f"{name}_reference"), {}, {}

    monkeypatch.setattr(bt.track, "identify_track", fake)
    code, _, err = run(capsys, "identify-track", "soft", "hard", "--out", str(tmp_path), "-v")
    assert code == 130 and list(tmp_path.iterdir()) == []
    lines = _progress_lines(err, "identify-track")
    assert len(lines) == 8 and lines[0].startswith("identify-track: soft: vertical cushions  [1/8]")
    assert lines[-1].startswith("identify-track: hard: lateral coupling  [8/8]")
    code, _, err = run(capsys, "identify-track", "hard", "--out", str(tmp_path), "--quiet")
    assert code == 130 and err == ""


# ----------------------------------------------------------------------------- simulate: excitations
def test_simulate_takes_the_excitation_flags_of_sweep(capsys, tmp_path):
    import numpy as np

    import bogietrack as bt
    from bogietrack.analysis import Corrugation, RandomRoughness, WheelPolygon

    base = ["simulate", "--t-end", "0.02", "--basis-fmax", "300", "--v0", "60"]
    flags = ["--corrugation", "0.5,2e-6,right", "--polygon", "3,1e-5,0,all", "--roughness", "iso3095,4,0.05"]
    p, q = tmp_path / "exc.npz", tmp_path / "plain.npz"
    code, out, _ = run(capsys, *base, *flags, "--save", str(p))
    assert code == 0 and "excitations: 3 (corrugation; polygon; random), lines at 120.0, 62.3 Hz" in out
    assert run(capsys, *base, "--save", str(q))[0] == 0
    res, plain = bt.load(p), bt.load(q)
    rough = res.meta["settings"]["options"]["roughness"]
    assert rough["excitations"] == [Corrugation(0.5, 2e-6, "right").to_dict(), WheelPolygon(3, 1e-5, 0.0, "all").to_dict(),
                                    RandomRoughness("iso3095", seed=4, wavelength_min=0.05).to_dict()]
    assert rough["v0_m_per_s"] == 60.0
    assert not np.array_equal(res.Q, plain.Q)                      # the excitations act
    same = bt.System(bt.presets.bogie("25ANa"), bt.presets.track("hard"), v0=60.0).simulate(
        0.02, basis_f_max=300.0, run={"method": "RK45", "rtol": 1e-6},
        roughness=bt.analysis.roughness_input(bt.System(bt.presets.bogie("25ANa"), bt.presets.track("hard"), v0=60.0),
                                              rough["excitations"]), curve_radius=float("inf"), cant=0.0)
    assert np.array_equal(same.Q, res.Q)                           # what the API gives with them
    code, out, _ = run(capsys, "rerun", str(p))
    assert code == 0 and "identical to the file (every array to the last bit): yes" in out


@pytest.mark.parametrize("flag,value,words", [
    ("--corrugation", "0.01,1e-6", ["--corrugation wavelength", "0.04615 m at v0 = 60 m/s"]),
    ("--corrugation", "0.06,-1", ["--corrugation amplitude", "-1.0", "[0, 0.001]"]),
    ("--polygon", "3,1e-5,0,ws9/left", ["--polygon wheel", "ws9/left"]),
    ("--roughness", "iso3095", ["--roughness wavelength_min", "0.00315"]),
    ("--roughness", "nope", ["--roughness spectrum", "nope"]),
])
def test_simulate_refuses_a_bad_excitation_naming_its_flag(capsys, flag, value, words):
    code, out, err = run(capsys, "simulate", "--v0", "60", flag, value)
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert all(w in err for w in words), err
    assert "np.float64" not in err


@pytest.mark.parametrize("v0", ["0.0", "-5", "130", "40:130:3"])
def test_sweep_refuses_a_bad_speed_grid_before_any_work(v0, tmp_path, monkeypatch, capsys):
    """The sweep's grid is checked before the sweep starts (found by the options fuzz: --v0 0.0)."""
    calls = []
    import bogietrack.studies

    monkeypatch.setattr(bogietrack.studies, "run_sweep", lambda *a, **k: calls.append(a))
    monkeypatch.chdir(tmp_path)
    assert main(["sweep", "--out", "d", "--v0", v0]) == 2
    assert not calls and not (tmp_path / "d").exists()
    assert "v0" in capsys.readouterr().err
