"""Excitations of the wheel-rail contact: rail corrugation, wheel polygonisation and a
random roughness from a one-sided spectrum (the paper's Final Remarks).

Each excitation is a small description (a frozen dataclass that checks its
numbers); :func:`roughness_input` binds a list of them to a :class:`bogietrack.System`
(speed ``v0``, spin ``Omega``, half wheelbase ``b``) and returns the callable
``h(t) -> (4,)`` that :class:`bogietrack.analysis.Simulation` takes as
``roughness`` (m, positive = more compression, wheel order
:data:`bogietrack.defaults.WHEELS`).

Kinematics: the leading wheelset is at ``x = v0 t`` along the rail, the trailing
one at ``x - 2 b`` (it meets a rail defect ``2 b / v0`` later); a wheel turns at
the angle ``Omega t``.  A rail profile ``r(x)`` gives ``h = r(x)`` under each
wheel on that rail, a wheel's out-of-roundness ``rho(phi)`` gives
``h = rho(Omega t)``; contributions add.

Random roughness: the one-sided PSD ``S(n)`` of the rail height over the spatial
frequency ``n = 1/lambda`` (1/m), in m^2/(1/m), is realised on a periodic grid of
length ``length`` as ``sum_k sqrt(2 S(n_k) dn) cos(2 pi n_k x + phi_k)`` with
``dn = 1/length`` and phases ``phi_k`` uniform from the seed (one independent
realisation per rail), sampled at ``lambda_min / 32`` and interpolated linearly.
A spectrum given as one-third-octave roughness levels ``L`` (dB re 1 um) becomes
``S(n_c) = (1 um)^2 10^(L/10) / dn_b`` at each band centre ``n_c``, with the band
width ``dn_b = n_c (2^(1/6) - 2^(-1/6))``, interpolated log-log between centres.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from .._validation import ParameterError, check_number
from ..defaults import FRF_F_MAX, WHEELS

__all__ = ["ISO3095_LIMIT_DB", "Corrugation", "WheelPolygon", "RandomRoughness", "RoughnessInput",
           "roughness_input", "third_octave_psd"]

#: Rail roughness limit of ISO 3095:2013 (Fig. 2), equal to the limit of the 2006
#: noise TSI listed in EN 15610:2009 Annex B: one-third-octave band centre
#: wavelength (m) -> roughness level (dB re 1 um).
ISO3095_LIMIT_DB = {0.4: 17.1, 0.315: 15.0, 0.25: 13.0, 0.2: 11.0, 0.16: 9.0, 0.125: 7.0, 0.1: 4.9,
                    0.08: 2.9, 0.063: 0.9, 0.05: -1.1, 0.04: -3.2, 0.0315: -5.0, 0.025: -5.6,
                    0.02: -6.2, 0.016: -6.8, 0.0125: -7.4, 0.01: -8.0, 0.008: -8.6, 0.0063: -9.2,
                    0.005: -9.8, 0.004: -10.4, 0.00315: -11.0}

_RAILS = ("left", "right", "both")
_BAND = 2.0 ** (1.0 / 6.0) - 2.0 ** (-1.0 / 6.0)


def _check_rail(rail):
    if rail not in _RAILS:
        raise ParameterError("rail", rail, f"one of {', '.join(_RAILS)}")
    return rail


@dataclasses.dataclass(frozen=True)
class Corrugation:
    """Harmonic rail corrugation ``r(x) = amplitude cos(2 pi x / wavelength + phase)``.

    Parameters
    ----------
    wavelength : float
        Corrugation wavelength (m), 1 mm - 10 m.
    amplitude : float
        Amplitude (m), half the peak-to-peak depth, 0 - 1 mm.
    rail : {"left", "right", "both"}
        Corrugated rail.
    phase : float
        Phase at ``x = 0`` (rad).
    """

    wavelength: float
    amplitude: float
    rail: str = "both"
    phase: float = 0.0

    def __post_init__(self):
        object.__setattr__(self, "wavelength", check_number("wavelength", self.wavelength, low=1e-3, high=10.0))
        object.__setattr__(self, "amplitude", check_number("amplitude", self.amplitude, low=0.0, high=1e-3))
        object.__setattr__(self, "phase", check_number("phase", self.phase, low=-1e3, high=1e3))
        _check_rail(self.rail)

    def to_dict(self):
        """Plain description (``type`` and the fields).

        Returns
        -------
        dict
        """
        return {"type": "corrugation", **dataclasses.asdict(self)}


@dataclasses.dataclass(frozen=True)
class WheelPolygon:
    """Polygonal (out-of-round) wheel ``rho(phi) = amplitude cos(order phi + phase)``.

    Parameters
    ----------
    order : int
        Number of polygon sides (harmonic order), 1 - 50.
    amplitude : float
        Radial amplitude (m), 0 - 1 mm.
    phase : float
        Phase (rad) at ``t = 0``.
    wheel : str
        One of :data:`bogietrack.defaults.WHEELS`, or ``"all"``.
    """

    order: int
    amplitude: float
    phase: float = 0.0
    wheel: str = "ws1/right"

    def __post_init__(self):
        if isinstance(self.order, bool) or not isinstance(self.order, (int, np.integer)) \
                or not 1 <= self.order <= 50:
            raise ParameterError("order", self.order, "an integer 1-50")
        object.__setattr__(self, "order", int(self.order))
        object.__setattr__(self, "amplitude", check_number("amplitude", self.amplitude, low=0.0, high=1e-3))
        object.__setattr__(self, "phase", check_number("phase", self.phase, low=-1e3, high=1e3))
        if self.wheel not in WHEELS + ("all",):
            raise ParameterError("wheel", self.wheel, f"one of {', '.join(WHEELS)} or all")

    def to_dict(self):
        """Plain description (``type`` and the fields).

        Returns
        -------
        dict
        """
        return {"type": "polygon", **dataclasses.asdict(self)}


def third_octave_psd(levels_db=None):
    """One-sided PSD at the band centres of a one-third-octave roughness spectrum.

    Parameters
    ----------
    levels_db : dict, optional
        ``{centre wavelength (m): level (dB re 1 um)}``; default
        :data:`ISO3095_LIMIT_DB`.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        Spatial frequencies ``n_c = 1/lambda_c`` (1/m, ascending) and
        ``S(n_c)`` (m^2 per 1/m).
    """
    levels_db = ISO3095_LIMIT_DB if levels_db is None else levels_db
    lam = np.array(sorted(levels_db, reverse=True), dtype=float)
    lev = np.array([levels_db[k] for k in sorted(levels_db, reverse=True)], dtype=float)
    n = 1.0 / lam
    return n, 1e-12 * 10.0 ** (lev / 10.0) / (n * _BAND)


@dataclasses.dataclass(frozen=True)
class RandomRoughness:
    """Random rail roughness with a given one-sided PSD, one realisation per seed.

    Parameters
    ----------
    spectrum : str or dict
        ``"iso3095"`` (:data:`ISO3095_LIMIT_DB`), or a user's table: either
        ``{"wavelength_m": [...], "level_db": [...]}`` (one-third-octave levels,
        dB re 1 um) or ``{"spatial_frequency_per_m": [...], "psd_m3": [...]}``
        (one-sided PSD ``S(n)``, m^2/(1/m)), interpolated log-log.
    seed : int
        Seed of the random phases (:func:`numpy.random.default_rng`).
    rail : {"left", "right", "both"}
        Rough rail(s); ``"both"`` draws an independent profile for each rail.
    wavelength_min, wavelength_max : float, optional
        Wavelength band kept (m); default the table's range.  The simulated
        frequencies are ``v0 / wavelength``.
    length : float
        Length of the periodic realisation (m); the spectral resolution is
        ``1 / length``.
    scale : float
        Factor on the amplitude (``scale**2`` on the PSD), e.g. for a sweep.
    """

    spectrum: object = "iso3095"
    seed: int = 0
    rail: str = "both"
    wavelength_min: float | None = None
    wavelength_max: float | None = None
    length: float = 100.0
    scale: float = 1.0

    def __post_init__(self):
        n, S = self.table()
        if self.wavelength_min is not None:
            check_number("wavelength_min", self.wavelength_min, low=1.0 / n[-1], high=1.0 / n[0])
        if self.wavelength_max is not None:
            check_number("wavelength_max", self.wavelength_max, low=1.0 / n[-1], high=1.0 / n[0])
        if self.wavelength_min is not None and self.wavelength_max is not None \
                and self.wavelength_min >= self.wavelength_max:
            raise ParameterError("wavelength_min", self.wavelength_min,
                                 f"below wavelength_max = {self.wavelength_max}")
        if isinstance(self.seed, bool) or not isinstance(self.seed, (int, np.integer)) or self.seed < 0:
            raise ParameterError("seed", self.seed, "an integer >= 0")
        _check_rail(self.rail)
        object.__setattr__(self, "length", check_number("length", self.length, low=1.0, high=1e4))
        object.__setattr__(self, "scale", check_number("scale", self.scale, low=0.0, high=1e3))
        lmin, _ = self.band()
        if self.length / (lmin / 32.0) > 2 ** 24:
            raise ParameterError("length", self.length, f"at most {2 ** 24 * lmin / 32:.4g} m for "
                                 f"wavelength_min = {lmin:g} m (grid of 2^24 points)")

    def table(self):
        """The spectrum's table: spatial frequencies (1/m, ascending) and one-sided PSD (m^3).

        Returns
        -------
        (numpy.ndarray, numpy.ndarray)
        """
        sp = self.spectrum
        if isinstance(sp, str):
            if sp.lower().replace(" ", "").replace("_", "") != "iso3095":
                raise ParameterError("spectrum", sp, "'iso3095' or a table (dict)")
            return third_octave_psd()
        if not isinstance(sp, dict):
            raise ParameterError("spectrum", type(sp).__name__, "'iso3095' or a table (dict)")
        if set(sp) == {"wavelength_m", "level_db"}:
            lam = np.asarray(sp["wavelength_m"], dtype=float)
            lev = np.asarray(sp["level_db"], dtype=float)
            if lam.ndim != 1 or lam.shape != lev.shape or lam.size < 2 or np.any(lam <= 0) \
                    or not np.all(np.isfinite(lev)) or len(set(lam.tolist())) != lam.size:
                raise ParameterError("spectrum", "wavelength_m/level_db",
                                     "two equally long lists, >= 2 distinct positive wavelengths, finite levels")
            return third_octave_psd(dict(zip(lam.tolist(), lev.tolist())))
        if set(sp) == {"spatial_frequency_per_m", "psd_m3"}:
            n = np.asarray(sp["spatial_frequency_per_m"], dtype=float)
            S = np.asarray(sp["psd_m3"], dtype=float)
            if n.ndim != 1 or n.shape != S.shape or n.size < 2 or np.any(n <= 0) or np.any(S <= 0) \
                    or np.any(np.diff(n) <= 0) or not np.all(np.isfinite(S)):
                raise ParameterError("spectrum", "spatial_frequency_per_m/psd_m3",
                                     "two equally long lists, ascending positive frequencies, positive PSD")
            return n, S
        raise ParameterError("spectrum", sorted(sp), "keys wavelength_m + level_db, or "
                             "spatial_frequency_per_m + psd_m3")

    def band(self):
        """Wavelength band kept (m): ``(wavelength_min, wavelength_max)``.

        Returns
        -------
        (float, float)
        """
        n, _ = self.table()
        return (1.0 / n[-1] if self.wavelength_min is None else float(self.wavelength_min),
                1.0 / n[0] if self.wavelength_max is None else float(self.wavelength_max))

    def psd(self, n):
        """One-sided PSD ``S(n)`` (m^2/(1/m)) of the realisation at spatial frequencies ``n`` (1/m).

        Parameters
        ----------
        n : array_like
            Spatial frequencies (1/m).

        Returns
        -------
        numpy.ndarray
            Zero outside the wavelength band.
        """
        nt, St = self.table()
        n = np.asarray(n, dtype=float)
        lmin, lmax = self.band()
        out = np.zeros_like(n)
        m = (n >= 1.0 / lmax) & (n <= 1.0 / lmin) & (n > 0)
        out[m] = self.scale ** 2 * np.exp(np.interp(np.log(n[m]), np.log(nt), np.log(St)))
        return out

    def profiles(self):
        """The realised rail profiles on their periodic grid.

        Returns
        -------
        (numpy.ndarray, numpy.ndarray)
            Grid step ``dx`` (m) as a 0-d array and heights ``(2, n)`` (m) of the
            left and right rail (zero for a smooth rail).
        """
        lmin, _ = self.band()
        L = self.length
        N = int(2 ** math.ceil(math.log2(32.0 * L / lmin)))
        nk = np.arange(N // 2 + 1) / L
        A = np.sqrt(2.0 * self.psd(nk) / L)
        rng = np.random.default_rng(self.seed)
        out = np.zeros((2, N))
        for j, side in enumerate(("left", "right")):
            ph = rng.uniform(0.0, 2 * np.pi, nk.size)      # drawn for both rails: same seed, same profile
            if self.rail in (side, "both"):
                X = 0.5 * N * A * np.exp(1j * ph)
                out[j] = np.fft.irfft(X, n=N)
        return np.asarray(L / N), out

    def to_dict(self):
        """Plain description (``type`` and the fields).

        Returns
        -------
        dict
        """
        d = dataclasses.asdict(self)
        if isinstance(d["spectrum"], dict):
            d["spectrum"] = {k: [float(x) for x in v] for k, v in d["spectrum"].items()}
        return {"type": "random", **d}


_TYPES = {"corrugation": Corrugation, "polygon": WheelPolygon, "random": RandomRoughness}


def _excitation(d):
    if isinstance(d, (Corrugation, WheelPolygon, RandomRoughness)):
        return d
    if not isinstance(d, dict) or d.get("type") not in _TYPES:
        raise ParameterError("excitation", d, "a Corrugation, WheelPolygon, RandomRoughness or a dict "
                             "with type = corrugation, polygon or random")
    cls = _TYPES[d["type"]]
    fields = {f.name for f in dataclasses.fields(cls)}
    extra = set(d) - fields - {"type"}
    if extra:
        raise ParameterError(f"excitation ({d['type']})", sorted(extra), f"unknown keys; allowed {sorted(fields)}")
    return cls(**{k: v for k, v in d.items() if k != "type"})


class RoughnessInput:
    """The roughness ``h(t) -> (4,)`` (m) of a set of excitations at one speed and spin.

    Parameters
    ----------
    excitations : sequence
        :class:`Corrugation`, :class:`WheelPolygon`, :class:`RandomRoughness`
        or their ``to_dict()`` descriptions.
    v0 : float
        Train speed (m/s).
    Omega : float
        Wheelset spin (rad/s).
    half_wheelbase : float
        ``b`` (m): the trailing wheelset is ``2 b`` behind the leading one.

    Notes
    -----
    Every excitation frequency (``v0 / wavelength``, ``order Omega / 2 pi``)
    must lie within the model's range, at most
    :data:`bogietrack.defaults.FRF_F_MAX` (1300 Hz).
    """

    def __init__(self, excitations, v0, Omega, half_wheelbase):
        self.v0 = check_number("v0", v0, low=0.0, low_open=True, high=120.0)
        self.Omega = check_number("Omega", Omega, low=-1e4, high=1e4)
        self.half_wheelbase = check_number("half_wheelbase", half_wheelbase, low=0.0, high=10.0)
        if isinstance(excitations, (dict, Corrugation, WheelPolygon, RandomRoughness)):
            excitations = [excitations]
        self.excitations = [_excitation(e) for e in excitations]
        self._corr, self._poly, self._grids = [], [], []
        for e in self.excitations:
            if isinstance(e, Corrugation):
                f = self.v0 / e.wavelength
                if f > FRF_F_MAX:
                    raise ParameterError("wavelength", e.wavelength, f">= v0 / {FRF_F_MAX:g} Hz = "
                                         f"{self.v0 / FRF_F_MAX:.4g} m at v0 = {self.v0:g} m/s")
                rails = [0, 1] if e.rail == "both" else [0 if e.rail == "left" else 1]
                self._corr.append((2 * math.pi / e.wavelength, e.amplitude, e.phase, rails))
            elif isinstance(e, WheelPolygon):
                f = e.order * abs(self.Omega) / (2 * math.pi)
                if f > FRF_F_MAX:
                    raise ParameterError("order", e.order, f"order Omega/2pi <= {FRF_F_MAX:g} Hz "
                                         f"(Omega = {self.Omega:g} rad/s)")
                idx = list(range(4)) if e.wheel == "all" else [WHEELS.index(e.wheel)]
                self._poly.append((e.order, e.amplitude, e.phase, idx))
            else:
                lmin, _ = e.band()
                if self.v0 / lmin > FRF_F_MAX:
                    raise ParameterError("wavelength_min", float(lmin), f">= v0 / {FRF_F_MAX:g} Hz = "
                                         f"{self.v0 / FRF_F_MAX:.4g} m at v0 = {self.v0:g} m/s")
                dx, prof = e.profiles()
                self._grids.append((float(dx), prof, e.length))

    def rail_profiles(self, x):
        """Heights of the left and right rail (m) at positions ``x`` (m).

        Parameters
        ----------
        x : array_like
            Positions along the track (m).

        Returns
        -------
        numpy.ndarray (2, ...)
        """
        x = np.asarray(x, dtype=float)
        out = np.zeros((2,) + x.shape)
        for k, a, ph, rails in self._corr:
            c = a * np.cos(k * x + ph)
            for j in rails:
                out[j] += c
        for dx, prof, L in self._grids:
            n = prof.shape[1]
            s = np.mod(x, L) / dx
            i0 = np.floor(s).astype(int) % n
            fr = s - np.floor(s)
            i1 = (i0 + 1) % n
            out += prof[:, i0] * (1.0 - fr) + prof[:, i1] * fr
        return out

    def __call__(self, t):
        """Roughness under the four wheels at time ``t`` (s).

        Parameters
        ----------
        t : float or array_like
            Time(s) (s).

        Returns
        -------
        numpy.ndarray (4,) or (4, nt)
        """
        t = np.asarray(t, dtype=float)
        x1 = self.v0 * t
        x2 = x1 - 2.0 * self.half_wheelbase
        r1, r2 = self.rail_profiles(x1), self.rail_profiles(x2)
        h = np.stack([r1[0], r1[1], r2[0], r2[1]])
        for n, a, ph, idx in self._poly:
            c = a * np.cos(n * self.Omega * t + ph)
            for i in idx:
                h[i] = h[i] + c
        return h

    def lines_hz(self):
        """Excitation frequencies of the harmonic inputs (Hz): ``v0 / wavelength``, ``order Omega / 2 pi``.

        Returns
        -------
        list of float
        """
        return ([self.v0 * k / (2 * math.pi) for k, *_ in self._corr]
                + [n * abs(self.Omega) / (2 * math.pi) for n, *_ in self._poly])

    def to_dict(self):
        """Plain description: the excitations and the kinematics they are bound to.

        Returns
        -------
        dict
        """
        return {"excitations": [e.to_dict() for e in self.excitations], "v0_m_per_s": self.v0,
                "Omega_rad_per_s": self.Omega, "half_wheelbase_m": self.half_wheelbase}

    @classmethod
    def from_dict(cls, d):
        """Rebuild from :meth:`to_dict`.

        Parameters
        ----------
        d : dict

        Returns
        -------
        RoughnessInput
        """
        try:
            return cls(d["excitations"], d["v0_m_per_s"], d["Omega_rad_per_s"], d["half_wheelbase_m"])
        except (KeyError, TypeError):
            raise ParameterError("roughness", d, "a RoughnessInput.to_dict() description") from None

    def __repr__(self):
        return f"RoughnessInput({[e.to_dict() for e in self.excitations]!r}, v0={self.v0!r})"


def roughness_input(system, excitations):
    """Bind excitations to a system: the ``roughness`` callable of its simulation.

    Parameters
    ----------
    system : bogietrack.System
        Speed, spin and half wheelbase come from it.
    excitations : sequence
        :class:`Corrugation`, :class:`WheelPolygon`, :class:`RandomRoughness`
        or dicts with ``type`` = ``corrugation``, ``polygon``, ``random``.

    Returns
    -------
    RoughnessInput

    Examples
    --------
    >>> import bogietrack as bt
    >>> from bogietrack.analysis import Corrugation, roughness_input
    >>> sys = bt.System(bt.presets.bogie("25ANa"), bt.presets.track("hard"), v0=60.0)
    >>> h = roughness_input(sys, [Corrugation(0.06, 10e-6, rail="right")])
    >>> h.lines_hz()
    [1000.0000000000001]
    """
    return RoughnessInput(excitations, system.v0, system.Omega, system.bogie.frame.half_wheelbase)
