#!/usr/bin/env bash
# Builds everything and runs every test headless. The README's test command.
# Installs missing Debian packages first (scripts/install-deps.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
export QT_QPA_PLATFORM=offscreen
# ccache: paths relative to the checkout, so a fresh clone in another folder still hits the cache
export CCACHE_BASEDIR="$PWD"
cmake --preset ci
cmake --build --preset ci
ctest --preset ci "$@"
