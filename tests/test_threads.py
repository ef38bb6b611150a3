"""BLAS threads: one inside the library's routines, the user's own setting outside."""

import os
import subprocess
import sys

import pytest
from threadpoolctl import threadpool_info, threadpool_limits

import bogietrack as bt
from bogietrack.wheelset import WheelsetModel


def _blas_threads():
    return sorted((i["filepath"], i["num_threads"]) for i in threadpool_info()
                  if i["user_api"] == "blas")


@pytest.fixture
def spy(monkeypatch):
    """Record the BLAS thread counts seen inside the root search (at every trial frequency)."""
    seen = []
    orig = WheelsetModel.bending_dynamic_stiffness

    def wrapped(self, *a, **k):
        seen.append({n for _, n in _blas_threads()})
        return orig(self, *a, **k)

    monkeypatch.setattr(WheelsetModel, "bending_dynamic_stiffness", wrapped)
    return seen


def test_modes_restore_user_setting_and_use_one_thread_inside(spy):
    system = bt.System(bt.presets.bogie("25ANa"), bt.presets.track("hard"))
    with threadpool_limits(limits=3, user_api="blas"):
        before = _blas_threads()
        assert {n for _, n in before} == {3}
        system.modes(bending_f_max=30.0, torsion_f_max=300.0)
        assert _blas_threads() == before          # the user's setting, unchanged
    assert spy and all(s == {1} for s in spy)    # one thread inside the library


def test_setting_more_threads_or_none(spy):
    bm = bt.System(bt.presets.bogie("25ANa"), bt.presets.track("hard"))
    old = bt.set_blas_threads(2)
    try:
        with threadpool_limits(limits=3, user_api="blas"):
            bm.modes(bending_f_max=20.0, torsion_f_max=200.0)
            assert spy and all(s == {2} for s in spy)
            spy.clear()
            bt.set_blas_threads(None)               # leave the threads alone
            assert bt.blas_threads() is None
            bm.modes(bending_f_max=20.0, torsion_f_max=200.0)
            assert spy and all(s == {3} for s in spy)
    finally:
        bt.set_blas_threads(old)


def _limit_in_fresh_process(value):
    env = {k: v for k, v in os.environ.items() if k != "BOGIETRACK_BLAS_THREADS"}
    if value is not None:
        env["BOGIETRACK_BLAS_THREADS"] = value
    out = subprocess.run([sys.executable, "-c", "import bogietrack as bt\ntry:\n print(bt.blas_threads())\n"
                          "except bt.ParameterError as e:\n print('error', e.name)"],
                         env=env, capture_output=True, text=True, check=True)
    return out.stdout.strip()


def test_environment_variable():
    assert _limit_in_fresh_process(None) == "1"
    assert _limit_in_fresh_process("4") == "4"
    assert _limit_in_fresh_process("none") == "None"
    assert _limit_in_fresh_process("zero") == "error BOGIETRACK_BLAS_THREADS"
    with pytest.raises(bt.ParameterError):
        bt.set_blas_threads(0)
