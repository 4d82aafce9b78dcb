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
  python3-numpy                   # the ParaView tests' image comparison
)
# ParaView 5.11 for the plugin (ParaView/), without its recommends (they
# would replace python3-vtk9): python3-paraview is extracted, not installed
# (scripts/paraview-env.sh).
paraview_packages=(paraview paraview-dev)
not_installed() {
  for package in "$@"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
      echo "$package"
  done
}
missing=($(not_installed "${packages[@]}"))
missing_paraview=($(not_installed "${paraview_packages[@]}"))
if ((${#missing[@]} + ${#missing_paraview[@]})); then
  echo "setup: installing ${missing[*]} ${missing_paraview[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update
  export DEBIAN_FRONTEND=noninteractive
  ((${#missing[@]} == 0)) || $sudo -E apt-get install -y "${missing[@]}"
  ((${#missing_paraview[@]} == 0)) ||
    $sudo -E apt-get install -y --no-install-recommends "${missing_paraview[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build --parallel "$(nproc)"
