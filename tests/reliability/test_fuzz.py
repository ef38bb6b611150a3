"""Fuzz of the TOML loaders and of every CLI command's options (hypothesis).

The default run tries a fast subset; ``pytest -m slow tests/reliability`` tries a
few thousand inputs.  Every input must end in a result (the loaders: a Bogie or
Track whose every number is in range; the CLI: the analysis started with sane
arguments, or exit 0 for the listing commands) or in the one-line
``ParameterError`` (exit 2) -- never an exception of another kind, a traceback,
a multi-line message, a hang, a file written by a refused command.

The CLI fuzz replaces the analyses by a stub that records its arguments and stops
(``Reached``): it checks the argument checks, which run before any computation;
the analyses themselves are tested elsewhere.
"""

import collections
import math
import re
import signal

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import bogietrack as bt
import bogietrack.studies  # noqa: F401  (stubbed below)
from bogietrack.cli import main

FAST = dict(max_examples=120, deadline=None, suppress_health_check=list(HealthCheck))
SLOW = dict(max_examples=3000, deadline=None, suppress_health_check=list(HealthCheck))
TALLY = collections.Counter()
ONE_LINE = re.compile(r"^bogietrack( [a-z-]+)*: error: .+$")


class Reached(BaseException):
    """The analysis was called: every argument check passed."""


class Hang(BaseException):
    pass


def _alarm(signum, frame):
    raise Hang()


@pytest.fixture(scope="module", autouse=True)
def report():
    yield
    if TALLY:
        print("\nreliability fuzz:", dict(sorted(TALLY.items())))


# ----------------------------------------------------------------------------- TOML loaders
NUM_LINE = re.compile(r"value = ([^,]+),")
TOKENS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(
        lambda x: "nan" if math.isnan(x) else ("inf" if x == math.inf else "-inf" if x == -math.inf else repr(x))),
    st.integers(-10**20, 10**20).map(str),
    st.sampled_from(["true", '"abc"', "[1, 2]", "{}", "1e400", "-0.0", "0", '""', "1_000", "0x10", "1979-05-27"]))


@st.composite
def mutated_preset(draw):
    kind = draw(st.sampled_from(["bogie", "track"]))
    name = draw(st.sampled_from(bt.presets.names(kind)))
    lines = bt.presets.text(kind, name).splitlines()
    for _ in range(draw(st.integers(1, 3))):
        op = draw(st.sampled_from(["value", "value", "scale", "delete", "duplicate", "unknown", "unit",
                                   "truncate", "bytes", "kind"]))
        i = draw(st.integers(0, len(lines) - 1))
        num = [k for k, ln in enumerate(lines) if NUM_LINE.search(ln)]
        if op in ("value", "scale", "unit") and num:
            i = draw(st.sampled_from(num))
        ln = lines[i]
        if op == "value" and NUM_LINE.search(ln):
            lines[i] = NUM_LINE.sub(f"value = {draw(TOKENS)},", ln, count=1)
        elif op == "scale" and NUM_LINE.search(ln):
            v = NUM_LINE.search(ln).group(1)
            f = draw(st.sampled_from([1e3, 1e-3, -1.0, 1e6, 10.0, 0.1]))
            try:
                lines[i] = NUM_LINE.sub(f"value = {float(v) * f!r},", ln, count=1).replace("value = inf,", "value = inf,")
            except ValueError:
                pass
        elif op == "delete":
            del lines[i]
        elif op == "duplicate":
            lines.insert(i, ln)
        elif op == "unknown":
            lines.insert(i, draw(st.sampled_from(["foo = 1", "mass = 3", "[extra]", "[[wheelset.rings]]",
                                                  "kind = 5", "name = 3"])))
        elif op == "unit":
            lines[i] = re.sub(r'unit = "[^"]*"', f'unit = "{draw(st.sampled_from(["mm", "", "kg", "N/mm"]))}"', ln)
        elif op == "truncate":
            text = "\n".join(lines)
            return kind, text[:draw(st.integers(0, len(text)))].encode()
        elif op == "bytes":
            return kind, draw(st.binary(min_size=0, max_size=200))
        elif op == "kind":
            lines = [f'kind = "{"track" if kind == "bogie" else "bogie"}"' if x.startswith("kind =") else x
                     for x in lines]
    return kind, ("\n".join(lines) + "\n").encode()


