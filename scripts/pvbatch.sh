#!/usr/bin/env bash
# Usage: scripts/pvbatch.sh [-np N] SCRIPT.py [ARGS...]
#
# Runs Debian's pvbatch (ParaView 5.11 or 5.13) with the PostFX plugin loaded at
# start-up, so SCRIPT.py can CreateView('PostFXRenderView') without
# LoadPlugin; with N > 1, under mpiexec on N ranks (IceT compositing). Builds
# the plugin first if it is missing. Renders on the current DISPLAY (run it
# under xvfb-run without one). Returns pvbatch's exit status.
set -euo pipefail
source "$(dirname "$0")/paraview-env.sh"

ranks=1
if [ "${1:-}" = "-np" ]; then
  ranks="${2:?-np needs a number of ranks}"
  shift 2
fi
[ $# -ge 1 ] || { sed -n '2,9s/^# \{0,1\}//p' "$0" >&2; exit 2; }

if [ ! -f "$postfx_pv_plugin" ]; then
  bash "$postfx_root/scripts/build-paraview-plugin.sh" >&2
fi
postfx_pv_python
export PYTHONPATH="$postfx_pv_site${PYTHONPATH:+:$PYTHONPATH}"
# ParaView loads every plugin in PV_PLUGIN_PATH at start-up (pvbatch's
# --plugins option did not, measured with 5.11).
export PV_PLUGIN_PATH="$(dirname "$postfx_pv_plugin")${PV_PLUGIN_PATH:+:$PV_PLUGIN_PATH}"

pvbatch=("$postfx_pv_pvbatch")
if [ "$ranks" -le 1 ]; then
  exec "${pvbatch[@]}" "$@"
fi
mpi=(mpiexec -np "$ranks" --oversubscribe -x PYTHONPATH -x PV_PLUGIN_PATH
  # More ranks than cores: ranks waiting in MPI yield instead of spinning.
  --mca mpi_yield_when_idle 1)
[ "$(id -u)" -ne 0 ] || mpi+=(--allow-run-as-root)
exec "${mpi[@]}" "${pvbatch[@]}" "$@"
