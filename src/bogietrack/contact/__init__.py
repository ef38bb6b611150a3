"""Wheel-rail contact of Sec. 2.3: Hertz normal contact, Kalker's coefficients,
tangential creep laws (linear, FASTSIM, closed-form strip law), the flange fillet
(2.3), the paper's contact functions F10-F23, and the optional compiled kernel.
"""

from ._compiled import strip_kernel, strip_contact_kernel
from ._creep import linear_creep_forces, fastsim, fast_creep_forces, creep_forces, saturation_coefficient
from ._flange import flange_slope, lateral_contact_stiffness, contact_angle, fillet_integral, flange_force, klingel_wavelength, fillet_nodes
from ._kalker import kalker_coefficients, TABLE_G, TABLE_NU, TABLE_A_LT_B, TABLE_A_GT_B
from ._normal import HertzContact, hertz, hertz_normal_force, unilateral_hertz, static_hertz
from ._wheel_rail import paper_constants, paper_contact_functions, WheelRailContact

__all__ = ['strip_kernel', 'strip_contact_kernel', 'linear_creep_forces', 'fastsim', 'fast_creep_forces', 'creep_forces', 'saturation_coefficient', 'flange_slope', 'lateral_contact_stiffness', 'contact_angle', 'fillet_integral', 'flange_force', 'klingel_wavelength', 'fillet_nodes', 'kalker_coefficients', 'TABLE_G', 'TABLE_NU', 'TABLE_A_LT_B', 'TABLE_A_GT_B', 'HertzContact', 'hertz', 'hertz_normal_force', 'unilateral_hertz', 'static_hertz', 'paper_constants', 'paper_contact_functions', 'WheelRailContact']
