"""Natural-vibration results of the bogie-track system and their figures (Figs. 6, 7, Campbell).

:class:`ModesResult` is returned by :meth:`bogietrack.System.modes` and by
:func:`modes_result`; it has ``to_dict()``, ``save(path)`` (``.json``/``.npz``) and
``plot(path_or_dir)``.
"""

from __future__ import annotations

import math
import textwrap
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..bogie import PAPER_HARD_120_8, match_paper_modes
from .._validation import ParameterError
from ._io import Result, check_figure_path, legend_beside, new_figure, save_figure

__all__ = ["ModesResult", "plot_bending_modes", "plot_torsion_modes",
           "plot_campbell"]


@dataclass
class ModesResult(Result):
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
    meta : dict
        Version, parameters and settings.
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
    meta: dict = field(default_factory=dict)

    kind = "modes"
    FIGURES = ("bending", "torsion", "campbell")

    def paper_match(self):
        """Paper modes 1-12 matched by character: ``[{"mode", "paper_hz", "f_hz", "residual_percent", "description"}]``."""
        out = []
        for (k, m), ft in zip(match_paper_modes(self.bending), PAPER_HARD_120_8):
            out.append({"mode": k, "paper_hz": ft, "f_hz": None if m is None else m.f_hz,
                        "residual_percent": None if m is None else 100 * (m.f_hz / ft - 1),
                        "description": None if m is None else m.description})
        return out

    def _summary(self):
        modes = ([m.to_dict() for m in self.bending] + [m.to_dict() for m in self.torsion_bogie]
                 + [m.to_dict() for m in self.lateral_track] + [m.to_dict() for m in self.lateral_bogie])
        d = {
            "bogie": self.bogie, "track": self.track, "Omega_rad_per_s": self.Omega,
            "bending_f_max_hz": self.f_max, "torsion_f_max_hz": self.torsion_f_max,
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
        return d

    def _arrays(self):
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
        return arrays

    def plot(self, target=None, figure="bending", **options):
        """Draw the Fig. 6-style bending, Fig. 7-style torsion or Campbell figure.

        Parameters
        ----------
        target : None, matplotlib Axes, str or path-like
            As for every result (see :class:`bogietrack.results.Result`); a
            directory (an existing one or a name without suffix, created) writes
            every figure there: ``fig06_bending_modes.png``,
            ``fig07_torsion_modes.png`` and, with a Campbell diagram,
            ``campbell.png``.
        figure : str
            ``"bending"``, ``"torsion"`` or ``"campbell"`` (ignored for a directory).
        **options
            ``modes``, ``ncols`` for the bending figure.

        Returns
        -------
        matplotlib.figure.Figure, or a list of them for a directory
        """
        import os

        if isinstance(target, (str, os.PathLike)) and (Path(target).is_dir() or not Path(target).suffix):
            d = Path(target)
            if not d.parent.is_dir():
                raise ParameterError("plot path", str(target), f"directory {str(d.parent)!r} does not exist")
            names = {"bending": "fig06_bending_modes.png", "torsion": "fig07_torsion_modes.png",
                     "campbell": "campbell.png"}
            todo = [k for k in self.FIGURES if k != "campbell" or self.campbell is not None]
            d.mkdir(exist_ok=True)
            return [self.plot(d / names[k], figure=k) for k in todo]
        if figure not in self.FIGURES:
            raise ParameterError("figure", figure, "'bending', 'torsion' or 'campbell'")
        if figure == "campbell" and self.campbell is None:
            raise ParameterError("figure", figure, "this result has no Campbell diagram (modes(campbell=...))")
        if self.summary_only:
            raise ParameterError("result", "read from .json", "holds no arrays to plot; load the .npz file")
        if isinstance(target, (str, os.PathLike)):
            check_figure_path(target)
        draw = {"bending": plot_bending_modes, "torsion": plot_torsion_modes,
                "campbell": lambda r, fig=None, ax=None: plot_campbell(r.campbell, fig=fig, ax=ax)}[figure]
        if target is None:
            fig = new_figure(pyplot=True)
            draw(self, fig=fig, **options)
        elif isinstance(target, (str, os.PathLike)):
            fig = new_figure()
            draw(self, fig=fig, **options)
            save_figure(fig, target)
        elif figure == "campbell" and hasattr(target, "plot"):
            fig = target.figure
            draw(self, fig=fig, ax=target)
        else:
            raise ParameterError("target", type(target).__name__,
                                 "None or a file path (the mode-shape figures need a whole figure)")
        return fig


# ----------------------------------------------------------------------------- figures
_COLORS = {"U1": "red", "W1": "blue", "U2": "green", "W2": "black"}


def _new(fig, size):
    if fig is None:
        return new_figure(size)
    fig.set_size_inches(*size)
    return fig


#: Font sizes (pt) of the bending-mode panels at the figure's own (saved) size.
_CAPTION_PT, _PANEL_TITLE_PT, _TITLE_PT = 8.0, 9.0, 10.0
_PANEL_W, _PLOT_H = 3.3, 1.5          # inches per panel: width, height of the drawing
_EM = 0.56                            # average character width of the caption font (em), with a margin


def plot_bending_modes(result, modes=None, ncols=4, fig=None):
    """Fig. 6-style figure: vertical and horizontal projections of both wheelsets
    joined to the frame corners, one panel per bending mode.

    Red/blue: vertical (U) / horizontal (W) projection of wheelset 1; green/black:
    wheelset 2.  Wheelset 1 is drawn at height +1, wheelset 2 at -1; the bars join
    the axle-box ends of each projection to the points of the frame corners
    (``z_L, z_R`` in the vertical, ``x_L, x_R`` in the horizontal projection).
    Complex (Omega != 0) shapes: each projection in its phase of largest real part.

    The figure is sized to its panels (3.3 in wide each, the rows as tall as their
    longest caption needs) so that the captions are set in 8 pt at the saved size
    (25 modes in 4 columns: 13.4 x 17.3 in) and no caption reaches into another
    panel.

    Parameters
    ----------
    result : ModesResult
    modes : sequence of int, optional
        Indices of the bending modes to draw (default all).
    ncols : int
        Panels per row.
    fig : matplotlib.figure.Figure, optional
        Draw into this (empty) figure; default a new figure without pyplot.

    Returns
    -------
    matplotlib.figure.Figure
    """
    idx = list(range(len(result.bending))) if modes is None else list(modes)
    ncols = int(ncols)
    if ncols < 1:
        raise ParameterError("ncols", ncols, "a number of panels per row >= 1")
    n = max(1, len(idx))
    ncols = min(ncols, n)
    nrows = int(math.ceil(n / ncols))
    wrap = int((_PANEL_W - 0.2) * 72 / (_EM * _CAPTION_PT))
    captions = [textwrap.fill(result.bending[i].description, wrap) for i in idx]
    lines = max([c.count("\n") + 1 for c in captions] or [1])
    title_h = 1.5 * _PANEL_TITLE_PT / 72
    cap_h = 1.25 * lines * _CAPTION_PT / 72 + 0.15
    row_h = title_h + _PLOT_H + cap_h
    width = ncols * _PANEL_W + 0.2
    where = f"on the {result.track} track" if result.track else "without track"
    head = [f"Bending eigenmodes, {result.bogie} {where}, Omega = {result.Omega:g} rad/s",
            "red/blue: wheelset 1 U/W, green/black: wheelset 2 U/W"]
    one = "; ".join(head)
    head = one if len(one) * _EM * _TITLE_PT / 72 < width - 0.3 else "\n".join(
        textwrap.fill(h, int((width - 0.3) * 72 / (_EM * _TITLE_PT))) for h in head)
    head_h = 1.3 * (head.count("\n") + 1) * _TITLE_PT / 72 + 0.25
    height = nrows * row_h + head_h + 0.1
    fig = _new(fig, (width, height))
    for p, (i, cap) in enumerate(zip(idx, captions)):
        r, c = divmod(p, ncols)
        left = 0.1 + c * _PANEL_W + 0.1
        bottom = height - head_h - r * row_h - title_h - _PLOT_H
        ax = fig.add_axes((left / width, bottom / height, (_PANEL_W - 0.2) / width, _PLOT_H / height))
        ax.set_axis_off()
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
            col = _COLORS[k]
            ax.plot(y, base + 0.8 * real[k] / scale, color=col, lw=1.2)
            left_c, right_c = ("z_L", "z_R") if k[0] == "U" else ("x_L", "x_R")
            for yend, ck, ye, iend in ((0.0, left_c, -0.15 * L, 0), (L, right_c, 1.15 * L, -1)):
                yc = base + 0.8 * corners[ck] / scale
                ax.plot([yend, ye], [base + 0.8 * real[k][iend] / scale, yc], color=col, lw=0.8)
                ax.plot([ye], [yc], "o", color=col, ms=2.5)
        ax.axhline(1.0, color="0.85", lw=0.5, zorder=0)
        ax.axhline(-1.0, color="0.85", lw=0.5, zorder=0)
        ax.set_xlim(-0.25 * L, 1.25 * L)
        ax.set_ylim(-2.0, 2.0)
        ax.set_title(f"f{i + 1} = {m.f_hz:.3f} Hz", fontsize=_PANEL_TITLE_PT)
        ax.text(0.5, -0.02, cap, transform=ax.transAxes, ha="center", va="top", fontsize=_CAPTION_PT,
                linespacing=1.1)
    fig.suptitle(head, fontsize=_TITLE_PT, y=1.0 - 0.1 / height, va="top")
    return fig


def plot_torsion_modes(result, fig=None):
    """Fig. 7-style figure: torsional eigenfunctions Theta(y) of the single wheelset.

    Parameters
    ----------
    result : ModesResult
    fig : matplotlib.figure.Figure, optional
        Draw into this (empty) figure; default a new figure without pyplot.

    Returns
    -------
    matplotlib.figure.Figure
    """
    n = max(1, len(result.torsion_wheelset))
    fig = _new(fig, (7, 1.9 * n + 0.6))
    axes = fig.subplots(n, 1, squeeze=False, sharex=True)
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


def plot_campbell(campbell, fig=None, ax=None):
    """Campbell diagram: bending natural frequencies against Omega, forward/backward whirl marked.

    Parameters
    ----------
    campbell : dict
        :meth:`bogietrack.bogie.BogieModel.campbell`.
    fig : matplotlib.figure.Figure, optional
        Draw into this (empty) figure; default a new figure without pyplot.
    ax : matplotlib Axes, optional
        Draw into these axes instead.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if not campbell or not campbell.get("Omega_rad_per_s"):
        raise ParameterError("campbell", campbell, "a non-empty Campbell diagram")
    if ax is None:
        fig = _new(fig, (7, 5))
        ax = fig.subplots()
    else:
        fig = ax.figure
    mk = {"forward": ("^", "C3"), "backward": ("v", "C0"), None: ("o", "0.4")}
    seen = set()
    for Om, fs, ws in zip(campbell["Omega_rad_per_s"], campbell["f_hz"], campbell["whirl"]):
        for f, w in zip(fs, ws):
            m, c = mk.get(w, mk[None])
            lab = (w or "Omega = 0") if (w not in seen) else None
            seen.add(w)
            ax.plot(Om, f, m, color=c, ms=3, label=lab)
    ax.set_xlabel("Omega (rad/s)")
    ax.set_ylabel("natural frequency (Hz)")
    ax.set_title("Campbell diagram of the bending modes (forward ^ / backward v whirl)", fontsize=10)
    ax.grid(alpha=0.3)
    legend_beside(fig, [(ax, None, None, ())])
    return fig
