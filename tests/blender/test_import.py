"""Imports a Coif build (.hair + sidecar) in Blender and checks it is hair on the head: one
Curves object with every strand and point of the file, radii from its thickness in metres, the
head as its surface with the scalp uv map and root uvs that agree with Blender's own Snap to
Nearest Surface, the right frame (bounds in metres, +z up, hair falling down), the project's
colour in a Principled Hair BSDF; then renders a small Cycles CPU still and checks it shows hair.

blender -b --factory-startup --python-exit-code 1 --python tests/blender/test_import.py --
    --addon-dir src/blender --hair X.hair --render X.png
"""

import json
import os
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from blender_test import (args, check, check_close, clear_scene, read_hair_arrays,  # noqa: E402
                          register_addon, run)

A = args({"--hair": {"required": True}, "--render": {"default": ""}})


def coif_to_blender_m(p_cm):
    return np.stack([p_cm[:, 0], -p_cm[:, 2], p_cm[:, 1]], axis=1) * 0.01


def main():
    register_addon(A.addon_dir)
    clear_scene()
    S, P, flags, counts, pts, thick = read_hair_arrays(A.hair)
    with open(A.hair + ".json") as f:
        side = json.load(f)

    result = bpy.ops.import_scene.coif_hair(filepath=A.hair)
    check(result == {"FINISHED"}, "import finished", result)
    hair = [o for o in bpy.data.objects if o.type == "CURVES"]
    heads = [o for o in bpy.data.objects if o.type == "MESH"]
    check(len(hair) == 1 and len(heads) == 1, "one hair Curves object and one head mesh",
          [o.name for o in bpy.data.objects])
    hair, head = hair[0], heads[0]
    c = hair.data

    # Counts and offsets, against the file read independently.
    check(len(c.curves) == S, f"curve count {len(c.curves)} == {S}")
    check(len(c.points) == P, f"point count {len(c.points)} == {P}")
    off = np.empty(S + 1, np.int32)
    c.curve_offset_data.foreach_get("value", off)
    check(np.array_equal(np.diff(off), counts), "points per curve equal the file's")

    # Radius: half the thickness, cm -> m, at every point.
    r = np.empty(P, np.float32)
    c.attributes["radius"].data.foreach_get("value", r)
    want = thick * 0.5 * 0.01
    check_close(float(r.min()), float(want.min()), 1e-9, "smallest radius (m)")
    check_close(float(r.max()), float(want.max()), 1e-9, "largest radius (m)")
    check(np.allclose(r, want, rtol=1e-6, atol=0), "every radius is thickness / 2 in metres")
    check(1e-6 < r.min() <= r.max() < 1e-3, "radii are those of hair fibres in metres",
          float(r.min()), float(r.max()))

    # Frame: metres, +z up, the face toward -y; positions exact.
    pos = np.empty(3 * P, np.float32)
    c.position_data.foreach_get("vector", pos)
    pos = pos.reshape(P, 3)
    check(np.allclose(pos, coif_to_blender_m(pts), atol=1e-7), "positions are coif (x, -z, y) / 100")
    bpy.context.view_layer.update()
    bb = np.array([hair.matrix_world @ __import__("mathutils").Vector(v) for v in hair.bound_box])
    lo, hi = bb.min(0), bb.max(0)
    check(np.allclose(lo, pos.min(0), atol=1e-5) and np.allclose(hi, pos.max(0), atol=1e-5),
          "object bounds equal the points' bounds", lo, hi)
    size = hi - lo
    check(0.12 < size[0] < 0.8 and 0.12 < size[1] < 0.8 and 0.15 < size[2] < 1.5,
          "hair bounds are a head of hair in metres (x, y, z extent)", size)
    roots, tips = pos[off[:-1]], pos[off[1:] - 1]
    check(tips[:, 2].mean() < roots[:, 2].mean() - 0.05, "hair falls down -z (+z is up)",
          float(roots[:, 2].mean()), float(tips[:, 2].mean()))

    # Surface: the head mesh, the scalp uv map, root uvs, parent.
    check(c.surface == head, "the head is the curves' surface", c.surface)
    check(c.surface_uv_map == "scalp" and "scalp" in head.data.uv_layers,
          "surface uv map 'scalp' exists on the head", c.surface_uv_map, head.data.uv_layers.keys())
    check(len(head.data.vertices) == side["head"]["vertex_count"] and
          len(head.data.polygons) == side["head"]["triangle_count"], "head mesh sizes from the sidecar")
    check(hair.parent == head, "hair is parented to the head")
    hv = np.empty(3 * len(head.data.vertices), np.float32)
    head.data.vertices.foreach_get("co", hv)
    hv = hv.reshape(-1, 3)
    check((roots >= hv.min(0) - 0.005).all() and (roots <= hv.max(0) + 0.005).all(),
          "every root lies within the head's bounds (same frame for hair and head)")
    uv = np.empty(2 * S, np.float32)
    c.attributes["surface_uv_coordinate"].data.foreach_get("vector", uv)
    uv = uv.reshape(S, 2)
    check((uv[:, 1] >= -1e-4).all() and (uv[:, 1] <= 1.0 + 0.02).all(),
          "root v in [0, 1]: every root is on the scalp", float(uv[:, 1].min()), float(uv[:, 1].max()))
    check((uv[:, 0] >= -1e-4).all() and (uv[:, 0] < 2.0).all(), "root u in [0, 2)")
    check(uv[:, 0].max() - uv[:, 0].min() > 0.5, "roots spread around the head in u")

    # Material: the project's colour.
    mat = c.materials[0] if len(c.materials) else None
    bsdf = next((n for n in mat.node_tree.nodes if n.type == "BSDF_HAIR_PRINCIPLED"), None) if mat else None
    check(bsdf is not None, "the hair material is a Principled Hair BSDF")
    if bsdf is not None:
        got = tuple(bsdf.inputs["Color"].default_value)[:3]
        check(np.allclose(got, side["hair_color"], atol=1e-6), "hair colour from the sidecar",
              got, side["hair_color"])

    # Sculpt mode for the hair brushes opens on it.
    bpy.context.view_layer.objects.active = hair
    bpy.ops.object.mode_set(mode="SCULPT_CURVES")
    check(hair.mode == "SCULPT_CURVES", "sculpt curves mode", hair.mode)
    bpy.ops.object.mode_set(mode="OBJECT")

    if A.render:
        render(hair, head, lo, hi)

    # Blender's own Snap to Nearest Surface recomputes the root uvs from the same uv map: ours
    # must agree (it moves the roots the 0.005 cm they sit off the skin, so it runs last).
    with bpy.context.temp_override(active_object=hair, object=hair, selected_objects=[hair]):
        bpy.ops.curves.snap_curves_to_surface(attach_mode="NEAREST")
    snapped = np.empty(2 * S, np.float32)
    c.attributes["surface_uv_coordinate"].data.foreach_get("vector", snapped)
    diff = np.abs(snapped.reshape(S, 2) - uv).max()
    check(diff < 2e-3, "root uvs agree with Blender's Snap to Nearest Surface", float(diff))


