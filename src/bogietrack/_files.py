"""Writing files safely: every output goes to a temporary file in the same directory
and is renamed into place, so a failure or an interruption never leaves a partial file."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from ._validation import ParameterError

__all__ = ["atomic_write", "atomic_write_text"]


def _umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


def atomic_write(path, write):
    """Write ``path`` through a temporary file, then rename it into place.

    Parameters
    ----------
    path : str or path-like
        Destination; its directory must exist.
    write : callable
        ``write(fh)`` writes the content to the binary file object ``fh``.

    Returns
    -------
    pathlib.Path
    """
    path = Path(path)
    if not path.parent.is_dir():
        raise ParameterError("path", str(path), f"directory {str(path.parent)!r} does not exist")
    if path.is_dir():
        raise ParameterError("path", str(path), "is a directory, expected a file name")
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            write(fh)
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; give the permissions open() would
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def atomic_write_text(path, text):
    """Write a text file atomically (UTF-8).

    Parameters
    ----------
    path : str or path-like
    text : str

    Returns
    -------
    pathlib.Path
    """
    data = text.encode("utf-8")
    return atomic_write(path, lambda fh: fh.write(data))
