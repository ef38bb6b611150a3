"""The analyses of the assembled system: track receptances (Sec. 2), natural modes
(Sec. 3.1, 4.1), the modal equations (3.10)-(3.13), the FRF (3.14)-(3.17) and the
time simulation of (3.13) (Sec. 4.2).
"""

from ._receptance import track_result, DEFAULT_FREQS
from ._natural_modes import modes_result
from ._modal_equations import ModalModel, creep_damping_coefficient, discrete_damping
from ._frf import frf
from ._simulation import Simulation

__all__ = ['track_result', 'DEFAULT_FREQS', 'modes_result', 'ModalModel', 'creep_damping_coefficient', 'discrete_damping', 'frf', 'Simulation']
