"""Result of a time simulation of (3.13): contact forces, torques, orbits, slips (Figs. 9-12)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .._validation import ParameterError, check_number
from ..defaults import WHEELS
from ..numerics import peak_indices
from ._io import Result, legend_above

__all__ = ["SimulationResult"]

_LATERAL = ("slip_x", "slip_y", "slip_spin", "Fy", "Mz", "F_flange", "flange", "dy", "y_wheel",
            "y_rail")


@dataclass
class SimulationResult(Result):
    """Time histories of the bogie-track simulation.

    Attributes
    ----------
    t : numpy.ndarray
        Output times (s).
    Q : numpy.ndarray (4, nt)
        Vertical wheel-rail contact forces (N), wheels ws1 left, ws1 right,
        ws2 left, ws2 right.
    Fx : numpy.ndarray (4, nt)
        Longitudinal creep forces (N).
    slip : numpy.ndarray (4, nt)
        Resultant tangential slip relative to full slip (= 1), ``|F_lin| / (3 mu Q)``
        with ``F_lin`` Kalker's linear force of all three creepages.
    torque : numpy.ndarray (4, nt)
        Axle torque (N m) between each wheel and the adjacent brake disk, same order.
    u, w : numpy.ndarray (4, nt)
        Vertical (down) and longitudinal dynamic displacements of the wheel centres (m).
    r : numpy.ndarray (N, nt)
        Modal coordinates (velocities are not kept).
    slip_x, slip_y, slip_spin : numpy.ndarray (4, nt)
        Parts of ``slip``: longitudinal ``|F_lin,x|``, lateral ``|F_lin,y(nu_y)|`` and
        spin ``|F_lin,y(nu_0z)|`` over ``3 mu Q``.  Their translational resultant
        (spin left out) is :attr:`slip_translational`.
    Fy : numpy.ndarray (4, nt)
        Lateral creep force on the wheel (N, along +y, spin part included).
    Mz : numpy.ndarray (4, nt)
        Spin moment on the wheel (N m), imaginary part of (3.2)_7.
    F_flange : numpy.ndarray (4, nt)
        Elastic flange-fillet force of (2.3) on the wheel (N, along +y).
    flange : numpy.ndarray (4, nt) of bool
        Contact in the flange fillet.
    dy : numpy.ndarray (4, nt)
        ``Delta y`` of Sec. 3 (wheel minus rail, m).
    y_wheel, y_rail : numpy.ndarray (4, nt)
        Lateral dynamic displacements of the wheel ring ``y_6`` and of the rail
        head ``y_3 + s_0 y_4`` (m).
    success : bool
        False if the integration stopped early.
    message : str
        Solver message; on failure the time and the reason.
    info : dict
        Speed, spin, track, numbers of modes, switches, RHS evaluations.
    meta : dict
        Version, parameters and run settings.
    """

    t: np.ndarray
    Q: np.ndarray
    Fx: np.ndarray
    slip: np.ndarray
    torque: np.ndarray
    u: np.ndarray
    w: np.ndarray
    r: np.ndarray
    success: bool
    message: str
    info: dict = field(default_factory=dict)
    slip_x: np.ndarray = None
    slip_y: np.ndarray = None
    slip_spin: np.ndarray = None
    Fy: np.ndarray = None
    Mz: np.ndarray = None
    F_flange: np.ndarray = None
    flange: np.ndarray = None
    dy: np.ndarray = None
    y_wheel: np.ndarray = None
    y_rail: np.ndarray = None
    meta: dict = field(default_factory=dict)

    kind = "simulation"

    @property
    def slip_translational(self):
        """Resultant of the longitudinal and lateral slips without the spin part (4, nt).

        ``hypot(slip_x, slip_y)``: the second reading of the paper's "resultant
        tangential slip" (docs/model.md, "Resultant slip"); ``None`` without the
        lateral outputs.
        """
        if self.slip_x is None or self.slip_y is None:
            return None
        return np.hypot(self.slip_x, self.slip_y)

    def line_amplitudes(self, name, frequencies, t_from=None):
        """Amplitudes of spectral lines of a history, by least squares.

        The window's samples are fitted with a constant plus a cosine and a sine
        at each given frequency (exact for a sum of those lines, whatever the
        sampling and the window length; no leakage between well-separated lines).

        Parameters
        ----------
        name : str
            A history of the result: ``"Q"``, ``"torque"``, ``"slip"``,
            ``"slip_translational"``, ``"slip_x"``, ``"Fy"``, ...
        frequencies : sequence of float
            Line frequencies (Hz), e.g. ``[Omega / 2 pi, 2 Omega / 2 pi, v0 / l_s]``,
            positive and distinct.
        t_from : float, optional
            Start of the window (s), default the second half of the run.

        Returns
        -------
        numpy.ndarray (4, n_frequencies)
            Amplitude (half the peak-to-peak of each fitted sinusoid) per wheel, in
            the history's unit.
        """
        x = getattr(self, name, None) if isinstance(name, str) else None
        if x is None or np.ndim(x) != 2 or name in ("t", "r", "flange"):
            raise ParameterError("name", name, "a per-wheel history of the result, e.g. 'Q', 'slip'")
        f = np.atleast_1d(np.asarray(frequencies, dtype=float))
        if f.ndim != 1 or f.size == 0 or not np.all(np.isfinite(f)) or np.any(f <= 0) \
                or np.unique(f).size != f.size:
            raise ParameterError("frequencies", frequencies, "positive, finite, distinct frequencies (Hz)")
        t0 = self.t[0] + 0.5 * (self.t[-1] - self.t[0]) if t_from is None else float(t_from)
        m = self.window(t0)
        t = self.t[m]
        if t.size < 2 * f.size + 2:
            raise ParameterError("t_from", t_from, f"a window with more than {2 * f.size + 1} output times")
        a = 2 * np.pi * f[None, :] * (t - t[0])[:, None]
        A = np.hstack([np.ones((t.size, 1)), np.cos(a), np.sin(a)])
        c = np.linalg.lstsq(A, np.asarray(x, dtype=float)[:, m].T, rcond=None)[0]
        return np.hypot(c[1:1 + f.size], c[1 + f.size:]).T

    @property
    def panels(self):
        """Subplot grid and size: 3 x 2 with the lateral panels, 2 x 2 without."""
        lateral = self.Fy is not None and self.info.get("lateral", False)
        return (3, 2, (10.0, 10.0)) if lateral else (2, 2, (10.0, 7.0))

    @classmethod
    def from_solution(cls, sim, t, y, success, message, nfev):
        """Build from a :class:`bogietrack.analysis.Simulation` and solver arrays."""
        N = sim.N
        r, rd = y[:N], y[N:]
        names = ("Q", "Fx", "slip") + _LATERAL
        out = {k: np.empty((4, t.size)) for k in names}
        if t.size:                           # all output times in one evaluation
            cs = sim.contact_state(t, r, rd)
            for name in names:
                out[name][:] = cs[name]
        out["flange"] = out["flange"].astype(bool)
        mm = sim.modal
        info = {"track": mm.track.name, "bogie": mm.bogie.name, "v0_m_per_s": mm.v0,
                "Omega_rad_per_s": mm.Omega, "sleeper_frequency_hz": mm.v0 / mm.track.sleeper_spacing,
                "unbalance_frequency_hz": mm.Omega / (2 * np.pi), "static_wheel_load_n": sim.Q0,
                "n_bending_modes": mm.n_bending, "n_torsion_modes": mm.n_torsion,
                "basis_f_max_hz": mm.basis_f_max, "hertz": sim.hertz, "creep": sim.creep,
                "parametric": sim.parametric, "unbalance": sim.unbalance, "rhs_evaluations": int(nfev),
                "curve_radius_m": None if np.isinf(sim.curve_radius) else sim.curve_radius,
                "cant_m": sim.cant, "unbalanced_lateral_acceleration_m_per_s2": sim.lateral_acceleration,
                "lateral": sim.lateral, "kinematic_coupling": sim.kinematic_coupling,
                "n_lateral_track_modes": mm.n_lateral_track, "n_lateral_bogie_modes": mm.n_lateral_bogie,
                "lateral_curving_load_n": sim.lateral_force,
                "car_body_lateral_position_m": sim.car_body_lateral_position}
        return cls(t, out["Q"], out["Fx"], out["slip"], sim.Etorque @ r, sim.Eu @ r, sim.Ew @ r, r,
                   bool(success), str(message), info,
                   **{k: out[k] for k in _LATERAL})

    def window(self, t_from):
        """Index mask of the times ``t >= t_from`` (e.g. after the start transient)."""
        return self.t >= t_from

    def summary(self, t_from=None):
        """Mean, amplitude and dominant frequencies of each quantity after ``t_from``.

        Parameters
        ----------
        t_from : float, optional
            Start of the evaluated window (s), default the second half of the run.

        Returns
        -------
        dict
            ``{"Q": {"mean", "amplitude", "max", "min", "amplitude_percent", "dominant_hz",
            "resolution_hz"}, "torque": ...}``
            per wheel; amplitude = (max - min) / 2; ``dominant_hz``: the three
            largest spectral peaks, each rounded to the frequency resolution
            ``resolution_hz`` = 1/T of the window (to its leading digit: a 3.3 Hz
            resolution gives whole hertz, 16.7 Hz tens of hertz).
        """
        if self.t.size < 4:
            return {}
        t0 = self.t[0] + 0.5 * (self.t[-1] - self.t[0]) if t_from is None else t_from
        m = self.window(t0)
        out = {}
        for name in ("Q", "torque", "slip", "u", "w", "Fx") + _LATERAL + ("slip_translational",):
            if getattr(self, name, None) is None:
                continue
            x = getattr(self, name)[:, m]
            if name == "flange":
                out[name] = {"any": x.any(axis=1).tolist(), "fraction": x.mean(axis=1)}
                continue
            amp = 0.5 * (x.max(axis=1) - x.min(axis=1))
            mean = x.mean(axis=1)
            df = _spectral_resolution(self.t[m])
            d = {"mean": mean, "amplitude": amp, "max": x.max(axis=1), "min": x.min(axis=1),
                 "dominant_hz": [[_round_to_resolution(f, df) for f in _dominant(self.t[m], xi)] for xi in x],
                 "resolution_hz": df}
            if name == "Q":
                # undefined (None in JSON) for a wheel whose mean load is 0 (off the rail)
                d["amplitude_percent"] = np.divide(100.0 * amp, mean, out=np.full_like(amp, np.nan),
                                                   where=mean > 0)
            out[name] = d
        return out

    def _summary(self):
        return {"success": self.success, "message": self.message, "info": self.info,
                "t_end_s": float(self.t[-1]) if self.t.size else None,
                "wheels": list(WHEELS), "summary": self.summary()}

    def _arrays(self):
        return {k: getattr(self, k) for k in ("t", "Q", "Fx", "slip", "torque", "u", "w", "r") + _LATERAL
                if getattr(self, k, None) is not None}

    def title(self):
        """The figure title: bogie, track, straight track or curve (R0, cant), speed and spin."""
        i = self.info
        R = i.get("curve_radius_m")
        if R is None:
            where = "straight track"
        else:
            where = f"curve R0 = {abs(R):g} m ({'left' if R > 0 else 'right'}), cant {i.get('cant_m', 0.0):g} m"
        return (f"{i.get('bogie', '')} on the {i.get('track', '')} track, {where}, "
                f"v0 = {i.get('v0_m_per_s', 0):g} m/s, Omega = {i.get('Omega_rad_per_s', 0):.4g} rad/s")

    def _draw(self, fig, ax, wheels=None, t_from=None, t_to=None):
        """Fig. 9-12-style figure: contact force, torque, slip, orbit, lateral force and offset.

        ``wheels``: wheel indices (0-3); default the right wheels of both wheelsets
        on straight track (as Figs. 9, 10), all four wheels on a curve (left and
        right, as Figs. 11, 12).  Line style per wheelset (ws1 solid, ws2 dashed),
        colour per side (left blue, right red).  ``t_from``, ``t_to``: the plotted
        window (s), default the whole run.  The title names the track, straight or
        the curve's radius and cant, the speed and the spin; one legend for all
        panels, above them.
        """
        if wheels is None:
            wheels = (1, 3) if self.info.get("curve_radius_m") is None else (0, 1, 2, 3)
        for k in wheels:
            if k not in (0, 1, 2, 3):
                raise ParameterError("wheels", wheels, "indices 0-3")
        lateral = self.Fy is not None and self.info.get("lateral", False)
        m = self.plot_window(t_from, t_to)
        t = self.t[m]
        for k in wheels:
            kw = {"ls": "-" if k < 2 else "--", "color": "tab:blue" if k % 2 == 0 else "tab:red",
                  "lw": 1.0, "label": WHEELS[k]}
            ax[0, 0].plot(t, self.Q[k, m] / 1e3, **kw)
            ax[0, 1].plot(t, self.torque[k, m], **kw)
            ax[1, 0].plot(t, self.slip[k, m], **kw)
            ax[1, 1].plot(1e6 * self.w[k, m], 1e6 * self.u[k, m], **kw)
            if lateral:
                ax[2, 0].plot(t, (self.Fy[k, m] + self.F_flange[k, m]) / 1e3, **kw)
                ax[2, 1].plot(t, 1e3 * self.dy[k, m], **kw)
        ax[0, 0].axhline(self.info.get("static_wheel_load_n", 0.0) / 1e3, color="k", lw=0.8, ls=":",
                         label="static wheel load")
        ax[0, 0].set(xlabel="t (s)", ylabel="Q (kN)", title="vertical contact force")
        ax[0, 1].set(xlabel="t (s)", ylabel="torque (N m)", title="axle torque wheel-disk")
        ax[1, 0].set(xlabel="t (s)", ylabel="slip / full slip", title="resultant tangential slip")
        ax[1, 1].set(xlabel="w (\u00b5m)", ylabel="u (\u00b5m, down)", title="wheel-centre orbit")
        ax[1, 1].invert_yaxis()
        if lateral:
            ax[2, 0].set(xlabel="t (s)", ylabel="F_y + flange (kN)", title="lateral force on the wheel")
            ax[2, 1].set(xlabel="t (s)", ylabel="Delta y (mm)", title="lateral wheel-rail offset")
        for a in ax.flat:
            a.grid(True, alpha=0.3)
        title = fig.suptitle(self.title(), fontsize=11)
        legend_above(fig, ax, title=title, ncol=5)

    def plot_window(self, t_from=None, t_to=None):
        """Index mask of the plotted window ``t_from <= t <= t_to`` (default the whole run).

        Parameters
        ----------
        t_from, t_to : float, optional
            Start and end of the window (s), within the run.

        Returns
        -------
        numpy.ndarray of bool
        """
        t0, t1 = (float(self.t[0]), float(self.t[-1])) if self.t.size else (0.0, 0.0)
        a = t0 if t_from is None else check_number("t_from", t_from, low=t0, high=t1, scalar=True)
        b = t1 if t_to is None else check_number("t_to", t_to, low=t0, high=t1, scalar=True)
        if not b > a:
            raise ParameterError("t_to", b, f"> t_from = {a:g} s (a window of the run {t0:g}-{t1:g} s)")
        m = (self.t >= a) & (self.t <= b)
        if m.sum() < 2:
            raise ParameterError("t_to", b, f"a window with at least two output times (t_from = {a:g} s; "
                                 f"output every {(t1 - t0) / max(self.t.size - 1, 1):.3g} s)")
        return m


def _spectral_resolution(t):
    """Frequency resolution 1/T (Hz) of the spectrum of samples at the times ``t``: the bin
    spacing ``1 / (n dt)`` of the discrete Fourier transform (None for fewer than 2 samples).

    Parameters
    ----------
    t : numpy.ndarray
        Equally spaced times (s).

    Returns
    -------
    float or None
    """
    if t.size < 2:
        return None
    return 1.0 / (t.size * float(np.mean(np.diff(t))))


def _round_to_resolution(f, df):
    """A spectral line ``f`` rounded to the leading digit of its resolution ``df`` (Hz).

    Parameters
    ----------
    f : float
    df : float or None
        Resolution (Hz); None leaves ``f`` as it is.

    Returns
    -------
    float
    """
    if df is None or not df > 0:
        return float(f)
    digits = -int(np.floor(np.log10(df)))
    return float(round(float(f), digits))


def _dominant(t, x, n=3):
    """The ``n`` largest spectral peaks of ``x(t)`` (Hz), Hann window, mean removed."""
    if t.size < 8:
        return []
    dt = float(np.mean(np.diff(t)))
    y = (x - x.mean()) * np.hanning(x.size)
    S = np.abs(np.fft.rfft(y))
    f = np.fft.rfftfreq(x.size, dt)
    if S.size < 3 or not np.any(S > 0):
        return []
    return [float(f[i]) for i in peak_indices(S, n=n)]
