#!/usr/bin/env bash
# Tries the README's set-up as a new user would, on a fresh Debian 12 or 13:
# debootstraps a minimal system under build/fresh-machine/ (the base system is
# cached there as a tarball), clones this repository's HEAD into it and runs
# the README's two commands there, as root or (--user) as a user with sudo.
# Prints each command's result and ctest's summary; exits non-zero if either
# command failed.
#
#   bash scripts/fresh-machine.sh 12|13 [--user] [--keep]
#   bash scripts/fresh-machine.sh 12|13 --run COMMAND   (in a system kept by --keep)
#
# Everything runs in private mount and PID namespaces whose root is the new
# system (pivot_root, so that user namespaces work there as on a real
# machine): the /proc, /dev and /sys mounted into it are never visible outside
# it and vanish with it, even when a command fails or the script is killed,
# and its processes are ended before anything is deleted. --keep leaves the system in place for a look inside.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"

version="${1:-}"
case "$version" in
  12) codename=bookworm ;;
  13) codename=trixie ;;
  *)
    echo "usage: $0 12|13 [--user] [--keep]" >&2
    exit 2
    ;;
esac
shift
as_user=0
keep=0
run_command=""
while [ $# -gt 0 ]; do
  case "$1" in
    --user) as_user=1 ;;
    --keep) keep=1 ;;
    --run) run_command="${2:?--run needs a command}"; keep=1; shift ;;
    *) echo "usage: $0 12|13 [--user] [--keep] | --run COMMAND" >&2 && exit 2 ;;
  esac
  shift
done
[ "$(id -u)" -eq 0 ] || { echo "fresh-machine: run as root (debootstrap, mounts)" >&2; exit 2; }

work="${POSTFX_FRESH_DIR:-$repo/build/fresh-machine}"
root="$work/debian-$version"
base="$work/debian-$version-base.tar"
log="$work/debian-$version.log"
mkdir -p "$work"

# The host's Debian mirror (the first one its apt sources name), unless given.
host_mirror() {
  local uri
  uri="$(grep -h '^URIs:' /etc/apt/sources.list.d/*.sources 2>/dev/null | head -1 | awk '{print $2}')"
  [ -n "$uri" ] || uri="$(grep -h '^deb ' /etc/apt/sources.list 2>/dev/null | head -1 | awk '{print $2}')"
  echo "$uri"
}
mirror="${POSTFX_DEBIAN_MIRROR:-$(host_mirror)}"
[ -n "$mirror" ] || { echo "fresh-machine: no Debian mirror in /etc/apt; set POSTFX_DEBIAN_MIRROR" >&2; exit 2; }

