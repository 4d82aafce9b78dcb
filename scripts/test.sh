#!/usr/bin/env bash
# Builds PostFX (installing what is missing) and runs the whole test suite with
# ctest under Xvfb (Mesa llvmpipe), printing ctest's summary.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# The ParaView plugin (its own build, against ParaView's VTK) for the
# "paraview" tests.
bash scripts/build-paraview-plugin.sh
cd build
# On a new Xvfb (scripts/with-xvfb.sh: -noreset, a display number no other X
# server on this machine holds, not even one in a chroot or container).
bash ../scripts/with-xvfb.sh ctest --output-on-failure --timeout 600 "$@"
