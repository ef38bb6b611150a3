"""System-level natural vibrations of the 25ANa bogie on the tracks (Sec. 3.1, 4.1, issue 4).

Independent checks: a finite-element model of the same system (bogietrack.fem beam
elements for the axles, the same discrete attachments), the W-W count of the full
assembly against the sum of the two fore-aft symmetry classes, orthogonality of the
eigenfunctions (APPENDIX), and the paper's frequencies and mode characters.
"""

import json
import math
import shutil

import numpy as np
import pytest

from bogietrack import ParameterError, presets
from bogietrack.bogie import (PAPER_CHARACTERS, PAPER_HARD_120_8, BogieModel, match_paper_modes,
                              single_wheelset_modes)
from bogietrack.cli import main
from bogietrack.numerics import Assembly, find_roots
from bogietrack.verification import WheelsetFE, fe_natural_frequencies
from bogietrack.bogie import PARAMETERS, write_preset
from bogietrack.bogie import get_parameter
from bogietrack.numerics import modal_matrices

OMEGA = 120.8
FLEX = ("bending", "wheelset_bounce", "wheelset_roll")


@pytest.fixture(scope="module")
def bogie():
    return presets.bogie("25ANa")


@pytest.fixture(scope="module")
def hard(bogie):
    bm = BogieModel(bogie, presets.track("hard"))
    return bm, bm.bending(250.0, Omega=OMEGA)


def rel(a, b):
    return np.max(np.abs(np.asarray(a) / np.asarray(b) - 1.0))


# ------------------------------------------------------------------ paper, Sec. 4.1
@pytest.mark.parametrize("k", range(1, 13))
def test_paper_frequency_and_character(hard, k):
    """f1-f12 of the paper within 2 % with the Sec. 4.1 character recognised."""
    _, modes = hard
    match = dict(match_paper_modes(modes))
    m = match[k]
    assert m is not None, f"no mode with the character of paper mode {k}"
    code = PAPER_CHARACTERS[k - 1][0]
    if k <= 9:
        assert m.code == code
    else:
        assert m.code in FLEX and m.features["e_frame"] < 0.02      # wheelset modes, frame at rest
    assert abs(m.f_hz / PAPER_HARD_120_8[k - 1] - 1.0) < 0.02, (k, m.f_hz, m.description)


def test_modes_10_11_flexural_frame_at_rest(hard):
    """Sec. 4.1: from the 10th mode on axle bending predominates and the frame is at rest.

    Paper modes 10, 11 are the in-phase/anti-phase pair of the first vertical axle bending:
    code ``bending`` (elastic share of the wheelset energy > 25 %, the threshold of
    ``mode_characters.describe``), frame < 2 % of the kinetic energy.
    """
    _, modes = hard
    match = dict(match_paper_modes(modes))
    for k, sym in ((10, "in-phase"), (11, "anti-phase")):
        m = match[k]
        assert m.code == "bending", (k, m.description)
        assert m.features["elastic"] > 0.25 and m.features["e_frame"] < 0.02, (k, m.features)
        assert m.symmetry == sym, (k, m.symmetry)


@pytest.mark.xfail(strict=True, raises=AssertionError, reason="known limit, docs/bogie.md 'Limits of the identification': "
                   "paper mode 12 (71.777 Hz) is matched by the rigid roll of the wheelsets on the "
                   "track (elastic share 0.3 %); no plausible parameter set puts the roll above a "
                   "third flexural mode")
def test_mode_12_flexural_frame_at_rest(hard):
    """Sec. 4.1 wording for mode 12: flexural wheelsets (elastic share > 25 %), frame at rest."""
    _, modes = hard
    m = dict(match_paper_modes(modes))[12]
    assert m.code == "bending" and m.features["elastic"] > 0.25, m.description
    assert m.features["e_frame"] < 0.02


