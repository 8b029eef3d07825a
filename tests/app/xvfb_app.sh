# Sourced by the app's end-to-end tests: a private X server, the app started on a project, and
# helpers to wait for its title, read the rectangles it logs and drive it with xdotool.
#   xvfb_start WORK                      private Xvfb on a free display, DISPLAY exported
#   app_start LOG ARGS...                coif ARGS... in the background (pid in $app)
#   wait_title REGEX SECONDS             until the window title matches (the app logs on failure)
#   anchor NAME                          "x y w h" of a panel widget from the last "anchors:" line
#   click X Y / click_anchor NAME        a left click (the anchor's centre)
xvfb_start() {
  local work=$1
  export XDG_RUNTIME_DIR="$work/xdg" XDG_STATE_HOME="$work/state"
  mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
  export VK_ICD_FILENAMES=${VK_ICD_FILENAMES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json}
  export OMP_WAIT_POLICY=passive
  exec 3<> "$work/displayfd"
  Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp >"$work/xvfb.log" 2>&1 &
  xvfb=$!
  trap 'kill $xvfb 2>/dev/null || true; [ -n "${app:-}" ] && kill $app 2>/dev/null || true' EXIT
  for _ in $(seq 50); do [ -s "$work/displayfd" ] && break; sleep 0.1; done
  export DISPLAY=":$(head -1 "$work/displayfd")"
}

app_start() {
  applog=$1; shift
  "$coif" "$@" >"$applog" 2>&1 &
  app=$!
}

title() { xdotool search --name '^Coif - ' getwindowname 2>/dev/null | head -1 || true; }

wait_title() {
  for _ in $(seq $(($2 * 4))); do
    if title | grep -Eq "$1"; then return 0; fi
    kill -0 $app 2>/dev/null || { echo "the app exited early:"; cat "$applog"; exit 1; }
    sleep 0.25
  done
  echo "timed out waiting for the title to match '$1' (now: '$(title)')"; cat "$applog"; exit 1
}

anchor() {
  local line
  line=$(grep 'anchors:' "$applog" | tail -1)
  echo "$line" | { grep -oE " $1 -?[0-9]+ -?[0-9]+ [0-9]+ [0-9]+" || true; } | head -1 | awk '{print $2, $3, $4, $5}'
}

click() { xdotool mousemove --sync "$1" "$2" click 1; sleep 0.4; }

click_anchor() {
  local r
  for _ in $(seq 20); do r=$(anchor "$1"); [ -n "$r" ] && break; sleep 0.25; done
  [ -n "$r" ] || { echo "no widget '$1' in the app's log"; grep 'anchors:' "$applog" | tail -1; exit 1; }
  read -r ax ay aw ah <<<"$r"
  click $((ax + aw / 2)) $((ay + ah / 2))
}

# mark; ...; wait_log REGEX SECONDS: until a line logged after the mark matches (the app's frames
# are slow on a loaded CPU, so each step waits for its own evidence, not for a fixed time).
mark() { log_mark=$(wc -l <"$applog"); }
wait_log() {
  for _ in $(seq $(($2 * 4))); do
    if tail -n +$((log_mark + 1)) "$applog" | grep -Eq "$1"; then return 0; fi
    kill -0 $app 2>/dev/null || { echo "the app exited early:"; cat "$applog"; exit 1; }
    sleep 0.25
  done
  import -window root "$(dirname "$applog")/timeout.png" 2>/dev/null || true
  echo "timed out waiting for the log to say '$1' (screen: timeout.png)"; grep -v anchors: "$applog" | tail -20; exit 1
}
