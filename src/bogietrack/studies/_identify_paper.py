"""Identification of the unpublished track parameters against the paper's forced response.

The vertical cushions (masses, stiffness and damping over and between the sleepers) and
``k_cy`` are searched jointly against the Fig. 8 statements (:data:`FIG8_TARGETS`), the Q
amplitudes of Sec. 4.3 and, on the hard track, the Sec. 4.1 mode counts, inside documented
ranges (:data:`RANGES`, docs/model.md).  The static stiffness holds by construction (``k1``
follows from it), so does the pinned-pinned frequency (``k3`` from ``m3`` and ``f_pp``).  The
cheap objectives are the FRF from the exact dynamic stiffness (:class:`DirectFRF`, no modes)
and a linear Q estimate (:func:`q_estimate`); :class:`bogietrack.analysis.ModalModel` and the
simulations (:func:`simulation_checks`) confirm them.  Command: ``python
scripts/identify_paper.py``; slow test ``tests/test_identify_paper.py::
test_identification_reproduces_presets``.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..bogie import BogieModel
from ..numerics import Assembly, peak_indices
from ..analysis import RAIL_UNDER, creep_damping_coefficient, discrete_damping
from ..defaults import PAPER_SPIN
from .._validation import ParameterError
from ..params import Bogie, Track
from ..track import TrackModel

__all__ = ["FIG8_FREQS", "FIG8_OUTPUT", "SIM_CASES", "CONTRAST_RANGE", "PARAMS", "fig8_checks", "fig8_curves", "fig8_penalty", "main_peaks_penalty", "soft_main_peaks", "mode_count_penalty", "pinned_pinned_in_range", "q_penalty", "parameter_bounds", "band_distance", "cushion_third_frequency", "unpack_parameters", "refined_peaks", "DirectFRF", "RANGES", "FIG8_TARGETS", "FIG8_V0", "vertical_cushions",
           "track_from_vector", "identify_fig8", "identify", "q_estimate", "modes_checks",
           "exact_pinned_pinned", "simulation_checks", "IDENTIFIED_TAG"]

#: Start of the ``source`` text of every track number ``scripts/identify_paper.py``
#: writes (identified to the paper's Fig. 8 and Figs. 9-10).
IDENTIFIED_TAG = ("[ID] python scripts/identify_paper.py (src/bogietrack/studies/_identify_paper.py), "
                  "fitted to the paper's Fig. 8 statements and Figs. 9-10 amplitudes")

#: Speed of the Fig. 8 FRF (m/s): the paper's reference speed of Sec. 4.1
#: (Omega = 120.8 rad/s, 200 km/h); the FRF is computed before the speeds of
#: Sec. 4.3 are chosen from its peaks, so one speed serves all three tracks.
FIG8_V0 = 55.6

#: Frequency grid of the cheap FRF objective (Hz): 2 Hz steps to 300 Hz (peak
#: positions refined by a parabola through the three samples), then 30
#: logarithmic points to 1300 Hz for the statements above 155 / 250 Hz.
FIG8_FREQS = np.concatenate([np.arange(2.0, 300.0, 2.0), np.geomspace(300.0, 1300.0, 30)])

#: Output of Fig. 8: the wheel receptance (index 0 of :meth:`DirectFRF.receptance`).
#: The relative (contact) receptance is ruled out by the paper's "all peaks in
#: 0-250 Hz": it carries the rail-on-pad and pinned-pinned resonances of the
#: track at 0.3-1.2 kHz (docs/model.md).
FIG8_OUTPUT = 0

#: The paper's statements on Fig. 8 (Sec. 4.2) as numbers (Hz).
FIG8_TARGETS = {
    "soft_peaks": ((45.0, 51.0), (92.0, 102.0)),
    # "in the frequency range 20-100 Hz ... two resonance peaks": the window of the
    # soft curve's two largest peaks, its top widened to the 97 Hz peak's tolerance
    "soft_main_window": (20.0, 102.0),
    "hard_main": (121.0, 131.0),
    "hard_local": (79.0, 86.0),
    "very_hard_main": (107.0, 117.0),
    "soft_above_band": (20.0, 100.0),
    "soft_above_exception": (78.0, 87.0),
    "hard_above_bands": ((2.0, 20.0), (100.0, 155.0)),
    "similar_above": 155.0,
    "similar_factor": 1.5,
    "no_peak_above": 250.0,
}

#: Documented ranges of the mean vertical cushion per track (``m1, k1, d1`` both rails,
#: the others per rail; N_eff = 3 rail seats per wheel load); sources in docs/model.md.
RANGES = {
    "m1": {"soft": (90.0, 3600.0), "hard": (290.0, 4200.0), "very_hard": (300.0, 4200.0)},
    "m2": {t: (6.0, 150.0) for t in ("soft", "hard", "very_hard")},
    "m3": {t: (6.0, 110.0) for t in ("soft", "hard", "very_hard")},
    "k2": {"soft": (5e7, 4.5e8), "hard": (3e8, 3e9), "very_hard": (3e8, 3e9)},
    "f_pp": {t: (900.0, 1200.0) for t in ("soft", "hard", "very_hard")},
    "d1": {t: (6e4, 5.8e5) for t in ("soft", "hard", "very_hard")},
    "d2": {t: (1.5e4, 2.25e5) for t in ("soft", "hard", "very_hard")},
    "d3": {t: (1.5e3, 1.1e5) for t in ("soft", "hard", "very_hard")},
    "k_cy": {t: (2.4e6, 3.9e7) for t in ("soft", "hard", "very_hard")},
}
#: The identified cushion parameters, in the order of the vector of
#: :func:`unpack_parameters` and :func:`track_from_vector` (keys of :data:`RANGES`).
PARAMS = ("m1", "m2", "m3", "k2", "f_pp", "d1", "d2", "d3", "k_cy")


class DirectFRF:
    """FRF of the bogie on the mean track from the exact dynamic stiffness (no modes).

    Bending assembly (3.4), (3.5) at ``Omega = v0/r0`` and both torsion assemblies, joined
    by the linearised creep ``F_11 (w' + r_0 theta')``, discrete and mean track dampers.
    With ``voigt=False`` (the identification stages 1-5 of ``scripts/identify_paper.py``,
    as shipped) the axle's Voigt damping is left out; with ``voigt=True`` the axle members
    carry it exactly, ``EI (1 + j omega e)`` and ``GJ (1 + j omega tau)`` of (3.1), with the
    bearing damping ``D_1`` of (3.2)_3, as the modal model has them.  Against the modal FRF
    (2000 Hz basis with residual, ``tests/test_identify_paper.py``): without the Voigt
    damping in both, within 0.1 % at every frequency to 1300 Hz (hard track); with it in
    both, within 0.07 % at every frequency and 4e-5 in the third-octave means above 155 Hz
    (all three tracks).  Leaving it out moves those means by up to 27 %.

    Parameters
    ----------
    bogie : Bogie
    track : Track
    v0 : float
        Train speed (m/s).
    voigt : bool
        Include the axle's Voigt damping and the bearing damping.
    """

    def __init__(self, bogie: Bogie, track: Track, v0: float = FIG8_V0, voigt: bool = False):
        self.bogie, self.track, self.v0, self.voigt = bogie, track, v0, bool(voigt)
        self.bm = bm = BogieModel(bogie, track)
        Om = v0 / bogie.wheel.radius
        comps = None
        if self.voigt:
            comps = (bm.wheelset.bending(Om, voigt=True), bm.wheelset.bending(Om, voigt=True))
        self.asm = asm = bm.bending_assembly(Om, components=comps)
        self.tas = Assembly({"ws": bm.wheelset.torsion(voigt=self.voigt)})
        nb, nt = asm.ndof, self.tas.ndof
        self.nb, self.nt, self.N = nb, nt, nb + 2 * nt
        tm = TrackModel(track, half_wheelbase=bogie.frame.half_wheelbase, v0=v0)
        C = np.zeros((self.N, self.N))
        C[:nb, :nb] = discrete_damping(asm, bm.wheelset, bogie, tm)
        c11 = creep_damping_coefficient(bogie, track, v0)
        r0 = bogie.wheel.radius
        for k, ws in enumerate(("ws1", "ws2")):
            for lab in ("wheel0", "wheel1"):
                e = np.zeros(self.N)
                e[asm.dof_index(f"{ws}/w@{lab}")] = 1.0
                e[nb + k * nt + self.tas.dof_index(f"ws/theta@{lab}")] = r0
                C += c11 * np.outer(e, e)
        self.C = C

    def _dynamic(self, omega):
        """Dynamic stiffness of the whole system at ``omega`` (rad/s; negative: the conjugate)."""
        nb, nt = self.nb, self.nt
        D = 1j * omega * self.C.astype(complex)
        D[:nb, :nb] += self.asm.dynamic_stiffness(omega)
        if omega == 0.0:  # torsion at rest: the free rotation, decoupled from the track at DC
            D[nb:, nb:] += np.eye(2 * nt)
            return D
        Dt = self.tas.dynamic_stiffness(omega)
        D[nb:nb + nt, nb:nb + nt] += Dt
        D[nb + nt:, nb + nt:] += Dt
        return D

    def _solve(self, omega, force):
        return np.linalg.solve(self._dynamic(omega), force)

    def _q_of(self, x):
        """Contact force phasors k_C (u - z_3) of the four wheels (ws1 left, ws1 right, ws2 ...)."""
        from ..bogie import hertz_stiffness

        kc = hertz_stiffness(self.bogie, self.track)
        out = []
        for w in ("ws1/wheel0", "ws1/wheel1", "ws2/wheel0", "ws2/wheel1"):
            ws, lab = w.split("/")
            out.append(kc * (x[self.asm.dof_index(f"{ws}/u@{lab}")] - x[self.asm.dof_index(RAIL_UNDER[w])]))
        return np.array(out)

    def _sleeper_passing(self):
        """What both sleeper-passing estimates need (cached): the vertical track DOFs in the
        assembly, the changes ``dM, dD, dK`` of each cushion from between to over the sleeper
        (the matrices are affine in the weights of (2.2)), the static track deflection under
        the wheel loads on the mean track, the sleeper frequency and the cushions' shifts."""
        if getattr(self, "_sp", None) is None:
            from ..track import DOF_NAMES, sleeper_phase_shift

            tr, bogie = self.track, self.bogie
            tm = TrackModel(tr, half_wheelbase=bogie.frame.half_wheelbase, v0=self.v0)
            iv = tm.vertical_indices()
            ix = np.ix_(iv, iv)
            A0, A1, A2 = tm.assemble(0.0, 0.0), tm.assemble(1.0, 0.0), tm.assemble(0.0, 1.0)
            names = [DOF_NAMES[i] for i in iv]
            Q0 = float(bogie.static_wheel_load)
            f0 = np.zeros(len(iv))
            for w in RAIL_UNDER.values():
                f0[names.index(w.split("/")[1])] += Q0
            self._sp = {
                "gi": np.array([self.asm.dof_index(f"track/{n}") for n in names]),
                "dA": [[(A[i] - A0[i])[ix] for i in range(3)] for A in (A1, A2)],
                "zs": np.linalg.solve(tm.mean_matrices()[2][ix], f0), "Q0": Q0,
                "w0": 2 * math.pi * self.v0 / tr.sleeper_spacing,
                "dts": sleeper_phase_shift(bogie.frame.half_wheelbase, tr.sleeper_spacing, self.v0)}
        return self._sp

    def sleeper_line(self):
        """Linear estimate of the contact-force line at ``v0/l_s`` from the sleeper passing.

        First harmonic of (2.2), ``lambda_l - 1/2 = (1/2) cos x_l + ...``, acting as
        ``-dK_l z_static`` (the static wheel loads on the varying track, as in
        :class:`bogietrack.analysis.Simulation`), with the phase of cushion ``l``
        from ``Delta t_l``.  No parametric modulation of the response itself.

        Returns
        -------
        ndarray (4,)
            ``|Q_w| / Q_0`` per wheel.
        """
        sp = self._sleeper_passing()
        F = np.zeros(self.N, complex)
        for (_, _, dK), dt in zip(sp["dA"], sp["dts"]):
            F[sp["gi"]] += -0.5 * (dK @ sp["zs"]) * np.exp(-1j * sp["w0"] * dt)
        return np.abs(self._q_of(self._solve(sp["w0"], F))) / sp["Q0"]

    def sleeper_harmonics(self, harmonics=2):
        """Steady periodic contact forces of the sleeper passing by harmonic balance.

        The vertical track of the simulation, ``p(t) = p_b + lambda_l(t) (p_s - p_b)`` of
        (2.2) in every mass, damper and spring of cushion ``l``, acts on the static wheel
        loads *and* on the response: with ``z = z_s + sum_k Z_k e^{j k w t}`` (``w`` =
        ``2 pi v0 / l_s``, ``|k| <= harmonics``) the balance of each harmonic couples
        ``Z_k`` to ``Z_{k-m}`` through the Fourier coefficients ``c_m`` of
        ``lambda_l - 1/2`` (taken from :func:`bogietrack.track.passing_weight`: ``c_0 = 1/8``,
        the mean of (2.2) is 5/8, not the 1/2 of the mean track; ``c_{+-1} = 1/4``,
        ``c_{+-2} = -1/16``).  Linearised Hertz spring and creep, no unbalance, no lateral
        subsystem: it equals the vertical simulation with linear contact
        (``tests/test_identify_paper.py``), where :meth:`sleeper_line`, the first
        harmonic on the mean track alone, is off by about 6 %.

        Parameters
        ----------
        harmonics : int
            Highest harmonic of ``v0/l_s`` kept (1-6).

        Returns
        -------
        ndarray (harmonics + 1, 4)
            Per harmonic ``k`` the amplitude of the line of ``Q_w / Q_0`` (``k = 0``: the
            change of the mean), wheels ws1 left, ws1 right, ws2 left, ws2 right.
        """
        from ..track import passing_weight

        if isinstance(harmonics, bool) or not isinstance(harmonics, (int, np.integer)) or not 1 <= harmonics <= 6:
            raise ParameterError("harmonics", harmonics, "an integer in 1..6")
        H = int(harmonics)
        sp = self._sleeper_passing()
        gi, dA, zs, w0, dts = sp["gi"], sp["dA"], sp["zs"], sp["w0"], sp["dts"]
        x = np.arange(64) / 64.0
        cm = np.fft.fft(passing_weight(x, 1.0, 1.0) - 0.5) / 64.0   # c_m e^{j m 2 pi x}
        coef = {m: cm[m % 64] for m in range(-2 * H, 2 * H + 1) if abs(cm[m % 64]) > 1e-12}
        ks = list(range(-H, H + 1))
        N, n = self.N, len(ks)
        S = np.zeros((n * N, n * N), complex)
        F = np.zeros(n * N, complex)
        for a, k in enumerate(ks):
            S[a * N:(a + 1) * N, a * N:(a + 1) * N] = self._dynamic(k * w0)
            for m, c in coef.items():
                b = a - m
                if 0 <= b < n:
                    om = ks[b] * w0
                    for l, (dM, dD, dK) in enumerate(dA):
                        S[np.ix_(a * N + gi, b * N + gi)] += (c * np.exp(-1j * m * w0 * dts[l])
                                                              * (dK + 1j * om * dD - om * om * dM))
            if k in coef:
                for l, (_, _, dK) in enumerate(dA):
                    F[a * N + gi] -= coef[k] * np.exp(-1j * k * w0 * dts[l]) * (dK @ zs)
        Z = np.linalg.solve(S, F)
        out = np.empty((H + 1, 4))
        for k in range(H + 1):
            a = ks.index(k)
            q = np.abs(self._q_of(Z[a * N:(a + 1) * N])) / sp["Q0"]
            out[k] = q if k == 0 else 2.0 * q
        return out

    def unbalance_line(self):
        """Linear contact-force line at ``Omega`` from the static unbalances, ``|Q_w| / Q_0``.

        Rotating forces ``(-j, 1) m eps Omega^2 e^{j Delta}`` on ``(u, w)`` of every
        ring, wheelset 2 shifted by ``unbalance_phase_offset`` (as the simulation).
        """
        bogie = self.bogie
        Om = self.v0 / bogie.wheel.radius
        F = np.zeros(self.N, complex)
        for l, name in enumerate(("ws1", "ws2")):
            for k, r in enumerate(bogie.wheelset.rings):
                if r.eccentricity == 0.0:
                    continue
                lab = f"n{self.bm.wheelset.ring_nodes[k]}"
                ph = r.unbalance_phase + (bogie.unbalance_phase_offset if l else 0.0)
                a = r.mass * r.eccentricity * Om ** 2 * np.exp(1j * ph)
                F[self.asm.dof_index(f"{name}/u@{lab}")] += -1j * a
                F[self.asm.dof_index(f"{name}/w@{lab}")] += a
        x = self._solve(Om, F)
        self._unbalance_x = x
        return np.abs(self._q_of(x)) / float(bogie.static_wheel_load)

    def unbalance_torque(self):
        """Linear axle-torque line at ``Omega`` between each wheel and its brake disk (N m).

        The torque of the torsion member containing the mid-point between wheel and
        disk, ``GJ (theta_b - theta_a) / L`` (quasi-static inside the member: the
        member's own torsion frequencies are above 3 kHz).

        Returns
        -------
        ndarray (4,)
            ws1 left, ws1 right, ws2 left, ws2 right.
        """
        if not hasattr(self, "_unbalance_x"):
            self.unbalance_line()
        x, ws = self._unbalance_x, self.bm.wheelset
        rings = self.bogie.wheelset.rings
        pos = [r.position for r in rings]
        out = []
        for k in range(2):
            o = self.nb + k * self.nt
            for i, r in enumerate(rings):
                if r.kind != "wheel":
                    continue
                nb_ = i + 1 if i + 1 < len(rings) and rings[i + 1].kind == "disk" else i - 1
                y = 0.5 * (pos[i] + pos[nb_])
                m = int(ws.locate(y)[1][0])
                mem = ws.members[m]
                ta = x[o + self.tas.dof_index(f"ws/theta@n{m}")]
                tb = x[o + self.tas.dof_index(f"ws/theta@n{m + 1}")]
                out.append(abs(mem.GJ * (tb - ta) / mem.L))
        return np.array(out)

    def receptance(self, freqs, wheel="ws1/wheel1"):
        """Wheel, rail and relative receptance (m/N, complex, shape (3, n)) under the force pair.

        Parameters
        ----------
        freqs : array_like
            Frequencies (Hz), > 0.
        wheel : str
            Excited wheel.
        """
        iu = self.asm.dof_index("{}/u@{}".format(*wheel.split("/")))
        ir = self.asm.dof_index(RAIL_UNDER[wheel])
        f = np.zeros(self.N)
        f[iu], f[ir] = 1.0, -1.0
        out = np.empty((3, len(freqs)), complex)
        for k, fk in enumerate(np.asarray(freqs, float)):
            x = self._solve(2 * math.pi * fk, f)
            out[:, k] = x[iu], x[ir], x[iu] - x[ir]
        return out


