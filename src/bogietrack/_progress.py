"""Progress events of the long computations.

The library never prints: a long analysis takes ``progress=``, a callable that
receives one small ``dict`` per step; the command line formats them on stderr.
Every event has

* ``task`` -- ``"simulate"``, ``"modes"``, ``"identify-track"``, ``"identify-bogie"``;
* ``key`` -- what was just reached or finished (``"t = 0.15 s"``, ``"bending modes"``);
* ``done``, ``total`` -- how far, in ``unit`` (``total`` is ``None`` when not known
  in advance; ``unit`` is ``"s"`` for simulated time, ``""`` for steps);
* ``elapsed_s`` -- wall-clock time since the task started;

and may have ``eta_s`` (the task's own estimate of the time left), ``detail`` (a
short line for a verbose display) and further numbers of the task.
"""

from __future__ import annotations

import time

from ._validation import check_progress

__all__ = ["Reporter"]


class Reporter:
    """Sends the progress events of one task to a ``progress(event)`` callable, or nowhere.

    Parameters
    ----------
    progress : callable or None
        The caller's callback (checked); ``None``: the events are dropped.
    task : str
        Name of the task in every event.
    total : float, optional
        The end of ``done`` (``None``: not known in advance).
    unit : str
        Unit of ``done`` and ``total`` (``"s"`` or ``""`` for steps).
    """

    __slots__ = ("done", "progress", "start", "task", "total", "unit")

    def __init__(self, progress, task, total=None, unit=""):
        self.progress = check_progress(progress)
        self.task, self.total, self.unit = task, total, unit
        self.start = time.monotonic()
        self.done = 0

    @property
    def active(self):
        """True if the events go somewhere."""
        return self.progress is not None

    def elapsed(self):
        """Wall-clock seconds since the task started."""
        return time.monotonic() - self.start

    def __call__(self, key, done=None, *, detail=None, eta_s=None, **numbers):
        """Send one event (nothing without a callback).

        Parameters
        ----------
        key : str
            What was reached or finished.
        done : float, optional
            Progress in ``unit``; default one step more than the last event.
        detail : str, optional
            A short line for a verbose display.
        eta_s : float, optional
            Estimate of the time left (s).
        **numbers
            Further entries of the event.
        """
        if self.progress is None:
            return
        self.done = self.done + 1 if done is None else done
        event = {"task": self.task, "key": key, "done": self.done, "total": self.total, "unit": self.unit,
                 "elapsed_s": self.elapsed()}
        if eta_s is not None:
            event["eta_s"] = float(eta_s)
        if detail:
            event["detail"] = str(detail)
        event.update(numbers)
        self.progress(event)
