#!/usr/bin/python3
"""The coupled column (in.column_coupled) against the flow-only run (in.column, tag base):
pressure at the points A-G over physical fluid time, and the difference taken apart by three
control runs of the same deck:
  - coupling:    coupled - uncoupled (fluid forces off): the rock deformed by the fluid;
  - settling:    uncoupled - held (particles not integrated): the packing settling by itself;
  - reservoir:   held - held_open: the reservoir behind the top face (boundary top), which
                 in.column does not have;
  - time steps:  held_open - base: the 15,000 s BDF2 steps against explicit sub-steps.
Writes fig_coupled.png and prints the comparison (coupled.txt)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

NAMES = "ABCDEFG"
P0 = 1e6


def run(tag):
    d = np.loadtxt(f"points.{tag}.dat", comments="#")
    return d[:, 0], d[:, 1:8], d


flow = np.loadtxt("points.base.dat", comments="#")
t_flow, p_flow = flow[:, 1], flow[:, 2:9]
t_c, p_c, c = run("coupled")
_, p_u, _ = run("uncoupled")
_, p_h, _ = run("held")
_, p_o, _ = run("held_open")
stage, broken = c[:, 9], c[:, 11]
p_ref = np.column_stack([np.interp(t_c, t_flow, p_flow[:, j]) for j in range(7)])
parts = {"coupling": (p_c - p_u) / P0, "settling": (p_u - p_h) / P0,
         "reservoir": (p_h - p_o) / P0, "time steps": (p_o - p_ref) / P0}

print("Coupled column: particles free (bottom band held), fluid forces (Eq. 1), BDF2 fluid steps of "
      f"{t_c[0]:.0f} s, quasi-static staging (ke <= 1e-3 ebond, at most 3000 steps)")
print(f"fluid updates {len(t_c)}, physical fluid time {t_c[-1]:.4g} s, mechanical steps {c[-1, 10]:.0f}, "
      f"stage lengths {stage.min():.0f}-{stage.max():.0f}, forced {int(np.sum(stage >= 3000))}, "
      f"bonds broken {broken[-1]:.0f}")
print("\ncoupled - flow-only (in.column) and its parts, / P0: largest over time (at the end)")
print("point   total             " + "".join(f"{k:18s}" for k in parts))
for j, n in enumerate(NAMES):
    tot = p_c[:, j] / P0 - p_ref[:, j] / P0
    line = f"  {n}    {np.abs(tot).max():.4f} ({tot[-1]:+.4f})  "
    line += "".join(f"{np.abs(v[:, j]).max():.4f} ({v[-1, j]:+.4f})  " for v in parts.values())
    print(line)

fig, axs = plt.subplots(2, 3, figsize=(14, 7.5), constrained_layout=True)
ax = axs.ravel()
tk = 1e5    # time axis in units of 1e5 s
for j, n in enumerate(NAMES):
    ax[0].plot(t_flow / tk, p_flow[:, j] / 1e6, color=f"C{j}", lw=1)
    ax[0].plot(t_c / tk, p_c[:, j] / 1e6, "o", color=f"C{j}", ms=3, label=n)
ax[0].set_xlim(0, t_c[-1] * 1.05 / tk)
ax[0].set_ylabel("pressure (MPa)")
ax[0].set_title("(a) A-G: coupled (dots), in.column (lines)", loc="left", fontsize=10)
for a, (k, v), letter in zip(ax[1:5], parts.items(), "bcde"):
    for j, n in enumerate(NAMES):
        a.plot(t_c / tk, 100 * v[:, j], "-o", color=f"C{j}", ms=2.5, label=n)
    a.set_ylabel("pressure difference (% of P0)")
    a.set_title(f"({letter}) {k}", loc="left", fontsize=10)
    a.ticklabel_format(axis="y", style="plain", useOffset=False)
for a in ax[:5]:
    a.set_xlabel("physical fluid time (1e5 s)")
    a.grid(alpha=0.3)
ax[0].legend(fontsize=7, ncol=2, loc="center right")
ax[1].legend(fontsize=7, ncol=2)
ax[5].bar(np.arange(1, len(stage) + 1), stage, color="gray")
ax[5].set_xlabel("fluid update")
ax[5].set_ylabel("mechanical steps to settle (5e-7 s each)")
ax[5].set_title("(f) quasi-static stages", loc="left", fontsize=10)
ax[5].grid(alpha=0.3)
fig.suptitle("Seepage column coupled in physical time: the difference from the flow-only run, taken apart")
fig.savefig("fig_coupled.png", dpi=100, metadata={"Software": None})
