#!/usr/bin/env bash
# Installs the Debian 12 packages kdtrace needs to build, test and benchmark.
# Idempotent: when every package is already present it returns without touching apt.
set -euo pipefail

packages=(
  build-essential cmake pkg-config ninja-build
  libglm-dev nlohmann-json3-dev libcli11-dev
  libtinygltf-dev libtinyobjloader-dev libopenimageio-dev openimageio-tools
  libgtest-dev libbenchmark-dev libcgal-dev
  libglfw3-dev libimgui-dev libepoxy-dev
  libembree-dev
  xvfb xauth xdotool imagemagick libgl1-mesa-dri mesa-utils
  clang libclang-rt-14-dev
  python3-matplotlib time  # GNU time: peak memory in bench/whole_renders.sh
  libopenmpi-dev openmpi-bin
  assimp-testmodels  # real-world glTF/OBJ files: the corpus sweep (tests/cli) and fuzz seeds
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "install-deps: installing ${missing[*]}" >&2
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
