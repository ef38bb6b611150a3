"""Tests of the exact dynamic-stiffness wheelset model (Sec. 3.1, (3.4), (3.7)-(3.9)).

Closed forms, an independent FE model (bogietrack.fem), W-W root counting,
orthogonality of the eigenfunctions (APPENDIX) and the gyroscopic case.
"""

import math

import numpy as np
import pytest
import scipy.optimize

from bogietrack.numerics import Assembly, DiscreteAttachment, negative_count
from bogietrack.wheelset import bending_member_clamped_count, bending_member_stiffness, bending_shape_matrix, torsion_member_stiffness, torsion_shape_matrix
from bogietrack import ParameterError
from bogietrack.verification import WheelsetFE, fe_natural_frequencies
from bogietrack.params import AxleBox, Material, Ring, Segment, Wheelset
from bogietrack.numerics import gyroscopic_orthogonality, modal_matrices
from bogietrack.wheelset import WheelsetModel, campbell, ground_springs, natural_modes

STEEL = Material(2.1e11, 8.1e10, 7850.0, 0.28)
OMEGA_200 = 120.8            # rad/s, 200 km/h at r0 = 0.46 m
BOXES = (0.095, 2.095)       # journal centres, +/- 1.0 m from the axle centre


def typical_wheelset(mu=math.inf, box_mass=120.0):
    """Passenger wheelset of /work/shared/parameters.md (rings at +/-0.75, +/-0.45 m)."""
    half = [(0.10, 0.195), (0.175, 0.180), (0.19, 0.200), (0.04, 0.165), (0.19, 0.130)]
    segs = ([Segment(l, d) for l, d in reversed(half)] + [Segment(0.80, 0.175)]
            + [Segment(l, d) for l, d in half])
    c = 1.095
    rings = (Ring("wheel", c - 0.75, 350.0, 21.0, 42.0, mu, math.inf),
             Ring("disk", c - 0.45, 120.0, 3.5, 6.7, mu, math.inf),
             Ring("disk", c + 0.45, 120.0, 3.5, 6.7, mu, math.inf),
             Ring("wheel", c + 0.75, 350.0, 21.0, 42.0, mu, math.inf))
    return Wheelset(tuple(segs), rings, AxleBox(box_mass, 5.0, 0.5, 0.0), STEEL, 0.0, 0.0)


def uniform_shaft(L=2.0, d=0.2, n_seg=1, rings=(), box=(1e-30, 0.0, 0.0)):
    segs = tuple(Segment(L / n_seg, d) for _ in range(n_seg))
    return Wheelset(segs, tuple(rings), AxleBox(*box, 0.0), STEEL, 0.0, 0.0)


def rel(a, b):
    return np.max(np.abs(np.asarray(a) / np.asarray(b) - 1.0))


# ------------------------------------------------------------------ members
def _hermite(EI, L):
    return EI / L ** 3 * np.array([[12, 6 * L, -12, 6 * L], [6 * L, 4 * L * L, -6 * L, 2 * L * L],
                                   [-12, -6 * L, 12, -6 * L], [6 * L, 2 * L * L, -6 * L, 4 * L * L]])


EI0, RA0, L0 = 2.1e11 * math.pi * 0.18 ** 4 / 64, 7850 * math.pi * 0.18 ** 2 / 4, 0.4


def _omega_of_lam(lam, EI=EI0, rhoA=RA0, L=L0):
    return (lam / L) ** 2 * math.sqrt(EI / rhoA)


def test_member_static_limit_and_symmetry():
    K0 = bending_member_stiffness(EI0, RA0, L0, 0.0)
    assert rel(K0[K0 != 0], _hermite(EI0, L0)[K0 != 0]) < 1e-14
    for lam in (0.3, 1.9, 2.1, 4.5, 9.0, 40.0, 400.0):
        K = bending_member_stiffness(EI0, RA0, L0, _omega_of_lam(lam))
        assert np.all(np.isfinite(K))
        assert np.allclose(K, K.T, rtol=1e-13, atol=0)


