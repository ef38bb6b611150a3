"""The figures of every result: legends outside every data area, units spelt as units (µm),
titles that say what was computed (track, speed, curve, excited wheel), readable Fig. 6
captions, the plotted window of a simulation, and spectral lines rounded to their resolution."""

import re

import matplotlib.text
import numpy as np
import pytest
from matplotlib.transforms import Bbox

import bogietrack as bt
from bogietrack.cli import main

FREQS = np.linspace(5.0, 300.0, 24)


@pytest.fixture(scope="module")
def results(system_hard_small, tmp_path_factory):
    from bogietrack.studies import run_sweep

    s = system_hard_small
    trk = s.track_receptance(freqs=FREQS)
    curve = bt.System(s.bogie, s.track, v0=60.0)
    return {
        "track_receptance": trk,
        "tracks": bt.results.TracksComparison([trk, s.track_receptance(freqs=FREQS, with_reference=False)]),
        "modes": s.modes(bending_f_max=30.0, torsion_f_max=400.0, campbell=[0.0, 120.0]),
        "frf": s.frf(FREQS, basis_f_max=400.0),
        "simulation": s.simulate(0.0333, basis_f_max=300.0),
        "simulation_curve": curve.simulate(0.004, basis_f_max=300.0, curve_radius=-4000.0, cant=0.06),
        "wheelset_modes": s.wheelset_modes(bending_f_max=120.0, torsion_f_max=400.0),
        "sweep": run_sweep(tmp_path_factory.mktemp("sweep"), [50.0, 60.0], t_end=0.004, basis_f_max=60.0,
                           frf_freqs=FREQS),
    }


_DIR = []


def _path():
    """A new figure file in this module's temporary directory."""
    _DIR[1] += 1
    return _DIR[0] / f"f{_DIR[1]}.png"


@pytest.fixture(scope="module", autouse=True)
def _figure_dir(tmp_path_factory):
    _DIR[:] = [tmp_path_factory.mktemp("figures"), 0]


@pytest.fixture(scope="module")
def figures(results):
    figs = {}
    for kind, r in results.items():
        if kind == "modes":
            for which in ("bending", "torsion", "campbell"):
                figs[f"modes/{which}"] = r.plot(_path(), figure=which)
        else:
            figs[kind] = r.plot(_path())
    for f in figs.values():
        f.draw_without_rendering()
    return figs


def _texts(fig):
    return [t.get_text() for t in fig.findobj(matplotlib.text.Text) if t.get_text()]


def _legends(fig):
    return list(fig.legends) + [a.get_legend() for a in fig.axes if a.get_legend() is not None]


def _overlap(a, b):
    x = Bbox.intersection(a, b)
    return x is not None and x.width > 0.5 and x.height > 0.5


def test_every_figure_kind_is_checked(figures):
    assert set(figures) >= {"track_receptance", "tracks", "modes/bending", "modes/torsion", "modes/campbell",
                            "frf", "simulation", "simulation_curve", "wheelset_modes", "sweep"}


@pytest.mark.parametrize("name", ["track_receptance", "tracks", "modes/campbell", "frf", "simulation",
                                  "simulation_curve", "wheelset_modes", "sweep"])
def test_legends_lie_outside_every_data_area(figures, name):
    fig = figures[name]
    legends = _legends(fig)
    assert legends, f"{name} has no legend"
    fb = fig.bbox
    for leg in legends:
        lb = leg.get_window_extent()
        for ax in fig.axes:
            assert not _overlap(lb, ax.get_window_extent()), (name, [t.get_text() for t in leg.get_texts()])
        # inside the figure: a plain savefig (without bbox_inches="tight") keeps it
        assert fb.x0 - 0.5 <= lb.x0 and lb.x1 <= fb.x1 + 0.5 and fb.y0 - 0.5 <= lb.y0 and lb.y1 <= fb.y1 + 0.5, name


@pytest.mark.parametrize("name", ["track_receptance", "tracks", "modes/bending", "modes/torsion", "modes/campbell",
                                  "frf", "simulation", "simulation_curve", "wheelset_modes", "sweep"])
def test_micrometres_are_written_as_um_sign(figures, name):
    texts = _texts(figures[name])
    assert texts
    bad = [t for t in texts if re.search(r"\bum\b", t)]
    assert not bad, bad


def test_orbit_axes_in_micrometres(figures):
    texts = _texts(figures["simulation"])
    assert "w (\u00b5m)" in texts and "u (\u00b5m, down)" in texts


def _title(fig):
    return " ".join(t.get_text() for t in fig.texts)


