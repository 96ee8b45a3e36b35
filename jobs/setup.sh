#!/usr/bin/env bash
# Installs spherofiber's Debian 12 packages (when missing) and builds it (Release) in build/.
# Usage: bash jobs/setup.sh        (as root or with sudo available)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
packages=(
  build-essential cmake pkg-config
  petsc-dev libopenmpi-dev openmpi-bin libhdf5-openmpi-dev libmetis-dev libgtest-dev
  libcgal-dev libgmp-dev   # Voronoi tissue generation (header-only CGAL; exact predicates need GMP)
  libyaml-dev   # the place of a syntax error in a YAML options file
  libopenblas0-serial   # sparse factorisations are several times faster than on reference BLAS
  python3-numpy python3-scipy python3-h5py python3-matplotlib   # tests and analysis
)
if ! dpkg-query -W -f='${Status}\n' "${packages[@]}" 2>/dev/null | grep -qv "install ok installed" &&
   [ "$(dpkg-query -W -f='${Status}\n' "${packages[@]}" 2>/dev/null | wc -l)" -eq "${#packages[@]}" ]; then
  echo "setup: all packages present"
else
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y "${packages[@]}"
fi
cmake -S "$top" -B "$top/build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$top/build" -j"$(nproc)"
echo "setup: built $top/build/app/spherofiber-run"
