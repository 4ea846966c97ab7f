#!/usr/bin/env bash
# furrow validate / info / demo on the sample rig; the merged glTF it writes passes the Khronos
# validator. Skips (77) without the sample hand.
set -euo pipefail
furrow=$1 source=$2 out=$3
[ -f "$source/samples/assets/left.glb" ] || { echo "sample hand missing (samples/fetch_sample.sh)"; exit 77; }
rm -rf "$out" && mkdir -p "$out"
"$furrow" validate "$source/samples/hand_rig.json" | tee "$out/validate.txt"
grep -q "OK (5 nodes, 5 connections" "$out/validate.txt"
"$furrow" info "$source/samples/hand_rig.json" --evaluate > "$out/info.txt"
grep -q "LineSet: 18 lines" "$out/info.txt"
"$furrow" demo --out "$out/demo" | tee "$out/demo.txt"
for f in region.svg region.json profiles.json hand_merged.glb; do
  [ -s "$out/demo/$f" ] || { echo "demo did not write $f"; exit 1; }
done
# Depth at rest is h0, and the crease deepens with the bend (first line: h0 = 0.4 mm).
grep -E "^ +palm-distal +0\.400 " "$out/demo.txt"
# Determinism: a second run writes byte-identical files.
"$furrow" demo --out "$out/demo2" > /dev/null
for f in region.svg region.json profiles.json hand_merged.glb; do cmp "$out/demo/$f" "$out/demo2/$f"; done
status=0
bash "$source/tools/validate_gltf.sh" "$out/demo/hand_merged.glb" || status=$?
[ "$status" -eq 77 ] && echo "glTF validator not available: merged file not validated"
[ "$status" -eq 0 ] || [ "$status" -eq 77 ]
