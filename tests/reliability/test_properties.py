"""Invariants of the model as property tests (hypothesis): left/right symmetry on
straight track, mirrored curve -> mirrored response, zero unbalance removes the
Omega lines, FRF independent of the order of the frequencies asked, energy balance
on short linear runs."""

import dataclasses
import math

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import bogietrack as bt

FAST = settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
BASIS = 300.0

freq_lists = st.lists(st.floats(1.0, BASIS, allow_nan=False, allow_infinity=False), min_size=1, max_size=12,
                      unique=True)


@FAST
@given(freqs=freq_lists, data=st.data())
def test_frf_unchanged_by_the_order_of_the_frequencies(small_system, freqs, data):
    perm = data.draw(st.permutations(range(len(freqs))))
    f = np.array(freqs)
    a = small_system.frf(f, basis_f_max=BASIS)
    b = small_system.frf(f[list(perm)], basis_f_max=BASIS)
    for k in a.receptance:
        np.testing.assert_array_equal(a.receptance[k][list(perm)], b.receptance[k])
    np.testing.assert_array_equal(a.contact_force_per_roughness[list(perm)], b.contact_force_per_roughness)


@FAST
@given(freqs=freq_lists, ws=st.sampled_from(["ws1", "ws2"]))
def test_frf_left_right_symmetric(small_system, freqs, ws):
    """The wheelset and the track are symmetric: exciting the left wheel gives the
    right wheel's driving-point receptances (up to the eigen-solver's rounding)."""
    left = small_system.frf(freqs, wheel=f"{ws}/left", basis_f_max=BASIS)
    right = small_system.frf(freqs, wheel=f"{ws}/right", basis_f_max=BASIS)
    for k in left.receptance:
        np.testing.assert_allclose(left.receptance[k], right.receptance[k], rtol=1e-8, atol=0)


switches = st.fixed_dictionaries({"hertz": st.sampled_from(["nonlinear", "linear"]),
                                  "creep": st.sampled_from(["nonlinear", "linear", "none"]),
                                  "parametric": st.booleans(), "unbalance": st.booleans()})


