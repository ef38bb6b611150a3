"""Tests of the wheel-rail contact module (issue 3).

Every physics test compares against something independent of the code under
test: a closed form, a property of the exact solution, or a published number
whose source is cited next to it.

Sources of published numbers
----------------------------
[K90]  J. J. Kalker, Three-dimensional elastic bodies in rolling contact,
       Kluwer 1990, Appendix E, Table E3.  C11, C22, C23 as transcribed in
       E. Vollebregt's CONTACT, src/m_hertz.f90, subroutine ``linrol``
       (github.com/eve70a/CONTACT); typed below in CONTACT's row layout, which
       differs from the module's layout.
[UG]   E. Vollebregt, "User guide for CONTACT, rolling and sliding contact
       with friction", Vtech CMCC, doc/user-guide.tex in the same repository:
       (a) sec. "Calculation of contact temperatures": Hertzian case of Ertz
           and Knothe, F_n = 100 kN, B1 = 0.001015 /mm, B3 = 0.0004215 /mm,
           G = 82000 N/mm^2, nu = 0.28 -> a = 5.88 mm, b = 10.54 mm;
       (b) sec. "Calculation of creep force curves" (tractcurv.inp, first
           case): F_n = 106.7 kN, A = 0.0008 /mm, a/b = 0.5, G = 82000
           N/mm^2, nu = 0.28, mu = 0.33, xi = 1e-5 -> CONTACT output
           FX = -247.0 N, APPROACH = 7.651e-2 mm, PMAX = 640.7 N/mm^2;
       (c) sec. "The use of the FASTSIM algorithm" (fastsim.inp): a = 8 mm,
           b = 4 mm, F_n = 82 kN, eta = -0.000625, phi = 0.000625 /mm,
           mu = 0.3 -> Fy/(mu Fn) = -0.61 (CONTACT, exact theory), -0.60
           (FASTSIM, elliptic bound), -0.64 (FASTSIM, parabolic bound).
[RO]   Reference outputs distributed with CONTACT (github.com/eve70a/CONTACT,
       CONTACT version "trunk", Revision 2356 of 2023-05-10):
       (a) examples/tractcurv.ref_out (commit 424e4e6077facc8ac54d70114caf6a1dc2c1e931),
           input examples/tractcurv.inp: F_n = 106.7 kN, A = 0.0008 /mm, a/b = 0.5
           -> AA = 6.304 mm, BB = 12.61 mm, G = 82000 N/mm^2, nu = 0.28, mu = 0.33,
           48 x 44 grid (DX = 0.2889 mm), pure longitudinal creepage.
           Cases 1-8: CONTACT exact theory; cases 61-68: original FASTSIM with
           parabolic traction bound ("SIMPLIFIED THEORY MATERIAL CONSTANTS"
           FLX1, FLX2, FLX3 printed for each case).  FX/FSTAT/FN:
               xi      CONTACT   FASTSIM(parab.)
               1e-5   -7.015e-3  -7.126e-3
               4e-4   -0.2588    -0.2577
               8e-4   -0.4742    -0.4653
               2.0e-3 -0.8816    -0.8433
               2.4e-3 -0.9467    -0.9075
               2.8e-3 -0.9832    -0.9505
           FLX1 = 0.5491e-4 mm^3/N in every FASTSIM case; at xi = 1e-5 (case 61)
           FLX2 = 0.6773e-4, FLX3 = 0.4526e-4 mm^3/N.
       (b) CONTACT's FASTSIM blends the three flexibilities towards one combined
           flexibility as the creepage grows (src/m_hertz.f90, subroutine
           simpflex, commit 0ecc556aed75519a9ea9971d0b30badb35824f13).  For a
           creepage in one direction only, the combined flexibility equals that
           direction's own flexibility, so FLX1 (pure xi) is unaffected; FLX2,
           FLX3 at xi = 1e-5 are shifted by the blending weight ~0.0014 times
           (L2 - L1), (L3 - L1), i.e. by <= 0.03 %.
"""

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.special import ellipe, ellipk

from bogietrack.contact import WheelRailContact, contact_angle, creep_forces, fast_creep_forces, fastsim, flange_slope, hertz, hertz_normal_force, kalker_coefficients, lateral_contact_stiffness, linear_creep_forces, paper_constants, paper_contact_functions, saturation_coefficient
from bogietrack import ParameterError
from bogietrack.contact import TABLE_A_GT_B, TABLE_A_LT_B

E_STEEL, NU, G_STEEL = 2.1e11, 0.28, 8.1e10


def e_from_g(g, nu):
    return 2.0 * g * (1.0 + nu)


# ---------------------------------------------------------------------------
# Hertz
# ---------------------------------------------------------------------------

def test_hertz_equal_curvatures_is_circular_closed_form():
    # wheel rolling radius = rail crown radius, cylindrical wheel: A = B = 1/(2R)
    R, Q = 0.46, 60e3
    h = hertz(Q, R, R, E_STEEL, NU)
    e_star = E_STEEL / (2.0 * (1.0 - NU ** 2))
    a = (3.0 * Q * R / (4.0 * e_star)) ** (1.0 / 3.0)      # Johnson (1985) Sec. 4.2
    assert h.a == pytest.approx(a, rel=1e-9)
    assert h.b == pytest.approx(a, rel=1e-9)
    assert h.approach == pytest.approx(a * a / R, rel=1e-9)      # delta = a^2/R
    assert h.p0 == pytest.approx(3.0 * Q / (2.0 * np.pi * a * a), rel=1e-9)
    assert h.stiffness == pytest.approx(2.0 * e_star * a, rel=1e-9)  # dQ/ddelta = 2E*a


def test_hertz_approach_and_stiffness_analytic_elliptic():
    # independent evaluation of Johnson's elliptic formulas for the semi-axes found
    Q = 60e3
    h = hertz(Q, 0.46, 0.3, E_STEEL, NU)
    e_star = E_STEEL / (2.0 * (1.0 - NU ** 2))
    major, minor = max(h.a, h.b), min(h.a, h.b)
    m = 1.0 - (minor / major) ** 2
    A, B = 0.5 / 0.46, 0.5 / 0.3                    # along a (x, major) and b
    p0 = 3 * Q / (2 * np.pi * major * minor)
    # Johnson (1985) Sec. 4.2: A = p0 b/(E* e^2 a^2) (K - E), B = ... ((a/b)^2 E - K)
    assert A == pytest.approx(p0 * minor / (e_star * m * major ** 2) * (ellipk(m) - ellipe(m)), rel=1e-6)
    assert B == pytest.approx(p0 * minor / (e_star * m * major ** 2)
                              * ((major / minor) ** 2 * ellipe(m) - ellipk(m)), rel=1e-6)
    assert h.approach == pytest.approx(p0 * minor * ellipk(m) / e_star, rel=1e-9)
    dq = 1.0
    ddelta = hertz(Q + dq, 0.46, 0.3, E_STEEL, NU).approach - hertz(Q - dq, 0.46, 0.3, E_STEEL, NU).approach
    assert h.stiffness == pytest.approx(2 * dq / ddelta, rel=1e-6)  # k_C = dQ/ddelta
    # the parameter notes quote a ~ 6.1 mm (rolling), b ~ 4.6 mm, k ~ 1.2e9 N/m [DER]
    assert h.a == pytest.approx(6.1e-3, rel=0.02) and h.b == pytest.approx(4.6e-3, rel=0.02)