def test_member_consistent_with_exact_shapes():
    """End forces EI V''' , -EI V'' of the exact shapes reproduce the member matrix."""
    for lam in (0.0, 0.05, 1.0, 1.99, 2.01, 3.9, 4.1, 7.5, 25.0):
        om = _omega_of_lam(lam)
        K = bending_member_stiffness(EI0, RA0, L0, om)
        N = bending_shape_matrix(EI0, RA0, L0, om, [0.0, L0], nder=3)
        F = np.array([EI0 * N[3, 0], -EI0 * N[2, 0], -EI0 * N[3, 1], EI0 * N[2, 1]])
        assert np.max(np.abs(F - K)) < 1e-9 * np.max(np.abs(K))
        assert np.allclose(N[0, 0], [1, 0, 0, 0], atol=1e-12)
        assert np.allclose(N[1, 1], [0, 0, 0, 1], atol=1e-9)
        # the shapes satisfy EI V'''' = rhoA omega^2 V inside the member
        x = np.linspace(0.0, L0, 7)
        N4 = bending_shape_matrix(EI0, RA0, L0, om, x, nder=4)
        assert np.max(np.abs(EI0 * N4[4] - RA0 * om ** 2 * N4[0])) < 1e-7 * max(
            1.0, np.max(np.abs(RA0 * om ** 2 * N4[0])))


def test_member_equals_condensed_fine_fe():
    """Dynamic condensation of a fine Hermite FE mesh converges to the exact member."""
    from bogietrack.verification import beam_matrices
    n = 200
    h = L0 / n
    k, m = beam_matrices(EI0, RA0, h)
    for lam in (3.0, 6.0):
        om = _omega_of_lam(lam)
        D = np.zeros((2 * n + 2, 2 * n + 2))
        for e in range(n):
            D[2 * e:2 * e + 4, 2 * e:2 * e + 4] += k - om ** 2 * m
        b = np.array([0, 1, 2 * n, 2 * n + 1])
        i = np.setdiff1d(np.arange(2 * n + 2), b)
        Dc = D[np.ix_(b, b)] - D[np.ix_(b, i)] @ np.linalg.solve(D[np.ix_(i, i)], D[np.ix_(i, b)])
        K = bending_member_stiffness(EI0, RA0, L0, om)
        assert np.max(np.abs(Dc - K)) < 1e-6 * np.max(np.abs(K))


@pytest.mark.parametrize("lam", [1.0, 3.0, 6.0])
def test_viscoelastic_member_equals_condensed_fine_fe(lam):
    """A complex EI (the Voigt member of (3.1)_1, EI (1 + j omega e)) against a fine Hermite FE
    mesh with the same damping, e K_beam, condensed to the member ends: both the series
    (|lam| <= 2) and the exponential branch, with a loss factor far above steel's."""
    from bogietrack.verification import beam_matrices
    n = 200
    h = L0 / n
    k, m = beam_matrices(EI0, RA0, h)
    om = _omega_of_lam(lam)
    eta = 0.3                                   # omega e
    D = np.zeros((2 * n + 2, 2 * n + 2), complex)
    for e in range(n):
        D[2 * e:2 * e + 4, 2 * e:2 * e + 4] += (1 + 1j * eta) * k - om ** 2 * m
    b = np.array([0, 1, 2 * n, 2 * n + 1])
    i = np.setdiff1d(np.arange(2 * n + 2), b)
    Dc = D[np.ix_(b, b)] - D[np.ix_(b, i)] @ np.linalg.solve(D[np.ix_(i, i)], D[np.ix_(i, b)])
    from bogietrack.wheelset import bending_members_stiffness
    K = bending_members_stiffness(np.array([EI0 * (1 + 1j * eta)]), np.array([RA0]),
                                  np.array([L0]), om)[0]
    assert np.max(np.abs(Dc - K)) < 1e-6 * np.max(np.abs(K))
    assert np.max(np.abs(K.imag)) > 0.05 * np.max(np.abs(K.real))


def test_viscoelastic_torsion_member_equals_fine_fe():
    """A complex GJ (the Voigt member of (3.1)_2) against 2000 linear elements with the same
    damping, condensed to the ends; at omega = 0 the static stiffness."""
    GJ, rJ, L = 8.1e10 * 1e-4, 7850 * 1e-4, 0.5
    om = 2.3 * math.sqrt(GJ / rJ) / L
    GJc = GJ * (1 + 0.2j)
    n = 2000
    h = L / n
    ke = GJc / h * np.array([[1, -1], [-1, 1]]) - om ** 2 * rJ * h / 6 * np.array([[2, 1], [1, 2]])
    d0 = np.full(n + 1, 2 * ke[0, 0])
    d0[0] = d0[-1] = ke[0, 0]
    D = np.diag(d0) + np.diag(np.full(n, ke[0, 1]), 1) + np.diag(np.full(n, ke[0, 1]), -1)
    b, i = np.array([0, n]), np.arange(1, n)
    Dc = D[np.ix_(b, b)] - D[np.ix_(b, i)] @ np.linalg.solve(D[np.ix_(i, i)], D[np.ix_(i, b)])
    K = torsion_member_stiffness(GJc, rJ, L, om)
    assert np.max(np.abs(Dc - K)) < 1e-5 * np.max(np.abs(K))
    assert np.allclose(torsion_member_stiffness(GJc, rJ, L, 0.0), GJc / L * np.array([[1, -1], [-1, 1]]))


