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
  D. Drawing lines: an annotation stroke made here on the palm (points lifted onto the shown mesh
     by this script from UV points it chose) becomes a line whose UV path is within 1e-4 of those
     points; a0 / h0 / redraw edits re-evaluate only the edited line's group (region, remesh and
     merge rebuiltGroups; none for h0, which keeps the topology) and the edit -> updated Blender
     mesh time is printed; the drawn line's record has the fields of furrow.line_fields() only;
     Delete line; Mirror lines onto right.glb equals `furrow lines mirror`; the overlay lies on
     the shown mesh.
  E. The panel's Wrinkle mode and Skinning: posedDistance, then dual quaternions, give the mesh
     `furrow eval --mode ... --skinning ...` gives for the same pose (1e-5); the choice survives a
     rebind (a .blend reopened), and "As the rig" brings back the rig file's own mesh.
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


def rebuilt(graph):
    return {node: list(graph.get(f"{node}.rebuiltGroups")) for node in ("region", "remesh", "merge")}


def only_its_group(graph, line, what):
    """Checks that region, remesh and merge rebuilt the group of line index `line` only."""
    expected = [graph.get("lines.lineSet").line_groups[line]]
    groups = rebuilt(graph)
    check(all(g == expected for g in groups.values()), f"{what}: region, remesh and merge rebuilt only group {expected} ({groups})")


def timing(graph):
    seconds = {n: graph.statistics(n)["seconds"] for n in graph.node_names()}
    return ", ".join(f"{n} {1e3 * t:.1f}" for n, t in seconds.items() if t > 0) + " ms"


