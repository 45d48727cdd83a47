#!/usr/bin/env bash
# Installs everything FIX_PIPEDOMAIN needs on Debian 12 (bookworm) and caches the
# LAMMPS headers that liblammps-dev omits. Safe to rerun; needs root for apt.
#
#   tools/setup-debian.sh            # packages + headers
#   PIPEDOMAIN_HEADERS=/some/dir ... # where the headers are cached
set -euo pipefail

headers_dir=${PIPEDOMAIN_HEADERS:-/var/cache/pipedomain/lammps-headers}
packages=(cmake g++ make lammps liblammps-dev libopenmpi-dev openmpi-bin
          libeigen3-dev libhypre-dev libgtest-dev python3-matplotlib python3-numpy python3-scipy clang-format dpkg-dev
          curl xz-utils)

as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  as_root env DEBIAN_FRONTEND=noninteractive apt-get update -q
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# The headers must come from the source of exactly the installed LAMMPS version
# (bundled fmt 7.1.3 in namespace fmt::v7_lmp, class layouts), so key the cache on it.
version=$(dpkg-query -W -f='${Version}' liblammps-dev)
stamp="$headers_dir/.version"
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$version" ] && [ -f "$headers_dir/fmt/format.h" ]; then
  echo "setup: LAMMPS $version headers cached in $headers_dir"
  exit 0
fi

src_list=/etc/apt/sources.list.d/pipedomain-deb-src.sources
if ! apt-get source --print-uris lammps >/dev/null 2>&1; then
  echo "setup: adding a deb-src entry for bookworm main ($src_list)"
  printf "Types: deb-src\nURIs: http://deb.debian.org/debian\nSuites: bookworm\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n" | as_root tee "$src_list" >/dev/null
  as_root env DEBIAN_FRONTEND=noninteractive apt-get update -q
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && apt-get source --download-only "lammps=$version" >/dev/null)
tarball=$(ls "$work"/lammps_*.orig.tar.* | head -1)
echo "setup: extracting headers from $(basename "$tarball")"
mkdir -p "$work/x"
tar -xf "$tarball" -C "$work/x" --wildcards '*/src/*.h' '*/src/fmt/*'
top=$(ls -d "$work"/x/*/ | head -1)
as_root mkdir -p "$headers_dir"
as_root rm -rf "$headers_dir"/*
as_root cp -r "$top/src/fmt" "$headers_dir/"
as_root cp "$top"/src/*.h "$headers_dir/"
echo "$version" | as_root tee "$stamp" >/dev/null
echo "setup: LAMMPS $version headers cached in $headers_dir"