def test_damped_components_have_no_natural_frequencies():
    """The Voigt-damped components serve the frequency response; the Wittrick-Williams count
    (of the undamped wheelset, Sec. 3.1) refuses them instead of counting a complex matrix."""
    from bogietrack import presets

    ws = WheelsetModel(presets.bogie("25ANa").wheelset)
    for comp in (ws.bending(120.8, voigt=True), ws.torsion(voigt=True)):
        with pytest.raises(ParameterError, match="voigt"):
            comp.clamped_count(100.0)
        with pytest.raises(ParameterError, match="voigt"):
            comp.pole_factor(100.0)
    D = ws.bending_dynamic_stiffness(2 * math.pi * 300.0, 120.8, voigt=True)
    D0 = ws.bending_dynamic_stiffness(2 * math.pi * 300.0, 120.8)
    assert np.max(np.abs(D - D0)) > 0.0
    np.testing.assert_allclose(D.real, D0.real, rtol=0, atol=0.02 * np.max(np.abs(D0)))


def test_member_clamped_count():
    lam_cc = [scipy.optimize.brentq(lambda x: math.cos(x) * math.cosh(x) - 1, (j + 0.5) * math.pi - 0.2,
                                    (j + 0.5) * math.pi + 0.2) for j in range(1, 12)]
    for lam in np.linspace(0.1, 37.0, 700):
        expected = sum(1 for r in lam_cc if r < lam)
        assert bending_member_clamped_count(EI0, RA0, L0, _omega_of_lam(lam)) == expected


def test_torsion_member():
    GJ, rJ, L = 8.1e10 * 1e-4, 7850 * 1e-4, 0.5
    K0 = torsion_member_stiffness(GJ, rJ, L, 0.0)
    assert np.allclose(K0, GJ / L * np.array([[1, -1], [-1, 1]]), rtol=1e-14)
    c = math.sqrt(GJ / rJ)
    om = 2.3 * c / L
    K = torsion_member_stiffness(GJ, rJ, L, om)
    N = torsion_shape_matrix(GJ, rJ, L, om, [0.0, L], nder=1)
    assert np.allclose([-GJ * N[1, 0], GJ * N[1, 1]], K, rtol=1e-12)


def test_negative_count_matches_eigvalsh():
    rng = np.random.default_rng(1)
    for n in (1, 5, 40):
        A = rng.normal(size=(n, n)) + 1j * rng.normal(size=(n, n))
        A = A + A.conj().T
        assert negative_count(A) == int(np.sum(np.linalg.eigvalsh(A) < 0))
        B = A.real
        assert negative_count(B) == int(np.sum(np.linalg.eigvalsh(B) < 0))


# ------------------------------------------------------------------ closed forms
# free-free beam: roots of cos(bL) cosh(bL) = 1 (4.7300, 7.8532, 10.9956, 14.1372)
BETA_L_FREE = np.array([scipy.optimize.brentq(lambda x: math.cos(x) * math.cosh(x) - 1.0, a, a + 0.4,
                                              xtol=1e-15) for a in (4.6, 7.7, 10.8, 14.0)])
assert np.allclose(BETA_L_FREE, [4.7300, 7.8532, 10.9956, 14.1372], atol=5e-5)


