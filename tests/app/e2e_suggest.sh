#!/usr/bin/env bash
# End-to-end test of suggested strokes and the photo weight (issue 13), under Xvfb with xdotool:
#   open a copy of the chin bob example (the fidelity suite's aligned photos) with every stroke
#   and surface removed, press "Suggest strokes" in the Sketch panel (front view, 20 strokes),
#   undo (they all go: saved then, the project has none) and redo (they all come back: accepted), drag the front photo's weight
#   slider, grow (G), save (Ctrl+S), screenshot, quit. Then: the saved project holds 20 front
#   strokes, all in its 10 guide surfaces, the new photo weight, the 3D view shows hair, and
#   the validation layer (on for the whole run) reported nothing (the app's exit status says so).
# Usage: e2e_suggest.sh COIF_BINARY SOURCE_DIR WORK_DIR
set -euo pipefail
coif=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work/project"
cp "$src"/assets/examples/chin_bob/*.png "$work/project/"
project="$work/project/bare.coif"
python3 - "$src/assets/examples/chin_bob/chin_bob.coif" "$project" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
for v in d["views"]:
    v["strokes"] = []
d["surfaces"] = []
json.dump(d, open(sys.argv[2], "w"), indent=2)
PY
source "$src/tests/app/xvfb_app.sh"
xvfb_start "$work"
app_start "$work/app.log" open "$project" --validation --preview-strands 1500 --width 1280 --height 800
wait_title ' - ready$' 300
wid=$(xdotool search --name '^Coif - ' | head -1)
xdotool windowactivate --sync "$wid" 2>/dev/null || xdotool windowfocus --sync "$wid" || true
sleep 1

click_anchor suggest.button
for _ in $(seq 120); do grep -q 'suggest: Front view:' "$applog" && break; sleep 0.5; done
grep 'suggest: Front view:' "$applog" | tail -1
grep -q 'suggest: Front view: 20 stroke(s) in 10 surface(s)' "$applog" ||
  { echo "no 20 suggested strokes in the front view"; cat "$applog"; exit 1; }
wait_title ' - ready$' 240
# One undo step takes every suggestion away: saved after it, the project has no stroke left.
xdotool key ctrl+z; sleep 0.5
wait_title ' - ready$' 240
xdotool key ctrl+s; sleep 1
wait_title '^Coif - bare.coif - ready$' 60
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); n=sum(len(v['strokes']) for v in d['views']); assert n == 0 and not d['surfaces'], f'{n} strokes left after one undo'" "$project"
xdotool key ctrl+shift+z; sleep 0.5
wait_title ' - ready$' 240
# The front photo's weight: a press at 3/4 of the slider's width (0..20), dragged a little, released.
r=$(anchor photo_weight.Front)
[ -n "$r" ] || { echo "no photo weight slider"; grep 'anchors:' "$applog" | tail -1; exit 1; }
read -r ax ay aw ah <<<"$r"
sx=$((ax + aw * 3 / 4)) sy=$((ay + ah / 2))
xdotool mousemove --sync "$sx" "$sy" mousedown 1; sleep 0.3
xdotool mousemove --sync $((sx + 4)) "$sy"; sleep 0.3
xdotool mousemove --sync $((sx + 8)) "$sy"; sleep 0.3
xdotool mouseup 1; sleep 0.5
wait_title ' - ready$' 240
xdotool key g; sleep 1
wait_title ' - ready$' 300
xdotool key ctrl+s; sleep 1
wait_title '^Coif - bare.coif - ready$' 60   # no "*": saved
sleep 1
import -window root "$work/screenshot.png"
xdotool key ctrl+q
status=0
wait $app || status=$?
app=
cat "$applog"
[ "$status" -eq 0 ] || { echo "coif open exited with $status (validation messages or an error)"; exit 1; }

read -r px py pw ph < <(grep 'layout:' "$applog" | tail -1 |
  sed -E 's/.*3D ([0-9]+) ([0-9]+) ([0-9]+) ([0-9]+).*/\1 \2 \3 \4/')
python3 - "$project" "$work/screenshot.png" "$px" "$py" "$pw" "$ph" "$applog" <<'PY'
import json, subprocess, sys
saved, shot, px, py, pw, ph, log = sys.argv[1:8]
px, py, pw, ph = map(int, (px, py, pw, ph))
d = json.load(open(saved))
front = next(i for i, v in enumerate(d["views"]) if v["side"] == "front")
strokes = d["views"][front]["strokes"]
assert len(strokes) == 20, f"saved project has {len(strokes)} front strokes, expected 20"
others = [len(v["strokes"]) for i, v in enumerate(d["views"]) if i != front]
assert others == [0] * len(others), f"other views got strokes: {others}"
assert len(d["surfaces"]) == 10, f"{len(d['surfaces'])} surfaces, expected 10"
used = sorted(r["stroke"] for s in d["surfaces"] for r in s["strokes"] if r["view"] == front)
assert used == list(range(20)), f"surfaces use strokes {used}: every suggestion in one"
w = d["views"][front].get("photo_weight", 1.0)
assert 10.0 <= w <= 20.0, f"front photo_weight {w}, expected the slider's 3/4 (about 15)"
raw = subprocess.run(["convert", shot, "-crop", f"{pw}x{ph}+{px}+{py}", "rgb:-"],
                     check=True, capture_output=True).stdout
n = len(raw) // 3
hair = sum(1 for i in range(0, len(raw), 3)
           if raw[i] > raw[i + 2] + 14 and raw[i] < 150 and raw[i] > 25)
print(f"3D view: {hair} of {n} pixels look like hair ({100.0 * hair / n:.1f}%); photo weight {w:.2f}")
assert hair > 0.02 * n, "the 3D view shows no hair"
print("end-to-end: suggested strokes, undo/redo, photo weight, growth, save all check out")
PY
