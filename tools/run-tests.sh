#!/usr/bin/env bash
# Installs what is needed (Debian 12, as root), builds into build/ and runs the test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup-debian.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPIPEDOMAIN_TESTS=ON ${PIPEDOMAIN_CMAKE_ARGS:-}
cmake --build build -j "$(nproc)"
cd build
ctest --output-on-failure --no-tests=error -j 2
