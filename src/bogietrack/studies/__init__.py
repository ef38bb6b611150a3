"""Studies beyond one analysis: sweeps over speed, track, curve and excitation
amplitude (in parallel, on a Dask cluster, resumable) with the resonance map, and
the paper reproduced as one HTML report, and the identification of the unpublished
parameters against the paper's forced response (Fig. 8, Figs. 9-10)."""

from ._sweep import sweep_grid, run_case, run_sweep, MANIFEST
from ._paper import PAPER_FIGURES, LEVELS, paper_report
from ._config import CONFIG_TEMPLATE, load_config, run_config
from ._identify_paper import FIG8_FREQS, FIG8_OUTPUT, SIM_CASES, Q_BANDS, CONTRAST_RANGE, PARAMS, fig8_checks, fig8_curves, band_means, peak_height_above, fig8_penalty, main_peaks_penalty, soft_main_peaks, mode_count_penalty, pinned_pinned_in_range, q_penalty, parameter_bounds, band_distance, cushion_third_frequency, unpack_parameters, refined_peaks, DirectFRF, RANGES, FIG8_TARGETS, FIG8_V0, vertical_cushions, track_from_vector, identify_fig8, identify, q_estimate, modes_checks, exact_pinned_pinned, simulation_checks, IDENTIFIED_TAG

__all__ = ['sweep_grid', 'run_case', 'run_sweep', 'MANIFEST', 'PAPER_FIGURES', 'LEVELS', 'paper_report', 'CONFIG_TEMPLATE', 'load_config', 'run_config', 'FIG8_FREQS', 'FIG8_OUTPUT', 'SIM_CASES', 'Q_BANDS', 'CONTRAST_RANGE', 'PARAMS', 'fig8_checks', 'fig8_curves', 'band_means', 'peak_height_above', 'fig8_penalty', 'main_peaks_penalty', 'soft_main_peaks', 'mode_count_penalty', 'pinned_pinned_in_range', 'q_penalty', 'parameter_bounds', 'band_distance', 'cushion_third_frequency', 'unpack_parameters', 'refined_peaks', 'DirectFRF', 'RANGES', 'FIG8_TARGETS', 'FIG8_V0', 'vertical_cushions', 'track_from_vector', 'identify_fig8', 'identify', 'q_estimate', 'modes_checks', 'exact_pinned_pinned', 'simulation_checks', 'IDENTIFIED_TAG']
