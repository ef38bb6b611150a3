"""Excitations as inputs: corrugation and polygonal wheels against the frequency-domain
solution of the modal model, the random roughness against its input PSD.

Independent checks: the time integration (nonlinear Hertz at a small amplitude)
is compared with the linear frequency-domain solution R = D(omega)^-1 h of the
same modal model (and, for one excited wheel, with |Q/r| of bogietrack's FRF);
the random profile sampled through the callable in time is compared with its
one-sided PSD by Welch's method, the bound being the spread over seeds.
"""

import math

import numpy as np
import pytest
import scipy.signal

import bogietrack as bt
from bogietrack.analysis import (Corrugation, RandomRoughness, RoughnessInput, WheelPolygon, frf,
                                 roughness_input, third_octave_psd)

V0 = 60.0


@pytest.fixture(scope="module")
def system(bogie, hard):
    return bt.System(bogie, hard, v0=V0)


@pytest.fixture(scope="module")
def modal(system):
    return system.modal_model(400.0)


def _run(system, modal, rough, w, t_end=0.04):
    """Simulate from the linear steady state of the roughness; return (sim, res, Q phasors)."""
    # the FRF (3.14) is that of the vertical-longitudinal-torsional model: no lateral subsystem
    sim = system.simulation(basis_f_max=400.0, roughness=rough, creep="linear", parametric=False,
                            unbalance=False, lateral=False)     # the vertical FRF's system
    # phasors of the four roughness inputs: h_i(t) = Re(H_i e^{j w t}), from two samples
    t1 = math.pi / (2 * w)
    H = rough(0.0) - 1j * rough(t1)
    R = np.linalg.solve(modal.dynamic_matrix(w), -sim.k_c * (H @ sim.Erel))
    Qhat = sim.k_c * (sim.Erel @ R + H)
    y0 = np.concatenate([R.real, (1j * w * R).real])
    res = sim.run(t_end, y0=y0, rtol=1e-8, n_out=int(t_end * 20000) + 1)
    assert res.success
    return sim, res, Qhat


def _amplitude(t, x, w):
    A = np.column_stack([np.cos(w * t), np.sin(w * t), np.ones_like(t)])
    c = np.linalg.lstsq(A, x, rcond=None)[0]
    return math.hypot(c[0], c[1])


def _dominant_hz(t, x):
    y = (x - x.mean()) * np.hanning(x.size)
    S = np.abs(np.fft.rfft(y))
    return np.fft.rfftfreq(x.size, t[1] - t[0])[np.argmax(S)]


def test_corrugation_line_and_amplitude_match_frequency_domain(system, modal):
    """lambda = 0.5 m at 60 m/s: a line at 120 Hz on both right wheels, amplitude as predicted."""
    lam, a = 0.5, 2e-6
    rough = roughness_input(system, [Corrugation(lam, a, rail="right")])
    w = 2 * math.pi * V0 / lam
    assert rough.lines_hz() == [pytest.approx(V0 / lam)]
    sim, res, Qhat = _run(system, modal, rough, w)
    for k in (1, 3):
        assert abs(_dominant_hz(res.t, res.Q[k]) - V0 / lam) <= 1.0 / res.t[-1]
        assert _amplitude(res.t, res.Q[k], w) == pytest.approx(abs(Qhat[k]), rel=0.02)
    # the left wheels see only the coupling through the axles: a smaller, but present, line
    assert 0 < _amplitude(res.t, res.Q[0], w) < 0.5 * abs(Qhat[1])
    # the trailing wheelset meets the corrugation 2b/v0 later
    lag = 2 * system.bogie.frame.half_wheelbase / V0
    assert rough(0.3)[3] == pytest.approx(rough(0.3 - lag)[1], abs=1e-15)


def test_polygon_matches_frf_contact_force_per_roughness(system, modal):
    """A 3rd-order polygon on ws1/right: Q amplitude = |Q/r| of the FRF (no residual) x amplitude."""
    n, a = 3, 1e-6
    rough = roughness_input(system, [WheelPolygon(n, a, phase=0.3, wheel="ws1/right")])
    f = n * system.Omega / (2 * math.pi)
    w = 2 * math.pi * f
    sim, res, Qhat = _run(system, modal, rough, w, t_end=0.06)
    ref = frf(modal, freqs=[f], wheel="ws1/right", residual=False).contact_force_per_roughness[0]
    assert abs(Qhat[1]) == pytest.approx(ref * a, rel=1e-9)         # the phasor solution is the FRF
    assert _amplitude(res.t, res.Q[1], w) == pytest.approx(ref * a, rel=0.02)
    assert np.all(rough(np.linspace(0, 0.1, 50))[[0, 2, 3]] == 0.0)


