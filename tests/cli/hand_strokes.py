#!/usr/bin/env python3
"""Strokes drawn on a glTF mesh, for the `furrow lines` test: each UV polyline given is sampled
(`per_segment` points per segment), each sample located in the mesh's UV triangles (brute force,
barycentric weights) and the same weights applied to the 3-D corners: a stroke exactly on the
surface whose true UVs are known. Writes an OBJ (one `o` + `l` per stroke; optionally one `l` per
edge, as Blender exports polylines) and a JSON of the true UVs.

Usage: hand_strokes.py MESH.glb STROKES.json OUT.obj TRUTH.json [--per-edge] [--offset D]
STROKES.json: [{"name": ..., "uv": [[u, v], ...]}, ...]; --offset moves every point D model units
along its triangle's normal."""
import json, struct, sys


def read_glb(path):
    data = open(path, "rb").read()
    json_len = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20:20 + json_len])
    bin_start = 20 + json_len + 8

    def accessor(i, width):
        a = doc["accessors"][i]
        view = doc["bufferViews"][a["bufferView"]]
        fmt, size = {5126: ("f", 4), 5123: ("H", 2), 5125: ("I", 4)}[a["componentType"]]
        stride = view.get("byteStride", size * width)
        base = bin_start + view.get("byteOffset", 0) + a.get("byteOffset", 0)
        return [struct.unpack_from("<" + fmt * width, data, base + k * stride) for k in range(a["count"])]

    positions, uvs, triangles = [], [], []
    for prim in doc["meshes"][0]["primitives"]:
        offset = len(positions)
        positions += accessor(prim["attributes"]["POSITION"], 3)
        uvs += accessor(prim["attributes"]["TEXCOORD_0"], 2)
        flat = [i[0] + offset for i in accessor(prim["indices"], 1)]
        triangles += [flat[k:k + 3] for k in range(0, len(flat), 3)]
    return positions, uvs, triangles


def locate(uv, uvs, triangles):
    best = None
    for f, (a, b, c) in enumerate(triangles):
        (ax, ay), (bx, by), (cx, cy) = uvs[a], uvs[b], uvs[c]
        det = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay)
        if det == 0:
            continue
        w1 = ((uv[0] - ax) * (cy - ay) - (cx - ax) * (uv[1] - ay)) / det
        w2 = ((bx - ax) * (uv[1] - ay) - (uv[0] - ax) * (by - ay)) / det
        w = (1 - w1 - w2, w1, w2)
        if min(w) >= -1e-12 and (best is None or min(w) > min(best[1])):
            best = (f, w)
    if best is None:
        sys.exit(f"hand_strokes.py: UV {uv} is outside the mesh")
    return best


def main():
    mesh, strokes_file, out_obj, out_truth = sys.argv[1:5]
    per_edge = "--per-edge" in sys.argv
    offset = float(sys.argv[sys.argv.index("--offset") + 1]) if "--offset" in sys.argv else 0.0
    positions, uvs, triangles = read_glb(mesh)
    strokes = json.load(open(strokes_file))
    truth, obj, count = [], [], 0
    for stroke in strokes:
        per_segment = stroke.get("per_segment", 8)
        pts = stroke["uv"]
        samples = [[pts[k][d] + (pts[k + 1][d] - pts[k][d]) * s / per_segment for d in (0, 1)]
                   for k in range(len(pts) - 1) for s in range(per_segment)] + [pts[-1]]
        obj.append(f"o {stroke['name']}")
        first = count + 1
        for uv in samples:
            f, w = locate(uv, uvs, triangles)
            corners = [positions[i] for i in triangles[f]]
            p = [sum(w[k] * corners[k][d] for k in range(3)) for d in range(3)]
            e1 = [corners[1][d] - corners[0][d] for d in range(3)]
            e2 = [corners[2][d] - corners[0][d] for d in range(3)]
            n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]
            length = sum(x * x for x in n) ** 0.5
            p = [p[d] + offset * n[d] / length for d in range(3)]
            obj.append("v %.17g %.17g %.17g" % tuple(p))
            count += 1
        idx = list(range(first, count + 1))
        if per_edge:
            obj += [f"l {a} {b}" for a, b in zip(idx, idx[1:])]
        else:
            obj.append("l " + " ".join(map(str, idx)))
        truth.append({"name": stroke["name"], "uv": samples})
    open(out_obj, "w").write("\n".join(obj) + "\n")
    json.dump(truth, open(out_truth, "w"))


main()