def _check_loader(tmp_path, kind, data):
    p = tmp_path / "fuzz.toml"
    p.write_bytes(data)
    signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(20)
    try:
        obj = bt.presets.load(kind, p)
    except bt.ParameterError as exc:
        assert "\n" not in str(exc)
        TALLY["toml: ParameterError"] += 1
        return
    except Hang:
        TALLY["toml: HANG"] += 1
        raise AssertionError("loader hang")
    except Exception as exc:  # noqa: BLE001  any other exception is a defect
        TALLY["toml: other exception"] += 1
        raise AssertionError(f"{type(exc).__name__}: {exc}") from exc
    finally:
        signal.alarm(0)
    # accepted: every number in its allowed and plausible range, and a System takes it
    from bogietrack.params import Bogie, Track

    assert isinstance(obj, Bogie if kind == "bogie" else Track)
    TALLY["toml: loaded"] += 1
    if kind == "bogie":
        bt.System(obj, bt.presets.track("hard"))
    else:
        bt.System(bt.presets.bogie("25ANa"), obj)


@settings(**FAST)
@given(case=mutated_preset())
def test_fuzz_toml_loader(tmp_path, case):
    _check_loader(tmp_path, *case)


@pytest.mark.slow
@settings(**SLOW)
@given(case=mutated_preset())
def test_fuzz_toml_loader_slow(tmp_path, case):
    _check_loader(tmp_path, *case)


# ----------------------------------------------------------------------------- CLI options
FLOAT = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.floats(-1e4, 1e4).map(lambda x: f"{x:g}"),
    st.sampled_from(["0", "-1", "1e400", "abc", "", "1,5", "nan", "-inf", "1e-300", "0x10"]))


def num(lo, hi):
    """Two times in three in the allowed range, else anything (FLOAT)."""
    return st.integers(0, 2).flatmap(lambda k: st.floats(lo, hi).map(repr) if k else FLOAT)


INT = st.one_of(st.integers(-10**6, 10**6).map(str), st.sampled_from(["0", "1", "2", "11", "1.5", "x", ""]))
PATH_OUT = st.sampled_from(["out.png", "out.json", "out.npz", "out", "/missing/x.png", "d", "out.xyz", "",
                            "out.toml", "out.pdf", "existing.png", "d/out.png", "x.md"])
PRESET_T = st.sampled_from(["hard", "soft", "very_hard", "nope", "./nope", "bin.toml", "bad.toml", "none", "",
                            "d", "25ANa"])
PRESET_B = st.sampled_from(["25ANa", "nope", "./nope", "bin.toml", "mm.toml", "hard", ""])
WHEEL = st.sampled_from(["ws1/left", "ws1/right", "ws2/left", "ws2/right", "ws3/left", "", "left"])
PATH_DIR = st.sampled_from(["d", "new_dir", "/missing/dir", "existing.png", "", "d/sub"])
GRID = st.sampled_from(["30:90:13", "30:90:0", "90:30:3", "a:b:c", "1:2", "30:90:100000", "1:1:1"])
FILE_IN = st.sampled_from(["nope.npz", "existing.png", "bin.toml", "bad.toml", "", "d", "nope.json"])

EXC = {"--corrugation": st.sampled_from(["0.06,10e-6,right", "0.06,10e-6", "x", "0,1e-6,left", "0.06,-1,both",
                                         "0.06,1e-5,middle", "", "0.5,2e-6,left", "0.01,1e-6"]),
       "--polygon": st.sampled_from(["20,5e-5", "20,5e-5,0,ws1/right", "0,1e-5", "a,b", "20,5e-5,0,ws9/left",
                                     "3,1e-5,0,all", "50,1e-5"]),
       "--roughness": st.sampled_from(["iso3095", "iso3095,1", "nope", "iso3095,1,0.01,0.1", "bin.toml",
                                       "iso3095,x", "iso3095,2,0.1"])}

