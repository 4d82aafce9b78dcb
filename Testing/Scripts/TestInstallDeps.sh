#!/usr/bin/env bash
# scripts/install-deps.sh against stub apt-get, dpkg-query, sudo and id on
# PATH: as root and as a user with sudo, on Debian 12 and 13, with nothing or
# everything installed. Checks the commands it would run, and that each runs
# as root (the stub apt-get refuses otherwise, as the real one does).
set -euo pipefail
script="$(cd "$(dirname "$0")/../.." && pwd)/scripts/install-deps.sh"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
stubs="$work/stubs"
mkdir -p "$stubs"

# id -u: the uid the test pretends to be (STUB_UID); anything else: the real id.
cat >"$stubs/id" <<'STUB'
#!/usr/bin/env bash
if [ "${1:-}" = -u ]; then echo "${STUB_UID:?}"; else exec /usr/bin/id "$@"; fi
STUB
# sudo: logs itself, then runs the rest as "root", with env's VAR=value prefixes.
cat >"$stubs/sudo" <<'STUB'
#!/usr/bin/env bash
echo "sudo $*" >>"$STUB_LOG"
STUB_UID=0 exec env "$@"
STUB
# apt-get: fails unless root, like the real one; logs its arguments and frontend.
cat >"$stubs/apt-get" <<'STUB'
#!/usr/bin/env bash
[ "$(id -u)" -eq 0 ] || { echo "E: apt-get $1 needs root" >&2; exit 100; }
echo "apt-get $* [DEBIAN_FRONTEND=${DEBIAN_FRONTEND:-}]" >>"$STUB_LOG"
STUB
# dpkg-query: every package installed (STUB_INSTALLED=all) or none.
cat >"$stubs/dpkg-query" <<'STUB'
#!/usr/bin/env bash
if [ "${STUB_INSTALLED:-}" = all ]; then printf 'install ok installed'; else exit 1; fi
STUB
chmod +x "$stubs"/*

failures=0
fail() {
  echo "FAIL ($case_name): $*"
  sed 's/^/  log: /' "$STUB_LOG"
  failures=$((failures + 1))
}
# run UID DEBIAN_VERSION INSTALLED: runs the script; its exit code in $status.
run() {
  case_name="uid $1, Debian $2, installed: ${3:-none}"
  printf 'ID=debian\nVERSION_ID="%s"\n' "$2" >"$work/os-release"
  export STUB_LOG="$work/log"
  : >"$STUB_LOG"
  status=0
  STUB_UID="$1" STUB_INSTALLED="${3:-}" POSTFX_OS_RELEASE="$work/os-release" \
    PATH="$stubs:$PATH" bash "$script" >"$work/out" 2>&1 || status=$?
}
expect_line() { grep -qxF -- "$1" "$STUB_LOG" || fail "no line '$1'"; }

base="build-essential cmake git libvtk9-dev python3-vtk9 python3-dev libglm-dev libembree-dev"
base+=" libopenimageio-dev openimageio-tools libgtest-dev xvfb xauth python3-numpy"
for uid in 0 1000; do
  for version in 12 13; do
    run "$uid" "$version"
    [ "$status" -eq 0 ] || { fail "exit $status: $(cat "$work/out")"; continue; }
    paraview="paraview paraview-dev"
    expect_line "apt-get update [DEBIAN_FRONTEND=noninteractive]"
    expect_line "apt-get install -y $base [DEBIAN_FRONTEND=noninteractive]"
    expect_line "apt-get install -y --no-install-recommends $paraview [DEBIAN_FRONTEND=noninteractive]"
    [ "$(grep -c '^apt-get' "$STUB_LOG")" -eq 3 ] || fail "not exactly three apt-get calls"
    if [ "$uid" -eq 0 ]; then
      ! grep -q '^sudo' "$STUB_LOG" || fail "sudo used as root"
    else
      [ "$(grep -c '^sudo DEBIAN_FRONTEND=noninteractive apt-get' "$STUB_LOG")" -eq 3 ] ||
        fail "each apt-get should go through sudo"
    fi
  done
done

run 1000 13 all
[ "$status" -eq 0 ] || fail "exit $status with everything installed"
[ ! -s "$STUB_LOG" ] || fail "ran commands with everything installed"

run 0 11
[ "$status" -ne 0 ] || fail "Debian 11 accepted"
grep -q "Debian 12 or 13 expected" "$work/out" || fail "no clear message for Debian 11: $(cat "$work/out")"
[ ! -s "$STUB_LOG" ] || fail "ran commands on Debian 11"

echo "install-deps cases: $failures failed"
[ "$failures" -eq 0 ]
