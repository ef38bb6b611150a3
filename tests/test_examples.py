"""The example scripts run as written and print what docs/simulation.md quotes."""

import os
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_wheel_polygonisation_example_matches_its_frf_prediction(tmp_path):
    """examples/wheel_polygonisation.py: the simulated contact-force amplitude of a 20th-order
    polygon equals the linear FRF's |Q/r| h0 within 2 %, and the figure is written where it runs."""
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    out = subprocess.run([sys.executable, str(ROOT / "examples" / "wheel_polygonisation.py"), "20", "0.05", "55.6"],
                         cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600, check=True).stdout
    m = re.search(r"amplitude ([\d.]+) kN \(linear FRF prediction ([\d.]+) kN\)", out)
    assert m, out
    sim, lin = map(float, m.groups())
    assert abs(sim / lin - 1.0) < 0.02 and lin > 1.0
    assert "excitation 384.7 Hz" in out
    assert (tmp_path / "wheel_polygonisation.png").stat().st_size > 5000
