"""The package's structure keeps its rules: one import path per public name, nothing
private used across modules, no side effects on import."""

import ast
import importlib
import inspect
import pkgutil
import subprocess
import sys
from pathlib import Path

import bogietrack

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src" / "bogietrack"


def _modules():
    yield "bogietrack"
    for m in pkgutil.walk_packages(bogietrack.__path__, "bogietrack."):
        yield m.name


def _is_public(modname):
    return not any(part.startswith("_") for part in modname.split("."))


def _python_files():
    for base in ("src", "tests", "benchmarks", "examples", "scripts"):
        yield from (ROOT / base).rglob("*.py")


def test_no_module_imports_an_underscored_name_from_another():
    bad = []
    for p in _python_files():
        tree = ast.parse(p.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.module != "__future__":
                own = node.level == 0 and not (node.module or "").startswith("bogietrack")
                if own:
                    continue
                for a in node.names:
                    if a.name.startswith("_") and not a.name.startswith("__"):
                        bad.append(f"{p.relative_to(ROOT)}:{node.lineno} imports {a.name}")
    assert not bad, "\n".join(bad)


def _own_private_names(tree):
    """Private attributes and methods a module defines itself (``self._x = ...``, ``def _x``)."""
    own = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)) and node.name.startswith("_"):
            own.add(node.name)
        if isinstance(node, ast.Attribute) and isinstance(node.ctx, ast.Store) \
                and isinstance(node.value, ast.Name) and node.value.id in ("self", "cls"):
            own.add(node.attr)
    return own


def test_no_private_attribute_read_across_modules():
    """``obj._name`` only for private attributes the reading module defines itself (its own
    classes' state), never for another module's."""
    bad = []
    for p in list((ROOT / "src").rglob("*.py")) + list((ROOT / "tests").rglob("*.py")):
        tree = ast.parse(p.read_text())
        own = _own_private_names(tree)
        for node in ast.walk(tree):
            if isinstance(node, ast.Attribute) and node.attr.startswith("_") and not node.attr.startswith("__"):
                base = node.value
                if isinstance(base, ast.Name) and base.id in ("self", "cls"):
                    continue
                if node.attr in own:
                    continue
                bad.append(f"{p.relative_to(ROOT)}:{node.lineno} reads .{node.attr}")
    assert not bad, "\n".join(bad)


def test_every_public_name_has_one_import_path():
    """A class or function of bogietrack is reachable from exactly one public module:
    its own, or the namespace package over the private module that defines it."""
    homes = {}
    for modname in _modules():
        if not _is_public(modname):
            continue
        mod = importlib.import_module(modname)
        for name, obj in vars(mod).items():
            if name.startswith("_") or inspect.ismodule(obj):
                continue
            if not (inspect.isclass(obj) or inspect.isfunction(obj)):
                continue
            if not getattr(obj, "__module__", "").startswith("bogietrack"):
                continue
            defined = obj.__module__
            rel = defined[len(modname):].lstrip(".") if defined.startswith(modname) else None
            # the package's top level is the face of a few names (System, ParameterError, load)
            ok = defined == modname or (not _is_public(defined) and (
                modname == "bogietrack" or (rel is not None and rel.split(".")[0].startswith("_"))))
            assert ok, f"{modname}.{name} re-exports {defined}.{obj.__qualname__}"
            homes.setdefault(id(obj), set()).add(f"{modname}.{name}")
    dup = [sorted(v) for v in homes.values() if len(v) > 1]
    assert not dup, dup


def test_namespaces_list_what_they_export():
    for modname in _modules():
        if not _is_public(modname):
            continue
        mod = importlib.import_module(modname)
        assert hasattr(mod, "__all__"), f"{modname} has no __all__"
        for name in mod.__all__:
            assert hasattr(mod, name), f"{modname}.__all__ names a missing {name}"


def test_import_has_no_side_effects():
    code = ("import sys, bogietrack, bogietrack.cli;"
            "import bogietrack.analysis, bogietrack.results, bogietrack.verification;"
            "assert 'matplotlib' not in sys.modules, 'matplotlib imported';"
            "assert 'numba' not in sys.modules, 'numba imported'")
    subprocess.run([sys.executable, "-c", code], check=True)


def test_no_backend_change_in_library():
    for p in SRC.rglob("*.py"):
        text = p.read_text()
        assert "matplotlib.use(" not in text and "plt.switch_backend" not in text, p.name


def test_every_expected_failure_names_the_failure_it_expects():
    """An ``xfail`` must say which exception it expects (``raises=``): otherwise a test that
    breaks for an unrelated reason (a renamed option, a missing file) passes as expected."""
    bare = []
    for path in (ROOT / "tests").rglob("*.py"):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
                    and node.func.attr == "xfail"
                    and not any(k.arg == "raises" for k in node.keywords)):
                bare.append(f"{path.relative_to(ROOT)}:{node.lineno}")
    assert not bare, bare
