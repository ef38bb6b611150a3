"""Modal equations (3.13) (linear part) and the FRF (3.14)-(3.17), Fig. 8.

Independent checks: the direct frequency response of a finite-element model of
the same damped, gyroscopic system (bogietrack.fem.FESystemFRF: Hermite beam
wheelsets, linear torsion elements, no modes), the literal 2N real system
(3.16), power balance, reciprocity and the paper's statements on Fig. 8.
"""

import math

import numpy as np
import pytest

import bogietrack as bt
from bogietrack.verification import FESystemFRF
from bogietrack.analysis import ModalModel, creep_damping_coefficient
from bogietrack.numerics import ModeData

BOGIE = bt.presets.bogie("25ANa")
HARD = bt.presets.track("hard")
PAIR = {"ws1/u@wheel1": 1.0, "track/z3R_1": -1.0}
OUTS = [{"ws1/u@wheel1": 1.0}, {"track/z3R_1": 1.0}, PAIR, {"ws1/w@wheel1": 1.0},
        {"ws1/theta@wheel1": 1.0}, {"ws2/u@wheel0": 1.0}, {"frame/z": 1.0}]
FREQS = np.concatenate([[2.0, 10.0], np.linspace(30.0, 1300.0, 36)])


@pytest.fixture(scope="module")
def modal():
    return ModalModel(BOGIE, HARD, basis_f_max=2000.0)


@pytest.fixture(scope="module")
def fe_response():
    return FESystemFRF(BOGIE, HARD, h_max=0.05).receptance(FREQS, PAIR, OUTS)


def test_modal_matrices_orthogonal_identity(modal):
    """M_0 = I and K_0 = diag(omega_m^2) of the APPENDIX, from the eigenfunction products."""
    md = ModeData(modal.bending_assembly)
    P = modal.Phi_b[:, :20]
    w = modal.omega_m[:20]
    M = np.array([[md.products(P[:, a], w[a], P[:, b], w[b])[0] for b in range(20)]
                  for a in range(20)]).real
    K = np.array([[md.products(P[:, a], w[a], P[:, b], w[b])[1] for b in range(20)]
                  for a in range(20)]).real
    assert np.max(np.abs(M - np.eye(20))) < 1e-8
    assert np.max(np.abs(K - np.diag(w ** 2))) < 1e-8 * np.max(w ** 2)
    # damping symmetric PSD, gyroscopic skew
    assert np.allclose(modal.C, modal.C.T, rtol=1e-12, atol=0)
    assert np.min(np.linalg.eigvalsh(modal.C)) > -1e-9 * np.max(np.abs(modal.C))
    assert np.allclose(modal.G, -modal.G.T, rtol=1e-12, atol=0)
    assert np.max(np.abs(modal.G)) > 0


def test_basis_counts(modal):
    """Basis below 2000 Hz: every bending mode of the assembly (W-W count) and torsion incl. rigid."""
    asm = modal.bending_assembly
    assert modal.n_bending == asm.count(2 * math.pi * 2000.0)
    assert modal.n_bending == 69
    nt = modal.torsion_assembly.count(2 * math.pi * 2000.0)   # includes the rigid rotation
    assert modal.n_torsion == 2 * nt
    assert np.allclose(modal.omega_m[modal.n_bending + 1:modal.n_bending + 4] / (2 * math.pi),
                       [79.02, 364.55, 439.68], atol=0.01)
    assert modal.omega_m[modal.n_bending] == 0.0


def test_modal_frf_matches_independent_fe(modal, fe_response):
    """Modal series (3.14)-(3.16) with the static residual vs the direct FE response, 0-1300 Hz."""
    X = modal.receptance(FREQS, PAIR, OUTS)
    for k, o in enumerate(OUTS[:3]):
        X[k] += modal.static_residual(PAIR, o)
    err = np.abs(X - fe_response) / np.abs(fe_response)
    assert np.max(err) < 1e-2, np.max(err, axis=1)


