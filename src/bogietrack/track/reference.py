"""Reference track model: Timoshenko rail on discrete pad-sleeper-ballast supports.

The independent, detailed track model into which the "dynamic cushion" of Sec. 2
of the paper is fitted; it gives what a hammer test measures (Figs. 2, 3):
point and transfer receptances of one rail, over a sleeper and between
sleepers, vertically and laterally.  Details and verification:
``docs/reference.md``.

Model: one infinite UIC60 rail as a Timoshenko beam (shear, rotary inertia) on
a support at every sleeper: pad (spring + dashpot), rigid half-sleeper mass,
ballast (spring + dashpot) to rigid ground; vertical and lateral uncoupled,
same topology, own parameters; no rail roll in the bending model (the rail's torsion
on its roll supports is a separate closed-form model, :func:`torsion_receptance`).  A small hysteretic rail
loss factor (``RAIL_LOSS_FACTOR``) keeps the pinned-pinned peak finite (the
pinned-pinned mode has nodes at the sleepers: with an undamped rail the
mid-span receptance of the infinite track is singular there).

Discretisation: 2-node Timoshenko elements with interdependent interpolation
(Friedman & Kosmatka, Comput. Struct. 47 (1993) 473-481): exact stiffness (no
locking, exact statics), consistent mass; frequency-independent matrices, so
the model is a plain FE model checked by mesh refinement (frequency error
O(h^2), hence ``DEFAULT_ELEMENTS_PER_BAY = 32``).  The semi-infinite periodic
track beyond a bay boundary is represented exactly by its Floquet-wave dynamic
stiffness (``_termination`` in the source): the point receptance follows by condensation
alone, vectorised over frequency; transfer receptances mesh ``n_bays`` bays
explicitly (banded solve per frequency) between the exact terminations.

Resonances (:func:`resonances`) are the peaks of the damped receptance; the
peak detection and the prominence measure are in :mod:`bogietrack.numerics`
(``find_peaks_resonances``, ``peak_prominence``).

Conventions: SI units; ``x(t) = Re(X exp(j w t))``; receptance ``X / F`` (m/N).
"""

from __future__ import annotations

import dataclasses
import functools
import math
from types import SimpleNamespace

import numpy as np
import scipy.sparse as sp
from scipy.linalg import solve_banded

from .._validation import ParameterError as _ParameterError
from .._validation import check_choice as _check_choice, check_freqs as _check_freqs
from .._validation import check_int as _check_int, check_number as _check_number
from ..params import RailSection as _RailSection, Support as _Support
from ..numerics import find_peaks_resonances as _find_peaks_resonances
from ..numerics import peak_prominence as _peak_prominence

__all__ = [
    "receptance", "static_stiffness", "resonances",
    "winkler_receptance", "winkler_static_stiffness",
    "pinned_pinned_frequency_timoshenko", "timoshenko_element_matrices",
    "beam_properties", "support_parameters", "DEFAULT_N_BAYS", "DEFAULT_ELEMENTS_PER_BAY",
    "torsion_receptance", "roll_support", "FOOT_WIDTH",
]

#: Default number of explicitly meshed bays for transfer receptances.
DEFAULT_N_BAYS = 10
#: Default number of rail elements per bay (even, so that mid-span is a node).
DEFAULT_ELEMENTS_PER_BAY = 32
#: Default hysteretic loss factor of the rail (bending and shear stiffness).
RAIL_LOSS_FACTOR = 0.01

_DIRECTIONS = ("vertical", "lateral")
_POSITIONS = ("over_sleeper", "between_sleepers")
_ENDS = ("periodic", "free")


# --------------------------------------------------------------------------- validation
def _check_rail(rail):
    if not isinstance(rail, _RailSection):
        raise _ParameterError("rail", rail, "must be a bogietrack.params.RailSection")
    for f in ("E", "G", "mass_per_length", "area", "I_vertical", "I_lateral",
              "shear_coefficient_vertical", "shear_coefficient_lateral"):
        _check_number(f"rail.{f}", getattr(rail, f), low=0.0, low_open=True)
    return rail


def _check_support(support):
    if not isinstance(support, _Support):
        raise _ParameterError("support", support, "must be a bogietrack.params.Support")
    for f in ("pad_k_vertical", "pad_k_lateral", "sleeper_mass",
              "ballast_k_vertical", "ballast_k_lateral"):
        _check_number(f"support.{f}", getattr(support, f), low=0.0, low_open=True)
    for f in ("pad_d_vertical", "pad_d_lateral", "ballast_d_vertical", "ballast_d_lateral"):
        _check_number(f"support.{f}", getattr(support, f), low=0.0)
    return support


# --------------------------------------------------------------------------- closed forms
def beam_properties(rail, direction):
    """Timoshenko properties of the rail in one bending plane.

    Parameters
    ----------
    rail : RailSection
    direction : {"vertical", "lateral"}

    Returns
    -------
    tuple of float
        ``(EI, kappa G A, m, rho I)`` in N m^2, N, kg/m, kg m.
    """
    I = rail.I_vertical if direction == "vertical" else rail.I_lateral
    kappa = (rail.shear_coefficient_vertical if direction == "vertical"
             else rail.shear_coefficient_lateral)
    rho = rail.mass_per_length / rail.area
    return rail.E * I, kappa * rail.G * rail.area, rail.mass_per_length, rho * I


