"""The paper reproduced in one call: Figs. 2, 3, 5-12 with the paper's numbers beside
the model's, as one self-contained HTML report with the result files.

:func:`paper_report` runs every analysis of the paper's Sec. 4 on the built-in
presets, writes each result (``.npz`` and ``.csv``) and figure (``.png``) into
``OUT/results`` and ``OUT/figures``, and ``OUT/report.html`` with the figures
embedded (base64 PNG) and, per figure, a table: quantity, the paper's value
(quoted from its text), the model's value and the difference.  The ``quick``
level shortens the simulations and the modal basis (numbers change a little;
the report says which level made it).
"""

from __future__ import annotations

import base64
import html
import math
import time
from pathlib import Path

import numpy as np

from .. import defaults
from .._files import atomic_write_text
from .._validation import ParameterError

__all__ = ["PAPER_FIGURES", "LEVELS", "paper_report"]

#: The paper's figures in the report, with their captions.
PAPER_FIGURES = {
    2: "Vertical and lateral receptances of the soft track",
    3: "Vertical and lateral receptances of the hard track",
    5: "Receptances of the soft, hard and very hard tracks compared",
    6: "Bending eigenmodes of the bogie on the hard track, Omega = 120.8 rad/s",
    7: "Torsional eigenmodes of the single wheelset",
    8: "Frequency response functions of the bogie-track system",
    9: "Straight soft track, v0 = 58.2 m/s",
    10: "Straight hard track, v0 = 75.6 m/s",
    11: "Curved hard track, R0 = 4000 m, cant 0.06 m, v0 = 75.6 m/s",
    12: "Curved hard track, R0 = 1800 m, cant 0.08 m, v0 = 49.2 m/s",
}

#: Settings of each level: simulated time (s), modal basis of the FRF and the
#: simulations (Hz), FRF step (Hz), receptance points, range of the bending modes (Hz).  ``"full"`` is the paper's
#: setting (the library defaults); ``"quick"`` finishes in about a minute.
LEVELS = {
    "full": {"t_end": 0.5, "basis_f_max": defaults.BASIS_F_MAX, "frf_df": 1.0, "receptance_points": None,
             "bending_f_max": defaults.BENDING_F_MAX},
    "quick": {"t_end": 0.12, "basis_f_max": 600.0, "frf_df": 1.0, "receptance_points": 200,
              "bending_f_max": defaults.BENDING_F_MAX},
    "smoke": {"t_end": 0.01, "basis_f_max": 100.0, "frf_df": 5.0, "receptance_points": 30,
              "bending_f_max": 100.0},
}

_SIMS = {  # figure: (track, v0, curve radius, cant)
    9: ("soft", 58.2, math.inf, 0.0), 10: ("hard", 75.6, math.inf, 0.0),
    11: ("hard", 75.6, 4000.0, 0.06), 12: ("hard", 49.2, 1800.0, 0.08),
}


def _row(quantity, paper, model, unit="", note=""):
    if isinstance(paper, (int, float)) and isinstance(model, (int, float)) \
            and not isinstance(paper, bool) and not isinstance(model, bool) and math.isfinite(model):
        d = model - paper
        diff = f"{d:+.4g} {unit}".strip() + (f" ({100 * d / paper:+.1f} %)" if paper else "")
    else:
        diff = ""
    return {"quantity": quantity, "paper": paper, "model": model, "unit": unit, "difference": diff,
            "note": note}


def _fmt(x):
    if x is None:
        return "&ndash;"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    if isinstance(x, float):
        return f"{x:.4g}" if math.isfinite(x) else "&ndash;"
    return html.escape(str(x))


def _nearest(peaks, f):
    return None if not peaks else float(min(peaks, key=lambda p: abs(p - f)))


