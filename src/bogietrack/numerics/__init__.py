"""Numerical methods shared by the parts: the dynamic-stiffness assembly of the
characteristic determinant (3.9), the Wittrick-Williams root count, eigenvectors
from null vectors with the orthogonality of Sec. 3.2, and resonance peaks.
"""

from ._assembly import DiscreteAttachment, Assembly
from ._modes import Mode, compute_modes, modal_matrices, gyroscopic_orthogonality, mass_gram_schmidt, finish_vector, ModeData, gyroscopic_matrix, whirl_sense
from ._peaks import find_peaks_resonances, peak_prominence, peak_indices, PROMINENCE_RATIO
from ._wittrick_williams import negative_count, inertia_and_determinant, WWCount, find_roots, RootResult

__all__ = ['DiscreteAttachment', 'Assembly', 'Mode', 'compute_modes', 'modal_matrices', 'gyroscopic_orthogonality', 'mass_gram_schmidt', 'finish_vector', 'ModeData', 'gyroscopic_matrix', 'whirl_sense', 'find_peaks_resonances', 'peak_prominence', 'peak_indices', 'PROMINENCE_RATIO', 'negative_count', 'inertia_and_determinant', 'WWCount', 'find_roots', 'RootResult']