def pinned_pinned_frequency_timoshenko(rail, sleeper_spacing, direction="vertical"):
    """First natural frequency of a simply supported Timoshenko beam of span ``l_s``.

    Lower root of the Timoshenko frequency equation for the wavenumber
    ``k = pi / l_s``::

        (rho I m / (kappa G A)) w^4 - (m + rho I k^2 (1 + E / (kappa G))) w^2 + E I k^4 = 0

    with ``m`` the mass per length and ``rho = m / A``.  This is the classical
    estimate of the track's pinned-pinned frequency (wavelength ``2 l_s``).

    Parameters
    ----------
    rail : RailSection
        Rail cross-section.
    sleeper_spacing : float
        Span ``l_s`` (m).
    direction : {"vertical", "lateral"}
        Bending plane (selects ``I`` and ``kappa``).

    Returns
    -------
    float
        Frequency in Hz.
    """
    _check_rail(rail)
    _check_choice("direction", direction, _DIRECTIONS)
    ls = _check_number("sleeper_spacing", sleeper_spacing, low=0.0, low_open=True)
    EI, kGA, m, rhoI = beam_properties(rail, direction)
    k = math.pi / ls
    a = rhoI * m / kGA
    b = m + rhoI * k ** 2 + m * EI * k ** 2 / kGA   # rho I k^2 E/(kappa G) = m EI k^2 / kGA
    c = EI * k ** 4
    w2 = 2.0 * c / (b + math.sqrt(b * b - 4.0 * a * c))   # lower root, cancellation-free
    return math.sqrt(w2) / (2.0 * math.pi)


def winkler_static_stiffness(EI, foundation_stiffness):
    """Static point stiffness ``8 E I beta^3`` of an Euler beam on a Winkler foundation.

    Parameters
    ----------
    EI : float
        Bending stiffness (N m^2).
    foundation_stiffness : float
        Foundation modulus ``k`` (N/m per m of beam, i.e. N/m^2).

    Returns
    -------
    float
        Stiffness in N/m, with ``beta = (k / (4 E I))**0.25``.
    """
    EI = _check_number("EI", EI, low=0.0, low_open=True)
    k = _check_number("foundation_stiffness", foundation_stiffness, low=0.0, low_open=True)
    beta = (k / (4.0 * EI)) ** 0.25
    return 8.0 * EI * beta ** 3


def winkler_receptance(EI, mass_per_length, foundation_stiffness, freqs, foundation_damping=0.0):
    """Point receptance of an infinite Euler beam on a damped Winkler foundation.

    Solves ``EI w'''' + (k + j w c - m w^2) w = F delta(x)``; with the two roots
    ``g1, g2`` of ``g^4 = -(k + j w c - m w^2) / EI`` that decay (or, undamped,
    radiate) away from the load, ``w(0) / F = 1 / (2 EI g1 g2 (g1 + g2))``,
    which is ``1 / (8 EI beta^3)`` at ``w = 0``.

    Parameters
    ----------
    EI : float
        Bending stiffness (N m^2).
    mass_per_length : float
        Beam mass per length (kg/m).
    foundation_stiffness : float
        Foundation modulus ``k`` (N/m^2).
    freqs : array_like
        Frequencies (Hz), >= 0.
    foundation_damping : float, optional
        Viscous foundation damping ``c`` per length (N s/m^2).

    Returns
    -------
    numpy.ndarray
        Complex receptance (m/N), convention ``exp(j w t)``.
    """
    EI = _check_number("EI", EI, low=0.0, low_open=True)
    m = _check_number("mass_per_length", mass_per_length, low=0.0, low_open=True)
    k = _check_number("foundation_stiffness", foundation_stiffness, low=0.0, low_open=True)
    c = _check_number("foundation_damping", foundation_damping, low=0.0)
    f = _check_freqs(freqs)
    w = 2.0 * np.pi * f
    kd = k + 1j * w * c - m * w ** 2
    q = (-kd / EI).astype(complex)
    r0 = q ** 0.25                          # principal fourth root
    roots = r0[:, None] * np.array([1, 1j, -1, -1j])[None, :]
    # decaying roots: Re > 0; for a purely propagating root (Re == 0) take the
    # outgoing wave exp(-j kappa x), i.e. Im(g) > 0.
    key = roots.real + 1e-12 * np.abs(roots) * np.sign(roots.imag)
    idx = np.argsort(-key, axis=1)[:, :2]
    g = np.take_along_axis(roots, idx, axis=1)
    return 1.0 / (2.0 * EI * g[:, 0] * g[:, 1] * (g[:, 0] + g[:, 1]))


