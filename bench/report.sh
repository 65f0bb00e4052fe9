#!/usr/bin/env bash
# One command for docs/performance.md and docs/images/perf-*.png: builds kdtrace_bench and
# aa_study (Release), runs the kd-tree build and traversal benchmarks (against Embree when it is
# installed), whole renders of the project's scenes (bench/whole_renders.sh) and the minimum path
# weight's speed against error, the anti-aliasing convergence study on scenes/edges.json and the
# thread scaling of the default scene, then plots with bench/plot_report.py (python3-matplotlib).
#
#   bench/report.sh                 # build in build/report
#   BUILD_DIR=build/mine bench/report.sh
#   QUICK=1 bench/report.sh         # fewer samples and repetitions, for a smoke test (~2 minutes)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build/report}"
case "$build" in /*) ;; *) build="$root/$build" ;; esac
data="$build/report-data"
jobs="${JOBS:-$(nproc)}"

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$jobs" --target kdtrace kdtrace_bench aa_study >/dev/null
mkdir -p "$data" "$root/docs/images"
bin="$build/bin"

start=$(date +%s)
if [ -n "${QUICK:-}" ]; then
  ref_spp=256 max_spp=64 repeats=1 bench_reps=1
else
  ref_spp=1024 max_spp=256 repeats=3 bench_reps=3
fi

echo "report: kd-tree and Embree build times" >&2
"$bin/kdtrace_bench" --benchmark_filter='^Build/' \
  --benchmark_out="$data/build.json" --benchmark_out_format=json >/dev/null
echo "report: traversal, one thread, $bench_reps repetitions" >&2
"$bin/kdtrace_bench" --benchmark_filter='^Trace/.*/1/' --benchmark_repetitions="$bench_reps" \
  --benchmark_out="$data/trace.json" --benchmark_out_format=json >/dev/null
echo "report: anti-aliasing convergence on scenes/edges.json" >&2
"$bin/aa_study" convergence "$root/scenes/edges.json" "$data/convergence.csv" \
  --ref-spp "$ref_spp" --max-spp "$max_spp" --repeats "$repeats" \
  --reference-image "$root/docs/images/perf-edges-reference.png"
echo "report: whole renders (bench/whole_renders.sh)" >&2
REPEATS="$repeats" "$root/bench/whole_renders.sh" "$bin/kdtrace" "$data/whole_renders.csv"
# The minimum path weight matters where mirrors and glass meet: the benchmark scene when the team's
# bunny is there, else the default scene.
mw_scene=default.json
[ -f "$root/../shared/assets/meshes/stanford-bunny.obj" ] && mw_scene=bench-bunny.json
mw_size=(--width 512 --height 512)
[ -n "${QUICK:-}" ] && mw_size=(--width 128 --height 128)
echo "report: minimum path weight on scenes/$mw_scene" >&2
echo "scenes/$mw_scene, ${mw_size[*]}, 4 jittered spp" >"$data/minweight.scene"
"$bin/aa_study" minweight "$root/scenes/$mw_scene" "$data/minweight.csv" "${mw_size[@]}" \
  --spp 4 --repeats "$repeats"
echo "report: thread scaling on scenes/default.json" >&2
"$bin/aa_study" threads "$root/scenes/default.json" "$data/threads.csv" --repeats "$repeats"

# Debian's python3-matplotlib lives in /usr/bin/python3's path; another python3 first in PATH
# (pyenv, a venv) may lack it.
python=python3
for p in /usr/bin/python3 python3; do
  if "$p" -c 'import matplotlib' 2>/dev/null; then python="$p"; break; fi
done
MACHINE="$(lscpu | grep 'Model name' | head -1 | sed 's/Model name: *//'), $(nproc) cores" \
DATE="$(date -u '+%Y-%m-%d %H:%M UTC')" \
COMMAND="bench/report.sh${QUICK:+ (QUICK=1)}" \
RUNTIME="$(( $(date +%s) - start ))" REPEATS="$repeats" REF_SPP="$ref_spp" \
  "$python" "$root/bench/plot_report.py" "$data" "$root/docs"
echo "report: wrote docs/performance.md and docs/images/perf-*.png in $(( $(date +%s) - start )) s" >&2
