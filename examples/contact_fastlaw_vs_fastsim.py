"""Fast creep-force laws versus FASTSIM over the creepage range met in running.

Generates docs/img/contact_fastlaw_vs_fastsim.png (used by docs/contact.md) and
prints the largest deviations per coefficient of friction.

Run:  python examples/contact_fastlaw_vs_fastsim.py

Case: wheel r0 = 0.46 m on a rail head of crown radius 0.3 m, Q = 60 kN,
E = 2.1e11 Pa, G = 8.1e10 Pa, nu = 0.28 (parameters.md); spin of the conical
tread |phi| <= delta/r0 with delta = 0.05 rad; relative slip up to 0.5 (the
paper reports at most 0.45 of full slip, Sec. 4); mu = 0.1 ... 0.5 (wet to dry).
Laws: "strip" (default: the simplified theory solved strip by strip, with spin),
"polach" (Polach's saturation of the linear resultant, the former default) and
"she" (Shen-Hedrick-Elkins).
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bogietrack.contact import fast_creep_forces, fastsim, hertz, kalker_coefficients

E, NU, G, Q = 2.1e11, 0.28, 8.1e10, 60e3
PHI_CONE = 0.05 / 0.46
LAWS = (("strip", "C0"), ("polach", "C3"), ("she", "C1"))
OUT = Path(__file__).resolve().parents[1] / "docs" / "img" / "contact_fastlaw_vs_fastsim.png"


def running_range(a, b, mu, c11, c22, n_s=40):
    """Creepages of the running range (as in tests/test_contact.py, finer)."""
    s = np.linspace(0.005, 0.5, n_s)
    ang = np.radians(np.arange(0, 360, 15))
    phis = np.array([-PHI_CONE, -0.05, 0.0, 0.05, PHI_CONE])
    S, A, P = np.meshgrid(s, ang, phis, indexing="ij")
    fl = 3 * mu * Q * S
    return s, S.shape, ((fl / (G * a * b * c11) * np.cos(A)).ravel(),
                        (fl / (G * a * b * c22) * np.sin(A)).ravel(), P.ravel())


def main():
    h = hertz(Q, 0.46, 0.3, E, NU)
    a, b = h.a, h.b
    c11, c22, _, _ = kalker_coefficients(a / b, NU)
    s = np.linspace(0.0, 1.2, 121)[1:]
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.6))

    # (a) pure longitudinal creepage, mu = 0.3 ("strip" = "polach" without spin)
    mu = 0.3
    xi = 3 * mu * Q * s / (G * a * b * c11)
    ref = -fastsim(a, b, Q, xi, 0, 0, mu, G, NU, n_grid=80)[0] / (mu * Q)
    ax[0].plot(s, ref, "k-", lw=2.5, label="FASTSIM (elliptic bound, 80x80)")
    for law, col in (("strip", "C0"), ("she", "C1")):
        f = -fast_creep_forces(a, b, Q, xi, 0, 0, mu, G, NU, law=law)[0] / (mu * Q)
        name = "'strip' = 'polach'" if law == "strip" else f"'{law}'"
        ax[0].plot(s, f, "--", color=col, lw=1.8, label=f"fast law {name}")
    ax[0].plot(s[s < 0.34], 3 * s[s < 0.34], "0.6", lw=1, label="Kalker linear theory")
    ax[0].axvspan(0, 0.5, color="0.93", zorder=0)
    ax[0].set(xlabel="relative slip $s=|F_{lin}|/(3\\mu Q)$  (full slip = 1)",
              ylabel="$-F_x/(\\mu Q)$", title="(a) pure longitudinal creepage, $\\mu$ = 0.3",
              ylim=(0, 1.05))
    ax[0].legend(loc="lower right", fontsize=8)

    # (b) lateral creepage with the spin of the cone on wet rail, mu = 0.1
    mu = 0.1
    eta = 3 * mu * Q * s / (G * a * b * c22)
    for phi, st in ((PHI_CONE, "-"), (-PHI_CONE, ":")):
        ref = -fastsim(a, b, Q, 0, eta, phi, mu, G, NU, n_grid=80)[1] / (mu * Q)
        ax[1].plot(s, ref, st, color="k", lw=2.5, label=f"FASTSIM, $\\varphi$={phi:+.3f} 1/m")
        for law, col in LAWS[:2]:
            f = -fast_creep_forces(a, b, Q, 0, eta, phi, mu, G, NU, law=law)[1] / (mu * Q)
            ax[1].plot(s, f, st, color=col, lw=1.4, label=f"'{law}', $\\varphi$={phi:+.3f}")
    ax[1].axvspan(0, 0.5, color="0.93", zorder=0)
    ax[1].set(xlabel="relative lateral slip (without spin)", ylabel="$-F_y/(\\mu Q)$",
              title="(b) lateral creepage + spin of the cone, $\\mu$ = 0.1")
    ax[1].legend(loc="lower right", fontsize=7, ncol=2)

    # (c) worst deviation over all creep directions and spins, per slip level
    print("largest deviation from FASTSIM (60x60) over the running range, % of |F_FASTSIM|")
    print("  (relative where |F_FASTSIM| > 0.05 mu Q, as tests/test_contact.py; in brackets")
    print("   the absolute deviation in % of mu Q)")
    print("  law     " + "".join(f"  mu = {m:<10}" for m in (0.1, 0.2, 0.3, 0.4, 0.5)))
    curves = {}
    table = {law: [] for law, _ in LAWS}
    for mu in (0.1, 0.2, 0.3, 0.4, 0.5):
        s_r, shape, (X, Y, P) = running_range(a, b, mu, c11, c22)
        ref = np.array(fastsim(a, b, Q, X, Y, P, mu, G, NU, n_grid=60)[:2])
        mag = np.linalg.norm(ref, axis=0)
        ok = mag > 0.05 * mu * Q
        floor = np.maximum(mag, 0.05 * mu * Q)       # avoid dividing by a cancelled force
        for law, _ in LAWS:
            f = np.array(fast_creep_forces(a, b, Q, X, Y, P, mu, G, NU, law=law)[:2])
            err = np.linalg.norm(f - ref, axis=0)
            table[law].append((100 * np.max(err[ok] / mag[ok]), 100 * np.max(err) / (mu * Q)))
            curves[law, mu] = 100 * (err / floor).reshape(shape).max(axis=(1, 2))
    for law, _ in LAWS:
        print(f"  {law:7s} " + "".join(f"  {r:5.1f} ({e:4.1f})  " for r, e in table[law]))
    for law, col in LAWS[:2]:
        for mu, st in ((0.1, "-o"), (0.2, "-s"), (0.3, "-^")):
            ax[2].plot(s_r, curves[law, mu], st, color=col, ms=3, lw=1.2,
                       label=f"'{law}', $\\mu$ = {mu}")
    ax[2].axhline(10, color="k", ls=":", label="10 % requirement")
    ax[2].set(xlabel="relative slip $s$", ylabel="max $|F-F_{FASTSIM}|/|F_{FASTSIM}|$  (%)",
              title="(c) worst case over directions, $|\\varphi|\\leq\\delta/r_0$",
              yscale="log", ylim=(0.1, 300))
    ax[2].legend(fontsize=7, ncol=3, loc="upper center")
    fig.suptitle(f"Fast creep laws vs FASTSIM: r0 = 0.46 m, rail crown 0.3 m, Q = 60 kN, "
                 f"a/b = {a / b:.2f}", fontsize=11)
    fig.tight_layout()
    OUT.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(OUT, dpi=110)
    print(f"figure written to {OUT}")


if __name__ == "__main__":
    main()
