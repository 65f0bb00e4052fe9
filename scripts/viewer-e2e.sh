#!/usr/bin/env bash
# End-to-end test of kdtrace-view under Xvfb (Mesa llvmpipe), driven by real key and mouse events
# from xdotool. Usage: viewer-e2e.sh KDTRACE_VIEW KDTRACE PROJECT_DIR
# Exit 0: pass, 1: fail, 77: skipped (no xvfb-run, xdotool or ImageMagick).
# With KDTRACE_E2E_SCREENSHOTS=DIR it also writes the docs' screenshots (panel shown) to DIR.
set -uo pipefail

view=$1 cli=$2 project=$3
for tool in xvfb-run xdotool compare convert; do
  if ! command -v "$tool" >/dev/null; then
    echo "viewer-e2e: SKIP, $tool not found (scripts/install-deps.sh installs it)"
    exit 77
  fi
done
if [ -z "${KDTRACE_E2E_INNER:-}" ]; then
  export KDTRACE_E2E_INNER=1
  exec xvfb-run -a -s "-screen 0 1280x1024x24" "$0" "$@"
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scene=$project/scenes/default.json
[ -f "$scene" ] || scene=$project/tests/data/ui/diffuse_sphere.json
diffuse=$project/tests/data/ui/diffuse_sphere.json
W=320 H=240
failures=0
fail() { echo "viewer-e2e: FAIL: $*"; failures=$((failures + 1)); }
note() { echo "viewer-e2e: $*"; }

# Starts the viewer in the background; sets $pid and $wid.
start_viewer() {
  "$view" "$@" >>"$work/viewer.log" 2>&1 &
  pid=$!
  wid=$(timeout 20 xdotool search --sync --name kdtrace | head -1)
  [ -n "$wid" ] || { fail "no window"; return 1; }
  sleep 0.3
}
key() { xdotool windowfocus --sync "$wid" key "$1"; }
wait_file() {
  for _ in $(seq 300); do [ -s "$1" ] && return 0; sleep 0.05; done
  fail "timed out waiting for $1"
  return 1
}
# Presses p and waits for the n-th dump.
dump() { key p; wait_file "$work/view-$1.png"; }
# Presses Esc and waits for the viewer; sets $quit_seconds.
quit_viewer() {
  local t0 rc=0
  t0=$(date +%s.%N)
  key Escape
  wait "$pid" || rc=$?
  quit_seconds=$(echo "$(date +%s.%N) - $t0" | bc)
  [ "$rc" -eq 0 ] || fail "viewer exited with $rc"
}
psnr() { compare -metric PSNR "$1" "$2" null: 2>&1 | awk '{print $1}'; }
# Mean absolute difference per channel, in 1/255 units: "r g b".
mad255() {
  convert "$1" "$2" -compose difference -composite -separate -format "%[fx:mean*255] " info:
}
at_least() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a == "inf" || a + 0 >= b) }'; }

# 1. x traces the view and matches `kdtrace render`; y returns to the OpenGL image; a mouse drag
#    leaves ray-trace mode too.
note "scene $scene"
start_viewer "$scene" --width $W --height $H --threads 2 --no-panel \
  --dump-prefix "$work/view" --screenshot-on-trace-done "$work/traced.png"
dump 0
key x
wait_file "$work/traced.png"
key y
dump 1
cp "$work/traced.png" "$work/traced-first.png"
rm -f "$work/traced.png"
key x
wait_file "$work/traced.png" || true
xdotool mousemove --window "$wid" 100 100 sleep 0.1 mousedown 1 sleep 0.1 \
  mousemove --window "$wid" 130 110 sleep 0.1 mousemove --window "$wid" 160 120 sleep 0.1 mouseup 1
sleep 0.3
dump 2
key r
sleep 0.2
dump 3
quit_viewer
"$cli" render "$scene" --width $W --height $H --threads 2 -o "$work/cli.png" >/dev/null 2>&1 ||
  fail "kdtrace render failed"
