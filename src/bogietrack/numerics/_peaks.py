"""Peaks of a sampled receptance: frequency, height and prominence of resonances.

Local maxima of ``|alpha(f)|`` refined by a parabola in log-log, and the
prominence measure ``P`` that tells a marked resonance (``P > 1``) from a
shoulder or a dip.  Used for the reference track (:func:`bogietrack.track.reference.resonances`),
the dynamic cushion and the comparison of the two (``bogietrack``).
"""

from __future__ import annotations

import numpy as np

from .._validation import ParameterError, check_freqs, check_int, check_number

__all__ = ["find_peaks_resonances", "peak_prominence", "peak_indices", "PROMINENCE_RATIO"]

#: Frequency ratio of the prominence measure of :func:`find_peaks_resonances`.
PROMINENCE_RATIO = 1.2


# --------------------------------------------------------------------------- peaks
def _loglog_interp(f, a, x):
    """|alpha| at ``x`` by linear interpolation in log-log (clipped to the range)."""
    return np.exp(np.interp(np.log(np.clip(x, f[0], f[-1])), np.log(f), np.log(a)))


def _peak_input(freqs, alpha):
    f = check_freqs(freqs)
    try:
        a = np.abs(np.asarray(alpha, dtype=complex)).ravel()
    except (TypeError, ValueError):
        raise ParameterError("alpha", alpha, "must be a numeric array") from None
    if a.shape != f.shape or not np.all(np.isfinite(a)):
        raise ParameterError("alpha", "array", "must be finite and as long as freqs")
    keep = (f > 0.0) & (a > 0.0)         # log-log: f = 0 and alpha = 0 samples are ignored
    f, a = f[keep], a[keep]
    if f.size < 3 or np.any(np.diff(f) <= 0.0):
        raise ParameterError("freqs", freqs, "must be strictly increasing, >= 3 positive values")
    return f, a


def peak_prominence(freqs, alpha, f_eval, value=None):
    """Prominence measure of :func:`find_peaks_resonances` evaluated at any frequency.

    Parameters
    ----------
    freqs, alpha : array_like
        Sampled receptance, as in :func:`find_peaks_resonances`.
    f_eval : float or array_like
        Frequency (Hz) at which to evaluate ``P``.
    value : float or array_like, optional
        ``|alpha(f_eval)|``; default: log-log interpolation of the samples.

    Returns
    -------
    float or numpy.ndarray
        ``|alpha(f)| / sqrt(|alpha(f / 1.2)| |alpha(1.2 f)|)``.
    """
    f, a = _peak_input(freqs, alpha)
    x = check_number("f_eval", f_eval, low=0.0, low_open=True)
    v = _loglog_interp(f, a, x) if value is None else np.asarray(value, dtype=float)
    p = v / np.sqrt(_loglog_interp(f, a, np.asarray(x) / PROMINENCE_RATIO)
                    * _loglog_interp(f, a, np.asarray(x) * PROMINENCE_RATIO))
    return float(p) if np.ndim(p) == 0 else p


def find_peaks_resonances(freqs, alpha, n=3):
    """Frequencies and prominences of the local maxima of ``|alpha(f)|``.

    A local maximum is a sample strictly above its left and not below its right
    neighbour (end samples are never peaks; samples with ``f = 0`` are
    ignored).  Its frequency and height are refined by a parabola through the
    three samples in ``(log f, log |alpha|)``.  The prominence of a peak at
    ``f_p`` is::

        P = |alpha(f_p)| / sqrt(|alpha(f_p / 1.2)| * |alpha(1.2 f_p)|)

    with ``|alpha|`` interpolated linearly in log-log and the side frequencies
    clipped to the sampled range (:func:`peak_prominence`).  ``P > 1`` is a
    marked peak, a straight line in log-log has ``P = 1``, a dip ``P < 1``.
    For a single-DOF oscillator ``P`` = 3.8, 2.08, 1.33, 1.14, 1.02 for damping
    ratios 0.05, 0.1, 0.2, 0.3, 0.5.  Used for the reference and the cushion.

    Parameters
    ----------
    freqs : array_like
        Strictly increasing frequencies (Hz), at least 3 positive ones.
    alpha : array_like
        Receptance (complex or magnitude) at ``freqs``.
    n : int or None, optional
        Number of peaks to return: the ``n`` most prominent; ``None`` = all.

    Returns
    -------
    f_peaks : numpy.ndarray
        Peak frequencies (Hz), ascending.
    prominence : numpy.ndarray
        Prominence of each peak (same order).
    """
    f, a = _peak_input(freqs, alpha)
    if n is not None:
        n = check_int("n", n, 1)
    i = peak_indices(a)
    x, y = np.log(f), np.log(a)
    x0, x1, x2, y0, y1, y2 = x[i - 1], x[i], x[i + 1], y[i - 1], y[i], y[i + 1]
    den = (x1 - x0) * (y1 - y2) - (x1 - x2) * (y1 - y0)
    num = (x1 - x0) ** 2 * (y1 - y2) - (x1 - x2) ** 2 * (y1 - y0)
    with np.errstate(divide="ignore", invalid="ignore"):
        xv = np.clip(np.where(den != 0.0, x1 - 0.5 * num / den, x1), x0, x2)
    yv = (y0 * (xv - x1) * (xv - x2) / ((x0 - x1) * (x0 - x2))      # parabola at the vertex
          + y1 * (xv - x0) * (xv - x2) / ((x1 - x0) * (x1 - x2))
          + y2 * (xv - x0) * (xv - x1) / ((x2 - x0) * (x2 - x1)))
    fp = np.exp(xv)
    prom = np.atleast_1d(peak_prominence(f, a, fp, np.exp(np.maximum(yv, y1)))) if len(fp) else fp
    if n is not None and len(fp) > n:
        keep = np.sort(np.argsort(-prom, kind="stable")[:n])
        fp, prom = fp[keep], prom[keep]
    return fp, prom


def peak_indices(y, rel_prominence=0.0, n=None):
    """Indices of the local maxima of a sampled curve, the one peak picker of bogietrack.

    A peak is a sample above both neighbours (a flat top counts once, at its
    middle; end samples are never peaks), as :func:`scipy.signal.find_peaks`.

    Parameters
    ----------
    y : array_like
        Real samples (e.g. ``|alpha(f)|`` or an amplitude spectrum).
    rel_prominence : float
        Keep only peaks whose prominence is at least this fraction of ``max(y)``.
    n : int, optional
        Keep the ``n`` highest peaks.

    Returns
    -------
    numpy.ndarray of int
        Ascending indices.
    """
    import scipy.signal

    y = np.asarray(y, dtype=float)
    if y.size < 3:
        return np.zeros(0, dtype=int)
    prom = None if rel_prominence <= 0.0 else rel_prominence * float(np.max(y))
    idx = scipy.signal.find_peaks(y, prominence=prom)[0]
    if n is not None and idx.size > n:
        idx = np.sort(idx[np.argsort(-y[idx], kind="stable")[:n]])
    return idx
