"""Blender side: properties, the Bind / Update / Rebuild operators, the line operators (add from
annotation, delete, mirror), the N-panel with the rig's lines, the lines overlay, and the
frame-change / depsgraph handlers that re-evaluate bound rigs."""
import json
import os
import time

import bpy
import numpy as np
from bpy.app.handlers import persistent

from .binding import Binding, furrow, mirrored_rig

# Live bindings, by wrinkled object name. Graphs live in memory only; a saved .blend keeps the rig
# path, the armature and the edited line parameters, and binds again on first use.
_bindings = {}
_syncing = False   # True while the add-on writes properties itself (no update callbacks)
_evaluating = False


def binding_of(obj):
    """The Binding of a wrinkled object (re-created from its settings if needed), or None."""
    settings = obj.furrow
    if not settings.bound or settings.armature is None:
        return None
    binding = _bindings.get(obj.name)
    if binding is None or binding.rig_path != bpy.path.abspath(settings.rig_path):
        binding = Binding(bpy.path.abspath(settings.rig_path), settings.armature)
        if settings.lines_json:
            binding.set_lines(json.loads(settings.lines_json))  # the lines as last edited here
        for prop, kind in _CHOICES.items():
            if getattr(settings, prop) != "RIG":
                try:
                    binding.set_choice(kind, getattr(settings, prop))  # as chosen here
                except furrow.Error as error:  # e.g. the rig file lost its deformer: shown, the rest still binds
                    settings.error = str(error)
        _bindings[obj.name] = binding
    return binding


def _apply_line_settings(obj, binding):
    """The panel's edits into the rig's records. Blender's float properties are float32: a field is
    written only where the property differs from the record's value rounded to float32, so an edit
    of one line leaves every other line (and its group's region) untouched."""
    records = binding.lines()
    for item in obj.furrow.lines:
        if item.index >= len(records):
            continue
        record = records[item.index]
        for key in ("a0", "h0", "taper", "reach"):
            value = getattr(item, key)
            if np.float32(record.get(key, 0.0)) != np.float32(value):
                if key == "reach" and value <= 0:
                    record.pop("reach", None)
                else:
                    record[key] = value
        if item.joint != record.get("joint", ""):
            if item.joint:
                record["joint"] = item.joint
            else:
                record.pop("joint", None)
    binding.set_lines(records)


def _sync_line_settings(obj, binding):
    """The panel's line list from the rig's records, which are kept on the object (lines_json) so
    that a saved .blend binds again with the lines as edited here."""
    global _syncing
    _syncing = True
    try:
        obj.furrow.lines_json = json.dumps(binding.lines())
        obj.furrow.lines.clear()
        for index, record in enumerate(binding.lines()):
            item = obj.furrow.lines.add()
            item.index = index
            item.name = record.get("name", f"line {index}")
            item.a0, item.h0 = record["a0"], record["h0"]
            item.reach = record.get("reach", 0.0)
            item.taper = record.get("taper", 0.0)
            item.joint = record.get("joint", "")
    finally:
        _syncing = False


def evaluate(obj, depsgraph=None, force=False):
    """Sets the rig's pose from the armature, evaluates and writes the vertex positions.
    Returns True if it wrote. Errors are reported on the object (settings.error)."""
    global _evaluating
    binding = binding_of(obj)
    if binding is None or _evaluating:
        return False
    armature = obj.furrow.armature
    if depsgraph is not None:
        armature = armature.evaluated_get(depsgraph)
    bones = armature.pose.bones
    signature = binding.signature(bones)
    if not force and signature == binding.last_signature:
        return False
    _evaluating = True
    try:
        binding.set_pose_from(bones)
        binding.write_positions(obj.data)
        binding.last_signature = signature
        if obj.furrow.error:
            obj.furrow.error = ""
    except furrow.Error as error:
        obj.furrow.error = str(error)
        return False
    finally:
        _evaluating = False
    return True


def rebuild(obj):
    """The mesh rewritten from the rig's current topology, in place."""
    binding = binding_of(obj)
    binding.set_pose_from(obj.furrow.armature.pose.bones)
    binding.fill_mesh_data(obj.data)
    binding.last_signature = None
    evaluate(obj, force=True)


