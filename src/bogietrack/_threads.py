"""BLAS threads around the small dense work of bogietrack.

The matrices of this library are small (tens to a couple of hundred rows) and
are factorised thousands of times (the Wittrick-Williams root search, the modal
FRF, the time simulation).  A multithreaded BLAS (OpenBLAS, MKL) only adds
thread start-up and contention at this size; on a 2-core machine the default
threads made ``bogietrack modes`` about 10x slower than one thread.  The
library therefore runs its own routines with **one BLAS thread** and gives the
caller's setting back when they return (:func:`limit_blas`: with
`threadpoolctl <https://github.com/joblib/threadpoolctl>`_ when the optional
extra ``bogietrack[fast]`` installed it, which handles every BLAS; otherwise by
calling the OpenBLAS of the numpy/scipy wheels directly).  Where more cores
help, bogietrack uses processes instead (``workers=`` of
:meth:`bogietrack.bogie.BogieModel.campbell`).

What a user may set
-------------------
``BOGIETRACK_BLAS_THREADS`` (environment variable) or :func:`set_blas_threads`:

* ``1`` (default): one BLAS thread inside bogietrack's routines;
* an integer ``n > 1``: at most ``n`` threads there (large custom models);
* ``none``: bogietrack leaves the BLAS threads alone (the environment's
  ``OPENBLAS_NUM_THREADS`` / ``OMP_NUM_THREADS`` or the library default apply).

Outside bogietrack's routines the caller's own setting is never changed.  The
finite-element reference model (:mod:`bogietrack.verification`, 700-900 rows) is limited
too: its direct FRF was 4x faster with one thread than with two on a loaded
2-core machine; a user with a large custom FE model and free cores may set
more threads.  The ``bogietrack`` command is a
process of its own: there the limit is also put into ``OPENBLAS_NUM_THREADS``,
``OMP_NUM_THREADS`` and ``MKL_NUM_THREADS`` (where they are unset) before numpy
loads, which saves starting the BLAS threads (0.08 s of each command on a 2-core
machine).
"""

from __future__ import annotations

import contextlib
import functools
import os
import sys
import threading

from ._validation import ParameterError

__all__ = ["ENV_VAR", "blas_threads", "set_blas_threads", "limit_blas", "limited", "is_command_process",
           "command_line_environment"]

ENV_VAR = "BOGIETRACK_BLAS_THREADS"
_UNSET = object()
_setting = _UNSET
_state = threading.local()
_controller = None


def _parse(value, what):
    if value is None:
        return None
    if isinstance(value, str):
        v = value.strip().lower()
        if v in ("none", "off", "unlimited", "auto"):
            return None
        try:
            value = int(v)
        except ValueError:
            raise ParameterError(what, value, "a positive integer or 'none'") from None
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise ParameterError(what, value, "a positive integer or None")
    return int(value)


def blas_threads():
    """BLAS thread limit that bogietrack's routines run with.

    Returns
    -------
    int or None
        The value of :func:`set_blas_threads` if it was called, otherwise that of
        the environment variable ``BOGIETRACK_BLAS_THREADS`` (default 1);
        ``None``: no limit, the caller's setting applies.
    """
    if _setting is not _UNSET:
        return _setting
    return _parse(os.environ.get(ENV_VAR, "1"), ENV_VAR)


def set_blas_threads(n):
    """Set the BLAS thread limit of bogietrack's routines for this process.

    Parameters
    ----------
    n : int or None or str
        Threads (``>= 1``); ``None`` or ``"none"`` leaves the BLAS threads
        alone.  Overrides ``BOGIETRACK_BLAS_THREADS``.

    Returns
    -------
    int or None
        The previous limit.
    """
    global _setting
    old = blas_threads()
    _setting = _parse(n, "blas threads")
    return old


def is_command_process():
    """Whether this process is the ``bogietrack`` command (``bogietrack ...`` or ``python -m bogietrack.cli``).

    Returns
    -------
    bool
    """
    argv0 = os.path.basename(sys.argv[0]) if sys.argv else ""
    orig = list(getattr(sys, "orig_argv", []))
    return argv0 in ("bogietrack", "bogietrack.exe") or (
        "-m" in orig[:-1] and orig[orig.index("-m") + 1] == "bogietrack.cli")


