"""The rail in torsion on its roll supports (``reference.torsion_receptance``) and the roll
parameters and torsional coupling of the lateral cushions identified from it
(``identify.roll_parameters``), checked against an independent finite-element model of the
same rod, the continuously supported rod's closed form and the assembled track model."""

import dataclasses

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spl

from bogietrack import ParameterError, presets
from bogietrack.track import DOF_NAMES, TrackModel, reference, roll_parameters


def _fe_roll(rail, support, ls, freqs, position, distance, eta, half_bays=300, per_bay=60):
    """Roll per unit moment of a finite St-Venant rod (linear elements, consistent mass) on a
    roll spring-damper at every sleeper, ``half_bays`` bays on each side of the load, free ends."""
    kr, dr = reference.roll_support(support)
    GJ = rail.G * rail.torsion_constant
    rho_ip = rail.mass_per_length / rail.area * (rail.I_vertical + rail.I_lateral)
    h = ls / per_bay
    n = 2 * half_bays * per_bay + 1
    x = (np.arange(n) - half_bays * per_bay) * h          # load at x = 0
    if position == "between_sleepers":
        x = x + 0.5 * ls
    on_sleeper = np.isclose(np.mod(x + 1e-9, ls), 0.0, atol=1e-6)
    i0 = half_bays * per_bay
    i1 = i0 + int(round(distance / h))
    out = []
    for f in freqs:
        w = 2 * np.pi * f
        ke = GJ * (1 + 1j * eta if f > 0 else 1.0) / h
        me = rho_ip * h / 6.0
        diag = np.zeros(n, complex)
        diag[:-1] += ke - w * w * 2 * me
        diag[1:] += ke - w * w * 2 * me
        diag[on_sleeper] += kr + 1j * w * dr
        off = np.full(n - 1, -ke - w * w * me, complex)
        b = np.zeros(n, complex)
        b[i0] = 1.0
        out.append(spl.spsolve(sp.diags([off, diag, off], [-1, 0, 1], format="csc"), b)[i1])
    return np.array(out)


@pytest.mark.parametrize("position", ["over_sleeper", "between_sleepers"])
@pytest.mark.parametrize("distance", [0.0, 0.2, 2.5])
def test_torsion_receptance_equals_fine_fe(position, distance):
    t = presets.track("soft_reference")
    # strong support damping and rail loss, so that 180 m of rod each side stand for the
    # infinite one above the torsional cut-on (about 200 Hz here) too
    sup = dataclasses.replace(t.support, pad_d_vertical=75e3)
    f = [0.0, 50.0, 150.0, 400.0, 900.0]
    a = reference.torsion_receptance(t.rail, sup, 0.6, f, position=position, transfer_distance=distance,
                                     rail_loss_factor=0.05)
    b = _fe_roll(t.rail, sup, 0.6, f, position, distance, 0.05)
    # linear elements are exact in statics; dynamically their error is O((k h)^2) ~ 4e-4 at 900 Hz
    assert a[0] == pytest.approx(b[0], rel=1e-9)
    np.testing.assert_allclose(a, b, rtol=5e-3)


def test_torsion_receptance_continuous_limit():
    """Dense supports of the same stiffness per metre: the rod on a continuous roll
    foundation ``k_t``, point stiffness ``2 sqrt(GJ k_t)``, decay ``exp(-x/lambda)``."""
    t = presets.track("soft_reference")
    ls = 0.006
    kr0, _ = reference.roll_support(t.support)
    sup = dataclasses.replace(t.support, pad_k_vertical=t.support.pad_k_vertical * ls / 0.6)
    GJ = t.rail.G * t.rail.torsion_constant
    kt = kr0 / 0.6
    lam = np.sqrt(GJ / kt)
    a0 = reference.torsion_receptance(t.rail, sup, ls, [0.0])[0].real
    a1 = reference.torsion_receptance(t.rail, sup, ls, [0.0], transfer_distance=1.2)[0].real
    assert 1.0 / a0 == pytest.approx(2.0 * np.sqrt(GJ * kt), rel=1e-3)
    assert a1 / a0 == pytest.approx(np.exp(-1.2 / lam), rel=1e-2)


def test_torsion_receptance_undamped_limit():
    """Without support damping and rail loss the rod radiates in its pass band: the result is
    the limit of the damped one (the outgoing Floquet wave), not the incoming one."""
    t = presets.track("soft_reference")
    sup = dataclasses.replace(t.support, pad_d_vertical=0.0)
    f = [0.0, 100.0, 400.0, 900.0]
    for pos in ("over_sleeper", "between_sleepers"):
        a = reference.torsion_receptance(t.rail, sup, 0.6, f, position=pos, rail_loss_factor=0.0)
        b = reference.torsion_receptance(t.rail, sup, 0.6, f, position=pos, rail_loss_factor=1e-7)
        np.testing.assert_allclose(a, b, rtol=1e-4)
        assert np.all(a.imag <= 0.0)   # the load does work on the rod: displacement lags


