#!/usr/bin/python3
"""Vertex counts and areas of the domains in a dump local of compute pipedomain/polygon:
a histogram PNG and a short table on stdout (the margin between pores and voids)."""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

dump, png = sys.argv[1], sys.argv[2]
rows = []
with open(dump) as f:
    lines = f.read().splitlines()
i = 0
while i < len(lines):
    if lines[i].startswith("ITEM: NUMBER OF ENTRIES"):
        n = int(lines[i + 1])
    if lines[i].startswith("ITEM: ENTRIES"):
        rows = [list(map(float, l.split())) for l in lines[i + 1:i + 1 + n]]
        i += 1 + n
        continue
    i += 1
a = np.array(rows)
dom = a[a[:, 5] == 1]
voids = a[a[:, 5] != 1]
counts = dom[:, 4].astype(int)
print(f"domains {len(dom)}, voids {len(voids)}")
print(f"domain vertices: mean {counts.mean():.2f}, median {np.median(counts):.0f}, max {counts.max()}")
for q in (50, 90, 99, 99.9):
    print(f"  {q:5.1f} % of domains have <= {np.percentile(counts, q):.0f} vertices")
print(f"domain area: mean {dom[:, 3].mean():.4e} m^2, max {dom[:, 3].max():.4e} m^2, total {dom[:, 3].sum():.6f} m^2")
for v in voids:
    print(f"void id {v[0]:.0f}: class {v[5]:.0f}, {v[4]:.0f} vertices, area {v[3]:.6f} m^2")
fig, ax = plt.subplots(figsize=(6, 4), dpi=120)
ax.hist(counts, bins=np.arange(2.5, counts.max() + 1.5), color="tab:blue")
ax.set_yscale("log")
ax.set_xlabel("vertices per domain")
ax.set_ylabel("domains")
ax.set_title("pore sizes of the column (void/vertices default: 60)")
fig.tight_layout()
fig.savefig(png, metadata={"Software": None})
