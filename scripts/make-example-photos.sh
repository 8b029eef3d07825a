#!/usr/bin/env bash
# Remakes the bundled example's reference photos (assets/examples/long_straight/{front,left,back}.png)
# with Coif itself: builds the reference hairstyle (reference/reference.coif: the long_straight
# template, bangs cut by a plane, wisps, perturbation) and renders it from the front, the
# subject's left and the back with orthographic cameras. Each camera shows 48 x 48 cm centred on
# (0, -10) cm of the head's view, which is the alignment the example project stores for its views:
# scale 0.075 cm per pixel (640 px), translation [-24, 14].
# Usage: scripts/make-example-photos.sh [BUILD_DIR]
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
