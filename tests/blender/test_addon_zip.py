"""The zip scripts/make-blender-addon.sh writes installs and enables like any add-on (Edit >
Preferences > Add-ons > Install), adds its menu entries, and disables cleanly. Run with
BLENDER_USER_SCRIPTS and BLENDER_USER_CONFIG pointing at a scratch folder (ctest does).

blender -b --factory-startup --python-exit-code 1 --python tests/blender/test_addon_zip.py --
    --zip build/coif_hair.zip
"""

import os
import sys

import addon_utils
import bpy

sys.path.insert(0, os.path.dirname(__file__))
import blender_test  # noqa: E402
from blender_test import check, run  # noqa: E402

sys.argv += [] if "--addon-dir" in sys.argv else ["--addon-dir", "-"]
A = blender_test.args({"--zip": {"required": True}})


def main():
    scripts = os.environ.get("BLENDER_USER_SCRIPTS", "")
    check(bool(scripts), "the test installs into a scratch BLENDER_USER_SCRIPTS", scripts)
    bpy.ops.preferences.addon_install(filepath=A.zip, overwrite=True)
    installed = [m.__name__ for m in addon_utils.modules(refresh=True)]
    check("coif_hair" in installed, "the zip installs a module named coif_hair")
    addon_utils.enable("coif_hair", default_set=True, handle_error=None)
    check("coif_hair" in bpy.context.preferences.addons, "the add-on is enabled")
    mod = sys.modules.get("coif_hair")
    check(mod is not None and mod.bl_info["blender"] <= (3, 4, 0), "bl_info says Blender 3.4")
    check(os.path.dirname(mod.__file__).startswith(scripts), "the enabled add-on is the installed one",
          mod.__file__)
    for op in ("import_scene.coif_hair", "export_scene.coif_hair", "coif.build"):
        group, name = op.split(".")
        try:
            getattr(getattr(bpy.ops, group), name).get_rna_type()
            check(True, f"operator {op} exists")
        except KeyError:
            check(False, f"operator {op} exists")
    prefs = bpy.context.preferences.addons["coif_hair"].preferences
    check(prefs.coif_binary == "coif", "the coif binary preference defaults to 'coif' in PATH")
    addon_utils.disable("coif_hair", default_set=True)
    check("coif_hair" not in bpy.context.preferences.addons, "the add-on disables")
    check(not hasattr(bpy.types.Scene, "coif_build"), "disabling removes its scene properties")


run(main)
