"""Wrinkle lines drawn on a surface, edited in a live rig graph: what `furrow lines add / remove /
mirror` does to a rig file (host_adapters/cli/lines_command.cpp), for a graph in memory. The
geometry is the C++ surface-stroke kernel (furrow.SurfaceProjector, furrow/mesh/surface_strokes.h);
this module only reads and writes the wrinkleLines node's `lines` records. The Blender add-on
uses it.

    import furrow
    rig = furrow.load_rig("samples/hand_rig.json")
    added = furrow.lines.add_strokes(rig, [("crease", points)])  # (n, 3) points, model space
    furrow.lines.remove_line(rig, "crease")
    other = furrow.lines.read_mesh("samples/assets/right.glb")
    records = furrow.lines.mirror_lines(rig, "x", other, align_centers=True)

Every edit is checked by evaluating the lines node's lineSet (and any plugs given as `check`);
if that fails the previous records are restored and the error (furrow.ComputeError) raised.
"""
import numpy as np

from ._furrow import MAX_DISTANCE_FRACTION, GraphError, StrokeError, SurfaceProjector, line_fields

PLANES = {"x": 0, "y": 1, "z": 2}


def lines_node(graph, node=None):
    """The wrinkleLines node to edit: `node`, else the graph's only one (GraphError otherwise)."""
    if node is not None:
        if node not in graph or graph.node_type(node) != "wrinkleLines":
            raise GraphError(f"node '{node}' is not a wrinkleLines node")
        return node
    found = [n for n in graph.node_names() if graph.node_type(n) == "wrinkleLines"]
    if len(found) != 1:
        raise GraphError(f"the graph has {len(found)} wrinkleLines nodes; name the one to edit")
    return found[0]


def base_mesh(graph, node=None):
    """The base (rest) mesh the lines node reads: what feeds its `mesh` input, as a furrow.Mesh."""
    node = lines_node(graph, node)
    source = graph.source_of(f"{node}.mesh")
    if source is None:
        raise GraphError(f"node '{node}' has no base mesh connected to its 'mesh' input; strokes are mapped onto it")
    return graph.mesh(source)


def read_mesh(path):
    """A mesh file (.glb, .gltf, .obj) read as a furrow.Mesh (a meshSource node: readMesh)."""
    from ._furrow import Graph
    graph = Graph()
    graph.add_node("meshSource", "mesh")
    graph.set("mesh.file", str(path))
    return graph.mesh("mesh.mesh")


def projector_of(mesh):
    """A SurfaceProjector on a furrow.Mesh (or anything with positions, uvs, triangles)."""
    return SurfaceProjector(mesh.positions, mesh.uvs, mesh.triangles)


class SurfacePart:
    """The triangles of a mesh that come within `limit` of some points, with the whole mesh's
    positions and UVs (so triangle corners index as on the whole mesh). `triangle_ids` maps the
    part's triangle indices to the whole mesh's."""

    def __init__(self, mesh, point_sets, limit):
        self.positions, self.uvs = np.asarray(mesh.positions), np.asarray(mesh.uvs)
        triangles = np.asarray(mesh.triangles)
        points = np.concatenate([np.asarray(p, dtype=float).reshape(-1, 3) for p in point_sets])
        lo, hi = points.min(axis=0) - limit, points.max(axis=0) + limit
        corners = self.positions[triangles]  # (F, 3, 3)
        near = ((corners.max(axis=1) >= lo) & (corners.min(axis=1) <= hi)).all(axis=1)
        self.triangle_ids = np.flatnonzero(near)
        self.triangles = triangles[self.triangle_ids]


def diagonal_of(mesh):
    """The bounding-box diagonal of a mesh's positions (SurfaceProjector.bounding_box_diagonal)."""
    positions = np.asarray(mesh.positions)
    return float(np.linalg.norm(positions.max(axis=0) - positions.min(axis=0)))


def map_strokes_near(surface, strokes, max_distance=0.0):
    """[(name, index, (n, 3) points)] -> [SurfaceProjector.map result] on `surface`, with the
    projector built only on the triangles whose bounding boxes come within the distance limit of
    the strokes' bounding box (a crease on the sample's 42,682-triangle wrinkled hand: 22-25 ms
    instead of 45-60 ms, 2,151-5,117 triangles; the weld of every vertex is most of what is left).
    Every closest point within the limit lies on such a triangle, so the results are the whole
    surface's: 'triangle' indexes the whole mesh ('chart' numbers the part's charts). A
    stroke the part refuses is mapped again on the whole surface, so errors are the whole
    surface's too. max_distance <= 0: MAX_DISTANCE_FRACTION of the surface's diagonal."""
    limit = max_distance if max_distance > 0 else MAX_DISTANCE_FRACTION * diagonal_of(surface)  # the kernel's default
    def map_all(projector):
        return [projector.map(np.asarray(points, dtype=float), name=name, index=index, max_distance=limit)
                for name, index, points in strokes]

    part = SurfacePart(surface, [points for _, _, points in strokes], limit)
    try:
        if len(part.triangles) == 0:
            raise StrokeError("no triangle near the strokes")
        mapped = map_all(SurfaceProjector(part.positions, part.uvs, part.triangles))
    except StrokeError:
        return map_all(projector_of(surface))
    for m in mapped:
        m["triangle"] = part.triangle_ids[m["triangle"]]
    return mapped


