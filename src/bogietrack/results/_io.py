"""The one contract of every result object, and reading saved results back.

Every result of bogietrack is a dataclass deriving from :class:`Result`:

* ``to_dict()`` -- a JSON-ready summary (plain ``dict``/``list``/``str``/numbers,
  no NaN or infinity: non-finite numbers become ``None``), so
  ``json.dumps(r.to_dict(), allow_nan=False)`` always works;
* ``save(path)`` -- the format follows the suffix: ``.json`` writes the summary
  (its keys at the top level, the file description under ``"bogietrack"``),
  ``.npz`` every field (arrays bit for bit) and the summary; both hold the
  package version, the full parameter set and the run settings (``meta``);
  the file is written to a temporary name and renamed, so a failed write never
  leaves a partial file;
* a result whose computation failed (``success`` False, e.g. a simulation that
  stopped early) keeps its partial arrays; ``success`` and ``message`` are in
  every file, and its figures carry a red "FAILED: ..." line;
* ``plot(target)`` -- ``target`` is ``None`` (a new pyplot figure, shown inline
  in Jupyter), a matplotlib ``Axes`` (or an array of them for multi-panel
  figures) to draw into, or a file name to write; returns the figure and never
  changes the matplotlib backend;
* :func:`load` -- reads either file back into the same kind of object: from
  ``.npz`` with equal arrays (to the last bit) and an equal summary, from
  ``.json`` with the summary only (``to_dict()`` equal, no arrays to plot).
"""

from __future__ import annotations

import dataclasses
import importlib
import io
import json
import math
import os
import weakref
import zipfile
from pathlib import Path

import numpy as np

from .._files import atomic_write
from .._validation import ParameterError
from ._export import SUFFIXES as EXPORT_SUFFIXES, read_export, write_export

__all__ = ["Result", "load", "jsonable", "FORMAT", "check_figure_path", "save_figure"]

#: Identifier and version of the file format written by :meth:`Result.save`.
FORMAT = {"name": "bogietrack-result", "version": 1}
_SUFFIXES = (".json", ".npz") + EXPORT_SUFFIXES

_KINDS: dict = {}
# figures that Result.plot created itself: only these are laid out again (a user's own
# figure, drawn into through its Axes, keeps its layout and its layout engine)
_OWN_FIGURES: "weakref.WeakSet" = weakref.WeakSet()


def jsonable(x):
    """Convert a nested summary to strict-JSON types (non-finite floats become ``None``).

    Parameters
    ----------
    x : object
        Nested ``dict``/``list``/``tuple``/numpy arrays and scalars.

    Returns
    -------
    object
        The same structure with ``dict``, ``list``, ``str``, ``int``, ``float``,
        ``bool`` and ``None`` only.
    """
    if isinstance(x, dict):
        return {str(k): jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return jsonable(x.tolist())
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, (float, np.floating)):
        x = float(x)
        return x if math.isfinite(x) else None
    if isinstance(x, (complex, np.complexfloating)):
        return {"real": jsonable(x.real), "imag": jsonable(x.imag)}
    return x


# ----------------------------------------------------------------------------- state codec
def _encode(x, arrays, key):
    """Lossless tree of ``x`` for the ``.npz`` file; arrays go to ``arrays``.

    An array already in ``arrays`` (the same object) is stored once, under its
    existing name.
    """
    if isinstance(x, np.ndarray):
        for k, v in arrays.items():
            if v is x:
                return {"__array__": k}
        arrays[key] = x
        return {"__array__": key}
    if dataclasses.is_dataclass(x) and not isinstance(x, type):
        cls = type(x)
        if not cls.__module__.startswith("bogietrack"):
            raise ParameterError("result field", cls.__name__, "only bogietrack objects can be saved")
        return {"__object__": f"{cls.__module__}:{cls.__qualname__}",
                "fields": {f.name: _encode(getattr(x, f.name), arrays, f"{key}.{f.name}")
                           for f in dataclasses.fields(x)}}
    if isinstance(x, dict):
        if all(isinstance(k, str) for k in x):
            return {"__dict__": {k: _encode(v, arrays, f"{key}.{k}") for k, v in x.items()}}
        return {"__items__": [[_encode(k, arrays, f"{key}.k{i}"), _encode(v, arrays, f"{key}.v{i}")]
                              for i, (k, v) in enumerate(x.items())]}
    if isinstance(x, tuple):
        return {"__tuple__": [_encode(v, arrays, f"{key}.{i}") for i, v in enumerate(x)]}
    if isinstance(x, list):
        return [_encode(v, arrays, f"{key}.{i}") for i, v in enumerate(x)]
    if isinstance(x, np.generic):          # numpy scalars keep their type
        return {"__scalar__": x.dtype.str, "value": _encode(x.item(), arrays, key)}
    if isinstance(x, float):
        return x if math.isfinite(x) else {"__float__": repr(x)}
    if isinstance(x, complex):
        return {"__complex__": [_encode(x.real, arrays, key), _encode(x.imag, arrays, key)]}
    if x is None or isinstance(x, (str, int, bool)):
        return x
    raise ParameterError("result field", type(x).__name__, "not a savable type")