@pytest.mark.parametrize("lengths,split", [((0.5, 0.8, 0.7), None), ((2.0,), 0.5), ((2.0,), None)])
def test_uniform_free_free_beam(lengths, split):
    L, d = sum(lengths), 0.2
    ws = Wheelset(tuple(Segment(l, d) for l in lengths), (), AxleBox(1e-30, 0.0, 0.0, 0.0),
                  STEEL, 0.0, 0.0)
    m = WheelsetModel(ws, max_member_length=split)
    EI, rA = 2.1e11 * math.pi * d ** 4 / 64, 7850 * math.pi * d ** 2 / 4
    om = (BETA_L_FREE / L) ** 2 * math.sqrt(EI / rA)
    r, modes, _ = natural_modes(m, om[-1] / (2 * math.pi) * 1.05)
    assert r.count_below == 4                       # rigid translation + rotation, two planes
    assert len(r.omega) == 8                        # exact count
    assert np.all(r.multiplicity == 2)              # exact u/w doubles
    # one member: every free-free root coincides with a clamped-clamped member pole
    # (both are roots of cos(bL) cosh(bL) = 1); the pole band of find_roots reports
    # such roots at the (analytically located) pole
    assert rel(r.omega[::2], om) < 1e-10
    assert rel(r.omega[1::2], om) < 1e-10


def test_uniform_torsion_free_free_and_end_inertias():
    L, d = 2.0, 0.2
    c = math.sqrt(8.1e10 / 7850)
    m = WheelsetModel(uniform_shaft(L, d, 2))
    r, _, _ = natural_modes(m, 4.5 * c / (2 * L), torsion=True)
    assert r.count_below == 1                       # rigid rotation
    assert rel(r.omega, np.arange(1, 5) * math.pi * c / L) < 1e-10
    # end inertias I1 = I2 = I: I w^2 th(0) + GJ th'(0) = 0, -I w^2 th(L) + GJ th'(L) = 0
    I1 = I2 = 30.0
    GJ = 8.1e10 * math.pi * d ** 4 / 32
    m = WheelsetModel(uniform_shaft(L, d, 1, box=(1e-30, 0.0, I1)))

    def det(w):
        k = w / c
        A = np.array([[I1 * w * w, GJ * k],
                      [-GJ * k * math.sin(k * L) - w * w * I2 * math.cos(k * L),
                       GJ * k * math.cos(k * L) - w * w * I2 * math.sin(k * L)]])
        return np.linalg.det(A) / (GJ * k) ** 2

    grid = np.linspace(1.0, 3.2 * math.pi * c / L, 4000)
    vals = [det(w) for w in grid]
    exact = [scipy.optimize.brentq(det, a, b, xtol=1e-13) for a, b, fa, fb in
             zip(grid[:-1], grid[1:], vals[:-1], vals[1:]) if fa * fb < 0 and abs(fa) < 1e3 > abs(fb)]
    r, _, _ = natural_modes(m, 3.2 * c / (2 * L), torsion=True)
    assert len(exact) == len(r.omega) == 4          # incl. the low disks-against-shaft mode
    assert rel(r.omega, exact) < 1e-9


# ------------------------------------------------------------------ typical wheelset
def test_typical_wheelset_geometry_and_sanity():
    ws = typical_wheelset()
    m = WheelsetModel(ws, box_positions=BOXES)
    assert abs(m.length - 2.19) < 1e-12
    assert abs(m.axle_mass - 415.0) < 2.0             # parameters.md: ~415 kg
    # rings and boxes inside segments are nodes (segments split automatically)
    for lab, y in (("wheel0", 0.345), ("disk0", 0.645), ("disk1", 1.545), ("wheel1", 1.845),
                   ("box0", 0.095), ("box1", 2.095)):
        assert abs(m.nodes[m.node_index(lab)] - y) < 1e-12
    rt, _, _ = natural_modes(m, 1300.0, torsion=True)
    assert abs(rt.hz[0] - 79.0) < 0.03 * 79.0        # parameters.md: ~79 Hz, wheels anti-phase
    # bare wheelset (no boxes), rigid rings: parameters.md estimate ~95 Hz
    m0 = WheelsetModel(typical_wheelset(box_mass=1e-30))
    rb, _, _ = natural_modes(m0, 300.0)
    assert abs(rb.hz[0] - 95.0) < 0.10 * 95.0


def test_torsion_first_mode_wheels_in_antiphase():
    m = WheelsetModel(typical_wheelset(), box_positions=BOXES)
    r, modes, _ = natural_modes(m, 100.0, torsion=True)
    x = modes[0].vector
    assert x[m.dof_index("theta@wheel0")] * x[m.dof_index("theta@wheel1")] < 0