def cushion_third_frequency(m1, m2, m3, k1, k2, k3):
    """Third natural frequency (Hz) of a vertical cushion (symmetric modes, (2.1)).

    Parameters
    ----------
    m1, m2, m3 : float
        Masses (kg).
    k1, k2, k3 : float
        Stiffnesses (N/m).

    Returns
    -------
    float
    """
    import scipy.linalg

    M = np.diag([m1, 2 * m2, 2 * m3])
    K = np.array([[k1 + 2 * k2, -2 * k2, 0.0], [-2 * k2, 2 * k2 + 2 * k3, -2 * k3],
                  [0.0, -2 * k3, 2 * k3]])
    return float(np.sqrt(scipy.linalg.eigh(K, M, eigvals_only=True)[2]) / (2 * math.pi))


def exact_pinned_pinned(ks, p):
    """``k3`` (and ``k1``) that put the mean cushion's third natural frequency at ``f_pp``.

    The search uses ``k3 = m3 (2 pi f_pp)^2`` (body 2 at rest in the pinned-pinned
    mode); with light rail masses over the support body 2 moves against body 3 and
    the cushion's third frequency lies above ``f_pp``.  This final step solves
    ``k3`` for the exact third frequency (``k1`` again from the static stiffness).

    Parameters
    ----------
    ks, p : float, dict
        Static stiffness (N/m) and search parameters.

    Returns
    -------
    dict
        ``p`` with ``k3`` set (used by :func:`vertical_cushions`), or ``None``.
    """
    from scipy.optimize import brentq

    def f3(k3):
        inv = 1.0 / ks - 1.0 / p["k2"] - 1.0 / k3
        if inv <= 0:
            return -1.0
        return cushion_third_frequency(p["m1"], p["m2"], p["m3"], 2.0 / inv, p["k2"], k3) - p["f_pp"]

    hi = p["m3"] * (2 * math.pi * p["f_pp"]) ** 2
    room = 1.0 / ks - 1.0 / p["k2"] - 0.05 / ks  # k1 finite (as vertical_cushions requires)
    if room <= 0:
        return None
    lo = (1.0 / room) * (1 + 1e-9)
    if lo >= hi or f3(hi) < 0 or f3(lo) > 0:
        return None
    q = dict(p)
    q["k3"] = brentq(f3, lo, hi, xtol=1e-6 * hi, rtol=1e-12)
    return q


