# Renders a close-up of the evaluated Furrow body (a glTF from `furrow eval samples/body_rig.json`)
# around one joint, with Blender's Cycles on the CPU. Scene, material and camera framing are
# render_hand.py's; only the view differs.
#
#   blender -b --python tools/render/render_body.py -- --glb FILE --frame N --joint BONE
#       --from SIDE --out PNG [--radius 0.12] [--samples 48] [--size 640x480] [--threads 2]
#
# The camera looks at the body's vertices within --radius of the joint's head (posed), from the
# body's front, back, left or right, or between two of them (front-left: the inner left elbow of an
# arm bent forward).
# Blender turns glTF's Y-up into Z-up: the body's front (glTF +z) is Blender's -y.
# Lighting: a sun key grazing from above at --key-elevation (default 20 degrees over the view
# plane) so that horizontal creases show a lit and a shaded flank, and a fill sun from the camera.
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import render_hand as rh  # noqa: E402  (also sets numpy.bool for the glTF importer)

import bpy  # noqa: E402
from mathutils import Vector  # noqa: E402


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="render_body.py", description="Cycles close-up of the Furrow body around a joint.")
    p.add_argument("--glb", required=True, help="glTF / glb written by furrow eval")
    p.add_argument("--frame", type=float, default=0.0, help="animation frame (time = frame / fps)")
    p.add_argument("--fps", type=float, default=24.0)
    p.add_argument("--joint", required=True, help="bone whose head the view centres on (e.g. B_ForeArm_Left)")
    p.add_argument("--from", dest="side", default="front",
                   help="where the camera stands: front, back, left, right (the body's), or two joined by '-' (front-left)")
    p.add_argument("--radius", type=float, default=0.12, help="vertices within this distance (m) of the joint frame the view")
    p.add_argument("--out", required=True)
    p.add_argument("--samples", type=int, default=48)
    p.add_argument("--size", default="640x480")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--key-elevation", type=float, default=20.0)
    args = p.parse_args(argv)
    try:
        args.width, args.height = (int(v) for v in args.size.lower().split("x"))
    except ValueError:
        raise SystemExit("render_body: --size must be WIDTHxHEIGHT, got %r" % args.size)
    return args


def main():
    args = parse_args()
    meshes = rh.import_hand(args.glb, args.fps)
    scene = bpy.context.scene
    rh.set_frame(args.frame)
    rh.setup_render(scene, args)
    mat = rh.skin_material(0.0, "BURLEY")
    for o in meshes:
        o.data.materials.clear()
        o.data.materials.append(mat)
    heads = rh.bone_heads([args.joint])
    if args.joint not in heads:
        raise SystemExit("render_body: the file has no bone %r" % args.joint)
    points, _ = rh.evaluated_vertices(meshes)
    near = points[((points - heads[args.joint]) ** 2).sum(1) < args.radius ** 2]
    if len(near) < 10:
        raise SystemExit("render_body: fewer than 10 vertices within %g m of %s" % (args.radius, args.joint))
    # Camera positions of the body's sides in Blender's axes; the camera looks the other way.
    sides = {"front": Vector((0, -1, 0)), "back": Vector((0, 1, 0)), "left": Vector((1, 0, 0)), "right": Vector((-1, 0, 0))}
    try:
        forward = -sum((sides[s] for s in args.side.split("-")), Vector((0, 0, 0))).normalized()
    except KeyError:
        raise SystemExit("render_body: --from %r: use front, back, left, right or two joined by '-'" % args.side)
    up = Vector((0, 0, 1))
    rh.place_camera(scene, near, forward, up, focal_mm=85, margin=1.05)
    elevation = math.radians(args.key_elevation)
    rh.add_sun(scene, "key", (up * math.cos(elevation) - forward * math.sin(elevation)).normalized(), 4.0, angle_deg=6.0)
    rh.add_sun(scene, "fill", (-forward + Vector((0.3, 0, 0.2))).normalized(), 1.0, angle_deg=40.0)
    scene.render.filepath = args.out
    rh.log("rendering %dx%d, %d samples" % (args.width, args.height, args.samples))
    bpy.ops.render.render(write_still=True)
    rh.log("wrote %s" % args.out)


if __name__ == "__main__":
    main()
