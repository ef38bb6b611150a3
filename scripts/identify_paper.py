"""Identify the track presets soft / hard / very_hard against the paper's forced response (issue 10).

Run:  python scripts/identify_paper.py            (search, then write the presets and the report)
      python scripts/identify_paper.py --no-write (search only, print the parameters)
      python scripts/identify_paper.py --evidence-hard      (hard-track peaks with Sec. 4.1)
      python scripts/identify_paper.py --evidence-low-band  (0-20 Hz ordering, a few seconds)
      python scripts/identify_paper.py --evidence-above-155 hard   (about 10 minutes per track)
      python scripts/identify_paper.py --evidence-above-155-joint 1024  (the three together, ~15 min)
      python scripts/identify_paper.py --evidence-joint       (stage 6 alone from its stored start, ~20 min)
      python scripts/identify_paper.py --evidence-joint --undamped-direct --joint-rounds 6 --order-sims 0
                                         (the earlier search: ranked without the Voigt term, six rounds)
      python scripts/identify_paper.py --evidence-soft-order  (soft ws1 >= ws2 of Fig. 9, ~10 min)
      python scripts/identify_paper.py --evidence-soft-order-mechanism  (what decides it, ~10 s)

The search is deterministic (fixed seeds) and takes about 30 minutes of one core for stages
1-5 and 20 minutes of two processes for stage 6: stage 1 is a block-coordinate differential evolution of the mean vertical cushions
against the Fig. 8 statements (:func:`bogietrack.studies.identify_fig8`), stage 2
adds the over/between contrast and the Q amplitudes of Sec. 4.3 and, on the hard track,
the Sec. 4.1 mode counts (:func:`bogietrack.studies.identify`), stage 3 refits the hard
track with the exact pinned-pinned frequency, stage 4 the soft track against the final
hard and very hard curves with its two largest peaks held to the paper's, stage 5 the
very hard track against the final soft and hard ones with the height ordering weighted,
stage 6 the three tracks together (:func:`joint_fig8_search`): the statement above 155 Hz
with every statement stages 1-5 meet held, on the direct FRF with the axle's Voigt damping,
and the soft members simulated for the wheelset order of Fig. 9.
The starting
tracks are the reference-model presets ``<name>_reference`` (their lateral cushions,
couplings other than ``k_cy``, rail and support data are kept).  The report
(docs/identification-paper.json) holds the measured Fig. 8 statements, the modes
checks, the linear Q estimates and, unless ``--no-sim``, the 0.6 s simulations.
``tests/test_identify_paper.py::test_identification_reproduces_presets`` (slow) reruns
:func:`run` and compares with the shipped presets.
"""

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

import bogietrack as bt
from bogietrack import studies as ip
from bogietrack import presets

ROOT = Path(__file__).resolve().parents[1]
NAMES = ("soft", "hard", "very_hard")


def mean_parameters(track, contrast=0.05):
    """Search parameters of the mean vertical cushion of a track (start values)."""
    o, b = track.cushion.vertical_over_sleeper, track.cushion.vertical_between_sleepers
    m = {k: 0.5 * (getattr(o, k) + getattr(b, k)) for k in ("m1", "m2", "m3", "k1", "k2", "k3", "d1", "d2", "d3")}
    p = {k: m[k] for k in ("m1", "m2", "m3", "k2", "d1", "d2", "d3")}
    p["f_pp"] = math.sqrt(m["k3"] / m["m3"]) / (2 * math.pi)
    p["k_cy"] = track.coupling.k_cy
    p["contrast"] = contrast
    return p


def run(log=None):
    """The deterministic search; returns ``{name: parameters}`` and the stage history."""
    bogie = presets.bogie("25ANa")
    base = {n: presets.track(n + "_reference") for n in NAMES}
    # stage 1: Fig. 8 only, from the reference tracks
    p1, h1 = ip.identify_fig8(bogie, base, sweeps=1, maxiter=8, popsize=5, seed=1, log=log)
    for n in NAMES:
        p1[n]["contrast"] = 0.05
    # stage 2a: hard (restarted from the reference mean cushion: stage 1 breaks Sec. 4.1 on it), soft
    s2 = {n: dict(p1[n]) for n in NAMES}
    s2["hard"] = mean_parameters(base["hard"])
    pa, ha = ip.identify(bogie, base, s2, names=("hard", "soft"), maxiter=12, popsize=7, seed=21, log=log)
    # stage 2b: very hard, held curves from stage 1
    pb, hb = ip.identify(bogie, base, {n: dict(p1[n]) for n in NAMES}, names=("very_hard",),
                         maxiter=18, popsize=7, seed=21, log=log)
    params = {"soft": pa["soft"], "hard": pa["hard"], "very_hard": pb["very_hard"]}
    # stage 3: hard again with the exact pinned-pinned k3 (the search's k3 = m3 (2 pi f_pp)^2
    # puts its third frequency at 1.4-1.6 kHz; solving k3 exactly moved f12 by +3.3 %)
    s3 = {n: dict(p) for n, p in params.items()}
    s3["soft"]["k3_exact"] = 1.0  # held soft curve as build_tracks makes it
    pc, hc = ip.identify(bogie, base, s3, names=("hard",), maxiter=6, popsize=6, seed=31, log=log,
                         exact_pp=True)
    params["hard"] = dict(pc["hard"], exact_pp=1.0)
    # stage 4: soft again, against the final hard and very hard curves (stage 3 moved the
    # hard one after soft was fitted) with the exact pinned-pinned k3 and its two largest
    # peaks in 20-100 Hz held to the paper's 48 and 97 Hz (the explicit numbers, which also
    # set the speed of Fig. 9; main_peaks_penalty) weighted x 10 over the band statements;
    # the sleeper line held 25 % above the unbalance line in the linear Q estimate (at 5 %
    # the simulation's strongest line of Q was the unbalance one)
    s4 = {n: dict(p) for n, p in params.items()}
    pd, hd = ip.identify(bogie, base, s4, names=("soft",), maxiter=12, popsize=7, seed=41,
                         freqs=ip.FIG8_FREQS, log=log, exact_pp=True, peak_weight=10.0,
                         sleeper_margin=1.25)
    params["soft"] = dict(pd["soft"], exact_pp=1.0)
    # stage 5: very hard again, against the final soft and hard curves, exact pinned-pinned
    # k3, the height ordering hard > very hard > soft (the paper: "stronger damping
    # identified in the very hard track") weighted x 10
    s5 = {n: dict(p) for n, p in params.items()}
    pe, he = ip.identify(bogie, base, s5, names=("very_hard",), maxiter=14, popsize=7, seed=51,
                         freqs=ip.FIG8_FREQS, log=log, exact_pp=True, height_weight=10.0)
    params["very_hard"] = dict(pe["very_hard"], exact_pp=1.0)
    # stage 6: the three tracks together (joint_fig8_search), from stages 3-5: every statement
    # they meet held per track and per triple, the largest third-octave ratio above 155 Hz
    # minimised on the direct FRF with the axle's Voigt damping (equal to the modal one there),
    # the soft members simulated for ws1 >= ws2 of Fig. 9
    start = {n: dict(p) for n, p in params.items()}
    r6 = joint_fig8_search(start=start, log=log)
    if r6["best"] is not None:
        params = {n: dict(r6["best"]["params"][n], exact_pp=1.0) for n in NAMES}
    h6 = {"start": start, "rounds": r6["rounds"], "modal_checked": r6["modal_checked"],
          "soft_order": r6["soft_order"]}
    return params, {"stage1": h1, "stage2a": ha, "stage2b": hb, "stage3": hc, "stage4": hd,
                    "stage5": he, "stage6": h6}


