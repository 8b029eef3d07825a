#!/usr/bin/env bash
# Benchmarks of the desktop app on lavapipe under Xvfb (issues 7 and 15), run by hand:
#   1. start to the first shaded 3D frame (window, Vulkan, the whole pipeline, the first frame,
#      which the preview pass draws) and to the first full-quality frame;
#   2. from releasing the mouse after a stroke edit to the first preview frame and to the
#      full-quality 3D view that show it, at 64^3 cells (the example with 0.69 cm cells) and 10k
#      strands, over EDITS edits: medians, with the pipeline update's own time;
#   3. orbiting the 3D view (middle-button drags of DRAGS x 12 steps): preview frames per second
#      while the camera moves, the hair redrawn at each new camera;
#   4. a styling parameter change (issue 14 item 7): the example's first step's cut feather typed
#      in the step editor and committed with Enter, EDITS times, to the first preview frame that
#      shows it (the pipeline re-runs styling only): median.
# Usage: tests/bench/app/app_bench.sh [COIF_BINARY] [EDITS] [DRAGS]
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
coif=${1:-$root/build/bin/coif} edits=${2:-7} drags=${3:-3}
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
read -r px py pw ph < <(grep 'layout:' "$log" | tail -1 | sed -E 's/.*3D ([0-9]+) ([0-9]+) ([0-9]+) ([0-9]+).*/\1 \2 \3 \4/')
cx=$((px + pw / 2)); cy=$((py + ph / 2))
for d in $(seq 1 "$drags"); do   # orbit: middle-button drags across the 3D view
  xdotool mousemove --sync $((cx - 100)) $cy mousedown 2
  for i in $(seq 1 12); do xdotool mousemove --sync $((cx - 100 + 16 * i)) $((cy + 2 * d)); sleep 0.05; done
  xdotool mouseup 2
  sleep 0.5; ready
done
anchor() {  # the centre of a panel widget the app logged ("anchors: NAME x y w h ...")
  grep 'anchors:' "$log" | tail -1 | grep -oE " $1 -?[0-9]+ -?[0-9]+ [0-9]+ [0-9]+" | head -1 |
    awk '{print int($2 + $4 / 2), int($3 + $5 / 2)}'
}
# Keys are held across frames: Dear ImGui 1.86 samples key state once a frame.
hold() { xdotool keydown "$1"; sleep 0.6; xdotool keyup "$1"; sleep 0.3; }
read -r ax ay < <(anchor tool.Select); xdotool mousemove --sync "$ax" "$ay" click 1; sleep 3
read -r ax ay < <(anchor step1); xdotool mousemove --sync "$ax" "$ay" click 1; sleep 3
for i in $(seq 1 "$edits"); do
  read -r ax ay < <(anchor step1.feather)
  xdotool mousemove --sync "$ax" "$ay" click 1; sleep 1
  xdotool keydown ctrl; hold a; xdotool keyup ctrl; xdotool type --delay 150 "1.$i"; hold Return
  sleep 0.5; ready; sleep 0.5; ready
done
grep -E 'first 3D frame|first full-quality|stroke edit to|styling parameter change to|camera move' "$log"
python3 - "$log" <<'PY'
import re, statistics, sys
t = open(sys.argv[1]).read()
first = re.findall(r"first 3D frame (\d+) ms", t)
first_full = re.findall(r"first full-quality 3D frame (\d+) ms", t)
fps = [float(v) for v in re.findall(r"camera move: \d+ preview frames in [0-9.]+ s \(([0-9.]+) per second", t)]
render_ms = [float(v) for v in re.findall(r"per second, (\d+) ms each to render", t)]
lat = [float(v) for v in re.findall(r"stroke edit to updated 3D view: (\d+) ms at full", t)]
pre = [float(v) for v in re.findall(r"stroke edit to the first preview frame: (\d+) ms", t)]
upd = [float(v) for v in re.findall(r"stroke edit to the first preview frame: \d+ ms \(\d+ strands; the pipeline update took (\d+) ms", t)]
sty = [float(v) for v in re.findall(r"styling parameter change to the first preview frame: (\d+) ms", t)]
sty_upd = [float(v) for v in re.findall(r"styling parameter change to the first preview frame: \d+ ms \(\d+ strands; the pipeline update took (\d+) ms", t)]
med = lambda v: f"{statistics.median(v):.0f}" if v else "-"
cells = "64^3 cells (0.69 cm)"
print(f"start to first 3D frame (preview): {first[0]} ms; to the first full-quality frame: "
      f"{first_full[0] if first_full else '-'} ms")
print(f"stroke edit, {cells}, 10k strands: to the first preview frame median {med(pre)} ms over "
      f"{len(pre)} edits (min {min(pre, default=0):.0f}, max {max(pre, default=0):.0f}; of it the pipeline "
      f"update median {med(upd)} ms); to the full-quality view median {med(lat)} ms over {len(lat)} edits")
print(f"styling parameter change, 10k strands: to the first preview frame median {med(sty)} ms over "
      f"{len(sty)} changes (min {min(sty, default=0):.0f}, max {max(sty, default=0):.0f}; of it the pipeline "
      f"update median {med(sty_upd)} ms; target <= 500 ms)")
if fps:
    print(f"orbit: median {statistics.median(fps):.1f} preview frames per second over {len(fps)} drags "
          f"(each {statistics.median(render_ms):.0f} ms to render, median)")
PY
