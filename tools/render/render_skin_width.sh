#!/usr/bin/env bash
# Renders the sample hand's creases at rest with the profile's distance measured two ways (issue
# 12 item 1), same camera and light: merge.distance = uv (UV distance times one sigma per line, the
# model before) and = skin (on the rest surface, the default). Two close-ups: the middle finger's
# PIP crease and the palm's creases (tools/render/render_hand.py, views finger and crease).
# Writes samples/renders/hand_skin_width.png; intermediate files go to out/render/.
#
#   bash tools/render/render_skin_width.sh      # FRAME=0 SAMPLES=48 SIZE=800x600 THREADS=2
#
# Needs: Blender 3.4 (`blender`), rsvg-convert (librsvg2-bin), a built furrow (build/release).
name=render_skin_width default_frame=0 default_size=800x600
source "$(dirname "$0")/render_setup.sh"
trap 'rm -f samples/hand_rig_distance_uv.json samples/hand_rig_distance_skin.json' EXIT
for distance in uv skin; do
  # The sample rig with merge.distance set; relative paths in it resolve against samples/.
  python3 - "$distance" "samples/hand_rig_distance_$distance.json" <<'PY'
import json, sys
distance, out = sys.argv[1], sys.argv[2]
rig = json.load(open("samples/hand_rig.json"))
merge = [n for n in rig["nodes"] if n["type"] == "merge"]
if len(merge) != 1:
    sys.exit("render_skin_width: samples/hand_rig.json must have one merge node")
merge[0].setdefault("values", {})["distance"] = distance
json.dump(rig, open(out, "w"), indent=1)
PY
  "$furrow" eval "samples/hand_rig_distance_$distance.json" --frames "$frame:$((frame + 1))" --out "$work/distance_$distance.glb" --quiet
  rm -f "samples/hand_rig_distance_$distance.json"
  for view in finger crease; do
    echo "render_skin_width: distance $distance, view $view"
    render_view "$work/distance_$distance.glb" "$view" "$work/distance_${distance}_$view.png"
  done
done
python3 tools/render/compose.py --out "$renders/hand_skin_width.png" --height 420 \
  "$work/distance_uv_finger.png" "middle PIP, x0 = UV * sigma (before)" \
  "$work/distance_skin_finger.png" "middle PIP, x0 on the skin (now)" \
  "$work/distance_uv_crease.png" "palm, x0 = UV * sigma (before)" \
  "$work/distance_skin_crease.png" "palm, x0 on the skin (now)"
echo "render_skin_width: wrote $renders/hand_skin_width.png"
