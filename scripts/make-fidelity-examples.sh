#!/usr/bin/env bash
# Remakes the bundled examples that come from the fidelity suite (docs/fidelity.md): for each
# style below, `coif fidelity` renders the suite's ground-truth groom from the front, the
# subject's left and the back (the photos) and traces at most 20 strokes along strands visible in
# them (the project), exactly as the suite scores it; this copies the photos and the project
# into assets/examples/<style>/ and the suite's side-by-side picture (photos above, the built
# hair below) into docs/images/examples/<style>.png for the README.
# Usage: scripts/make-fidelity-examples.sh [BUILD_DIR]
set -euo pipefail
source "$(dirname "$0")/env.sh"
COIF="${1:-$COIF_ROOT/build}/bin/coif"
STYLES="chin_bob ponytail side_swept"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
"$COIF" fidelity --grooms "${STYLES// /,}" --out "$TMP" --images "$COIF_ROOT/docs/images/examples"
for style in $STYLES; do
  dir="$COIF_ROOT/assets/examples/$style"
  mkdir -p "$dir"
  cp "$TMP/$style/front.png" "$TMP/$style/left.png" "$TMP/$style/back.png" "$TMP/$style/$style.coif" "$dir/"
  "$COIF" check "$dir/$style.coif"
done
