#!/usr/bin/env bash
# End-to-end test of styling with the mouse (issue 14 item 6), under Xvfb with xdotool:
#   open a copy of the bundled example, take the Select tool, lasso the fringe in the front view,
#   add a Cut step, set its length to 12 cm in the step editor (typed, Enter), add a Wisps step
#   to the same selection, undo and redo, save, screenshot, quit. Then: the saved project holds
#   both new steps with the lasso's selection and their parameters, the fringe in the 3D view is
#   shorter than in the screenshot before, and the validation layer (on for the whole run)
#   reported nothing (the app's exit status says so).
# Usage: e2e_style_fringe.sh COIF_BINARY SOURCE_DIR WORK_DIR
set -euo pipefail
coif=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cp -r "$src/assets/examples/long_straight" "$work/project"
project="$work/project/long_straight.coif"
source "$src/tests/app/xvfb_app.sh"
xvfb_start "$work"
app_start "$work/app.log" open "$project" --validation --preview-strands 3000 --width 1280 --height 800
wait_title ' - ready$' 300
wid=$(xdotool search --name '^Coif - ' | head -1)
xdotool windowactivate --sync "$wid" 2>/dev/null || xdotool windowfocus --sync "$wid" || true
# Compare full-quality frames with full-quality frames (a preview of 1-px lines shows far fewer
# hair pixels than the shaded frame): wait for the first one before the "before" screenshot.
log_mark=0
wait_log 'first full-quality 3D frame' 300
sleep 1
import -window root "$work/before.png"

# The front view's framing: head-view cm -> screen pixels.
read -r fx fy fw fh < <(grep 'layout:' "$applog" | tail -1 |
  sed -E 's/.*Front ([0-9]+) ([0-9]+) ([0-9]+) ([0-9]+).*/\1 \2 \3 \4/')
read -r cu cv ppcm < <(grep 'view2d: Front' "$applog" | tail -1 |
  sed -E 's/.*center (-?[0-9.]+) (-?[0-9.]+) cm, ([0-9.]+) px\/cm.*/\1 \2 \3/')
to_px() {  # u v (cm) -> x y (window px)
  python3 -c "import sys; u,v=float(sys.argv[1]),float(sys.argv[2]); print(round($fx+$fw/2+$ppcm*(u-$cu)), round($fy+$fh/2-$ppcm*(v-$cv)))" "$1" "$2"
}
echo "front view at $fx,$fy ${fw}x$fh, centre ($cu, $cv) cm, $ppcm px/cm"

mark; click_anchor tool.Select
# The lasso: around the fringe over the forehead (head cm, the subject's right to left).
lasso=("-8 15" "8 15" "8 3" "-8 3")
read -r x y < <(to_px ${lasso[0]})
xdotool mousemove --sync "$x" "$y" mousedown 1
sleep 0.3
for k in 1 2 3 0; do   # each corner held until a frame has seen it (frames are slow here)
  read -r x y < <(to_px ${lasso[$k]})
  xdotool mousemove --sync "$x" "$y"; sleep 0.6
done
xdotool mouseup 1
wait_log 'selection: [1-9][0-9]* strands' 30

mark; click_anchor add.cut
wait_log 'added .*Cut acting on' 30
wait_title ' - ready$' 120
n=$(python3 -c "import json; print(len(json.load(open('$project'))['styling']) + 1)")
mark; click_anchor "step$n.length"
# Keys held across frames: Dear ImGui 1.86 samples key state once a frame, so a press and
# release between two (slow) frames would be lost to the text field.
hold() { xdotool keydown "$1"; sleep 0.6; xdotool keyup "$1"; sleep 0.3; }
sleep 1; xdotool keydown ctrl; hold a; xdotool keyup ctrl
xdotool type --delay 150 "12"; sleep 0.3; hold Return
wait_log ': length = 12' 90
wait_title ' - ready$' 120
mark; click_anchor add.wisps
wait_log 'added .*Wisps acting on' 30
wait_title ' - ready$' 120
mark; xdotool key ctrl+z
wait_log 'undid: ' 30
wait_title ' - ready$' 120
mark; xdotool key ctrl+shift+z
wait_log 'redid: ' 30
wait_title ' - ready$' 120
# Select nothing (Alt+A over the front view), so the screenshot shows the hair, not the highlight.
read -r x y < <(to_px 0 -20)
mark; xdotool mousemove --sync "$x" "$y"; sleep 0.3; xdotool key alt+a
wait_log 'selection: 0 strands' 30
mark; xdotool key ctrl+s
wait_log 'saved ' 30
wait_title '^Coif - long_straight.coif - ready$' 60   # no "*": saved
# The full-quality frame of the last state (it renders in about 4-7 s on lavapipe, 2 cores).
sleep 20
import -window root "$work/after.png"
xdotool key ctrl+q
status=0
wait $app || status=$?
app=
cat "$applog"
[ "$status" -eq 0 ] || { echo "coif open exited with $status (validation messages or an error)"; exit 1; }

