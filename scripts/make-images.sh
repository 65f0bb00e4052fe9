#!/usr/bin/env bash
# Makes the gallery's images in docs/images/ (docs/gallery.md): builds kdtrace and kdtrace-view,
# renders each gallery scene in scenes/ (default, spotlight, bunny, helmet, landscape, forest) with `kdtrace render`, and takes the viewer's OpenGL view of it
# under Xvfb (key p with --dump-prefix, as scripts/viewer-e2e.sh does). Scenes whose assets
# (../shared/assets) are missing are skipped with a message.
# Usage: scripts/make-images.sh [BUILD_DIR] (default build/release); extra env: THREADS (0: all).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
threads=${THREADS:-0}
out=docs/images
mkdir -p "$out"

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build" -j "$(nproc)" --target kdtrace
viewer=""
if cmake --build "$build" -j "$(nproc)" --target kdtrace-view 2>/dev/null; then
  viewer=$(find "$build" -name kdtrace-view -type f -perm -u+x | head -1)
fi
cli=$(find "$build" -name kdtrace -type f -perm -u+x | head -1)

# Takes the OpenGL view of scene $1 into $2 (needs xvfb-run and xdotool).
gl_view() {
  local scene=$1 png=$2 work pid wid
  work=$(mktemp -d)
  xvfb-run -a -s "-screen 0 1280x1024x24" bash -c '
    "$1" "$2" --no-panel --dump-prefix "$3/view" >"$3/log" 2>&1 &
    pid=$!
    wid=$(timeout 30 xdotool search --sync --name kdtrace | head -1)
    sleep 0.5
    xdotool windowfocus --sync "$wid" key p
    for _ in $(seq 600); do [ -s "$3/view-0.png" ] && break; sleep 0.05; done
    xdotool windowfocus --sync "$wid" key Escape
    wait "$pid"' _ "$viewer" "$scene" "$work"
  if [ -s "$work/view-0.png" ]; then cp "$work/view-0.png" "$png"; else cat "$work/log"; fi
  rm -rf "$work"
}

for name in default spotlight bunny helmet landscape forest; do
  scene=scenes/$name.json
  if ! "$cli" info "$scene" >/dev/null 2>"$out/.err"; then
    echo "make-images: skipping $scene: $(head -1 "$out/.err")"
    continue
  fi
  echo "make-images: $scene"
  "$cli" render "$scene" --threads "$threads" -o "$out/$name.png" | grep '^render:' || true
  if [ -n "$viewer" ] && command -v xvfb-run >/dev/null && command -v xdotool >/dev/null; then
    gl_view "$scene" "$out/$name-opengl.png"
  else
    echo "make-images: no viewer, xvfb-run or xdotool: no OpenGL view of $scene"
  fi
done
rm -f "$out/.err"
echo "make-images: images in $out"