def refresh(obj, started):
    """After a line edit: the mesh brought up to date at the current pose (positions only when the
    topology is unchanged) and the overlay redrawn; the time since `started` (perf_counter), from
    the edit to the updated Blender mesh, is kept in settings.last_update_ms."""
    binding = binding_of(obj)
    binding.set_pose_from(obj.furrow.armature.pose.bones)
    rewritten = binding.update_mesh_data(obj.data)
    binding.last_signature = binding.signature(obj.furrow.armature.pose.bones)
    settings = obj.furrow
    settings.last_update_ms = 1e3 * (time.perf_counter() - started)
    settings.last_update_topology = rewritten
    settings.error = ""
    _tag_redraw()


def _line_changed(item, context):
    if _syncing:
        return
    started = time.perf_counter()
    obj = item.id_data
    binding = binding_of(obj)
    if binding is None:
        return
    try:
        _apply_line_settings(obj, binding)
        obj.furrow.lines_json = json.dumps(binding.lines())
        refresh(obj, started)
    except furrow.Error as error:
        obj.furrow.error = str(error)


# The panel's evaluation choices: settings property -> Binding.choice kind.
_CHOICES = {"wrinkle_mode": "mode", "skinning": "method"}
_AS_THE_RIG = ("RIG", "As the rig", "The rig file's own setting")


def _choice_changed(prop):
    def update(settings, context):
        if _syncing:
            return
        started = time.perf_counter()
        obj = settings.id_data
        try:
            binding = binding_of(obj)
            if binding is None:
                return
            value = getattr(settings, prop)
            binding.set_choice(_CHOICES[prop], None if value == "RIG" else value)
            refresh(obj, started)
        except furrow.Error as error:
            settings.error = str(error)
    return update


class FurrowLine(bpy.types.PropertyGroup):
    index: bpy.props.IntProperty(options={"HIDDEN"})
    a0: bpy.props.FloatProperty(name="a0", description="Rest half-width (model units)", min=1e-9,
                                precision=5, step=0.01, unit="LENGTH", update=_line_changed)
    h0: bpy.props.FloatProperty(name="h0", description="Rest depth (model units)", min=0.0,
                                precision=5, step=0.01, unit="LENGTH", update=_line_changed)
    reach: bpy.props.FloatProperty(name="Reach", description="Reach A (model units); 0 = 20/3 a0",
                                   min=0.0, precision=5, step=0.01, unit="LENGTH", update=_line_changed)
    taper: bpy.props.FloatProperty(name="Taper", description="Depth taper length at free ends",
                                   min=0.0, precision=5, step=0.01, unit="LENGTH", update=_line_changed)
    joint: bpy.props.StringProperty(name="Joint", description="Driving joint", update=_line_changed)


class FurrowSettings(bpy.types.PropertyGroup):
    bound: bpy.props.BoolProperty(default=False, options={"HIDDEN"})
    rig_path: bpy.props.StringProperty(name="Rig", subtype="FILE_PATH")
    armature: bpy.props.PointerProperty(name="Armature", type=bpy.types.Object)
    lines: bpy.props.CollectionProperty(type=FurrowLine)
    active_line: bpy.props.IntProperty()
    lines_json: bpy.props.StringProperty(options={"HIDDEN"}, description="The rig's line records as edited here")
    error: bpy.props.StringProperty(options={"HIDDEN"})
    wrinkle_mode: bpy.props.EnumProperty(
        name="Wrinkle mode", description="How the wrinkle offset is applied (wrinkleDeformer.mode)",
        items=[_AS_THE_RIG,
               ("restSpace", "Rest space", "Offset added before skinning: what a glTF viewer plays of the export"),
               ("skinnedNormal", "Skinned normal", "Offset along the skinned normal: full depth at bent joints"),
               ("posedDistance", "Posed distance",
                "The profile at each vertex's posed distance from its line: the posed section is the model's")],
        update=_choice_changed("wrinkle_mode"))
    skinning: bpy.props.EnumProperty(
        name="Skinning", description="How the rig skins the mesh (skin.method)",
        items=[_AS_THE_RIG, ("lbs", "Linear blend", "What Blender's armature modifier and glTF viewers do"),
               ("dqs", "Dual quaternion", "Keeps volume at twisted and bent joints")],
        update=_choice_changed("skinning"))
    # Defaults of lines added from annotation strokes.
    new_name: bpy.props.StringProperty(name="Name", default="line", description="Name of new lines (made unique)")
    new_a0: bpy.props.FloatProperty(name="a0", description="Half-width of new lines; 0 = 1/200 of the mesh's diagonal",
                                    min=0.0, precision=5, step=0.01, unit="LENGTH")
    new_h0: bpy.props.FloatProperty(name="h0", description="Rest depth of new lines; 0 = 0.4 a0",
                                    min=0.0, precision=5, step=0.01, unit="LENGTH")
    new_joint: bpy.props.StringProperty(name="Joint", description="Driving joint of new lines; empty = the nearest joint")
    new_parent_joint: bpy.props.StringProperty(
        name="Parent joint", description="Joint new lines bend against; empty = the skeleton's parent, or on a flat "
                                         "skeleton the other joint with the most skin weight under the stroke")
    show_overlay: bpy.props.BoolProperty(name="Show lines", default=True, description="Draw the lines over the mesh")
    last_update_ms: bpy.props.FloatProperty(options={"HIDDEN"}, description="Edit to updated mesh, last line edit")
    last_update_topology: bpy.props.BoolProperty(options={"HIDDEN"})