def pinned_pinned_in_range(track, band=(900.0, 1200.0)):
    """Whether both vertical cushions have their third natural frequency in ``band``.

    Parameters
    ----------
    track : Track
    band : (float, float)
        Frequency band (Hz).

    Returns
    -------
    bool
    """
    c = track.cushion
    for v in (c.vertical_over_sleeper, c.vertical_between_sleepers):
        f3 = cushion_third_frequency(v.m1, v.m2, v.m3, v.k1, v.k2, v.k3)
        if not band[0] <= f3 <= band[1]:
            return False
    return True


def vertical_cushions(ks, p, contrast=0.0):
    """Over-sleeper and between-sleepers vertical cushions from the search parameters.

    Parameters
    ----------
    ks : float
        The paper's static track stiffness (N/m); ``k1`` follows from it.
    p : dict
        ``m1, m2, m3, k2, f_pp, d1, d2, d3`` of the mean cushion (``k_cy`` ignored).
    contrast : float
        Stiffness contrast ``c``: ``k_s = k (1 + c)``, ``k_b = k (1 - c)`` for
        ``k1, k2, k3``, so that the mean (2.2) cushion is unchanged.

    Returns
    -------
    (dict, dict) or None
        Over-sleeper and between-sleepers ``VerticalCushion`` fields, ``None``
        when the static stiffness cannot be reached (``k1 <= 0``).
    """
    k3 = p["k3"] if "k3" in p else p["m3"] * (2 * math.pi * p["f_pp"]) ** 2
    inv = 1.0 / ks - 1.0 / p["k2"] - 1.0 / k3
    if inv <= 0.05 / ks:
        return None
    mean = dict(m1=p["m1"], m2=p["m2"], m3=p["m3"], k1=2.0 / inv, k2=p["k2"], k3=k3,
                d1=p["d1"], d2=p["d2"], d3=p["d3"])
    over, between = dict(mean), dict(mean)
    for k in ("k1", "k2", "k3"):
        over[k], between[k] = mean[k] * (1 + contrast), mean[k] * (1 - contrast)
    return over, between


