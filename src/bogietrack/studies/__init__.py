"""Studies beyond one analysis: sweeps over speed, track, curve and excitation
amplitude (in parallel, on a Dask cluster, resumable) with the resonance map, and
the paper reproduced as one HTML report."""

from ._sweep import MANIFEST, run_case, run_sweep, sweep_grid
from ._paper import LEVELS, PAPER_FIGURES, paper_report
from ._config import CONFIG_TEMPLATE, load_config, run_config

__all__ = ["MANIFEST", "run_case", "run_sweep", "sweep_grid", "LEVELS", "PAPER_FIGURES", "paper_report",
           "CONFIG_TEMPLATE", "load_config", "run_config"]