def _armature_for(context, name):
    if name:
        return bpy.data.objects.get(name)
    obj = context.active_object
    if obj is None:
        return None
    if obj.type == "ARMATURE":
        return obj
    if obj.parent and obj.parent.type == "ARMATURE":
        return obj.parent
    return next((m.object for m in getattr(obj, "modifiers", []) if m.type == "ARMATURE" and m.object), None)


class FURROW_OT_bind(bpy.types.Operator):
    """Bind a Furrow rig to the active armature: builds the wrinkled mesh once from the rig's
    topology and keeps its vertices following the pose"""
    bl_idname = "furrow.bind"
    bl_label = "Bind Furrow rig"
    bl_options = {"REGISTER", "UNDO"}

    filepath: bpy.props.StringProperty(subtype="FILE_PATH")
    filter_glob: bpy.props.StringProperty(default="*.json", options={"HIDDEN"})
    armature: bpy.props.StringProperty(name="Armature", description="Armature object (default: the active one)")
    hide_source: bpy.props.BoolProperty(name="Hide source meshes", default=True,
                                        description="Hide the armature's other meshes")

    def invoke(self, context, event):
        context.window_manager.fileselect_add(self)
        return {"RUNNING_MODAL"}

    def execute(self, context):
        armature = _armature_for(context, self.armature)
        if armature is None or armature.type != "ARMATURE":
            self.report({"ERROR"}, "Select an armature (or a mesh deformed by one), or name it")
            return {"CANCELLED"}
        path = bpy.path.abspath(self.filepath)
        try:
            binding = Binding(path, armature)
            binding.set_pose_from(armature.pose.bones)
            name = os.path.splitext(os.path.basename(path))[0] + "_wrinkled"
            obj = bpy.data.objects.new(name, binding.build_mesh_data(bpy, name))
        except furrow.Error as error:
            self.report({"ERROR"}, str(error))
            return {"CANCELLED"}
        for collection in armature.users_collection:
            collection.objects.link(obj)
        obj.parent = armature  # vertices are written in armature space
        if self.hide_source:
            for child in armature.children:
                if child.type == "MESH" and child is not obj:
                    child.hide_set(True)
                    child.hide_render = True
        settings = obj.furrow
        settings.rig_path, settings.armature, settings.bound = path, armature, True
        _bindings[obj.name] = binding
        _sync_line_settings(obj, binding)
        evaluate(obj, force=True)
        context.view_layer.objects.active = obj
        self.report({"INFO"}, f"Bound {os.path.basename(path)}: {len(obj.data.vertices)} vertices")
        return {"FINISHED"}


class _OnBoundObject:
    """Operators that work on the active bound (wrinkled) object."""

    @classmethod
    def poll(cls, context):
        return _active_bound(context)


class FURROW_OT_update(_OnBoundObject, bpy.types.Operator):
    """Evaluate the rig for the current pose and write the vertex positions"""
    bl_idname = "furrow.update"
    bl_label = "Update Furrow mesh"

    def execute(self, context):
        evaluate(context.active_object, context.evaluated_depsgraph_get(), force=True)
        return {"FINISHED"}


