"""The bogie of Sec. 3.1-3.2: two wheelsets, primary and secondary suspension, the 6-DOF
frame, the mean track as boundary condition (3.4), (3.5); bending, torsion and
lateral (3.6)_2 natural vibrations, mode characters of Sec. 4.1, identification.
"""

from ._assembly import TrackBlock, frame_attachment, suspension_matrix, track_attachment, bogie_bending_assembly, lateral_bogie_modes, FRAME_DOFS, LATERAL_BOGIE_NAMES, lateral_bogie_matrices
from ._characters import PAPER_HARD_120_8, PAPER_CHARACTERS, characterise, describe, match_paper_modes, phase_align
from ._model import BogieModel, NaturalMode, SymmetryBlock, vertical_track_block, hertz_stiffness, single_wheelset_modes
from ._identify import PARAMETERS, IDENTIFIED_TAG, apply_parameters, paper_mode_frequencies, identify_bogie, write_preset, residual_table, get_parameter, set_parameter

__all__ = ['TrackBlock', 'frame_attachment', 'suspension_matrix', 'track_attachment', 'bogie_bending_assembly', 'lateral_bogie_modes', 'FRAME_DOFS', 'LATERAL_BOGIE_NAMES', 'lateral_bogie_matrices', 'PAPER_HARD_120_8', 'PAPER_CHARACTERS', 'characterise', 'describe', 'match_paper_modes', 'phase_align', 'BogieModel', 'NaturalMode', 'SymmetryBlock', 'vertical_track_block', 'hertz_stiffness', 'single_wheelset_modes', 'PARAMETERS', 'IDENTIFIED_TAG', 'apply_parameters', 'paper_mode_frequencies', 'identify_bogie', 'write_preset', 'residual_table', 'get_parameter', 'set_parameter']
