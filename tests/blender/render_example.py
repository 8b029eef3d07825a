"""Renders the user guide's picture of a Coif build in Blender (docs/images/blender_example.png):
the add-on imports the build as hair curves on the head, and Cycles (CPU) renders it from a
three-quarter front view with a key, a fill and a rim light. Not a test.

coif build assets/examples/long_straight/long_straight.coif --strands 30000 --out /tmp/ls30k.hair
blender -b --factory-startup --python tests/blender/render_example.py --
    --addon-dir src/blender --hair /tmp/ls30k.hair --out docs/images/blender_example.png
"""

import math
import os
import sys

import bpy
import numpy as np
from mathutils import Vector

sys.path.insert(0, os.path.dirname(__file__))
from blender_test import args, clear_scene, register_addon  # noqa: E402

A = args({"--hair": {"required": True}, "--out": {"required": True},
          "--size": {"type": int, "default": 720}, "--samples": {"type": int, "default": 64},
          "--radius-scale": {"type": float, "default": 1.0}})
register_addon(A.addon_dir)
clear_scene()
bpy.ops.import_scene.coif_hair(filepath=A.hair, radius_scale=A.radius_scale)
hair = next(o for o in bpy.data.objects if o.type == "CURVES")
head = hair.data.surface

pos = np.empty(3 * len(hair.data.points), np.float32)
hair.data.position_data.foreach_get("vector", pos)
pos = pos.reshape(-1, 3)
lo, hi = pos.min(0), pos.max(0)
centre = Vector(((lo + hi) / 2).tolist())

sc = bpy.context.scene
sc.render.engine = "CYCLES"
sc.cycles.device = "CPU"
sc.cycles.samples = A.samples
sc.cycles.use_denoising = False  # Debian builds Blender without OpenImageDenoise
sc.render.resolution_x = A.size
sc.render.resolution_y = int(A.size * 1.1)
sc.view_settings.view_transform = "Filmic"
sc.world = bpy.data.worlds.new("studio")
sc.world.use_nodes = True
sc.world.node_tree.nodes["Background"].inputs["Color"].default_value = (0.06, 0.065, 0.075, 1)
sc.world.node_tree.nodes["Background"].inputs["Strength"].default_value = 1.0

cam = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
cam.data.lens = 85
sc.collection.objects.link(cam)
direction = Vector((math.sin(math.radians(35)), -math.cos(math.radians(35)), 0.12)).normalized()
cam.location = centre + direction * 1.55
cam.rotation_euler = (centre - cam.location).to_track_quat("-Z", "Y").to_euler()
sc.camera = cam


def light(name, kind, energy, location, size=0.3, color=(1, 1, 1)):
    ob = bpy.data.objects.new(name, bpy.data.lights.new(name, kind))
    ob.data.energy = energy
    ob.data.color = color
    if kind == "AREA":
        ob.data.size = size
    ob.location = location
    ob.rotation_euler = (centre - ob.location).to_track_quat("-Z", "Y").to_euler()
    sc.collection.objects.link(ob)


light("key", "AREA", 30, centre + Vector((0.7, -0.8, 0.7)), 0.5, (1.0, 0.96, 0.9))
light("fill", "AREA", 8, centre + Vector((-0.9, -0.6, 0.1)), 0.8, (0.7, 0.8, 1.0))
light("rim", "AREA", 40, centre + Vector((-0.3, 0.9, 0.6)), 0.4)
sc.render.filepath = os.path.abspath(A.out)
bpy.ops.render.render(write_still=True)
print(f"wrote {A.out}: {len(hair.data.curves)} strands, head {head.name if head else None}")
