#!/usr/bin/env bash
# Builds PostFX (installing what is missing) and renders the default example
# scene with SSAO and bloom to build/postfx-default.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
output="${1:-build/postfx-default.png}"
if [ -n "${DISPLAY:-}" ]; then
  build/bin/postfx-view --output "$output"
else
  bash scripts/with-xvfb.sh build/bin/postfx-view --output "$output"
fi
