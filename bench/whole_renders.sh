#!/usr/bin/env bash
# Whole renders through the CLI, as a user runs them, for bench/report.sh ("Whole renders" in
# docs/performance.md): each scene at 1 and 2 threads with the depth-first integrator on the
# kd-tree, the wavefront integrator on the kd-tree and the wavefront integrator on Embree. The
# configurations alternate within each repeat, so that a change in the machine's load hits them
# alike. One CSV row per run: the render time the CLI reports (loading and building excluded), the
# process's wall time and peak memory (GNU time), and the rays by kind.
#
#   bench/whole_renders.sh KDTRACE_BINARY OUT.csv      # REPEATS=3 by default; QUICK=1: small images
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
kdtrace="$1"
out="$2"
repeats="${REPEATS:-3}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# scene file | options (the benchmark scene at the size and samples issue #20 names)
scenes=("default.json|" "landscape.json|")
if [ -f "$root/../shared/assets/meshes/stanford-bunny.obj" ]; then
  scenes+=("bench-bunny.json|--spp 16")
else
  echo "whole_renders: ../shared/assets absent, scenes/bench-bunny.json left out" >&2
fi
if [ -n "${QUICK:-}" ]; then
  for i in "${!scenes[@]}"; do scenes[$i]="${scenes[$i]} --width 200 --height 150"; done
fi

configs=()
if "$kdtrace" render --help | grep -q -- '--integrator'; then
  configs+=("recursive|kdtree" "wavefront|kdtree")
  wavefront="wavefront"
else
  configs+=("|kdtree")  # a binary from before the wavefront integrator: its one integrator
  wavefront=""
fi
if "$kdtrace" info "$root/scenes/default.json" --accel embree >/dev/null 2>&1; then
  configs+=("$wavefront|embree")
else
  echo "whole_renders: this build has no Embree, its column is left out" >&2
fi

field() {  # field LINE_PREFIX N: the N-th whitespace-separated word after the prefix
  grep "^$1" "$tmp/err" | tail -1 | sed "s/^$1 *//" | tr -d ',' | awk -v n="$2" '{print $n}'
}

echo "scene,threads,integrator,accel,repeat,render_seconds,wall_seconds,max_rss_kb,primary,shadow,reflection,refraction,skipped_shadow,skipped_reflection,skipped_refraction" >"$out"
for entry in "${scenes[@]}"; do
  scene="${entry%%|*}"
  options="${entry#*|}"
  for threads in 1 2; do
    for ((r = 1; r <= repeats; ++r)); do
      for config in "${configs[@]}"; do
        integrator="${config%%|*}"
        accel="${config#*|}"
        args=(render "$root/scenes/$scene" -o "$tmp/out.png" --threads "$threads" --accel "$accel")
        [ -n "$integrator" ] && args+=(--integrator "$integrator")
        # shellcheck disable=SC2206  # the options are words
        args+=($options)
        /usr/bin/time -f 'time: %e %M' -o "$tmp/time" "$kdtrace" "${args[@]}" 2>"$tmp/err" >/dev/null
        read -r _ wall rss <"$tmp/time"
        echo "$scene,$threads,${integrator:-default},$accel,$r,$(field 'render:' 2),$wall,$rss,$(field 'rays:' 1),$(field 'rays:' 3),$(field 'rays:' 5),$(field 'rays:' 7),$(field 'skipped:' 1),$(field 'skipped:' 3),$(field 'skipped:' 5)" >>"$out"
        echo "whole_renders: $scene $options, $threads threads, ${integrator:-default} + $accel: $(field 'render:' 2) s" >&2
      done
    done
  done
done
