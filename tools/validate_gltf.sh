#!/usr/bin/env bash
# Validates glTF files with the Khronos glTF validator (npm gltf-validator@2.0.0-dev.3.10).
# Usage: tools/validate_gltf.sh FILE.glb|FILE.gltf ...
# Exit: 0 all valid (warnings allowed), 1 an error-severity issue, 2 usage, 77 node or the validator
# package unavailable (ctest treats 77 as "skipped").
# Installs nothing into the repository. Uses an installed package if it finds one (see
# tools/gltf_validate.mjs: $FURROW_GLTF_VALIDATOR_DIR, node resolution, `npm root -g`); otherwise
# runs it through `npx --yes -p gltf-validator@2.0.0-dev.3.10` (npm's cache), unless
# FURROW_NO_NPX=1.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
version="2.0.0-dev.3.10"
if [[ $# -eq 0 ]]; then
  echo "usage: $0 FILE.glb|FILE.gltf ..." >&2
  exit 2
fi
if ! command -v node >/dev/null 2>&1; then
  echo "validate_gltf: node is not installed; cannot run gltf-validator" >&2
  exit 77
fi
FURROW_GLTF_VALIDATOR_QUIET_MISSING=1 node "${here}/gltf_validate.mjs" "$@"
rc=$?
if [[ ${rc} -ne 77 ]]; then exit ${rc}; fi
if [[ "${FURROW_NO_NPX:-0}" == "1" ]] || ! command -v npx >/dev/null 2>&1; then
  echo "validate_gltf: gltf-validator not installed and npx unavailable" >&2
  exit 77
fi
# npx puts the package's node_modules/.bin on PATH; gltf_validate.mjs finds the package from there.
npx --yes -p "gltf-validator@${version}" -c "node '${here}/gltf_validate.mjs' $(printf "'%s' " "$@")"
rc=$?
# A failed npx (e.g. offline) must not look like a validation failure.
if [[ ${rc} -ne 0 && ${rc} -ne 1 ]]; then
  echo "validate_gltf: npx could not run gltf-validator@${version} (exit ${rc})" >&2
  exit 77
fi
exit ${rc}
