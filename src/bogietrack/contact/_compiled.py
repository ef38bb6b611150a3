"""Optional compiled kernel of the strip creep law for the few contacts of a bogie.

The closed-form strip law of :mod:`bogietrack.contact` costs about 25 µs for the
four wheels in plain Python floats (numpy's per-call overhead is larger still);
the time simulation calls it once per right-hand-side evaluation.  With the
optional extra ``bogietrack[fast]`` (numba) the same formulas are
compiled (the very functions of :mod:`bogietrack.contact`, ``strip_contact`` and
``strip_point``, so there is one source of the formulas).  Nothing is imported or compiled until the
first call of :func:`strip_kernel`; without numba it returns ``None`` and the
float path is used.  ``BOGIETRACK_NO_NUMBA=1`` disables the kernel.
"""

from __future__ import annotations

import os

__all__ = ["strip_kernel", "strip_contact_kernel"]

_KERNEL = {}


def _make():
    import numba
    import numpy as np

    from ._creep import strip_contact, strip_point

    point = numba.njit(strip_point)
    # strip_contact calls strip_point by its global name; numba resolves globals when
    # it compiles, so the compiled copy gets the compiled callee
    contact = numba.njit(_rebind(strip_contact, strip_point=point))

    @numba.njit
    def strip_forces(load, xi, eta, phi, rows, consts, out):     # pragma: no cover (compiled)
        lx, ly, ls, mu, ks, km = consts
        for k in range(load.shape[0]):
            fx, fy, mz, s = contact(load[k], xi[k], eta[k], phi[k], rows, lx, ly, ls, mu, ks, km)
            out[0, k] = fx
            out[1, k] = fy
            out[2, k] = mz
            out[3, k] = s
        return out

    z = np.zeros(1)
    strip_forces(z, z, z, z, ((0.0,) * 5,) * 4, (0.0,) * 6, np.zeros((4, 1)))
    _KERNEL["contact"] = contact
    return strip_forces


def _rebind(fn, **names):
    """A copy of ``fn`` whose globals have ``names`` replaced (for numba)."""
    import types

    g = dict(fn.__globals__)
    g.update(names)
    return types.FunctionType(fn.__code__, g, fn.__name__, fn.__defaults__, fn.__closure__)


def strip_kernel():
    """The compiled strip-law kernel, or ``None`` (numba missing or disabled).

    Returns
    -------
    callable or None
        ``kernel(load, xi, eta, phi, rows, consts, out) -> out`` with ``rows``,
        ``consts`` the tuples of :class:`bogietrack.contact.WheelRailContact` and
        ``out`` of shape (4, n): Fx, Fy, Mz, sigma.
    """
    if os.environ.get("BOGIETRACK_NO_NUMBA", "") not in ("", "0"):
        return None
    if "k" not in _KERNEL:
        try:
            _KERNEL["k"] = _make()
        except ImportError:
            _KERNEL["k"] = None
    return _KERNEL["k"]


def strip_contact_kernel():
    """The compiled one-contact strip law (``strip_contact`` of the float path), or ``None``.

    For compiled callers (the right-hand side kernel of the time simulation):
    ``contact(q, xi, eta, phi, rows, lx, ly, ls, mu, ks, km) -> (Fx, Fy, Mz, sigma)``
    with the arguments of :attr:`bogietrack.contact.WheelRailContact.strip_arguments`.

    Returns
    -------
    numba dispatcher or None
    """
    if strip_kernel() is None:
        return None
    return _KERNEL["contact"]