def track_from_vector(base: Track, p, contrast=0.0):
    """A copy of ``base`` with the vertical cushions and ``k_cy`` of the search parameters.

    Parameters
    ----------
    base : Track
    p : dict
        Search parameters (:data:`PARAMS`, optionally ``k3``).
    contrast : float
        Over/between stiffness contrast (:func:`vertical_cushions`).

    Returns
    -------
    Track or None
        ``None`` when ``p`` is not admissible.
    """
    vc = vertical_cushions(base.nominal_static_stiffness, p, contrast)
    if vc is None:
        return None
    c = base.cushion
    cush = dataclasses.replace(
        c, vertical_over_sleeper=dataclasses.replace(c.vertical_over_sleeper, **vc[0]),
        vertical_between_sleepers=dataclasses.replace(c.vertical_between_sleepers, **vc[1]))
    coup = dataclasses.replace(base.coupling, k_cy=float(p["k_cy"]))
    return dataclasses.replace(base, cushion=cush, coupling=coup)


def fig8_curves(bogie, tracks, freqs=FIG8_FREQS, v0=FIG8_V0, output=FIG8_OUTPUT, voigt=False):
    """``|alpha|`` of the Fig. 8 output for each track.

    Parameters
    ----------
    bogie : Bogie
    tracks : dict
        ``{name: Track}``.
    freqs : numpy.ndarray
        Frequencies (Hz).
    v0 : float
        Speed (m/s).
    output : int
        Output row of :class:`DirectFRF` (0: the wheel).
    voigt : bool
        With the axle's Voigt damping (:class:`DirectFRF`).

    Returns
    -------
    dict
        ``{name: array}``.
    """
    return {n: np.abs(DirectFRF(bogie, t, v0, voigt=voigt).receptance(freqs)[output])
            for n, t in tracks.items()}


def refined_peaks(freqs, y, prominence=0.02):
    """Local maxima of a sampled FRF magnitude, positions refined by a parabola.

    Parameters
    ----------
    freqs : numpy.ndarray
        Frequencies (Hz).
    y : numpy.ndarray
        Magnitudes at ``freqs``.
    prominence : float
        Minimum prominence relative to ``max(y)`` (:func:`bogietrack.numerics.peak_indices`).

    Returns
    -------
    f_peaks, heights : numpy.ndarray
    """
    idx = peak_indices(y, rel_prominence=prominence)
    pf = freqs[idx].astype(float)
    for j, i in enumerate(idx):
        if 0 < i < len(y) - 1 and abs((freqs[i + 1] - freqs[i]) - (freqs[i] - freqs[i - 1])) < 1e-9:
            a, b, c = np.log(y[i - 1:i + 2])
            den = a - 2 * b + c
            if den < 0:
                pf[j] = freqs[i] + 0.5 * (a - c) / den * (freqs[i + 1] - freqs[i])
    return pf, y[idx]


def third_octave_bands(f_lo=155.0, f_hi=1300.0):
    """Third-octave bands (lower, upper edge) from the first centre above ``f_lo``."""
    centres = 1000.0 * 2.0 ** (np.arange(-30, 11) / 3.0)
    out = []
    for c in centres:
        lo, hi = c * 2 ** (-1 / 6), c * 2 ** (1 / 6)
        if lo >= f_lo and hi <= f_hi:
            out.append((float(lo), float(hi)))
    return out


