"""Studies beyond one analysis: sweeps over speed, track, curve and excitation
amplitude (in parallel, on a Dask cluster, resumable) with the resonance map."""

from ._sweep import MANIFEST, run_case, run_sweep, sweep_grid

__all__ = ["MANIFEST", "run_case", "run_sweep", "sweep_grid"]
