"""Result files for other tools: CSV tables, MATLAB ``.mat`` and netCDF.

:meth:`bogietrack.results.Result.save` chooses the format from the suffix:

* ``.csv`` -- one file per table of histories (a table is the arrays sharing
  one index: time, frequency, abscissa of a mode shape); the first table is
  written to the given name, every further one to ``NAME.<table>.csv``.  Each
  file starts with ``#`` comment lines holding the file description (format,
  kind, package version, parameters, settings and the JSON summary) as JSON;
  the column header is ``name [unit]``.  Numbers are written with 17
  significant digits, so they read back to the last bit.  ``load`` reads a
  CSV result as a summary (like ``.json``); :func:`read_csv` gives the columns.
* ``.mat`` (:func:`scipy.io.savemat`, MATLAB 5 format) -- every array under its
  plain name, a struct ``units`` with the unit of each, the file description
  as the JSON text ``bogietrack``, and the full state of the result, so that
  :func:`bogietrack.load` rebuilds it bit for bit.
* ``.nc`` (netCDF 3 through :mod:`xarray`, optional extra ``netcdf``) -- the
  same content: data variables with a ``units`` attribute, complex arrays as
  ``NAME__re``/``NAME__im`` pairs, the file description in the global attribute
  ``bogietrack``.
"""

from __future__ import annotations

import io
import json
import re
from pathlib import Path

import numpy as np

from .._files import atomic_write
from .._validation import ParameterError
from ..defaults import WHEELS

__all__ = ["SUFFIXES", "array_unit", "write_export", "read_export", "read_csv"]

#: Suffixes written by this module (besides ``.json`` and ``.npz``).
SUFFIXES = (".csv", ".mat", ".nc")

# (kind pattern, array-name pattern, unit); first match wins
_UNITS = (
    ("simulation", r"t", "s"), ("simulation", r"Q|Fx", "N"), ("simulation", r"slip", "1"),
    ("simulation", r"torque", "N m"), ("simulation", r"u|w", "m"),
    ("simulation", r"r", "m kg^0.5"),
    (".*", r"freqs|.*freqs_hz|.*_hz", "Hz"),
    ("frf", r"alpha_.*", "m/N"), ("frf", r"cfr", "N/m"),
    ("track_receptance|tracks", r".*(cushion|reference)_.*", "m/N"),
    ("modes", r"y|y_torsion", "m"), ("modes", r"U1|U2|W1|W2|Theta|bending_vectors", "1"),
)


def array_unit(kind, name):
    """SI unit of the array ``name`` of a result of kind ``kind``.

    Parameters
    ----------
    kind : str
        The result's ``kind`` (``"simulation"``, ``"frf"``, ...).
    name : str
        The array's name in the result files.

    Returns
    -------
    str
        The unit (``"1"`` for dimensionless, ``""`` if unknown).
    """
    if kind == "sweep" and name.startswith("case_"):
        from ._sweep import SWEEP_COLUMNS

        return {c: u for c, u, _ in SWEEP_COLUMNS}.get(name[5:], "")
    if kind == "sweep" and name == "cfr":
        return "N/m"
    for k, n, u in _UNITS:
        if re.fullmatch(k, kind) and re.fullmatch(n, name):
            return u
    return ""


# ----------------------------------------------------------------------------- tables
def _index_names(kind, arrays):
    """Index arrays (1-D, float) in the order their tables are written."""
    if kind == "simulation":
        cand = ["t"]
    elif kind == "frf":
        cand = ["freqs"]
    elif kind == "modes":
        cand = ["y", "y_torsion"]
    elif kind == "sweep":
        cand = ["case_v0", "freqs"]
    else:
        cand = [k for k in arrays if k == "freqs_hz" or k.endswith("_freqs_hz")]
    return [k for k in cand if k in arrays and np.ndim(arrays[k]) == 1]


def _column_labels(kind, name, n):
    if n == 4 and kind == "simulation":
        return [f"{name} {w}" for w in WHEELS]
    return [f"{name} {i}" for i in range(n)]


