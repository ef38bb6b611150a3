"""Documentation is true to the code: numpydoc on the public API, generated pages current,
the README's examples run (the notebooks: tests/test_notebooks.py; the site: tests/test_api_docs.py)."""

import importlib
import inspect
import pkgutil
import sys
from pathlib import Path

import pytest

import bogietrack

ROOT = Path(__file__).resolve().parents[1]


def _public_objects():
    for m in pkgutil.walk_packages(bogietrack.__path__, "bogietrack."):
        if any(part.startswith("_") for part in m.name.split(".")):
            continue
        mod = importlib.import_module(m.name)
        for name in getattr(mod, "__all__", []):
            obj = getattr(mod, name)
            if inspect.isfunction(obj) or inspect.isclass(obj):
                yield f"{mod.__name__}.{name}", obj


@pytest.mark.parametrize("qualname,obj", list(_public_objects()), ids=lambda x: x if isinstance(x, str) else "")
def test_numpydoc(qualname, obj):
    doc = inspect.getdoc(obj)
    assert doc and doc.splitlines()[0].strip(), f"{qualname} has no docstring"
    target = obj.__init__ if inspect.isclass(obj) else obj
    try:
        params = [p for p in inspect.signature(target).parameters.values()
                  if p.name not in ("self", "cls") and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]
    except (TypeError, ValueError):
        params = []
    is_dataclass = inspect.isclass(obj) and hasattr(obj, "__dataclass_fields__")
    if params and not is_dataclass and not (inspect.isclass(obj) and issubclass(obj, Exception)):
        assert "Parameters\n----------" in doc, f"{qualname}: no numpydoc Parameters section"
        for p in params:
            assert p.name in doc, f"{qualname}: parameter {p.name!r} not documented"


def test_parameters_doc_is_current():
    sys.path.insert(0, str(ROOT / "scripts"))
    try:
        import make_parameters_doc
    finally:
        sys.path.pop(0)
    assert (ROOT / "docs" / "parameters.md").read_text() == make_parameters_doc.render(), \
        "docs/parameters.md is stale: run python scripts/make_parameters_doc.py"


def test_no_prints_in_library():
    for p in (ROOT / "src" / "bogietrack").rglob("*.py"):
        if p.name == "cli.py":
            continue
        for i, line in enumerate(p.read_text().splitlines(), 1):
            assert not line.lstrip().startswith("print("), f"{p.name}:{i} prints"


def test_readme_python_example_runs(tmp_path, monkeypatch):
    import re

    import matplotlib

    matplotlib.use("Agg")
    monkeypatch.chdir(tmp_path)
    blocks = re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), re.S)
    assert blocks, "README has no python example"
    for code in blocks:
        exec(compile(code, "README.md", "exec"), {"__name__": "__main__"})
    assert (tmp_path / "hard.png").exists() and (tmp_path / "hard.json").exists()


def test_readme_commands_match_ci():
    import re

    readme = (ROOT / "README.md").read_text()
    test_cmd = re.search(r"## Run the tests\n\n```bash\n(.*?)\n```", readme, re.S).group(1).strip()
    ci = (ROOT / ".ci" / "run").read_text()
    assert test_cmd in ci, ".ci/run must run exactly the README's test command"


def _resolves(path):
    """A dotted ``bogietrack...`` path names a module, an attribute, or an instance attribute
    that the class sets in its own source (``self.<name> =``)."""
    import re

    parts = path.split(".")
    for i in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:i]))
        except ImportError:
            continue
        for p in parts[i:]:
            if hasattr(obj, p):
                obj = getattr(obj, p)
            elif inspect.isclass(obj) and re.search(rf"self\.{p}\s*=", inspect.getsource(obj)):
                return True
            else:
                return False
        return True
    return False


def test_dotted_paths_in_the_docs_exist():
    """Every `bogietrack.<...>` path written in the README and docs/*.md is importable."""
    import re

    pat = re.compile(r"`(bogietrack(?:\.[A-Za-z_][A-Za-z0-9_]*)+)")
    bad = sorted({f"{f.name}: {m.group(1)}" for f in [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
                  for m in pat.finditer(f.read_text()) if not _resolves(m.group(1))})
    assert not bad, bad