p=$(psnr "$work/traced-first.png" "$work/cli.png")
note "PSNR(viewer trace, kdtrace render) = $p dB"
at_least "$p" 40 || fail "viewer trace differs from kdtrace render"
if [ "$scene" = "$project/scenes/default.json" ]; then
  # Mirrors, glass and shadows: the trace must look different from the GL preview.
  p=$(psnr "$work/traced-first.png" "$work/view-0.png")
  note "PSNR(viewer trace, GL preview) = $p dB (reflections and shadows only in the trace)"
  at_least "$p" 40 && fail "the traced image looks like the GL preview"
fi
p=$(psnr "$work/view-0.png" "$work/view-1.png")
note "PSNR(GL before x, GL after y) = $p dB"
at_least "$p" 60 || fail "y did not return to the OpenGL image"
p=$(psnr "$work/view-2.png" "$work/view-0.png")
q=$(psnr "$work/view-2.png" "$work/traced.png")
note "after a drag: PSNR to the GL start view $p dB, to the traced image $q dB (both differ)"
at_least "$p" 60 && fail "a drag did not move the camera"
at_least "$q" 60 && fail "a drag did not leave the ray-traced image"
p=$(psnr "$work/view-3.png" "$work/view-0.png")
note "PSNR(after drag and r, GL at start) = $p dB"
at_least "$p" 60 || fail "the drag did not return to OpenGL, or r did not reset the camera"

# 2. Only ambient and diffuse terms, no shadows (a convex object): the two renderers agree,
#    untextured, with a bilinear-filtered diffuse texture, with a normal map, an emissive texture
#    and a spot light (mapped_sphere.json), and lit by a spot light whose cone edge crosses the
#    sphere (spot_sphere.json: the same glTF falloff in GLSL and in the tracer), and with one
#    textured, normal-mapped sphere placed three times by instances, turned, mirrored and stretched
#    unevenly (instanced_spheres.json: instanced drawing against the two-level tracer).
for flat in "$diffuse" "$project/tests/data/ui/textured_sphere.json" \
  "$project/tests/data/ui/mapped_sphere.json" "$project/tests/data/ui/spot_sphere.json" \
  "$project/tests/data/ui/instanced_spheres.json"; do
  rm -f "$work"/view-*.png "$work/traced.png"
  start_viewer "$flat" --width $W --height $H --threads 2 --no-panel \
    --dump-prefix "$work/view" --screenshot-on-trace-done "$work/traced.png"
  dump 0
  key x
  wait_file "$work/traced.png"
  quit_viewer
  read -r r g b <<<"$(mad255 "$work/view-0.png" "$work/traced.png")"
  note "$(basename "$flat"): mean |GL - traced| per channel (1/255): R $r G $g B $b"
  for c in $r $g $b; do
    awk -v c="$c" 'BEGIN { exit !(c <= 2) }' || fail "GL and traced images differ by $c/255"
  done
done

# 3. A panel edit in ray-trace mode restarts the trace with the new value: a click on the left end
#    of the "recursion depth" slider (its place in the panel's fixed layout at 640x480) sets depth
#    0, and the new trace must equal `kdtrace render --depth 0`.
rm -f "$work/traced.png"
start_viewer "$scene" --width 640 --height 480 --threads 2 --screenshot-on-trace-done "$work/traced.png"
key x
wait_file "$work/traced.png"
mv "$work/traced.png" "$work/traced-depth5.png"
sleep 0.2
xdotool mousemove --window "$wid" 20 192 sleep 0.1 click 1
wait_file "$work/traced.png"
sleep 0.2
quit_viewer
"$cli" render "$scene" --width 640 --height 480 --depth 0 --threads 2 -o "$work/cli-depth0.png" \
  >/dev/null 2>&1 || fail "kdtrace render --depth 0 failed"
