#!/usr/bin/env bash
# The same bonded specimen under bond_style parallel (this package) and LAMMPS 2025's
# bond_style bpm/rotational, calibrated to it, in uniaxial compression and tension: elastic
# modulus, strength and cost per bond-step side by side (results.TAG.txt,
# fig_bpm_compare.TAG.png).
# A benchmark, not a test: ~4 minutes on one core. Needs the LAMMPS 2025 build and the
# plugin (tools/run-tests.sh makes both).
#   bench/bpm_compare/run.sh [mixed|equal] [smooth]
# mixed (default): the compression example's specimen, radii 0.01-0.015 m, where one BPM bond
# type carries the mean of the parallel bonds' radius-dependent coefficients; equal: disks of
# one radius (0.0125 m), where the mapping is exact bond by bond. smooth: BPM's default force
# smoothing near failure (w = 1 - B^4) on; without it BPM's bond is linear up to failure, as
# the parallel bond is. Outputs are tagged SPEC or SPEC-smooth.
set -euo pipefail
spec=${1:-mixed}
smooth=no
tag=$spec
if [[ ${2:-} == smooth ]]; then smooth=yes; tag=$spec-smooth; fi
cd "$(dirname "$0")"
root=../..
lmp=${LMP2025:-/var/cache/pipedomain/lammps-2025/build/lmp}
plugin=$root/build-2025/pipedomainplugin.so
pack=$root/build-2025/pipedomain_pack
for f in "$lmp" "$plugin" "$pack"; do
  [[ -x $f || -f $f ]] || { echo "run.sh: $f is missing; run tools/run-tests.sh first" >&2; exit 1; }
done
# 0.5 m x 1 m; mixed: the compression example's specimen, 825 disks
case $spec in
  mixed) "$pack" --box 0 0.5 0 1 --radius 0.01 0.015 --seed 11 -o specimen.data ;;
  equal) "$pack" --box 0 0.5 0 1 --radius 0.0125 0.0125 --no-fill --seed 11 -o specimen.data ;;
  *) echo "run.sh: specimen mixed or equal, not $spec" >&2; exit 1 ;;
esac
# bpm/sphere reads the columns id molecule type diameter density x y z
awk '/^Atoms/ {print "Atoms # bpm/sphere"; atoms = 1; next}
     atoms && NF == 8 {print $1, $8, $2, $6, $7, $3, $4, $5; next}
     {print}' specimen.data > specimen.bpm.data
/usr/bin/python3 calibrate.py specimen.data 20e9 2.5 1.0 0.2e9 0.1e9 80 > bpm.coeff
"$lmp" -var plugin "$plugin" -in in.bpm_bonds -log log.bpm_bonds -screen none
for mode in compression tension; do
  steps=130000
  [[ $mode == tension ]] && steps=40000
  for style in parallel bpm; do
    echo "== $style $mode ($steps steps)"
    "$lmp" -var plugin "$plugin" -var spec $tag -var mode $mode -var steps $steps \
      -var smooth $smooth -in in.$style -log log.$tag.$style.$mode -screen none
  done
done
/usr/bin/python3 compare.py $tag
