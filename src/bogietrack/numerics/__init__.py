"""Numerical methods shared by the parts: the dynamic-stiffness assembly of the
characteristic determinant (3.9), the Wittrick-Williams root count, eigenvectors
from null vectors with the orthogonality of Sec. 3.2, and resonance peaks.
"""

from ._assembly import negative_count, DiscreteAttachment, Assembly, find_roots, RootResult, WWCount
from ._modes import Mode, compute_modes, modal_matrices, gyroscopic_orthogonality, mass_gram_schmidt, finish_vector
from ._peaks import find_peaks_resonances, peak_prominence, PROMINENCE_RATIO

__all__ = ['negative_count', 'DiscreteAttachment', 'Assembly', 'find_roots', 'RootResult', 'WWCount', 'Mode', 'compute_modes', 'modal_matrices', 'gyroscopic_orthogonality', 'mass_gram_schmidt', 'finish_vector', 'find_peaks_resonances', 'peak_prominence', 'PROMINENCE_RATIO']
