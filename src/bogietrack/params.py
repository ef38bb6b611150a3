"""Frozen parameter dataclasses for every part of the bogie-track model.

All quantities are SI. Each numeric field carries its unit, its allowed range
(``unit``, ``low``, ``low_open``, ``inf``) and its physically plausible range
with the range's source (``plausible = (low, high)``, ``plausible_source``) in
the field metadata, which
:mod:`bogietrack.presets` uses to validate a TOML file on load and to write one
back.  The classes hold numbers only; the physics lives in the part modules
(:mod:`bogietrack.track`, :mod:`bogietrack.wheelset`, ...).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

__all__ = [
    "Material", "Segment", "Ring", "AxleBox", "Wheelset", "Suspension", "Frame",
    "WheelProfile", "Bogie", "VerticalCushion", "LateralCushion", "Cushion",
    "Coupling", "RailSection", "Support", "Track", "quantity_fields",
]


def _q(unit, low=0.0, low_open=True, inf=False, doc="", p=None, **kw):
    """A numeric field with unit, allowed range and plausible range in its metadata.

    ``p = (low, high, source)`` is the physically plausible range of the
    quantity (``inf`` stays allowed where ``inf`` is), with where it comes from.
    """
    meta = {"unit": unit, "low": low, "low_open": low_open, "inf": inf, "doc": doc}
    if p is not None:
        meta.update(plausible=(float(p[0]), float(p[1])), plausible_source=p[2])
    return field(metadata=meta, **kw)


def _pos(unit, doc="", p=None, **kw):
    return _q(unit, 0.0, True, False, doc, p, **kw)


def _nonneg(unit, doc="", p=None, **kw):
    return _q(unit, 0.0, False, False, doc, p, **kw)


# Sources of the plausible ranges (every quantity field names one).  [EST]: an engineering range,
# deliberately wide (a decade or more around the typical values named), meant to catch unit slips
# and typing errors, not to judge a design.
_STEEL = "[EST] steels: E 190-215 GPa, G 75-82 GPa, rho 7750-7900 kg/m^3, nu 0.27-0.30 (EN 13261 axle steels); widened"
_AXLE = "[EST] EN 13103/13104 axles: seat and body diameters 120-240 mm, journal centres 2.0-2.2 m for 1435 mm gauge; widened for 1000-1676 mm gauges"
_RING = ("[EST] wheels 250-500 kg, brake disks 60-150 kg (EN 13262 monobloc wheels of 330-1250 mm, "
         "UIC 541-3 disks); inertias m r^2/4..m r^2/2 of those; widened")
_MEMBRANE = "[EST] wheel-web and disk-hub stiffnesses of 1e6-1e11 (the paper's identified 2e7-1e9), inf for a rigid fit"
_UNB = ("[EST] EN 13262 / EN 13260 residual static unbalance <= 75-125 g m (0.2-0.4 mm on a 350 kg wheel); the paper "
        "uses 1.15-1.33 mm; 10 mm is a gross defect")
_PHASE = "[DER] an angle: one turn"
_DYN_UNB = ("[EST] dynamic unbalance of a wheel or disk: EN 13262 / EN 13260 residual couple unbalance of "
            "a few hundred g m^2 (products of inertia below ~0.3 kg m^2); 1 kg m^2 is a gross defect")
_CAR = ("[EST] half the body of a coach or multiple-unit car of 10-100 t carried by one bogie, with "
        "its load (EN 15663 mass definitions); widened")
_BOX = "[EST] axle-box housings 50-300 kg, rotating bearing parts 0-5 kg m^2"
_VOIGT = "[EST] Voigt coefficient: 1e-3 s is 31 % of critical damping at 100 Hz, far above steel (0.1-1 %)"
_SUSP = ("[EST] primary/secondary suspensions of passenger and freight bogies 0.1-50 MN/m, dampers up to "
         "~200 kN s/m (Iwnicki, Handbook of Railway Vehicle Dynamics, ch. 4; Manchester benchmarks); widened")
_FRAME = ("[EST] bogie frames 1-5 t with inertias 500-5000 kg m^2, wheelbases 2b = 1.8-3.0 m, secondary "
          "half spans 0.5-1.1 m (Iwnicki, ch. 3); widened")
_WHEEL_R = "[EST] EN 13715 / EN 13262: wheel diameters 330-1250 mm (r0 0.165-0.625 m); given in mm it is refused"
_PROFILE = ("[EST] EN 13715 profiles: tread width 135-140 mm, cone 1:40-1:10 (0.025-0.1 rad), worn treads "
            "transverse radii of 0.1-1 m or more; widened")
_LOAD = "[EST] axle loads 2-40 t (EN 15528 line categories up to 25 t, heavy haul 40 t): wheel load 5-200 kN"
_CG = "[EST] centre of gravity of the carried mass 0.3-3 m above the rails (UIC 505 gauge height 4.65 m)"
_CUSHION_M = ("[EST] lumped masses of the cushion model: the identified presets hold 25-520 kg; 0.1 kg-10 t "
              "covers any track within two decades")
_CUSHION_K = "[EST] cushion stiffnesses: the identified presets hold 2e8-3e9 N/m; 1e5-1e11 N/m"
_CUSHION_D = "[EST] cushion dampings: the identified presets hold 0-4e5 N s/m; up to 1e8 N s/m"
_ROLL = "[DER] rail roll inertia rho I l_s and pad roll stiffness k w^2/12 of 33-72 kg/m rails (the rail in torsion holds 0.57-2.2 times it); two decades either side"
_COUPLING = "[EST] coupling springs: the identified presets hold 5e5-1e7 N/m and 4e2-1.1e4 N m/rad; up to 1e10"
_RAIL = ("[EST] around the 60E1 data of parameters.md (shared); EN 13674-1 rails 33-72 kg/m (A 4.3e-3-9.3e-3 m^2, I_y 3e-6-4e-5 m^4, I_z 5e-7-7e-6 m^4), "
         "crown radii 80-600 mm; widened")
_KAPPA = "[EST] Timoshenko shear coefficients of rail sections 0.3-0.6 (Cowper); widened to 0.1-1"
_SUPPORT = ("[EST] widened from parameters.md (shared): pads 50-1500 MN/m, pad damping 15-75 kN s/m, half sleepers 35-170 kg, ballast 20-500 MN/m "
            "per rail seat (Knothe and Grassie 1993; Esveld, Modern Railway Track); widened")
_TRACK = ("[EST] sleeper spacings 0.5-0.75 m, contact-point spacing gauge + ~70 mm for 1000-1676 mm gauges, "
          "static track stiffness per wheel 20-300 kN/mm (Esveld, Modern Railway Track); widened")
_MU = "[EST] wheel-rail friction 0.05 (leaves, wet) to 0.6 (dry, sanded) (Iwnicki, ch. 7); widened to 0.01-1"
_S0 = "[DER] radius of inertia about the rail foot of 33-72 kg/m rails, 0.06-0.12 m; widened"


def quantity_fields(cls):
    """Numeric fields of a parameter dataclass (those with a ``unit``)."""
    return [f for f in dataclasses.fields(cls) if "unit" in f.metadata]


# --------------------------------------------------------------------------- wheelset
@dataclass(frozen=True)
class Material:
    """Isotropic elastic material."""

    E: float = _pos("Pa", "Young's modulus",
        p=(100000000000.0, 250000000000.0, _STEEL))
    G: float = _pos("Pa", "shear (Kirchhoff) modulus",
        p=(40000000000.0, 100000000000.0, _STEEL))
    rho: float = _pos("kg/m^3", "density",
        p=(7000, 8500, _STEEL))
    nu: float = _q("1", 0.0, False, False, "Poisson's ratio, [0, 0.5)",
        p=(0.2, 0.4, _STEEL))


@dataclass(frozen=True)
class Segment:
    """Cylindrical segment of the stepped axle, listed from the left end (y = 0)."""

    length: float = _pos("m", "segment length l_i",
        p=(0.005, 2.5, _AXLE))
    diameter: float = _pos("m", "segment diameter",
        p=(0.05, 0.35, _AXLE))


@dataclass(frozen=True)
class Ring:
    """Rigid ring (wheel or brake disk) on a massless elastic membrane (Sec. 2)."""

    kind: str = field(metadata={"choices": ("wheel", "disk"), "doc": "wheel or disk"})
    position: float = _pos("m", "axial position y of the attachment cross-section",
        p=(0.0, 3.0, _AXLE))
    mass: float = _pos("kg", "ring mass m_i",
        p=(10, 1500, _RING))
    diametral_inertia: float = _pos("kg*m^2", "diametral moment of inertia J_i",
        p=(0.05, 300, _RING))
    polar_inertia: float = _pos("kg*m^2", "polar moment of inertia I_0i",
        p=(0.1, 600, _RING))
    membrane_stiffness: float = _q("N*m/rad", 0.0, True, True,
                                   "bending stiffness mu_i of the membrane (inf = rigid fit)",
                                   p=(1e6, 1e11, _MEMBRANE))
    axial_stiffness: float = _q("N/m", 0.0, True, True,
                                "axial stiffness of the membrane (inf = rigid)", p=(1e6, 1e12, _MEMBRANE))
    eccentricity: float = _nonneg(
        "m", "static unbalance: radial eccentricity eps_li of the centre of gravity, (3.2)_5",
        p=(0.0, 0.01, _UNB), default=0.0)
    unbalance_phase: float = _nonneg(
        "rad", "phase Delta_li of the eccentricity on wheelset 1, (3.2)_5",
        p=(0.0, 6.283185307179586, _PHASE), default=0.0)
    I_xy: float = _q("kg*m^2", -float("inf"), True, False,
                     "dynamic unbalance: product of inertia I_xy of the ring, (3.2)_7-_8",
                     p=(-1.0, 1.0, _DYN_UNB), default=0.0)
    I_xz: float = _q("kg*m^2", -float("inf"), True, False,
                     "dynamic unbalance: product of inertia I_xz of the ring, (3.2)_7",
                     p=(-1.0, 1.0, _DYN_UNB), default=0.0)
    I_yz: float = _q("kg*m^2", -float("inf"), True, False,
                     "dynamic unbalance: product of inertia I_yz of the ring, (3.2)_7-_8",
                     p=(-1.0, 1.0, _DYN_UNB), default=0.0)


@dataclass(frozen=True)
class AxleBox:
    """Axle box (roll-bearing housing) at each end of the axle (bodies 1, n+4)."""

    mass: float = _pos("kg", "m_1 = m_{n+4}",
        p=(10, 500, _BOX))
    diametral_inertia: float = _nonneg("kg*m^2", "J_1 = J_{n+4}",
        p=(0, 50, _BOX))
    polar_inertia: float = _nonneg("kg*m^2", "I_01 = I_0,n+4 (rotating part)",
        p=(0, 10, _BOX))
    bearing_damping: float = _nonneg("N*m*s/rad", "absolute bearing damping D_1 = D_{n+4}",
        p=(0, 10000.0, _BOX))


@dataclass(frozen=True)
class Wheelset:
    """Stepped rotating shaft with rings and axle boxes (Sec. 3, (3.1), (3.2))."""

    segments: tuple = field(metadata={"item": Segment, "doc": "axle segments, left to right"})
    rings: tuple = field(metadata={"item": Ring, "doc": "wheels and brake disks, left to right"})
    axle_box: AxleBox = field(metadata={"item": AxleBox})
    material: Material = field(metadata={"item": Material})
    bending_viscosity: float = _nonneg("s", "Voigt coefficient e in (3.1)_1",
        p=(0, 0.001, _VOIGT))
    torsion_viscosity: float = _nonneg("s", "Voigt coefficient tau in (3.1)_2",
        p=(0, 0.001, _VOIGT))
    axle_length: float = _pos("m", "total axle length; the segment lengths must add up to it",
                              p=(1.0, 3.0, _AXLE), default=None)

    @property
    def length(self) -> float:
        """Total axle length (m)."""
        return float(sum(s.length for s in self.segments))


@dataclass(frozen=True)
class Suspension:
    """Visco-elastic suspension element set (one axle box, or one side)."""

    kz: float = _pos("N/m", "vertical stiffness",
        p=(10000.0, 1000000000.0, _SUSP))
    kx: float = _pos("N/m", "longitudinal stiffness",
        p=(10000.0, 1000000000.0, _SUSP))
    ky: float = _pos("N/m", "lateral stiffness",
        p=(10000.0, 1000000000.0, _SUSP))
    dz: float = _nonneg("N*s/m", "vertical damping",
        p=(0, 2000000.0, _SUSP))
    dx: float = _nonneg("N*s/m", "longitudinal damping",
        p=(0, 2000000.0, _SUSP))
    dy: float = _nonneg("N*s/m", "lateral damping",
        p=(0, 2000000.0, _SUSP))


@dataclass(frozen=True)
class Frame:
    """Rigid bogie frame, body (5B), 6 DOF."""

    mass: float = _pos("kg", "m_A5",
        p=(300, 20000.0, _FRAME))
    Ix: float = _pos("kg*m^2", "roll inertia",
        p=(50, 50000.0, _FRAME))
    Iy: float = _pos("kg*m^2", "pitch inertia (about the axis parallel to the axles)",
        p=(50, 50000.0, _FRAME))
    Iz: float = _pos("kg*m^2", "yaw inertia",
        p=(50, 50000.0, _FRAME))
    half_wheelbase: float = _pos("m", "b (wheelbase 2b)",
        p=(0.5, 2.0, _FRAME))
    secondary_half_span: float = _pos("m", "lateral half distance of the secondary springs",
        p=(0.2, 1.5, _FRAME))


@dataclass(frozen=True)
class WheelProfile:
    """Conical tread with flange fillet, contact geometry of (2.3)."""

    radius: float = _pos("m", "nominal rolling radius r0",
        p=(0.15, 0.65, _WHEEL_R))
    cone_angle: float = _pos("rad", "nominal cone angle delta",
        p=(0.001, 0.5, _PROFILE))
    transverse_radius: float = _q("m", 0.0, True, True, "tread transverse radius (inf = cone)",
        p=(0.05, 100.0, _PROFILE))
    y_e: float = _nonneg("m", "outer edge of the conical tread, from the flange back",
        p=(0, 0.2, _PROFILE))
    y_f: float = _nonneg("m", "start of the flange fillet",
        p=(0, 0.2, _PROFILE))
    y_0: float = _nonneg("m", "nominal contact position",
        p=(0, 0.2, _PROFILE))
    a_p: float = _pos("m", "fillet shape parameter a_p of (2.3)",
        p=(0.0001, 0.05, _PROFILE))
    b_p: float = _pos("m", "fillet shape parameter b_p of (2.3)",
        p=(0.0001, 0.05, _PROFILE))


@dataclass(frozen=True)
class Bogie:
    """A bogie: two identical wheelsets, suspensions and frame."""

    name: str = field(metadata={"doc": "preset name"})
    wheelset: Wheelset = field(metadata={"item": Wheelset})
    primary: Suspension = field(metadata={"item": Suspension, "doc": "per axle box"})
    secondary: Suspension = field(metadata={"item": Suspension, "doc": "per side"})
    frame: Frame = field(metadata={"item": Frame})
    wheel: WheelProfile = field(metadata={"item": WheelProfile})
    static_wheel_load: float = _pos("N", "static vertical wheel load G_w",
        p=(5000.0, 200000.0, _LOAD))
    cg_height: float = _pos("m", "height above the rails of the centre of gravity of the mass carried per "
                            "wheelset (load transfer on curves)", p=(0.3, 3.0, _CG), default=1.5)
    unbalance_phase_offset: float = _nonneg("rad", "phase of wheelset 2's unbalances relative to wheelset 1's",
                                            p=(0.0, 6.283185307179586, _PHASE), default=0.0)
    car_body_half_mass: float = _nonneg(
        "kg", "half of the car-body mass carried by this bogie: the centrifugal force and the cant's gravity "
        "component act on it and on the frame, (3.3)", p=(1000.0, 60000.0, _CAR), default=19000.0)


# --------------------------------------------------------------------------- track
@dataclass(frozen=True)
class VerticalCushion:
    """Vertical parameters of one dynamic cushion at one position, (2.1) with t = V.

    Body 1 (layer below: sleeper with participating ballast) is split into a left
    and a right half (bodies 1lL, 1lR), each of mass m1/2 on a ground spring k1/2,
    so that (2.1) holds with m1, k1, d1 as given.  Bodies 2 (rail at pad level,
    mass m2) and 3 (rail at the contact point, mass m3) exist on each side.
    """

    m1: float = _pos("kg",
        p=(0.1, 10000.0, _CUSHION_M))
    m2: float = _pos("kg",
        p=(0.1, 10000.0, _CUSHION_M))
    m3: float = _pos("kg",
        p=(0.1, 10000.0, _CUSHION_M))
    k1: float = _pos("N/m",
        p=(100000.0, 100000000000.0, _CUSHION_K))
    k2: float = _pos("N/m",
        p=(100000.0, 100000000000.0, _CUSHION_K))
    k3: float = _pos("N/m",
        p=(100000.0, 100000000000.0, _CUSHION_K))
    d1: float = _nonneg("N*s/m",
        p=(0, 100000000.0, _CUSHION_D))
    d2: float = _nonneg("N*s/m",
        p=(0, 100000000.0, _CUSHION_D))
    d3: float = _nonneg("N*s/m",
        p=(0, 100000000.0, _CUSHION_D))


@dataclass(frozen=True)
class LateralCushion:
    """Lateral parameters of one dynamic cushion at one position, (2.1) with t = L.

    Body 1 (sleeper, mass m1) is common to both rails; bodies 2, 3 on each side
    translate, body 4 (the rail) rolls about S with inertia m4 and stiffness k4.
    """

    m1: float = _pos("kg",
        p=(0.1, 10000.0, _CUSHION_M))
    m2: float = _pos("kg",
        p=(0.1, 10000.0, _CUSHION_M))
    m3: float = _pos("kg",
        p=(0.1, 10000.0, _CUSHION_M))
    m4: float = _pos("kg*m^2", "rail roll inertia",
        p=(0.0001, 10, _ROLL))
    k1: float = _pos("N/m",
        p=(100000.0, 100000000000.0, _CUSHION_K))
    k2: float = _pos("N/m",
        p=(100000.0, 100000000000.0, _CUSHION_K))
    k3: float = _pos("N/m",
        p=(100000.0, 100000000000.0, _CUSHION_K))
    k4: float = _pos("N*m/rad", "rail roll stiffness",
        p=(1000.0, 1000000000.0, _ROLL))
    d1: float = _nonneg("N*s/m",
        p=(0, 100000000.0, _CUSHION_D))
    d2: float = _nonneg("N*s/m",
        p=(0, 100000000.0, _CUSHION_D))
    d3: float = _nonneg("N*s/m",
        p=(0, 100000000.0, _CUSHION_D))
    d4: float = _nonneg("N*m*s/rad",
        p=(0, 1000000.0, _ROLL))


@dataclass(frozen=True)
class Cushion:
    """Both parameter sets of (2.2): over the sleeper (s) and between the sleepers (b)."""

    vertical_over_sleeper: VerticalCushion = field(metadata={"item": VerticalCushion})
    vertical_between_sleepers: VerticalCushion = field(metadata={"item": VerticalCushion})
    lateral_over_sleeper: LateralCushion = field(metadata={"item": LateralCushion})
    lateral_between_sleepers: LateralCushion = field(metadata={"item": LateralCushion})


@dataclass(frozen=True)
class Coupling:
    """Springs coupling the two cushions (Sec. 2)."""

    k_cy: float = _nonneg("N/m", "vertical flexural coupling",
        p=(0, 10000000000.0, _COUPLING))
    k_cl: float = _nonneg("N/m", "lateral flexural coupling",
        p=(0, 10000000000.0, _COUPLING))
    k_ct: float = _nonneg("N*m/rad", "rail torsional coupling",
        p=(0, 100000000.0, _COUPLING))


@dataclass(frozen=True)
class RailSection:
    """Rail cross-section for the reference track model (UIC60 = 60E1)."""

    E: float = _pos("Pa",
        p=(150000000000.0, 250000000000.0, _RAIL))
    G: float = _pos("Pa",
        p=(50000000000.0, 100000000000.0, _RAIL))
    nu: float = _q("1", 0.0, False, False, "Poisson's ratio, [0, 0.5)",
        p=(0.2, 0.4, _RAIL))
    mass_per_length: float = _pos("kg/m",
        p=(20, 100, _RAIL))
    area: float = _pos("m^2",
        p=(0.0025, 0.013, _RAIL))
    I_vertical: float = _pos("m^4", "second moment for vertical bending (about the horizontal axis)",
        p=(1e-06, 0.0001, _RAIL))
    I_lateral: float = _pos("m^4", "second moment for lateral bending",
        p=(1e-07, 5e-05, _RAIL))
    torsion_constant: float = _pos("m^4",
        p=(1e-07, 2e-05, _RAIL))
    shear_coefficient_vertical: float = _pos("1", "Timoshenko kappa, vertical",
        p=(0.1, 1.0, _KAPPA))
    shear_coefficient_lateral: float = _pos("1", "Timoshenko kappa, lateral",
        p=(0.1, 1.0, _KAPPA))
    head_radius: float = _pos("m", "rail head transverse radius r_r at the contact point",
        p=(0.05, 1.0, _RAIL))


@dataclass(frozen=True)
class Support:
    """Discrete support per rail seat for the reference model: pad - sleeper - ballast."""

    pad_k_vertical: float = _pos("N/m",
        p=(10000000.0, 5000000000.0, _SUPPORT))
    pad_d_vertical: float = _nonneg("N*s/m",
        p=(0, 1000000.0, _SUPPORT))
    pad_k_lateral: float = _pos("N/m",
        p=(1000000.0, 5000000000.0, _SUPPORT))
    pad_d_lateral: float = _nonneg("N*s/m",
        p=(0, 1000000.0, _SUPPORT))
    sleeper_mass: float = _pos("kg", "half-sleeper mass per rail seat",
        p=(10, 500, _SUPPORT))
    ballast_k_vertical: float = _pos("N/m",
        p=(1000000.0, 2000000000.0, _SUPPORT))
    ballast_d_vertical: float = _nonneg("N*s/m",
        p=(0, 1000000.0, _SUPPORT))
    ballast_k_lateral: float = _pos("N/m",
        p=(1000000.0, 2000000000.0, _SUPPORT))
    ballast_d_lateral: float = _nonneg("N*s/m",
        p=(0, 1000000.0, _SUPPORT))


@dataclass(frozen=True)
class Track:
    """A track type: cushions of (2.1)-(2.2), couplings, and the reference model data."""

    name: str = field(metadata={"doc": "preset name"})
    sleeper_spacing: float = _pos("m", "l_s",
        p=(0.4, 1.0, _TRACK))
    rail_spacing: float = _pos("m", "nominal distance a between the contact points",
        p=(0.9, 1.8, _TRACK))
    s0: float = _pos("m", "radius of inertia of the rail section about the foot, S",
        p=(0.02, 0.3, _S0))
    friction_coefficient: float = _pos("1", "wheel-rail friction coefficient mu",
        p=(0.01, 1.0, _MU))
    nominal_static_stiffness: float = _pos("N/m", "target static vertical stiffness (paper)",
        p=(10000000.0, 2000000000.0, _TRACK))
    cushion: Cushion = field(metadata={"item": Cushion})
    coupling: Coupling = field(metadata={"item": Coupling})
    rail: RailSection = field(metadata={"item": RailSection})
    support: Support = field(metadata={"item": Support})
