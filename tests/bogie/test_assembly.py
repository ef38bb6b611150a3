"""Coupled bogie natural vibrations: two exact wheelsets + frame + track block (3.4)-(3.6)."""

import dataclasses
import math

import numpy as np
import pytest

from bogietrack.bogie import TrackBlock, bogie_bending_assembly, lateral_bogie_modes
from bogietrack.numerics import compute_modes, find_roots
from bogietrack.verification import WheelsetFE, fe_natural_frequencies
from bogietrack.params import Bogie, Frame, Suspension, WheelProfile
from bogietrack.numerics import modal_matrices
from bogietrack.wheelset import WheelsetModel

from tests.wheelset.test_wheelset import BOXES, OMEGA_200, rel, typical_wheelset


def bending_modes(model, bogie, f_max, *, Omega=0.0, track=None, hertz=None, f_min=None):
    """Roots, modes and assembly of the coupled bending problem (3.4), (3.5), (3.9)."""
    asm = bogie_bending_assembly(model, bogie, Omega=Omega, track=track, hertz=hertz)
    roots = find_roots(asm, 2 * math.pi * f_max, None if f_min is None else 2 * math.pi * f_min)
    return roots, compute_modes(asm, roots), asm


def make_bogie(mu=2e7):
    return Bogie("test", typical_wheelset(mu),
                 Suspension(1.2e6, 5e6, 5e6, 4e3, 0.0, 0.0),          # primary per box [SRC/EST]
                 Suspension(0.43e6, 0.2e6, 0.2e6, 2e4, 0.0, 0.0),      # secondary per side
                 Frame(2615.0, 1722.0, 1476.0, 3067.0, 1.25, 1.0),
                 WheelProfile(0.46, 0.04, math.inf, 0.1, 0.1, 0.07, 0.01, 0.01), 58e3)


def make_track():
    """Synthetic vertical track: per wheel contact mass - pad - sleeper - ballast, sleepers coupled."""
    n = 12
    K, M = np.zeros((n, n)), np.zeros((n, n))
    for w in range(4):
        i3, i2, i1 = 3 * w, 3 * w + 1, 3 * w + 2
        M[i3, i3], M[i2, i2], M[i1, i1] = 30.0, 60.0, 150.0
        for a, b, k in ((i3, i2, 2e9), (i2, i1, 1.2e8)):
            e = np.zeros(n)
            e[a], e[b] = 1, -1
            K += k * np.outer(e, e)
        K[i1, i1] += 1e8
    for a, b in ((2, 5), (8, 11)):
        e = np.zeros(n)
        e[a], e[b] = 1, -1
        K += 2e7 * np.outer(e, e)
    return TrackBlock(K, M, (0, 3, 6, 9))


@pytest.mark.parametrize("Omega,with_track", [
    (0.0, False), (0.0, True), (OMEGA_200, False),
    pytest.param(OMEGA_200, True, marks=pytest.mark.slow)])
def test_coupled_bogie_ds_equals_fe(Omega, with_track):
    bg = make_bogie()
    m = WheelsetModel(bg.wheelset, box_positions=BOXES)
    fe = WheelsetFE(bg.wheelset, box_positions=BOXES, h_max=0.05)
    tr = make_track() if with_track else None
    r, modes, asm = bending_modes(m, bg, 260.0, Omega=Omega, track=tr, hertz=1.2e9)
    fasm = bogie_bending_assembly(m, bg, Omega=Omega, track=tr, hertz=1.2e9,
                                  components=(fe.bending(Omega), fe.bending(Omega)))
    f = fe_natural_frequencies(fasm, 2 * math.pi * 260.0)
    # without track the whole bogie can pitch on the secondary springs at x = 0: one zero mode
    assert r.count_below == np.sum(f == 0) == (0 if with_track else 1)
    assert len(f[f > 0]) == len(r.omega) >= 28
    assert rel(f[f > 0], r.omega) < 1e-3


