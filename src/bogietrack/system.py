"""The assembled bogie-track system and its analyses.

``System(bogie, track)`` holds the parameters and the model parts; each
analysis is a method returning a result object (``.to_dict()``, ``.save()``,
``.plot()``).  Analyses available so far: the track receptances of Sec. 2
(:meth:`System.track_receptance`) and the natural vibrations of Sec. 3.1
(:meth:`System.modes`).
"""

from __future__ import annotations

import numpy as np

from . import reference
from .errors import ParameterError, check_number
from .params import Bogie, Track
from .results import TrackResult
from .threads import limited
from .track import TrackModel

__all__ = ["System", "track_result", "DEFAULT_FREQS"]

#: Default frequency grid of the receptance analyses (Hz).
DEFAULT_FREQS = np.linspace(2.0, 1300.0, 650)
_DIRS = ("vertical", "lateral")
_POS = ("over_sleeper", "between_sleepers")


def _peaks(freqs, alpha, natural):
    """Resonances of a cushion receptance by the reference's peak rule.

    The peaks of ``|alpha|`` (prominence > 1) are the resonances.  When there
    are fewer peaks than modes, each peak is assigned to the nearest natural
    frequency (log distance) and a mode left without a peak is reported at its
    natural frequency with the prominence there (<= 1), like the reference does
    for the pinned-pinned mode over a sleeper.
    """
    found_f, found_p = reference.find_peaks_resonances(freqs, alpha, n=len(natural))
    keep = [i for i in range(len(found_f)) if found_p[i] > 1.0]
    found_f = [float(found_f[i]) for i in keep]
    found_p = [float(found_p[i]) for i in keep]
    if len(found_f) >= len(natural):
        return found_f[:len(natural)], found_p[:len(natural)]
    out_f = [float(f) for f in natural]
    out_p = [float(reference.peak_prominence(freqs, alpha, f)) for f in natural]
    free = list(range(len(natural)))
    for f, p in zip(found_f, found_p):
        j = min(free, key=lambda m: abs(np.log(f / natural[m])))
        free.remove(j)
        out_f[j], out_p[j] = f, p
    order = np.argsort(out_f)
    return [out_f[i] for i in order], [out_p[i] for i in order]


def _modal_energies(freqs, cush, ref, rres, rprom):
    """Eigenenergies (2.1) of each reference peak, cushion vs reference, same estimator."""
    from .identify import peak_modal_energies

    out = {}
    for di in _DIRS:
        out[di] = {}
        for p in _POS:
            rows = []
            for m, (f, pr) in enumerate(zip(rres[di][p], rprom[di][p])):
                if pr <= 1.0:
                    continue
                try:
                    c = peak_modal_energies(freqs, cush[di][p], f)
                    r = peak_modal_energies(freqs, ref[di][p], f)
                except ParameterError:  # too few samples in the band
                    continue
                rows.append({"mode": m + 1, "f_hz": f,
                             "kinetic_cushion": c["kinetic"], "kinetic_reference": r["kinetic"],
                             "dissipation_cushion": c["dissipation"],
                             "dissipation_reference": r["dissipation"],
                             "fit_rms_cushion": c["rms"], "fit_rms_reference": r["rms"]})
            out[di][p] = rows
    return out


