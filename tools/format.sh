#!/usr/bin/env bash
# Rewrites every C/C++ file git tracks as clang-format-14 formats it (.clang-format at the top).
# With --check it rewrites nothing and fails naming every file it would change: the first step of
# `tools/test.sh` (and so of CI).
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format-14 >/dev/null || { echo "format.sh: clang-format-14 is missing (apt-get install clang-format-14)" >&2; exit 1; }
files() { git ls-files -z '*.c' '*.cpp' '*.h'; }
count=$(git ls-files '*.c' '*.cpp' '*.h' | wc -l)
if [ "${1:-}" = "--check" ]; then
  unformatted=$(files | xargs -0 clang-format-14 --dry-run 2>&1 \
    | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: warning: code should be clang-formatted.*/\1/p' | sort -u)
  if [ -n "$unformatted" ]; then
    echo "$unformatted" | sed 's/^/  not formatted: /'
    echo "format.sh: $(echo "$unformatted" | wc -l) of $count files differ from clang-format-14's output; run tools/format.sh" >&2
    exit 1
  fi
  echo "format.sh: $count files formatted"
else
  files | xargs -0 clang-format-14 -i
  echo "format.sh: $count files formatted"
fi
