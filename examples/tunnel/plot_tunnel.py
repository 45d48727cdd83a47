#!/usr/bin/python3
"""Figures and numbers of a tunnel run (in.tunnel): pressure maps at the picture times (the
paper's Figs. 4B-F), the crack map by mode and material, inflow, monitor pressures and the
cracks over fluid time, and the liner's first damage; the numbers go to stdout.

    plot_tunnel.py TAG [geometry options of tunnel_geometry.py]

reads series.TAG.dat, cracks.TAG.dump, map.TAG.*.vtk; writes fig_pressure.TAG.png,
fig_cracks.TAG.png, fig_series.TAG.png."""
import glob
import math
import sys

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import PolyCollection
from matplotlib.patches import Circle, Polygon

sys.path.insert(0, "../../tools")
from plot_domains import read_vtk  # noqa: E402
from tunnel_runs import (LINER, band_edge, break_times, cracks_at_end, geometry, liner_near, run_end,  # noqa: E402
                         series)

MATERIAL = {1: "rock", 2: "fault", 3: "liner", 4: "junction"}
MONITORS = ["above A", "above B", "crown", "right wall", "left wall", "invert"]


def save(fig, name):
    fig.savefig(name, metadata={"Software": None})
    plt.close(fig)


def outline(ax, g):
    for f in g["faults"]:
        ax.add_patch(Polygon(f, closed=True, fill=False, ec="k", lw=0.6, ls="--"))
    for r in (g["r_tunnel"], g["r_liner"]):
        ax.add_patch(Circle((g["cx"], g["cy"]), r, fill=False, ec="k", lw=0.7))
    for name in ("A", "B"):
        x, y = g[name]
        ax.plot([x], [y], "o", ms=4, mfc="w", mec="k")
        ax.annotate(name, (x, y), xytext=(4, 4), textcoords="offset points", fontsize=9, fontweight="bold")


