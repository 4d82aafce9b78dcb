# Sourced by the ParaView scripts: where Debian's ParaView pieces are (5.11 on
# Debian 12, 5.13 on 13) and how to run what needs its Python modules. Not a
# script of its own.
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
# major.minor of the installed paraview package, and of the Python it is built for.
postfx_pv_version="$(dpkg-query -W -f='${Version}' paraview 2>/dev/null | sed -E 's/^([0-9]+[.][0-9]+).*/\1/')"
postfx_pv_plugin="$postfx_pv_build/lib/paraview-$postfx_pv_version/plugins/PostFXParaView/PostFXParaView.so"
postfx_python_version="$(/usr/bin/python3 -c 'import sys; print("%d.%d" % sys.version_info[:2])')"
# Debian names the programs after the Python version (pvbatch3.11), or not.
postfx_pv_program() {
  command -v "$1$postfx_python_version" 2>/dev/null || command -v "$1" 2>/dev/null || echo "$1"
}
postfx_pv_pvbatch="$(postfx_pv_program pvbatch)"
# pvpython comes with python3-paraview: it runs inside postfx_pv_namespace only.
postfx_pv_pvpython="pvpython$postfx_python_version"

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
  # ParaView's CMake files check for vtkCommonCore.so and the like, but 5.13's
  # package ships only the ABI-tagged names (vtkCommonCore.cpython-313-x86_64-linux-gnu.so):
  # give each tagged module its plain name too.
  local module
  while IFS= read -r module; do
    [ -e "${module%%.cpython-*}.so" ] || ln -s "$(basename "$module")" "${module%%.cpython-*}.so"
  done < <(find "$postfx_pv_site" -name '*.cpython-*.so')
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
