#!/usr/bin/env bash
# Remakes docs/images/app.png: the four-view app on the bundled example, under a private Xvfb,
# captured once every view has finished (the title says "ready" and stays so).
# Usage: scripts/make-app-screenshot.sh [OUT.png]   (needs build/bin/coif, Xvfb, xdotool, ImageMagick)
set -euo pipefail
source "$(dirname "$0")/env.sh"
out=${1:-$COIF_ROOT/docs/images/app.png}
work=$(mktemp -d)
trap 'kill ${app:-} ${xvfb:-} 2>/dev/null || true; rm -rf "$work"' EXIT
export XDG_RUNTIME_DIR="$work/xdg" XDG_STATE_HOME="$work/state"
mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
exec 3<> "$work/displayfd"
Xvfb -displayfd 3 -screen 0 1600x900x24 -nolisten tcp >"$work/xvfb.log" 2>&1 &
xvfb=$!
for _ in $(seq 50); do [ -s "$work/displayfd" ] && break; sleep 0.1; done
export DISPLAY=":$(head -1 "$work/displayfd")"
# From the repository root, so the status line names the example by its relative path.
(cd "$COIF_ROOT" && exec build/bin/coif open assets/examples/long_straight/long_straight.coif \
  --width 1600 --height 900) >"$work/app.log" 2>&1 &
app=$!
title() { xdotool search --name '^Coif - ' getwindowname 2>/dev/null | head -1 || true; }
# Ready for 10 s in a row: the pipeline, the 3D view and the hair over the photos are done.
steady=0
for _ in $(seq 600); do
  kill -0 $app 2>/dev/null || { cat "$work/app.log"; exit 1; }
  if title | grep -q ' - ready$'; then steady=$((steady + 1)); else steady=0; fi
  [ $steady -ge 40 ] && break
  sleep 0.25
done
[ $steady -ge 40 ] || { echo "the app never settled: $(title)"; cat "$work/app.log"; exit 1; }
import -window root "$out"
echo "wrote $out"
