#!/usr/bin/env bash
# Installs what is needed (Debian 12, as root), builds, runs the main example and plots it.
# The main example is the paper's seepage column (examples/column); then the compression test
# and the domain network. The tunnel (examples/tunnel/run.sh, ~4 min) runs on its own.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup-debian.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPIPEDOMAIN_TESTS=OFF
cmake --build build -j "$(nproc)"
examples/column/run.sh
examples/compression/run.sh
examples/domains/run.sh
