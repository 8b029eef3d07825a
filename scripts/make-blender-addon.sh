#!/usr/bin/env bash
# Packs the Blender add-on (src/blender/coif_hair) into a zip that Blender installs with
# Edit > Preferences > Add-ons > Install... : one top-level folder coif_hair/ holding the .py files.
# Usage: scripts/make-blender-addon.sh [OUT.zip]   (default: build/coif_hair.zip)
# The zip is reproducible: files in sorted order with a fixed timestamp, so the same sources give
# the same bytes.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/build/coif_hair.zip}"
mkdir -p "$(dirname "$out")"
python3 - "$root/src/blender/coif_hair" "$out" <<'PY'
import os, sys, zipfile
src, out = sys.argv[1], sys.argv[2]
files = sorted(f for f in os.listdir(src) if f.endswith(".py"))
if "__init__.py" not in files:
    sys.exit(f"make-blender-addon: {src} has no __init__.py")
tmp = out + ".tmp"
with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
    for f in files:
        info = zipfile.ZipInfo("coif_hair/" + f, date_time=(1980, 1, 1, 0, 0, 0))
        info.compress_type = zipfile.ZIP_DEFLATED
        info.external_attr = 0o644 << 16
        with open(os.path.join(src, f), "rb") as fh:
            z.writestr(info, fh.read())
os.replace(tmp, out)
print(f"make-blender-addon: wrote {out} ({len(files)} files)")
PY
