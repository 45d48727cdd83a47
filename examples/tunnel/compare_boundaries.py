#!/usr/bin/python3
"""The held outer band against rollers or an unbonded wall on the 20 MPa tunnel, per packing
(seed), from ranks/series.s<seed>.np1.dat and ranks/cracks.s<seed>.np1.dump (the held band:
run_ranks.sh or run_boundaries.sh) and ranks/*.s<seed>.KIND.* (run_boundaries.sh), at the end
of the runs (1e5 s).

    compare_boundaries.py KIND 1 2 3      (KIND rollers or wall; from examples/tunnel/ranks)

Per seed: the broken bonds, those along the band's edge (within 0.15 m: top, sides) and
elsewhere, the liner's first damage and its first damage within 0.6 m of B, the tunnel's
inflow, and the mechanical steps. With several seeds, whether the boundary shifts them: the
paired differences of log(value) (KIND against held, per seed) against an exact sign-flip
permutation test."""
import math
import statistics
import sys

import numpy as np

from tunnel_runs import LINER, band_edge, break_times, cracks_at_end, geometry, liner_near, series, sign_flip_p


def summary(tag, g):
    s = series(tag)
    cracks, missing = cracks_at_end(tag, s)
    if missing:
        print(f"note: the cracks dump of {tag} misses the run's last {missing} breaks (a run "
              "from before in.tunnel wrote a frame at its end)")
    t_break = break_times(cracks, s)
    edge, where = band_edge(cracks, g)  # (an empty frame gives empty masks)
    liner = np.isin(cracks[:, 0], LINER)
    return {"breaks": len(cracks), "top": int(where["top"].sum()), "sides": int(where["sides"].sum()),
            "elsewhere": int(len(cracks) - edge.sum()),
            "liner": t_break[liner].min() if liner.any() else float("nan"),
            "B": liner_near(cracks, t_break, g["B"])[0],
            "inflow": s["inflow"][-1], "steps": s["step"][-1]}


if len(sys.argv) < 2 or sys.argv[1] not in ("rollers", "wall"):
    sys.exit("usage: compare_boundaries.py rollers|wall [seeds...]")
kind = sys.argv[1]
g = geometry()
seeds = sys.argv[2:] or ["1", "2", "3"]
runs = {(s, b): summary(f"s{s}.{tag}", g) for s in seeds for b, tag in (("held", "np1"), (kind, kind))}
print(f"the 20 MPa tunnel at 1e5 s: held band against {'rollers' if kind == 'rollers' else 'an unbonded wall'}, "
      "one rank, per packing")
cols = ["breaks", "top", "sides", "elsewhere", "liner", "B", "inflow", "steps"]
heads = ["broken", "band top", "band sides", "elsewhere", "liner 1st (s)", "near B (s)", "inflow", "steps"]
print(f"{'seed':>4} {'boundary':>8} " + " ".join(f"{h:>13}" for h in heads))
for s in seeds:
    for b in ("held", kind):
        r = runs[(s, b)]
        print(f"{s:>4} {b:>8} " + " ".join(f"{r[c]:13.4g}" for c in cols))
if len(seeds) >= 3:
    print(f"\n{kind} against held, per seed, and p of the paired differences (exact sign flip):")
    print("counts by their differences (zeros included), the rest by log ratios")
    for c, h in zip(cols, heads):
        pairs = [(runs[(s, "held")][c], runs[(s, kind)][c]) for s in seeds]
        if c in ("breaks", "top", "sides", "elsewhere", "steps"):
            d = [b - a for a, b in pairs]
            print(f"  {h:>13}: sum {sum(a for a, _ in pairs):9.4g} -> {sum(b for _, b in pairs):9.4g}, "
                  f"median difference {statistics.median(d):+9.4g}, p = {sign_flip_p(d):.3f} ({len(d)} seeds)")
        else:
            d = [math.log(b / a) for a, b in pairs if a > 0 and b > 0]
            if len(d) >= 3:
                print(f"  {h:>13}: median ratio {math.exp(statistics.median(d)):6.2f}, "
                      f"p = {sign_flip_p(d):.3f} ({len(d)} seeds with both)")
