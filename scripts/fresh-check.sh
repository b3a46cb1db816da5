#!/usr/bin/env bash
# Runs the README's two Quick start commands as a new user would: each in its own fresh minimal Debian 12 root
# (debootstrap --variant=minbase bookworm), as root, on a fresh clone of this repository's HEAD with a copy of
# ../shared beside it. Prints each command's exit code, wall time and last line; exits non-zero if either failed.
# A machine that already has a package hides a missing install step: this is the check that does not.
#
#   bash scripts/fresh-check.sh              both commands (main job, then tests)
#   bash scripts/fresh-check.sh test         only the test command (or: main)
#
# Needs root, debootstrap and a Debian mirror (MIRROR, default http://deb.debian.org/debian); not part of .ci/run.
# The base root is made once and cached as a tarball (FRESH_CACHE, default /var/cache/ompl_ext-fresh); every
# command gets a new copy of it, so nothing one command installed is there for the next. Logs: build/fresh-check/.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
mirror=${MIRROR:-http://deb.debian.org/debian}
cache=${FRESH_CACHE:-/var/cache/ompl_ext-fresh}
base=$cache/bookworm-minbase.tar
logs=$repo/build/fresh-check
commands=()
case "${1:-all}" in
  all) commands=(main test) ;;
  main | test) commands=("$1") ;;
  *) echo "usage: bash scripts/fresh-check.sh [main|test]" >&2; exit 2 ;;
esac
[ "$(id -u)" = 0 ] || { echo "fresh-check: must run as root (chroot, mounts)" >&2; exit 2; }
command -v debootstrap > /dev/null || { apt-get update && apt-get install -y --no-install-recommends debootstrap; }
[ -d ../shared ] || { echo "fresh-check: ../shared not found beside the repository" >&2; exit 2; }
mkdir -p "$cache" "$logs"

if [ ! -f "$base" ]; then
  echo "fresh-check: making the minimal Debian 12 root (once; cached in $base)"
  staging=$(mktemp -d "$cache/staging.XXXXXX")
  chmod 755 "$staging"
  debootstrap --variant=minbase bookworm "$staging" "$mirror" > "$logs/debootstrap.log" 2>&1 \
    || { echo "fresh-check: debootstrap failed; see $logs/debootstrap.log" >&2; rm -rf "$staging"; exit 1; }
  tar -C "$staging" -cf "$base.partial" . && mv "$base.partial" "$base"
  rm -rf "$staging"
fi

root=""
cleanup() {
  [ -n "$root" ] || return 0
  for m in dev/pts sys proc; do mountpoint -q "$root/$m" && umount -l "$root/$m"; done
  rm -rf --one-file-system "$root"
  root=""
}
trap cleanup EXIT

commit=$(git rev-parse HEAD)
declare -A quick_start=([main]="bash scripts/main.sh" [test]="bash scripts/test.sh")
failed=0
summary=()
for name in "${commands[@]}"; do
  root=$(mktemp -d /var/tmp/ompl_ext-fresh.XXXXXX)
  tar -C "$root" -xf "$base"
  chmod 755 "$root"   # mktemp made it (and the tarball's ".") 0700: other users (munge, _apt) must pass through /
  mkdir -p "$root/work"
  git clone -q "$repo" "$root/work/main"
  git -C "$root/work/main" checkout -q "$commit"
  cp -r ../shared "$root/work/shared"
  cp /etc/resolv.conf "$root/etc/resolv.conf"
  mount -t proc proc "$root/proc"
  mount -t sysfs sysfs "$root/sys"
  mkdir -p "$root/dev/pts" && mount -t devpts devpts "$root/dev/pts"
  log=$logs/$name-${commit:0:7}-$$.log   # a run of its own: two checks at once must not share a log
  echo "fresh-check: $name: ${quick_start[$name]} in $root (log: $log)"
  start=$(date +%s)
  status=0
  chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    LANG=C.UTF-8 /bin/bash -c "cd /work/main && ${quick_start[$name]}" > "$log" 2>&1 || status=$?
  seconds=$(($(date +%s) - start))
  last=$(grep -v '^[[:space:]]*$' "$log" | tail -1)
  summary+=("$name: '${quick_start[$name]}' exit $status, $((seconds / 60)) min $((seconds % 60)) s, last line: $last")
  [ "$status" = 0 ] || failed=1
  cleanup
done
echo "fresh-check at ${commit:0:7}, minimal Debian 12 (debootstrap --variant=minbase bookworm):"
printf '  %s\n' "${summary[@]}"
exit "$failed"
