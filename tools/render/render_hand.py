# Renders the evaluated Furrow hand (a glTF from `furrow eval`) with Blender's Cycles on the CPU.
#
#   blender -b --python tools/render/render_hand.py -- --glb FILE --frame N --out PNG
#       [--view palm|crease|finger] [--samples 64] [--size 960x720] [--fps 24] [--threads 2]
#
# The glTF importer turns the skeleton animation into an armature action and the wrinkle morph
# targets into shape keys with animated values, so setting the scene frame plays both (shape keys
# before the armature, as glTF applies morph targets before skinning). The file's normals are
# dropped (import_shading='SMOOTH'): Blender recomputes them from the deformed surface, which is
# what makes the 0.2-0.4 mm wrinkle grooves visible in the shading.
#
# Views (the WebXR left hand: in glTF the fingers point to -y and the palm faces +x; Blender turns
# glTF's Y-up into Z-up, so in the scene the fingers point to -Z, the thumb to +Y, the palm to +X):
#   palm:   the whole hand from the palm side, fingers up;
#   crease: a close-up of the palm's creases (the palm centre, between wrist and finger bases);
#   finger: a close-up of the middle finger's palm side around its PIP crease.
# Lighting: a sun key (6 degree disc: soft-edged shadows) grazing the palm from the fingertip side,
# --key-elevation above the palm's plane (default 14 degrees), so the light crosses the transverse
# creases and each groove shows a lit and a shaded flank; a fill sun from the camera side at
# --fill-ratio of the key (40 degree disc); a neutral grey world. A key from the wrist side is
# shadowed by the heel of the hand (the palm is hollow); curled fingers shadow a fingertip key from
# about frame 18 of the fist, so the crease close-up is rendered at a slight flexion (frame 12).
# No denoiser: Debian's Blender is built without OpenImageDenoise, so subsurface adds some grain.
import argparse
import math
import sys
import time

import numpy

numpy.bool = bool  # Debian's numpy 1.24 dropped the alias the 3.4 glTF importer uses

import bpy  # noqa: E402
from mathutils import Matrix, Vector  # noqa: E402

T0 = time.time()


def log(message):
    print("[render_hand %6.1f s] %s" % (time.time() - T0, message), flush=True)


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="render_hand.py", description="Cycles render of the Furrow hand (palm view).")
    p.add_argument("--glb", required=True, help="glTF / glb written by furrow eval")
    p.add_argument("--frame", type=float, default=0.0, help="animation frame (time = frame / fps)")
    p.add_argument("--fps", type=float, default=24.0, help="frames per second of the animation (furrow: 24)")
    p.add_argument("--out", required=True, help="output PNG")
    p.add_argument("--view", choices=["palm", "crease", "finger"], default="palm")
    p.add_argument("--samples", type=int, default=64)
    p.add_argument("--size", default="960x720", help="WIDTHxHEIGHT in pixels")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--key-elevation", type=float, default=14.0, help="key light elevation above the palm plane, degrees")
    p.add_argument("--key-from", choices=["wrist", "fingers"], default="fingers",
                   help="side the grazing key comes from (flexed fingers shadow a key from the fingertips)")
    p.add_argument("--fill-ratio", type=float, default=0.25, help="fill strength / key strength")
    p.add_argument("--key-strength", type=float, default=4.0, help="key sun strength (W/m^2)")
    p.add_argument("--subsurface", type=float, default=0.05, help="Principled subsurface weight (0 = none; no denoiser here, so SSS adds grain)")
    p.add_argument("--sss-method", choices=["BURLEY", "RANDOM_WALK"], default="BURLEY",
                   help="subsurface method (Burley: several times cheaper than random walk on this scene)")
    a = p.parse_args(argv)
    try:
        a.width, a.height = (int(v) for v in a.size.lower().split("x"))
    except ValueError:
        p.error("--size must be WIDTHxHEIGHT, got %r" % a.size)
    if a.width <= 0 or a.height <= 0 or a.samples <= 0 or a.threads <= 0 or a.fps <= 0:
        p.error("--size, --samples, --threads and --fps must be positive")
    return a


def import_hand(path, fps):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = int(round(fps))  # before import: the importer keys frames at t * fps
    scene.render.fps_base = scene.render.fps / fps
    result = bpy.ops.import_scene.gltf(filepath=path, merge_vertices=True, import_shading="SMOOTH")
    if "FINISHED" not in result:
        raise SystemExit("render_hand: cannot import %s" % path)
    meshes = [o for o in scene.objects if o.type == "MESH"]
    if not meshes:
        raise SystemExit("render_hand: %s has no mesh" % path)
    for o in meshes:
        keys = o.data.shape_keys
        n_keys = len(keys.key_blocks) - 1 if keys else 0
        animated = bool(keys and keys.animation_data and keys.animation_data.action)
        log("mesh %s: %d vertices, %d faces, %d shape keys (%s)" % (
            o.name, len(o.data.vertices), len(o.data.polygons), n_keys, "animated" if animated else "static"))
        for poly in o.data.polygons:
            poly.use_smooth = True
        # The importer keeps seam copies apart when their file normals differ; weld them after
        # skinning so the recomputed smooth normals have no seams (10 um: far below the spacing).
        weld = o.modifiers.new("weld_seams", "WELD")
        weld.merge_threshold = 1e-5
        weld.mode = "ALL"
    for o in list(scene.objects) + [m.data.shape_keys for m in meshes if m.data.shape_keys]:
        ad = o.animation_data
        if ad and ad.action:
            log("action %s on %s: frames %.1f..%.1f" % (ad.action.name, o.name, *ad.action.frame_range))
    if not any(o.animation_data and o.animation_data.action for o in scene.objects):
        log("no animation: every frame shows the file's rest pose")
    return meshes


