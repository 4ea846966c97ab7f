"""Furrow for Blender: animated skin wrinkles from a Furrow rig, driven by an armature.

Bind a rig (View3D > Object > Bind Furrow rig, or the Furrow tab of the N panel) with the
armature selected: the add-on builds the wrinkled mesh once from the rig's topology, then on
every frame change and pose edit sets the rig's pose from the pose bones, evaluates it and writes
the vertex positions. The Furrow tab lists the rig's wrinkle lines; editing a line's a0, h0,
reach, taper or joint rebuilds the wrinkled mesh.
"""
bl_info = {
    "name": "Furrow wrinkles",
    "author": "Furrow",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > Furrow; View3D > Object > Bind Furrow rig",
    "description": "Animated skin wrinkles from a Furrow rig bound to an armature",
    "category": "Animation",
}

if "ui" in locals():  # F8 / script reload
    import importlib
    importlib.reload(binding)  # noqa: F821
    importlib.reload(ui)  # noqa: F821
else:
    from . import binding, ui


def register():
    ui.register()


def unregister():
    ui.unregister()
