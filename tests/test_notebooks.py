"""An example notebook executed by a real Jupyter kernel without a display shows its
figure inline: bogietrack's plot() leaves the kernel's (inline) backend alone."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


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