def _tables(kind, arrays):
    """``{table: [(column label, array name, unit, 1-D array)]}`` of the numeric arrays."""
    num = {k: np.asarray(v) for k, v in arrays.items()
           if isinstance(v, np.ndarray) and v.dtype.kind in "fciub" and v.ndim in (1, 2)}
    used = set()
    tables = {}
    for ix in _index_names(kind, num):
        n = num[ix].size
        table_name = ix if ix.endswith("freqs_hz") and ix != "freqs_hz" else {
            "t": "histories", "freqs": "frequency", "freqs_hz": "frequency", "y": "shapes",
            "y_torsion": "torsion_shapes", "case_v0": "cases"}.get(ix, ix)
        if table_name.endswith("_freqs_hz"):
            table_name = table_name[:-len("_freqs_hz")]
        cols = [(ix, ix, array_unit(kind, ix), num[ix])]
        used.add(ix)
        # in a TracksComparison every track has its own frequency index: keep its arrays
        prefix = ix[:-len("freqs_hz")] if ix.endswith("_freqs_hz") else None
        for k, v in num.items():
            if k in used or (prefix is not None and not k.startswith(prefix)):
                continue
            if v.ndim == 1 and v.size == n:
                cols.append((k, k, array_unit(kind, k), v))
            elif v.ndim == 2 and v.shape[1] == n:
                cols += [(lab, k, array_unit(kind, k), v[i])
                         for i, lab in enumerate(_column_labels(kind, k, v.shape[0]))]
            else:
                continue
            used.add(k)
        tables[table_name] = cols
    for k, v in num.items():          # the rest: one table each
        if k in used:
            continue
        if v.ndim == 1:
            tables[k] = [(k, k, array_unit(kind, k), v)]
        else:
            tables[k] = [(lab, k, array_unit(kind, k), v[:, j])
                         for j, lab in enumerate(_column_labels(kind, k, v.shape[1]))]
    return tables


def _expand_complex(cols):
    out = []
    for lab, name, unit, v in cols:
        if np.iscomplexobj(v):
            out += [(f"{lab} (real)", name, unit, v.real), (f"{lab} (imag)", name, unit, v.imag)]
        else:
            out.append((lab, name, unit, v))
    return out


def _fmt_number(x):
    return repr(float(x))          # shortest repr: reads back to the same double ('nan', 'inf')


def _csv_text(doc, table, cols):
    head = {**doc, "table": table}
    lines = ["# bogietrack result file (CSV); the next line is the file description as JSON",
             "# " + json.dumps(head, allow_nan=False, separators=(",", ":")),
             ",".join(_quote(f"{lab} [{unit}]") for lab, _, unit, _ in cols)]
    n = max(len(v) for *_, v in cols) if cols else 0
    data = [np.asarray(v, dtype=float) for *_, v in cols]
    for i in range(n):
        lines.append(",".join(_fmt_number(v[i]) if i < v.size else "" for v in data))
    return "\n".join(lines) + "\n"


def _quote(s):
    return '"' + s.replace('"', '""') + '"' if ("," in s or '"' in s) else s


def _csv_paths(path, names):
    p = Path(path)
    return {name: (p if k == 0 else p.with_name(f"{p.stem}.{name}{p.suffix}"))
            for k, name in enumerate(names)}


# ----------------------------------------------------------------------------- names for .mat/.nc
def _safe_names(arrays, plain):
    """Valid MATLAB/netCDF names: plain arrays keep a sanitised name, state arrays get ``s<k>``."""
    out, seen = {}, set()
    for k in arrays:
        if k in plain:
            s = re.sub(r"\W", "_", k)
            s = s if re.match(r"[A-Za-z]", s) else "a" + s
            s = s[:28]          # MATLAB struct field names: at most 31 characters
        else:
            s = f"s{len(out)}"
        while s in seen:
            s += "_"
        seen.add(s)
        out[k] = s
    return out


# ----------------------------------------------------------------------------- write
def write_export(path, kind, doc, arrays, plain):
    """Write a result as ``.csv``, ``.mat`` or ``.nc`` (called by ``Result.save``).

    Parameters
    ----------
    path : pathlib.Path
        Destination; the suffix chooses the format.
    kind : str
        The result's kind.
    doc : dict
        File description (format, kind, version, meta, summary, and for
        ``.mat``/``.nc`` the encoded state).
    arrays : dict
        Every array of the state, by its name in ``doc["state"]``.
    plain : sequence of str
        Names of the arrays meant for the user (tables, variables with units).

    Returns
    -------
    pathlib.Path
        The (first) file written.
    """
    path = Path(path)
    suffix = path.suffix
    plain_arrays = {k: arrays[k] for k in plain}
    if suffix == ".csv":
        tables = _tables(kind, plain_arrays)
        if not tables:
            raise ParameterError("path", str(path), f"a {kind} result has no table for CSV; use .json")
        csv_doc = {k: v for k, v in doc.items() if k != "state"}
        csv_doc["tables"] = list(tables)
        paths = _csv_paths(path, list(tables))
        for name, cols in tables.items():
            text = _csv_text(csv_doc, name, _expand_complex(cols))
            atomic_write(paths[name], lambda fh, t=text: fh.write(t.encode()))
        return path
    names = _safe_names(arrays, set(plain))
    units = {names[k]: array_unit(kind, k) for k in plain}
    if suffix == ".mat":
        import scipy.io

        doc = {**doc, "mat_names": {}, "units": units}
        variables = {}
        for k, v in arrays.items():
            v = np.asarray(v)
            entry = {"name": k, "shape": list(v.shape), "dtype": v.dtype.str}
            if v.dtype.kind in "US":
                entry["values"] = v.tolist()
            else:
                variables[names[k]] = v
            doc["mat_names"][names[k]] = entry
        variables["units"] = {n: u for n, u in units.items() if n in variables}
        variables["bogietrack"] = json.dumps(doc, allow_nan=False)
        buf = io.BytesIO()
        scipy.io.savemat(buf, variables, do_compression=True, oned_as="column")
        return atomic_write(path, lambda fh: fh.write(buf.getvalue()))
    if suffix == ".nc":
        xr = _xarray()
        doc = {**doc, "nc_names": {}, "units": units}
        data = {}
        for k, v in arrays.items():
            v = np.asarray(v)
            n = names[k]
            entry = {"name": k, "shape": list(v.shape), "dtype": v.dtype.str}
            doc["nc_names"][n] = entry
            if v.dtype.kind in "US" or v.dtype.kind == "b" or v.dtype.str in ("<i8", "<u8") \
                    or v.size == 0:
                entry["values"] = v.tolist()
                continue
            dims = [f"{n}_d{j}" for j in range(v.ndim)]
            attrs = {"units": units[n]} if n in units else {}
            if np.iscomplexobj(v):
                data[f"{n}__re"] = xr.Variable(dims, np.ascontiguousarray(v.real), attrs)
                data[f"{n}__im"] = xr.Variable(dims, np.ascontiguousarray(v.imag), attrs)
            else:
                data[n] = xr.Variable(dims, v, attrs)
        ds = xr.Dataset(data, attrs={"bogietrack": json.dumps(doc, allow_nan=False),
                                     "title": f"bogietrack {kind} result"})
        raw = ds.to_netcdf(None, engine="scipy")
        return atomic_write(path, lambda fh: fh.write(bytes(raw)))
    raise ParameterError("path", str(path), f"suffix must be one of {', '.join(SUFFIXES)}")


