#!/usr/bin/env bash
# The paper's tunnel (Fig. 4) at coarse resolution, on a laptop: the specimen, two coupled
# runs side by side (the paper's 10 MPa, and 20 MPa where the liner breaks), their figures and
# results, then the rock-only check against a continuum solve. ~4 minutes on 2 cores (4 min 8 s measured, 17 Dec 2026).
#   ./run.sh            (from examples/tunnel, after a build into ../../build)
set -euo pipefail
cd "$(dirname "$0")"
LMP=../../build/lmp_pipedomain
eval ../../build/pipedomain_pack $(/usr/bin/python3 tunnel_geometry.py --emit pack)
vars=$(/usr/bin/python3 tunnel_geometry.py --emit lammps)
# one core each
$LMP -in in.tunnel $vars -var tag drained -log log.drained -screen none &
$LMP -in in.tunnel $vars -var tag p20 -var p_top 20e6 -log log.p20 -screen none &
wait
{
  /usr/bin/python3 plot_tunnel.py drained
  echo
  /usr/bin/python3 plot_tunnel.py p20
} | tee results.txt
./run_check.sh
