#!/usr/bin/env bash
# run_check.sh BLENDER WRITE_SAMPLE TELAR_CLI WORKDIR [REC]
# Writes a sample recording (or uses REC), exports it as OBJ+PC2 with telar-cli and checks
# the export in Blender (check_pc2.py). Exit 0 on PASS.
set -euo pipefail
blender=$1 writer=$2 cli=$3 work=$4 rec=${5:-}
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
if [[ -z $rec ]]; then
    rec=$work/sample.telarrec
    "$writer" "$rec" 90
fi
"$cli" export "$rec" --format obj-pc2 -o "$work/out"
"$blender" -b --factory-startup --python-exit-code 1 --python "$here/check_pc2.py" -- \
    "$rec" "$work/out" 2>&1 | grep -vE '^Progress|^$'
exit "${PIPESTATUS[0]}"
