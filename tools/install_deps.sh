#!/usr/bin/env bash
# Installs, from Debian's packages, whatever of Furrow's build and test dependencies is missing.
# Safe to run again: it asks apt only for what dpkg does not already have.
set -euo pipefail
packages=(
  cmake g++ make ccache pkg-config git
  libeigen3-dev libcgal-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libtinygltf-dev libtinyobjloader-dev libcli11-dev libpolyclipping-dev
  clang-14 libclang-rt-14-dev clang-format-14
  python3-dev python3-numpy python3-pybind11
  nodejs npm
  assimp-testmodels assimp-utils
  blender
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node and npm may come from elsewhere than Debian (e.g. a preinstalled Node.js): accept them.
if command -v node >/dev/null && command -v npm >/dev/null; then
  missing=("${missing[@]/nodejs}"); missing=("${missing[@]/npm}")
fi
read -r -a missing <<< "${missing[*]}"
if [ "${#missing[@]}" -eq 0 ]; then
  echo "install_deps: all dependencies present"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
