"""The paper-consistent parameter set (issue 10) and the (3.17) phase-free FRF sum.

The shipped presets ``soft``, ``hard``, ``very_hard`` carry vertical cushions identified
to the paper's forced response (``python scripts/identify_paper.py``,
:mod:`bogietrack.studies`).  Statements of the paper that the set does not reach
are ``xfail(strict=True)``: they fail loudly as soon as a change reaches them, so that
docs/model.md ("Track identified to the paper") is revised.
"""

import sys

import numpy as np
import pytest

import bogietrack as bt
from bogietrack import studies as ip
from bogietrack.analysis import track_result

BOGIE = bt.presets.bogie("25ANa")
NAMES = ("soft", "hard", "very_hard")
STATIC = {"soft": 0.82e8, "hard": 2.03e8, "very_hard": 3.0e8}


@pytest.fixture(scope="module")
def tracks():
    return {n: bt.presets.track(n) for n in NAMES}


@pytest.fixture(scope="module")
def fig8(tracks):
    """The Fig. 8 statements on the modal FRF (2000 Hz basis, residual), v0 = 55.6 m/s."""
    f = ip.FIG8_FREQS
    curves = {n: np.abs(bt.System(BOGIE, t, v0=ip.FIG8_V0).frf(f)
                        .receptance["wheel"]) for n, t in tracks.items()}
    return ip.fig8_checks(f, curves)


def test_paper_formula_uses_abs_v_and_is_non_negative():
    """(3.17) with |V|: non-negative and, by the triangle inequality, >= the complex series."""
    f = np.linspace(5.0, 400.0, 60)
    r = bt.System(BOGIE, bt.presets.track("hard")).frf(f, basis_f_max=500.0, residual=False,
                                                        formula="paper")
    assert np.all(r.paper_sum >= 0.0)
    assert np.all(r.paper_sum >= np.abs(r.receptance["relative"]) * (1 - 1e-9))


@pytest.mark.parametrize("name", NAMES)
def test_static_stiffness_within_1_percent(tracks, name):
    res = track_result(tracks[name], with_reference=False)
    assert res.static_stiffness_vertical_n_per_m == pytest.approx(STATIC[name], rel=0.01)


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("direction", ["vertical", "lateral"])
@pytest.mark.parametrize("position", ["over_sleeper", "between_sleepers"])
def test_three_resonances_pinned_pinned_900_1200(tracks, name, direction, position):
    res = track_result(tracks[name], with_reference=False)
    fn = res.extra["natural_frequencies_hz"][direction][position]
    r = res.resonances_hz[direction][position]
    assert len(r) == 3 and r[0] < r[1] < r[2]
    if direction == "vertical":
        assert 900.0 <= fn[2] <= 1200.0
    else:  # lateral cushions are the reference set's, unchanged (lateral pinned-pinned ~550 Hz)
        ref = track_result(bt.presets.track(name + "_reference"), with_reference=False)
        assert fn == ref.extra["natural_frequencies_hz"][direction][position]


@pytest.mark.parametrize("name", NAMES)
def test_parameters_inside_documented_ranges(name):
    """Every searched number of the mean vertical cushion lies inside its range of RANGES."""
    t = bt.presets.track(name)
    o, b = t.cushion.vertical_over_sleeper, t.cushion.vertical_between_sleepers
    for k in ("m1", "m2", "m3", "k2", "d1", "d2", "d3"):
        lo, hi = ip.RANGES[k][name]
        assert lo <= 0.5 * (getattr(o, k) + getattr(b, k)) <= hi, k
    lo, hi = ip.RANGES["k_cy"][name]
    assert lo <= t.coupling.k_cy <= hi
    c = (o.k2 - b.k2) / (o.k2 + b.k2)
    assert ip.CONTRAST_RANGE[0] <= c <= ip.CONTRAST_RANGE[1]


def test_modes_hard_track_still_met(tracks):
    """Sec. 4.1 on the new hard track: f1-f12 within 2 % with their characters, 25 + 6 modes."""
    m = ip.modes_checks(BOGIE, tracks["hard"])
    assert m["max_abs_residual_percent"] is not None and m["max_abs_residual_percent"] < 2.0, m
    assert m["n_bending_0_250"] == 25
    assert m["n_torsion_0_1300"] == 6


