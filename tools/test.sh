#!/usr/bin/env bash
# Checks the formatting (clang-format-14 against .clang-format), then builds Furrow and runs the
# whole test suite: once in Release, once under AddressSanitizer +
# UBSan, the libFuzzer targets for a minute each (clang-14, ASan + UBSan), the threading test
# under ThreadSanitizer (clang-14), then installs the SDK and builds the sample plugin out of
# tree against it.
# Usage: tools/test.sh [format|release|asan|fuzz|tsan|install]...   (default: all six, in that order)
# FURROW_FUZZ_SECONDS: how long each fuzz target runs (default 60).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${FURROW_JOBS:-$(nproc)}
steps=("$@")
[ "${#steps[@]}" -gt 0 ] || steps=(format release asan fuzz tsan install)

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

# The fuzz and tsan presets need clang-14 and its runtimes (Debian: clang-14, libclang-rt-14-dev,
# which has libFuzzer and the sanitizer runtimes).
require_clang() {
  command -v clang++-14 >/dev/null || {
    echo "test.sh: clang++-14 is missing (apt-get install clang-14 libclang-rt-14-dev)" >&2; exit 1; }
}

# Runs every fuzz target on a scratch copy of its committed corpus (libFuzzer adds to it), after
# replaying its saved regressions; any crash, sanitizer report, leak or timeout fails the step
# (after all targets have run, so one report lists every broken target). Crash inputs and logs
# are saved in build/fuzz/artifacts/<target>/.
run_fuzz() {
  require_clang
  echo "=== configure + build (fuzz)"
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz -j "$jobs"
  local seconds=${FURROW_FUZZ_SECONDS:-60} target corpus exe failed=()
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  for target in rig_loader lines_reader region_pipeline pose_reader gltf_reader obj_reader; do
    exe="build/fuzz/tests/fuzz/furrow_fuzz_$target"
    mkdir -p "build/fuzz/artifacts/$target"
    if compgen -G "tests/fuzz/regressions/$target/*" >/dev/null; then
      echo "=== fuzz $target: replay regressions"
      if ! "$exe" -timeout=30 -rss_limit_mb=2048 -artifact_prefix="build/fuzz/artifacts/$target/" \
          tests/fuzz/regressions/"$target"/* >"build/fuzz/artifacts/$target/regressions.log" 2>&1; then
        grep -E '^(Running:|==[0-9]+==|SUMMARY|fuzz:|terminate|  what)' "build/fuzz/artifacts/$target/regressions.log" | tail -n 12
        echo "test.sh: fuzz target $target fails on a saved regression (log in build/fuzz/artifacts/$target/)" >&2
        failed+=("$target")
        continue
      fi
    fi
    corpus=$(mktemp -d)
    cp tests/fuzz/corpus/"$target"/* "$corpus"/
    [ "$target" = gltf_reader ] && [ -f samples/assets/left.glb ] && cp samples/assets/left.glb "$corpus"/
    echo "=== fuzz $target: ${seconds} s"
    local log="build/fuzz/artifacts/$target/fuzz.log" status=0
    "$exe" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="build/fuzz/artifacts/$target/" "$corpus" >"$log" 2>&1 || status=$?
    rm -rf "$corpus"
    if [ "$status" -ne 0 ]; then
      grep -E '^(==[0-9]+==|SUMMARY|fuzz:|terminate|  what|    #[0-9] )' "$log" | tail -n 30
      echo "test.sh: fuzz target $target failed (log and input in build/fuzz/artifacts/$target/)" >&2
      failed+=("$target")
      continue
    fi
    grep -E '^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)' "$log" || true
  done
  [ "${#failed[@]}" -eq 0 ] || { echo "test.sh: fuzz failed: ${failed[*]}" >&2; exit 1; }
}

for step in "${steps[@]}"; do
  case "$step" in
    format) echo "=== format (clang-format-14)"; bash tools/format.sh --check ;;
    release|asan) run_preset "$step" ;;
    fuzz) run_fuzz ;;
    tsan) require_clang; run_preset tsan ;;
    install)
      echo "=== install the SDK and build the sample plugin out of tree"
      [ -d build/release ] || { cmake --preset release >/dev/null; cmake --build --preset release -j "$jobs"; }
      rm -rf build/sdk build/plugin
      cmake --install build/release --prefix build/sdk >/dev/null
      cmake -S samples/plugin -B build/plugin -DCMAKE_PREFIX_PATH="$PWD/build/sdk" >/dev/null
      cmake --build build/plugin -j "$jobs"
      LD_LIBRARY_PATH="$PWD/build/sdk/lib" ctest --test-dir build/plugin --output-on-failure
      ;;
    *) echo "test.sh: unknown step '$step' (format, release, asan, fuzz, tsan, install)" >&2; exit 2 ;;
  esac
done