def test_hertz_published_ertz_knothe_case():
    # [UG a]: B1 = 0.001015 /mm in x (rolling), B3 = 0.0004215 /mm in y
    g = 82e9
    h = hertz(100e3, 1.0 / (2 * 1.015), 1.0 / (2 * 0.4215), e_from_g(g, 0.28), 0.28)
    assert h.a == pytest.approx(5.88e-3, rel=0.005)
    assert h.b == pytest.approx(10.54e-3, rel=0.005)


def test_hertz_published_contact_tractcurv_case():
    # [UG b]: A = 0.0008 /mm (R = 625 mm), a/b = 0.5.  B from the same aspect ratio
    # equation CONTACT uses for IPOTCN = -2 (Johnson Sec. 4.2 ratio with k = a/b).
    k = 0.5
    m = 1 - k * k
    ratio = (ellipe(m) / k ** 2 - ellipk(m)) / (ellipk(m) - ellipe(m))  # A/B, A larger
    A = 0.8
    B = A / ratio
    h = hertz(106.7e3, 1 / (2 * A), 1 / (2 * B), e_from_g(82e9, 0.28), 0.28)
    assert h.a_over_b == pytest.approx(0.5, rel=1e-6)
    assert h.approach == pytest.approx(7.651e-5, rel=0.005)
    assert h.p0 == pytest.approx(640.7e6, rel=0.005)


HERTZ_MN_TABLE = {  # theta (deg), cos(theta) = (B - A)/(A + B): (m, n)
    # classical table of Hertz's coefficients, e.g. Timoshenko & Goodier, Theory of
    # Elasticity, 2nd ed. (1951), Art. 140; the m, n "tabulation" the paper refers to
    30: (2.731, 0.493), 35: (2.397, 0.530), 40: (2.136, 0.567), 45: (1.926, 0.604),
    50: (1.754, 0.641), 55: (1.611, 0.678), 60: (1.486, 0.717), 65: (1.378, 0.759),
    70: (1.284, 0.802), 75: (1.202, 0.846), 80: (1.128, 0.893), 85: (1.061, 0.944),
    90: (1.000, 1.000),
}


def test_hertz_coefficients_m_n_against_classical_table():
    for theta, (m, n) in HERTZ_MN_TABLE.items():
        c = np.cos(np.radians(theta))
        A, B = (1 - c) / 2, (1 + c) / 2          # A <= B, A along the rolling direction
        h = hertz(1.0, 1 / (2 * A), 1 / (2 * B), E_STEEL, 0.3)
        assert h.m == pytest.approx(m, rel=0.005) and h.n == pytest.approx(n, rel=0.005), theta


def test_hertz_unilateral_and_round_trip():
    args = (0.46, 0.3, E_STEEL, NU)
    h = hertz(60e3, *args)
    q, k = hertz_normal_force(h.approach, *args)
    assert q == pytest.approx(60e3, rel=1e-9) and k == pytest.approx(h.stiffness, rel=1e-9)
    q, k = hertz_normal_force(np.array([-1e-5, 0.0]), *args)
    assert np.all(q == 0.0) and np.all(k == 0.0)
    w = WheelRailContact(*args, mu=0.3)
    q, k = w.normal(np.array([-1e-5, h.approach]))
    assert q[0] == 0 and k[0] == 0 and q[1] == pytest.approx(60e3, rel=1e-9)
    with pytest.raises(ParameterError) as err:
        w.normal(np.nan)
    assert err.value.name == "approach"
    h0 = hertz(0.0, *args)
    assert h0.a == 0 and h0.stiffness == 0 and h0.p0 == 0


def test_hertz_vectorised_and_concave_wheel():
    q = np.array([10e3, 60e3, 120e3])
    h = hertz(q, 0.46, 0.3, E_STEEL, NU)
    assert h.a.shape == (3,)
    assert np.allclose(h.a / h.a[0], np.cbrt(q / q[0]))      # a ~ Q^(1/3)
    # a concave wheel (R_w = -0.4 m) lowers the lateral curvature: wider contact
    hc = hertz(60e3, 0.46, 0.3, E_STEEL, NU, wheel_transverse_radius=-0.4)
    assert hc.b > h.b[1]


@pytest.mark.parametrize("kwargs, name", [
    (dict(load=-1.0), "load"),
    (dict(load=np.nan), "load"),
    (dict(wheel_radius=0.0), "wheel_radius"),
    (dict(rail_radius=0.0), "rail_radius"),
    (dict(wheel_transverse_radius=0.0), "wheel_transverse_radius"),
    (dict(wheel_transverse_radius=-0.2), "wheel_transverse_radius"),
    (dict(E=-1.0), "E"),
    (dict(nu=0.5), "nu"),
    (dict(nu=-0.1), "nu"),
])
def test_hertz_bad_input(kwargs, name):
    args = dict(load=1e4, wheel_radius=0.46, rail_radius=0.3, E=E_STEEL, nu=NU)
    args.update(kwargs)
    with pytest.raises(ParameterError) as err:
        hertz(**args)
    assert err.value.name == name


# ---------------------------------------------------------------------------
# Kalker's coefficients
# ---------------------------------------------------------------------------