class FURROW_OT_rebuild(_OnBoundObject, bpy.types.Operator):
    """Rebuild the wrinkled mesh from the rig (new topology)"""
    bl_idname = "furrow.rebuild"
    bl_label = "Rebuild Furrow mesh"

    def execute(self, context):
        rebuild(context.active_object)
        return {"FINISHED"}


def _active_bound(context):
    obj = context.active_object
    return obj is not None and obj.furrow.bound


def _annotation_strokes(context):
    """The strokes of the active annotation layer at its active frame (the Annotate tool's; with
    placement Surface their points lie on what the viewport shows), or []."""
    notes = context.scene.grease_pencil
    layer = notes.layers.active if notes else None
    frame = layer.active_frame if layer else None
    if layer is not None and frame is None and len(layer.frames):  # not drawn yet: the frame shown now
        shown = [f for f in layer.frames if f.frame_number <= context.scene.frame_current]
        frame = max(shown, key=lambda f: f.frame_number) if shown else layer.frames[0]
    return (frame, [s for s in frame.strokes if len(s.points) >= 2]) if frame else (None, [])


def _local_points(obj, stroke):
    """A stroke's world-space points in the object's (armature) space, (n, 3)."""
    co = np.empty(3 * len(stroke.points), dtype=np.float32)
    stroke.points.foreach_get("co", co)
    inverse = np.array(obj.matrix_world.inverted())
    return co.reshape(-1, 3).astype(float) @ inverse[:3, :3].T + inverse[:3, 3]


def _after_lines_edit(obj, binding, started, select=None):
    _sync_line_settings(obj, binding)
    if select is not None:
        names = [item.name for item in obj.furrow.lines]
        obj.furrow.active_line = names.index(select) if select in names else len(names) - 1
    refresh(obj, started)



class FURROW_OT_add_line(_OnBoundObject, bpy.types.Operator):
    """Add a wrinkle line for each annotation stroke (draw them on the mesh with the Annotate tool,
    placement Surface), with the panel's defaults; or redraw the active line with the stroke"""
    bl_idname = "furrow.add_line_from_annotation"
    bl_label = "Add line from annotation"
    bl_options = {"REGISTER", "UNDO"}

    redraw: bpy.props.BoolProperty(name="Redraw active line", description="Replace the active line's points instead")
    keep_strokes: bpy.props.BoolProperty(name="Keep strokes", description="Keep the annotation strokes used")

    def execute(self, context):
        started = time.perf_counter()
        obj = context.active_object
        settings, binding = obj.furrow, binding_of(obj)
        frame, strokes = _annotation_strokes(context)
        if not strokes:
            self.report({"ERROR"}, "No annotation stroke: draw on the mesh with the Annotate tool (placement: Surface)")
            return {"CANCELLED"}
        points = [_local_points(obj, stroke) for stroke in strokes]
        try:
            if self.redraw:
                if not 0 <= settings.active_line < len(settings.lines):
                    self.report({"ERROR"}, "No active line to redraw")
                    return {"CANCELLED"}
                name = settings.lines[settings.active_line].name
                binding.redraw_line(name, points[0])
            else:
                optional = {"a0": settings.new_a0 or None, "h0": settings.new_h0 or None,
                            "joint": settings.new_joint or None, "parent_joint": settings.new_parent_joint or None}
                added = binding.add_strokes([(settings.new_name or "line", p) for p in points], **optional)
                name = added[-1]["name"]
        except furrow.Error as error:
            self.report({"ERROR"}, str(error))
            return {"CANCELLED"}
        if not self.keep_strokes:
            for stroke in strokes[:1] if self.redraw else strokes:
                frame.strokes.remove(stroke)
        _after_lines_edit(obj, binding, started, select=name)
        self.report({"INFO"}, f"{'Redrew' if self.redraw else 'Added'} {name}: {settings.last_update_ms:.0f} ms")
        return {"FINISHED"}


class FURROW_OT_delete_line(bpy.types.Operator):
    """Delete the active wrinkle line"""
    bl_idname = "furrow.delete_line"
    bl_label = "Delete line"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return _active_bound(context) and 0 <= context.active_object.furrow.active_line < len(context.active_object.furrow.lines)

    def execute(self, context):
        started = time.perf_counter()
        obj = context.active_object
        binding, name = binding_of(obj), obj.furrow.lines[obj.furrow.active_line].name
        try:
            furrow.lines.remove_line(binding.graph, name, node=binding.lines_node, check=(binding.mesh_plug,))
        except furrow.Error as error:
            self.report({"ERROR"}, str(error))
            return {"CANCELLED"}
        _after_lines_edit(obj, binding, started)
        return {"FINISHED"}


