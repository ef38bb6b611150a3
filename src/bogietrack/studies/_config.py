"""A user's study as one TOML file: bogie, track, speed, curve, excitations, analyses,
outputs (``bogietrack run CONFIG.toml``; ``bogietrack config init`` writes a
commented starting file, :data:`CONFIG_TEMPLATE`)."""

from __future__ import annotations

import time
import tomllib
from pathlib import Path

import numpy as np

from .. import defaults
from .._files import atomic_write_text
from .._validation import ParameterError

__all__ = ["CONFIG_TEMPLATE", "load_config", "run_config"]

#: The commented starting configuration written by ``bogietrack config init``.
CONFIG_TEMPLATE = f"""\
# bogietrack study configuration (TOML; SI units).  Run it with
#     bogietrack run THIS_FILE.toml --out results/
# which writes every result (formats below), its figure, and results/report.html.

[system]
bogie = "25ANa"        # a built-in preset (bogietrack presets) or a TOML file (bogietrack preset show)
track = "hard"         # soft, hard, very_hard or a TOML file
v0 = {defaults.V0}             # train speed (m/s); the wheelset spin is Omega = v0 / r0
# Omega = 120.8        # or give the spin (rad/s) explicitly

[curve]
radius = inf           # curve radius R0 (m): > 0 left turn, < 0 right turn, inf straight
cant = 0.0             # superelevation of the outer rail (m)

# Excitations of the wheel-rail contact (any number; delete them for none).
# [[excitation]]
# type = "corrugation"  # rail corrugation r(x) = amplitude cos(2 pi x / wavelength + phase)
# wavelength = 0.5      # m
# amplitude = 5e-6      # m (half the peak-to-peak depth)
# rail = "right"        # left, right or both
#
# [[excitation]]
# type = "polygon"      # polygonal wheel rho(phi) = amplitude cos(order phi + phase)
# order = 3
# amplitude = 2e-6      # m
# phase = 0.0           # rad
# wheel = "ws1/right"   # ws1/left, ws1/right, ws2/left, ws2/right or all
#
# [[excitation]]
# type = "random"       # random rail roughness from a one-sided PSD
# spectrum = "iso3095"  # or a table: spectrum = {{ wavelength_m = [...], level_db = [...] }}
# seed = 1
# wavelength_min = 0.05 # m; the frequencies v0 / wavelength must stay below 1300 Hz
# wavelength_max = 0.4

[analyses]
track_receptance = true   # Figs. 2, 3: receptances of the track under a wheel
modes = false             # Figs. 6, 7: natural vibrations (about 10 s)
frf = true                # Fig. 8: response to a unit wheel-rail force pair
simulation = true         # Figs. 9-12: nonlinear forced vibration

[frf]
wheel = "{defaults.FRF_WHEEL}"
f_min = {defaults.FRF_F_MIN}             # Hz
f_max = {defaults.FRF_F_MAX}          # Hz
df = {defaults.FRF_DF}                # Hz

[simulation]
t_end = 0.3               # simulated time (s)
t_from = 0.15             # start of the evaluated window and the plot (s)
basis_f_max = {defaults.BASIS_F_MAX}      # modal basis (Hz); 600 is quicker, a little less accurate
method = "RK45"           # solve_ivp method
rtol = 1e-6
hertz = "nonlinear"       # or linear
creep = "nonlinear"       # linear or none
parametric = true         # sleeper-passing variation of the track
unbalance = true          # wheelset unbalances

[output]
formats = ["npz", "csv"]  # any of npz, json, csv, mat, nc (nc needs xarray)
plots = true

# A sweep of the simulation over a grid (every combination), with the [simulation]
# settings and the excitations above; results in OUT/sweep/, its table and the
# resonance map in the report.  Killed, the same command resumes it.
# [sweep]
# v0 = [30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 90.0]   # m/s
# track = ["hard"]
# curve_radius = [inf]     # m
# cant = [0.0]             # m
# amplitude = [1.0]        # factor on the excitation amplitudes
# workers = 2              # processes on this machine
# scheduler = "tcp://HOST:8786"   # or a Dask cluster
"""

