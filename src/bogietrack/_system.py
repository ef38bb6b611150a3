"""The assembled bogie-track system and its analyses.

``System(bogie, track, v0)`` holds the parameters (immutable after
construction) and builds each model part once, when an analysis first needs it
(the bogie model, the track model, the modal model of (3.10)-(3.13) per basis).
Every analysis is a method returning a result object of
:mod:`bogietrack.results` (``to_dict()``, ``save()``, ``plot()``, and
:func:`bogietrack.load` to read it back).  The command line goes through it.
"""

from __future__ import annotations


import numpy as np

from . import defaults
from ._threads import limited
from ._validation import (ParameterError, check_bool, check_choice, check_curve, check_freqs,
                          check_number, check_options, check_parameters, check_progress, check_run)
from .params import Bogie, Track

__all__ = ["System"]

#: Keyword options of :class:`bogietrack.analysis.Simulation`.
_SIMULATION_OPTIONS = ("hertz", "creep", "parametric", "unbalance", "roughness", "force", "creep_law", "lateral",
                       "kinematic_coupling", "curve_radius", "cant")


class System:
    """The bogie-track system of the paper.

    Parameters
    ----------
    bogie : Bogie
        ``bogietrack.presets.bogie(name)``.
    track : Track or None
        ``bogietrack.presets.track(name)``; ``None`` for the bogie alone (only
        :meth:`modes` and :meth:`wheelset_modes` need no track).
    v0 : float, optional
        Train speed (m/s), default :data:`bogietrack.defaults.V0`.
    Omega : float, optional
        Wheelset spin (rad/s); default rolling without slip, ``v0 / r0``.

    Examples
    --------
    >>> import bogietrack as bt
    >>> sys = bt.System(bt.presets.bogie("25ANa"), bt.presets.track("hard"))
    >>> res = sys.track_receptance()
    >>> round(res.static_stiffness_vertical_n_per_m / 1e8, 2)
    2.03
    """

    __slots__ = ("_bogie", "_track", "_v0", "_Omega", "_cache", "builds")

    def __init__(self, bogie: Bogie, track: Track, v0: float = defaults.V0, *, Omega=None):
        if not isinstance(bogie, Bogie):
            raise ParameterError("bogie", type(bogie).__name__, "must be a bogietrack Bogie "
                                 "(bogietrack.presets.bogie(name))")
        if track is not None and not isinstance(track, Track):
            raise ParameterError("track", type(track).__name__, "must be a bogietrack Track "
                                 "(bogietrack.presets.track(name)) or None")
        # every number within its allowed and plausible range (also for objects built in Python)
        check_parameters(bogie, "bogie")
        if track is not None:
            check_parameters(track, "track")
        object.__setattr__(self, "_bogie", bogie)
        object.__setattr__(self, "_track", track)
        object.__setattr__(self, "_v0", check_number("v0", v0, low=0.0, low_open=True, high=120.0, scalar=True))
        spin = self._v0 / bogie.wheel.radius if Omega is None else \
            check_number("Omega", Omega, low=-1e4, high=1e4, scalar=True)
        object.__setattr__(self, "_Omega", spin)
        object.__setattr__(self, "_cache", {})
        #: Number of times each expensive part was built (``{"modal_model": n, ...}``).
        object.__setattr__(self, "builds", {})

    def __setattr__(self, name, value):
        raise AttributeError(f"System parameters are immutable; make a new System to change {name!r}")

    def __repr__(self):
        return (f"System(bogie={self._bogie.name!r}, track={getattr(self._track, 'name', None)!r}, v0={self._v0!r}, "
                f"Omega={self._Omega!r})")

    # ------------------------------------------------------------------ parameters
    @property
    def bogie(self) -> Bogie:
        """The bogie parameters."""
        return self._bogie

    @property
    def track(self) -> Track:
        """The track parameters."""
        return self._track

    @property
    def v0(self) -> float:
        """Train speed (m/s)."""
        return self._v0

    @property
    def Omega(self) -> float:
        """Wheelset spin Omega (rad/s), ``v0 / r0`` unless given."""
        return self._Omega

    def meta(self, **settings):
        """Package version, full parameter set and run settings for a result file.

        Parameters
        ----------
        **settings
            The analysis settings to record.

        Returns
        -------
        dict
        """
        from . import __version__, presets

        trk = self._track
        return {"bogietrack_version": __version__, "bogie": self._bogie.name,
                "track": None if trk is None else trk.name,
                "v0_m_per_s": self._v0, "Omega_rad_per_s": self._Omega,
                "parameters": {"bogie": presets.dumps(self._bogie),
                               "track": None if trk is None else presets.dumps(trk)},
                "settings": settings}

    def _need_track(self, analysis):
        if self._track is None:
            raise ParameterError("track", None, f"{analysis} needs a track (System(bogie, track))")

    # ------------------------------------------------------------------ model parts (cached)
    def _cached(self, key, build):
        if key not in self._cache:
            self._cache[key] = build()
            self.builds[key[0]] = self.builds.get(key[0], 0) + 1
        return self._cache[key]

    def bogie_model(self):
        """The bogie on the mean track, (3.4), (3.5), (3.9) (built once).

        Returns
        -------
        bogietrack.bogie.BogieModel
        """
        from .bogie import BogieModel

        return self._cached(("bogie_model",), lambda: BogieModel(self._bogie, self._track))

    def track_model(self):
        """The 26-DOF parametric track of (2.2) at this speed (built once).

        Returns
        -------
        bogietrack.track.TrackModel
        """
        from .track import TrackModel

        self._need_track("the track model")
        return self._cached(("track_model",), lambda: TrackModel(
            self._track, half_wheelbase=self._bogie.frame.half_wheelbase, v0=self._v0))

    @limited
    def modal_model(self, basis_f_max=defaults.BASIS_F_MAX, creep=True):
        """Linear modal equations (3.10)-(3.13) of the bogie on this track (built once per basis).

        Parameters
        ----------
        basis_f_max : float
            Modal basis: all bending and torsion modes below ``basis_f_max`` (Hz),
            default :data:`bogietrack.defaults.BASIS_F_MAX`.
        creep : bool
            Include the linearised longitudinal creep damping.

        Returns
        -------
        bogietrack.analysis.ModalModel
        """
        from .analysis import ModalModel

        self._need_track("the modal model")
        fb = check_number("basis_f_max", basis_f_max, low=1.0, high=5000.0, scalar=True)
        creep = check_bool("creep", creep)
        return self._cached(("modal_model", fb, creep), lambda: ModalModel(
            self._bogie, self._track, v0=self._v0, basis_f_max=fb, Omega=self._Omega, creep=creep))

    # ------------------------------------------------------------------ analyses
    @limited
    def track_receptance(self, freqs=None, with_reference=True):
        """Track receptances under a wheel, cushion against reference (Figs. 2, 3).

        Parameters
        ----------
        freqs : array_like, optional
            Frequencies in Hz (0-1300), default
            :data:`bogietrack.analysis.DEFAULT_FREQS`.
        with_reference : bool
            Also compute the reference model.

        Returns
        -------
        bogietrack.results.TrackResult
        """
        from .analysis import track_result

        self._need_track("track_receptance")
        with_reference = check_bool("with_reference", with_reference)
        if freqs is not None:
            freqs = check_freqs(freqs)
        res = track_result(self._track, self._bogie.frame.half_wheelbase, freqs, with_reference)
        res.meta = self.meta(analysis="track_receptance", with_reference=with_reference,
                             freqs_hz=None if freqs is None else np.asarray(freqs, dtype=float).tolist())
        return res

    @limited
    def modes(self, bending_f_max=defaults.BENDING_F_MAX, torsion_f_max=defaults.TORSION_F_MAX,
              campbell=None, workers=None, progress=None):
        """Natural vibrations of the bogie on this track, Sec. 3.1 and 4.1 (Figs. 6, 7).

        Bending modes of the two wheelsets coupled through the mean vertical track
        and the frame ((3.4), (3.5), (3.9)) at the spin :attr:`Omega`, torsion
        ((3.4)_3, _8, _11), the lateral problems (3.6)_1, (3.6)_2 and optionally a
        Campbell diagram; every bending mode with its recognised character.

        Parameters
        ----------
        bending_f_max : float
            Bending range (Hz).
        torsion_f_max : float
            Torsion range (Hz).
        campbell : sequence of float, optional
            Spin values (rad/s) for the Campbell diagram.
        workers : int, optional
            Processes for the Campbell diagram (``-1``: every core; default this
            process); the numbers do not depend on it.
        progress : callable, optional
            ``progress(event)`` after each part and each Campbell spin, see
            :func:`bogietrack.analysis.modes_result`.

        Returns
        -------
        bogietrack.results.ModesResult
        """
        from .analysis import modes_result

        fb = check_number("bending_f_max", bending_f_max, low=1.0, high=2000.0, scalar=True)
        ft = check_number("torsion_f_max", torsion_f_max, low=1.0, high=5000.0, scalar=True)
        check_progress(progress)
        cd = None
        if campbell is not None:
            cd = np.atleast_1d(check_number("campbell", campbell, low=0.0, high=1e4))
            if cd.ndim != 1 or not 1 <= cd.size <= 201:  # each spin costs a bogie eigen-solve (~4 s)
                raise ParameterError("campbell", f"{cd.size} spins", "1 to 201 spin values (rad/s)")
        res = modes_result(self._bogie, self._track, Omega=self._Omega, f_max=fb, torsion_f_max=ft,
                           campbell=cd, model=self.bogie_model(), workers=workers, progress=progress)
        res.meta = self.meta(analysis="modes", bending_f_max_hz=fb, torsion_f_max_hz=ft,
                             campbell_rad_per_s=None if cd is None else cd.tolist())
        return res

    @limited
    def wheelset_modes(self, bending_f_max=defaults.BENDING_F_MAX, free=True, springs=None,
                       torsion_f_max=defaults.TORSION_F_MAX):
        """Natural vibrations of one wheelset on its own, free-free or on a rig's springs.

        Parameters
        ----------
        bending_f_max : float
            Bending range (Hz).
        free : bool
            Free-free (hammer test); otherwise on ground springs at the axle boxes.
        springs : (float, float), optional
            Vertical and longitudinal rig stiffness per axle box (N/m); default the
            primary suspension.
        torsion_f_max : float
            Torsion range (Hz).

        Returns
        -------
        bogietrack.results.WheelsetModesResult
        """
        from .bogie import single_wheelset_modes
        from .results import WheelsetModesResult

        fb = check_number("bending_f_max", bending_f_max, low=1.0, high=2000.0, scalar=True)
        ft = check_number("torsion_f_max", torsion_f_max, low=1.0, high=5000.0, scalar=True)
        free = check_bool("free", free)
        if springs is not None and (free or len(springs) != 2):
            raise ParameterError("springs", springs, "two stiffnesses (kz, kx) and only with free=False")
        d = single_wheelset_modes(self._bogie, fb, Omega=self._Omega, free=free, springs=springs,
                                  torsion_f_max=ft)
        return WheelsetModesResult(self._bogie.name, d, self.meta(
            analysis="wheelset_modes", bending_f_max_hz=fb, torsion_f_max_hz=ft, free=free,
            springs=None if springs is None else [float(x) for x in springs]))

    @limited
    def frf(self, freqs=None, wheel=defaults.FRF_WHEEL, basis_f_max=defaults.BASIS_F_MAX, residual=True,
            formula="complex", **unknown):
        """Frequency response to a unit vertical wheel-rail force pair, (3.14)-(3.17), Fig. 8.

        Parameters
        ----------
        freqs : array_like, optional
            Frequencies (Hz), default 1-1300 Hz every 1 Hz.
        wheel : str
            Excited wheel, one of :data:`bogietrack.defaults.WHEELS`; default the
            right wheel of the leading wheelset.
        basis_f_max : float
            Modal basis limit (Hz), see :meth:`modal_model`.
        residual : bool
            Add the static residual of the truncated modes.
        formula : str
            ``"complex"`` or ``"paper"`` (also (3.17) as printed).
        **unknown
            Refused with a :class:`ParameterError` naming the option.

        Returns
        -------
        bogietrack.results.FRFResult

        Raises
        ------
        ParameterError
            Also if the modal basis ends below the highest frequency asked
            (``basis_f_max < max(freqs)``): the truncated modes would be missing
            from the band.
        """
        from .analysis import frf

        check_options("System.frf", unknown, ("freqs", "wheel", "basis_f_max", "residual", "formula"))
        if wheel not in defaults.WHEELS:
            raise ParameterError("wheel", wheel, f"one of {', '.join(defaults.WHEELS)}")
        check_choice("formula", formula, ("complex", "paper"))
        residual = check_bool("residual", residual)
        if freqs is not None:
            # > 0: the rigid rotation of the wheelsets has no static receptance (0 Hz is singular)
            freqs = check_freqs(freqs, positive=True)
            if freqs.size > 1_000_000:
                raise ParameterError("freqs", f"{freqs.size} frequencies", "at most 1000000")
        f_top = defaults.FRF_F_MAX if freqs is None else float(freqs.max())
        fb = check_number("basis_f_max", basis_f_max, low=1.0, high=5000.0, scalar=True)
        if fb < f_top:
            raise ParameterError("basis_f_max", fb, f"the modal basis must cover the band asked: allowed "
                                 f"[{f_top:g}, 5000] Hz for frequencies up to {f_top:g} Hz")
        res = frf(self.modal_model(basis_f_max), freqs=freqs, wheel=wheel, residual=residual,
                  formula=formula)
        res.meta = self.meta(analysis="frf", wheel=wheel, basis_f_max_hz=float(basis_f_max),
                             residual=bool(residual), formula=formula,
                             freqs_hz=None if freqs is None else res.freqs.tolist())
        return res

    def simulation(self, basis_f_max=defaults.BASIS_F_MAX, **options):
        """Nonlinear forced vibration of (3.13), Sec. 4.2 (Figs. 9-12).

        Parameters
        ----------
        basis_f_max : float
            Modal basis limit (Hz), see :meth:`modal_model`.
        **options
            Passed to :class:`bogietrack.analysis.Simulation` (``hertz``, ``creep``,
            ``parametric``, ``unbalance``, ``roughness``, ``force``, ``creep_law``,
            ``curve_radius``, ``cant``).

        Returns
        -------
        bogietrack.analysis.Simulation
            ``.run(t_end)`` returns a :class:`bogietrack.results.SimulationResult`.
        """
        from .analysis import Simulation

        check_options("System.simulation", options, _SIMULATION_OPTIONS)
        return Simulation(self.modal_model(basis_f_max), **options)

    @limited
    def simulate(self, t_end=defaults.T_END, basis_f_max=defaults.BASIS_F_MAX, run=None, progress=None,
                 **options):
        """Run the simulation of :meth:`simulation` from the static state to ``t_end`` (s).

        Parameters
        ----------
        t_end : float
            End time (s).
        basis_f_max : float
            Modal basis limit (Hz).
        run : dict, optional
            Options of :meth:`bogietrack.analysis.Simulation.run` (``method``, ``rtol``,
            ``n_out``, ``max_step``).
        progress : callable, optional
            ``progress(event)`` during the integration, see
            :meth:`bogietrack.analysis.Simulation.run` (not a setting of the run:
            not recorded in the result).
        **options
            Model switches, see :meth:`simulation`.

        Returns
        -------
        bogietrack.results.SimulationResult
        """
        if run is not None and not isinstance(run, dict):
            raise ParameterError("run", run, "a dict of run options (method, rtol, n_out, max_step)")
        check_options("Simulation.run (run=)", run or {}, ("method", "rtol", "atol", "n_out", "max_step"))
        check_options("System.simulation", options, _SIMULATION_OPTIONS)
        # the cheap checks before the modal model is built
        check_run(t_end, **(run or {}))
        check_progress(progress)
        self._need_track("simulate")
        check_number("basis_f_max", basis_f_max, low=1.0, high=5000.0, scalar=True)
        check_curve(options.get("curve_radius", float("inf")), options.get("cant", 0.0), self._v0,
                    self._track.rail_spacing, self._bogie.cg_height)
        for name, allowed in (("hertz", ("nonlinear", "linear")), ("creep", ("nonlinear", "linear", "none")),
                              ("creep_law", ("strip", "polach", "she"))):
            if name in options:
                check_choice(name, options[name], allowed)
        for name in ("parametric", "unbalance"):
            if name in options:
                check_bool(name, options[name])
        res = self.simulation(basis_f_max=basis_f_max, **options).run(t_end, progress=progress, **(run or {}))
        # a described input (e.g. bogietrack.analysis.RoughnessInput) is recorded by its
        # description, so that bogietrack.rerun can rebuild it
        opts = {k: (v if isinstance(v, (int, float, str, bool, type(None))) else
                    v.to_dict() if callable(getattr(v, "to_dict", None)) else repr(v))
                for k, v in options.items()}
        res.meta = self.meta(analysis="simulation", t_end_s=float(t_end), basis_f_max_hz=float(basis_f_max),
                             run=dict(run or {}), options=opts, run_defaults=_run_defaults())
        return res


def _run_defaults():
    """The defaults of ``Simulation.run`` that a run without them used (for the record)."""
    import inspect

    from .analysis import Simulation

    return {k: p.default for k, p in inspect.signature(Simulation.run).parameters.items()
            if p.kind is p.KEYWORD_ONLY and isinstance(p.default, (int, float, str, type(None)))
            and k != "progress"}
