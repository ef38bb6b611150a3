"""Detection of numerical and physical faults in a computed time history.

A simulation that the integrator finished can still be meaningless: the contact
forces non-finite, every wheel off the rail at once for longer than a bounce
(:data:`MAX_FLIGHT`) or at the end of the run (the bogie has left the rails), or
forces beyond any physical value (a blow-up that
the error control did not catch).  :func:`contact_fault` names the first such
fault with its time; :class:`bogietrack.analysis.Simulation` then marks the
result failed (``success = False``, the cause in ``message``), keeping the
arrays computed so far.
"""

from __future__ import annotations

import numpy as np

__all__ = ["contact_fault", "BLOW_UP_FACTOR", "MAX_FLIGHT"]

#: A contact force above this multiple of the static wheel load is a blow-up,
#: not a physical result (the paper's largest dynamic factor is below 2).
BLOW_UP_FACTOR = 100.0

#: Every wheel off the rail at once for longer than this (s), or at the end of the run, is a
#: fault: the bogie has left the rails.  Shorter simultaneous lift-offs are bounces (a 1 mm
#: roughness at 100 Hz in phase on all wheels gives them) and are reported, not failed: under
#: the static load (about 70 m/s^2 on the unsprung mass) a wheel 20 ms in flight would have
#: risen several millimetres.
MAX_FLIGHT = 0.02


def contact_fault(t, Q, Q0, wheels):
    """First fault of the contact forces ``Q`` (4, nt) at the times ``t``.

    Parameters
    ----------
    t : numpy.ndarray (nt,)
        Output times (s).
    Q : numpy.ndarray (4, nt)
        Normal contact forces (N) of the four wheels.
    Q0 : float
        Static wheel load (N).
    wheels : sequence of str
        Names of the four wheels, for the messages.

    Returns
    -------
    (str or None, str or None)
        ``(fault, note)``: ``fault`` describes a failure (non-finite force,
        contact lost on every wheel, blow-up) with its time; ``note`` reports a
        lift-off of some wheels, which the unilateral contact models and which
        is not a failure.
    """
    t = np.asarray(t, dtype=float)
    Q = np.asarray(Q, dtype=float)
    if t.size == 0:
        return None, None
    bad = ~np.all(np.isfinite(Q), axis=0)
    if bad.any():
        k = int(np.argmax(bad))
        return f"non-finite contact force at t = {t[k]:.6g} s", None
    all_off = np.all(Q <= 0.0, axis=0)
    bounce = None
    if all_off.any():
        k = int(np.argmax(all_off))
        # the longest stretch with every wheel off the rail
        edges = np.flatnonzero(np.diff(np.concatenate([[0], all_off.astype(np.int8), [0]])))
        starts, ends = edges[::2], edges[1::2] - 1
        spans = t[ends] - t[starts]
        j = int(np.argmax(spans))
        if all_off[-1] or spans[j] > MAX_FLIGHT:
            k = int(starts[-1] if all_off[-1] else starts[j])
            return (f"contact lost on every wheel at t = {t[k]:.6g} s "
                    f"({'to the end of the run' if all_off[-1] else f'for {1e3 * spans[j]:.3g} ms'}): the "
                    "bogie left the rails"), None
        bounce = (f"every wheel off the rail at once from t = {t[k]:.6g} s (bounces of at most "
                  f"{1e3 * spans[j]:.3g} ms)")
    big = np.any(Q > BLOW_UP_FACTOR * Q0, axis=0)
    if big.any():
        k = int(np.argmax(big))
        return (f"contact force {float(Q[:, k].max()):.3g} N > {BLOW_UP_FACTOR:g} x the static wheel load at "
                f"t = {t[k]:.6g} s: the solution diverged (tighten rtol or max_step)"), None
    off = Q <= 0.0
    if off.any():
        parts = []
        for i in np.flatnonzero(off.any(axis=1)):
            k = int(np.argmax(off[i]))
            parts.append(f"{wheels[i]} from t = {t[k]:.6g} s ({100.0 * off[i].mean():.1f} % of the time)")
        note = "contact lost (lift-off) on " + ", ".join(parts)
        return None, note if bounce is None else f"{note}; {bounce}"
    return None, None
