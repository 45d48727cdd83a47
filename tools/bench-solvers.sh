#!/bin/bash
# Speed against error of the pressure solvers (a benchmark, not a test; ~8 minutes on 2 cores):
# the seepage column on one rank, then a ~1e5-disk network on 1 and 2 ranks. Writes
# build/solver_bench_column.tsv and doc/img/solver_speed_error.png and prints the tables.
#   tools/bench-solvers.sh [width height]    (the large network, default 8 x 8 m)
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup-debian.sh >/dev/null
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j 2 --target bench_solvers >/dev/null
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "LAMMPS: $(dpkg-query -W -f='${Version}' liblammps-dev), hypre $(dpkg-query -W -f='${Version}' libhypre-dev)"
./build/bench_solvers column build/solver_bench_column.tsv
/usr/bin/python3 tools/plot_solver_bench.py build/solver_bench_column.tsv doc/img/solver_speed_error.png
for np in 1 2; do
  echo "--- network, $np rank(s)"
  mpirun --oversubscribe --allow-run-as-root -np $np ./build/bench_solvers network "$@"
done