# [K90] via CONTACT m_hertz.f90: per row, (C11 nu=0,.25,.5), (C22 ...), (C23 ...)
REF_A_LT_B = {  # g = a/b
    0.1: (2.51, 3.31, 4.85, 2.51, 2.52, 2.53, .334, .473, .731),
    0.2: (2.59, 3.37, 4.81, 2.59, 2.63, 2.66, .483, .603, .809),
    0.3: (2.68, 3.44, 4.80, 2.68, 2.75, 2.81, .607, .715, .889),
    0.4: (2.78, 3.53, 4.82, 2.78, 2.88, 2.98, .720, .823, .977),
    0.5: (2.88, 3.62, 4.83, 2.88, 3.01, 3.14, .827, .929, 1.07),
    0.6: (2.98, 3.72, 4.91, 2.98, 3.14, 3.31, .930, 1.03, 1.18),
    0.7: (3.09, 3.81, 4.97, 3.09, 3.28, 3.48, 1.03, 1.14, 1.29),
    0.8: (3.19, 3.91, 5.05, 3.19, 3.41, 3.65, 1.13, 1.25, 1.40),
    0.9: (3.29, 4.01, 5.12, 3.29, 3.54, 3.82, 1.23, 1.36, 1.51),
    1.0: (3.40, 4.12, 5.20, 3.40, 3.67, 3.98, 1.33, 1.47, 1.63),
}
REF_A_GT_B = {  # g = b/a
    0.1: (10.7, 11.7, 12.9, 10.7, 12.8, 16.0, 12.2, 14.6, 18.0),
    0.2: (6.96, 7.78, 8.82, 6.96, 8.14, 9.79, 5.72, 6.63, 7.89),
    0.3: (5.57, 6.34, 7.34, 5.57, 6.40, 7.51, 3.79, 4.32, 5.01),
    0.4: (4.84, 5.57, 6.57, 4.84, 5.48, 6.31, 2.88, 3.24, 3.70),
    0.5: (4.37, 5.10, 6.11, 4.37, 4.90, 5.56, 2.35, 2.62, 2.96),
    0.6: (4.06, 4.78, 5.80, 4.06, 4.50, 5.04, 2.01, 2.23, 2.50),
    0.7: (3.82, 4.54, 5.58, 3.82, 4.21, 4.67, 1.76, 1.95, 2.18),
    0.8: (3.65, 4.36, 5.42, 3.65, 3.99, 4.39, 1.58, 1.75, 1.94),
    0.9: (3.51, 4.22, 5.30, 3.51, 3.81, 4.16, 1.44, 1.59, 1.77),
}
# C33 of [K90] Table E3 (nu = 0, .25, .5), not contained in CONTACT's linrol; checked
# against two independent public copies: aitorplaza/lib_3d_mec_ginac
# examples/Segway_Inputs/SOURCE_matlab_OLD/kalker_coeff.m (identical at all nodes) and
# RoccoLiberoGiossi/SimRail lib/contact_kalkers_table.py (identical to its precision).
REF_C33_A_LT_B = {
    0.1: (6.42, 8.28, 11.7), 0.2: (3.46, 4.27, 5.66), 0.3: (2.49, 2.96, 3.72),
    0.4: (2.02, 2.32, 2.77), 0.5: (1.74, 1.93, 2.22), 0.6: (1.56, 1.68, 1.86),
    0.7: (1.43, 1.50, 1.60), 0.8: (1.34, 1.37, 1.42), 0.9: (1.27, 1.27, 1.27),
    1.0: (1.21, 1.19, 1.16),
}
REF_C33_A_GT_B = {
    0.1: (0.795, 0.526, 0.228), 0.2: (0.828, 0.601, 0.341), 0.3: (0.868, 0.674, 0.446),
    0.4: (0.912, 0.747, 0.549), 0.5: (0.958, 0.819, 0.650), 0.6: (1.01, 0.892, 0.751),
    0.7: (1.05, 0.965, 0.852), 0.8: (1.10, 1.04, 0.954), 0.9: (1.16, 1.11, 1.06),
}


def _nodes():
    for g, row in REF_A_LT_B.items():
        yield g, row, REF_C33_A_LT_B[g]
    for g, row in REF_A_GT_B.items():
        yield 1.0 / g, row, REF_C33_A_GT_B[g]


def test_kalker_every_tabulated_node():
    worst = 0.0
    for aob, row, c33 in _nodes():
        for inu, nu in enumerate((0.0, 0.25, 0.5)):
            got = kalker_coefficients(aob, nu)
            want = (row[inu], row[3 + inu], row[6 + inu], c33[inu])
            rel = max(abs(x / y - 1.0) for x, y in zip(got, want))
            worst = max(worst, rel)
            assert rel <= 0.005, (aob, nu, got, want)
    assert worst < 1e-9  # nodes are reproduced exactly by the interpolation


def test_kalker_known_transcription_error_not_present():
    # a circulating copy (CONTACT usetab_table.f90) has C23(0.8, 0.25) = 1.15
    assert kalker_coefficients(0.8, 0.25)[2] == pytest.approx(1.25, abs=1e-12)


def test_kalker_nu0_longitudinal_equals_lateral():
    # at nu = 0 the two tangential directions are indistinguishable: C11 = C22
    r = np.concatenate([np.linspace(0.05, 1.0, 60), 1.0 / np.linspace(0.05, 1.0, 60)])
    c11, c22, _, _ = kalker_coefficients(r, 0.0)
    assert np.allclose(c11, c22, rtol=1e-12)


def _smooth_rows_ok(table, tol=0.005, lo=0.25, hi=4.0):
    """Consecutive table differences (both > tol relative) may change by at most lo..hi."""
    for c in range(table.shape[0]):
        for n in range(table.shape[1]):
            v = table[c, n]
            d = np.diff(v)
            big = np.abs(d) > tol * v[:-1]
            for i in range(len(d) - 1):
                if big[i] and big[i + 1] and not lo <= d[i + 1] / d[i] <= hi:
                    return False
    return True


def test_kalker_table_rows_smooth_and_detects_a_typo():
    assert _smooth_rows_ok(TABLE_A_LT_B)
    assert _smooth_rows_ok(TABLE_A_GT_B)
    bad = TABLE_A_LT_B.copy()
    bad[2, 1, 7] = 1.15           # the faulty copy's value
    assert not _smooth_rows_ok(bad)


def test_kalker_smooth_between_nodes():
    r = np.concatenate([np.linspace(0.1, 1.0, 451), 1.0 / np.linspace(1.0, 0.1, 451)[1:]])
    for nu in (0.0, 0.1, 0.25, 0.28, 0.4, 0.5):
        cs = np.array(kalker_coefficients(r, nu))
        assert np.all(np.isfinite(cs)) and np.all(cs > 0)
        # no jumps: neighbouring points differ by less than 3 % (steepest row ~1.5 %)
        assert np.max(np.abs(np.diff(cs, axis=1)) / cs[:, :-1]) < 0.03
    # between tabulated nu the value lies between the neighbouring nu nodes
    c_lo = np.array(kalker_coefficients(r, 0.25))
    c_hi = np.array(kalker_coefficients(r, 0.5))
    c_mid = np.array(kalker_coefficients(r, 0.4))
    assert np.all((c_mid - c_lo) * (c_mid - c_hi) <= 1e-12)


def test_kalker_asymptotes_join_table():
    # Kalker's asymptotes outside the table are within ~5 % of the edge row
    for nu in (0.0, 0.25, 0.5):
        inside = np.array(kalker_coefficients(0.1, nu))
        outside = np.array(kalker_coefficients(0.0999, nu))
        assert np.all(np.abs(outside / inside - 1) < 0.06)
        inside = np.array(kalker_coefficients(10.0, nu))[:3]
        outside = np.array(kalker_coefficients(10.01, nu))[:3]
        assert np.all(np.abs(outside / inside - 1) < 0.10)
    # a/b -> 0: C11 -> pi^2/(4(1-nu)), C22 -> pi^2/4 (Kalker 1990, App. E)
    c11, c22, _, _ = kalker_coefficients(1e-4, 0.25)
    assert c11 == pytest.approx(np.pi ** 2 / 3.0) and c22 == pytest.approx(np.pi ** 2 / 4.0)


@pytest.mark.parametrize("aob, nu, name", [
    (0.0, 0.25, "a_over_b"), (-1.0, 0.25, "a_over_b"), (np.nan, 0.25, "a_over_b"),
    (1.0, -0.01, "nu"), (1.0, 0.51, "nu"), (1.0, np.nan, "nu"),
])
def test_kalker_bad_input(aob, nu, name):
    with pytest.raises(ParameterError) as err:
        kalker_coefficients(aob, nu)
    assert err.value.name == name


# ---------------------------------------------------------------------------
# FASTSIM and the fast law
# ---------------------------------------------------------------------------

NOMINAL = dict(load=60e3, mu=0.3, G=G_STEEL, nu=NU)


def _nominal_axes():
    h = hertz(60e3, 0.46, 0.3, E_STEEL, NU)
    return float(h.a), float(h.b)


@pytest.mark.parametrize("aob", [0.5, 1.33, 2.0])
def test_fastsim_tends_to_kalker_linear_theory(aob):
    b = 5e-3
    a = aob * b
    for creep in ((1e-7, 0, 0), (0, 1e-7, 0), (0, 0, 1e-5)):
        f = fastsim(a, b, 60e3, *creep, 0.3, G_STEEL, NU)
        lin = linear_creep_forces(a, b, *creep, G_STEEL, NU)
        k = 0 if creep[0] else 1
        assert f[k] == pytest.approx(lin[k], rel=0.02)


def test_fastsim_saturates_to_mu_q():
    a, b = _nominal_axes()
    for creep in ((0.05, 0, 0), (0, 0.05, 0), (0.03, -0.04, 0)):
        fx, fy, _ = fastsim(a, b, 60e3, *creep, 0.3, G_STEEL, NU)
        assert np.hypot(fx, fy) == pytest.approx(0.3 * 60e3, rel=0.01)
        assert np.hypot(fx, fy) <= 0.3 * 60e3 * (1 + 1e-12)


def test_fastsim_full_sliding_with_spin_matches_quadrature():
    # In the limit of very large creepages every element slides and the simplified
    # theory's traction is mu p_n along -(xi/L1 - phi y/L3, eta/L2 + phi x/L3)
    # (Kalker 1982): integrate that independently over the Hertz ellipse.  With
    # spin |F| < mu Q.  FASTSIM's explicit march converges to it at first order.
    from scipy.integrate import dblquad
    a, b = _nominal_axes()
    q, mu = 60e3, 0.3
    c11, c22, c23, _ = kalker_coefficients(a / b, NU)
    l1, l2 = 8 * a / (3 * G_STEEL * c11), 8 * a / (3 * G_STEEL * c22)
    l3 = np.pi * a * np.sqrt(a / b) / (4 * G_STEEL * c23)
    p0 = 3 * q / (2 * np.pi * a * b)
    for xi, eta, phi in ((50.0, 40.0, 3e4), (1.0, 0.0, 200.0)):
        def comp(k):
            def f(x, y):
                dx, dy = xi / l1 - phi * y / l3, eta / l2 + phi * x / l3
                p = mu * p0 * np.sqrt(max(0.0, 1 - (x / a) ** 2 - (y / b) ** 2))
                return -p * (dx, dy)[k] / np.hypot(dx, dy)
            return dblquad(f, -b, b, lambda y: -a * np.sqrt(1 - (y / b) ** 2),
                           lambda y: a * np.sqrt(1 - (y / b) ** 2), epsabs=1e-6 * q)[0]

        ref = np.array([comp(0), comp(1)])
        assert np.hypot(*ref) < 0.9 * mu * q
        err = [np.hypot(*(np.array(fastsim(a, b, q, xi, eta, phi, mu, G_STEEL, NU, n_grid=n)[:2]) - ref))
               for n in (40, 80, 160)]
        assert err[2] < err[1] < err[0] and err[2] < 0.01 * mu * q


def test_fastsim_converges_with_grid():
    a, b = _nominal_axes()
    creep = (5e-4, 4e-4, 0.1)
    f = {n: np.array(fastsim(a, b, 60e3, *creep, 0.3, G_STEEL, NU, n_grid=n)[:2]) for n in (10, 20, 40, 80, 160)}
    d = [np.linalg.norm(f[n] - f[160]) / np.linalg.norm(f[160]) for n in (10, 20, 40, 80)]
    assert all(d[i + 1] < d[i] for i in range(3))
    assert d[2] < 0.01                      # default grid within 1 % of the 160 x 160 result


def test_fastsim_parabolic_bound_matches_simplified_theory_closed_form():
    # Kalker's simplified theory, parabolic bound g = mu p0 (1 - x^2/a^2 - y^2/b^2),
    # pure longitudinal creepage: in a strip of half-length h the traction grows
    # linearly from the leading edge until it meets g; with u = xi a^2/(L1 mu p0):
    # strip force = mu p0/a^2 (2 h^2 u - h u^2 + u^3/6) for u < 2h, else 4/3 mu p0 h^3/a^2.
    a, b, q, mu = 6e-3, 4.5e-3, 6e4, 0.3
    c11 = kalker_coefficients(a / b, NU)[0]
    l1 = 8 * a / (3 * G_STEEL * c11)
    p0 = 2 * q / (np.pi * a * b)
    for xi in (1e-4, 5e-4, 1e-3, 2e-3):
        u = xi * a * a / (l1 * mu * p0)

        def strip(y):
            h = a * np.sqrt(1 - (y / b) ** 2)
            return mu * p0 / a ** 2 * (2 * h * h * u - h * u * u + u ** 3 / 6 if u < 2 * h else 4 / 3 * h ** 3)

        exact = -quad(strip, -b, b, limit=200)[0]
        fx = fastsim(a, b, q, xi, 0, 0, mu, G_STEEL, NU, n_grid=100, bound="parabolic")[0]
        assert fx == pytest.approx(exact, rel=0.002)


def test_fastsim_published_combined_lateral_spin_case():
    # [UG c]: a/b = 2, lateral creepage and large spin; FASTSIM (elliptic) -0.60,
    # CONTACT -0.61 (two digits).  The FASTSIM figures were computed on 200 x 200.
    g, q, mu = 82e9, 82e3, 0.3
    fx, fy, _ = fastsim(8e-3, 4e-3, q, 0.0, -0.000625, 0.625, mu, g, 0.28, n_grid=200)
    assert fy / (mu * q) == pytest.approx(-0.60, abs=0.005 + 0.002)  # rounding + grid
    assert fy / (mu * q) == pytest.approx(-0.61, abs=0.02)           # FASTSIM vs exact theory
    assert abs(fx) < 1e-9 * q


def test_fastsim_published_longitudinal_exact_theory_linear_range():
    # [UG b]: CONTACT (exact theory) gives FX = -247.0 N at xi = 1e-5 (F/mu Fn = 0.7 %)
    k = 0.5
    m = 1 - k * k
    ratio = (ellipe(m) / k ** 2 - ellipk(m)) / (ellipk(m) - ellipe(m))
    h = hertz(106.7e3, 1 / (2 * 0.8), ratio / (2 * 0.8), e_from_g(82e9, 0.28), 0.28)
    fx = fastsim(h.a, h.b, 106.7e3, 1e-5, 0, 0, 0.33, 82e9, 0.28)[0]
    assert fx == pytest.approx(-247.0, rel=0.02)
    assert linear_creep_forces(h.a, h.b, 1e-5, 0, 0, 82e9, 0.28)[0] == pytest.approx(-247.0, rel=0.02)


# [RO a]: the tractcurv case (SI units)
_TC = dict(a=6.304e-3, b=12.61e-3, load=106.7e3, mu=0.33, G=82e9, nu=0.28)
_TC_XI = np.array([1e-5, 4e-4, 8e-4, 2.0e-3, 2.4e-3, 2.8e-3])
_TC_FASTSIM = np.array([-7.126e-3, -0.2577, -0.4653, -0.8433, -0.9075, -0.9505])
_TC_CONTACT = np.array([-7.015e-3, -0.2588, -0.4742, -0.8816, -0.9467, -0.9832])


def _tc_fastsim(xi, eta, phi, n_grid=100, bound="elliptic"):
    t = _TC
    return fastsim(t["a"], t["b"], t["load"], xi, eta, phi, t["mu"], t["G"], t["nu"],
                   n_grid=n_grid, bound=bound)


def test_fastsim_flexibilities_match_published_contact_values():
    # [RO a, b]: FLX1, FLX2, FLX3 of CONTACT's FASTSIM for a/b = 0.5, nu = 0.28,
    # G = 82000 N/mm^2, AA = 6.304 mm: 0.5491e-4, 0.6773e-4, 0.4526e-4 mm^3/N
    # (= 1e-9 m/Pa).  These are the parameters of pure longitudinal, pure lateral
    # and pure spin creepage.  Our flexibilities are read back from the FASTSIM
    # output in the unsaturated range, where the simplified theory integrates in
    # closed form over the ellipse: Fx = (xi/L1)(8/3)a^2 b, Fy = (eta/L2)(8/3)a^2 b,
    # Fy = (phi/L3)(pi/4)a^3 b.  Tolerance 0.1 %: 4-digit print (0.01 %), the
    # published blending shift of FLX2, FLX3 (<= 0.03 %) and our grid (0.04 %).
    a, b, s = _TC["a"], _TC["b"], 1e-7
    fx = _tc_fastsim(s, 0, 0, n_grid=200)[0]
    fy = _tc_fastsim(0, s, 0, n_grid=200)[1]
    fy_spin = _tc_fastsim(0, 0, s, n_grid=200)[1]
    l1 = 8 / 3 * a * a * b * s / abs(fx) * 1e9          # mm^3/N
    l2 = 8 / 3 * a * a * b * s / abs(fy) * 1e9
    l3 = np.pi / 4 * a ** 3 * b * s / abs(fy_spin) * 1e9
    assert l1 == pytest.approx(0.5491e-4, rel=1e-3)
    assert l2 == pytest.approx(0.6773e-4, rel=1e-3)
    assert l3 == pytest.approx(0.4526e-4, rel=1e-3)


def test_fastsim_published_longitudinal_creep_curve_partial_slip():
    # [RO a]: pure longitudinal creep curve into the partly sliding range, the
    # original FASTSIM with parabolic bound (cases 61-68) and CONTACT's exact
    # theory (cases 1-8).  CONTACT evaluates FASTSIM on its 48 x 44 grid; in the
    # linear range that run is 3.1 % above the analytic linear limit G ab C11 xi
    # (which the simplified theory reproduces by construction and our FASTSIM to
    # 0.03 %).  That published grid offset bounds the comparison of the partly
    # sliding points; it shrinks towards full sliding (both tend to mu Q).
    lin = linear_creep_forces(_TC["a"], _TC["b"], 1e-5, 0, 0, _TC["G"], _TC["nu"])[0]
    grid = _TC_FASTSIM[0] / (lin / (_TC["mu"] * _TC["load"])) - 1          # 0.031
    assert 0.02 < grid < 0.04
    ours = _tc_fastsim(_TC_XI, 0, 0, bound="parabolic")[0] / (_TC["mu"] * _TC["load"])
    dev = ours[1:] / _TC_FASTSIM[1:] - 1                                 # -2.6 ... -0.6 %
    assert np.all(np.abs(dev) <= grid + 5e-4 / np.abs(_TC_FASTSIM[1:]))
    # FASTSIM is an approximation of the exact theory: the published FASTSIM
    # deviates from CONTACT by -0.4 ... -4.3 % on these points; ours may deviate
    # by that published gap plus the published grid offset (point by point).
    gap = np.abs(_TC_FASTSIM[1:] / _TC_CONTACT[1:] - 1)
    assert np.all(np.abs(ours[1:] / _TC_CONTACT[1:] - 1) <= gap + grid)


def test_fastsim_pure_lateral_is_longitudinal_curve_with_l2():
    # Exact property of the simplified theory: pure lateral creepage eta acts like
    # pure longitudinal creepage xi with xi/L1 = eta/L2 (same strips, same bound),
    # Fy(eta) = Fx(eta L1/L2) = Fx(eta C22/C11).  With L1, L2 matched to CONTACT's
    # published values above, this ties the pure lateral curve to the published
    # longitudinal one (no published pure-lateral partial-slip numbers were found).
    c11, c22, _, _ = kalker_coefficients(_TC["a"] / _TC["b"], _TC["nu"])
    eta = np.array([1e-4, 5e-4, 1e-3, 2e-3, 4e-3])
    for bound in ("elliptic", "parabolic"):
        fy = _tc_fastsim(0, eta, 0, bound=bound)
        fx = _tc_fastsim(eta * c22 / c11, 0, 0, bound=bound)
        assert np.allclose(fy[1], fx[0], rtol=1e-12, atol=0)
        assert np.allclose(fy[0], 0.0) and np.allclose(fx[1], 0.0)


def test_fastsim_vectorised_matches_scalar():
    a, b = _nominal_axes()
    xi = np.array([1e-4, 1e-3, -2e-3])
    fv = fastsim(a, b, 60e3, xi, 1e-4, 0.05, 0.3, G_STEEL, NU)
    for i, x in enumerate(xi):
        fs = fastsim(a, b, 60e3, x, 1e-4, 0.05, 0.3, G_STEEL, NU)
        assert np.allclose([fv[k][i] for k in range(3)], fs, rtol=1e-12)


def _running_grid(a, b, mu, n_s=25):
    """Creepages met in running: relative slip 0..0.5 (paper Sec. 4: <= 0.45),
    all directions in the (xi, eta) plane, spin of the cone |phi| <= delta/r0."""
    c11, c22, _, _ = kalker_coefficients(a / b, NU)
    s = np.linspace(0.005, 0.5, n_s)
    ang = np.radians(np.arange(0, 360, 30))
    phi = np.array([-0.109, -0.05, 0.0, 0.05, 0.109])   # delta = 0.05 rad, r0 = 0.46 m
    S, A, P = np.meshgrid(s, ang, phi, indexing="ij")
    flin = 3 * mu * 60e3 * S
    xi = flin / (G_STEEL * a * b * c11) * np.cos(A)
    eta = flin / (G_STEEL * a * b * c22) * np.sin(A)
    return xi.ravel(), eta.ravel(), P.ravel()


@pytest.mark.parametrize("mu", [0.1, 0.2, 0.3, 0.4, 0.5])
def test_fast_law_within_10_percent_of_fastsim_running_range(mu):
    # issue 3: the default fast law ("strip") within 10 % of FASTSIM over the running
    # range, dry (0.3-0.5) and wet (0.1-0.2) rail; measured 2.1, 0.5, 0.5, 0.5, 0.5 %
    a, b = _nominal_axes()
    xi, eta, phi = _running_grid(a, b, mu)
    ref = np.array(fastsim(a, b, 60e3, xi, eta, phi, mu, G_STEEL, NU, n_grid=60)[:2])
    fast = np.array(fast_creep_forces(a, b, 60e3, xi, eta, phi, mu, G_STEEL, NU)[:2])
    err = np.linalg.norm(fast - ref, axis=0)
    mag = np.linalg.norm(ref, axis=0)
    ok = mag > 0.05 * mu * 60e3            # away from the cancellation of eta and spin
    assert np.max(err[ok] / mag[ok]) < 0.10
    assert np.max(err) < 0.10 * mu * 60e3   # and everywhere in absolute terms


def test_polach_resultant_law_wet_rail_documented_limit():
    # The former default, Polach's saturation of the linear resultant (law="polach"),
    # misses the 10 % bar on wet rail: spin weighs more as mu falls and the resultant
    # saturates the spin's lateral force like a creepage (docs/contact.md).  Measured
    # at mu = 0.2: 19.6 % (relative, |F| > 0.05 mu Q), 0.067 mu Q absolute.
    a, b = _nominal_axes()
    xi, eta, phi = _running_grid(a, b, 0.2)
    ref = np.array(fastsim(a, b, 60e3, xi, eta, phi, 0.2, G_STEEL, NU, n_grid=60)[:2])
    fast = np.array(fast_creep_forces(a, b, 60e3, xi, eta, phi, 0.2, G_STEEL, NU, law="polach")[:2])
    err = np.linalg.norm(fast - ref, axis=0)
    mag = np.linalg.norm(ref, axis=0)
    ok = mag > 0.05 * 0.2 * 60e3
    assert 0.15 < np.max(err[ok] / mag[ok]) < 0.25
    assert np.max(err) < 0.07 * 0.2 * 60e3
    assert phi[np.argmax(err / np.maximum(mag, 0.05 * 0.2 * 60e3))] != 0


@pytest.mark.parametrize("aob", [0.5, 2.0])
def test_strip_law_other_ellipse_shapes(aob):
    # same criterion for ellipses elongated across (a/b = 0.5) and along (2) the rolling
    # direction, same area as the nominal one; measured at mu = 0.1 / 0.3: 1.9 / 0.5 %
    # (a/b = 0.5), 6.9 / 0.8 % (a/b = 2, where the spin weighs most)
    a0, b0 = _nominal_axes()
    a = np.sqrt(a0 * b0 * aob)
    b = a / aob
    for mu in (0.1, 0.3):
        xi, eta, phi = _running_grid(a, b, mu, n_s=13)
        ref = np.array(fastsim(a, b, 60e3, xi, eta, phi, mu, G_STEEL, NU, n_grid=50)[:2])
        fast = np.array(fast_creep_forces(a, b, 60e3, xi, eta, phi, mu, G_STEEL, NU)[:2])
        err = np.linalg.norm(fast - ref, axis=0)
        mag = np.linalg.norm(ref, axis=0)
        ok = mag > 0.05 * mu * 60e3
        assert np.max(err[ok] / mag[ok]) < 0.10


def test_strip_law_without_spin_is_polach():
    # without spin every strip has the same creepage: the strip law is Polach's function
    a, b = _nominal_axes()
    rng = np.random.default_rng(3)
    xi, eta = 3e-3 * rng.standard_normal((2, 200))
    for mu in (0.1, 0.4):
        f = fast_creep_forces(a, b, 60e3, xi, eta, 0.0, mu, G_STEEL, NU)
        g = fast_creep_forces(a, b, 60e3, xi, eta, 0.0, mu, G_STEEL, NU, law="polach")
        assert np.allclose(f[:4], g[:4], rtol=1e-9, atol=1e-9)


def test_strip_law_bounded_and_continuous_beyond_running_range():
    # far beyond the running range (flange spin up to 5 1/m, creepage to full sliding):
    # |F| <= mu Q, no jumps, and closer to FASTSIM than the resultant law
    a, b = _nominal_axes()
    rng = np.random.default_rng(0)
    n = 20000
    xi, eta = rng.standard_normal((2, n)) * 10 ** rng.uniform(-6, -1, (2, n))
    phi = rng.standard_normal(n) * 10 ** rng.uniform(-3, 0.7, n)
    mu = rng.uniform(0.02, 0.6, n)
    f = fast_creep_forces(a, b, 60e3, xi, eta, phi, mu, G_STEEL, NU)
    assert np.all(np.isfinite(f[0])) and np.all(np.isfinite(f[1]))
    assert np.max(np.hypot(f[0], f[1]) / (mu * 60e3)) <= 1.0 + 1e-9
    p = np.linspace(-5.0, 5.0, 20001)                  # step 5e-4 1/m
    for x, e in ((0.0, 0.0), (1e-3, -2e-3), (-2e-3, 0.0), (3e-3, 1e-3)):
        f = np.array(fast_creep_forces(a, b, 60e3, x, e, p, 0.1, G_STEEL, NU)[:2]) / 6e3
        assert np.max(np.hypot(*np.diff(f, axis=1))) < 5e-3          # measured 2e-3
    phi = np.array([0.6, 1.0, 2.0, 5.0])
    worst = {"strip": 0.0, "polach": 0.0}
    for creep in ((0, 0), (1e-3, 0), (3e-3, 0), (0, 1e-3), (3e-3, 1e-3)):
        ref = np.array(fastsim(a, b, 60e3, *creep, phi, 0.3, G_STEEL, NU, n_grid=50)[:2])
        for law in worst:
            g = np.array(fast_creep_forces(a, b, 60e3, *creep, phi, 0.3, G_STEEL, NU, law=law)[:2])
            worst[law] = max(worst[law], np.max(np.hypot(*(g - ref))) / (0.3 * 60e3))
    assert worst["strip"] < 0.2 < worst["polach"]       # measured 0.16 and 0.76 mu Q


def test_fast_laws_limits():
    a, b = _nominal_axes()
    for law in ("strip", "polach", "she"):
        lin = linear_creep_forces(a, b, 1e-8, -2e-8, 1e-6, G_STEEL, NU)
        f = fast_creep_forces(a, b, 60e3, 1e-8, -2e-8, 1e-6, 0.3, G_STEEL, NU, law=law)
        beta = np.hypot(*lin[:2]) / (0.3 * 60e3)          # ~1e-5: deviation is O(beta)
        assert np.allclose(f[:3], lin, rtol=beta)
        f = fast_creep_forces(a, b, 60e3, 0.2, 0.1, 0, 0.3, G_STEEL, NU, law=law)
        assert np.hypot(f[0], f[1]) == pytest.approx(0.3 * 60e3, rel=0.01)
        xi = np.linspace(0, 0.02, 200)
        fx = -fast_creep_forces(a, b, 60e3, xi, 0, 0, 0.3, G_STEEL, NU, law=law)[0]
        assert np.all(np.diff(fx) >= -1e-9) and np.all(fx <= 0.3 * 60e3 * (1 + 1e-12))
    # SHE: full sliding exactly at relative slip 1 (|F_lin| = 3 mu Q), Vermeulen-Johnson
    c11 = kalker_coefficients(a / b, NU)[0]
    xi = np.array([0.25, 0.5, 1.0]) * 3 * 0.3 * 60e3 / (G_STEEL * a * b * c11)
    f = fast_creep_forces(a, b, 60e3, xi, 0, 0, 0.3, G_STEEL, NU, law="she")
    assert np.allclose(-f[0] / (0.3 * 60e3), 1 - (1 - np.array([0.25, 0.5, 1.0])) ** 3)
    assert np.allclose(f[4], [0.25, 0.5, 1.0])


def test_pure_creepage_polach_matches_fastsim_closely():
    a, b = _nominal_axes()
    c11 = kalker_coefficients(a / b, NU)[0]
    xi = np.linspace(0.01, 1.0, 30) * 3 * 0.3 * 60e3 / (G_STEEL * a * b * c11)
    ref = fastsim(a, b, 60e3, xi, 0, 0, 0.3, G_STEEL, NU, n_grid=80)[0]
    fast = fast_creep_forces(a, b, 60e3, xi, 0, 0, 0.3, G_STEEL, NU)[0]
    assert np.max(np.abs(fast / ref - 1)) < 0.01


def test_selectable_methods_and_sigma():
    a, b = _nominal_axes()
    args = (a, b, 60e3, 1e-3, 5e-4, 0.1, 0.3, G_STEEL, NU)
    f_fs = creep_forces(*args, method="fastsim")
    assert np.allclose(f_fs, fastsim(*args))
    for m in ("strip", "polach", "she", "fastsim"):
        sig, slip = saturation_coefficient(*args, method=m)
        lin = linear_creep_forces(a, b, 1e-3, 5e-4, 0.1, G_STEEL, NU)
        f = creep_forces(*args, method=m)
        assert 0 < sig <= 1 and sig == pytest.approx(np.hypot(*f[:2]) / np.hypot(*lin[:2]), rel=1e-9)
        assert slip == pytest.approx(np.hypot(*lin[:2]) / (3 * 0.3 * 60e3), rel=1e-12)
    with pytest.raises(ParameterError):
        creep_forces(*args, method="magic")


def test_wheel_rail_contact_object_matches_functions():
    w = WheelRailContact(0.46, 0.3, E_STEEL, NU, mu=0.3, G=G_STEEL)
    a, b = _nominal_axes()
    assert np.allclose(w.semi_axes(60e3), (a, b))
    q = np.array([60e3, 30e3, 0.0, -5e3])
    xi, eta, phi = np.array([1e-3, -2e-3, 1e-3, 1e-3]), 5e-4, 0.1
    fx, fy, mz, sig = w.creep_forces(q, xi, eta, phi)
    for i in range(2):
        ai, bi = w.semi_axes(q[i])
        ref = fast_creep_forces(ai, bi, q[i], xi[i], eta, phi, 0.3, G_STEEL, NU)
        assert np.allclose([fx[i], fy[i], mz[i], sig[i]], ref[:4], rtol=1e-10)
    assert np.all(fx[2:] == 0) and np.all(fy[2:] == 0)      # separated wheels
    with pytest.raises(ParameterError) as err:
        w.creep_forces(q, np.array([np.nan, 0, 0, 0]), eta, phi)
    assert err.value.name == "xi"
    # equal shapes (the time integrator's case) take the same path without broadcasting
    eta4, phi4 = np.full(4, 5e-4), np.array([0.1, -0.1, 0.05, 0.0])
    f4 = w.creep_forces(q, xi, eta4, phi4)
    for i in range(2):
        ai, bi = w.semi_axes(q[i])
        ref = fast_creep_forces(ai, bi, q[i], xi[i], eta4[i], phi4[i], 0.3, G_STEEL, NU)
        assert np.allclose([f4[k][i] for k in range(4)], ref[:4], rtol=1e-10)
    for law in ("polach", "she"):
        wl = WheelRailContact(0.46, 0.3, E_STEEL, NU, mu=0.3, G=G_STEEL, method=law)
        fl = wl.creep_forces(q[:2], xi[:2], eta, phi)
        ref = [fast_creep_forces(*w.semi_axes(qq), qq, x, eta, phi, 0.3, G_STEEL, NU, law=law)
               for qq, x in zip(q[:2], xi[:2])]
        assert np.allclose(np.array(fl).T, np.array(ref)[:, :4], rtol=1e-10)
    for name, bad in (("xi", np.nan), ("load", np.inf), ("load", np.nan), ("phi", np.inf)):
        arrs = {"load": q.copy(), "xi": xi.copy(), "eta": eta4.copy(), "phi": phi4.copy()}
        arrs[name][1] = bad
        with pytest.raises(ParameterError) as err, np.errstate(invalid="ignore"):
            w.creep_forces(arrs["load"], arrs["xi"], arrs["eta"], arrs["phi"])
        assert err.value.name == name
    w0 = WheelRailContact(0.46, 0.3, E_STEEL, NU, mu=0.0, G=G_STEEL)   # no friction
    assert np.allclose(w0.creep_forces(q, xi, eta, phi)[:3], 0.0)
    wf = WheelRailContact(0.46, 0.3, E_STEEL, NU, mu=0.3, G=G_STEEL, method="fastsim")
    f = wf.creep_forces(q[:2], xi[:2], eta, phi)
    assert np.allclose(f[0], [fastsim(*w.semi_axes(qq), qq, x, eta, phi, 0.3, G_STEEL, NU)[0]
                              for qq, x in zip(q[:2], xi[:2])])