def main():
    tag, extra = sys.argv[1], sys.argv[2:]
    g = geometry(extra)
    s = series(tag)
    cracks, missing = cracks_at_end(tag, s)
    # fluid time of each break: the series' fluid time at its step
    t_break = break_times(cracks, s)

    # ---- pressure maps (Figs. 4B-F) ----
    maps = sorted(glob.glob(f"map.{tag}.*.vtk"), key=lambda p: float(p.split(".")[-2]))
    maps = [m for m in maps if float(m.split(".")[-2]) > 0][:5]
    fig, axs = plt.subplots(1, len(maps), figsize=(3.4 * len(maps) + 1.2, 3.9), sharey=True,
                            constrained_layout=True, squeeze=False)
    for k, (ax, m) in enumerate(zip(axs[0], maps)):
        pts, lines, polys, fields = read_vtk(m)
        pc = PolyCollection([pts[c] for c in polys], array=fields["pressure"][1] / 1e6, cmap="jet",
                            edgecolors="none")
        pc.set_clim(0, max(1e-9, np.max(fields["pressure"][1]) / 1e6))
        ax.add_collection(pc)
        outline(ax, g)
        ax.set_aspect("equal")
        ax.set_xlim(0, g["size"])
        ax.set_ylim(0, g["size"])
        t = float(m.split(".")[-2])
        ax.set_title(f"({'BCDEF'[k]}) fluid time {t:.0e} s", fontsize=9)
        ax.set_xlabel("x (m)")
    axs[0][0].set_ylabel("y (m)")
    fig.colorbar(pc, ax=axs[0].tolist(), shrink=0.8, label="pore pressure (MPa)")
    save(fig, f"fig_pressure.{tag}.png")

    # ---- crack map ----
    fig, ax = plt.subplots(figsize=(6.2, 5.6), constrained_layout=True)
    outline(ax, g)
    markers = {1: "o", 2: "s", 3: "^", 4: "D"}
    for status, colour, mode in ((1, "tab:red", "tensile"), (2, "tab:blue", "shear")):
        for typ, mk in markers.items():
            sel = (cracks[:, 1] == status) & (cracks[:, 0] == typ)
            if sel.any():
                ax.plot(cracks[sel, 3], cracks[sel, 4], mk, ms=2.5, color=colour, ls="none",
                        label=f"{mode}, {MATERIAL[typ]} ({sel.sum()})")
    ax.set_aspect("equal")
    ax.set_xlim(0, g["size"])
    ax.set_ylim(0, g["size"])
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"broken bonds at fluid time {s['t'][-1]:.3g} s ({len(cracks)})", fontsize=10)
    if len(cracks):
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    save(fig, f"fig_cracks.{tag}.png")

    # ---- over fluid time ----
    t = s["t"]
    ok = t > 0
    fig, axs = plt.subplots(1, 3, figsize=(15, 4.2), constrained_layout=True)
    pos = ok & (s["inflow"] > 0)
    axs[0].plot(t[pos], s["inflow"][pos], "k")
    axs[0].set_xscale("log")
    axs[0].set_yscale("log")
    axs[0].set_xlabel("fluid time (s)")
    axs[0].set_ylabel("inflow into the tunnel (m^2/s per m)")
    axs[0].set_title("(a) inflow", loc="left", fontsize=10)
    for j, name in enumerate(MONITORS):
        axs[1].plot(t[ok], s["monitors"][ok, j] / 1e6, label=name)
    axs[1].set_xscale("log")
    axs[1].set_xlabel("fluid time (s)")
    axs[1].set_ylabel("pore pressure (MPa)")
    axs[1].set_title("(b) monitoring points 0.3-0.4 m outside the liner", loc="left", fontsize=10)
    axs[1].legend(fontsize=7, loc="upper left", bbox_to_anchor=(0.0, 0.9))    # below the top line
    order = np.argsort(t_break)
    for typ in markers:
        for status, ls, mode in ((1, "-", "tensile"), (2, "--", "shear")):
            sel = (cracks[order, 0] == typ) & (cracks[order, 1] == status)
            if sel.any():
                tb = t_break[order][sel]
                axs[2].step(np.maximum(tb, 1e-3), np.arange(1, len(tb) + 1), ls, where="post",
                            color=f"C{typ - 1}", label=f"{MATERIAL[typ]}, {mode}")
    axs[2].set_xscale("log")
    axs[2].set_xlabel("fluid time (s)")
    axs[2].set_ylabel("broken bonds")
    axs[2].set_title("(c) cracks by material and mode", loc="left", fontsize=10)
    if len(cracks):
        axs[2].legend(fontsize=7, loc="upper left")
    else:
        axs[2].set_xlim(t[ok].min(), t[-1])
        axs[2].text(0.5, 0.5, "no broken bonds", transform=axs[2].transAxes, ha="center")
    save(fig, f"fig_series.{tag}.png")

    # ---- the liner's damage: where on its circumference and when ----
    fig, ax = plt.subplots(figsize=(7, 4), constrained_layout=True)
    liner_sel = np.isin(cracks[:, 0], LINER)
    ang_all = np.degrees(np.arctan2(cracks[:, 4] - g["cy"], cracks[:, 3] - g["cx"]))
    for typ, mk in ((3, "^"), (4, "D")):
        for status, colour, mode in ((1, "tab:red", "tensile"), (2, "tab:blue", "shear")):
            sel = (cracks[:, 0] == typ) & (cracks[:, 1] == status)
            if sel.any():
                ax.plot(np.maximum(t_break[sel], 1.0), ang_all[sel], mk, ms=3.5, color=colour, ls="none",
                        label=f"{MATERIAL[typ]}, {mode} ({sel.sum()})")
    for name in ("A", "B"):
        a = math.degrees(math.atan2(g[name][1] - g["cy"], g[name][0] - g["cx"]))
        ax.axhline(a, color="k", lw=0.6, ls=":")
        ax.text(1.02, a, name, transform=ax.get_yaxis_transform(), va="center", fontweight="bold")
    ax.set_xscale("log")
    ax.set_xlim(1.0, max(t[-1], 10.0))
    ax.set_ylim(-180, 180)
    ax.set_yticks(range(-180, 181, 45))
    ax.set_xlabel("fluid time (s)")
    ax.set_ylabel("polar angle on the liner (deg, 90 = crown)")
    ax.set_title("broken liner and junction bonds" + ("" if liner_sel.any() else ": none"), fontsize=10)
    if liner_sel.any():
        ax.legend(fontsize=7, loc="lower right")
    save(fig, f"fig_liner.{tag}.png")

    # ---- numbers ----
    end = run_end(tag)
    if end:
        print(f"run {tag}: fluid time {end[0]:.4g} s after {end[1]} mechanical steps (log.{tag}); "
              f"the series ends at step {s['step'][-1]:.0f}, {t[-1]:.4g} s")
    else:
        print(f"run {tag}: fluid time {t[-1]:.4g} s after {s['step'][-1]:.0f} mechanical steps (series)")
    print(f"broken bonds: {len(cracks)} ({int((cracks[:, 1] == 1).sum())} tensile, "
          f"{int((cracks[:, 1] == 2).sum())} shear)")
    if missing:
        print(f"  (the cracks dump misses the run's last {missing} breaks: a run from before "
              "in.tunnel wrote a frame at its end)")
    for typ, name in MATERIAL.items():
        sel = cracks[:, 0] == typ
        if sel.any():
            print(f"  {name:8s} {int(sel.sum()):6d}  first at fluid time {t_break[sel].min():.4g} s")
    # bonds broken along the edge of the held outer band (within two of the largest radii):
    # where the moving rock shears past the fixed boundary, an effect of that boundary
    if len(cracks):
        edge, where = band_edge(cracks, g)
        first = f", first at fluid time {t_break[edge].min():.4g} s" if edge.any() else ""
        print(f"  of all these along the held band's edge (within 0.15 m): {int(edge.sum())} "
              f"({int((cracks[edge, 1] == 1).sum())} tensile, {int((cracks[edge, 1] == 2).sum())} shear; "
              + ", ".join(f"{int(v.sum())} {k}" for k, v in where.items()) + ")" + first)
    liner = np.isin(cracks[:, 0], LINER)
    if liner.any():
        first = np.argmin(np.where(liner, t_break, np.inf))
        x, y = cracks[first, 3], cracks[first, 4]
        ang = math.degrees(math.atan2(y - g["cy"], x - g["cx"]))
        da = [math.hypot(x - g[p][0], y - g[p][1]) for p in ("A", "B")]
        print(f"first liner damage: fluid time {t_break[first]:.4g} s at ({x:.3f}, {y:.3f}), polar angle "
              f"{ang:.1f} deg, {da[0]:.2f} m from A, {da[1]:.2f} m from B")
        for p in ("A", "B"):
            t_first, count = liner_near(cracks, t_break, g[p])
            if count:
                print(f"  liner damage within 0.6 m of {p}: first at {t_first:.4g} s, {count} bonds")
            else:
                print(f"  no liner damage within 0.6 m of {p}")
    else:
        print("no liner damage")
    print(f"network: {s['domains'][0]:.0f} domains at the start, {s['domains'][-1]:.0f} at the end, "
          f"{s['rebuilds'][-1]:.0f} rebuilds; pipes capped at amax: at most {s['capped'].max():.0f}, "
          f"{s['capped'][-1]:.0f} at the end")
    inflow_end = end[2] if end else s["inflow"][-1]
    print(f"tunnel inflow at the end {inflow_end:.4g} m^2/s per m; mean pressure at the series' end "
          f"{s['pmean'][-1] / 1e6:.4g} MPa; largest |balance error| {np.max(np.abs(s['balance'])):.3g} m^2")


if __name__ == "__main__":
    main()
