#!/usr/bin/env bash
# Installs what is needed (Debian 12, as root), builds and runs the test suite twice: against
# Debian's LAMMPS (build/), and against LAMMPS 2025 with the package as its plugin
# (build-2025/; LAMMPS itself is built once into /var/cache/pipedomain/lammps-2025 by
# tools/build-lammps-2025.sh, ~8 minutes on 2 cores the first time). Last, the plugin alone
# against that LAMMPS installed into a prefix, as cluster modules provide it
# (build-2025-installed/), loaded into the prefix's lmp.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup-debian.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPIPEDOMAIN_TESTS=ON ${PIPEDOMAIN_CMAKE_ARGS:-}
cmake --build build -j "$(nproc)"
(cd build && ctest --output-on-failure --no-tests=error -j 2)

lammps_2025=${PIPEDOMAIN_LAMMPS_2025:-/var/cache/pipedomain/lammps-2025}
PIPEDOMAIN_LAMMPS_2025=$lammps_2025 tools/build-lammps-2025.sh
cmake -S . -B build-2025 -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPIPEDOMAIN_TESTS=ON \
  -DPIPEDOMAIN_LAMMPS_2025="$lammps_2025"
cmake --build build-2025 -j "$(nproc)"
(cd build-2025 && ctest --output-on-failure --no-tests=error -j 2)

installed=build-2025-installed
cmake --install "$lammps_2025/build" --prefix "$installed/lammps" > /dev/null
cmake -S . -B "$installed" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPIPEDOMAIN_TESTS=ON \
  -DPIPEDOMAIN_LAMMPS_2025="$PWD/$installed/lammps" -DPIPEDOMAIN_LAMMPS_SOURCE="$lammps_2025/src/src"
cmake --build "$installed" -j "$(nproc)" --target pipedomainplugin
(cd "$installed" && ctest --output-on-failure --no-tests=error -R plugin_citation)
