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
# -noreset: by default Xvfb resets itself when its last client disconnects, and
# a client that connects during that reset is dropped: XOpenDisplay returns
# NULL and VTK 9.1 aborts the test. Tests run one after another, each opening
# the display right after the previous one closed it, so without -noreset about
# one test in a few hundred failed at random (docs/stability.md).
xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" ctest --output-on-failure --timeout 600 "$@"
