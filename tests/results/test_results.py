"""One result contract for every result: JSON-ready summaries, save/load round trips,
plots onto an Axes or into a file without touching the backend; System builds each
model part once."""

import dataclasses
import json

import matplotlib
import numpy as np
import pytest

import bogietrack as bt
from bogietrack.results import Result

FREQS = np.linspace(5.0, 300.0, 24)


def assert_same(a, b, path="r"):
    """Equal to the last bit: arrays by dtype, shape and bytes; floats exactly (NaN == NaN)."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        assert isinstance(a, np.ndarray) and isinstance(b, np.ndarray), path
        assert a.dtype == b.dtype and a.shape == b.shape, path
        assert a.tobytes() == b.tobytes(), path
    elif dataclasses.is_dataclass(a) and not isinstance(a, type):
        assert type(a) is type(b), path
        for f in dataclasses.fields(a):
            assert_same(getattr(a, f.name), getattr(b, f.name), f"{path}.{f.name}")
    elif isinstance(a, dict):
        assert isinstance(b, dict) and list(a) == list(b), path
        for k in a:
            assert_same(a[k], b[k], f"{path}[{k!r}]")
    elif isinstance(a, (list, tuple)):
        assert type(a) is type(b) and len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same(x, y, f"{path}[{i}]")
    elif isinstance(a, float) and np.isnan(a):
        assert isinstance(b, float) and np.isnan(b), path
    else:
        assert type(a) is type(b) and a == b, f"{path}: {a!r} != {b!r}"


@pytest.fixture(scope="module")
def results(system_hard_small, tmp_path_factory):
    from bogietrack.studies import run_sweep

    s = system_hard_small
    trk = s.track_receptance(freqs=FREQS)
    out = {
        "track_receptance": trk,
        "track_receptance_no_reference": s.track_receptance(freqs=FREQS, with_reference=False),
        "tracks": bt.results.TracksComparison([trk, s.track_receptance(freqs=FREQS, with_reference=False)]),
        "modes": s.modes(bending_f_max=30.0, torsion_f_max=400.0, campbell=[0.0, 120.0]),
        "frf": s.frf(FREQS, basis_f_max=400.0, formula="paper"),
        "simulation": s.simulate(0.004, basis_f_max=400.0),
        "wheelset_modes": s.wheelset_modes(bending_f_max=120.0, torsion_f_max=400.0),
        "sweep": run_sweep(tmp_path_factory.mktemp("sweep"), [50.0, 60.0], t_end=0.004, basis_f_max=60.0,
                           frf_freqs=FREQS),
    }
    return out


KINDS = ["track_receptance", "track_receptance_no_reference", "tracks", "modes", "frf", "simulation",
         "wheelset_modes", "sweep"]


@pytest.mark.parametrize("kind", KINDS)
def test_to_dict_is_strict_json(results, kind):
    d = results[kind].to_dict()
    text = json.dumps(d, allow_nan=False)
    assert json.loads(text) == d


@pytest.mark.parametrize("kind", KINDS)
def test_npz_round_trip_to_the_last_bit(results, kind, tmp_path):
    r = results[kind]
    p = r.save(tmp_path / "r.npz")
    back = bt.load(p)
    assert type(back) is type(r)
    assert_same(r, back)
    assert back.to_dict() == r.to_dict()


@pytest.mark.parametrize("kind", KINDS)
def test_json_round_trip_of_the_summary(results, kind, tmp_path):
    r = results[kind]
    back = bt.load(r.save(tmp_path / "r.json"))
    assert type(back) is type(r) and back.summary_only
    assert back.to_dict() == r.to_dict()
    assert back.meta["bogietrack_version"] == bt.__version__
    with pytest.raises(bt.ParameterError, match="no arrays"):
        back.plot(tmp_path / "x.png")


@pytest.mark.parametrize("kind", KINDS)
def test_files_carry_version_parameters_and_settings(results, kind, tmp_path):
    r = results[kind]
    meta = json.loads(r.save(tmp_path / "r.json").read_text())["bogietrack"]
    assert meta["format"]["name"] == "bogietrack-result" and meta["kind"] == r.kind
    if kind != "tracks":
        assert meta["meta"]["parameters"]["bogie"].startswith('kind = "bogie"')
        assert "settings" in meta["meta"]
        # the parameter text reads back into the same bogie
        p = tmp_path / "b.toml"
        p.write_text(meta["meta"]["parameters"]["bogie"])
        assert bt.presets.bogie(str(p)) == bt.presets.bogie("25ANa")


@pytest.mark.parametrize("kind", [k for k in KINDS if k != "modes"])
def test_plot_into_file_and_onto_axes_without_backend_change(results, kind, tmp_path):
    backend = matplotlib.get_backend()
    r = results[kind]
    fig = r.plot(tmp_path / "f.png")
    assert (tmp_path / "f.png").stat().st_size > 0 and fig is not None
    from matplotlib.figure import Figure

    nr, nc, _ = r.panels
    host = Figure()
    axes = host.subplots(nr, nc, squeeze=False)
    assert r.plot(axes if axes.size > 1 else axes[0, 0]) is host
    assert matplotlib.get_backend() == backend


def test_modes_plot_directory_and_each_figure(results, tmp_path):
    r = results["modes"]
    figs = r.plot(tmp_path / "figs")
    assert len(figs) == 3
    assert {p.name for p in (tmp_path / "figs").iterdir()} == {
        "fig06_bending_modes.png", "fig07_torsion_modes.png", "campbell.png"}
    for which in ("bending", "torsion", "campbell"):
        assert r.plot(tmp_path / f"{which}.pdf", figure=which) is not None


def test_failed_plot_writes_nothing(results, tmp_path):
    with pytest.raises(bt.ParameterError, match="suffix"):
        results["frf"].plot(tmp_path / "f.unknownsuffix")
    with pytest.raises(bt.ParameterError, match="does not exist"):
        results["frf"].plot(tmp_path / "missing" / "f.png")
    assert list(tmp_path.iterdir()) == []


def test_load_refuses_foreign_truncated_and_newer_files(results, tmp_path):
    (tmp_path / "a.json").write_text('{"x": 1}')
    with pytest.raises(bt.ParameterError, match="not a bogietrack result"):
        bt.load(tmp_path / "a.json")
    p = results["frf"].save(tmp_path / "b.npz")
    (tmp_path / "c.npz").write_bytes(p.read_bytes()[: p.stat().st_size // 2])
    with pytest.raises(bt.ParameterError, match="not a readable"):
        bt.load(tmp_path / "c.npz")
    doc = json.loads(results["frf"].save(tmp_path / "d.json").read_text())
    doc["bogietrack"]["format"]["version"] = 99
    (tmp_path / "d.json").write_text(json.dumps(doc))
    with pytest.raises(bt.ParameterError, match="newer"):
        bt.load(tmp_path / "d.json")


def test_every_result_kind_is_covered():
    kinds = {c.kind for c in _subclasses(Result)}
    assert kinds == {"track_receptance", "tracks", "modes", "frf", "simulation", "wheelset_modes", "sweep"}


def _subclasses(cls):
    for c in cls.__subclasses__():
        yield c
        yield from _subclasses(c)


def test_modal_model_built_once_for_frf_then_simulate(bogie, hard, monkeypatch):
    from bogietrack.analysis import ModalModel

    calls = []
    init = ModalModel.__init__

    def counting(self, *a, **k):
        calls.append(1)
        init(self, *a, **k)

    monkeypatch.setattr(ModalModel, "__init__", counting)
    s = bt.System(bogie, hard, v0=75.6)
    s.frf(FREQS, basis_f_max=300.0)
    s.simulate(0.002, basis_f_max=300.0)
    s.frf(FREQS, basis_f_max=300.0)
    assert len(calls) == 1 and s.builds["modal_model"] == 1
    s.simulate(0.002, basis_f_max=250.0)            # another basis is another model
    assert len(calls) == 2


def test_system_parameters_are_immutable(system_hard_small):
    with pytest.raises(AttributeError):
        system_hard_small.v0 = 10.0
    with pytest.raises(AttributeError):
        system_hard_small.track = None


def test_cli_modes_default_equals_system_modes(capsys, bogie, hard):
    from bogietrack.cli import main

    assert main(["modes", "--json", "--bending-fmax", "30", "--torsion-fmax", "300"]) == 0
    cli = json.loads(capsys.readouterr().out)
    api = bt.System(bogie, hard).modes(bending_f_max=30.0, torsion_f_max=300.0).to_dict()
    assert cli["bending_hz"] == api["bending_hz"] and cli["Omega_rad_per_s"] == api["Omega_rad_per_s"]
    assert cli["torsion_hz"] == api["torsion_hz"]
