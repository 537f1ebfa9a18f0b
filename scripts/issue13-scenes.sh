#!/bin/sh
# Issue 13, point 4: every scene for 10 s at its default settings with its actions played;
# prints the scene, its peak strain (largest structural strain after any physics step),
# its largest strain after any frame, health and wall seconds (goal: peakStrain <= 0.10).
# Usage: scripts/issue13-scenes.sh [path/to/telar-cli] [extra run options...]
set -eu
cli=${1:-build/bin/telar-cli}
[ $# -gt 0 ] && shift
run() {
    scene=$1
    shift
    printf '%-8s load %s | ' "$scene" "$(cut -d' ' -f1 /proc/loadavg)"
    "$cli" run "$scene" --duration 10 --json "$@" | python3 -c '
import json, sys
d = json.load(sys.stdin)
print("peakStrain %.4f maxStrain %.4f healthy %s wall %.1f s lowestY %.3f" % (
    d["peakStrain"], d["maxStrain"], d["healthy"], d["wall"], d["lowestY"]))' || echo "failed"
}
run flag --action 4:cut-wind:on --action 6:cut-wind:off "$@"
run flags --action 3:toggle-wind --action 6:toggle-wind "$@"
run drop --action 5:reset-drop "$@"
run curtain --action 1:forward:on --action 3:forward:off --action 4:up:on --action 5:up:off \
    --action 7:reset-sphere "$@"
run theatre --action 1:open --action 4:stop --action 5:close "$@"
run strips --action 2:release --action 5:release-all "$@"
