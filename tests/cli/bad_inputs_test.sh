#!/usr/bin/env bash
# The bad-input suite of the `furrow` tool (issue 16): a careless or hostile user's inputs through
# validate, info, region, eval, profile and nodes. Every case asserts
#   - the exit code (1 = error, 2 = usage error; never a crash, a signal or 0),
#   - that the message names the culprit (file, option, node, plug, line, joint: a pattern),
#   - that nothing was written: each case runs in its own empty folder and must leave no file
#     there (temporary files included) -- outputs are all-or-nothing.
# Cases on glTF files derived from the sample hand run only when it is present (samples/assets).
# Usage: bad_inputs_test.sh FURROW SOURCE_DIR WORK_DIR
set -uo pipefail
furrow=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work/fixtures" "$work/cases"
fx=$work/fixtures
cases=0 failed=0

# check NAME CODE PATTERN -- command...   (runs in a fresh, empty folder; $PREP runs there first,
# and what it creates is allowed to stay)
check() {
  local name=$1 code=$2 pattern=$3; shift 4
  cases=$((cases + 1))
  local dir=$work/cases/$(printf '%03d' "$cases")
  mkdir -p "$dir"
  (cd "$dir" && eval "${PREP:-true}")
  local before
  before=$(cd "$dir" && find . -type f | sort)  # what PREP made is not the command's
  (cd "$dir" && timeout 120 "$@" > "$dir.out" 2>&1)
  local got=$? problems=()
  [ "$got" -eq "$code" ] || problems+=("exit $got, want $code")
  grep -qE -- "$pattern" "$dir.out" || problems+=("message lacks /$pattern/")
  local left
  left=$(cd "$dir" && comm -13 <(echo "$before") <(find . -type f | sort) | tr '\n' ' ')
  [ -z "$left" ] || problems+=("left files: $left")
  if [ ${#problems[@]} -gt 0 ]; then
    failed=$((failed + 1))
    echo "FAILED [$cases] $name: ${problems[*]}"
    echo "  command: $*"
    sed 's/^/  | /' "$dir.out" | head -8
  else
    echo "ok [$cases] $name -> $got: $(grep -hE -- "$pattern" "$dir.out" | head -1 | cut -c1-160)"
  fi
}

# --- Fixtures ------------------------------------------------------------------------------------
python3 - "$fx" <<'EOF'
import json, sys, os
fx = sys.argv[1]
n = 6
with open(f"{fx}/grid.obj", "w") as f:   # a 6 x 6 grid with UVs over [0, 1]^2, 0.1 model units wide
    for j in range(n):
        for i in range(n): f.write(f"v {i/(n-1)*0.1} {j/(n-1)*0.1} 0\n")
    for j in range(n):
        for i in range(n): f.write(f"vt {i/(n-1)} {j/(n-1)}\n")
    for j in range(n-1):
        for i in range(n-1):
            a = j*n+i+1; b = a+1; c = a+n+1; d = a+n
            f.write(f"f {a}/{a} {b}/{b} {c}/{c}\nf {a}/{a} {c}/{c} {d}/{d}\n")
with open(f"{fx}/nouv.obj", "w") as f:
    f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
line = [{"name": "crease", "points": [[0.3, 0.5], [0.7, 0.5]], "a0": 0.002, "h0": 0.0002}]
def rig(nodes, connections=(), **extra):
    d = {"format": 1, "nodes": nodes, "connections": [{"from": a, "to": b} for a, b in connections]}
    d.update(extra)
    return d
def mesh_rig(mesh, remesh=None):
    return rig([{"type": "meshSource", "name": "hand", "values": {"file": mesh}},
                {"type": "wrinkleLines", "name": "lines", "values": {"lines": line}},
                {"type": "voronoiRegion", "name": "region", "values": {"levels": [0.5, 1, 2]}},
                {"type": "remesh", "name": "remesh", "values": remesh or {}}],
               [("hand.mesh", "lines.mesh"), ("lines.lineSet", "region.lineSet"), ("region.regions", "remesh.regions")])
def lines_rig(lines=line, remesh=None):
    return rig([{"type": "wrinkleLines", "name": "lines", "values": {"lines": lines}},
                {"type": "voronoiRegion", "name": "region"},
                {"type": "remesh", "name": "remesh", "values": remesh or {}}],
               [("lines.lineSet", "region.lineSet"), ("region.regions", "remesh.regions")])
def save(name, doc): json.dump(doc, open(f"{fx}/{name}", "w"))
save("obj_rig.json", mesh_rig("grid.obj", {"spacing": 0.0005, "growth": 0.8}))
save("lines_rig.json", lines_rig())
save("missing_mesh.json", mesh_rig("nothing_here.glb"))
save("dir_mesh.json", mesh_rig("a_folder.glb"))
os.makedirs(f"{fx}/a_folder.glb", exist_ok=True)
os.makedirs(f"{fx}/a_folder.json", exist_ok=True)
save("fbx_mesh.json", mesh_rig("grid.fbx"))
save("nouv_mesh.json", mesh_rig("nouv.obj"))
for name in ["truncated", "garbage_bin", "huge_count", "cycle", "zero_huge", "zero_bin", "random_bin"]:
    save(f"{name}_rig.json", mesh_rig(f"{name}.glb"))
save("outside.json", lines_rig([{"name": "stray", "points": [[0.2, 0.2], [1.7, 0.2]], "a0": 0.01, "h0": 0.001}]))
save("noskin.json", rig([{"type": "wrinkleLines", "name": "lines"}]))
save("nolines.json", rig([{"type": "remesh", "name": "remesh"}]))
# "nodes" without "format": `furrow region` reads the lines of its wrinkleLines nodes (the CLI reads
# the rig format; the region library reads only lines files).
save("nodes_lines.json", {"nodes": [{"type": "meshSource", "values": {}},
                                    {"type": "wrinkleLines", "values": {"lines": line, "snapTolerance": 1e-4}}]})
save("nodes_nolines.json", {"nodes": [{"type": "remesh"}]})
save("nodes_novalues.json", {"nodes": [{"type": "wrinkleLines"}]})
save("nodes_notarray.json", {"nodes": 3})
two = lines_rig(); two["nodes"].append({"type": "remesh", "name": "remesh2"})
two["connections"].append({"from": "region.regions", "to": "remesh2.regions"}); save("two_remesh.json", two)
save("toplevel_array.json", [1, 2])
save("unknown_key.json", rig([], nodez=[]))
save("format2.json", {"format": 2, "nodes": [], "connections": []})
def one(node): return rig([node])
save("typeversion_wrap.json", one({"type": "remesh", "name": "r", "typeVersion": 4294967297}))
save("typeversion_u64.json", one({"type": "remesh", "name": "r", "typeVersion": 18446744073709551615}))
save("typeversion_zero.json", one({"type": "remesh", "name": "r", "typeVersion": 0}))
save("typeversion_string.json", one({"type": "remesh", "name": "r", "typeVersion": "1"}))
save("typeversion_future.json", one({"type": "remesh", "name": "r", "typeVersion": 99}))
save("unknown_type.json", one({"type": "nope", "name": "x"}))
save("duplicate_name.json", rig([{"type": "remesh", "name": "r"}, {"type": "remesh", "name": "r"}]))
save("no_name.json", one({"type": "remesh"}))
save("unknown_plug.json", one({"type": "remesh", "name": "r", "values": {"spacingg": 1}}))
save("output_plug.json", one({"type": "remesh", "name": "r", "values": {"vertexCount": 1}}))
save("plug_string.json", one({"type": "remesh", "name": "r", "values": {"growth": "fast"}}))
save("plug_below_min.json", one({"type": "remesh", "name": "r", "values": {"growth": -1}}))
save("plug_above_max.json", one({"type": "remesh", "name": "r", "values": {"angleBound": 0.5}}))
save("plug_vec2_short.json", one({"type": "wrinkleLines", "name": "lines", "values": {"chartMin": [0]}}))
save("unknown_node_key.json", one({"type": "remesh", "name": "r", "valuez": {}}))
save("connect_missing.json", rig([{"type": "remesh", "name": "r"}], [("ghost.regions", "r.regions")]))
save("connect_shape.json", {"format": 1, "nodes": [{"type": "remesh", "name": "r"}], "connections": [["a", "b"]]})
save("connect_type.json", rig([{"type": "remesh", "name": "r"}, {"type": "remesh", "name": "s"}], [("r.vertexCount", "s.regions")]))
save("connect_unknown_plug.json", rig([{"type": "remesh", "name": "r"}, {"type": "voronoiRegion", "name": "v"}], [("v.nope", "r.regions")]))
save("pose_missing_rig.json", rig([{"type": "meshSource", "name": "hand", "values": {"file": "grid.obj"}},
                                   {"type": "pose", "name": "pose", "values": {"file": "no_pose.json"}}],
                                  [("hand.skeleton", "pose.skeleton")]))
with open(f"{fx}/malformed.json", "w") as f: f.write('{"format": 1, "nodes": [\n  {"type": "remesh", "name": "r"}\n')
with open(f"{fx}/empty.json", "w") as f: pass
with open(f"{fx}/overflow.json", "w") as f:
    f.write('{"format": 1, "nodes": [{"type": "remesh", "name": "r", "values": {"growth": 1e400}}], "connections": []}')
with open(f"{fx}/overflow_lines.json", "w") as f:
    f.write('{"format": 1, "nodes": [{"type": "wrinkleLines", "name": "lines", "values": {"sigma": -1e999}}], "connections": []}')
EOF

sample_glb=$source/samples/assets/left.glb
have_sample=0
if [ -f "$sample_glb" ]; then
  have_sample=1
  cp "$source/samples/hand_rig.json" "$fx/hand_rig.json"
  mkdir -p "$fx/assets" "$fx/poses" && cp "$sample_glb" "$fx/assets/left.glb" && cp "$source/samples/poses/fist.json" "$fx/poses/"
  python3 - "$fx" "$sample_glb" <<'EOF'
import json, struct, sys
fx, src = sys.argv[1], sys.argv[2]
glb = bytearray(open(src, "rb").read())
json_len = struct.unpack_from("<I", glb, 12)[0]
doc = json.loads(glb[20:20 + json_len])
bin_at = 20 + json_len
def repack(d):  # the same BIN chunk after an edited JSON chunk
    text = json.dumps(d).encode(); text += b" " * ((4 - len(text) % 4) % 4)
    rest = glb[bin_at:]
    out = b"glTF" + struct.pack("<II", 2, 12 + 8 + len(text) + len(rest)) + struct.pack("<I", len(text)) + b"JSON" + text + rest
    return out
open(f"{fx}/truncated.glb", "wb").write(glb[: len(glb) // 2])
g = bytearray(glb); g[bin_at + 4: bin_at + 8] = b"\x13\x37\xbe\xef"; open(f"{fx}/garbage_bin.glb", "wb").write(g)
bin_len = struct.unpack_from("<I", glb, bin_at)[0]
import random; random.seed(16)
g = bytearray(glb); g[bin_at + 8: bin_at + 8 + bin_len] = bytes(bin_len); open(f"{fx}/zero_bin.glb", "wb").write(g)
g = bytearray(glb); g[bin_at + 8: bin_at + 8 + bin_len] = bytes(random.getrandbits(8) for _ in range(bin_len))
open(f"{fx}/random_bin.glb", "wb").write(g)
d = json.loads(glb[20:20 + json_len]); d["accessors"][d["meshes"][0]["primitives"][0]["attributes"]["POSITION"]]["count"] = 1000000000
open(f"{fx}/huge_count.glb", "wb").write(repack(d))
d = json.loads(glb[20:20 + json_len]); a = d["accessors"][d["meshes"][0]["primitives"][0]["attributes"]["POSITION"]]
a["count"] = 1000000000; a.pop("bufferView", None); a.pop("byteOffset", None); open(f"{fx}/zero_huge.glb", "wb").write(repack(d))
d = json.loads(glb[20:20 + json_len]); nodes = d["nodes"]
parented = {c for n in nodes for c in n.get("children", [])}
root = next(i for i, n in enumerate(nodes) if i not in parented and n.get("children"))
nodes[nodes[root]["children"][0]]["children"] = nodes[nodes[root]["children"][0]].get("children", []) + [root]
open(f"{fx}/cycle.glb", "wb").write(repack(d))
def rig_with_pose(name, text):
    open(f"{fx}/poses/{name}.json", "w").write(text)
    r = json.load(open(f"{fx}/hand_rig.json"))
    for n in r["nodes"]:
        if n["type"] == "pose": n["values"]["file"] = f"poses/{name}.json"
    json.dump(r, open(f"{fx}/pose_{name}_rig.json", "w"))
rig_with_pose("far", '{"format": 1, "joints": {"wrist": {"translation": [1e308, 0, 0]}}}')
rig_with_pose("overflow", '{"format": 1,\n "joints": {"wrist":\n {"translation": [1e400, 0, 0]}}}')
rig_with_pose("unknown_joint", '{"format": 1, "joints": {"elbow": {"rotation": [0, 0, 0, 1]}}}')
rig_with_pose("not_unit", '{"format": 1, "joints": {"wrist": {"rotation": [0, 0, 0, 2]}}}')
rig_with_pose("malformed", '{"format": 1, "joints": {')
import os; os.makedirs(f"{fx}/poses/dir.json", exist_ok=True)
r = json.load(open(f"{fx}/hand_rig.json"))
for n in r["nodes"]:
    if n["type"] == "pose": n["values"]["file"] = "poses/dir.json"
json.dump(r, open(f"{fx}/pose_dir_rig.json", "w"))
# Two skin nodes whose meshes no node reads: which one is the rig's output is ambiguous.
r = json.load(open(f"{fx}/hand_rig.json"))
skin = next(n for n in r["nodes"] if n["type"] == "skin")
r["nodes"].append(dict(skin, name="skin2"))
r["connections"] += [dict(c, to="skin2." + c["to"].split(".", 1)[1]) for c in r["connections"] if c["to"].startswith(skin["name"] + ".")]
json.dump(r, open(f"{fx}/two_skins_rig.json", "w"))
EOF
  for p in far overflow unknown_joint not_unit malformed; do cp "$fx/poses/$p.json" "$fx/$p.pose.json"; done
fi

rig=$fx/lines_rig.json
# --- profile: numbers -------------------------------------------------------------------------
P="$furrow profile --h0 0.1 --s 0.9"
check "hex float a0" 2 "--a0.*0x1p-3" -- $P --a0 0x1p-3
check "nan a0" 2 "--a0.*nan" -- $P --a0 nan
check "inf a0" 2 "--a0.*inf" -- $P --a0 inf
check "-inf a0" 2 "--a0.*-inf" -- $P --a0 -inf
check "empty a0" 2 "--a0.*empty" -- $P --a0 ''
check "overflow a0" 2 "--a0.*1e400.*range" -- $P --a0 1e400
check "underflow a0" 2 "--a0.*1e-400.*range" -- $P --a0 1e-400
check "comma decimal a0" 2 "--a0.*1,5" -- $P --a0 1,5
check "trailing junk a0" 2 "--a0.*1x" -- $P --a0 1x
check "negative a0" 2 "a0" -- $P --a0 -1
check "zero a0" 2 "a0" -- $P --a0 0
check "hex h0" 2 "--h0.*0X10" -- $furrow profile --a0 1 --h0 0X10 --s 0.9
check "NaN h0" 2 "--h0.*NaN" -- $furrow profile --a0 1 --h0 NaN --s 0.9
check "negative h0" 2 "h0" -- $furrow profile --a0 1 --h0 -0.1 --s 0.9
S="$furrow profile --a0 1 --h0 0.1"
check "nan s" 2 "--s.*nan" -- $S --s nan
check "hex s" 2 "--s.*0x1p-1" -- $S --s 0x1p-1
check "empty s" 2 "--s.*empty" -- $S --s ''
check "range N 0" 2 "--s.*N" -- $S --s 1:0.5:0
check "range N text" 2 "--s.*N" -- $S --s 1:0.5:x
check "range N too many" 2 "--s.*1000000" -- $S --s 1:0.5:2000000
check "range inf stop" 2 "--s.*STOP.*inf" -- $S --s 1:inf:3
check "range four parts" 2 "--s.*START:STOP:N" -- $S --s 1:0.5:3:4
check "nan gain" 2 "--gain.*nan" -- $S --s 0.9 --gain nan
check "overflow gain" 2 "--gain.*1e999" -- $S --s 0.9 --gain 1e999
check "infinity reach" 2 "--reach.*infinity" -- $S --s 0.9 --reach infinity
check "hex depth limit" 2 "--depth-limit.*0x1" -- $S --s 0.9 --depth-limit 0x1
check "nan knee" 2 "--depth-limit-knee.*nan" -- $S --s 0.9 --depth-limit-knee nan
check "one sample" 2 "--samples" -- $S --s 0.9 --samples 1
check "float samples" 2 "--samples.*1e3" -- $S --s 0.9 --samples 1e3
check "overflow samples" 2 "--samples.*99999999999" -- $S --s 0.9 --samples 99999999999
check "empty samples" 2 "--samples.*empty" -- $S --s 0.9 --samples ''
check "unknown method" 2 "--method.*foo" -- $S --s 0.9 --method foo
check "unknown option" 2 "--nope" -- $S --s 0.9 --nope 1
# --- nodes ----------------------------------------------------------------------------------------
check "unknown node type" 1 "unknown node type 'nope'" -- $furrow nodes nope
check "unknown command" 2 "nosuchcommand|subcommand" -- $furrow nosuchcommand
# --- validate: rig files --------------------------------------------------------------------------
check "validate missing rig" 1 "missing.json: cannot open the rig file" -- $furrow validate "$fx/missing.json"
check "validate directory rig" 1 "a_folder.json: is a directory" -- $furrow validate "$fx/a_folder.json"
check "validate malformed" 1 "malformed.json: 3:1: malformed JSON" -- $furrow validate "$fx/malformed.json"
check "validate empty file" 1 "empty.json.*malformed JSON" -- $furrow validate "$fx/empty.json"
check "validate top-level array" 1 "toplevel_array.json: the rig must be a JSON object" -- $furrow validate "$fx/toplevel_array.json"
check "validate unknown top-level key" 1 "unknown top-level key \"nodez\"" -- $furrow validate "$fx/unknown_key.json"
check "validate format 2" 1 "\"format\" must be 1, found 2" -- $furrow validate "$fx/format2.json"
check "typeVersion 4294967297 does not wrap" 1 "nodes\[0\] 'r'.*typeVersion.*4294967297.*out of range" -- $furrow validate "$fx/typeversion_wrap.json"
check "typeVersion uint64 max" 1 "'r'.*typeVersion.*18446744073709551615" -- $furrow validate "$fx/typeversion_u64.json"
check "typeVersion 0" 1 "'r'.*typeVersion.*>= 1" -- $furrow validate "$fx/typeversion_zero.json"
check "typeVersion string" 1 "'r'.*typeVersion.*must be an integer" -- $furrow validate "$fx/typeversion_string.json"
check "typeVersion from the future" 1 "'r'.*saved by version 99" -- $furrow validate "$fx/typeversion_future.json"
check "unknown node type in rig" 1 "nodes\[0\] 'x': unknown node type 'nope'" -- $furrow validate "$fx/unknown_type.json"
check "duplicate node name" 1 "nodes\[1\].*'r'" -- $furrow validate "$fx/duplicate_name.json"
check "node without name" 1 "nodes\[0\]: needs a \"name\"" -- $furrow validate "$fx/no_name.json"
check "unknown plug" 1 "'r': unknown plug 'spacingg'" -- $furrow validate "$fx/unknown_plug.json"
check "value on an output plug" 1 "'r': plug 'vertexCount' is an output" -- $furrow validate "$fx/output_plug.json"
check "string for a double plug" 1 "'r': plug 'growth'" -- $furrow validate "$fx/plug_string.json"
check "plug below its minimum" 1 "'r'.*plug 'growth'.*below the minimum 0" -- $furrow validate "$fx/plug_below_min.json"
check "plug above its maximum" 1 "'r'.*plug 'angleBound'.*0.5" -- $furrow validate "$fx/plug_above_max.json"
check "vec2 plug with one number" 1 "'lines'.*plug 'chartMin'" -- $furrow validate "$fx/plug_vec2_short.json"
check "unknown node key" 1 "nodes\[0\].*unknown key \"valuez\"" -- $furrow validate "$fx/unknown_node_key.json"
check "number overflow names node and plug" 1 "overflow.json: nodes\[0\] 'r': values.growth: number out of range" -- $furrow validate "$fx/overflow.json"
check "negative overflow names node and plug" 1 "nodes\[0\] 'lines': values.sigma: number out of range" -- $furrow validate "$fx/overflow_lines.json"
check "connection to a missing node" 1 "connections\[0\].*ghost" -- $furrow validate "$fx/connect_missing.json"
check "connection not an object" 1 "connections\[0\]: must be" -- $furrow validate "$fx/connect_shape.json"
check "connection of the wrong type" 1 "connections\[0\].*r.vertexCount" -- $furrow validate "$fx/connect_type.json"
check "connection from an unknown plug" 1 "connections\[0\].*nope" -- $furrow validate "$fx/connect_unknown_plug.json"
check "line outside the chart" 1 "line \"stray\".*outside the UV chart" -- $furrow validate "$fx/outside.json"
check "mesh file missing" 1 "nothing_here.glb" -- $furrow validate "$fx/missing_mesh.json"
check "mesh file is a directory" 1 "a_folder.glb: is a directory" -- $furrow validate "$fx/dir_mesh.json"
check "mesh file of unknown format" 1 "grid.fbx.*unknown mesh format" -- $furrow validate "$fx/fbx_mesh.json"
check "OBJ mesh without UVs" 1 "nouv.obj.*UV" -- $furrow validate "$fx/nouv_mesh.json"
check "a pose reading the skeleton of an OBJ" 1 "'hand' plug 'skeleton'.*grid.obj.*not skinned" -- $furrow validate "$fx/pose_missing_rig.json"
# --- info -----------------------------------------------------------------------------------------
check "info missing rig" 1 "missing.json: cannot open the rig file" -- $furrow info "$fx/missing.json"
check "info directory rig" 1 "a_folder.json: is a directory" -- $furrow info "$fx/a_folder.json"
check "info malformed" 1 "malformed.json: 3:1: malformed JSON" -- $furrow info "$fx/malformed.json"
check "info typeVersion overflow" 1 "typeVersion.*4294967297" -- $furrow info "$fx/typeversion_wrap.json"
check "info --evaluate exits 1 on an error" 1 "line \"stray\".*outside the UV chart" -- $furrow info "$fx/outside.json" --evaluate
check "info --evaluate on a missing mesh" 1 "error: .*nothing_here.glb: file not found" -- $furrow info "$fx/missing_mesh.json" --evaluate
check "info --json --evaluate exits 1 on an error" 1 "outside the UV chart" -- $furrow info "$fx/outside.json" --evaluate --json
# --- region ---------------------------------------------------------------------------------------
check "region without input" 2 "exactly one of RIG.json or --lines" -- $furrow region --json x.json
check "region rig and lines" 2 "exactly one" -- $furrow region "$rig" --lines "$rig" --json x.json
check "region missing rig" 2 "missing.json: no such file" -- $furrow region "$fx/missing.json" --json x.json
check "region directory rig" 2 "a_folder.json: is a directory" -- $furrow region "$fx/a_folder.json" --json x.json
check "region directory lines" 2 "--lines .*a_folder.json: is a directory" -- $furrow region --lines "$fx/a_folder.json" --json x.json
check "region hex arc tolerance" 2 "--arc-tolerance.*0x1p-3" -- $furrow region "$rig" --arc-tolerance 0x1p-3 --json x.json
check "region nan arc tolerance" 2 "--arc-tolerance.*nan" -- $furrow region "$rig" --arc-tolerance nan --json x.json
check "region inf spacing" 2 "--spacing.*inf" -- $furrow region "$rig" --spacing inf --json x.json
check "region empty spacing" 2 "--spacing.*empty" -- $furrow region "$rig" --spacing '' --json x.json
check "region overflow growth" 2 "--growth.*1e400" -- $furrow region "$rig" --growth 1e400 --json x.json
check "region nan level" 2 "--levels.*nan" -- $furrow region "$rig" --levels 1,nan,2 --json x.json
check "region hex level" 2 "--levels.*0x2" -- $furrow region "$rig" --levels 0x2 --json x.json
check "region -inf snap tolerance" 2 "--snap-tolerance.*-inf" -- $furrow region "$rig" --snap-tolerance -inf --json x.json
check "region negative growth (rig plug)" 2 "'remesh' plug 'growth'.*below the minimum" -- $furrow region "$rig" --growth -1 --json x.json
check "region json into a missing folder" 1 "missing/b.json: cannot write: the folder missing does not exist" -- $furrow region "$rig" --json missing/b.json
check "region json ok, svg into a missing folder: no json left" 1 "missing/b.svg.*does not exist" -- $furrow region "$rig" --json a.json --svg missing/b.svg
check "region svg to /dev/full" 1 "/dev/full: not a regular file" -- $furrow region "$rig" --svg /dev/full
check "region json to an unwritable place" 1 "/proc/furrow.json: cannot write" -- $furrow region "$rig" --json /proc/furrow.json
PREP="mkdir out.json" check "region json onto a directory" 1 "out.json: is a directory" -- $furrow region "$rig" --json out.json
PREP="mkdir out.svg" check "region svg onto a directory, json given first" 1 "out.svg: is a directory" -- $furrow region "$rig" --json a.json --svg out.svg
# A disk that fills up while writing (a file-size limit: writes fail with EFBIG, SIGXFSZ ignored).
full_disk='ulimit -f "$0"; trap "" XFSZ; exec "$@"'  # bash -c "$full_disk" BLOCKS command...
check "region json write fails part way (disk full): nothing left" 1 "big.json: write failed" -- bash -c "$full_disk" 8 $furrow region "$rig" --json big.json --svg b.svg
PREP="echo old > a.json" check "region failing keeps the old output intact" 1 "missing/b.svg" -- bash -c '"$@"; status=$?; [ "$(cat a.json)" = old ] || exit 99; exit $status' - $furrow region "$rig" --json a.json --svg missing/b.svg
check "region json and svg the same file" 1 "same.json: is written twice" -- $furrow region "$rig" --json same.json --svg same.json
check "region rig without wrinkleLines" 2 "nolines.json has no wrinkleLines node" -- $furrow region "$fx/nolines.json" --json x.json
check "region nodes document without wrinkleLines" 2 'nodes_nolines.json: rig has no node of type "wrinkleLines"' -- $furrow region "$fx/nodes_nolines.json" --json x.json
check "region nodes document, wrinkleLines without values" 2 'nodes_novalues.json.nodes\[0\].values: missing' -- $furrow region "$fx/nodes_novalues.json" --json x.json
check "region nodes not an array" 2 'nodes_notarray.json.nodes: must be an array' -- $furrow region "$fx/nodes_notarray.json" --json x.json
check "region rig with two remesh nodes" 2 "two_remesh.json has 2 nodes of type 'remesh'" -- $furrow region "$fx/two_remesh.json" --json x.json
check "region line outside the chart" 2 "line \"stray\".*outside the UV chart" -- $furrow region "$fx/outside.json" --json x.json
check "region malformed rig" 2 "malformed.json" -- $furrow region "$fx/malformed.json" --json x.json
check "region typeVersion overflow" 1 "typeVersion.*4294967297" -- $furrow region "$fx/typeversion_wrap.json" --json x.json
check "region unknown option" 2 "--nope" -- $furrow region "$rig" --nope --json x.json
# --- eval -----------------------------------------------------------------------------------------
E="$furrow eval $fx/noskin.json"
check "eval nan fps" 2 "--fps.*nan" -- $E --fps nan --out x.glb
check "eval hex fps" 2 "--fps.*0x10" -- $E --fps 0x10 --out x.glb
check "eval empty fps" 2 "--fps.*empty" -- $E --fps '' --out x.glb
check "eval inf fps" 2 "--fps.*inf" -- $E --fps inf --out x.glb
check "eval negative fps" 2 "--fps" -- $E --fps -1 --out x.glb
check "eval fps too small for float key times" 2 "--fps .*must be in \[0.001" -- $E --fps 1e-300 --out x.glb
check "eval fps too large" 2 "--fps .*must be in" -- $E --fps 1e300 --out x.glb
check "eval animated frames past float key times" 2 "--frames 20000000:20000002: an animated glTF keys frames below 16777216" -- $E --frames 20000000:20000002 --out x.glb
check "eval empty frames" 2 "--frames: .*empty" -- $E --frames '' --out x.glb
check "eval negative frame" 2 "--frames -1:3.*>= 0.*'-1'" -- $E --frames -1:3 --out x.glb
check "eval frames backwards" 2 "--frames 5:2: the last frame is before the first" -- $E --frames 5:2 --out x.glb
check "eval a billion frames" 2 "--frames 0:1000000000: would evaluate 1000000001 frames.*100000" -- $E --frames 0:1000000000 --out x.glb
check "eval one frame over the limit" 2 "would evaluate 100001 frames" -- $E --frames 0:100000 --out x.glb
check "eval fractional frame" 2 "--frames 1.5" -- $E --frames 1.5 --out x.glb
check "eval hex frame" 2 "--frames 0x10" -- $E --frames 0x10 --out x.glb
check "eval frame overflow" 2 "--frames 0:99999999999" -- $E --frames 0:99999999999 --out x.glb
check "eval frames text" 2 "--frames a:b" -- $E --frames a:b --out x.glb
check "eval three-part frames" 2 "--frames 1:2:3" -- $E --frames 1:2:3 --out x.glb
check "eval frames with a space" 2 "--frames" -- $E --frames ' 1:2' --out x.glb
check "eval unknown extension" 2 "--out x.fbx: the extension must be" -- $E --out x.fbx
PREP="mkdir x.glb" check "eval out onto a directory" 1 "x.glb: is a directory" -- $E --out x.glb
PREP="echo x > a_file" check "eval out under a file" 1 "a_file/sub/x.glb: cannot write: a_file is not a folder" -- $E --out a_file/sub/x.glb
PREP="ln -s /dev/full full.glb" check "eval out to /dev/full" 1 "full.glb: not a regular file" -- $E --out full.glb --frames 0
check "eval missing pose" 2 "--pose .*nopose.json: no such file" -- $E --pose "$fx/nopose.json" --out x.glb
check "eval pose is a directory" 2 "--pose .*a_folder.json: is a directory" -- $E --pose "$fx/a_folder.json" --out x.glb
check "eval missing rig" 2 "rig .*missing.json: no such file" -- $furrow eval "$fx/missing.json" --out x.glb
check "eval rig is a directory" 2 "rig .*a_folder.json: is a directory" -- $furrow eval "$fx/a_folder.json" --out x.glb
check "eval bad frame pattern" 2 "must be one %d or %0Nd" -- $E --frames 0:3 --out x_%s.obj
check "eval two frame patterns" 2 "must be one %d or %0Nd" -- $E --frames 0:3 --out x_%d_%d.obj
check "eval OBJ range without pattern" 2 "needs a frame pattern" -- $E --frames 0:3 --out x.obj
PREP="mkdir f_0002.obj" check "eval OBJ sequence whose frame 2 cannot be written: no frame left" 1 "f_0002.obj: is a directory" -- $E --frames 0:3 --out f_%04d.obj
check "eval unknown wrinkle mode" 2 "--mode" -- $E --mode sideways --out x.glb
check "eval unknown skinning" 2 "--skinning" -- $E --skinning xyz --out x.glb
check "eval rig without skin" 2 "0 nodes of type 'skin'" -- $E --out x.glb
check "eval output that is not a posed mesh" 2 "lines.lineSet is not a posed mesh" -- $E --output lines.lineSet --out x.glb
check "eval unknown output plug" 1 "ghost" -- $E --output ghost.mesh --out x.glb

# --- glTF files and poses derived from the sample hand ----------------------------------------------
if [ "$have_sample" -eq 1 ]; then
  for cmd in validate "info --evaluate"; do
    check "$cmd truncated glb" 1 "truncated.glb: GLB.*truncated" -- $furrow $cmd "$fx/truncated_rig.json"
    check "$cmd garbage BIN chunk" 1 "garbage_bin.glb: GLB: the chunk after JSON is not a BIN chunk" -- $furrow $cmd "$fx/garbage_bin_rig.json"
    check "$cmd accessor count 1e9" 1 "huge_count.glb.*POSITION.*past the end" -- $furrow $cmd "$fx/huge_count_rig.json"
    check "$cmd zero accessor 1e9" 1 "zero_huge.glb.*no bufferView.*16777216" -- $furrow $cmd "$fx/zero_huge_rig.json"
    check "$cmd node cycle" 1 "cycle.glb: node [0-9]+ .*cycle" -- $furrow $cmd "$fx/cycle_rig.json"
    check "$cmd BIN chunk of zeros" 1 "zero_bin.glb: .*normal of vertex 0 is not unit length" -- $furrow $cmd "$fx/zero_bin_rig.json"
    check "$cmd BIN chunk of random bytes" 1 "random_bin.glb: mesh 0 .* primitive 0: index 0 is [0-9]+, but the primitive has" -- $furrow $cmd "$fx/random_bin_rig.json"
  done
  check "region truncated glb" 2 "truncated.glb" -- $furrow region "$fx/truncated_rig.json" --json x.json
  H="$furrow eval $fx/hand_rig.json"
  check "eval pose translation 1e308 names the joint" 1 "far.json.*joint 'wrist'.*translation of length 1e\+308 exceeds" -- $furrow eval "$fx/pose_far_rig.json" --out x.glb
  check "eval pose file override 1e308" 1 "joint 'wrist'.*exceeds the limit" -- $H --pose "$fx/far.pose.json" --out x.glb
  check "eval pose number overflow gives its line" 1 "overflow.pose.json: line 3: a number is out of range" -- $H --pose "$fx/overflow.pose.json" --out x.glb
  check "eval pose unknown joint" 1 "unknown joint 'elbow'" -- $H --pose "$fx/unknown_joint.pose.json" --out x.glb
  check "eval pose rotation not unit" 1 "joint 'wrist'.*not a unit quaternion" -- $H --pose "$fx/not_unit.pose.json" --out x.glb
  check "eval pose malformed" 1 "malformed.pose.json: malformed JSON" -- $H --pose "$fx/malformed.pose.json" --out x.glb
  check "validate pose file is a directory" 1 "dir.json: is a directory" -- $furrow validate "$fx/pose_dir_rig.json"
  check "validate pose translation 1e308" 1 "joint 'wrist'.*exceeds the limit" -- $furrow validate "$fx/pose_far_rig.json"
  check "eval two final skin nodes" 2 "2 nodes of type 'skin' whose mesh no node reads \\(skin, skin2\\).*--output" -- $furrow eval "$fx/two_skins_rig.json" --out x.glb
  check "demo two final skin nodes" 2 "two_skins_rig.json: the rig has 2 nodes of type 'skin' whose mesh no node reads \\(skin, skin2\\)" -- $furrow demo --rig "$fx/two_skins_rig.json" --out demo
  check "eval range with a pose failing: no glb left" 1 "joint 'wrist'" -- $H --pose "$fx/far.pose.json" --frames 0:2 --out anim.glb
  check "eval OBJ frames with a pose failing: no frame left" 1 "joint 'wrist'" -- $H --pose "$fx/far.pose.json" --frames 0:2 --out f_%04d.obj
  check "eval animated glb write fails part way (disk full)" 1 "anim.glb: write failed" -- bash -c "$full_disk" 1000 $H --frames 0:2 --out anim.glb
  check "eval OBJ frames write fails part way (disk full)" 1 "f_0000.obj: write failed" -- bash -c "$full_disk" 4000 $H --frames 0:2 --out f_%04d.obj
else
  echo "sample hand missing: glTF and pose cases skipped"
fi

# --- What must work (item 5 of the reliability issue; item 5 of the regions issue) -----------------
out=$work/good && mkdir -p "$out"
"$furrow" validate "$fx/obj_rig.json" > "$out/validate.txt" 2>&1 || { echo "FAILED: validate of a rig on an OBJ mesh"; cat "$out/validate.txt"; failed=$((failed + 1)); }
grep -q "OK (4 nodes, 3 connections" "$out/validate.txt" || { echo "FAILED: validate OBJ rig output"; failed=$((failed + 1)); }
"$furrow" info "$fx/obj_rig.json" --evaluate > "$out/info.txt" 2>&1 || { echo "FAILED: info --evaluate of a rig on an OBJ mesh"; failed=$((failed + 1)); }
# `furrow region RIG` builds what the rig builds: its own region and remesh options (found by node
# type; here non-default levels, spacing and growth), so the same vertex count as the rig's remesh
# node; a flag overrides the rig's value.
region_vertices() { sed -nE 's/^.* groups, ([0-9]+) vertices.*$/\1/p' "$1" | head -1; }
"$furrow" region "$fx/obj_rig.json" --json "$out/region.json" > "$out/region.txt" 2>&1
"$furrow" region "$fx/obj_rig.json" --json "$out/region2.json" --spacing 0.002 > "$out/region_override.txt" 2>&1
rig_count=$(sed -nE 's/^ *out regionMeshes : RegionMeshes: [0-9]+ groups, ([0-9]+) vertices.*$/\1/p' "$out/info.txt")
cli_count=$(region_vertices "$out/region.txt") override_count=$(region_vertices "$out/region_override.txt")
echo "region vertices: rig's remesh node $rig_count, furrow region $cli_count, with --spacing 0.002 $override_count"
[ -n "$rig_count" ] && [ "$rig_count" = "$cli_count" ] || { echo "FAILED: furrow region differs from the rig's remesh node"; failed=$((failed + 1)); }
[ -n "$override_count" ] && [ "$override_count" -lt "$cli_count" ] || { echo "FAILED: --spacing did not override the rig"; failed=$((failed + 1)); }
"$furrow" region "$fx/nodes_lines.json" --json "$out/nodes_lines.json" > "$out/nodes_lines.txt" 2>&1 &&
  grep -q "^1 lines, 1 groups" "$out/nodes_lines.txt" || { echo "FAILED: furrow region on a nodes document's lines"; cat "$out/nodes_lines.txt"; failed=$((failed + 1)); }
echo "cases: $cases, failed: $failed"
[ "$cases" -ge 100 ] || { echo "FAILED: only $cases cases (the suite promises >= 100)"; failed=$((failed + 1)); }
[ "$failed" -eq 0 ]
