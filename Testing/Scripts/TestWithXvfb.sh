#!/usr/bin/env bash
# scripts/with-xvfb.sh: a client connects to the server it starts (and not
# without its cookie), a nested call gets another display, the command's exit
# status comes back, and the server is gone afterwards.
set -euo pipefail
with_xvfb="$(cd "$(dirname "$0")/../.." && pwd)/scripts/with-xvfb.sh"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# Whether XOpenDisplay succeeds on $DISPLAY (libX11 through ctypes: no X tools needed).
connects() {
  /usr/bin/python3 - <<'PY'
import ctypes, ctypes.util, sys
x11 = ctypes.CDLL(ctypes.util.find_library("X11") or "libX11.so.6")
x11.XOpenDisplay.restype = ctypes.c_void_p
display = x11.XOpenDisplay(None)
sys.exit(0 if display else 1)
PY
}
export -f connects

outer=$(bash "$with_xvfb" bash -c 'connects && echo "$DISPLAY"') || fail "no client could connect"
[ -n "$outer" ] || fail "no display"
bash "$with_xvfb" bash -c 'bash "$0" bash -c connects' "$with_xvfb" || fail "a nested call's client could not connect"
inner=$(bash "$with_xvfb" bash -c 'echo "$DISPLAY"; bash "$0" bash -c "echo \$DISPLAY"' "$with_xvfb" | sort -u | wc -l)
[ "$inner" -eq 2 ] || fail "a nested call reused its parent's display"
bash "$with_xvfb" bash -c 'XAUTHORITY=/nonexistent connects' 2>/dev/null && fail "a client without the cookie got in"
status=0
bash "$with_xvfb" bash -c 'exit 7' || status=$?
[ "$status" -eq 7 ] || fail "exit status $status, expected 7"
display=$(bash "$with_xvfb" bash -c 'echo "${DISPLAY#:}"')
[ ! -e "/tmp/.X11-unix/X$display" ] || fail "the server of display :$display is still there"
echo "with-xvfb cases: $failures failed"
[ "$failures" -eq 0 ]