def test_direct_frf_matches_modal_frf():
    """The cheap search objective against the modal FRF: same peaks (< 1 Hz), main height 2 %."""
    f = np.arange(20.0, 300.0, 1.0)
    t = bt.presets.track("hard")
    yd = np.abs(ip.DirectFRF(BOGIE, t).receptance(f)[0])
    ym = np.abs(bt.System(BOGIE, t).frf(f).receptance["wheel"])
    pd, _ = ip.refined_peaks(f, yd, 0.05)
    pm, _ = ip.refined_peaks(f, ym, 0.05)
    assert len(pd) == len(pm)
    assert np.max(np.abs(pd - pm)) < 1.0
    assert yd.max() == pytest.approx(ym.max(), rel=0.02)


def test_direct_frf_equals_modal_frf_without_voigt_damping():
    """Two implementations of the Fig. 8 receptance: the exact dynamic stiffness (no modes, no
    Voigt term) and the modal FRF (2000 Hz basis, static residual) of the same bogie with the
    axle's Voigt damping off agree within 1 % at every frequency of the search grid up to 1300 Hz
    and within 0.1 % in the third-octave means above 155 Hz; with the Voigt damping on, those
    means move by more than 10 % in some band (why the direct ranking of the joint search and the
    modal check differ above 155 Hz, docs/model.md)."""
    import dataclasses

    b0 = dataclasses.replace(BOGIE, wheelset=dataclasses.replace(BOGIE.wheelset, bending_viscosity=0.0,
                                                                 torsion_viscosity=0.0))
    f = ip.FIG8_FREQS
    t = bt.presets.track("hard")
    yd = ip.fig8_curves(b0, {"hard": t}, f)["hard"]
    ym = np.abs(bt.System(b0, t, v0=ip.FIG8_V0).frf(f).receptance["wheel"])
    assert np.max(np.abs(ym / yd - 1.0)) < 0.01
    assert np.max(np.abs(ip.band_means(f, ym)[1] / ip.band_means(f, yd)[1] - 1.0)) < 1e-3
    yv = np.abs(bt.System(BOGIE, t, v0=ip.FIG8_V0).frf(f).receptance["wheel"])
    assert np.max(np.abs(ip.band_means(f, yv)[1] / ip.band_means(f, yd)[1] - 1.0)) > 0.1


def test_direct_frf_with_voigt_damping_equals_modal_frf():
    """The direct FRF with the axle's Voigt damping (complex EI, GJ of (3.1)) and a bearing
    damping D_1 (zero in the preset; 2000 N m s/rad, inside its plausible range, moves the FRF by
    4 %, so that its term is checked too) against the modal FRF of the same bogie: the exact and
    the modal damping agree within 0.1 % at every frequency of the search grid and within 1e-4
    in the third-octave means above 155 Hz, on every track."""
    import dataclasses

    ws = BOGIE.wheelset
    b = dataclasses.replace(BOGIE, wheelset=dataclasses.replace(
        ws, axle_box=dataclasses.replace(ws.axle_box, bearing_damping=2000.0)))
    f = ip.FIG8_FREQS
    for n in NAMES:
        t = bt.presets.track(n)
        yd = np.abs(ip.DirectFRF(b, t, voigt=True).receptance(f)[ip.FIG8_OUTPUT])
        ym = np.abs(bt.System(b, t, v0=ip.FIG8_V0).frf(f).receptance["wheel"])
        assert np.max(np.abs(ym / yd - 1.0)) < 1e-3, n
        assert np.max(np.abs(ip.band_means(f, ym)[1] / ip.band_means(f, yd)[1] - 1.0)) < 1e-4, n
        y0 = np.abs(ip.DirectFRF(b, t).receptance(f)[ip.FIG8_OUTPUT])
        assert np.max(np.abs(ip.band_means(f, y0)[1] / ip.band_means(f, yd)[1] - 1.0)) > 0.1, n


def test_q_estimate_matches_simulation():
    """Linear Q estimate (sleeper line + unbalance line) against the 0.6 s simulation."""
    t = bt.presets.track("hard")
    tot, _, _ = ip.q_estimate(BOGIE, t, 75.6)
    sim = ip.simulation_checks(BOGIE, {"hard": t}, names=["hard"])["hard"]
    np.testing.assert_allclose(sim["Q_ratio"], tot, atol=0.04)