_SCHEMA = {
    "system": {"bogie": str, "track": str, "v0": float, "Omega": float},
    "curve": {"radius": float, "cant": float},
    "analyses": {"track_receptance": bool, "modes": bool, "frf": bool, "simulation": bool},
    "frf": {"wheel": str, "f_min": float, "f_max": float, "df": float, "basis_f_max": float},
    "simulation": {"t_end": float, "t_from": float, "basis_f_max": float, "method": str, "rtol": float,
                   "hertz": str, "creep": str, "parametric": bool, "unbalance": bool, "creep_law": str},
    "output": {"formats": list, "plots": bool},
    "sweep": {"v0": list, "track": list, "curve_radius": list, "cant": list, "amplitude": list,
              "workers": int, "scheduler": str},
}


def load_config(source):
    """Read and check a study configuration.

    Parameters
    ----------
    source : str, path-like or dict
        A TOML file (see :data:`CONFIG_TEMPLATE`) or its parsed content.

    Returns
    -------
    dict
        The configuration with every section present (defaults filled in).
    """
    if isinstance(source, dict):
        data = source
    else:
        p = Path(source)
        if not p.is_file():
            raise ParameterError("config", str(source), "no such file")
        try:
            data = tomllib.loads(p.read_text())
        except tomllib.TOMLDecodeError as exc:
            raise ParameterError("config", str(source), f"is not valid TOML: {exc}") from None
    base = tomllib.loads(CONFIG_TEMPLATE)
    cfg = {"excitation": list(data.get("excitation", []))}
    for key in data:
        if key not in _SCHEMA and key != "excitation":
            raise ParameterError(f"config [{key}]", key, f"unknown section; allowed {sorted(_SCHEMA)} and [[excitation]]")
    for sec, fields in _SCHEMA.items():
        given = data.get(sec, {})
        if not isinstance(given, dict):
            raise ParameterError(f"config [{sec}]", given, "a table")
        for k, v in given.items():
            if k not in fields:
                raise ParameterError(f"config {sec}.{k}", v, f"unknown key; allowed {sorted(fields)}")
            want = fields[k]
            ok = isinstance(v, want) and not (want is int and isinstance(v, bool)) if want is not float else \
                (isinstance(v, (int, float)) and not isinstance(v, bool))
            if not ok:
                raise ParameterError(f"config {sec}.{k}", v, f"a {want.__name__}")
        cfg[sec] = {**base.get(sec, {}), **given}
    for fmt in cfg["output"]["formats"]:
        if fmt not in ("npz", "json", "csv", "mat", "nc"):
            raise ParameterError("config output.formats", fmt, "npz, json, csv, mat or nc")
    return cfg


