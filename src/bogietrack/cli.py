"""The ``bogietrack`` command.

Every analysis prints a human-readable summary, or JSON with ``--json``.  Bad
input (an unknown preset, an invalid edit of a preset file, a value outside its
range, an option given twice, an option that the other options make meaningless)
prints one line on stderr naming the option, its value and what is allowed, and
exits with status 2 -- before any long computation and before any file is
written.  A simulation that fails numerically exits with status 1 after writing
its (marked) partial results; Ctrl-C exits quietly with status 130.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from . import __version__, defaults
from ._validation import ParameterError as _ParameterError

__all__ = ["main", "build_parser"]


def _print_json(obj):
    from .results import jsonable

    print(json.dumps(jsonable(obj), indent=2, allow_nan=False))


# ----------------------------------------------------------------------------- argument checks
class _Parser(argparse.ArgumentParser):
    """An argument parser whose usage errors are one line (and exit 2), and which
    remembers its options and commands (for refusing an option given twice)."""

    def __init__(self, *a, **kw):
        self.options = {}
        self.commands = None
        super().__init__(*a, **kw)

    def add_argument(self, *a, **kw):
        act = super().add_argument(*a, **kw)
        for o in act.option_strings:
            if o.startswith("--"):
                self.options[o] = act
        return act

    def add_subparsers(self, **kw):
        self.commands = super().add_subparsers(**kw)
        return self.commands

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _num(opt, value, low=None, high=None, low_open=False, high_open=False):
    from ._validation import check_number

    if value is None:
        return None
    return check_number(opt, value, low=low, high=high, low_open=low_open, high_open=high_open)


def _refuse(opt, value, allowed):
    raise _ParameterError(opt, value, allowed)


def _check_plot(opt, path):
    if path is not None:
        from .results import check_figure_path

        try:
            check_figure_path(path)
        except _ParameterError as exc:
            raise _ParameterError(opt, path, exc.allowed) from None


def _check_save(opt, path):
    if path is not None:
        from ._validation import check_output_path

        check_output_path(opt, path, (".json", ".npz"))


def _check_distinct(args, *opts):
    paths = [(o, getattr(args, d)) for o, d in opts if getattr(args, d, None)]
    seen = {}
    for o, v in paths:
        key = str(Path(v).resolve())
        if key in seen:
            _refuse(o, v, f"the same file as {seen[key]}; give different files")
        seen[key] = o


def _check_preset(kind, opt, name):
    from . import presets

    try:
        return presets.load(kind, name)
    except _ParameterError as exc:
        if exc.name in (f"{kind} preset", f"{kind} file"):
            raise _ParameterError(opt, name, exc.allowed) from None
        raise


def _refuse_repeated(parser, argv):
    """Refuse an option given twice (argparse would silently keep the last one)."""
    sub = parser.commands
    tokens = list(argv)
    if sub is None or not tokens:
        return
    cmd = next((t for t in tokens if not t.startswith("-")), None)
    if cmd not in sub.choices or cmd == "preset":
        return
    opts = sub.choices[cmd].options
    count = {}
    for tok in tokens[tokens.index(cmd) + 1:]:
        if tok == "--":
            break
        if not tok.startswith("--"):
            continue
        name = tok.split("=", 1)[0]
        hits = [name] if name in opts else [o for o in opts if o.startswith(name)]
        if len({id(opts[h]) for h in hits}) != 1:
            continue
        act = opts[hits[0]]
        if act.dest == "help":
            continue
        count.setdefault(act.dest, []).append(tok)
    for dest, toks in count.items():
        if len(toks) > 1:
            extra = " (list several values after one flag)" if dest == "track" and cmd == "frf" else ""
            _refuse(toks[0].split("=", 1)[0], f"{len(toks)} times", f"give it once{extra}")


def _check_args(args):
    """Every option of the command, checked before any computation or file is written."""
    from . import defaults as d

    c = args.command
    if c in ("track", "tracks", "modes", "frf", "simulate", "identify-bogie"):
        args.bogie_obj = _check_preset("bogie", "--bogie", args.bogie)
    if c == "track":
        args.track_obj = _check_preset("track", "--track", args.track)
    if c == "tracks":
        for n in args.names or []:
            _check_preset("track", "track", n)
        if len(set(args.names or [])) != len(args.names or []):
            _refuse("names", args.names, "each track once")
    if c in ("track", "tracks"):
        _check_plot("--plot", args.plot)
        _check_save("--save", args.save)
        _check_distinct(args, ("--plot", "plot"), ("--save", "save"))
    if c == "identify-track":
        from ._validation import check_output_dir
        from .track import TRACK_DATA

        for n in args.names or []:
            if n not in TRACK_DATA:
                _refuse("names", n, f"a track type: {', '.join(TRACK_DATA)}")
        if args.out is not None:
            check_output_dir("--out", args.out)
        _num("--half-wheelbase", args.half_wheelbase, 0.5, 2.0)
    if c == "modes":
        ws = args.wheelset_only
        if args.free and not ws:
            _refuse("--free", True, "only with --wheelset-only")
        if args.springs is not None and not ws:
            _refuse("--springs", args.springs, "only with --wheelset-only")
        if args.springs is not None and args.free:
            _refuse("--springs", args.springs, "not with --free (free-free has no springs)")
        if ws:
            for opt, dest in (("--campbell", "campbell"), ("--plot", "plot"), ("--track", "track")):
                if getattr(args, dest):
                    _refuse(opt, getattr(args, dest), "not with --wheelset-only (a wheelset on its own has "
                            "no track and no figure here)")
        else:
            if args.track is None:
                args.track = "hard"
            if args.track.lower() != "none":
                args.track_obj = _check_preset("track", "--track", args.track)
        _num("--v0", args.v0, 0.0, 120.0, low_open=True)
        _num("--spin", args.Omega, -1e4, 1e4)
        _num("--bending-fmax", args.bending_fmax, 1.0, 2000.0)
        _num("--torsion-fmax", args.torsion_fmax, 1.0, 5000.0)
        if not 0 <= args.campbell <= 101:
            _refuse("--campbell", args.campbell, "a number of spins in [0, 101] (each costs ~4 s), 0 for none")
        if args.campbell == 1:
            _refuse("--campbell", 1, "at least 2 spins for a diagram, or 0 for none")
        if args.springs is not None:
            for v in args.springs:
                _num("--springs", v, 1e4, 1e9)
        if args.plot is not None:
            pp = Path(args.plot)
            if pp.suffix:
                _check_plot("--plot", args.plot)
            elif pp.exists() and not pp.is_dir():
                _refuse("--plot", args.plot, "exists and is not a directory (a directory for the figures, "
                        "or a file name with a figure suffix)")
            elif not pp.parent.is_dir():
                _refuse("--plot", args.plot, f"directory {str(pp.parent)!r} does not exist")
        _check_save("--save", args.save)
    if c == "frf":
        names = args.track or ["hard"]
        if len(set(names)) != len(names):
            _refuse("--track", names, "each track once")
        args.track = names
        args.track_objs = [_check_preset("track", "--track", n) for n in names]
        if args.wheel not in d.WHEELS:
            _refuse("--wheel", args.wheel, f"one of {', '.join(d.WHEELS)}")
        _num("--v0", args.v0, 0.0, 120.0, low_open=True)
        _num("--fmin", args.fmin, 0.0, 5000.0, low_open=True)
        _num("--fmax", args.fmax, args.fmin, 5000.0)
        _num("--df", args.df, 0.0, None, low_open=True)
        n = (args.fmax - args.fmin) / args.df + 1
        if n > 100_000:
            _refuse("--df", args.df, f"gives {n:.3g} frequencies, at most 100000: allowed "
                    f"[{(args.fmax - args.fmin) / 99_999:.3g}, inf) Hz")
        if not args.fmax <= args.basis_fmax <= 5000.0:
            _refuse("--basis-fmax", args.basis_fmax, f"the modal basis must cover the band: allowed "
                    f"[{args.fmax:g}, 5000] Hz for --fmax {args.fmax:g} Hz")
        outs = ("wheel", "rail", "relative", "contact_force")
        if args.output is not None and not args.plot:
            _refuse("--output", args.output, "only with --plot")
        if args.output is None:
            args.output = "wheel"
        if args.log_f is not None and not args.plot:
            _refuse("--log-f" if args.log_f else "--no-log-f", args.log_f, "only with --plot")
        if args.log_f is None:
            args.log_f = True
        if args.output not in outs:
            _refuse("--output", args.output, f"one of {', '.join(outs)}")
        if args.arrays and not args.json:
            _refuse("--arrays", True, "only with --json")
        if args.save and len(names) != 1:
            _refuse("--save", args.save, "one track at a time")
        _check_plot("--plot", args.plot)
        _check_save("--save", args.save)
        _check_distinct(args, ("--plot", "plot"), ("--save", "save"))
    if c == "simulate":
        args.track_obj = _check_preset("track", "--track", args.track)
        _num("--v0", args.v0, 0.0, 120.0, low_open=True)
        _num("--t-end", args.t_end, 0.0, 100.0, low_open=True)
        _num("--basis-fmax", args.basis_fmax, 1.0, 5000.0)
        from ._validation import SOLVER_METHODS, check_curve

        if args.cant and args.curve_radius is None:
            _refuse("--cant", args.cant, "only with --curve-radius (straight track has no cant)")
        _num("--cant", args.cant, 0.0, 0.25)
        if args.curve_radius is not None:
            _num("--curve-radius", args.curve_radius)
            try:
                check_curve(args.curve_radius, args.cant, args.v0, args.track_obj.rail_spacing,
                            args.bogie_obj.cg_height)
            except _ParameterError as exc:
                raise _ParameterError("--" + exc.name.replace("_", "-"), exc.value, exc.allowed) from None
        if args.method not in SOLVER_METHODS:
            _refuse("--method", args.method, f"one of {', '.join(SOLVER_METHODS)}")
        _num("--rtol", args.rtol, 1e-10, 1e-3)
        _check_plot("--plot", args.plot)
        for opt, v in (("--t-from", args.t_from), ("--t-to", args.t_to)):
            if v is not None and not args.plot:
                _refuse(opt, v, "only with --plot (the window of the figure; the printed summary is the "
                        "second half of the run)")
        _num("--t-from", args.t_from, 0.0, args.t_end, high_open=True)
        lo = 0.0 if args.t_from is None else args.t_from
        _num("--t-to", args.t_to, lo, args.t_end, low_open=True)
        if args.t_from is not None or args.t_to is not None:
            from ._validation import check_run

            dt = args.t_end / (check_run(args.t_end)["n_times"] - 1)   # the output times of the run
            hi = args.t_end if args.t_to is None else args.t_to
            if hi - lo < 2 * dt:
                _refuse("--t-to" if args.t_to is not None else "--t-from", hi if args.t_to is not None else lo,
                        f"a window of at least {2 * dt:.3g} s (two output times, one every {dt:.3g} s)")
        _check_save("--save", args.save)
        _check_distinct(args, ("--plot", "plot"), ("--save", "save"))
        args.roughness_input = _roughness_from_args(args)
    if c == "identify-bogie":
        from ._validation import check_output_path

        args.track_obj = _check_preset("track", "--track", args.track)
        _num("--spin", args.Omega, -1e4, 1e4)
        if not 1 <= args.max_nfev <= 10_000:
            _refuse("--max-nfev", args.max_nfev, "an integer in [1, 10000]")
        if args.dry_run and args.out:
            _refuse("--out", args.out, "not with --dry-run (nothing is written)")
        if args.out:
            check_output_path("--out", args.out, (".toml",))
        elif not args.dry_run:  # the default file ./bogie-NAME.toml
            check_output_path("--bogie", Path.cwd() / f"bogie-{args.bogie}.toml", (".toml",))
        if args.table:
            check_output_path("--table", args.table)
        _check_distinct(args, ("--out", "out"), ("--table", "table"))
    if c == "sweep":  # the grids (the sweep checks the rest itself before any work)
        args.v0_grid = [_num("--v0", v, 0.0, 120.0, low_open=True) for v in _grid(args.v0, "--v0")]
        args.cant_grid = _grid(args.cant, "--cant")
        args.amplitude_grid = _grid(args.amplitude, "--amplitude")


def _cmd_presets(args):
    from . import presets

    n = presets.names()
    if args.json:
        _print_json(n)
    else:
        for kind in ("bogie", "track"):
            print(f"{kind}: {', '.join(n[kind])}")


def _cmd_preset_show(args):
    from . import presets

    kind = args.kind
    if kind is None:
        kind = "bogie" if args.name in presets.names("bogie") else "track"
    presets.load(kind, args.name)  # validate before printing
    sys.stdout.write(presets.text(kind, args.name))


def _cmd_track(args):
    from . import presets
    from ._system import System

    res = System(presets.bogie(args.bogie), presets.track(args.track)).track_receptance()
    if args.plot:
        res.plot(args.plot)
    if args.save:
        res.save(args.save)
    if args.json:
        _print_json(res.to_dict())
    else:
        from .results import TracksComparison

        print(TracksComparison([res]).table())
        if args.plot:
            print(f"figure written to {args.plot}")


def _cmd_tracks(args):
    from . import presets
    from ._system import System
    from .results import TracksComparison

    tracks = [presets.track(n) for n in (args.names or presets.names("track"))]
    if not args.names:  # built-in tracks from the softest to the stiffest
        tracks.sort(key=lambda t: t.nominal_static_stiffness)
    bogie = presets.bogie(args.bogie)
    comp = TracksComparison([System(bogie, t).track_receptance() for t in tracks])
    if args.plot:
        comp.plot(args.plot)
    if args.save:
        comp.save(args.save)
    if args.json:
        _print_json(comp.to_dict())
    else:
        print(comp.table())
        if args.plot:
            print(f"figure written to {args.plot}")


def _cmd_identify_track(args):
    import dataclasses

    from . import presets
    from ._files import atomic_write_text
    from .track import TRACK_DATA, identify_track

    from ._validation import check_parameters

    import time

    out_dir = Path(args.out) if args.out else Path.cwd()
    summary = {}
    found = {}
    names = args.names or list(TRACK_DATA)
    prog, t0 = _Progress(args), time.monotonic()
    for i, name in enumerate(names):  # identify and check all before writing any
        def relay(e, i=i):            # one count over all tracks
            prog({**e, "done": i * e["total"] + e["done"], "total": len(names) * e["total"],
                  "elapsed_s": time.monotonic() - t0})

        found[name] = identify_track(name, half_wheelbase=args.half_wheelbase, progress=relay)
        check_parameters(found[name][0], f"identified track {name}")
    for name, (trk, src, rep) in found.items():
        # the reference-model tracks ship as <name>_reference; <name> is the paper set (issue 10)
        trk = dataclasses.replace(trk, name=f"{name}_reference")
        header = (f"bogietrack track preset: {name}_reference (the {name} track identified to the reference model)\n"
                  f"{TRACK_DATA[name]['description']}\n"
                  "Cushion numbers are regenerated by `bogietrack identify-track`; do not edit them by hand.\n"
                  "Source tags: [PAPER] fixed by the paper, [SRC] public source, [DER] derived, "
                  "[EST] estimate, [ID] identified.")
        text = presets.dumps(trk, src, header=header, description=TRACK_DATA[name]["description"])
        path = atomic_write_text(out_dir / f"track-{name}_reference.toml", text)
        summary[name] = {"file": str(path), "report": rep}
        if not args.json:
            print(f"{name}: wrote {path}")
            for key, r in rep.items():
                if key.endswith("mean_static_stiffness"):
                    print(f"  {key:<28} {r['cushion']:.4e} N/m (target {r['target']:.4e})")
                    continue
                if key == "coupling":
                    print(f"  coupling: k_cy={r['k_cy']:.3e} N/m, k_cl={r['k_cl']:.3e} N/m, "
                          f"k_ct={r['k_ct']:.3e} N*m/rad")
                    continue
                if key == "roll":
                    print("  roll (rail in torsion): point roll stiffness "
                          + ", ".join(f"{p.replace('_', ' ')} {k:.4e}" for p, k in r["point_roll_stiffness"].items())
                          + " N*m/rad; transfer ratio at "
                          + f"{r['transfer_distance_m']:g} m "
                          + ", ".join(f"{x:.4f}" for x in r["transfer_ratio"].values()))
                    continue
                ref = "/".join(f"{f:.1f}" for f in r["reference_resonances_hz"])
                fn = "/".join(f"{f:.1f}" for f in r["natural_frequencies_hz"])
                print(f"  {key:<28} reference {ref} Hz; cushion natural {fn} Hz; static "
                      f"{r['static_stiffness']:.4e} vs {r['reference_static_stiffness']:.4e} N/m; "
                      f"rms log|alpha| error {r['rms_log_magnitude_error']:.3f}")
    if args.json:
        _print_json(summary)


def _cmd_modes(args):
    import numpy as np

    from . import presets
    from ._system import System

    bg = presets.bogie(args.bogie)
    if args.wheelset_only:
        spin = 0.0 if args.Omega is None else args.Omega
        res = System(bg, None, v0=args.v0, Omega=spin).wheelset_modes(
            args.bending_fmax, free=bool(args.free), springs=tuple(args.springs) if args.springs else None,
            torsion_f_max=args.torsion_fmax)
        if args.save:
            res.save(args.save)
        if args.json:
            _print_json(res.to_dict())
        else:
            d = res.to_dict()
            print(f"single wheelset of {bg.name}, {d['support']}, Omega = {spin:g} rad/s")
            print(f"rigid-body modes at 0 Hz: {d['rigid_body_modes']} (bending), "
                  f"{d['torsion_rigid_body_modes']} (torsion)")
            for m in d["modes"]:
                print(f"  {m['f_hz']:9.3f} Hz  {m['kind']:8s} {m['description']}")
        return
    trk = None if args.track.lower() == "none" else presets.track(args.track)
    sysm = System(bg, trk, v0=args.v0, Omega=args.Omega)
    cd = None
    if args.plot or args.campbell:
        cd = np.linspace(0.0, defaults.CAMPBELL_SPIN_MAX, args.campbell or defaults.CAMPBELL_POINTS)
    res = sysm.modes(bending_f_max=args.bending_fmax, torsion_f_max=args.torsion_fmax, campbell=cd,
                     workers=args.workers, progress=_Progress(args))
    if args.plot:
        files = res.plot(args.plot)
    if args.save:
        res.save(args.save)
    if args.json:
        _print_json(res.to_dict())
        return
    d = res.to_dict()
    where = f"on the {d['track']} track" if d["track"] else "without track"
    print(f"{bg.name} {where}, Omega = {sysm.Omega:g} rad/s")
    print(f"bending modes 0-{args.bending_fmax:g} Hz: {len(res.bending)}")
    for k, m in enumerate(res.bending, 1):
        print(f"  {k:3d} {m.f_hz:9.3f} Hz  {m.description}")
    print(f"torsion 0-{args.torsion_fmax:g} Hz (single wheelset): "
          + ", ".join(f"{m.f_hz:.2f} ({m.symmetry})" for m in res.torsion_wheelset))
    print("lateral track (3.6)_1 Hz: " + ", ".join(f"{f:.2f}" for f in d["lateral_track_hz"]))
    print("lateral bogie (3.6)_2 Hz: " + ", ".join(f"{f:.2f}" for f in d["lateral_bogie_hz"]))
    if args.plot:
        if isinstance(files, list):  # a directory: one file per figure
            print(f"{len(files)} figures written to {args.plot}")
        else:
            print(f"figure written to {args.plot}")


def _cmd_frf(args):
    import numpy as np

    from . import presets
    from ._system import System

    bg = presets.bogie(args.bogie)
    fig = None
    out = []
    for name in args.track:
        sysm = System(bg, presets.track(name), v0=args.v0)
        # fmin, fmin + df, ... up to fmax, never beyond it
        freqs = args.fmin + args.df * np.arange(int(np.floor((args.fmax - args.fmin) / args.df + 1e-9)) + 1)
        res = sysm.frf(freqs, wheel=args.wheel, basis_f_max=args.basis_fmax)
        out.append(res)
        if args.plot:
            if fig is None:  # one Axes for every track, drawn without pyplot
                from matplotlib.figure import Figure

                fig = Figure(figsize=res.panels[2])
                fig.subplots()
            res.plot(fig.axes[0], output=args.output, log_f=args.log_f)
    if args.plot:
        from .results import save_figure

        save_figure(fig, args.plot)
    if args.save:
        if len(out) != 1:
            raise _ParameterError("--save", args.save, "one track at a time")
        out[0].save(args.save)
    if args.json:
        d = [r.to_dict() for r in out]
        if not args.arrays:
            for x in d:
                x.pop("freqs_hz"), x.pop("abs_receptance_m_per_n"),
                x.pop("contact_force_per_roughness_n_per_m")
        _print_json(d[0] if len(d) == 1 else d)
        return
    for r in out:
        i = r.info
        print(f"{bg.name} on the {r.track} track, v0 = {i['v0_m_per_s']:g} m/s, "
              f"force pair at {r.wheel}; basis {i['n_bending_modes']} bending + "
              f"{i['n_torsion_modes']} torsion modes below {i['basis_f_max_hz']:g} Hz")
        for k, v in r.peaks_hz.items():
            print(f"  peaks of {k:14s}: " + ", ".join(f"{f:.0f}" for f in v) + " Hz")
    if args.plot:
        print(f"figure written to {args.plot}")


def _cmd_simulate(args):
    from . import presets
    from ._system import System

    sysm = System(presets.bogie(args.bogie), presets.track(args.track), v0=args.v0)
    opts = {"parametric": not args.no_parametric, "unbalance": not args.no_unbalance,
            "hertz": args.hertz, "creep": args.creep, "cant": args.cant,
            "lateral": not args.no_lateral, "kinematic_coupling": args.kinematic_coupling,
            "curve_radius": float("inf") if args.curve_radius is None else args.curve_radius}
    if args.roughness_input is not None:
        opts["roughness"] = args.roughness_input
    run = {"method": args.method, "rtol": args.rtol}
    res = sysm.simulate(args.t_end, basis_f_max=args.basis_fmax, run=run, progress=_Progress(args), **opts)
    if args.plot:
        res.plot(args.plot, t_from=args.t_from, t_to=args.t_to)
    if args.save:
        res.save(args.save)
    if args.json:
        _print_json(res.to_dict())
    else:
        i = res.info
        where = "straight" if i["curve_radius_m"] is None else \
            f"curve R0 = {i['curve_radius_m']:g} m, cant {i['cant_m']:g} m"
        print(f"{i['bogie']} on the {i['track']} track ({where}), v0 = {i['v0_m_per_s']:g} m/s "
              f"(sleeper passing {i['sleeper_frequency_hz']:.1f} Hz, unbalance "
              f"{i['unbalance_frequency_hz']:.2f} Hz), {i['n_bending_modes']} bending + "
              f"{i['n_torsion_modes']} torsion + {i['n_lateral_bogie_modes']} bogie lateral + "
              f"{i['n_lateral_track_modes']} track lateral modes, {i['rhs_evaluations']} RHS evaluations")
        if args.roughness_input is not None:
            rough = args.roughness_input
            lines = ", ".join(f"{f:.1f}" for f in rough.lines_hz())
            print(f"excitations: {len(rough.excitations)} (" + "; ".join(
                e.to_dict()["type"] for e in rough.excitations) + ")"
                + (f", lines at {lines} Hz" if lines else ""))
        print(res.message)
        s = res.summary()
        if s:
            labels = ("ws1 left", "ws1 right", "ws2 left", "ws2 right")
            print("second half of the run:")
            for k, lab in enumerate(labels):
                pct = s['Q']['amplitude_percent'][k]
                pct = f"{pct:5.1f} %" if pct == pct else "  n/a  "  # n/a: mean load 0, wheel off the rail
                line = (f"  {lab:9s}  Q {s['Q']['mean'][k] / 1e3:7.2f} kN +- "
                        f"{pct}  torque {s['torque']['mean'][k]:6.0f} +- "
                        f"{s['torque']['amplitude'][k]:4.0f} N m"
                        f"  slip mean {s['slip']['mean'][k]:.3f} max {s['slip']['max'][k]:.3f}")
                if "Fy" in s and i.get("lateral"):
                    line += (f" (x {s['slip_x']['mean'][k]:.3f}, y {s['slip_y']['mean'][k]:.3f}, "
                             f"spin {s['slip_spin']['mean'][k]:.3f}; without spin mean "
                             f"{s['slip_translational']['mean'][k]:.3f} max "
                             f"{s['slip_translational']['max'][k]:.3f})  Fy "
                             f"{(s['Fy']['mean'][k] + s['F_flange']['mean'][k]) / 1e3:6.2f} kN"
                             f"  flange {100 * s['flange']['fraction'][k]:3.0f} %")
                print(line)
            df = s["Q"]["resolution_hz"]
            print(f"spectral lines of Q (Hz, rounded to the resolution {df:.3g} Hz): " + "; ".join(
                f"{lab} " + ", ".join(f"{f:g}" for f in fs) for lab, fs in zip(labels, s["Q"]["dominant_hz"])))
        if args.plot:
            print(f"figure written to {args.plot}")
    if not res.success:
        raise _SimulationFailed(res.message)


def _cmd_identify_bogie(args):
    from . import presets
    from ._files import atomic_write_text
    from .bogie import identify_bogie, residual_table, write_preset

    bg = presets.bogie(args.bogie)
    trk = presets.track(args.track)
    res = identify_bogie(bg, trk, Omega=args.Omega, max_nfev=args.max_nfev, progress=_Progress(args))
    path = None
    if not args.dry_run:
        path = Path(args.out) if args.out else Path.cwd() / f"bogie-{args.bogie}.toml"
        if not path.exists():
            atomic_write_text(path, presets.text("bogie", args.bogie))
        write_preset(path, res)
    if args.table:
        atomic_write_text(args.table, residual_table(res))
    summary = {k: v for k, v in res.items() if k != "bogie"}
    summary["file"] = None if path is None else str(path)
    if args.json:
        _print_json(summary)
        return
    print(residual_table(res))
    if path is not None:
        print(f"wrote {path}")
    if args.table:
        print(f"wrote {args.table}")

def _cmd_rerun(args):
    from . import load, rerun, same_result

    old = load(args.file)
    new = rerun(old)
    diff = same_result(old, new)
    if args.save:
        new.save(args.save)
    what = "every array to the last bit" if not old.summary_only else "the summary (the file holds no arrays)"
    if args.json:
        _print_json({"file": str(args.file), "analysis": old.meta["settings"]["analysis"],
                     "identical": not diff, "compared": what, "differences": diff,
                     "saved": args.save})
    else:
        print(f"re-ran the {old.meta['settings']['analysis']} analysis of {args.file} "
              f"(written by bogietrack {old.meta.get('bogietrack_version')})")
        print(f"identical to the file ({what}): {'yes' if not diff else 'no'}")
        for d in diff[:20]:
            print(f"  differs: {d}")
        if args.save:
            print(f"wrote {args.save}")
    if diff:
        raise SystemExit(1)


class _Progress:
    """Progress lines on stderr: on a terminal unless ``--quiet``; ``-v`` also off a terminal.

    Two kinds of events arrive.  The steps of a study (``sweep``, ``paper``, ``run``:
    ``done``, ``total``, ``key``, ``skipped``, ``elapsed_s``, optionally ``row``)
    print one line each, with the row's numbers under ``-v``.  The events of a
    library task (``task``: ``simulate``, ``modes``, ``identify-track``,
    ``identify-bogie``; see ``bogietrack._progress``) print one line each under
    ``-v``, with their ``detail``; without ``-v`` at most one line every
    ``interval`` seconds per task, besides its first and last, each with a bar of
    how far the task is.
    """

    def __init__(self, args, interval=2.0):
        self.interrupts = getattr(args, "interrupts", None)
        self.verbose = getattr(args, "verbose", 0)
        self.on = not getattr(args, "quiet", False) and (sys.stderr.isatty() or self.verbose > 0)
        self.interval = interval
        self.last = {}

    def __call__(self, event):
        if self.interrupts is not None:
            self.interrupts.check()    # a Ctrl-C swallowed by compiled code: stop here
        if not self.on:
            return
        line = self._task_line(event) if "task" in event else self._step_line(event)
        if line:
            print(line, file=sys.stderr, flush=True)

    def _step_line(self, event):
        n, tot = event["done"], event["total"]
        el = event["elapsed_s"]
        eta = "" if event["skipped"] or n == tot else f", ~{el / max(n, 1) * (tot - n):.0f} s left"
        tag = "skipped (done before)" if event["skipped"] else "done"
        line = f"[{n}/{tot}] {event['key']} {tag}  {el:.0f} s{eta}"
        if self.verbose and event.get("row"):
            r = event["row"]
            line += (f"\n        Q {r['Q_min'] / 1e3:.2f}-{r['Q_max'] / 1e3:.2f} kN, torque max "
                     f"{r['torque_max']:.0f} N m, slip max {r['slip_max']:.3f}")
        return line

    def _task_line(self, event):
        import time

        task, done, tot = event["task"], event.get("done") or 0, event.get("total")
        last = tot is not None and done >= tot
        now = time.monotonic()
        if not (self.verbose or done == 0 or last or now - self.last.get(task, -1e300) >= self.interval):
            return None
        self.last[task] = now
        el = float(event.get("elapsed_s", 0.0))
        if tot is None:
            where = ""
        elif event.get("unit"):
            where = f"  ({100.0 * done / tot:.0f} % of {tot:g} {event['unit']})"
        else:
            where = f"  [{done}/{tot}]"
        eta = event.get("eta_s")
        if eta is None and tot is not None and 0 < done < tot:
            eta = el / done * (tot - done)
        left = f", ~{eta:.0f} s left" if eta is not None and not last and done > 0 else ""
        line = f"{task}: {event['key']}{where}  {el:.1f} s{left}"
        if tot and not self.verbose:                  # a bar on the terminal's throttled lines
            k = int(round(20 * min(max(done / tot, 0.0), 1.0)))
            line += f"  [{'#' * k}{'.' * (20 - k)}]"
        if self.verbose and event.get("detail"):
            line += f"\n        {event['detail']}"
        return line


def _grid(text, name):
    """``A:B:N`` (N values from A to B) or comma/space separated numbers."""
    import numpy as np

    out = []
    for part in text:
        for tok in str(part).replace(",", " ").split():
            if ":" in tok:
                try:
                    a, b, n = tok.split(":")
                    out += np.linspace(float(a), float(b), int(n)).tolist()
                except ValueError:
                    raise _ParameterError(name, tok, "START:STOP:COUNT, e.g. 30:90:13") from None
            else:
                try:
                    out.append(float(tok))
                except ValueError:
                    raise _ParameterError(name, tok, "a number, or START:STOP:COUNT") from None
    return out


def _excitations_from_args(args):
    """Excitation descriptions from --corrugation, --polygon, --roughness; an invalid one names its option."""
    from .analysis import Corrugation, RandomRoughness, WheelPolygon

    exc = []

    def nums(spec, name, n_num, usage):
        parts = [p.strip() for p in spec.split(",")]
        try:
            vals = [float(p) for p in parts[:n_num]]
        except ValueError:
            raise _ParameterError(name, spec, usage) from None
        if len(vals) < 2:
            raise _ParameterError(name, spec, usage)
        return vals, parts[n_num:]

    def made(opt, build, *a, **kw):
        try:
            return build(*a, **kw).to_dict()
        except _ParameterError as e:
            raise _ParameterError(f"{opt} {e.name}", e.value, e.allowed) from None

    for spec in getattr(args, "corrugation", None) or []:
        (lam, amp), rest = nums(spec, "--corrugation", 2, "WAVELENGTH_M,AMPLITUDE_M[,left|right|both]")
        exc.append(made("--corrugation", Corrugation, lam, amp, *rest[:1]))
    for spec in getattr(args, "polygon", None) or []:
        parts = [p.strip() for p in spec.split(",")]
        try:
            order, amp = int(parts[0]), float(parts[1])
            phase = float(parts[2]) if len(parts) > 2 and parts[2] else 0.0
        except (ValueError, IndexError):
            raise _ParameterError("--polygon", spec, "ORDER,AMPLITUDE_M[,PHASE_RAD[,WHEEL|all]]") from None
        exc.append(made("--polygon", WheelPolygon, order, amp, phase, *parts[3:4]))
    for spec in getattr(args, "roughness", None) or []:
        parts = [p.strip() for p in spec.split(",")]
        sp = parts[0]
        if sp.lower().endswith(".csv"):
            import numpy as np

            try:
                tab = np.loadtxt(sp, delimiter=",", comments="#", ndmin=2)
            except (OSError, ValueError) as exc_:
                raise _ParameterError("--roughness", sp, f"a CSV of wavelength_m,level_db rows ({exc_})") from None
            sp = {"wavelength_m": tab[:, 0].tolist(), "level_db": tab[:, 1].tolist()}
        try:
            seed = int(parts[1]) if len(parts) > 1 and parts[1] else 0
            lmin = float(parts[2]) if len(parts) > 2 and parts[2] else None
            lmax = float(parts[3]) if len(parts) > 3 and parts[3] else None
        except ValueError:
            raise _ParameterError("--roughness", spec, "SPECTRUM[,SEED[,WAVELENGTH_MIN[,WAVELENGTH_MAX]]]") from None
        exc.append(made("--roughness", RandomRoughness, sp, seed=seed, wavelength_min=lmin, wavelength_max=lmax))
    return exc


def _roughness_from_args(args):
    """The excitations of ``simulate`` bound to its speed and spin (None without any): an
    excitation line above the model's range is refused here, naming its option."""
    exc = _excitations_from_args(args)
    if not exc:
        return None
    from ._system import System
    from .analysis import roughness_input

    try:
        return roughness_input(System(args.bogie_obj, args.track_obj, v0=args.v0), exc)
    except _ParameterError as e:
        opt = {"wavelength": "--corrugation", "order": "--polygon", "wavelength_min": "--roughness"}.get(e.name)
        if opt is None:
            raise
        raise _ParameterError(f"{opt} {e.name}", e.value, e.allowed) from None


