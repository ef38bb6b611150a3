"""Sweeps: the simulation over a grid of speed, track, curve radius, cant and
excitation amplitude, in parallel (processes or a Dask cluster), resumable.

Every case is one simulation (plus the FRF of its system for the resonance
map).  The cases run in worker processes (:class:`concurrent.futures.ProcessPoolExecutor`)
or on a Dask distributed cluster; a worker returns the case's result file as
bytes and its summary row, and the calling process writes them into
``OUT/cases/`` (each file written atomically: the ``.npz`` of the simulation,
then the ``.json`` row that marks the case as done).  ``OUT/manifest.json``
records the sweep's settings; run again with the same settings and ``OUT``, a
sweep skips every case whose row exists, so a killed sweep resumes where it
stopped.  Workers need bogietrack installed, not a shared file system.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
import time
from pathlib import Path

import numpy as np

from .. import defaults
from .._files import atomic_write, atomic_write_text
from .._validation import ParameterError, check_int, check_number

__all__ = ["sweep_grid", "run_case", "run_sweep", "MANIFEST"]

#: File format of the sweep manifest.
MANIFEST = {"name": "bogietrack-sweep", "version": 1}


def _as_list(name, x, **bounds):
    vals = [x] if np.isscalar(x) or x is None else list(x)
    if not vals:
        raise ParameterError(name, x, "at least one value")
    return [float(check_number(name, v, **bounds)) for v in vals]


def sweep_grid(v0, track=("hard",), curve_radius=(math.inf,), cant=(0.0,), amplitude=(1.0,)):
    """The cases of a full grid (every combination), in a fixed order.

    Parameters
    ----------
    v0 : float or sequence of float
        Train speeds (m/s), 0-120.
    track : str or sequence of str
        Track preset names or TOML files.
    curve_radius : float or sequence of float
        Curve radii (m), ``inf`` for straight track.
    cant : float or sequence of float
        Cant (m), 0-0.25.
    amplitude : float or sequence of float
        Factors on the excitation amplitudes, 0-1000.

    Returns
    -------
    list of dict
        ``{"track", "v0", "curve_radius", "cant", "amplitude", "key"}`` per case.
    """
    speeds = _as_list("v0", v0, low=0.0, low_open=True, high=120.0)
    radii = _as_list("curve_radius", curve_radius, allow_inf=True)
    for R in radii:
        if R == 0.0 or (math.isinf(R) and R < 0) or (not math.isinf(R) and abs(R) < 50.0):
            raise ParameterError("curve_radius", R, "|R0| >= 50 m, or inf for straight track")
    cants = _as_list("cant", cant, low=0.0, high=0.25)
    amps = _as_list("amplitude", amplitude, low=0.0, high=1e3)
    tracks = [track] if isinstance(track, (str, os.PathLike)) else list(track)
    if not tracks:
        raise ParameterError("track", track, "at least one track")
    cases = []
    for trk in tracks:
        for R in radii:
            for c in cants:
                for a in amps:
                    for v in speeds:
                        name = Path(str(trk)).stem if str(trk).endswith(".toml") else str(trk)
                        key = (f"{name}_v{v:g}_R{'inf' if math.isinf(R) else f'{R:g}'}_c{c:g}_a{a:g}"
                               .replace("/", "-").replace(" ", ""))
                        cases.append({"track": str(trk), "v0": v, "curve_radius": R, "cant": c,
                                      "amplitude": a, "key": key})
    keys = [c["key"] for c in cases]
    if len(set(keys)) != len(keys):
        raise ParameterError("grid", keys, "repeated cases (a value given twice?)")
    return cases


def _scaled(excitation, factor):
    d = dict(excitation)
    if d.get("type") == "random":
        d["scale"] = d.get("scale", 1.0) * factor
    else:
        d["amplitude"] = d["amplitude"] * factor
    return d


def _row(res, spec):
    t0 = spec["t_from"] if spec["t_from"] is not None else 0.5 * spec["t_end"]
    m = res.t >= t0
    if not np.any(m):
        m = np.ones(res.t.size, dtype=bool)
    Q, T, S = res.Q[:, m], res.torque[:, m], res.slip[:, m]
    info = res.info
    return {"key": spec["key"], "track": info["track"], "v0": spec["v0"],
            "curve_radius": spec["curve_radius"], "cant": spec["cant"], "amplitude": spec["amplitude"],
            "Omega": info["Omega_rad_per_s"], "sleeper_hz": info["sleeper_frequency_hz"],
            "unbalance_hz": info["unbalance_frequency_hz"],
            "Q_max": float(Q.max()), "Q_min": float(Q.min()),
            "Q_amplitude": float(np.max(0.5 * (Q.max(axis=1) - Q.min(axis=1)))),
            "torque_max": float(np.abs(T).max()),
            "torque_amplitude": float(np.max(0.5 * (T.max(axis=1) - T.min(axis=1)))),
            "slip_max": float(S.max()), "success": bool(res.success), "t_from_s": float(t0)}


def run_case(spec):
    """Run one case (in a worker): its simulation and FRF.

    Parameters
    ----------
    spec : dict
        One case of :func:`sweep_grid` plus the sweep's settings and the
        parameter texts (built by :func:`run_sweep`).

    Returns
    -------
    dict
        ``{"row": summary row, "npz": bytes of the simulation result file,
        "cfr": |Q/r| array, "peaks_hz": list}``.
    """
    from .. import System
    from .._rerun import system_from_meta
    from ..analysis import roughness_input

    meta = {"parameters": {"bogie": spec["bogie_text"], "track": spec["track_text"]},
            "v0_m_per_s": spec["v0"], "Omega_rad_per_s": None}
    base = system_from_meta({**meta, "Omega_rad_per_s": 0.0})
    system = System(base.bogie, base.track, spec["v0"])
    opts = dict(spec["options"])
    if spec["excitations"]:
        opts["roughness"] = roughness_input(system, [_scaled(e, spec["amplitude"]) for e in spec["excitations"]])
    res = system.simulate(spec["t_end"], basis_f_max=spec["basis_f_max"], run=spec["run"] or None,
                          curve_radius=spec["curve_radius"], cant=spec["cant"], **opts)
    fr = system.frf(spec["frf_freqs"], wheel=spec["frf_wheel"], basis_f_max=spec["basis_f_max"])
    with tempfile.TemporaryDirectory() as d:
        p = res.save(Path(d) / "case.npz")
        data = p.read_bytes()
    return {"row": _row(res, spec), "npz": data, "cfr": np.asarray(fr.contact_force_per_roughness),
            "peaks_hz": [float(f) for f in fr.peaks_hz.get("wheel", [])]}


def _settings(cases, bogie_text, track_texts, excitations, t_end, t_from, basis_f_max, run, options,
              frf_freqs, frf_wheel):
    return {"cases": [c["key"] for c in cases], "bogie": bogie_text, "tracks": track_texts,
            "excitations": excitations, "t_end_s": t_end, "t_from_s": t_from,
            "basis_f_max_hz": basis_f_max, "run": run, "options": options,
            "frf_freqs_hz": frf_freqs.tolist(), "frf_wheel": frf_wheel}


def _client(scheduler):
    try:
        import distributed
    except ImportError:
        raise ParameterError("scheduler", scheduler, "a Dask cluster needs dask.distributed: "
                             "pip install 'bogietrack[dask]'") from None
    if isinstance(scheduler, distributed.Client):
        return scheduler, False
    if not isinstance(scheduler, str) or "://" not in scheduler:
        raise ParameterError("scheduler", scheduler, "a scheduler address such as tcp://HOST:8786 or a "
                             "distributed.Client")
    try:
        return distributed.Client(scheduler, timeout="20s"), True
    except (OSError, TimeoutError) as exc:
        raise ParameterError("scheduler", scheduler, f"no Dask scheduler answers there ({exc})") from None


def run_sweep(out, v0, *, track=("hard",), curve_radius=(math.inf,), cant=(0.0,), amplitude=(1.0,),
              bogie="25ANa", excitations=(), t_end=0.3, t_from=None, basis_f_max=defaults.BASIS_F_MAX,
              run=None, options=None, frf_freqs=None, frf_wheel=defaults.FRF_WHEEL, workers=1,
              scheduler=None, progress=None):
    """Run (or resume) a sweep and write its files into ``out``.

    Parameters
    ----------
    out : str or path-like
        Output directory (created): ``manifest.json``, ``cases/KEY.npz`` (each
        case's :class:`bogietrack.results.SimulationResult`), ``cases/KEY.json``
        (its summary row), ``sweep.npz`` and ``summary.csv`` (the
        :class:`bogietrack.results.SweepResult`).
    v0, track, curve_radius, cant, amplitude
        The grid, see :func:`sweep_grid`.
    bogie : str or path-like
        Bogie preset name or TOML file.
    excitations : sequence
        Excitations of :mod:`bogietrack.analysis` (objects or dicts), scaled
        by ``amplitude`` in each case.
    t_end : float
        Simulated time per case (s).
    t_from : float, optional
        Start of the evaluated window (s), default ``t_end / 2``.
    basis_f_max : float
        Modal basis (Hz).
    run : dict, optional
        Options of :meth:`bogietrack.analysis.Simulation.run`.
    options : dict, optional
        Model switches of :meth:`bogietrack.System.simulation` (``hertz``,
        ``creep``, ``parametric``, ``unbalance``, ``creep_law``).
    frf_freqs : array_like, optional
        FRF frequencies of the resonance map (Hz), default 1-1300 Hz every 1 Hz.
    frf_wheel : str
        Excited wheel of the FRF.
    workers : int
        Worker processes on this machine (1: in this process).
    scheduler : str or distributed.Client, optional
        A Dask scheduler address (``tcp://HOST:PORT``) or client; replaces
        ``workers``.
    progress : callable, optional
        ``progress(event)`` after each case with ``{"done", "total", "key",
        "skipped", "elapsed_s", "row"}``.

    Returns
    -------
    bogietrack.results.SweepResult
    """
    from .. import presets
    from ..results import jsonable

    out = Path(out)
    cases = sweep_grid(v0, track, curve_radius, cant, amplitude)
    workers = check_int("workers", workers, 1, high=256)
    t_end = float(check_number("t_end", t_end, low=0.0, low_open=True, high=100.0))
    if t_from is not None:
        t_from = float(check_number("t_from", t_from, low=0.0, high=t_end, high_open=True))
    basis_f_max = float(check_number("basis_f_max", basis_f_max, low=1.0, high=5000.0))
    if frf_wheel not in defaults.WHEELS:
        raise ParameterError("frf_wheel", frf_wheel, f"one of {', '.join(defaults.WHEELS)}")
    frf_freqs = (np.arange(defaults.FRF_F_MIN, defaults.FRF_F_MAX + 0.5 * defaults.FRF_DF, defaults.FRF_DF)
                 if frf_freqs is None else np.asarray(check_number("frf_freqs", frf_freqs, low=0.0,
                                                                   low_open=True, high=5000.0), dtype=float))
    # the resonance map's FRF within the modal basis the simulations use (it is accurate there only)
    frf_freqs = np.atleast_1d(frf_freqs)[np.atleast_1d(frf_freqs) <= basis_f_max]
    if frf_freqs.size == 0:
        raise ParameterError("frf_freqs", "none below basis_f_max", f"frequencies up to {basis_f_max:g} Hz")
    options = dict(options or {})
    bad = set(options) - {"hertz", "creep", "parametric", "unbalance", "creep_law"}
    if bad:
        raise ParameterError("options", sorted(bad), "hertz, creep, parametric, unbalance, creep_law "
                             "(curve and cant are grid values, excitations their own argument)")
    if run is not None and not isinstance(run, dict):
        raise ParameterError("run", run, "a dict of run options (method, rtol, n_out, max_step)")
    # check the excitations, the presets and one system before any long work
    from ..analysis import RoughnessInput

    exc = [e if isinstance(e, dict) else e.to_dict() for e in excitations]
    bogie_obj = presets.bogie(bogie)
    bogie_text = presets.dumps(bogie_obj)
    track_texts = {}
    for c in cases:
        if c["track"] not in track_texts:
            track_texts[c["track"]] = presets.dumps(presets.track(c["track"]))
    for c in cases:
        if exc:
            RoughnessInput([_scaled(e, c["amplitude"]) for e in exc], c["v0"], c["v0"] / bogie_obj.wheel.radius,
                           bogie_obj.frame.half_wheelbase)
    settings = _settings(cases, bogie_text, track_texts, exc, t_end, t_from, basis_f_max, run or {},
                         options, frf_freqs, frf_wheel)
    settings_json = json.loads(json.dumps(settings, allow_nan=False))
    out.mkdir(parents=True, exist_ok=True)
    (out / "cases").mkdir(exist_ok=True)
    man = out / "manifest.json"
    if man.exists():
        try:
            old = json.loads(man.read_text())
        except ValueError:
            old = None
        if not isinstance(old, dict) or old.get("format") != MANIFEST or old.get("settings") != settings_json:
            raise ParameterError("out", str(out), "holds a different sweep (its manifest.json differs); "
                                 "use another directory or delete it")
    else:
        atomic_write_text(man, json.dumps({"format": MANIFEST, "settings": settings_json}, indent=1) + "\n")

    specs = []
    for c in cases:
        specs.append({**c, "bogie_text": bogie_text, "track_text": track_texts[c["track"]],
                      "excitations": exc, "t_end": t_end, "t_from": t_from, "basis_f_max": basis_f_max,
                      "run": run or {}, "options": options, "frf_freqs": frf_freqs, "frf_wheel": frf_wheel})
    rows, frfs = {}, {}
    t_start = time.monotonic()
    done = 0

    def finish(key, row, skipped):
        nonlocal done
        done += 1
        rows[key] = row
        if progress is not None:
            progress({"done": done, "total": len(specs), "key": key, "skipped": skipped,
                      "elapsed_s": time.monotonic() - t_start, "row": row})

    todo = []
    for s in specs:
        rj = out / "cases" / f"{s['key']}.json"
        if rj.exists():
            try:
                d = json.loads(rj.read_text())
                frfs[s["key"]] = (np.array(d.pop("cfr")), d.pop("peaks_hz"))
                finish(s["key"], d, True)
                continue
            except (ValueError, KeyError):
                pass
        todo.append(s)

    def store(s, r):
        atomic_write(out / "cases" / f"{s['key']}.npz", lambda fh: fh.write(r["npz"]))
        row = {**r["row"], "file": f"cases/{s['key']}.npz"}
        frfs[s["key"]] = (r["cfr"], r["peaks_hz"])
        doc = {**row, "cfr": [float(x) for x in r["cfr"]], "peaks_hz": r["peaks_hz"]}
        atomic_write_text(out / "cases" / f"{s['key']}.json",
                          json.dumps(jsonable(doc), allow_nan=False) + "\n")
        finish(s["key"], row, False)

    if todo and scheduler is not None:
        client, own = _client(scheduler)
        try:
            from distributed import as_completed

            futs = {client.submit(run_case, s, pure=False, key=f"bogietrack-{s['key']}-{time.time_ns()}"): s
                    for s in todo}
            for f in as_completed(futs):
                store(futs[f], f.result())
        finally:
            if own:
                client.close()
    elif todo and workers > 1:
        import concurrent.futures
        import multiprocessing

        with concurrent.futures.ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn")) as ex:
            futs = {ex.submit(run_case, s): s for s in todo}
            for f in concurrent.futures.as_completed(futs):
                store(futs[f], f.result())
    else:
        for s in todo:
            store(s, run_case(s))

    res = _result(cases, rows, frfs, frf_freqs, frf_wheel, settings_json, bogie_obj)
    res.save(out / "sweep.npz")
    res.save(out / "summary.csv")
    return res


def _result(cases, rows, frfs, freqs, wheel, settings, bogie_obj):
    from .. import __version__, presets
    from ..results import SWEEP_COLUMNS, SweepResult

    ordered = []
    for c in cases:
        r = dict(rows[c["key"]])
        r["curve_radius"] = math.inf if r.get("curve_radius") is None else r["curve_radius"]
        ordered.append(r)
    table = {n: np.array([float(r[n]) for r in ordered]) for n, _, _ in SWEEP_COLUMNS}
    cfr = np.array([frfs[c["key"]][0] for c in cases]) if cases else np.zeros((0, freqs.size))
    peaks = [list(frfs[c["key"]][1]) for c in cases]
    meta = {"bogietrack_version": __version__, "bogie": bogie_obj.name,
            "parameters": {"bogie": presets.dumps(bogie_obj), "tracks": settings["tracks"]},
            "settings": {"analysis": "sweep", **{k: v for k, v in settings.items() if k not in ("bogie", "tracks")}}}
    return SweepResult(ordered, table, np.asarray(freqs, dtype=float), cfr, peaks, wheel,
                       settings, meta)
