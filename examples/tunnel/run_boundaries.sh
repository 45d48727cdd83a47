#!/usr/bin/env bash
# The held outer band against rollers (-var boundary rollers) on the 20 MPa tunnel, over the
# packings of run_ranks.sh: the rollers' 1-rank runs beside the held band's (run_ranks.sh
# must have run first, for its packings and 1-rank runs). Not a test; ~25 minutes on 2 cores
# for the 10 seeds of doc/tunnel.md (./run_boundaries.sh 1 2 3 4 5 6 7 8 9 10).
#   ./run_boundaries.sh [seeds...]    (default 1 2 3; writes ranks/*.rollers.*, prints
#                                      ranks/boundaries.txt)
set -euo pipefail
cd "$(dirname "$0")"
LMP=../../../build/lmp_pipedomain
seeds=${*:-1 2 3}
cd ranks
vars=$(/usr/bin/python3 ../tunnel_geometry.py --emit lammps)
run() { # seed
  [ -f "s$1.data" ] && [ -f "series.s$1.np1.dat" ] || { echo "seed $1: run ./run_ranks.sh $1 first"; exit 1; }
  $LMP -in ../in.tunnel $vars -var potentials ../../../potentials -var data "s$1.data" \
    -var tag "s$1.rollers" -var p_top 20e6 -var boundary rollers -log "log.s$1.rollers" \
    -screen none >/dev/null 2>&1 || { echo "seed $1 failed: see log.s$1.rollers"; exit 1; }
}
set -- $seeds
while [ $# -gt 0 ]; do # two at a time
  run "$1" &
  if [ $# -gt 1 ]; then run "$2" & fi
  wait
  shift $(( $# > 1 ? 2 : 1 ))
done
/usr/bin/python3 ../compare_boundaries.py $seeds | tee boundaries.txt ../boundaries.txt