def band_means(freqs, y, f_lo=FIG8_TARGETS["similar_above"], f_hi=1300.0):
    """Band-averaged magnitude of an FRF in the third-octave bands of ``[f_lo, f_hi]``.

    The measure of the Fig. 8 statement "above 155 Hz the three curves within a factor
    1.5 of each other": the mean of the samples ``lo <= f < hi`` of each band.

    Parameters
    ----------
    freqs : numpy.ndarray
        Frequencies (Hz).
    y : numpy.ndarray
        ``|alpha|`` at ``freqs``.
    f_lo, f_hi : float
        The bands lie inside ``[f_lo, f_hi]`` (Hz).

    Returns
    -------
    bands : list of (float, float)
        Band edges (Hz).
    means : numpy.ndarray
        Mean of ``y`` in each band, NaN where no sample falls in it.
    """
    bands = third_octave_bands(f_lo, f_hi)
    means = []
    for lo, hi in bands:
        s = (freqs >= lo) & (freqs < hi)
        means.append(float(np.mean(y[s])) if np.any(s) else float("nan"))
    return bands, np.array(means)


def peak_height_above(freqs, y, f_above=FIG8_TARGETS["no_peak_above"]):
    """The largest peak of an FRF above ``f_above`` relative to its largest value.

    The measure of the Fig. 8 statement "no resonance peak above 250 Hz": the
    largest local maximum above ``f_above``, or the value at ``f_above`` where the
    curve still rises there, over the curve's maximum.

    Parameters
    ----------
    freqs : numpy.ndarray
        Frequencies (Hz).
    y : numpy.ndarray
        ``|alpha|`` at ``freqs``.
    f_above : float
        Lower edge (Hz).

    Returns
    -------
    float
    """
    a = freqs > f_above
    _, py = refined_peaks(freqs[a], y[a], prominence=0.0) if np.sum(a) > 3 else ([], [])
    return float(max(list(py) + [y[a][0]]) / y.max())


def fig8_checks(freqs, curves):
    """The Fig. 8 statements measured on three curves.

    Parameters
    ----------
    freqs : numpy.ndarray
        Frequencies (Hz).
    curves : dict
        ``{"soft", "hard", "very_hard": |alpha| at freqs}``.

    Returns
    -------
    dict
        Each statement with its measured value and whether it holds.
    """
    T = FIG8_TARGETS
    out = {}
    sel = (freqs >= 20.0) & (freqs <= 300.0)
    for n, y in curves.items():
        pf, py = refined_peaks(freqs[sel], y[sel])
        i = int(np.argmax(py)) if len(py) else 0
        out[n] = {"main_hz": float(pf[i]) if len(pf) else float("nan"), "main_height": float(y[sel].max()),
                  "peaks_hz": [float(a) for a in pf], "peak_rel_heights": [float(b / y.max()) for b in py]}
    s, h, v = curves["soft"], curves["hard"], curves["very_hard"]
    sp = out["soft"]["peaks_hz"]
    out["ok_soft_peaks"] = all(any(lo <= f <= hi for f in sp) for lo, hi in T["soft_peaks"])
    two = soft_main_peaks(freqs, s)
    out["soft"]["main_two_hz"] = two
    out["ok_soft_two_main_peaks"] = len(two) == 2 and all(
        lo <= f <= hi for f, (lo, hi) in zip(two, T["soft_peaks"]))
    out["ok_hard_main"] = T["hard_main"][0] <= out["hard"]["main_hz"] <= T["hard_main"][1]
    out["ok_hard_local"] = any(T["hard_local"][0] <= f <= T["hard_local"][1] for f in out["hard"]["peaks_hz"])
    out["ok_very_hard_main"] = T["very_hard_main"][0] <= out["very_hard"]["main_hz"] <= T["very_hard_main"][1]
    hs = [out[n]["main_height"] for n in ("hard", "very_hard", "soft")]
    out["heights_hard_vh_soft"] = hs
    out["ok_heights"] = hs[0] > hs[1] > hs[2]
    lo, hi = T["soft_above_band"]
    ex = T["soft_above_exception"]
    b = (freqs >= lo) & (freqs <= hi) & ~((freqs >= ex[0]) & (freqs <= ex[1]))
    out["soft_above_fraction"] = float(np.mean(s[b] >= np.maximum(h[b], v[b])))
    out["ok_soft_above"] = out["soft_above_fraction"] == 1.0
    b = np.zeros_like(freqs, bool)
    for lo, hi in T["hard_above_bands"]:
        b |= (freqs >= lo) & (freqs <= hi)
    out["hard_above_fraction"] = float(np.mean(np.minimum(h[b], v[b]) >= s[b]))
    out["ok_hard_above"] = out["hard_above_fraction"] == 1.0
    ratios = []
    for m in zip(*(band_means(freqs, c)[1] for c in (s, h, v))):
        if all(np.isfinite(m)):
            ratios.append(max(m) / min(m))
    out["band_ratio_max_above_155"] = float(max(ratios)) if ratios else float("nan")
    out["ok_similar_above"] = bool(ratios) and max(ratios) <= T["similar_factor"]
    hi_peak = max(peak_height_above(freqs, y) for y in curves.values())
    out["max_rel_height_above_250"] = hi_peak
    out["ok_no_peak_above_250"] = hi_peak <= 0.5
    out["n_ok"] = int(sum(bool(v) for k, v in out.items() if k.startswith("ok_")))
    return out


def band_distance(x, lo, hi):
    """Distance of ``x`` from the band ``[lo, hi]`` (0 inside).

    Parameters
    ----------
    x, lo, hi : float

    Returns
    -------
    float
    """
    return 0.0 if lo <= x <= hi else min(abs(x - lo), abs(x - hi))


def fig8_penalty(freqs, curves, breakdown=False):
    """Scalar penalty of the Fig. 8 statements (0 when all hold with margin).

    Parameters
    ----------
    freqs : numpy.ndarray
        Frequencies (Hz).
    curves : dict
        As for :func:`fig8_checks`.
    breakdown : bool
        Return a dict of the terms instead.

    Returns
    -------
    float or dict
    """
    T = FIG8_TARGETS
    terms = {}
    info = {n: _curve_peaks(freqs, y) for n, y in curves.items()}
    for n in ("soft", "hard", "very_hard"):
        terms.update(_peak_terms(n, info[n][0], info[n][2]))
    hh, hv, hs = info["hard"][3], info["very_hard"][3], info["soft"][3]
    margin = math.log(1.1)
    terms["heights"] = 3 * max(0.0, margin - math.log(hh / hv)) + 3 * max(0.0, margin - math.log(hv / hs))
    s, h, v = curves["soft"], curves["hard"], curves["very_hard"]
    lo, hi = T["soft_above_band"]
    ex = T["soft_above_exception"]
    b = (freqs >= lo) & (freqs <= hi) & ~((freqs >= ex[0]) & (freqs <= ex[1]))
    terms["soft_above"] = 3 * float(np.mean(np.maximum(0.0, np.log(np.maximum(h[b], v[b]) * 1.05 / s[b]))))
    b = np.zeros_like(freqs, bool)
    for lo, hi in T["hard_above_bands"]:
        b |= (freqs >= lo) & (freqs <= hi)
    terms["hard_above"] = 3 * float(np.mean(np.maximum(0.0, np.log(s[b] * 1.05 / np.minimum(h[b], v[b])))))
    terms["similar_above"] = 0.0
    for m in zip(*(band_means(freqs, c)[1] for c in (s, h, v))):
        terms["similar_above"] += max(0.0, math.log(max(m) / min(m)) - math.log(0.95 * T["similar_factor"]))
    a = freqs > T["no_peak_above"]
    terms["no_peak_above"] = sum(3 * max(0.0, float(y[a].max() / y.max()) - 0.45) for y in curves.values())
    return terms if breakdown else float(sum(terms.values()))