_UNMET = "not reached by the shipped set; bounds and searches in docs/model.md (issue 10)"
FIG8_MET = {"ok_soft_peaks", "ok_soft_two_main_peaks", "ok_heights", "ok_similar_above", "ok_no_peak_above_250"}
FIG8_ALL = ("ok_soft_peaks", "ok_soft_two_main_peaks", "ok_hard_main", "ok_hard_local", "ok_very_hard_main", "ok_heights",
            "ok_soft_above", "ok_hard_above", "ok_similar_above", "ok_no_peak_above_250")


@pytest.mark.parametrize("key", [k if k in FIG8_MET else
                                 pytest.param(k, marks=pytest.mark.xfail(strict=True, raises=AssertionError, reason=_UNMET))
                                 for k in FIG8_ALL])
def test_fig8_statement(fig8, key):
    """Each Fig. 8 statement of Sec. 4.2 on the modal FRF (fig8_checks)."""
    assert fig8[key], {n: fig8[n] for n in NAMES}


@pytest.fixture(scope="module")
def q_linear(tracks):
    return {n: ip.q_estimate(BOGIE, tracks[n], ip.SIM_CASES[n]["v0"]) for n in NAMES}


@pytest.mark.parametrize("name", ["soft", pytest.param("hard", marks=pytest.mark.xfail(
    strict=True, raises=AssertionError, reason=_UNMET)), "very_hard"])
def test_q_amplitude_and_sleeper_fundamental(q_linear, name):
    """Sec. 4.3: Q amplitude / static per wheelset in the issue's bands, v0/l_s the strongest line."""
    tot, s, u = q_linear[name]
    assert ip.q_penalty(name, tot, s, u) == 0.0, (tot, s, u)


@pytest.mark.parametrize("name", NAMES)
def test_sleeper_line_is_the_fundamental_of_q(q_linear, name):
    _, s, u = q_linear[name]
    assert np.all(s > u)


@pytest.mark.xfail(strict=True, raises=AssertionError, reason=_UNMET)
def test_torque_amplitudes():
    """200 / 400 / 300 N m +/- 30 % at Omega/2pi (soft, hard, very hard): unbalance line."""
    for n, T in (("soft", 200.0), ("hard", 400.0), ("very_hard", 300.0)):
        d = ip.DirectFRF(BOGIE, bt.presets.track(n), ip.SIM_CASES[n]["v0"])
        assert 0.7 * T <= d.unbalance_torque().max() <= 1.3 * T



@pytest.mark.parametrize("name", ["soft", pytest.param("hard", marks=pytest.mark.xfail(
    strict=True, raises=AssertionError, reason=_UNMET)), "very_hard"])
def test_q_amplitudes_of_the_whole_model_simulation(name):
    """Figs. 9-10 and the very hard case on the 0.6 s whole-model simulations (amplitude = half
    peak-to-peak over 0.3-0.6 s, right wheels): each wheelset's Q amplitude / static in the
    issue's band, v0/l_s the strongest line of Q and, soft, ws1 >= ws2 (Fig. 9)."""
    s = ip.simulation_checks(BOGIE, {name: bt.presets.track(name)}, names=[name])[name]
    assert s["success"]
    q1, q2 = s["Q_ratio"]
    (lo1, hi1), band2 = ip.Q_BANDS[name]
    assert lo1 <= q1 <= hi1, (q1, q2)
    if band2 is not None:
        assert band2[0] <= q2 <= band2[1], (q1, q2)
    if name == "soft":
        assert q1 >= q2, (q1, q2)
    assert all(abs(f - s["sleeper_hz"]) < 2.0 for f in s["Q_dominant_hz"]), s["Q_dominant_hz"]

def _script():
    import importlib.util
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "scripts" / "identify_paper.py"
    spec = importlib.util.spec_from_file_location("identify_paper_script", path)
    mod = importlib.util.module_from_spec(spec)
    # registered under its name, so that the worker processes of the joint search can
    # unpickle its functions (stage 6 of run() evaluates the pools in two processes)
    sys.modules.setdefault(spec.name, mod)
    spec.loader.exec_module(sys.modules[spec.name])
    return sys.modules[spec.name]


