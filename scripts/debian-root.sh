#!/usr/bin/env bash
# Runs a command inside a Debian root of another release, made from Debian's packages with
# debootstrap, so that the project builds and tests against the FreeCAD that release ships:
#
#   scripts/debian-root.sh RELEASE COMMAND...    e.g. scripts/debian-root.sh trixie make test-cpp
#
# RELEASE: bookworm (Debian 12, FreeCAD 0.20.2), trixie (Debian 13, FreeCAD 1.0) or testing
# (FreeCAD 1.1, Qt 6). The root is kept in $GEOPAT_ROOTS/RELEASE (default /var/cache/geopat/roots)
# between runs on the same machine and made again when it is absent or was left half made. The
# command runs as root in the project's folder, which is seen inside at the same path together
# with the folder that holds it (the shared data beside the project); everything the command
# installs stays in the root. The mounts live in a mount namespace of their own (unshare), so they
# vanish with the command, whatever way it ends. Needs root, debootstrap and unshare.
set -euo pipefail

usage() {
  echo "usage: $0 bookworm|trixie|testing COMMAND..." >&2
  exit 2
}
[ $# -ge 2 ] || usage
release="$1"
shift
case "$release" in
  bookworm | trixie | testing) ;;
  *)
    echo "debian-root: unknown release '$release': use bookworm, trixie or testing" >&2
    exit 2
    ;;
esac
if [ "$(id -u)" -ne 0 ]; then
  echo "debian-root: needs root (debootstrap, chroot and mounts)" >&2
  exit 2
fi
project="$(cd "$(dirname "$0")/.." && pwd)"
outer="$(dirname "$project")"
roots="${GEOPAT_ROOTS:-/var/cache/geopat/roots}"
root="$roots/$release"

# the mirror this machine's own apt uses (deb822 sources first, then the one-line list)
mirror() {
  local uri=""
  if [ -f /etc/apt/sources.list.d/debian.sources ]; then
    uri="$(awk '/^URIs:/ {print $2; exit}' /etc/apt/sources.list.d/debian.sources)"
  fi
  if [ -z "$uri" ] && [ -f /etc/apt/sources.list ]; then
    uri="$(awk '$1 == "deb" {print ($2 ~ /^\[/ ? $3 : $2); exit}' /etc/apt/sources.list)"
  fi
  echo "${uri:-http://deb.debian.org/debian}"
}

make_root() {
  command -v debootstrap > /dev/null || {
    echo "debian-root: installing debootstrap"
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq debootstrap > /dev/null \
      || { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq debootstrap > /dev/null; }
  }
  local m
  m="$(mirror)"
  echo "debian-root: making the $release root in $root from $m (debootstrap, about a minute)"
  # never remove a folder something is mounted below (a root in use by another run)
  if [ -e "$root" ]; then
    if awk -v r="$root/" 'index($2 "/", r) == 1 {found = 1} END {exit !found}' /proc/mounts; then
      echo "debian-root: $root has mounts below it (in use?): not removing it" >&2
      exit 1
    fi
    rm -rf --one-file-system "$root"
  fi
  mkdir -p "$roots"
  debootstrap --variant=minbase "$release" "$root" "$m" > "$roots/$release.debootstrap.log" 2>&1 || {
    tail -20 "$roots/$release.debootstrap.log" >&2
    echo "debian-root: debootstrap of $release failed (log: $roots/$release.debootstrap.log)" >&2
    exit 1
  }
  # a dated snapshot mirror serves testing's Release file past its Valid-Until
  echo 'Acquire::Check-Valid-Until "false";' > "$root/etc/apt/apt.conf.d/99geopat-snapshot"
  # no documentation or manual pages in the root: less to unpack
  printf 'path-exclude /usr/share/doc/*\npath-exclude /usr/share/man/*\n' > "$root/etc/dpkg/dpkg.cfg.d/01geopat-nodoc"
  touch "$root/.geopat-root-ready"
}

[ -f "$root/.geopat-root-ready" ] || make_root
cp -L /etc/resolv.conf "$root/etc/resolv.conf" 2> /dev/null || true

# the command, quoted for the shell inside
cmd=""
for a in "$@"; do cmd+=" $(printf '%q' "$a")"; done

# CI and the build's settings pass through; nothing else of this machine's environment does
exec unshare --mount --propagation private bash -c '
  set -e
  root="$1"; outer="$2"; project="$3"; cmd="$4"
  mount -t proc proc "$root/proc"
  mount -t sysfs sys "$root/sys"
  mount --rbind /dev "$root/dev"
  mount -t tmpfs tmpfs "$root/dev/shm"
  mount -t tmpfs tmpfs "$root/tmp"
  mkdir -p "$root$outer"
  mount --rbind "$outer" "$root$outer"
  exec chroot "$root" /usr/bin/env -i HOME=/root LANG=C.UTF-8 LC_ALL=C.UTF-8 \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin TERM=dumb \
    CI="${CI:-}" \
    bash -c "cd \"$project\" && $cmd"
' debian-root "$root" "$outer" "$project" "$cmd"
