"""Frequency response functions of the bogie-track system, (3.14)-(3.17), Fig. 8.

A harmonic vertical force pair of unit amplitude acts between one wheel and the
rail under it (Sec. 4.2); the modal equations of :class:`bogietrack.modal.ModalModel`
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
from dataclasses import dataclass, field

import numpy as np

from .errors import ParameterError
from .peaks import _check_freqs
from .results import _figure, _save

__all__ = ["FRFResult", "frf"]

_OUTPUTS = ("wheel", "rail", "relative")


@dataclass
class FRFResult:
    """Receptances of the bogie-track system under a wheel-rail force pair (Fig. 8).

    Attributes
    ----------
    track : str
        Track name.
    wheel : str
        Excited wheel, e.g. ``"ws1/wheel1"`` (leading wheelset, right wheel).
    freqs : numpy.ndarray
        Frequencies (Hz).
    receptance : dict
        ``{"wheel", "rail", "relative"}`` complex receptances (m/N).
    contact_force_per_roughness : numpy.ndarray
        ``|Q/r|`` (N/m).
    paper_sum : numpy.ndarray or None
        (3.17) for the relative displacement, ``sum_i |V_i| |R_i|`` (>= 0),
        when requested.
    peaks_hz : dict
        Resonance peaks of ``|alpha|`` per output, ascending (prominence >= 5 %
        of the maximum).
    info : dict
        Numbers of modes, speed, spin, creep coefficient, Hertz stiffness.
    """

    track: str
    wheel: str
    freqs: np.ndarray
    receptance: dict
    contact_force_per_roughness: np.ndarray
    paper_sum: np.ndarray | None = None
    peaks_hz: dict = field(default_factory=dict)
    info: dict = field(default_factory=dict)

    def to_dict(self):
        """Summary for JSON: peaks, info and the receptance magnitudes."""
        return {"track": self.track, "wheel": self.wheel, "peaks_hz": self.peaks_hz,
                "info": self.info, "freqs_hz": self.freqs,
                "abs_receptance_m_per_n": {k: np.abs(v) for k, v in self.receptance.items()},
                "contact_force_per_roughness_n_per_m": self.contact_force_per_roughness}

    def save(self, path):
        """Write ``.json`` (summary) or ``.npz`` (complex arrays + summary).

        Parameters
        ----------
        path : str or Path

        Returns
        -------
        Path
        """
        arrays = {"freqs": self.freqs, "cfr": self.contact_force_per_roughness}
        arrays.update({f"alpha_{k}": v for k, v in self.receptance.items()})
        return _save(path, self.to_dict(), arrays)

    def plot(self, path=None, ax=None, output="wheel", label=None):
        """Magnitude of one receptance against frequency (Fig. 8 style).

        Parameters
        ----------
        path : str or Path, optional
            Save the figure there.
        ax : matplotlib Axes, optional
            Draw into it (e.g. to overlay tracks).
        output : str
            ``"wheel"``, ``"rail"``, ``"relative"`` or ``"contact_force"``.
        label : str, optional

        Returns
        -------
        matplotlib Figure
        """
        plt = _figure()
        if ax is None:
            fig, ax = plt.subplots(figsize=(7, 4))
        else:
            fig = ax.figure
        if output == "contact_force":
            y, unit = self.contact_force_per_roughness, "|Q/r| (N/m)"
        elif output in _OUTPUTS:
            y, unit = np.abs(self.receptance[output]), f"|alpha_{output}| (m/N)"
        else:
            raise ParameterError("output", output, "wheel, rail, relative or contact_force")
        ax.semilogy(self.freqs, y, label=label or self.track)
        ax.set_xlabel("frequency (Hz)")
        ax.set_ylabel(unit)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
        if path is not None:
            fig.savefig(path, dpi=120, bbox_inches="tight")
        return fig


def _peaks(freqs, y):
    import scipy.signal

    y = np.abs(y)
    idx = scipy.signal.find_peaks(y, prominence=0.05 * y.max())[0]
    return [float(freqs[i]) for i in idx]


def frf(model, freqs=None, wheel="ws1/wheel1", residual=True, formula="complex"):
    """FRF of the bogie-track system under a unit wheel-rail force pair (Sec. 4.2).

    Parameters
    ----------
    model : bogietrack.modal.ModalModel
    freqs : array_like, optional
        Frequencies (Hz); default 1-1300 Hz every 1 Hz.
    wheel : str
        ``"ws1/wheel0"`` ... ``"ws2/wheel1"`` (wheel0 = left).
    residual : bool
        Add the static residual of the truncated bending modes (recommended).
    formula : str
        ``"complex"``; ``"paper"`` also evaluates (3.17),
        ``sum_i |V_ij| |R_i|``.

    Returns
    -------
    FRFResult
    """
    from .bogie import hertz_stiffness
    from .modal import RAIL_UNDER

    if wheel not in RAIL_UNDER:
        raise ParameterError("wheel", wheel, f"one of {sorted(RAIL_UNDER)}")
    if formula not in ("complex", "paper"):
        raise ParameterError("formula", formula, "'complex' or 'paper'")
    f = np.arange(1.0, 1301.0) if freqs is None else _check_freqs(freqs)
    ws, lab = wheel.split("/")
    wu, rz = f"{ws}/u@{lab}", RAIL_UNDER[wheel]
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
        e_in = model._combo(pair, "force")
        e_out = np.abs(model._combo(pair, "response"))
        paper = np.empty(f.size)
        for k, fk in enumerate(f):
            R = np.linalg.solve(model.dynamic_matrix(2 * math.pi * fk), e_in)
            paper[k] = float(np.sum(e_out * np.abs(R)))
    peaks = {k: _peaks(f, v) for k, v in rec.items()}
    peaks["contact_force"] = _peaks(f, cfr)
    info = {"n_bending_modes": model.n_bending, "n_torsion_modes": model.n_torsion,
            "basis_f_max_hz": model.f_max, "v0_m_per_s": model.v0, "Omega_rad_per_s": model.Omega,
            "creep_damping_n_s_per_m": model.creep_coefficient, "hertz_stiffness_n_per_m": kc,
            "residual": bool(residual)}
    return FRFResult(model.track.name, wheel, f, rec, cfr, paper, peaks, info)
