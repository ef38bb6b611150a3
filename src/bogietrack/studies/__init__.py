"""Studies beyond one analysis: sweeps over speed, track, curve and excitation
amplitude (in parallel, on a Dask cluster, resumable) with the resonance map, and
the paper reproduced as one HTML report."""

from ._sweep import sweep_grid, run_case, run_sweep, MANIFEST
from ._paper import PAPER_FIGURES, LEVELS, paper_report
from ._config import CONFIG_TEMPLATE, load_config, run_config

__all__ = ['sweep_grid', 'run_case', 'run_sweep', 'MANIFEST', 'PAPER_FIGURES', 'LEVELS', 'paper_report', 'CONFIG_TEMPLATE', 'load_config', 'run_config']