def _decode(x, arrays):
    if isinstance(x, list):
        return [_decode(v, arrays) for v in x]
    if not isinstance(x, dict):
        return x
    if "__array__" in x:
        return arrays[x["__array__"]]
    if "__float__" in x:
        return float(x["__float__"])
    if "__scalar__" in x:
        return np.dtype(x["__scalar__"]).type(_decode(x["value"], arrays))
    if "__complex__" in x:
        re_, im = (_decode(v, arrays) for v in x["__complex__"])
        return complex(re_, im)
    if "__tuple__" in x:
        return tuple(_decode(v, arrays) for v in x["__tuple__"])
    if "__dict__" in x:
        return {k: _decode(v, arrays) for k, v in x["__dict__"].items()}
    if "__items__" in x:
        return {_decode(k, arrays): _decode(v, arrays) for k, v in x["__items__"]}
    if "__object__" in x:
        mod, name = x["__object__"].split(":")
        if not mod.startswith("bogietrack."):
            raise ParameterError("file", x["__object__"], "names a class outside bogietrack")
        cls = importlib.import_module(mod)
        for part in name.split("."):
            cls = getattr(cls, part)
        fields = {k: _decode(v, arrays) for k, v in x["fields"].items()}
        obj = cls.__new__(cls)
        for k, v in fields.items():
            object.__setattr__(obj, k, v)
        return obj
    raise ParameterError("file", "object", "unknown entry in the saved state")


# ----------------------------------------------------------------------------- files
def _header(result):
    from .. import __version__

    return {"format": FORMAT, "kind": result.kind, "bogietrack_version": __version__,
            "meta": jsonable(result.meta)}


def load(path):
    """Read a result written by ``save()`` back (``.npz``, ``.mat``, ``.nc``, ``.json``, ``.csv``).

    Parameters
    ----------
    path : str or path-like
        A file written by the ``save()`` of any bogietrack result.

    Returns
    -------
    Result
        The same kind of object: from ``.npz``, ``.mat`` and ``.nc`` with every
        array equal to the last bit, from ``.json`` and ``.csv`` with the summary
        only (``to_dict()`` equal).

    Raises
    ------
    ParameterError
        If the file is missing, truncated, not a bogietrack result, or written by
        a newer file-format version.
    """
    p = Path(path)
    if not p.is_file():
        raise ParameterError("path", str(path), "no such file")
    if p.suffix not in (".json", ".npz") + EXPORT_SUFFIXES:
        raise ParameterError("path", str(path), f"must end in {', '.join(_SUFFIXES)}")
    try:
        if p.suffix in EXPORT_SUFFIXES:
            doc, arrays = read_export(p)
        elif p.suffix == ".json":
            summary = json.loads(p.read_text())
            doc = summary.pop("bogietrack", None) if isinstance(summary, dict) else None
            if isinstance(doc, dict):
                doc["summary"] = summary
            arrays = None
        else:
            with np.load(p, allow_pickle=False) as z:
                arrays = {k: z[k] for k in z.files}
            doc = json.loads(str(arrays.pop("__bogietrack__")))
    except (ValueError, KeyError, OSError, UnicodeDecodeError, EOFError, zipfile.BadZipFile,
            NotImplementedError, TypeError) as exc:
        raise ParameterError("path", str(path), f"not a readable bogietrack result ({type(exc).__name__})") \
            from None
    if not isinstance(doc, dict) or doc.get("format", {}).get("name") != FORMAT["name"]:
        raise ParameterError("path", str(path), "not a bogietrack result file")
    if int(doc["format"].get("version", 0)) > FORMAT["version"]:
        raise ParameterError("path", str(path), f"file format version {doc['format']['version']} is newer "
                             f"than this bogietrack reads ({FORMAT['version']}); upgrade bogietrack")
    cls = _KINDS.get(doc.get("kind"))
    if cls is None:
        raise ParameterError("path", str(path), f"unknown result kind {doc.get('kind')!r}")
    if arrays is None:
        obj = cls.__new__(cls)
        for f in dataclasses.fields(cls):
            object.__setattr__(obj, f.name, None)
        object.__setattr__(obj, "meta", doc.get("meta", {}))
        object.__setattr__(obj, "_loaded_summary", doc["summary"])
        return obj
    if "state" not in doc:
        raise ParameterError("path", str(path), "holds no result state")
    state = _decode(doc["state"], arrays)
    return state