SPEC = {
    "presets": {"--json": None},
    "preset": {},
    "track": {"--track": PRESET_T, "--bogie": PRESET_B, "--json": None, "--plot": PATH_OUT, "--save": PATH_OUT},
    "tracks": {"--bogie": PRESET_B, "--json": None, "--plot": PATH_OUT, "--save": PATH_OUT},
    "identify-track": {"--out": st.sampled_from(["d", "/missing/dir", "existing.png", ".", ""]),
                       "--half-wheelbase": num(0.5, 2.0), "--json": None, "-q": None, "-v": None},
    "modes": {"--bogie": PRESET_B, "--track": PRESET_T, "--v0": num(1.0, 120.0), "--spin": num(-500.0, 500.0), "--omega": FLOAT,
              "--bending-fmax": num(1.0, 2000.0), "--fmax": FLOAT, "--torsion-fmax": num(1.0, 5000.0),
              "--campbell": st.one_of(st.integers(0, 101).map(str), INT),
              "--wheelset-only": None, "--free": None, "--springs": st.tuples(num(1e4, 1e9), num(1e4, 1e9)), "--json": None,
              "--plot": PATH_OUT, "--save": PATH_OUT, "-q": None, "-v": None},
    "frf": {"--bogie": PRESET_B, "--track": st.lists(PRESET_T, min_size=1, max_size=3), "--v0": num(1.0, 120.0),
            "--wheel": WHEEL, "--fmin": num(0.0, 100.0), "--fmax": num(0.0, 1300.0), "--df": num(0.0, 50.0),
            "--basis-fmax": num(1.0, 5000.0),
            "--output": st.sampled_from(["wheel", "rail", "relative", "contact_force", "x"]), "--json": None,
            "--arrays": None, "--plot": PATH_OUT, "--save": PATH_OUT, "--log-f": None, "--no-log-f": None},
    "simulate": {"--bogie": PRESET_B, "--track": PRESET_T, "--v0": num(1.0, 120.0), "--t-end": num(0.0, 100.0), "--basis-fmax": num(1.0, 5000.0),
                 "--hertz": st.sampled_from(["nonlinear", "linear", "x"]),
                 "--creep": st.sampled_from(["nonlinear", "linear", "none", "x"]), "--curve-radius": st.one_of(num(-8000.0, -150.0), num(150.0, 8000.0)),
                 "--cant": num(0.0, 0.25), "--no-parametric": None, "--no-unbalance": None,
                 "--method": st.sampled_from(["RK45", "DOP853", "Radau", "BDF", "LSODA", "RK23", "Euler", ""]),
                 "--rtol": num(1e-10, 1e-3), "--json": None, "--plot": PATH_OUT, "--save": PATH_OUT,
                 "-q": None, "-v": None, "--corrugation": EXC["--corrugation"], "--polygon": EXC["--polygon"],
                 "--roughness": EXC["--roughness"], "--t-from": num(0.0, 1.0), "--t-to": num(0.0, 1.0)},
    "identify-bogie": {"--bogie": PRESET_B, "--track": PRESET_T, "--spin": num(-500.0, 500.0), "--max-nfev": st.one_of(st.integers(1, 10000).map(str), INT),
                       "--out": PATH_OUT, "--table": PATH_OUT, "--dry-run": None, "--json": None,
                       "-q": None, "-v": None},
    # the study commands (their work is stubbed like the analyses: these check the arguments)
    "paper": {"--out": PATH_DIR, "--quick": None, "--json": None, "-q": None, "-v": None},
    "run": {"--out": PATH_DIR, "--json": None, "-q": None, "-v": None},
    "rerun": {"--save": PATH_OUT, "--json": None},
    "config": {},
    "sweep": {"--out": PATH_DIR, "--v0": st.lists(st.one_of(num(1.0, 120.0), GRID), min_size=1, max_size=3),
              "--track": st.lists(PRESET_T, min_size=1, max_size=2), "--bogie": PRESET_B,
              "--curve-radius": st.lists(st.one_of(num(-8000.0, -150.0), num(150.0, 8000.0), st.just("inf")),
                                         min_size=1, max_size=2),
              "--cant": st.lists(num(0.0, 0.25), min_size=1, max_size=2),
              "--amplitude": st.lists(num(0.0, 10.0), min_size=1, max_size=2),
              **EXC,
              "--t-end": num(0.0, 100.0), "--t-from": num(0.0, 100.0), "--basis-fmax": num(1.0, 5000.0),
              "--hertz": st.sampled_from(["nonlinear", "linear", "x"]),
              "--creep": st.sampled_from(["nonlinear", "linear", "none", "x"]), "--no-parametric": None,
              "--no-unbalance": None, "--method": st.sampled_from(["RK45", "DOP853", "Euler", ""]),
              "--rtol": num(1e-10, 1e-3), "--workers": INT, "--no-plot": None, "--json": None, "-q": None, "-v": None},
}


