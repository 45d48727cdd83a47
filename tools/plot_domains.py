#!/usr/bin/python3
"""Draw a pipe-domain network written by `write_pipedomain` (legacy VTK) as a PNG.

    /usr/bin/python3 tools/plot_domains.py network.vtk network.png [--field area] [--zoom X0 X1 Y0 Y1]

Domains are filled by a cell field (area, id, vertices, or any field a later command adds,
e.g. pressure), pipes are the grey polygon edges (the paper's Fig. 2B), voids are outlined
in black. Needs numpy and matplotlib (Debian: python3-matplotlib)."""
import argparse

import matplotlib
import matplotlib.colors

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import LineCollection, PolyCollection


# colour-bar labels with units of the fields write_pipedomain writes
LABELS = {"area": "domain area (m^2)", "vertices": "vertices per domain", "pressure": "pore pressure (Pa)",
          "id": "domain id", "class": "face class"}


def read_vtk(path):
    with open(path) as f:
        tokens = f.read().split("\n")
    points, lines, polys, fields = None, [], [], {}
    i = 0
    while i < len(tokens):
        words = tokens[i].split()
        if not words:
            i += 1
            continue
        key = words[0]
        if key == "POINTS":
            n = int(words[1])
            points = np.loadtxt(tokens[i + 1:i + 1 + n], ndmin=2)[:, :2]
            i += 1 + n
        elif key in ("LINES", "POLYGONS"):
            n = int(words[1])
            cells = [list(map(int, t.split()[1:])) for t in tokens[i + 1:i + 1 + n]]
            (lines if key == "LINES" else polys).extend(cells)
            i += 1 + n
        elif key == "SCALARS":
            ncell = len(lines) + len(polys)
            fields[words[1]] = np.array(tokens[i + 2:i + 2 + ncell], dtype=float)
            i += 2 + ncell
        else:
            i += 1
    nl = len(lines)
    return points, lines, polys, {k: (v[:nl], v[nl:]) for k, v in fields.items()}


def area_centroids(points, polys):
    """centroid x, centroid y and signed area of each polygon (shoelace; the vertex mean is
    biased for irregular polygons)"""
    cx, cy, area = [], [], []
    for c in polys:
        x, y = points[c, 0], points[c, 1]
        x1, y1 = np.roll(x, -1), np.roll(y, -1)
        cr = x * y1 - x1 * y
        a = cr.sum() / 2
        area.append(a)
        cx.append(((x + x1) * cr).sum() / (6 * a))
        cy.append(((y + y1) * cr).sum() / (6 * a))
    return np.array(cx), np.array(cy), np.array(area)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("vtk")
    ap.add_argument("png")
    ap.add_argument("--field", default="area", help="cell field that colours the domains, or 'none'")
    ap.add_argument("--zoom", nargs=4, type=float, metavar=("X0", "X1", "Y0", "Y1"))
    ap.add_argument("--title", default=None)
    args = ap.parse_args()

    points, lines, polys, fields = read_vtk(args.vtk)
    fig, ax = plt.subplots(figsize=(7, 7), dpi=150)
    shapes = [points[c] for c in polys]
    if args.field != "none":
        if args.field not in fields:
            raise SystemExit(f"no field {args.field} in {args.vtk}; have {sorted(fields)}")
        values = fields[args.field][1]
        label = LABELS.get(args.field, args.field)
        if len(values) and np.all(values == np.round(values)) and values.max() - values.min() <= 30:
            # integer counts: one colour per value, ticks on the values
            lo, hi = int(values.min()), int(values.max())
            cmap = plt.get_cmap("viridis", hi - lo + 1)
            norm = matplotlib.colors.BoundaryNorm(np.arange(lo - 0.5, hi + 1.5), cmap.N)
            pc = PolyCollection(shapes, array=values, cmap=cmap, norm=norm, edgecolors="0.45", linewidths=0.3)
            fig.colorbar(pc, ax=ax, shrink=0.8, label=label, ticks=np.arange(lo, hi + 1, max(1, (hi - lo) // 10)))
        else:
            pc = PolyCollection(shapes, array=values, cmap="viridis", edgecolors="0.45", linewidths=0.3)
            fig.colorbar(pc, ax=ax, shrink=0.8, label=label)
    else:
        pc = PolyCollection(shapes, facecolors="none", edgecolors="0.45", linewidths=0.3)
    ax.add_collection(pc)
    centroids = np.array([s.mean(axis=0) for s in shapes]) if shapes else np.zeros((0, 2))
    ax.plot(centroids[:, 0], centroids[:, 1], ".", ms=0.8, color="tab:red")
    ax.add_collection(LineCollection([points[c] for c in lines], colors="k", linewidths=0.8))
    ax.set_aspect("equal")
    ax.autoscale_view()
    if args.zoom:
        ax.set_xlim(args.zoom[0], args.zoom[1])
        ax.set_ylim(args.zoom[2], args.zoom[3])
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(args.title or f"{len(polys)} domains, {len(lines)} voids")
    fig.tight_layout()
    fig.savefig(args.png, metadata={"Software": None})    # no version stamp: reruns give the same file


if __name__ == "__main__":
    main()
