#!/bin/bash
# Speed against error of the pressure solvers (a benchmark, not a test; ~10 minutes on 2 cores):
# the seepage column on one rank, then a ~1e5-disk network on 1 and 2 ranks. Writes
# build/solver_bench_column.tsv and doc/img/solver_speed_error.png and prints the tables.
#   tools/bench-solvers.sh [width height]    (the large network, default 8 x 8 m)
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup-debian.sh >/dev/null
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j 2 --target bench_solvers lmp_pipedomain pipedomain_pack >/dev/null
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "LAMMPS: $(dpkg-query -W -f='${Version}' liblammps-dev), hypre $(dpkg-query -W -f='${Version}' libhypre-dev)"
# the explicit path on 1 and 2 ranks: 5 alternating pairs of runs, the median of each
./build/pipedomain_pack --box 0 1 0 2 --radius 0.01 0.015 --seed 1 -o /tmp/bench_column.data >/dev/null
echo "--- explicit column, 150 steps (~1e5 sub-steps), wall seconds of 5 runs per rank count"
for round in 1 2 3 4 5; do
  for np in 1 2; do
    /usr/bin/time -f "$np %e" mpirun --oversubscribe --allow-run-as-root -np $np build/lmp_pipedomain \
      -in bench/in.explicit_column -log none -screen none 2>&1 | tail -1
  done
done | /usr/bin/python3 -c '
import sys, statistics
t = {}
for line in sys.stdin:
    n, s = line.split()
    t.setdefault(n, []).append(float(s))
for n in sorted(t):
    print(f"explicit column on {n} rank(s): median {statistics.median(t[n]):.2f} s of {t[n]}")
m = {n: statistics.median(v) for n, v in t.items()}
print(f"2 ranks against 1: {m[str(1)] / m[str(2)]:.2f}x")'
./build/bench_solvers column build/solver_bench_column.tsv
/usr/bin/python3 tools/plot_solver_bench.py build/solver_bench_column.tsv doc/img/solver_speed_error.png
# the large network: 1 and 2 ranks alternately, three rounds (wall times here move by tens
# of percent between minutes, so the 2-rank speed-up is taken per round, then the median)
for round in 1 2 3; do
  for np in 1 2; do
    echo "--- network, $np rank(s), round $round"
    mpirun --oversubscribe --allow-run-as-root -np $np ./build/bench_solvers network "$@"
  done
done | tee build/solver_bench_network.txt
/usr/bin/python3 - build/solver_bench_network.txt <<'PY'
import re, statistics, sys
runs = []  # (ranks, steady steps, implicit update s)
for line in open(sys.argv[1]):
    if m := re.match(r"--- network, (\d) rank", line):
        runs.append([int(m.group(1)), None, None])
    elif line.startswith("one steady solve"):
        runs[-1][1] = float(line.split(")")[1].split()[0])
    elif line.startswith("implicit flow update"):
        runs[-1][2] = float(line.split()[-2])
for np in (1, 2):
    steady = [r[1] for r in runs if r[0] == np]
    print(f"{np} rank(s): one steady solve {statistics.median(steady):.1f} mechanical steps "
          f"(rounds {', '.join(f'{v:.1f}' for v in steady)})")
ratios = [a[2] / b[2] for a, b in zip(runs[0::2], runs[1::2])]
print(f"implicit flow update, 2 ranks against 1 per round: {', '.join(f'{v:.2f}' for v in ratios)}"
      f" -> median {statistics.median(ratios):.2f}x")
PY