def test_rigid_modes_characters_in_order(hard):
    """Modes 1-9 are the nine lowest, in the paper's order, and below 30 Hz."""
    _, modes = hard
    assert [m.code for m in modes[:9]] == [c for c, _ in PAPER_CHARACTERS[:9]]
    assert modes[8].f_hz < 30.0 < modes[9].f_hz


def test_25_modes_on_hard_track(hard):
    _, modes = hard
    assert len(modes) == 25
    assert all(np.diff([m.f_hz for m in modes]) >= 0)


@pytest.mark.parametrize("name", ["soft", "very_hard"])
def test_low_modes_insensitive_to_track(bogie, hard, name):
    """Sec. 4.1: within 0-30 Hz the track type does not matter (first nine within 2 %)."""
    _, mh = hard
    ms = BogieModel(bogie, presets.track(name)).bending(35.0, Omega=OMEGA)
    assert len(ms) >= 9
    assert rel([m.f_hz for m in ms[:9]], [m.f_hz for m in mh[:9]]) < 0.02
    assert [m.code for m in ms[:9]] == [m.code for m in mh[:9]]


# ------------------------------------------------------------------ symmetry classes
def test_symmetry_classes_count_equals_full_assembly(bogie):
    """W-W count of the full assembly = in-phase + anti-phase counts (independent of the split)."""
    bm = BogieModel(bogie, presets.track("hard"))
    asm, blocks = bm.bending_roots(250.0, Omega=OMEGA)
    for f in (3.0, 10.0, 50.0, 64.0, 100.0, 173.0, 249.0):
        w = 2 * math.pi * f
        assert asm.count(w) == sum(b.count(w) for b, _ in blocks.values())
    full = find_roots(asm, 2 * math.pi * 250.0)
    split = np.sort(np.concatenate([r.omega for _, r in blocks.values()]))
    assert len(full.omega) == len(split)
    # the counts agree exactly; the root values to the conditioning of the full matrix:
    # near the soft suspension modes its smallest scaled eigenvalue stays at the 1e-16
    # round-off floor over +/-1e-8 (relative) around the root
    assert rel(full.omega, split) < 1e-7


def test_in_and_anti_phase_pairs(hard):
    """Flexural modes come as close in-phase/anti-phase pairs of the two wheelsets (Sec. 4.1)."""
    _, modes = hard
    flex = [m for m in modes if m.code == "bending"]
    assert {m.symmetry for m in flex} == {"in-phase", "anti-phase"}
    for m in flex:
        partner = [o for o in flex if o.symmetry != m.symmetry and abs(o.f_hz / m.f_hz - 1) < 0.05]
        assert partner, m


# ------------------------------------------------------------------ FE, independent
def _fe_check(bogie, Omega, f_max):
    bm = BogieModel(bogie, presets.track("hard"))
    modes = bm.bending(f_max, Omega=Omega)
    fe = WheelsetFE(bogie.wheelset, h_max=0.04)
    fasm = bm.bending_assembly(Omega, components=(fe.bending(Omega), fe.bending(Omega)))
    f = fe_natural_frequencies(fasm, 2 * math.pi * f_max) / (2 * math.pi)
    f = f[f > 0]
    assert len(f) == len(modes)
    assert rel(f, [m.f_hz for m in modes]) < 1e-3


def test_fe_bending_omega0(bogie):
    _fe_check(bogie, 0.0, 250.0)


def test_fe_bending_omega_120(bogie):
    _fe_check(bogie, OMEGA, 250.0)


