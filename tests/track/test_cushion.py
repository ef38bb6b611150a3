"""The 26-DOF parametric track, (2.1), (2.2), (3.3): checked against closed forms,
energy expressions of (2.1) and symmetry."""

import dataclasses

import numpy as np
import pytest

from bogietrack import ParameterError, presets
from bogietrack.params import LateralCushion, VerticalCushion
from bogietrack.track import DOF_NAMES, TrackModel, lateral_cushion_matrices, passing_weight, sleeper_phase_shift, vertical_cushion_matrices

V = VerticalCushion(m1=300.0, m2=40.0, m3=20.0, k1=3e8, k2=4e8, k3=8e8, d1=6e4, d2=3e4, d3=1e3)
L = LateralCushion(m1=200.0, m2=30.0, m3=15.0, m4=0.05, k1=1e8, k2=1e8, k3=3e8, k4=5e5,
                   d1=4e4, d2=2e4, d3=1e3, d4=50.0)
TRACKS = ("soft", "hard", "very_hard")


def test_dof_count_is_26():
    assert len(DOF_NAMES) == 26 and len(set(DOF_NAMES)) == 26


def test_phase_shift_formula():
    # 2b = 2.5 m, l_s = 0.6 m: remainder 0.1 m, so Delta t_1 = -0.05/v0
    dt1, dt2 = sleeper_phase_shift(1.25, 0.6, 50.0)
    assert dt1 == pytest.approx(-0.1 / (2 * 50.0), rel=1e-12)
    assert dt2 == -dt1
    # exact multiple of l_s: no shift
    assert sleeper_phase_shift(1.2, 0.6, 50.0)[0] == pytest.approx(0.0, abs=1e-15)


def test_passing_weight_over_sleeper_and_mid_span():
    v0, ls, dt = 55.6, 0.6, 1e-3
    T = ls / v0
    assert passing_weight(dt, v0, ls, dt) == pytest.approx(1.0)
    assert passing_weight(dt + T / 2, v0, ls, dt) == pytest.approx(0.0, abs=1e-14)
    t = np.linspace(0, 3 * T, 601)
    lam = passing_weight(t, v0, ls, dt)
    np.testing.assert_allclose(passing_weight(t + T, v0, ls, dt), lam, atol=1e-12)
    assert lam.min() >= -1e-14 and lam.max() <= 1 + 1e-14
    # monotone from the sleeper (lambda = 1) to mid-span (lambda = 0)
    half = passing_weight(dt + np.linspace(0, T / 2, 200), v0, ls, dt)
    assert np.all(np.diff(half) <= 1e-14)
    # (2.2) written out directly
    x = 2 * np.pi * v0 * (t - dt) / ls
    ps, pb = 7.0, 3.0
    p22 = (ps + pb) / 2 + (ps - pb) / 2 * (np.cos(x) + 0.25 * (1 - np.cos(2 * x)))
    np.testing.assert_allclose(pb + lam * (ps - pb), p22, rtol=1e-12)


@pytest.mark.parametrize("name", TRACKS)
def test_matrices_spd_at_all_times(name):
    tm = TrackModel(presets.track(name), half_wheelbase=1.25, v0=55.6)
    T = 0.6 / 55.6
    for t in np.linspace(0, T, 13):
        M, D, K = tm.matrices(t)
        for A in (M, D, K):
            np.testing.assert_allclose(A, A.T, atol=0)
        assert np.linalg.eigvalsh(M).min() > 0
        assert np.linalg.eigvalsh(K).min() > 0
        assert np.linalg.eigvalsh(D).min() > -1e-9 * np.abs(D).max()


def test_parameters_follow_22_for_each_cushion():
    trk = presets.track("hard")
    v0, b = 40.0, 1.25
    tm = TrackModel(trk, half_wheelbase=b, v0=v0)
    dt1, dt2 = sleeper_phase_shift(b, trk.sleeper_spacing, v0)
    c = trk.cushion
    i31 = DOF_NAMES.index("z3L_1")
    i32 = DOF_NAMES.index("z3L_2")
    # cushion 1 over a sleeper at t = dt1, cushion 2 at t = dt2
    M, _, _ = tm.matrices(dt1)
    assert M[i31, i31] == pytest.approx(c.vertical_over_sleeper.m3)
    M, _, _ = tm.matrices(dt2)
    assert M[i32, i32] == pytest.approx(c.vertical_over_sleeper.m3)
    M, _, _ = tm.matrices(dt1 + trk.sleeper_spacing / (2 * v0))
    assert M[i31, i31] == pytest.approx(c.vertical_between_sleepers.m3)


def test_mean_matrices_use_first_component_of_22():
    trk = presets.track("hard")
    tm = TrackModel(trk)
    M, _, K = tm.mean_matrices()
    i = DOF_NAMES.index("z3L_1")
    c = trk.cushion
    assert M[i, i] == pytest.approx(0.5 * (c.vertical_over_sleeper.m3 + c.vertical_between_sleepers.m3))
    # it is not the time average (5 p_s + 3 p_b)/8 of (2.2)
    tavg = (5 * c.vertical_over_sleeper.m3 + 3 * c.vertical_between_sleepers.m3) / 8
    if c.vertical_over_sleeper.m3 != c.vertical_between_sleepers.m3:
        assert M[i, i] != pytest.approx(tavg, rel=1e-9)


def _single(vc=V, lc=L, s0=0.1):
    trk = presets.track("hard")
    cush = dataclasses.replace(trk.cushion, vertical_over_sleeper=vc, vertical_between_sleepers=vc,
                               lateral_over_sleeper=lc, lateral_between_sleepers=lc)
    return TrackModel(dataclasses.replace(trk, cushion=cush, s0=s0))