def skin_weights_under(mesh, mapped, joint_count):
    """Per joint, the skin weight of `mesh` summed over the mapped stroke's surface points (each
    point's triangle corners, weighted by its barycentric coordinates)."""
    corners = np.asarray(mesh.triangles)[mapped["triangle"]]            # (n, 3)
    weights = np.asarray(mesh.weights)[corners] * mapped["barycentric"][:, :, None]  # (n, 3, 4)
    total = np.zeros(joint_count)
    np.add.at(total, np.asarray(mesh.joints)[corners].ravel(), weights.ravel())
    return total


def polyline_distance(polyline, points):
    """Distance of each of `points` (m, 3) to the polyline (n, 3), n >= 1."""
    polyline, points = np.asarray(polyline, dtype=float), np.asarray(points, dtype=float)
    a, b = polyline[:-1], polyline[1:]
    if len(a) == 0:
        return np.linalg.norm(points - polyline[0], axis=1)
    ab = b - a
    t = np.einsum("msk,sk->ms", points[:, None, :] - a[None], ab) / np.maximum((ab * ab).sum(axis=1), 1e-300)
    foot = a[None] + np.clip(t, 0.0, 1.0)[:, :, None] * ab[None]
    return np.linalg.norm(points[:, None, :] - foot, axis=2).min(axis=1)


def choose_joint(mesh, mapped, joint_origins, parents):
    """The driving joint of a stroke and, where the skeleton gives it no parent, the joint it bends
    against, as indices (parent -1 = the skeleton's). Joint: the joint whose origin (where its
    bone pivots) is nearest to the stroke's surface polyline; a crease forms across a pivot. Parent:
    of the other joints, the one with the most skin weight under the stroke (the other bone of the
    articulation). On the sample hand this gives the hand-authored joint and parent of 19 of its
    22 lines (every finger, thumb and knuckle crease, tests/python/test_lines.py); the three long
    palm creases need a chosen joint.
    joint_origins: (J, 3) in the space of mapped["position"]; parents: per joint, -1 = none."""
    joint = int(np.argmin(polyline_distance(mapped["position"], joint_origins)))
    if parents[joint] >= 0 or mesh.weights is None:
        return joint, -1
    weight = skin_weights_under(mesh, mapped, len(parents))
    weight[joint] = -1.0
    return joint, int(np.argmax(weight))


def _apply(graph, node, records, check):
    old = graph.get(f"{node}.lines")
    graph.set(f"{node}.lines", records)
    try:
        for plug in (f"{node}.lineSet",) + tuple(check):
            graph.get(plug)
    except Exception:
        graph.set(f"{node}.lines", old)
        raise


def unique_name(wanted, taken):
    """`wanted`, or `wanted-2`, `wanted-3`, ... whichever is not in `taken`."""
    name, k = wanted, 1
    while name in taken:
        k += 1
        name = f"{wanted}-{k}"
    return name


def add_strokes(graph, strokes, *, surface=None, a0=None, h0=None, joint=None, parent_joint=None,
                joint_origins=None, max_distance=0.0, node=None, check=()):
    """Adds one line per stroke (name, (n, 3) points): each point goes to its closest point on
    `surface` (a furrow.Mesh; default the base mesh, as `furrow lines add`), its UV by barycentric
    interpolation. a0 defaults to 1/200 of the surface's bounding-box diagonal, h0 to 0.4 a0.
    joint None: choose_joint on the surface (joint_origins: the joints' origins in the surface's
    space, default the bind pose's), parent_joint None likewise; "" = no joint / the skeleton's
    parent. Names already taken get a suffix. Returns the added records.
    Errors: furrow.StrokeError naming the stroke and point (nothing is changed), ComputeError
    from the check (the records are restored)."""
    node = lines_node(graph, node)
    surface = surface if surface is not None else base_mesh(graph, node)
    skeleton = _skeleton(graph, node) if joint is None or parent_joint is None else None
    if skeleton is not None and joint_origins is None:
        joint_origins = np.linalg.inv(skeleton["inverse_bind"])[:, :3, 3]
    records = graph.get(f"{node}.lines")
    taken = {r.get("name") for r in records}
    names = []
    for name, _ in strokes:
        names.append(unique_name(name, taken))
        taken.add(names[-1])
    all_mapped = map_strokes_near(surface, [(names[i], i, points) for i, (_, points) in enumerate(strokes)], max_distance)
    added = []
    for name, mapped in zip(names, all_mapped):
        width = a0 if a0 is not None else diagonal_of(surface) / 200.0  # `furrow lines add`'s default
        record = {"name": name, "points": mapped["uv"].tolist(), "a0": width, "h0": h0 if h0 is not None else 0.4 * width}
        chosen, chosen_parent = joint, parent_joint
        if skeleton is not None:
            j, p = choose_joint(surface, mapped, joint_origins, skeleton["parents"])
            chosen = skeleton["joints"][j] if chosen is None else chosen
            if chosen_parent is None:
                chosen_parent = skeleton["joints"][p] if p >= 0 and chosen == skeleton["joints"][j] else ""
        if chosen:
            record["joint"] = chosen
        if chosen_parent:
            record["parentJoint"] = chosen_parent
        added.append(record)
    _apply(graph, node, records + added, check)
    return added


