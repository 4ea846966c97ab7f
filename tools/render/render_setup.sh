# Sourced by the side-by-side render scripts (render_drivers.sh, render_skin_width.sh): their
# settings, the checks of what they need, and one render call, so each script says only what it
# compares. Before sourcing, a script sets `name` (for messages), `default_frame` and
# `default_size`. From the environment: FRAME, SAMPLES (48), SIZE, THREADS (2).
# Needs: Blender 3.4 (`blender`), rsvg-convert (librsvg2-bin), a built furrow (build/release).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
frame=${FRAME:-$default_frame}
samples=${SAMPLES:-48}
size=${SIZE:-$default_size}
threads=${THREADS:-2}
furrow=build/release/host_adapters/cli/furrow
work=out/render
renders=samples/renders
[ -x "$furrow" ] || { echo "$name: build furrow first (cmake --build --preset release)" >&2; exit 1; }
command -v blender >/dev/null || { echo "$name: blender not found" >&2; exit 1; }
command -v rsvg-convert >/dev/null || { echo "$name: rsvg-convert not found (apt-get install librsvg2-bin)" >&2; exit 1; }
mkdir -p "$work" "$renders"

# render_view GLB VIEW OUT: frame $frame of GLB from tools/render/render_hand.py's VIEW into OUT;
# Blender's log goes beside it (OUT without .png, plus .log) and its tail to stderr on failure.
render_view() {
  local glb=$1 view=$2 out=$3
  local log=${out%.png}.log
  blender -b --python tools/render/render_hand.py -- --glb "$glb" --frame "$frame" --view "$view" \
    --out "$out" --samples "$samples" --size "$size" --threads "$threads" >"$log" 2>&1 ||
    { tail -n 20 "$log" >&2; exit 1; }
  [ -s "$out" ] || { echo "$name: $out was not written (log $log)" >&2; exit 1; }
}
