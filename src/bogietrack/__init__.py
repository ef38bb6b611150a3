"""bogietrack: medium-frequency dynamics of a railway bogie on a parametric track.

Implements the discrete-continuous bogie-track model of the paper "On
discrete-continuous modelling of the railway bogie and the track for the medium
frequency dynamic analysis" (equation numbers in the docstrings refer to it).

Examples
--------
>>> import bogietrack as bt
>>> system = bt.System(bt.presets.bogie("25ANa"), bt.presets.track("hard"))
"""

from . import presets
from ._validation import ParameterError
from ._system import System
from ._threads import blas_threads, set_blas_threads
from .results._io import load
from ._rerun import rerun, same_result

__version__ = "0.1.0"

__all__ = ["ParameterError", "System", "blas_threads", "load", "rerun", "same_result", "presets",
           "set_blas_threads", "__version__"]
