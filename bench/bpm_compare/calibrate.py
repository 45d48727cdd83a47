#!/usr/bin/env python3
"""Micro-parameters of bond_style bpm/rotational matched, bond by bond on average, to the
parallel bonds of one specimen (LAMMPS 2025's BPM package against this package).

    calibrate.py specimen.data Eb kappa lambda sigma_c c phi_deg > bpm.coeff

The specimen's bonds are the touching pairs (distance <= (R1 + R2)(1 + 1e-6)), as
create_bonds/contact makes them. For each bond the parallel bond has (unit thickness,
Rb = lambda min(R1, R2), A = 2 Rb, I = 2/3 Rb^3, kn = Eb / (R1 + R2)):

    normal stiffness   kn A          (N/m)      -> kr of bpm/rotational
    shear stiffness    kn A / kappa  (N/m)      -> ks (same shear displacement R (a1 + a2))
    bending stiffness  kn I          (N m/rad)  -> kb (2D spin is BPM's bending)
    tension at failure A min(sigma_c, c / tan phi): pure pull fails by the shear branch
                       once c - sigma tan phi <= 0                         -> Fr,c
    shear at failure   c A  (no normal force)                              -> Fs,c
    moment at failure  sigma_c I / Rb  (beta = 1, no normal force)         -> Tb,c

BPM takes one value per bond type: the means over the specimen's bonds. Twist never occurs
in 2D; its stiffness and limit are set so that it cannot matter. The output is a LAMMPS
include file.
"""
import math
import sys


def atoms(path):
    out = []
    with open(path) as f:
        lines = f.read().splitlines()
    start = next(i for i, l in enumerate(lines) if l.startswith("Atoms"))
    for l in lines[start + 2:]:
        w = l.split()
        if not w:
            if out:
                break
            continue
        if not w[0].isdigit():
            break
        # hybrid sphere bond: id type x y z diameter density molecule
        out.append((float(w[2]), float(w[3]), 0.5 * float(w[5])))
    return out


def bonds(disks, tol=1e-6):
    rmax = max(r for _, _, r in disks)
    cell = 2.0 * rmax * (1 + tol)
    grid = {}
    for k, (x, y, _) in enumerate(disks):
        grid.setdefault((int(x // cell), int(y // cell)), []).append(k)
    for (cx, cy), members in grid.items():
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for j in grid.get((cx + dx, cy + dy), []):
                    for i in members:
                        if i >= j:
                            continue
                        xi, yi, ri = disks[i]
                        xj, yj, rj = disks[j]
                        if math.hypot(xj - xi, yj - yi) <= (ri + rj) * (1 + tol):
                            yield ri, rj


def main():
    data = sys.argv[1]
    eb, kappa, lam, sigc, coh, phi = (float(v) for v in sys.argv[2:8])
    tanphi = math.tan(math.radians(phi))
    sums = [0.0] * 6
    n = 0
    for ri, rj in bonds(atoms(data)):
        rb = lam * min(ri, rj)
        area, inertia, kn = 2 * rb, 2.0 / 3.0 * rb ** 3, eb / (ri + rj)
        pull = min(sigc, coh / tanphi) if tanphi > 0 else sigc
        vals = (kn * area, kn * area / kappa, kn * inertia, area * pull, coh * area,
                sigc * inertia / rb)
        sums = [s + v for s, v in zip(sums, vals)]
        n += 1
    kr, ks, kb, fr, fs, tb = (s / n for s in sums)
    print(f"# bpm/rotational matched to the parallel bonds of {data}: means over {n} bonds")
    print(f"# Eb {eb:g} kappa {kappa:g} lambda {lam:g} sigma_c {sigc:g} c {coh:g} phi {phi:g}")
    print(f"variable bpm_kr  equal {kr:.6e}   # N/m")
    print(f"variable bpm_ks  equal {ks:.6e}   # N/m")
    print(f"variable bpm_kb  equal {kb:.6e}   # N m/rad")
    print(f"variable bpm_frc equal {fr:.6e}   # N")
    print(f"variable bpm_fsc equal {fs:.6e}   # N")
    print(f"variable bpm_tbc equal {tb:.6e}   # N m")
    print(f"variable bpm_bonds equal {n}")


if __name__ == "__main__":
    main()
