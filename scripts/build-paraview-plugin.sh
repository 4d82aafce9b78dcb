#!/usr/bin/env bash
# Builds the PostFX ParaView plugin (PostFXParaView) in ./build-paraview against
# Debian's ParaView (5.11 or 5.13: paraview-dev, installed by scripts/setup.sh), from
# the same sources as the VTK build. Prints the plugin's path.
set -euo pipefail
source "$(dirname "$0")/paraview-env.sh"
cd "$postfx_root"
postfx_pv_python
mkdir -p "$postfx_pv_build"
if [ ! -f "$postfx_pv_build/CMakeCache.txt" ]; then
  postfx_pv_namespace cmake -S . -B "$postfx_pv_build" -DCMAKE_BUILD_TYPE=Release \
    -DPOSTFX_BUILD_PARAVIEW_PLUGIN=ON -DPython3_EXECUTABLE=/usr/bin/python3 "$@" >"$postfx_pv_build/configure.log" 2>&1 ||
    { cat "$postfx_pv_build/configure.log"; exit 1; }
fi
# In the namespace too: a changed CMakeLists.txt reconfigures during the build.
postfx_pv_namespace cmake --build "$postfx_pv_build" --parallel "$(nproc)"
echo "plugin: $postfx_pv_plugin"