@st.composite
def argv(draw):
    cmd = draw(st.sampled_from(sorted(SPEC)))
    if cmd == "preset":
        return ["preset", "show", draw(st.one_of(PRESET_T, PRESET_B))] + draw(
            st.sampled_from([[], ["--kind", "bogie"], ["--kind", "track"], ["--kind", "x"]]))
    out = [cmd]
    if cmd == "tracks":
        out += draw(st.lists(PRESET_T, max_size=3))
    if cmd == "identify-track":
        out += draw(st.lists(st.sampled_from(["soft", "hard", "very_hard", "medium"]), max_size=2))
    if cmd == "config":
        return ["config", "init"] + draw(st.sampled_from([[], ["--force"], ["x", "y"]]))
    if cmd in ("rerun", "run"):
        out += draw(st.lists(FILE_IN, min_size=0, max_size=2))
    spec = SPEC[cmd]
    for opt in draw(st.lists(st.sampled_from(sorted(spec)), max_size=6)):  # with repeats
        strat = spec[opt]
        if strat is None:
            out.append(opt)
            continue
        v = draw(strat)
        vals = list(v) if isinstance(v, (list, tuple)) else [v]
        if len(vals) == 1 and draw(st.booleans()):
            out.append(f"{opt}={vals[0]}")
        else:
            out += [opt] + vals
    return out


def _stub(name, record):
    def f(*a, **kw):
        record.append((name, a, kw))
        raise Reached()
    return f


@pytest.fixture
def cli_env(tmp_path_factory, monkeypatch):
    d = tmp_path_factory.mktemp("cli")
    (d / "d").mkdir()
    (d / "existing.png").write_text("x")
    (d / "bin.toml").write_bytes(bytes(range(256)))
    (d / "bad.toml").write_text("kind = 'track'\nname = 3\n")
    (d / "mm.toml").write_text(bt.presets.text("bogie", "25ANa").replace(
        'radius = { value = 0.46, unit = "m"', 'radius = { value = 460.0, unit = "m"'))
    monkeypatch.chdir(d)
    record = []
    for m in ("track_receptance", "modes", "wheelset_modes", "frf", "simulate"):
        monkeypatch.setattr(bt.System, m, _stub(m, record))
    monkeypatch.setattr(bt.track, "identify_track", _stub("identify_track", record))
    monkeypatch.setattr(bt.bogie, "identify_bogie", _stub("identify_bogie", record))
    for m in ("run_sweep", "paper_report", "run_config"):
        monkeypatch.setattr(bt.studies, m, _stub(m, record))
    monkeypatch.setattr(bt, "rerun", _stub("rerun", record))
    return d, record


def _sane_call(name, a, kw):
    """Independent check that an accepted command passes sane numbers to the analysis."""
    def finite(x):
        return isinstance(x, (int, float)) and math.isfinite(x)

    if a and isinstance(a[0], bt.System):
        s = a[0]
        assert 0 < s.v0 <= 120 and abs(s.Omega) <= 1e4
    if name == "frf":
        import numpy as np

        f = np.asarray(a[1])
        assert f.size >= 1 and np.all(np.isfinite(f)) and np.all(f > 0)
        assert kw["basis_f_max"] >= f.max() and finite(kw["basis_f_max"])
    if name == "simulate":
        assert 0 < a[1] <= 100 and 1e-10 <= kw["run"]["rtol"] <= 1e-3
        h = kw.get("roughness")
        assert h is None or (isinstance(h, bt.analysis.RoughnessInput) and h.excitations
                             and all(0 < f <= 1300 for f in h.lines_hz()) and h.v0 == a[0].v0)
        R = kw.get("curve_radius", math.inf)
        assert R == math.inf or abs(R) >= 150
    if name == "modes":
        assert 1 <= kw["bending_f_max"] <= 2000 and 1 <= kw["torsion_f_max"] <= 5000
        cd = kw.get("campbell")
        assert cd is None or 2 <= len(cd) <= 101
    if name == "identify_bogie":
        assert 1 <= kw["max_nfev"] <= 10_000
    if name == "run_sweep":
        import numpy as np

        v = np.asarray(a[1], dtype=float)
        assert v.size >= 1 and np.all(np.isfinite(v)) and np.all((v > 0) & (v <= 120))