@pytest.mark.slow
def test_identification_reproduces_presets(tmp_path):
    """``python scripts/identify_paper.py`` regenerates the shipped presets (stages 1-6, about an hour)."""
    import dataclasses

    mod = _script()
    params, _ = mod.run()
    new = mod.build_tracks(params)

    def flat(o, p=""):
        for f in dataclasses.fields(o):
            v = getattr(o, f.name)
            if dataclasses.is_dataclass(v):
                yield from flat(v, f"{p}.{f.name}")
            elif isinstance(v, float):
                yield f"{p}.{f.name}", v

    for n in NAMES:
        a, b = dict(flat(new[n])), dict(flat(bt.presets.track(n)))
        assert a.keys() == b.keys()
        for k in a:  # deterministic search; allow for BLAS round-off between machines
            assert a[k] == pytest.approx(b[k], rel=1e-4), (n, k)


def test_hard_reachability_evidence_search_runs():
    """``python scripts/identify_paper.py --evidence-hard`` at the smallest effort.

    The search itself is the evidence of docs/model.md; this checks that it runs
    and that its reported peaks are those of the track at the reported parameters.
    """
    mod = _script()
    r = mod.hard_peaks_reachability(BOGIE, bt.presets.track("hard_reference"), maxiter=1,
                                    popsize=1, seed=5)
    assert set(r) >= {"params", "cost", "main_hz", "peaks_hz", "mode_count_penalty", "evaluations"}
    assert r["cost"] >= r["mode_count_penalty"] >= 0.0
    tr = ip.track_from_vector(bt.presets.track("hard_reference"), r["params"])
    f = np.arange(20.0, 300.0, 3.0)
    y = np.abs(ip.DirectFRF(BOGIE, tr, ip.FIG8_V0).receptance(f)[ip.FIG8_OUTPUT])
    pf, py = ip.refined_peaks(f, y)
    assert r["main_hz"] == pytest.approx(float(pf[np.argmax(py)]))



def test_low_band_ordering_evidence():
    """``python scripts/identify_paper.py --evidence-low-band`` at a small effort, and what it shows.

    Tracks sampled in the documented ranges: a stiffer track's Fig. 8 curve lies above the
    soft one's at 2 Hz (the bogie behind the wheel stiffness-controlled) and below it at
    10 and 18 Hz (mass-controlled) in every pair (docs/model.md).
    """
    r = _script().low_band_ordering(BOGIE, n=8, freqs=[2.0, 10.0, 18.0])
    assert min(r["tracks"].values()) >= 3
    for key in ("hard_above_soft", "very_hard_above_soft"):
        assert r[key] == [1.0, 0.0, 0.0], key


def test_similar_above_evidence_search_runs():
    """``--evidence-above-155`` at the smallest effort: its best ratio is that of its parameters."""
    mod = _script()
    r = mod.similar_above_reachability(BOGIE, "very_hard", maxiter=1, popsize=1, seed=5)
    assert set(r) == {"track", "best_ratio", "evaluations", "params"} and r["evaluations"] > 0
    base = bt.presets.track("very_hard_reference")
    q = ip.exact_pinned_pinned(base.nominal_static_stiffness, r["params"])
    tr = ip.track_from_vector(base, r["params"] if q is None else q)
    f = ip.FIG8_FREQS
    c = ip.fig8_curves(BOGIE, {"soft": bt.presets.track("soft"), "hard": bt.presets.track("hard"),
                               "very_hard": tr}, f)
    assert ip.fig8_checks(f, c)["band_ratio_max_above_155"] == pytest.approx(r["best_ratio"], rel=1e-12)


def test_band_means_are_third_octave_sample_means():
    """Bands of the statement above 155 Hz: standard third-octave bands, the mean of the samples in each."""
    f = np.arange(100.0, 1400.0, 1.0)
    bands, m = ip.band_means(f, f)
    centres = [np.sqrt(lo * hi) for lo, hi in bands]
    assert centres == pytest.approx([200, 250, 315, 400, 500, 630, 800, 1000], rel=0.02)
    for (lo, hi), mi in zip(bands, m):
        assert hi / lo == pytest.approx(2 ** (1 / 3)) and lo >= 155.0 and hi <= 1300.0
        assert mi == pytest.approx(np.mean(f[(f >= lo) & (f < hi)]), rel=1e-12)
    _, m = ip.band_means(np.array([200.0, 210.0]), np.array([1.0, 3.0]))
    assert m[0] == 2.0 and np.all(np.isnan(m[1:]))