def test_fe_frf_converges_to_modal(modal):
    """Halving the FE element length reduces the FE-modal difference (FE discretisation error)."""
    f = np.array([50.0, 140.0, 450.0, 900.0])
    out = {"ws1/u@wheel1": 1.0}
    X = modal.receptance(f, PAIR, out) + modal.static_residual(PAIR, out)
    e = [np.max(np.abs(FESystemFRF(BOGIE, HARD, h_max=h).receptance(f, PAIR, out) - X) / np.abs(X))
         for h in (0.2, 0.1)]
    assert e[1] < 0.5 * e[0]


def test_paper_basis_1300_hz_is_not_enough(fe_response):
    """The paper's 0-1300 Hz basis misses the rail-on-pad modes at 1.34-1.78 kHz (docs/model.md)."""
    m13 = ModalModel(BOGIE, HARD, basis_f_max=1300.0)
    X = m13.receptance(FREQS, PAIR, OUTS[:3])
    err = np.abs(X - fe_response[:3]) / np.abs(fe_response[:3])
    assert m13.n_bending == 53
    assert np.max(err) > 0.5


def test_complex_form_equals_real_system_3_16(modal):
    """(3.16): the 2N real equations for C_i, S_i give the same response as the complex form."""
    h = modal.combination(PAIR, "force")
    N = modal.N
    D = modal.C + modal.G
    for f in (37.0, 126.0, 800.0):
        w = 2 * math.pi * f
        A = modal.K - w * w * modal.M
        H = np.block([[A, w * D], [-w * D, A]])
        CS = np.linalg.solve(H, np.concatenate([h, np.zeros(N)]))
        R = np.linalg.solve(modal.dynamic_matrix(w), h)
        assert np.allclose(CS[:N] - 1j * CS[N:], R, rtol=1e-10, atol=1e-14 * np.abs(R).max())


def test_power_balance(modal):
    """Input power of the harmonic force = power dissipated by C_0 (C_g does no work)."""
    h = modal.combination(PAIR, "force")
    for f in (20.0, 70.0, 450.0):
        w = 2 * math.pi * f
        R = np.linalg.solve(modal.dynamic_matrix(w), h)
        p_in = 0.5 * np.real(np.conj(1j * w * R) @ h)
        p_d = 0.5 * w * w * np.real(np.conj(R) @ modal.C @ R)
        assert p_in > 0
        assert p_in == pytest.approx(p_d, rel=1e-9)


def test_reciprocity_with_spin_reversal():
    """alpha_ab(Omega) = alpha_ba(-Omega); at Omega = 0 the receptance matrix is symmetric."""
    a, b = {"ws1/u@wheel1": 1.0}, {"ws1/w@wheel0": 1.0}
    f = [45.0, 123.0, 300.0]
    mp = ModalModel(BOGIE, HARD, basis_f_max=600.0, Omega=150.0)
    mn = ModalModel(BOGIE, HARD, basis_f_max=600.0, Omega=-150.0)
    ab = mp.receptance(f, a, b)
    ba = mn.receptance(f, b, a)
    assert np.allclose(ab, ba, rtol=1e-9, atol=0)
    # u (vertical) and w (longitudinal) couple only through the gyroscopic couples: the
    # cross receptance is odd in Omega, alpha_ab(Omega) = -alpha_ba(Omega), and not small
    assert np.allclose(ab, -mp.receptance(f, b, a), rtol=1e-9, atol=0)
    assert np.min(np.abs(ab) / np.abs(mp.receptance(f, a, a))) > 1e-3


def test_creep_damping_scales_with_speed_and_couples_torsion():
    """F_11 = G a b C11 / v0; without creep the torsion does not answer a vertical force."""
    c1 = creep_damping_coefficient(BOGIE, HARD, 30.0)
    c2 = creep_damping_coefficient(BOGIE, HARD, 60.0)
    assert c1 == pytest.approx(2 * c2, rel=1e-12)
    h = bt.contact.hertz(BOGIE.static_wheel_load, BOGIE.wheel.radius, HARD.rail.head_radius,
                         HARD.rail.E, HARD.rail.nu)
    c11 = bt.contact.kalker_coefficients(h.a / h.b, HARD.rail.nu)[0]
    assert c2 == pytest.approx(HARD.rail.G * h.a * h.b * c11 / 60.0, rel=1e-12)
    m0 = ModalModel(BOGIE, HARD, basis_f_max=300.0, creep=False)
    th = m0.receptance([100.0], PAIR, {"ws1/theta@wheel1": 1.0})
    assert np.all(th == 0)