def track_result(track: Track, half_wheelbase=1.25, freqs=None, with_reference=True):
    """Receptances, resonances and static stiffness of a track (Figs. 2, 3).

    Parameters
    ----------
    track : Track
    half_wheelbase : float
        b (m), only for the cushion shift of (2.2).
    freqs : array_like, optional
        Frequencies (Hz), default :data:`DEFAULT_FREQS`.
    with_reference : bool
        Also compute the reference model (UIC60 Timoshenko rail on discrete
        supports) from ``track.rail`` and ``track.support``.

    Returns
    -------
    TrackResult
    """
    freqs = DEFAULT_FREQS if freqs is None else check_number("freqs", freqs, low=0.0, high=1300.0)
    freqs = np.atleast_1d(freqs)
    tm = TrackModel(track, half_wheelbase=half_wheelbase)
    cush, ref, res, rres, prom, rprom, roll = {}, {}, {}, {}, {}, {}, {}
    natural = {}
    for di in _DIRS:
        cush[di], ref[di], res[di], prom[di], roll[di], natural[di] = {}, {}, {}, {}, {}, {}
        if with_reference:
            rr = reference.resonances(track.rail, track.support, track.sleeper_spacing, direction=di)
            rres[di] = {p: list(map(float, rr[p])) for p in _POS}
            rprom[di] = {p: list(map(float, rr["prominence"][p])) for p in _POS}
        for p in _POS:
            a = tm.receptance(freqs, di, p, cushions="one", lock_roll=True)
            cush[di][p] = a
            if di == "lateral":
                roll[di][p] = tm.receptance(freqs, di, p, cushions="one", lock_roll=False)
            fn = tm.symmetric_modes(di, p, lock_roll=True)["f_hz"]
            natural[di][p] = fn.tolist()
            res[di][p], prom[di][p] = _peaks(freqs, a, fn[:3])
            if with_reference:
                ref[di][p] = reference.receptance(track.rail, track.support, track.sleeper_spacing,
                                                  freqs, direction=di, position=p)
    extra = {
        "natural_frequencies_hz": natural,
        "roll_natural_frequency_hz": {p: float(tm.symmetric_modes("lateral", p, lock_roll=False)["f_hz"].max())
                                      for p in _POS},
        "static_stiffness_over_sleeper_n_per_m": {di: tm.static_stiffness(di, "over_sleeper", lock_roll=True)
                                                  for di in _DIRS},
        "static_stiffness_between_sleepers_n_per_m": {di: tm.static_stiffness(di, "between_sleepers",
                                                                              lock_roll=True) for di in _DIRS},
        "static_stiffness_lateral_with_roll_n_per_m": tm.static_stiffness("lateral", "mean"),
        "nominal_static_stiffness_n_per_m": track.nominal_static_stiffness,
    }
    if with_reference:
        extra["modal_energies"] = _modal_energies(freqs, cush, ref, rres, rprom)
    if with_reference:
        extra["reference_static_stiffness_n_per_m"] = {
            di: {p: reference.static_stiffness(track.rail, track.support, track.sleeper_spacing,
                                               direction=di, position=p) for p in _POS} for di in _DIRS}
    out = TrackResult(name=track.name, freqs=freqs, cushion=cush, reference=ref if with_reference else None,
                      resonances_hz=res, reference_resonances_hz=rres if with_reference else None,
                      prominence=prom, reference_prominence=rprom if with_reference else None,
                      static_stiffness_vertical_n_per_m=tm.static_stiffness("vertical", "mean"),
                      static_stiffness_lateral_n_per_m=tm.static_stiffness("lateral", "mean", lock_roll=True),
                      extra=extra, lateral_with_roll=roll["lateral"])
    return out


