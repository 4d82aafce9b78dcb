#!/usr/bin/env bash
# F3D against postfx-view on the same mesh: whole-process time (median of
# ROUNDS runs each, alternating) and both images, for docs/benchmarks/debian13.md.
#
#   bash Examples/bench/compare_f3d.sh MESH OUTPUT_DIR [ROUNDS] [WxH]
#
# Runs on the current DISPLAY (under xvfb-run without one). F3D: no config
# file, its SSAO and FXAA on; postfx-view: Horizon (its default AO), FXAA, no
# bloom. Writes OUTPUT_DIR/f3d.png, postfx-view.png and f3d-vs-postfx.csv
# (program,round,seconds).
set -euo pipefail
mesh="${1:?usage: $0 MESH OUTPUT_DIR [ROUNDS] [WxH]}"
out="${2:?usage: $0 MESH OUTPUT_DIR [ROUNDS] [WxH]}"
rounds="${3:-7}"
size="${4:-1280x720}"
viewer="${POSTFX_VIEW:-$(cd "$(dirname "$0")/../.." && pwd)/build/bin/postfx-view}"
command -v f3d >/dev/null || { echo "compare_f3d: f3d is not installed (apt-get install f3d)" >&2; exit 2; }
[ -x "$viewer" ] || { echo "compare_f3d: no $viewer (build first, or set POSTFX_VIEW)" >&2; exit 2; }
mkdir -p "$out"

f3d_run() {
  f3d --no-config --resolution "${size/x/,}" --ambient-occlusion --anti-aliasing \
    --output "$out/f3d.png" "$mesh" >/dev/null 2>&1
}
postfx_run() {
  "$viewer" --input "$mesh" --size "$size" --ao horizon --bloom off --fxaa \
    --output "$out/postfx-view.png" >/dev/null 2>&1
}
seconds() {
  local start end
  start=$(date +%s.%N)
  "$@" || { echo "compare_f3d: $1 failed (run it by hand to see why)" >&2; return 1; }
  end=$(date +%s.%N)
  echo "$end - $start" | bc -l
}

csv="$out/f3d-vs-postfx.csv"
echo "program,round,seconds" >"$csv"
# F3D keeps a cache under $XDG_CACHE_HOME or $HOME and refuses to run without one.
export XDG_CACHE_HOME="${XDG_CACHE_HOME:-$out/cache}"
f3d_run && postfx_run # warm the file cache and the shader caches once
for round in $(seq "$rounds"); do
  f3d_seconds=$(seconds f3d_run)
  postfx_seconds=$(seconds postfx_run)
  echo "f3d,$round,$f3d_seconds" >>"$csv"
  echo "postfx-view,$round,$postfx_seconds" >>"$csv"
done
for program in f3d postfx-view; do
  median=$(grep "^$program," "$csv" | cut -d, -f3 | sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}')
  printf '%-12s median %.3f s over %d runs (%s, %s)\n' "$program" "$median" "$rounds" "$size" "$(basename "$mesh")"
done
