"""The flexible rotating wheelset of Sec. 3.1: exact dynamic stiffness of the stepped
Euler-Bernoulli and torsional shaft members (3.1), rigid rings on membranes, axle
boxes, and the wheelset model with its natural modes (3.2), (3.9).
"""

from ._members import bending_member_stiffness, bending_member_clamped_count, bending_shape_matrix, bending_member_pole_factor, bending_members_stiffness, torsion_member_stiffness, torsion_member_clamped_count, torsion_shape_matrix
from ._model import WheelsetModel, ground_springs, natural_modes, campbell

__all__ = ['bending_member_stiffness', 'bending_member_clamped_count', 'bending_shape_matrix', 'bending_member_pole_factor', 'bending_members_stiffness', 'torsion_member_stiffness', 'torsion_member_clamped_count', 'torsion_shape_matrix', 'WheelsetModel', 'ground_springs', 'natural_modes', 'campbell']
