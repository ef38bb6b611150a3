"""The documentation site (docs/: the Markdown pages and the API reference) builds with
Sphinx without a single warning -- nitpicky, so every cross-reference resolves -- and the
API reference documents every public name."""

import importlib
import inspect
import os
import pkgutil
import subprocess
import sys
import zlib
from pathlib import Path

import bogietrack

ROOT = Path(__file__).resolve().parents[1]


def _public_names():
    """``module.name`` of every public module and of every name in its ``__all__``."""
    mods = ["bogietrack"] + [m.name for m in pkgutil.walk_packages(bogietrack.__path__, "bogietrack.")
                             if not any(p.startswith("_") for p in m.name.split("."))]
    for modname in mods:
        yield modname
        mod = importlib.import_module(modname)
        for name in getattr(mod, "__all__", []):
            if not name.startswith("_") and not inspect.ismodule(getattr(mod, name)):
                yield f"{modname}.{name}"


def _inventory(path):
    """Python object names in a Sphinx ``objects.inv`` (format version 2)."""
    raw = path.read_bytes()
    header_end = 0
    for _ in range(4):                      # four text lines, then zlib-compressed entries
        header_end = raw.index(b"\n", header_end) + 1
    names = set()
    for line in zlib.decompress(raw[header_end:]).decode().splitlines():
        name, role = line.split(" ", 2)[:2]
        if role.startswith("py:"):
            names.add(name)
    return names


def test_docs_build_without_warnings_and_document_every_public_name(tmp_path):
    out = tmp_path / "html"
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    run = subprocess.run([sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html",
                          "-d", str(tmp_path / "doctrees"), str(ROOT / "docs"), str(out)],
                         capture_output=True, text=True, env=env, cwd=ROOT)
    assert run.returncode == 0 and not run.stderr.strip(), run.stderr[-6000:]
    for page in sorted((ROOT / "docs").glob("*.md")):
        assert (out / page.with_suffix(".html").name).exists(), f"{page.name} is not in the site"
    missing = sorted(set(_public_names()) - _inventory(out / "objects.inv"))
    assert not missing, f"not in the API reference: {missing}"
