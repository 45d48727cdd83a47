#!/usr/bin/env bash
# Makes the specimen, runs the compression test and writes the plots and the results table.
#   ./run.sh            (from examples/compression, after a build into ../../build)
set -euo pipefail
cd "$(dirname "$0")"
../../build/pipedomain_pack --box 0 0.5 0 1 --radius 0.01 0.015 --seed 11 -o specimen.data
../../build/lmp_pipedomain -in in.compression -log log.compression
/usr/bin/python3 plot.py
