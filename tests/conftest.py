"""Test configuration.

No BLAS thread setting here: the library runs its small dense work with one
BLAS thread by itself and restores the caller's setting afterwards
(bogietrack.blas_threads, docs/performance.md).
"""

import pytest


@pytest.fixture(scope="session")
def bogie():
    """The 25ANa preset (shared, immutable)."""
    import bogietrack as bt

    return bt.presets.bogie("25ANa")


@pytest.fixture(scope="session")
def hard():
    """The hard-track preset (shared, immutable)."""
    import bogietrack as bt

    return bt.presets.track("hard")


@pytest.fixture(scope="session")
def system_hard_small(bogie, hard):
    """A System on the hard track whose cached model parts the tests share."""
    import bogietrack as bt

    return bt.System(bogie, hard)
