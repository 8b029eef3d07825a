"""Shared by the tests Blender runs (`blender -b --factory-startup --python-exit-code 1 --python
tests/blender/<test>.py -- ARGS`): argument parsing, the add-on's registration, checks that print
both sides, and an independent reader of .hair headers (struct, not the add-on's code)."""

import argparse
import os
import struct
import sys
import traceback

import bpy
import numpy as np

FAILURES = []


def args(extra=None):
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser()
    p.add_argument("--addon-dir", required=True, help="the folder holding coif_hair/")
    for name, kw in (extra or {}).items():
        p.add_argument(name, **kw)
    return p.parse_args(argv)


def register_addon(addon_dir):
    sys.path.insert(0, os.path.abspath(addon_dir))
    import coif_hair

    coif_hair.register()
    return coif_hair


def check(cond, what, *values):
    if cond:
        print(f"ok: {what}")
    else:
        detail = " ".join(repr(v) for v in values)
        print(f"FAIL: {what} {detail}")
        FAILURES.append(what)


def check_close(a, b, tol, what):
    check(abs(a - b) <= tol, f"{what}: {a!r} vs {b!r} (tol {tol})", a, b)


def clear_scene():
    for ob in list(bpy.data.objects):
        bpy.data.objects.remove(ob)


def id_counts():
    return {k: len(getattr(bpy.data, k)) for k in
            ("objects", "meshes", "curves", "hair_curves", "materials", "node_groups", "images")}


def read_hair_arrays(path):
    """(S, P, flags, counts, points file units, thickness) straight from the file's bytes."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:4] == b"HAIR", path
    S, P, flags, dseg = struct.unpack_from("<4I", data, 4)
    at = 128
    if flags & 1:
        counts = np.frombuffer(data, "<u2", S, at).astype(np.int64) + 1
        at += 2 * S
    else:
        counts = np.full(S, dseg + 1)
    pts = np.frombuffer(data, "<f4", 3 * P, at).reshape(P, 3)
    at += 12 * P
    thick = np.frombuffer(data, "<f4", P, at) if flags & 4 else np.full(P, struct.unpack_from("<f", data, 20)[0])
    return S, P, flags, counts, pts, thick


def run(main):
    try:
        main()
    except Exception:
        traceback.print_exc()
        FAILURES.append("exception")
    if FAILURES:
        print(f"{len(FAILURES)} check(s) failed: {FAILURES}")
        sys.exit(1)
    print("all checks passed")
    sys.exit(0)
