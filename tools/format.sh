#!/usr/bin/env bash
# Rewrites every C/C++ file git tracks as clang-format-14 formats it (.clang-format at the top).
# `tools/test.sh format` (the first CI step) fails on any file this would change.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format-14 >/dev/null || { echo "format.sh: clang-format-14 is missing (apt-get install clang-format-14)" >&2; exit 1; }
git ls-files -z '*.c' '*.cpp' '*.h' | xargs -0 clang-format-14 -i
echo "format.sh: $(git ls-files '*.c' '*.cpp' '*.h' | wc -l) files formatted"
