#!/bin/bash
# Cost of compute pipedomain/polygon against one mechanical step of the same bonded packing
# (default 8 m x 8 m, ~104,000 disks, one rank). Usage: tools/bench-polygon.sh [width height]
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -B build -S . -DPIPEDOMAIN_TESTS=OFF >/dev/null
cmake --build build -j 2 --target bench_polygon >/dev/null
./build/bench_polygon "$@"