def _cmd_sweep(args):
    import math

    from .studies import run_sweep

    radii = [math.inf] if not args.curve_radius else [
        math.inf if str(r).lower() in ("inf", "straight") else float(r) for r in args.curve_radius]
    opts = {"parametric": not args.no_parametric, "unbalance": not args.no_unbalance,
            "hertz": args.hertz, "creep": args.creep}
    res = run_sweep(args.out, args.v0_grid, track=args.track, curve_radius=radii,
                    cant=args.cant_grid, amplitude=args.amplitude_grid,
                    bogie=args.bogie, excitations=_excitations_from_args(args), t_end=args.t_end,
                    t_from=args.t_from, basis_f_max=args.basis_fmax,
                    run={"method": args.method, "rtol": args.rtol}, options=opts,
                    workers=args.workers, scheduler=args.scheduler, progress=_Progress(args))
    out = Path(args.out)
    plots = []
    if not args.no_plot:
        for trk in sorted({c["track"] for c in res.cases}):
            name = Path(trk).stem if trk.endswith(".toml") else trk
            p = out / f"resonance_map_{name}.png"
            res.plot(p, track=trk)
            plots.append(str(p))
    if args.json:
        _print_json({"out": str(out), "cases": res.cases, "plots": plots})
        return
    print(res.text_table())
    print(f"wrote {out / 'summary.csv'}, {out / 'sweep.npz'} and {len(res.cases)} case files in {out / 'cases'}")
    for p in plots:
        print(f"resonance map written to {p}")


