#!/usr/bin/env bash
# The seepage field without the mechanics: rock-only tunnel (no faults, liner as rock) against
# a continuum Laplace solve with the packing's own mobility, for several packings.
#   ./run_check.sh [seeds...]    (default 1 2 3; ~1 min each on one core)
set -euo pipefail
cd "$(dirname "$0")"
LMP=../../build/lmp_pipedomain
PACK=../../build/pipedomain_pack
seeds=${*:-1 2 3}
: > check.txt
for s in $seeds; do
  $PACK --box 0 10 0 10 --radius 0.05 0.075 --seed $s --hole 5 5 1.5 -o rock.$s.data > /dev/null
  $PACK --box 0 5 0 10 --radius 0.05 0.075 --seed $((s + 100)) -o column.$s.data > /dev/null
  $LMP -in in.rock_check -var data rock.$s.data -var scene tunnel -var tag tunnel.$s -log log.check.tunnel.$s -screen none
  $LMP -in in.rock_check -var data column.$s.data -var scene column -var tag column.$s -var ytop 10 \
       -log log.check.column.$s -screen none
  qt=$(grep '^check tunnel' log.check.tunnel.$s | sed 's/.*second condition \([^ ]*\) .*/\1/')
  qc=$(grep '^check column' log.check.column.$s | sed 's/.*inflow top \([^ ]*\) .*/\1/')
  echo "--- seed $s" | tee -a check.txt
  # rates into the sample are negative where water leaves it: magnitudes
  /usr/bin/python3 ../../tools/tunnel_continuum.py check.column.$s.vtk "${qc#-}" check.tunnel.$s.vtk "${qt#-}" | tee -a check.txt
done
rm -f rock.*.data column.*.data
