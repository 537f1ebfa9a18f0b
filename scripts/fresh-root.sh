#!/usr/bin/env bash
# A minimal Debian 12 root for proving that setup works on a bare machine (run as root).
#
#   scripts/fresh-root.sh create DIR        debootstrap --variant=minbase bookworm into DIR,
#                                           from the mirror this machine's apt uses
#   scripts/fresh-root.sh run DIR CMD...    run CMD inside DIR through chroot, with /proc,
#                                           /sys (and the host's cgroup tree), /dev, /dev/pts
#                                           and a tmpfs /dev/shm mounted, all unmounted
#                                           again however CMD ends
#   scripts/fresh-root.sh remove DIR        unmount anything left and delete DIR
#
# `run` starts CMD with a clean environment (HOME=/root, a standard PATH, CI passed on).
# FRESH_ROOT_CCACHE=DIR shares a compiler cache with the root (mounted at
# /root/.cache/ccache): only a cache, so a missing package still fails the build.
set -euo pipefail

die() {
    echo "fresh-root: $*" >&2
    exit 2
}

# The first Debian mirror of this machine's apt sources (deb822 .sources or one-line
# sources.list), so no host name is written into the repository.
apt_mirror() {
    local m
    m=$(awk '/^URIs:/ {u = $2} /^Suites:/ && u != "" && / bookworm( |$)/ {print u; exit}' \
        /etc/apt/sources.list.d/*.sources 2>/dev/null || true)
    if [ -z "$m" ]; then
        m=$(awk '$1 == "deb" && $0 ~ / bookworm / {for (i = 2; i <= NF; i++)
                 if ($i ~ /^[a-z]+:\/\//) {print $i; exit}}' \
            /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null || true)
    fi
    [ -n "$m" ] || die "no Debian bookworm mirror found in /etc/apt/sources.list{,.d}"
    echo "$m"
}

MOUNTED=()
unmount_all() {
    local i
    for ((i = ${#MOUNTED[@]} - 1; i >= 0; i--)); do
        umount -R "${MOUNTED[i]}" 2>/dev/null || umount -R -l "${MOUNTED[i]}" 2>/dev/null || true
    done
    MOUNTED=()
}
mount_in() { # mount_in TARGET MOUNT-ARGS...
    local target=$1
    shift
    mkdir -p "$target"
    mount "$@" "$target"
    MOUNTED+=("$target")
}

# Every mount point below DIR (deepest first), e.g. left by a killed run.
mounts_under() {
    awk -v d="$1" '$2 == d || index($2, d "/") == 1 {print $2}' /proc/self/mounts | sort -r
}

create() {
    local dir=$1 mirror
    [ "$(id -u)" -eq 0 ] || die "needs root (debootstrap, chroot)"
    command -v debootstrap >/dev/null ||
        { DEBIAN_FRONTEND=noninteractive apt-get install -y -q debootstrap >/dev/null; }
    mirror=$(apt_mirror)
    [ ! -e "$dir" ] || [ -z "$(ls -A "$dir")" ] || die "$dir exists and is not empty"
    mkdir -p "$dir"
    echo "fresh-root: debootstrap --variant=minbase bookworm $dir $mirror"
    debootstrap --variant=minbase bookworm "$dir" "$mirror" >"$dir.debootstrap.log" 2>&1 ||
        { tail -20 "$dir.debootstrap.log" >&2; die "debootstrap failed (log: $dir.debootstrap.log)"; }
    rm -f "$dir.debootstrap.log"
    # Name resolution and this machine's apt options (e.g. no Valid-Until check on a
    # snapshot mirror) carry over; nothing else from the host does.
    cp /etc/resolv.conf "$dir/etc/resolv.conf"
    if compgen -G "/etc/apt/apt.conf.d/*" >/dev/null; then
        grep -lE 'Check-Valid-Until|Check-Date|Proxy' /etc/apt/apt.conf.d/* 2>/dev/null |
            while read -r f; do cp "$f" "$dir/etc/apt/apt.conf.d/"; done
    fi
    # Packages installed in the root must not start their services there (munge, slurm):
    # a daemon left running would outlive the root and keep its mounts busy.
    printf '#!/bin/sh\nexit 101\n' >"$dir/usr/sbin/policy-rc.d"
    chmod 0755 "$dir/usr/sbin/policy-rc.d"
}

run() {
    local dir=$1
    shift
    [ -x "$dir/bin/bash" ] || die "$dir is not a root made by 'create'"
    trap unmount_all EXIT
    trap 'exit 130' INT TERM
    mount_in "$dir/proc" -t proc proc
    mount_in "$dir/sys" -t sysfs sysfs
    # The host's cgroup tree (Slurm's slurmd needs it, scripts/ci-slurm.sh), as a slave:
    # nothing done to it in the root reaches the host.
    if mountpoint -q /sys/fs/cgroup; then
        mount_in "$dir/sys/fs/cgroup" --rbind /sys/fs/cgroup
        mount --make-rslave "$dir/sys/fs/cgroup"
    fi
    mount_in "$dir/dev" --bind /dev
    mount_in "$dir/dev/pts" --bind /dev/pts
    mount_in "$dir/dev/shm" -t tmpfs -o mode=1777,nosuid,nodev tmpfs
    if [ -n "${FRESH_ROOT_CCACHE:-}" ]; then
        mkdir -p "$FRESH_ROOT_CCACHE"
        mount_in "$dir/root/.cache/ccache" --bind "$FRESH_ROOT_CCACHE"
    fi
    local status=0
    chroot "$dir" /usr/bin/env -i HOME=/root TERM="${TERM:-dumb}" LANG=C.UTF-8 \
        PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
        CI="${CI:-}" CCACHE_MAXSIZE=20G DEBIAN_FRONTEND=noninteractive \
        "$@" || status=$?
    unmount_all
    trap - EXIT INT TERM
    return "$status"
}

remove() {
    local dir=$1 m left
    [ -e "$dir" ] || return 0
    for m in $(mounts_under "$(realpath "$dir")"); do
        umount -R "$m" 2>/dev/null || umount -R -l "$m" 2>/dev/null || true
    done
    left=$(mounts_under "$(realpath "$dir")")
    # Never delete through a mount that is still there (it could be the host's /dev).
    [ -z "$left" ] || die "still mounted under $dir, not deleting: $left"
    rm -rf --one-file-system "$dir"
}

case ${1:-} in
create) [ $# -eq 2 ] || die "usage: fresh-root.sh create DIR"; create "$2" ;;
run) [ $# -ge 3 ] || die "usage: fresh-root.sh run DIR CMD..."; dir=$2; shift 2; run "$dir" "$@" ;;
remove) [ $# -eq 2 ] || die "usage: fresh-root.sh remove DIR"; remove "$2" ;;
*) die "usage: fresh-root.sh create|run|remove DIR [CMD...]" ;;
esac