def _curve_peaks(freqs, y):
    """Peaks of one Fig. 8 curve in 20-300 Hz: positions, heights, the largest one's
    position and the curve's maximum there."""
    sel = (freqs >= 20.0) & (freqs <= 300.0)
    pf, py = refined_peaks(freqs[sel], y[sel])
    fm = float(pf[np.argmax(py)]) if len(pf) else float(freqs[sel][np.argmax(y[sel])])
    return pf, py, fm, float(y[sel].max())


def _peak_terms(name, pf, fm):
    """The terms of :func:`fig8_penalty` that place one track's peaks (``pf``; the largest
    at ``fm``), in 5 Hz units: soft a peak in each band, hard its largest and a local one,
    very hard its largest."""
    T = FIG8_TARGETS

    def near(lo, hi):
        return min((band_distance(f, lo, hi) for f in pf), default=50.0) / 5.0

    if name == "soft":
        return {f"soft_peak_{j}": near(lo, hi) for j, (lo, hi) in enumerate(T["soft_peaks"])}
    if name == "hard":
        return {"hard_main": band_distance(fm, *T["hard_main"]) / 5.0, "hard_local": near(*T["hard_local"])}
    if name == "very_hard":
        return {"very_hard_main": band_distance(fm, *T["very_hard_main"]) / 5.0}
    raise ParameterError("name", name, "one of 'soft', 'hard', 'very_hard'")


def soft_main_peaks(freqs, y):
    """The soft curve's two largest peaks in the paper's 20-100 Hz range (Hz, ascending).

    Sec. 4.2: "in this frequency range [20-100 Hz] the frequency response function
    for the bogie-"soft" track system is characterized by two resonance peaks
    corresponding to the frequencies 48 and 97 Hz" -- read as its two largest peaks
    there (window :data:`FIG8_TARGETS` ``soft_main_window``).

    Parameters
    ----------
    freqs : numpy.ndarray
        Frequencies (Hz).
    y : numpy.ndarray
        ``|alpha|`` of the soft track at ``freqs``.

    Returns
    -------
    list of float
        Up to two frequencies, ascending.
    """
    lo, hi = FIG8_TARGETS["soft_main_window"]
    sel = (freqs >= lo) & (freqs <= 300.0)
    pf, py = refined_peaks(freqs[sel], y[sel])
    keep = pf <= hi
    pf, py = pf[keep], py[keep]
    return sorted(float(f) for f in pf[np.argsort(py)[::-1][:2]])


def main_peaks_penalty(name, freqs, y):
    """Distance (in 5 Hz units) of one track's largest peaks from the paper's (0 when met).

    soft: its two largest peaks in 20-100 Hz (:func:`soft_main_peaks`) against
    48 +/- 3 and 97 +/- 5 Hz; hard: its largest peak against 126 +/- 5 Hz and a peak
    at 82.5 +/- 3.5 Hz; very hard: its largest peak against 112 +/- 5 Hz
    (:data:`FIG8_TARGETS`; the last two as in :func:`fig8_penalty`).

    Parameters
    ----------
    name : str
        ``"soft"``, ``"hard"`` or ``"very_hard"``.
    freqs : numpy.ndarray
        Frequencies (Hz).
    y : numpy.ndarray
        ``|alpha|`` of that track at ``freqs``.

    Returns
    -------
    float
    """
    if name == "soft":
        pk = soft_main_peaks(freqs, y)
        if len(pk) < 2:
            return 10.0
        return sum(band_distance(f, *band) for f, band in zip(pk, FIG8_TARGETS["soft_peaks"])) / 5.0
    pf, _, fm, _ = _curve_peaks(freqs, y)
    return float(sum(_peak_terms(name, pf, fm).values()))


def _clip(x, lo, hi):
    eps = 1e-9 * (hi - lo)
    return min(max(x, lo + eps), hi - eps)


def unpack_parameters(z, name):
    """The searched parameters from their log vector.

    Parameters
    ----------
    z : sequence of float
        Logarithms of :data:`PARAMS`.
    name : str
        Track name.

    Returns
    -------
    dict
    """
    return {k: float(math.exp(zi)) for k, zi in zip(PARAMS, z)}


def parameter_bounds(name):
    """Log bounds of the searched parameters of one track.

    Parameters
    ----------
    name : str
        Track name.

    Returns
    -------
    list of (float, float)
    """
    return [(math.log(RANGES[k][name][0]), math.log(RANGES[k][name][1])) for k in PARAMS]


def identify_fig8(bogie, tracks, names=("hard", "very_hard", "soft"), sweeps=2, maxiter=12,
                  popsize=6, seed=1, freqs=FIG8_FREQS, v0=FIG8_V0, starts=None, log=None):
    """Block-coordinate search of the mean vertical cushions against :func:`fig8_penalty`.

    Each track in turn is searched with :func:`scipy.optimize.differential_evolution`
    (log parameters inside :data:`RANGES`, fixed seed: deterministic) while the
    other two curves are held.

    Parameters
    ----------
    bogie : Bogie
    tracks : dict
        ``{name: Track}`` starting tracks (their cushions give the held curves).
    names : sequence of str
        Order of the blocks.
    sweeps, maxiter, popsize, seed : int
        Search effort; ``freqs``, ``v0``: FRF grid and speed; ``log``: progress callable.
    starts : dict, optional
        ``{name: parameter dict}`` to seed the population.
    log : callable, optional
        Called with a progress message after each generation.

    Returns
    -------
    params : dict
        ``{name: parameter dict}``.
    history : list
        Penalty after each block.
    """
    from scipy.optimize import differential_evolution

    tracks = dict(tracks)
    params = dict(starts or {})
    curves = fig8_curves(bogie, tracks, freqs, v0)
    history = []
    for sweep in range(sweeps):
        for n in names:
            base = tracks[n]

            def cost(z, n=n, base=base):
                p = unpack_parameters(z, n)
                tr = track_from_vector(base, p)
                if tr is None:
                    return 1e3
                c = dict(curves)
                c[n] = np.abs(DirectFRF(bogie, tr, v0).receptance(freqs)[FIG8_OUTPUT])
                return fig8_penalty(freqs, c)

            x0 = None
            if n in params:
                x0 = [_clip(math.log(params[n][k]), lo, hi) for k, (lo, hi) in zip(PARAMS, parameter_bounds(n))]
            def cb(xk, convergence=None, n=n):
                if log is not None:
                    log(f"sweep {sweep} {n}: best {cost(xk):.4f}")

            res = differential_evolution(cost, parameter_bounds(n), maxiter=maxiter, popsize=popsize,
                                         seed=seed + sweep, x0=x0, polish=False, tol=1e-6,
                                         init="sobol", callback=cb)
            params[n] = unpack_parameters(res.x, n)
            tracks[n] = track_from_vector(base, params[n])
            curves[n] = np.abs(DirectFRF(bogie, tracks[n], v0).receptance(freqs)[FIG8_OUTPUT])
            history.append((sweep, n, float(res.fun)))
    return params, history