def test_simulation_titles_name_track_speed_curve_and_cant(figures, results):
    straight = _title(figures["simulation"])
    assert "25ANa on the hard track, straight track, v0 = 55.6 m/s, Omega = 120.9 rad/s" in straight
    curve = _title(figures["simulation_curve"])
    assert "hard track, curve R0 = 4000 m (right), cant 0.06 m, v0 = 60 m/s" in curve
    assert results["simulation_curve"].title() in curve
    for name in ("simulation", "simulation_curve"):
        fig = figures[name]
        for t in fig.texts:
            tb = t.get_window_extent()
            assert fig.bbox.x0 <= tb.x0 and tb.x1 <= fig.bbox.x1, "title cut off"


def test_frf_title_names_the_excited_wheel_speed_and_spin(figures, results):
    ax = figures["frf"].axes[0]
    assert ax.get_title() == ("FRF, unit force pair at ws1/right (leading wheelset, right wheel)\n"
                              "v0 = 55.6 m/s, Omega = 120.9 rad/s")
    tb = ax.title.get_window_extent()
    assert figures["frf"].bbox.x0 <= tb.x0 and tb.x1 <= figures["frf"].bbox.x1   # not cut off
    assert ax.get_xscale() == "log"
    r = results["frf"]
    assert r.plot(_path(), log_f=False).axes[0].get_xscale() == "linear"
    assert r.plot(_path(), log_f=True).axes[0].get_xscale() == "log"
    with pytest.raises(bt.ParameterError, match="log_f"):
        r.plot(_path(), log_f="yes")


def test_cli_frf_log_f(capsys, tmp_path, monkeypatch):
    seen = []
    plot = bt.results.FRFResult.plot

    def spy(self, target=None, **kw):
        seen.append(plot(self, target, **kw).axes[0].get_xscale())
        return seen[-1]

    monkeypatch.setattr(bt.results.FRFResult, "plot", spy)
    base = ["frf", "--fmin", "5", "--fmax", "100", "--df", "5", "--basis-fmax", "150", "--plot"]
    assert main(base + [str(tmp_path / "a.png")]) == 0
    assert main(base + [str(tmp_path / "b.png"), "--no-log-f"]) == 0
    assert main(base + [str(tmp_path / "c.png"), "--log-f"]) == 0
    assert seen == ["log", "linear", "log"]
    assert main(["frf", "--no-log-f"]) == 2 and "--no-log-f" in capsys.readouterr().err


def test_bending_mode_captions_readable_and_inside_their_panels(system_hard_small):
    modes = system_hard_small.modes(bending_f_max=250.0, torsion_f_max=400.0)
    assert len(modes.bending) == 25
    fig = modes.plot(_path(), figure="bending")
    fig.draw_without_rendering()
    panels = list(fig.axes)
    assert len(panels) == 25
    fb = fig.bbox
    boxes = []
    for ax in panels:
        (cap,) = ax.texts
        assert cap.get_fontsize() >= 8.0 and ax.title.get_fontsize() >= 8.0
        cb, tb = cap.get_window_extent(), ax.title.get_window_extent()
        assert fb.x0 <= cb.x0 and cb.x1 <= fb.x1 and fb.y0 <= cb.y0, "caption outside the figure"
        boxes.append((ax, cb, tb))
    for ax, cb, tb in boxes:
        for other, ob, otb in boxes:
            if other is ax:
                assert not _overlap(cb, tb)
                continue
            assert not _overlap(cb, other.get_window_extent()), "caption over another panel"
            assert not _overlap(cb, ob) and not _overlap(cb, otb), "captions or titles collide"
    sup = list(fig.texts)
    assert sup and all(t.get_fontsize() >= 8.0 for t in sup)
    assert not any(_overlap(sup[0].get_window_extent(), b) for _, b, tb in boxes)
    w, h = fig.get_size_inches()
    assert 10.0 <= w <= 16.0 and h <= 30.0                  # a printable page shape, 4 columns


def test_modes_plot_directory_writes_campbell_only_when_computed(system_hard_small, tmp_path):
    modes = system_hard_small.modes(bending_f_max=30.0, torsion_f_max=400.0)
    modes.plot(tmp_path / "a")
    assert {p.name for p in (tmp_path / "a").iterdir()} == {"fig06_bending_modes.png", "fig07_torsion_modes.png"}
    with_cd = system_hard_small.modes(bending_f_max=30.0, torsion_f_max=400.0, campbell=[0.0, 100.0])
    with_cd.plot(tmp_path / "b")
    assert "campbell.png" in {p.name for p in (tmp_path / "b").iterdir()}


# ----------------------------------------------------------------------------- simulation window
def _time_range(fig):
    xs = np.concatenate([ln.get_xdata() for ln in fig.axes[0].get_lines() if len(ln.get_xdata()) > 2])
    return float(xs.min()), float(xs.max())


