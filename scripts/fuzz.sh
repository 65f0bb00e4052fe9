#!/usr/bin/env bash
# Builds the loader fuzz targets with clang (libFuzzer + ASan + UBSan) in build/fuzz and runs each
# for FUZZ_SECONDS (default 60). Prints the execution count per target; any crash, sanitizer
# report, leak, timeout or out-of-memory fails the script. Crash inputs are kept in build/fuzz/crashes/.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build/fuzz"
seconds="${FUZZ_SECONDS:-60}"
max_len="${FUZZ_MAX_LEN:-16384}"
jobs="${FUZZ_BUILD_JOBS:-2}"
targets=(fuzz_json_scene fuzz_obj fuzz_gltf)

# The fuzz preset (CMakePresets.json): clang, only the engine and these targets, no tests.
(cd "$root" && cmake --preset fuzz >/dev/null)
cmake --build "$build" -j "$jobs" --target "${targets[@]}"

# Seeds: hand-written JSON/OBJ files, and glTF/GLB files made by tests/fuzz/make_seeds.py (kept
# in the repository so that CI needs no Python). The working corpus lives in the build folder and
# grows from run to run.
for kind in json obj gltf; do
  mkdir -p "$build/corpus/$kind"
  cp -n "$root/tests/fuzz/seeds/$kind/"* "$build/corpus/$kind/"
done
# Real-world seeds: the small glTF/GLB/OBJ files of Debian's assimp-testmodels (installed by
# scripts/install-deps.sh), copied at fuzz time, never into the repository. A .gltf seed's
# external buffers are not beside it in the corpus, so its later buffer reads fail early; the JSON
# structure is what it seeds.
assimp="${FUZZ_ASSIMP_MODELS:-/usr/share/assimp/models}"
seed_max="${FUZZ_SEED_MAX_BYTES:-$max_len}"
if [ -d "$assimp" ]; then
  added=0
  while IFS= read -r -d '' f; do
    ext="${f##*.}"
    case "${ext,,}" in
      gltf | glb) kind=gltf ;;
      obj) kind=obj ;;
      *) continue ;;
    esac
    # Named after the file's path so that two models' "Box.gltf" do not collide.
    name="assimp-$(echo "${f#"$assimp"/}" | tr '/ ' '__')"
    cp -n "$f" "$build/corpus/$kind/$name" && added=$((added + 1))
  done < <(find "$assimp" -type f \( -iname '*.gltf' -o -iname '*.glb' -o -iname '*.obj' \) \
    -size -"$((seed_max + 1))"c -print0)
  echo "fuzz: $added seed files from $assimp (at most $seed_max bytes each)"
fi
mkdir -p "$build/crashes"

declare -A corpus=([fuzz_json_scene]=json [fuzz_obj]=obj [fuzz_gltf]=gltf)
status=0
for t in "${targets[@]}"; do
  kind="${corpus[$t]}"
  log="$build/$t.log"
  # -rss_limit_mb also caps single allocations: a loader that allocates gigabytes on a 16 KiB
  # input is a finding. ASan's leak check runs at exit (detect_leaks=1 is its default on Linux).
  if ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$build/fuzz/$t" "$build/corpus/$kind" -dict="$root/tests/fuzz/$kind.dict" \
      -max_total_time="$seconds" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="$build/crashes/$t-" -print_final_stats=1 >"$log" 2>&1; then
    result="ok"
  else
    result="FAILED (see $log)"
    status=1
    tail -n 40 "$log" >&2
  fi
  execs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')"
  cov="$(grep -o 'cov: [0-9]*' "$log" | tail -n 1 || true)"
  echo "fuzz: $t: $execs executions in ${seconds}s, ${cov:-cov: ?}, $result"
done
exit "$status"
