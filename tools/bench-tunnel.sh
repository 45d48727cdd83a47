#!/usr/bin/env bash
# Cost of the tunnel deck for budgeting a cluster run (a benchmark, not a test): the coarse and
# the paper's resolution, on 1 and 2 ranks: mechanical steps with the fluid coupled, and the
# fluid updates (implicit BDF2 solve, Eigen on 1 rank, hypre on 2). ~1 minute on 2 cores.
#   tools/bench-tunnel.sh
set -euo pipefail
cd "$(dirname "$0")/../examples/tunnel"
LMP=../../build/lmp_pipedomain
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
vars=$(/usr/bin/python3 tunnel_geometry.py --emit lammps)
eval ../../build/pipedomain_pack $(/usr/bin/python3 tunnel_geometry.py --emit pack --out /tmp/bench_tunnel_coarse.data)
eval ../../build/pipedomain_pack $(/usr/bin/python3 tunnel_geometry.py --emit pack --rmin 0.01 --rmax 0.015 \
     --out /tmp/bench_tunnel_full.data)
# three fluid updates of 10 s, 300 mechanical steps (stages of 100: check 100, smax 100)
for res in coarse full; do
  extra="-var check 100 -var smax 100 -var times 30"
  [ $res = full ] && extra="$extra -var dt 1e-6 -var cut 0.5"
  for np in 1 2; do
    mpirun --oversubscribe --allow-run-as-root -np $np $LMP -in in.tunnel $vars -var data /tmp/bench_tunnel_$res.data \
      -var tag bench $extra -log /tmp/bench_tunnel.log -screen none
    /usr/bin/python3 - "$res" "$np" <<'PY'
import re, sys
text = open("/tmp/bench_tunnel.log").read()
loops = re.findall(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms", text)
t = sum(float(a) for a, n, _ in loops if int(n) > 0)
n = sum(int(n) for a, n, _ in loops)
atoms = loops[-1][2]
solve = re.findall(r"last solve ([0-9.eE+-]+) s", text)
print(f"{sys.argv[1]:6s} {atoms:>7s} disks, {sys.argv[2]} rank(s): {t / n * 1e3:8.3f} ms per mechanical step "
      f"(3 fluid updates in {n} steps), last fluid solve {solve[-1] if solve else '?'} s")
PY
  done
done
rm -f map.bench.* cracks.bench.dump series.bench.dat
