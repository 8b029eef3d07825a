#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test through ctest (the README's second command).
#   scripts/test.sh            every test (what CI runs)
#   scripts/test.sh --quick    only the tests labelled unit (in-process, CPU only: no Vulkan
#                              device, no coif binary, no Xvfb or Blender), for development
set -euo pipefail
quick=0
if [ "${1:-}" = "--quick" ]; then quick=1; shift; fi
source "$(dirname "$0")/env.sh"
bash "$COIF_ROOT/scripts/install-deps.sh"
bash "$COIF_ROOT/scripts/build.sh" "$COIF_ROOT/build" -DCOIF_BUILD_TESTS=ON
cd "$COIF_ROOT/build"
if [ "$quick" = 1 ]; then
  ctest --output-on-failure -j "$COIF_JOBS" --timeout 900 -L unit "$@"
else
  ctest --output-on-failure -j "$COIF_JOBS" --timeout 900 "$@"
fi