def _band_ratios(seed, bands):
    sp = RandomRoughness("iso3095", seed=seed, rail="right", wavelength_min=0.05, wavelength_max=0.4)
    rough = RoughnessInput([sp], V0, V0 / 0.46, 1.25)
    fs = 8000.0
    t = np.arange(int(sp.length / V0 * fs)) / fs
    h = rough(t)[1]
    f, P = scipy.signal.welch(h, fs=fs, nperseg=1024)           # one-sided PSD in time (m^2/Hz)
    out = []
    for lo, hi in bands:
        m = (f >= lo) & (f < hi)
        nn = np.linspace(lo / V0, hi / V0, 2001)                  # expected: S_t(f) = S_x(f/v0)/v0
        expect = np.trapezoid(sp.psd(nn), nn)
        out.append(np.sum(P[m]) * (f[1] - f[0]) / expect)
    return np.array(out)


def test_random_roughness_reproduces_its_psd():
    """ISO 3095 limit spectrum, 0.063-0.25 m bands: the band power of h(t) sampled through the
    callable equals the input PSD's, within 3.5 standard errors over 8 seeds."""
    lam = np.array([0.25, 0.2, 0.16, 0.125, 0.1, 0.08, 0.063])
    bands = [(V0 / c * 2 ** (-1 / 6), V0 / c * 2 ** (1 / 6)) for c in lam]
    r = np.array([_band_ratios(s, bands) for s in range(8)])       # (seeds, bands)
    mean, se = r.mean(axis=0), r.std(axis=0, ddof=1) / math.sqrt(r.shape[0])
    assert np.all(np.abs(mean - 1.0) < 3.5 * se + 1e-12), (mean, se)
    assert np.all(se < 0.1)                                       # the estimate is informative
    # seeds differ, a seed repeats
    a, b = (RandomRoughness(seed=s, wavelength_min=0.05).profiles()[1] for s in (1, 2))
    assert not np.allclose(a, b)
    assert np.array_equal(a, RandomRoughness(seed=1, wavelength_min=0.05).profiles()[1])


def test_third_octave_levels_to_psd():
    """A band's mean square from the PSD equals (1 um)^2 10^(L/10) of its level."""
    n, S = third_octave_psd({0.1: 0.0})
    assert S[0] * n[0] * (2 ** (1 / 6) - 2 ** (-1 / 6)) == pytest.approx(1e-12)
    sp = RandomRoughness({"spatial_frequency_per_m": [1.0, 100.0], "psd_m3": [1e-9, 1e-13]})
    assert sp.psd([10.0])[0] == pytest.approx(1e-11)


def test_description_round_trip(system):
    ex = [Corrugation(0.3, 5e-6), WheelPolygon(5, 2e-6, wheel="all"),
          RandomRoughness(seed=3, wavelength_min=0.06)]
    r1 = roughness_input(system, ex)
    r2 = RoughnessInput.from_dict(r1.to_dict())
    t = np.linspace(0.0, 0.2, 101)
    assert np.array_equal(r1(t), r2(t))


@pytest.mark.parametrize("make,name", [
    (lambda: Corrugation(-0.1, 1e-6), "wavelength"), (lambda: Corrugation(0.1, 1e-6, rail="top"), "rail"),
    (lambda: WheelPolygon(0, 1e-6), "order"), (lambda: WheelPolygon(3, 1e-6, wheel="ws3/left"), "wheel"),
    (lambda: RandomRoughness("nope"), "spectrum"), (lambda: RandomRoughness(seed=-1), "seed"),
    (lambda: RandomRoughness(wavelength_min=0.3, wavelength_max=0.2), "wavelength_min")])
def test_bad_input(make, name):
    with pytest.raises(bt.ParameterError, match=name):
        make()


def test_frequency_beyond_model_range(system):
    with pytest.raises(bt.ParameterError, match="wavelength"):
        roughness_input(system, [Corrugation(0.01, 1e-6)])          # 6 kHz at 60 m/s
    with pytest.raises(bt.ParameterError, match="wavelength_min"):
        roughness_input(system, [RandomRoughness()])                 # down to 3 mm