def test_vertical_static_stiffness_closed_form():
    tm = _single()
    k = 1.0 / (2.0 / V.k1 + 1.0 / V.k2 + 1.0 / V.k3)  # k1/2 per side in series with k2, k3
    assert tm.static_stiffness("vertical", "mean") == pytest.approx(k, rel=1e-12)


def test_vertical_receptance_against_modal_sum():
    # undamped cushion: receptance = sum phi_h^2 / (w_m^2 - w^2) with mass-normalised modes
    vc = dataclasses.replace(V, d1=0.0, d2=0.0, d3=0.0)
    tm = _single(vc)
    M, _, K = vertical_cushion_matrices(vc)
    w2, Phi = np.linalg.eigh(np.linalg.inv(np.linalg.cholesky(M)) @ K @ np.linalg.inv(np.linalg.cholesky(M)).T)
    Phi = np.linalg.inv(np.linalg.cholesky(M)).T @ Phi
    f = np.array([37.0, 411.0, 977.0])
    w = 2 * np.pi * f
    modal = (Phi[0, :] ** 2 / (w2[None, :] - w[:, None] ** 2)).sum(axis=1)
    np.testing.assert_allclose(tm.receptance(f, "vertical", "mean").real, modal, rtol=1e-9)


def test_lateral_energies_are_those_of_21():
    s0 = 0.1
    M, _, K = lateral_cushion_matrices(L, s0)
    # order y4L, y3L, y2L, y1, y2R, y3R, y4R
    a1, a2, a3, a4 = 0.3, -0.7, 1.1, 0.9
    q = np.array([a4, a3, a2, a1, a2, a3, a4])
    kin = L.m1 * a1**2 + 2 * L.m2 * (a2 + s0 * a4) ** 2 + 2 * L.m3 * (a3 + s0 * a4) ** 2 + 2 * L.m4 * a4**2
    pot = L.k1 * a1**2 + 2 * L.k2 * (a1 - a2) ** 2 + 2 * L.k3 * (a2 - a3) ** 2 + 2 * L.k4 * a4**2
    assert q @ M @ q == pytest.approx(kin, rel=1e-12)
    assert q @ K @ q == pytest.approx(pot, rel=1e-12)


def test_vertical_energies_are_those_of_21():
    M, D, K = vertical_cushion_matrices(V)
    a1, a2, a3 = 0.2, 0.5, 1.0
    q = np.array([a3, a2, a1, a1, a2, a3])
    assert q @ M @ q == pytest.approx(V.m1 * a1**2 + 2 * V.m2 * a2**2 + 2 * V.m3 * a3**2)
    pot = V.k1 * a1**2 + 2 * V.k2 * (a1 - a2) ** 2 + 2 * V.k3 * (a2 - a3) ** 2
    assert q @ K @ q == pytest.approx(pot)
    dis = V.d1 * a1**2 + 2 * V.d2 * (a1 - a2) ** 2 + 2 * V.d3 * (a2 - a3) ** 2
    assert q @ D @ q == pytest.approx(dis)


@pytest.mark.parametrize("direction", ["vertical", "lateral"])
def test_symmetric_modes_are_modes_of_full_cushion(direction):
    tm = _single()
    f_sym = tm.symmetric_modes(direction, "mean", lock_roll=False)["f_hz"]
    f_all, _, _ = tm.natural_frequencies(direction, "mean", cushions="one")
    for f in f_sym:
        assert np.min(np.abs(f_all - f)) < 1e-9 * f


@pytest.mark.parametrize("direction", ["vertical", "lateral"])
def test_both_in_phase_equals_one_cushion_by_symmetry(direction):
    # identical cushions loaded alike: the coupling springs carry no force
    tm = _single()
    f = np.linspace(0, 1300, 27)
    np.testing.assert_allclose(tm.receptance(f, direction, "mean", cushions="both"),
                               tm.receptance(f, direction, "mean", cushions="one"), rtol=1e-9)


def test_transfer_receptance_vanishes_without_coupling():
    trk = presets.track("hard")
    trk0 = dataclasses.replace(trk, coupling=dataclasses.replace(trk.coupling, k_cy=0.0, k_cl=0.0, k_ct=0.0))
    f = np.array([10.0, 100.0, 800.0])
    assert np.all(np.abs(TrackModel(trk0).transfer_receptance(f, "vertical")) == 0)
    assert np.all(np.abs(TrackModel(trk).transfer_receptance(f, "vertical")) > 0)


def test_bad_input():
    tm = TrackModel(presets.track("hard"))
    with pytest.raises(ParameterError, match="freqs"):
        tm.receptance([10.0, np.nan])
    with pytest.raises(ParameterError, match="freqs"):
        tm.receptance([2000.0])
    with pytest.raises(ParameterError, match="direction"):
        tm.receptance([10.0], direction="up")
    with pytest.raises(ParameterError, match="position"):
        tm.receptance([10.0], position="on_sleeper")
    with pytest.raises(ParameterError, match="v0"):
        TrackModel(presets.track("hard")).matrices(0.0)


@pytest.mark.parametrize("direction,lock", [("vertical", False), ("lateral", False), ("lateral", True)])
def test_symmetric_receptance_equals_full_cushion(direction, lock):
    from bogietrack.track import symmetric_receptance

    tm = _single()
    f = np.linspace(0, 1300, 31)
    c = V if direction == "vertical" else L
    np.testing.assert_allclose(symmetric_receptance(c, f, 0.1, lock_roll=lock),
                               tm.receptance(f, direction, "mean", lock_roll=lock), rtol=1e-9)
