#!/usr/bin/env bash
# Benchmarks of the desktop app on lavapipe under Xvfb (issue 7), run by hand:
#   1. start to the first shaded 3D frame (window, Vulkan, the whole pipeline, the first render);
#   2. from releasing the mouse after a stroke edit to the updated full-quality 3D view, at
#      64^3 cells (the example with 0.69 cm cells) and 10k strands, over EDITS edits: median.
# Usage: tests/bench/app/app_bench.sh [COIF_BINARY] [EDITS]
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
coif=${1:-$root/build/bin/coif} edits=${2:-7}
work=$(mktemp -d)
trap 'kill ${app:-} ${xvfb:-} 2>/dev/null || true; rm -rf "$work"' EXIT
cp -r "$root/assets/examples/long_straight" "$work/p"
python3 - "$work/p/long_straight.coif" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); d["volume"]["cell_size"] = 0.69
json.dump(d, open(sys.argv[1], "w"), indent=2)
PY
export XDG_RUNTIME_DIR="$work/xdg" XDG_STATE_HOME="$work/state" OMP_WAIT_POLICY=passive
mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
export VK_ICD_FILENAMES=${VK_ICD_FILENAMES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json}
exec 3<> "$work/displayfd"
Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp >/dev/null 2>&1 & xvfb=$!
for _ in $(seq 50); do [ -s "$work/displayfd" ] && break; sleep 0.1; done
export DISPLAY=":$(head -1 "$work/displayfd")"
log="$work/app.log"
"$coif" open "$work/p/long_straight.coif" --preview-strands 10000 --width 1280 --height 800 >"$log" 2>&1 & app=$!
ready() {
  for _ in $(seq 1200); do
    xdotool search --name '^Coif - ' getwindowname 2>/dev/null | grep -q ' - ready$' && return 0
    sleep 0.1
  done
  echo "timed out"; cat "$log"; exit 1
}
ready
read -r fx fy fw fh < <(grep 'layout:' "$log" | tail -1 | sed -E 's/.*Front ([0-9]+) ([0-9]+) ([0-9]+) ([0-9]+).*/\1 \2 \3 \4/')
x=$((fx + fw * 30 / 100))
for i in $(seq 0 "$edits"); do   # the first click only starts a stroke (no edit yet)
  xdotool mousemove --sync $x $((fy + fh * (25 + 6 * i) / 100)) click 1
  sleep 0.5; ready; sleep 0.5; ready
done
grep -E 'first 3D frame|stroke edit to updated' "$log"
python3 - "$log" <<'PY'
import re, statistics, sys
t = open(sys.argv[1]).read()
first = re.findall(r"first 3D frame (\d+) ms", t)
lat = [float(v) for v in re.findall(r"stroke edit to updated 3D view: (\d+) ms at full", t)]
pre = [float(v) for v in re.findall(r"(\d+) ms to the first preview", t)]
cells = "64^3 cells (0.69 cm)"
print(f"start to first 3D frame: {first[0]} ms")
print(f"stroke edit to updated 3D view, {cells}, 10k strands: median {statistics.median(lat):.0f} ms "
      f"over {len(lat)} edits (min {min(lat):.0f}, max {max(lat):.0f}); first preview frame: median "
      f"{statistics.median(pre):.0f} ms")
PY
