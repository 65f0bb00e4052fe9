#!/usr/bin/env bash
# Installs what kdtrace needs, builds everything (release preset) and runs the whole test suite.
# KDTRACE_PRESET=asan (or debug, tsan) runs the same suite under another preset.
set -euo pipefail
cd "$(dirname "$0")/.."

preset="${KDTRACE_PRESET:-release}"
./scripts/install-deps.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
ctest --preset "$preset" -j "$(nproc)"
