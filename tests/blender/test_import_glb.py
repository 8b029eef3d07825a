"""A Coif .glb imports as the same hair as the same build's .hair: every strand and point at the
same place (glTF is metres, +y up), the same radii, and the head as the surface (glTF has no
scalp uv, so no uv map). The fixture builds the example to both files with the same seed.

blender -b --factory-startup --python-exit-code 1 --python tests/blender/test_import_glb.py --
    --addon-dir src/blender --glb X.glb --hair X.hair
"""

import os
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from blender_test import args, check, clear_scene, read_hair_arrays, register_addon, run  # noqa: E402

A = args({"--glb": {"required": True}, "--hair": {"required": True}})


def main():
    register_addon(A.addon_dir)
    clear_scene()
    S, P, _, counts, pts, thick = read_hair_arrays(A.hair)
    result = bpy.ops.import_scene.coif_hair(filepath=A.glb)
    check(result == {"FINISHED"}, "the .glb imports", result)
    hair = next(o for o in bpy.data.objects if o.type == "CURVES")
    c = hair.data
    check((len(c.curves), len(c.points)) == (S, P), "the .glb has the .hair build's strands and points",
          (len(c.curves), len(c.points)), (S, P))
    off = np.empty(len(c.curves) + 1, np.int32)
    c.curve_offset_data.foreach_get("value", off)
    check(np.array_equal(np.diff(off), counts), "points per strand equal the .hair build's")
    pos = np.empty(3 * len(c.points), np.float32)
    c.position_data.foreach_get("vector", pos)
    want = np.stack([pts[:, 0], -pts[:, 2], pts[:, 1]], axis=1) * 0.01
    err = float(np.abs(pos.reshape(-1, 3) - want).max()) if len(pos) == 3 * P else 1.0
    check(err < 1e-6, "positions equal the .hair build's (m, +z up)", err)
    r = np.empty(len(c.points), np.float32)
    c.attributes["radius"].data.foreach_get("value", r)
    check(len(r) == P and np.allclose(r, thick * 0.005, rtol=1e-5), "radii equal the .hair build's")
    head = c.surface
    check(head is not None and head.type == "MESH", "the glTF head is the surface")
    check(head is not None and len(head.data.uv_layers) == 0 and c.surface_uv_map == "",
          "no uv map from glTF (it carries none)")
    check(hair.parent == head, "hair parented to the head")


run(main)
