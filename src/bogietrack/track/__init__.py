"""The track of Sec. 2: two coupled dynamic cushions, 26 DOF, parameters varying with
sleeper passing (2.1), (2.2); the identification of the cushions; and
:mod:`bogietrack.track.reference`, the periodic UIC60 track they are identified against.
"""

from ._cushion import DOF_NAMES, VERTICAL_NAMES, LATERAL_NAMES, sleeper_phase_shift, passing_weight, interpolate, vertical_cushion_matrices, lateral_cushion_matrices, TrackModel, symmetric_matrices, symmetric_receptance
from ._identify import TRACK_DATA, RAIL_UIC60, base_support, identify_track, fit_cushion, fit_coupling, roll_parameters, FIT_FREQS, IDENTIFIED_TAG, fit_cushion_pair, BOUNDS, peak_modal_energies
from . import reference

__all__ = ['DOF_NAMES', 'VERTICAL_NAMES', 'LATERAL_NAMES', 'sleeper_phase_shift', 'passing_weight', 'interpolate', 'vertical_cushion_matrices', 'lateral_cushion_matrices', 'TrackModel', 'symmetric_matrices', 'symmetric_receptance', 'TRACK_DATA', 'RAIL_UIC60', 'base_support', 'identify_track', 'fit_cushion', 'fit_coupling', 'roll_parameters', 'FIT_FREQS', 'IDENTIFIED_TAG', 'fit_cushion_pair', 'BOUNDS', 'peak_modal_energies', 'reference']
