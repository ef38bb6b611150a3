"""Natural-vibration results of the bogie-track system and their figures (Figs. 6, 7, Campbell).

:class:`ModesResult` is returned by :meth:`bogietrack.system.System.modes` and by
:func:`modes_result`; it has ``to_dict()``, ``save(path)`` (``.json``/``.npz``) and
``plot(path_or_dir)``.
"""

from __future__ import annotations

import math
import textwrap
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .bogie import BogieModel
from .mode_characters import PAPER_HARD_120_8, match_paper_modes
from .errors import ParameterError, check_number
from .results import _figure, _jsonable, _save

__all__ = ["ModesResult", "modes_result", "plot_bending_modes", "plot_torsion_modes",
           "plot_campbell"]


@dataclass
class ModesResult:
    """Natural frequencies, characters and mode shapes of the bogie-track system (Sec. 4.1).

    Attributes
    ----------
    bogie, track : str
        Preset names (``track`` is ``None`` without track).
    Omega : float
        Wheelset spin (rad/s).
    f_max : float
        Upper frequency of the bending search (Hz).
    bending : list of NaturalMode
    torsion_wheelset : list of NaturalMode
        Elastic torsion modes of one wheelset (0 Hz rigid rotation not listed).
    torsion_bogie : list of NaturalMode
        In-phase/anti-phase pairs of both wheelsets.
    lateral_track, lateral_bogie : list of NaturalMode
        (3.6)_1 and (3.6)_2.
    shapes : list of dict
        :meth:`bogietrack.bogie.BogieModel.shapes` of each bending mode.
    torsion_shapes : dict
        ``y`` and ``Theta`` (one row per single-wheelset torsion mode).
    campbell : dict or None
        :meth:`bogietrack.bogie.BogieModel.campbell`.
    """

    bogie: str
    track: str | None
    Omega: float
    f_max: float
    bending: list
    torsion_wheelset: list
    torsion_bogie: list
    lateral_track: list
    lateral_bogie: list
    shapes: list = field(default_factory=list, repr=False)
    torsion_shapes: dict = field(default_factory=dict, repr=False)
    campbell: dict | None = None
    torsion_f_max: float = 1300.0
    dof_names: list = field(default_factory=list, repr=False)

    def paper_match(self):
        """Paper modes 1-12 matched by character: ``[{"mode", "paper_hz", "f_hz", "residual_percent", "description"}]``."""
        out = []
        for (k, m), ft in zip(match_paper_modes(self.bending), PAPER_HARD_120_8):
            out.append({"mode": k, "paper_hz": ft, "f_hz": None if m is None else m.f_hz,
                        "residual_percent": None if m is None else 100 * (m.f_hz / ft - 1),
                        "description": None if m is None else m.description})
        return out

    def to_dict(self):
        """JSON-ready summary: ascending frequency lists and per-mode descriptions."""
        modes = ([m.to_dict() for m in self.bending] + [m.to_dict() for m in self.torsion_bogie]
                 + [m.to_dict() for m in self.lateral_track] + [m.to_dict() for m in self.lateral_bogie])
        d = {
            "bogie": self.bogie, "track": self.track, "omega_rad_s": self.Omega,
            "f_max_hz": self.f_max, "torsion_f_max_hz": self.torsion_f_max,
            "bending_hz": [m.f_hz for m in self.bending],
            "torsion_hz": [m.f_hz for m in self.torsion_bogie],
            "torsion_wheelset_hz": [m.f_hz for m in self.torsion_wheelset],
            "lateral_track_hz": [m.f_hz for m in self.lateral_track],
            "lateral_bogie_hz": [m.f_hz for m in self.lateral_bogie],
            "modes": modes,
            "paper_modes": self.paper_match() if self.track is not None else None,
        }
        if self.campbell is not None:
            d["campbell"] = self.campbell
        return _jsonable(d)

    def save(self, path):
        """Write ``.json`` (summary) or ``.npz`` (summary, ``U1, W1, U2, W2`` on ``y``,
        ``Theta`` on ``y_torsion``, and the full bending eigenvectors ``bending_vectors``
        (columns, gamma^2 = 1) with their ``dof_names`` -- every discrete coordinate).

        Parameters
        ----------
        path : str or path-like
        """
        arrays = {}
        if self.shapes:
            arrays["y"] = self.shapes[0]["y"]
            for key in ("U1", "W1", "U2", "W2"):
                arrays[key] = np.array([s[key] for s in self.shapes])
        if self.bending and self.bending[0].mode is not None:
            arrays["bending_vectors"] = np.array([m.mode.vector for m in self.bending]).T
            arrays["bending_hz"] = np.array([m.f_hz for m in self.bending])
            arrays["dof_names"] = np.array(self.dof_names)
        if self.torsion_shapes:
            arrays["y_torsion"] = self.torsion_shapes["y"]
            arrays["Theta"] = self.torsion_shapes["Theta"]
        return _save(path, self.to_dict(), arrays)

    def plot(self, path=None):
        """Write the Fig. 6-, Fig. 7-style figures and the Campbell diagram.

        Parameters
        ----------
        path : str or path-like, optional
            A directory (created if needed; files ``fig06_bending_modes.png``,
            ``fig07_torsion_modes.png``, ``campbell.png``) or a file name for the
            bending figure (the others get ``_torsion``/``_campbell`` suffixes).
            ``None``: return the figures.

        Returns
        -------
        list of matplotlib.figure.Figure or list of Path
        """
        figs = [plot_bending_modes(self), plot_torsion_modes(self)]
        names = ["fig06_bending_modes.png", "fig07_torsion_modes.png"]
        if self.campbell is not None:
            figs.append(plot_campbell(self.campbell))
            names.append("campbell.png")
        if path is None:
            return figs
        p = Path(path)
        if p.suffix:
            files = [p] + [p.with_name(f"{p.stem}_{s}{p.suffix}") for s in ("torsion", "campbell")]
        else:
            p.mkdir(parents=True, exist_ok=True)
            files = [p / n for n in names]
        out = []
        for fig, f in zip(figs, files):
            fig.savefig(f, dpi=110)
            out.append(f)
        plt = _figure()
        for fig in figs:
            plt.close(fig)
        return out


