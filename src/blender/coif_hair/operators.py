"""Operators: File > Import > Coif hair, File > Export > Coif hair, and Build from Blender."""

import os

import bpy
import numpy as np
from bpy.props import EnumProperty, FloatProperty, IntProperty, StringProperty
from bpy_extras.io_utils import ExportHelper, ImportHelper

from . import importer, scene
from .coif_build import BuildError, BuildProcess, build_command, default_output, find_coif
from .hair_file import HairFileError, write_hair
from .sidecar import update_counts


def addon_prefs(context):
    addon = context.preferences.addons.get(__package__)
    return addon.preferences if addon else None


def _report_warnings(op, loaded):
    for w in loaded.hair.warnings:
        op.report({"WARNING"}, w)
    if loaded.path.lower().endswith((".glb", ".gltf")):
        op.report({"WARNING"}, f"{os.path.basename(loaded.path)}: glTF carries no scalp uv and no "
                  "hair colour, so the Add and Density brushes cannot work on this hair and the "
                  "colour is Coif's default; build to .hair for both")
    elif loaded.sidecar is None:
        op.report({"WARNING"}, f"{os.path.basename(loaded.path)}: no sidecar "
                  f"({os.path.basename(loaded.path)}.json) beside it, so the hair has no head "
                  "surface and the default colour; `coif build --out NAME.hair` writes one")
    if not loaded.hair.is_coif:
        op.report({"WARNING"}, f"{os.path.basename(loaded.path)} was not written by Coif: its frame "
                  "was taken from the import options (units, up axis)")


class COIF_OT_import_hair(bpy.types.Operator, ImportHelper):
    """Import a Coif build (.hair with its sidecar, or .glb) as a hair Curves object on the head"""

    bl_idname = "import_scene.coif_hair"
    bl_label = "Import Coif hair"
    bl_options = {"REGISTER", "UNDO", "PRESET"}

    filename_ext = ".hair"
    filter_glob: StringProperty(default="*.hair;*.glb;*.gltf", options={"HIDDEN"})
    cm_per_unit: FloatProperty(
        name="Centimetres per unit", default=1.0, min=1e-6, soft_max=1000.0,
        description="Units of .hair files not written by Coif (Coif's own files say theirs)")
    up_axis: EnumProperty(
        name="Up axis", default="Y",
        items=[("Y", "+Y up", "Coif's frame"), ("Z", "+Z up", "Cem Yuksel's published models")],
        description="Up axis of .hair files not written by Coif")
    radius_scale: FloatProperty(
        name="Radius scale", default=1.0, min=0.01, soft_max=10.0,
        description="Thicken the strands: Cycles draws fibres at their true width, so a build with "
        "fewer strands than a real head (100k) looks thinner than in Coif's renderer. Export divides "
        "it back out")

    def execute(self, context):
        try:
            hair_ob, head_ob, loaded, seconds = importer.import_file(
                self.filepath, context, self.cm_per_unit, self.up_axis,
                radius_scale=self.radius_scale)
        except HairFileError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        _report_warnings(self, loaded)
        self.report({"INFO"}, f"Coif hair: {loaded.hair.strand_count} strands, "
                    f"{loaded.hair.point_count} points in {seconds:.2f} s")
        return {"FINISHED"}


class COIF_OT_export_hair(bpy.types.Operator, ExportHelper):
    """Export the active hair Curves object as a .hair file Coif reads (cm, +y up)"""

    bl_idname = "export_scene.coif_hair"
    bl_label = "Export Coif hair"

    filename_ext = ".hair"
    filter_glob: StringProperty(default="*.hair", options={"HIDDEN"})
    default_radius: FloatProperty(
        name="Radius without attribute", default=0.0035, min=0.0, subtype="NONE",
        description="Radius in cm for curves without a radius attribute")

    @classmethod
    def poll(cls, context):
        ob = context.active_object
        return ob is not None and ob.type == "CURVES"

    def execute(self, context):
        ob = context.active_object
        try:
            n = export_curves(ob, self.filepath, context, self.default_radius)
        except HairFileError as e:
            self.report({"ERROR"}, f"{ob.name}: {e}")
            return {"CANCELLED"}
        self.report({"INFO"}, f"{self.filepath}: {n[0]} strands, {n[1]} points")
        return {"FINISHED"}