def _xarray():
    try:
        import xarray
    except ImportError:
        raise ParameterError("path", ".nc", "netCDF needs xarray: pip install 'bogietrack[netcdf]'") \
            from None
    return xarray


# ----------------------------------------------------------------------------- read
def read_csv(path):
    """Read one CSV table written by ``save("NAME.csv")``.

    Parameters
    ----------
    path : str or path-like
        One of the CSV files.

    Returns
    -------
    dict
        ``{"description": dict (the file description), "columns": {label:
        numpy.ndarray}, "units": {label: unit}}``.
    """
    p = Path(path)
    if not p.is_file():
        raise ParameterError("path", str(path), "no such file")
    lines = p.read_text().splitlines()
    try:
        doc = json.loads(lines[1][2:])
        header = next(iter(__import__("csv").reader([lines[2]])))
    except (IndexError, ValueError, StopIteration):
        raise ParameterError("path", str(path), "not a bogietrack CSV result") from None
    labels, units = [], {}
    for h in header:
        m = re.fullmatch(r"(.*) \[(.*)\]", h)
        if m is None:
            raise ParameterError("path", str(path), f"column header {h!r} is not 'name [unit]'")
        labels.append(m.group(1))
        units[m.group(1)] = m.group(2)
    rows = [ln.split(",") for ln in lines[3:] if ln]
    cols = {lab: np.array([float(r[j]) for r in rows if j < len(r) and r[j] != ""])
            for j, lab in enumerate(labels)}
    return {"description": doc, "columns": cols, "units": units}


def read_export(path):
    """Read the file description and arrays of a ``.csv``, ``.mat`` or ``.nc`` result.

    Parameters
    ----------
    path : pathlib.Path

    Returns
    -------
    (dict, dict or None)
        The file description and the arrays by their state names (``None`` for
        CSV, which holds the tables only).
    """
    p = Path(path)
    if p.suffix == ".csv":
        return read_csv(p)["description"], None
    if p.suffix == ".mat":
        import scipy.io

        m = scipy.io.loadmat(p, squeeze_me=False, chars_as_strings=True)
        doc = json.loads(str(np.atleast_1d(m["bogietrack"])[0]))
        arrays = {}
        for n, e in doc.pop("mat_names").items():
            if "values" in e:
                v = np.array(e["values"], dtype=e["dtype"])
            else:
                v = np.asarray(m[n]).astype(e["dtype"], copy=False)
            arrays[e["name"]] = v.reshape(e["shape"])
        return doc, arrays
    if p.suffix == ".nc":
        xr = _xarray()
        with xr.open_dataset(p, engine="scipy") as ds:
            ds.load()
            doc = json.loads(ds.attrs["bogietrack"])
            arrays = {}
            for n, e in doc.pop("nc_names").items():
                if "values" in e:
                    v = np.array(e["values"], dtype=e["dtype"])
                elif f"{n}__re" in ds:
                    v = np.empty(ds[f"{n}__re"].shape, dtype=e["dtype"])
                    v.real, v.imag = ds[f"{n}__re"].values, ds[f"{n}__im"].values
                else:
                    v = ds[n].values
                arrays[e["name"]] = np.asarray(v).astype(e["dtype"], copy=False).reshape(e["shape"])
        return doc, arrays
    raise ParameterError("path", str(path), f"suffix must be one of {', '.join(SUFFIXES)}")
