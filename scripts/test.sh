#!/usr/bin/env bash
# Builds PostFX (installing what is missing) and runs the whole test suite with
# ctest under Xvfb (Mesa llvmpipe), printing ctest's summary.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cd build
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --output-on-failure --timeout 600 "$@"