def _cmd_paper(args):
    import time

    from .studies import paper_report

    level = args.level or ("quick" if args.quick else "full")
    t0 = time.monotonic()
    rep = paper_report(args.out, level=level, progress=_Progress(args))
    if args.json:
        _print_json({"report": str(rep["report"]), "level": level, "elapsed_s": time.monotonic() - t0,
                     "figures": {n: {"title": f["title"], "rows": f["rows"], "files": f["files"]}
                                 for n, f in rep["figures"].items()}})
        return
    for n, f in rep["figures"].items():
        print(f["title"])
        for r in f["rows"]:
            if r["paper"] is not None:
                ps, ms = (f"{x:.4g}" if isinstance(x, float) else str(x) for x in (r["paper"], r["model"]))
                print(f"  {r['quantity']:<58} paper {ps:>10}  model {ms:>10} {r['unit']:<4} {r['difference']}")
    print(f"wrote {rep['report']} ({level}, {time.monotonic() - t0:.0f} s)")


def _cmd_run(args):
    from .studies import run_config

    rep = run_config(args.config, args.out, progress=_Progress(args))
    if args.json:
        _print_json({"report": str(rep["report"]), "results": {k: r.to_dict() for k, r in rep["results"].items()}})
        return
    for name in rep["results"]:
        print(f"{name}: done")
    print(f"wrote {rep['report']}")