def _is_axes(x):
    return hasattr(x, "figure") and hasattr(x, "plot") and hasattr(x, "set_xlabel")


@dataclasses.dataclass
class Result:
    """Base class of every result (see the module docstring for the contract).

    Subclasses set ``kind`` and implement ``_summary()`` (the JSON summary) and
    ``_draw(fig, axes, **options)``; ``panels`` gives the subplot grid and size
    of the figure.
    """

    kind = "result"
    panels = (1, 1, (7.0, 4.0))

    def __init_subclass__(cls, **kw):
        super().__init_subclass__(**kw)
        if "kind" in cls.__dict__:
            _KINDS[cls.kind] = cls

    # -- summary
    def _summary(self):
        raise NotImplementedError

    def to_dict(self):
        """JSON-ready summary (strict JSON: no arrays, no NaN).

        Returns
        -------
        dict
        """
        loaded = self.__dict__.get("_loaded_summary")
        if isinstance(loaded, dict):
            return loaded
        return jsonable(self._summary())

    @property
    def summary_only(self):
        """True for a result read from a ``.json`` summary (no arrays)."""
        return isinstance(self.__dict__.get("_loaded_summary"), dict)

    # -- files
    def save(self, path):
        """Write the result; the suffix chooses the format.

        Parameters
        ----------
        path : str or path-like
            ``.json``: summary, version, parameters and settings; ``.npz``: the
            same plus every array, bit for bit; ``.mat`` (MATLAB) and ``.nc``
            (netCDF, needs xarray) the same with units; ``.csv`` one table per
            file with units in the header (see :mod:`bogietrack.results`).

        Returns
        -------
        pathlib.Path
        """
        p = Path(path)
        if p.suffix not in (".json", ".npz") + EXPORT_SUFFIXES:
            raise ParameterError("path", str(path), f"must end in {', '.join(_SUFFIXES)}")
        doc = _header(self)
        if p.suffix == ".json":
            # the summary's keys at the top, the file's own description under "bogietrack"
            text = json.dumps({**self.to_dict(), "bogietrack": doc}, indent=1, allow_nan=False) + "\n"
            return atomic_write(p, lambda fh: fh.write(text.encode()))
        doc["summary"] = self.to_dict()
        if self.summary_only:
            raise ParameterError("path", str(path), "a result read from .json holds no arrays; save it as .json")
        arrays = dict(self._arrays())
        plain = list(arrays)
        doc["state"] = _encode(self, arrays, "r")
        if p.suffix in EXPORT_SUFFIXES:
            return write_export(p, self.kind, doc, arrays, plain)
        buf = io.BytesIO()
        np.savez(buf, __bogietrack__=np.array(json.dumps(doc, allow_nan=False)), **arrays)
        return atomic_write(p, lambda fh: fh.write(buf.getvalue()))

    # -- figures
    def plot(self, target=None, **options):
        """Draw the result's figure.

        Parameters
        ----------
        target : None, matplotlib Axes, array of Axes, or str/path-like
            ``None``: a new pyplot figure; Axes: draw into them (as many as the
            figure has panels); a path: write the figure there (format from the
            suffix) without touching pyplot or the backend.
        **options
            Options of the result's figure (see the subclass).

        Returns
        -------
        matplotlib.figure.Figure
        """
        if self.summary_only:
            raise ParameterError("result", "read from .json", "holds no arrays to plot; load the .npz file")
        nr, nc, size = self.panels
        path = None
        if target is None:
            fig = new_figure(size, pyplot=True)
            axes = np.array(fig.subplots(nr, nc, squeeze=False))
        elif _is_axes(target) or (isinstance(target, (list, tuple, np.ndarray)) and len(target)
                                   and all(_is_axes(a) for a in np.ravel(target))):
            axes = np.ravel(np.asarray(target, dtype=object))
            if axes.size != nr * nc:
                raise ParameterError("target", f"{axes.size} Axes", f"this figure needs {nr * nc} Axes "
                                     f"({nr} x {nc})")
            axes = axes.reshape(nr, nc)
            fig = axes[0, 0].figure
        elif isinstance(target, (str, os.PathLike)):
            path = Path(target)
            check_figure_path(path)
            fig = new_figure(size)
            axes = np.array(fig.subplots(nr, nc, squeeze=False))
        else:
            raise ParameterError("target", type(target).__name__, "None, matplotlib Axes or a file path")
        self._draw(fig, axes, **options)
        if getattr(self, "success", True) is False:  # partial results: marked in the figure too
            fig.text(0.5, 0.995, f"FAILED: {getattr(self, 'message', '')}"[:160], ha="center", va="top",
                     color="red", fontsize=8)
        if path is not None:
            save_figure(fig, path)
        return fig

    def _draw(self, fig, axes, **options):
        raise NotImplementedError

    def _arrays(self):
        """Arrays written under plain names in the ``.npz`` file (besides the full state)."""
        return {}