def test_torsion_receptance_refuses_bad_input():
    t = presets.track("soft_reference")
    for kw, name in (({"position": "middle"}, "position"), ({"foot_width": -0.1}, "foot_width"),
                     ({"transfer_distance": 99.0}, "transfer_distance")):
        with pytest.raises(ParameterError, match=name):
            reference.torsion_receptance(t.rail, t.support, 0.6, [0.0, 10.0], **kw)
    with pytest.raises(ParameterError, match="freqs"):
        reference.torsion_receptance(t.rail, t.support, 0.6, [-1.0])


@pytest.mark.parametrize("name", ["soft", "hard", "very_hard"])
def test_roll_parameters_reproduce_the_rail_in_torsion(name):
    """The shipped cushions (reference and identified sets alike) with their roll values:
    static point roll stiffness of the assembled track model = the rail's in torsion over a
    sleeper and at mid-span; roll transfer ratio of the mean cushions = the rail's mean ratio
    at 2b; low-frequency roll damping over a sleeper = the supports' dampers spread by the
    rail, ``d_r sum (theta_n / theta_0)^2 = d_r (1 + 2 mu^2 / (1 - mu^2))``."""
    for preset in (name + "_reference", name):
        t = presets.track(preset)
        tm = TrackModel(t)
        i1, i2 = DOF_NAMES.index("y4L_1"), DOF_NAMES.index("y4L_2")
        ratios = []
        for lam, pos in ((1.0, "over_sleeper"), (0.0, "between_sleepers")):
            K = tm.assemble(lam, lam)[2]
            e = np.zeros(K.shape[0])
            e[i1] = 1.0
            th = np.linalg.solve(K, e)
            a0 = reference.torsion_receptance(t.rail, t.support, t.sleeper_spacing, [0.0], position=pos)[0].real
            assert th[i1] == pytest.approx(a0, rel=1e-9), (preset, pos)
            a1 = reference.torsion_receptance(t.rail, t.support, t.sleeper_spacing, [0.0], position=pos,
                                              transfer_distance=2.5)[0].real
            ratios.append(a1 / a0)
        K = tm.mean_matrices()[2]
        th = np.linalg.solve(K, e)
        # k4 of each position solves its own point stiffness, so the mean cushion's ratio
        # is the mean ratio up to O(r^2) (r <= 0.02)
        assert th[i2] / th[i1] == pytest.approx(np.mean(ratios), rel=1e-3), preset
        kr, dr = reference.roll_support(t.support)
        k = t.rail.G * t.rail.torsion_constant / t.sleeper_spacing
        beta = kr / (2 * k)
        mu = 1 + beta - np.sqrt((1 + beta) ** 2 - 1)
        assert t.cushion.lateral_over_sleeper.d4 == pytest.approx(dr * (1 + 2 * mu**2 / (1 - mu**2)), rel=1e-6)


def test_rail_torsion_decouples_the_cushions_far_more_than_gj_over_2b():
    """Why ``k_ct`` is not ``GJ/(2b)``: the supports between the wheelsets carry the twist.
    ``GJ/(2b)`` would pass 19 % of the roll of the soft track to the other wheelset; the rail
    on its supports passes 1.9 %."""
    t = presets.track("soft_reference")
    r = roll_parameters(t.rail, t.support, t.sleeper_spacing)
    k4 = t.cushion.lateral_over_sleeper.k4
    gj_2b = t.rail.G * t.rail.torsion_constant / 2.5
    kr, _ = reference.roll_support(t.support)
    assert gj_2b / (kr + gj_2b) > 0.19
    assert r["report"]["transfer_ratio"]["over_sleeper"] == pytest.approx(0.0192, abs=1e-4)
    assert r["k_ct"] / (k4 + r["k_ct"]) < 0.02


@pytest.mark.parametrize("name", ["soft", "hard", "very_hard"])
def test_cushion_roll_follows_the_rail_at_low_frequency(name):
    """The identification is static (docs/reference.md §4, "Limits"): the assembled track
    model's point roll receptance follows the rod's within 5 % up to 25 Hz; at 100 Hz the
    cushion's roll resonance (the rail mass at the lever s0 of (2.1)) makes it larger."""
    t = presets.track(name)
    tm = TrackModel(t)
    i = DOF_NAMES.index("y4L_1")
    f = np.array([5.0, 25.0, 100.0])
    for lam, pos in ((1.0, "over_sleeper"), (0.0, "between_sleepers")):
        M, D, K = tm.assemble(lam, lam)
        e = np.zeros(K.shape[0])
        e[i] = 1.0
        a = np.array([np.linalg.solve(K - (2 * np.pi * x) ** 2 * M + 2j * np.pi * x * D, e)[i] for x in f])
        r = reference.torsion_receptance(t.rail, t.support, t.sleeper_spacing, f, position=pos)
        ratio = np.abs(a) / np.abs(r)
        np.testing.assert_allclose(ratio[:2], 1.0, atol=0.05)
        assert ratio[2] > 1.3
