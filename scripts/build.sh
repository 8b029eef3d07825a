#!/usr/bin/env bash
# Configures and builds Coif in Release with Ninja: scripts/build.sh [BUILD_DIR] [extra cmake args]
set -euo pipefail
source "$(dirname "$0")/env.sh"
BUILD_DIR=${1:-$COIF_ROOT/build}
shift || true
cmake -S "$COIF_ROOT" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$BUILD_DIR" -j "$COIF_JOBS"
