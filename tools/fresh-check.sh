#!/usr/bin/env bash
# The README's promise, checked: its two commands, exactly as written there, run in a fresh
# minimal Debian 12 root (debootstrap --variant=minbase, plus git, ca-certificates and sudo) that
# holds nothing but a clone of this repository -- no folder beside it, no package a developer
# machine happens to have. Fails if either command fails. CI runs it (.ci/run).
#
# Usage: tools/fresh-check.sh [REV]      (REV: the commit to clone, default HEAD; needs root)
#
# The bare root is made once and kept as a tarball in $HDS_FRESH_CACHE (default
# ${TMPDIR:-/tmp}/hdstylized-fresh-root), named by what makes it (suite, variant, packages,
# mirror), so a change there makes a new one. Each run unpacks it into a new folder and removes
# that folder on every exit path. /dev, /proc and /sys are mounted inside a private mount
# namespace only while the commands run, and unmounted when they end (the kernel drops them with
# the namespace even if this script is killed).
set -euo pipefail
{ # The whole script is read before it runs, so editing it during a run cannot change that run.
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rev="${1:-HEAD}"

suite=bookworm
variant=minbase
include=git,ca-certificates,sudo
mirror="${HDS_FRESH_MIRROR:-http://deb.debian.org/debian}"
cache="${HDS_FRESH_CACHE:-${TMPDIR:-/tmp}/hdstylized-fresh-root}"

log() { printf 'fresh-check: %s\n' "$*" >&2; }
die() { log "$*"; exit 1; }

[ "$(id -u)" -eq 0 ] || die "needs root (debootstrap, chroot and mounts)"
for tool in debootstrap unshare chroot; do
  command -v "$tool" >/dev/null || {
    log "installing debootstrap"
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends debootstrap \
      >/dev/null || die "cannot install debootstrap"
    break
  }
done

# The two commands: the lines after "# 1." and "# 2." in the first sh block of REV's README.
readme="$(git -C "$root" show "$rev:README.md")" || die "no README.md at $rev"
readme_command() {
  awk -v n="$1" '/^```sh/ {block++; next} block == 1 && /^```/ {exit}
    block == 1 && found {print; exit} block == 1 && $0 ~ "^# " n "\\." {found = 1}' <<<"$readme"
}
render_cmd="$(readme_command 1)"
test_cmd="$(readme_command 2)"
[ -n "$render_cmd" ] && [ -n "$test_cmd" ] || die "README.md: no '# 1.' / '# 2.' commands in its first sh block"

key="$(printf '%s\n' "$suite" "$variant" "$include" "$mirror" | sha256sum | cut -c1-16)"
tarball="$cache/$suite-$variant-$key.tar"
work="$(mktemp -d "${TMPDIR:-/tmp}/hdstylized-fresh.XXXXXX")"
cleanup() {
  # Mounts live in the child's private namespace; this only removes the unpacked root.
  rm -rf --one-file-system "$work"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

if [ ! -s "$tarball" ]; then
  log "making a bare $suite root ($variant + $include) from $mirror"
  mkdir -p "$cache" "$work/make"
  debootstrap --variant="$variant" --include="$include" "$suite" "$work/make" "$mirror" \
    >"$work/debootstrap.log" 2>&1 || { tail -20 "$work/debootstrap.log" >&2; die "debootstrap failed"; }
  rm -rf "$work/make/var/cache/apt/archives/"*.deb
  tar -C "$work/make" -cf "$tarball.tmp" . && mv "$tarball.tmp" "$tarball"
  rm -rf --one-file-system "$work/make"
fi

rootfs="$work/root"
mkdir -p "$rootfs"
tar -C "$rootfs" -xf "$tarball"
cp /etc/resolv.conf "$rootfs/etc/resolv.conf" 2>/dev/null || true
# A Debian machine has /etc/hosts (its installer or container runtime writes it); debootstrap
# leaves none, and without it "localhost" does not resolve (Selenium and chromedriver, in the
# browser tests, connect to it by name).
[ -e "$rootfs/etc/hosts" ] ||
  printf '127.0.0.1\tlocalhost\n::1\tlocalhost ip6-localhost ip6-loopback\n' >"$rootfs/etc/hosts"
# Only the repository, as a user gets it: a clone of one commit with no folder beside it.
git clone -q --no-local "$root" "$rootfs/root/hdStylized"
git -C "$rootfs/root/hdStylized" checkout -q "$(git -C "$root" rev-parse "$rev")"
[ "$(ls "$rootfs/root")" = hdStylized ] || die "the fresh root holds more than the clone"

log "clone of $(git -C "$root" rev-parse --short "$rev") in $rootfs"
log "command 1: $render_cmd"
log "command 2: $test_cmd"

# In a private mount namespace: mount, run both commands as root in the chroot, unmount.
HDS_ROOTFS="$rootfs" HDS_RENDER_CMD="$render_cmd" HDS_TEST_CMD="$test_cmd" \
  unshare --mount --propagation private bash -euo pipefail -c '
  r="$HDS_ROOTFS"
  unmount() { umount -R "$r/sys" "$r/proc" "$r/dev" 2>/dev/null || true; }
  trap unmount EXIT
  mount --rbind /dev "$r/dev"
  mount -t proc proc "$r/proc"
  mount --rbind /sys "$r/sys"
  run() {
    env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
      LANG=C.UTF-8 TERM=dumb DEBIAN_FRONTEND=noninteractive \
      chroot "$r" /bin/bash -euo pipefail -c "cd /root/hdStylized && $1"
  }
  start=$SECONDS
  run "$HDS_RENDER_CMD" || { echo "fresh-check: command 1 failed" >&2; exit 1; }
  frames=$(ls "$r/root/hdStylized/out/" | grep -c "^demo\.[0-9]*\.png$" || true)
  [ "$frames" -eq 48 ] || { echo "fresh-check: command 1 wrote $frames of 48 frames" >&2; exit 1; }
  echo "fresh-check: command 1 passed ($frames frames, $((SECONDS - start)) s)" >&2
  start=$SECONDS
  run "$HDS_TEST_CMD" || { echo "fresh-check: command 2 failed" >&2; exit 1; }
  echo "fresh-check: command 2 passed ($((SECONDS - start)) s)" >&2
'
log "both README commands passed in a fresh $suite root"
exit 0
}