@settings(max_examples=4, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(opts=switches)
def test_left_right_symmetry_on_straight_track(small_system, opts):
    """Left and right wheels equal to integration accuracy on straight track: their difference
    stays within 1e-8 of the scale plus twice the integration error of the run itself, measured
    against the same run at rtol 1e-9 (with the lateral subsystem and creep the wheel centres sit
    nearly still, so the integration error, not the scale, sets what "equal" can mean)."""
    res = small_system.simulate(0.02, basis_f_max=BASIS, **opts)
    tight = small_system.simulate(0.02, basis_f_max=BASIS, run={"rtol": 1e-9}, **opts)
    assert res.success and tight.success, res.message
    scale = res.info["static_wheel_load_n"]
    err_q = float(np.abs(res.Q - tight.Q).max())
    err_u = float(np.abs(res.u - tight.u).max())
    for left, right in ((0, 1), (2, 3)):
        np.testing.assert_allclose(res.Q[left], res.Q[right], rtol=0, atol=1e-8 * scale + 2 * err_q)
        np.testing.assert_allclose(res.u[left], res.u[right], rtol=0,
                                   atol=1e-8 * np.abs(res.u).max() + 2 * err_u)
        # and the tight run is symmetric to its own (smaller) accuracy
        np.testing.assert_allclose(tight.Q[left], tight.Q[right], rtol=0, atol=1e-8 * scale + 2 * err_q)


@settings(max_examples=3, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(radius=st.floats(1000.0, 8000.0), cant=st.floats(0.0, 0.1))
def test_mirrored_curve_gives_mirrored_response(small_system, radius, cant):
    """R0 -> -R0 swaps left and right.  The model's curving terms (longitudinal
    creepage zeta a / 2R0, load transfer) are mirrored; the lateral subsystem (3.6)
    is not in the time simulation yet, so only the vertical/longitudinal response
    is compared."""
    left = small_system.simulate(0.02, basis_f_max=BASIS, curve_radius=radius, cant=cant)
    right = small_system.simulate(0.02, basis_f_max=BASIS, curve_radius=-radius, cant=cant)
    assert left.success and right.success
    scale = left.info["static_wheel_load_n"]
    for a, b in ((0, 1), (1, 0), (2, 3), (3, 2)):
        np.testing.assert_allclose(left.Q[a], right.Q[b], rtol=0, atol=1e-8 * scale)
        np.testing.assert_allclose(left.Fx[a], right.Fx[b], rtol=0, atol=1e-8 * max(np.abs(left.Fx).max(), 1.0))
    assert np.abs(left.Q[0] - left.Q[1]).max() > 1e-3 * scale  # the curve does load one side


def _omega_line(res):
    """Amplitude (N) of the contact force of ws1/right at the spin frequency Omega / 2 pi
    and its first harmonic, over a whole number of turns at the end of the run."""
    Om = res.info["Omega_rad_per_s"]
    period = 2 * math.pi / Om
    t, q = res.t, res.Q[1]
    m = t >= t[-1] - 2 * period
    tt, qq = t[m], q[m] - q[m].mean()
    return max(abs(2 * np.mean(qq * np.exp(-1j * h * Om * tt))) for h in (1, 2))


_ZERO = {}


def _zero_unbalance_system(small_system):
    """The same bogie with every eccentricity 0 (built once)."""
    if not _ZERO:
        bogie, ws = small_system.bogie, small_system.bogie.wheelset
        zero = dataclasses.replace(bogie, wheelset=dataclasses.replace(ws, rings=tuple(
            dataclasses.replace(r, eccentricity=0.0) for r in ws.rings)))
        _ZERO["s"] = bt.System(zero, small_system.track)
    return _ZERO["s"]


@settings(max_examples=3, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(hertz=st.sampled_from(["nonlinear", "linear"]), creep=st.sampled_from(["nonlinear", "linear", "none"]))
def test_zero_unbalance_removes_the_omega_lines(small_system, hertz, creep):
    s0 = _zero_unbalance_system(small_system)
    kw = dict(basis_f_max=BASIS, parametric=False, hertz=hertz, creep=creep)
    with_unb = small_system.simulate(0.15, **kw)
    without = s0.simulate(0.15, **kw)
    off = s0.simulate(0.15, unbalance=False, **kw)
    line = _omega_line(with_unb)
    assert line > 10.0                      # the unbalance gives an Omega line of tens of N
    assert _omega_line(without) < 1e-6 * line
    np.testing.assert_allclose(without.Q, off.Q, rtol=0, atol=1e-9 * without.info["static_wheel_load_n"])


@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(amp=st.floats(1e2, 5e4), freq=st.floats(5.0, 250.0),
       ref=st.sampled_from(["frame/z", "ws1/u@wheel1", "ws2/w@wheel0", "ws1/u@box0"]))
def test_energy_balance_on_short_linear_runs(small_system, amp, freq, ref):
    """Linear Hertz spring and creep, no parametric track, no unbalance: the modal
    equations are r'' + C r' + K r = F(t) with C = C + G (gyroscopic G skew);
    input power - dissipated power = rate of change of E = |r'|^2/2 + r.K r/2."""
    import scipy.integrate

    # the vertical-longitudinal-torsional system (lateral=False): with the lateral subsystem the
    # cone's spin adds constant creep forces that this bookkeeping does not hold
    sim = small_system.simulation(basis_f_max=BASIS, hertz="linear", creep="linear", parametric=False,
                                  unbalance=False, lateral=False,
                                  force=lambda t: {ref: amp * math.sin(2 * math.pi * freq * t)})
    N = sim.N
    phi = small_system.modal_model(BASIS).shape(ref)
    C = sim.C_lin
    K = sim.Kd

    def aug(t, y):
        dy = sim.rhs(t, y[:2 * N])
        rd = y[N:2 * N]
        return np.concatenate([dy, [rd @ phi * amp * math.sin(2 * math.pi * freq * t), rd @ C @ rd]])

    y0 = np.zeros(2 * N + 2)
    sol = scipy.integrate.solve_ivp(aug, (0.0, 0.03), y0, method="DOP853", rtol=1e-11, atol=1e-16)
    assert sol.success
    r, rd = sol.y[:N, -1], sol.y[N:2 * N, -1]
    energy = 0.5 * rd @ rd + 0.5 * r @ (K * r)
    w_in, w_diss = sol.y[-2, -1], sol.y[-1, -1]
    assert w_diss >= 0.0
    assert energy > 0.0
    assert abs(energy - (w_in - w_diss)) <= 1e-8 * max(abs(w_in), energy)