def test_plot_window(results):
    r = results["simulation"]
    assert _time_range(r.plot(_path())) == (r.t[0], r.t[-1])          # default: the whole run
    dt = 1.01 * np.max(np.diff(r.t))                                    # one output step
    lo, hi = _time_range(r.plot(_path(), t_from=0.01, t_to=0.02))
    assert 0.01 <= lo < 0.01 + dt and 0.02 - dt < hi <= 0.02
    lo, hi = _time_range(r.plot(_path(), t_to=0.015))
    assert lo == 0.0 and 0.015 - dt < hi <= 0.015
    for kw in ({"t_from": 0.02, "t_to": 0.01}, {"t_from": -1.0}, {"t_to": 1.0}, {"t_from": 0.01, "t_to": 0.01}):
        with pytest.raises(bt.ParameterError, match="t_from|t_to"):
            r.plot(_path(), **kw)


def test_cli_plot_window(capsys, tmp_path, monkeypatch):
    seen = []
    plot = bt.results.SimulationResult.plot

    def spy(self, target=None, **kw):
        fig = plot(self, target, **kw)
        seen.append(_time_range(fig))
        return fig

    monkeypatch.setattr(bt.results.SimulationResult, "plot", spy)
    base = ["simulate", "--t-end", "0.02", "--basis-fmax", "300", "--plot"]
    assert main(base + [str(tmp_path / "a.png")]) == 0
    assert main(base + [str(tmp_path / "b.png"), "--t-from", "0.005", "--t-to", "0.012"]) == 0
    assert seen[0] == (0.0, 0.02)
    assert 0.005 <= seen[1][0] < 0.00511 and 0.01189 < seen[1][1] <= 0.012
    capsys.readouterr()
    for bad, words in ((["--t-from", "0.01"], "only with --plot"), (["--plot", "x.png", "--t-from", "0.03"], "--t-from"),
                       (["--plot", "x.png", "--t-from", "0.01", "--t-to", "0.005"], "--t-to")):
        assert main(["simulate", "--t-end", "0.02", *bad]) == 2
        err = capsys.readouterr().err
        assert words in err and len(err.strip().splitlines()) == 1


# ----------------------------------------------------------------------------- spectral lines
def test_dominant_lines_rounded_to_their_resolution(results):
    r = results["simulation"]
    s = r.summary()
    m = r.t >= r.t[0] + 0.5 * (r.t[-1] - r.t[0])
    df = 1.0 / (m.sum() * np.mean(np.diff(r.t)))
    assert 50.0 < df < 70.0                                     # 1 / (n dt) of the second half
    for name in ("Q", "torque", "slip"):
        assert s[name]["resolution_hz"] == pytest.approx(df, rel=1e-12)
        for lines in s[name]["dominant_hz"]:
            assert lines and all(f == round(f, -1) for f in lines), lines     # tens of hertz for a 60 Hz bin
    d = r.to_dict()["summary"]["Q"]
    assert d["resolution_hz"] == pytest.approx(df) and all(len(repr(f)) <= 6 for ln in d["dominant_hz"] for f in ln)


def test_cli_prints_lines_with_their_resolution(capsys):
    assert main(["simulate", "--t-end", "0.0333", "--basis-fmax", "300"]) == 0
    out = capsys.readouterr().out
    line = next(ln for ln in out.splitlines() if ln.startswith("spectral lines of Q"))
    assert "rounded to the resolution 59.9 Hz" in line
    nums = [float(x) for x in re.findall(r"(?<![\w.])\d+(?:\.\d+)?(?=[,;]|$)", line.split("):")[1])]
    assert nums and all(f == round(f, -1) for f in nums), line


@pytest.mark.parametrize("name", ["frf", "simulation", "track_receptance"])
def test_a_users_own_figure_keeps_its_layout(results, name):
    """Drawn into the user's Axes, the result leaves the figure's layout engine and positions alone."""
    import warnings

    from matplotlib.figure import Figure

    r = results[name]
    nr, nc, size = r.panels
    fig = Figure(figsize=size, layout="constrained")
    axes = fig.subplots(nr, nc, squeeze=False)
    engine = fig.get_layout_engine()
    fig2 = Figure(figsize=size)
    axes2 = fig2.subplots(nr, nc, squeeze=False)
    before = [a.get_position().bounds for a in axes2.flat]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        r.plot(axes if axes.size > 1 else axes[0, 0])
        r.plot(axes2 if axes2.size > 1 else axes2[0, 0])
    assert fig.get_layout_engine() is engine
    assert [a.get_position().bounds for a in axes2.flat] == before
