#!/usr/bin/python3
"""Figures 2C-F and 3B-E of the paper from the runs of run.sh, and results.txt on stdout.

The analytical curves use no fitted parameter: the effective mobility sigma_eff comes
from the steady flux of the same packing, and the storage width from the domains' area."""
import math
import sys

import matplotlib
import matplotlib.ticker

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import PolyCollection

sys.path.insert(0, "../../tools")
from plot_domains import area_centroids, read_vtk  # noqa: E402

HEIGHTS = {"A": 1.9, "B": 1.6, "C": 1.3, "D": 1.0, "E": 0.7, "F": 0.4, "G": 0.1}
KS, KF = 6e9, 2e9


def points(tag):
    d = np.loadtxt(f"points.{tag}.dat", comments="#")
    return {"t": d[:, 1], "P": d[:, 2:9], "qin": d[:, 9], "qout": d[:, 10]}


def domains(vtk):
    pts, lines, polys, fields = read_vtk(vtk)
    shapes = [pts[c] for c in polys]
    area = fields["area"][1]
    cx, cy, _ = area_centroids(pts, polys)
    return shapes, area, cx, cy, fields["pressure"][1]


def save(fig, name):
    """PNG without the matplotlib version in its metadata: reruns give the same file"""
    fig.savefig(name, metadata={"Software": None})
    plt.close(fig)


def analytic(z, t, H, D, P0, terms=400):
    k = np.arange(1, terms + 1)[:, None]
    s = ((-1.0) ** (k + 1) / k * np.sin(k * math.pi * z / H) * np.exp(-(k ** 2) * math.pi ** 2 * D * t / H ** 2)).sum(axis=0)
    return P0 * z / H - 2 * P0 / math.pi * s


def t_reach(t, p, level):
    """first time p(t) reaches level (linear interpolation)"""
    i = np.argmax(p >= level)
    if i == 0:
        return t[0]
    return t[i - 1] + (level - p[i - 1]) * (t[i] - t[i - 1]) / (p[i] - p[i - 1])


