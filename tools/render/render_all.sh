#!/usr/bin/env bash
# Renders the README pictures of the animated hand rig with Blender's Cycles (CPU, headless):
# the palm at rest (frame 0), the palm in a fist (frame 48), a close-up of the palm's creases, and
# the three side by side. Writes samples/renders/*.png; intermediate files go to out/render/.
#
#   bash tools/render/render_all.sh            # SAMPLES=64 SIZE=960x720 CREASE_FRAME=12 THREADS=2
#
# Needs: Blender 3.4 (`blender`, Debian's build: python3-numpy), rsvg-convert (librsvg2-bin).
set -euo pipefail
cd "$(dirname "$0")/../.."
samples=${SAMPLES:-64}
size=${SIZE:-960x720}
threads=${THREADS:-2}
crease_frame=${CREASE_FRAME:-12}
fist_frame=${FIST_FRAME:-48}
jobs=${FURROW_JOBS:-2}
furrow=build/release/host_adapters/cli/furrow
renders=samples/renders
work=out/render
start=$(date +%s)
step() { echo "== [$(($(date +%s) - start)) s] $*"; }

command -v blender >/dev/null || { echo "render_all: blender not found" >&2; exit 1; }
command -v rsvg-convert >/dev/null || { echo "render_all: rsvg-convert not found (librsvg2-bin)" >&2; exit 1; }
step "building furrow (cmake --preset release)"
cmake --preset release >/dev/null
cmake --build build/release --target furrow -j "$jobs"
mkdir -p "$renders" "$work"

glb=$work/hand_fist.glb
step "furrow eval samples/hand_rig.json --frames 0:$fist_frame --out $glb"
"$furrow" eval samples/hand_rig.json --frames "0:$fist_frame" --out "$glb"

render() {  # frame view out
  step "render frame $1, $2 view -> $3"
  blender -b --python tools/render/render_hand.py -- --glb "$glb" --frame "$1" --view "$2" --out "$3" \
    --samples "$samples" --size "$size" --threads "$threads" 2>&1 |
    awk '/^\[render_hand|Error|error/ { print; fflush() }
         match($0, /Sample [0-9]+\/[0-9]+/) { split(substr($0, RSTART + 7, RLENGTH - 7), s, "/");
           if (s[1] % 16 == 0 && s[1] != last) { print "  sample " s[1] "/" s[2]; fflush(); last = s[1] } }' || true
  [ -s "$3" ] || { echo "render_all: $3 was not written" >&2; exit 1; }
}
render 0 palm "$renders/hand_rest_palm.png"
render "$fist_frame" palm "$renders/hand_fist_palm.png"
render "$crease_frame" crease "$renders/hand_palm_creases.png"

step "side by side -> $renders/hand_rest_fist_creases.png"
python3 tools/render/compose.py --out "$renders/hand_rest_fist_creases.png" --height 480 \
  "$renders/hand_rest_palm.png" "rest (frame 0)" \
  "$renders/hand_fist_palm.png" "fist (frame $fist_frame)" \
  "$renders/hand_palm_creases.png" "palm creases (frame $crease_frame)"
step "done"
