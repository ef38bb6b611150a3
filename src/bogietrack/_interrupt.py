"""Ctrl-C in the ``bogietrack`` command: quiet, with status 130, wherever it arrives.

Python turns SIGINT into a ``KeyboardInterrupt`` in whatever Python code runs at that
moment.  Two places lose it: the start-up imports (a traceback), and the callbacks
that compiled code calls back into (numba's cache, llvmlite), which print the
exception and go on -- the run then finishes and exits 0 as if nothing had
happened.  :func:`quiet_start` covers the first (nothing is written yet, so the
process just exits); :class:`Interrupts` the second: it records every SIGINT, so
that :meth:`Interrupts.check`, called at the next progress event and when the
command's work returns, raises the interrupt that was swallowed.
"""

from __future__ import annotations

import signal
import sys
import threading

from ._threads import is_command_process

__all__ = ["quiet_start", "Interrupts"]

EXIT_STATUS = 130


def _exit_at_start(signum, frame):
    raise SystemExit(EXIT_STATUS)      # nothing is written yet; SystemExit prints nothing


def quiet_start():
    """In the command's own process, before the heavy imports: Ctrl-C ends it with 130.

    Called by ``bogietrack/__init__.py``; a Python session importing bogietrack is
    not touched.  :class:`Interrupts` replaces the handler when the command starts.
    """
    if is_command_process() and threading.current_thread() is threading.main_thread() \
            and signal.getsignal(signal.SIGINT) is signal.default_int_handler:
        signal.signal(signal.SIGINT, _exit_at_start)


class Interrupts:
    """Context manager of the command's work: each SIGINT is recorded and raised.

    Only where SIGINT has Python's default handler (or :func:`quiet_start`'s): an
    ignored SIGINT stays ignored.  A ``KeyboardInterrupt`` that a callback of
    compiled code swallows reaches :data:`sys.unraisablehook`, which would print it
    with a traceback; inside the context it is dropped there quietly (it is recorded
    already) and every other unraisable exception goes to the previous hook.
    Outside the main thread (where handlers cannot be set) it does nothing but
    :meth:`check`.  The previous handler and hook are restored on exit.
    """

    def __init__(self):
        self.hit = False
        self._previous = None
        self._hook = None

    def _handler(self, signum, frame):
        self.hit = True
        raise KeyboardInterrupt

    def _unraisable(self, unraisable):
        if isinstance(unraisable.exc_value, KeyboardInterrupt):
            self.hit = True
            return
        self._hook(unraisable)

    def __enter__(self):
        # a SIGINT the parent ignores (a background job of a shell) stays ignored
        if threading.current_thread() is threading.main_thread() and \
                signal.getsignal(signal.SIGINT) in (signal.default_int_handler, _exit_at_start):
            self._previous = signal.signal(signal.SIGINT, self._handler)
            self._hook, sys.unraisablehook = sys.unraisablehook, self._unraisable
        return self

    def __exit__(self, *exc):
        if self._previous is not None:
            prev = self._previous
            signal.signal(signal.SIGINT, signal.default_int_handler if prev is _exit_at_start else prev)
            sys.unraisablehook = self._hook
            self._previous = self._hook = None
        return False

    def check(self):
        """Raise ``KeyboardInterrupt`` if a SIGINT arrived (also one that was swallowed)."""
        if self.hit:
            raise KeyboardInterrupt
