"""A Furrow rig bound to a Blender armature: pose conversion, evaluation, mesh data.

Coordinates. The rig evaluates in glTF model space (metres, Y up). Blender's glTF importer puts
the skeleton in armature space with Z up and may re-orient the bones (bone heuristics), so bone
axes are not joint axes. Two things are therefore measured, not assumed:

* `armature_from_gltf` (4x4 similarity, normally the Y-up -> Z-up rotation): fitted at bind time
  between the rig's joint origins in the bind pose (inverse bind matrices, inverted) and the
  bones' rest heads in armature space.
* per bone, the pose delta D = pose_bone.matrix @ bone.matrix_local^-1 (armature space): the
  transform Blender's armature modifier applies to rest vertices near that bone, whatever the
  bone's axes. In glTF space it is D' = A^-1 D A (A = armature_from_gltf), and the joint's
  model-space target is D' @ inverse_bind^-1, so that the rig's skinning matrix
  G @ inverse_bind equals D' exactly. These targets go to the pose node with space="model".

The wrinkled mesh's vertices are written in armature space (the object is parented to the
armature), positions A @ p for the rig's p, with one foreach_set: no per-vertex Python loop.
"""
import os

import numpy as np

try:  # inside the add-on zip the module ships as a subpackage
    from . import furrow
except ImportError:  # developing: the built module on sys.path
    import furrow

GLTF_TO_BLENDER = np.array([[1.0, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]])


def fit_similarity(source, target):
    """4x4 similarity M (rotation, uniform scale, translation) minimising |M source - target|
    (Umeyama 1991); returns (M, rms residual). source, target: (n, 3), n >= 3, not collinear."""
    ms, mt = source.mean(axis=0), target.mean(axis=0)
    s, t = source - ms, target - mt
    u, d, vt = np.linalg.svd(t.T @ s / len(source))
    sign = np.diag([1.0, 1.0, np.sign(np.linalg.det(u @ vt))])
    rotation = u @ sign @ vt
    scale = np.trace(np.diag(d) @ sign) / (s ** 2).sum(axis=1).mean()
    m = np.eye(4)
    m[:3, :3] = scale * rotation
    m[:3, 3] = mt - scale * rotation @ ms
    residual = np.sqrt(((source @ m[:3, :3].T + m[:3, 3] - target) ** 2).sum(axis=1).mean())
    return m, residual


def quaternions_xyzw(r):
    """Unit quaternions (x, y, z, w) of (n, 3, 3) rotation matrices: the eigenvector of the
    largest eigenvalue of Bar-Itzhack's symmetric 4 x 4 matrix (exact for rotations, robust for
    all of them at once, no branch per matrix)."""
    k = np.empty(r.shape[:-2] + (4, 4))
    k[..., 0, 0] = r[..., 0, 0] - r[..., 1, 1] - r[..., 2, 2]
    k[..., 1, 1] = r[..., 1, 1] - r[..., 0, 0] - r[..., 2, 2]
    k[..., 2, 2] = r[..., 2, 2] - r[..., 0, 0] - r[..., 1, 1]
    k[..., 3, 3] = r[..., 0, 0] + r[..., 1, 1] + r[..., 2, 2]
    k[..., 0, 1] = k[..., 1, 0] = r[..., 1, 0] + r[..., 0, 1]
    k[..., 0, 2] = k[..., 2, 0] = r[..., 2, 0] + r[..., 0, 2]
    k[..., 1, 2] = k[..., 2, 1] = r[..., 2, 1] + r[..., 1, 2]
    k[..., 0, 3] = k[..., 3, 0] = r[..., 2, 1] - r[..., 1, 2]
    k[..., 1, 3] = k[..., 3, 1] = r[..., 0, 2] - r[..., 2, 0]
    k[..., 2, 3] = k[..., 3, 2] = r[..., 1, 0] - r[..., 0, 1]
    return np.linalg.eigh(k)[1][..., -1]  # eigh: ascending eigenvalues, unit eigenvectors


def nearest_rotations(m):
    """The rotations closest to (n, 3, 3) matrices (drops scale and float32 drift)."""
    u, _, vt = np.linalg.svd(m)
    u[np.linalg.det(u @ vt) < 0, :, -1] *= -1
    return u @ vt


def matrices_of(collection, name):
    """(n, 4, 4) float64 copies of a matrix property of every item (one foreach_get; Blender
    stores matrices column-major)."""
    flat = np.empty(16 * len(collection), dtype=np.float32)
    collection.foreach_get(name, flat)
    return flat.reshape(-1, 4, 4).transpose(0, 2, 1).astype(float)


