"""Track receptances of Sec. 2 (Figs. 2, 3, 5): the dynamic cushion (2.1), (2.2) against the
reference periodic track, resonances, static stiffness and modal eigenenergies."""

from __future__ import annotations

import numpy as np

from .._validation import ParameterError, check_number
from ..params import Track
from ..results import TrackResult
from ..track import TrackModel, peak_modal_energies, reference
from ..numerics import find_peaks_resonances, peak_prominence

__all__ = ["track_result", "DEFAULT_FREQS"]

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
    found_f, found_p = find_peaks_resonances(freqs, alpha, n=len(natural))
    keep = [i for i in range(len(found_f)) if found_p[i] > 1.0]
    found_f = [float(found_f[i]) for i in keep]
    found_p = [float(found_p[i]) for i in keep]
    if len(found_f) >= len(natural):
        return found_f[:len(natural)], found_p[:len(natural)]
    out_f = [float(f) for f in natural]
    out_p = [float(peak_prominence(freqs, alpha, f)) for f in natural]
    free = list(range(len(natural)))
    for f, p in zip(found_f, found_p):
        j = min(free, key=lambda m: abs(np.log(f / natural[m])))
        free.remove(j)
        out_f[j], out_p[j] = f, p
    order = np.argsort(out_f)
    return [out_f[i] for i in order], [out_p[i] for i in order]


def _modal_energies(freqs, cush, ref, rres, rprom):
    """Eigenenergies (2.1) of each reference peak, cushion vs reference, same estimator."""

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
                except ParameterError:  # too few samples in the band, or no resonance there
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
    cush, ref, res, rres, prom, rprom, rmeth, roll = {}, {}, {}, {}, {}, {}, {}, {}
    natural = {}
    for di in _DIRS:
        cush[di], ref[di], res[di], prom[di], roll[di], natural[di] = {}, {}, {}, {}, {}, {}
        if with_reference:
            rr = reference.resonances(track.rail, track.support, track.sleeper_spacing, direction=di)
            rres[di] = {p: list(map(float, rr[p])) for p in _POS}
            rprom[di] = {p: list(map(float, rr["prominence"][p])) for p in _POS}
            rmeth[di] = {p: list(rr["method"][p]) for p in _POS}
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
        # how each reference resonance was found; "not found" where its frequency is NaN
        extra["reference_method"] = rmeth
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
