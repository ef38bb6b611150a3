"""Independent models used to verify the exact solutions: the finite-element
wheelset and bogie-track system (natural frequencies and FRF).
"""

from ._fem import WheelsetFE, fe_natural_frequencies, FESystemFRF, beam_matrices

__all__ = ['WheelsetFE', 'fe_natural_frequencies', 'FESystemFRF', 'beam_matrices']
