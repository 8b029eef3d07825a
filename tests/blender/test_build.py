"""Build from Blender: the Build operator runs `coif build` (the binary from the add-on's
preferences) and imports the result; building again replaces that hair (same names, no orphan
datablocks); a project coif refuses gives coif's own message and changes nothing. Then the hair
goes back out as .hair and Coif reads it (`coif render`), with the build's strands unchanged.

blender -b --factory-startup --python-exit-code 1 --python tests/blender/test_build.py --
    --addon-dir src/blender --coif build/bin/coif --project P.coif --work DIR
"""

import json
import os
import shutil
import subprocess
import sys

import addon_utils
import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from blender_test import args, check, clear_scene, id_counts, read_hair_arrays, run  # noqa: E402

A = args({"--coif": {"required": True}, "--project": {"required": True}, "--work": {"required": True}})


def main():
    sys.path.insert(0, os.path.abspath(A.addon_dir))
    addon_utils.enable("coif_hair", default_set=True)
    prefs = bpy.context.preferences.addons["coif_hair"].preferences
    prefs.coif_binary = os.path.abspath(A.coif)
    clear_scene()
    os.makedirs(A.work, exist_ok=True)
    # The project is copied so the build's outputs stay in the work folder.
    src_dir = os.path.dirname(os.path.abspath(A.project))
    proj_dir = os.path.join(A.work, "project")
    shutil.rmtree(proj_dir, ignore_errors=True)
    shutil.copytree(src_dir, proj_dir, ignore=shutil.ignore_patterns("reference", "*.hair*", "*.ply"))
    project = os.path.join(proj_dir, os.path.basename(A.project))
    name = os.path.splitext(os.path.basename(project))[0]

    result = bpy.ops.coif.build(filepath=project, strands=300)
    check(result == {"FINISHED"}, "first build finished", result)
    hair = [o for o in bpy.data.objects if o.type == "CURVES"]
    check(len(hair) == 1 and hair[0].name == name, "one hair object named after the project",
          [o.name for o in bpy.data.objects])
    built = os.path.join(proj_dir, name + ".blender.hair")
    # The build's own count (styling may remove strands, so not always the 300 asked for).
    first = read_hair_arrays(built)[0]
    check(len(hair[0].data.curves) == first and 0 < first <= 300, "every strand of the build",
          len(hair[0].data.curves), first)
    check(hair[0].data.surface is not None, "built hair has its head as surface")
    counts = id_counts()

    result = bpy.ops.coif.build(filepath=project, strands=500)
    check(result == {"FINISHED"}, "second build finished", result)
    hair = [o for o in bpy.data.objects if o.type == "CURVES"]
    check(len(hair) == 1 and hair[0].name == name, "the rebuild replaced the hair (same name)",
          [o.name for o in bpy.data.objects])
    second = read_hair_arrays(built)[0]
    check(len(hair[0].data.curves) == second and first < second <= 500,
          "the rebuild has the new build's strands", len(hair[0].data.curves), first, second)
    check(id_counts() == counts, "no datablock left behind by the rebuild", counts, id_counts())
    hair = hair[0]

    # A project coif refuses: its message comes back, the scene keeps the hair it had.
    bad = os.path.join(proj_dir, "broken.coif")
    with open(bad, "w") as f:
        f.write('{"format": "coif", "version": "1.0", "views": 7}')
    before = id_counts()
    try:
        bpy.ops.coif.build(filepath=bad, strands=300)
        check(False, "a broken project is refused")
    except RuntimeError as e:
        check("coif build failed" in str(e) and "broken.coif" in str(e),
              "coif's error names the project", str(e))
    check(id_counts() == before, "a failed build changes nothing", before, id_counts())

    # Export back and let Coif read it.
    out = os.path.join(A.work, "exported.hair")
    bpy.context.view_layer.objects.active = hair
    result = bpy.ops.export_scene.coif_hair(filepath=out)
    check(result == {"FINISHED"}, "export finished", result)
    S0, P0, _, c0, p0, t0 = read_hair_arrays(built)
    S1, P1, _, c1, p1, t1 = read_hair_arrays(out)
    check((S0, P0) == (S1, P1) and np.array_equal(c0, c1), "export keeps strands and points",
          (S0, P0), (S1, P1))
    if (S0, P0) == (S1, P1):
        err = float(np.abs(p0 - p1).max())
        check(err < 1e-4, "exported positions equal the build's within 1e-4 cm", err)
        check(np.allclose(t0, t1, rtol=1e-5), "exported thickness equals the build's")
    # Thickened on import, the widths export as they were built.
    result = bpy.ops.import_scene.coif_hair(filepath=built, radius_scale=3.0)
    thick = bpy.context.view_layer.objects.active
    r = np.empty(len(thick.data.points), np.float32)
    thick.data.attributes["radius"].data.foreach_get("value", r)
    check(np.allclose(r, t0 * 0.5 * 0.01 * 3.0, rtol=1e-5), "radius scale 3 triples every radius")
    out3 = os.path.join(A.work, "exported_thick.hair")
    bpy.ops.export_scene.coif_hair(filepath=out3)
    check(np.allclose(read_hair_arrays(out3)[5], t0, rtol=1e-5), "export divides the radius scale out")

    # Exported over a build whose sidecar has other counts (as after the Add brush), the sidecar
    # takes the new counts and the file imports again with its head.
    over = os.path.join(A.work, "over.hair")
    shutil.copy(built, over)
    with open(built + ".json") as f:
        side = json.load(f)
    side["strand_count"] += 7
    side["head"]["file"] = "over.head.ply"
    shutil.copy(os.path.join(proj_dir, name + ".blender.head.ply"), os.path.join(A.work, "over.head.ply"))
    with open(over + ".json", "w") as f:
        json.dump(side, f)
    bpy.context.view_layer.objects.active = hair
    bpy.ops.export_scene.coif_hair(filepath=over)
    with open(over + ".json") as f:
        check(json.load(f)["strand_count"] == S0, "export over a build updates its sidecar's counts")
    result = bpy.ops.import_scene.coif_hair(filepath=over)
    check(result == {"FINISHED"} and bpy.context.view_layer.objects.active.data.surface is not None,
          "the exported file imports again with its head")

    png = os.path.join(A.work, "exported.png")
    r = subprocess.run([A.coif, "render", out, "--out", png, "--width", "96", "--height", "96",
                        "--no-shadows"], capture_output=True, text=True)
    check(r.returncode == 0 and os.path.exists(png), "coif render reads the exported .hair",
          r.returncode, r.stderr[-400:])


run(main)
