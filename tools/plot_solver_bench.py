#!/usr/bin/python3
"""Speed against error of the pressure solvers on the seepage column, from the table that
`bench_solvers column` writes (tools/bench-solvers.sh runs both).

    tools/plot_solver_bench.py solver_bench_column.tsv doc/img/solver_speed_error.png

Prints a markdown table: per method, the largest error at the points A-G over the
checkpoints (fraction of P0), the fluid steps and the wall time to the last checkpoint."""
import sys
from collections import OrderedDict

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

src, out = sys.argv[1], sys.argv[2]
rows, steady = OrderedDict(), None
for line in open(src):
    if line.startswith("# steady"):
        f = line.split("\t")
        steady = dict(explicit_wall=float(f[2]), fluid=float(f[4]), wall=float(f[6]), solver=float(f[8]))
        continue
    if line.startswith("method"):
        continue
    m, dt, t, steps, wall, ep, ef = line.rstrip("\n").split("\t")
    if m == "reference":
        continue
    rows.setdefault(m, []).append((float(t), float(steps), float(wall), float(ep), float(ef), float(dt)))

print("| method | fluid step (s) | fluid steps to 1.2e5 s | wall to 1.2e5 s (s) | largest error at A-G (% P0) | at 1.2e5 s (% P0) |")
print("|---|---|---|---|---|---|")
for m, r in rows.items():
    last = r[-1]
    # the fluid step: the LAMMPS step, or the explicit sub-step where the fix sub-cycles
    dt = last[5] if "sub-cycled" not in m else 1.2e5 / last[1]
    print(f"| {m} | {dt:.4g} | {last[1]:.0f} | {last[2]:.3g} | {100 * max(x[3] for x in r):.2g} | {100 * last[3]:.2g} |")
if steady:
    print(f"\nsteady state to 1e-6 P0: explicit sub-cycled {steady['explicit_wall']:.3g} s wall "
          f"({steady['fluid']:.3g} s of fluid time); one steady solve {steady['wall']:.3g} s wall "
          f"(run 1), {steady['solver']:.3g} s in the solver: {steady['explicit_wall'] / steady['wall']:.0f}x and "
          f"{steady['explicit_wall'] / steady['solver']:.0f}x less")

fig, ax = plt.subplots(1, 2, figsize=(13, 4.6), constrained_layout=True)
styles = {"explicit": ("k", "o"), "implicit": ("tab:blue", "s"), "BDF2": ("tab:red", "^"),
          "adaptive": ("tab:green", "D")}
for m, r in rows.items():
    kind = "adaptive" if " error " in m else m.split()[0]
    color, marker = styles.get(kind, ("gray", "x"))
    ls = "--" if "bound" in m else "-"
    err = [x[3] for x in r]    # the error at each checkpoint
    for a, xs in ((ax[0], [x[2] for x in r]), (ax[1], [x[1] for x in r])):
        a.loglog(xs, [100 * e for e in err], ls, color=color, marker=marker, ms=4,
                 alpha=0.35 + 0.65 * (("1000x" in m and kind != "adaptive") or ("sub" in m) or ("bound" in m)
                                      or m == "BDF2 error 0.001 10000x"), label=m)
for a, lab, letter in ((ax[0], "wall time (s), one core", "(a)"), (ax[1], "fluid steps (solves or explicit steps)", "(b)")):
    a.axhline(1.0, color="gray", lw=0.8, ls=":")
    a.set_xlabel(lab)
    a.set_ylabel("largest error at points A-G (% of P0)")
    a.set_title(letter, loc="left", fontweight="bold")
    a.grid(True, which="major", alpha=0.3)
ax[1].legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0)
fig.suptitle("Seepage column 1 m x 2 m, 3207 domains: error against a converged reference at 1e4, 3e4, 6e4, 1.2e5 s")
fig.savefig(out, dpi=130, metadata={"Software": None})