# --------------------------------------------------------------------------- element
def timoshenko_element_matrices(EI, kGA, m, rhoI, L):
    """Stiffness and consistent mass of the 2-node interdependent Timoshenko element.

    Degrees of freedom ``(w1, theta1, w2, theta2)`` with ``theta`` the rotation of
    the cross-section (``= w'`` without shear).  Shape functions of Friedman &
    Kosmatka (1993) with ``Phi = 12 EI / (kappa G A L^2)``; the matrices are
    integrated exactly by 4-point Gauss quadrature from
    ``K = int EI th'^T th' + kGA (w' - th)^T (w' - th) dx`` and
    ``M = int m N_w^T N_w + rho I N_th^T N_th dx``.

    Parameters
    ----------
    EI, kGA, m, rhoI : float
        Bending stiffness (N m^2), shear stiffness ``kappa G A`` (N), mass per
        length (kg/m), rotary inertia per length ``rho I`` (kg m).
    L : float
        Element length (m).

    Returns
    -------
    K, M : numpy.ndarray
        4x4 stiffness and mass matrices.
    """
    phi = 12.0 * EI / (kGA * L * L)
    xg, wg = np.polynomial.legendre.leggauss(4)
    wq = 0.5 * wg * L
    Nw, dNw, Nt, dNt = _shape(0.5 * (xg + 1.0), L, phi)
    gam = dNw - Nt
    K = EI * (dNt * wq) @ dNt.T + kGA * (gam * wq) @ gam.T
    M = m * (Nw * wq) @ Nw.T + rhoI * (Nt * wq) @ Nt.T
    return 0.5 * (K + K.T), 0.5 * (M + M.T)


def _shape(xi, L, phi):
    """Interdependent shape functions ``N_w, N_w', N_theta, N_theta'`` (each (4, len(xi)))."""
    xi = np.atleast_1d(np.asarray(xi, dtype=float))
    d, one = 1.0 / (1.0 + phi), np.ones_like(xi)
    Nw = d * np.array([2 * xi ** 3 - 3 * xi ** 2 - phi * xi + 1 + phi,
                       L * (xi ** 3 - (2 + phi / 2) * xi ** 2 + (1 + phi / 2) * xi),
                       -(2 * xi ** 3 - 3 * xi ** 2 - phi * xi),
                       L * (xi ** 3 - (1 - phi / 2) * xi ** 2 - phi / 2 * xi)])
    dNw = d / L * np.array([6 * xi ** 2 - 6 * xi - phi,
                            L * (3 * xi ** 2 - (4 + phi) * xi + (1 + phi / 2)),
                            -(6 * xi ** 2 - 6 * xi - phi),
                            L * (3 * xi ** 2 - (2 - phi) * xi - phi / 2)])
    Nt = d * np.array([6.0 / L * (xi ** 2 - xi), 3 * xi ** 2 - (4 + phi) * xi + (1 + phi),
                       -6.0 / L * (xi ** 2 - xi), 3 * xi ** 2 - (2 - phi) * xi])
    dNt = d / L * np.array([6.0 / L * (2 * xi - 1), 6 * xi - (4 + phi),
                            -6.0 / L * (2 * xi - 1), 6 * xi - (2 - phi)])
    return Nw, dNw, Nt * one, dNt * one


# --------------------------------------------------------------------------- assembly
def support_parameters(support, direction):
    """Pad and ballast stiffness and damping of one rail seat in one direction.

    Parameters
    ----------
    support : Support
    direction : {"vertical", "lateral"}

    Returns
    -------
    tuple of float
        ``(k_pad, d_pad, k_ballast, d_ballast)`` in N/m and N s/m.
    """
    if direction == "vertical":
        return (support.pad_k_vertical, support.pad_d_vertical,
                support.ballast_k_vertical, support.ballast_d_vertical)
    return (support.pad_k_lateral, support.pad_d_lateral,
            support.ballast_k_lateral, support.ballast_d_lateral)


def _coo_cells(rail, support, ls, direction, n_cells, epb):
    """COO triplets of ``n_cells`` bays (mid-span - sleeper - mid-span), left to right.

    Returns ``(ndof, rail_dofs, {name: (rows, cols, vals)})`` for the matrices
    ``K`` (rail), ``S`` (supports), ``M``, ``C``.  Dofs per rail node are
    ``(w, theta)``; the sleeper dof follows the dofs of the rail node above it,
    so that the half bandwidth is 4.
    """
    EI, kGA, m, rhoI = beam_properties(rail, direction)
    kp, dp, kb, db = support_parameters(support, direction)
    h = ls / epb
    n_el = n_cells * epb
    n_nodes = n_el + 1
    sl_nodes = epb // 2 + epb * np.arange(n_cells)
    has_sl = np.zeros(n_nodes, dtype=int)
    has_sl[sl_nodes] = 1
    ndof_node = 2 + has_sl
    start = np.concatenate(([0], np.cumsum(ndof_node)[:-1]))
    ndof = int(ndof_node.sum())
    rail_dofs = np.stack([start, start + 1], axis=1)
    sl = start[sl_nodes] + 2
    wr = rail_dofs[sl_nodes, 0]
    Ke, Me = timoshenko_element_matrices(EI, kGA, m, rhoI, h)
    e_dofs = np.concatenate([rail_dofs[:-1], rail_dofs[1:]], axis=1)
    r = np.repeat(e_dofs, 4, axis=1).ravel()
    c = np.tile(e_dofs, (1, 4)).ravel()
    one = np.ones(n_cells)
    sr = np.concatenate([wr, wr, sl, sl])
    sc = np.concatenate([wr, sl, wr, sl])
    pad = np.concatenate([one, -one, -one, one])
    bal = np.concatenate([0 * one, 0 * one, 0 * one, one])
    trip = {
        "K": (r, c, np.tile(Ke.ravel(), n_el)),
        "M": (np.concatenate([r, sl]), np.concatenate([c, sl]),
              np.concatenate([np.tile(Me.ravel(), n_el), support.sleeper_mass * one])),
        "S": (sr, sc, kp * pad + kb * bal),
        "C": (sr, sc, dp * pad + db * bal),
    }
    return ndof, rail_dofs, trip


