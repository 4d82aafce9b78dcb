# Sourced by the ParaView scripts: where Debian's ParaView 5.11 pieces are and
# how to run what needs its Python modules. Not a script of its own.
#
# python3-paraview cannot be installed beside python3-vtk9 (both ship
# dist-packages/vtkmodules), so its files are extracted into the build folder
# instead (postfx_pv_python), and PYTHONPATH points there. pvbatch only needs
# that. CMake configuring against paraview-dev checks that python3-paraview's
# files exist (/usr/bin/pvpython, dist-packages/paraview, ...), and pvpython
# imports the system's vtkmodules (VTK 9.1) before its own, so both run in a
# private mount namespace (postfx_pv_namespace) where /usr is an overlay
# with the extracted package on top and the extracted vtkmodules mounted over
# the system's: there, python3-paraview looks installed, for that command
# only and visible to nothing else on the machine.

postfx_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
postfx_pv_build="${POSTFX_PARAVIEW_BUILD:-$postfx_root/build-paraview}"
postfx_pv_python_root="$postfx_pv_build/python3-paraview"
postfx_pv_site="$postfx_pv_python_root/usr/lib/python3/dist-packages"
postfx_pv_plugin="$postfx_pv_build/lib/paraview-5.11/plugins/PostFXParaView/PostFXParaView.so"

# Extract python3-paraview (the version that matches the installed paraview).
postfx_pv_python() {
  [ -d "$postfx_pv_site/paraview" ] && return 0
  local version tmp
  version="$(dpkg-query -W -f='${Version}' paraview)"
  tmp="$(mktemp -d)"
  # apt-get download needs the package lists; fetch them once if it fails.
  (cd "$tmp" && apt-get download "python3-paraview=$version" >/dev/null 2>&1) || {
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update >/dev/null
    (cd "$tmp" && apt-get download "python3-paraview=$version" >/dev/null)
  }
  mkdir -p "$postfx_pv_python_root"
  dpkg -x "$tmp"/python3-paraview_*.deb "$postfx_pv_python_root"
  rm -rf "$tmp"
}

# Run "$@" as if python3-paraview were installed, in a private mount namespace
# (root: unshare -m; others: in a user namespace too, unshare -rm).
postfx_pv_namespace() {
  local flags="-m"
  [ "$(id -u)" -eq 0 ] || flags="-rm"
  unshare $flags bash -c 'mount -t overlay postfx-paraview -o "lowerdir=$0/usr:/usr" /usr &&
    mount --bind "$0/usr/lib/python3/dist-packages/vtkmodules" /usr/lib/python3/dist-packages/vtkmodules &&
    exec "$@"' "$postfx_pv_python_root" "$@"
}