# ----- D. drawing lines
def lift_on_blender_mesh(obj, uv_points):
    """World points of UV points (glTF convention) on the object's Blender mesh: the UV triangle
    containing each point (brute force over every triangle) and the same barycentric weights on
    the triangle's world positions. This script's own location, independent of the add-on."""
    mesh = obj.data
    loops = np.empty(len(mesh.loops), dtype=np.int32)
    mesh.loops.foreach_get("vertex_index", loops)
    uv = np.empty(2 * len(mesh.loops), dtype=np.float32)
    mesh.uv_layers[0].data.foreach_get("uv", uv)
    uv = uv.reshape(-1, 3, 2).astype(float)
    uv[:, :, 1] = 1.0 - uv[:, :, 1]  # Blender's v up -> glTF's v down
    corners = world_coordinates(obj)[loops.reshape(-1, 3)]
    out = []
    for p in uv_points:
        a, b, c = uv[:, 0], uv[:, 1], uv[:, 2]
        d = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
        w1 = ((p[0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (p[1] - a[:, 1]) * (c[:, 0] - a[:, 0])) / d
        w2 = ((b[:, 0] - a[:, 0]) * (p[1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (p[0] - a[:, 0])) / d
        w = np.stack([1 - w1 - w2, w1, w2], axis=1)
        inside = np.flatnonzero((w >= -1e-12).all(axis=1) & (np.abs(d) > 0))
        f = inside[0]
        out.append(w[f] @ corners[f])
    return np.array(out)


def annotate(points):
    """An annotation stroke with these world points, as the Annotate tool (placement Surface) makes."""
    scene = bpy.context.scene
    if scene.grease_pencil is None:
        scene.grease_pencil = bpy.data.grease_pencils.new("Annotations")
    notes = scene.grease_pencil
    layer = notes.layers.active or notes.layers.new("Note", set_active=True)
    frame = next((f for f in layer.frames if f.frame_number == scene.frame_current), None)
    frame = frame or layer.frames.new(scene.frame_current)
    stroke = frame.strokes.new()
    stroke.points.add(len(points))
    stroke.points.foreach_set("co", np.asarray(points, dtype=np.float32).ravel())
    return frame


def drawing_lines(args, obj, ui, furrow, size):
    binding = ui._bindings[obj.name]
    graph = binding.graph
    bpy.context.view_layer.objects.active = obj
    # D1. A stroke across the palm, below the distal palmar crease (UV points chosen here).
    palm = np.array(graph.get("lines.lines")[0]["points"]) + np.array([0.0, 0.03])
    expected = np.concatenate([np.linspace(a, b, 4, endpoint=False) for a, b in zip(palm[:-1], palm[1:])] + [palm[-1:]])
    frame = annotate(lift_on_blender_mesh(obj, expected))
    count = len(graph.get("lines.lines"))
    obj.furrow.new_name = "drawn"
    result = bpy.ops.furrow.add_line_from_annotation()
    check(result == {"FINISHED"} and obj.furrow.error == "", f"add line from annotation finished ({result}, {obj.furrow.error})")
    records = graph.get("lines.lines")
    check(len(records) == count + 1 and records[-1]["name"] == "drawn", f"one line added ({len(records)} lines)")
    error = np.abs(np.array(records[-1]["points"]) - expected).max()
    check(error < 1e-4, f"D1. the annotation stroke's UV path is within 1e-4 of the expected (max error {error:.2e})")
    fields = furrow.line_fields()
    keys, required = {f["key"] for f in fields}, {f["key"] for f in fields if f["required"]}
    check(required <= set(records[-1]) <= keys, f"the drawn line's record has fields of furrow.line_fields() only "
          f"({sorted(records[-1])})")
    check(len(frame.strokes) == 0, "the used annotation stroke is removed")
    check(len(obj.furrow.lines) == count + 1 and obj.furrow.lines[obj.furrow.active_line].name == "drawn",
          "the panel lists the new line, active")
    print(f"info add line -> Blender mesh updated: {obj.furrow.last_update_ms:.1f} ms; joint "
          f"{records[-1].get('joint')} / {records[-1].get('parentJoint')}; rebuilt {rebuilt(graph)}")
    expect_mesh_is_the_rigs(obj, graph, size, "after adding")

    # D2. a0 of the new line, h0, and a redrawn stroke: only its group; h0 keeps the topology.
    line = len(records) - 1
    item = obj.furrow.lines[line]
    graph.reset_statistics()
    item.a0 = item.a0 * 1.1
    only_its_group(graph, line, "a0 of the drawn line")
    check(obj.furrow.last_update_topology, "an a0 edit rewrites the topology")
    print(f"info a0 slider edit -> Blender mesh updated: {obj.furrow.last_update_ms:.1f} ms ({timing(graph)})")
    before = len(obj.data.vertices)
    graph.reset_statistics()
    item.h0 = item.h0 * 1.5
    groups = rebuilt(graph)
    check(all(g == [] for g in groups.values()), f"an h0 edit rebuilds no region, mesh or merge group ({groups})")
    check(not obj.furrow.last_update_topology and len(obj.data.vertices) == before, "an h0 edit keeps the topology")
    print(f"info h0 slider edit -> Blender mesh updated: {obj.furrow.last_update_ms:.1f} ms ({timing(graph)})")
    expect_mesh_is_the_rigs(obj, graph, size, "after the h0 edit")
    moved = expected + np.array([0.0, 0.004])
    annotate(lift_on_blender_mesh(obj, moved))
    graph.reset_statistics()
    result = bpy.ops.furrow.add_line_from_annotation(redraw=True)
    records = graph.get("lines.lines")
    error = np.abs(np.array(records[line]["points"]) - moved).max()
    check(result == {"FINISHED"} and error < 1e-4, f"a redrawn stroke replaces the line's points (max error {error:.2e})")
    only_its_group(graph, line, "redrawing the line")
    print(f"info redrawn stroke -> Blender mesh updated: {obj.furrow.last_update_ms:.1f} ms ({timing(graph)})")

    # D3. The overlay lies on the shown mesh.
    segments = ui.overlay_world_segments(obj)
    surface = world_coordinates(obj)
    loops = np.empty(len(obj.data.loops), dtype=np.int32)
    obj.data.loops.foreach_get("vertex_index", loops)
    uv = np.array(graph.mesh("merge.merged").uvs)
    projector = furrow.SurfaceProjector(surface, uv, loops.reshape(-1, 3))
    distance = max(projector.closest(p)["distance"] for p in segments[::7])
    check(len(segments) > 0 and distance < 1e-5 * size, f"D3. the overlay's {len(segments) // 2} segments lie on the mesh "
          f"(max distance {distance:.2e})")

    # D4. Delete line.
    obj.furrow.active_line = line
    result = bpy.ops.furrow.delete_line()
    names = graph.get("lines.lineNames")
    check(result == {"FINISHED"} and "drawn" not in names and len(names) == count, f"Delete line removed it ({len(names)} lines)")
    print(f"info delete the last line -> Blender mesh updated: {obj.furrow.last_update_ms:.1f} ms; rebuilt {rebuilt(graph)}")
    expect_mesh_is_the_rigs(obj, graph, size, "after deleting")
    # Deleting a line in the middle renumbers every line after it: only the groups of its group's
    # other lines are built; the renumbered ones keep their regions, meshes and merged parts.
    victim = len(names) // 3
    group_of = list(graph.get("lines.lineSet").line_groups)
    members = [m for m, g in enumerate(group_of) if g == group_of[victim]]
    graph.reset_statistics()
    obj.furrow.active_line = victim
    victim_name = names[victim]
    result = bpy.ops.furrow.delete_line()
    names = graph.get("lines.lineNames")
    check(result == {"FINISHED"} and victim_name not in names and len(names) == count - 1,
          f"Delete line removed the line in the middle, {victim_name} ({len(names)} lines)")
    renumbered = {m - (m > victim) for m in members if m != victim}
    expected = sorted({g for m, g in enumerate(graph.get("lines.lineSet").line_groups) if m in renumbered})
    groups = rebuilt(graph)
    check(all(g == expected for g in groups.values()),
          f"deleting {victim_name} (line {victim}) built only the groups of its group's other lines, {expected} ({groups})")
    print(f"info delete a line in the middle ({victim_name}) -> Blender mesh updated: {obj.furrow.last_update_ms:.1f} ms; "
          f"rebuilt {groups} ({timing(graph)})")
    expect_mesh_is_the_rigs(obj, graph, size, "after deleting a line in the middle")

    # D5. Mirror lines onto the right hand equals `furrow lines mirror` on the same lines.
    right = os.path.join(args.source_dir, "samples", "assets", "right.glb")
    out = os.path.join(args.work_dir, "mirrored_in_blender.json")
    result = bpy.ops.furrow.mirror_lines(plane="x", align_centers=True, target=right, output=out, rename="-pip=-PIP")
    check(result == {"FINISHED"} and os.path.exists(out), f"Mirror lines wrote {out} ({result})")
    ours = lines_of(out)
    cli = cli_mirror(args, graph.get("lines.lines"), right)
    check(ours is not None and ours == cli and any(r["name"] == "index-PIP" for r in ours),
          f"D5. Mirror lines in Blender equals furrow lines mirror ({len(ours or [])} lines)")
    mirrored = furrow.load_rig(out)
    check(len(mirrored.mesh("merge.merged").positions) > 0, "the mirrored rig loads and merges on the right hand")


def lines_of(rig):
    with open(rig) as f:
        return next(n for n in json.load(f)["nodes"] if n["type"] == "wrinkleLines")["values"]["lines"]


def cli_mirror(args, records, right):
    """`furrow lines mirror` of the sample rig with these lines (a copy beside links to its folders)."""
    folder = os.path.join(args.work_dir, "cli_mirror")
    os.makedirs(folder, exist_ok=True)
    for item in ("assets", "poses"):
        if not os.path.exists(os.path.join(folder, item)):
            os.symlink(os.path.join(args.source_dir, "samples", item), os.path.join(folder, item))
    with open(os.path.join(args.source_dir, "samples", "hand_rig.json")) as f:
        rig = json.load(f)
    next(n for n in rig["nodes"] if n["type"] == "wrinkleLines")["values"]["lines"] = records
    with open(os.path.join(folder, "rig.json"), "w") as f:
        json.dump(rig, f)
    out = os.path.join(folder, "right.json")
    run = subprocess.run([args.cli, "lines", "mirror", os.path.join(folder, "rig.json"), "--plane", "x", "--align-centers",
                          "--to", right, "--out", out, "--rename", "-pip=-PIP"], capture_output=True, text=True)
    check(run.returncode == 0, f"furrow lines mirror ran ({run.stderr.strip()[:300]})")
    return lines_of(out) if run.returncode == 0 else None


def evaluation_choices(args, obj, ui, rig, pose_file, frame, shown, tolerance):
    """E. The panel's choices against `furrow eval` with the same flags, at `frame` (the current
    one, whose mesh `shown` holds). Returns the binding, which a rebind here replaces."""
    def cli_mesh(*flags):
        pattern = os.path.join(args.work_dir, "choice_%04d.obj")
        run = subprocess.run([args.cli, "eval", rig, "--pose", pose_file, "--frames", f"{frame}:{frame}",
                              "--fps", str(bpy.context.scene.render.fps), "--out", pattern, "--quiet", *flags],
                             capture_output=True, text=True)
        check(run.returncode == 0, f"furrow eval {' '.join(flags)} ran ({run.stderr.strip()[:300]})")
        return read_obj_positions(pattern % frame) @ GLTF_TO_BLENDER.T if run.returncode == 0 else None

    def expect_cli(flags, what):
        evaluated, held = cli_mesh(*flags), world_coordinates(obj)
        ok = evaluated is not None and evaluated.shape == held.shape
        error = np.abs(evaluated - held).max() if ok else float("inf")
        check(obj.furrow.error == "" and error < tolerance,
              f"E. {what}: the Blender mesh is furrow eval {' '.join(flags)}'s (max error {error:.2e}; {obj.furrow.error})")
        return held

    check(obj.furrow.wrinkle_mode == "RIG" and obj.furrow.skinning == "RIG", "a new binding evaluates as the rig says")
    obj.furrow.wrinkle_mode = "posedDistance"
    check(ui._bindings[obj.name].choice("mode") == "posedDistance", "the panel's Wrinkle mode reached the deformer")
    posed = expect_cli(("--mode", "posedDistance"), "Wrinkle mode posedDistance")
    moved = np.abs(posed - shown).max()
    check(moved > 1e-4 * np.ptp(shown, axis=0).max(), f"posedDistance moves the bent creases ({moved:.2e})")
    del ui._bindings[obj.name]  # as after reopening a .blend: the binding is made again from the settings
    ui.evaluate(obj, force=True)
    check(ui._bindings[obj.name].choice("mode") == "posedDistance", "the Wrinkle mode survives a rebind")
    expect_cli(("--mode", "posedDistance"), "after the rebind")
    obj.furrow.skinning = "dqs"
    check(ui._bindings[obj.name].choice("method") == "dqs", "the panel's Skinning reached the skin node")
    dual = expect_cli(("--mode", "posedDistance", "--skinning", "dqs"), "Skinning dqs")
    moved = np.abs(dual - posed).max()
    check(moved > 1e-4 * np.ptp(shown, axis=0).max(), f"dual quaternions move the bent fingers ({moved:.2e})")
    obj.furrow.wrinkle_mode = obj.furrow.skinning = "RIG"
    binding = ui._bindings[obj.name]
    check((binding.choice("mode"), binding.choice("method")) == ("restSpace", "lbs"), "As the rig brings back its values")
    error = np.abs(world_coordinates(obj) - shown).max()
    check(error < tolerance, f"E. As the rig: the rig's own mesh again (max error {error:.2e})")
    return binding


def expect_mesh_is_the_rigs(obj, graph, size, what):
    shown = graph.mesh("skin.mesh")
    held = world_coordinates(obj)
    ok = len(held) == shown.vertex_count and len(obj.data.polygons) == shown.triangle_count
    error = np.abs(held - shown.positions @ GLTF_TO_BLENDER.T).max() if ok else float("inf")
    check(ok and error < 1e-5 * size, f"{what}: the Blender mesh is the rig's ({len(held)} vertices, max error {error:.2e})")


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
    binding = evaluation_choices(args, obj, ui, rig, pose_file, FRAMES[-1], held[FRAMES[-1]], tolerance)
    graph = binding.graph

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
    graph.reset_statistics()
    item.a0 = old_a0 * 1.1
    check(obj.furrow.error == "", f"line edit evaluated without error ({obj.furrow.error})")
    check(abs(graph.get("lines.lines")[0]["a0"] - old_a0 * 1.1) < 1e-9, "the edit reached the lines node's Json")
    only_its_group(graph, 0, "a0 of line 0")
    print(f"info a0 edit -> Blender mesh updated: {obj.furrow.last_update_ms:.1f} ms (new topology: "
          f"{obj.furrow.last_update_topology}; {timing(graph)})")
    rebuilt = graph.mesh("skin.mesh")
    check(len(obj.data.vertices) == rebuilt.vertex_count == graph.get("merge.vertexCount"),
          f"rebuilt mesh: {old_count} -> {len(obj.data.vertices)} vertices, as the rig's merge")
    merged = graph.mesh("merge.merged")
    error = np.abs(world_coordinates(obj) - rebuilt.positions @ GLTF_TO_BLENDER.T).max()
    check(error < tolerance, f"rebuilt mesh holds the rig's positions (max error {error:.2e})")
    kept = (merged.base_vertex >= 0) & (merged.wrinkle_line < 0)
    error = np.abs(world_coordinates(obj)[kept] - deformed_source(source)[merged.base_vertex[kept]]).max()
    check(error < tolerance, f"rebuilt mesh: A. Blender's deformation at unwrinkled vertices, max error {error:.2e}")

    drawing_lines(args, obj, ui, binding_module.furrow, size)

    addon_utils.disable("furrow_blender", default_set=True)
    check(not any(h.__module__.startswith("furrow_blender") for h in bpy.app.handlers.frame_change_post),
          "disabling the add-on removes its handlers")

    print(f"{len(failures)} failure(s)")
    if failures:
        sys.exit(1)


main()
