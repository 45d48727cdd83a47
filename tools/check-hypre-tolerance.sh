#!/usr/bin/env bash
# How far hypre's iterative solves at a tolerance are from the exact solution, on the very
# systems of the 20 MPa tunnel as its bonds break: a build with tools/check-solve.patch solves
# every system of a one-rank hypre run a second time with Eigen's direct solve and logs the
# largest pressure difference; this prints, per seed, the largest over the whole run. Not a
# test: a build of its own (~5 min) and ~5 min per seed on 2 cores (two seeds at a time).
#   tools/check-hypre-tolerance.sh [tolerance] [seeds...]     (default 1e-10, seeds 3 10)
# doc/tunnel.md ("The solver's tolerance") gives the results.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
tol=${1:-1e-10}
shift || true
seeds=${*:-3 10}
work=${CHECK_DIR:-/tmp/pipedomain-check-solve}
mkdir -p "$work/src" "$work/runs"
# the committed sources with the patch, built once per commit
if [ "$(cat "$work/commit" 2>/dev/null)" != "$(git -C "$root" rev-parse HEAD)" ]; then
  rm -rf "$work/src" "$work/build"
  mkdir -p "$work/src"
  git -C "$root" archive HEAD | tar -x -C "$work/src"
  patch -s -d "$work/src" -p1 < "$root/tools/check-solve.patch"
  cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$work/cmake.log"
  cmake --build "$work/build" -j2 --target lmp_pipedomain pipedomain_pack > "$work/build.log"
  git -C "$root" rev-parse HEAD > "$work/commit"
fi
tunnel=$root/examples/tunnel
cd "$work/runs"
vars=$(/usr/bin/python3 "$tunnel/tunnel_geometry.py" --emit lammps)
run() {
  eval "$work/build/pipedomain_pack" "$(/usr/bin/python3 "$tunnel/tunnel_geometry.py" --emit pack \
    --seed "$1" | sed "s/-o tunnel.data/-o s$1.data/")" > /dev/null
  "$work/build/lmp_pipedomain" -in "$tunnel/in.tunnel" $vars -var potentials "$root/potentials" \
    -var data "s$1.data" -var tag "c$1" -var p_top 20e6 -var linear hypre -var tol "$tol" \
    -log "log.c$1" -screen none
}
set -- $seeds
while [ $# -gt 0 ]; do
  run "$1" &
  if [ $# -gt 1 ]; then run "$2" & fi
  wait
  shift $(( $# > 1 ? 2 : 1 ))
done
echo "tolerance $tol: per seed, over all solves of the run"
for s in $seeds; do
  grep '^check-solve' "log.c$s" | awk -v s="$s" '
    { for (i = 1; i < NF; ++i) v[$i] = $(i + 1); n++
      if (v["max|p-p_direct|"] > most) { most = v["max|p-p_direct|"]; at = v["step"] }
      if (v["max|p|"] > pmax) pmax = v["max|p|"]
      if (v["residual"] > res) res = v["residual"]
      m = v["mean(p-p_direct)"]; if (m < 0) m = -m; if (m > mean) mean = m
      above += v["above1Pa"] }
    END { printf "seed %s: %d solves, largest |p - p_direct| %.3g Pa (step %s), largest |p| %.3g Pa, " \
          "largest residual %.3g, largest |mean of p - p_direct| of a solve %.3g Pa, " \
          "domains off by more than 1 Pa in all solves: %d\n",
          s, n, most, at, pmax, res, mean, above }'
done