def test_torsion_counts_and_fe(bogie):
    """Three elastic torsion modes per wheelset below 1300 Hz (two antisymmetric, one
    symmetric); six for the bogie; FE (linear elements) within 0.1 %, same count."""
    bm = BogieModel(bogie, presets.track("hard"))
    tw = bm.torsion(1300.0, bogie=False)
    assert len(tw) == 3
    assert sorted(m.symmetry for m in tw) == ["antisymmetric", "antisymmetric", "symmetric"]
    tb = bm.torsion(1300.0, bogie=True)
    assert len(tb) == 6
    assert [m.symmetry for m in tb] == ["in-phase", "anti-phase"] * 3
    # independent W-W count of the two-wheelset torsion assembly (one rigid rotation each)
    asm = Assembly({"ws1": bm.wheelset.torsion(), "ws2": bm.wheelset.torsion()})
    r = find_roots(asm, 2 * math.pi * 1300.0)
    assert r.count_below == 2 and len(r.omega) == 6
    fe = WheelsetFE(bogie.wheelset, h_max=0.02, h_max_torsion=0.0025)
    f = fe_natural_frequencies(Assembly({"ws": fe.torsion()}), 2 * math.pi * 1300.0) / (2 * math.pi)
    assert np.sum(f == 0) == 1
    assert rel(f[f > 0], [m.f_hz for m in tw]) < 1e-3


# ------------------------------------------------------------------ orthogonality
def test_orthogonality_omega0(bogie):
    """Modal mass and stiffness from the eigenfunctions are diagonal to 1e-8 relative (APPENDIX)."""
    bm = BogieModel(bogie, presets.track("hard"))
    modes = bm.bending(250.0, Omega=0.0)
    Mm, Km = modal_matrices(bm.assembly, [m.mode for m in modes])
    assert np.allclose(np.diag(Mm), 1.0, rtol=1e-10)           # gamma_m^2 = 1 normalisation
    w = np.array([m.mode.omega for m in modes])
    assert rel(np.diag(Km), w ** 2) < 1e-8
    dm, dk = np.sqrt(np.diag(Mm)), np.sqrt(np.diag(Km))
    off = ~np.eye(len(modes), dtype=bool)
    assert np.max(np.abs(Mm / np.outer(dm, dm))[off]) < 1e-8
    assert np.max(np.abs(Km / np.outer(dk, dk))[off]) < 1e-8


def test_torsion_orthogonality(bogie):
    from bogietrack.numerics import modal_matrices as mm

    bm = BogieModel(bogie, None)
    tw = bm.torsion(1300.0, bogie=False)
    Mm, Km = mm(bm.torsion_assembly, [m.mode for m in tw])
    off = ~np.eye(len(tw), dtype=bool)
    assert np.allclose(np.diag(Mm), 1.0, rtol=1e-10)
    assert np.max(np.abs(Mm[off])) < 1e-8
    assert np.max(np.abs(Km[off]) / np.sqrt(np.outer(np.diag(Km), np.diag(Km)))[off]) < 1e-8


# ------------------------------------------------------------------ lateral, Campbell
def test_lateral_problems(bogie):
    bm = BogieModel(bogie, presets.track("hard"))
    lt, lb = bm.lateral_track(), bm.lateral_bogie()
    assert len(lt) == 14 and all(np.diff([m.f_hz for m in lt]) >= 0)
    assert len(lb) >= 4 and all(np.diff([m.f_hz for m in lb]) >= 0)


def test_campbell_whirl(bogie):
    bm = BogieModel(bogie, presets.track("hard"))
    cd = bm.campbell([0.0, 250.0], f_max=100.0, f_min=40.0)
    assert all(w is None for w in cd["whirl"][0])
    assert {"forward", "backward"} <= set(cd["whirl"][1])
    # gyroscopic splitting: the lowest backward mode drops, the forward ones rise
    f0 = min(cd["f_hz"][0])
    fb = min(f for f, w in zip(cd["f_hz"][1], cd["whirl"][1]) if w == "backward")
    assert fb < f0


