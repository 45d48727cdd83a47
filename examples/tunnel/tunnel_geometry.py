#!/usr/bin/python3
"""The tunnel scene of the paper (Fig. 4A) as numbers: the rock box, the tunnel, its liner and
the two faults, from a few parameters. Prints the pipedomain_pack options (--emit pack), the
LAMMPS variables of the deck (--emit lammps) or writes the outlines for the plots (--emit json).

    tunnel_geometry.py --emit pack [--rmin 0.05 --rmax 0.075 --seed 1] [scene options]

Scene options (defaults: the paper's description, our choice of the positions it leaves open):
  --size 10          rock mass, a square (m)
  --diameter 3       tunnel opening (m); its centre is the centre of the box
  --liner 0.3        liner thickness (m), outside the opening
  --fault1 ANGLE DIP WIDTH TOP    the wider fault: meets the liner at polar angle ANGLE (deg,
                     from +x) = point A, rises at DIP (deg from horizontal, towards +x when
                     < 90) with WIDTH (m), up to height TOP (m; the box top reaches the
                     pressure boundary)      default 60 70 0.4 10
  --fault2 ...       the narrower, lower fault at point B   default 125 110 0.2 8.5
"""
import argparse
import json
import math


def parse():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--emit", choices=["pack", "lammps", "json"], required=True)
    ap.add_argument("--size", type=float, default=10.0)
    ap.add_argument("--diameter", type=float, default=3.0)
    ap.add_argument("--liner", type=float, default=0.3)
    ap.add_argument("--band", type=float, default=0.2)  # the held outer band (fixed boundary)
    ap.add_argument("--fault1", type=float, nargs=4, default=[60.0, 70.0, 0.4, 10.0])
    ap.add_argument("--fault2", type=float, nargs=4, default=[125.0, 110.0, 0.2, 8.5])
    ap.add_argument("--rmin", type=float, default=0.05)
    ap.add_argument("--rmax", type=float, default=0.075)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="tunnel.data")
    return ap.parse_args()


def fault_band(cx, cy, r_liner, angle, dip, width, top):
    """the band of a fault: from just inside the liner's outer face at the polar angle up to the
    height top, as a quadrilateral; and the point where its axis meets the liner"""
    a, d = math.radians(angle), math.radians(dip)
    px, py = cx + r_liner * math.cos(a), cy + r_liner * math.sin(a)     # on the liner's face
    ux, uy = math.cos(d), math.sin(d)                                   # up the fault
    nx, ny = -uy, ux                                                    # across it
    # start inside the liner ring (the liner zone overrides it), end at the top
    s0 = -0.5 * width
    s1 = (top - py) / uy
    h = 0.5 * width
    corners = [(px + s0 * ux - h * nx, py + s0 * uy - h * ny), (px + s1 * ux - h * nx, py + s1 * uy - h * ny),
               (px + s1 * ux + h * nx, py + s1 * uy + h * ny), (px + s0 * ux + h * nx, py + s0 * uy + h * ny)]
    return corners, (px, py)


def scene(args):
    c = 0.5 * args.size
    rt = 0.5 * args.diameter
    rl = rt + args.liner
    f1, a = fault_band(c, c, rl, *args.fault1)
    f2, b = fault_band(c, c, rl, *args.fault2)
    return {"size": args.size, "cx": c, "cy": c, "r_tunnel": rt, "r_liner": rl, "faults": [f1, f2],
            "A": a, "B": b, "widths": [args.fault1[2], args.fault2[2]], "band": args.band}


def main():
    args = parse()
    s = scene(args)
    if args.emit == "json":
        print(json.dumps(s, indent=1))
    elif args.emit == "lammps":
        # variables for the deck: centre, radii, points A and B
        for k, v in [("cx", s["cx"]), ("cy", s["cy"]), ("rt", s["r_tunnel"]), ("rl", s["r_liner"]),
                     ("size", s["size"]), ("band", s["band"]), ("ax", s["A"][0]), ("ay", s["A"][1]), ("bx", s["B"][0]),
                     ("by", s["B"][1])]:
            print(f"-var {k} {v:.6g}", end=" ")
        print()
    else:
        opts = [f"--box 0 {s['size']:g} 0 {s['size']:g}", f"--radius {args.rmin:g} {args.rmax:g}",
                f"--seed {args.seed}", f"--hole {s['cx']:g} {s['cy']:g} {s['r_tunnel']:g}"]
        for f in s["faults"]:      # faults first: the liner zone, last, wins where they overlap
            opts.append("--polygon 2 " + " ".join(f"{x:.6g} {y:.6g}" for x, y in f) + " \\;")
        opts.append(f"--ring 3 {s['cx']:g} {s['cy']:g} {s['r_tunnel']:g} {s['r_liner']:g}")
        opts.append(f"-o {args.out}")
        print(" ".join(opts))


if __name__ == "__main__":
    main()