def test_rings_inside_segments_equal_presplit():
    ws = typical_wheelset(mu=3e7)
    m1 = WheelsetModel(ws, box_positions=BOXES)
    # the same axle with the segments split by hand at the ring and box positions
    segs = [Segment(m.L, 2 * math.sqrt(4 * m.rhoA / (7850 * math.pi)) / 2) for m in m1.members]
    ws2 = Wheelset(tuple(segs), ws.rings, ws.axle_box, ws.material, 0.0, 0.0)
    m2 = WheelsetModel(ws2, box_positions=BOXES)
    assert len(m2.members) == len(m1.members)
    r1, _, _ = natural_modes(m1, 600.0, Omega=OMEGA_200)
    r2, _, _ = natural_modes(m2, 600.0, Omega=OMEGA_200)
    assert rel(r1.omega, r2.omega) < 1e-11


def test_dynamic_stiffness_hermitian():
    m = WheelsetModel(typical_wheelset(mu=2e7), box_positions=BOXES)
    D = m.bending_dynamic_stiffness(2 * math.pi * 150.0, OMEGA_200)
    assert np.iscomplexobj(D) and np.allclose(D, D.conj().T, rtol=0, atol=1e-9 * np.abs(D).max())
    Dm = m.bending_dynamic_stiffness(2 * math.pi * 150.0, -OMEGA_200)
    assert np.allclose(Dm, D.conj(), rtol=0, atol=0)
    D0 = m.bending_dynamic_stiffness(2 * math.pi * 150.0)
    assert not np.iscomplexobj(D0) and np.allclose(D0, D0.T)


# ------------------------------------------------------------------ FE comparison
def _fe_ds(ws, Omega, f_max, att=(), torsion=False, h=0.05):
    m = WheelsetModel(ws, box_positions=BOXES)
    fe = WheelsetFE(ws, box_positions=BOXES, h_max=h)
    a = att(m) if att else ()
    r, modes, asm = natural_modes(m, f_max, Omega=Omega, attachments=a, torsion=torsion)
    comp = fe.torsion() if torsion else fe.bending(Omega)
    f = fe_natural_frequencies(Assembly({"ws": comp}, a), 2 * math.pi * f_max)
    return r, f


def _springs(m):
    return ground_springs(m, "prim", 1.2e6, 5.0e6)


CASES = [(math.inf, 0.0, None), (math.inf, OMEGA_200, None), (2e7, 0.0, None),
         (2e7, OMEGA_200, None), (2e7, 0.0, _springs), (2e7, OMEGA_200, _springs),
         (math.inf, OMEGA_200, _springs)]


@pytest.mark.parametrize("mu,Omega,att", CASES)
def test_fe_matches_ds_bending_below_250hz(mu, Omega, att):
    r, f = _fe_ds(typical_wheelset(mu), Omega, 250.0, att)
    fz = f[f > 0]
    assert np.sum(f == 0) == r.count_below           # rigid / zero modes
    assert len(fz) == len(r.omega)                   # same count: nothing missed, nothing spurious
    assert rel(fz, r.omega) < 1e-3


def test_fe_matches_ds_torsion_below_1300hz():
    r, f = _fe_ds(typical_wheelset(), 0.0, 1300.0, torsion=True)
    assert np.sum(f == 0) == r.count_below == 1
    assert len(f[f > 0]) == len(r.omega) == 5
    assert rel(f[f > 0], r.omega) < 1e-3
    # the close pair of disk modes near 914 Hz (relative split ~4e-6) is resolved
    assert 0 < r.hz[4] - r.hz[3] < 0.01


@pytest.mark.slow
def test_fe_converges_to_ds_bending_1300hz():
    for Omega in (0.0, OMEGA_200):
        r, f = _fe_ds(typical_wheelset(2e7), Omega, 1300.0, _springs, h=0.02)
        assert len(f) == len(r.omega)
        assert rel(f, r.omega) < 1e-4


# ------------------------------------------------------------------ root count checks
def test_pole_free_determinant_scan_agrees_with_ww():
    """Sign changes of det(D) * prod(member pole factors) (= det C of (3.9) up to a
    non-vanishing factor) occur exactly in the grid cells holding an odd number of roots."""
    m = WheelsetModel(typical_wheelset(2e7), box_positions=BOXES)
    r, _, asm = natural_modes(m, 700.0, Omega=OMEGA_200, attachments=_springs(m), f_min=30.0)
    f = np.linspace(30.0, 700.0, 1200)
    sg = np.array([asm.pole_free_determinant(2 * math.pi * x)[0] for x in f])
    changes = sg[1:] != sg[:-1]
    nroot = np.histogram(r.hz, bins=f)[0]
    assert np.array_equal(changes, nroot % 2 == 1)
    # the raw det(D) also changes sign at member poles (not roots): they are not reported
    assert r.count_total - r.count_below == len(r.omega)


