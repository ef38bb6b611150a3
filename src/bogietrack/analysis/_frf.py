"""Frequency response functions of the bogie-track system, (3.14)-(3.17), Fig. 8.

A harmonic vertical force pair of unit amplitude acts between one wheel and the
rail under it (Sec. 4.2); the modal equations of :class:`bogietrack.analysis.ModalModel`
(bending and torsion bases, projected damping, gyroscopic couples, linearised
creep) give the complex receptances of

* the wheel (``u`` at the wheel, z downwards as in (3.4)_5),
* the rail under it (``z_3``),
* the wheel-rail relative displacement (the "contact receptance"),

and from the last the contact force per unit roughness amplitude,
``|Q/r| = k_C |1 - k_C alpha_rel|`` (a roughness ``r`` acts as the force pair
``k_C r``; docs/model.md).  The modal sum is completed by the static residual of
the modes above the basis (mode-acceleration correction) unless
``residual=False``.  ``formula="paper"`` also returns (3.17) with the modal values taken by
magnitude, ``h_j = sum_i |V_ij| |R_i|`` (modal amplitudes without their
phases; non-negative, an upper bound of the complex receptance of the
same modal series).
"""

from __future__ import annotations

import math

import numpy as np

from .._validation import ParameterError
from .._validation import check_freqs
from ..numerics import peak_indices
from ..defaults import FRF_DF, FRF_F_MAX, FRF_F_MIN, FRF_WHEEL, WHEEL_RINGS, WHEELS
from ..results import FRFResult

__all__ = ["frf"]

def _peaks(freqs, y):
    return [float(freqs[i]) for i in peak_indices(np.abs(y), rel_prominence=0.05)]


def frf(model, freqs=None, wheel=FRF_WHEEL, residual=True, formula="complex"):
    """FRF of the bogie-track system under a unit wheel-rail force pair (Sec. 4.2).

    Parameters
    ----------
    model : bogietrack.analysis.ModalModel
    freqs : array_like, optional
        Frequencies (Hz); default 1-1300 Hz every 1 Hz.
    wheel : str
        One of :data:`bogietrack.defaults.WHEELS` (``"ws1/left"`` ... ``"ws2/right"``).
    residual : bool
        Add the static residual of the truncated bending modes (recommended).
    formula : str
        ``"complex"``; ``"paper"`` also evaluates (3.17),
        ``sum_i |V_ij| |R_i|``.

    Returns
    -------
    FRFResult
    """
    from ..bogie import hertz_stiffness
    from ._modal_equations import RAIL_UNDER

    if wheel not in WHEEL_RINGS:
        raise ParameterError("wheel", wheel, f"one of {', '.join(WHEELS)}")
    if formula not in ("complex", "paper"):
        raise ParameterError("formula", formula, "'complex' or 'paper'")
    f = np.arange(FRF_F_MIN, FRF_F_MAX + 0.5 * FRF_DF, FRF_DF) if freqs is None else check_freqs(freqs)
    ring = WHEEL_RINGS[wheel]
    ws, lab = ring.split("/")
    wu, rz = f"{ws}/u@{lab}", RAIL_UNDER[ring]
    pair = {wu: 1.0, rz: -1.0}
    outs = {"wheel": {wu: 1.0}, "rail": {rz: 1.0}, "relative": pair}
    X = model.receptance(f, pair, list(outs.values()))
    rec = {}
    for k, (name, o) in enumerate(outs.items()):
        rec[name] = X[k] + (model.static_residual(pair, o) if residual else 0.0)
    kc = hertz_stiffness(model.bogie, model.track)
    cfr = kc * np.abs(1.0 - kc * rec["relative"])
    paper = None
    if formula == "paper":
        e_in = model.combination(pair, "force")
        e_out = np.abs(model.combination(pair, "response"))
        paper = np.empty(f.size)
        for k, fk in enumerate(f):
            R = np.linalg.solve(model.dynamic_matrix(2 * math.pi * fk), e_in)
            paper[k] = float(np.sum(e_out * np.abs(R)))
    peaks = {k: _peaks(f, v) for k, v in rec.items()}
    peaks["contact_force"] = _peaks(f, cfr)
    info = {"n_bending_modes": model.n_bending, "n_torsion_modes": model.n_torsion,
            "basis_f_max_hz": model.basis_f_max, "v0_m_per_s": model.v0, "Omega_rad_per_s": model.Omega,
            "creep_damping_n_s_per_m": model.creep_coefficient, "hertz_stiffness_n_per_m": kc,
            "residual": bool(residual)}
    return FRFResult(model.track.name, wheel, f, rec, cfr, paper, peaks, info)
