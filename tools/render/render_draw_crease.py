"""The README's "draw your first crease" picture: the Furrow add-on bound to the WebXR hand in
Blender, one annotation stroke across the palm turned into a line (Add line from annotation),
the rig's lines drawn over the wrinkled mesh as the add-on's overlay shows them. Workbench
render (the viewport overlay is not rendered headless, so its segments, from the add-on's own
overlay_world_segments, become thin tubes).

    blender -b --factory-startup --python tools/render/render_draw_crease.py -- \\
        --source-dir . --module-dir build/release/host_adapters/python --out samples/renders/blender_draw_crease.png
"""
import argparse
import os
import sys

import numpy

numpy.bool = bool  # Debian's numpy 1.24 and Blender 3.4's glTF importer
import bpy  # noqa: E402
from mathutils import Vector  # noqa: E402


def parse_args():
    p = argparse.ArgumentParser(prog="render_draw_crease.py")
    p.add_argument("--source-dir", required=True)
    p.add_argument("--module-dir", required=True, help="folder holding the built furrow package")
    p.add_argument("--out", required=True)
    p.add_argument("--size", default="960x720")
    return p.parse_args(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])


def stroke_across_palm(obj, binding, furrow):
    """World points of a stroke 0.03 (UV) below the distal palmar crease, on the mesh as shown:
    what the Annotate tool with placement Surface records."""
    uv = numpy.array(binding.lines()[0]["points"]) + numpy.array([0.0, 0.03])
    uv = numpy.concatenate([numpy.linspace(a, b, 4, endpoint=False) for a, b in zip(uv[:-1], uv[1:])] + [uv[-1:]])
    m = binding.mesh()
    local = binding.armature_positions(furrow.SurfaceProjector(m.positions, m.uvs, m.triangles).lift(uv, -1))
    world = numpy.array(obj.matrix_world)
    return local.reshape(-1, 3) @ world[:3, :3].T + world[:3, 3]


def annotate(points):
    scene = bpy.context.scene
    scene.grease_pencil = scene.grease_pencil or bpy.data.grease_pencils.new("Annotations")
    layer = scene.grease_pencil.layers.new("Note", set_active=True)
    stroke = layer.frames.new(scene.frame_current).strokes.new()
    stroke.points.add(len(points))
    stroke.points.foreach_set("co", numpy.asarray(points, dtype=numpy.float32).ravel())


def tubes(segments, radius):
    """A curve object with one poly spline per overlay segment, bevelled to `radius`."""
    curve = bpy.data.curves.new("furrow_lines", "CURVE")
    curve.dimensions, curve.bevel_depth = "3D", radius
    for a, b in zip(segments[0::2], segments[1::2]):
        spline = curve.splines.new("POLY")
        spline.points.add(1)
        spline.points[0].co, spline.points[1].co = (*a, 1.0), (*b, 1.0)
    obj = bpy.data.objects.new("furrow_lines", curve)
    bpy.context.scene.collection.objects.link(obj)
    obj.color = (1.0, 0.35, 0.1, 1.0)
    return obj


def main():
    args = parse_args()
    sys.path[:0] = [args.module_dir, os.path.join(args.source_dir, "host_adapters", "blender"),
                    os.path.join(args.source_dir, "tools", "render")]
    import furrow_blender
    from furrow_blender import binding as binding_module, ui
    from render_hand import place_camera
    bpy.ops.wm.read_factory_settings(use_empty=True)
    furrow_blender.register()
    bpy.ops.import_scene.gltf(filepath=os.path.join(args.source_dir, "samples", "assets", "left.glb"))
    armature = next(o for o in bpy.data.objects if o.type == "ARMATURE")
    bpy.ops.furrow.bind(filepath=os.path.join(args.source_dir, "samples", "hand_rig.json"), armature=armature.name)
    obj = bpy.data.objects["hand_rig_wrinkled"]
    bpy.context.view_layer.objects.active = obj
    binding = ui._bindings[obj.name]
    annotate(stroke_across_palm(obj, binding, binding_module.furrow))
    obj.furrow.new_name = "my-first-crease"
    assert bpy.ops.furrow.add_line_from_annotation() == {"FINISHED"}, obj.furrow.error
    print(f"render_draw_crease: added {binding.lines()[-1]} in {obj.furrow.last_update_ms:.0f} ms")
    tubes(ui.overlay_world_segments(obj), radius=0.00025)

    scene = bpy.context.scene
    width, height = (int(v) for v in args.size.split("x"))
    scene.render.resolution_x, scene.render.resolution_y = width, height
    scene.render.engine = "BLENDER_WORKBENCH"
    shading = scene.display.shading
    shading.light, shading.color_type = "STUDIO", "OBJECT"
    obj.color = (0.78, 0.62, 0.55, 1.0)
    co = numpy.empty(3 * len(obj.data.vertices), dtype=numpy.float32)
    obj.data.vertices.foreach_get("co", co)
    world = numpy.array(obj.matrix_world)
    points = co.reshape(-1, 3).astype(float) @ world[:3, :3].T + world[:3, 3]
    place_camera(scene, points, -Vector((1, 0, 0)), Vector((0, 0, -1)), focal_mm=85, margin=1.08)
    scene.render.filepath = os.path.abspath(args.out)
    bpy.ops.render.render(write_still=True)
    print(f"render_draw_crease: wrote {args.out}")


main()
