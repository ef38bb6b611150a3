"""Result of a parameter sweep: the summary table per case and the resonance map."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .._validation import ParameterError
from ._io import Result, legend_beside

__all__ = ["SweepResult", "SWEEP_COLUMNS"]

#: Columns of the sweep table: (name, unit, description).
SWEEP_COLUMNS = (
    ("v0", "m/s", "train speed"), ("curve_radius", "m", "curve radius (inf: straight)"),
    ("cant", "m", "cant"), ("amplitude", "1", "factor on the excitation amplitudes"),
    ("Omega", "rad/s", "wheelset spin"), ("sleeper_hz", "Hz", "sleeper passing v0/l_s"),
    ("unbalance_hz", "Hz", "Omega/2pi"),
    ("Q_max", "N", "largest contact force, any wheel"), ("Q_min", "N", "smallest contact force, any wheel"),
    ("Q_amplitude", "N", "largest (max - min)/2 of a wheel's contact force"),
    ("torque_max", "N m", "largest |axle torque|, any wheel-disk section"),
    ("torque_amplitude", "N m", "largest (max - min)/2 of an axle torque"),
    ("slip_max", "1", "largest tangential slip (1 = full slip)"),
    ("success", "1", "1 if the integration reached t_end"),
)


@dataclass
class SweepResult(Result):
    """Summary of every case of a sweep, and the FRF of each case for the resonance map.

    Attributes
    ----------
    cases : list of dict
        Per case: ``key``, ``track``, ``file`` (its simulation result) and the
        values of :data:`SWEEP_COLUMNS`.
    table : dict
        ``{column: numpy.ndarray}`` over the cases (:data:`SWEEP_COLUMNS`).
    freqs : numpy.ndarray
        FRF frequencies (Hz).
    cfr : numpy.ndarray (n_cases, n_freqs)
        ``|Q/r|`` (N/m) of each case (force pair at the wheel ``frf_wheel``).
    peaks_hz : list of list
        FRF peaks of ``|Q/r|`` per case.
    frf_wheel : str
        Excited wheel of the FRF.
    settings : dict
        The sweep's settings (grid, simulation, excitations).
    meta : dict
        Version, parameters and settings.
    """

    cases: list
    table: dict
    freqs: np.ndarray
    cfr: np.ndarray
    peaks_hz: list
    frf_wheel: str = "ws1/right"
    settings: dict = field(default_factory=dict)
    meta: dict = field(default_factory=dict)

    kind = "sweep"
    panels = (2, 1, (8.0, 8.0))

    def _summary(self):
        return {"cases": self.cases, "settings": self.settings, "frf_wheel": self.frf_wheel,
                "peaks_hz": self.peaks_hz,
                "columns": [{"name": n, "unit": u, "description": d} for n, u, d in SWEEP_COLUMNS]}

    def _arrays(self):
        arrays = {f"case_{k}": v for k, v in self.table.items()}
        arrays["freqs"] = self.freqs
        arrays["cfr"] = self.cfr
        return arrays

    def text_table(self):
        """The summary table as aligned text (kN, N m).

        Returns
        -------
        str
        """
        head = (f"{'track':>10} {'v0 m/s':>7} {'R0 m':>8} {'cant m':>6} {'ampl':>5} {'Qmax kN':>8} "
                f"{'Qmin kN':>8} {'Qamp kN':>8} {'Tmax Nm':>8} {'Tamp Nm':>8} {'slip':>6} ok")
        rows = [head]
        for c in self.cases:
            R = c["curve_radius"]
            rows.append(f"{c['track']:>10} {c['v0']:7.2f} {('inf' if R is None or math.isinf(R) else f'{R:.0f}'):>8} "
                        f"{c['cant']:6.3f} {c['amplitude']:5.2f} {c['Q_max'] / 1e3:8.2f} "
                        f"{c['Q_min'] / 1e3:8.2f} {c['Q_amplitude'] / 1e3:8.2f} {c['torque_max']:8.0f} "
                        f"{c['torque_amplitude']:8.0f} {c['slip_max']:6.3f} {'y' if c['success'] else 'n'}")
        return "\n".join(rows)

    def _draw(self, fig, axes, track=None, f_range=(5.0, 400.0)):
        """Resonance map: the excitation lines v0/l_s, Omega/2pi, 2 Omega/2pi over |Q/r|(v0, f)
        and the FRF peaks (top), the simulated Q and torque amplitudes against speed (bottom).

        ``track``: the track drawn when the sweep has several (default the first);
        ``f_range``: frequency axis (Hz, logarithmic).
        """
        tracks = sorted({c["track"] for c in self.cases})
        track = tracks[0] if track is None else track
        if track not in tracks:
            raise ParameterError("track", track, f"one of {', '.join(tracks)}")
        idx = [i for i, c in enumerate(self.cases) if c["track"] == track]
        idx.sort(key=lambda i: self.cases[i]["v0"])
        v = np.array([self.cases[i]["v0"] for i in idx])
        ax, bx = axes[0, 0], axes[1, 0]
        ls = self.cases[idx[0]]["sleeper_hz"] / v[0] if v[0] else 0.0
        r0 = v[0] / self.cases[idx[0]]["Omega"]
        cbar = None
        if self.cfr.size and len(idx) > 1:
            img = np.log10(np.maximum(self.cfr[idx], 1e-30))
            mesh = ax.pcolormesh(v, self.freqs, img.T, shading="nearest", cmap="Greys", alpha=0.8)
            cbar = fig.colorbar(mesh, ax=ax, label="log10 |Q/r| (N/m)", pad=0.01)
        for k, i in enumerate(idx):
            p = self.peaks_hz[i]
            ax.plot([self.cases[i]["v0"]] * len(p), p, "k.", ms=4, label="FRF peaks" if k == 0 else None)
        vv = np.linspace(v.min(), v.max(), 50)
        ax.plot(vv, vv * ls, "C0-", lw=2, label="v0 / l_s (sleeper passing)")
        ax.plot(vv, vv / r0 / (2 * np.pi), "C3-", lw=2, label="Omega / 2 pi (unbalance)")
        ax.plot(vv, 2 * vv / r0 / (2 * np.pi), "C3--", lw=2, label="2 Omega / 2 pi")
        ax.set_yscale("log")
        ax.set(xlabel="train speed v0 (m/s)", ylabel="frequency (Hz)", ylim=tuple(f_range),
               title=f"resonance map, {track} track (FRF at {self.frf_wheel})")
        qa = np.array([self.cases[i]["Q_amplitude"] for i in idx]) / 1e3
        ta = np.array([self.cases[i]["torque_amplitude"] for i in idx])
        bx.plot(v, qa, "C0o-", label="Q amplitude (kN)")
        bx.set(xlabel="train speed v0 (m/s)", ylabel="Q amplitude (kN)", title="simulated amplitudes")
        bx.grid(True, alpha=0.3)
        cx = bx.twinx()
        cx.plot(v, ta, "C3s--", label="torque amplitude (N m)")
        cx.set_ylabel("torque amplitude (N m)")
        pad = 0.02 * (v.max() - v.min()) if v.size > 1 else 1.0
        for a in (ax, bx):
            a.set_xlim(v.min() - pad, v.max() + pad)
        # legends to the right, outside the map (and its colour bar) and the amplitude axes
        h1, l1 = bx.get_legend_handles_labels()
        h2, l2 = cx.get_legend_handles_labels()
        legend_beside(fig, [(ax, None, None, (cbar.ax,) if cbar is not None else ()),
                            (bx, h1 + h2, l1 + l2, (cx,))])