def _renames(text):
    rules = []
    for rule in filter(None, (r.strip() for r in text.split(","))):
        source, sep, target = rule.partition("=")
        if not sep or not source:
            raise furrow.GraphError(f"rename '{rule}' is not FROM=TO (e.g. l_=r_)")
        rules.append((source, target))
    return rules


class FURROW_OT_mirror_lines(_OnBoundObject, bpy.types.Operator):
    """Mirror the rig's lines across a plane of its model space: onto another mesh file, written as
    a new rig that reads it (as `furrow lines mirror`); or, without one, onto this mesh, added
    to this rig (a symmetric mesh; rename so the names differ)"""
    bl_idname = "furrow.mirror_lines"
    bl_label = "Mirror lines"
    bl_options = {"REGISTER", "UNDO"}

    plane: bpy.props.EnumProperty(name="Plane", items=[("x", "X = 0", ""), ("y", "Y = 0", ""), ("z", "Z = 0", "")],
                                  description="Mirror plane through the origin of the rig's (glTF) model space")
    align_centers: bpy.props.BoolProperty(name="Align centres", description="Move the reflected lines by the offset "
                                          "between the meshes' bounding-box centres (the WebXR hands: 2 mm)")
    rename: bpy.props.StringProperty(name="Rename", description="FROM=TO rules, comma-separated, for line and joint names")
    target: bpy.props.StringProperty(name="Other mesh", subtype="FILE_PATH", description="Empty: this mesh")
    output: bpy.props.StringProperty(name="Output rig", subtype="FILE_PATH", description="The mirrored rig (with Other mesh)")

    def execute(self, context):
        started = time.perf_counter()
        obj = context.active_object
        binding = binding_of(obj)
        try:
            renames = _renames(self.rename)
            if self.target:
                if not self.output:
                    raise furrow.GraphError("give the output rig file for the mirrored lines")
                records = mirrored_rig(binding.rig_path, binding.lines(), self.plane, bpy.path.abspath(self.target),
                                       bpy.path.abspath(self.output), self.align_centers, renames)
                self.report({"INFO"}, f"Mirrored {len(records)} lines into {self.output}")
                return {"FINISHED"}
            rest = furrow.lines.base_mesh(binding.graph, binding.lines_node)
            records = furrow.lines.mirror_lines(binding.graph, self.plane, rest, renames=renames, node=binding.lines_node)
            binding.set_lines(binding.lines() + records)
            try:
                binding.mesh()
            except furrow.Error:
                binding.set_lines(binding.lines()[:-len(records)])
                raise
        except furrow.Error as error:
            self.report({"ERROR"}, str(error))
            return {"CANCELLED"}
        _after_lines_edit(obj, binding, started)
        return {"FINISHED"}


# ----- overlay: the lines drawn over the wrinkled mesh (POST_VIEW, no depth test)
_draw_handle = None


def _tag_redraw():
    for window in getattr(bpy.context.window_manager, "windows", []):
        for area in window.screen.areas:
            if area.type == "VIEW_3D":
                area.tag_redraw()


def overlay_world_segments(obj):
    """(2k, 3) world-space end points of the overlay's segments for a bound object, or None."""
    binding = binding_of(obj)
    if binding is None or not obj.furrow.show_overlay:
        return None
    local = binding.overlay_segments()
    m = np.array(obj.matrix_world)
    return local @ m[:3, :3].T + m[:3, 3]


def _draw_overlay():
    import gpu
    from gpu_extras.batch import batch_for_shader
    shader = gpu.shader.from_builtin("3D_UNIFORM_COLOR")
    for obj in bpy.context.scene.objects:
        if not obj.furrow.bound or not obj.visible_get():
            continue
        try:
            segments = overlay_world_segments(obj)
        except furrow.Error:
            continue
        if segments is None or not len(segments):
            continue
        batch = batch_for_shader(shader, "LINES", {"pos": segments.astype(np.float32).tolist()})
        gpu.state.line_width_set(2.0)
        shader.bind()
        shader.uniform_float("color", (1.0, 0.35, 0.1, 1.0))
        batch.draw(shader)


