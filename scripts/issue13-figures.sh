#!/bin/sh
# Reproduces the figures of issue 13, point 2: swing and drop at N = 128 and 256, xpbd at
# its bench defaults, 2 threads, medians of 3 runs of 2 s, with the load average beside each
# row (wall times are only meaningful on an idle machine).
# Usage: scripts/issue13-figures.sh [path/to/telar-cli] [extra bench options...]
set -eu
cli=${1:-build/bin/telar-cli}
[ $# -gt 0 ] && shift
for grid in 128 256; do
    for scenario in swing drop; do
        printf 'load %s | ' "$(cut -d' ' -f1-3 /proc/loadavg)"
        "$cli" bench --scenario "$scenario" --grid "$grid" --integrator xpbd --threads 2 \
            --repeat 3 --json "$@" || true
    done
done
