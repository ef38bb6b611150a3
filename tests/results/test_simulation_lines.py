"""SimulationResult.line_amplitudes and the translational slip (docs/model.md, "Resultant slip")."""

import numpy as np
import pytest

import bogietrack as bt
from bogietrack.results import SimulationResult


def _result(t, x):
    z = np.zeros((4, t.size))
    return SimulationResult(t, x, z, z, z, z, z, np.zeros((1, t.size)), True, "ok",
                            slip_x=np.abs(x), slip_y=np.abs(0.5 * x), slip_spin=z)


def test_line_amplitudes_recover_a_sum_of_lines_on_an_uneven_grid():
    """Three lines with a mean on unevenly spaced times, a window that holds no whole period."""
    rng = np.random.default_rng(3)
    t = np.sort(rng.uniform(0.0, 0.613, 3000))
    amps = np.array([[1.0, 0.3, 2.0], [0.5, 0.0, 1.0], [0.0, 0.2, 0.1], [3.0, 1.0, 0.0]])
    f = np.array([26.16, 52.32, 126.0])
    ph = rng.uniform(0, 2 * np.pi, (4, 3))
    x = 7.0 + np.sum(amps[:, :, None] * np.cos(2 * np.pi * f[None, :, None] * t + ph[:, :, None]), axis=1)
    res = _result(t, x)
    got = res.line_amplitudes("Q", f, t_from=0.1)
    np.testing.assert_allclose(got, amps, atol=1e-9)
    # a frequency not in the signal, fitted beside the true lines, gets nothing
    extra = res.line_amplitudes("Q", np.append(f, 80.0), t_from=0.1)
    np.testing.assert_allclose(extra[:, :3], amps, atol=1e-9)
    assert np.all(extra[:, 3] < 1e-9)


def test_translational_slip_is_the_resultant_without_spin():
    t = np.linspace(0.0, 0.1, 200)
    x = np.sin(2 * np.pi * 30 * t)[None, :] * np.arange(1, 5)[:, None]
    res = _result(t, x)
    np.testing.assert_allclose(res.slip_translational, np.hypot(np.abs(x), np.abs(0.5 * x)))
    s = res.summary()
    np.testing.assert_allclose(s["slip_translational"]["max"],
                               np.max(res.slip_translational[:, t >= 0.05], axis=1))


@pytest.mark.parametrize("bad", [[], [0.0], [-3.0], [10.0, 10.0], [np.nan]])
def test_line_amplitudes_refuse_bad_frequencies(bad):
    t = np.linspace(0.0, 0.1, 200)
    with pytest.raises(bt.ParameterError, match="frequencies"):
        _result(t, np.zeros((4, t.size))).line_amplitudes("Q", bad)


def test_line_amplitudes_refuse_unknown_history():
    t = np.linspace(0.0, 0.1, 200)
    with pytest.raises(bt.ParameterError, match="name"):
        _result(t, np.zeros((4, t.size))).line_amplitudes("nope", [10.0])
