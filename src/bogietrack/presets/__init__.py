"""Built-in presets and the TOML reader/writer for parameter files.

A parameter file is TOML.  Every number is written as an inline table
``{ value = ..., unit = "...", source = "..." }`` (a bare number is accepted in
user files; a unit, when given, must match).  On load every key is checked:
unknown key, missing key, wrong type, non-finite number, non-positive mass or
stiffness, negative damping, a number outside its physically plausible range
(``plausible`` in the field metadata of :mod:`bogietrack.params`, with its
source; a wheel radius given in mm is refused), a ring outside the axle, segment
lengths that do not add up to the axle length, a wheel profile not ordered
``y_f < y_0 < y_e`` -- each raises :class:`bogietrack.ParameterError`
naming the key path, the value and what is allowed.

Examples
--------
>>> from bogietrack import presets
>>> trk = presets.track("hard")
>>> trk.sleeper_spacing
0.6
"""

from __future__ import annotations

import dataclasses
import math
import os
import re
import tomllib
from importlib import resources
from pathlib import Path

from .._validation import ParameterError as _ParameterError
from .._validation import check_consistency as _check_consistency
from .._validation import check_quantity as _check_quantity
from ..params import Bogie as _Bogie, Track as _Track

__all__ = ["bogie", "track", "names", "load", "text", "sources", "dumps", "update_text", "builtin_path"]

_KINDS = {"bogie": _Bogie, "track": _Track}
_TOP_EXTRA = {"kind", "description"}


def names(kind: str | None = None) -> dict:
    """Names of the built-in presets.

    Parameters
    ----------
    kind : {"bogie", "track"}, optional
        Restrict to one kind.

    Returns
    -------
    dict
        ``{"bogie": [...], "track": [...]}`` (or just the list for one kind).
    """
    out = {"bogie": [], "track": []}
    for entry in sorted(resources.files(__package__).iterdir(), key=lambda p: p.name):
        if entry.name.endswith(".toml"):
            k, _, n = entry.name[:-5].partition("-")
            if k in out:
                out[k].append(n)
    return out if kind is None else out[kind]


def builtin_path(kind: str, name: str):
    """Path of a built-in preset file (read only: copy it to edit).

    Parameters
    ----------
    kind : {"bogie", "track"}
    name : str
        Preset name (see :func:`names`).

    Returns
    -------
    importlib.resources.abc.Traversable
    """
    avail = names(kind)
    if name not in avail:
        raise _ParameterError(f"{kind} preset", name,
                             f"unknown; built-in {kind} presets are {', '.join(avail)}")
    return resources.files(__package__) / f"{kind}-{name}.toml"


def text(kind: str, name_or_path) -> str:
    """TOML text of a built-in preset (by name) or of a file (by path).

    Parameters
    ----------
    kind : {"bogie", "track"}
    name_or_path : str or path-like

    Returns
    -------
    str
    """
    if not isinstance(name_or_path, (str, os.PathLike)):
        raise _ParameterError(kind, name_or_path, "must be a preset name or a TOML file path")
    p = Path(str(name_or_path))
    looks_like_path = p.suffix == ".toml" or os.sep in str(name_or_path) or "/" in str(name_or_path)
    if p.exists() or looks_like_path:
        if not p.exists():
            raise _ParameterError(f"{kind} file", str(p), "no such file")
        if p.is_dir():
            raise _ParameterError(f"{kind} file", str(p), "is a directory, expected a TOML file")
        try:
            return p.read_text(encoding="utf-8")
        except OSError as exc:
            raise _ParameterError(f"{kind} file", str(p), f"cannot be read ({exc.strerror})") from None
        except UnicodeDecodeError:
            raise _ParameterError(f"{kind} file", str(p), "is not a UTF-8 text (TOML) file") from None
    return builtin_path(kind, str(name_or_path)).read_text(encoding="utf-8")