def test_coupled_bogie_orthogonality():
    """Modal matrices of the coupled bogie (wheelsets + frame + track) are diagonal.

    Two identical wheelsets give in-phase/anti-phase pairs split by only 1e-7..1e-3
    (relative).  Within such a pair a null vector of D is determined only up to a
    mixing ~ noise/gap with its partner (noise 1e-12..1e-10, the round-off of the
    stiff-axle/soft-attachment D), which no null-vector method in double precision
    avoids.  What is asserted: every mode is M- and K-orthogonal to 1e-8 to all
    modes outside its cluster (relative gap < 1e-2), and the Rayleigh-Ritz values
    of each cluster's subspace reproduce its W-W roots to 1e-8 (the subspace is
    exact).  Medium-frequency range (> 30 Hz) of the model.
    """
    import scipy.linalg
    bg = make_bogie()
    m = WheelsetModel(bg.wheelset, box_positions=BOXES)
    r, modes, asm = bending_modes(m, bg, 260.0, f_min=30.0, track=make_track(), hertz=1.2e9)
    Mm, Km = modal_matrices(asm, modes)
    assert np.allclose(np.diag(Mm), 1.0, rtol=1e-12)
    assert rel(np.diag(Km), r.omega ** 2) < 1e-8
    f = r.hz
    cl = np.concatenate([[0], np.cumsum(np.diff(f) / f[1:] > 1e-2)])      # cluster labels
    other = cl[:, None] != cl[None, :]
    dm, dk = np.sqrt(np.diag(Mm)), np.sqrt(np.diag(Km))
    assert np.max(np.abs(Mm / np.outer(dm, dm))[other]) < 1e-8
    assert np.max(np.abs(Km / np.outer(dk, dk))[other]) < 1e-8
    n_pairs = 0
    for c in np.unique(cl):
        idx = np.where(cl == c)[0]
        if len(idx) > 1:
            n_pairs += 1
            ritz = scipy.linalg.eigh(Km[np.ix_(idx, idx)], Mm[np.ix_(idx, idx)], eigvals_only=True)
            assert rel(np.sqrt(ritz), r.omega[idx]) < 1e-8
    assert n_pairs >= 8
    # in-phase / anti-phase wheelset pairs are resolved (distinct, close roots)
    assert np.min(np.diff(f)) / f.min() < 1e-6 and np.all(np.diff(f) > 0)


def test_lateral_bogie_limits():
    bg = make_bogie()
    m = WheelsetModel(bg.wheelset, box_positions=BOXES)
    f, V, names, M, K = lateral_bogie_modes(m, bg)
    assert np.allclose(V.T @ M @ V, np.eye(len(names)), atol=1e-10)
    assert names == ["y_5B", "psi_5B", "y_71W", "y_72W"]    # rigid wheel fits: wheels lumped
    # very heavy frame: each wheelset oscillates laterally on its 2 primary springs
    heavy = dataclasses.replace(bg, frame=dataclasses.replace(bg.frame, mass=1e12, Iz=1e12))
    f, *_ = lateral_bogie_modes(m, heavy)
    mw = m.total_mass
    expected = math.sqrt(2 * bg.primary.ky / mw) / (2 * math.pi)
    assert rel(f[2:], [expected, expected]) < 1e-5


def test_bogie_campbell_whirl():
    bg = make_bogie()
    m = WheelsetModel(bg.wheelset, box_positions=BOXES)
    cd = []
    for Om in (0.0, 120.0, 250.0):
        _, modes, _ = bending_modes(m, bg, 100.0, Omega=Om, f_min=50.0)
        cd.append((Om, np.array([x.hz for x in modes]), [x.whirl for x in modes]))
    assert all(w is None for w in cd[0][2])
    for Om, hz, wh in cd[1:]:
        assert set(wh) == {"forward", "backward"}
        fwd = hz[np.array(wh) == "forward"]
        bwd = hz[np.array(wh) == "backward"]
        assert fwd.min() > bwd.min()
