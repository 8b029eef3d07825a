#!/usr/bin/env bash
# End-to-end test of the hair-mask brush under Xvfb, driven by xdotool (issue 12, item 4):
#   start `coif open` on a copy of the bundled example, pick the Mask tool in the panel, paint one
#   stroke over the front photo (add), one with Shift held (remove), undo the second (Ctrl+Z),
#   grow the brush with ] and paint a third; take a screenshot with the cursor over the view (the
#   overlay and the brush circle), save (Ctrl+S), quit (Ctrl+Q). Then: the saved project's front
#   view holds exactly the two add strokes, in order, with the radii the brush had, their points
#   inside the photo and spread along the drag; the screenshot shows the green overlay in the
#   front view; and the validation layer (on for the whole run) reported nothing.
# Usage: e2e_mask_brush.sh COIF_BINARY SOURCE_DIR WORK_DIR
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

# Where the front view and the Mask tool's radio button are, from the app's log.
read -r fx fy fw fh < <(grep 'layout:' "$log" | tail -1 |
  sed -E 's/.*Front ([0-9]+) ([0-9]+) ([0-9]+) ([0-9]+).*/\1 \2 \3 \4/')
read -r sx sy sw sh < <(grep 'layout:' "$log" | tail -1 |
  sed -E 's/.*Side ([0-9]+) ([0-9]+) ([0-9]+) ([0-9]+).*/\1 \2 \3 \4/')
read -r mx my mw mh < <(grep 'tool buttons:' "$log" | tail -1 |
  sed -E 's/.*Mask ([0-9]+) ([0-9]+) ([0-9]+) ([0-9]+).*/\1 \2 \3 \4/')
echo "front view at $fx,$fy ${fw}x$fh; Mask button at $mx,$my"
# Press and release in separate frames: Dear ImGui samples the button once a frame.
xdotool mousemove --sync $((mx + mh / 2)) $((my + mh / 2)) mousedown 1; sleep 0.3; xdotool mouseup 1; sleep 0.5

# A drag across the view at height y (percent of the view), from x0 to x1 percent, in steps.
drag() {  # drag Y X0 X1 [modifier]
  local y=$((fy + fh * $1 / 100)) x
  [ -n "${4:-}" ] && xdotool keydown "$4"
  xdotool mousemove --sync $((fx + fw * $2 / 100)) "$y"; sleep 0.2
  xdotool mousedown 1; sleep 0.2
  for p in $(seq "$2" 2 "$3"); do
    x=$((fx + fw * p / 100))
    xdotool mousemove --sync "$x" $((y + (p % 6) - 3)); sleep 0.06
  done
  xdotool mouseup 1; sleep 0.4
  [ -n "${4:-}" ] && xdotool keyup "$4"
  sleep 0.3
}
# The front view before any paint, the cursor away from it (no brush circle).
away() { xdotool mousemove --sync $((sx + sw / 2)) $((sy + sh / 2)); sleep 1; }
away
import -window root "$work/before.png"
drag 40 30 60            # add, the default radius
drag 55 35 65 shift      # remove
xdotool key ctrl+z; sleep 0.5
xdotool key bracketright; sleep 0.3
drag 63 38 58            # add, radius x1.25 (over the neck, outside the hair's mask)
# The cursor over the view: the brush circle (for a person to look at).
xdotool mousemove --sync $((fx + fw / 2)) $((fy + fh / 2)); sleep 1
import -window root "$work/brush.png"
away
import -window root "$work/after.png"
wait_title ' - ready$' 240
xdotool key ctrl+s; sleep 1
wait_title '^Coif - long_straight.coif - ready$' 60   # no "*": saved
xdotool key ctrl+q
status=0
wait $app || status=$?
app=
cat "$log"
[ "$status" -eq 0 ] || { echo "coif open exited with $status (validation messages or an error)"; exit 1; }

python3 - "$project" "$work/before.png" "$work/after.png" "$fx" "$fy" "$fw" "$fh" <<'PY'
import json, subprocess, sys
saved, before, after = sys.argv[1:4]
fx, fy, fw, fh = map(int, sys.argv[4:8])
b = json.load(open(saved))
front = next(v for v in b["views"] if v["side"] == "front")
edits = front.get("mask", {}).get("edits", [])
print("front mask edits:", [(e["mode"], e["radius"], len(e["points"])) for e in edits])
assert len(edits) == 2, f"expected the two add strokes (the remove was undone), found {len(edits)}"
assert [e.get("mode", "add") for e in edits] == ["add", "add"], edits
r0, r1 = edits[0]["radius"], edits[1]["radius"]
assert abs(r1 - 1.25 * r0) < 1e-9, f"] should grow the brush by 1.25: {r0} -> {r1}"
for e in edits:
    xs = [p[0] for p in e["points"]]
    ys = [p[1] for p in e["points"]]
    assert len(e["points"]) >= 3, f"a drag of many moves recorded only {len(e['points'])} points"
    # The example's photos are 640 px; a drag across 30% of the view spans well over 50 px.
    assert all(0 <= x < 640 and 0 <= y < 640 for x, y in zip(xs, ys)), "points outside the photo"
    assert max(xs) - min(xs) > 50 and max(ys) - min(ys) < 40, f"the stroke does not follow the drag: {e['points']}"
assert edits[0]["points"][0][1] < edits[1]["points"][0][1], "strokes out of order"

# The overlay, before against after, in a band along each drag (5 px either side of its row,
# inside its x range: the views frame head and shoulders at about 8 px/cm, where the default
# brush of 15 photo px is about 7 screen px in radius and the drag wobbles 3 px): painted bands turn green, the undone remove stroke leaves no red.
def crop(path):
    raw = subprocess.run(["convert", path, "-crop", f"{fw}x{fh}+{fx}+{fy}", "rgb:-"],
                         check=True, capture_output=True).stdout
    return lambda x, y: raw[3 * (y * fw + x): 3 * (y * fw + x) + 3]
pb, pa = crop(before), crop(after)
def band(ypct, x0pct, x1pct):
    y = fh * ypct // 100
    return [(x, yy) for yy in range(y - 5, y + 6) for x in range(fw * x0pct // 100 + 10, fw * x1pct // 100 - 10)]
def fraction(px, test):
    return sum(1 for x, y in px if test(pb(x, y), pa(x, y))) / len(px)
# The tints (add (70, 220, 110), remove (235, 70, 60), 45% over the photo) raise g - r, or r - g,
# by 0.45 (150 - (g - r)) and 0.45 (165 - (r - g)): over 40 on anything not already that colour,
# while the hair over the photo (brown, re-grown after the edit) moves them far less.
greener = lambda o, n: (n[1] - n[0]) - (o[1] - o[0]) > 40
redder = lambda o, n: (n[0] - n[1]) - (o[0] - o[1]) > 40
g1, g3 = fraction(band(40, 30, 60), greener), fraction(band(63, 38, 58), greener)
r2, g2 = fraction(band(55, 35, 65), redder), fraction(band(55, 35, 65), greener)
print(f"overlay: stroke 1 band {100 * g1:.0f}% greener, stroke 3 {100 * g3:.0f}%; "
      f"undone stroke 2 band {100 * r2:.0f}% redder, {100 * g2:.0f}% greener")
assert g1 > 0.8 and g3 > 0.8, "the painted strokes are not drawn over the photo"
assert r2 < 0.05 and g2 < 0.1, "the undone stroke is still drawn"
print("end-to-end: the mask brush's strokes, undo, radius, overlay and save all check out")
PY
