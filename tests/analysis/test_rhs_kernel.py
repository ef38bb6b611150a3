"""The compiled right-hand side (extra ``bogietrack[fast]``) against the numpy reference."""

import numpy as np
import pytest

from bogietrack.analysis import ModalModel, Simulation
from bogietrack import ParameterError

pytest.importorskip("numba")


@pytest.fixture(scope="module")
def modal(bogie, hard):
    return ModalModel(bogie, hard, v0=75.6, basis_f_max=600.0)


def _states(sim, rng, n=12):
    """Random states about the static one; every third far enough out for flange contact and
    wheel lift."""
    y0 = sim.static_state()
    out = []
    for k in range(n):
        y = y0 + np.concatenate([1e-5 * rng.standard_normal(sim.N), 1e-3 * rng.standard_normal(sim.N)])
        if k % 3 == 0:
            y[:sim.N] += 5e-2 * rng.standard_normal(sim.N)
        out.append((float(rng.uniform(0.0, 0.05)), y))
    return out


@pytest.mark.parametrize("opts", [{}, {"lateral": False}, {"unbalance": False}, {"parametric": False},
                                  {"hertz": "linear"}, {"kinematic_coupling": True},
                                  {"curve_radius": -1200.0, "cant": 0.1}],  # a right curve the wheels stay on
                         ids=["whole", "vertical", "no-unbalance", "no-parametric", "linear-hertz",
                              "kinematic", "curve"])
def test_compiled_rhs_matches_numpy_reference(modal, opts):
    sim = Simulation(modal, **opts)
    assert sim.kernel_data() is not None
    rng = np.random.default_rng(3)
    flange = lift = False
    for t, y in _states(sim, rng):
        ref = sim.rhs(t, y)
        fast = sim.rhs_compiled(t, y)
        assert np.max(np.abs(fast - ref)) <= 1e-12 * np.max(np.abs(ref))
        cs = sim.contact_state(t, y[:sim.N], y[sim.N:])
        flange |= bool(np.any(cs["flange"]))
        lift |= bool(np.any(cs["Q"] <= 0.0))
    # the states reach the flange fillet and the wheel lift, where the branches differ
    assert lift and (flange or not sim.lateral)


def test_run_compiled_takes_the_steps_of_scipy_rk45(modal):
    sim = Simulation(modal)
    fast = sim.run(0.01)
    ref = sim.run(0.01, kernel="numpy")
    assert fast.success and ref.success
    assert fast.info["rhs_evaluations"] == ref.info["rhs_evaluations"]
    assert np.max(np.abs(fast.Q - ref.Q)) <= 1e-9 * sim.Q0
    assert np.max(np.abs(fast.r - ref.r)) <= 1e-9 * np.max(np.abs(ref.r))


def test_batched_contact_state_equals_pointwise(modal):
    sim = Simulation(modal)
    rng = np.random.default_rng(5)
    st = _states(sim, rng, n=9)
    t = np.array([s[0] for s in st])
    Y = np.array([s[1] for s in st]).T
    N = sim.N
    batch = sim.contact_state(t, Y[:N], Y[N:])
    for k in range(t.size):
        one = sim.contact_state(t[k], Y[:N, k], Y[N:, k])
        for name, v in one.items():
            v = np.asarray(v, dtype=float)
            assert np.max(np.abs(batch[name][:, k] - v)) <= 1e-12 * max(np.max(np.abs(v)), 1e-300), name


def test_compiled_run_with_roughness_equals_numpy(modal):
    """With a roughness the compiled right-hand side drives scipy's own RK45."""
    def rough(t):
        return np.full(4, 2e-5 * np.sin(2 * np.pi * 300.0 * t))

    sim = Simulation(modal, roughness=rough)
    fast = sim.run(0.005, n_out=51)
    ref = sim.run(0.005, n_out=51, kernel="numpy")
    assert fast.success and ref.success
    assert fast.info["rhs_evaluations"] == ref.info["rhs_evaluations"]
    assert np.max(np.abs(fast.Q - ref.Q)) <= 1e-9 * sim.Q0
    assert np.ptp(ref.Q) > 1e-3 * sim.Q0                 # the roughness does act


def test_kernel_option(modal):
    sim = Simulation(modal, force=lambda t: {"ws1/u@wheel1": 0.0})
    assert sim.kernel_data() is None
    with pytest.raises(ParameterError):
        sim.rhs_compiled(0.0, np.zeros(2 * sim.N))
    with pytest.raises(ParameterError):
        Simulation(modal).run(0.001, kernel="fortran")


def test_a_wrong_kernel_is_not_used(modal, monkeypatch):
    """The compiled path is checked against the reference once per Simulation (a stale
    compiled cache, say): a kernel that disagrees is dropped and the numpy path runs."""
    import bogietrack.analysis._rhs_kernel as rk

    def wrong(t, y, h, P, out):
        out[:] = 0.0
        return True

    monkeypatch.setattr(rk, "rhs_kernels", lambda: (wrong, None, None))
    sim = Simulation(modal)
    assert sim.kernel_data() is None
    res = sim.run(0.002)
    ref = Simulation(modal).run(0.002, kernel="numpy")
    assert np.array_equal(res.Q, ref.Q)