p=$(psnr "$work/traced.png" "$work/cli-depth0.png")
q=$(psnr "$work/traced.png" "$work/traced-depth5.png")
note "after the depth edit: PSNR to kdtrace render --depth 0 $p dB, to the depth-5 trace $q dB"
at_least "$p" 40 || fail "the edit did not restart the trace with depth 0"
at_least "$q" 60 && fail "the restarted trace did not change"

# 4. Closing the window during a long trace exits quickly and cleanly.
start_viewer "$scene" --width 640 --height 480 --spp 64 --threads 2 --no-panel
key x
sleep 0.5
quit_viewer
note "Esc during a trace: the viewer exited in $quit_seconds s"
awk -v t="$quit_seconds" 'BEGIN { exit !(t < 3) }' || fail "closing during a trace took $quit_seconds s"

# 5. A scene error is a message on stderr and exit code 2.
rc=0
"$view" "$work/missing.json" 2>"$work/err.txt" || rc=$?
[ "$rc" -eq 2 ] && grep -q "missing.json" "$work/err.txt" || fail "bad scene: exit $rc"

# 6. Live mode: x refines the still view to the image of `kdtrace render`; a drag keeps the view
#    ray traced (frames logged during it); r then refines the start view again; y returns to the
#    OpenGL image. The frame log's figures are printed, not asserted (a shared machine).
rm -f "$work"/view-*.png "$work/traced.png"
start_viewer "$scene" --width $W --height $H --threads 2 --no-panel --live --spp 4 \
  --frame-log "$work/frames.tsv" --dump-prefix "$work/view" --screenshot-on-trace-done "$work/traced.png"
dump 0
key x
wait_file "$work/traced.png"
mv "$work/traced.png" "$work/live-still.png"
lines_before=$(grep -vc '^#' "$work/frames.tsv")
# One xdotool process for the whole drag: one process per step costs tens of milliseconds each
# on a loaded machine and would pace the drag, and so the frames counted, slower than 20 per second.
steps=()
for i in $(seq 80); do steps+=(mousemove --window "$wid" $((100 + i)) $((100 + i / 4)) sleep 0.025); done
xdotool mousemove --window "$wid" 100 100 sleep 0.05 mousedown 1 "${steps[@]}" mouseup 1
sleep 0.05
key r
wait_file "$work/traced.png"
# The compare modes against the converged live image (docs/viewer.md, "Comparing"): c shows the
# OpenGL view left of the middle and the live image right of it, c again |OpenGL - live| times the
# panel's gain (8), c once more neither.
key c
sleep 0.3
dump 1
key c
sleep 0.3
dump 2
key c
key y
sleep 0.3
dump 3
quit_viewer
q=$((W / 4))
crop() { convert "$1" -crop "${q}x${H}+$2+0" +repage "$3"; }
crop "$work/view-1.png" 0 "$work/split-left.png"
crop "$work/view-0.png" 0 "$work/gl-left.png"
crop "$work/view-1.png" $((W - q)) "$work/split-right.png"
crop "$work/traced.png" $((W - q)) "$work/live-right.png"
p=$(psnr "$work/split-left.png" "$work/gl-left.png")
r=$(psnr "$work/split-right.png" "$work/live-right.png")
note "live split: PSNR of its left quarter to the OpenGL view $p dB, of its right quarter to the live image $r dB"
at_least "$p" 40 || fail "the split view's left half is not the OpenGL view"
at_least "$r" 40 || fail "the split view's right half is not the converged live image"
convert "$work/view-0.png" "$work/traced.png" -compose difference -composite \
  -evaluate multiply 8 "$work/difference-expected.png"
p=$(psnr "$work/view-2.png" "$work/difference-expected.png")
note "live difference: PSNR to |OpenGL - live| x 8 = $p dB"
at_least "$p" 40 || fail "the difference view is not |OpenGL - live image| x gain"
"$cli" render "$scene" --width $W --height $H --threads 2 --spp 4 -o "$work/cli-spp4.png" \
  >/dev/null 2>&1 || fail "kdtrace render --spp 4 failed"