def build_tracks(params):
    """Tracks of the identified parameters on the reference presets' other data."""
    import dataclasses

    out = {}
    for n in NAMES:
        p = params[n]
        base = presets.track(n + "_reference")
        t = ip.track_from_vector(base, p, contrast=p["contrast"])
        if p.get("exact_pp") or not ip.pinned_pinned_in_range(t):
            # the search's k3 = m3 (2 pi f_pp)^2 misplaces the third frequency: solve k3 exactly
            q = _exact(base, p, n)
            t = ip.track_from_vector(base, q, contrast=p["contrast"])
            for _ in range(3):  # keep both positions inside 900-1200 Hz (contrast spreads them)
                c = t.cushion
                f3 = [ip.cushion_third_frequency(v.m1, v.m2, v.m3, v.k1, v.k2, v.k3)
                      for v in (c.vertical_over_sleeper, c.vertical_between_sleepers)]
                if f3[0] <= 1200.0 and f3[1] >= 900.0:
                    break
                scale = 1199.0 / f3[0] if f3[0] > 1200.0 else 901.0 / f3[1]
                q = _exact(base, dict(p, f_pp=q["f_pp"] * scale), n)
                t = ip.track_from_vector(base, q, contrast=p["contrast"])
            params[n]["k3_exact"] = q["k3"]
            params[n]["f_pp_exact"] = q["f_pp"]
        out[n] = dataclasses.replace(t, name=n)
    return out


def _exact(base, p, name):
    """:func:`bogietrack.studies.exact_pinned_pinned`, refused with the parameter where no
    ``k3`` puts the cushion's third frequency at ``f_pp`` with the static stiffness met."""
    q = ip.exact_pinned_pinned(base.nominal_static_stiffness, p)
    if q is None:
        raise bt.ParameterError(f"{name}.f_pp", p["f_pp"],
                                "a pinned-pinned frequency the cushion can reach with its static stiffness")
    return q


def write_presets(params, out_dir=None):
    """Rewrite presets/track-<name>.toml with the identified vertical cushions and k_cy."""
    out_dir = Path(out_dir) if out_dir else Path(presets.__file__).parent
    tracks = build_tracks(params)
    for n, t in tracks.items():
        src = {k: v[2] for k, v in presets.sources("track", n + "_reference").items()}
        p, tag = params[n], ip.IDENTIFIED_TAG
        c = f"contrast c = {p['contrast']:.4f} in {ip.CONTRAST_RANGE}"
        for pos, sign in (("over_sleeper", "+"), ("between_sleepers", "-")):
            key = f"track.cushion.vertical_{pos}"
            for f in ("m1", "m2", "m3", "d1", "d2", "d3"):
                src[f"{key}.{f}"] = f"{tag}; range {ip.RANGES[f][n]} (docs/model.md)"
            src[f"{key}.k2"] = f"{tag}; mean in {ip.RANGES['k2'][n]}, x (1 {sign} c), {c}"
            how = ("solved for the third natural frequency of the mean cushion at f_pp"
                   if "k3_exact" in p else "m3 (2 pi f_pp)^2")
            src[f"{key}.k3"] = (f"{tag}; {how}, f_pp = {p['f_pp']:.1f} Hz in "
                                f"{ip.RANGES['f_pp'][n]} Hz, x (1 {sign} c), {c}")
            src[f"{key}.k1"] = (f"{tag}; from the static stiffness {t.nominal_static_stiffness:.3g} N/m "
                                f"of the mean cushion, x (1 {sign} c), {c}")
        src["track.coupling.k_cy"] = f"{tag}; range {ip.RANGES['k_cy'][n]} (docs/model.md)"
        old = presets.text("track", n + "_reference").splitlines()
        desc = next(line for line in old if line.startswith("description"))
        header = (f"bogietrack track preset: {n}\n{desc.split('=', 1)[1].strip().strip(chr(34))}\n"
                  "Vertical cushions and k_cy identified to the paper's forced response by\n"
                  "`python scripts/identify_paper.py`; the other numbers are those of the\n"
                  f"reference-model preset {n}_reference.\n"
                  "Source tags: [PAPER] fixed by the paper, [SRC] public source, [DER] derived, "
                  "[EST] estimate, [ID] identified.")
        text = presets.dumps(t, src, header=header)
        text = text.replace('kind = "track"\n', f'kind = "track"\n{desc}\n', 1)
        (out_dir / f"track-{n}.toml").write_text(text)
    return tracks


def report(params, tracks, with_sim=True):
    """Measured statements of the identified set."""
    bogie = presets.bogie("25ANa")
    freqs = ip.FIG8_FREQS
    curves = ip.fig8_curves(bogie, tracks, freqs)
    modal = {n: np.abs(bt.System(bogie, t, v0=ip.FIG8_V0).frf(freqs).receptance["wheel"])
             for n, t in tracks.items()}
    out = {"params": params, "fig8_direct": ip.fig8_checks(freqs, curves),
           "fig8_modal": ip.fig8_checks(freqs, modal),
           "fig8_modal_at_sec43_speeds": ip.fig8_checks(freqs, {
               n: np.abs(bt.System(bogie, t, v0=ip.SIM_CASES[n]["v0"]).frf(freqs).receptance["wheel"])
               for n, t in tracks.items()}),
           "fig8_penalty_terms": ip.fig8_penalty(freqs, curves, breakdown=True),
           "modes_hard": ip.modes_checks(bogie, tracks["hard"]), "q_linear": {}}
    for n in NAMES:
        tot, s, u = ip.q_estimate(bogie, tracks[n], ip.SIM_CASES[n]["v0"])
        d = ip.DirectFRF(bogie, tracks[n], ip.SIM_CASES[n]["v0"])
        out["q_linear"][n] = {"total": tot.tolist(), "sleeper": s.tolist(), "unbalance": u.tolist(),
                              "torque_unbalance_line": d.unbalance_torque().tolist()}
    if with_sim:
        out["simulation"] = ip.simulation_checks(bogie, tracks)
    return out


