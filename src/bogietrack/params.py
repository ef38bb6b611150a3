"""Frozen parameter dataclasses for every part of the bogie-track model.

All quantities are SI. Each numeric field carries its unit and its allowed range
in the field metadata (``unit``, ``low``, ``low_open``, ``inf``), which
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


def _q(unit, low=0.0, low_open=True, inf=False, doc=""):
    """A numeric field with unit and allowed range in its metadata."""
    return field(metadata={"unit": unit, "low": low, "low_open": low_open,
                           "inf": inf, "doc": doc})


def _pos(unit, doc=""):
    return _q(unit, 0.0, True, False, doc)


def _nonneg(unit, doc=""):
    return _q(unit, 0.0, False, False, doc)


def quantity_fields(cls):
    """Numeric fields of a parameter dataclass (those with a ``unit``)."""
    return [f for f in dataclasses.fields(cls) if "unit" in f.metadata]


# --------------------------------------------------------------------------- wheelset
@dataclass(frozen=True)
class Material:
    """Isotropic elastic material."""

    E: float = _pos("Pa", "Young's modulus")
    G: float = _pos("Pa", "shear (Kirchhoff) modulus")
    rho: float = _pos("kg/m^3", "density")
    nu: float = _q("1", 0.0, False, False, "Poisson's ratio, [0, 0.5)")


@dataclass(frozen=True)
class Segment:
    """Cylindrical segment of the stepped axle, listed from the left end (y = 0)."""

    length: float = _pos("m", "segment length l_i")
    diameter: float = _pos("m", "segment diameter")


@dataclass(frozen=True)
class Ring:
    """Rigid ring (wheel or brake disk) on a massless elastic membrane (Sec. 2)."""

    kind: str = field(metadata={"choices": ("wheel", "disk"), "doc": "wheel or disk"})
    position: float = _pos("m", "axial position y of the attachment cross-section")
    mass: float = _pos("kg", "ring mass m_i")
    diametral_inertia: float = _pos("kg*m^2", "diametral moment of inertia J_i")
    polar_inertia: float = _pos("kg*m^2", "polar moment of inertia I_0i")
    membrane_stiffness: float = _q("N*m/rad", 0.0, True, True,
                                   "bending stiffness mu_i of the membrane (inf = rigid fit)")
    axial_stiffness: float = _q("N/m", 0.0, True, True,
                                "axial stiffness of the membrane (inf = rigid)")
    eccentricity: float = field(default=0.0, metadata={
        "unit": "m", "low": 0.0, "low_open": False, "inf": False,
        "doc": "static unbalance: radial eccentricity eps_li of the centre of gravity, (3.2)_5"})
    unbalance_phase: float = field(default=0.0, metadata={
        "unit": "rad", "low": 0.0, "low_open": False, "inf": False,
        "doc": "phase Delta_li of the eccentricity on wheelset 1, (3.2)_5"})
    I_xy: float = field(default=0.0, metadata={
        "unit": "kg*m^2", "low": -float("inf"), "low_open": True, "inf": False,
        "doc": "dynamic unbalance: product of inertia I_xy of the ring, (3.2)_7-_8"})
    I_xz: float = field(default=0.0, metadata={
        "unit": "kg*m^2", "low": -float("inf"), "low_open": True, "inf": False,
        "doc": "dynamic unbalance: product of inertia I_xz of the ring, (3.2)_7"})
    I_yz: float = field(default=0.0, metadata={
        "unit": "kg*m^2", "low": -float("inf"), "low_open": True, "inf": False,
        "doc": "dynamic unbalance: product of inertia I_yz of the ring, (3.2)_7-_8"})


@dataclass(frozen=True)
class AxleBox:
    """Axle box (roll-bearing housing) at each end of the axle (bodies 1, n+4)."""

    mass: float = _pos("kg", "m_1 = m_{n+4}")
    diametral_inertia: float = _nonneg("kg*m^2", "J_1 = J_{n+4}")
    polar_inertia: float = _nonneg("kg*m^2", "I_01 = I_0,n+4 (rotating part)")
    bearing_damping: float = _nonneg("N*m*s/rad", "absolute bearing damping D_1 = D_{n+4}")


@dataclass(frozen=True)
class Wheelset:
    """Stepped rotating shaft with rings and axle boxes (Sec. 3, (3.1), (3.2))."""

    segments: tuple = field(metadata={"item": Segment, "doc": "axle segments, left to right"})
    rings: tuple = field(metadata={"item": Ring, "doc": "wheels and brake disks, left to right"})
    axle_box: AxleBox = field(metadata={"item": AxleBox})
    material: Material = field(metadata={"item": Material})
    bending_viscosity: float = _nonneg("s", "Voigt coefficient e in (3.1)_1")
    torsion_viscosity: float = _nonneg("s", "Voigt coefficient tau in (3.1)_2")
    axle_length: float = field(default=None, metadata={
        "unit": "m", "low": 0.0, "low_open": True, "inf": False,
        "doc": "total axle length; the segment lengths must add up to it"})

    @property
    def length(self) -> float:
        """Total axle length (m)."""
        return float(sum(s.length for s in self.segments))


@dataclass(frozen=True)
class Suspension:
    """Visco-elastic suspension element set (one axle box, or one side)."""

    kz: float = _pos("N/m", "vertical stiffness")
    kx: float = _pos("N/m", "longitudinal stiffness")
    ky: float = _pos("N/m", "lateral stiffness")
    dz: float = _nonneg("N*s/m", "vertical damping")
    dx: float = _nonneg("N*s/m", "longitudinal damping")
    dy: float = _nonneg("N*s/m", "lateral damping")


@dataclass(frozen=True)
class Frame:
    """Rigid bogie frame, body (5B), 6 DOF."""

    mass: float = _pos("kg", "m_A5")
    Ix: float = _pos("kg*m^2", "roll inertia")
    Iy: float = _pos("kg*m^2", "pitch inertia (about the axis parallel to the axles)")
    Iz: float = _pos("kg*m^2", "yaw inertia")
    half_wheelbase: float = _pos("m", "b (wheelbase 2b)")
    secondary_half_span: float = _pos("m", "lateral half distance of the secondary springs")


@dataclass(frozen=True)
class WheelProfile:
    """Conical tread with flange fillet, contact geometry of (2.3)."""

    radius: float = _pos("m", "nominal rolling radius r0")
    cone_angle: float = _pos("rad", "nominal cone angle delta")
    transverse_radius: float = _q("m", 0.0, True, True, "tread transverse radius (inf = cone)")
    y_e: float = _nonneg("m", "outer edge of the conical tread, from the flange back")
    y_f: float = _nonneg("m", "start of the flange fillet")
    y_0: float = _nonneg("m", "nominal contact position")
    a_p: float = _pos("m", "fillet shape parameter a_p of (2.3)")
    b_p: float = _pos("m", "fillet shape parameter b_p of (2.3)")


@dataclass(frozen=True)
class Bogie:
    """A bogie: two identical wheelsets, suspensions and frame."""

    name: str = field(metadata={"doc": "preset name"})
    wheelset: Wheelset = field(metadata={"item": Wheelset})
    primary: Suspension = field(metadata={"item": Suspension, "doc": "per axle box"})
    secondary: Suspension = field(metadata={"item": Suspension, "doc": "per side"})
    frame: Frame = field(metadata={"item": Frame})
    wheel: WheelProfile = field(metadata={"item": WheelProfile})
    static_wheel_load: float = _pos("N", "static vertical wheel load G_w")
    cg_height: float = field(default=1.5, metadata={
        "unit": "m", "low": 0.0, "low_open": True, "inf": False,
        "doc": "height above the rails of the centre of gravity of the mass carried per wheelset "
               "(load transfer on curves)"})
    unbalance_phase_offset: float = field(default=0.0, metadata={
        "unit": "rad", "low": 0.0, "low_open": False, "inf": False,
        "doc": "phase of wheelset 2's unbalances relative to wheelset 1's"})
    car_body_half_mass: float = field(default=19000.0, metadata={
        "unit": "kg", "low": 0.0, "low_open": False, "inf": False,
        "doc": "half of the car-body mass carried by this bogie: the centrifugal force and the "
               "cant's gravity component act on it and on the frame, (3.3)"})


# --------------------------------------------------------------------------- track
@dataclass(frozen=True)
class VerticalCushion:
    """Vertical parameters of one dynamic cushion at one position, (2.1) with t = V.

    Body 1 (layer below: sleeper with participating ballast) is split into a left
    and a right half (bodies 1lL, 1lR), each of mass m1/2 on a ground spring k1/2,
    so that (2.1) holds with m1, k1, d1 as given.  Bodies 2 (rail at pad level,
    mass m2) and 3 (rail at the contact point, mass m3) exist on each side.
    """

    m1: float = _pos("kg")
    m2: float = _pos("kg")
    m3: float = _pos("kg")
    k1: float = _pos("N/m")
    k2: float = _pos("N/m")
    k3: float = _pos("N/m")
    d1: float = _nonneg("N*s/m")
    d2: float = _nonneg("N*s/m")
    d3: float = _nonneg("N*s/m")


@dataclass(frozen=True)
class LateralCushion:
    """Lateral parameters of one dynamic cushion at one position, (2.1) with t = L.

    Body 1 (sleeper, mass m1) is common to both rails; bodies 2, 3 on each side
    translate, body 4 (the rail) rolls about S with inertia m4 and stiffness k4.
    """

    m1: float = _pos("kg")
    m2: float = _pos("kg")
    m3: float = _pos("kg")
    m4: float = _pos("kg*m^2", "rail roll inertia")
    k1: float = _pos("N/m")
    k2: float = _pos("N/m")
    k3: float = _pos("N/m")
    k4: float = _pos("N*m/rad", "rail roll stiffness")
    d1: float = _nonneg("N*s/m")
    d2: float = _nonneg("N*s/m")
    d3: float = _nonneg("N*s/m")
    d4: float = _nonneg("N*m*s/rad")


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

    k_cy: float = _nonneg("N/m", "vertical flexural coupling")
    k_cl: float = _nonneg("N/m", "lateral flexural coupling")
    k_ct: float = _nonneg("N*m/rad", "rail torsional coupling")


@dataclass(frozen=True)
class RailSection:
    """Rail cross-section for the reference track model (UIC60 = 60E1)."""

    E: float = _pos("Pa")
    G: float = _pos("Pa")
    nu: float = _q("1", 0.0, False, False, "Poisson's ratio, [0, 0.5)")
    mass_per_length: float = _pos("kg/m")
    area: float = _pos("m^2")
    I_vertical: float = _pos("m^4", "second moment for vertical bending (about the horizontal axis)")
    I_lateral: float = _pos("m^4", "second moment for lateral bending")
    torsion_constant: float = _pos("m^4")
    shear_coefficient_vertical: float = _pos("1", "Timoshenko kappa, vertical")
    shear_coefficient_lateral: float = _pos("1", "Timoshenko kappa, lateral")
    head_radius: float = _pos("m", "rail head transverse radius r_r at the contact point")


@dataclass(frozen=True)
class Support:
    """Discrete support per rail seat for the reference model: pad - sleeper - ballast."""

    pad_k_vertical: float = _pos("N/m")
    pad_d_vertical: float = _nonneg("N*s/m")
    pad_k_lateral: float = _pos("N/m")
    pad_d_lateral: float = _nonneg("N*s/m")
    sleeper_mass: float = _pos("kg", "half-sleeper mass per rail seat")
    ballast_k_vertical: float = _pos("N/m")
    ballast_d_vertical: float = _nonneg("N*s/m")
    ballast_k_lateral: float = _pos("N/m")
    ballast_d_lateral: float = _nonneg("N*s/m")


@dataclass(frozen=True)
class Track:
    """A track type: cushions of (2.1)-(2.2), couplings, and the reference model data."""

    name: str = field(metadata={"doc": "preset name"})
    sleeper_spacing: float = _pos("m", "l_s")
    rail_spacing: float = _pos("m", "nominal distance a between the contact points")
    s0: float = _pos("m", "radius of inertia of the rail section about the foot, S")
    friction_coefficient: float = _pos("1", "wheel-rail friction coefficient mu")
    nominal_static_stiffness: float = _pos("N/m", "target static vertical stiffness (paper)")
    cushion: Cushion = field(metadata={"item": Cushion})
    coupling: Coupling = field(metadata={"item": Coupling})
    rail: RailSection = field(metadata={"item": RailSection})
    support: Support = field(metadata={"item": Support})
