#!/usr/bin/env bash
# The tunnel at the paper's resolution (radii 0.01-0.015 m, ~157,000 disks) on a cluster.
# A SLURM job script; on other schedulers keep the two commands at the end.
#   sbatch job_full.sh            (from examples/tunnel, after a build into ../../build)
#SBATCH --job-name=tunnel-full
#SBATCH --nodes=1
#SBATCH --ntasks=32
#SBATCH --time=24:00:00
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-$(dirname "$0")}"
NP=${SLURM_NTASKS:-32}
# finer disks: a shorter mechanical step (stable ~6e-6 s for 0.01 m disks), a smaller ghost
# cutoff (3 x the longest pipe, 2 (R1 + R2) = 0.06 m once cracks open, is 0.18 m; domains
# merged by cracks beyond the 0.5 m shell are split over the ranks); a stress wave needs 5x
# the steps to cross the box, so the stages are checked every 2500 steps (at most 25000)
eval ../../build/pipedomain_pack $(/usr/bin/python3 tunnel_geometry.py --emit pack --rmin 0.01 --rmax 0.015 \
     --out tunnel_full.data)
mpirun -np "$NP" ../../build/lmp_pipedomain -in in.tunnel $(/usr/bin/python3 tunnel_geometry.py --emit lammps) \
       -var data tunnel_full.data -var tag full -var dt 1e-6 -var cut 0.5 -var check 2500 -var smax 25000 \
       -log log.full