def modes_result(bogie, track, *, Omega=120.8, f_max=250.0, torsion_f_max=1300.0,
                 campbell=None, f_max_campbell=None, bogie_name=None, track_name=None,
                 workers=None):
    """Run every natural-vibration analysis of Sec. 3.1 and collect a :class:`ModesResult`.

    Parameters
    ----------
    bogie : Bogie
    track : Track or None
    Omega : float
        Spin (rad/s).
    f_max : float
        Bending range (Hz).
    torsion_f_max : float
        Torsion range (Hz).
    campbell : sequence of float, optional
        Spin values (rad/s) for a Campbell diagram (e.g. ``numpy.linspace(0, 250, 26)``).
    f_max_campbell : float, optional
        Frequency range of the Campbell diagram (default ``f_max``).
    bogie_name, track_name : str, optional
        Names for the summary (default the preset names).
    workers : int, optional
        Processes for the Campbell diagram (``-1``: every core), see
        :meth:`bogietrack.bogie.BogieModel.campbell`.

    Returns
    -------
    ModesResult
    """
    Omega = check_number("Omega", Omega, low=0.0, high=1e4)
    bm = BogieModel(bogie, track)
    bending = bm.bending(f_max, Omega=Omega)
    shapes = [bm.shapes(m) for m in bending]
    tw = bm.torsion(torsion_f_max, bogie=False)
    tb = bm.torsion(torsion_f_max, bogie=True)
    y = np.linspace(0.0, bm.wheelset.length, 161)
    th = np.array([bm.wheelset.torsion_shape(m.mode.vector, m.mode.omega, y)[0] for m in tw]) \
        if tw else np.zeros((0, len(y)))
    cd = None
    if campbell is not None:
        cd = bm.campbell(np.asarray(campbell, dtype=float), f_max_campbell or f_max, workers=workers)
    return ModesResult(bogie_name or bogie.name, track_name or (track.name if track is not None else None),
                       float(Omega), float(f_max), bending, tw, tb, bm.lateral_track(),
                       bm.lateral_bogie(), shapes, {"y": y, "Theta": th}, cd, float(torsion_f_max),
                       list(bm.assembly.dof_names))


# ----------------------------------------------------------------------------- figures
_COLORS = {"U1": "red", "W1": "blue", "U2": "green", "W2": "black"}