def _to_banded(n, rows, cols, vals, bw):
    A = sp.coo_matrix((vals, (rows, cols)), shape=(n, n)).tocsr()
    A.sum_duplicates()
    A = A.tocoo()
    ab = np.zeros((2 * bw + 1, n))
    ab[bw + A.row - A.col, A.col] = A.data
    return ab


@functools.lru_cache(maxsize=64)
def _assemble(rail, support, ls, direction, position, half_bays, epb):
    over = position == "over_sleeper"
    n_cells = 2 * half_bays + (1 if over else 0)
    half = (half_bays + (0.5 if over else 0.0)) * ls
    ndof, rail_dofs, trip = _coo_cells(rail, support, ls, direction, n_cells, epb)
    bw = 4
    mats = {k: _to_banded(ndof, *v, bw) for k, v in trip.items()}
    h = ls / epb
    x_nodes = -half + h * np.arange(n_cells * epb + 1)
    node0 = (n_cells * epb) // 2
    EI, kGA, _, _ = beam_properties(rail, direction)
    return SimpleNamespace(**mats, bw=bw, ndof=ndof, load_dof=int(rail_dofs[node0, 0]),
                           rail_dofs=rail_dofs, x_nodes=x_nodes, h=h,
                           phi=12.0 * EI / (kGA * h * h), half_length=half)


def _support_stiffness(support, direction, omega):
    """Dynamic stiffness of pad - half sleeper - ballast seen from the rail, per frequency."""
    kp, dp, kb, db = support_parameters(support, direction)
    kp = kp + 1j * omega * dp
    kb = kb + 1j * omega * db - omega ** 2 * support.sleeper_mass
    return kp * kb / (kp + kb)


def _join(A, B, extra=None):
    """Condense the shared node of two 2-node superelements ``(nf, 4, 4)``.

    ``extra`` (``(nf,)``) is a translational spring added at the shared node.
    """
    X = A[:, 2:, 2:] + B[:, :2, :2]
    if extra is not None:
        X = X.copy()
        X[:, 0, 0] += extra
    Y = np.linalg.solve(X, np.concatenate([A[:, 2:, :2], B[:, :2, 2:]], axis=2))
    out = np.empty_like(A)
    out[:, :2, :2] = A[:, :2, :2] - A[:, :2, 2:] @ Y[:, :, :2]
    out[:, :2, 2:] = -A[:, :2, 2:] @ Y[:, :, 2:]
    out[:, 2:, :2] = -B[:, 2:, :2] @ Y[:, :, :2]
    out[:, 2:, 2:] = B[:, 2:, 2:] - B[:, 2:, :2] @ Y[:, :, 2:]
    return out


def _half_bay(rail, ls, direction, epb, omega, eta):
    """Dynamic stiffness ``(nf, 4, 4)`` of the bare rail over half a bay (epb/2 elements)."""
    EI, kGA, m, rhoI = beam_properties(rail, direction)
    Ke, Me = timoshenko_element_matrices(EI, kGA, m, rhoI, ls / epb)
    loss = np.where(omega > 0.0, eta, 0.0)[:, None, None]
    E = Ke * (1.0 + 1j * loss) - (omega ** 2)[:, None, None] * Me
    n, D = epb // 2, None           # D = E joined n times (binary powering)
    while n:
        if n & 1:
            D = E if D is None else _join(D, E)
        n >>= 1
        if n:
            E = _join(E, E)
    return D


def _termination(rail, support, ls, direction, epb, omega, eta, half=None):
    """Dynamic stiffness of the semi-infinite periodic track, per frequency.

    The bay (mid-span - sleeper - mid-span) is condensed to its end dofs
    ``(w, theta)``: ``[fL; fR] = D [qL; qR]``.  With the state ``(q, g)`` at a
    bay boundary (``g`` = force applied to the bay on the right), the bay
    transfer matrix is ``T = [[-DLR^-1 DLL, DLR^-1], [-DRL + DRR DLR^-1 DLL,
    -DRR DLR^-1]]``.  Its eigenvectors are the Floquet waves; the two that
    decay to the right (``|lambda| < 1``, or, if undamped, carry power to the
    right) span the state of the right semi-infinite track, so ``g = Z q`` with
    ``Z = Phi_g Phi_q^-1``.  The left termination follows by mirror symmetry,
    ``Z_L = P Z P`` with ``P = diag(1, -1)``.

    Returns
    -------
    numpy.ndarray
        ``(nf, 2, 2)`` complex ``Z``.
    """
    if half is None:
        half = _half_bay(rail, ls, direction, epb, omega, eta)
    D = _join(half, half, _support_stiffness(support, direction, omega))
    sc = np.array([1.0, ls, 1.0, ls])          # rotations x l_s: conditioning
    D = D / sc[None, :, None] / sc[None, None, :]
    DLL, DLR, DRL, DRR = D[:, :2, :2], D[:, :2, 2:], D[:, 2:, :2], D[:, 2:, 2:]
    DLRi = np.linalg.inv(DLR)
    T = np.block([[-DLRi @ DLL, DLRi], [-DRL + DRR @ DLRi @ DLL, -DRR @ DLRi]])
    lam, V = np.linalg.eig(T)
    q, g = V[:, :2, :], V[:, 2:, :]
    power = np.real(np.sum(np.conj(1j * q) * g, axis=1))   # sign of power flow to the right
    mag = np.abs(lam)
    tol = 1e-9
    score = np.where(np.abs(mag - 1.0) > tol, -np.log(mag), np.sign(power) * tol * 0.5)
    idx = np.argsort(-score, axis=1)[:, :2]
    qs = np.take_along_axis(q, idx[:, None, :], axis=2)
    gs = np.take_along_axis(g, idx[:, None, :], axis=2)
    Z = gs @ np.linalg.inv(qs)
    return Z * np.array([1.0, ls])[None, :, None] * np.array([1.0, ls])[None, None, :]