def curves_arrays(ob, context, default_radius_cm=0.0035):
    """(offsets, positions cm in Coif's frame, radius cm) of a Curves object as evaluated (its
    modifiers applied) and in world space."""
    dg = context.evaluated_depsgraph_get()
    ev = ob.evaluated_get(dg)
    curves = ev.data
    S, P = len(curves.curves), len(curves.points)
    offsets = np.empty(S + 1, dtype=np.int32)
    curves.curve_offset_data.foreach_get("value", offsets)
    pos = np.empty(3 * P, dtype=np.float32)
    curves.position_data.foreach_get("vector", pos)
    pos = pos.reshape(P, 3)
    m = np.array(ev.matrix_world, dtype=np.float64)
    world = (pos @ m[:3, :3].T + m[:3, 3]).astype(np.float32)
    bu_per_m = scene.blender_units_per_metre(context.scene)
    scale = float(np.cbrt(abs(np.linalg.det(m[:3, :3])))) or 1.0
    scale /= float(ob.get(scene.RADIUS_SCALE_KEY, 1.0)) or 1.0
    r = curves.attributes.get("radius")
    if r is not None and r.domain == "POINT" and r.data_type == "FLOAT":
        radius = np.empty(P, dtype=np.float32)
        r.data.foreach_get("value", radius)
        radius = radius * np.float32(scale * 100.0 / bu_per_m)
    else:
        radius = np.full(P, default_radius_cm, dtype=np.float32)
    return offsets, scene.blender_to_coif(world, bu_per_m), radius


def export_curves(ob, path, context, default_radius_cm=0.0035):
    if ob is None or ob.type != "CURVES":
        raise HairFileError("select a hair Curves object to export")
    offsets, pos, radius = curves_arrays(ob, context, default_radius_cm)
    if len(offsets) < 2:
        raise HairFileError("the object has no curves to export")
    path = bpy.path.abspath(path)
    write_hair(path, offsets, pos, radius)
    update_counts(path, len(offsets) - 1, len(pos))
    return len(offsets) - 1, len(pos)


def find_built(project):
    """Objects a build from Blender made from this project (to replace on a rebuild)."""
    return [o for o in bpy.data.objects if o.get(scene.PROJECT_KEY) == project]


def import_build(context, project, out):
    """Imports a build's output, replacing what an earlier build of the same project made (with
    the same names, so the artist's references to them by name keep working)."""
    loaded = importer.load(out)
    old = find_built(project)
    name = os.path.splitext(os.path.basename(project))[0]
    # The new objects first, so a failed import keeps the old hair; then they take the old names.
    hair_ob, head_ob, seconds = importer.create(loaded, context, name=name,
                                                tag=(scene.PROJECT_KEY, project))
    scene.remove_objects(old)
    for ob, ob_name in ((hair_ob, name), (head_ob, name + " head")):
        if ob is not None:
            ob.name = ob_name
            ob.data.name = ob_name
    return hair_ob, head_ob, loaded, seconds


