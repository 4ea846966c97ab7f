#!/usr/bin/env bash
# Bad input to the furrow tool: clear messages and the documented exit codes, never a crash.
set -uo pipefail
furrow=$1 out=$2
rm -rf "$out" && mkdir -p "$out"
fail=0
expect() {  # expect CODE PATTERN -- command...
  local code=$1 pattern=$2; shift 3
  "$@" > "$out/stdout" 2> "$out/stderr"; local got=$?
  if [ "$got" -ne "$code" ] || ! grep -q -- "$pattern" "$out/stdout" "$out/stderr"; then
    echo "FAILED: $* -> exit $got (want $code), output:"; cat "$out/stdout" "$out/stderr"; fail=1
  else
    echo "ok: $* -> $code: $(grep -h -- "$pattern" "$out/stdout" "$out/stderr" | head -1)"
  fi
}
printf '{"format": 1, "nodes": [\n  {"type": "wrinkleLines", "name": "lines"},\n  {"type": "nope", "name": "x"}\n' > "$out/malformed.json"
printf '{"format": 1, "nodes": [{"type": "nope", "name": "x"}, {"type": "remesh", "name": "r", "values": {"growth": -1}}], "connections": []}' > "$out/bad.json"
printf '{"format": 1, "nodes": [{"type": "wrinkleLines", "name": "lines", "values": {"lines": [{"name": "crease", "points": [[0.2, 0.2], [1.7, 0.2]], "a0": 0.01, "h0": 0.001}]}}], "connections": []}' > "$out/outside.json"
expect 1 "malformed JSON" -- "$furrow" validate "$out/malformed.json"
expect 1 "unknown node type 'nope'" -- "$furrow" validate "$out/bad.json"
expect 1 "below the minimum 0" -- "$furrow" validate "$out/bad.json"
expect 1 "crease" -- "$furrow" validate "$out/outside.json"
expect 1 "cannot open the rig file" -- "$furrow" validate "$out/missing.json"
expect 2 "" -- "$furrow" profile --a0 -1 --h0 0.1 --s 0.9
expect 2 "" -- "$furrow" nosuchcommand
expect 1 "unknown node type 'nope'" -- "$furrow" nodes nope
# furrow eval: bad ranges, extensions and files are usage errors (2); a rig without a skin node
# and a rig whose pose cannot be evaluated are errors (1) naming the node.
printf '{"format": 1, "nodes": [{"type": "wrinkleLines", "name": "lines"}], "connections": []}' > "$out/noskin.json"
expect 2 "expected A:B" -- "$furrow" eval "$out/noskin.json" --frames 3:x --out "$out/x.glb"
expect 2 "the last frame is before the first" -- "$furrow" eval "$out/noskin.json" --frames 5:2 --out "$out/x.glb"
expect 2 "must be .glb, .gltf or .obj" -- "$furrow" eval "$out/noskin.json" --out "$out/x.fbx"
expect 2 "no such file" -- "$furrow" eval "$out/noskin.json" --pose "$out/nopose.json" --out "$out/x.glb"
expect 2 "0 nodes of type 'skin'" -- "$furrow" eval "$out/noskin.json" --out "$out/x.glb"
expect 2 "needs a frame pattern" -- "$furrow" eval "$out/noskin.json" --frames 0:3 --out "$out/x.obj"
expect 2 "must be one %d or %0Nd" -- "$furrow" eval "$out/noskin.json" --frames 0:3 --out "$out/x_%s.obj"
exit $fail