def load(kind: str, name_or_path):
    """Load a bogie or track from a built-in name or a TOML path.

    Parameters
    ----------
    kind : {"bogie", "track"}
    name_or_path : str or path-like
        A built-in preset name (``bogietrack presets`` lists them) or a path
        to a TOML file.

    Returns
    -------
    Bogie or Track
    """
    if kind not in _KINDS:
        raise _ParameterError("kind", kind, "must be 'bogie' or 'track'")
    src = text(kind, name_or_path)
    try:
        data = tomllib.loads(src)
    except tomllib.TOMLDecodeError as exc:
        raise _ParameterError(f"{kind} file {name_or_path}", "TOML", f"is not valid TOML: {exc}") from None
    file_kind = data.get("kind", kind)
    if file_kind != kind:
        raise _ParameterError("kind", file_kind, f"this file describes a {file_kind}, expected a {kind}")
    body = {k: v for k, v in data.items() if k not in _TOP_EXTRA}
    obj = _build(_KINDS[kind], body, kind)
    _check_consistency(obj, kind)
    return obj


def bogie(name="25ANa"):
    """The bogie preset ``name`` (or a TOML path).

    Parameters
    ----------
    name : str or path-like
        Built-in name (``bogietrack presets``) or TOML file.

    Returns
    -------
    Bogie
    """
    return load("bogie", name)


def track(name="hard"):
    """The track preset ``name`` (or a TOML path).

    Parameters
    ----------
    name : str or path-like
        Built-in name (``bogietrack presets``) or TOML file.

    Returns
    -------
    Track
    """
    return load("track", name)


def sources(kind: str, name_or_path) -> dict:
    """Value, unit and source of every number of a preset.

    Parameters
    ----------
    kind : {"bogie", "track"}
    name_or_path : str or path-like

    Returns
    -------
    dict
        ``{key path: (value, unit, source)}``.
    """
    try:
        data = tomllib.loads(text(kind, name_or_path))
    except tomllib.TOMLDecodeError as exc:
        raise _ParameterError(f"{kind} file {name_or_path}", "TOML", f"is not valid TOML: {exc}") from None
    out = {}

    def walk(node, path):
        if isinstance(node, dict):
            if "value" in node and set(node) <= {"value", "unit", "source"}:
                out[path] = (node["value"], node.get("unit", ""), node.get("source", ""))
                return
            for k, v in node.items():
                walk(v, f"{path}.{k}" if path else k)
        elif isinstance(node, list):
            for i, v in enumerate(node):
                walk(v, f"{path}[{i}]")
        elif isinstance(node, (int, float)) and not isinstance(node, bool):
            out[path] = (node, "", "")

    walk({k: v for k, v in data.items() if k not in _TOP_EXTRA}, kind)
    return out


# ----------------------------------------------------------------------------- build
def _number(path, raw, meta):
    unit = meta["unit"]
    if isinstance(raw, dict):
        extra = set(raw) - {"value", "unit", "source"}
        if extra:
            raise _ParameterError(f"{path}.{sorted(extra)[0]}", raw[sorted(extra)[0]],
                                 "unknown key; a quantity has keys value, unit, source")
        if "value" not in raw:
            raise _ParameterError(f"{path}.value", None, "missing key")
        if "unit" in raw and str(raw["unit"]) != unit:
            raise _ParameterError(f"{path}.unit", raw["unit"], f"must be {unit!r}")
        raw = raw["value"]
    if isinstance(raw, bool) or not isinstance(raw, (int, float)):
        raise _ParameterError(path, raw, f"must be a number in {unit}")
    return _check_quantity(path, raw, meta)


def _build(cls, data, path):
    if not isinstance(data, dict):
        raise _ParameterError(path, data, f"must be a table ({cls.__name__})")
    fields = {f.name: f for f in dataclasses.fields(cls)}
    for key in data:
        if key not in fields:
            raise _ParameterError(f"{path}.{key}", data[key],
                                 f"unknown key; allowed keys: {', '.join(fields)}")
    kwargs = {}
    for name, f in fields.items():
        p = f"{path}.{name}"
        if name not in data:
            raise _ParameterError(p, None, "missing key")
        raw = data[name]
        meta = f.metadata
        if "unit" in meta:
            kwargs[name] = _number(p, raw, meta)
        elif "item" in meta and f.type in ("tuple", tuple):
            if not isinstance(raw, list) or not raw:
                raise _ParameterError(p, raw, f"must be a non-empty array of {meta['item'].__name__} tables")
            kwargs[name] = tuple(_build(meta["item"], r, f"{p}[{i}]") for i, r in enumerate(raw))
        elif "item" in meta:
            kwargs[name] = _build(meta["item"], raw, p)
        else:
            if not isinstance(raw, str):
                raise _ParameterError(p, raw, "must be a string")
            if "choices" in meta and raw not in meta["choices"]:
                raise _ParameterError(p, raw, f"must be one of {', '.join(meta['choices'])}")
            kwargs[name] = raw
    return cls(**kwargs)