def main():
    P0 = 1e6
    base = points("base")
    shapes, area, cx, cy, pres = domains("map.base.4.vtk")
    lo = cy[cy > 1.97].min()          # innermost fixed levels
    hi = cy[cy < 0.03].max()
    H = lo - hi
    free = (cy > hi) & (cy < lo)
    width_storage = area[free].sum() / H
    q = base["qin"][-1]
    mobility_width = q * H / P0       # sigma_eff * W
    S = 1 / KS + 0.18 / KF
    D = mobility_width / (S * width_storage)
    print("Column 1 m x 2 m, seed 1: 3326 disks; fluid: a0 1e-5 m, mu 0.8333 Pa s, Ks 6 GPa, Kf 2 GPa, n 0.18, Eq. 8")
    print(f"fixed levels: bottom {hi:.4f} m, top {lo:.4f} m, H = {H:.4f} m; storage width {width_storage:.4f} m")
    print(f"steady flux {q:.6e} m^2/s in, {-base['qout'][-1]:.6e} out -> sigma_eff W = {mobility_width:.4e} m^3/(Pa s)")
    hexs = 1e-15 / (24 * math.sqrt(3) * 0.8333 * 0.0125)
    print(f"sigma_eff = {mobility_width / width_storage:.4e} m^2/(Pa s) (per storage width); equal-disk hex lattice "
          f"with R = 0.0125: {hexs:.4e}")
    print(f"diffusivity D = sigma_eff M = {D:.4e} m^2/s; H^2/D = {H * H / D:.4e} s")

    # Fig. 3B: points A-G against the series solution
    t = base["t"]
    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=120)
    print("\npoint  height  steady sim   steady 1D   |sim - 1D| / P0 over time: max, rms, max after 0.05 H^2/D")
    for j, (name, h) in enumerate(HEIGHTS.items()):
        z = h - hi
        ana = analytic(z, t, H, D, P0)
        sim = base["P"][:, j]
        dev = np.abs(sim - ana) / P0
        late = t > 0.05 * H * H / D
        print(f"  {name}    {h:4.1f}    {sim[-1]:10.0f}  {ana[-1]:10.0f}    {dev.max():.4f}  {np.sqrt(np.mean(dev ** 2)):.4f}"
              f"  {dev[late].max():.4f}")
        ax.plot(t, sim / 1e6, color=f"C{j}", label=f"{name} (h = {h} m)")
        ax.plot(t, ana / 1e6, color=f"C{j}", ls="--", lw=0.8)
    ax.set_xlabel("fluid time (s)")
    ax.set_ylabel("pressure (MPa)")
    ax.set_title("points A-G: simulation (solid) and 1D series solution (dashed)", fontsize=10)
    ax.ticklabel_format(axis="x", style="sci", scilimits=(0, 0))
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)    # outside the data
    fig.tight_layout()
    save(fig, "fig3b_points.png")

    # cost to steady state: mid-height within 1 %
    pd = base["P"][:, 3]
    t1 = t_reach(t, pd, 0.99 * pd[-1])
    # the thermo lines of the log: step, time, Pmean, in, out, balance error, dt bound, sub-steps
    def numeric(words):
        try:
            [float(w) for w in words]
            return len(words) == 8
        except ValueError:
            return False

    thermo = [l.split() for l in open("log.column") if numeric(l.split())]
    bound, nsub, dt_step = float(thermo[-1][6]), int(float(thermo[-1][7])), t[1] - t[0]
    balance = max(abs(float(r[5])) for r in thermo)
    print(f"\nmid-height (D) within 1 % of steady at t = {t1:.4e} s = {t1 * D / H ** 2:.3f} H^2/D (1D theory: 0.491)")
    print(f"explicit cost: stable step {bound:.4g} s, {nsub} sub-steps per {dt_step:.0f} s step: "
          f"{t1 / (dt_step / nsub):.3e} fluid steps to that point; doc/theory.md estimate 0.54 x 3 (H/R)^2 = "
          f"{0.54 * 3 * (H / 0.0125) ** 2:.3e}")
    print(f"mass balance: largest |error| in the log {balance:.2e} m^2, inflow at the end {base['qin'][-1]:.3e} m^2/s")

    # Fig. 2C-F: maps at four times, one shared y axis, panel letters as in the paper
    fig, axs = plt.subplots(1, 4, figsize=(12, 6), dpi=110, sharey=True, constrained_layout=True)
    times = [2e4, 8e4, 2e5, 5e5]
    for k, ax in enumerate(axs):
        sh, _, _, _, p = domains(f"map.base.{k + 1}.vtk")
        pc = PolyCollection(sh, array=p / 1e6, cmap="jet", edgecolors="none")
        pc.set_clim(0, 1)
        ax.add_collection(pc)
        ax.set_aspect("equal")
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 2)
        ax.set_title(f"({'CDEF'[k]}) t = {times[k]:.0e} s", fontsize=10)
        ax.set_xticks([0, 0.5, 1])
        ax.set_xlabel("x (m)")
    axs[0].set_ylabel("y (m)")
    fig.colorbar(pc, ax=axs, shrink=0.7, label="pore pressure (MPa)")
    save(fig, "fig2_maps.png")

    # Fig. 3C: steady pressure against the applied pressure
    fig, ax = plt.subplots(figsize=(6, 4.5), dpi=120)
    applied = [1, 2, 3, 4, 5]
    steady = np.array([points("base" if p == 1 else f"p{p}")["P"][-1] for p in applied])
    worst = 0.0
    for j, name in enumerate(HEIGHTS):
        ax.plot(applied, steady[:, j] / 1e6, "o-", label=name)
        worst = max(worst, np.max(np.abs(steady[:, j] / np.array(applied) - steady[0, j])) / max(steady[0, j], 1.0))
    ax.set_xlabel("applied pressure at the top (MPa)")
    ax.set_ylabel("steady pressure (MPa)")
    ax.legend(fontsize=7, loc="upper left", title="point", title_fontsize=7)    # the lines rise to the right
    fig.tight_layout()
    save(fig, "fig3c_applied.png")
    print(f"\nsteady pressure / applied pressure, 1-5 MPa: the same at every point to {worst:.1e} (relative)")

    # Fig. 3D-E: porosity and viscosity, pressure at D
    print("\ntime for point D to reach half its steady pressure, relative to the base case")
    print("case        t50 ratio  Eq. 8 predicts")
    t50 = t_reach(t, pd, 0.5 * pd[-1])
    # top row: pressure at D; bottom row: the paper's ratio y = x / x0 (this run's pressure over
    # the base run's at the same time)
    fig, axs = plt.subplots(2, 2, figsize=(10, 7), dpi=120, sharex=True)
    for tag, n, mu, col in [("n0.10", 0.10, 0.8333, 0), ("base", 0.18, 0.8333, 0), ("n0.28", 0.28, 0.8333, 0),
                            ("mu0.41665", 0.18, 0.41665, 1), ("base", 0.18, 0.8333, 1), ("mu1.6666", 0.18, 1.6666, 1)]:
        r = points(tag)
        p = r["P"][:, 3]
        label = f"n = {n}" if col == 0 else f"mu = {mu:.4g} Pa s"
        printed = f"n = {n}" if col == 0 else f"mu = {mu}"    # results.txt keeps its format
        axs[0, col].plot(r["t"], p / 1e6, label=label)
        ok = pd > 1e-6 * P0
        axs[1, col].plot(r["t"][ok], p[ok] / pd[ok], label=label)
        if tag != "base":
            ratio = t_reach(r["t"], p, 0.5 * p[-1]) / t50
            pred = ((1 / KS + n / KF) / S) * (mu / 0.8333)
            print(f"{printed:11s} {ratio:9.3f}  {pred:9.3f}")
    titles = ["(D) porosity n of Eq. 8", "(E) viscosity mu"]
    for col in range(2):
        axs[0, col].set_title(titles[col], fontsize=10)
        axs[0, col].set_ylabel("pressure at D (MPa)")
        axs[1, col].set_ylabel("y = x / x0 at D (x0: base run)")
        axs[1, col].set_xlabel("fluid time (s)")
        axs[1, col].set_ylim(0, 3)
        for row in range(2):
            axs[row, col].set_xlim(0, 2e5)
            axs[row, col].xaxis.set_major_locator(matplotlib.ticker.MultipleLocator(5e4))
            axs[row, col].ticklabel_format(axis="x", style="sci", scilimits=(0, 0))
            axs[row, col].legend(fontsize=8, loc="lower right" if row == 0 else "upper right")
    fig.tight_layout()
    save(fig, "fig3de_sensitivity.png")

    # apertures of all pipes at the end
    with open("pipes.base.dump") as f:
        lines = f.read().splitlines()
    start = lines.index(next(l for l in lines if l.startswith("ITEM: ENTRIES"))) + 1
    rows = np.array([list(map(float, l.split())) for l in lines[start:]])
    inner = rows[rows[:, 2] == 0]
    a = inner[:, 3]
    print(f"\napertures of {len(a)} domain-domain pipe sides: min {a.min():.6e}, mean {a.mean():.6e}, max {a.max():.6e} m")


if __name__ == "__main__":
    main()