#: The simulated cases of Sec. 4.3 (track, v0 in m/s) and the paper's numbers:
#: Q amplitude / static of the right wheels of wheelsets 1 and 2, torque amplitude (N m).
SIM_CASES = {
    "soft": {"v0": 58.2, "Q": (0.14, None), "torque": 200.0},
    "hard": {"v0": 75.6, "Q": (0.38, 0.18), "torque": 400.0},
    "very_hard": {"v0": 67.2, "Q": (0.25, 0.20), "torque": 300.0},
}


def simulation_checks(bogie, tracks, t_end=0.6, t_from=0.3, basis_f_max=2000.0, names=None):
    """Run the simulations of Figs. 9, 10 and the very hard case and measure them.

    Amplitude = half peak-to-peak in ``[t_from, t_end]`` (after the run-in).

    Parameters
    ----------
    bogie : Bogie
    tracks : dict
        ``{name: Track}``.
    t_end, t_from : float
        Run length and start of the evaluated window (s).
    basis_f_max : float
        Modal basis (Hz).
    names : sequence of str, optional
        Subset of :data:`SIM_CASES`.

    Returns
    -------
    dict
        Per track: ``Q_ratio`` (ws1 right, ws2 right), ``torque_n_m`` (largest of
        each wheelset), their dominant frequencies, the sleeper and unbalance
        frequencies.
    """
    from .._system import System

    out = {}
    for n in names or SIM_CASES:
        v0 = SIM_CASES[n]["v0"]
        res = System(bogie, tracks[n], v0=v0).simulate(t_end, basis_f_max=basis_f_max)
        s = res.summary(t_from=t_from)
        q = s["Q"]
        tq = s["torque"]
        out[n] = {
            "success": bool(res.success), "v0_m_per_s": v0,
            "sleeper_hz": v0 / tracks[n].sleeper_spacing,
            "unbalance_hz": v0 / bogie.wheel.radius / (2 * math.pi),
            "Q_ratio": [float(q["amplitude"][i] / q["mean"][i]) for i in (1, 3)],
            "Q_ratio_all": [float(q["amplitude"][i] / q["mean"][i]) for i in range(4)],
            "Q_dominant_hz": [_strongest_line(res.t, res.Q[i], t_from) for i in (1, 3)],
            "torque_n_m": [float(max(tq["amplitude"][0:2])), float(max(tq["amplitude"][2:4]))],
            "torque_dominant_hz": [_strongest_line(res.t, res.torque[i], t_from) for i in (0, 2)],
        }
    return out


def _strongest_line(t, x, t_from):
    """Frequency (Hz) of the largest line of the Hann-windowed spectrum of ``x`` after ``t_from``."""
    m = t >= t_from
    t, x = t[m], x[m]
    y = (x - x.mean()) * np.hanning(x.size)
    S = np.abs(np.fft.rfft(y))
    f = np.fft.rfftfreq(x.size, float(np.mean(np.diff(t))))
    i = int(np.argmax(S[1:])) + 1
    if 1 <= i < S.size - 1:  # parabolic refinement on the log spectrum
        a, b, c = np.log(S[i - 1:i + 2] + 1e-300)
        den = a - 2 * b + c
        if den < 0:
            return float(f[i] + 0.5 * (a - c) / den * (f[1] - f[0]))
    return float(f[i])


#: Bands of the Q amplitude / static force (right wheels of wheelsets 1, 2) from
#: the issue's reading of Sec. 4.3; ``None``: no separate bound (soft: ws1 >= ws2).
Q_BANDS = {"soft": ((0.10, 0.18), None), "hard": ((0.30, 0.46), (0.13, 0.23)),
           "very_hard": ((0.19, 0.31), (0.15, 0.25))}

#: Range of the over/between stiffness contrast c of :func:`vertical_cushions`:
#: static stiffness ratio (1 + c)/(1 - c) between 1.01 and 1.25 (reference model of
#: the discretely supported UIC60 rail: 1.02-1.19 for pads of 50-1000 MN/m, docs/model.md).
CONTRAST_RANGE = (0.005, 0.111)


def q_estimate(bogie, track, v0):
    """Linear estimate of the Q amplitude / static of the right wheels (ws1, ws2).

    Sum of the sleeper-passing line (:meth:`DirectFRF.sleeper_line`) and the
    unbalance line (:meth:`DirectFRF.unbalance_line`): the half peak-to-peak of
    two incommensurate lines is the sum of their amplitudes (docs/model.md).

    Parameters
    ----------
    bogie, track, v0 : Bogie, Track, float

    Returns
    -------
    total : ndarray (2,)
    sleeper : ndarray (2,)
    unbalance : ndarray (2,)
    """
    d = DirectFRF(bogie, track, v0)
    s = d.sleeper_line()[[1, 3]]
    u = d.unbalance_line()[[1, 3]]
    return s + u, s, u


def mode_count_penalty(bogie, track, Omega=PAPER_SPIN):
    """Cheap Sec. 4.1 proxy on the hard track from Wittrick-Williams counts (no root search).

    Parameters
    ----------
    bogie : Bogie
    track : Track
    Omega : float
        Spin (rad/s).

    Returns
    -------
    float
        0 when the counts below the paper's frequencies match.
    """
    from ..bogie import PAPER_HARD_120_8

    asm = BogieModel(bogie, track).bending_assembly(Omega)

    def N(f):
        return asm.count(2 * math.pi * f)

    f10, f11, f12 = PAPER_HARD_120_8[9:12]
    pen = 2.0 * abs(N(250.0) - 25)
    pen += 2.0 * abs(N(0.98 * f10) - 9)
    pen += 2.0 * max(0, 11 - N(1.02 * f11))
    pen += 2.0 * max(0, N(0.98 * f12) - 11)
    pen += 2.0 * max(0, 12 - N(1.02 * f12))
    return pen


