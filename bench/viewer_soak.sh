#!/usr/bin/env bash
# Memory of kdtrace-view in live mode while the camera is dragged without pause (issue #21's
# "memory stays flat"): under Xvfb, an xdotool drag orbits the default scene for SECONDS (60 by
# default) and the viewer's resident set (VmRSS) is sampled every second. Prints the samples, the
# growth after the third second and the frames the frame log counted; exits 1 when the growth
# exceeds LIMIT_MB (5). A benchmark: its figures depend on the machine, so it is not in ctest.
#
#   bench/viewer_soak.sh build/release/bin/kdtrace-view [SCENE]   # SOAK_SECONDS=60 LIMIT_MB=5 W=800 H=600
set -uo pipefail

view=$1
scene=${2:-$(cd "$(dirname "$0")/.." && pwd)/scenes/default.json}
seconds=${SOAK_SECONDS:-60}
limit=${LIMIT_MB:-5}
W=${W:-800} H=${H:-600}
for tool in xvfb-run xdotool; do
  command -v "$tool" >/dev/null || { echo "viewer_soak: $tool not found"; exit 77; }
done
if [ -z "${KDTRACE_SOAK_INNER:-}" ]; then
  export KDTRACE_SOAK_INNER=1
  exec xvfb-run -a -s "-screen 0 1280x1024x24" "$0" "$@"
fi

work=$(mktemp -d)
trap 'kill "$pid" 2>/dev/null; rm -rf "$work"' EXIT
"$view" "$scene" --width "$W" --height "$H" --threads 2 --no-panel --live \
  --frame-log "$work/frames.tsv" >"$work/log" 2>&1 &
pid=$!
wid=$(timeout 20 xdotool search --sync --name kdtrace | head -1)
[ -n "$wid" ] || { echo "viewer_soak: no window"; cat "$work/log"; exit 1; }
sleep 0.5
xdotool windowfocus --sync "$wid" key x
sleep 1
rss() { awk '/^VmRSS:/ { print $2 }' "/proc/$pid/status"; }

# Back and forth across the window, one step every 20 ms, the button held throughout.
xdotool mousemove --window "$wid" $((W / 4)) $((H / 2)) mousedown 1
(
  x=$((W / 4)) dx=6
  while :; do
    x=$((x + dx))
    if [ "$x" -gt $((3 * W / 4)) ] || [ "$x" -lt $((W / 4)) ]; then dx=$((-dx)); fi
    xdotool mousemove --window "$wid" "$x" $((H / 2))
    sleep 0.02
  done
) &
mover=$!
samples=()
for ((s = 0; s <= seconds; ++s)); do
  samples+=("$(rss)")
  sleep 1
done
kill "$mover"
xdotool mouseup 1
xdotool windowfocus --sync "$wid" key Escape
wait "$pid"

# The still view's refinement, started by x, holds its full-resolution buffers until the drag's
# first frame cancels it: the baseline is the third second of the drag, when only live frames run.
first=${samples[3]}
peak=$first
for v in "${samples[@]:3}"; do [ "$v" -gt "$peak" ] && peak=$v; done
last=${samples[-1]}
frames=$(grep -vc '^#' "$work/frames.tsv")
echo "viewer_soak: VmRSS every second (kB): ${samples[*]}"
echo "viewer_soak: after 3 s $((first / 1024)) MB, peak $((peak / 1024)) MB, at ${seconds} s $((last / 1024)) MB: growth $(((peak - first) / 1024)) MB (limit $limit MB); $frames ray-traced frames displayed"
[ $(((peak - first) / 1024)) -le "$limit" ]