# ----------------------------------------------------------------------------- write
def _fmt(v):
    if isinstance(v, float) and math.isinf(v):
        return "inf"
    return repr(float(v))


def dumps(obj, srcs=None, header="", description=None) -> str:
    """Write a Bogie or Track as TOML that :func:`load` reads back.

    Parameters
    ----------
    obj : Bogie or Track
    srcs : dict, optional
        ``{key path: source text}``; numbers without an entry get ``""``.
    header : str
        Comment lines placed at the top.
    description : str, optional
        One-line description written after ``kind``.
    """
    kind = "bogie" if isinstance(obj, _Bogie) else "track"
    srcs = srcs or {}
    lines = [f"# {ln}" if ln else "#" for ln in header.splitlines()]
    lines += [f'kind = "{kind}"']
    if description:
        lines += [f'description = "{description.replace(chr(34), chr(39))}"']
    tables = []

    def scalar_lines(o, path):
        out = []
        for f in dataclasses.fields(o):
            v = getattr(o, f.name)
            p = f"{path}.{f.name}"
            if "unit" in f.metadata:
                s = srcs.get(p, "").replace('"', "'")
                out.append(f'{f.name} = {{ value = {_fmt(v)}, unit = "{f.metadata["unit"]}", source = "{s}" }}')
            elif "item" not in f.metadata:
                out.append(f'{f.name} = "{v}"')
        return out

    def walk(o, path, tpath):
        for f in dataclasses.fields(o):
            if "item" not in f.metadata:
                continue
            v = getattr(o, f.name)
            p, tp = f"{path}.{f.name}", f"{tpath}.{f.name}" if tpath else f.name
            if isinstance(v, tuple):
                for i, it in enumerate(v):
                    tables.append((f"[[{tp}]]", scalar_lines(it, f"{p}[{i}]")))
            else:
                tables.append((f"[{tp}]", scalar_lines(v, p)))
                walk(v, p, tp)

    lines += scalar_lines(obj, kind)
    walk(obj, kind, "")
    for head, body in tables:
        lines += ["", head] + body
    return "\n".join(lines) + "\n"


_LINE = re.compile(r'^(?P<key>\w+)\s*=\s*\{\s*value\s*=\s*(?P<val>[^,]+),\s*unit\s*=\s*"(?P<unit>[^"]*)",'
                   r'\s*source\s*=\s*"(?P<src>[^"]*)"\s*\}(?P<rest>.*)$')


def update_text(toml_text, changes):
    """Change numbers of a parameter file in place, keeping its layout and comments.

    Parameters
    ----------
    toml_text : str
        A parameter file (every number an inline table with value, unit, source).
    changes : dict
        ``{key path: (value, source)}`` with key paths as in :func:`sources`
        without the leading kind, e.g. ``"frame.mass"`` or
        ``"wheelset.rings[2].mass"``.

    Returns
    -------
    str
        The new text; raises :class:`bogietrack.ParameterError` if a key path is
        not in the file.
    """
    table, counts, done = "", {}, set()
    out = []
    for ln in toml_text.splitlines():
        st = ln.strip()
        if st.startswith("[[") :
            name = st.split("#")[0].strip().strip("[]")
            counts[name] = counts.get(name, -1) + 1
            table = f"{name}[{counts[name]}]"
        elif st.startswith("["):
            table = st.split("#")[0].strip().strip("[]")
        m = _LINE.match(st)
        if m:
            key = f"{table}.{m.group('key')}" if table else m.group("key")
            if key in changes:
                value, src = changes[key]
                src = str(src).replace('"', "'")
                ln = (f'{m.group("key")} = {{ value = {_fmt(value)}, unit = "{m.group("unit")}", '
                      f'source = "{src}" }}{m.group("rest")}')
                done.add(key)
        out.append(ln)
    missing = sorted(set(changes) - done)
    if missing:
        raise _ParameterError("key", missing[0], "not a number of this parameter file")
    return "\n".join(out) + "\n"
