#!/usr/bin/env bash
# The held outer band against another mechanical boundary (-var boundary rollers or wall) on
# the 20 MPa tunnel, over the packings of run_ranks.sh: 1-rank runs of both, paired by seed.
# The packings and the held band's 1-rank runs are those of run_ranks.sh where it has run;
# missing ones are made here, and runs whose series is there are not repeated (remove ranks/
# to start over). Not a test; for the 10 seeds of doc/tunnel.md
# (./run_boundaries.sh wall 1 2 3 4 5 6 7 8 9 10) ~20 minutes on 2 cores per kind, twice that
# when the held runs are made too.
#   ./run_boundaries.sh KIND [seeds...]   (KIND rollers or wall; default seeds 1 2 3; writes
#                                         ranks/*.KIND.*, prints ranks/boundaries.KIND.txt)
set -euo pipefail
cd "$(dirname "$0")"
LMP=../../../build/lmp_pipedomain
kind=${1:-}
case "$kind" in
  rollers | wall) shift ;;
  *) echo "usage: ./run_boundaries.sh rollers|wall [seeds...]"; exit 1 ;;
esac
seeds=${*:-1 2 3}
mkdir -p ranks
cd ranks
vars=$(/usr/bin/python3 ../tunnel_geometry.py --emit lammps)
run() { # seed boundary tag
  $LMP -in ../in.tunnel $vars -var potentials ../../../potentials -var data "s$1.data" \
    -var tag "s$1.$3" -var p_top 20e6 -var boundary "$2" -log "log.s$1.$3" \
    -screen none >/dev/null 2>&1 || { echo "seed $1 ($2) failed: see log.s$1.$3"; exit 1; }
}
jobs=()
for s in $seeds; do
  [ -f "s$s.data" ] || eval ../../../build/pipedomain_pack \
    "$(/usr/bin/python3 ../tunnel_geometry.py --emit pack --seed "$s" | sed "s/-o tunnel.data/-o s$s.data/")" >/dev/null
  [ -f "series.s$s.np1.dat" ] || jobs+=("$s held np1")
  [ -f "series.s$s.$kind.dat" ] || jobs+=("$s $kind $kind")
done
# two at a time
for ((j = 0; j < ${#jobs[@]}; j += 2)); do
  run ${jobs[j]} &
  first=$!
  if ((j + 1 < ${#jobs[@]})); then run ${jobs[j + 1]} & wait $!; fi
  wait $first
done
/usr/bin/python3 ../compare_boundaries.py "$kind" $seeds | tee "boundaries.$kind.txt" "../boundaries.$kind.txt"
