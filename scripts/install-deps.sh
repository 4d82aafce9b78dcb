#!/usr/bin/env bash
# Installs the Debian packages PostFX needs on Debian 12 (bookworm) or 13
# (trixie), only those missing, so a second run is quick. Works as root and as
# a user with sudo. Called by scripts/setup.sh; tested against stub package
# tools by Testing/Scripts/TestInstallDeps.sh.
set -euo pipefail

# Which Debian: VERSION_ID from os-release (POSTFX_OS_RELEASE points the test at its own).
os_release="${POSTFX_OS_RELEASE:-/etc/os-release}"
debian_version="$(. "$os_release" && echo "${VERSION_ID:-}")"
case "$debian_version" in
  12 | 13) ;;
  *)
    echo "install-deps: Debian 12 or 13 expected, $os_release says VERSION_ID='$debian_version';" \
      "install the packages listed in $0 by hand" >&2
    exit 1
    ;;
esac

packages=(
  build-essential cmake git       # toolchain
  libvtk9-dev python3-vtk9 python3-dev  # VTK (9.1 on Debian 12, 9.3 on 13) and its Python modules
  libglm-dev                      # GLM
  libembree-dev                   # Embree (3 on Debian 12, 4 on 13): ray tracing for the reference AO
  libopenimageio-dev openimageio-tools  # image output (PNG/EXR) and oiiotool
  libgtest-dev                    # unit tests
  xvfb xauth                      # an X server for rendering without a display
  python3-numpy                   # the ParaView tests' image comparison
)
# ParaView (5.11 on Debian 12, 5.13 on 13) for the plugin (ParaView/), without
# its recommends: python3-paraview conflicts with python3-vtk9, so it is
# extracted, not installed (scripts/paraview-env.sh).
paraview_packages=(paraview paraview-dev)
not_installed() {
  for package in "$@"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
      echo "$package"
  done
}
missing=($(not_installed "${packages[@]}"))
missing_paraview=($(not_installed "${paraview_packages[@]}"))
((${#missing[@]} + ${#missing_paraview[@]})) || exit 0

# As root, the commands themselves; otherwise through sudo, keeping
# DEBIAN_FRONTEND (sudo's env_reset would drop it).
as_root=()
[ "$(id -u)" -eq 0 ] || as_root=(sudo DEBIAN_FRONTEND=noninteractive)
export DEBIAN_FRONTEND=noninteractive
echo "install-deps: installing ${missing[*]} ${missing_paraview[*]}"
"${as_root[@]}" apt-get update
((${#missing[@]} == 0)) || "${as_root[@]}" apt-get install -y "${missing[@]}"
((${#missing_paraview[@]} == 0)) ||
  "${as_root[@]}" apt-get install -y --no-install-recommends "${missing_paraview[@]}"
