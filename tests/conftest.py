"""Test configuration.

The matrices of this library are small (tens to a few hundred rows); a
multithreaded BLAS only adds thread start-up and contention on a 2-core CI
machine (observed 50x slower eigen-solves), so tests use one BLAS thread.
"""

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")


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
