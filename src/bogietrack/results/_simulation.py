"""Result of a time simulation of (3.13): contact forces, torques, orbits, slips (Figs. 9-12)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .._validation import ParameterError
from ..defaults import WHEELS
from ..numerics import peak_indices
from ._io import Result

__all__ = ["SimulationResult"]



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
        Tangential slip relative to full slip (= 1), ``|F_lin| / (3 mu Q)``.
    torque : numpy.ndarray (4, nt)
        Axle torque (N m) between each wheel and the adjacent brake disk, same order.
    u, w : numpy.ndarray (4, nt)
        Vertical (down) and longitudinal dynamic displacements of the wheel centres (m).
    r : numpy.ndarray (N, nt)
        Modal coordinates (velocities are not kept).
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
    meta: dict = field(default_factory=dict)

    kind = "simulation"
    panels = (2, 2, (10.0, 7.0))

    @classmethod
    def from_solution(cls, sim, t, y, success, message, nfev):
        """Build from a :class:`bogietrack.analysis.Simulation` and solver arrays."""
        N = sim.N
        r, rd = y[:N], y[N:]
        Q = np.empty((4, t.size))
        Fx, slip = np.empty_like(Q), np.empty_like(Q)
        for k, tk in enumerate(t):
            cs = sim.contact_state(tk, r[:, k], rd[:, k])
            Q[:, k], Fx[:, k], slip[:, k] = cs["Q"], cs["Fx"], cs["slip"]
        mm = sim.modal
        info = {"track": mm.track.name, "bogie": mm.bogie.name, "v0_m_per_s": mm.v0,
                "Omega_rad_per_s": mm.Omega, "sleeper_frequency_hz": mm.v0 / mm.track.sleeper_spacing,
                "unbalance_frequency_hz": mm.Omega / (2 * np.pi), "static_wheel_load_n": sim.Q0,
                "n_bending_modes": mm.n_bending, "n_torsion_modes": mm.n_torsion,
                "basis_f_max_hz": mm.basis_f_max, "hertz": sim.hertz, "creep": sim.creep,
                "parametric": sim.parametric, "unbalance": sim.unbalance, "rhs_evaluations": int(nfev),
                "curve_radius_m": None if np.isinf(sim.curve_radius) else sim.curve_radius,
                "cant_m": sim.cant, "unbalanced_lateral_acceleration_m_per_s2": sim.lateral_acceleration}
        return cls(t, Q, Fx, slip, sim.Etorque @ r, sim.Eu @ r, sim.Ew @ r, r, bool(success),
                   str(message), info)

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
            ``{"Q": {"mean", "amplitude", "max", "min", "amplitude_percent", "dominant_hz"},
            "torque": ...}``
            per wheel; amplitude = (max - min) / 2.
        """
        if self.t.size < 4:
            return {}
        t0 = self.t[0] + 0.5 * (self.t[-1] - self.t[0]) if t_from is None else t_from
        m = self.window(t0)
        out = {}
        for name in ("Q", "torque", "slip", "u", "w", "Fx"):
            x = getattr(self, name)[:, m]
            amp = 0.5 * (x.max(axis=1) - x.min(axis=1))
            mean = x.mean(axis=1)
            d = {"mean": mean, "amplitude": amp, "max": x.max(axis=1), "min": x.min(axis=1),
                 "dominant_hz": [_dominant(self.t[m], xi) for xi in x]}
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
        return {k: getattr(self, k) for k in ("t", "Q", "Fx", "slip", "torque", "u", "w", "r")}

    def _draw(self, fig, ax, wheels=(1, 3), t_from=None):
        """Fig. 9-style figure: contact force, torque, slip and wheel-centre orbit.

        ``wheels``: wheel indices 0-3 (default the right wheels of both wheelsets,
        as the paper); ``t_from``: plot from this time (s).
        """
        for k in wheels:
            if k not in (0, 1, 2, 3):
                raise ParameterError("wheels", wheels, "indices 0-3")
        m = self.window(self.t[0] if t_from is None else t_from)
        t = self.t[m]
        styles = ("-", "--", "-.", ":")
        for j, k in enumerate(wheels):
            ls = styles[j % 4]
            ax[0, 0].plot(t, self.Q[k, m] / 1e3, ls, label=WHEELS[k])
            ax[0, 1].plot(t, self.torque[k, m], ls, label=WHEELS[k])
            ax[1, 0].plot(t, self.slip[k, m], ls, label=WHEELS[k])
            ax[1, 1].plot(1e6 * self.w[k, m], 1e6 * self.u[k, m], ls, label=WHEELS[k])
        ax[0, 0].axhline(self.info.get("static_wheel_load_n", 0.0) / 1e3, color="k", lw=0.8, ls="--")
        ax[0, 0].set(xlabel="t (s)", ylabel="Q (kN)", title="vertical contact force")
        ax[0, 1].set(xlabel="t (s)", ylabel="torque (N m)", title="axle torque wheel-disk")
        ax[1, 0].set(xlabel="t (s)", ylabel="slip / full slip", title="tangential slip")
        ax[1, 1].set(xlabel="w (um)", ylabel="u (um, down)", title="wheel-centre orbit")
        ax[1, 1].invert_yaxis()
        for a in ax.flat:
            a.grid(True, alpha=0.3)
            a.legend(fontsize=8)
        fig.suptitle(f"{self.info.get('bogie', '')} on the {self.info.get('track', '')} track, "
                     f"v0 = {self.info.get('v0_m_per_s', 0):g} m/s")
        fig.tight_layout()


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
