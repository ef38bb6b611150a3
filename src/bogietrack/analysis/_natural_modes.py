"""Natural vibrations of the bogie-track system, Sec. 3.1 and 4.1: bending (3.9), torsion,
lateral (3.6) and the Campbell diagram, collected in a :class:`bogietrack.results.ModesResult`."""

from __future__ import annotations

import numpy as np

from ..bogie import BogieModel
from ..defaults import PAPER_SPIN
from .._progress import Reporter
from .._validation import check_number
from ..results import ModesResult

__all__ = ["modes_result"]


def modes_result(bogie, track, *, Omega=PAPER_SPIN, f_max=250.0, torsion_f_max=1300.0,
                 campbell=None, f_max_campbell=None, bogie_name=None, track_name=None, model=None,
                 workers=None, progress=None):
    """Run every natural-vibration analysis of Sec. 3.1 and collect a :class:`bogietrack.results.ModesResult`.

    Parameters
    ----------
    bogie : Bogie
    track : Track or None
    Omega : float
        Spin (rad/s).
    f_max : float
        Bending range (Hz).
    torsion_f_max : float
        Torsion range (Hz).
    campbell : sequence of float, optional
        Spin values (rad/s) for a Campbell diagram (e.g. ``numpy.linspace(0, 250, 26)``).
    f_max_campbell : float, optional
        Frequency range of the Campbell diagram (default ``f_max``).
    bogie_name, track_name : str, optional
        Names for the summary (default the preset names).
    model : BogieModel, optional
        The bogie model of ``bogie`` on ``track``, when already built.
    workers : int, optional
        Processes for the Campbell diagram (``-1``: every core), see
        :meth:`bogietrack.bogie.BogieModel.campbell`.
    progress : callable, optional
        ``progress(event)`` after each part (task ``"modes"``: bending modes, mode
        shapes, torsion, lateral, then each spin of the Campbell diagram);
        nothing is printed.

    Returns
    -------
    ModesResult
    """
    Omega = check_number("Omega", Omega, low=0.0, high=1e4)
    spins = None if campbell is None else np.asarray(campbell, dtype=float)
    rep = Reporter(progress, "modes", total=4 + (0 if spins is None else spins.size))
    bm = BogieModel(bogie, track) if model is None else model
    bending = bm.bending(f_max, Omega=Omega)
    rep(f"bending modes ({len(bending)} below {f_max:g} Hz)")
    shapes = [bm.shapes(m) for m in bending]
    rep("mode shapes")
    tw = bm.torsion(torsion_f_max, bogie=False)
    tb = bm.torsion(torsion_f_max, bogie=True)
    y = np.linspace(0.0, bm.wheelset.length, 161)
    th = np.array([bm.wheelset.torsion_shape(m.mode.vector, m.mode.omega, y)[0] for m in tw]) \
        if tw else np.zeros((0, len(y)))
    rep(f"torsion modes ({len(tw)} of one wheelset)")
    lt, lb = bm.lateral_track(), bm.lateral_bogie()
    rep("lateral modes")
    cd = None
    if spins is not None:
        def spin(e):
            rep(f"Campbell diagram, {e['key']}", 4 + e["done"])

        cd = bm.campbell(spins, f_max_campbell or f_max, workers=workers,
                         progress=spin if rep.active else None)
    return ModesResult(bogie_name or bogie.name, track_name or (track.name if track is not None else None),
                       float(Omega), float(f_max), bending, tw, tb, lt, lb, shapes, {"y": y, "Theta": th}, cd,
                       float(torsion_f_max), list(bm.assembly.dof_names))
