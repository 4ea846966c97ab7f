"""Runs inside Blender 3.4 (run_blender_test.py starts it): the Furrow add-on installed from its
zip, bound to the imported WebXR hand, posed over several frames.

Checked, with tolerances relative to the mesh size (its largest extent):
  A. Blender's own armature deformation of the imported glTF mesh equals the add-on's vertices at
     every vertex the merge kept from the input and no wrinkle moves (1e-5): checks the add-on's
     pose conversion against Blender itself, sharing no code with it.
  B. `furrow eval` of the same poses, exported by this script as a glTF-convention pose file
     (joint transforms computed here from the pose bones and the glb's own inverse bind matrices,
     parsed here), equals every vertex Blender holds (1e-5): checks the wrinkles too.
  C. A pose edit without a frame change updates the mesh (depsgraph handler); editing a line's a0
     in the panel's properties rebuilds the mesh with the rig's new topology.
"""
import argparse
import json
import math
import os
import struct
import subprocess
import sys
import time

import numpy

numpy.bool = bool  # Debian's numpy 1.24 and Blender 3.4's glTF importer
import numpy as np  # noqa: E402

import addon_utils  # noqa: E402
import bpy  # noqa: E402
from mathutils import Quaternion  # noqa: E402

GLTF_TO_BLENDER = np.array([[1.0, 0, 0], [0, 0, -1], [0, 1, 0]])  # glTF Y up -> Blender Z up
FRAMES = [1, 2, 3, 4]
# Bone -> (axis in the bone's rest frame, degrees at the last frame); every line's driving joint
# is among them, and the bends differ so a mix-up of bones would show.
BENDS = {
    "index-finger-phalanx-proximal": ((1, 0, 0), 40.0),
    "middle-finger-phalanx-proximal": ((1, 0, 0), 50.0),
    "ring-finger-phalanx-proximal": ((1, 0, 0), 35.0),
    "pinky-finger-phalanx-proximal": ((1, 0, 0), 45.0),
    "index-finger-phalanx-intermediate": ((1, 0, 0), 30.0),
    "middle-finger-phalanx-intermediate": ((0, 0, 1), 25.0),
    "thumb-metacarpal": ((0, 0, 1), 20.0),
    "thumb-phalanx-proximal": ((1, 0, 0), 30.0),
}

failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)


# ----- glb parsing (independent of the add-on and of the module)
def read_glb(path):
    data = open(path, "rb").read()
    length = struct.unpack_from("<I", data, 12)[0]
    document = json.loads(data[20:20 + length])
    binary = data[20 + length + 8:]
    return document, binary