class System:
    """The bogie-track system of the paper.

    Parameters
    ----------
    bogie : Bogie
        ``bogietrack.presets.bogie(name)``.
    track : Track
        ``bogietrack.presets.track(name)``.
    v0 : float, optional
        Train speed (m/s); default: the design speed of 200 km/h rounded as in
        the paper (55.6 m/s).

    Examples
    --------
    >>> import bogietrack as bt
    >>> sys = bt.System(bt.presets.bogie("25ANa"), bt.presets.track("hard"))
    >>> res = sys.track_receptance()
    >>> round(res.static_stiffness_vertical_n_per_m / 1e8, 2)
    2.03
    """

    def __init__(self, bogie: Bogie, track: Track, v0: float = 55.6):
        if not isinstance(bogie, Bogie):
            raise ParameterError("bogie", type(bogie).__name__, "must be a bogietrack Bogie "
                                 "(bogietrack.presets.bogie(name))")
        if not isinstance(track, Track):
            raise ParameterError("track", type(track).__name__, "must be a bogietrack Track "
                                 "(bogietrack.presets.track(name))")
        self.bogie = bogie
        self.track = track
        self.v0 = check_number("v0", v0, low=0.0, low_open=True, high=120.0)
        self.track_model = TrackModel(track, half_wheelbase=bogie.frame.half_wheelbase, v0=self.v0)

    @property
    def omega(self) -> float:
        """Wheelset rotational speed Omega = v0 / r0 (rad/s)."""
        return self.v0 / self.bogie.wheel.radius

    def track_receptance(self, freqs=None, with_reference=True) -> TrackResult:
        """Track receptances under a wheel, cushion against reference (Figs. 2, 3).

        Parameters
        ----------
        freqs : array_like, optional
            Frequencies in Hz (0-1300).
        with_reference : bool
            Also compute the reference model.

        Returns
        -------
        TrackResult
        """
        return track_result(self.track, self.bogie.frame.half_wheelbase, freqs, with_reference)

    @limited
    def modes(self, f_max=250.0, Omega=None, torsion_f_max=1300.0, campbell=None):
        """Natural vibrations of the bogie on this track, Sec. 3.1 and 4.1 (Figs. 6, 7).

        Bending modes of the two wheelsets coupled through the mean vertical track
        and the frame ((3.4), (3.5), (3.9)), torsion ((3.4)_3, _8, _11), the lateral
        problems (3.6)_1, (3.6)_2 and optionally a Campbell diagram; every bending
        mode with its recognised character.

        Parameters
        ----------
        f_max : float
            Bending range (Hz).
        Omega : float, optional
            Wheelset spin (rad/s); default :attr:`omega` (v0 / r0).
        torsion_f_max : float
            Torsion range (Hz).
        campbell : sequence of float, optional
            Spin values (rad/s) for the Campbell diagram.

        Returns
        -------
        bogietrack.plots_modes.ModesResult
            ``.to_dict()``, ``.save(path)`` (.json/.npz), ``.plot(path_or_dir)``.
        """
        from .plots_modes import modes_result

        Om = self.omega if Omega is None else Omega
        return modes_result(self.bogie, self.track, Omega=Om, f_max=f_max, torsion_f_max=torsion_f_max,
                            campbell=campbell)

    @limited
    def modal_model(self, f_max=2000.0, Omega=None, creep=True):
        """Linear modal equations (3.13) of the bogie on this track.

        Parameters
        ----------
        f_max : float
            Modal basis: all bending and torsion modes below ``f_max`` (Hz).
            The default 2000 Hz keeps the rail-on-pad modes at 1.3-1.8 kHz that
            the 0-1300 Hz response needs (docs/model.md, "Modal basis").
        Omega : float, optional
            Spin (rad/s), default :attr:`omega`.
        creep : bool
            Include the linearised longitudinal creep damping.

        Returns
        -------
        bogietrack.modal.ModalModel
        """
        from .modal import ModalModel

        return ModalModel(self.bogie, self.track, v0=self.v0, f_max=f_max, Omega=Omega, creep=creep)

    @limited
    def frf(self, freqs=None, wheel="ws1/wheel1", f_max=2000.0, residual=True, formula="complex"):
        """Frequency response to a unit vertical wheel-rail force pair, (3.14)-(3.17), Fig. 8.

        Parameters
        ----------
        freqs : array_like, optional
            Frequencies (Hz), default 1-1300 Hz every 1 Hz.
        wheel : str
            Excited wheel, ``"ws1/wheel1"`` (leading wheelset, right) by default.
        f_max : float
            Modal basis limit (Hz), see :meth:`modal_model`.
        residual : bool
            Add the static residual of the truncated modes.
        formula : str
            ``"complex"`` or ``"paper"`` (also (3.17) as printed).

        Returns
        -------
        bogietrack.frf.FRFResult
            ``.to_dict()``, ``.save(path)``, ``.plot(path)``.
        """
        from .frf import frf

        return frf(self.modal_model(f_max=f_max), freqs=freqs, wheel=wheel, residual=residual,
                   formula=formula)

    def simulation(self, f_max=2000.0, **options):
        """Nonlinear forced vibration of (3.13), Sec. 4.3 (Figs. 9, 10; curves: Figs. 11, 12 in part).

        Parameters
        ----------
        f_max : float
            Modal basis limit (Hz), see :meth:`modal_model`.
        **options
            Passed to :class:`bogietrack.simulate.Simulation` (``hertz``, ``creep``,
            ``parametric``, ``unbalance``, ``roughness``, ``force``, ``creep_law``,
            ``curve_radius``, ``cant``).

        Returns
        -------
        bogietrack.simulate.Simulation
            ``.run(t_end)`` returns a :class:`bogietrack.simulation_result.SimulationResult`.
        """
        from .simulate import Simulation

        return Simulation(self.modal_model(f_max=f_max), **options)

    @limited
    def simulate(self, t_end=0.3, f_max=2000.0, run=None, **options):
        """Run the simulation of :meth:`simulation` from rest to ``t_end`` (s).

        Parameters
        ----------
        t_end : float
            End time (s).
        f_max : float
            Modal basis limit (Hz).
        run : dict, optional
            Options of :meth:`bogietrack.simulate.Simulation.run` (``method``, ``rtol``,
            ``n_out``, ``max_step``).
        **options
            Model switches, see :meth:`simulation`.

        Returns
        -------
        bogietrack.simulation_result.SimulationResult
        """
        return self.simulation(f_max=f_max, **options).run(t_end, **(run or {}))