def _cmd_config_init(args):
    from ._files import atomic_write_text
    from .studies import CONFIG_TEMPLATE

    if args.file is None:
        sys.stdout.write(CONFIG_TEMPLATE)
        return
    p = Path(args.file)
    if p.exists() and not args.force:
        raise _ParameterError("file", str(p), "exists; use --force to overwrite")
    atomic_write_text(p, CONFIG_TEMPLATE)
    print(f"wrote {p}; run it with: bogietrack run {p} --out results")


def _add_progress_flags(s):
    s.add_argument("-q", "--quiet", action="store_true", help="no progress on stderr")
    s.add_argument("-v", "--verbose", action="count", default=0,
                   help="more detail (also when stderr is not a terminal)")


def _add_excitation_flags(s):
    s.add_argument("--corrugation", action="append", metavar="WAVELENGTH,AMPLITUDE[,RAIL]",
                   help="rail corrugation (m, m; rail left|right|both), repeatable")
    s.add_argument("--polygon", action="append", metavar="ORDER,AMPLITUDE[,PHASE[,WHEEL]]",
                   help="polygonal wheel (order, m, rad, ws1/right or all), repeatable")
    s.add_argument("--roughness", action="append", metavar="SPECTRUM[,SEED[,LMIN[,LMAX]]]",
                   help="random roughness: iso3095 or a CSV of wavelength_m,level_db; seed; wavelength band (m)")


