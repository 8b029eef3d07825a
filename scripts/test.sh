#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test through ctest (the README's second command).
set -euo pipefail
source "$(dirname "$0")/env.sh"
bash "$COIF_ROOT/scripts/install-deps.sh"
bash "$COIF_ROOT/scripts/build.sh" "$COIF_ROOT/build" -DCOIF_BUILD_TESTS=ON
cd "$COIF_ROOT/build"
ctest --output-on-failure -j "$COIF_JOBS" --timeout 900
