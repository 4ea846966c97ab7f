#!/usr/bin/env bash
# Builds Furrow (Release), fetches the sample hand and runs the main job on it: `furrow demo`,
# which evaluates samples/hand_rig.json and writes its outputs to out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${FURROW_JOBS:-$(nproc)}
bash tools/install_deps.sh
bash samples/fetch_sample.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs" --target furrow
./build/release/host_adapters/cli/furrow demo --out out/demo "$@"