def q_penalty(name, total, sleeper, unbalance, sleeper_margin=1.0):
    """Penalty of the Sec. 4.3 Q statements for one track (0 when they hold).

    Parameters
    ----------
    name : str
        Track name (``"soft"``, ``"hard"``, ``"very_hard"``).
    total : sequence of float
        Q amplitude / static of ws1, ws2.
    sleeper : sequence of float
        The sleeper-passing line's part.
    unbalance : sequence of float
        The unbalance line's part.
    sleeper_margin : float
        The sleeper-passing line must exceed ``sleeper_margin`` x the unbalance
        line (1: just exceed it; more leaves room for the difference between the
        linear estimate and the simulation).

    Returns
    -------
    float
    """
    b1, b2 = Q_BANDS[name]
    pen = band_distance(total[0], *b1) / 0.02
    if b2 is not None:
        pen += band_distance(total[1], *b2) / 0.02
    else:
        pen += max(0.0, total[1] - total[0]) / 0.01
    # the sleeper-passing line is the fundamental of Q
    pen += sum(max(0.0, sleeper_margin * u - s) for s, u in zip(sleeper, unbalance)) / 0.02
    return pen


PARAMS_Q = PARAMS + ("contrast",)


def _bounds_q(name):
    return parameter_bounds(name) + [(math.log(CONTRAST_RANGE[0]), math.log(CONTRAST_RANGE[1]))]


def _unpack_q(z):
    p = {k: float(math.exp(zi)) for k, zi in zip(PARAMS_Q, z)}
    return p


def identify(bogie, tracks, starts, names=("hard", "very_hard", "soft"), sweeps=1, maxiter=15,
             popsize=7, seed=21, freqs=None, q_weight=1.0, log=None, exact_pp=False,
             peak_weight=0.0, height_weight=0.0, sleeper_margin=1.0):
    """Joint search of the vertical cushions against Fig. 8 and the Q amplitudes of Sec. 4.3.

    Block-coordinate differential evolution (one track at a time, the other two
    Fig. 8 curves held), log parameters inside :data:`RANGES` and
    :data:`CONTRAST_RANGE`, deterministic for a given ``seed``.  Cost of a track:
    :func:`fig8_penalty` of the three curves + ``q_weight`` x :func:`q_penalty` of
    the linear Q estimate at the track's Sec. 4.3 speed + ``peak_weight`` x
    :func:`main_peaks_penalty` of the searched track + ``height_weight`` x the
    ``heights`` term of :func:`fig8_penalty` (on top of its share in the sum).

    Parameters
    ----------
    bogie : Bogie
    tracks : dict
        ``{name: Track}`` base tracks (non-vertical data are kept).
    starts : dict
        ``{name: parameter dict}`` (with ``contrast``) seeding the population and
        giving the held curves.
    names, sweeps, maxiter, popsize, seed :
        Order of the blocks and search effort.
    freqs : array_like, optional
        FRF grid, default 3 Hz steps to 300 Hz and 20 points to 1300 Hz.
    q_weight : float
    log : callable, optional
        Progress messages.
    exact_pp : bool
        Solve ``k3`` for the cushion's exact third natural frequency
        (:func:`exact_pinned_pinned`) instead of ``m3 (2 pi f_pp)^2``.
    peak_weight : float
        Weight of :func:`main_peaks_penalty` (the paper's explicit peak
        frequencies, read as the track's largest peaks); 0 leaves it out.
    height_weight : float
        Extra weight of the height ordering hard > very hard > soft; 0 leaves
        it at its share in :func:`fig8_penalty`.
    sleeper_margin : float
        Passed to :func:`q_penalty`.

    Returns
    -------
    params : dict
    history : list of (sweep, name, cost)
    """
    from scipy.optimize import differential_evolution

    if freqs is None:
        freqs = np.concatenate([np.arange(2.0, 300.0, 3.0), np.geomspace(300.0, 1300.0, 20)])
    params = {n: {k: v for k, v in p.items() if k != "k3_exact"} for n, p in starts.items()}
    cur = {}
    for n in tracks:
        q = params[n]
        if exact_pp or "k3_exact" in starts[n]:
            q = exact_pinned_pinned(tracks[n].nominal_static_stiffness, q) or q
        cur[n] = track_from_vector(tracks[n], q)
    curves = fig8_curves(bogie, cur, freqs)
    history = []

    def evaluate(n, p):
        if exact_pp:
            p = exact_pinned_pinned(tracks[n].nominal_static_stiffness, p)
            if p is None:
                return 1e3, None
        tr = track_from_vector(tracks[n], p, contrast=p["contrast"])
        if tr is None:
            return 1e3, None
        c = dict(curves)
        c[n] = np.abs(DirectFRF(bogie, tr, FIG8_V0).receptance(freqs)[FIG8_OUTPUT])
        tot, s, u = q_estimate(bogie, tr, SIM_CASES[n]["v0"])
        terms = fig8_penalty(freqs, c, breakdown=True)
        pen = float(sum(terms.values())) + q_weight * q_penalty(n, tot, s, u, sleeper_margin)
        if peak_weight:
            pen += peak_weight * main_peaks_penalty(n, freqs, c[n])
        if height_weight:
            pen += height_weight * terms["heights"]
        if n == "hard":
            pen += mode_count_penalty(bogie, tr)
        return pen, c[n]

    for sweep in range(sweeps):
        for n in names:
            def cost(z, n=n):
                return evaluate(n, _unpack_q(z))[0]

            def cb(xk, convergence=None, n=n):
                if log is not None:
                    log(f"sweep {sweep} {n}: best {cost(xk):.4f}")

            lo_hi = _bounds_q(n)
            x0 = [_clip(math.log(params[n][k]), lo, hi) for k, (lo, hi) in zip(PARAMS_Q, lo_hi)]
            res = differential_evolution(cost, lo_hi, maxiter=maxiter, popsize=popsize,
                                         seed=seed + 7 * sweep + len(n), x0=x0, polish=False,
                                         tol=1e-8, init="sobol", callback=cb)
            params[n] = _unpack_q(res.x)
            curves[n] = evaluate(n, params[n])[1]
            history.append((sweep, n, float(res.fun)))
    return params, history


def modes_checks(bogie, track, Omega=PAPER_SPIN):
    """The Sec. 4.1 statements on the hard track: f1-f12 by character, mode counts.

    Parameters
    ----------
    bogie, track, Omega : Bogie, Track, float (rad/s)

    Returns
    -------
    dict
        ``residuals_percent`` (12, matched by character, ``None`` if unmatched),
        ``max_abs_residual_percent``, ``n_bending_0_250`` (at ``Omega``),
        ``n_torsion_0_1300`` (bogie, both wheelsets).
    """
    from ..bogie import PAPER_HARD_120_8
    from ..bogie import paper_mode_frequencies

    matched = paper_mode_frequencies(bogie, track, Omega=Omega)
    res = []
    for k, m in matched:
        fp = PAPER_HARD_120_8[k - 1]
        res.append(None if m is None else 100.0 * (m.f_hz / fp - 1.0))
    bm = BogieModel(bogie, track)
    nb = len(bm.bending(250.0, Omega=Omega))
    nt = len(bm.torsion(1300.0, bogie=True))
    ok = [abs(r) for r in res if r is not None]
    return {"residuals_percent": res, "max_abs_residual_percent": max(ok) if len(ok) == 12 else None,
            "n_bending_0_250": nb, "n_torsion_0_1300": nt}

