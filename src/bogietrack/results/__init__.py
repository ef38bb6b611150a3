"""Result objects of every analysis, with one contract: ``to_dict()`` (JSON-ready),
``save(path)`` (format from the suffix), ``plot(ax or path)``, and
:func:`bogietrack.load` to read a saved result back (see :class:`Result`).
"""

from ._io import FORMAT, Result, check_figure_path, jsonable, save_figure
from ._track import TrackResult, TracksComparison
from ._modes import ModesResult, plot_bending_modes, plot_campbell, plot_torsion_modes
from ._frf import FRFResult
from ._simulation import SimulationResult
from ._wheelset import WheelsetModesResult
from ._export import array_unit, read_csv
from ._sweep import SWEEP_COLUMNS, SweepResult

__all__ = ["FORMAT", "Result", "check_figure_path", "jsonable", "save_figure", "TrackResult",
           "TracksComparison", "ModesResult", "plot_bending_modes", "plot_campbell",
           "plot_torsion_modes", "FRFResult", "SimulationResult", "WheelsetModesResult", "array_unit", "read_csv",
           "SWEEP_COLUMNS", "SweepResult"]
