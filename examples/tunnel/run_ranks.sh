#!/usr/bin/env bash
# 1 rank against 2 ranks on the 20 MPa tunnel, over several packings (seeds): before the first
# break the runs agree to round-off; after it, a broken bond's timing differs by round-off
# and the crack paths part, so the comparison is statistical: broken bonds and inflow at the
# picture times, per seed and rank count. Not a test; ~16 minutes on 2 cores for 3 seeds,
# ~25 minutes for the 10 of doc/tunnel.md (./run_ranks.sh 1 2 3 4 5 6 7 8 9 10).
#   ./run_ranks.sh [seeds...]      (default 1 2 3; writes ranks/ and prints ranks/ranks.txt)
# A 2-rank run that stops with an error naming the ghost shell is run again with the cutoff
# doubled (3 m), and its log says so. Earlier code needed it for seed 10, whose merged
# domains outgrew the shell; such domains are now split over the ranks.
set -euo pipefail
cd "$(dirname "$0")"
LMP=../../../build/lmp_pipedomain
seeds=${*:-1 2 3}
mkdir -p ranks
cd ranks
vars=$(/usr/bin/python3 ../tunnel_geometry.py --emit lammps)
run() { # seed ranks [ghost cutoff]
  mpirun --oversubscribe --allow-run-as-root -np "$2" $LMP -in ../in.tunnel $vars \
    -var potentials ../../../potentials -var data s$1.data -var tag s$1.np$2 -var p_top 20e6 \
    -var cut "${3:-1.5}" -log log.s$1.np$2 -screen none >/dev/null 2>&1 && return
  grep -q "ghost shell" log.s$1.np$2 || { echo "seed $1 on $2 ranks failed: see log.s$1.np$2"; exit 1; }
  [ -z "${3:-}" ] || { echo "seed $1 on $2 ranks: ghost shell too small at $3 m"; exit 1; }
  echo "seed $1 on $2 ranks: ghost shell too small at 1.5 m, rerun with 3 m"
  run "$1" "$2" 3.0
}
for s in $seeds; do
  eval ../../../build/pipedomain_pack \
    "$(/usr/bin/python3 ../tunnel_geometry.py --emit pack --seed "$s" | sed "s/-o tunnel.data/-o s$s.data/")" >/dev/null
done
# the 1-rank runs two at a time, then the 2-rank runs one at a time
set -- $seeds
while [ $# -gt 0 ]; do
  run "$1" 1 &
  if [ $# -gt 1 ]; then run "$2" 1 & fi
  wait
  shift $(( $# > 1 ? 2 : 1 ))
done
for s in $seeds; do run "$s" 2; done
/usr/bin/python3 ../compare_ranks.py $seeds | tee ranks.txt ../ranks.txt