def set_frame(frame):
    whole = math.floor(frame)
    bpy.context.scene.frame_set(int(whole), subframe=frame - whole)


def evaluated_vertices(meshes):
    """World-space vertex positions and normals of the deformed meshes at the current frame."""
    depsgraph = bpy.context.evaluated_depsgraph_get()
    cos, nos = [], []
    for o in meshes:
        ev = o.evaluated_get(depsgraph)
        me = ev.to_mesh()
        co = numpy.empty(len(me.vertices) * 3)
        no = numpy.empty(len(me.vertices) * 3)
        me.vertices.foreach_get("co", co)
        me.vertices.foreach_get("normal", no)
        mw = numpy.array(ev.matrix_world)
        cos.append(co.reshape(-1, 3) @ mw[:3, :3].T + mw[:3, 3])
        nos.append(no.reshape(-1, 3) @ mw[:3, :3].T)
        ev.to_mesh_clear()
    return numpy.concatenate(cos), numpy.concatenate(nos)


def bone_heads(names):
    arm = next((o for o in bpy.context.scene.objects if o.type == "ARMATURE"), None)
    if arm is None:
        return {}
    out = {}
    for n in names:
        pb = arm.pose.bones.get(n)
        if pb:
            out[n] = numpy.array(arm.matrix_world @ pb.head)
    return out


def look_rotation(forward, up):
    """Camera rotation: local -Z along forward, local +Y towards up."""
    back = -forward.normalized()
    right = up.cross(back).normalized()
    true_up = back.cross(right)
    return Matrix((right, true_up, back)).transposed().to_quaternion()


def place_camera(scene, points, forward, up, focal_mm, margin):
    cam_data = bpy.data.cameras.new("camera")
    cam_data.lens = focal_mm
    cam_data.sensor_fit = "HORIZONTAL"
    cam_data.sensor_width = 36.0
    cam = bpy.data.objects.new("camera", cam_data)
    scene.collection.objects.link(cam)
    scene.camera = cam
    rot = look_rotation(forward, up)
    right = rot @ Vector((1, 0, 0))
    up_axis = rot @ Vector((0, 1, 0))
    f = numpy.array(forward.normalized())
    r, u = numpy.array(right), numpy.array(up_axis)
    centre = points.mean(0)
    x, y, depth = (points - centre) @ r, (points - centre) @ u, (points - centre) @ f
    mid = centre + r * (x.max() + x.min()) / 2 + u * (y.max() + y.min()) / 2
    half_w, half_h = (x.max() - x.min()) / 2 * margin, (y.max() - y.min()) / 2 * margin
    aspect = scene.render.resolution_x / scene.render.resolution_y
    tan_half = (cam_data.sensor_width / 2) / focal_mm  # horizontal
    distance = max(half_w / tan_half, half_h / (tan_half / aspect)) - depth.min()
    cam.location = Vector(mid - f * distance)
    cam.rotation_mode = "QUATERNION"
    cam.rotation_quaternion = rot
    cam_data.clip_start, cam_data.clip_end = distance * 0.05, distance * 10
    log("camera: %.3f m from the target, view %.1f x %.1f cm" % (distance, 200 * half_w, 200 * half_h))
    return cam


def add_sun(scene, name, direction_to_light, strength, angle_deg):
    data = bpy.data.lights.new(name, "SUN")
    data.energy = strength
    data.angle = math.radians(angle_deg)
    obj = bpy.data.objects.new(name, data)
    scene.collection.objects.link(obj)
    obj.rotation_mode = "QUATERNION"
    obj.rotation_quaternion = Vector(direction_to_light).to_track_quat("Z", "Y")  # sun shines along -Z
    return obj


def skin_material(subsurface, method):
    mat = bpy.data.materials.new("skin")
    mat.use_nodes = True
    bsdf = mat.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (0.80, 0.56, 0.46, 1.0)
    bsdf.inputs["Subsurface"].default_value = subsurface
    # Metres. Real skin scatters red light several mm; that would blur 0.3 mm grooves away, so the
    # radius is kept at a fraction of a groove's width scale (a few mm on red, less on green/blue).
    bsdf.inputs["Subsurface Radius"].default_value = (0.0020, 0.0008, 0.0004)
    bsdf.inputs["Subsurface Color"].default_value = (0.85, 0.45, 0.35, 1.0)
    bsdf.inputs["Roughness"].default_value = 0.45
    bsdf.inputs["Specular"].default_value = 0.35
    bsdf.inputs["Sheen"].default_value = 0.15
    bsdf.subsurface_method = method
    return mat


