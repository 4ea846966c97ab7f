#!/usr/bin/env bash
# Long fuzz runs, outside CI: tools/fuzz_long.sh RUNS TARGET...
# Runs each target of the `fuzz` preset (build it first: cmake --preset fuzz && cmake --build
# --preset fuzz) for RUNS executions on a working copy of its committed corpus, one after the
# other, stopping at the first crash. Logs, the grown corpus and any crashing input are kept in
# build/fuzz/long/<target>/; the last lines of each log give the execution count and the time.
# FURROW_FUZZ_FORK=N runs N worker processes (libFuzzer's -fork=N, one per core; RUNS counts the
# executions of all of them, crashes stop the run as before).
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { echo "usage: tools/fuzz_long.sh RUNS TARGET... (targets: $(ls tests/fuzz/corpus | tr '\n' ' '))" >&2; exit 2; }
runs=$1; shift
case $runs in ''|*[!0-9]*) echo "fuzz_long.sh: RUNS must be a whole number, got '$runs'" >&2; exit 2 ;; esac
for target in "$@"; do
  exe="build/fuzz/tests/fuzz/furrow_fuzz_$target"
  [ -x "$exe" ] || { echo "fuzz_long.sh: $exe not built (cmake --build --preset fuzz)" >&2; exit 2; }
  work="build/fuzz/long/$target"
  mkdir -p "$work/corpus"
  cp -n tests/fuzz/corpus/"$target"/* "$work/corpus/"
  echo "=== $target: $runs executions (log: $work/fuzz.log)"
  start=$(date +%s)
  fork=()
  [ -n "${FURROW_FUZZ_FORK:-}" ] && fork=(-fork="$FURROW_FUZZ_FORK")
  if ! "$exe" "${fork[@]}" -runs="$runs" -timeout=30 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$work/" "$work/corpus" >"$work/fuzz.log" 2>&1; then
    grep -E '^(==[0-9]+==|SUMMARY|fuzz:|terminate|  what|    #[0-9] )' "$work/fuzz.log" | tail -n 30
    echo "fuzz_long.sh: $target failed after $(( $(date +%s) - start )) s (input in $work/)" >&2
    exit 1
  fi
  grep -E '^stat::number_of_executed_units|^Done|^INFO: fuzzed for|^INFO: exiting' "$work/fuzz.log" | tail -n 2
  echo "=== $target: done in $(( $(date +%s) - start )) s"
done
