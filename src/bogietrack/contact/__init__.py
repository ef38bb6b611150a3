"""Wheel-rail contact of Sec. 2.3: Hertz normal contact, Kalker's coefficients,
tangential creep laws (linear, FASTSIM, closed-form strip law), the flange fillet
(2.3), the paper's contact functions F10-F23, and the optional compiled kernel.
"""

from ._kalker import kalker_coefficients, TABLE_G, TABLE_NU, TABLE_A_LT_B, TABLE_A_GT_B
from ._creep import linear_creep_forces, fastsim, fast_creep_forces, creep_forces, saturation_coefficient
from ._wheel_rail import HertzContact, hertz, hertz_normal_force, unilateral_hertz, static_hertz, flange_slope, lateral_contact_stiffness, contact_angle, paper_constants, paper_contact_functions, WheelRailContact
from ._compiled import strip_kernel

__all__ = ['kalker_coefficients', 'TABLE_G', 'TABLE_NU', 'TABLE_A_LT_B', 'TABLE_A_GT_B', 'linear_creep_forces', 'fastsim', 'fast_creep_forces', 'creep_forces', 'saturation_coefficient', 'HertzContact', 'hertz', 'hertz_normal_force', 'unilateral_hertz', 'static_hertz', 'flange_slope', 'lateral_contact_stiffness', 'contact_angle', 'paper_constants', 'paper_contact_functions', 'WheelRailContact', 'strip_kernel']
