#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz) with clang, ASan and UBSan in build-fuzz, then runs
# each for SECONDS (default 60) on 1 core, one after the other, at the lowest CPU priority.
# Seeds: tests/fuzz/seeds/<reader> (small valid files) and the bad-input corpus
# (tests/hardening/corpus), plus tests/fuzz/corpus/<harness> (earlier sessions' corpora,
# minimized). New inputs go to build-fuzz/corpus/<harness>, crashes to
# build-fuzz/crashes/<harness>. Every run appends a row to tests/fuzz/runs.tsv (the ledger of
# fuzzing time across sessions; `scripts/fuzz.sh --totals` sums it). Exits non-zero when a
# harness crashed.
#   scripts/fuzz.sh [SECONDS] [HARNESS...]      (default: every harness)
#   scripts/fuzz.sh --totals
# FUZZ_NO_BUILD=1 skips the build (the binaries in build-fuzz are run as they are).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$root/build-fuzz
corpus=$root/tests/hardening/corpus
ledger=$root/tests/fuzz/runs.tsv
all=(fuzz_project fuzz_cy_hair fuzz_usc_data fuzz_gltf fuzz_photo fuzz_field fuzz_template fuzz_head)

if [ "${1:-}" = "--totals" ]; then
  printf "%-14s %6s %9s %14s %7s\n" harness runs seconds executions crashes
  awk -F'\t' 'NR > 1 && $1 !~ /^#/ { s[$2] += $3; e[$2] += $4; c[$2] += $6; n[$2]++ }
    END { for (h in s) printf "%-14s %6d %9d %14d %7d\n", h, n[h], s[h], e[h], c[h] }' "$ledger" |
    sort
  exit 0
fi
seconds=${1:-60}
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -eq 0 ] && harnesses=("${all[@]}")

if [ "${FUZZ_NO_BUILD:-0}" != 1 ]; then
  mkdir -p "$out"
  if [ ! -f "$out/CMakeCache.txt" ]; then
    CC=clang CXX=clang++ cmake -S "$root" -B "$out" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCOIF_FUZZ=ON -DCOIF_BUILD_TESTS=OFF -DCOIF_BUILD_BENCH=OFF > "$out/configure.log" 2>&1 ||
      { cat "$out/configure.log"; exit 2; }
  fi
  nice -n 19 cmake --build "$out" --target "${harnesses[@]}" -j"${JOBS:-2}"
fi

# harness -> seed folders under the bad-input corpus (tests/fuzz/seeds/<reader> is added below)
declare -A seeds=(
  [fuzz_project]="project check" [fuzz_cy_hair]="hair" [fuzz_usc_data]="data"
  [fuzz_gltf]="gltf" [fuzz_photo]="photo" [fuzz_field]="field" [fuzz_template]="template"
  [fuzz_head]="head"
)
status=0
for h in "${harnesses[@]}"; do
  mkdir -p "$out/corpus/$h" "$out/crashes/$h"
  reader=${h#fuzz_}
  dirs=()
  for s in ${seeds[$h]}; do dirs+=("$corpus/$s"); done
  [ -d "$root/tests/fuzz/seeds/$reader" ] && dirs+=("$root/tests/fuzz/seeds/$reader")
  # What earlier sessions found, minimized (-merge=1) and kept where small.
  [ -d "$root/tests/fuzz/corpus/$h" ] && dirs+=("$root/tests/fuzz/corpus/$h")
  echo "== $h: $seconds s"
  # slow-unit-* files are libFuzzer's notes on slow inputs, not findings.
  findings() { ls "$out/crashes/$h" | grep -c -E '^(crash|leak|oom|timeout)-' || true; }
  crashes_before=$(findings)
  # -rss_limit_mb: a reader that allocates what a hostile header declares is a finding too.
  started=$SECONDS
  set +e
  # fast_unwind_on_malloc=0: the system libraries have no frame pointers, and the leak
  # suppressions (scripts/lsan.supp) name their frames.
  ASAN_OPTIONS=detect_leaks=1:fast_unwind_on_malloc=0 UBSAN_OPTIONS=print_stacktrace=1 \
    LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0" \
    nice -n 19 "$out/tests/fuzz/$h" -max_total_time="$seconds" -rss_limit_mb=2048 \
    -max_len=1048576 -timeout=20 -print_final_stats=1 -artifact_prefix="$out/crashes/$h/" \
    "$out/corpus/$h" "${dirs[@]}" > "$out/$h.log" 2>&1
  rc=$?
  set -e
  grep -E "^Done|stat::number_of_executed_units|stat::new_units_added|ERROR|SUMMARY" "$out/$h.log" || true
  crashes=$(( $(findings) - crashes_before ))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/$h.log" | tail -1)
  ran=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$out/$h.log" | tail -1)
  # A crashed run prints no "Done": its wall time counts instead.
  [ -z "$ran" ] && ran=$((SECONDS - started))
  if [ "$rc" != 0 ] || [ "$crashes" -gt 0 ]; then
    echo "$h: CRASH (exit $rc; see $out/$h.log and $out/crashes/$h)"; status=1
    [ "$crashes" -gt 0 ] || crashes=1
  fi
  # date  harness  seconds  executions  corpus_size  crashes  commit
  size=$(ls "$out/corpus/$h" | wc -l)
  [ -f "$ledger" ] || printf 'date\tharness\tseconds\texecutions\tcorpus\tcrashes\tcommit\n' > "$ledger"
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$(date -u +%FT%TZ)" "$h" "${ran:-$seconds}" \
    "${execs:-0}" "$size" "$crashes" "$(git -C "$root" rev-parse --short HEAD)" >> "$ledger"
done
exit $status
