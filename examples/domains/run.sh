#!/usr/bin/env bash
# Packs the column, builds its pipe-domain network and draws it (Fig. 2B of the paper).
#   ./run.sh            (from examples/domains, after a build into ../../build)
set -euo pipefail
cd "$(dirname "$0")"
../../build/pipedomain_pack --box 0 1 0 2 --radius 0.01 0.015 --seed 1 -o column.data
../../build/lmp_pipedomain -in in.domains -log log.domains
/usr/bin/python3 ../../tools/plot_domains.py column.vtk network.png --field vertices \
    --title "column 1 m x 2 m: domains coloured by vertex count"
/usr/bin/python3 ../../tools/plot_domains.py column.vtk network_zoom.png --field area \
    --zoom 0.4 0.6 0.9 1.1 --title "detail 0.2 m x 0.2 m: domain areas"
/usr/bin/python3 histogram.py domains.dump vertex_counts.png > results.txt
cat results.txt
