#!/usr/bin/env bash
# Installs what kdtrace needs, builds it (release preset) and renders the default scene.
# Extra arguments go to `kdtrace render`, e.g. --spp 16 --threads 2.
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target kdtrace -j "$(nproc)"
mkdir -p out
./build/release/bin/kdtrace render -o out/default.png "$@"
echo "The default scene is in $(pwd)/out/default.png"