drag_lines=$(awk -v n="$lines_before" '!/^#/ { k++; if (k > n && $2 != "1/1") c++ } END { print c + 0 }' "$work/frames.tsv")
note "live: $drag_lines low-resolution frames displayed during the 2 s drag"
[ "$drag_lines" -gt 0 ] || fail "no ray-traced frame was displayed during the drag"
# Intervals between displayed low-resolution frames (sorted, for the median), the slowest frame's
# trace time, and the time from the last low-resolution frame to the full-resolution 1-spp image.
awk -v n="$lines_before" '!/^#/ { k++; if (k <= n) next
    if ($2 != "1/1") { if (last != "") print "dt", $1 - last; last = $1; lastlow = $1
      if ($4 > slow) slow = $4 }
    else if (lastlow != "" && full == "") full = $1 - lastlow }
  END { print "slow", slow + 0; print "full", full + 0 }' "$work/frames.tsv" >"$work/figures.txt"
med=$(awk '$1 == "dt" { print $2 }' "$work/figures.txt" | sort -g | awk '{ v[NR] = $1 } END { print NR ? v[int((NR + 1) / 2)] : 0 }')
note "live drag: median $(awk -v d="$med" 'BEGIN { printf "%.1f", (d > 0 ? 1 / d : 0) }') fps between displayed frames, slowest frame $(awk '$1 == "slow" { print $2 }' "$work/figures.txt") ms, full resolution 1 spp $(awk '$1 == "full" { print $2 }' "$work/figures.txt") s after the last low-resolution frame"
for shot in live-still traced; do
  p=$(psnr "$work/$shot.png" "$work/cli-spp4.png")
  d=$(compare -metric AE "$work/$shot.png" "$work/cli-spp4.png" null: 2>&1)
  note "live $shot: PSNR to kdtrace render --spp 4 = $p dB, $d pixels differ"
  at_least "$p" 40 || fail "the converged live image ($shot) differs from kdtrace render"
done
p=$(psnr "$work/view-0.png" "$work/view-3.png")
note "live: PSNR(GL before x, GL after y) = $p dB"
at_least "$p" 60 || fail "y did not return to the OpenGL image from live mode"
cp "$work/frames.tsv" "${KDTRACE_E2E_FRAME_LOG:-/dev/null}" 2>/dev/null || true

if [ -n "${KDTRACE_E2E_SCREENSHOTS:-}" ]; then
  out=$KDTRACE_E2E_SCREENSHOTS
  start_viewer "$scene" --width 960 --height 640 --threads 2 --screenshot-on-trace-done \
    "$work/shot-traced.png"
  import -window "$wid" "$out/viewer-opengl.png"
  key x
  wait_file "$work/shot-traced.png"
  sleep 0.3
  import -window "$wid" "$out/viewer-raytraced.png"
  key c
  sleep 0.3
  import -window "$wid" "$out/viewer-compare-split.png"
  key c
  sleep 0.3
  import -window "$wid" "$out/viewer-compare-difference.png"
  quit_viewer
  start_viewer "$scene" --width 960 --height 640 --threads 2 --spp 16
  key x
  sleep 2
  import -window "$wid" "$out/viewer-tracing.png"
  quit_viewer
  # Live mode: converged at 4 spp, then mid-drag (the panel shows the resolution factor).
  start_viewer "$scene" --width 960 --height 640 --threads 2 --live --spp 4 \
    --screenshot-on-trace-done "$work/shot-live.png"
  key x
  wait_file "$work/shot-live.png"
  sleep 0.3
  import -window "$wid" "$out/viewer-live-converged.png"
  xdotool mousemove --window "$wid" 480 320 sleep 0.05 mousedown 1
  for i in $(seq 20); do xdotool mousemove --window "$wid" $((480 + 8 * i)) $((320 + i)) sleep 0.05; done
  import -window "$wid" "$out/viewer-live-drag.png"
  xdotool mouseup 1
  quit_viewer
  note "screenshots in $out"
fi

[ "$failures" -eq 0 ] || { cat "$work/viewer.log"; exit 1; }
note "PASS"
