#!/usr/bin/env bash
# furrow validate / demo on the body rig (samples/body_rig.json on samples/assets/body.glb, whose
# overlapping UV charts the reader moves into UV tiles): lines at both inner elbows, behind both
# knees and on the forehead deepen as samples/poses/body_bend.json bends them; the files written
# are deterministic and pass the Khronos validator. Skips (77) without the sample body.
set -euo pipefail
furrow=$1 source=$2 out=$3
[ -f "$source/samples/assets/body.glb" ] || { echo "sample body missing (samples/fetch_sample.sh)"; exit 77; }
rm -rf "$out" && mkdir -p "$out"
"$furrow" validate "$source/samples/body_rig.json" | tee "$out/validate.txt"
grep -q "OK (10 nodes, 17 connections" "$out/validate.txt"
"$furrow" demo --rig "$source/samples/body_rig.json" --out "$out/demo" | tee "$out/demo.txt"
grep -q "base mesh: Mesh: 3050 vertices, 5126 triangles, skinned" "$out/demo.txt"
grep -q "LineSet: 6 lines in 5 groups" "$out/demo.txt"
for f in region.svg region.json depths.json body_merged.glb body_bend.glb; do
  [ -s "$out/demo/$f" ] || { echo "demo did not write $f"; exit 1; }
done
# Depth at rest is h0; at the last frame (elbows 100, knees 90, brows 20 degrees) every line is
# deeper, the limbs' near their depth limits (5 and 6 mm).
grep -E "^ +elbow-left +1\.500 .* 4\.[0-9]{3}$" "$out/demo.txt"
grep -E "^ +elbow-right +1\.500 .* 4\.[0-9]{3}$" "$out/demo.txt"
grep -E "^ +knee-left +2\.000 .* 5\.[0-9]{3}$" "$out/demo.txt"
grep -E "^ +knee-right +2\.000 .* 5\.[0-9]{3}$" "$out/demo.txt"
grep -E "^ +forehead-1 +1\.000 .* 2\.[0-9]{3}$" "$out/demo.txt"
grep -E "^ +forehead-2 +1\.000 .* 2\.[0-9]{3}$" "$out/demo.txt"
# Determinism: a second run writes byte-identical files.
"$furrow" demo --rig "$source/samples/body_rig.json" --out "$out/demo2" > /dev/null
for f in region.svg region.json depths.json body_merged.glb body_bend.glb; do cmp "$out/demo/$f" "$out/demo2/$f"; done
status=0
bash "$source/tools/validate_gltf.sh" "$out/demo/body_merged.glb" "$out/demo/body_bend.glb" || status=$?
[ "$status" -eq 77 ] && echo "glTF validator not available: body files not validated"
[ "$status" -eq 0 ] || [ "$status" -eq 77 ]
