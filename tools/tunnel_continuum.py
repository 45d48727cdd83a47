#!/usr/bin/python3
"""Steady seepage into a drained circular tunnel in a rectangle, as a continuum: the check of
the pipe-domain field of examples/tunnel without the particles.

    tunnel_continuum.py COLUMN.vtk Q_COLUMN TUNNEL.vtk Q_TUNNEL [--p0 1e7] [--cx 5 --cy 5]

COLUMN.vtk / Q_COLUMN: a steady column of the same packing (pressure P0 on top, 0 at the
bottom) and its flow rate: the packing's effective mobility sigma = Q H / (P0 W), with H the
distance between the innermost prescribed domains and W the free domains' area over H.
TUNNEL.vtk / Q_TUNNEL: the rock-only tunnel (P0 on top, the tunnel drained, the other sides
impermeable) and its inflow. The continuum problem has the network's own boundaries: the
prescribed level of the top domains, the tunnel's rim (mean radius of the cavity's vertices,
the particle centres the drained pipes start from), and the outer rim on the other sides.

div(sigma grad P) = 0 is solved by finite differences (5-point stencil, Shortley-Weller
distances where a grid link crosses the tunnel's rim, mirror nodes on the impermeable sides)
with a sparse direct solve (scipy), on three grids: the inflow from the top on the finest grid is the continuum value (it changes by less than
1e-5 between the grids), and the inflow at the rim, extrapolated with its observed order,
checks it."""
import argparse
import math
import sys

import numpy as np
import scipy.sparse
import scipy.sparse.linalg

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from plot_domains import area_centroids, read_vtk  # noqa: E402


def mobility(vtk, q, p0):
    pts, lines, polys, fields = read_vtk(vtk)
    cx, cy, area = area_centroids(pts, polys)
    p = fields["pressure"][1]
    top = p >= p0 * (1 - 1e-12)
    bottom = (p <= 1e-12 * p0) & (cy < cy.mean())
    lo, hi = cy[top].min(), cy[bottom].max()
    free = (cy > hi) & (cy < lo)
    H = lo - hi
    W = area[free].sum() / H
    return abs(q) * H / (p0 * W), H, W


def tunnel_boundaries(vtk, cx0, cy0, p0):
    pts, lines, polys, fields = read_vtk(vtk)
    cx, cy, area = area_centroids(pts, polys)
    p = fields["pressure"][1]
    y_top = cy[p >= p0 * (1 - 1e-12)].min()
    rims = [pts[c] for c in lines]
    r_of = [np.hypot(r[:, 0] - cx0, r[:, 1] - cy0) for r in rims]
    cavity = int(np.argmin([r.max() for r in r_of]))
    r_tunnel = r_of[cavity].mean()
    outer = rims[1 - cavity] if len(rims) == 2 else np.vstack([r for k, r in enumerate(rims) if k != cavity])
    x_lo = np.median(outer[outer[:, 0] < cx0 - 3, 0])
    x_hi = np.median(outer[outer[:, 0] > cx0 + 3, 0])
    y_lo = np.median(outer[outer[:, 1] < cy0 - 3, 1])
    return {"x_lo": x_lo, "x_hi": x_hi, "y_lo": y_lo, "y_top": y_top, "r": r_tunnel}