def local_matrix(node):
    if "matrix" in node:
        return np.array(node["matrix"], dtype=float).reshape(4, 4).T
    x, y, z, w = node.get("rotation", [0, 0, 0, 1])
    r = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                  [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                  [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    m = np.eye(4)
    m[:3, :3] = r * np.array(node.get("scale", [1, 1, 1]))
    m[:3, 3] = node.get("translation", [0, 0, 0])
    return m


def skin_of(document, binary):
    """Joint names, their scene-graph parents' global transforms and inverse bind matrices."""
    nodes = document["nodes"]
    parent = {c: i for i, n in enumerate(nodes) for c in n.get("children", [])}

    def global_matrix(i):
        return np.eye(4) if i is None else global_matrix(parent.get(i)) @ local_matrix(nodes[i])

    skin = document["skins"][0]
    accessor = document["accessors"][skin["inverseBindMatrices"]]
    view = document["bufferViews"][accessor["bufferView"]]
    start = view.get("byteOffset", 0) + accessor.get("byteOffset", 0)
    ibm = np.frombuffer(binary, dtype="<f4", count=16 * accessor["count"], offset=start)
    ibm = ibm.astype(float).reshape(-1, 4, 4).transpose(0, 2, 1)  # column-major in the file
    names = [nodes[j]["name"] for j in skin["joints"]]
    parents = [global_matrix(parent.get(j)) for j in skin["joints"]]
    return names, parents, ibm


def rotation_quaternion_xyzw(m):
    u, _, vt = np.linalg.svd(m)
    r = u @ vt
    t = np.trace(r)
    if t > 0:
        s = 2 * math.sqrt(1 + t)
        q = [(r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s, s / 4]
    else:
        i = int(np.argmax(np.diag(r)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2 * math.sqrt(1 + r[i, i] - r[j, j] - r[k, k])
        q = [0.0] * 4
        q[i], q[j], q[k], q[3] = s / 4, (r[j, i] + r[i, j]) / s, (r[k, i] + r[i, k]) / s, (r[k, j] - r[j, k]) / s
    q = np.array(q)
    return (q / np.linalg.norm(q)).tolist()


def exported_pose_key(frame, armature_eval, names, parents, ibm):
    """The pose Blender shows, in glTF channel form: per joint, the local TRS that makes the glTF
    skinning matrix equal Blender's deformation delta of that bone."""
    c = np.eye(4)
    c[:3, :3] = GLTF_TO_BLENDER
    world = np.array(armature_eval.matrix_world)
    joints = {}
    for name, parent_global, inverse_bind in zip(names, parents, ibm):
        bone = armature_eval.pose.bones[name]
        delta = world @ np.array(bone.matrix) @ np.linalg.inv(np.array(bone.bone.matrix_local)) @ np.linalg.inv(world)
        posed = np.linalg.inv(c) @ delta @ c @ np.linalg.inv(inverse_bind)
        local = np.linalg.inv(parent_global) @ posed
        joints[name] = {"rotation": rotation_quaternion_xyzw(local[:3, :3]), "translation": local[:3, 3].tolist()}
    return {"frame": float(frame), "joints": joints}


# ----- Blender helpers
def world_coordinates(obj, mesh=None):
    mesh = mesh or obj.data
    co = np.empty(3 * len(mesh.vertices), dtype=np.float32)
    mesh.vertices.foreach_get("co", co)
    m = np.array(obj.matrix_world)
    return co.reshape(-1, 3).astype(float) @ m[:3, :3].T + m[:3, 3]


def deformed_source(source):
    depsgraph = bpy.context.evaluated_depsgraph_get()
    evaluated = source.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    try:
        return world_coordinates(evaluated, mesh)
    finally:
        evaluated.to_mesh_clear()


def read_obj_positions(path):
    with open(path) as f:
        return np.array([[float(v) for v in line.split()[1:4]] for line in f if line.startswith("v ")])


def main():
    parser = argparse.ArgumentParser()
    for name in ("--zip", "--cli", "--source-dir", "--work-dir"):
        parser.add_argument(name, required=True)
    args = parser.parse_args(sys.argv[sys.argv.index("--") + 1:])
    glb = os.path.join(args.source_dir, "samples", "assets", "left.glb")
    rig = os.path.join(args.source_dir, "samples", "hand_rig.json")

    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=glb)
    armature = next(o for o in bpy.data.objects if o.type == "ARMATURE")
    source = next(o for o in bpy.data.objects if o.type == "MESH")
    scene = bpy.context.scene
    scene.frame_set(0)

    # Install from the zip, as a user would, into the private user-scripts folder.
    bpy.ops.preferences.addon_install(filepath=args.zip, overwrite=True)
    addon_utils.enable("furrow_blender", default_set=True, handle_error=lambda e: failures.append(str(e)))
    import furrow_blender
    from furrow_blender import binding as binding_module, ui
    check(furrow_blender.__file__.startswith(os.environ["BLENDER_USER_SCRIPTS"]),
          f"add-on imported from the installed zip ({furrow_blender.__file__})")
    check(binding_module.furrow.__file__.startswith(os.environ["BLENDER_USER_SCRIPTS"]),
          f"furrow module imported from the add-on ({binding_module.furrow.__file__})")

    with open("/proc/self/maps") as f:
        loaded = sorted({line.split()[-1] for line in f if "libfurrow_" in line})
    check(loaded and all(p.startswith(os.environ["BLENDER_USER_SCRIPTS"]) for p in loaded),
          f"the Furrow libraries loaded are the zip's, one copy each ({len(loaded)}: {loaded[:2]}...)")

    result = bpy.ops.furrow.bind(filepath=rig, armature=armature.name)
    check(result == {"FINISHED"}, f"bind operator finished ({result})")
    obj = bpy.data.objects["hand_rig_wrinkled"]
    binding = ui._bindings[obj.name]
    graph = binding.graph
    merged = graph.mesh("merge.merged")
    check(len(obj.data.vertices) == merged.vertex_count and len(obj.data.polygons) == merged.triangle_count,
          f"wrinkled mesh has the merge's topology ({len(obj.data.vertices)} vertices, {len(obj.data.polygons)} triangles)")
    check(np.allclose(binding.armature_from_gltf[:3, :3], GLTF_TO_BLENDER, atol=1e-5),
          f"fitted axes are the importer's Y-up -> Z-up (residual {binding.fit_residual:.2e})")
    check(len(obj.furrow.lines) == len(graph.get("lines.lines")), f"panel lists the {len(obj.furrow.lines)} lines")

    size = np.ptp(merged.positions, axis=0).max()
    tolerance = 1e-5 * size
    names, parents, ibm = skin_of(*read_glb(glb))

    # Base vertices the merge kept, away from every wrinkle: Blender's own skinning applies there.
    kept = (merged.base_vertex >= 0) & (merged.wrinkle_line < 0)
    base = merged.base_vertex[kept]
    rest_source = world_coordinates(source)
    rest_rig = graph.mesh("hand.mesh").positions @ GLTF_TO_BLENDER.T
    check(len(rest_source) == len(rest_rig) and np.abs(rest_source - rest_rig).max() < tolerance,
          "the importer kept the glTF vertex order (rest positions match)")

    for frame in FRAMES:
        for bone_name, (axis, degrees) in BENDS.items():
            bone = armature.pose.bones[bone_name]
            bone.rotation_mode = "QUATERNION"
            bone.rotation_quaternion = Quaternion(axis, math.radians(degrees * frame / FRAMES[-1]))
            bone.keyframe_insert("rotation_quaternion", frame=frame)

    keys, held, previous, seconds = [], {}, world_coordinates(obj), 0.0
    for frame in FRAMES:
        start = time.perf_counter()
        scene.frame_set(frame)
        seconds += time.perf_counter() - start
        depsgraph = bpy.context.evaluated_depsgraph_get()
        held[frame] = world_coordinates(obj)
        check(np.abs(held[frame] - previous).max() > 1e-3 * size, f"frame {frame}: the frame handler moved the mesh")
        previous = held[frame]
        blender = deformed_source(source)
        error = np.abs(held[frame][kept] - blender[base]).max()
        check(error < tolerance, f"frame {frame}: A. Blender's deformation at {kept.sum()} unwrinkled vertices, "
              f"max error {error:.2e} (tolerance {tolerance:.2e})")
        keys.append(exported_pose_key(frame, armature.evaluated_get(depsgraph), names, parents, ibm))
    print(f"info frame_set with the Furrow handler: {1e3 * seconds / len(FRAMES):.1f} ms per frame "
          f"({len(obj.data.vertices)} vertices)")
    depths = np.array(graph.get("solver.depth"))
    rest_depths = np.array([line["h0"] for line in graph.get("lines.lines")])
    check(np.abs(depths - rest_depths).max() > 0.1 * rest_depths.max(), "the bends drive the wrinkle depths")

    pose_file = os.path.join(args.work_dir, "blender_pose.json")
    with open(pose_file, "w") as f:
        json.dump({"format": 1, "fps": float(scene.render.fps), "keys": keys}, f)
    pattern = os.path.join(args.work_dir, "eval_%04d.obj")
    run = subprocess.run([args.cli, "eval", rig, "--pose", pose_file, "--frames", f"{FRAMES[0]}:{FRAMES[-1]}",
                          "--fps", str(scene.render.fps), "--out", pattern, "--quiet"],
                         capture_output=True, text=True)
    check(run.returncode == 0, f"furrow eval ran ({run.returncode}: {run.stderr.strip()[:300]})")
    if run.returncode == 0:
        for frame in FRAMES:
            evaluated = read_obj_positions(pattern % frame) @ GLTF_TO_BLENDER.T
            if evaluated.shape != held[frame].shape:
                check(False, f"frame {frame}: furrow eval gave {evaluated.shape[0]} vertices, Blender holds {held[frame].shape[0]}")
                continue
            error = np.abs(evaluated - held[frame]).max()
            check(error < tolerance, f"frame {frame}: B. furrow eval at all {len(evaluated)} vertices, "
                  f"max error {error:.2e} (tolerance {tolerance:.2e})")

    # C1. A pose edit without a frame change: the depsgraph handler updates the mesh.
    before = world_coordinates(obj)
    armature.pose.bones["index-finger-phalanx-proximal"].rotation_quaternion = Quaternion((1, 0, 0), math.radians(10))
    bpy.context.view_layer.update()
    after = world_coordinates(obj)
    check(np.abs(after - before).max() > 1e-3 * size, "a pose edit updates the mesh (depsgraph handler)")
    error = np.abs(after[kept] - deformed_source(source)[base]).max()
    check(error < tolerance, f"after the pose edit: A. max error {error:.2e}")

    # C2. Editing a line in the panel's properties rebuilds the mesh with the new topology.
    item = obj.furrow.lines[0]
    old_a0, old_count = item.a0, len(obj.data.vertices)
    item.a0 = old_a0 * 1.5
    check(obj.furrow.error == "", f"line edit evaluated without error ({obj.furrow.error})")
    check(abs(graph.get("lines.lines")[0]["a0"] - old_a0 * 1.5) < 1e-9, "the edit reached the lines node's Json")
    rebuilt = graph.mesh("skin.mesh")
    check(len(obj.data.vertices) == rebuilt.vertex_count == graph.get("merge.vertexCount"),
          f"rebuilt mesh: {old_count} -> {len(obj.data.vertices)} vertices, as the rig's merge")
    merged = graph.mesh("merge.merged")
    error = np.abs(world_coordinates(obj) - rebuilt.positions @ GLTF_TO_BLENDER.T).max()
    check(error < tolerance, f"rebuilt mesh holds the rig's positions (max error {error:.2e})")
    kept = (merged.base_vertex >= 0) & (merged.wrinkle_line < 0)
    error = np.abs(world_coordinates(obj)[kept] - deformed_source(source)[merged.base_vertex[kept]]).max()
    check(error < tolerance, f"rebuilt mesh: A. Blender's deformation at unwrinkled vertices, max error {error:.2e}")

    addon_utils.disable("furrow_blender", default_set=True)
    check(not any(h.__module__.startswith("furrow_blender") for h in bpy.app.handlers.frame_change_post),
          "disabling the add-on removes its handlers")

    print(f"{len(failures)} failure(s)")
    if failures:
        sys.exit(1)


main()
