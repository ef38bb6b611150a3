"""The example notebooks executed by a real Jupyter kernel (nbclient) without a display:
every cell runs without an error, the figure is shown inline (bogietrack's plot() leaves
the kernel's inline backend alone) and written to a file.

Every notebook runs in quick mode (``BOGIETRACK_QUICK=1``: the settings of ``bogietrack
paper --quick``) in the default test run; with the paper's settings the quick ones run by
default too and the others with ``python -m pytest -m notebooks``."""

import warnings
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "examples").glob("fig*.ipynb"))
#: Notebooks that take a few seconds with the paper's settings: in the default run in both
#: modes; the others with the paper's settings behind -m notebooks.
QUICK_NOTEBOOKS = {"fig02_soft_track_receptance.ipynb", "fig03_hard_track_receptance.ipynb",
                   "fig05_tracks_compared.ipynb", "fig07_torsion_modes.ipynb"}


def _execute(path, tmp_path, monkeypatch, quick):
    """Run a notebook in a fresh python3 kernel in ``tmp_path``; return its code cells."""
    import nbclient
    import nbformat

    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("MPLBACKEND", raising=False)
    monkeypatch.setenv("OPENBLAS_NUM_THREADS", "1")
    if quick:
        monkeypatch.setenv("BOGIETRACK_QUICK", "1")
    else:
        monkeypatch.delenv("BOGIETRACK_QUICK", raising=False)
    nb = nbformat.read(path, as_version=4)
    nbclient.NotebookClient(nb, timeout=600, kernel_name="python3",
                            resources={"metadata": {"path": str(tmp_path)}}).execute()
    code = [c for c in nb.cells if c.cell_type == "code"]
    errors = [o for c in code for o in c.outputs if o.output_type == "error"]
    assert not errors, errors
    settings = "".join(o.get("text", "") for o in code[0].outputs)
    assert f"settings: {'quick' if quick else 'full'}" in settings, settings
    pngs = [o for c in code for o in c.outputs if "image/png" in o.get("data", {})]
    assert pngs, "the notebook's figure is not shown inline"
    assert list(tmp_path.glob("*.png")), "the notebook should write its figure"
    return code


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_quick(path, tmp_path, monkeypatch):
    _execute(path, tmp_path, monkeypatch, quick=True)


@pytest.mark.parametrize("path", [pytest.param(p, id=p.stem, marks=() if p.name in QUICK_NOTEBOOKS
                                               else pytest.mark.notebooks) for p in NOTEBOOKS])
def test_notebook_full(path, tmp_path, monkeypatch):
    _execute(path, tmp_path, monkeypatch, quick=False)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_ships_clean(path):
    """Valid nbformat 4.5 with cell ids (no MissingIDFieldWarning), no outputs, and the
    settings cell first."""
    import nbformat

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        nb = nbformat.read(path, as_version=4)
        nbformat.validate(nb)
    assert (nb.nbformat, nb.nbformat_minor) >= (4, 5)
    assert all(c.get("id") for c in nb.cells), "every cell needs an id"
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert all(not c.outputs and c.execution_count is None for c in code), "outputs must be cleared"
    assert "BOGIETRACK_QUICK" in code[0].source and "LEVELS" in code[0].source, \
        "the first code cell chooses the settings (bogietrack.studies.LEVELS)"


def test_notebook_figure_inline_without_display(tmp_path, monkeypatch):
    nbclient = pytest.importorskip("nbclient")
    nbformat = pytest.importorskip("nbformat")
    pytest.importorskip("ipykernel")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("MPLBACKEND", raising=False)
    monkeypatch.setenv("OPENBLAS_NUM_THREADS", "1")
    nb = nbformat.read(ROOT / "examples" / "fig03_hard_track_receptance.ipynb", as_version=4)
    nb.cells.append(nbformat.v4.new_code_cell(
        "import os, matplotlib\nprint('DISPLAY' in os.environ, matplotlib.get_backend())"))
    nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                            resources={"metadata": {"path": str(tmp_path)}}).execute()
    code = [c for c in nb.cells if c.cell_type == "code"]
    pngs = [o for c in code[:-1] for o in c.outputs if "image/png" in o.get("data", {})]
    assert pngs, "the notebook's figure is not shown inline"
    last = "".join(o.get("text", "") for o in code[-1].outputs)
    assert last.split()[0] == "False" and "inline" in last.lower(), last