def plot_bending_modes(result, modes=None, ncols=4):
    """Fig. 6-style figure: vertical and horizontal projections of both wheelsets
    joined to the frame corners, one panel per bending mode.

    Red/blue: vertical (U) / horizontal (W) projection of wheelset 1; green/black:
    wheelset 2.  Wheelset 1 is drawn at height +1, wheelset 2 at -1; the bars join
    the axle-box ends of each projection to the points of the frame corners
    (``z_L, z_R`` in the vertical, ``x_L, x_R`` in the horizontal projection).
    Complex (Omega != 0) shapes: each projection in its phase of largest real part.

    Parameters
    ----------
    result : ModesResult
    modes : sequence of int, optional
        Indices of the bending modes to draw (default all).
    ncols : int
        Panels per row.

    Returns
    -------
    matplotlib.figure.Figure
    """
    plt = _figure()
    idx = list(range(len(result.bending))) if modes is None else list(modes)
    n = max(1, len(idx))
    nrows = int(math.ceil(n / ncols))
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.2 * ncols, 2.6 * nrows), squeeze=False)
    for ax in axes.ravel():
        ax.set_axis_off()
    for p, i in enumerate(idx):
        ax = axes.ravel()[p]
        s, m = result.shapes[i], result.bending[i]
        fr = s["frame"]
        # Omega != 0: u and w whirl in quadrature; each projection is shown in its own
        # phase of largest real part (common to both wheelsets and the frame corners)
        real, corners = {}, {}
        for keys_p, ck in ((("U1", "U2"), ("z_L", "z_R")), (("W1", "W2"), ("x_L", "x_R"))):
            vec = np.concatenate([np.atleast_1d(s[k]) for k in keys_p] + [np.array([fr[c] for c in ck])])
            ph = np.exp(-0.5j * np.angle(np.sum(vec * vec))) if np.iscomplexobj(vec) else 1.0
            real.update({k: np.real(s[k] * ph) for k in keys_p})
            corners.update({c: float(np.real(fr[c] * ph)) for c in ck})
        keys = ("U1", "W1", "U2", "W2")
        scale = max(max(np.abs(real[k]).max() for k in keys), max(abs(v) for v in corners.values()), 1e-30)
        y = s["y"]
        L = y[-1]
        for k in keys:
            base = 1.0 if k.endswith("1") else -1.0
            c = _COLORS[k]
            ax.plot(y, base + 0.8 * real[k] / scale, color=c, lw=1.2)
            left, right = ("z_L", "z_R") if k[0] == "U" else ("x_L", "x_R")
            for yend, ck, ye, iend in ((0.0, left, -0.15 * L, 0), (L, right, 1.15 * L, -1)):
                yc = base + 0.8 * corners[ck] / scale
                ax.plot([yend, ye], [base + 0.8 * real[k][iend] / scale, yc], color=c, lw=0.8)
                ax.plot([ye], [yc], "o", color=c, ms=2.5)
        ax.axhline(1.0, color="0.85", lw=0.5, zorder=0)
        ax.axhline(-1.0, color="0.85", lw=0.5, zorder=0)
        ax.set_xlim(-0.25 * L, 1.25 * L)
        ax.set_ylim(-2.0, 2.0)
        ax.set_title(f"f{i + 1} = {m.f_hz:.3f} Hz", fontsize=8)
        ax.text(0.5, -0.02, textwrap.fill(m.description, 48), transform=ax.transAxes,
                ha="center", va="top", fontsize=5.5)
    where = f"on the {result.track} track" if result.track else "without track"
    fig.suptitle(f"Bending eigenmodes, {result.bogie} {where}, "
                 f"Omega = {result.Omega:g} rad/s (red/blue: wheelset 1 U/W, green/black: wheelset 2 U/W)",
                 fontsize=9)
    fig.subplots_adjust(left=0.02, right=0.98, top=1 - 0.9 / fig.get_figheight(), bottom=0.04,
                        wspace=0.1, hspace=0.75)
    return fig


def plot_torsion_modes(result):
    """Fig. 7-style figure: torsional eigenfunctions Theta(y) of the single wheelset.

    Parameters
    ----------
    result : ModesResult

    Returns
    -------
    matplotlib.figure.Figure
    """
    plt = _figure()
    n = max(1, len(result.torsion_wheelset))
    fig, axes = plt.subplots(n, 1, figsize=(7, 1.9 * n + 0.6), squeeze=False, sharex=True)
    y = result.torsion_shapes.get("y", np.zeros(1))
    for k, m in enumerate(result.torsion_wheelset):
        ax = axes[k, 0]
        th = result.torsion_shapes["Theta"][k]
        ax.plot(y, th / np.abs(th).max(), color="C3")
        ax.axhline(0.0, color="0.6", lw=0.6)
        ax.set_ylim(-1.2, 1.2)
        ax.set_ylabel("Theta")
        ax.set_title(textwrap.fill(f"{m.f_hz:.2f} Hz: {m.description}", 95), fontsize=8)
    axes[-1, 0].set_xlabel("y (m)")
    fig.suptitle(f"Torsional eigenmodes of the single wheelset (0-{result.torsion_f_max:g} Hz)",
                 fontsize=9)
    fig.tight_layout()
    return fig


def plot_campbell(campbell):
    """Campbell diagram: bending natural frequencies against Omega, forward/backward whirl marked.

    Parameters
    ----------
    campbell : dict
        :meth:`bogietrack.bogie.BogieModel.campbell`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if not campbell or not campbell.get("omega_rad_s"):
        raise ParameterError("campbell", campbell, "a non-empty Campbell diagram")
    plt = _figure()
    fig, ax = plt.subplots(figsize=(7, 5))
    mk = {"forward": ("^", "C3"), "backward": ("v", "C0"), None: ("o", "0.4")}
    seen = set()
    for Om, fs, ws in zip(campbell["omega_rad_s"], campbell["f_hz"], campbell["whirl"]):
        for f, w in zip(fs, ws):
            m, c = mk.get(w, mk[None])
            lab = (w or "Omega = 0") if (w not in seen) else None
            seen.add(w)
            ax.plot(Om, f, m, color=c, ms=3, label=lab)
    ax.set_xlabel("Omega (rad/s)")
    ax.set_ylabel("natural frequency (Hz)")
    ax.set_title("Campbell diagram of the bending modes (forward ^ / backward v whirl)")
    ax.legend(loc="upper left", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig
