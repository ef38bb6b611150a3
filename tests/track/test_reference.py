"""Reference track model (bogietrack.reference): closed forms, convergence, resonances."""

import dataclasses
import math
import time

import numpy as np
import pytest
import scipy.linalg as sla

from bogietrack import ParameterError
from bogietrack.params import RailSection, Support
from bogietrack.track import reference as R
from bogietrack.numerics import find_peaks_resonances, peak_prominence

LS = 0.6
UIC60 = RailSection(E=2.1e11, G=8.1e10, nu=0.3, mass_per_length=60.2, area=76.7e-4,
                    I_vertical=3038e-8, I_lateral=512e-8, torsion_constant=209e-8,
                    shear_coefficient_vertical=0.4, shear_coefficient_lateral=0.4,
                    head_radius=0.3)
# Euler-Bernoulli limit of the same rail: a huge area makes kappa G A -> inf and the
# rotary inertia rho I = m I / A -> 0 while EI and m are unchanged.
EULER = dataclasses.replace(UIC60, area=1e3)


def _support(kp, ms, kb, dp=3e4, db=5e4, lat=(0.3, 0.4)):
    return Support(pad_k_vertical=kp, pad_d_vertical=dp, pad_k_lateral=lat[0] * kp,
                   pad_d_lateral=lat[0] * dp, sleeper_mass=ms, ballast_k_vertical=kb,
                   ballast_d_vertical=db, ballast_k_lateral=lat[1] * kb,
                   ballast_d_lateral=lat[1] * db)


def _mean_static(sup):
    return 0.5 * sum(R.static_stiffness(UIC60, sup, LS, position=p)
                     for p in ("over_sleeper", "between_sleepers"))


def _track(kp, ms, k_static):
    """Support whose ballast gives the static average vertical stiffness k_static."""
    from scipy.optimize import brentq

    def sup(lkb):
        kb = math.exp(lkb)
        return dataclasses.replace(_support(kp, ms, kb), ballast_k_lateral=0.4 * kb)

    lkb = brentq(lambda x: _mean_static(sup(x)) - k_static, math.log(1e6), math.log(1e10),
                 xtol=1e-13, rtol=1e-13)
    return sup(lkb)


TRACKS = {  # the paper's soft / hard / very hard static stiffnesses (per rail)
    "soft": (1.2e8, 50.0, 0.82e8),
    "hard": (3.5e8, 150.0, 2.03e8),
    "very_hard": (5e8, 160.0, 3.0e8),
}


@pytest.fixture(scope="module")
def supports():
    return {k: _track(*v) for k, v in TRACKS.items()}


HARD = _support(3.5e8, 150.0, 1.6e8)


# --------------------------------------------------------------------------- element
def test_element_stiffness_is_friedman_kosmatka_closed_form():
    EI, kGA, m, rhoI = R.beam_properties(UIC60, "vertical")
    L = 0.05
    K, _ = R.timoshenko_element_matrices(EI, kGA, m, rhoI, L)
    p = 12 * EI / (kGA * L * L)
    Kc = EI / (L ** 3 * (1 + p)) * np.array(
        [[12, 6 * L, -12, 6 * L], [6 * L, (4 + p) * L * L, -6 * L, (2 - p) * L * L],
         [-12, -6 * L, 12, -6 * L], [6 * L, (2 - p) * L * L, -6 * L, (4 + p) * L * L]])
    assert np.allclose(K, Kc, rtol=1e-12, atol=1e-12 * np.abs(Kc).max())


def test_element_mass_euler_limit_is_classical_consistent_mass():
    EI, _, m, _ = R.beam_properties(UIC60, "vertical")
    L = 0.1
    _, M = R.timoshenko_element_matrices(EI, 1e20, m, 0.0, L)
    Mc = m * L / 420 * np.array([[156, 22 * L, 54, -13 * L], [22 * L, 4 * L * L, 13 * L, -3 * L * L],
                                 [54, 13 * L, 156, -22 * L], [-13 * L, -3 * L * L, -22 * L, 4 * L * L]])
    assert np.allclose(M, Mc, rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("direction", ["vertical", "lateral"])
def test_simply_supported_span_converges_to_closed_form(direction):
    """FE eigenvalue of a pinned-pinned span vs the Timoshenko frequency equation."""
    EI, kGA, m, rhoI = R.beam_properties(UIC60, direction)
    f_exact = R.pinned_pinned_frequency_timoshenko(UIC60, LS, direction)
    ne = R.DEFAULT_ELEMENTS_PER_BAY
    K, M = R.timoshenko_element_matrices(EI, kGA, m, rhoI, LS / ne)
    n = 2 * (ne + 1)
    KK, MM = np.zeros((n, n)), np.zeros((n, n))
    for e in range(ne):
        KK[2 * e:2 * e + 4, 2 * e:2 * e + 4] += K
        MM[2 * e:2 * e + 4, 2 * e:2 * e + 4] += M
    keep = [i for i in range(n) if i not in (0, n - 2)]
    w2 = sla.eigh(KK[np.ix_(keep, keep)], MM[np.ix_(keep, keep)], eigvals_only=True)
    # O(h^2) element (constant shear force per element): 2e-4 at 32 elements per span
    assert math.sqrt(w2[0]) / (2 * math.pi) == pytest.approx(f_exact, rel=2e-4)


# --------------------------------------------------------------------------- closed forms
def test_pinned_pinned_uic60():
    fv = R.pinned_pinned_frequency_timoshenko(UIC60, LS, "vertical")
    fl = R.pinned_pinned_frequency_timoshenko(UIC60, LS, "lateral")
    assert 900.0 < fv < 1200.0
    assert fv == pytest.approx(1067.9, abs=0.1)
    assert fl == pytest.approx(547.3, abs=0.1)
    # Euler limit equals (pi / l)^2 sqrt(EI / m) / (2 pi); shear lowers it a lot
    fe = (math.pi / LS) ** 2 * math.sqrt(UIC60.E * UIC60.I_vertical / 60.2) / (2 * math.pi)
    # (area 1e9 m^2: residual shear + rotary terms ~ 3e-12)
    euler = dataclasses.replace(UIC60, area=1e9)
    assert R.pinned_pinned_frequency_timoshenko(euler, LS) == pytest.approx(fe, rel=1e-9)
    assert fv < 0.8 * fe


def test_winkler_receptance_static_limit_and_symmetry():
    EI, k = 6.38e6, 1.6e8
    a = R.winkler_receptance(EI, 60.2, k, [0.0, 100.0], foundation_damping=1e5)
    assert a[0].real == pytest.approx(1.0 / R.winkler_static_stiffness(EI, k), rel=1e-12)
    assert R.winkler_static_stiffness(EI, k) == pytest.approx(8 * EI * (k / (4 * EI)) ** 0.75)
    assert a[1].imag < 0.0   # damping: displacement lags the force


def _winkler_support(k_per_m, c_per_m, spacing):
    """Discrete supports equivalent to a continuous Winkler foundation (rigid pad, no mass)."""
    return Support(pad_k_vertical=1e14, pad_d_vertical=0.0, pad_k_lateral=1e14,
                   pad_d_lateral=0.0, sleeper_mass=1e-9, ballast_k_vertical=k_per_m * spacing,
                   ballast_d_vertical=c_per_m * spacing, ballast_k_lateral=k_per_m * spacing,
                   ballast_d_lateral=c_per_m * spacing)


@pytest.mark.parametrize("position", ["over_sleeper", "between_sleepers"])
def test_euler_limit_on_dense_supports_matches_winkler(position):
    """FE Euler-limit rail on supports every 7.5 cm vs the infinite Winkler beam.

    Tolerance: with beta a = 0.12 (static) and k a = 0.37 (1300 Hz) the
    discreteness of the supports is a small-wavelength effect (the support
    "pinned-pinned" frequency is ~90 kHz) and the Euler limit leaves
    EI beta^2 / (kappa G A) ~ 1e-6; the mesh error of 8 elements per 7.5 cm is
    ~1e-6 as well.  We require 1e-4 (static, |alpha| and phase in rad) over
    0-1300 Hz.
    """
    k, c, a = 1.6e8, 8e4, LS / 8
    sup = _winkler_support(k, c, a)
    EI = EULER.E * EULER.I_vertical
    ks = R.static_stiffness(EULER, sup, a, position=position, elements_per_bay=8)
    assert ks == pytest.approx(R.winkler_static_stiffness(EI, k), rel=1e-4)
    f = np.linspace(0.0, 1300.0, 261)
    fe = R.receptance(EULER, sup, a, f, position=position, elements_per_bay=8, rail_loss_factor=0.0)
    cf = R.winkler_receptance(EI, 60.2, k, f, foundation_damping=c)
    assert np.max(np.abs(np.abs(fe) / np.abs(cf) - 1.0)) < 1e-4
    assert np.max(np.abs(np.angle(fe / cf))) < 1e-4


# --------------------------------------------------------------------------- convergence
@pytest.mark.parametrize("direction", ["vertical", "lateral"])
@pytest.mark.parametrize("position", ["over_sleeper", "between_sleepers"])
def test_length_independence_of_periodic_termination(direction, position):
    """Exact condensation (no explicit bays) == explicit bays + terminations, any n_bays."""
    f = np.linspace(0.0, 1300.0, 131)
    a0 = R.receptance(UIC60, HARD, LS, f, direction=direction, position=position)
    for nb in (2, 8):
        a = R.receptance(UIC60, HARD, LS, f, direction=direction, position=position,
                         n_bays=nb, elements_per_bay=R.DEFAULT_ELEMENTS_PER_BAY)
        assert np.max(np.abs(a / a0 - 1.0)) < 1e-8


def test_long_free_track_converges_to_periodic_termination():
    """A long finite track with free ends (no termination) tends to the infinite track."""
    f = np.linspace(20.0, 1300.0, 65)
    a_inf = R.receptance(UIC60, HARD, LS, f, position="between_sleepers", elements_per_bay=8)
    err = []
    for nb in (100, 200):
        a = R.receptance(UIC60, HARD, LS, f, position="between_sleepers", n_bays=nb,
                         elements_per_bay=8, ends="free")
        err.append(np.max(np.abs(np.abs(a) / np.abs(a_inf) - 1.0)))
    assert err[1] < 1e-2 and err[1] < err[0]


@pytest.mark.slow
def test_long_free_track_slow():
    f = np.linspace(1.0, 1300.0, 400)
    a_inf = R.receptance(UIC60, HARD, LS, f)
    a = R.receptance(UIC60, HARD, LS, f, n_bays=600, ends="free")
    assert np.max(np.abs(a / a_inf - 1.0)) < 1e-6


@pytest.mark.parametrize("direction", ["vertical", "lateral"])
def test_mesh_convergence_default(supports, direction):
    """Doubling elements_per_bay from the default changes |alpha| by < 1 % (0-1300 Hz)."""
    f = np.linspace(0.0, 1300.0, 2601)
    ne = R.DEFAULT_ELEMENTS_PER_BAY
    for sup in supports.values():
        for pos in ("over_sleeper", "between_sleepers"):
            a = R.receptance(UIC60, sup, LS, f, direction=direction, position=pos)
            b = R.receptance(UIC60, sup, LS, f, direction=direction, position=pos,
                             elements_per_bay=2 * ne)
            assert np.max(np.abs(np.abs(a) / np.abs(b) - 1.0)) < 1e-2


@pytest.mark.slow
def test_mesh_convergence_rate():
    f = np.linspace(0.0, 1300.0, 2601)
    a = {e: np.abs(R.receptance(UIC60, HARD, LS, f, position="between_sleepers",
                                elements_per_bay=e)) for e in (8, 16, 32, 64)}
    d = [np.max(np.abs(a[e] / a[2 * e] - 1)) for e in (8, 16, 32)]
    assert d[0] > d[1] > d[2] and d[1] / d[2] > 3.0   # ~O(h^2)


def test_speed_600_frequencies():
    f = np.linspace(0.0, 1300.0, 600)
    t = time.perf_counter()
    R.receptance(UIC60, HARD, LS, f, position="between_sleepers")
    R.receptance(UIC60, HARD, LS, f, transfer_distance=2.5)
    assert time.perf_counter() - t < 4.0


# --------------------------------------------------------------------------- physics
def test_static_stiffness_near_winkler_equivalent():
    """Euler-limit rail on the real supports ~ Winkler with k = (pad + ballast in series) / l_s.

    beta l_s = 0.95: the discreteness of the supports is a few-per-cent effect
    (Knothe & Grassie 1993); the shear flexibility of the Timoshenko rail
    (kappa = 0.4) makes the real rail softer still.
    """
    s = HARD
    kser = 1.0 / (1.0 / s.pad_k_vertical + 1.0 / s.ballast_k_vertical)
    kw = R.winkler_static_stiffness(UIC60.E * UIC60.I_vertical, kser / LS)
    k_e = {p: R.static_stiffness(EULER, s, LS, position=p) for p in ("over_sleeper", "between_sleepers")}
    k_t = {p: R.static_stiffness(UIC60, s, LS, position=p) for p in ("over_sleeper", "between_sleepers")}
    for p in k_e:
        assert k_e[p] == pytest.approx(kw, rel=0.03)
        assert k_t[p] < k_e[p]
    assert k_e["over_sleeper"] > kw > k_e["between_sleepers"]
    assert k_t["over_sleeper"] > k_t["between_sleepers"]
    a = R.receptance(UIC60, s, LS, [0.0, 0.01], rail_loss_factor=0.0)
    assert a[1].real == pytest.approx(a[0].real, rel=1e-6)


def test_undamped_track_radiates_like_slightly_damped_one():
    """Passivity / radiation condition of the Floquet termination without any damping."""
    und = dataclasses.replace(HARD, pad_d_vertical=0.0, ballast_d_vertical=0.0)
    f = np.array([50.0, 200.0, 400.0, 600.0, 1000.0, 1200.0])
    for pos in ("over_sleeper", "between_sleepers"):
        a = R.receptance(UIC60, und, LS, f, position=pos, rail_loss_factor=0.0)
        b = R.receptance(UIC60, und, LS, f, position=pos, rail_loss_factor=1e-6)
        assert np.all(a.imag <= 1e-12 * np.abs(a))      # power flows into the track
        assert np.max(np.abs(a / b - 1.0)) < 1e-4
        assert np.abs(a[1].imag) > 0.5 * np.abs(a[1])   # 200 Hz: pass band, radiation
        assert np.abs(a[0].imag) < 1e-9 * np.abs(a[0])  # 50 Hz: stop band, no radiation


def test_transfer_receptance_symmetry_and_decay():
    f = np.array([50.0, 300.0, 800.0])
    p = R.receptance(UIC60, HARD, LS, f)
    a = R.receptance(UIC60, HARD, LS, f, transfer_distance=2.5)
    b = R.receptance(UIC60, HARD, LS, f, transfer_distance=-2.5)
    z = R.receptance(UIC60, HARD, LS, f, transfer_distance=0.0, n_bays=4)
    assert np.allclose(a, b, rtol=1e-9)
    assert np.allclose(z, p, rtol=1e-8)
    assert np.all(np.abs(a) < np.abs(p))
    # between nodes: interpolation by the element shape functions is smooth
    c = R.receptance(UIC60, HARD, LS, f, transfer_distance=0.3 + 1e-4)
    d = R.receptance(UIC60, HARD, LS, f, transfer_distance=0.3)
    assert np.allclose(c, d, rtol=1e-3)


def test_find_peaks_on_single_dof_oscillator():
    """Peak of |1/(k - m w^2 + j c w)| is at f_n sqrt(1 - 2 zeta^2); prominence by definition."""
    m, k, zeta = 10.0, 4e6, 0.05
    fn = math.sqrt(k / m) / (2 * math.pi)
    c = 2 * zeta * math.sqrt(k * m)

    def h(f):
        w = 2 * np.pi * np.asarray(f)
        return 1.0 / (k - m * w ** 2 + 1j * c * w)

    f = np.geomspace(10.0, 2000.0, 500)
    fp, pr = find_peaks_resonances(f, h(f), n=3)
    assert len(fp) == 1
    f_true = fn * math.sqrt(1 - 2 * zeta ** 2)
    assert fp[0] == pytest.approx(f_true, rel=1e-3)
    p_true = abs(h(f_true)) / math.sqrt(abs(h(f_true / 1.2)) * abs(h(f_true * 1.2)))
    assert pr[0] == pytest.approx(p_true, rel=5e-3)
    # two oscillators in series: two peaks, n limits to the most prominent
    g = h(f) + 0.2 * h(f / 3.0)
    fp2, pr2 = find_peaks_resonances(f, g, n=None)
    assert len(fp2) == 2 and fp2[0] < fp2[1]
    assert len(find_peaks_resonances(f, g, n=1)[0]) == 1


@pytest.mark.parametrize("name", list(TRACKS))
@pytest.mark.parametrize("direction", ["vertical", "lateral"])
def test_three_resonances(supports, name, direction):
    sup = supports[name]
    r = R.resonances(UIC60, sup, LS, direction=direction)
    fpp0 = R.pinned_pinned_frequency_timoshenko(UIC60, LS, direction)
    for pos in ("over_sleeper", "between_sleepers"):
        f = r[pos]
        assert len(f) == 3 and all(np.isfinite(f)) and f[0] < f[1] < f[2]
        # mode shapes: rail and sleeper in phase at f_in, in anti-phase at f_anti
        kp, dp, kb, db = R.support_parameters(sup, direction)
        for fr, sign in ((f[0], 1.0), (f[1], -1.0)):
            w = 2 * math.pi * fr
            ratio = (kp + 1j * w * dp) / (kp + kb + 1j * w * (dp + db) - w * w * sup.sleeper_mass)
            assert sign * ratio.real > 0.0
    b, s = r["between_sleepers"], r["over_sleeper"]
    assert b[2] == pytest.approx(fpp0, rel=5e-3)      # nodes at the sleepers: span mode
    assert r["prominence"]["between_sleepers"][2] > 2.0
    assert r["prominence"]["over_sleeper"][2] <= 1.0
    assert r["method"]["over_sleeper"][2] == "absent" and s[2] == b[2]
    if direction == "vertical":   # Knothe & Grassie (1993) ranges; 5e8 N/m pads: up to 700 Hz
        assert 50.0 < b[0] < 300.0 and 200.0 < b[1] < 700.0 and 900.0 < b[2] < 1200.0


def test_resonance_fallback_is_reported(supports):
    r = R.resonances(UIC60, supports["soft"], LS)
    # the light sleeper between a soft pad and damped ballast: no anti-phase peak
    assert r["method"]["between_sleepers"][1].startswith("damping x")
    assert r["prominence"]["between_sleepers"][1] <= 1.0
    assert r["method"]["between_sleepers"][0] == "peak"


def test_test_tracks(supports):
    """The test tracks have the paper's static stiffnesses; ballast in a plausible range."""
    for name, (_, _, k) in TRACKS.items():
        assert _mean_static(supports[name]) == pytest.approx(k, rel=1e-8)
        assert 2e7 < supports[name].ballast_k_vertical < 5e8


def test_peak_prominence_and_zero_frequency():
    f = np.linspace(0.0, 1000.0, 201)
    a = 1.0 / (1.0 + 1j * f / 100.0)           # no peak, log-log slope -> -1
    fp, pr = find_peaks_resonances(f, a)
    assert len(fp) == 0 and len(pr) == 0
    assert peak_prominence(f, a, 500.0) == pytest.approx(1.0, abs=0.01)
    v = peak_prominence(f, a, [300.0, 600.0])
    assert v.shape == (2,) and np.all(np.abs(v - 1.0) < 0.02)


# --------------------------------------------------------------------------- bad input
@pytest.mark.parametrize("kwargs", [
    dict(direction="up"), dict(position="on_rail"), dict(n_bays=3), dict(n_bays=-2),
    dict(elements_per_bay=5), dict(elements_per_bay=2.0), dict(transfer_distance=float("nan")),
    dict(transfer_distance=10.0, n_bays=4), dict(rail_loss_factor=-0.1), dict(ends="open"),
])
def test_bad_keywords(kwargs):
    with pytest.raises(ParameterError):
        R.receptance(UIC60, HARD, LS, [100.0], **kwargs)


def test_bad_arguments():
    with pytest.raises(ParameterError):
        R.receptance(UIC60, HARD, -0.6, [100.0])
    with pytest.raises(ParameterError):
        R.receptance(UIC60, HARD, LS, [-1.0])
    with pytest.raises(ParameterError):
        R.receptance(UIC60, HARD, LS, "100")
    with pytest.raises(ParameterError):
        R.receptance(HARD, UIC60, LS, [100.0])
    with pytest.raises(ParameterError):
        R.receptance(dataclasses.replace(UIC60, E=-1.0), HARD, LS, [100.0])
    with pytest.raises(ParameterError):
        R.receptance(UIC60, dataclasses.replace(HARD, ballast_d_vertical=-1.0), LS, [100.0])
    with pytest.raises(ParameterError):
        R.winkler_receptance(6e6, 60.0, 0.0, [1.0])
    with pytest.raises(ParameterError):
        find_peaks_resonances([1.0, 3.0, 2.0], [1.0, 2.0, 1.0])
    with pytest.raises(ParameterError):
        find_peaks_resonances([1.0, 2.0, 3.0], [1.0, 2.0])
    with pytest.raises(ParameterError):
        peak_prominence([1.0, 2.0, 3.0], [1.0, 2.0, 1.0], -1.0)
    with pytest.raises(ParameterError):
        R.resonances(UIC60, HARD, LS, direction="roll")
