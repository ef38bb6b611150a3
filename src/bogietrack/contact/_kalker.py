"""Kalker's creepage and spin coefficients of the linear theory of rolling contact.

Kalker's coefficients :math:`C_{11}, C_{22}, C_{23}, C_{33}` enter the linear
creep forces of an elliptical (Hertzian) contact area with semi-axes ``a``
(rolling direction) and ``b`` (lateral), :math:`c = \\sqrt{ab}`:

.. math::

    F_x = -G c^2 C_{11} \\xi, \\quad
    F_y = -G c^2 C_{22} \\eta - G c^3 C_{23} \\varphi, \\quad
    M_z = G c^3 C_{23} \\eta - G c^4 C_{33} \\varphi,

and, through the constants :math:`K_1, K_2, K_3` of the paper, the contact
functions :math:`F_{10}, F_{11}, F_{22}, F_{23}` of Sec. 3 (see
:mod:`bogietrack.contact`).

Source of the numbers
---------------------
J. J. Kalker, *Three-dimensional elastic bodies in rolling contact*, Kluwer,
Dordrecht 1990, Appendix E, Table E3 (the table of his 1967 thesis).  The
values of :math:`C_{11}, C_{22}, C_{23}` were checked number by number against
two independent public transcriptions:

* E. Vollebregt's CONTACT, ``src/m_hertz.f90`` subroutine ``linrol``
  (github.com/eve70a/CONTACT), "table E.3 of [Kalker 1990]";
* ORVD ``libs/wheel_rail_contact/src/kalker_coefficient_table.cc``.

Both agree with the values below.  A third copy that circulates (CONTACT's
``usetab_table`` program and a C++ port of it) has the transcription error
:math:`C_{23}(a/b=0.8, \\nu=0.25) = 1.15`; the correct value is 1.25 (the row
sequence 1.03, 1.14, **1.25**, 1.36 is equally spaced).

The :math:`C_{33}` column is *not* contained in those codes (they only need the
three coefficients of FASTSIM).  It was checked, node by node at all 57 nodes,
against two further independent public copies of the table that include it:
``aitorplaza/lib_3d_mec_ginac``, ``examples/Segway_Inputs/SOURCE_matlab_OLD/kalker_coeff.m``
(all four coefficients, three significant figures: identical at every node) and
``RoccoLiberoGiossi/SimRail``, ``lib/contact_kalkers_table.py`` (identical where it
has full precision, equal after rounding to two decimals elsewhere; it has its own
typo C11(b/a = 0.9, nu = 0) = 3.61 for 3.51).  Both are second-hand copies; the
book itself was not at hand.

Interpolation "as Kalker prescribes": linear in the table variable
:math:`g = \\min(a/b, b/a)` on each branch, and in :math:`\\nu` by the parabola
through the three tabulated Poisson ratios applied to :math:`1/C`, exactly as
Kalker's routine ``LINROL`` (distributed with CONTACT) does.  Outside the table
(:math:`g < 0.1`) Kalker's asymptotic expressions are used.
"""

from __future__ import annotations

import numpy as np

from .._validation import check_number

__all__ = ["kalker_coefficients", "TABLE_G", "TABLE_NU", "TABLE_A_LT_B", "TABLE_A_GT_B"]

#: Table variable g = a/b (branch a <= b) or b/a (branch a >= b), ascending.
TABLE_G = np.round(np.arange(1, 11) / 10.0, 12)

#: Tabulated Poisson ratios.
TABLE_NU = np.array([0.0, 0.25, 0.5])