def test_similar_above_joint_evidence_best_triple():
    """``--evidence-above-155-joint`` at a small effort: the best triple's ratio, measured again on
    its three tracks by :func:`bogietrack.studies.fig8_checks`, is the one reported, and no
    pair or single band does worse than it (the largest over bands and pairs)."""
    mod = _script()
    r = mod.similar_above_joint(BOGIE, n=4)
    assert r["triples"] == np.prod(list(r["tracks"].values())) and min(r["tracks"].values()) >= 2
    tr = {}
    for n, p in r["best_triple"].items():
        if p == "shipped":
            tr[n] = bt.presets.track(n)
        else:
            z = [np.log(p[k]) for k in ip.PARAMS]
            tr[n] = mod.sampled_track(bt.presets.track(n + "_reference"), n, z)
    f = ip.FIG8_FREQS
    best = ip.fig8_checks(f, ip.fig8_curves(BOGIE, tr, f))["band_ratio_max_above_155"]
    assert best == pytest.approx(r["best_ratio"], rel=1e-9)
    assert max(r["pair_best_ratio"].values()) <= r["best_ratio"] * (1 + 1e-12)
    assert max(r["band_best_ratio"]) <= r["best_ratio"] * (1 + 1e-12)
    assert (r["fraction_within"] == 0.0) == (r["best_ratio"] > 1.5)


def test_soft_order_cost_of_the_shipped_set():
    """``--evidence-soft-order``: its cost at the shipped soft track is that track's Fig. 9 simulation,
    ``(q2 - q1) / q1`` (negative: ws1 above ws2, as Fig. 9 has it since the rail's roll is
    identified to the rail in torsion), and a point whose peaks miss is not simulated."""
    import json
    from pathlib import Path

    mod = _script()
    params = json.loads((Path(__file__).resolve().parents[1] / "docs" / "identification-paper.json")
                        .read_text())["params"]["soft"]
    z = np.array([np.log(params[k]) for k in ip.PARAMS] + [np.log(params["contrast"])])
    held = ip.fig8_curves(BOGIE, {n: bt.presets.track(n) for n in ("hard", "very_hard")}, ip.FIG8_FREQS)
    c, info = mod.soft_order_cost(BOGIE, z, held)
    s = ip.simulation_checks(BOGIE, {"soft": bt.presets.track("soft")}, names=["soft"])["soft"]
    q1, q2 = s["Q_ratio"]
    assert info["Q_ratio"] == pytest.approx([q1, q2], rel=1e-6)
    assert c == pytest.approx((q2 - q1) / q1, rel=1e-4) and c < 0.0
    z2 = z.copy()
    z2[0] = np.log(ip.RANGES["m1"]["soft"][0])  # light sleeper mass: the 48 Hz peak moves up
    c2, info2 = mod.soft_order_cost(BOGIE, z2, held)
    assert c2 >= 100.0 and info2 is None


def test_best_triples_against_every_triple():
    """The triple combination of the joint searches against a brute force over every triple:
    the same best triples in order, the same count within the factor, the constraint applied."""
    rng = np.random.default_rng(3)
    S, H, V = (rng.normal(0.0, 0.3, (n, 5)) for n in (6, 7, 5))
    allowed = rng.random((6, 7, 5)) < 0.6
    brute = sorted((float(np.exp(max(np.max([S[i], H[j], V[k]], axis=0) - np.min([S[i], H[j], V[k]], axis=0)))),
                    i, j, k) for i in range(6) for j in range(7) for k in range(5) if allowed[i, j, k])
    best, count, _ = _script().best_triples(S, H, V, keep=10, allowed=lambda i: allowed[i], within=1.8)
    assert [t[1:] for t in best] == [t[1:] for t in brute[:10]]
    assert [t[0] for t in best] == pytest.approx([t[0] for t in brute[:10]], rel=1e-12)
    assert count == sum(t[0] <= 1.8 for t in brute)


