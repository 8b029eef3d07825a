"""Coif hair for Blender: import a Coif build as a hair Curves object on its head, build a Coif
project from Blender, and export hair Curves back to .hair. Blender 3.4 (Debian 12) and newer."""

bl_info = {
    "name": "Coif hair",
    "author": "The Coif project",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "File > Import > Coif hair; File > Export > Coif hair; View3D > Sidebar > Coif",
    "description": "Import Coif builds (.hair, .glb) as hair curves on the head, build Coif projects",
    "category": "Import-Export",
}

if "bpy" in locals():  # reloading the add-on (F3 > Reload Scripts)
    import importlib

    from . import coif_build, gltf_file, hair_file, importer, operators, scene, sidecar

    for m in (hair_file, sidecar, gltf_file, coif_build, scene, importer, operators):
        importlib.reload(m)

import bpy
from bpy.props import PointerProperty, StringProperty

from . import operators


class CoifHairPreferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    coif_binary: StringProperty(
        name="coif binary", subtype="FILE_PATH", default="coif",
        description="The coif executable that Build runs (a path, or a name found in PATH)")

    def draw(self, context):
        self.layout.prop(self, "coif_binary")


def register():
    bpy.utils.register_class(CoifHairPreferences)
    for c in operators.classes:
        bpy.utils.register_class(c)
    bpy.types.Scene.coif_build = PointerProperty(type=operators.COIF_PG_build)
    bpy.types.TOPBAR_MT_file_import.append(operators.menu_import)
    bpy.types.TOPBAR_MT_file_export.append(operators.menu_export)


def unregister():
    bpy.types.TOPBAR_MT_file_export.remove(operators.menu_export)
    bpy.types.TOPBAR_MT_file_import.remove(operators.menu_import)
    del bpy.types.Scene.coif_build
    for c in reversed(operators.classes):
        bpy.utils.unregister_class(c)
    bpy.utils.unregister_class(CoifHairPreferences)
