"""Result objects: numbers, ``.to_dict()`` for JSON, ``.save()`` and ``.plot()``.

Results hold arrays and plain numbers only; plotting imports matplotlib lazily
(with the non-interactive Agg backend when no display is requested) so that
importing bogietrack has no side effects.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ._io import Result, legend_above

__all__ = ["TrackResult", "TracksComparison"]

_DIRS = ("vertical", "lateral")
_POS = ("over_sleeper", "between_sleepers")


@dataclass
class TrackResult(Result):
    """Receptances of one track: cushion model against the reference model.

    Attributes
    ----------
    name : str
        Track name.
    freqs : numpy.ndarray
        Frequencies (Hz).
    cushion : dict
        ``cushion[direction][position]`` complex receptance (m/N) of one cushion.
    reference : dict
        Same for the reference model (UIC60 Timoshenko rail on discrete supports).
    resonances_hz, reference_resonances_hz : dict
        ``{direction: {position: [f1, f2, f3]}}`` ascending (in-phase, anti-phase,
        pinned-pinned).  A reference resonance that the search did not find is NaN
        (``null`` in JSON) with ``"not found"`` in ``extra["reference_method"]``,
        which records how each was found (:func:`bogietrack.track.reference.resonances`).
    prominence, reference_prominence : dict
        Peak prominence of each resonance (<= 1: no peak).
    static_stiffness_vertical_n_per_m, static_stiffness_lateral_n_per_m : float
        Static rail-head stiffness of the mean cushion (3.5), (3.6)_1.
    extra : dict
        Further numbers (natural frequencies, reference static stiffness, ...).
    lateral_with_roll : dict, optional
        ``{position: receptance}`` of the lateral cushion with the rail roll free
        (``cushion["lateral"]`` holds it locked, as the reference has no roll).
    """

    name: str
    freqs: np.ndarray
    cushion: dict
    reference: dict
    resonances_hz: dict
    reference_resonances_hz: dict
    prominence: dict
    reference_prominence: dict
    static_stiffness_vertical_n_per_m: float
    static_stiffness_lateral_n_per_m: float
    extra: dict = field(default_factory=dict)
    lateral_with_roll: dict = None
    meta: dict = field(default_factory=dict)

    kind = "track_receptance"
    panels = (2, 2, (11.0, 7.0))

    def _summary(self):
        return ({
            "track": self.name,
            "static_stiffness_vertical_n_per_m": self.static_stiffness_vertical_n_per_m,
            "static_stiffness_lateral_n_per_m": self.static_stiffness_lateral_n_per_m,
            "resonances_hz": self.resonances_hz,
            "reference_resonances_hz": self.reference_resonances_hz,
            "prominence": self.prominence,
            "reference_prominence": self.reference_prominence,
            **self.extra,
        })

    def _arrays(self):
        arrays = {"freqs_hz": self.freqs}
        for src, d in (("cushion", self.cushion), ("reference", self.reference)):
            for di in _DIRS:
                for p in _POS:
                    if d is not None:
                        arrays[f"{src}_{di}_{p}"] = d[di][p]
        return arrays

    def _draw(self, fig, ax):
        """Figs. 2/3-style plot: |receptance| (log) and phase, vertical and lateral."""
        styles = {("cushion", "over_sleeper"): ("C0", "-"), ("cushion", "between_sleepers"): ("C3", "-"),
                  ("reference", "over_sleeper"): ("C0", "--"),
                  ("reference", "between_sleepers"): ("C3", "--")}
        for j, di in enumerate(_DIRS):
            for (src, p), (c, ls) in styles.items():
                if src == "reference" and self.reference is None:
                    continue
                a = (self.cushion if src == "cushion" else self.reference)[di][p]
                lab = f"{src}, {p.replace('_', ' ')}"
                ax[0, j].semilogy(self.freqs, np.abs(a), color=c, ls=ls, label=lab)
                ax[1, j].plot(self.freqs, np.degrees(np.angle(a)), color=c, ls=ls, label=lab)
            if di == "lateral" and self.lateral_with_roll:
                for p, c in zip(_POS, ("C0", "C3")):
                    a = self.lateral_with_roll[p]
                    ax[0, j].semilogy(self.freqs, np.abs(a), color=c, ls=":", lw=1,
                                      label=f"cushion with rail roll, {p.replace('_', ' ')}")
                    ax[1, j].plot(self.freqs, np.degrees(np.angle(a)), color=c, ls=":", lw=1)
            marks = self.reference_resonances_hz or self.resonances_hz
            for f in marks[di]["between_sleepers"]:
                if np.isfinite(f):                     # a reference resonance not found is NaN
                    ax[0, j].axvline(f, color="0.8", lw=0.8, zorder=0)
            _label_receptance_axes(ax[:, j], f"{self.name} track, {di} receptance")
        legend_above(fig, ax, ncol=3)


@dataclass
class TracksComparison(Result):
    """Several tracks compared (Fig. 5): receptances and a summary table.

    Attributes
    ----------
    results : list of TrackResult
    meta : dict
        Version, parameters and settings.
    """

    results: list
    meta: dict = field(default_factory=dict)

    kind = "tracks"
    panels = (2, 2, (11.0, 7.0))

    def __post_init__(self):
        if not self.meta:
            from .. import __version__

            self.meta = {"bogietrack_version": __version__,
                         "results": [getattr(r, "meta", {}) for r in self.results]}

    def _summary(self):
        return {r.name: r.to_dict() for r in self.results}

    def table(self):
        """Plain-text table of static stiffness and resonances (cushion / reference)."""
        rows = [f"{'track':<10} {'k_static V':>11} {'k_static L':>11}  "
                f"{'dir':<8} {'position':<17} {'cushion f1/f2/f3 (Hz)':>24}  {'reference f1/f2/f3 (Hz)':>24}"]
        for r in self.results:
            first = True
            for di in _DIRS:
                for p in _POS:
                    c = "/".join(f"{f:.0f}" for f in r.resonances_hz[di][p])
                    ref = ("/".join(f"{f:.0f}" if np.isfinite(f) else "not found"
                                    for f in r.reference_resonances_hz[di][p])
                           if r.reference_resonances_hz else "-")
                    head = (f"{r.name:<10} {r.static_stiffness_vertical_n_per_m:11.3e} "
                            f"{r.static_stiffness_lateral_n_per_m:11.3e}") if first else " " * 34
                    rows.append(f"{head}  {di:<8} {p:<17} {c:>24}  {ref:>24}")
                    first = False
        return "\n".join(rows)

    def _arrays(self):
        arrays = {}
        for r in self.results:
            arrays[f"{r.name}_freqs_hz"] = r.freqs
            for di in _DIRS:
                for p in _POS:
                    arrays[f"{r.name}_cushion_{di}_{p}"] = r.cushion[di][p]
        return arrays

    def _draw(self, fig, ax):
        """Fig. 5-style comparison of the cushion receptances of the tracks."""
        lss = ["-", "--", ":", "-."]
        for i, r in enumerate(self.results):
            for j, di in enumerate(_DIRS):
                for p, c in zip(_POS, ("C0", "C3")):
                    a = r.cushion[di][p]
                    lab = f"{r.name}, {p.replace('_', ' ')}"
                    ax[0, j].semilogy(r.freqs, np.abs(a), color=c, ls=lss[i % 4], label=lab)
                    ax[1, j].plot(r.freqs, np.degrees(np.angle(a)), color=c, ls=lss[i % 4], label=lab)
        for j, di in enumerate(_DIRS):
            _label_receptance_axes(ax[:, j], f"{di} receptance of the tracks (cushion model)")
        legend_above(fig, ax, ncol=3)


def _label_receptance_axes(column, title):
    """Title, labels and phase range of one (magnitude, phase) column of a receptance figure."""
    column[0].set_title(title)
    column[0].set_ylabel("|receptance| (m/N)")
    column[1].set_ylabel("phase (deg)")
    column[1].set_xlabel("frequency (Hz)")
    column[1].set_ylim(-185, 5)