def setup_render(scene, args):
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = args.samples
    scene.cycles.use_adaptive_sampling = True
    scene.cycles.adaptive_threshold = 0.02
    # Light paths: an opaque skin under two suns needs few bounces; caustics add only noise.
    scene.cycles.max_bounces = 4
    scene.cycles.diffuse_bounces = 2
    scene.cycles.glossy_bounces = 1
    scene.cycles.transmission_bounces = 0
    scene.cycles.volume_bounces = 0
    scene.cycles.transparent_max_bounces = 2
    scene.cycles.caustics_reflective = False
    scene.cycles.caustics_refractive = False
    scene.cycles.adaptive_min_samples = max(8, args.samples // 4)
    scene.cycles.seed = 1  # deterministic noise pattern
    scene.cycles.use_denoising = False
    try:
        import _cycles
        if getattr(_cycles, "with_openimagedenoise", False):
            scene.cycles.use_denoising = True
            scene.cycles.denoiser = "OPENIMAGEDENOISE"
    except ImportError:
        pass
    log("denoiser: %s" % ("OpenImageDenoise" if scene.cycles.use_denoising else "none (Blender built without OIDN)"))
    scene.render.threads_mode = "FIXED"
    scene.render.threads = args.threads
    scene.render.resolution_x, scene.render.resolution_y = args.width, args.height
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = False
    scene.view_settings.view_transform = "Filmic"
    scene.view_settings.look = "Medium High Contrast"
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGB"
    scene.render.image_settings.color_depth = "8"
    world = bpy.data.worlds.new("world")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Color"].default_value = (0.18, 0.18, 0.19, 1.0)
    world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.35
    scene.world = world


def main():
    args = parse_args()
    log("importing %s" % args.glb)
    meshes = import_hand(args.glb, args.fps)
    scene = bpy.context.scene
    set_frame(args.frame)
    log("frame %g (t = %.3f s)" % (args.frame, args.frame / args.fps))
    setup_render(scene, args)
    mat = skin_material(args.subsurface, args.sss_method)
    for o in meshes:
        o.data.materials.clear()
        o.data.materials.append(mat)

    palm_normal, fingers = Vector((1, 0, 0)), Vector((0, 0, -1))
    points, _ = evaluated_vertices(meshes)
    if args.view == "palm":
        place_camera(scene, points, -palm_normal, fingers, focal_mm=85, margin=1.08)
    elif args.view == "finger":
        heads = bone_heads(["middle-finger-phalanx-intermediate"])
        if not heads:
            raise SystemExit("render_hand: --view finger needs the WebXR hand's middle-finger-phalanx-intermediate bone")
        d = points - heads["middle-finger-phalanx-intermediate"]
        in_plane = numpy.sqrt(d[:, 1] ** 2 + d[:, 2] ** 2)
        near = points[(in_plane < 0.014) & (d[:, 0] > -0.004)]
        place_camera(scene, near if len(near) > 10 else points, -palm_normal, fingers, focal_mm=100, margin=1.0)
    else:
        heads = bone_heads(["wrist", "middle-finger-phalanx-proximal", "index-finger-phalanx-proximal",
                            "pinky-finger-phalanx-proximal"])
        if len(heads) == 4:
            lo, hi = heads["wrist"], numpy.mean([heads[k] for k in heads if k != "wrist"], axis=0)
            centre = 0.35 * lo + 0.65 * hi  # nearer the finger bases: the distal creases
        else:  # no skeleton: the middle of the palm-side vertices
            centre = points[points[:, 0] > numpy.percentile(points[:, 0], 80)].mean(0)
        # Palm-side vertices within 4.5 cm of the palm centre (in the palm plane) frame the close-up.
        d = points - centre
        in_plane = numpy.sqrt(d[:, 1] ** 2 + d[:, 2] ** 2)
        near = points[(in_plane < 0.045) & (d[:, 0] > -0.01)]
        place_camera(scene, near if len(near) > 10 else points, -palm_normal, fingers, focal_mm=100, margin=1.0)

    elevation = math.radians(args.key_elevation)
    along = fingers if args.key_from == "fingers" else -fingers
    key_dir = along * math.cos(elevation) + palm_normal * math.sin(elevation)
    key_dir = key_dir + Vector((0, 0.25, 0)) * math.cos(elevation)  # a little from the thumb side
    add_sun(scene, "key", key_dir.normalized(), args.key_strength, angle_deg=6.0)
    fill_dir = (palm_normal + Vector((0, -0.3, 0.4))).normalized()
    add_sun(scene, "fill", fill_dir, args.key_strength * args.fill_ratio, angle_deg=40.0)

    scene.render.filepath = args.out
    log("rendering %dx%d, %d samples, %d threads" % (args.width, args.height, args.samples, args.threads))
    t = time.time()
    bpy.ops.render.render(write_still=True)
    log("wrote %s (render %.1f s)" % (args.out, time.time() - t))


if __name__ == "__main__":
    main()