def _add_tool_commands(sub):
    """Parser entries of the commands for studies: rerun, sweep, run, config, paper."""
    s = sub.add_parser("rerun", help="re-run the analysis that wrote a result file, from the file alone")
    s.add_argument("file", help="a result file (.npz, .mat, .nc, .json, .csv)")
    s.add_argument("--save", metavar="FILE", help="write the new result (format from the suffix)")
    s.add_argument("--json", action="store_true", help="print JSON")
    s.set_defaults(func=_cmd_rerun)

    s = sub.add_parser("sweep", help="simulate over a grid of speed, track, curve, cant and excitation "
                       "amplitude (in parallel or on a Dask cluster, resumable), with the resonance map")
    s.add_argument("--out", required=True, metavar="DIR", help="output directory (a rerun resumes it)")
    s.add_argument("--v0", nargs="+", default=["30:90:13"],
                   help="speeds (m/s): numbers or START:STOP:COUNT (default 30:90:13)")
    s.add_argument("--track", nargs="+", default=["hard"], help="track preset(s) or TOML file(s)")
    s.add_argument("--bogie", default="25ANa", help="bogie preset name or TOML file (default: 25ANa)")
    s.add_argument("--curve-radius", nargs="+", help="curve radii (m) or inf (default: straight)")
    s.add_argument("--cant", nargs="+", default=["0"], help="cant values (m), default 0")
    s.add_argument("--amplitude", nargs="+", default=["1"],
                   help="factors on the excitation amplitudes (default 1)")
    _add_excitation_flags(s)
    s.add_argument("--t-end", type=float, default=0.3, help="simulated time per case (s), default 0.3")
    s.add_argument("--t-from", type=float, default=None, help="start of the evaluated window (s), default t_end/2")
    s.add_argument("--basis-fmax", type=float, default=defaults.BASIS_F_MAX,
                   help=f"upper end of the modal basis (Hz), default {defaults.BASIS_F_MAX:g}")
    s.add_argument("--hertz", default="nonlinear", choices=("nonlinear", "linear"))
    s.add_argument("--creep", default="nonlinear", choices=("nonlinear", "linear", "none"))
    s.add_argument("--no-parametric", action="store_true", help="no sleeper-passing variation (2.2)")
    s.add_argument("--no-unbalance", action="store_true", help="no wheelset unbalances")
    s.add_argument("--method", default="RK45", help="solve_ivp method (default RK45)")
    s.add_argument("--rtol", type=float, default=1e-6, help="relative tolerance (default 1e-6)")
    s.add_argument("--workers", type=int, default=1, help="worker processes on this machine (default 1)")
    s.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="run the cases on this Dask scheduler")
    s.add_argument("--no-plot", action="store_true", help="no resonance map")
    s.add_argument("--json", action="store_true", help="print JSON")
    _add_progress_flags(s)
    s.set_defaults(func=_cmd_sweep)

    s = sub.add_parser("paper", help="reproduce the paper's Figs. 2, 3, 5-12: DIR/report.html with the "
                       "paper's numbers beside the model's, and the result files")
    s.add_argument("--out", default="paper-report", metavar="DIR", help="output directory (default paper-report)")
    s.add_argument("--quick", action="store_true",
                   help="shorter simulations and a 600 Hz modal basis (about a minute instead of several)")
    s.add_argument("--level", choices=("full", "quick", "smoke"), help=argparse.SUPPRESS)
    s.add_argument("--json", action="store_true", help="print JSON")
    _add_progress_flags(s)
    s.set_defaults(func=_cmd_paper)

    s = sub.add_parser("run", help="run a study configuration (bogietrack config init writes one): results, "
                       "figures and DIR/report.html")
    s.add_argument("config", help="the study's TOML file")
    s.add_argument("--out", default="results", metavar="DIR", help="output directory (default results)")
    s.add_argument("--json", action="store_true", help="print JSON")
    _add_progress_flags(s)
    s.set_defaults(func=_cmd_run)

    s = sub.add_parser("config", help="study configurations")
    cs = s.add_subparsers(dest="config_command", metavar="init")
    s2 = cs.add_parser("init", help="write a commented starting configuration")
    s2.add_argument("file", nargs="?", help="file to write (default: print it)")
    s2.add_argument("--force", action="store_true", help="overwrite an existing file")
    s2.set_defaults(func=_cmd_config_init)