def test_fig8_statements():
    """Sec. 4.2: all resonance peaks of the wheel in 0-250 Hz; soft track main peak ~48 Hz."""
    res = {n: bt.System(BOGIE, bt.presets.track(n)).frf(np.arange(1.0, 1301.0, 2.0), basis_f_max=2000.0)
           for n in ("soft", "hard", "very_hard")}
    for n, r in res.items():
        assert r.peaks_hz["wheel"] and max(r.peaks_hz["wheel"]) <= 250.0, (n, r.peaks_hz)
    soft = res["soft"]
    main = soft.freqs[np.argmax(np.abs(soft.receptance["wheel"]))]
    assert main == pytest.approx(48.0, abs=3.0)  # the issue-10 bar, 48 +/- 3 Hz (was 5 %)


def test_fig8_similar_above_155_hz():
    """Sec. 4.2: above 155 Hz the three FRFs are "quite similar": within a factor 2 (median)."""
    res = {n: bt.System(BOGIE, bt.presets.track(n)).frf(np.arange(1.0, 1301.0, 2.0), basis_f_max=2000.0)
           for n in ("soft", "hard", "very_hard")}
    sel = res["soft"].freqs > 155.0
    mags = np.array([np.abs(r.receptance["wheel"][sel]) for r in res.values()])
    assert np.median(mags.max(axis=0) / mags.min(axis=0)) < 2.0


def test_frf_result_save_plot(tmp_path):
    r = bt.System(BOGIE, HARD).frf(np.linspace(5.0, 300.0, 30), basis_f_max=400.0, formula="paper")
    assert r.paper_sum is not None and r.paper_sum.shape == (30,)
    p = r.save(tmp_path / "frf.json")
    assert p.exists()
    r.save(tmp_path / "frf.npz")
    fig = r.plot(tmp_path / "frf.png", output="contact_force")
    assert (tmp_path / "frf.png").exists() and fig is not None


@pytest.mark.parametrize("kwargs,name", [
    ({"freqs": [-1.0]}, "freqs"), ({"freqs": [np.nan]}, "freqs"),
    ({"wheel": "ws3/wheel0"}, "wheel"), ({"formula": "x"}, "formula")])
def test_frf_bad_input(kwargs, name):
    with pytest.raises(bt.ParameterError, match=name):
        bt.System(BOGIE, HARD).frf(basis_f_max=200.0, **kwargs)


def test_modal_bad_input():
    with pytest.raises(bt.ParameterError, match="f_max"):
        ModalModel(BOGIE, HARD, basis_f_max=-5.0)
    with pytest.raises(bt.ParameterError, match="v0"):
        ModalModel(BOGIE, HARD, v0=0.0)
    m = ModalModel(BOGIE, HARD, basis_f_max=200.0)
    with pytest.raises(bt.ParameterError, match="ref"):
        m.shape("nonsense")
    with pytest.raises(bt.ParameterError, match="force"):
        m.receptance([10.0], {}, {"frame/z": 1.0})


def test_cli_frf_json(capsys):
    import json

    from bogietrack.cli import main

    assert main(["frf", "--track", "hard", "--fmax", "300", "--df", "2", "--basis-fmax", "600",
                 "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["track"] == "hard" and d["wheel"] == "ws1/right"
    assert set(d["peaks_hz"]) == {"wheel", "rail", "relative", "contact_force"}
    assert d["info"]["n_bending_modes"] == 37 and d["info"]["residual"] is True
    assert main(["frf", "--wheel", "ws9/wheel0", "--json"]) == 2
    assert "wheel" in capsys.readouterr().err
