#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (issue #16).
# Configures build-asan with -DCOIF_SANITIZE=ON (gcc, Release + -g1: the suite's own optimisation,
# with line numbers in reports), builds it at the lowest priority, then runs ctest there with every
# sanitizer report fatal, so a report fails its test.
#   scripts/sanitize.sh [--build-only | --no-build] [ctest arguments...]
#   e.g. scripts/sanitize.sh -L unit      (--no-build runs the tests already built there)
# JOBS (default 1) sets the build's parallelism; the build competes with everything else.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${COIF_ASAN_DIR:-$root/build-asan}
build_only=0 no_build=0
if [ "${1:-}" = "--build-only" ]; then build_only=1; shift; fi
if [ "${1:-}" = "--no-build" ]; then no_build=1; shift; fi

source "$root/scripts/env.sh"
mkdir -p "$out"
if [ ! -f "$out/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$out" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCOIF_SANITIZE=ON \
    -DCOIF_BUILD_TESTS=ON -DCOIF_BUILD_BENCH=OFF > "$out/configure.log" 2>&1 ||
    { cat "$out/configure.log"; exit 2; }
fi
[ "$no_build" = 1 ] || nice -n 19 cmake --build "$out" -j"${JOBS:-1}"
[ "$build_only" = 1 ] && exit 0

# halt_on_error / no recover: the first report ends the process with a failure ctest sees.
# detect_leaks stays on; lsan.supp lists only third-party frames, each with the reason (they are
# matched against full stacks: the system libraries have no frame pointers, hence no fast unwind).
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=0:detect_leaks=1:fast_unwind_on_malloc=0:check_initialization_order=1:${ASAN_OPTIONS_EXTRA:-}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
cd "$out"
# Sanitized code runs 2-5x slower: triple the per-test timeout the normal suite uses.
ctest --output-on-failure -j "${COIF_JOBS:-2}" --timeout 2700 "$@"