def solve(b, cx, cy, h, sigma, p0):
    """inflow into the tunnel (m^2/s per m) on a grid of spacing about h"""
    nx = int(round((b["x_hi"] - b["x_lo"]) / h)) + 1
    ny = int(round((b["y_top"] - b["y_lo"]) / h))    # rows below the prescribed top row
    hx = (b["x_hi"] - b["x_lo"]) / (nx - 1)
    hy = (b["y_top"] - b["y_lo"]) / ny
    xs = b["x_lo"] + hx * np.arange(nx)
    ys = b["y_lo"] + hy * np.arange(ny)              # row ny is the top, at p0
    X, Y = np.meshgrid(xs, ys)
    inside = np.hypot(X - cx, Y - cy) < b["r"]
    index = -np.ones(X.shape, dtype=int)
    index[~inside] = np.arange((~inside).sum())
    n = (~inside).sum()
    rows, cols, vals, rhs = [], [], [], np.zeros(n)
    q_rim = []    # per cut link: (row, coefficient) of the flux into the tunnel

    def cut(x, y, dx, dy):
        """fraction of the link from (x, y) along (dx, dy) to the rim"""
        fx, fy = x - cx, y - cy
        a = dx * dx + dy * dy
        bb = 2 * (fx * dx + fy * dy)
        c = fx * fx + fy * fy - b["r"] ** 2
        return (-bb - math.sqrt(bb * bb - 4 * a * c)) / (2 * a)

    def link(i, j, di, dj, hh):
        """the neighbour along (di, dj): ('node', index, length), ('rim', -1, length to the
        rim), or ('top', -1, hh); the impermeable sides and bottom mirror the node (no flux)"""
        ii, jj = i + di, j + dj
        if ii < 0 or ii >= nx:
            ii = i - di
        if jj < 0:
            jj = j - dj
        if jj == ny:
            return "top", -1, hh
        if inside[jj, ii]:
            return "rim", -1, cut(xs[i], ys[j], di * hh, dj * hh) * hh
        return "node", index[jj, ii], hh

    for j in range(ny):
        for i in range(nx):
            k = index[j, i]
            if k < 0:
                continue
            diag = 0.0
            for axis, hh in (((1, 0), hx), ((0, 1), hy)):
                ends = [link(i, j, axis[0] * s, axis[1] * s, hh) for s in (1, -1)]
                for e, (kind, nb, length) in enumerate(ends):
                    # Shortley-Weller: 2 / (h_this (h_this + h_other)) per end
                    w = 2.0 / (length * (length + ends[1 - e][2]))
                    diag += w
                    if kind == "node":
                        rows.append(k)
                        cols.append(nb)
                        vals.append(-w)
                    elif kind == "top":
                        rhs[k] += w * p0
                    else:
                        # flux into the tunnel across this link's face (width of the other axis)
                        q_rim.append((k, (hy if axis == (1, 0) else hx) / length))
            rows.append(k)
            cols.append(k)
            vals.append(diag)
    A = scipy.sparse.csr_matrix((vals, (rows, cols)), shape=(n, n))
    P = scipy.sparse.linalg.spsolve(A.tocsc(), rhs)
    # into the tunnel: sigma (P - 0) / link length x the width of the link's face
    q_in = sigma * sum(P[k] * c for k, c in q_rim)
    # from the top: sigma (p0 - P) / hy x hx per top node
    top = index[ny - 1, :]
    q_top = sigma * sum((p0 - P[k]) / hy * hx * (0.5 if i in (0, nx - 1) else 1.0) for i, k in enumerate(top) if k >= 0)
    return q_in, q_top, hx


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("column_vtk")
    ap.add_argument("q_column", type=float)
    ap.add_argument("tunnel_vtk")
    ap.add_argument("q_tunnel", type=float)
    ap.add_argument("--p0", type=float, default=1e7)
    ap.add_argument("--cx", type=float, default=5.0)
    ap.add_argument("--cy", type=float, default=5.0)
    ap.add_argument("--h", type=float, default=0.05, help="coarsest grid spacing (m); then h/2, h/4")
    args = ap.parse_args()
    sigma, H, W = mobility(args.column_vtk, args.q_column, args.p0)
    b = tunnel_boundaries(args.tunnel_vtk, args.cx, args.cy, args.p0)
    print(f"column: H {H:.4f} m, W {W:.4f} m, sigma_eff {sigma:.6e} m^2/(Pa s)")
    print(f"tunnel network: rim radius {b['r']:.4f} m, outer rim x {b['x_lo']:.4f}-{b['x_hi']:.4f} m, "
          f"bottom {b['y_lo']:.4f} m, prescribed top {b['y_top']:.4f} m")
    qs, tops = [], []
    for k in range(3):
        h = args.h / 2 ** k
        q_in, q_top, hx = solve(b, args.cx, args.cy, h, sigma, args.p0)
        qs.append(q_in)
        tops.append(q_top)
        print(f"grid h {hx:.5f} m: inflow at the rim {q_in:.6e}, from the top {q_top:.6e} m^2/s")
    # Richardson with the observed order (the rim's stair of cut links converges unevenly)
    order = math.log(abs((qs[0] - qs[1]) / (qs[1] - qs[2]))) / math.log(2) if qs[1] != qs[2] else 2.0
    q_ext = qs[2] + (qs[2] - qs[1]) / (2.0 ** order - 1.0)
    q_dem = abs(args.q_tunnel)
    # the continuum value: the inflow from the top on the finest grid (it changes by less than
    # 1e-5 between the grids); the rim's extrapolated inflow is its check
    q_cont = tops[2]
    print(f"continuum inflow {q_cont:.6e} m^2/s (from the top, finest grid); at the rim, extrapolated "
          f"(observed order {order:.2f}): {q_ext:.6e} ({q_ext / q_cont - 1:+.1e})")
    print(f"pipe-domain inflow {q_dem:.6e} m^2/s: relative difference {q_dem / q_cont - 1:+.4f}")


if __name__ == "__main__":
    main()