def test_ww_count_equals_fe_count_everywhere():
    ws = typical_wheelset(2e7)
    m = WheelsetModel(ws, box_positions=BOXES)
    fe = WheelsetFE(ws, box_positions=BOXES, h_max=0.05)
    for Om in (0.0, OMEGA_200, 250.0):
        asm = Assembly({"ws": m.bending(Om)}, _springs(m))
        f = fe_natural_frequencies(Assembly({"ws": fe.bending(Om)}, _springs(m)))
        for fr in np.linspace(1.0, 300.0, 37):
            w = 2 * math.pi * fr
            assert asm.count(w) == int(np.sum(f < w))


# ------------------------------------------------------------------ modes
def test_orthogonality_and_normalisation_omega0():
    m = WheelsetModel(typical_wheelset(2e7), box_positions=BOXES)
    r, modes, asm = natural_modes(m, 1300.0, attachments=_springs(m))
    assert len(modes) >= 20
    Mm, Km = modal_matrices(asm, modes)
    om2 = np.array([md.omega ** 2 for md in modes])
    assert np.allclose(np.diag(Mm), 1.0, rtol=1e-12)      # gamma_m^2 = 1 kg
    assert rel(np.diag(Km), om2) < 1e-8                   # K_mm = omega_m^2 gamma_m^2
    dm, dk = np.sqrt(np.diag(Mm)), np.sqrt(np.diag(Km))
    assert np.max(np.abs(Mm / np.outer(dm, dm) - np.eye(len(modes)))) < 1e-8
    assert np.max(np.abs(Km / np.outer(dk, dk) - np.eye(len(modes)))) < 1e-8


def test_gyroscopic_orthogonality():
    m = WheelsetModel(typical_wheelset(2e7), box_positions=BOXES)
    r, modes, asm = natural_modes(m, 600.0, Omega=OMEGA_200, attachments=_springs(m))
    A, B = gyroscopic_orthogonality(asm, modes)
    assert np.all(np.diag(A).real > 0)                     # downward W-W crossings
    for X in (A, B):
        d = np.sqrt(np.abs(np.diag(X)))
        assert np.max(np.abs(X / np.outer(d, d) - np.diag(np.diag(X) / d ** 2))) < 1e-8


def test_eigenfunctions_match_nodes_and_fe_shapes():
    ws = typical_wheelset(2e7)
    m = WheelsetModel(ws, box_positions=BOXES)
    r, modes, asm = natural_modes(m, 250.0, attachments=_springs(m))
    y = m.nodes
    for md in modes:
        x = md.vector
        U, W = m.bending_shape(x, md.omega, y, nder=1)
        assert np.allclose(U[0], x[0:4 * len(y):4], atol=1e-12)
        assert np.allclose(W[1], x[3:4 * len(y):4], atol=1e-10)
    # compare U(y) of the first vertical mode with the FE eigenvector (MAC)
    fe = WheelsetFE(ws, box_positions=BOXES, h_max=0.05)
    f, V = fe_natural_frequencies(Assembly({"ws": fe.bending()}, _springs(m)), return_vectors=True)
    k = 4                                              # first elastic mode in FE order
    md = min(modes, key=lambda q: abs(q.omega - f[k]))
    Uds = m.bending_shape(md.vector, md.omega, fe.x_bend)
    vfe = np.concatenate([V[0:4 * len(fe.x_bend):4, k], V[2:4 * len(fe.x_bend):4, k]])
    vds = np.concatenate([Uds[0][0], Uds[1][0]])
    mac = (vfe @ vds) ** 2 / ((vfe @ vfe) * (vds @ vds))
    assert mac > 0.9999


def test_whirl_classification_campbell():
    m = WheelsetModel(typical_wheelset(2e7), box_positions=BOXES)
    cd = campbell(m, 100.0, [0.0, 60.0, 120.0, 250.0], attachments=_springs(m), f_min=40.0)
    assert all(w is None for _, w in cd[0][1])
    # the first elastic u/w pair splits: backward falls, forward rises with Omega
    prev_b, prev_f = cd[0][1][0][0], cd[0][1][1][0]
    for Om, lst in cd[1:]:
        b = [f for f, w in lst if w == "backward"][0]
        fw = [f for f, w in lst if w == "forward"][0]
        assert b < prev_b and fw > prev_f
        prev_b, prev_f = b, fw