_P = np.diag([1.0, -1.0])


def _point_receptance_infinite(rail, support, ls, direction, position, epb, omega, eta):
    """Point receptance of the infinite track by exact condensation (no explicit part)."""
    half = _half_bay(rail, ls, direction, epb, omega, eta)
    Z = _termination(rail, support, ls, direction, epb, omega, eta, half)
    if position == "over_sleeper":     # half bay from the sleeper to the first boundary
        X = half[:, 2:, 2:] + Z
        Z = half[:, :2, :2] - half[:, :2, 2:] @ np.linalg.solve(X, half[:, 2:, :2])
    Ktot = Z + _P @ Z @ _P
    if position == "over_sleeper":
        Ktot[:, 0, 0] += _support_stiffness(support, direction, omega)
    return np.linalg.inv(Ktot)[:, 0, 0]


def _output_weights(model, x):
    """Global dofs and weights giving the rail deflection at coordinate ``x``."""
    e = int(np.clip(np.floor((x - model.x_nodes[0]) / model.h + 1e-9), 0, len(model.x_nodes) - 2))
    xi = (x - model.x_nodes[e]) / model.h
    if abs(xi) < 1e-9:
        return np.array([model.rail_dofs[e, 0]]), np.array([1.0])
    if abs(xi - 1.0) < 1e-9:
        return np.array([model.rail_dofs[e + 1, 0]]), np.array([1.0])
    dofs = np.concatenate([model.rail_dofs[e], model.rail_dofs[e + 1]])
    return dofs, _shape(xi, model.h, model.phi)[0][:, 0]


def _solve(model, omega, eta, Z, out_dofs, out_w):
    """Receptance at the output combination for a unit force at the load dof."""
    n, bw = model.ndof, model.bw
    res = np.empty(len(omega), dtype=complex)
    rhs = np.zeros(n, dtype=complex)
    r, c = np.array([0, 0, 1, 1]), np.array([0, 1, 0, 1])     # 2x2 end blocks, row-major
    for k, w in enumerate(omega):
        loss = eta if w > 0.0 else 0.0
        ab = model.K * (1.0 + 1j * loss) + model.S + 1j * w * model.C - (w * w) * model.M
        if Z is not None:
            ab[bw + r - c, c] += (_P @ Z[k] @ _P).ravel()
            ab[bw + r - c, n - 2 + c] += Z[k].ravel()
        rhs[:] = 0.0
        rhs[model.load_dof] = 1.0
        x = solve_banded((bw, bw), ab, rhs, overwrite_ab=True, overwrite_b=True,
                         check_finite=False)
        res[k] = x[out_dofs] @ out_w
    return res


# --------------------------------------------------------------------------- public API
def _common_args(rail, support, sleeper_spacing, direction, position, n_bays,
                 elements_per_bay, rail_loss_factor, ends):
    _check_rail(rail)
    _check_support(support)
    ls = _check_number("sleeper_spacing", sleeper_spacing, low=0.0, low_open=True, high=5.0)
    _check_choice("direction", direction, _DIRECTIONS)
    _check_choice("position", position, _POSITIONS)
    _check_choice("ends", ends, _ENDS)
    nb = None if n_bays is None else _check_int("n_bays", n_bays, 2, even=True)
    epb = (DEFAULT_ELEMENTS_PER_BAY if elements_per_bay is None
           else _check_int("elements_per_bay", elements_per_bay, 2, even=True))
    eta = _check_number("rail_loss_factor", rail_loss_factor, low=0.0, high=1.0)
    return ls, nb, epb, eta


