"""Shared objects of the reliability tests: one small system whose model parts are cached."""

import pytest


@pytest.fixture(scope="session")
def small_system():
    """25ANa on the hard track, basis 300 Hz (built once for every property test)."""
    import bogietrack as bt

    s = bt.System(bt.presets.bogie("25ANa"), bt.presets.track("hard"))
    s.modal_model(300.0)
    return s
