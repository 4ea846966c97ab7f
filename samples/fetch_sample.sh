#!/usr/bin/env bash
# Fetches the WebXR generic hand (npm package @webxr-input-profiles/assets, MIT licence) into
# samples/assets/: left.glb, right.glb and the package's LICENSE.md.
# Idempotent: does nothing if both files are present. Needs npm (and tar); leaves no tarball in
# the repository (the package is packed into a temporary directory that is removed on exit).
#   FURROW_SAMPLE_PACKAGE  overrides the package spec (default: the version the README describes)
set -euo pipefail

package="${FURROW_SAMPLE_PACKAGE:-@webxr-input-profiles/assets@1.0.20}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
dest="${here}/assets"

if [[ -f "${dest}/left.glb" && -f "${dest}/right.glb" ]]; then
  echo "fetch_sample: ${dest}/left.glb and right.glb already present, nothing to do"
  exit 0
fi
if ! command -v npm >/dev/null 2>&1; then
  echo "fetch_sample: error: npm is not installed (needed to fetch ${package}); install Node.js/npm" >&2
  exit 1
fi
command -v tar >/dev/null 2>&1 || { echo "fetch_sample: error: tar is not installed" >&2; exit 1; }

tmp="$(mktemp -d)"
trap 'rm -rf "${tmp}"' EXIT
echo "fetch_sample: npm pack ${package} (about 94 MB download)"
tarball="$(cd "${tmp}" && npm pack --silent "${package}" | tail -n 1)"
if [[ -z "${tarball}" || ! -f "${tmp}/${tarball}" ]]; then
  echo "fetch_sample: error: npm pack ${package} produced no tarball" >&2
  exit 1
fi
inner="package/dist/profiles/generic-hand"
tar -xzf "${tmp}/${tarball}" -C "${tmp}" "${inner}/left.glb" "${inner}/right.glb" package/LICENSE.md
mkdir -p "${dest}"
for f in left.glb right.glb; do
  cp "${tmp}/${inner}/${f}" "${dest}/${f}.part" && mv "${dest}/${f}.part" "${dest}/${f}"
done
cp "${tmp}/package/LICENSE.md" "${dest}/LICENSE.md"
echo "fetch_sample: wrote ${dest}/left.glb, right.glb, LICENSE.md"
