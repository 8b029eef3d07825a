"""Blender datablocks from Coif data: the hair Curves object, the head mesh with the scalp uv
map, the hair material. Every array goes through foreach_set; nothing loops over points.

Frames: Coif is centimetres, +y up, +z out of the face; Blender is metres, +z up, and a
character faces -y. So blender (x, y, z) = coif (x, -z, y) / 100, the map Blender's glTF
importer uses; a proper rotation, so triangle winding and normals stay as they are.
"""

import bpy
import numpy as np
from mathutils.bvhtree import BVHTree

SCALP_UV = "scalp"  # the head's uv map and the hair's surface_uv_map
SOURCE_KEY = "coif_source"  # custom property: the file an object was imported from
PROJECT_KEY = "coif_project"  # custom property: the project a build from Blender made it from


def blender_units_per_metre(scene):
    scale = scene.unit_settings.scale_length if scene else 1.0
    return 1.0 / scale if scale > 0 else 1.0


def coif_to_blender(points_cm, bu_per_m):
    p = np.asarray(points_cm, dtype=np.float32)
    out = np.empty_like(p)
    k = np.float32(0.01 * bu_per_m)
    out[:, 0] = p[:, 0] * k
    out[:, 1] = -p[:, 2] * k
    out[:, 2] = p[:, 1] * k
    return out


def blender_to_coif(points_bu, bu_per_m):
    p = np.asarray(points_bu, dtype=np.float32)
    out = np.empty_like(p)
    k = np.float32(100.0 / bu_per_m)
    out[:, 0] = p[:, 0] * k
    out[:, 1] = p[:, 2] * k
    out[:, 2] = -p[:, 1] * k
    return out


def seam_corner_uv(uv, triangles):
    """Per-corner uv for a per-vertex scalp uv whose u wraps at the back of the head (u = 0 and
    u = 1 meet): a triangle that straddles the seam gets u + 1 on its corners below 0.5, so it
    spans the seam instead of the whole square."""
    corner = uv[triangles].astype(np.float32)  # T x 3 x 2
    u = corner[:, :, 0]
    wraps = (u.max(axis=1) - u.min(axis=1)) > 0.5
    fix = wraps[:, None] & (u < 0.5)
    u[fix] += 1.0
    return corner


def create_head_mesh(name, head, bu_per_m):
    """A mesh from sidecar.HeadData with the scalp uv map and a face attribute "scalp" (when the
    head has them)."""
    V, T = len(head.positions), len(head.triangles)
    me = bpy.data.meshes.new(name)
    me.vertices.add(V)
    me.vertices.foreach_set("co", coif_to_blender(head.positions, bu_per_m).ravel())
    me.loops.add(3 * T)
    me.loops.foreach_set("vertex_index", head.triangles.astype(np.int32).ravel())
    me.polygons.add(T)
    me.polygons.foreach_set("loop_start", np.arange(0, 3 * T, 3, dtype=np.int32))
    if bpy.app.version < (4, 0, 0):  # loop_total is derived from loop_start from 4.0 on
        me.polygons.foreach_set("loop_total", np.full(T, 3, dtype=np.int32))
    me.update(calc_edges=True)
    me.polygons.foreach_set("use_smooth", np.ones(T, dtype=bool))
    if head.uv is not None:  # a glTF head has neither the scalp uv nor the scalp faces
        uv = me.uv_layers.new(name=SCALP_UV)
        uv.data.foreach_set("uv", seam_corner_uv(head.uv, head.triangles).ravel())
        scalp = me.attributes.new("scalp", "BOOLEAN", "FACE")
        scalp.data.foreach_set("value", head.scalp.astype(bool))
    me.update()
    return me


