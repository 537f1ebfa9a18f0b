#!/usr/bin/env bash
# Installs what is missing, builds everything in build/ and runs the main job: for now the
# physics benchmark on both scenarios (the desktop app takes its place once it exists).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/deps.sh

telar_install_deps
telar_build
build/bin/telar-cli bench --scenario hang --grid 32
build/bin/telar-cli bench --scenario drop --grid 32
