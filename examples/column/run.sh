#!/usr/bin/env bash
# The paper's seepage column (Figs. 2C-F and 3B-E): packing, nine flow runs, plots and
# results.txt; then the coupled variant in physical time (fig_coupled.png, coupled.txt).    ./run.sh   (from examples/column, after a build into ../../build)
set -euo pipefail
cd "$(dirname "$0")"
LMP=../../build/lmp_pipedomain
../../build/pipedomain_pack --box 0 1 0 2 --radius 0.01 0.015 --seed 1 -o column.data
$LMP -in in.column -var tag base -log log.column
for p in 2 3 4 5; do                      # Fig. 3C: applied pressure 2-5 MPa
  $LMP -in in.column -var P0 ${p}e6 -var tag p${p} -log none -screen none
done
for n in 0.10 0.28; do                    # Fig. 3D: porosity in Eq. 8
  $LMP -in in.column -var n $n -var tag n$n -log none -screen none
done
for m in 0.41665 1.6666; do               # Fig. 3E: viscosity x0.5 and x2
  $LMP -in in.column -var mu $m -var tag mu$m -log none -screen none
done
/usr/bin/python3 plot.py | tee results.txt
# the same column coupled to the particles in physical time (~90 s)
$LMP -in in.column_coupled -log log.column_coupled -screen none
# and without the fluid forces (the packing settles on its own), and with the particles held
# (the fluid steps alone): the parts of the difference from the flow-only run
$LMP -in in.column_coupled -var forces no -var tag uncoupled -var smax 200 -log none -screen none
$LMP -in in.column_coupled -var forces no -var move no -var tag held -var smax 200 -log none -screen none
$LMP -in in.column_coupled -var forces no -var move no -var reservoir nowhere -var tag held_open -var smax 200 \
     -log none -screen none
/usr/bin/python3 plot_coupled.py | tee coupled.txt