#: Kalker (1990), Table E3, branch a <= b (g = a/b).  Shape (coefficient, nu, g):
#: coefficient order C11, C22, C23, C33; nu order 0, 0.25, 0.5 (:data:`TABLE_NU`);
#: g = 0.1 ... 1.0 (:data:`TABLE_G`).
TABLE_A_LT_B = np.array([
    [  # C11
        [2.51, 2.59, 2.68, 2.78, 2.88, 2.98, 3.09, 3.19, 3.29, 3.40],
        [3.31, 3.37, 3.44, 3.53, 3.62, 3.72, 3.81, 3.91, 4.01, 4.12],
        [4.85, 4.81, 4.80, 4.82, 4.83, 4.91, 4.97, 5.05, 5.12, 5.20],
    ],
    [  # C22
        [2.51, 2.59, 2.68, 2.78, 2.88, 2.98, 3.09, 3.19, 3.29, 3.40],
        [2.52, 2.63, 2.75, 2.88, 3.01, 3.14, 3.28, 3.41, 3.54, 3.67],
        [2.53, 2.66, 2.81, 2.98, 3.14, 3.31, 3.48, 3.65, 3.82, 3.98],
    ],
    [  # C23 (= -C32); 1.25 at g = 0.8, nu = 0.25 (1.15 in a faulty copy)
        [0.334, 0.483, 0.607, 0.720, 0.827, 0.930, 1.03, 1.13, 1.23, 1.33],
        [0.473, 0.603, 0.715, 0.823, 0.929, 1.03, 1.14, 1.25, 1.36, 1.47],
        [0.731, 0.809, 0.889, 0.977, 1.07, 1.18, 1.29, 1.40, 1.51, 1.63],
    ],
    [  # C33 (not cross-checked against a second copy, see module docstring)
        [6.42, 3.46, 2.49, 2.02, 1.74, 1.56, 1.43, 1.34, 1.27, 1.21],
        [8.28, 4.27, 2.96, 2.32, 1.93, 1.68, 1.50, 1.37, 1.27, 1.19],
        [11.7, 5.66, 3.72, 2.77, 2.22, 1.86, 1.60, 1.42, 1.27, 1.16],
    ],
])

#: Kalker (1990), Table E3, branch a >= b (g = b/a), g = 0.1 ... 1.0 (Kalker prints it
#: from b/a = 1 down); shape and order as :data:`TABLE_A_LT_B`.
TABLE_A_GT_B = np.array([
    [  # C11
        [10.7, 6.96, 5.57, 4.84, 4.37, 4.06, 3.82, 3.65, 3.51, 3.40],
        [11.7, 7.78, 6.34, 5.57, 5.10, 4.78, 4.54, 4.36, 4.22, 4.12],
        [12.9, 8.82, 7.34, 6.57, 6.11, 5.80, 5.58, 5.42, 5.30, 5.20],
    ],
    [  # C22
        [10.7, 6.96, 5.57, 4.84, 4.37, 4.06, 3.82, 3.65, 3.51, 3.40],
        [12.8, 8.14, 6.40, 5.48, 4.90, 4.50, 4.21, 3.99, 3.81, 3.67],
        [16.0, 9.79, 7.51, 6.31, 5.56, 5.04, 4.67, 4.39, 4.16, 3.98],
    ],
    [  # C23
        [12.2, 5.72, 3.79, 2.88, 2.35, 2.01, 1.76, 1.58, 1.44, 1.33],
        [14.6, 6.63, 4.32, 3.24, 2.62, 2.23, 1.95, 1.75, 1.59, 1.47],
        [18.0, 7.89, 5.01, 3.70, 2.96, 2.50, 2.18, 1.94, 1.77, 1.63],
    ],
    [  # C33
        [0.795, 0.828, 0.868, 0.912, 0.958, 1.01, 1.05, 1.10, 1.16, 1.21],
        [0.526, 0.601, 0.674, 0.747, 0.819, 0.892, 0.965, 1.04, 1.11, 1.19],
        [0.228, 0.341, 0.446, 0.549, 0.650, 0.751, 0.852, 0.954, 1.06, 1.16],
    ],
])


def _nu_weights(nu):
    """Lagrange weights of the parabola through nu = 0, 0.25, 0.5 (applied to 1/C)."""
    return ((nu - 0.25) * (nu - 0.5) * 8.0,
            -(nu - 0.5) * nu * 16.0,
            nu * (nu - 0.25) * 8.0)


def _table_interp(table, g, nu):
    """Interpolate one branch: linear in g per tabulated nu, then 1/C parabola in nu."""
    w = _nu_weights(nu)
    out = []
    for icoef in range(4):
        inv = 0.0
        for inu in range(3):
            inv = inv + w[inu] / np.interp(g, TABLE_G, table[icoef, inu])
        out.append(1.0 / inv)
    return out


def _asymptote_a_lt_b(g, nu):
    """Kalker's asymptotes for a/b = g -> 0 (Kalker 1990, App. E; as in LINROL)."""
    pi = np.pi
    c11 = pi ** 2 / (4.0 * (1.0 - nu)) * np.ones_like(g)
    c22 = pi ** 2 / 4.0 * np.ones_like(g)
    c23 = pi * np.sqrt(g) / (3.0 * (1.0 - nu)) * (1.0 + nu * (np.log(16.0 / g) - 5.0))
    # C33 -> pi^2 / (16 (1 - nu) g); agrees with the g = 0.1 row to 4-5 %.
    c33 = pi ** 2 / (16.0 * (1.0 - nu) * g)
    return [c11, c22, c23, c33]