class COIF_OT_build(bpy.types.Operator):
    """Build a Coif project (.coif) with the coif binary and import the result, replacing the
    hair an earlier build of the same project imported"""

    bl_idname = "coif.build"
    bl_label = "Build Coif project"

    filepath: StringProperty(name="Project", subtype="FILE_PATH", description="A .coif project")
    filter_glob: StringProperty(default="*.coif", options={"HIDDEN"})
    strands: IntProperty(name="Strands", default=0, min=0, max=2_000_000,
                         description="Strand count (0: the project's own)")
    output: StringProperty(name="Output", subtype="FILE_PATH", default="",
                           description="The .hair file to write (empty: NAME.blender.hair beside "
                           "the project)")

    _proc = None
    _timer = None

    def invoke(self, context, event):
        if not self.filepath:
            context.window_manager.fileselect_add(self)
            return {"RUNNING_MODAL"}
        return self.execute(context)

    def _start(self, context):
        project = os.path.abspath(bpy.path.abspath(self.filepath))
        if not project.lower().endswith(".coif") or not os.path.isfile(project):
            raise BuildError(f"{project}: not a .coif project file; pick the project to build")
        prefs = addon_prefs(context)
        coif = find_coif(prefs.coif_binary if prefs else "coif")
        out = os.path.abspath(bpy.path.abspath(self.output)) if self.output else default_output(project)
        if not out.lower().endswith(".hair"):
            raise BuildError(f"Output {out}: the build writes .hair (with its sidecar) for Blender")
        self._project, self._out = project, out
        self._proc = BuildProcess(build_command(coif, project, out, self.strands))

    def _finish(self, context):
        rc = self._proc.proc.returncode
        if rc != 0:
            self.report({"ERROR"}, self._proc.error_message())
            return {"CANCELLED"}
        try:
            hair_ob, _, loaded, seconds = import_build(context, self._project, self._out)
        except HairFileError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        self.report({"INFO"}, f"Coif build: {loaded.hair.strand_count} strands imported as "
                    f"{hair_ob.name}")
        return {"FINISHED"}

    def execute(self, context):
        try:
            self._start(context)
        except BuildError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        wm = context.window_manager
        if bpy.app.background or context.window is None:
            # No event loop to poll from: wait here, printing each stage as it ends.
            def show(fraction, stage):
                if stage != getattr(show, "last", None):
                    show.last = stage
                    print(f"Coif build: {stage} ({fraction:.0%})", flush=True)
            self._proc.wait(show)
            return self._finish(context)
        wm.progress_begin(0.0, 1.0)
        self._timer = wm.event_timer_add(0.2, window=context.window)
        wm.modal_handler_add(self)
        return {"RUNNING_MODAL"}

    def _stop_ui(self, context):
        wm = context.window_manager
        if self._timer is not None:
            wm.event_timer_remove(self._timer)
            self._timer = None
        wm.progress_end()
        if context.workspace is not None:  # none while Blender quits
            context.workspace.status_text_set(None)

    def cancel(self, context):
        # Blender calls this when it closes the window or quits mid-build: stop coif with it.
        if self._proc is not None:
            self._proc.cancel()
        self._stop_ui(context)

    def modal(self, context, event):
        if event.type == "ESC":
            self._proc.cancel()
            self._stop_ui(context)
            self.report({"WARNING"}, "Coif build cancelled")
            return {"CANCELLED"}
        if event.type != "TIMER":
            return {"PASS_THROUGH"}
        fraction, stage = self._proc.poll()
        context.window_manager.progress_update(fraction)
        context.workspace.status_text_set(
            f"Coif build of {os.path.basename(self._project)}: {stage} done ({fraction:.0%}), "
            "Esc cancels")
        if not self._proc.finished():
            return {"RUNNING_MODAL"}
        self._proc.wait()
        self._stop_ui(context)
        return self._finish(context)


class COIF_PT_build(bpy.types.Panel):
    bl_label = "Coif"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "Coif"

    def draw(self, context):
        props = context.scene.coif_build
        col = self.layout.column()
        col.prop(props, "project")
        col.prop(props, "strands")
        op = col.operator(COIF_OT_build.bl_idname, text="Build", icon="CURVES")
        op.filepath = props.project
        op.strands = props.strands
        col.operator(COIF_OT_import_hair.bl_idname, text="Import .hair", icon="IMPORT")
        col.operator(COIF_OT_export_hair.bl_idname, text="Export .hair", icon="EXPORT")


class COIF_PG_build(bpy.types.PropertyGroup):
    project: StringProperty(name="Project", subtype="FILE_PATH", description="The .coif project to build")
    strands: IntProperty(name="Strands", default=0, min=0, max=2_000_000,
                         description="Strand count (0: the project's own)")


def menu_import(self, context):
    self.layout.operator(COIF_OT_import_hair.bl_idname, text="Coif hair (.hair, .glb)")
    self.layout.operator(COIF_OT_build.bl_idname, text="Coif project (build .coif)")


def menu_export(self, context):
    self.layout.operator(COIF_OT_export_hair.bl_idname, text="Coif hair (.hair)")


classes = (COIF_OT_import_hair, COIF_OT_export_hair, COIF_OT_build, COIF_PG_build, COIF_PT_build)