# ------------------------------------------------------------------ single wheelset, CLI
def test_single_wheelset_free(bogie):
    res = single_wheelset_modes(bogie, 250.0, free=True)
    assert res["rigid_body_modes"] == 4 and res["torsion_rigid_body_modes"] == 1
    f = res["bending_hz"]
    assert len(f) >= 4 and abs(f[0] / f[1] - 1) < 1e-9          # u/w planes equal at Omega = 0
    assert res["torsion_hz"] == pytest.approx([m.f_hz for m in
                                               BogieModel(bogie).torsion(1300.0, bogie=False)])


def test_cli_wheelset_only(capsys):
    assert main(["modes", "--wheelset-only", "--free", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["rigid_body_modes"] == 4 and len(d["torsion_hz"]) == 3


def test_cli_modes_json(capsys):
    assert main(["modes", "--bogie", "25ANa", "--track", "hard", "--omega", "120.8",
                 "--fmax", "250", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    for key in ("bending_hz", "torsion_hz", "lateral_track_hz", "lateral_bogie_hz"):
        assert d[key] == sorted(d[key]) and len(d[key]) > 0
    assert len(d["torsion_hz"]) == 6 and max(d["torsion_hz"]) < 1300
    assert all({"f_hz", "kind", "description"} <= set(m) for m in d["modes"])
    assert len(d["bending_hz"]) == len([m for m in d["modes"] if m["kind"] == "bending"])


def test_cli_modes_bad_input(capsys):
    assert main(["modes", "--track", "nonexistent"]) == 2
    assert main(["modes", "--fmax", "-3", "--json"]) == 2


@pytest.mark.slow
def test_cli_plot(tmp_path, capsys):
    assert main(["modes", "--plot", str(tmp_path), "--campbell", "3"]) == 0
    names = {p.name for p in tmp_path.glob("*.png")}
    assert names == {"fig06_bending_modes.png", "fig07_torsion_modes.png", "campbell.png"}


def test_system_modes_result(tmp_path):
    import bogietrack as bt

    res = bt.System(bt.presets.bogie("25ANa"), bt.presets.track("hard"), Omega=OMEGA).modes(bending_f_max=30.0)
    d = res.to_dict()
    assert len(d["bending_hz"]) == 9
    res.save(tmp_path / "m.json")
    res.save(tmp_path / "m.npz")
    assert json.loads((tmp_path / "m.json").read_text())["bending_hz"] == d["bending_hz"]
    z = np.load(tmp_path / "m.npz")
    assert z["U1"].shape[0] == 9
    assert z["bending_vectors"].shape == (len(z["dof_names"]), 9)
    assert "frame/pitch" in list(z["dof_names"]) and "track/z3L_1" in list(z["dof_names"])


# ------------------------------------------------------------------ identification
def test_identified_values_within_bounds(bogie):
    src = presets.sources("bogie", "25ANa")
    for path, unit, start, lo, hi, _ in PARAMETERS:
        v = get_parameter(bogie, path)
        assert lo <= v <= hi, (path, v)
    for path, *_ in PARAMETERS:
        parts = path.split(".")
        if parts[:2] == ["wheelset", "rings"]:
            keys = [f"bogie.wheelset.rings[{i}].{parts[3]}" for i, r in enumerate(bogie.wheelset.rings)
                    if r.kind == parts[2]]
        else:
            keys = [f"bogie.{path}"]
        for k in keys:
            assert src[k][2].startswith("[ID] bogietrack identify-bogie"), k


def test_write_preset_roundtrip(tmp_path):
    p = tmp_path / "b.toml"
    shutil.copy(presets.builtin_path("bogie", "25ANa"), p)
    res = {"values": {"frame.mass": 2345.0, "wheelset.rings.wheel.membrane_stiffness": 5.5e7},
           "bounds": {"frame.mass": (2000.0, 3500.0),
                      "wheelset.rings.wheel.membrane_stiffness": (2e7, 1e9)},
           "start": {"frame.mass": 2615.0, "wheelset.rings.wheel.membrane_stiffness": 1.33e8},
           "track": "hard", "Omega": 120.8}
    write_preset(p, res)
    b = presets.bogie(str(p))
    assert b.frame.mass == 2345.0
    assert [r.membrane_stiffness for r in b.wheelset.rings if r.kind == "wheel"] == [5.5e7, 5.5e7]
    assert [r.membrane_stiffness for r in b.wheelset.rings if r.kind == "disk"] == [math.inf] * 2


# ------------------------------------------------------------------ root search (issue 11)
# Frequencies (Hz) of the previous root search (bisection of the count, Brent on the
# crossing eigenvalue), hard track, recorded before it was replaced.  That search
# was reproducible only to ~1e-9 for the soft modes below 30 Hz (its answer moved
# by that much when the search interval changed: the crossing eigenvalue is at the
# round-off level there), hence the tolerance.
PREVIOUS_HARD = {
    0.0: [4.445665357624745, 6.625144002856654, 6.9503038792645855, 8.395984296279057,
          9.403014831113088, 15.241572232905263, 21.35037751667405, 24.335412128524183,
          26.9606330651371, 66.54698841997745, 67.75820594052172, 71.08533983372466,
          73.0720121194857, 77.3752922648887, 77.46066876076726, 80.0091140091944,
          80.91181138575662, 122.14305858431224, 122.14308082864098, 123.43635372855194,
          123.72552655732535, 193.70771747750211, 193.89993743803277, 195.86875977754508,
          195.8751415634539],
    OMEGA: [4.44100243205007, 6.625139980792381, 6.950294438056111, 8.396010362425583,
            9.403000382267074, 15.240754356539401, 21.28953975590804, 24.331838971943018,
            26.91097827635908, 63.940016140229076, 64.38496376086964, 70.7344383260164,
            72.17334215601205, 72.66490433174886, 73.5219796757066, 88.81019143260156,
            89.04297919275302, 110.29704108294597, 110.54609009320684, 137.68200736104353,
            137.77682465214144, 188.37860375850505, 188.48559805730363, 202.67757147163775,
            202.75796218223672],
}


@pytest.mark.parametrize("Om", [0.0, OMEGA])
def test_roots_equal_previous_search(bogie, Om):
    # the roots were recorded on the track then shipped as "hard", now "hard_reference"
    modes = BogieModel(bogie, presets.track("hard_reference")).bending(250.0, Omega=Om)
    f = np.array([m.f_hz for m in modes])
    ref = np.array(PREVIOUS_HARD[Om])
    assert f.shape == ref.shape
    assert np.max(np.abs(f - ref) / ref) < 2e-9
    assert np.max(np.abs(f - ref)[ref > 30.0] / ref[ref > 30.0]) < 2e-10


def _sorted_roots(bm, Om, f_min, guesses=None):
    _, blocks = bm.bending_roots(250.0, Omega=Om, f_min=f_min, guesses=guesses)
    return np.sort(np.concatenate([r.omega for _, r in blocks.values()])), blocks


@pytest.mark.parametrize("track,Om", [("hard", 0.0), ("hard", OMEGA), (None, OMEGA)])
def test_roots_independent_of_search_interval(bogie, track, Om):
    # the determinant search gives the same roots to ~1e-13 whatever the first
    # interval (the previous search: up to 2e-8 for the free-bogie modes near 1 Hz)
    bm = BogieModel(bogie, presets.track(track) if track else None)
    runs = [_sorted_roots(bm, Om, f_min)[0] for f_min in (None, 0.011, 0.013)]
    for r in runs[1:]:
        assert r.shape == runs[0].shape
        assert np.max(np.abs(r - runs[0]) / runs[0]) < 1e-11


def test_guesses_only_change_the_cost(bogie):
    bm = BogieModel(bogie, presets.track("hard"))
    cold, blocks = _sorted_roots(bm, OMEGA, None)
    good = {k: r.omega * (1 + 1e-4) for k, (_, r) in blocks.items()}
    bad = {k: np.linspace(1.0, 1500.0, 7) for k in blocks}       # wrong number, wrong places
    warm, wblocks = _sorted_roots(bm, OMEGA, None, good)
    wrong, _ = _sorted_roots(bm, OMEGA, None, bad)
    for r in (warm, wrong):
        assert r.shape == cold.shape and np.max(np.abs(r - cold) / cold) < 1e-11
    assert sum(r.evaluations for _, r in wblocks.values()) < \
        0.8 * sum(r.evaluations for _, r in blocks.values())


def test_campbell_workers_equal_serial(bogie):
    bm = BogieModel(bogie, presets.track("hard"))
    Om = [0.0, 60.0, 120.0, 180.0]
    serial = bm.campbell(Om, f_max=80.0)
    par = bm.campbell(Om, f_max=80.0, workers=2)
    assert par["whirl"] == serial["whirl"] and par["symmetry"] == serial["symmetry"]
    for a, b in zip(par["f_hz"], serial["f_hz"]):
        assert np.max(np.abs(np.array(a) / np.array(b) - 1)) < 1e-11
    # each spin on its own (no warm start) gives the same diagram
    for k, o in enumerate(Om):
        one = bm.campbell([o], f_max=80.0)
        assert one["whirl"][0] == serial["whirl"][k]
        assert np.max(np.abs(np.array(one["f_hz"][0]) / np.array(serial["f_hz"][k]) - 1)) < 1e-11
    with pytest.raises(ParameterError):
        bm.campbell(Om, workers=0)


@pytest.mark.parametrize("workers", [None, 2])
def test_campbell_reports_each_spin(bogie, workers):
    bm = BogieModel(bogie, presets.track("hard"))
    Om = [0.0, 60.0, 120.0, 180.0]
    events = []
    cd = bm.campbell(Om, f_max=60.0, workers=workers, progress=events.append)
    assert cd == bm.campbell(Om, f_max=60.0, workers=workers)
    assert all(e["task"] == "campbell" and e["total"] == 4 for e in events)
    assert [e["done"] for e in events] == ([1, 2, 3, 4] if workers is None else [2, 4])
    assert events[-1]["key"] == "Omega = 180 rad/s" or workers == 2
    with pytest.raises(ParameterError, match="progress"):
        bm.campbell(Om, progress=[])


def test_modes_report_their_parts(bogie):
    from bogietrack.analysis import modes_result

    events = []
    modes_result(bogie, presets.track("hard"), f_max=40.0, torsion_f_max=400.0, campbell=[0.0, 100.0],
                 progress=events.append)
    keys = [e["key"] for e in events]
    assert keys[0].startswith("bending modes") and keys[1] == "mode shapes"
    assert keys[2].startswith("torsion modes") and keys[3] == "lateral modes"
    assert keys[4:] == ["Campbell diagram, Omega = 0 rad/s", "Campbell diagram, Omega = 100 rad/s"]
    assert [e["done"] for e in events] == [1, 2, 3, 4, 5, 6] and all(e["total"] == 6 for e in events)


def test_identify_bogie_reports_each_evaluation(bogie):
    from bogietrack.bogie import identify_bogie

    events = []
    res = identify_bogie(bogie, presets.track("hard"), parameters=["frame.mass"], max_nfev=1,
                         progress=events.append)
    assert events and [e["done"] for e in events] == list(range(1, len(events) + 1))
    assert all(e["task"] == "identify-bogie" and e["total"] is None for e in events)
    best = [e["best_max_abs_residual_percent"] for e in events]
    assert best == sorted(best, reverse=True)
    assert min(e["max_abs_residual_percent"] for e in events) == best[-1]
    again = identify_bogie(bogie, presets.track("hard"), parameters=["frame.mass"], max_nfev=1)
    assert res["values"] == again["values"] and res["frequencies_hz"] == again["frequencies_hz"]
