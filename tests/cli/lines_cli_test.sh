#!/usr/bin/env bash
# `furrow lines` end to end on the sample hand: strokes drawn on the hand (tests/cli/hand_strokes.py
# puts them exactly on its surface, from known UVs) are added from an OBJ (one `l` per edge, as
# Blender exports) and from JSON, listed, removed, mirrored onto the right hand; every result must
# pass `furrow validate` and give back the known UVs. Bad inputs must exit 2, name the culprit and
# leave the rig byte-identical with no temporary file beside it.
# Usage: lines_cli_test.sh FURROW SOURCE_DIR WORK_DIR   (exit 77 = skipped: no sample hand)
set -uo pipefail
furrow=$1 source=$2 work=$3
[ -f "$source/samples/assets/left.glb" ] || { echo "samples/assets/left.glb missing: skipped"; exit 77; }
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
ln -s "$source/samples/assets" assets && ln -s "$source/samples/poses" poses
cp "$source/samples/hand_rig.json" rig.json
failed=0
fail() { echo "FAILED: $*"; failed=$((failed + 1)); }
ok() { echo "ok: $*"; }

cat > strokes.json <<'JSON'
[{"name": "wrist-crease", "uv": [[0.66, 0.56], [0.70, 0.565], [0.74, 0.57]]},
 {"name": "back-crease", "uv": [[0.40, 0.62], [0.42, 0.635], [0.44, 0.64]]}]
JSON
python3 "$source/tests/cli/hand_strokes.py" assets/left.glb strokes.json drawn.obj truth.json --per-edge || exit 1
python3 "$source/tests/cli/hand_strokes.py" assets/left.glb strokes.json off.obj off_truth.json --offset 1e-5 || exit 1
drive="--joint middle-finger-phalanx-proximal --parent-joint middle-finger-metacarpal"

# The largest UV distance between the rig's lines and the known UVs (names prefixed by $3).
uv_error() {
  python3 - "$1" "$2" "${3:-}" <<'PY'
import json, sys
rig, truth, prefix = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), sys.argv[3]
lines = {l["name"]: l["points"] for n in rig["nodes"] if n["type"] == "wrinkleLines" for l in n["values"]["lines"]}
print(max(max(((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) ** 0.5 for a, b in zip(lines[prefix + s["name"]], s["uv"]))
          for s in truth))
PY
}
line_count() { python3 -c "import json,sys; print(sum(len(n['values'].get('lines',[])) for n in json.load(open(sys.argv[1]))['nodes'] if n['type']=='wrinkleLines'))" "$1"; }
validates() { "$furrow" validate "$1" > validate.out 2>&1 && grep -q ": OK" validate.out; }
below() { python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) < float(sys.argv[2]) else 1)" "$1" "$2"; }

# --- add from OBJ, list, remove ---------------------------------------------------------------------
if "$furrow" lines add rig.json --from-obj drawn.obj $drive > add.out 2>&1; then
  grep -q "added 2 line(s)" add.out && grep -q "wrist-crease: 17 points" add.out && ok "add from OBJ" || fail "add output: $(cat add.out)"
  [ "$(line_count rig.json)" = 24 ] && ok "24 lines" || fail "line count $(line_count rig.json)"
  err=$(uv_error rig.json truth.json); below "$err" 1e-9 && ok "UV within $err of the drawn UVs" || fail "UV error $err"
  validates rig.json && ok "validate after add" || fail "validate after add: $(cat validate.out)"
else
  fail "add from OBJ: $(cat add.out)"
fi
cp "$source/samples/hand_rig.json" again.json
"$furrow" lines add again.json --from-obj drawn.obj $drive > /dev/null 2>&1 && cmp -s again.json rig.json \
  && ok "same strokes, byte-identical rig" || fail "a second add of the same strokes differs"
"$furrow" lines list rig.json > list.out 2>&1 && grep -q "back-crease: 17 points" list.out && grep -q "24 line(s)" list.out \
  && ok "list" || fail "list: $(cat list.out)"
"$furrow" lines remove rig.json back-crease > remove.out 2>&1 && [ "$(line_count rig.json)" = 23 ] \
  && ! "$furrow" lines list rig.json | grep -q back-crease && ok "remove" || fail "remove: $(cat remove.out)"
validates rig.json && ok "validate after remove" || fail "validate after remove: $(cat validate.out)"

# --- add from JSON: the strokes 10 micrometres off the surface ---------------------------------------
"$furrow" lines remove rig.json wrist-crease > remove.out 2>&1 && [ "$(line_count rig.json)" = 22 ] || fail "remove 2: $(cat remove.out)"
python3 - <<'PY'
import json
obj = [l.split() for l in open("off.obj")]
v = [list(map(float, l[1:])) for l in obj if l and l[0] == "v"]
strokes, name = [], None
for l in obj:
    if l and l[0] == "o": name = l[1]
    if l and l[0] == "l": strokes.append({"name": name, "points": [v[int(i) - 1] for i in l[1:]], "a0": 0.0009})
json.dump(strokes, open("off.json", "w"))
PY
if "$furrow" lines add rig.json --from-json off.json --name-prefix json- $drive > addj.out 2>&1; then
  grep -q "max distance to the surface 1e-05" addj.out && ok "JSON strokes 1e-5 off the surface" || fail "JSON add output: $(cat addj.out)"
  err=$(uv_error rig.json off_truth.json json-); below "$err" 1e-6 && ok "off-surface UV within $err" || fail "off-surface UV error $err"
  grep -q '"a0": 0.0009' rig.json && ok "per-stroke a0 kept" || fail "per-stroke a0 lost"
  validates rig.json && ok "validate after JSON add" || fail "validate after JSON add: $(cat validate.out)"