def _new_curves_34(name, sizes, context):
    """Blender 3.4: a Curves datablock cannot add curves from Python, so build a poly Curve with
    the right number of points per spline and convert it (bpy.ops.object.convert keeps radius).
    Positions are written afterwards in one foreach_set, so the loop here is per strand only."""
    cu = bpy.data.curves.new(name + ".convert", "CURVE")
    cu.dimensions = "3D"
    splines = cu.splines
    for n in sizes.tolist():
        s = splines.new("POLY")
        s.points.add(n - 1)
    ob = bpy.data.objects.new(name, cu)
    context.collection.objects.link(ob)
    view_layer = context.view_layer
    previous = [o for o in view_layer.objects if o.select_get()]
    for o in previous:
        o.select_set(False)
    view_layer.objects.active = ob
    ob.select_set(True)
    with context.temp_override(active_object=ob, object=ob, selected_objects=[ob],
                               selected_editable_objects=[ob]):
        result = bpy.ops.object.convert(target="CURVES")
    if "FINISHED" not in result or ob.type != "CURVES":
        bpy.data.objects.remove(ob)
        bpy.data.curves.remove(cu)
        raise RuntimeError("converting the poly curve to hair curves failed")
    # 3.4's convert leaves the old Curve with a user count but no user: clear it when nothing
    # refers to it, so no orphan is saved with the file.
    if not bpy.data.user_map(subset=[cu])[cu]:
        cu.user_clear()
        bpy.data.curves.remove(cu)
    return ob


def _new_curves_35(name, sizes, context):
    curves = bpy.data.hair_curves.new(name)
    curves.add_curves(sizes.tolist())
    ob = bpy.data.objects.new(name, curves)
    context.collection.objects.link(ob)
    return ob


def _attribute(curves, name, kind, domain):
    a = curves.attributes.get(name)
    if a is None or a.data_type != kind or a.domain != domain:
        if a is not None:
            curves.attributes.remove(a)
        a = curves.attributes.new(name, kind, domain)
    return a


def root_surface_uv(head_ob, roots_bu, corner_uv):
    """Each root's uv on the head: the nearest surface point (Blender's BVH), interpolated from
    its triangle's corner uvs, as Blender's own "Snap to Nearest Surface" does. The loop is one
    C call per strand, not per point."""
    me = head_ob.data
    verts = np.empty(3 * len(me.vertices), dtype=np.float32)
    me.vertices.foreach_get("co", verts)
    verts = verts.reshape(-1, 3)
    tris = np.empty(3 * len(me.polygons), dtype=np.int32)
    me.polygons.foreach_get("vertices", tris)
    tris = tris.reshape(-1, 3)
    bvh = BVHTree.FromPolygons(verts.tolist(), tris.tolist())
    S = len(roots_bu)
    loc = np.empty((S, 3), dtype=np.float64)
    face = np.empty(S, dtype=np.int64)
    for i, r in enumerate(roots_bu.tolist()):
        hit = bvh.find_nearest(r)
        loc[i] = hit[0]
        face[i] = hit[2]
    a, b, c = (verts[tris[face, k]].astype(np.float64) for k in range(3))
    # Barycentric coordinates of the nearest point in its triangle.
    v0, v1, v2 = b - a, c - a, loc - a
    d00, d01, d11 = (v0 * v0).sum(1), (v0 * v1).sum(1), (v1 * v1).sum(1)
    d20, d21 = (v2 * v0).sum(1), (v2 * v1).sum(1)
    den = np.where(np.abs(d00 * d11 - d01 * d01) > 1e-30, d00 * d11 - d01 * d01, 1.0)
    wb = (d11 * d20 - d01 * d21) / den
    wc = (d00 * d21 - d01 * d20) / den
    wa = 1.0 - wb - wc
    cu = corner_uv[face]
    return (wa[:, None] * cu[:, 0] + wb[:, None] * cu[:, 1] + wc[:, None] * cu[:, 2]).astype(np.float32)


RADIUS_SCALE_KEY = "coif_radius_scale"  # custom property: the import's radius scale (export undoes it)


