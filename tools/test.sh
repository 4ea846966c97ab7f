#!/usr/bin/env bash
# Builds Furrow and runs the whole test suite: once in Release, once under AddressSanitizer +
# UBSan, then installs the SDK and builds the sample plugin out of tree against it.
# Usage: tools/test.sh [release|asan|install]...   (default: all three)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${FURROW_JOBS:-$(nproc)}
steps=("$@")
[ "${#steps[@]}" -gt 0 ] || steps=(release asan install)

bash tools/install_deps.sh
bash samples/fetch_sample.sh || echo "test.sh: the sample hand could not be fetched; tests that need it will skip"
# The Khronos glTF validator (npm) checks every glTF file the tests write.
validator="$PWD/build/tools/gltf-validator"
if [ ! -d "$validator/node_modules/gltf-validator" ]; then
  npm install --prefix "$validator" --no-audit --no-fund --silent gltf-validator@2.0.0-dev.3.10 \
    || echo "test.sh: gltf-validator could not be installed; the validation tests will skip"
fi
export FURROW_GLTF_VALIDATOR_DIR="$validator/node_modules"

run_preset() {
  local preset=$1
  echo "=== configure + build ($preset)"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j "$jobs"
  echo "=== test ($preset)"
  ctest --preset "$preset"
}

for step in "${steps[@]}"; do
  case "$step" in
    release|asan) run_preset "$step" ;;
    install)
      echo "=== install the SDK and build the sample plugin out of tree"
      [ -d build/release ] || { cmake --preset release >/dev/null; cmake --build --preset release -j "$jobs"; }
      rm -rf build/sdk build/plugin
      cmake --install build/release --prefix build/sdk >/dev/null
      cmake -S samples/plugin -B build/plugin -DCMAKE_PREFIX_PATH="$PWD/build/sdk" >/dev/null
      cmake --build build/plugin -j "$jobs"
      LD_LIBRARY_PATH="$PWD/build/sdk/lib" ctest --test-dir build/plugin --output-on-failure
      ;;
    *) echo "test.sh: unknown step '$step' (release, asan, install)" >&2; exit 2 ;;
  esac
done
