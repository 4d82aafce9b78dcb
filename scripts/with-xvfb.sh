#!/usr/bin/env bash
# Usage: scripts/with-xvfb.sh COMMAND [ARGS...]
#
# Runs COMMAND on a new Xvfb (one 1920x1080x24 screen, -noreset) and returns
# its exit status. Xvfb picks the display number itself (-displayfd): it skips
# every number whose socket is taken, the abstract one included, where
# `xvfb-run -a` only looks for lock files in this /tmp and so collides with an
# X server of another mount namespace (a chroot or container on the same
# network namespace: "Cannot establish any listening sockets"). -noreset: by
# default Xvfb resets when its last client leaves and drops a client that
# connects meanwhile (docs/stability.md).
set -euo pipefail
[ $# -ge 1 ] || { sed -n '2,11s/^# \{0,1\}//p' "$0" >&2; exit 2; }
dir="$(mktemp -d)"
server=""
cleanup() {
  [ -z "$server" ] || { kill "$server" 2>/dev/null || true; wait "$server" 2>/dev/null || true; }
  rm -rf "$dir"
}
trap cleanup EXIT

# An authorization cookie, as xvfb-run sets one: only this user's clients get in.
export XAUTHORITY="$dir/Xauthority"
cookie="$(od -An -N16 -tx1 /dev/urandom | tr -d ' \n')"
: >"$XAUTHORITY"
xauth -q -f "$XAUTHORITY" add :0 . "$cookie"

mkfifo "$dir/display"
Xvfb -displayfd 3 -auth "$XAUTHORITY" -screen 0 1920x1080x24 -noreset -nolisten tcp \
  3>"$dir/display" >"$dir/Xvfb.log" 2>&1 &
server=$!
read -r -t 30 number <"$dir/display" || { cat "$dir/Xvfb.log" >&2; echo "with-xvfb: Xvfb did not start" >&2; exit 1; }
# The server loaded every cookie in the file; the client looks its display up.
xauth -q -f "$XAUTHORITY" add ":$number" . "$cookie"
export DISPLAY=":$number"
status=0
"$@" || status=$?
exit "$status"