def _jsonable(o):
    if isinstance(o, dict):
        return {k: _jsonable(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_jsonable(v) for v in o]
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    if isinstance(o, np.bool_):
        return bool(o)
    return o


def hard_peaks_reachability(bogie, base, maxiter=10, popsize=6, seed=5, log=None):
    """Evidence search: can the hard track give the paper's peaks while Sec. 4.1 holds?

    Differential evolution over :data:`RANGES` (hard) of the hard-track terms of Fig. 8
    only (largest peak 126 +/- 5 Hz, a local peak at 82.5 +/- 3.5 Hz, in 5 Hz units) plus
    :func:`mode_count_penalty`.  A best cost > 0 means no set in the ranges was found
    that meets both.

    Returns
    -------
    best : dict
        Parameters, cost, the hard-track peaks and the mode-count penalty at the best point.
    """
    from scipy.optimize import differential_evolution
    import numpy as np

    freqs = np.arange(20.0, 300.0, 3.0)

    def terms(z):
        p = ip.unpack_parameters(z, "hard")
        tr = ip.track_from_vector(base, p)
        if tr is None:
            return 1e3, None, None
        y = np.abs(ip.DirectFRF(bogie, tr, ip.FIG8_V0).receptance(freqs)[ip.FIG8_OUTPUT])
        pf, py = ip.refined_peaks(freqs, y)
        fm = float(pf[np.argmax(py)]) if len(pf) else float(freqs[np.argmax(y)])
        mc = ip.mode_count_penalty(bogie, tr)
        return ip.main_peaks_penalty("hard", freqs, y) + mc, (fm, list(pf)), mc

    def cb(xk, convergence=None):
        if log is not None:
            log(f"hard reachability: best {terms(xk)[0]:.4f}")

    res = differential_evolution(lambda z: terms(z)[0], ip.parameter_bounds("hard"), maxiter=maxiter,
                                 popsize=popsize, seed=seed, polish=False, init="sobol", callback=cb)
    c, pk, mc = terms(res.x)
    return {"params": ip.unpack_parameters(res.x, "hard"), "cost": float(c), "main_hz": pk[0],
            "peaks_hz": [float(f) for f in pk[1]], "mode_count_penalty": float(mc),
            "evaluations": int(res.nfev)}


def sampled_track(base, name, z, contrast=0.0):
    """The track of one evidence-search point: log parameters ``z`` of :data:`PARAMS`
    (``name``'s ranges) with the exact pinned-pinned ``k3`` where it exists, else
    ``m3 (2 pi f_pp)^2``, and the over/between ``contrast``; ``None`` where the static
    stiffness cannot be met."""
    p = ip.unpack_parameters(z, name)
    q = ip.exact_pinned_pinned(base.nominal_static_stiffness, p)
    return ip.track_from_vector(base, p if q is None else q, contrast=contrast)


def low_band_ordering(bogie, n=64, seed=1, freqs=None):
    """Evidence search: in 0-20 Hz, can a stiffer track's Fig. 8 curve lie above the soft one's?

    Samples ``n`` tracks of each kind (scrambled Sobol points in :data:`RANGES`, the exact
    pinned-pinned ``k3`` where it exists, the static stiffness by construction) and compares
    the Fig. 8 output of every (soft, hard) and (soft, very hard) pair at each frequency.

    Returns
    -------
    dict
        ``freqs_hz``; ``hard_above_soft``, ``very_hard_above_soft``: the fraction of the
        pairs in which the stiffer track's curve is not below the soft one's, per frequency;
        ``tracks``: the number of valid samples of each kind.
    """
    from scipy.stats import qmc

    f = np.arange(2.0, 20.01, 0.5) if freqs is None else np.asarray(freqs, dtype=float)
    curves = {}
    for name in NAMES:
        base = presets.track(name + "_reference")
        bd = np.array(ip.parameter_bounds(name))
        ys = []
        for x in qmc.Sobol(len(ip.PARAMS), seed=seed).random(n):
            tr = sampled_track(base, name, bd[:, 0] + x * (bd[:, 1] - bd[:, 0]))
            if tr is not None:
                ys.append(ip.fig8_curves(bogie, {name: tr}, f)[name])
        curves[name] = np.array(ys).reshape(len(ys), f.size)
    s = curves["soft"]

    def above(y):
        return [float(np.mean(y[:, k][None, :] >= s[:, k][:, None])) for k in range(f.size)]

    return {"freqs_hz": f.tolist(), "hard_above_soft": above(curves["hard"]),
            "very_hard_above_soft": above(curves["very_hard"]),
            "tracks": {k: int(v.shape[0]) for k, v in curves.items()}}


def similar_above_reachability(bogie, name, maxiter=25, popsize=8, seed=3, log=None):
    """Evidence search: how close can one track bring the three curves above 155 Hz?

    Differential evolution over :data:`RANGES` of one track (the exact pinned-pinned
    ``k3`` where it exists), the other two shipped tracks fixed, of the largest ratio of
    the third-octave band means above 155 Hz (``band_ratio_max_above_155`` of
    :func:`bogietrack.studies.fig8_checks`; the statement asks for <= 1.5).  Nothing
    else is held, so a best ratio above 1.5 means that no change of that track alone
    reaches the statement; the three together: :func:`similar_above_joint`.

    Returns
    -------
    dict
        ``track``, ``best_ratio``, ``evaluations``, ``params``.
    """
    from scipy.optimize import differential_evolution

    f = ip.FIG8_FREQS
    curves = ip.fig8_curves(bogie, {n: presets.track(n) for n in NAMES}, f)
    base = presets.track(name + "_reference")

    def ratio(z):
        tr = sampled_track(base, name, z)
        if tr is None:
            return 10.0
        c = dict(curves, **ip.fig8_curves(bogie, {name: tr}, f))
        return ip.fig8_checks(f, c)["band_ratio_max_above_155"]

    def cb(xk, convergence=None):
        if log is not None:
            log(f"{name} above 155 Hz: best ratio {ratio(xk):.3f}")

    res = differential_evolution(ratio, ip.parameter_bounds(name), maxiter=maxiter, popsize=popsize,
                                 seed=seed, polish=False, init="sobol", callback=cb, tol=1e-8)
    return {"track": name, "best_ratio": float(res.fun), "evaluations": int(res.nfev),
            "params": ip.unpack_parameters(res.x, name)}


def _fig9_soft(bogie, tr):
    """The 0.6 s Fig. 9 simulation of a soft track (58.2 m/s): its checks
    (:func:`bogietrack.studies.simulation_checks`), ws1's and ws2's Q amplitude / static,
    ws1's distance from the paper's band and whether the strongest line of Q is off v0/l_s
    (by 2 Hz or more)."""
    s = ip.simulation_checks(bogie, {"soft": tr}, names=["soft"])["soft"]
    q1, q2 = (float(q) for q in s["Q_ratio"])
    lo, hi = ip.Q_BANDS["soft"][0]
    off = max(abs(x - s["sleeper_hz"]) for x in s["Q_dominant_hz"]) >= 2.0
    return s, q1, q2, ip.band_distance(q1, lo, hi), off


def soft_order_cost(bogie, z, held):
    """Cost of one point of :func:`soft_wheelset_order` and what it measured.

    ``z``: log :data:`PARAMS` of the soft track and the log contrast; ``held``: the
    Fig. 8 curves of the hard and very hard tracks.  ``1e3`` where the static
    stiffness cannot be met or the run fails.  The Fig. 8 statements the shipped set
    meets that involve the soft curve are held: where the two largest peaks in
    20-100 Hz miss 48 +/- 3 and 97 +/- 5 Hz, the heights are not hard > very hard >
    soft or a peak above 250 Hz exceeds half the largest, the cost is ``100 +`` the
    misses (no simulation).  Else the 0.6 s simulation of Fig. 9 (58.2 m/s) runs: ws1's
    Q amplitude / static outside 0.10-0.18 or a strongest line of Q other than v0/l_s
    costs ``10 +`` the miss; otherwise the cost is ``(q2 - q1) / q1``, negative where
    ws1 >= ws2 holds.

    Returns
    -------
    cost : float
    info : dict or None
        ``Q_ratio`` (ws1, ws2), the Fig. 8 checks and ``params`` where it simulated.
    """
    f = ip.FIG8_FREQS
    tr = sampled_track(presets.track("soft_reference"), "soft", z[:-1], contrast=math.exp(z[-1]))
    if tr is None:
        return 1e3, None
    y = ip.fig8_curves(bogie, {"soft": tr}, f)["soft"]
    chk = ip.fig8_checks(f, dict(held, soft=y))
    hs, hv = chk["heights_hard_vh_soft"][2], chk["heights_hard_vh_soft"][1]
    miss = (ip.main_peaks_penalty("soft", f, y) + max(0.0, math.log(hs / hv))
            + max(0.0, chk["max_rel_height_above_250"] - 0.5))
    if not (chk["ok_soft_two_main_peaks"] and chk["ok_heights"] and chk["ok_no_peak_above_250"]):
        return 100.0 + miss, None
    s, q1, q2, miss, off = _fig9_soft(bogie, tr)
    if not s["success"]:
        c = 1e3
    elif miss > 0.0 or off:
        c = 10.0 + miss / 0.01 + off
    else:
        c = (q2 - q1) / q1
    keep = ("soft_two_main_peaks", "heights_hard_vh_soft", "soft_above_fraction", "hard_above_fraction",
            "band_ratio_max_above_155", "max_rel_height_above_250")
    return c, {"Q_ratio": [q1, q2], "Q_dominant_hz": s["Q_dominant_hz"],
               "fig8": {k: chk["soft"]["main_two_hz"] if k == "soft_two_main_peaks" else chk[k] for k in keep},
               "params": dict(ip.unpack_parameters(z[:-1], "soft"), contrast=math.exp(z[-1]))}


def soft_wheelset_order(bogie, maxiter=20, popsize=8, seed=7, log=None):
    """Evidence search: can the soft track give ws1 >= ws2 (Fig. 9) with its Fig. 8 peaks?

    Differential evolution of :func:`soft_order_cost` over the soft track's
    :data:`RANGES` and the contrast ``c`` in :data:`CONTRAST_RANGE` (the exact
    pinned-pinned ``k3`` where it exists), the shipped hard and very hard tracks
    held; it stops at the first point with a negative cost (ws1 >= ws2 with the
    statements the shipped set meets still met).

    Returns
    -------
    dict
        ``best_cost``, ``best`` (the ``info`` of :func:`soft_order_cost`),
        ``evaluations``, ``simulated`` (points that met the peaks), ``feasible``
        (also the Q band) and ``feasible_cost_range``.
    """
    from scipy.optimize import differential_evolution

    bounds = list(ip.parameter_bounds("soft")) + [tuple(math.log(x) for x in ip.CONTRAST_RANGE)]
    held = ip.fig8_curves(bogie, {n: presets.track(n) for n in ("hard", "very_hard")}, ip.FIG8_FREQS)
    seen = {}

    def cost(z):
        key = tuple(np.round(z, 12))
        if key not in seen:
            seen[key] = soft_order_cost(bogie, z, held)
        return seen[key][0]

    def feasible():
        return [c for c, info in seen.values() if info is not None and c < 10.0]

    def cb(xk, convergence=None):
        c = cost(xk)
        if log is not None:
            log(f"soft ws1 >= ws2: best cost {c:.5f}, {len(seen)} points, {len(feasible())} feasible")
        return c < 0.0

    res = differential_evolution(cost, bounds, maxiter=maxiter, popsize=popsize, seed=seed, polish=False,
                                 init="sobol", callback=cb, tol=1e-8)
    fe = feasible()
    return {"best_cost": float(res.fun), "best": seen[tuple(np.round(res.x, 12))][1],
            "evaluations": int(res.nfev), "simulated": sum(v[1] is not None for v in seen.values()),
            "feasible": len(fe), "feasible_cost_range": [float(min(fe)), float(max(fe))] if fe else None}


def soft_order_mechanism(variants=("whole", "vertical", "k_ct x 0.3", "k_ct x 3", "primary ky x 5",
                                   "secondary dy x 3")):
    """Evidence: what decides ws1 >= ws2 on the soft track (Fig. 9, 58.2 m/s).

    Runs the 0.6 s simulation of the shipped soft track as the whole model (``whole``), with
    the lateral subsystem off (``vertical``) and, whole, with the rail's torsional coupling
    ``k_ct`` of the two cushions scaled (``k_ct x 0.3``, ``k_ct x 3``) or the bogie's lateral
    suspension changed (``primary ky x 5``, ``secondary dy x 3``, both [EST]), and reports for the
    right wheels of both wheelsets the line of Q at v0/l_s (least squares on 0.3-0.6 s) and
    the Q amplitude / static (half peak-to-peak over the mean), beside the harmonic balance
    of the vertical model (:meth:`bogietrack.studies.DirectFRF.sleeper_harmonics`).

    Returns
    -------
    dict
        ``{variant: {"sleeper_line": [ws1, ws2], "Q_ratio": [ws1, ws2]}}`` and
        ``"harmonic_balance"``: the vertical model's line at v0/l_s.
    """
    import dataclasses

    from bogietrack.analysis import ModalModel, Simulation

    bogie, tr = presets.bogie("25ANa"), presets.track("soft")
    v0 = ip.SIM_CASES["soft"]["v0"]
    fs = v0 / tr.sleeper_spacing
    out = {"harmonic_balance": ip.DirectFRF(bogie, tr, v0, voigt=True).sleeper_harmonics(2)[1, [1, 3]].tolist()}
    for name in variants:
        if name == "vertical":
            res = Simulation(ModalModel(bogie, tr, v0=v0, lateral=False, basis_f_max=2000.0), lateral=False).run(0.6)
        else:
            t, b = tr, bogie
            if name.startswith("k_ct x "):
                t = dataclasses.replace(tr, coupling=dataclasses.replace(
                    tr.coupling, k_ct=tr.coupling.k_ct * float(name.split()[-1])))
            elif name == "primary ky x 5":
                b = dataclasses.replace(bogie, primary=dataclasses.replace(bogie.primary, ky=5 * bogie.primary.ky))
            elif name == "secondary dy x 3":
                b = dataclasses.replace(bogie, secondary=dataclasses.replace(bogie.secondary,
                                                                              dy=3 * bogie.secondary.dy))
            elif name != "whole":
                raise bt.ParameterError("variant", name, "'whole', 'vertical', 'k_ct x <factor>', "
                                        "'primary ky x 5' or 'secondary dy x 3'")
            res = bt.System(b, t, v0=v0).simulate(0.6)
        q = res.summary(t_from=0.3)["Q"]
        mean = q["mean"][[1, 3]]
        out[name] = {"success": bool(res.success),
                     "sleeper_line": (res.line_amplitudes("Q", [fs], t_from=0.3)[[1, 3], 0] / mean).tolist(),
                     "Q_ratio": (q["amplitude"][[1, 3]] / mean).tolist()}
    return out


def best_triples(S, H, V, keep=1, allowed=None, within=None, per_member=False):
    """The ``keep`` triples (soft, hard, very hard) of the smallest largest band ratio.

    ``S, H, V``: log band means of the members of each kind (rows).  The largest
    over the bands of ``max/min`` of three numbers is the largest of the three
    pairwise ratios, so every triple follows from three pairwise matrices.
    ``allowed(i)``: for soft member ``i`` the admissible (hard, very hard) pairs
    (boolean matrix), or all.  Returns the list of ``(ratio, i, j, k)`` ascending
    (with ``per_member``, the ``keep`` best of every soft member ``i``, all of them),
    the number of admissible triples within the factor ``within`` (0 if ``None``)
    and the three pairwise matrices (log).
    """
    def pair(a, b):
        return np.max(np.abs(a[:, None, :] - b[None, :, :]), axis=2)

    Rsh, Rsv, Rhv = pair(S, H), pair(S, V), pair(H, V)
    out, count = [], 0
    for i in range(S.shape[0]):
        m = np.maximum(np.maximum(Rsh[i][:, None], Rsv[i][None, :]), Rhv)
        if allowed is not None:
            m = np.where(allowed(i), m, np.inf)
        if within is not None:
            count += int(np.count_nonzero(m <= math.log(within)))
        flat = m.ravel()
        for q in np.argpartition(flat, min(keep, flat.size - 1))[:keep]:
            if np.isfinite(flat[q]):
                j, k = np.unravel_index(q, m.shape)
                out.append((float(math.exp(flat[q])), i, int(j), int(k)))
    return sorted(out)[:None if per_member else keep], count, (Rsh, Rsv, Rhv)


def _map(fn, args, workers):
    """``map(fn, *args)`` in ``workers`` processes (1: in this one)."""
    from concurrent.futures import ProcessPoolExecutor

    if workers > 1 and args[0]:
        with ProcessPoolExecutor(workers) as ex:
            return list(ex.map(fn, *args, chunksize=4))
    return list(map(fn, *args))


def similar_above_joint(bogie, n=512, seed=11, log=None):
    """Evidence search over the three tracks together: the statement above 155 Hz.

    Each track's Fig. 8 curve depends on its own nine parameters only, so the joint
    space of the three tracks is the product of their three spaces: ``n`` tracks of
    each kind (scrambled Sobol points in :data:`RANGES`, the exact pinned-pinned ``k3``
    where it exists, the static stiffness by construction) and the shipped presets
    give every one of the ``n^3`` triples, all of which are measured.  The largest
    band ratio of a triple is the largest of its three pairwise ones (the largest
    over the bands of ``max/min`` of three numbers is the largest pairwise ratio),
    so the best triple follows from three ``n x n`` matrices.

    Returns
    -------
    dict
        ``bands_hz``; ``tracks``: valid samples per kind; ``best_ratio`` and
        ``best_triple`` (the parameters) over all triples; ``fraction_within`` of the
        triples with every band within 1.5; ``band_best_ratio``: per band, the best
        triple for that band alone; ``band_range``: per kind and band, the smallest
        and largest band mean (m/N) of the samples; ``pair_best_ratio``: the best
        pair of each two kinds.
    """
    from scipy.stats import qmc

    freqs = ip.FIG8_FREQS
    factor = ip.FIG8_TARGETS["similar_factor"]
    f = freqs[freqs >= ip.FIG8_TARGETS["similar_above"]]
    logs, pars = {}, {}
    for name in NAMES:
        base = presets.track(name + "_reference")
        bd = np.array(ip.parameter_bounds(name))
        rows, ps = [np.log(ip.band_means(f, ip.fig8_curves(bogie, {name: presets.track(name)}, f)[name])[1])], ["shipped"]
        for k, x in enumerate(qmc.Sobol(len(ip.PARAMS), seed=seed).random(n)):
            z = bd[:, 0] + x * (bd[:, 1] - bd[:, 0])
            tr = sampled_track(base, name, z)
            if tr is None:
                continue
            rows.append(np.log(ip.band_means(f, ip.fig8_curves(bogie, {name: tr}, f)[name])[1]))
            ps.append(ip.unpack_parameters(z, name))
            if log is not None and (k + 1) % 64 == 0:
                log(f"{name}: {k + 1} of {n} samples")
        logs[name], pars[name] = np.array(rows), ps
    bands = ip.band_means(f, np.ones(f.size))[0]
    S, H, V = logs["soft"], logs["hard"], logs["very_hard"]
    found, within, (Rsh, Rsv, Rhv) = best_triples(S, H, V, keep=1, within=factor)
    best, arg = found[0][0], found[0][1:]
    band_best = []
    for b in range(len(bands)):
        sb, hb, vb = S[:, b], H[:, b], V[:, b]
        # per band alone: the three numbers closest together (sorted sweep over the union)
        allv = np.sort(np.concatenate([sb, hb, vb]))
        lo_best = np.inf
        for lo in allv:
            hi = max(float(np.min(x[x >= lo])) if np.any(x >= lo) else np.inf for x in (sb, hb, vb))
            lo_best = min(lo_best, hi - lo)
        band_best.append(float(math.exp(lo_best)))
    total = S.shape[0] * H.shape[0] * V.shape[0]
    return {"bands_hz": [[round(lo, 1), round(hi, 1)] for lo, hi in bands],
            "tracks": {k: int(v.shape[0]) for k, v in logs.items()},
            "triples": int(total), "best_ratio": best,
            "best_triple": {nm: pars[nm][ix] for nm, ix in zip(NAMES, arg)},
            "fraction_within": within / total, "band_best_ratio": band_best,
            "band_range": {nm: [[float(math.exp(a)), float(math.exp(b))] for a, b in
                                zip(logs[nm].min(axis=0), logs[nm].max(axis=0))] for nm in NAMES},
            "pair_best_ratio": {"soft-hard": float(math.exp(Rsh.min())), "soft-very_hard": float(math.exp(Rsv.min())),
                                "hard-very_hard": float(math.exp(Rhv.min()))}}


def _joint_member(name, z, contrast, voigt=True):
    """One pool member of :func:`joint_fig8_search`: its direct Fig. 8 curve (with the axle's
    Voigt damping unless ``voigt`` is false) and whether it meets the statements of its own
    track (``None`` where the static stiffness or the exact pinned-pinned ``k3`` cannot be met)."""
    base = presets.track(name + "_reference")
    q = ip.exact_pinned_pinned(base.nominal_static_stiffness, ip.unpack_parameters(z, name))
    tr = None if q is None else ip.track_from_vector(base, q, contrast=contrast)
    if tr is None:
        return None
    bogie = presets.bogie("25ANa")
    f = ip.FIG8_FREQS
    y = ip.fig8_curves(bogie, {name: tr}, f, voigt=voigt)[name]
    ok = ip.peak_height_above(f, y) <= 0.5 and ip.pinned_pinned_in_range(tr)
    if ok and name == "soft":
        ok = ip.main_peaks_penalty("soft", f, y) == 0.0
    if ok:  # linear Q: the shipped set's bands (soft, very hard), the sleeper line the fundamental
        tot, sl, un = ip.q_estimate(bogie, tr, ip.SIM_CASES[name]["v0"])
        (b1, b2) = ip.Q_BANDS[name]
        ok = bool(np.all(sl >= 1.25 * un))
        if name != "hard":
            ok = ok and b1[0] <= tot[0] <= b1[1] and (b2 is None or b2[0] <= tot[1] <= b2[1])
    if ok and name == "hard":
        ok = ip.mode_count_penalty(bogie, tr) == 0.0
    return y, bool(ok)


def _modal_curve(name, z, contrast):
    """The Fig. 8 curve of one pool member on the modal FRF of :meth:`bogietrack.System.frf`."""
    tr = sampled_track(presets.track(name + "_reference"), name, z, contrast=contrast)
    return np.abs(bt.System(presets.bogie("25ANa"), tr, v0=ip.FIG8_V0).frf(ip.FIG8_FREQS).receptance["wheel"])


def _soft_order_member(z, contrast):
    """The 0.6 s Fig. 9 simulation of one soft pool member: ``(q1, q2, held)``, ``held`` where
    the run succeeds, ws1's Q amplitude / static is in the paper's band and the strongest line
    of Q is v0/l_s (within 2 Hz)."""
    tr = sampled_track(presets.track("soft_reference"), "soft", z, contrast=contrast)
    s, q1, q2, miss, off = _fig9_soft(presets.bogie("25ANa"), tr)
    return q1, q2, bool(s["success"] and miss == 0.0 and not off)


#: Half-widths (log) of the growth rounds of :func:`joint_fig8_search`.
JOINT_ROUNDS = (0.12, 0.06, 0.05, 0.04, 0.03, 0.03, 0.03, 0.02, 0.02, 0.02)


def joint_fig8_search(n=512, rounds=JOINT_ROUNDS, per=24,
                      parents=16, keep=40, margin=1.1, seed=17, workers=2, voigt=True, order_sims=16, start=None,
                      log=None):
    """Evidence search over the three tracks together: the Fig. 8 statement above 155 Hz with
    every statement the shipped set meets held.

    The bogie is the shipped 25ANa.  Pools of tracks of each kind: the start one (``start``,
    ``{name: parameters with the contrast}``, default the set of stages 1-5 that stage 6 of
    docs/identification-paper.json started from), ``n`` scrambled Sobol points over the documented ranges
    and ``n`` in a box of +/- 0.5 (log) around it,
    then, for each entry of ``rounds``, ``per`` uniform perturbations of that half-width (log)
    around each member of the best triples (up to ``parents`` per kind).  A member counts where
    the static stiffness and the exact pinned-pinned ``k3`` are met, no peak above 250 Hz exceeds
    half its largest value, both positions keep their pinned-pinned frequency in 900-1200 Hz at
    the start contrast of its kind, the sleeper line of the linear Q estimate is at least
    1.25 times the unbalance line and, soft, its two largest peaks in 20-100 Hz are 48 +/- 3 and
    97 +/- 5 Hz and its Q estimate in 0.10-0.18, very hard, its Q estimates in 0.19-0.31 /
    0.15-0.25, hard, the Sec. 4.1 counts hold (:func:`bogietrack.studies.mode_count_penalty`).
    Every triple of counted members is measured (direct FRF, heights hard > very hard > soft
    with the factor ``margin`` each, the largest third-octave ratio above 155 Hz); the ``keep``
    best are measured again on the modal FRF of :meth:`bogietrack.System.frf` (the one of the
    shipped tables), and the best of those that meets the held statements there is checked
    against Sec. 4.1 (:func:`bogietrack.studies.modes_checks`) and simulated as Figs. 9-10
    (:func:`bogietrack.studies.simulation_checks`).  Deterministic for a given
    ``seed`` (``workers`` processes evaluate the members; 1: in this process).  The direct FRF
    carries the axle's Voigt damping (equal to the modal FRF within 4e-5 in the band means
    above 155 Hz); ``voigt=False`` ranks on the undamped direct FRF instead, whose band means
    there differ from the modal ones by up to 27 % (the search of the previous evidence).
    With ``order_sims`` > 0 the soft members, in the order of the best triple each one
    forms, are simulated as Fig. 9 (up to ``order_sims`` of them); the reported triple is
    then the best one whose soft member gives ws1 >= ws2 with ws1's Q in its band and the
    sleeper line the strongest, if any such triple holds on the modal FRF.

    Returns
    -------
    dict
        ``rounds``: per round the counted members and the best direct ratio;
        ``modal_checked``: the members measured on the modal FRF; ``soft_order``: the
        simulated soft members (``None`` without ``order_sims``); ``best``: the triple
        (parameters with the contrast), its modal Fig. 8 checks, its Sec. 4.1 checks and its
        simulations, or ``None``.
    """
    from scipy.stats import qmc

    bogie = presets.bogie("25ANa")
    f = ip.FIG8_FREQS
    sel = (f >= 20.0) & (f <= 300.0)
    shipped = start if start is not None else json.loads(
        (ROOT / "docs" / "identification-paper.json").read_text())["history"]["stage6"]["start"]
    contrast = {nm: shipped[nm]["contrast"] for nm in NAMES}
    pools = {nm: {"Z": [], "L": [], "H": [], "ok": []} for nm in NAMES}
    report = []

    def add(jobs):
        out = _map(_joint_member, ([j[0] for j in jobs], [j[1] for j in jobs], [contrast[j[0]] for j in jobs],
                                   [voigt] * len(jobs)), workers)
        for (nm, z), r in zip(jobs, out):
            if r is not None:
                pools[nm]["Z"].append(np.asarray(z))
                pools[nm]["L"].append(np.log(ip.band_means(f, r[0])[1]))
                pools[nm]["H"].append(r[0][sel].max())
                pools[nm]["ok"].append(r[1])

    def triples(per_member=False):
        I = {nm: np.nonzero(pools[nm]["ok"])[0] for nm in NAMES}
        if any(len(I[nm]) == 0 for nm in NAMES):
            return []
        L = {nm: np.array(pools[nm]["L"])[I[nm]] for nm in NAMES}
        H = {nm: np.array(pools[nm]["H"])[I[nm]] for nm in NAMES}
        hv = H["hard"][:, None] > margin * H["very_hard"][None, :]
        found, _, _ = best_triples(L["soft"], L["hard"], L["very_hard"], keep=1 if per_member else keep,
                                    allowed=lambda i: hv & (H["very_hard"][None, :] > margin * H["soft"][i]),
                                    per_member=per_member)
        return [(r, int(I["soft"][i]), int(I["hard"][j]), int(I["very_hard"][k])) for r, i, j, k in found]

    for k, nm in enumerate(NAMES):
        bd = np.array(ip.parameter_bounds(nm))
        z0 = np.array([math.log(shipped[nm][q]) for q in ip.PARAMS])
        full = bd[:, 0] + qmc.Sobol(len(ip.PARAMS), seed=seed + k).random(n) * (bd[:, 1] - bd[:, 0])
        box = z0 + 0.5 * (2 * qmc.Sobol(len(ip.PARAMS), seed=seed + 10 + k).random(n) - 1)
        add([(nm, z) for z in np.vstack([z0, full, np.clip(box, bd[:, 0] + 1e-9, bd[:, 1] - 1e-9)])])
    best = triples()
    report.append({"round": 0, "counted": {nm: int(np.sum(pools[nm]["ok"])) for nm in NAMES},
                   "best_direct_ratio": best[0][0] if best else None})
    if log is not None:
        log(f"round 0: {report[-1]}")
    modal = {}

    def modal_checks(cands):
        """``(held, ratio, checks, triple)`` of the candidates on the modal FRF, best first."""
        need = list(dict.fromkeys((nm, ix) for t in cands for nm, ix in zip(NAMES, t[1:])
                                  if (nm, ix) not in modal))
        args = ([a for a, _ in need], [pools[a]["Z"][ix] for a, ix in need], [contrast[a] for a, _ in need])
        modal.update(zip(need, _map(_modal_curve, args, workers)))
        res = []
        for t in cands:
            c = ip.fig8_checks(f, {nm: modal[(nm, ix)] for nm, ix in zip(NAMES, t[1:])})
            held = c["ok_soft_two_main_peaks"] and c["ok_heights"] and c["ok_no_peak_above_250"]
            res.append((not held, c["band_ratio_max_above_155"], c, t))
        return sorted(res, key=lambda x: (x[0], x[1]))

    for r, spread in enumerate(rounds, start=1):
        rng = np.random.default_rng([seed, r])
        jobs = []
        for k, nm in enumerate(NAMES):
            bd = np.array(ip.parameter_bounds(nm))
            members = list(dict.fromkeys(t[1 + k] for t in best))[:parents]
            for i in members:
                for _ in range(per):
                    z = pools[nm]["Z"][i] + spread * rng.uniform(-1.0, 1.0, len(ip.PARAMS))
                    jobs.append((nm, np.clip(z, bd[:, 0] + 1e-9, bd[:, 1] - 1e-9)))
        add(jobs)
        best = triples()
        report.append({"round": r, "spread": spread,
                       "counted": {nm: int(np.sum(pools[nm]["ok"])) for nm in NAMES},
                       "best_direct_ratio": best[0][0] if best else None})
        if log is not None:
            log(f"round {r}: {report[-1]}")
    found, order = None, None
    ranked = modal_checks(best)                   # held first, then by the modal ratio
    if order_sims:
        # the soft members in the order of their best triple, each simulated as Fig. 9; the
        # best triple among those with ws1 >= ws2 and their Q band that holds on the modal FRF
        cands = triples(per_member=True)[:order_sims]
        sims = _map(_soft_order_member, ([pools["soft"]["Z"][t[1]] for t in cands],
                                         [contrast["soft"]] * len(cands)), workers)
        order = {"simulated": [{"direct_ratio": t[0], "Q_ratio": [q1, q2], "held": ok}
                               for t, (q1, q2, ok) in zip(cands, sims)]}
        met = [t for t, (q1, q2, ok) in zip(cands, sims) if ok and q1 >= q2]
        ranked_met = [x for x in modal_checks(met) if not x[0]]
        order["found"] = bool(ranked_met)
        if ranked_met:
            ranked = ranked_met
        if log is not None:
            log(f"soft order: {len(met)} of {len(cands)} simulated soft members meet ws1 >= ws2, "
                f"{len(ranked_met)} of their triples hold on the modal FRF")
    if ranked and not ranked[0][0]:
        _, _, c, (ratio, i, j, k) = ranked[0]
        found = {"direct_ratio": ratio, "fig8_modal": c,
                 "params": {nm: ip.unpack_parameters(pools[nm]["Z"][ix], nm) for nm, ix in zip(NAMES, (i, j, k))}}
    if found is not None:
        tracks = {nm: sampled_track(presets.track(nm + "_reference"), nm,
                                    [math.log(found["params"][nm][q]) for q in ip.PARAMS], contrast=contrast[nm])
                  for nm in NAMES}
        found["modes_hard"] = ip.modes_checks(bogie, tracks["hard"])
        found["simulation"] = ip.simulation_checks(bogie, tracks)
        for nm in NAMES:
            found["params"][nm]["contrast"] = contrast[nm]
    return {"rounds": report, "modal_checked": len(modal), "soft_order": order, "best": found}


def _yn(ok):
    return "yes" if ok else "**no**"


def tables(rep):
    """Markdown tables paper-against-model from a report (docs/frf.md, docs/simulation.md)."""
    c = rep["fig8_modal"] if "fig8_modal" in rep else rep["fig8_direct"]
    f8 = ["| statement | paper | bogietrack | met |", "|---|---|---|---|"]
    sp = ", ".join(f"{x:.1f}" for x in c["soft"]["peaks_hz"])
    f8.append(f"| soft peaks | 48 ± 3 and 97 ± 5 Hz | {sp} Hz (largest {c['soft']['main_hz']:.1f}) "
              f"| {_yn(c['ok_soft_peaks'])} |")
    two = " and ".join(f"{x:.1f}" for x in c["soft"]["main_two_hz"])
    f8.append(f"| soft: the two largest peaks in 20–100 Hz | 48 ± 3 and 97 ± 5 Hz | {two} Hz "
              f"| {_yn(c['ok_soft_two_main_peaks'])} |")
    hp = ", ".join(f"{x:.1f}" for x in c["hard"]["peaks_hz"])
    f8.append(f"| hard largest peak | 126 ± 5 Hz | {c['hard']['main_hz']:.1f} Hz | {_yn(c['ok_hard_main'])} |")
    f8.append(f"| hard local peak | 82.5 ± 3.5 Hz | peaks {hp} Hz | {_yn(c['ok_hard_local'])} |")
    f8.append(f"| very hard largest peak | 112 ± 5 Hz | {c['very_hard']['main_hz']:.1f} Hz "
              f"| {_yn(c['ok_very_hard_main'])} |")
    h = c["heights_hard_vh_soft"]
    f8.append(f"| heights | hard > very hard > soft | {h[0]:.2e} / {h[1]:.2e} / {h[2]:.2e} m/N "
              f"| {_yn(c['ok_heights'])} |")
    f8.append(f"| 20–100 Hz (except 78–87 Hz) | soft above both | on {100 * c['soft_above_fraction']:.0f} % "
              f"of the band | {_yn(c['ok_soft_above'])} |")
    f8.append(f"| 0–20 and 100–155 Hz | hard and very hard above soft | on "
              f"{100 * c['hard_above_fraction']:.0f} % of the bands | {_yn(c['ok_hard_above'])} |")
    f8.append(f"| above 155 Hz | the three alike (here: third-octave means within × 1.5) | largest band "
              f"ratio {c['band_ratio_max_above_155']:.2f} | {_yn(c['ok_similar_above'])} |")
    f8.append(f"| above 250 Hz | no resonance peak (here: none above half the largest) | largest "
              f"{c['max_rel_height_above_250']:.2f} of the maximum | {_yn(c['ok_no_peak_above_250'])} |")
    out = ["\n".join(f8)]
    if "simulation" in rep:
        sim, ql = rep["simulation"], rep["q_linear"]
        t = ["| case | quantity | paper | bogietrack (simulation) | linear estimate | met |",
             "|---|---|---|---|---|---|"]
        paper = {"soft": ("0.14 ± 0.04, ws1 ≥ ws2", "200 ± 30 %"), "hard": ("0.38 ± 0.08 / 0.18 ± 0.05", "400 ± 30 %"),
                 "very_hard": ("0.25 ± 0.06 / 0.20 ± 0.05", "300 ± 30 %")}
        for n in ("soft", "hard", "very_hard"):
            s = sim[n]
            q1, q2 = s["Q_ratio"]
            b1, b2 = ip.Q_BANDS[n]
            okq = b1[0] <= q1 <= b1[1] and (q1 >= q2 if b2 is None else b2[0] <= q2 <= b2[1])
            t.append(f"| {n}, {s['v0_m_per_s']} m/s (sleeper {s['sleeper_hz']:.1f} Hz, unbalance "
                     f"{s['unbalance_hz']:.2f} Hz) | Q amplitude / static, ws1 / ws2 | {paper[n][0]} | "
                     f"{q1:.4f} / {q2:.4f} | {ql[n]['total'][0]:.3f} / {ql[n]['total'][1]:.3f} | {_yn(okq)} |")
            fl = s["Q_dominant_hz"]
            okl = all(abs(x - s["sleeper_hz"]) < 2.0 for x in fl)
            t.append(f"| | strongest line of Q | v₀/l_s | {fl[0]:.1f} / {fl[1]:.1f} Hz | sleeper line "
                     f"{ql[n]['sleeper'][0]:.3f}, unbalance line {ql[n]['unbalance'][0]:.3f} | {_yn(okl)} |")
            tq, tl = s["torque_n_m"], s["torque_dominant_hz"]
            T = {"soft": 200.0, "hard": 400.0, "very_hard": 300.0}[n]
            okt = all(0.7 * T <= x <= 1.3 * T for x in tq) and all(abs(x - s["unbalance_hz"]) < 1.0 for x in tl)
            t.append(f"| | torque amplitude (line) | {paper[n][1]} N·m at Ω/2π | {tq[0]:.0f} / {tq[1]:.0f} N·m "
                     f"({tl[0]:.1f} Hz) | unbalance line {ql[n]['torque_unbalance_line'][1]:.0f} N·m | {_yn(okt)} |")
        out.append("\n".join(t))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--no-write", action="store_true", help="do not rewrite the presets")
    ap.add_argument("--no-sim", action="store_true", help="skip the simulations in the report")
    ap.add_argument("--params", help="JSON with {'params': ...}: skip the search, write these")
    ap.add_argument("--report", default=str(ROOT / "docs" / "identification-paper.json"))
    ap.add_argument("--tables", action="store_true", help="print the markdown tables of the report")
    ap.add_argument("--evidence-hard", action="store_true",
                    help="run the hard-track reachability search (peaks of Fig. 8 with Sec. 4.1)")
    ap.add_argument("--evidence-low-band", action="store_true",
                    help="compare soft with hard and very hard tracks sampled in the ranges, 2-20 Hz")
    ap.add_argument("--evidence-above-155", metavar="TRACK", choices=NAMES,
                    help="search one track's ranges for the three curves alike above 155 Hz (others fixed)")
    ap.add_argument("--evidence-soft-order", action="store_true",
                    help="search the soft track's ranges for ws1 >= ws2 in Fig. 9 with its Fig. 8 peaks")
    ap.add_argument("--evidence-soft-order-mechanism", action="store_true",
                    help="what decides soft ws1 >= ws2: the whole model, the vertical one, k_ct scaled (about 10 seconds)")
    ap.add_argument("--evidence-joint", action="store_true",
                    help="the three tracks together above 155 Hz with the met statements held (about 12 minutes)")
    ap.add_argument("--undamped-direct", action="store_true",
                    help="with --evidence-joint: rank on the direct FRF without the axle's Voigt damping")
    ap.add_argument("--joint-rounds", type=int, metavar="N",
                    help="with --evidence-joint: only the first N growth rounds (default all ten)")
    ap.add_argument("--order-sims", type=int, metavar="N", default=16,
                    help="with --evidence-joint: soft members simulated for ws1 >= ws2 (default 16; 0: none)")
    ap.add_argument("--evidence-above-155-joint", metavar="N", type=int, nargs="?", const=512,
                    help="the three tracks together: N samples of each kind (default 512), every triple")
    a = ap.parse_args(argv)
    if a.evidence_soft_order_mechanism:
        print(json.dumps(soft_order_mechanism(), indent=1))
        return 0
    if a.evidence_soft_order:
        r = soft_wheelset_order(presets.bogie("25ANa"), log=lambda m: print(m, flush=True))
        print(json.dumps(r, indent=1))
        return 0
    if a.evidence_joint:
        kw = {} if a.joint_rounds is None else {"rounds": JOINT_ROUNDS[:a.joint_rounds]}
        r = joint_fig8_search(voigt=not a.undamped_direct, order_sims=a.order_sims,
                              log=lambda m: print(m, flush=True), **kw)
        b = r["best"]
        if b is None:
            print("no triple meets the held statements on the modal FRF")
        else:
            c, m = b["fig8_modal"], b["modes_hard"]
            print(f"best: largest band ratio above 155 Hz {c['band_ratio_max_above_155']:.3f} (modal; direct "
                  f"{b['direct_ratio']:.3f}; asked <= 1.5); heights {c['heights_hard_vh_soft']}; soft peaks "
                  f"{c['soft']['main_two_hz']}; above 250 Hz {c['max_rel_height_above_250']:.2f}; soft above "
                  f"{c['soft_above_fraction']:.2f}, hard above {c['hard_above_fraction']:.2f}; Sec. 4.1: f1-f12 "
                  f"within {m['max_abs_residual_percent']:.2f} %, {m['n_bending_0_250']} bending, "
                  f"{m['n_torsion_0_1300']} torsion modes")
        print(json.dumps(_jsonable(r), indent=1))
        return 0
    if a.evidence_above_155_joint:
        r = similar_above_joint(presets.bogie("25ANa"), n=a.evidence_above_155_joint,
                                log=lambda m: print(m, flush=True))
        print(f"valid samples {r['tracks']}, {r['triples']} triples")
        print(f"best triple: largest band ratio {r['best_ratio']:.3f} (asked <= 1.5); "
              f"triples with every band within 1.5: {r['fraction_within']:.3g}")
        print("best pairs: " + ", ".join(f"{k} {v:.3f}" for k, v in r["pair_best_ratio"].items()))
        print("band (Hz)        best triple for the band alone   band means soft / hard / very hard (m/N, min-max)")
        for b, (lo, hi) in enumerate(r["bands_hz"]):
            rg = "  ".join(f"{r['band_range'][nm][b][0]:.2e}-{r['band_range'][nm][b][1]:.2e}" for nm in NAMES)
            print(f"{lo:6.1f}-{hi:6.1f}  {r['band_best_ratio'][b]:12.3f}   {rg}")
        print(json.dumps(r["best_triple"], indent=1))
        return 0
    if a.evidence_above_155:
        r = similar_above_reachability(presets.bogie("25ANa"), a.evidence_above_155,
                                       log=lambda m: print(m, flush=True))
        print(json.dumps(r, indent=1))
        return 0
    if a.evidence_low_band:
        r = low_band_ordering(presets.bogie("25ANa"))
        print(f"valid samples: {r['tracks']}")
        print("f (Hz)  hard above soft  very hard above soft  (fraction of the pairs)")
        for f, h, v in zip(r["freqs_hz"], r["hard_above_soft"], r["very_hard_above_soft"]):
            print(f"{f:6.1f}  {h:15.2f}  {v:20.2f}")
        return 0
    if a.evidence_hard:
        r = hard_peaks_reachability(presets.bogie("25ANa"), presets.track("hard_reference"),
                                    log=lambda m: print(m, flush=True))
        print(json.dumps(r, indent=1))
        return 0
    if a.tables:
        for t in tables(json.loads(Path(a.report).read_text())):
            print(t + "\n")
        return 0
    if a.params:
        params, hist = json.loads(Path(a.params).read_text())["params"], None
    else:
        params, hist = run(log=lambda m: print(m, flush=True))
    if a.no_write:
        print(json.dumps(params, indent=1))
        return 0
    tracks = write_presets(params)
    rep = report(params, tracks, with_sim=not a.no_sim)
    rep["history"] = hist
    Path(a.report).write_text(json.dumps(_jsonable(rep), indent=1) + "\n")
    print(f"wrote presets and {a.report}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
