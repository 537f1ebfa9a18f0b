#!/usr/bin/env bash
# Installs what is missing, builds everything in build/ and runs every test suite.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/deps.sh

telar_install_deps
telar_build
# Under a virtual X server when there is one, for the app's viewport tests.
if command -v xvfb-run >/dev/null; then
    xvfb-run -a -s "-screen 0 1280x800x24" ctest --test-dir build -j"$TELAR_JOBS" --output-on-failure
else
    ctest --test-dir build -j"$TELAR_JOBS" --output-on-failure
fi
