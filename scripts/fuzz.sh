#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz) with clang, ASan and UBSan in build-fuzz, then runs
# each for SECONDS (default 60) on 1 core, seeded from the bad-input corpus
# (tests/hardening/corpus). New inputs go to build-fuzz/corpus/<harness>; crashes to
# build-fuzz/crashes/<harness>. Exits non-zero when a harness crashed.
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail
seconds=${1:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
out=$root/build-fuzz
corpus=$root/tests/hardening/corpus

mkdir -p "$out"
CC=clang CXX=clang++ cmake -S "$root" -B "$out" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCOIF_FUZZ=ON -DCOIF_BUILD_TESTS=OFF -DCOIF_BUILD_BENCH=OFF > "$out/configure.log" 2>&1 ||
  { cat "$out/configure.log"; exit 2; }
cmake --build "$out" --target fuzz_project fuzz_cy_hair fuzz_usc_data fuzz_gltf -j"${JOBS:-2}"

# harness  seed folders (under the corpus)
declare -A seeds=(
  [fuzz_project]="project check"
  [fuzz_cy_hair]="hair"
  [fuzz_usc_data]="data"
  [fuzz_gltf]="gltf"
)
status=0
for h in fuzz_project fuzz_cy_hair fuzz_usc_data fuzz_gltf; do
  mkdir -p "$out/corpus/$h" "$out/crashes/$h"
  dirs=()
  for s in ${seeds[$h]}; do dirs+=("$corpus/$s"); done
  echo "== $h: $seconds s"
  # -rss_limit_mb: a reader that allocates what a hostile header declares is a finding too.
  set +e
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$out/tests/fuzz/$h" -max_total_time="$seconds" -rss_limit_mb=2048 -max_len=1048576 \
    -timeout=20 -print_final_stats=1 -artifact_prefix="$out/crashes/$h/" \
    "$out/corpus/$h" "${dirs[@]}" > "$out/$h.log" 2>&1
  rc=$?
  set -e
  grep -E "DONE|stat::number_of_executed_units|stat::new_units_added|ERROR|SUMMARY" "$out/$h.log" || true
  if [ "$rc" != 0 ] || ls "$out/crashes/$h"/* > /dev/null 2>&1; then
    echo "$h: CRASH (exit $rc; see $out/$h.log and $out/crashes/$h)"; status=1
  fi
done
exit $status
