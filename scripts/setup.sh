#!/usr/bin/env bash
# Installs the Debian packages PostFX needs (scripts/install-deps.sh: Debian 12
# or 13, as root or with sudo), then configures and builds PostFX in ./build
# with every core.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build --parallel "$(nproc)"