def test_wheel_rail_contact_few_wheel_path_equals_vectorised_path():
    # up to 8 wheels are evaluated in float arithmetic (numpy call overhead), more with
    # the vectorised form: same formulas, same numbers
    w = WheelRailContact(0.46, 0.3, E_STEEL, NU, mu=0.15, G=G_STEEL)
    rng = np.random.default_rng(7)
    for _ in range(20):
        q = 60e3 * rng.uniform(-0.2, 2.0, 9)
        xi, eta = rng.standard_normal((2, 9)) * 10 ** rng.uniform(-5, -2, (2, 9))
        phi = rng.standard_normal(9) * 10 ** rng.uniform(-3, 0.5, 9)
        few = w.creep_forces(q[:8], xi[:8], eta[:8], phi[:8])
        many = w.creep_forces(q, xi, eta, phi)
        for f, g in zip(few, many):
            assert np.allclose(f, g[:8], rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("fun", [fastsim, fast_creep_forces])
@pytest.mark.parametrize("kwargs, name", [
    (dict(load=-1.0), "load"), (dict(a=0.0), "a"), (dict(b=-1e-3), "b"),
    (dict(xi=np.nan), "xi"), (dict(phi=np.inf), "phi"), (dict(mu=-0.1), "mu"),
    (dict(G=0.0), "G"), (dict(nu=0.5), "nu"),
])
def test_tangential_bad_input(fun, kwargs, name):
    args = dict(a=6e-3, b=4e-3, load=6e4, xi=1e-3, eta=0.0, phi=0.0, mu=0.3, G=G_STEEL, nu=NU)
    args.update(kwargs)
    with pytest.raises(ParameterError) as err:
        fun(**args)
    assert err.value.name == name


# ---------------------------------------------------------------------------
# Flange fillet (2.3) and the paper's contact functions (Sec. 3)
# ---------------------------------------------------------------------------

FLANGE = dict(dy0=-5e-3, cone_angle=0.05, a_p=4e-3, b_p=8e-3)


def test_flange_slope_and_lateral_stiffness_eq_2_3():
    kc = 1.2e9
    dy = np.array([0.0, -4.9e-3, -5e-3, -6e-3, -7e-3, 6e-3])
    ka = lateral_contact_stiffness(kc, dy, **FLANGE)
    assert np.all(ka[:2] == 0.0)                               # |dy| < |dy0|: zero
    u = dy - FLANGE["dy0"]
    alpha = 0.05 * 4e-3 * 8e-3 / ((u + 4e-3) * (u + 8e-3))       # eq. (2.3) as printed
    assert np.allclose(flange_slope(dy, **FLANGE), alpha)
    assert flange_slope(-5e-3, **FLANGE) == pytest.approx(0.05)  # alpha(dy0) = delta
    assert np.allclose(ka[2:], kc * np.sin(np.arctan(alpha[2:] - np.tan(0.05))))
    assert ka[3] > 0 and ka[4] > ka[3]                          # stiffening into the flange
    assert contact_angle(0.0, **FLANGE) == 0.05
    assert contact_angle(-6e-3, **FLANGE) == pytest.approx(np.arctan(alpha[3]))
    with pytest.raises(ParameterError) as err:
        flange_slope(-9.5e-3, **FLANGE)                          # beyond the pole
    assert err.value.name == "dy"


def test_paper_constants_reproduce_semi_axes():
    c = paper_constants(0.46, 0.3, E_STEEL, NU)
    h = hertz(60e3, 0.46, 0.3, E_STEEL, NU)
    assert c["K1"] * 60e3 ** (2 / 3) == pytest.approx(h.a * h.b, rel=1e-12)
    assert c["K2"] * 60e3 == pytest.approx((h.a * h.b) ** 1.5, rel=1e-12)
    assert c["K3"] * 60e3 ** (4 / 3) == pytest.approx((h.a * h.b) ** 2, rel=1e-12)
    # m, n are defined by a = m [3(1 - nu^2) Q/(E (A + B))]^(1/3) (paper Sec. 3)
    base = (3 * (1 - NU ** 2) * 60e3 / (E_STEEL * (1 / 0.3 + 1 / 0.46))) ** (1 / 3)
    assert c["m"] * base == pytest.approx(h.a, rel=1e-12) and c["n"] * base == pytest.approx(h.b, rel=1e-12)


def _paper(**kw):
    args = dict(load=60e3, long_velocity=0.02, dy=0.0, dy_rate=0.01, v0=50.0, zeta=1,
                wheel_radius=0.46, rail_radius=0.3, E=E_STEEL, nu=NU, mu=0.3,
                rail_spacing=1.5, curve_radius=1800.0, G=G_STEEL, **FLANGE)
    args.update(kw)
    return paper_contact_functions(**args)


def test_paper_contact_functions_against_linear_theory():
    r0, v0 = 0.46, 50.0
    for zeta in (-1, 1):
        d = _paper(zeta=zeta)
        h = hertz(60e3, r0, 0.3, E_STEEL, NU)
        nu_x = 0.02 / v0 + zeta * 1.5 / (2 * 1800.0)
        nu_y = 0.01 / v0
        nu_0z = -0.05 * zeta / r0
        assert d["nu_x"] == pytest.approx(nu_x) and d["nu_0z"] == pytest.approx(nu_0z)
        sig = fast_creep_forces(h.a, h.b, 60e3, nu_x, nu_y, nu_0z, 0.3, G_STEEL, NU)[3]
        assert d["sigma"] == pytest.approx(sig, rel=1e-12)
        fx_lin, _, _ = linear_creep_forces(h.a, h.b, 1.0, 0, 0, G_STEEL, NU)     # -G ab C11
        fy_eta, mz_eta = linear_creep_forces(h.a, h.b, 0, 1.0, 0, G_STEEL, NU)[1:]
        fy_spin, mz_spin = linear_creep_forces(h.a, h.b, 0, 0, nu_0z, G_STEEL, NU)[1:]
        # F11 * v0 = sigma G C11 ab; F10 = zeta sigma G C11 ab a/(2 R0)
        assert d["F11"] * v0 == pytest.approx(-sig * fx_lin, rel=1e-10)
        assert d["F10"] == pytest.approx(-zeta * sig * fx_lin * 1.5 / (2 * 1800.0), rel=1e-10)
        # F22 (on the tread, k_A = 0): r0 * lateral force coefficient + j spin moment of eta
        assert d["F22"].real == pytest.approx(-sig * r0 * fy_eta * 0.01 / v0, rel=1e-10)
        assert d["F22"].imag == pytest.approx(sig * mz_eta * 0.01 / v0, rel=1e-10)
        # F23 = -r0 * sigma * Fy(spin) + j sigma * Mz(spin)
        assert d["F23"].real == pytest.approx(-r0 * sig * fy_spin, rel=1e-10)
        assert d["F23"].imag == pytest.approx(sig * mz_spin, rel=1e-10)


def test_paper_contact_functions_printed_variant_and_separation():
    d = _paper(f22_imag="printed")
    kc = paper_constants(0.46, 0.3, E_STEEL, NU)
    c22 = kalker_coefficients(kc["a_over_b"], NU)[1]
    assert d["F22"].imag == pytest.approx(d["sigma"] * G_STEEL * c22 * kc["K1"] * 60e3 * 0.01 / 50.0)
    for q in (0.0, -1e3):              # unilateral: a lifted wheel transmits nothing
        d = _paper(load=q)
        assert d["F10"] == 0 and d["F11"] == 0 and d["F22"] == 0 and d["F23"] == 0
    d = _paper(dy=-6e-3)               # in the flange fillet the elastic term appears
    assert d["k_A"] > 0 and d["F22"].real != _paper(dy=0.0)["F22"].real
    with pytest.raises(ParameterError):
        _paper(zeta=0)
    with pytest.raises(ParameterError):
        _paper(v0=0.0)


def test_compiled_strip_kernel_equals_float_and_vectorised_paths(monkeypatch):
    # bogietrack[fast]: the numba kernel of bogietrack.accel evaluates the same formulas as
    # the float path and the vectorised form (lifted wheel, spin up to flange values)
    pytest.importorskip("numba")
    monkeypatch.delenv("BOGIETRACK_NO_NUMBA", raising=False)
    c = WheelRailContact(0.46, 0.3, 2.1e11, 0.28, 0.3)
    rng = np.random.default_rng(7)
    for _ in range(20):
        q = 60e3 * (1 + 0.3 * rng.standard_normal(4))
        q[0] = 0.0 if rng.random() < 0.3 else q[0]
        xi, eta = 3e-3 * rng.standard_normal((2, 4))
        phi = 2.0 * rng.standard_normal(4)
        k = c.creep_forces(q, xi, eta, phi)
        assert c.kernel is not None
        f = c.strip_few(q, xi, eta, phi)
        v = c.strip_vectorised(np.maximum(q, 0.0), xi, eta, phi, q)
        for a, b_, d in zip(k, f, v):
            assert np.allclose(a, b_, rtol=1e-12, atol=1e-9)
            assert np.allclose(a, d, rtol=1e-10, atol=1e-9)
    with pytest.raises(ParameterError, match="xi"):
        c.creep_forces(np.full(4, 6e4), np.array([np.nan, 0, 0, 0.0]), np.zeros(4), np.zeros(4))
    monkeypatch.setenv("BOGIETRACK_NO_NUMBA", "1")
    from bogietrack.contact import strip_kernel
    assert strip_kernel() is None