def _node_of_type(graph, node_type, preferred):
    if preferred in graph and graph.node_type(preferred) == node_type:
        return preferred
    names = [n for n in graph.node_names() if graph.node_type(n) == node_type]
    return names[-1] if names else None


def _plug_of(node, plug):
    return f"{node}.{plug}" if node else None


class Binding:
    """A rig graph driven by one armature. Raises furrow.Error (RigLoadError, GraphError,
    ComputeError) with the graph's message when the rig cannot be loaded or evaluated."""

    def __init__(self, rig_path, armature):
        self.rig_path = rig_path
        self.graph = furrow.load_rig(rig_path)
        g = self.graph
        self.pose_node = _node_of_type(g, "pose", "pose")
        self.lines_node = _node_of_type(g, "wrinkleLines", "lines")
        skin = _node_of_type(g, "skin", "skin")
        merge = _node_of_type(g, "merge", "merge")
        if skin is None and merge is None:
            raise furrow.GraphError(f"{rig_path}: the rig has no skin or merge node to show")
        self.mesh_plug = f"{skin}.mesh" if skin else f"{merge}.merged"
        # The evaluation choices the panel offers, and the rig file's own values to go back to.
        self._choice_plugs = {"mode": _plug_of(_node_of_type(g, "wrinkleDeformer", "deformer"), "mode"),
                              "method": _plug_of(skin, "method")}
        self._rig_choices = {kind: g.get(plug) for kind, plug in self._choice_plugs.items() if plug}
        self.joint_names, self.bind_pose = [], np.zeros((0, 4, 4))
        if self.pose_node:
            g.set(f"{self.pose_node}.file", "")  # the armature drives the pose from now on
            skeleton = g.get(f"{self.pose_node}.skeleton").skeleton
            self.joint_names = list(skeleton["joints"])
            self.bind_pose = np.linalg.inv(skeleton["inverse_bind"])  # joint frames at bind time
        self.armature_from_gltf, self.fit_residual = self._fit_axes(armature)
        self.gltf_from_armature = np.linalg.inv(self.armature_from_gltf)
        # Joints with a pose bone of the same name: their rows in pose.bones, and the inverse of
        # the bones' rest matrices (armature space), fixed at bind time like the topology.
        pose_bones = armature.pose.bones
        rows = {bone.name: i for i, bone in enumerate(pose_bones)}
        self.posed_joints = [j for j, name in enumerate(self.joint_names) if name in rows]
        self.bone_rows = np.array([rows[self.joint_names[j]] for j in self.posed_joints], dtype=int)
        rest = np.array([np.array(pose_bones[i].bone.matrix_local) for i in self.bone_rows]).reshape(-1, 4, 4)
        self.rest_inverse = np.linalg.inv(rest)
        self.last_signature = None
        self.written_triangles = None  # the topology last written to the Blender mesh
        self._overlay_key, self._overlay = None, None

    def _fit_axes(self, armature):
        bones = armature.data.bones
        pairs = [(self.bind_pose[j][:3, 3], np.array(bones[name].head_local))
                 for j, name in enumerate(self.joint_names) if name in bones]
        if len(pairs) >= 3:
            source, target = (np.array(p) for p in zip(*pairs))
            if np.linalg.matrix_rank(source - source.mean(axis=0), tol=1e-9) >= 2:
                return fit_similarity(source, target)
        return GLTF_TO_BLENDER.copy(), float("nan")

    # ----- pose
    def pose_targets(self, pose_bones):
        """Model-space (glTF) rotation and translation per joint from the pose bones of the
        same names, as {name: (x, y, z, w)} and {name: (x, y, z)}; joints without a bone keep
        their rest transforms. Vectorised: one foreach_get, no per-bone matrix objects."""
        return self.targets_from(matrices_of(pose_bones, "matrix"))

    def targets_from(self, pose_matrices):
        if not self.posed_joints:
            return {}, {}
        a, a_inv = self.armature_from_gltf, self.gltf_from_armature
        delta = pose_matrices[self.bone_rows] @ self.rest_inverse
        target = a_inv @ delta @ a @ self.bind_pose[self.posed_joints]
        quaternions = quaternions_xyzw(nearest_rotations(target[:, :3, :3]))
        names = [self.joint_names[j] for j in self.posed_joints]
        return dict(zip(names, quaternions)), dict(zip(names, target[:, :3, 3]))

    def signature(self, pose_bones):
        flat = np.empty(16 * len(pose_bones), dtype=np.float32)
        pose_bones.foreach_get("matrix", flat)
        return flat.tobytes()

    def set_pose_from(self, pose_bones):
        if self.pose_node:
            rotations, translations = self.pose_targets(pose_bones)
            self.graph.set_pose(rotations, translations, node=self.pose_node, space="model")

    # ----- evaluation choices
    def choice(self, kind):
        """The value the rig evaluates with: kind 'mode' (wrinkleDeformer.mode: restSpace,
        skinnedNormal, posedDistance) or 'method' (skin.method: lbs, dqs); None without the node."""
        plug = self._choice_plugs[kind]
        return self.graph.get(plug) if plug else None

    def set_choice(self, kind, value=None):
        """Sets an evaluation choice (see choice); value None brings back the rig file's own.
        Raises furrow.GraphError naming the plug when the rig lacks the node or refuses the value."""
        plug = self._choice_plugs[kind]
        if plug is None:
            node_type = "wrinkleDeformer" if kind == "mode" else "skin"
            raise furrow.GraphError(f"{self.rig_path}: the rig has no {node_type} node to set the {kind} of")
        self.graph.set(plug, self._rig_choices[kind] if value is None else value)

    # ----- mesh
    def mesh(self):
        return self.graph.mesh(self.mesh_plug)

    def armature_positions(self, positions):
        """(N, 3) glTF positions -> flat float32 armature-space coordinates for foreach_set."""
        a = self.armature_from_gltf
        return (positions @ a[:3, :3].T + a[:3, 3]).astype(np.float32).ravel()

    def write_positions(self, mesh_data):
        positions = self.mesh().positions
        if len(mesh_data.vertices) != positions.shape[0]:
            raise furrow.GraphError(
                f"mesh '{mesh_data.name}' has {len(mesh_data.vertices)} vertices, the rig "
                f"{positions.shape[0]}: rebuild it (the rig's topology changed)")
        mesh_data.vertices.foreach_set("co", self.armature_positions(positions))
        mesh_data.update()

    def build_mesh_data(self, bpy, name):
        """A new bpy mesh with the rig's topology and UVs (TEXCOORD_0, v flipped to Blender's)."""
        data = bpy.data.meshes.new(name)
        self.fill_mesh_data(data)
        return data

    def fill_mesh_data(self, data):
        """Writes the rig's current mesh into `data` (cleared first): vertices, triangles, UVs."""
        m = self.mesh()
        triangles = np.ascontiguousarray(m.triangles, dtype=np.int32)
        n, f = m.vertex_count, m.triangle_count
        data.clear_geometry()
        data.vertices.add(n)
        data.loops.add(3 * f)
        data.polygons.add(f)
        data.vertices.foreach_set("co", self.armature_positions(m.positions))
        data.loops.foreach_set("vertex_index", triangles.ravel())
        data.polygons.foreach_set("loop_start", np.arange(0, 3 * f, 3, dtype=np.int32))
        data.polygons.foreach_set("loop_total", np.full(f, 3, dtype=np.int32))
        data.polygons.foreach_set("use_smooth", np.ones(f, dtype=bool))
        if m.uvs is not None:
            uv = m.uvs[triangles.ravel()].astype(np.float32)
            uv[:, 1] = 1.0 - uv[:, 1]
            layer = data.uv_layers[0] if len(data.uv_layers) else data.uv_layers.new(name="UVMap")
            layer.data.foreach_set("uv", uv.ravel())
        data.update(calc_edges=True)
        self.written_triangles = triangles

    def update_mesh_data(self, data):
        """Brings `data` to the rig's current mesh: only the vertex positions when the topology is
        the one written last (an h0, taper or joint edit, a pose), else everything, in place (the
        object keeps its mesh datablock, materials and modifiers). Returns True if the topology
        was rewritten."""
        m = self.mesh()
        same = (self.written_triangles is not None and len(data.vertices) == m.vertex_count
                and np.array_equal(self.written_triangles, m.triangles))
        if same:
            self.write_positions(data)
            return False
        self.fill_mesh_data(data)
        return True

    # ----- overlay
    def overlay_segments(self, samples_per_segment=8):
        """The rig's lines on the mesh as it is now, for drawing: (2k, 3) float32 armature-space
        end points of k segments (GPU 'LINES'). Each line's UV polyline, subdivided, is located
        once per topology on the merged mesh's UV layout (triangle + barycentric, a
        furrow.UvLocator: no 3-D tree or charts to build) and interpolated on the current (posed,
        wrinkled) positions."""
        m = self.mesh()
        key = (m.vertex_count, m.triangle_count, len(self.lines()), repr(self.lines()))
        if self._overlay_key != key:
            self._overlay_key, self._overlay = key, self._locate_lines(m, samples_per_segment)
        triangles, barycentric, pairs = self._overlay
        if len(pairs) == 0:
            return np.zeros((0, 3), dtype=np.float32)
        corners = np.asarray(m.positions)[np.asarray(m.triangles)[triangles]]  # (n, 3, 3)
        points = np.einsum("nk,nkd->nd", barycentric, corners)
        return self.armature_positions(points[pairs.ravel()]).reshape(-1, 3)

    def _locate_lines(self, m, samples_per_segment):
        locator = furrow.UvLocator(m.uvs, m.triangles)
        triangles, barycentric, pairs, start = [], [], [], 0
        for record in self.lines():
            uv = np.asarray(record["points"], dtype=float)
            t = np.linspace(0.0, 1.0, samples_per_segment, endpoint=False)
            dense = np.concatenate([a + t[:, None] * (b - a) for a, b in zip(uv[:-1], uv[1:])] + [uv[-1:]])
            located = locator.locate(dense)
            triangles.append(located["triangle"])
            barycentric.append(located["barycentric"])
            pairs.extend((start + i, start + i + 1) for i in range(len(dense) - 1))
            start += len(dense)
        if not triangles:
            return np.zeros(0, dtype=int), np.zeros((0, 3)), np.zeros((0, 2), dtype=int)
        return np.concatenate(triangles), np.concatenate(barycentric), np.array(pairs, dtype=int)

    # ----- lines
    def lines(self):
        """The lines node's records (list of dicts), or [] without a lines node."""
        return self.graph.get(f"{self.lines_node}.lines") if self.lines_node else []

    def set_lines(self, records):
        self.graph.set(f"{self.lines_node}.lines", records)

    def gltf_points(self, armature_points):
        """(n, 3) armature-space points -> the rig's model (glTF) space."""
        a = self.gltf_from_armature
        return np.asarray(armature_points, dtype=float) @ a[:3, :3].T + a[:3, 3]

    def add_strokes(self, strokes, **defaults):
        """Lines from strokes in armature space [(name, (n, 3))], mapped onto the mesh as shown
        (posed and wrinkled: where they were drawn), each joint chosen among the joints as posed
        now unless given (furrow.lines.add_strokes). Checked by evaluating the shown mesh."""
        surface = self.mesh()
        origins = None
        if self.pose_node:
            origins = self.graph.get(f"{self.pose_node}.pose").joint_transforms[:, :3, 3]
        strokes = [(name, self.gltf_points(points)) for name, points in strokes]
        return furrow.lines.add_strokes(self.graph, strokes, surface=surface, joint_origins=origins,
                                        node=self.lines_node, check=(self.mesh_plug,), **defaults)

    def redraw_line(self, name, armature_points, max_distance=0.0):
        """Replaces the points of line `name` by a stroke mapped onto the shown mesh (a projector on
        the part of it near the stroke: furrow.lines.map_strokes_near)."""
        mapped = furrow.lines.map_strokes_near(self.mesh(), [(name, 0, self.gltf_points(armature_points))], max_distance)[0]
        return furrow.lines.update_line(self.graph, name, {"points": mapped["uv"].tolist()},
                                        node=self.lines_node, check=(self.mesh_plug,))


