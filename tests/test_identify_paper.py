"""The paper-consistent parameter set (issue 10) and the (3.17) phase-free FRF sum."""

import numpy as np

import bogietrack as bt

BOGIE = bt.presets.bogie("25ANa")


def test_paper_formula_uses_abs_v_and_is_non_negative():
    """(3.17) with |V|: non-negative and, by the triangle inequality, >= the complex series."""
    f = np.linspace(5.0, 400.0, 60)
    r = bt.System(BOGIE, bt.presets.track("hard")).frf(f, f_max=500.0, residual=False,
                                                        formula="paper")
    assert np.all(r.paper_sum >= 0.0)
    assert np.all(r.paper_sum >= np.abs(r.receptance["relative"]) * (1 - 1e-9))