def run_config(source, out, progress=None):
    """Run the analyses of a study configuration and write results, figures and report.html.

    Parameters
    ----------
    source : str, path-like or dict
        Configuration (:func:`load_config`).
    out : str or path-like
        Output directory (created).
    progress : callable, optional
        ``progress(event)`` after each analysis (``done``, ``total``, ``key``,
        ``skipped``, ``elapsed_s``).

    Returns
    -------
    dict
        ``{"report": path, "results": {analysis: Result}}``.
    """
    from .. import System, presets
    from ..analysis import roughness_input
    from ._paper import render_html

    cfg = load_config(source)
    out = Path(out)
    sy, cu, an, sim = cfg["system"], cfg["curve"], cfg["analyses"], cfg["simulation"]
    system = System(presets.bogie(sy["bogie"]), presets.track(sy["track"]), sy["v0"], Omega=sy.get("Omega"))
    rough = roughness_input(system, cfg["excitation"]) if cfg["excitation"] else None   # checked up front
    todo = [k for k in ("track_receptance", "modes", "frf", "simulation") if an[k]]
    sw = cfg["sweep"]
    if sw:
        if "v0" not in sw:
            raise ParameterError("config sweep.v0", None, "a list of speeds (m/s)")
        todo.append("sweep")
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.monotonic()
    results, sections = {}, {}
    for k, name in enumerate(todo, 1):
        rows, notes, kw = [], [], {}
        if name == "track_receptance":
            res = system.track_receptance()
            rows.append(_r("static mean vertical stiffness", res.static_stiffness_vertical_n_per_m, "N/m"))
            rows.append(_r("static mean lateral stiffness", res.static_stiffness_lateral_n_per_m, "N/m"))
            for d in ("vertical", "lateral"):
                rows.append(_r(f"{d} resonances over a sleeper", ", ".join(
                    f"{f:.0f}" for f in res.resonances_hz[d]["over_sleeper"]), "Hz"))
        elif name == "modes":
            res = system.modes()
            for m in res.bending[:12]:
                rows.append(_r(f"bending {m.f_hz:.2f} Hz", m.description, ""))
        elif name == "frf":
            fr = cfg["frf"]
            freqs = np.arange(fr["f_min"], fr["f_max"] + 0.5 * fr["df"], fr["df"])
            res = system.frf(freqs, wheel=fr["wheel"], basis_f_max=fr.get("basis_f_max", sim["basis_f_max"]))
            rows.append(_r("peaks of the wheel receptance", ", ".join(f"{f:.0f}" for f in res.peaks_hz["wheel"]), "Hz"))
        elif name == "sweep":
            from ._sweep import run_sweep

            opts = {k2: sim[k2] for k2 in ("hertz", "creep", "parametric", "unbalance", "creep_law") if k2 in sim}
            res = run_sweep(out / "sweep", sw["v0"], track=sw.get("track", [sy["track"]]),
                            curve_radius=sw.get("curve_radius", [cu["radius"]]), cant=sw.get("cant", [cu["cant"]]),
                            amplitude=sw.get("amplitude", [1.0]), bogie=sy["bogie"],
                            excitations=cfg["excitation"], t_end=sim["t_end"], t_from=sim.get("t_from"),
                            basis_f_max=sim["basis_f_max"], run={"method": sim["method"], "rtol": sim["rtol"]},
                            options=opts, workers=sw.get("workers", 1), scheduler=sw.get("scheduler"))
            for c in res.cases:
                rows.append(_r(f"{c['key']}: Q min-max, Q amplitude, torque amplitude, max slip",
                               f"{c['Q_min'] / 1e3:.2f}-{c['Q_max'] / 1e3:.2f} kN, {c['Q_amplitude'] / 1e3:.2f} kN, "
                               f"{c['torque_amplitude']:.0f} N m, {c['slip_max']:.3f}", ""))
            notes.append("each case's files are in sweep/cases/; the table in sweep/summary.csv")
        else:
            opts = {k2: sim[k2] for k2 in ("hertz", "creep", "parametric", "unbalance") if k2 in sim}
            if "creep_law" in sim:
                opts["creep_law"] = sim["creep_law"]
            res = system.simulate(sim["t_end"], basis_f_max=sim["basis_f_max"],
                                  run={"method": sim["method"], "rtol": sim["rtol"]},
                                  curve_radius=cu["radius"], cant=cu["cant"], roughness=rough, **opts)
            t_from = min(sim.get("t_from", 0.5 * sim["t_end"]), 0.999 * sim["t_end"])
            s = res.summary(t_from=t_from)
            kw = {"t_from": t_from, "wheels": (0, 1, 2, 3)}
            rows.append(_r("integration reached t_end", bool(res.success), ""))
            if s:
                for q, unit, scale in (("Q", "kN", 1e-3), ("torque", "N m", 1.0)):
                    for stat in ("mean", "amplitude", "max", "min"):
                        rows.append(_r(f"{q} {stat} (ws1 left, ws1 right, ws2 left, ws2 right)",
                                       ", ".join(f"{x * scale:.3g}" for x in s[q][stat]), unit))
                rows.append(_r("max slip", float(np.max(s["slip"]["max"])), "1"))
            if rough is not None:
                notes.append("excitations: " + "; ".join(str(e.to_dict()) for e in rough.excitations))
        files = [str(res.save(out / f"{name}.{fmt}").relative_to(out)) for fmt in cfg["output"]["formats"]]
        fig = None
        if cfg["output"]["plots"]:
            fig = out / f"{name}.png"
            if name == "modes":
                res.plot(fig, figure="bending")
            elif name == "sweep":
                res.plot(fig, track=res.cases[0]["track"])
            else:
                res.plot(fig, **kw)
        results[name] = res
        sections[name] = {"title": f"{name.replace('_', ' ')}: {system.bogie.name} on the {system.track.name} "
                                   f"track, v0 = {system.v0:g} m/s", "rows": rows, "files": files,
                          "figure": fig, "notes": notes}
        if progress is not None:
            progress({"done": k, "total": len(todo), "key": name, "skipped": False,
                      "elapsed_s": time.monotonic() - t0})
    page = render_html(sections, "study", {"t_end": sim["t_end"], "basis_f_max": sim["basis_f_max"]}, out,
                       time.monotonic() - t0, title=f"study {Path(str(source)).name if not isinstance(source, dict) else ''}",
                       intro="Numbers of the model for the configuration given.")
    path = atomic_write_text(out / "report.html", page)
    return {"report": path, "results": results}


def _r(quantity, model, unit):
    return {"quantity": quantity, "paper": None, "model": model, "unit": unit, "difference": "", "note": ""}