@pytest.mark.parametrize("voigt", [True, False])
def test_joint_search_best_triple_meets_what_it_reports(voigt):
    """``--evidence-joint`` (and ``--undamped-direct``) at a small effort: the triple it reports
    meets the held statements on the modal FRF, lies inside the documented ranges, and its
    direct-FRF ratio is that of its three tracks measured again (with the Voigt damping, equal to
    the modal ratio within 1e-3)."""
    mod = _script()
    r = mod.joint_fig8_search(n=16, rounds=(0.1,), per=3, keep=5, workers=1, voigt=voigt,
                              order_sims=2 if voigt else 0)
    assert [x["round"] for x in r["rounds"]] == [0, 1]
    b = r["best"]
    assert b is not None
    c = b["fig8_modal"]
    assert c["ok_soft_two_main_peaks"] and c["ok_heights"] and c["ok_no_peak_above_250"]
    tr = {}
    for n, p in b["params"].items():
        for k, v in p.items():
            lo, hi = ip.CONTRAST_RANGE if k == "contrast" else ip.RANGES[k][n]
            assert lo <= v <= hi, (n, k, v)
        tr[n] = mod.sampled_track(bt.presets.track(n + "_reference"), n, [np.log(p[k]) for k in ip.PARAMS],
                                  contrast=p["contrast"])
        assert ip.pinned_pinned_in_range(tr[n]), n
    f = ip.FIG8_FREQS
    direct = ip.fig8_checks(f, ip.fig8_curves(BOGIE, tr, f, voigt=voigt))
    assert direct["band_ratio_max_above_155"] == pytest.approx(b["direct_ratio"], rel=1e-9)
    if voigt:
        assert c["band_ratio_max_above_155"] == pytest.approx(b["direct_ratio"], rel=1e-3)
    assert b["modes_hard"]["n_bending_0_250"] == 25  # the Wittrick-Williams count of the filter, by root search
    assert set(b["simulation"]) == set(NAMES) and all(v["success"] for v in b["simulation"].values())
    modal = np.abs(bt.System(BOGIE, tr["soft"], v0=ip.FIG8_V0).frf(f).receptance["wheel"])
    assert ip.soft_main_peaks(f, modal) == pytest.approx(c["soft"]["main_two_hz"], rel=1e-9)
    order = r["soft_order"]
    if not voigt:
        assert order is None
        return
    # the order pass: its simulations are those of the members it names, and a triple reported
    # as meeting the order has ws1 >= ws2 in its own simulation
    assert 1 <= len(order["simulated"]) <= 2
    q1, q2 = b["simulation"]["soft"]["Q_ratio"]
    if order["found"]:
        assert q1 >= q2
        assert any(s["Q_ratio"] == pytest.approx([q1, q2], rel=1e-9) for s in order["simulated"])


def test_build_tracks_refuses_an_unreachable_pinned_pinned_frequency():
    """The preset writer names the parameter when no ``k3`` gives the asked pinned-pinned frequency."""
    import json
    from pathlib import Path

    params = json.loads((Path(__file__).resolve().parents[1] / "docs" / "identification-paper.json")
                        .read_text())["params"]
    params["very_hard"].update(m3=6.0, f_pp=1200.0)  # light rail seat, stiff pad: k1 would be negative
    with pytest.raises(bt.ParameterError, match="very_hard.f_pp"):
        _script().build_tracks(params)


def _lorentz(f, peaks):
    """A sum of resonance-like bumps ``h / (1 + ((f - f0) / 2)^2)``."""
    return sum(h / (1.0 + ((f - f0) / 2.0) ** 2) for f0, h in peaks) + 1e-3


@pytest.mark.parametrize("name, peaks, expected", [
    ("soft", [(48.0, 1.0), (97.0, 0.6)], 0.0),
    # the paper's 97 Hz peak present but not among the two largest in 20-100 Hz: 88 Hz counts
    ("soft", [(48.0, 1.0), (88.0, 0.6), (97.0, 0.3)], (92.0 - 88.0) / 5.0),
    ("soft", [(48.0, 1.0), (97.0, 0.6), (130.0, 2.0)], 0.0),   # above 100 Hz: not in the window
    ("soft", [(56.0, 1.0), (97.0, 0.6)], (56.0 - 51.0) / 5.0),
    ("hard", [(126.0, 1.0), (82.0, 0.5)], 0.0),
    ("hard", [(110.0, 1.0), (82.0, 0.5)], (121.0 - 110.0) / 5.0),
    ("very_hard", [(112.0, 1.0)], 0.0),
    ("very_hard", [(82.0, 1.0), (112.0, 0.5)], (107.0 - 82.0) / 5.0),
])
def test_main_peaks_penalty(name, peaks, expected):
    """Stage 4's objective: the largest peaks of one curve against the paper's frequencies."""
    f = ip.FIG8_FREQS
    assert ip.main_peaks_penalty(name, f, _lorentz(f, peaks)) == pytest.approx(expected, abs=0.05)


def test_main_peaks_penalty_refuses_an_unknown_track():
    f = ip.FIG8_FREQS
    with pytest.raises(bt.ParameterError, match="name"):
        ip.main_peaks_penalty("medium", f, _lorentz(f, [(50.0, 1.0)]))