def _check_cli(capsys, env, args):
    d, record = env
    before = sorted(p.name for p in d.rglob("*"))
    record.clear()
    signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(30)
    try:
        code = main(args)
    except Reached:
        code = "reached"
    except Hang:
        TALLY["cli: HANG"] += 1
        raise AssertionError(f"hang: {args}")
    finally:
        signal.alarm(0)
    out, err = capsys.readouterr()
    assert "Traceback" not in err, (args, err)
    assert "internal error" not in err, (args, err)
    if code == "reached":
        TALLY["cli: analysis started"] += 1
        _sane_call(*record[0])
    elif code == 2:
        TALLY["cli: exit 2, one line"] += 1
        lines = err.strip().splitlines()
        assert len(lines) == 1 and ONE_LINE.match(lines[0]), (args, err)
        assert out == "", (args, out)
    elif code == 0:
        TALLY["cli: exit 0"] += 1
        assert args[0] in ("presets", "preset", "config") or "--help" in args, (args, out, err)
        assert out.strip(), args
    else:
        TALLY[f"cli: exit {code}"] += 1
        raise AssertionError(f"exit {code}: {args}: {err}")
    assert sorted(p.name for p in d.rglob("*")) == before, f"files written by {args}"


@settings(**FAST)
@given(args=argv())
def test_fuzz_cli_options(capsys, cli_env, args):
    _check_cli(capsys, cli_env, args)


@pytest.mark.slow
@settings(**SLOW)
@given(args=argv())
def test_fuzz_cli_options_slow(capsys, cli_env, args):
    _check_cli(capsys, cli_env, args)


# ----------------------------------------------------------------------------- real runs
@st.composite
def valid_run(draw):
    """A valid frf or simulate command line with a small problem, run for real."""
    trk = draw(st.sampled_from(["soft", "hard", "very_hard"]))
    v0 = draw(st.floats(20.0, 80.0))
    if draw(st.booleans()):
        fmin = draw(st.floats(1.0, 50.0))
        fmax = draw(st.floats(fmin, 200.0))
        df = draw(st.floats(max((fmax - fmin) / 40.0, 0.5), 50.0))
        return ["frf", "--track", trk, "--v0", repr(v0), "--fmin", repr(fmin), "--fmax", repr(fmax),
                "--df", repr(df), "--basis-fmax", repr(max(fmax, 150.0)), "--json", "--arrays",
                "--wheel", draw(st.sampled_from(["ws1/left", "ws1/right", "ws2/left", "ws2/right"]))]
    out = ["simulate", "--track", trk, "--v0", repr(v0), "--t-end", repr(draw(st.floats(0.002, 0.01))),
           "--basis-fmax", "200", "--json", "--hertz", draw(st.sampled_from(["nonlinear", "linear"])),
           "--creep", draw(st.sampled_from(["nonlinear", "linear", "none"]))]
    if draw(st.booleans()):
        out += ["--curve-radius", repr(draw(st.sampled_from([-1, 1])) * draw(st.floats(2000.0, 8000.0))),
                "--cant", repr(draw(st.floats(0.0, 0.15)))]
    return out


