#!/usr/bin/env bash
# Builds PostFX (installing what is missing) and runs the whole test suite with
# ctest under Xvfb (Mesa llvmpipe), printing ctest's summary.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cd build
# --repeat until-pass:3: under Xvfb, VTK 9.1 aborts when XOpenDisplay fails, and
# on this machine that happens at random to about one window in a few hundred
# (measured: 1 test in a 72-test run, any test). A test that fails for a real
# reason fails all three times and fails the run.
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --output-on-failure --timeout 600 \
  --repeat until-pass:3 "$@"