class FURROW_UL_lines(bpy.types.UIList):
    def draw_item(self, context, layout, data, item, icon, active_data, active_propname, index):
        layout.label(text=item.name)
        layout.label(text=item.joint or "-")


class FURROW_PT_panel(bpy.types.Panel):
    bl_label = "Furrow"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "Furrow"

    def draw(self, context):
        layout = self.layout
        obj = context.active_object
        if obj is None or not obj.furrow.bound:
            layout.operator(FURROW_OT_bind.bl_idname)
            return
        settings = obj.furrow
        layout.label(text=os.path.basename(settings.rig_path))
        layout.prop(settings, "armature")
        if settings.error:
            layout.label(text=settings.error, icon="ERROR")
        row = layout.row()
        row.operator(FURROW_OT_update.bl_idname)
        row.operator(FURROW_OT_rebuild.bl_idname)
        column = layout.column(align=True)
        column.prop(settings, "wrinkle_mode")
        column.prop(settings, "skinning")
        layout.prop(settings, "show_overlay")
        layout.template_list("FURROW_UL_lines", "", settings, "lines", settings, "active_line")
        row = layout.row(align=True)
        row.operator(FURROW_OT_delete_line.bl_idname, icon="X")
        row.operator(FURROW_OT_mirror_lines.bl_idname, icon="MOD_MIRROR")
        if 0 <= settings.active_line < len(settings.lines):
            item = settings.lines[settings.active_line]
            column = layout.column(align=True)
            for name in ("a0", "h0", "reach", "taper", "joint"):
                column.prop(item, name)
            layout.operator(FURROW_OT_add_line.bl_idname, text="Redraw from annotation").redraw = True
        if settings.last_update_ms:
            layout.label(text=f"Last edit: {settings.last_update_ms:.0f} ms"
                              f"{' (new topology)' if settings.last_update_topology else ''}")
        box = layout.box()
        box.label(text="New lines (Annotate tool, placement Surface)")
        for name in ("new_name", "new_a0", "new_h0"):
            box.prop(settings, name)
        box.prop_search(settings, "new_joint", settings.armature.data, "bones")
        box.prop_search(settings, "new_parent_joint", settings.armature.data, "bones")
        box.operator(FURROW_OT_add_line.bl_idname, icon="GREASEPENCIL")


@persistent
def _on_frame_change(scene, depsgraph=None):
    for obj in scene.objects:
        if obj.furrow.bound:
            evaluate(obj, depsgraph)


@persistent
def _on_depsgraph_update(scene, depsgraph=None):
    if _evaluating:
        return
    for obj in scene.objects:
        if obj.furrow.bound:
            evaluate(obj, depsgraph)  # a no-op unless the armature's pose changed


@persistent
def _on_load(*_):
    _bindings.clear()


classes = (FurrowLine, FurrowSettings, FURROW_OT_bind, FURROW_OT_update, FURROW_OT_rebuild,
           FURROW_OT_add_line, FURROW_OT_delete_line, FURROW_OT_mirror_lines, FURROW_UL_lines, FURROW_PT_panel)
handlers = ((bpy.app.handlers.frame_change_post, _on_frame_change),
            (bpy.app.handlers.depsgraph_update_post, _on_depsgraph_update),
            (bpy.app.handlers.load_post, _on_load))


def _menu_entry(self, context):
    self.layout.operator(FURROW_OT_bind.bl_idname)


def register():
    for cls in classes:
        bpy.utils.register_class(cls)
    bpy.types.Object.furrow = bpy.props.PointerProperty(type=FurrowSettings)
    for handler_list, handler in handlers:
        if handler not in handler_list:
            handler_list.append(handler)
    bpy.types.VIEW3D_MT_object.append(_menu_entry)
    global _draw_handle
    if not bpy.app.background:  # no viewport to draw in headless
        _draw_handle = bpy.types.SpaceView3D.draw_handler_add(_draw_overlay, (), "WINDOW", "POST_VIEW")


def unregister():
    global _draw_handle
    if _draw_handle is not None:
        bpy.types.SpaceView3D.draw_handler_remove(_draw_handle, "WINDOW")
        _draw_handle = None
    bpy.types.VIEW3D_MT_object.remove(_menu_entry)
    for handler_list, handler in handlers:
        if handler in handler_list:
            handler_list.remove(handler)
    del bpy.types.Object.furrow
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
    _bindings.clear()
