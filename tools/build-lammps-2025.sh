#!/bin/bash
# LAMMPS 4Feb2025 from Debian trixie's source package, with the packages the plugin needs
# (PLUGIN, GRANULAR, BPM, MOLECULE), built once into a cache outside git and reused:
#   tools/build-lammps-2025.sh            -> $PIPEDOMAIN_LAMMPS_2025 (default
#                                            /var/cache/pipedomain/lammps-2025), with
#                                            src/ (the source), build/ (lmp, liblammps.so)
# About 6 minutes on 2 cores the first time; seconds when the build is there.
set -euo pipefail
root=${PIPEDOMAIN_LAMMPS_2025:-/var/cache/pipedomain/lammps-2025}
version=20250204+dfsg.1
tarball=lammps_${version}.orig.tar.xz
if [ -x "$root/build/lmp" ] && [ -f "$root/build/liblammps.so" ]; then
  echo "LAMMPS 4Feb2025 already built in $root/build"
  exit 0
fi
mkdir -p "$root"
cd "$root"
if [ ! -d src/cmake ]; then
  if [ ! -f "$tarball" ]; then
    # apt-get source needs a trixie deb-src entry and the exact revision; the pool holds the
    # upstream tarball under a fixed name, so it is the fallback
    url=http://deb.debian.org/debian/pool/main/l/lammps/$tarball
    if ! (apt-get source --download-only "lammps=${version}-2" >/dev/null 2>&1 && [ -f "$tarball" ]); then
      curl -fsSL -o "$tarball.part" "$url" || {
        echo "build-lammps-2025: cannot fetch $tarball (neither apt-get source nor $url)" >&2
        exit 1
      }
      mv "$tarball.part" "$tarball"
    fi
  fi
  rm -rf src.part && mkdir src.part
  tar -xJf "$tarball" -C src.part --strip-components=1
  rm -rf src && mv src.part src
fi
cmake -S src/cmake -B build -DCMAKE_BUILD_TYPE=Release -DBUILD_MPI=on -DBUILD_SHARED_LIBS=on \
  -DPKG_PLUGIN=on -DPKG_GRANULAR=on -DPKG_BPM=on -DPKG_MOLECULE=on -DBUILD_OMP=off \
  -DWITH_JPEG=off -DWITH_PNG=off -DWITH_FFMPEG=off -DWITH_GZIP=off >/dev/null
cmake --build build -j "$(nproc)"
echo "LAMMPS 4Feb2025 built in $root/build"
