"""bogietrack: medium-frequency dynamics of a railway bogie on a parametric track.

Implements the discrete-continuous bogie-track model of the paper "On
discrete-continuous modelling of the railway bogie and the track for the medium
frequency dynamic analysis" (equation numbers in the docstrings refer to it).

Examples
--------
>>> import bogietrack as bt
>>> system = bt.System(bt.presets.bogie("25ANa"), bt.presets.track("hard"))
"""

from . import threads as _threads

_threads._command_line_environment()   # the bogietrack command: before numpy loads

from . import presets  # noqa: E402
from .errors import ParameterError  # noqa: E402
from .system import System  # noqa: E402
from .threads import blas_threads, set_blas_threads  # noqa: E402

__version__ = "0.1.0"

__all__ = ["ParameterError", "System", "blas_threads", "presets", "set_blas_threads", "__version__"]
