"""bogietrack: medium-frequency dynamics of a railway bogie on a parametric track.

Implements the discrete-continuous bogie-track model of the paper "On
discrete-continuous modelling of the railway bogie and the track for the medium
frequency dynamic analysis" (equation numbers in the docstrings refer to it).

Examples
--------
>>> import bogietrack as bt
>>> system = bt.System(bt.presets.bogie("25ANa"), bt.presets.track("hard"))
"""

from ._interrupt import quiet_start
from ._threads import command_line_environment

quiet_start()                # only in the bogietrack command's own process: Ctrl-C at start-up
command_line_environment()   # only in the bogietrack command's own process: before numpy loads

from . import presets  # noqa: E402
from ._validation import ParameterError  # noqa: E402
from ._system import System  # noqa: E402
from ._threads import blas_threads, set_blas_threads  # noqa: E402
from .results._io import load  # noqa: E402
from ._rerun import rerun, same_result  # noqa: E402

__version__ = "0.1.0"

__all__ = ["ParameterError", "System", "blas_threads", "load", "rerun", "same_result", "presets",
           "set_blas_threads", "__version__"]
