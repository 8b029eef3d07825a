#!/usr/bin/env bash
# The README's first command: installs what is missing, builds Coif in Release and runs the main
# job on the bundled example, writing everything under out/.
set -euo pipefail
source "$(dirname "$0")/env.sh"
bash "$COIF_ROOT/scripts/install-deps.sh"
# A fresh build folder skips the tests (this job needs only the app); one that is already set up
# keeps its setting, so running this in a developer's tree never leaves ctest with stale tests.
extra=()
[ -f "$COIF_ROOT/build/CMakeCache.txt" ] || extra=(-DCOIF_BUILD_TESTS=OFF)
bash "$COIF_ROOT/scripts/build.sh" "$COIF_ROOT/build" "${extra[@]}"

COIF="$COIF_ROOT/build/bin/coif"
EXAMPLE="$COIF_ROOT/assets/examples/long_straight/long_straight.coif"
OUT="$COIF_ROOT/out"
mkdir -p "$OUT"

"$COIF" check "$EXAMPLE"
"$COIF" head --out "$OUT/head.obj"
# The whole pipeline: photos -> orientation fields -> strokes -> guide surfaces -> volume ->
# field -> 30k strands -> styling -> glTF (with the head as its own node).
"$COIF" build "$EXAMPLE" --out "$OUT/long_straight.glb" --report "$OUT/long_straight_report.json"
# Renders on lavapipe: 512 px keeps 30k strands inside its 128 MiB fragment pool from the
# front and three-quarter views (the back view, with the most overlapping hair, needs fewer
# strands or a smaller image).
"$COIF" render "$OUT/long_straight.glb" --out "$OUT/long_straight.png" --width 512 --height 512
"$COIF" render "$OUT/long_straight.glb" --out "$OUT/long_straight_front.png" --width 512 \
  --height 512 --camera front

# The examples from the fidelity suite (assets/examples/<style>/, made by
# scripts/make-fidelity-examples.sh: photos of a ground-truth groom, strokes traced on them):
# each built to glTF and rendered with its own lights and hair colour.
for project in "$COIF_ROOT"/assets/examples/*/*.coif; do
  name=$(basename "$project" .coif)
  [ "$name" = long_straight ] && continue
  "$COIF" check "$project"
  "$COIF" build "$project" --out "$OUT/$name.glb"
  "$COIF" render "$project" --out "$OUT/${name}_three_quarter.png" --width 512 --height 512
done

echo
echo "coif: results are in $OUT:"
ls -l "$OUT"

# With a display, the bundled example opens in the four-view app as well (close it to finish).
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -z "${COIF_NO_APP:-}" ]; then
  echo "coif: opening the example in the app (COIF_NO_APP=1 skips this)"
  "$COIF" open "$EXAMPLE"
fi
