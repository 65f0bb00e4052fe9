#!/usr/bin/env bash
# Sanitizer runs, lean enough for CI on 2 cores:
#  - asan preset (AddressSanitizer + UndefinedBehaviorSanitizer): builds the engine, CLI, viewer
#    core and tests (no benchmarks) and runs the whole ctest suite;
#  - tsan preset (ThreadSanitizer): builds the test binaries only and runs the tests that exercise
#    threads: the renderer's thread pool, the kd-tree's parallel build, the viewer's trace job.
# SANITIZERS="asan tsan" (default) picks the runs; SANITIZER_JOBS the build parallelism.
# Prints the wall time of each run.
set -euo pipefail
cd "$(dirname "$0")/.."

jobs="${SANITIZER_JOBS:-$(nproc)}"
runs="${SANITIZERS:-asan tsan}"
tsan_filter="${TSAN_FILTER:-Render|Thread|TraceJob|Interrupt}"
# Embree's own threads (TBB) are not instrumented, so TSan reports their allocator's frees as races
# in libembree3: the Embree accelerator's tests run in the release and asan suites only.
# The corpus sweep (CliCorpus) matches "Render" but tests the loaders, one model at a time: it runs
# in the release and asan suites.
tsan_exclude="${TSAN_EXCLUDE:-Embree|CliCorpus}"
# The Xvfb viewer test drives llvmpipe, not our code, and takes minutes under ASan; Open MPI's own
# libraries leak at exit (LeakSanitizer reports them in libopen-pal), so the MPI farm test runs in
# the release suite only.
# The oracle's per-mesh sweeps run the same code on different meshes and take 20-115 s each under
# ASan (CGAL's exact arithmetic): the icosphere's sweep and the random-ray tests stay, the rest run
# in the release suite.
asan_heavy='Oracle\.(SliverFan|Bunny|TorusKnot|DisplacedSphere|HeightField|Teapot|Fandisk|Cow)HasNoLeaks'
asan_exclude="${ASAN_EXCLUDE:-viewer_e2e|mpi_tile_farm|$asan_heavy|MatchesBruteForceOnTheTeamsMeshes}"
status=0

# A sanitizer report fails the test that triggered it; leaks are reported at exit.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# Tests with a wall-clock budget (Ctrl-C within a second) stretch it by this factor.
export KDTRACE_TEST_TIME_SCALE="${KDTRACE_TEST_TIME_SCALE:-5}"
export TSAN_OPTIONS="${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}"

# Each step chained with &&: `set -e` does not apply inside a function called as an if condition.
run_asan() {
  cmake --preset asan -DKDTRACE_BUILD_BENCH=OFF >/dev/null &&
    cmake --build --preset asan -j "$jobs" &&
    ctest --preset asan -j "$jobs" -E "$asan_exclude"
}

run_tsan() {
  # OpenImageIO and tinygltf are not instrumented: only our own code's races are seen, which is
  # what the thread pool, kd-tree build and trace job tests are for.
  cmake --preset tsan -DKDTRACE_BUILD_BENCH=OFF >/dev/null &&
    cmake --build --preset tsan -j "$jobs" --target kdtrace engine_tests kdtree_tests cli_tests \
      viewer_tests &&
    ctest --preset tsan -j "$jobs" -R "$tsan_filter" -E "$tsan_exclude"
}

for run in $runs; do
  start=$(date +%s)
  if "run_$run"; then result=ok; else result=FAILED; status=1; fi
  echo "sanitizers: $run: $result in $(($(date +%s) - start)) s"
done
exit "$status"