def _skeleton(graph, node):
    source = graph.source_of(f"{node}.mesh")
    source_node = source.split(".")[0] if source else None
    if source_node is None or "skeleton" not in graph[source_node]:
        return None
    try:
        return graph.get(f"{source_node}.skeleton").skeleton
    except Exception:  # an unskinned base mesh has no skeleton: lines then name no joint
        return None


def update_line(graph, name, fields, *, node=None, check=()):
    """Sets fields of the line `name` (a dict; a value None removes the key, e.g. "reach")."""
    node = lines_node(graph, node)
    records = graph.get(f"{node}.lines")
    record = _record(records, name, node)
    for key, value in fields.items():
        if value is None:
            record.pop(key, None)
        else:
            record[key] = value
    _apply(graph, node, records, check)
    return record


def remove_line(graph, name, *, node=None, check=()):
    """Removes the line `name` (GraphError listing the lines if there is none)."""
    node = lines_node(graph, node)
    records = graph.get(f"{node}.lines")
    records.remove(_record(records, name, node))
    _apply(graph, node, records, check)


def _record(records, name, node):
    for record in records:
        if record.get("name") == name:
            return record
    known = ", ".join(r.get("name", "") for r in records) or "none"
    raise GraphError(f"node '{node}' has no line '{name}' (lines: {known})")


def renamed(text, renames):
    """Every occurrence of each rule's FROM replaced by its TO, rules (FROM, TO) in order."""
    for source, target in renames:
        text = text.replace(source, target)
    return text


# The string fields of a line record (furrow.line_fields(): the line's name and its joints'), which
# a mirror renames, as `furrow lines mirror` does.
_NAME_FIELDS = tuple(field["key"] for field in line_fields() if field["type"] == "string")


def mirror_lines(graph, plane, other, *, align_centers=False, renames=(), max_distance=0.0, node=None):
    """The lines mirrored onto `other` (a furrow.Mesh or anything with positions, uvs, triangles,
    in the mirrored model space), as `furrow lines mirror` computes them: every line's points
    lifted onto the base mesh at rest, reflected across the plane x = 0 (`plane` "y", "z"),
    moved by the offset between the other mesh's bounding-box centre and the reflected base's
    (align_centers), projected onto the other mesh; names and joints renamed by `renames`
    [(FROM, TO)]. Returns new records (the graph is not changed): set them on the other rig, or
    append them to this one (a symmetric mesh) with renames that make the names unique."""
    if plane not in PLANES:
        raise GraphError(f"mirror: plane '{plane}' is not x, y or z (the plane x = 0, y = 0 or z = 0 of model space)")
    axis = PLANES[plane]
    node = lines_node(graph, node)
    base = base_mesh(graph, node)
    charts = graph.get(f"{node}.lineSet").line_charts
    lifter, target = projector_of(base), projector_of(other)
    reflect = np.ones(3)
    reflect[axis] = -1.0
    shift = np.zeros(3)
    if align_centers:
        shift = _box_centre(other.positions) - reflect * _box_centre(base.positions)
    out = []
    for index, (record, chart) in enumerate(zip(graph.get(f"{node}.lines"), charts)):
        name = record.get("name", "")
        points = lifter.lift(np.asarray(record["points"], dtype=float), chart, what=f"line '{name}'") * reflect + shift
        mapped = target.map(points, name=name, index=index, max_distance=max_distance)
        mirrored = dict(record, points=mapped["uv"].tolist())
        for key in _NAME_FIELDS:
            if isinstance(mirrored.get(key), str):
                mirrored[key] = renamed(mirrored[key], renames)
        out.append(mirrored)
    return out


def _box_centre(positions):
    positions = np.asarray(positions)
    return 0.5 * (positions.min(axis=0) + positions.max(axis=0))
