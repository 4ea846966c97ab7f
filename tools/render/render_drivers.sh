#!/usr/bin/env bash
# Renders the palm creases of the sample fist with both drivers side by side (Blender 3.4 Cycles,
# CPU, headless): samples/hand_rig.json (wrinkleDriver: S from the joints' bend) and
# samples/hand_rig_strain.json (strainDriver: S measured on the skinned base mesh, depth per
# station), the same frame, camera and light (tools/render/render_hand.py, crease view).
# Writes samples/renders/hand_drivers_creases.png; intermediate files go to out/render/.
#
#   bash tools/render/render_drivers.sh        # FRAME=24 SAMPLES=48 SIZE=960x720 THREADS=2
#
# Needs: Blender 3.4 (`blender`), rsvg-convert (librsvg2-bin), a built furrow (build/release).
name=render_drivers default_frame=24 default_size=960x720
source "$(dirname "$0")/render_setup.sh"
"$furrow" eval samples/hand_rig.json --frames "0:$frame" --out "$work/joint.glb" --quiet
"$furrow" eval samples/hand_rig_strain.json --frames "0:$frame" --output skin.mesh --out "$work/strain.glb" --quiet
for rig in joint strain; do
  echo "render_drivers: $rig, frame $frame"
  render_view "$work/$rig.glb" crease "$work/${rig}_creases.png"
done
python3 tools/render/compose.py --out "$renders/hand_drivers_creases.png" --height 480 \
  "$work/joint_creases.png" "joint driver (frame $frame)" \
  "$work/strain_creases.png" "strain driver (frame $frame)"
echo "render_drivers: wrote $renders/hand_drivers_creases.png"
