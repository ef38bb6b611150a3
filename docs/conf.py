"""Sphinx configuration of the bogietrack documentation.

Build (from the repository root, with the ``docs`` extra installed)::

    python -m sphinx -W --keep-going -b html docs docs/_build/html

``tests/test_api_docs.py`` runs this build and fails on any warning.
"""

import ast
import importlib
import importlib.util
import inspect

from sphinx.pycode import ModuleAnalyzer
from sphinx.util import logging

import bogietrack

project = "bogietrack"
author = "the bogietrack authors"
copyright = "the bogietrack authors, BSD-3-Clause"
release = version = bogietrack.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.mathjax",
    "numpydoc",
    "myst_parser",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "Thumbs.db", ".DS_Store"]

# --- Markdown pages (docs/*.md, also read on GitHub)
myst_enable_extensions = ["dollarmath"]
myst_heading_anchors = 3          # GitHub-style #anchors of the pages' links

# --- API reference
autodoc_default_options = {"members": True, "member-order": "bysource"}
autodoc_member_order = "bysource"
numpydoc_show_class_members = False   # autodoc documents the members itself
numpydoc_validation_checks = set()    # tests/test_docs.py checks the Parameters sections

# Nitpicky: every cross-reference must resolve.  The only exception is the
# numerical packages bogietrack builds on (numpy.ndarray in signatures,
# :func:`scipy.integrate.solve_ivp` in docstrings): the build is offline (no
# intersphinx inventories), so their names stay plain text instead of links.
nitpicky = True
nitpick_ignore_regex = [
    (r"py:(class|func|meth|data|obj|mod)", r"(numpy|scipy|matplotlib)(\..+)?"),
]

# --- HTML
html_theme = "furo"
html_title = f"bogietrack {release}"
html_static_path = []


# --- Constants of the namespaces
# A public namespace (``bogietrack.analysis``) re-exports constants from its private
# modules (``bogietrack.analysis._receptance.DEFAULT_FREQS``), where their ``#:`` doc
# comments are.  autodoc reads doc comments only in the documented module itself and
# leaves such constants out; the two handlers below add an ``autodata`` entry for each
# of them after the namespace's docstring and give it the doc comment of the module
# that defines it.  An exported constant without a doc comment is a warning (an error
# in the -W build).
_log = logging.getLogger(__name__)


def _defining_module(modname, name):
    """The module ``modname`` imports ``name`` from (``modname`` if it defines it)."""
    mod = importlib.import_module(modname)
    package = modname if mod.__file__.endswith("__init__.py") else modname.rpartition(".")[0]
    for node in ast.parse(inspect.getsource(mod)).body:
        if isinstance(node, ast.ImportFrom) and node.level \
                and any((a.asname or a.name) == name for a in node.names):
            return importlib.util.resolve_name("." * node.level + (node.module or ""), package)
    return modname


def _doc_comment(modname, name):
    return list(ModuleAnalyzer.for_module(modname).find_attr_docs().get(("", name), []))


def _reexported_constants(modname):
    mod = importlib.import_module(modname)
    for name in getattr(mod, "__all__", []):
        obj = getattr(mod, name)
        if name.startswith("_") or inspect.isclass(obj) or inspect.isroutine(obj) or inspect.ismodule(obj):
            continue
        home = _defining_module(modname, name)
        if home != modname:
            yield name, home


def _constants_docs(app, what, name, obj, options, lines):
    if what == "module":
        extra = []
        for const, _ in _reexported_constants(name):
            extra.append(f".. autodata:: {name}.{const}")
            if len(repr(getattr(obj, const))) > 120:     # a table or a long text: the doc only
                extra.append("   :no-value:")
            extra.append("")
        if extra:
            lines += ["", ".. rubric:: Constants", ""] + extra
    elif what == "data":
        modname, _, short = name.rpartition(".")
        home = _defining_module(modname, short)
        doc = _doc_comment(home, short)
        if not doc:
            _log.warning("%s: exported constant without a '#:' doc comment in %s", name, home)
        elif home != modname:
            lines[:] = doc


def setup(app):
    # after numpydoc (priority 500), which reformats the module docstrings
    app.connect("autodoc-process-docstring", _constants_docs, priority=600)
