#!/usr/bin/env bash
# Installs what is needed (Debian 12, as root), builds, runs the main example and plots it.
# Until the seepage example exists the main example is examples/compression.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup-debian.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPIPEDOMAIN_TESTS=OFF
cmake --build build -j "$(nproc)"
examples/column/run.sh
examples/compression/run.sh
examples/domains/run.sh