def build_parser():
    """The ``bogietrack`` argument parser with every command and option.

    Returns
    -------
    argparse.ArgumentParser
    """
    p = _Parser(prog="bogietrack", description="Medium-frequency dynamics of a railway bogie on a parametric track (every analysis takes --json).")
    p.add_argument("--version", action="version", version=f"bogietrack {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    s = sub.add_parser("presets", help="list the built-in presets")
    s.add_argument("--json", action="store_true", help="print JSON")
    s.set_defaults(func=_cmd_presets)

    s = sub.add_parser("preset", help="show a preset as TOML (copy, edit, pass back with --bogie/--track)")
    ps = s.add_subparsers(dest="preset_command", metavar="show")
    s2 = ps.add_parser("show", help="print a preset as TOML")
    s2.add_argument("name", help="preset name or TOML path")
    s2.add_argument("--kind", choices=("bogie", "track"), help="bogie or track (guessed from the name)")
    s2.set_defaults(func=_cmd_preset_show)

    s = sub.add_parser("track", help="track receptances, resonances and static stiffness (Figs. 2, 3)")
    s.add_argument("--track", default="hard", help="track preset name or TOML file (default: hard)")
    s.add_argument("--bogie", default="25ANa",
                   help="bogie preset name or TOML file; its half wheelbase b sets the cushion shift (default: 25ANa)")
    s.add_argument("--json", action="store_true", help="print JSON")
    s.add_argument("--plot", metavar="FILE", help="write the Fig. 2/3-style figure")
    s.add_argument("--save", metavar="FILE", help="write results (.json or .npz)")
    s.set_defaults(func=_cmd_track)

    s = sub.add_parser("tracks", help="compare track presets (Fig. 5): table and figure")
    s.add_argument("names", nargs="*", help="track presets or files (default: all built-in)")
    s.add_argument("--bogie", default="25ANa",
                   help="bogie preset name or TOML file; its half wheelbase b sets the cushion shift (default: 25ANa)")
    s.add_argument("--json", action="store_true", help="print JSON")
    s.add_argument("--plot", metavar="FILE", help="write the Fig. 5-style figure")
    s.add_argument("--save", metavar="FILE", help="write results (.json or .npz)")
    s.set_defaults(func=_cmd_tracks)

    s = sub.add_parser("identify-track", help="identify the cushion parameters (2.1) to the reference model and write them as <name>_reference track files (--out DIR; the built-in presets are never changed)")
    s.add_argument("names", nargs="*", help="track types (default: soft hard very_hard)")
    s.add_argument("--out", metavar="DIR", help="directory for the TOML files (default: the current directory)")
    s.add_argument("--half-wheelbase", type=float, default=1.25, help="b (m) for the couplings")
    s.add_argument("--json", action="store_true", help="print JSON")
    _add_progress_flags(s)
    s.set_defaults(func=_cmd_identify_track)
    s = sub.add_parser("modes", help="natural vibrations: bending, torsion, lateral (Sec. 3.1, Figs. 6, 7)")
    s.add_argument("--bogie", default="25ANa", help="bogie preset name or TOML file (default: 25ANa)")
    s.add_argument("--track", default=None, help="track preset name or TOML file, or 'none' (default: hard)")
    s.add_argument("--v0", type=float, default=defaults.V0,
                   help=f"train speed (m/s), default {defaults.V0}; the spin is Omega = v0 / r0")
    s.add_argument("--spin", "--omega", dest="Omega", type=float, default=None,
                   help="wheelset spin Omega (rad/s) instead of v0 / r0 (0 by default with --wheelset-only)")
    s.add_argument("--bending-fmax", "--fmax", dest="bending_fmax", type=float, default=defaults.BENDING_F_MAX,
                   help=f"upper end of the bending modes (Hz), default {defaults.BENDING_F_MAX:g}")
    s.add_argument("--torsion-fmax", type=float, default=defaults.TORSION_F_MAX,
                   help=f"upper end of the torsion modes (Hz), default {defaults.TORSION_F_MAX:g}")
    s.add_argument("--campbell", type=int, metavar="N", default=0,
                   help="add a Campbell diagram with N spins (2-101, ~4 s each) in 0-250 rad/s (11 with --plot)")
    s.add_argument("--workers", type=int, default=None, metavar="N",
                   help="processes for the Campbell diagram (-1: every core; default: this process)")
    s.add_argument("--wheelset-only", action="store_true", help="a single wheelset on its own")
    s.add_argument("--free", action="store_true", help="with --wheelset-only: free-free")
    s.add_argument("--springs", type=float, nargs=2, metavar=("KZ", "KX"),
                   help="with --wheelset-only: ground springs per axle box (N/m); default the primary suspension")
    s.add_argument("--json", action="store_true", help="print JSON")
    s.add_argument("--plot", metavar="DIR", help="write the Fig. 6/7-style figures and the Campbell diagram")
    s.add_argument("--save", metavar="FILE", help="write results (.json or .npz)")
    _add_progress_flags(s)
    s.set_defaults(func=_cmd_modes)

    s = sub.add_parser("frf", help="frequency response to a wheel-rail force pair (3.14)-(3.17), Fig. 8")
    s.add_argument("--bogie", default="25ANa", help="bogie preset name or TOML file (default: 25ANa)")
    s.add_argument("--track", nargs="+", default=None, help="track preset(s) or TOML file(s) (default: hard)")
    s.add_argument("--v0", type=float, default=defaults.V0, help=f"train speed (m/s), default {defaults.V0}")
    s.add_argument("--wheel", default=defaults.FRF_WHEEL, help="excited wheel: " + ", ".join(defaults.WHEELS) + f" (default {defaults.FRF_WHEEL})")
    s.add_argument("--fmin", type=float, default=defaults.FRF_F_MIN, help="first frequency of the FRF (Hz)")
    s.add_argument("--fmax", type=float, default=defaults.FRF_F_MAX, help="last frequency of the FRF (Hz)")
    s.add_argument("--df", type=float, default=defaults.FRF_DF, help="frequency step (Hz)")
    s.add_argument("--basis-fmax", type=float, default=defaults.BASIS_F_MAX,
                   help=f"upper end of the modal basis (Hz), default {defaults.BASIS_F_MAX:g}")
    s.add_argument("--output", default=None, help="with --plot: wheel (default), rail, relative or contact_force")
    s.add_argument("--log-f", action=argparse.BooleanOptionalAction, default=None,
                   help="with --plot: logarithmic frequency axis (default), --no-log-f for a linear one as in Fig. 8")
    s.add_argument("--json", action="store_true", help="print JSON (peaks and info)")
    s.add_argument("--arrays", action="store_true", help="with --json: also the frequency and |alpha| arrays")
    s.add_argument("--plot", metavar="FILE", help="write the Fig. 8-style figure")
    s.add_argument("--save", metavar="FILE", help="write results (.json or .npz; one track)")
    s.set_defaults(func=_cmd_frf)

    s = sub.add_parser("simulate", help="nonlinear forced vibration, modal equations (3.13), Figs. 9-12")
    s.add_argument("--bogie", default="25ANa", help="bogie preset name or TOML file (default: 25ANa)")
    s.add_argument("--track", default="hard", help="track preset name or TOML file (default: hard)")
    s.add_argument("--v0", type=float, default=defaults.V0,
                   help=f"train speed (m/s), default {defaults.V0} (Fig. 10: 75.6)")
    s.add_argument("--t-end", type=float, default=defaults.T_END,
                   help=f"simulated time (s), default {defaults.T_END:g}")
    s.add_argument("--basis-fmax", type=float, default=defaults.BASIS_F_MAX,
                   help=f"upper end of the modal basis (Hz), default {defaults.BASIS_F_MAX:g}")
    s.add_argument("--hertz", default="nonlinear", choices=("nonlinear", "linear"))
    s.add_argument("--creep", default="nonlinear", choices=("nonlinear", "linear", "none"))
    s.add_argument("--curve-radius", type=float, default=None,
                   help="curve radius R0 (m), > 0 left turn, < 0 right turn; default straight")
    s.add_argument("--cant", type=float, default=0.0, help="superelevation of the outer rail (m)")
    s.add_argument("--no-parametric", action="store_true", help="no sleeper-passing variation (2.2)")
    s.add_argument("--no-unbalance", action="store_true", help="no wheelset unbalances")
    s.add_argument("--no-lateral", action="store_true",
                   help="vertical-longitudinal-torsional model only (no lateral subsystem, spin, flange)")
    s.add_argument("--kinematic-coupling", action="store_true",
                   help="add the wheelset yaw and the rolling-radius difference to the creepages")
    _add_excitation_flags(s)
    s.add_argument("--method", default="RK45", help="solve_ivp method (default RK45)")
    s.add_argument("--rtol", type=float, default=1e-6, help="relative tolerance (default 1e-6)")
    s.add_argument("--json", action="store_true", help="print JSON (summary)")
    s.add_argument("--plot", metavar="FILE", help="write the Fig. 9-12-style figure (the whole run, or the "
                   "window --t-from/--t-to)")
    s.add_argument("--t-from", type=float, default=None, metavar="T",
                   help="with --plot: start of the plotted window (s), default 0")
    s.add_argument("--t-to", type=float, default=None, metavar="T",
                   help="with --plot: end of the plotted window (s), default --t-end")
    s.add_argument("--save", metavar="FILE", help="write results (.json summary or .npz time histories)")
    _add_progress_flags(s)
    s.set_defaults(func=_cmd_simulate)

    s = sub.add_parser("identify-bogie", help="identify the bogie numbers from the paper's f1-f12 and write them into a copy of the preset (--out FILE; the built-in preset is never changed)")
    s.add_argument("--bogie", default="25ANa", help="bogie preset (default: 25ANa)")
    s.add_argument("--track", default="hard", help="track preset of the targets (default: hard)")
    s.add_argument("--spin", "--omega", dest="Omega", type=float, default=defaults.PAPER_SPIN,
                   help=f"wheelset spin of the paper's f1-f12 (rad/s), default {defaults.PAPER_SPIN}")
    s.add_argument("--max-nfev", type=int, default=60, help="least-squares evaluations (default 60)")
    s.add_argument("--out", metavar="FILE", help="preset file to write (default: ./bogie-NAME.toml, a copy of the preset)")
    s.add_argument("--table", metavar="FILE", help="write the residual table (markdown), e.g. docs/bogie-identification.md")
    s.add_argument("--dry-run", action="store_true", help="write no preset file")
    s.add_argument("--json", action="store_true", help="print JSON")
    _add_progress_flags(s)
    s.set_defaults(func=_cmd_identify_bogie)
    _add_tool_commands(sub)
    return p


def main(argv=None):
    """Entry point of the ``bogietrack`` command.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        Exit status: 0 on success, 2 on a ParameterError or a usage error.
    """
    import warnings

    with warnings.catch_warnings():  # restores the warning display on return
        warnings.showwarning = _one_line_warning
        return _main(argv)


def _one_line_warning(message, category, filename, lineno, file=None, line=None):
    text = " ".join(str(message).split())
    print(f"bogietrack: warning: {category.__name__}: {text}", file=sys.stderr if file is None else file)


def _main(argv):
    from ._interrupt import Interrupts

    interrupts = Interrupts()
    try:
        with interrupts:
            return _run(argv, interrupts)
    except KeyboardInterrupt:  # Ctrl-C while the handler is restored
        return 130


def _run(argv, interrupts):
    from ._threads import limit_blas

    try:
        parser = build_parser()
        argv = sys.argv[1:] if argv is None else list(argv)
        try:
            args = parser.parse_args(argv)
        except SystemExit as exc:  # --help, --version, or a one-line usage error
            return exc.code if isinstance(exc.code, int) else 2
        if not getattr(args, "func", None):
            parser.print_help()
            return 2
        _refuse_repeated(parser, argv)
        _check_args(args)
        args.interrupts = interrupts
        with limit_blas():
            args.func(args)
        interrupts.check()     # a Ctrl-C that compiled code swallowed during the work
    except _ParameterError as exc:
        print(f"bogietrack: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:  # Ctrl-C: quietly; files are written atomically, none is left half-written
        return 130
    except BrokenPipeError:  # output piped into e.g. `head`
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except _SimulationFailed as exc:
        print(f"bogietrack: simulation failed: {exc}", file=sys.stderr)
        return 1
    except Exception as exc:  # a defect: one line, never a traceback
        msg = " ".join(str(exc).split())
        print(f"bogietrack: internal error: {type(exc).__name__}: {msg} (please report this command line)",
              file=sys.stderr)
        return 1
    return 0


class _SimulationFailed(Exception):
    """The integration stopped early; the partial results were written, marked failed."""


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
