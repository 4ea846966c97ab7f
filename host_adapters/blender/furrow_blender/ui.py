"""Blender side: properties, the Bind / Update / Rebuild operators, the N-panel with the rig's
lines, and the frame-change / depsgraph handlers that re-evaluate bound rigs."""
import os

import bpy
from bpy.app.handlers import persistent

from .binding import Binding, furrow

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
        if len(settings.lines):
            _apply_line_settings(obj, binding)
        _bindings[obj.name] = binding
    return binding


def _apply_line_settings(obj, binding):
    records = binding.lines()
    for item in obj.furrow.lines:
        if item.index < len(records):
            record = records[item.index]
            record.update(a0=item.a0, h0=item.h0, taper=item.taper)
            if item.reach > 0:
                record["reach"] = item.reach
            else:
                record.pop("reach", None)
            if item.joint:
                record["joint"] = item.joint
            else:
                record.pop("joint", None)
    binding.set_lines(records)


def _sync_line_settings(obj, binding):
    global _syncing
    _syncing = True
    try:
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
    """New mesh data from the rig's current topology (after a line edit), swapped in."""
    binding = binding_of(obj)
    old = obj.data
    binding.set_pose_from(obj.furrow.armature.pose.bones)
    obj.data = binding.build_mesh_data(bpy, old.name)
    for material in old.materials:
        obj.data.materials.append(material)
    if old.users == 0:
        bpy.data.meshes.remove(old)
    binding.last_signature = None
    evaluate(obj, force=True)


def _line_changed(item, context):
    if _syncing:
        return
    obj = item.id_data
    binding = binding_of(obj)
    if binding is None:
        return
    try:
        _apply_line_settings(obj, binding)
        rebuild(obj)
        obj.furrow.error = ""
    except furrow.Error as error:
        obj.furrow.error = str(error)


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
    error: bpy.props.StringProperty(options={"HIDDEN"})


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


class FURROW_OT_update(bpy.types.Operator):
    """Evaluate the rig for the current pose and write the vertex positions"""
    bl_idname = "furrow.update"
    bl_label = "Update Furrow mesh"

    @classmethod
    def poll(cls, context):
        return context.active_object is not None and context.active_object.furrow.bound

    def execute(self, context):
        evaluate(context.active_object, context.evaluated_depsgraph_get(), force=True)
        return {"FINISHED"}


class FURROW_OT_rebuild(bpy.types.Operator):
    """Rebuild the wrinkled mesh from the rig (new topology)"""
    bl_idname = "furrow.rebuild"
    bl_label = "Rebuild Furrow mesh"

    @classmethod
    def poll(cls, context):
        return context.active_object is not None and context.active_object.furrow.bound

    def execute(self, context):
        rebuild(context.active_object)
        return {"FINISHED"}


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
        layout.template_list("FURROW_UL_lines", "", settings, "lines", settings, "active_line")
        if 0 <= settings.active_line < len(settings.lines):
            item = settings.lines[settings.active_line]
            column = layout.column(align=True)
            for name in ("a0", "h0", "reach", "taper", "joint"):
                column.prop(item, name)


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
           FURROW_UL_lines, FURROW_PT_panel)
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


def unregister():
    bpy.types.VIEW3D_MT_object.remove(_menu_entry)
    for handler_list, handler in handlers:
        if handler in handler_list:
            handler_list.remove(handler)
    del bpy.types.Object.furrow
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
    _bindings.clear()