read -r px py pw ph < <(grep 'layout:' "$applog" | tail -1 |
  sed -E 's/.*3D ([0-9]+) ([0-9]+) ([0-9]+) ([0-9]+).*/\1 \2 \3 \4/')
python3 - "$src/assets/examples/long_straight/long_straight.coif" "$project" "$work" "$px" "$py" "$pw" "$ph" "$applog" <<'PY'
import json, subprocess, sys
orig, saved, work, px, py, pw, ph, log = sys.argv[1:9]
px, py, pw, ph = map(int, (px, py, pw, ph))
a, b = json.load(open(orig)), json.load(open(saved))
n = len(a["styling"])
assert len(b["styling"]) == n + 2, f"saved project has {len(b['styling'])} steps, expected {n} + 2"
cut, wisps = b["styling"][n], b["styling"][n + 1]
assert cut["tool"] == "cut" and wisps["tool"] == "wisps", (cut["tool"], wisps["tool"])
assert cut["params"]["length"] == 12, f"cut length {cut['params']['length']}"
assert cut["selection"] == wisps["selection"], "the two steps act on different selections"
sel = cut["selection"]
assert sel["kind"] in ("screen_lasso", "strands"), sel["kind"]
count = len(sel["strands"]) if sel["kind"] == "strands" else None
print(f"both steps act on a {sel['kind']} selection" + (f" of {count} strands" if count else ""))
assert "k" in wisps["params"] and "strength" in wisps["params"], f"wisps params {wisps['params']}"
same = lambda x, y: (x["tool"], x["params"], x.get("seed")) == (y["tool"], y["params"], y.get("seed"))
assert all(same(x, y) for x, y in zip(a["styling"], b["styling"])), "the example's own steps changed"
assert "validation layer: 0 message(s)" in open(log).read(), "validation messages during the run"

def hair_rows(shot):
    """Per row of the 3D view, the count of pixels that look like hair (dark and warm)."""
    raw = subprocess.run(["convert", shot, "-crop", f"{pw}x{ph}+{px}+{py}", "rgb:-"],
                         check=True, capture_output=True).stdout
    rows = []
    for y in range(ph):
        r = raw[3 * pw * y: 3 * pw * (y + 1)]
        rows.append(sum(1 for i in range(0, len(r), 3) if r[i] > r[i + 2] + 14 and 25 < r[i] < 150))
    return rows
before, after = hair_rows(f"{work}/before.png"), hair_rows(f"{work}/after.png")
tb, ta = sum(before), sum(after)
print(f"3D view hair pixels: before {tb}, after {ta}")
assert ta > 0.3 * tb, "the hair is gone from the 3D view"
assert ta < 0.97 * tb, "the cut did not shorten any hair in the 3D view"
# Where the hair is cut: the lower rows lose hair, the top (roots, crown) keeps it.
third = ph // 3
top_b, top_a = sum(before[:third]), sum(after[:third])
low_b, low_a = sum(before[third:]), sum(after[third:])
print(f"top third {top_b} -> {top_a}, lower two thirds {low_b} -> {low_a}")
assert low_b - low_a > top_b - top_a, "the hair was not shortened from its ends"
print("end-to-end: lasso, cut 12 cm, wisps, undo/redo, save and the shorter hair all check out")
PY
