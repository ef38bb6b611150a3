"""Result of the frequency-response analysis (3.14)-(3.17), Fig. 8."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .._validation import ParameterError, check_bool
from ._io import Result, legend_beside

__all__ = ["FRFResult"]

_OUTPUTS = ("wheel", "rail", "relative")


@dataclass
class FRFResult(Result):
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
    meta : dict
        Version, parameters and settings.
    """

    track: str
    wheel: str
    freqs: np.ndarray
    receptance: dict
    contact_force_per_roughness: np.ndarray
    paper_sum: np.ndarray | None = None
    peaks_hz: dict = field(default_factory=dict)
    info: dict = field(default_factory=dict)
    meta: dict = field(default_factory=dict)

    kind = "frf"
    panels = (1, 1, (7.0, 4.0))

    def _summary(self):
        return {"track": self.track, "wheel": self.wheel, "peaks_hz": self.peaks_hz,
                "info": self.info, "freqs_hz": self.freqs,
                "abs_receptance_m_per_n": {k: np.abs(v) for k, v in self.receptance.items()},
                "contact_force_per_roughness_n_per_m": self.contact_force_per_roughness}

    def _arrays(self):
        arrays = {"freqs": self.freqs, "cfr": self.contact_force_per_roughness}
        arrays.update({f"alpha_{k}": v for k, v in self.receptance.items()})
        return arrays

    def title(self):
        """The figure title: the excited wheel (first line), the speed and the spin (second line)."""
        side = {"ws1": "leading", "ws2": "trailing"}
        ws, wh = self.wheel.split("/")
        v0, Om = self.info.get("v0_m_per_s"), self.info.get("Omega_rad_per_s")
        run = ([] if v0 is None else [f"v0 = {v0:g} m/s"]) + ([] if Om is None else [f"Omega = {Om:.4g} rad/s"])
        return (f"FRF, unit force pair at {self.wheel} ({side.get(ws, ws)} wheelset, {wh} wheel)"
                + ("\n" + ", ".join(run) if run else ""))

    def _draw(self, fig, axes, output="wheel", label=None, log_f=True):
        """Magnitude of one receptance against frequency (Fig. 8 style).

        ``output``: ``"wheel"``, ``"rail"``, ``"relative"`` or ``"contact_force"``;
        ``label``: legend entry (default the track name); ``log_f``: a logarithmic
        frequency axis (default; the peaks lie in 0-250 Hz of 0-1300 Hz), False for
        a linear one as in the paper's Fig. 8.  The title names the excited wheel,
        the speed and the spin; the legend is to the right of the axes.  Pass the
        same Axes to several results to overlay tracks.
        """
        ax = axes[0, 0]
        if output == "contact_force":
            y, unit = self.contact_force_per_roughness, "|Q/r| (N/m)"
        elif output in _OUTPUTS:
            y, unit = np.abs(self.receptance[output]), f"|alpha_{output}| (m/N)"
        else:
            raise ParameterError("output", output, "wheel, rail, relative or contact_force")
        log_f = check_bool("log_f", log_f)
        ax.semilogy(self.freqs, y, label=label or self.track)
        if log_f and np.all(self.freqs > 0):
            ax.set_xscale("log")
        else:
            ax.set_xscale("linear")
        ax.set_title(self.title(), fontsize=10)
        ax.set_xlabel("frequency (Hz)")
        ax.set_ylabel(unit)
        ax.grid(True, which="both", alpha=0.3)
        legend_beside(fig, [(ax, None, None, ())])