def _asymptote_a_gt_b(g, nu):
    """Kalker's asymptotes for b/a = g -> 0 (Kalker 1990, App. E; as in LINROL).

    For C33 no verified asymptote was available: it is continued linearly in g
    from the last two table rows (g = 0.2, 0.1), clipped at zero.  This branch
    (a/b > 10) does not occur in wheel-rail contact on the tread.
    """
    pi = np.pi
    lam = np.log(16.0 / g ** 2)
    c11 = 2.0 * pi / ((lam - 2.0 * nu) * g) * (1.0 + (3.0 - np.log(4.0)) / (lam - 2.0 * nu))
    den = (1.0 - nu) * lam + 2.0 * nu
    c22 = 2.0 * pi / g * (1.0 + (1.0 - nu) * (3.0 - np.log(4.0)) / den) / den
    c23 = 2.0 * pi / (3.0 * g ** 1.5 * ((1.0 - nu) * lam - 2.0 + 4.0 * nu))
    w = _nu_weights(nu)
    inv01 = sum(w[i] / TABLE_A_GT_B[3, i, 0] for i in range(3))
    inv02 = sum(w[i] / TABLE_A_GT_B[3, i, 1] for i in range(3))
    c01, c02 = 1.0 / inv01, 1.0 / inv02
    c33 = np.maximum(c01 + (g - 0.1) * (c02 - c01) / 0.1, 0.0)
    return [c11, c22, c23, c33]


def kalker_coefficients(a_over_b, nu):
    """Kalker's creepage and spin coefficients C11, C22, C23, C33.

    Parameters
    ----------
    a_over_b : float or array_like
        Semi-axis of the contact ellipse in the rolling direction over the
        lateral one, ``a/b > 0``.
    nu : float or array_like
        Poisson's ratio, ``0 <= nu <= 0.5`` (the tabulated range; 0.5 is a
        tabulated node and therefore accepted here).

    Returns
    -------
    C11, C22, C23, C33 : float or numpy.ndarray
        Dimensionless coefficients (broadcast shape of the inputs).  ``C23`` is
        Kalker's :math:`C_{23} = -C_{32}`.  They enter the paper's contact
        functions of Sec. 3 through :math:`G C_{11} K_1 Q^{2/3}` etc.

    Raises
    ------
    ParameterError
        If ``a_over_b <= 0``, ``nu`` outside [0, 0.5] or any input is NaN/inf.

    Notes
    -----
    Table: Kalker (1990), Appendix E, Table E3.  Interpolation linear in
    :math:`g = \\min(a/b, b/a)` and, in :math:`\\nu`, a parabola through the
    three tabulated ratios applied to :math:`1/C` (Kalker's LINROL).  For
    :math:`g < 0.1` Kalker's asymptotes; for :math:`C_{33}` with
    :math:`a/b > 10` a linear continuation of the table (see
    ``_asymptote_a_gt_b`` in the source).  At ``a/b = 1`` both branches coincide.
    """
    r = check_number("a_over_b", a_over_b, low=0.0, low_open=True)
    n = check_number("nu", nu, low=0.0, high=0.5)
    r, n = np.broadcast_arrays(np.asarray(r, dtype=float), np.asarray(n, dtype=float))
    scalar = r.ndim == 0
    r = np.atleast_1d(r).astype(float)
    n = np.atleast_1d(n).astype(float)
    out = np.empty((4,) + r.shape)
    lt = r <= 1.0
    g = np.where(lt, r, 1.0 / r)
    in_table = g >= 0.1
    for mask, fun in (
        (lt & in_table, lambda gg, nn: _table_interp(TABLE_A_LT_B, gg, nn)),
        (~lt & in_table, lambda gg, nn: _table_interp(TABLE_A_GT_B, gg, nn)),
        (lt & ~in_table, _asymptote_a_lt_b),
        (~lt & ~in_table, _asymptote_a_gt_b),
    ):
        if np.any(mask):
            vals = fun(g[mask], n[mask])
            for i in range(4):
                out[i][mask] = vals[i]
    if scalar:
        return tuple(float(out[i].ravel()[0]) for i in range(4))
    return tuple(out[i] for i in range(4))