def render(hair, head, lo, hi):
    """A small Cycles CPU still of the hair alone (head hidden, transparent film) from the front."""
    sc = bpy.context.scene
    sc.render.engine = "CYCLES"
    sc.cycles.device = "CPU"
    sc.cycles.samples = 8
    sc.cycles.use_denoising = False
    sc.render.resolution_x = sc.render.resolution_y = 160
    sc.render.resolution_percentage = 100
    sc.render.film_transparent = True
    head.hide_render = True
    centre = (lo + hi) / 2
    cam_data = bpy.data.cameras.new("test camera")
    cam_data.type = "ORTHO"
    cam_data.ortho_scale = float(max(hi[0] - lo[0], hi[2] - lo[2])) * 1.15
    cam = bpy.data.objects.new("test camera", cam_data)
    sc.collection.objects.link(cam)
    cam.location = (float(centre[0]), float(lo[1]) - 1.0, float(centre[2]))
    cam.rotation_euler = (np.pi / 2, 0.0, 0.0)  # looks along +y: the face
    sc.camera = cam
    sun = bpy.data.objects.new("test sun", bpy.data.lights.new("test sun", "SUN"))
    sun.data.energy = 4.0
    sun.rotation_euler = (np.radians(60), 0.0, np.radians(20))
    sc.collection.objects.link(sun)
    sc.render.filepath = A.render
    bpy.ops.render.render(write_still=True)
    img = bpy.data.images.load(A.render)
    px = np.empty(img.size[0] * img.size[1] * 4, np.float32)
    img.pixels.foreach_get(px)
    px = px.reshape(-1, 4)
    covered = px[:, 3] > 0.5
    frac = float(covered.mean())
    check(0.03 < frac < 0.95, "the render shows hair (covered fraction of the frame)", frac)
    if covered.any():
        rgb = px[covered, :3].mean(0)
        check(rgb.max() > 0.005, "hair pixels are lit, not black", rgb)
        check(rgb[0] > rgb[2], "hair pixels are warm like the brown hair colour", rgb)
    head.hide_render = False


run(main)
