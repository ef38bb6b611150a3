"""Every case reported in the reliability issue: a one-line error (exit 2, naming the
option, its value and the allowed range), or a correct result -- never a traceback,
a hang, a NaN or a file left behind."""

import dataclasses
import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import bogietrack as bt
from bogietrack.cli import main


def cli(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def one_line_error(code, err, *words):
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and re.match(r"bogietrack( [a-z-]+)*: error: ", lines[0]), err
    for w in words:
        assert w in lines[0], (w, lines[0])
    assert "Traceback" not in err
    return lines[0]


@pytest.fixture
def in_tmp(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    return tmp_path


# ----------------------------------------------------------------------------- tracebacks before
@pytest.mark.parametrize("argv,words", [
    (["simulate", "--method", "Foo"], ["--method", "'Foo'", "RK45"]),
    (["track", "--plot", "/missing/dir/x.png"], ["--plot", "/missing/dir", "does not exist"]),
    (["track", "--plot", "fig.xyz"], ["--plot", "fig.xyz", "suffix must be one of"]),
    (["track", "--plot", "out_noext"], ["--plot", "out_noext", "suffix"]),
    (["modes", "--campbell", "-3"], ["--campbell", "-3", "[0, 101]"]),
    (["modes", "--campbell", "100000"], ["--campbell", "100000", "[0, 101]"]),
    (["identify-bogie", "--max-nfev", "0"], ["--max-nfev", "0", "[1, 10000]"]),
    (["frf", "--fmin", "0"], ["--fmin", "0.0", "(0, 5000]"]),
    (["frf", "--df", "0"], ["--df", "0.0", "(0, inf)"]),
    (["frf", "--basis-fmax", "1"], ["--basis-fmax", "1.0", "[1300, 5000]"]),
    (["frf", "--fmin", "nan"], ["--fmin", "nan"]),
    (["frf", "--fmax", "inf"], ["--fmax", "inf"]),
    (["identify-track", "--out", "/missing/dir"], ["--out", "/missing/dir", "does not exist"]),
    (["simulate", "--rtol", "0"], ["--rtol", "0.0", "[1e-10, 0.001]"]),
    (["simulate", "--rtol", "1"], ["--rtol", "1.0", "[1e-10, 0.001]"]),
    (["simulate", "--curve-radius", "1"], ["--curve-radius", "1.0", "150 m"]),
    (["simulate", "--curve-radius", "300"], ["--curve-radius", "300.0", "lifts the inner wheels off",
                                             "630 m"]),
    (["simulate", "--cant", "0.1"], ["--cant", "0.1", "only with --curve-radius"]),
    (["modes", "--wheelset-only", "--omega", "1e9"], ["--spin", "1000000000.0", "[-10000, 10000]"]),
    (["modes", "--omega", "1e9"], ["--spin", "1000000000.0", "[-10000, 10000]"]),
    (["frf", "--track", "soft", "--track", "hard"], ["--track", "2 times", "give it once"]),
    (["simulate", "--v0", "50", "--v0", "60"], ["--v0", "2 times"]),
    (["modes", "--free"], ["--free", "only with --wheelset-only"]),
    (["modes", "--springs", "1e6", "1e6"], ["--springs", "only with --wheelset-only"]),
    (["modes", "--wheelset-only", "--free", "--springs", "1e6", "1e6"], ["--springs", "not with --free"]),
    (["modes", "--wheelset-only", "--campbell", "5"], ["--campbell", "not with --wheelset-only"]),
    (["modes", "--wheelset-only", "--track", "soft"], ["--track", "not with --wheelset-only"]),
    (["modes", "--wheelset-only", "--torsion-fmax", "-1"], ["--torsion-fmax", "-1.0", "[1, 5000]"]),
    (["frf", "--arrays"], ["--arrays", "only with --json"]),
    (["frf", "--output", "rail"], ["--output", "only with --plot"]),
    (["frf", "--output", "nonsense", "--plot", "x.png"], ["--output", "nonsense", "contact_force"]),
    (["frf", "--wheel", "ws3/left"], ["--wheel", "ws3/left", "ws1/left"]),
    (["track", "--track", "./nope"], ["--track", "./nope", "no such file"]),
    (["track", "--track", "nope"], ["--track", "nope", "built-in track presets are"]),
    (["identify-track", "soft", "--half-wheelbase", "-1"], ["--half-wheelbase", "-1.0", "[0.5, 2]"]),
    (["identify-track", "medium"], ["names", "medium", "soft"]),
    (["identify-bogie", "--dry-run", "--out", "b.toml"], ["--out", "not with --dry-run"]),
    (["track", "--plot", "same.json", "--save", "same.json"], ["--plot"]),
    (["simulate", "--t-end", "-1"], ["--t-end", "-1.0"]),
    (["simulate", "--t-end", "1e6"], ["--t-end", "(0, 100]"]),
    (["simulate", "--basis-fmax", "1e9"], ["--basis-fmax", "[1, 5000]"]),
    (["frf", "--fmx", "3"], ["unrecognized arguments: --fmx 3"]),
    (["frf", "--fmin", "abc"], ["--fmin", "invalid float value: 'abc'"]),
])
def test_cli_one_line_error_before_any_work(capsys, in_tmp, argv, words):
    t0 = time.perf_counter()
    code, out, err = cli(capsys, *argv)
    one_line_error(code, err, *words)
    assert out == ""
    assert list(in_tmp.iterdir()) == [], "a refused command wrote a file"
    assert time.perf_counter() - t0 < 5.0, "refused only after computing"


def test_binary_file_as_track(capsys, in_tmp):
    (in_tmp / "bin.toml").write_bytes(bytes(range(256)) * 4)
    one_line_error(*cli(capsys, "track", "--track", "bin.toml")[::2], "--track", "bin.toml", "UTF-8")
    (in_tmp / "bin").write_bytes(b"\xff\xfe\x00garbage")
    one_line_error(*cli(capsys, "track", "--track", "./bin")[::2], "--track", "UTF-8")


def test_modes_plot_into_an_existing_file_refused_first(capsys, in_tmp):
    (in_tmp / "EXISTING_FILE").write_text("keep me")
    t0 = time.perf_counter()
    one_line_error(*cli(capsys, "modes", "--plot", "EXISTING_FILE")[::2], "--plot", "not a directory")
    assert time.perf_counter() - t0 < 5.0
    assert (in_tmp / "EXISTING_FILE").read_text() == "keep me"


def test_wheel_radius_in_mm_refused(capsys, in_tmp):
    text = bt.presets.text("bogie", "25ANa").replace(
        'radius = { value = 0.46, unit = "m"', 'radius = { value = 460.0, unit = "m"')
    (in_tmp / "mm.toml").write_text(text)
    line = one_line_error(*cli(capsys, "simulate", "--bogie", "mm.toml")[::2], "bogie.wheel.radius", "460.0",
                          "[0.15, 0.65] m", "in mm", "EN 13715")
    assert "source" in line


def test_identify_track_refusal_leaves_presets_intact(capsys, in_tmp):
    before = {n: bt.presets.text("track", n) for n in bt.presets.names("track")}
    one_line_error(*cli(capsys, "identify-track", "soft", "--half-wheelbase", "-1", "--out",
                        str(Path(bt.presets.__file__).parent))[::2], "--half-wheelbase")
    assert {n: bt.presets.text("track", n) for n in bt.presets.names("track")} == before
    for n in bt.presets.names("track"):  # still load
        bt.presets.track(n)


def test_frf_multi_track_refused_before_the_figure(capsys, in_tmp):
    one_line_error(*cli(capsys, "frf", "--track", "soft", "hard", "--plot", "multi.png", "--save",
                        "multi.json")[::2], "--save", "one track at a time")
    assert not (in_tmp / "multi.png").exists() and not (in_tmp / "multi.json").exists()


def test_track_json_with_bad_plot_prints_nothing(capsys, in_tmp):
    code, out, err = cli(capsys, "track", "--json", "--plot", "/missing/x.png")
    one_line_error(code, err, "--plot")
    assert out == ""


def test_ctrl_c_exits_quietly_with_130(tmp_path):
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    # 100 s simulated (the largest --t-end) takes a minute or more, so the signal at 4 s
    # always comes during the work, however fast the machine or warm the compiled cache
    p = subprocess.Popen([sys.executable, "-m", "bogietrack.cli", "simulate", "--t-end", "100", "--save",
                          str(tmp_path / "x.npz")], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, env=env, preexec_fn=_sigint_default)
    time.sleep(4.0)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    assert p.returncode == 130, (p.returncode, err)
    assert "Traceback" not in err and err.strip() == ""
    assert list(tmp_path.iterdir()) == [], "an interrupted run left a file"


def test_ctrl_c_during_start_up_is_quiet():
    """Ctrl-C while the command is still importing numpy and scipy: status 130, no traceback."""
    code = ("import sys; sys.argv = ['bogietrack']; import os, signal, time; import bogietrack._threads; "
            "os.kill(os.getpid(), signal.SIGINT); time.sleep(30); print('not stopped')")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60,
                       preexec_fn=_sigint_default)
    assert (p.returncode, p.stdout, p.stderr) == (130, "", "")


def test_ctrl_c_swallowed_by_a_compiled_callback_still_stops_the_command():
    """A KeyboardInterrupt raised inside a callback of compiled code is swallowed there.

    That is what numba's cache callback into llvmlite does with a Ctrl-C that arrives
    while a kernel loads: the interrupt was printed with a traceback and the run went
    on to exit 0 with its files.  Here a ctypes callback sends itself SIGINT; the
    command's interrupt guard must record it quietly and raise it at its next check.
    """
    import ctypes

    from bogietrack._interrupt import Interrupts

    @ctypes.CFUNCTYPE(None)
    def callback():
        os.kill(os.getpid(), signal.SIGINT)
        for _ in range(1000):        # the handler runs between these bytecodes
            pass

    seen = []
    old_hook, old_handler = sys.unraisablehook, signal.getsignal(signal.SIGINT)
    sys.unraisablehook = seen.append
    signal.signal(signal.SIGINT, signal.default_int_handler)   # as in a terminal
    try:
        with Interrupts() as guard:
            callback()               # swallowed by ctypes: no exception here
            with pytest.raises(KeyboardInterrupt):
                guard.check()
        assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    finally:
        sys.unraisablehook = old_hook
        signal.signal(signal.SIGINT, old_handler)
    assert seen == []                # not passed on to the previous hook: nothing printed


def _sigint_default():
    """In a child process: SIGINT as in a terminal, even where the test runner ignores it."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


# ----------------------------------------------------------------------------- API
@pytest.mark.parametrize("call,words", [
    (lambda s: s.frf(freqs=[0, 1]), ["freqs", "0.0", "(0, inf)"]),
    (lambda s: s.frf(f_max=1.0), ["f_max", "not an option of System.frf", "basis_f_max"]),
    (lambda s: s.frf([10.0, 500.0], basis_f_max=300.0), ["basis_f_max", "[500, 5000]"]),
    (lambda s: s.frf([1.0], basis_f_max=2.0), ["basis_f_max", "no bending mode"]),
    (lambda s: s.simulate(0.01, basis_f_max=300.0, run={"n_out": 0}), ["n_out", "0", "[2, 10000000]"]),
    (lambda s: s.simulate(0.01, basis_f_max=300.0, run={"rtol": "tight"}), ["rtol", "'tight'", "real number"]),
    (lambda s: s.simulate(0.01, basis_f_max=300.0, run={"method": "Euler"}), ["method", "'Euler'", "RK45"]),
    (lambda s: s.simulate(0.01, basis_f_max=300.0, run={"rtol": 0.0}), ["rtol", "[1e-10, 0.001]"]),
    (lambda s: s.simulate(0.01, basis_f_max=300.0, run={"step": 1}), ["step", "not an option"]),
    (lambda s: s.simulate(0.01, basis_f_max=300.0, curve_radius=1.0), ["curve_radius", "150 m"]),
    (lambda s: s.simulate(0.01, basis_f_max=300.0, cant=0.1), ["cant", "only on a curve"]),
    (lambda s: s.simulation(f_max=400.0), ["f_max", "not an option of System.simulation"]),
    (lambda s: s.modes(campbell=np.linspace(0, 250, 100000)), ["campbell", "100000 spins", "1 to 201"]),
    (lambda s: s.track_receptance(freqs=[[1, 2]]), ["freqs", "1-D array"]),
    (lambda s: s.simulate(0.002, basis_f_max=300.0, parametric="no"), ["parametric", "'no'", "True or False"]),
    (lambda s: s.simulate(0.002, basis_f_max=300.0, force=lambda t: [1.0]), ["force(t = 0 s)", "dict"]),
    (lambda s: s.simulate(0.002, basis_f_max=300.0, force=lambda t: {"frame/z": "1"}),
     ["force(t = 0 s)['frame/z']", "real number"]),
    (lambda s: s.simulate(0.002, basis_f_max=300.0, roughness=lambda t: [0.0]), ["roughness(t = 0 s)", "4 finite"]),
    (lambda s: s.frf([10.0], residual="no", basis_f_max=300.0), ["residual", "True or False"]),
])
def test_api_one_line_error(small_system, call, words):
    with pytest.raises(bt.ParameterError) as ei:
        call(small_system)
    msg = str(ei.value)
    assert "\n" not in msg
    for w in words:
        assert w in msg, (w, msg)


def test_implausible_parameters_built_in_python_refused(bogie, hard):
    import dataclasses

    big = dataclasses.replace(bogie, wheel=dataclasses.replace(bogie.wheel, radius=460.0))
    with pytest.raises(bt.ParameterError, match=r"bogie\.wheel\.radius = 460\.0.*plausible"):
        bt.System(big, hard)
    neg = dataclasses.replace(hard, coupling=dataclasses.replace(hard.coupling, k_cy=-1.0))
    with pytest.raises(bt.ParameterError, match=r"track\.coupling\.k_cy = -1\.0"):
        bt.System(bogie, neg)


def test_nan_roughness_named_as_roughness(small_system):
    sim = small_system.simulation(basis_f_max=300.0, roughness=lambda t: [0.0, np.nan, 0.0, 0.0])
    with pytest.raises(bt.ParameterError, match=r"roughness\(t = .*\).*4 finite numbers"):
        sim.run(0.002)


def test_lost_contact_on_every_wheel_is_a_marked_failure(small_system, tmp_path):
    """A force lifting the bogie off the rails: the run is marked failed with the time and cause,
    the partial arrays kept, and the mark is in the JSON, the .npz and the figure."""
    sim = small_system.simulation(basis_f_max=300.0, parametric=False, unbalance=False,
                                  force=lambda t: {f"ws{i}/u@wheel{j}": -2e5 * min(t / 0.002, 1.0)
                                                   for i in (1, 2) for j in (0, 1)})
    res = sim.run(0.01)
    assert not res.success and "contact lost on every wheel at t = " in res.message, res.message
    assert res.t.size > 2 and np.all(np.isfinite(res.Q))
    res.save(tmp_path / "fail.json")
    res.save(tmp_path / "fail.npz")
    d = json.loads((tmp_path / "fail.json").read_text())
    assert d["success"] is False and "contact lost" in d["message"]
    assert bt.load(tmp_path / "fail.npz").success is False
    fig = res.plot(tmp_path / "fail.png")
    assert any(t.get_text().startswith("FAILED: contact lost") for t in fig.texts)


def test_lift_off_of_some_wheels_is_reported(small_system):
    sim = small_system.simulation(basis_f_max=300.0, parametric=False, unbalance=False,
                                  force=lambda t: {"ws1/u@wheel0": -2e5 * min(t / 0.002, 1.0)})
    res = sim.run(0.01)
    if np.any(res.Q[0] <= 0):
        assert "lift-off" in res.message and "ws1/left" in res.message
    assert res.success


def test_strict_json_everywhere(capsys):
    """--json output parses with NaN and Infinity refused."""
    def refuse(c):
        raise ValueError(c)

    code, out, err = cli(capsys, "simulate", "--t-end", "0.005", "--basis-fmax", "300", "--json")
    assert code == 0, err
    d = json.loads(out, parse_constant=refuse)
    assert d["success"] is True
    code, out, err = cli(capsys, "modes", "--wheelset-only", "--json")
    assert code == 0, err
    json.loads(out, parse_constant=refuse)


def test_frf_several_tracks_in_one_figure(capsys, in_tmp):
    code, out, err = cli(capsys, "frf", "--track", "soft", "hard", "--fmax", "100", "--df", "5",
                         "--basis-fmax", "100", "--plot", "multi.png")
    assert code == 0, err
    assert (in_tmp / "multi.png").stat().st_size > 1000
    assert "figure written to multi.png" in out


def test_written_files_have_the_usual_permissions(small_system, tmp_path):
    res = small_system.frf([10.0, 20.0], basis_f_max=300.0)
    mask = os.umask(0)
    os.umask(mask)
    p = res.save(tmp_path / "r.json")
    assert p.stat().st_mode & 0o777 == 0o666 & ~mask
    assert [q.name for q in tmp_path.iterdir()] == ["r.json"]  # no temporary file left


@pytest.mark.parametrize("content,words", [
    (b"", "not a readable bogietrack result"),
    (b'{"a": 1}', "not a bogietrack result file"),
    (b'{"bogietrack": {"format": {"name": "bogietrack-result", "version": 99}, "kind": "frf"}}', "newer"),
])
def test_readers_refuse_truncated_foreign_newer(tmp_path, content, words):
    p = tmp_path / "x.json"
    p.write_bytes(content)
    with pytest.raises(bt.ParameterError, match=words):
        bt.load(p)


def test_truncated_npz_refused(small_system, tmp_path):
    p = small_system.frf([10.0, 20.0], basis_f_max=300.0).save(tmp_path / "r.npz")
    data = p.read_bytes()
    p.write_bytes(data[: len(data) // 2])
    with pytest.raises(bt.ParameterError, match="not a readable bogietrack result"):
        bt.load(p)


def test_failed_simulation_cli_exit_1_files_marked(capsys, in_tmp, small_system, monkeypatch):
    """A numerical failure: exit 1 with one line naming time and cause; the partial results
    are written and marked failed in the .npz, the .json and the figure."""
    sim = small_system.simulation(basis_f_max=300.0, parametric=False, unbalance=False,
                                  force=lambda t: {f"ws{i}/u@wheel{j}": -2e5 * min(t / 0.002, 1.0)
                                                   for i in (1, 2) for j in (0, 1)})
    failed = sim.run(0.01)
    monkeypatch.setattr(bt.System, "simulate", lambda self, *a, **k: failed)
    for save in ("fail.npz", "fail.json"):
        code, out, err = cli(capsys, "simulate", "--plot", "fail.png", "--save", save)
        assert code == 1
        lines = err.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("bogietrack: simulation failed: contact lost on every "
                                                       "wheel at t = "), err
    assert bt.load(in_tmp / "fail.npz").success is False
    assert json.loads((in_tmp / "fail.json").read_text())["success"] is False
    assert (in_tmp / "fail.png").stat().st_size > 1000


def test_identify_track_checks_everything_before_writing(capsys, in_tmp, monkeypatch):
    import dataclasses

    good = bt.presets.track("soft")
    calls = []

    def fake(name, half_wheelbase, progress=None):
        calls.append(name)
        trk = good if name == "soft" else dataclasses.replace(
            good, coupling=dataclasses.replace(good.coupling, k_cy=-5.0))
        return trk, {}, {}

    monkeypatch.setattr(bt.track, "identify_track", fake)
    (in_tmp / "out").mkdir()
    code, out, err = cli(capsys, "identify-track", "soft", "hard", "--out", "out")
    one_line_error(code, err, "identified track hard.coupling.k_cy", "-5.0")
    assert calls == ["soft", "hard"] and list((in_tmp / "out").iterdir()) == []
    code, out, err = cli(capsys, "identify-track", "soft", "--out", "out", "--json")
    assert code == 0, err
    written = bt.presets.track(in_tmp / "out" / "track-soft_reference.toml")   # the reference-model set
    assert written == dataclasses.replace(good, name="soft_reference")


def test_contact_fault_classes():
    """The fault detector on synthetic histories: persistent loss, bounce, blow-up, NaN."""
    from bogietrack._faults import contact_fault

    t = np.linspace(0.0, 0.1, 1001)
    names = bt.defaults.WHEELS
    q = np.full((4, t.size), 6e4)
    assert contact_fault(t, q, 6e4, names) == (None, None)
    off = q.copy()
    off[:, t > 0.05] = 0.0                                   # leaves the rails for good
    fault, _ = contact_fault(t, off, 6e4, names)
    assert fault.startswith("contact lost on every wheel at t = 0.0501 s (to the end of the run)")
    bounce = q.copy()
    bounce[:, (t > 0.05) & (t < 0.055)] = 0.0                # 4 ms in the air: a bounce
    fault, note = contact_fault(t, bounce, 6e4, names)
    assert fault is None and "bounces of at most 4.8 ms" in note and "ws2/right" in note
    long = q.copy()
    long[:, (t > 0.02) & (t < 0.05)] = 0.0                   # 30 ms: left the rails
    assert "for 29.8 ms" in contact_fault(t, long, 6e4, names)[0]
    big = q.copy()
    big[2, 500] = 1e9
    assert "diverged" in contact_fault(t, big, 6e4, names)[0]
    nan = q.copy()
    nan[1, 700] = np.nan
    assert contact_fault(t, nan, 6e4, names)[0] == "non-finite contact force at t = 0.07 s"


def test_nan_force_at_the_first_step_is_a_marked_failure(small_system):
    res = small_system.simulate(0.002, basis_f_max=300.0, force=lambda t: {"frame/z": float("nan")})
    assert not res.success and "became non-finite" in res.message and "t = 0 s" in res.message
    assert res.t.size <= 1
    import json

    json.dumps(res.to_dict(), allow_nan=False)


def test_warnings_are_one_line_and_the_display_is_restored(capsys, monkeypatch):
    import warnings

    names = bt.presets.names
    shown = warnings.showwarning

    def noisy(*a, **k):
        warnings.warn("overflow in\nsomething", RuntimeWarning)
        return names(*a, **k)

    monkeypatch.setattr(bt.presets, "names", noisy)
    with warnings.catch_warnings():
        warnings.simplefilter("always")
        code, out, err = cli(capsys, "presets")
    assert code == 0 and err == "bogietrack: warning: RuntimeWarning: overflow in something\n"
    assert warnings.showwarning is shown


@pytest.mark.parametrize("change,words", [
    (lambda b: dataclasses.replace(b, wheelset=dataclasses.replace(b.wheelset, axle_length=2.3)),
     "bogie.wheelset.segments"),
    (lambda b: dataclasses.replace(b, wheel=dataclasses.replace(b.wheel, y_0=0.05)), "bogie.wheel.y_0"),
    (lambda b: dataclasses.replace(b, wheel=dataclasses.replace(b.wheel, y_e=0.065)), "bogie.wheel.y_0"),
])
def test_inconsistent_bogie_built_in_python_refused(bogie, hard, change, words):
    """Relations between numbers are checked where a System is made, as for a file.

    A bogie whose axle segments no longer add up to its axle length (it ran its
    modes before), or whose nominal contact lies in the fillet or beyond the tread
    (refused only by the simulation before), is a ParameterError at once.
    """
    with pytest.raises(bt.ParameterError, match=words.replace(".", r"\.")):
        bt.System(change(bogie), hard)


def test_range_sampler_keeps_the_relations():
    """``scripts/sample_ranges.py`` draws sets whose relations hold (only the ranges can refuse them)."""
    import importlib.util

    path = Path(__file__).resolve().parents[2] / "scripts" / "sample_ranges.py"
    spec = importlib.util.spec_from_file_location("sample_ranges_script", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    rng = np.random.default_rng(6)
    made = 0
    for k in range(12):
        b, t, v0 = mod.sample(rng, 1.0, k)
        assert sum(s.length for s in b.wheelset.segments) == pytest.approx(b.wheelset.axle_length)
        assert b.wheel.y_f < b.wheel.y_0 < b.wheel.y_e and 20.0 <= v0 <= 90.0
        try:
            bt.System(b, t, v0=v0)
            made += 1
        except bt.ParameterError as exc:
            assert "plausible range" in str(exc), exc
    assert made >= 6
    assert mod.outcome(lambda: (_ for _ in ()).throw(bt.ParameterError("x", 1, "y")), 5).startswith("ParameterError")
    # the non-finite check reads the arrays (to_dict() would already show a NaN as null)
    assert mod.nonfinite({"a": [np.array([1.0, np.nan])]}) and mod.nonfinite(complex(np.inf, 0.0))
    assert not mod.nonfinite({"a": (np.arange(3.0), 2.0, "text", None)})


def test_reference_resonance_not_found_is_explained(tmp_path):
    """A reference resonance the search cannot find is NaN only with "not found" beside it.

    Found by ``scripts/sample_ranges.py`` (its first set for seed 7): the lateral
    anti-phase resonance between sleepers of a heavily damped support is neither a
    peak nor a peak of the less damped track.  The result says so in
    ``extra["reference_method"]``, its JSON has ``null`` there, the table says
    "not found" and the figure draws the others.
    """
    import importlib.util

    path = Path(__file__).resolve().parents[2] / "scripts" / "sample_ranges.py"
    spec = importlib.util.spec_from_file_location("sample_ranges_script", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    b, t, v0 = mod.sample(np.random.default_rng(7), 0.5, 0)
    r = bt.System(b, t, v0=v0).track_receptance()
    method = r.extra["reference_method"]
    missing = [(di, p, i) for di, d in r.reference_resonances_hz.items() for p, fs in d.items()
               for i, f in enumerate(fs) if not np.isfinite(f)]
    assert missing                                   # the case still has one
    for di, p, i in missing:
        assert method[di][p][i] == "not found"
    assert all(np.isfinite(r.reference_resonances_hz[di][p][i]) for di in method for p in method[di]
               for i, m in enumerate(method[di][p]) if m != "not found")
    json.dumps(r.to_dict(), allow_nan=False)
    r.plot(str(tmp_path / "track.png"))
    from bogietrack.results import TracksComparison

    assert "not found" in TracksComparison(results=[r]).table()
