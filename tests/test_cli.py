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
