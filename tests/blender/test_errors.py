"""Files that are not Coif hair, or are damaged, are refused with an error that names the file
and says what is wrong, and the import creates nothing (no object, mesh, curve, material).
A .hair that Coif did not write imports in the frame the import options give.

blender -b --factory-startup --python-exit-code 1 --python tests/blender/test_errors.py --
    --addon-dir src/blender --hair GOOD.hair --png SOME.png --work DIR
"""

import json
import os
import shutil
import struct
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from blender_test import (args, check, clear_scene, id_counts, read_hair_arrays,  # noqa: E402
                          register_addon, run)

A = args({"--hair": {"required": True}, "--png": {"required": True}, "--work": {"required": True}})


def copy_build(name):
    """A copy of the good build (hair, sidecar, head) under a new name, for damaging one part."""
    base = os.path.join(A.work, name)
    shutil.copy(A.hair, base + ".hair")
    with open(A.hair + ".json") as f:
        side = json.load(f)
    src_head = os.path.join(os.path.dirname(A.hair), side["head"]["file"])
    side["hair"] = name + ".hair"
    side["head"]["file"] = name + ".head.ply"
    shutil.copy(src_head, base + ".head.ply")
    with open(base + ".hair.json", "w") as f:
        json.dump(side, f)
    return base


def damage(path, fn):
    with open(path, "rb") as f:
        data = bytearray(f.read())
    data = fn(data)
    with open(path, "wb") as f:
        f.write(data)


def expect_refused(path, words):
    before = id_counts()
    try:
        result = bpy.ops.import_scene.coif_hair(filepath=path)
        check(False, f"{os.path.basename(path)} refused", result)
        return
    except RuntimeError as e:
        message = str(e)
    name = os.path.basename(path)
    check(words in message, f"{name}: error says '{words}'", message)
    check(any(os.path.basename(p) in message for p in (path, path + ".json", path[:-5] + ".head.ply")),
          f"{name}: error names the file", message)
    check(id_counts() == before, f"{name}: nothing was created", before, id_counts())


def main():
    register_addon(A.addon_dir)
    clear_scene()
    os.makedirs(A.work, exist_ok=True)

    png = os.path.join(A.work, "photo.hair")
    shutil.copy(A.png, png)
    expect_refused(png, 'does not start with "HAIR"')

    txt = os.path.join(A.work, "notes.txt")
    with open(txt, "w") as f:
        f.write("not hair")
    expect_refused(txt, "not a .hair or .glb file")

    cut = copy_build("truncated")
    damage(cut + ".hair", lambda d: d[: len(d) // 2])
    expect_refused(cut + ".hair", "truncated")

    seg = copy_build("segments")
    damage(seg + ".hair", lambda d: d[:128] + struct.pack("<H", 9000) + d[130:])
    expect_refused(seg + ".hair", "the file is damaged")

    nan = copy_build("nan")
    S, P, flags, *_ = read_hair_arrays(nan + ".hair")
    at = 128 + (2 * S if flags & 1 else 0) + 12 * 5
    damage(nan + ".hair", lambda d: d[:at] + struct.pack("<f", float("nan")) + d[at + 4:])
    expect_refused(nan + ".hair", "not a finite number")

    js = copy_build("json")
    with open(js + ".hair.json", "w") as f:
        f.write("{ not json")
    expect_refused(js + ".hair", "not readable JSON")

    count = copy_build("count")
    with open(count + ".hair.json") as f:
        side = json.load(f)
    side["strand_count"] += 1
    with open(count + ".hair.json", "w") as f:
        json.dump(side, f)
    expect_refused(count + ".hair", "different builds")

    ply = copy_build("ply")
    damage(ply + ".head.ply", lambda d: d[:-100])
    expect_refused(ply + ".hair", "the file is damaged")

    # A .hair Coif did not write (no frame in its info, no sidecar): the options' frame, warnings.
    foreign = os.path.join(A.work, "foreign.hair")
    damage_src = bytearray(open(A.hair, "rb").read())
    damage_src[40:128] = b"\0" * 88
    with open(foreign, "wb") as f:
        f.write(damage_src)
    result = bpy.ops.import_scene.coif_hair(filepath=foreign, cm_per_unit=10.0, up_axis="Z")
    check(result == {"FINISHED"}, "a foreign .hair imports", result)
    ob = next(o for o in bpy.data.objects if o.type == "CURVES")
    S, P, flags, counts, pts, thick = read_hair_arrays(foreign)
    pos = np.empty(3 * P, np.float32)
    ob.data.position_data.foreach_get("vector", pos)
    # Z-up file, 10 cm a unit: coif = (x, z, -y) * 10 cm, blender = (x, -z_coif, y_coif) / 100 = file / 10.
    check(np.allclose(pos.reshape(P, 3), pts * 0.1, atol=1e-6), "a Z-up file in cm units lands unrotated")
    check(ob.data.surface is None, "no sidecar: no surface")


run(main)