else
  fail "add from JSON: $(cat addj.out)"
fi

# --- mirror onto the right hand ---------------------------------------------------------------------
if [ -f "$source/samples/assets/right.glb" ]; then
  if "$furrow" lines mirror rig.json --plane x --align-centers --to assets/right.glb --out right_rig.json > mirror.out 2>&1; then
    worst=$(grep -o "to the surface [0-9.e+-]*" mirror.out | awk '{print $4}' | sort -g | tail -1)
    below "$worst" 0.0005 && ok "mirrored points within $worst of the right hand" || fail "mirror distance $worst"
    grep -q '"file": "assets/right.glb"' right_rig.json && ok "mirrored rig reads the right hand" || fail "mirrored rig's mesh"
    validates right_rig.json && ok "validate mirrored rig" || fail "validate mirrored rig: $(cat validate.out)"
    "$furrow" lines mirror rig.json --plane x --align-centers --to assets/right.glb --out renamed.json --rename palm-=r-palm- \
      > rename.out 2>&1 && grep -q '"name": "r-palm-distal"' renamed.json && ! grep -q '"name": "palm-distal"' renamed.json \
      && ok "mirror --rename" || fail "mirror --rename: $(cat rename.out)"
  else
    fail "mirror: $(cat mirror.out)"
  fi
fi

# --- bad inputs: exit 2, the culprit named, rig.json untouched, no file left ------------------------
printf 'v 0 0 0\nv 0.001 0 0\nl 1 99\n' > badindex.obj
printf 'v 0 0 0\nv 0.001 0 0\nv 0 0.001 0\nv 0 0 0.001\nl 1 2\nl 1 3\nl 1 4\n' > branch.obj
python3 - <<'PY'
lines = open("drawn.obj").read().splitlines()
v = [i for i, l in enumerate(lines) if l.startswith("v ")]
x, y, z = map(float, lines[v[3]].split()[1:])
lines[v[3]] = "v %r %r %r" % (x, y + 0.05, z)  # 5 cm off the hand
open("far.obj", "w").write("\n".join(l.replace("o wrist-crease", "o far") for l in lines) + "\n")
PY
echo '[{"name": "x", "points": [[0,0,0],[0,0,0.001]], "depth": 1}]' > badkey.json
cp "$source/samples/hand_rig.json" fresh.json
snapshot() { find . -maxdepth 1 -type f | sort | xargs md5sum; }
out=$work.bad.out  # outside the folder watched for left files
bad() {
  local name=$1 pattern=$2; shift 2
  local before; before=$(snapshot)
  "$@" > "$out" 2>&1
  local code=$? problems=""
  [ "$code" -eq 2 ] || problems+=" exit $code, want 2;"
  grep -qE -- "$pattern" "$out" || problems+=" message lacks /$pattern/;"
  [ "$(snapshot)" = "$before" ] || problems+=" files changed or left: $(diff <(echo "$before") <(snapshot) | grep '^>' | tr '\n' ' ');"
  if [ -n "$problems" ]; then fail "$name:$problems"; sed 's/^/  | /' "$out" | head -5; else ok "$name -> 2: $(head -1 "$out" | cut -c1-150)"; fi
}
bad "missing stroke file" "missing.obj.*no such file" "$furrow" lines add rig.json --from-obj missing.obj
bad "missing rig" "nope.json.*no such file" "$furrow" lines add nope.json --from-obj drawn.obj
bad "stroke far from the surface" "far.obj:[0-9]+: stroke 0 'x-far', point 3 .* is 0.0[0-9]+ model units from the surface" \
  "$furrow" lines add rig.json --from-obj far.obj --name-prefix x-
bad "unknown line to remove" "has no line 'nope'" "$furrow" lines remove rig.json nope
bad "index of no vertex" "badindex.obj:3: vertex index 99" "$furrow" lines add rig.json --from-obj badindex.obj
bad "branching strokes" "branch.obj:7: .*3 line ends meet at vertex 1" "$furrow" lines add rig.json --from-obj branch.obj
bad "line already there" "already in node 'lines'" "$furrow" lines add rig.json --from-obj drawn.obj --name-prefix json-
bad "unknown joint" "joint 'no-such-joint' is not a joint" "$furrow" lines add rig.json --from-obj drawn.obj --name-prefix j- --joint no-such-joint
bad "unknown key" "badkey.json: stroke 0 'x': unknown key 'depth'" "$furrow" lines add rig.json --from-json badkey.json
bad "would not validate (the driver)" "joint 'wrist' has no parent joint" "$furrow" lines add fresh.json --from-obj drawn.obj --joint wrist
bad "bad mirror plane" "--plane 'w' is not x, y or z" "$furrow" lines mirror rig.json --plane w --to assets/right.glb --out m.json
bad "bad rename rule" "--rename 'l_' is not FROM=TO" "$furrow" lines mirror rig.json --plane x --to assets/right.glb --out m.json --rename l_
bad "no source" "exactly one of --from-obj or --from-json" "$furrow" lines add rig.json

[ "$failed" -eq 0 ] && echo "all passed" || { echo "$failed failed"; exit 1; }
