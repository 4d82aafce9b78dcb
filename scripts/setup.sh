#!/usr/bin/env bash
# Installs the Debian 12 packages PostFX needs (only those missing, so a second
# run is quick), then configures and builds PostFX in ./build with every core.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake git       # toolchain
  libvtk9-dev python3-vtk9 python3-dev  # VTK 9.1 and its Python modules
  libglm-dev                      # GLM
  libembree-dev                   # Embree 3: ray tracing for the reference AO
  libopenimageio-dev openimageio-tools  # image output (PNG/EXR) and oiiotool
  libgtest-dev                    # unit tests
  xvfb xauth                      # an X server for rendering without a display
)
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$package")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build --parallel "$(nproc)"