def test_discrete_attachment_extra_dofs():
    """A mass on a spring attached as an extra DOF equals the FE with the same attachment."""
    ws = typical_wheelset()
    m = WheelsetModel(ws, box_positions=BOXES)
    k, mass = 5e7, 40.0
    att = [DiscreteAttachment("tmd", ("ws/u@wheel0",), k * np.array([[1, -1], [-1, 1]]),
                              np.diag([0.0, mass]), extra=("z",))]
    r, modes, asm = natural_modes(m, 250.0, attachments=att)
    fe = WheelsetFE(ws, box_positions=BOXES, h_max=0.05)
    f = fe_natural_frequencies(Assembly({"ws": fe.bending()}, att), 2 * math.pi * 250.0)
    assert len(f[f > 0]) == len(r.omega)
    assert rel(f[f > 0], r.omega) < 1e-3
    assert asm.dof_index("tmd/z") == m.n_bending
    assert any(abs(md.vector[asm.dof_index("tmd/z")]) > 0.1 for md in modes)


def test_parameter_errors():
    with pytest.raises(ParameterError):
        WheelsetModel(uniform_shaft(rings=(Ring("wheel", 3.0, 1.0, 1.0, 1.0, math.inf, math.inf),)))
    with pytest.raises(ParameterError):
        WheelsetModel(uniform_shaft(rings=(Ring("wheel", 1.0, 1.0, 1.0, 1.0, -1.0, math.inf),)))
    with pytest.raises(ParameterError):
        WheelsetModel(uniform_shaft(), box_positions=(1.0, 0.5))
    m = WheelsetModel(uniform_shaft())
    with pytest.raises(ParameterError):
        m.dof_index("u@wheel7")
    with pytest.raises(ParameterError):
        DiscreteAttachment("x", ("ws/u@end0",), np.ones((2, 2)))


# ------------------------------------------------------------------ vectorised members, LDL (issue 11)
def _members():
    from bogietrack import presets

    ws = WheelsetModel(presets.bogie("25ANa").wheelset)
    return ws, [np.array([getattr(m, k) for m in ws.members]) for k in ("EI", "rhoA", "L")]


@pytest.mark.parametrize("omega", [0.0, 30.0, 900.0, 4000.0, 9000.0, 20000.0])
def test_vectorised_members_equal_scalar(omega):
    from bogietrack.wheelset import bending_members_shape_matrices, bending_members_stiffness

    ws, (EI, rhoA, L) = _members()
    K = bending_members_stiffness(EI, rhoA, L, omega)
    xi = np.linspace(0.0, 1.0, 7)[None, :].repeat(len(L), 0)
    N = bending_members_shape_matrices(EI, rhoA, L, omega, xi, 2)
    for e, m in enumerate(ws.members):
        Ke = bending_member_stiffness(m.EI, m.rhoA, m.L, omega)
        assert np.max(np.abs(K[e] - Ke)) <= 4e-16 * np.max(np.abs(Ke))
        Ne = bending_shape_matrix(m.EI, m.rhoA, m.L, omega, xi[e] * m.L, 2)
        assert np.allclose(N[e], Ne, rtol=1e-13, atol=1e-13 * np.max(np.abs(Ne)))


def test_inertia_and_determinant():
    from bogietrack.numerics import inertia_and_determinant

    rng = np.random.default_rng(7)
    for t in range(300):
        n = int(rng.integers(1, 40))
        A = rng.standard_normal((n, n))
        A = A + A.T
        if t % 2:
            B = rng.standard_normal((n, n))
            A = A + 1j * (B - B.T)
        neg, sign, logabs = inertia_and_determinant(A)
        assert neg == negative_count(A) == int(np.sum(np.linalg.eigvalsh(A) < 0))
        s_ref, l_ref = np.linalg.slogdet(A)
        assert sign == np.sign(np.real(s_ref)) and logabs == pytest.approx(l_ref, rel=1e-10, abs=1e-10)
    A = np.diag([1.0, -2.0, 0.0])
    assert inertia_and_determinant(A) == (1, 0.0, -math.inf)
