#!/usr/bin/env bash
# Builds the release configuration and opens Active SLAM Studio on the bundled default world
# and policy. The README's run command. Extra arguments go to the app.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
export CCACHE_BASEDIR="$PWD"
cmake --preset release
cmake --build --preset release
exec build/release/app/asl-studio "$@"
