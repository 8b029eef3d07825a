#!/usr/bin/env bash
# End-to-end test of the desktop app under Xvfb, driven by xdotool (issue 7):
#   start `coif open` on a copy of the bundled example, draw two strokes in the front view with
#   the mouse, select both and connect them into a guide surface (C), grow (G), save (Ctrl+S),
#   take a screenshot, quit (Ctrl+Q). Then: the saved project holds the new strokes and the new
#   surface, the screenshot's 3D view shows hair, and the validation layer (on for the whole run)
#   reported nothing (the app's exit status says so).
# Usage: e2e_sketch_grow_save.sh COIF_BINARY SOURCE_DIR WORK_DIR
set -euo pipefail
coif=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cp -r "$src/assets/examples/long_straight" "$work/project"
project="$work/project/long_straight.coif"
log="$work/app.log"
source "$src/tests/app/xvfb_app.sh"
xvfb_start "$work"
app_start "$log" open "$project" --validation --preview-strands 1500 --width 1280 --height 800
wait_title ' - ready$' 240
wid=$(xdotool search --name '^Coif - ' | head -1)
xdotool windowactivate --sync "$wid" 2>/dev/null || xdotool windowfocus --sync "$wid" || true

# The views' rectangles, from the app's log: "layout: Front x y w h Side ... 3D x y w h".
read -r fx fy fw fh px py pw ph < <(grep 'layout:' "$log" | tail -1 |
  sed -E 's/.*Front ([0-9]+) ([0-9]+) ([0-9]+) ([0-9]+).*3D ([0-9]+) ([0-9]+) ([0-9]+) ([0-9]+).*/\1 \2 \3 \4 \5 \6 \7 \8/')
echo "front view at $fx,$fy ${fw}x$fh; 3D view at $px,$py ${pw}x$ph"

# Two strokes down the left of the hair in the front view, a hand's width apart.
x1=$((fx + fw * 30 / 100)) x2=$((fx + fw * 36 / 100))
ys=($((fy + fh * 30 / 100)) $((fy + fh * 50 / 100)) $((fy + fh * 70 / 100)))
for y in "${ys[@]}"; do click $x1 "$y"; done
xdotool key Return; sleep 0.4
for y in "${ys[@]}"; do click $x2 "$y"; done
xdotool key Return; sleep 0.4
# Select both (a click on a control point selects its stroke, Shift adds), connect, grow.
click $x1 "${ys[1]}"
xdotool keydown shift; click $x2 "${ys[1]}"; xdotool keyup shift
xdotool key c; sleep 0.5
xdotool key g; sleep 1
wait_title ' - ready$' 240
xdotool key ctrl+s; sleep 1
wait_title '^Coif - long_straight.coif - ready$' 60   # no "*": saved
import -window root "$work/screenshot.png"
xdotool key ctrl+q
status=0
wait $app || status=$?
app=
cat "$log"
[ "$status" -eq 0 ] || { echo "coif open exited with $status (validation messages or an error)"; exit 1; }

python3 - "$src/assets/examples/long_straight/long_straight.coif" "$project" "$work/screenshot.png" \
  "$px" "$py" "$pw" "$ph" "$log" <<'PY'
import json, re, subprocess, sys
orig, saved, shot, px, py, pw, ph, log = sys.argv[1:9]
px, py, pw, ph = map(int, (px, py, pw, ph))
a, b = json.load(open(orig)), json.load(open(saved))
front = lambda d: next(v for v in d["views"] if v["side"] == "front")
na, nb = len(front(a)["strokes"]), len(front(b)["strokes"])
assert nb == na + 2, f"saved project has {nb} front strokes, expected {na} + 2"
assert len(b["surfaces"]) == len(a["surfaces"]) + 1, "the new guide surface is not in the saved project"
new = b["surfaces"][-1]["strokes"]
assert sorted(s["stroke"] for s in new) == [na, na + 1], f"the new surface joins {new}"
# Hair in the 3D view: dark, warm pixels (the hair colour), unlike the grey background and the
# light skin. Read the crop as raw RGB through ImageMagick.
raw = subprocess.run(["convert", shot, "-crop", f"{pw}x{ph}+{px}+{py}", "rgb:-"],
                     check=True, capture_output=True).stdout
n = len(raw) // 3
hair = sum(1 for i in range(0, len(raw), 3)
           if raw[i] > raw[i + 2] + 14 and raw[i] < 150 and raw[i] > 25)
print(f"3D view: {hair} of {n} pixels look like hair ({100.0 * hair / n:.1f}%)")
# The 3D view frames the whole bust with 1500 preview strands: the hair is a few percent of
# the view (1.8% measured); without hair the background and skin give almost none.
assert hair > 0.008 * n, "the 3D view shows no hair"
print("end-to-end: strokes, surface, growth, save and screenshot all check out")
PY