def check_figure_path(path):
    """Refuse a figure path with an unknown suffix or a missing directory.

    Parameters
    ----------
    path : str or path-like
    """
    from matplotlib.figure import Figure

    p = Path(path)
    fmts = Figure().canvas.get_supported_filetypes()
    if p.suffix.lstrip(".").lower() not in fmts:
        raise ParameterError("plot path", str(path), f"suffix must be one of {', '.join('.' + k for k in sorted(fmts))}")
    if not p.parent.is_dir():
        raise ParameterError("plot path", str(path), f"directory {str(p.parent)!r} does not exist")
    return p


def new_figure(size=None, pyplot=False):
    """A new figure of a result's plot, which the results' legend helpers may lay out.

    Parameters
    ----------
    size : tuple of float, optional
        Width and height (in); default matplotlib's.
    pyplot : bool
        True: a pyplot figure (shown by Jupyter's inline backend); False: a
        figure without pyplot or a backend (for files).

    Returns
    -------
    matplotlib.figure.Figure
    """
    if pyplot:
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=size)
    else:
        from matplotlib.figure import Figure

        fig = Figure(figsize=size)
    _OWN_FIGURES.add(fig)
    return fig


def legend_beside(fig, entries, fontsize=8):
    """Legends to the right of their Axes, outside every data area, and the layout that fits them.

    Each legend goes to the right of its Axes and of the Axes drawn beside it (a
    colour bar, a twin with its own tick labels); the figure is then laid out
    (``tight_layout``) so that the legends lie inside it, and the legends are
    placed again for the new layout (twice), so that a plain ``savefig`` keeps
    them as well as :func:`save_figure` and Jupyter's inline display.  A figure
    that :meth:`Result.plot` did not create (the user's, drawn into through its
    Axes) keeps its layout and layout engine: the legends are placed beside the
    Axes only.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    entries : sequence of (Axes, handles, labels, beside)
        ``handles``, ``labels`` None for the Axes' own entries; ``beside`` a
        sequence of Axes to the right of it.
    fontsize : float
        Font size (pt).

    Returns
    -------
    list of matplotlib.legend.Legend
    """
    placed = []
    for ax, handles, labels, beside in entries:
        if handles is None:
            handles, labels = ax.get_legend_handles_labels()
        if labels:
            leg = ax.legend(handles, labels, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0,
                            fontsize=fontsize)
            placed.append((leg, ax, tuple(beside)))

    def anchor():
        for leg, ax, beside in placed:
            inv = ax.transAxes.inverted()
            right = max([1.0] + [float(inv.transform(b.get_tightbbox().p1)[0]) for b in beside])
            leg.set_bbox_to_anchor((right + 0.02, 1.0), transform=ax.transAxes)

    anchor()
    if fig in _OWN_FIGURES:
        for _ in range(2):
            fig.tight_layout()
            anchor()
    return [leg for leg, _, _ in placed]


def legend_above(fig, axes, title=None, ncol=4, fontsize=8):
    """One legend for all ``axes``, across the top of the figure under ``title``, and the layout.

    The entries of every Axes are listed once (by label); the Axes are laid out
    (``tight_layout``) in the space below the legend, so that it covers no data.
    A figure that :meth:`Result.plot` did not create keeps its own layout.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    axes : array of Axes
    title : matplotlib.text.Text, optional
        The figure's title (``fig.suptitle(...)``); the legend goes under it.
    ncol : int
        Columns of the legend.
    fontsize : float
        Font size (pt).

    Returns
    -------
    matplotlib.legend.Legend or None
    """
    handles, labels = [], []
    for a in np.ravel(axes):
        for h, lab in zip(*a.get_legend_handles_labels()):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    height = fig.bbox.height
    top = 1.0 if title is None else float(title.get_window_extent().y0) / height - 0.005
    leg = None
    if labels:
        leg = fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, top),
                         ncol=min(ncol, len(labels)), fontsize=fontsize, frameon=False)
        top -= float(leg.get_window_extent().height) / height + 0.005
    if fig in _OWN_FIGURES:
        fig.tight_layout(rect=(0.0, 0.0, 1.0, top))
    return leg


def save_figure(fig, path, dpi=120):
    """Write a figure atomically (temporary file, then rename).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    path : str or path-like
    dpi : int
    """
    p = check_figure_path(path)
    fmt = p.suffix.lstrip(".").lower()
    return atomic_write(p, lambda fh: fig.savefig(fh, format=fmt, dpi=dpi, bbox_inches="tight"))
