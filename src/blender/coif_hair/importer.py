"""Importing a Coif build into the scene: read and check everything first, then create the
datablocks, so a damaged or foreign file creates nothing (and a failure while creating removes
what was made)."""

import os
import time

import bpy

from . import scene
from .gltf_file import read_gltf
from .hair_file import HairFileError, read_hair
from .sidecar import read_head_ply, read_sidecar

DEFAULT_COLOR = (0.11, 0.055, 0.028)  # Coif's default hair colour (project RenderParams)


class Loaded:
    def __init__(self, path, hair, sidecar, head):
        self.path, self.hair, self.sidecar, self.head = path, hair, sidecar, head


def load(path, cm_per_unit=1.0, up="Y"):
    """Reads a .hair file and its sidecar; raises HairFileError naming the file and the fix."""
    path = os.path.abspath(bpy.path.abspath(path))
    lower = path.lower()
    if lower.endswith((".glb", ".gltf")):
        # glTF carries the hair and the head but no scalp uv or hair colour.
        hair, head = read_gltf(path)
        return Loaded(path, hair, None, head)
    if not lower.endswith(".hair"):
        raise HairFileError(f"{os.path.basename(path)}: not a .hair or .glb file: Coif hair is "
                            "imported from what `coif build PROJECT --out NAME.hair` writes")
    hair = read_hair(path, cm_per_unit, up)
    if hair.strand_count == 0:
        raise HairFileError(f"{os.path.basename(path)}: the file holds no strands")
    side = read_sidecar(path)
    head = None
    if side is not None:
        if (side.strand_count, side.point_count) != (hair.strand_count, hair.point_count):
            raise HairFileError(
                f"{os.path.basename(side.path)} says {side.strand_count} strands and "
                f"{side.point_count} points but {os.path.basename(path)} holds {hair.strand_count} "
                f"and {hair.point_count}: they come from different builds; rebuild with `coif build`")
        if side.head_path:
            head = read_head_ply(side.head_path)
    return Loaded(path, hair, side, head)


def create(loaded, context, name=None, tag=None, radius_scale=1.0):
    """Creates the hair (and head) objects; returns (hair object, head object or None, seconds).
    `tag` (key, value) is stored on both objects so a rebuild can find and replace them.
    `radius_scale` thickens the strands (export divides it back out)."""
    t0 = time.perf_counter()
    name = name or os.path.splitext(os.path.basename(loaded.path))[0]
    bu_per_m = scene.blender_units_per_metre(context.scene)
    color = loaded.sidecar.hair_color if loaded.sidecar else DEFAULT_COLOR
    made = []
    made_data = []
    try:
        head_ob = None
        corner_uv = None
        if loaded.head is not None:
            me = scene.create_head_mesh(name + " head", loaded.head, bu_per_m)
            made_data.append(me)
            me.materials.append(scene.skin_material(name + " skin"))
            head_ob = bpy.data.objects.new(name + " head", me)
            context.collection.objects.link(head_ob)
            made.append(head_ob)
            if loaded.head.uv is not None:
                corner_uv = scene.seam_corner_uv(loaded.head.uv, loaded.head.triangles)
        hair_ob = scene.create_hair_object(name, loaded.hair, context, bu_per_m, head_ob, corner_uv,
                                           radius_scale)
        made.append(hair_ob)
        hair_ob.data.materials.append(scene.hair_material(name + " hair", color))
        for ob in made:
            ob[scene.SOURCE_KEY] = loaded.path
            if tag:
                ob[tag[0]] = tag[1]
        for ob in context.view_layer.objects:
            ob.select_set(False)
        for ob in made:
            ob.select_set(True)
        context.view_layer.objects.active = hair_ob
    except Exception:
        scene.remove_objects(made)
        for d in made_data:
            if d.users == 0 and d.name in bpy.data.meshes:
                bpy.data.meshes.remove(d)
        raise
    return hair_ob, head_ob, time.perf_counter() - t0


def import_file(path, context, cm_per_unit=1.0, up="Y", name=None, tag=None, radius_scale=1.0):
    """load() then create(); returns (hair object, head object, loaded, seconds)."""
    t0 = time.perf_counter()
    loaded = load(path, cm_per_unit, up)
    hair_ob, head_ob, _ = create(loaded, context, name, tag, radius_scale)
    return hair_ob, head_ob, loaded, time.perf_counter() - t0
