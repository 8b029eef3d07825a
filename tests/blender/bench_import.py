"""Times the add-on's import of a large build (not a test: never run by ctest). Each run starts
from an empty scene; prints every run and the medians of reading (the .hair, sidecar and head)
and of creating the objects (head mesh, hair curves, root uvs, material).

coif build assets/examples/long_straight/long_straight.coif --strands 30000 --out /tmp/ls30k.hair
blender -b --factory-startup --python tests/blender/bench_import.py --
    --addon-dir src/blender --hair /tmp/ls30k.hair --runs 5
"""

import os
import statistics
import sys
import time

import bpy

sys.path.insert(0, os.path.dirname(__file__))
from blender_test import args, clear_scene, register_addon  # noqa: E402

A = args({"--hair": {"required": True}, "--runs": {"type": int, "default": 5}})
register_addon(A.addon_dir)
from coif_hair import importer, scene  # noqa: E402

reads, creates, totals = [], [], []
for i in range(A.runs):
    clear_scene()
    for coll in (bpy.data.hair_curves, bpy.data.meshes, bpy.data.materials, bpy.data.curves):
        for d in list(coll):
            coll.remove(d)
    t0 = time.perf_counter()
    loaded = importer.load(A.hair)
    t1 = time.perf_counter()
    hair_ob, head_ob, _ = importer.create(loaded, bpy.context)
    t2 = time.perf_counter()
    reads.append(t1 - t0)
    creates.append(t2 - t1)
    totals.append(t2 - t0)
    print(f"run {i}: {loaded.hair.strand_count} strands, {loaded.hair.point_count} points: "
          f"read {t1 - t0:.3f} s, create {t2 - t1:.3f} s, total {t2 - t0:.3f} s", flush=True)
print(f"Blender {bpy.app.version_string}, curves via "
      f"{'Curves.add_curves' if hasattr(bpy.types.Curves, 'add_curves') else 'poly Curve + convert'}: "
      f"median read {statistics.median(reads):.3f} s, create {statistics.median(creates):.3f} s, "
      f"total {statistics.median(totals):.3f} s over {A.runs} runs")