def paper_report(out, level="quick", progress=None):
    """Reproduce the paper's Figs. 2, 3, 5-12 and write ``OUT/report.html``.

    Parameters
    ----------
    out : str or path-like
        Output directory (created): ``report.html``, ``figures/figNN.png``,
        ``results/figNN*.npz`` and ``.csv``.
    level : {"quick", "full", "smoke"}
        Settings of :data:`LEVELS`: ``"full"`` the paper's (several minutes),
        ``"quick"`` shorter simulations and a smaller modal basis (about a
        minute), ``"smoke"`` only to test the report itself.
    progress : callable, optional
        ``progress(event)`` after each step with ``{"done", "total", "key",
        "skipped", "elapsed_s"}``.

    Returns
    -------
    dict
        ``{"report": path, "figures": {n: {"title", "rows", "figure", "files"}}}``.
    """
    from .. import System, presets
    from ..results import TracksComparison, save_figure

    if level not in LEVELS:
        raise ParameterError("level", level, f"one of {', '.join(LEVELS)}")
    cfg = LEVELS[level]
    out = Path(out)
    (out / "figures").mkdir(parents=True, exist_ok=True)
    (out / "results").mkdir(exist_ok=True)
    t0 = time.monotonic()
    steps = ["tracks", "modes", "frf"] + [f"fig{n}" for n in _SIMS]
    state = {"done": 0}

    def tick(key):
        state["done"] += 1
        if progress is not None:
            progress({"done": state["done"], "total": len(steps), "key": key, "skipped": False,
                      "elapsed_s": time.monotonic() - t0})

    figs = {}
    bogie = presets.bogie("25ANa")
    systems = {}

    def system(track, v0=defaults.V0, Omega=None):
        k = (track, v0, Omega)
        if k not in systems:
            systems[k] = System(bogie, presets.track(track), v0, Omega=Omega)
        return systems[k]

    def keep(n, res, stem):
        files = [res.save(out / "results" / f"{stem}.npz"), res.save(out / "results" / f"{stem}.csv")]
        figs[n].setdefault("files", []).extend(str(p.relative_to(out)) for p in files)

    def draw(n, res, **kw):
        p = out / "figures" / f"fig{n:02d}.png"
        res.plot(p, **kw)
        figs[n]["figure"] = p

    for n, title in PAPER_FIGURES.items():
        figs[n] = {"title": f"Fig. {n}. {title}", "rows": [], "files": [], "figure": None, "notes": []}

    # --- Figs. 2, 3, 5: track receptances
    npts = cfg["receptance_points"]
    freqs = None if npts is None else np.geomspace(defaults.RECEPTANCE_F_MIN, defaults.RECEPTANCE_F_MAX, npts)
    tr = {name: system(name).track_receptance(freqs) for name in ("soft", "hard", "very_hard")}
    for n, name, k in ((2, "soft", 0.82e8), (3, "hard", 2.03e8)):
        r = tr[name]
        figs[n]["rows"].append(_row(f"static mean vertical stiffness, {name} track", k,
                                    float(r.static_stiffness_vertical_n_per_m), "N/m"))
        for d in ("vertical", "lateral"):
            for pos in ("over_sleeper", "between_sleepers"):
                figs[n]["rows"].append(_row(f"{d} resonances {pos.replace('_', ' ')} (Hz), cushion",
                                            None, ", ".join(f"{f:.0f}" for f in r.resonances_hz[d][pos]),
                                            note="reference model: " + ", ".join(
                                                f"{f:.0f}" for f in r.reference_resonances_hz[d][pos])))
        figs[n]["notes"].append("The paper compares the cushion with measurements that are not public; "
                                "the resonances are compared here with bogietrack's reference track model.")
        draw(n, r)
        keep(n, r, f"fig{n:02d}_{name}_track")
    comp = TracksComparison([tr["soft"], tr["hard"], tr["very_hard"]])
    for name, k in (("soft", 0.82e8), ("hard", 2.03e8), ("very_hard", 3.0e8)):
        figs[5]["rows"].append(_row(f"static mean vertical stiffness, {name} track", k,
                                    float(tr[name].static_stiffness_vertical_n_per_m), "N/m"))
    draw(5, comp)
    keep(5, comp, "fig05_tracks")
    tick("tracks")

    # --- Figs. 6, 7: natural vibrations
    fb = cfg["bending_f_max"]
    modes = system("hard", Omega=defaults.PAPER_SPIN).modes(bending_f_max=fb, torsion_f_max=defaults.TORSION_F_MAX)
    if fb == 250.0:
        figs[6]["rows"].append(_row("bending eigenmodes 0-250 Hz", 25, len(modes.bending)))
    for m in modes.paper_match():
        figs[6]["rows"].append(_row(f"f{m['mode']}", m["paper_hz"], m["f_hz"], "Hz", m["description"] or ""))
    p = out / "figures" / "fig06.png"
    modes.plot(p, figure="bending")
    figs[6]["figure"] = p
    p = out / "figures" / "fig07.png"
    modes.plot(p, figure="torsion")
    figs[7]["figure"] = p
    tw = modes.torsion_wheelset
    elastic = [m for m in tw if m.f_hz > 1e-3]
    sym = [m for m in elastic if (m.symmetry or "").startswith("sym")]
    anti = [m for m in elastic if (m.symmetry or "").startswith("anti")]
    figs[7]["rows"] += [
        _row("elastic torsion modes of one wheelset, 0-1300 Hz", 3, len(elastic)),
        _row("of them anti-symmetric", 2, len(anti)), _row("of them symmetric", 1, len(sym)),
        _row("torsion modes of the bogie (in and anti-phase)", 6, len(modes.torsion_bogie))]
    for m in elastic:
        figs[7]["rows"].append(_row(f"torsion mode ({m.symmetry})", None, float(m.f_hz), "Hz",
                                    "the paper gives the frequencies only in the figure"))
    keep(6, modes, "fig06_07_modes")
    figs[7]["files"] = list(figs[6]["files"])
    tick("modes")

    # --- Fig. 8: FRF
    f8 = np.arange(defaults.FRF_F_MIN, defaults.FRF_F_MAX + 0.5 * cfg["frf_df"], cfg["frf_df"])
    f8 = f8[f8 <= cfg["basis_f_max"]]          # the FRF within the level's modal basis
    from matplotlib.figure import Figure

    fig = Figure(figsize=(8.0, 4.5))
    ax = fig.subplots()
    targets = {"soft": (48.0, 97.0), "hard": (82.5, 126.0), "very_hard": (112.0,)}
    for name, pk in targets.items():
        r = system(name).frf(f8, basis_f_max=cfg["basis_f_max"])
        r.plot(ax, output="wheel", label=name)
        peaks = [p_ for p_ in r.peaks_hz["wheel"]]
        for f in pk:
            figs[8]["rows"].append(_row(f"{name}: FRF peak near {f:g} Hz", f, _nearest(peaks, f), "Hz",
                                        "nearest peak of |alpha_wheel|"))
        figs[8]["rows"].append(_row(f"{name}: number of FRF peaks above 250 Hz", 0,
                                    sum(1 for p_ in peaks if p_ > 250.0), "",
                                    "paper: all resonance peaks lie in 0-250 Hz; peaks of prominence >= 5 % of the maximum"))
        keep(8, r, f"fig08_frf_{name}")
    # the FRF's own title (excited wheel, v0, Omega), logarithmic frequency axis, legend beside
    save_figure(fig, out / "figures" / "fig08.png")
    figs[8]["figure"] = out / "figures" / "fig08.png"
    tick("frf")

    # --- Figs. 9-12: simulations
    paper_sim = {
        9: [("Q amplitude, ws1 right (% of the mean)", 14.0, ("Q", "amplitude_percent", 1), "%"),
            ("Q amplitude, ws2 right (% of the mean)", None, ("Q", "amplitude_percent", 3), "%"),
            ("torque amplitude, ws1 right", 200.0, ("torque", "amplitude", 1), "N m")],
        10: [("Q amplitude, ws1 right (% of the mean)", 38.0, ("Q", "amplitude_percent", 1), "%"),
             ("Q amplitude, ws2 right (% of the mean)", 18.0, ("Q", "amplitude_percent", 3), "%"),
             ("torque amplitude, ws1 right", 400.0, ("torque", "amplitude", 1), "N m"),
             ("resultant slip max, ws1 right", 0.13, ("slip", "max", 1), ""),
             ("resultant slip mean, ws1 right", 0.075, ("slip", "mean", 1), "")],
        11: [("static torque, ws1 right (|mean|)", 750.0, ("torque", "mean", 1), "N m"),
             ("static torque, ws1 left (|mean|)", 750.0, ("torque", "mean", 0), "N m"),
             ("resultant slip max, ws1 right (outer wheel)", 0.25, ("slip", "max", 1), ""),
             ("resultant slip max, ws1 left (inner wheel)", None, ("slip", "max", 0), "")],
        12: [("static torque, ws1 right (|mean|)", 1500.0, ("torque", "mean", 1), "N m"),
             ("static torque, ws1 left (|mean|)", 1500.0, ("torque", "mean", 0), "N m"),
             ("resultant slip max, ws1 right (outer wheel)", 0.45, ("slip", "max", 1), ""),
             ("resultant slip max, ws1 left (inner wheel)", None, ("slip", "max", 0), "")],
    }
    line_names = ("Omega/2pi", "2 Omega/2pi", "v0/l_s")
    lines = {9: (97.0, 20.14), 10: (126.0, 26.0), 11: (126.0, 26.0), 12: (82.0, None)}
    for n, (track, v0, R0, cant) in _SIMS.items():
        sysm = system(track, v0)
        t_end = cfg["t_end"]
        res = sysm.simulate(t_end, basis_f_max=cfg["basis_f_max"], curve_radius=R0, cant=cant)
        t_from = 0.5 * t_end
        s = res.summary(t_from=t_from)
        i = res.info
        fsl, fun = lines[n]
        figs[n]["rows"].append(_row("sleeper passing v0/l_s", fsl, float(i["sleeper_frequency_hz"]), "Hz"))
        if fun is not None:
            figs[n]["rows"].append(_row("unbalance Omega/2pi", fun, float(i["unbalance_frequency_hz"]), "Hz"))
        for q, pv, (name, stat, k), unit in paper_sim[n]:
            v = float(s[name][stat][k]) if s else None
            if stat == "mean" and v is not None:
                v = abs(v)
            figs[n]["rows"].append(_row(q, pv, v, unit))
        if s:
            figs[n]["rows"].append(_row("spectral lines of Q, ws1 right", None,
                                        ", ".join(f"{f:g}" for f in s["Q"]["dominant_hz"][1]), "Hz",
                                        f"rounded to the resolution {s['Q']['resolution_hz']:.3g} Hz"))
        if n in (10, 11, 12) and s:
            amp = s["Q"]["amplitude"]
            larger = "ws1" if amp[0] + amp[1] > amp[2] + amp[3] else "ws2"
            figs[n]["rows"].append(_row("wheelset with the larger Q fluctuation (\"pressed down\")",
                                        "ws2" if n == 12 else "ws1", larger, "",
                                        "Q amplitude ws1 left, right / ws2 left, right: " + ", ".join(
                                            f"{a / 1e3:.2f}" for a in amp) + " kN; the mean loads of the "
                                        "wheelsets are equal in this model (docs/simulation.md)"))
        if n in (9, 10) and s and res.slip_translational is not None and res.window(t_from).sum() > 16:
            f_om = i["unbalance_frequency_hz"]
            for name, label in (("slip_translational", "translational resultant"),
                                ("slip", "Kalker's resultant, with spin")):
                amp = res.line_amplitudes(name, [f_om, 2 * f_om, i["sleeper_frequency_hz"]],
                                          t_from=t_from)[1]
                figs[n]["rows"].append(_row(f"predominant slip line, ws1 right ({label})", "2 Omega/2pi",
                                            line_names[int(np.argmax(amp))], "",
                                            "of Omega/2pi, 2 Omega/2pi, v0/l_s: " + ", ".join(
                                                f"{a:.4f}" for a in amp) + "; docs/model.md, 'Resultant slip'"))
        figs[n]["rows"].append(_row("integration reached t_end", True, bool(res.success)))
        figs[n]["notes"].append(f"simulated {t_end:g} s, evaluated from {t_from:g} s; modal basis "
                                f"{cfg['basis_f_max']:g} Hz; model and its limits: docs/simulation.md.")
        draw(n, res, wheels=(0, 1, 2, 3) if n in (11, 12) else (1, 3), t_from=t_from)
        keep(n, res, f"fig{n:02d}_simulation")
        tick(f"fig{n}")

    path = out / "report.html"
    atomic_write_text(path, render_html(figs, level, cfg, out, time.monotonic() - t0,
                                        title="On discrete-continuous modelling of the railway bogie and the "
                                              "track: the paper reproduced"))
    return {"report": path, "figures": figs}