@pytest.mark.slow
@settings(max_examples=25, deadline=None, suppress_health_check=list(HealthCheck))
@given(args=valid_run())
def test_fuzz_cli_real_runs_slow(capsys, args):
    import json

    def refuse(c):
        raise ValueError(c)

    signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(300)
    try:
        code = main(args)
    finally:
        signal.alarm(0)
    out, err = capsys.readouterr()
    assert code == 0, (args, err)
    d = json.loads(out, parse_constant=refuse)
    TALLY[f"real run: {args[0]} exit 0"] += 1
    if args[0] == "frf":
        f = d["freqs_hz"]
        fmin, fmax = float(args[args.index("--fmin") + 1]), float(args[args.index("--fmax") + 1])
        assert f[0] == pytest.approx(fmin) and fmin <= f[-1] <= fmax * (1 + 1e-12)
        assert all(a is not None and a > 0 for x in d["abs_receptance_m_per_n"].values() for a in x)
    else:
        assert d["success"], d["message"]
        q0 = d["info"]["static_wheel_load_n"]
        means = d["summary"]["Q"]["mean"]
        assert all(0.3 * q0 < m < 1.7 * q0 for m in means), means


# ----------------------------------------------------------------------------- API
ANY = st.one_of(st.none(), st.booleans(), st.integers(-10, 10**6), st.floats(allow_nan=True, allow_infinity=True),
                st.text(max_size=5), st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=4),
                st.just({}))


def mostly(valid):
    """Three times in four a valid value, else anything (not st.one_of, which flattens ANY's branches)."""
    return st.integers(0, 3).flatmap(lambda k: valid if k else ANY)


@st.composite
def api_call(draw):
    kind = draw(st.sampled_from(["frf", "simulate"]))
    if kind == "frf":
        freqs = draw(mostly(st.lists(st.floats(0.5, 300.0), min_size=1, max_size=6)))
        kw = {"wheel": draw(mostly(st.sampled_from(bt.defaults.WHEELS))),
              "residual": draw(mostly(st.booleans())),
              "formula": draw(mostly(st.sampled_from(["complex", "paper"])))}
        return kind, (freqs,), {k: v for k, v in kw.items() if draw(st.booleans())}
    t_end = draw(mostly(st.floats(1e-4, 2e-3)))
    kw = {"hertz": draw(mostly(st.sampled_from(["nonlinear", "linear"]))),
          "creep": draw(mostly(st.sampled_from(["nonlinear", "linear", "none"]))),
          "parametric": draw(mostly(st.booleans())), "unbalance": draw(mostly(st.booleans())),
          "run": draw(mostly(st.fixed_dictionaries({}, optional={
              "rtol": mostly(st.floats(1e-9, 1e-4)), "n_out": mostly(st.integers(2, 50)),
              "method": mostly(st.sampled_from(["RK45", "DOP853", "LSODA"]))})))}
    kw = {k: v for k, v in kw.items() if draw(st.booleans())}
    curve = draw(st.sampled_from(["straight", "curve", "any"]))
    if curve == "curve":
        kw["curve_radius"] = draw(st.sampled_from([-1.0, 1.0])) * draw(st.floats(150.0, 8000.0))
        kw["cant"] = draw(st.floats(0.0, 0.2))
    elif curve == "any":
        kw["curve_radius"], kw["cant"] = draw(ANY), draw(ANY)
    return kind, (t_end,), kw


def _check_api(system, call):
    import json

    import numpy as np

    kind, args, kw = call
    try:
        res = getattr(system, kind)(*args, basis_f_max=300.0, **kw)
    except bt.ParameterError as exc:
        assert "\n" not in str(exc)
        TALLY["api: ParameterError"] += 1
        return
    json.dumps(res.to_dict(), allow_nan=False)
    if kind == "frf":
        assert np.array_equal(res.freqs, np.atleast_1d(np.asarray(args[0], dtype=float)))
        assert all(np.all(np.isfinite(v)) for v in res.receptance.values())
    else:
        assert res.message
        if res.success:
            assert np.all(np.isfinite(res.Q)) and np.all(res.Q >= 0)
    TALLY[f"api: {kind} result"] += 1


@settings(max_examples=40, deadline=None, suppress_health_check=list(HealthCheck))
@given(call=api_call())
def test_fuzz_api(small_system, call):
    _check_api(small_system, call)


@pytest.mark.slow
@settings(max_examples=1000, deadline=None, suppress_health_check=list(HealthCheck))
@given(call=api_call())
def test_fuzz_api_slow(small_system, call):
    _check_api(small_system, call)
