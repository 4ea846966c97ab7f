#!/usr/bin/env bash
# furrow validate / info / demo on the sample rig; the merged glTF it writes passes the Khronos
# validator. Skips (77) without the sample hand.
set -euo pipefail
furrow=$1 source=$2 out=$3
[ -f "$source/samples/assets/left.glb" ] || { echo "sample hand missing (samples/fetch_sample.sh)"; exit 77; }
rm -rf "$out" && mkdir -p "$out"
"$furrow" validate "$source/samples/hand_rig.json" | tee "$out/validate.txt"
grep -q "OK (10 nodes, 17 connections" "$out/validate.txt"
"$furrow" info "$source/samples/hand_rig.json" --evaluate > "$out/info.txt"
grep -q "LineSet: 22 lines" "$out/info.txt"
# furrow region on the rig uses the rig's own region and remesh nodes (anisotropic here): the
# same vertex count as the rig's remesh node; --mesh isotropic has about twice as many.
"$furrow" region "$source/samples/hand_rig.json" --json "$out/region.json" | tee "$out/region.txt"
rig_vertices=$(sed -nE 's/^ *out regionMeshes : RegionMeshes: [0-9]+ groups, ([0-9]+) vertices.*$/\1/p' "$out/info.txt")
[ -n "$rig_vertices" ] && grep -q " groups, $rig_vertices vertices" "$out/region.txt"
"$furrow" region "$source/samples/hand_rig.json" --mesh isotropic | tee "$out/region_isotropic.txt"
iso_vertices=$(sed -nE 's/^.* groups, ([0-9]+) vertices.*$/\1/p' "$out/region_isotropic.txt")
[ -n "$iso_vertices" ] && [ $((10 * rig_vertices)) -lt $((6 * iso_vertices)) ]
if "$furrow" region "$source/samples/hand_rig.json" --mesh sideways 2> "$out/mesh_error.txt"; then exit 1; fi
grep -q -- "--mesh" "$out/mesh_error.txt"
"$furrow" demo --out "$out/demo" | tee "$out/demo.txt"
for f in region.svg region.json depths.json hand_merged.glb hand_fist.glb; do
  [ -s "$out/demo/$f" ] || { echo "demo did not write $f"; exit 1; }
done
# Depth at rest is h0 (first line: 0.4 mm); the palm crease deepens as the hand closes, the
# knuckle wrinkle on the back flattens.
grep -E "^ +palm-distal +0\.400 +0\.[4-9][0-9]{2} .* 1\.[0-9]{3}$" "$out/demo.txt"
grep -E "^ +knuckle-index-pip +0\.150 .* 0\.000$" "$out/demo.txt"
# Determinism: a second run writes byte-identical files.
"$furrow" demo --out "$out/demo2" > /dev/null
for f in region.svg region.json depths.json hand_merged.glb hand_fist.glb; do cmp "$out/demo/$f" "$out/demo2/$f"; done
status=0
# furrow eval: an animated glTF of a range (twice: byte-identical), OBJ frames by a pattern, one
# posed frame from a pose file.
"$furrow" eval "$source/samples/hand_rig.json" --frames 0:48 --out "$out/eval/fist.glb" --stats | tee "$out/eval.txt"
grep -qE "49 frames at 24 fps, [0-9]+ morph targets" "$out/eval.txt"
"$furrow" eval "$source/samples/hand_rig.json" --frames 0:48 --out "$out/eval/fist2.glb" --quiet
cmp "$out/eval/fist.glb" "$out/eval/fist2.glb"
cmp "$out/eval/fist.glb" "$out/demo/hand_fist.glb"
"$furrow" eval "$source/samples/hand_rig.json" --frames 46:48 --out "$out/eval/fist_%04d.obj" --quiet
for f in 0046 0047 0048; do [ -s "$out/eval/fist_$f.obj" ] || { echo "eval did not write fist_$f.obj"; exit 1; }; done
"$furrow" eval "$source/samples/hand_rig.json" --pose "$source/samples/poses/fist.json" --frames 48 --out "$out/eval/one.obj" --quiet
cmp "$out/eval/one.obj" "$out/eval/fist_0048.obj"
# The posedDistance mode: deterministic, differs from the rig's restSpace, and an animated glTF of it warns
# that a viewer plays restSpace.
"$furrow" eval "$source/samples/hand_rig.json" --mode posedDistance --frames 48 --out "$out/eval/posed.obj" --quiet
"$furrow" eval "$source/samples/hand_rig.json" --mode posedDistance --frames 48 --out "$out/eval/posed2.obj" --quiet
cmp "$out/eval/posed.obj" "$out/eval/posed2.obj"
! cmp -s "$out/eval/posed.obj" "$out/eval/one.obj"
"$furrow" eval "$source/samples/hand_rig.json" --mode posedDistance --frames 47:48 --out "$out/eval/posed.glb" --quiet 2> "$out/posed.err"
grep -q "evaluates posedDistance" "$out/posed.err"
# The strain rig has two skin nodes (one skins the base mesh for its strainDriver): eval writes the
# one whose mesh no node reads, without --output.
"$furrow" eval "$source/samples/hand_rig_strain.json" --frames 0:1 --out "$out/eval/strain.glb" --quiet
[ -s "$out/eval/strain.glb" ]
bash "$source/tools/validate_gltf.sh" "$out/demo/hand_merged.glb" "$out/demo/hand_fist.glb" || status=$?
[ "$status" -eq 77 ] && echo "glTF validator not available: merged file not validated"
[ "$status" -eq 0 ] || [ "$status" -eq 77 ]
