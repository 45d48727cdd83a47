#!/bin/bash
# The speed table of doc/speed.md (a benchmark, not a test; ~8 minutes on 2 cores):
# bench_polygon (a bonded packing of 8 m x 8 m, ~104,000 disks: mechanical step, network
# rebuild, fix pipedomain every step and every 10 steps, memory per disk) and LAMMPS's own
# bonded granular run (bench/in.native_bonded) on 1 and 2 ranks, ROUNDS rounds of pairs
# (1 rank, then 2), each ratio taken within a pair; medians over the rounds. The machine's
# memory rates on one core (bench_memory) go with it.
#   tools/bench-speed.sh [rounds]      (default 3)
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-3}
tools/setup-debian.sh >/dev/null
cmake -S . -B build >/dev/null
cmake --build build -j 2 --target bench_polygon bench_memory lmp_pipedomain >/dev/null
out=build/bench_speed
mkdir -p "$out"
run() { mpirun --oversubscribe --allow-run-as-root -np "$@"; }
build/bench_memory > "$out/memory.txt"
for r in $(seq 1 "$rounds"); do
  for np in 1 2; do
    run "$np" build/bench_polygon > "$out/polygon.$r.$np.txt"
    run "$np" build/lmp_pipedomain -in bench/in.native_bonded -log none -echo none \
      > "$out/native.$r.$np.txt"
  done
done
/usr/bin/python3 - "$out" "$rounds" <<'PY'
import re, statistics, subprocess, sys
out, rounds = sys.argv[1], int(sys.argv[2])
med = statistics.median

def polygon(path):
    t = open(path).read()
    num = lambda label: re.search(re.escape(label) + r"[^\n]*?\s([0-9.e+-]+)\s+([0-9.e+-]+)", t)
    d = {"disks": float(re.search(r"disks (\d+)", t).group(1))}
    for key, label in (("mech", "mechanical step (median"), ("rebuild", "network rebuild (median"),
                       ("rebuild_full", "network rebuild, planarity in full"),
                       ("flow", "step with fix pipedomain, forces on"),
                       ("flow10", "step with fix pipedomain every 10")):
        m = num(label)
        d[key], d[key + "_ratio"] = float(m.group(1)), float(m.group(2))
    m = re.search(r"network (\d+)\s+fluid (\d+)\s+bond states (\d+)", t)
    d["mem"] = tuple(int(x) for x in m.groups())
    return d

def native(path):
    m = re.findall(r"Loop time of ([0-9.e+-]+) on \d+ procs for (\d+) steps with (\d+) atoms",
                   open(path).read())[-1]
    return float(m[0]) / int(m[1]), int(m[2])

P = {(r, np): polygon(f"{out}/polygon.{r}.{np}.txt") for r in range(1, rounds + 1) for np in (1, 2)}
N = {(r, np): native(f"{out}/native.{r}.{np}.txt") for r in range(1, rounds + 1) for np in (1, 2)}
R = range(1, rounds + 1)
cpu = [l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")][0]
ver = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "liblammps-dev"], capture_output=True,
                     text=True).stdout
print(f"machine: {subprocess.run(['nproc'], capture_output=True, text=True).stdout.strip()} cores, {cpu}; LAMMPS {ver}")
disks, natoms = P[(1, 1)]["disks"], N[(1, 1)][1]
print("memory, one core: " + open(f"{out}/memory.txt").read().split(" (checksum")[0])
print(f"packing: {disks:.0f} disks; native lattice: {natoms} disks, 3 bonds per disk; {rounds} rounds\n")
print("| what | 1 rank | 2 ranks | goal |\n|---|---|---|---|")
def row(what, f, goal, fmt="{:.3g}"):
    vals = {np: [f(r, np) for r in R] for np in (1, 2)}
    cell = lambda v: fmt.format(med(v)) + " (" + ", ".join(fmt.format(x) for x in v) + ")"
    print(f"| {what} | {cell(vals[1])} | {cell(vals[2])} | {goal} |")
row("fix pipedomain every step (1 sub-step), added to a mechanical step (%)",
    lambda r, np: 100 * (P[(r, np)]["flow_ratio"] - 1), "<= +10 %", "{:+.1f}")
row("the same with every 10 (%)", lambda r, np: 100 * (P[(r, np)]["flow10_ratio"] - 1), "<= +2 %", "{:+.1f}")
row("mechanical step per disk (us per disk-step)", lambda r, np: 1e6 * P[(r, np)]["mech"] / disks, "")
row("LAMMPS's native bonded run per disk (us per disk-step)", lambda r, np: 1e6 * N[(r, np)][0] / natoms, "(reference)")
row("mechanical step against the native one, per disk", lambda r, np: (P[(r, np)]["mech"] / disks) / (N[(r, np)][0] / natoms), "<= 1.3x", "{:.2f}x")
row("network rebuild, planarity test carried over (mechanical steps)", lambda r, np: P[(r, np)]["rebuild_ratio"], "<= 4", "{:.2f}")
row("network rebuild, planarity tested in full (mechanical steps)", lambda r, np: P[(r, np)]["rebuild_full_ratio"], "<= 4", "{:.2f}")
pair = lambda key: [P[(r, 1)][key] / P[(r, 2)][key] for r in R]
for what, vals, goal in (("coupled step (fluid every step), 2 ranks against 1", pair("flow"), ">= 1.8x"),
                         ("mechanical step, 2 ranks against 1", pair("mech"), ""),
                         ("LAMMPS's native run, 2 ranks against 1", [N[(r, 1)][0] / N[(r, 2)][0] for r in R], "(reference)")):
    print(f"| {what} | | {med(vals):.2f}x (" + ", ".join(f"{v:.2f}" for v in vals) + f") | {goal} |")
mem = P[(1, 1)]["mem"]
print(f"| memory per disk (bytes): network, fluid, bond states | {mem[0]}, {mem[1]}, {mem[2]} (sum {sum(mem)}) | | |")
PY
