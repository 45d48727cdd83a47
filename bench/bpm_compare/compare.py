#!/usr/bin/env python3
"""Elastic modulus, strength and cost per bond-step of bond_style parallel and of
bpm/rotational on the same specimen (run.sh makes the inputs): results.SPEC.txt and
fig_bpm_compare.SPEC.png (SPEC: the tag run.sh gives, e.g. mixed, equal-smooth)."""
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

STYLES = {"parallel": "bond_style parallel (this package)",
          "bpm": "bpm/rotational, calibrated (LAMMPS 2025)"}
MODES = ("compression", "tension")
SPEC = sys.argv[1] if len(sys.argv) > 1 else "mixed"


def curve(style, mode):
    d = np.loadtxt(f"curve.{SPEC}.{style}.{mode}.dat")
    return d[:, 0], d[:, 1], d[:, 2]


def summary(strain, stress, intact):
    peak = int(stress.argmax())
    pre = slice(0, peak + 1)
    sel = (stress[pre] >= 0.1 * stress[peak]) & (stress[pre] <= 0.5 * stress[peak])
    modulus = np.polyfit(strain[pre][sel], stress[pre][sel], 1)[0]
    return modulus, stress[peak], strain[peak], intact[0] - intact[peak]


def bond_cost(style, mode):
    """seconds of LAMMPS's Bond timer per bond-step, with the bonds at the start"""
    log = open(f"log.{SPEC}.{style}.{mode}").read()
    steps = int(re.search(r"Loop time of \S+ on \d+ procs for (\d+) steps", log).group(1))
    bond_s = float(re.search(r"^Bond\s+\|\s+(\S+)", log, re.M).group(1))
    pair_s = float(re.search(r"^Pair\s+\|\s+(\S+)", log, re.M).group(1))
    return bond_s, pair_s, steps


def main():
    rows = {}
    for mode in MODES:
        for style in STYLES:
            s, p, n = curve(style, mode)
            rows[style, mode] = summary(s, p, n) + bond_cost(style, mode) + (n[0],)
    with open(f"results.{SPEC}.txt", "w") as f:
        f.write("# style mode modulus_GPa peak_MPa strain_at_peak_percent bonds_broken_at_peak "
                "bond_s pair_s steps ns_per_bond_step\n")
        for (style, mode), (e, peak, at, broken, bond_s, pair_s, steps, bonds) in rows.items():
            f.write(f"{style} {mode} {e / 1e9:.2f} {peak / 1e6:.2f} {at * 100:.4f} {broken:.0f} "
                    f"{bond_s:.3f} {pair_s:.3f} {steps} {bond_s / steps / bonds * 1e9:.1f}\n")
    print(open(f"results.{SPEC}.txt").read(), end="")

    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    colour = {"parallel": "tab:blue", "bpm": "tab:red"}
    for ax, mode, letter in zip(axes[:2], MODES, "ab"):
        for style, label in STYLES.items():
            s, p, _ = curve(style, mode)
            e, peak, at = rows[style, mode][:3]
            ax.plot(s * 100, p / 1e6, color=colour[style],
                    label=f"{label}\nE = {e / 1e9:.1f} GPa, peak {peak / 1e6:.1f} MPa")
        ax.set_xlabel(f"axial strain, {mode} (%)")
        ax.set_ylabel(f"axial stress, {mode} (MPa)")
        ax.set_title(f"({letter}) uniaxial {mode}")
        ax.legend(fontsize=8, loc="lower right" if mode == "compression" else "upper right")
        ax.set_ylim(bottom=0)
    ax = axes[2]
    for style, label in STYLES.items():
        for mode, ls in zip(MODES, ("-", "--")):
            s, _, n = curve(style, mode)
            ax.plot(s * 100, n[0] - n, color=colour[style], ls=ls, label=f"{style}, {mode}")
    ax.set_xlabel("axial strain (%)")
    ax.set_ylabel("broken bonds")
    ax.set_title("(c) bonds broken")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(f"fig_bpm_compare.{SPEC}.png", dpi=120)


if __name__ == "__main__":
    main()