def create_hair_object(name, hair, context, bu_per_m, surface=None, corner_uv=None, radius_scale=1.0):
    """The hair Curves object: every strand, radius per point (metres, times radius_scale),
    positions in Blender's frame; with a surface, its uv map and each curve's
    surface_uv_coordinate, so the sculpt-mode hair brushes can work on it."""
    sizes = hair.sizes()
    make = _new_curves_35 if hasattr(bpy.types.Curves, "add_curves") else _new_curves_34
    ob = make(name, sizes, context)
    try:
        _fill_hair_object(ob, hair, bu_per_m, surface, corner_uv, radius_scale)
    except Exception:
        remove_objects([ob])
        raise
    return ob


def _fill_hair_object(ob, hair, bu_per_m, surface, corner_uv, radius_scale):
    curves = ob.data
    got = np.empty(len(curves.curves) + 1, dtype=np.int32)
    curves.curve_offset_data.foreach_get("value", got)
    if len(got) != len(hair.offsets) or len(curves.points) != hair.point_count:
        raise RuntimeError(f"Blender made {len(got) - 1} curves of {len(curves.points)} points, "
                           f"expected {hair.strand_count} of {hair.point_count}")
    if not np.array_equal(got, hair.offsets):
        curves.curve_offset_data.foreach_set("value", hair.offsets)
    positions = coif_to_blender(hair.positions, bu_per_m)
    curves.position_data.foreach_set("vector", positions.ravel())
    radius = _attribute(curves, "radius", "FLOAT", "POINT")
    radius.data.foreach_set("value", (hair.radius * np.float32(0.01 * bu_per_m * radius_scale)).ravel())
    ob[RADIUS_SCALE_KEY] = float(radius_scale)
    if hair.color is not None:
        color = _attribute(curves, "color", "FLOAT_COLOR", "POINT")
        rgba = np.ones((hair.point_count, 4), dtype=np.float32)
        rgba[:, :3] = hair.color
        color.data.foreach_set("color", rgba.ravel())
    if surface is not None:
        curves.surface = surface
        if corner_uv is not None:
            curves.surface_uv_map = SCALP_UV
            uv = root_surface_uv(surface, positions[hair.offsets[:-1]], corner_uv)
            _attribute(curves, "surface_uv_coordinate", "FLOAT2", "CURVE").data.foreach_set(
                "vector", uv.ravel())
        ob.parent = surface  # both at the origin: the parent inverse stays the identity
    curves.update_tag()


def hair_material(name, color):
    """Principled Hair BSDF coloured directly with the project's linear hair colour (a Cycles
    shader); the viewport display colour is the same, so the Solid view shows it too."""
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    mat.diffuse_color = (*color, 1.0)
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    for n in list(nodes):
        if n.type != "OUTPUT_MATERIAL":
            nodes.remove(n)
    out = next(n for n in nodes if n.type == "OUTPUT_MATERIAL")
    bsdf = nodes.new("ShaderNodeBsdfHairPrincipled")
    bsdf.parametrization = "COLOR"
    bsdf.inputs["Color"].default_value = (*color, 1.0)
    bsdf.location = (out.location.x - 300, out.location.y)
    links.new(bsdf.outputs[0], out.inputs["Surface"])
    return mat


def skin_material(name):
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    skin = (0.62, 0.42, 0.33, 1.0)
    mat.diffuse_color = skin
    bsdf = next((n for n in mat.node_tree.nodes if n.type == "BSDF_PRINCIPLED"), None)
    if bsdf is not None:
        bsdf.inputs["Base Color"].default_value = skin
        bsdf.inputs["Roughness"].default_value = 0.6
    return mat


def remove_objects(objects):
    """Removes objects with their data and materials when nothing else uses them."""
    datas, mats = [], []
    for ob in objects:
        if ob.data is not None:
            datas.append(ob.data)
            mats += [m for m in getattr(ob.data, "materials", []) if m is not None]
        bpy.data.objects.remove(ob)
    for d in datas:
        if d.users == 0:
            for coll in (bpy.data.hair_curves, bpy.data.meshes, bpy.data.curves):
                if d.name in coll and coll[d.name] == d:
                    coll.remove(d)
                    break
    for m in mats:
        if m.users == 0:
            bpy.data.materials.remove(m)