def save_rig_as(graph, path):
    """Writes `graph` as a rig file at `path`, its relative path plugs (meshSource.file,
    pose.file, ...) rewritten relative to the new file's folder so that they still resolve."""
    base, folder = graph.base_directory, os.path.dirname(os.path.abspath(path))
    for node in graph.nodes:
        for plug in node.plugs:
            if plug.direction != "in" or not plug.is_path:
                continue
            value = graph.authored(plug.path)
            if isinstance(value, str) and value and not os.path.isabs(value):
                graph.set(plug.path, os.path.relpath(os.path.join(base, value), folder))
    graph.save_rig(path)


def mirrored_rig(rig_path, records, plane, target, output, align_centers=False, renames=()):
    """The rig at rig_path with `records` as its lines, mirrored onto the mesh file `target`
    (furrow.lines.mirror_lines, as `furrow lines mirror`), written to `output` reading `target`.
    Returns the mirrored records."""
    graph = furrow.load_rig(rig_path)
    node = furrow.lines.lines_node(graph)
    graph.set(f"{node}.lines", records)
    mirrored = furrow.lines.mirror_lines(graph, plane, furrow.lines.read_mesh(target), align_centers=align_centers,
                                         renames=renames, node=node)
    graph.set(f"{node}.lines", mirrored)
    source = graph.source_of(f"{node}.mesh").split(".")[0]
    graph.set(f"{source}.file", os.path.abspath(target))
    graph.get(f"{node}.lineSet")  # refuses a mirrored set that does not validate before writing
    save_rig_as(graph, output)
    return mirrored