def command_line_environment():
    """In the ``bogietrack`` command, before numpy loads: the limit as the BLAS variables.

    Called by ``bogietrack/__init__.py``.  Only for the command's own process
    (``bogietrack ...`` or ``python -m bogietrack.cli ...``) and only where the
    variables are unset; a Python session importing bogietrack is not touched.
    """
    if "numpy" in sys.modules or not is_command_process():
        return
    try:
        limit = blas_threads()
    except ParameterError:
        return                      # reported by the first analysis
    if limit is not None:
        for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
            os.environ.setdefault(var, str(limit))


def _get_controller():
    global _controller
    if _controller is None:
        import numpy  # noqa: F401  the BLAS of numpy and of scipy must be loaded
        import scipy.linalg  # noqa: F401  before the thread pools are looked up

        try:
            from threadpoolctl import ThreadpoolController
        except ImportError:          # without the optional threadpoolctl: OpenBLAS directly
            _controller = _OpenBLASController() or False
        else:
            _controller = ThreadpoolController()
    return _controller


class _OpenBLASController:
    """The part of threadpoolctl bogietrack needs, for the OpenBLAS builds of numpy/scipy wheels.

    Finds the OpenBLAS libraries loaded in this process (Linux: ``/proc/self/maps``)
    and calls their ``*openblas_get_num_threads`` / ``*openblas_set_num_threads``.
    Used only when the optional ``threadpoolctl`` is not installed; with it, every
    BLAS (MKL, BLIS, OpenBLAS on any platform) is handled.
    """

    _PREFIXES = ("scipy_", "")
    _SUFFIXES = ("64_", "")

    def __init__(self):
        import ctypes

        self._libs = []
        try:
            with open("/proc/self/maps") as fh:
                paths = {ln.split()[-1] for ln in fh if "openblas" in ln.lower() and "/" in ln}
        except OSError:
            paths = set()
        for path in sorted(paths):
            try:
                lib = ctypes.CDLL(path)
            except OSError:
                continue
            for pre in self._PREFIXES:
                for suf in self._SUFFIXES:
                    get = getattr(lib, f"{pre}openblas_get_num_threads{suf}", None)
                    put = getattr(lib, f"{pre}openblas_set_num_threads{suf}", None)
                    if get is not None and put is not None:
                        self._libs.append((get, put))
                        break
                else:
                    continue
                break

    def __bool__(self):
        return bool(self._libs)

    @contextlib.contextmanager
    def limit(self, limits, user_api="blas"):
        """Set every OpenBLAS to at most ``limits`` threads inside the block."""
        old = [get() for get, _ in self._libs]
        for (get, put), n in zip(self._libs, old):
            put(min(int(limits), n))
        try:
            yield
        finally:
            for (get, put), n in zip(self._libs, old):
                put(n)


@contextlib.contextmanager
def limit_blas(n=_UNSET):
    """Context manager: run the block with the BLAS thread limit, then restore.

    Nested uses inside the library cost nothing: only the outermost one changes
    the thread pools.

    Parameters
    ----------
    n : int or None, optional
        Limit for this block; default :func:`blas_threads`.
    """
    limit = blas_threads() if n is _UNSET else _parse(n, "blas threads")
    depth = getattr(_state, "depth", 0)
    ctl = _get_controller() if limit is not None and depth == 0 else None
    _state.depth = depth + 1
    try:
        if ctl:
            with ctl.limit(limits=limit, user_api="blas"):
                yield
        else:
            yield
    finally:
        _state.depth = depth


def limited(func):
    """Decorator: run ``func`` inside :func:`limit_blas`.

    Parameters
    ----------
    func : callable
        Function or method doing the library's small dense work.

    Returns
    -------
    callable
    """

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        with limit_blas():
            return func(*args, **kwargs)

    return wrapper
