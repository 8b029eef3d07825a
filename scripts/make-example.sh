#!/usr/bin/env bash
# Remakes the bundled example (assets/examples/long_straight/: the photos front.png, left.png,
# back.png and the project long_straight.coif) with Coif itself: builds the reference hairstyle (reference/reference.coif: the long_straight
# template, bangs cut by a plane, wisps, perturbation) and renders it from the front, the
# subject's left and the back with orthographic cameras. Each camera shows 48 x 48 cm centred on
# (0, -10) cm of the head's view, which is the alignment the example project stores for its views:
# scale 0.075 cm per pixel (640 px), translation [-24, 14].
# Then it writes the project, with strokes traced along strands of the same hair
# (scripts/make-example-strokes.py).
# Usage: scripts/make-example.sh [BUILD_DIR]
set -euo pipefail
source "$(dirname "$0")/env.sh"
COIF="${1:-$COIF_ROOT/build}/bin/coif"
DIR="$COIF_ROOT/assets/examples/long_straight"
REF="$DIR/reference/reference.coif"
SIZE=640
STRANDS=8000
# render EYE KEY_LIGHT NAME: the key light stands above and to one side of each camera, as a
# photographer's would.
render() {
  "$COIF" render "$REF" --strands "$STRANDS" --width "$SIZE" --height "$SIZE" \
    --camera "eye $1, target 0 -10 0, ortho 24" --key-light $2 --out "$DIR/$3.png"
}
render "0 -10 200" "25 45 55" front
render "200 -10 0" "55 45 -25" left
render "0 -10 -200" "-25 45 -55" back

# The same hair the photos show (same project, seed and strand count), for tracing the strokes.
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
"$COIF" build "$REF" --strands "$STRANDS" --out "$TMP/reference.glb"
python3 "$COIF_ROOT/scripts/make-example-strokes.py" "$TMP/reference.glb" "$DIR/long_straight.coif"
"$COIF" check "$DIR/long_straight.coif"
