#!/usr/bin/env bash
# Usage: run_paraview_tests.sh ranks|background|client-server|properties|volume OUTPUT_DIR
# The ParaView tests (ctest label "paraview"); see Testing/ParaView/*.py.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../.."
source "$root/scripts/paraview-env.sh"
mode="$1" out="$2"
mkdir -p "$out"
pvbatch() { bash "$root/scripts/pvbatch.sh" "$@"; }
compare() { /usr/bin/python3 "$here/compare_ranks.py" "$@"; }

case "$mode" in
ranks)
  for n in 1 2 4; do pvbatch -np "$n" "$here/render_ranks.py" "$out"; done
  compare "$out" 2 4
  # The regression image: the view on one rank against its baseline.
  compare --baseline "$root/Testing/Data/Baseline/ParaView/PostFXRenderView.png" \
    "$out/np1-postfx.png"
  ;;
background)
  # --dr: the script sets the palette; pvbatch would save it in the user's settings.
  for n in 1 2 4; do pvbatch -np "$n" --dr "$here/render_background.py" "$out"; done
  compare --background "$out" 2 4
  ;;
client-server)
  [ -f "$out/np1-postfx.png" ] || pvbatch "$here/render_ranks.py" "$out"
  port=$((20000 + RANDOM % 20000))
  mpi=(mpiexec -np 2 --oversubscribe --mca mpi_yield_when_idle 1)
  [ "$(id -u)" -ne 0 ] || mpi+=(--allow-run-as-root)
  export PYTHONPATH="$postfx_pv_site"
  "${mpi[@]}" pvserver --server-port="$port" >"$out/pvserver.log" 2>&1 &
  server=$!
  trap 'kill $server 2>/dev/null || true' EXIT
  for _ in $(seq 50); do grep -q "Accepting connection" "$out/pvserver.log" && break; sleep 0.2; done
  postfx_pv_namespace "$postfx_pv_pvpython" "$here/client_server.py" "$port" "$postfx_pv_plugin" \
    "$out/client-server.png"
  compare --against "$out/np1-postfx.png" "$out/client-server.png"
  ;;
properties)
  pvbatch "$here/properties.py" 2>"$out/properties.err" | tee "$out/properties.out"
  grep -q "^properties: 0 failure(s)" "$out/properties.out"
  warnings=$(grep -c "is outside" "$out/properties.err" || true)
  echo "properties: $warnings clamp warnings"
  [ "$warnings" -eq 6 ] || { cat "$out/properties.err"; exit 1; }
  ;;
volume)
  for n in 1 2; do
    pvbatch -np "$n" "$here/volume_scene.py" "$out" 2>"$out/volume-np$n.err"
    warnings=$(grep -c "ambient occlusion is skipped" "$out/volume-np$n.err" || true)
    echo "volume, $n rank(s): $warnings skip warning(s)"
    [ "$warnings" -eq $((n > 1)) ] || { cat "$out/volume-np$n.err"; exit 1; }
    ! grep -q "OpenGL errors" "$out/volume-np$n.err" || { cat "$out/volume-np$n.err"; exit 1; }
  done
  compare --volume "$out"
  ;;
*) echo "unknown mode $mode" >&2; exit 2 ;;
esac