# Nothing may be deleted while anything is mounted below $root: the mounts
# live in a namespace of their own, but check before every removal.
mounted_below() { awk -v r="$root" '$5 == r || index($5, r "/") == 1' /proc/self/mountinfo | grep -q .; }
remove_root() {
  [ -e "$root" ] || return 0
  if mounted_below; then
    echo "fresh-machine: something is still mounted under $root; not deleting it" >&2
    return 1
  fi
  rm -rf --one-file-system "$root"
}
# The machine's processes live in a PID namespace of their own: killing its
# unshare (which ignores TERM while it waits) takes its child, the namespace's
# init, with it (--kill-child), and so every process in there, before
# anything is deleted.
machine=""
cleanup() {
  if [ -n "$machine" ]; then
    kill -KILL "$machine" 2>/dev/null || true
    wait "$machine" 2>/dev/null || true
  fi
  [ "$keep" -eq 1 ] || remove_root || true
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# run_in_machine COMMAND: COMMAND under bash -l in the new system, in the clone.
run_in_machine() {
  unshare --mount --propagation private --pid --fork --kill-child bash -c '
    set -e
    root="$1"; shift
    mount --bind "$root" "$root"
    mount -t proc proc "$root/proc"
    mount --rbind /dev "$root/dev"
    mount --rbind /sys "$root/sys"
    mount -t tmpfs tmpfs "$root/dev/shm"
    mkdir -p "$root/.old-root"
    cd "$root"
    pivot_root . .old-root
    umount -l /.old-root
    rmdir /.old-root
    cd /
    exec env -i PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin TERM=dumb LANG=C.UTF-8 \
      bash -c "$1"' fresh-machine "$root" "$1" &
  machine=$!
  local status=0
  wait "$machine" || status=$?
  machine=""
  return "$status"
}


if [ -n "$run_command" ]; then
  [ -d "$root/root" ] || { echo "fresh-machine: no system kept in $root (--keep)" >&2; exit 2; }
  run_in_machine "$run_command"
  exit
fi

command -v debootstrap >/dev/null || {
  apt-get update >/dev/null
  DEBIAN_FRONTEND=noninteractive apt-get install -y debootstrap >/dev/null
}
remove_root
if [ ! -f "$base" ]; then
  echo "fresh-machine: debootstrap $codename (minbase) from $mirror, cached as $base"
  debootstrap --variant=minbase "$codename" "$root" "$mirror" >"$log" 2>&1 ||
    { tail -20 "$log"; exit 1; }
  printf 'deb %s %s main\ndeb %s %s-updates main\n' "$mirror" "$codename" "$mirror" "$codename" \
    >"$root/etc/apt/sources.list"
  rm -rf "$root/var/cache/apt/archives/"*.deb
  tar -C "$root" -cf "$base.partial" . && mv "$base.partial" "$base"
else
  mkdir -p "$root"
  tar -C "$root" -xf "$base"
fi
cp /etc/resolv.conf "$root/etc/resolv.conf"
# dpkg without fsync: a throw-away system need not survive a power cut, and
# unpacking a thousand packages is otherwise bound by the disk's flushes.
echo force-unsafe-io >"$root/etc/dpkg/dpkg.cfg.d/fresh-machine-unsafe-io"

# The clone: HEAD of this repository, nothing beside it, in a home folder
# that only its owner can read (as on a new machine).
if [ "$as_user" -eq 1 ]; then
  home=/home/newcomer
else
  home=/root
fi
git clone -q --no-hardlinks "$repo" "$root$home/postfx"
chmod 700 "$root$home"

if [ "$as_user" -eq 1 ]; then
  # A user with sudo: the packages a Debian installer leaves for one.
  setup_user='apt-get update >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y sudo >/dev/null &&
    useradd -m -s /bin/bash newcomer && echo "newcomer ALL=(ALL) NOPASSWD: ALL" >/etc/sudoers.d/newcomer &&
    chown -R newcomer:newcomer /home/newcomer && chmod 700 /home/newcomer'
  run_as='exec setpriv --reuid=newcomer --regid=newcomer --init-groups env HOME=/home/newcomer USER=newcomer LOGNAME=newcomer'
else
  setup_user=true
  run_as='exec env HOME=/root'
fi

run_in_machine "$setup_user" >>"$log" 2>&1 || { echo "fresh-machine: could not set up the user" >&2; exit 1; }

status=0
results=()
step() {
  local name="$1" command="$2" start rc
  start=$(date +%s)
  rc=0
  echo "fresh-machine: Debian $version, $([ "$as_user" -eq 1 ] && echo "user newcomer with sudo" || echo root): $command"
  run_in_machine "$run_as bash -lc 'cd ~/postfx && $command'" >"$work/debian-$version-$name.log" 2>&1 || rc=$?
  results+=("$(printf '%-32s exit %d  %4d s  (log: %s)' "$command" "$rc" "$(($(date +%s) - start))" "$work/debian-$version-$name.log")")
  [ "$rc" -eq 0 ] || status=1
}
# The README's two commands, read from its sh block (the first renders, the second tests).
mapfile -t commands < <(awk '/^```sh$/ {inside = 1; next} /^```$/ {inside = 0} inside' "$repo/README.md")
[ "${#commands[@]}" -eq 2 ] || { echo "fresh-machine: the README's sh block should hold two commands" >&2; exit 1; }
step render "${commands[0]}"
[ -s "$root$home/postfx/build/postfx-default.png" ] || { results+=("no build/postfx-default.png"); status=1; }
cp "$root$home/postfx/build/postfx-default.png" "$work/debian-$version-postfx-default.png" 2>/dev/null || true
step test "${commands[1]}"

echo "== fresh Debian $version ($codename), $([ "$as_user" -eq 1 ] && echo "as a user with sudo" || echo "as root")"
printf '%s\n' "${results[@]}"
grep -A40 'The following tests FAILED' "$work/debian-$version-test.log" || true
# ctest's summary line last, as ctest prints it.
grep -E '^[0-9]+% tests passed(, [0-9]+ tests? failed)? out of' "$work/debian-$version-test.log" | tail -1 ||
  echo "fresh-machine: ctest printed no summary"
exit "$status"