def render_html(figs, level, cfg, out, elapsed, title="the paper reproduced",
                intro="Paper values are quoted from its text; &ndash; where it gives none."):
    """The self-contained HTML page of a report (figures embedded as base64 PNG).

    Parameters
    ----------
    figs : dict
        ``{key: {"title", "rows", "figure", "files", "notes"}}``, one section each.
    level : str
        Name of the settings used.
    cfg : dict
        ``t_end`` and ``basis_f_max`` of the settings.
    out : pathlib.Path
        Output directory (links are relative to it).
    elapsed : float
        Run time (s).
    title, intro : str
        Page heading and introductory sentence.

    Returns
    -------
    str
    """
    from .. import __version__

    parts = ["<!DOCTYPE html>", "<html lang='en'><head><meta charset='utf-8'>",
             f"<title>bogietrack: {html.escape(title)}</title>",
             "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em}"
             "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #bbb;padding:3px 8px;"
             "font-size:0.9em}th{background:#eee}img{max-width:100%;border:1px solid #ddd}"
             ".note{color:#555;font-size:0.9em}</style></head><body>",
             f"<h1>bogietrack: {html.escape(title)}</h1>",
             f"<p>bogietrack {html.escape(__version__)}, level <b>{html.escape(level)}</b> "
             f"(simulated time {cfg['t_end']:g} s, modal basis {cfg['basis_f_max']:g} Hz), "
             f"{elapsed:.0f} s. {intro}</p>",
             "<ul>" + "".join(f"<li><a href='#fig{n}'>{html.escape(f['title'])}</a></li>" for n, f in figs.items())
             + "</ul>"]
    for n, f in figs.items():
        parts.append(f"<section id='fig{n}' class='figure'><h2>{html.escape(f['title'])}</h2>")
        parts.append(f"<table id='table{n}'><tr><th>quantity</th><th>paper</th><th>model</th><th>unit</th>"
                     "<th>difference</th><th>note</th></tr>")
        for r in f["rows"]:
            parts.append("<tr>" + "".join(f"<td>{_fmt(r[k])}</td>" for k in ("quantity", "paper", "model")) +
                         f"<td>{html.escape(r['unit'])}</td><td>{html.escape(r['difference'])}</td>"
                         f"<td>{html.escape(r['note'])}</td></tr>")
        parts.append("</table>")
        for note in f["notes"]:
            parts.append(f"<p class='note'>{html.escape(note)}</p>")
        if f["figure"] is not None:
            data = base64.b64encode(Path(f["figure"]).read_bytes()).decode()
            parts.append(f"<img id='img{n}' alt='Fig. {n}' src='data:image/png;base64,{data}'>")
        if f["files"]:
            parts.append("<p class='note'>result files: " + ", ".join(
                f"<a href='{html.escape(p)}'>{html.escape(p)}</a>" for p in f["files"]) + "</p>")
        parts.append("</section>")
    parts.append("</body></html>")
    return "\n".join(parts) + "\n"
