#!/bin/sh
# Reproduces the figures of issue 13, point 2: swing and drop at N = 128 and 256 under xpbd
# at the bench's defaults (3 substeps per 60 Hz frame, stretch limit 0.05, contacts inside
# the substeps), 2 threads, wall time as the median of 3 runs of 2 s. Each row starts with
# the load average and ends with the CPU seconds of the whole call (3 runs) from
# /usr/bin/time: wall times only mean something on an idle machine, the quality figures
# (strains, overshoot, peak speed) do not depend on the load or the thread count.
# Goal (issue 13): peak_strain <= 0.10, max_strain <= 0.03, overshoot <= 0.005 m,
# penetration 0, healthy; wall_per_sim_s <= 0.25 at N = 128 and <= 1.0 at N = 256.
# Usage: scripts/issue13-figures.sh [path/to/telar-cli] [extra bench options...]
set -eu
cli=${1:-build/bin/telar-cli}
[ $# -gt 0 ] && shift
for grid in 128 256; do
    for scenario in swing drop; do
        printf 'load %s | ' "$(cut -d' ' -f1-3 /proc/loadavg)"
        /usr/bin/time -f ' | cpu %U+%S s' "$cli" bench --scenario "$scenario" --grid "$grid" \
            --integrator xpbd --threads 2 --repeat 3 --json "$@" 2>&1 | tr -d '\n' || true
        echo
    done
done