def test_q_penalty_sleeper_margin():
    """The sleeper-passing line must exceed ``sleeper_margin`` x the unbalance line."""
    tot, s, u = [0.14, 0.13], [0.08, 0.08], [0.07, 0.07]
    assert ip.q_penalty("soft", tot, s, u) == 0.0
    assert ip.q_penalty("soft", tot, s, u, sleeper_margin=1.25) == pytest.approx(
        2 * (1.25 * 0.07 - 0.08) / 0.02)
    # ws2 above ws1 on the soft track, and outside the band
    assert ip.q_penalty("soft", [0.13, 0.14], s, u) == pytest.approx(0.01 / 0.01)
    assert ip.q_penalty("soft", [0.20, 0.13], s, u) == pytest.approx(0.02 / 0.02)


def test_simulation_tables_script_agrees_with_the_report():
    """``scripts/simulation_tables.py`` (the whole-model tables of docs/simulation.md) measures
    the same Q amplitudes as the identification report's simulations (right wheels), and refuses
    an unknown case."""
    import importlib.util
    import json
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    spec = importlib.util.spec_from_file_location("simulation_tables_script", root / "scripts" / "simulation_tables.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    rep = json.loads((root / "docs" / "identification-paper.json").read_text())["simulation"]["soft"]
    m = mod.measure("soft-58.2")
    assert m["success"]
    assert [m["Q_amplitude_over_static"][i] for i in (1, 3)] == pytest.approx(rep["Q_ratio"], abs=6e-4)
    assert m["slip_max"][0] >= m["slip_mean"][0] > 0.0
    assert mod.main(["nowhere"]) == 2


@pytest.mark.parametrize("name", ["soft", "hard"])
def test_sleeper_harmonics_equal_the_vertical_simulation(name):
    """Two independent solutions of the parametrically excited track: the harmonic balance of
    DirectFRF.sleeper_harmonics (exact dynamic stiffness, frequency domain) and the time
    integration of the modal equations (vertical model, linearised Hertz spring and creep, no
    unbalance) give the same lines of Q at v0/l_s, 2 v0/l_s, 3 v0/l_s on both wheelsets; the
    first-harmonic estimate on the mean track (sleeper_line) misses the first line by > 2 %
    (the mean of (2.2) is 5/8, not 1/2)."""
    from bogietrack.analysis import ModalModel, Simulation

    tr, v0 = bt.presets.track(name), ip.SIM_CASES[name]["v0"]
    h = ip.DirectFRF(BOGIE, tr, v0, voigt=True).sleeper_harmonics(3)
    sim = Simulation(ModalModel(BOGIE, tr, v0=v0, lateral=False, basis_f_max=2000.0), lateral=False,
                     unbalance=False, hertz="linear", creep="linear")
    res = sim.run(0.6)
    assert res.success
    fs = v0 / tr.sleeper_spacing
    lines = res.line_amplitudes("Q", [fs, 2 * fs, 3 * fs], t_from=0.3) / BOGIE.static_wheel_load
    np.testing.assert_allclose(h[1:3].T, lines[:, :2], rtol=2e-3)
    np.testing.assert_allclose(h[3], lines[:, 2], rtol=0.05, atol=2e-5)
    lin = ip.DirectFRF(BOGIE, tr, v0).sleeper_line()
    assert np.all(np.abs(lin / h[1] - 1.0) > 0.02)
    with pytest.raises(bt.ParameterError, match="harmonics"):
        ip.DirectFRF(BOGIE, tr, v0).sleeper_harmonics(0)


def test_soft_order_mechanism_evidence():
    """``--evidence-soft-order-mechanism``: the vertical model's simulated sleeper line agrees with
    its harmonic balance (Hertz and creep nonlinear here, so within 1 %) and has ws1 above ws2,
    as the harmonic balance (the whole model's order is the one of docs/simulation.md)."""
    mod = _script()
    r = mod.soft_order_mechanism(variants=("vertical", "whole"))
    hb, v, w = r["harmonic_balance"], r["vertical"], r["whole"]
    assert v["success"] and w["success"]
    np.testing.assert_allclose(v["sleeper_line"], hb, rtol=0.01)
    assert hb[0] > hb[1] and v["sleeper_line"][0] > v["sleeper_line"][1]
    with pytest.raises(bt.ParameterError, match="variant"):
        mod.soft_order_mechanism(variants=("sideways",))
