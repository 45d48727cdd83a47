#!/usr/bin/python3
"""Shares of a perf profile of bench/in.profile_coupled by group: the fluid update (fix
pipedomain: areas, apertures, flows, pressures, forces), the contacts (pair granular), the bond
style, integration and damping, the network's rebuilds and LAMMPS's neighbour and special lists,
the rest. Both shares come from one run, so their ratio does not drift with the machine's speed
as the difference of two timed runs does.

    tools/perf-shares.py perf.data [more.data ...]"""
import re
import subprocess
import sys

GROUPS = [  # first match wins
    ("contacts", ("PairGranular",)),
    ("bonds", ("BondParallel", "evaluate_along", "advance_state", "rotation_angle",
               "FixBondParallelState")),
    ("integration", ("FixNVESphere", "FixDampingLocal", "FixEnforce2D")),
    ("fluid", ("FixPipedomain::", "FixPipedomainNetwork::shoelace", "FixPipedomainNetwork::geometry",
               "FixPipedomainPressure", "pipedomain::explicit_update",
               "pipedomain::corner_sums")),
    ("network", ("FixPipedomainNetwork", "pipedomain::", "Special::", "NPair", "NBin", "Neighbor",
                 "NTopo")),
]


def shares(path):
    report = subprocess.run(["perf", "report", "-i", path, "--no-children", "--sort", "symbol",
                             "--stdio"], capture_output=True, text=True, check=True).stdout
    total = {name: 0.0 for name, _ in GROUPS}
    total["other"] = 0.0
    for line in report.splitlines():
        m = re.match(r"\s*([0-9.]+)%\s+\[[.k]\]\s+(.*?)\s*$", line)
        if m:
            symbol = m.group(2)
            group = next((name for name, keys in GROUPS if any(k in symbol for k in keys)), "other")
            total[group] += float(m.group(1))
    return total


for path in sys.argv[1:]:
    s = shares(path)
    mechanics = s["contacts"] + s["bonds"] + s["integration"]
    print(f"{path}: " + ", ".join(f"{k} {v:.1f} %" for k, v in s.items()) +
          f"; fluid / mechanics {s['fluid'] / mechanics:.3f}")