def receptance(rail, support, sleeper_spacing, freqs, *, direction="vertical",
               position="over_sleeper", transfer_distance=0.0, n_bays=None,
               elements_per_bay=None, rail_loss_factor=RAIL_LOSS_FACTOR, ends="periodic"):
    """Point or transfer receptance of the reference track (one rail).

    Parameters
    ----------
    rail : RailSection
        Rail cross-section (Timoshenko beam).
    support : Support
        Pad - half-sleeper - ballast data per rail seat.
    sleeper_spacing : float
        Sleeper spacing ``l_s`` (m), in (0, 5].
    freqs : array_like
        Frequencies (Hz), >= 0.
    direction : {"vertical", "lateral"}
        Direction of force and displacement (rail head / centre line, no roll).
    position : {"over_sleeper", "between_sleepers"}
        Load point: directly above a sleeper or at mid-span.
    transfer_distance : float, optional
        Distance (m) along the rail from the load point to the response point
        (either sign); 0 gives the point receptance.
    n_bays : int, optional
        Number of explicitly meshed bays (even; over a sleeper one more bay is
        added so that the load point is central).  With ``ends="periodic"`` the
        result does not depend on it (exact termination) as long as the response
        point lies in the explicit part.  Default: the point receptance by
        condensation alone, a transfer receptance with ``DEFAULT_N_BAYS`` (or
        more if ``transfer_distance`` needs it).  ``ends="free"``: required,
        the length of the finite track.
    elements_per_bay : int, optional
        Rail elements per bay (even, >= 2); default ``DEFAULT_ELEMENTS_PER_BAY``.
    rail_loss_factor : float, optional
        Hysteretic loss factor of the rail stiffness, in [0, 1]; default
        ``RAIL_LOSS_FACTOR``.  Not applied at ``f = 0``.
    ends : {"periodic", "free"}
        ``"periodic"``: exact dynamic stiffness of the semi-infinite periodic
        track attached at both ends (infinite track).  ``"free"``: finite track
        with free rail ends (for checks and finite-length studies).

    Returns
    -------
    numpy.ndarray
        Complex receptance (m/N) per frequency, ``exp(j w t)`` convention.

    Raises
    ------
    ParameterError
        For invalid input.
    """
    ls, nb, epb, eta = _common_args(rail, support, sleeper_spacing, direction, position,
                                    n_bays, elements_per_bay, rail_loss_factor, ends)
    if ends == "free" and nb is None:
        raise _ParameterError("n_bays", n_bays, 'must be given with ends="free"')
    f = _check_freqs(freqs)
    xt = float(_check_number("transfer_distance", transfer_distance, low=-50.0, high=50.0))
    need = int(math.ceil(abs(xt) / ls + 1e-9))
    if nb is None:
        half_bays = max(DEFAULT_N_BAYS // 2, need + 1)
    else:
        half_bays = nb // 2
        if need > half_bays:
            raise _ParameterError("transfer_distance", transfer_distance,
                                 f"must lie in the explicit part of the track, |d| <= "
                                 f"{half_bays * ls:g} m for n_bays = {nb}")
    omega = 2.0 * np.pi * f
    if n_bays is None and xt == 0.0 and ends == "periodic":
        return _point_receptance_infinite(rail, support, ls, direction, position, epb, omega, eta)
    model = _assemble(rail, support, ls, direction, position, half_bays, epb)
    Z = (_termination(rail, support, ls, direction, epb, omega, eta)
         if ends == "periodic" else None)
    dofs, wts = _output_weights(model, xt)
    return _solve(model, omega, eta, Z, dofs, wts)


def static_stiffness(rail, support, sleeper_spacing, *, direction="vertical",
                     position="over_sleeper", n_bays=None, elements_per_bay=None):
    """Static point stiffness of the reference track (N/m), exact static solve.

    The interdependent Timoshenko element is exact in statics and the periodic
    termination represents the infinite track exactly, so the result is the
    exact static stiffness of the infinite discretely supported Timoshenko rail
    (up to round-off).

    Parameters
    ----------
    rail, support, sleeper_spacing, direction, position, n_bays, elements_per_bay
        As in :func:`receptance`.

    Returns
    -------
    float
        ``F / w`` at the load point.
    """
    alpha = receptance(rail, support, sleeper_spacing, [0.0], direction=direction,
                       position=position, n_bays=n_bays, elements_per_bay=elements_per_bay)
    return float(1.0 / alpha[0].real)


def resonances(rail, support, sleeper_spacing, *, direction="vertical",
               rail_loss_factor=RAIL_LOSS_FACTOR, elements_per_bay=None, n_freqs=700):
    """In-phase, anti-phase and pinned-pinned resonances of the reference track.

    Definition: a resonance is a peak of ``|point receptance|`` of the damped
    track, as a hammer test measures it (Figs. 2 and 3 of the paper):
    *in-phase* = track on the ballast (rail and sleeper in phase), the lowest
    peak; *anti-phase* = rail on the pads against the sleeper, the most
    prominent peak above it and below 0.85 f_pp; *pinned-pinned* = rail bending
    wave with nodes at the sleepers (wavelength ``2 l_s``), the most prominent
    peak of the *mid-span* receptance within +-15 % of
    :func:`pinned_pinned_frequency_timoshenko`.  The search grid has
    ``n_freqs`` log-spaced frequencies from 10 Hz to 1.6 times that value;
    peaks and prominences as in :func:`bogietrack.numerics.find_peaks_resonances`.

    Over a sleeper the pinned-pinned mode has a node at the load point: the
    receptance has a dip, not a peak.  If it has no peak within +-5 % of the
    mid-span value, the mid-span frequency is reported for ``"over_sleeper"``
    with the over-sleeper prominence there, capped at 1 (``<= 1`` = absent).

    Fallback: with heavy pad/ballast damping a resonance may not be a local
    maximum (e.g. the anti-phase mode of a light sleeper between a soft pad and
    damped ballast).  The missing frequency is then the corresponding peak of
    the same track with all pad and ballast dashpots scaled by 0.1 (then 0.01),
    its prominence is evaluated on the original damped curve (capped at 1).
    ``result["method"]`` records per position and mode ``"peak"``,
    ``"damping x0.1"``, ``"damping x0.01"``, ``"absent"`` (pinned-pinned over a
    sleeper), ``"closed form"`` (no pinned-pinned peak: closed-form value) or
    ``"not found"`` (NaN).

    Parameters
    ----------
    rail : RailSection
        Rail cross-section.
    support : Support
        Support per rail seat.
    sleeper_spacing : float
        ``l_s`` (m).
    direction : {"vertical", "lateral"}
        Bending plane.
    rail_loss_factor, elements_per_bay
        As in :func:`receptance`.
    n_freqs : int, optional
        Number of frequencies of the search grid (>= 100).

    Returns
    -------
    dict
        ``{"over_sleeper": [f_in, f_anti, f_pp], "between_sleepers": [...],
        "prominence": {position: [...]}, "method": {position: [...]}}``,
        frequencies in Hz, ascending.
    """
    _check_rail(rail)
    _check_support(support)
    _check_choice("direction", direction, _DIRECTIONS)
    ls = _check_number("sleeper_spacing", sleeper_spacing, low=0.0, low_open=True, high=5.0)
    f0 = pinned_pinned_frequency_timoshenko(rail, ls, direction)
    f = np.geomspace(10.0, 1.6 * f0, _check_int("n_freqs", n_freqs, 100))

    def curve(factor, pos):
        sup = support if factor == 1.0 else dataclasses.replace(support, **{
            k: getattr(support, k) * factor for k in ("pad_d_vertical", "pad_d_lateral",
                                                      "ballast_d_vertical", "ballast_d_lateral")})
        return np.abs(receptance(rail, sup, ls, f, direction=direction, position=pos,
                                 rail_loss_factor=rail_loss_factor,
                                 elements_per_bay=elements_per_bay))

    def best(fp, pr, sel):
        return int(np.argmax(np.where(sel, pr, -np.inf))) if np.any(sel) else None

    curves = {p: curve(1.0, p) for p in _POSITIONS}
    peaks = {p: _find_peaks_resonances(f, curves[p], n=None) for p in _POSITIONS}
    fb, pb = peaks["between_sleepers"]
    j = best(fb, pb, np.abs(fb / f0 - 1.0) < 0.15)
    pp = {"between_sleepers": (fb[j], pb[j], "peak") if j is not None else
          (f0, min(1.0, _peak_prominence(f, curves["between_sleepers"], f0)), "closed form")}
    fpp = pp["between_sleepers"][0]
    fs, ps = peaks["over_sleeper"]
    j = best(fs, ps, np.abs(fs / fpp - 1.0) < 0.05)
    pp["over_sleeper"] = ((fs[j], ps[j], "peak") if j is not None else
                          (fpp, min(1.0, _peak_prominence(f, curves["over_sleeper"], fpp)), "absent"))
    out = {"over_sleeper": None, "between_sleepers": None, "prominence": {}, "method": {}}
    for pos in _POSITIONS:
        found = [None, None]
        for factor in (1.0, 0.1, 0.01):
            if all(found):
                break
            fp, pr = peaks[pos] if factor == 1.0 else _find_peaks_resonances(
                f, curve(factor, pos), n=None)
            sel = fp < 0.85 * fpp
            fp, pr = fp[sel], pr[sel]
            tag = "peak" if factor == 1.0 else f"damping x{factor:g}"
            if found[0] is None and len(fp):
                found[0] = (fp[0], pr[0], tag)
            if found[1] is None and len(fp) > 1:
                j = 1 + int(np.argmax(pr[1:]))
                found[1] = (fp[j], pr[j], tag)
        res = []
        for item in found:
            if item is None:
                res.append((math.nan, math.nan, "not found"))
            elif item[2] != "peak":
                res.append((item[0], min(1.0, _peak_prominence(f, curves[pos], item[0])), item[2]))
            else:
                res.append(item)
        res.append(pp[pos])
        out[pos] = [float(r[0]) for r in res]
        out["prominence"][pos] = [float(r[1]) for r in res]
        out["method"][pos] = [r[2] for r in res]
    return out


# --------------------------------------------------------------------------- rail torsion
#: Rail-foot width of 60E1 (m, EN 13674-1): the width of the pad that resists the rail's roll.
FOOT_WIDTH = 0.150


def roll_support(support, foot_width=FOOT_WIDTH):
    """Roll stiffness and damping of one rail seat.

    A uniform elastic pad of width ``w`` under the rail foot resists a roll ``theta`` with
    the moment ``k_pad w^2/12 theta`` (the rotational stiffness of an elastic strip); its
    damping likewise ``d_pad w^2/12``.

    Parameters
    ----------
    support : Support
        Pad data per rail seat (its vertical stiffness and damping).
    foot_width : float
        Pad (rail-foot) width ``w`` (m), in (0, 0.5].

    Returns
    -------
    tuple of float
        ``(k_r, d_r)`` in N m/rad and N m s/rad.
    """
    _check_support(support)
    w = _check_number("foot_width", foot_width, low=0.0, low_open=True, high=0.5)
    return support.pad_k_vertical * w**2 / 12.0, support.pad_d_vertical * w**2 / 12.0


def _rod_ratio(kappa, y, L):
    """``sin(kappa y) / sin(kappa L)`` (``y / L`` at ``kappa = 0``)."""
    return (y * np.sinc(kappa * y / np.pi)) / (L * np.sinc(kappa * L / np.pi))


def _decaying_root(q):
    """The root of ``mu + 1/mu = 2 q`` with ``|mu| <= 1``."""
    root = np.sqrt(q * q - 1.0)
    return np.where(np.abs(q - root) <= np.abs(q + root), q - root, q + root)


def _rod_segment(GJ, kappa, L):
    """Dynamic stiffness terms ``(c, s)`` of a St-Venant rod segment of length ``L``:
    end moments ``[c -s; -s c] [theta_a, theta_b]``."""
    s = GJ / (L * np.sinc(kappa * L / np.pi))
    return s * np.cos(kappa * L), s


def torsion_receptance(rail, support, sleeper_spacing, freqs, *, position="over_sleeper",
                       transfer_distance=0.0, foot_width=FOOT_WIDTH, rail_loss_factor=RAIL_LOSS_FACTOR):
    """Roll receptance of one rail in torsion on discrete roll supports (closed form).

    The rail of the reference model twists here, which :func:`receptance` does not
    describe: an infinite St-Venant rod (torsional stiffness ``G J``, no warping, no
    deformation of the cross-section; polar mass moment ``rho (I_vertical + I_lateral)``
    per metre about the centroid) on a roll spring-damper (:func:`roll_support`) at every
    sleeper, with the rail's hysteretic loss factor on ``G J`` (not at ``f = 0``).  Between
    the supports the rod's dynamic stiffness is exact; across the supports the response of
    the periodic lattice is its decaying Floquet wave ``theta_{n+1} = mu theta_n``,
    ``mu + 1/mu = (2 c + k_r)/s``, ``|mu| < 1``; the moment at the load point splits into
    the two sides, each a rod segment ending at a sleeper that the rest of the track holds.
    Exact for the model, without discretisation.

    Parameters
    ----------
    rail : RailSection
        Rail cross-section (``G``, ``torsion_constant``, ``mass_per_length``, ``area``,
        ``I_vertical``, ``I_lateral``).
    support : Support
        Pad data per rail seat.
    sleeper_spacing : float
        Sleeper spacing ``l_s`` (m), in (0, 5].
    freqs : array_like
        Frequencies (Hz), >= 0.
    position : {"over_sleeper", "between_sleepers"}
        Point of the moment: above a sleeper or at mid-span.
    transfer_distance : float, optional
        Distance (m) along the rail from the moment to the response point (either sign, by
        symmetry the same); 0 gives the point receptance.
    foot_width : float, optional
        Pad width for :func:`roll_support`.
    rail_loss_factor : float, optional
        Hysteretic loss factor of ``G J``, in [0, 1].

    Returns
    -------
    numpy.ndarray
        Complex roll receptance (rad/(N m)) per frequency, ``exp(j w t)`` convention.

    Raises
    ------
    ParameterError
        For invalid input.
    """
    _check_rail(rail)
    ls = _check_number("sleeper_spacing", sleeper_spacing, low=0.0, low_open=True, high=5.0)
    _check_choice("position", position, _POSITIONS)
    f = _check_freqs(freqs)
    d = abs(float(_check_number("transfer_distance", transfer_distance, low=-50.0, high=50.0)))
    eta = _check_number("rail_loss_factor", rail_loss_factor, low=0.0, high=1.0)
    kr, dr = roll_support(support, foot_width)
    omega = 2.0 * np.pi * f
    GJ = rail.G * rail.torsion_constant * np.where(omega > 0.0, 1.0 + 1j * eta, 1.0)
    rho_ip = rail.mass_per_length / rail.area * (rail.I_vertical + rail.I_lateral)
    kappa = omega * np.sqrt(rho_ip / GJ)
    ksup = kr + 1j * omega * dr
    c, s = _rod_segment(GJ, kappa, ls)
    q = (2.0 * c + ksup) / (2.0 * s)
    mu = _decaying_root(q)
    # undamped and in a pass band both roots lie on the unit circle: take the outgoing wave,
    # the limit of a vanishing support loss
    on_circle = np.abs(np.abs(mu) - 1.0) < 1e-12
    if np.any(on_circle):
        mu_d = _decaying_root(q + 1e-9j * np.abs(2.0 * c + ksup) / (2.0 * s))
        mu = np.where(on_circle & (np.abs(1.0 / mu - mu_d) < np.abs(mu - mu_d)), 1.0 / mu, mu)
    S = ksup + c - s * mu                 # a sleeper held by its own support and the track beyond it
    a = 0.0 if position == "over_sleeper" else 0.5 * ls
    b = ls - a
    cb, sb = _rod_segment(GJ, kappa, b)
    K = cb - sb**2 / (cb + S)             # the side towards the next sleeper (b)
    if a > 0.0:
        ca, sa = _rod_segment(GJ, kappa, a)
        K = K + ca - sa**2 / (ca + S)
    else:
        K = K + S
    theta1 = sb / (cb + S)                # roll of the next sleeper per unit roll at the load
    if d < b:                             # inside the loaded bay: between the load point and sleeper 1
        ratio = _rod_ratio(kappa, b - d, b) + theta1 * _rod_ratio(kappa, d, b)
    else:
        x = a + d
        m = int(math.floor(x / ls + 1e-12))
        xi = x - m * ls
        theta_m = theta1 * mu ** (m - 1)
        ratio = theta_m * (_rod_ratio(kappa, ls - xi, ls) + mu * _rod_ratio(kappa, xi, ls))
    return ratio / K
