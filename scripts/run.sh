#!/usr/bin/env bash
# Installs what is missing, builds everything in build/ and runs the main job: the desktop
# app on its default scene (the flag). On a machine without a display it runs the same
# scene headless with telar-cli, saves a capture of the app under a virtual X server
# (Xvfb), and says how to open the window.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/deps.sh

telar_install_deps
telar_build

if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
    exec build/bin/telar --scene flag "$@"
fi

echo "run: no display here; running the flag scene headless for 10 s:"
build/bin/telar-cli run flag --duration 10
if command -v xvfb-run >/dev/null; then
    out=${TELAR_CAPTURE:-$PWD/telar-flag.png}
    xvfb-run -a -s "-screen 0 1280x800x24" build/bin/telar --scene flag --grab "$out" \
        --after 4 --size 1280x800
    echo "run: a capture of the app at t = 4 s is in $out"
fi
echo "run: to use the window without a screen: xvfb-run -a build/bin/telar --scene flag"
