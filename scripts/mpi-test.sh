#!/usr/bin/env bash
# CTest mpi_tile_farm (registered by engine/cli/mpi/CMakeLists.txt when MPI is found):
#   mpi-test.sh MPIRUN KDTRACE KDTRACE_MPI
# 1. `mpirun -n 4 kdtrace-mpi render` equals the single-process `kdtrace render`: the same floats
#    in the EXR (idiff with a zero threshold: the headers hold a date) and the same PNG bytes.
# 2. A rank that cannot read the scene ends the whole job with exit 2, quickly (under a timeout).
set -euo pipefail
mpirun=$1 kdtrace=$2 kdtrace_mpi=$3
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # containers run as root
work=$(mktemp -d "${TMPDIR:-/tmp}/kdtrace-mpi-test.XXXXXX")
trap 'rm -rf "$work"' EXIT
# 96x128: four 32-pixel tile rows, so each of the four ranks can get a band.
size=(--width 96 --height 128 --spp 2 --threads 1)
fail() { echo "mpi-test: FAIL: $*" >&2; exit 1; }

"$kdtrace" render "${size[@]}" -o "$work/single.png" >/dev/null 2>&1 || fail "single render"
"$kdtrace" render "${size[@]}" -o "$work/single.exr" >/dev/null 2>&1 || fail "single render"
timeout 60 "$mpirun" --oversubscribe -n 4 "$kdtrace_mpi" render "${size[@]}" -o "$work/farm.exr" \
  >"$work/farm.log" 2>&1 || { cat "$work/farm.log"; fail "mpirun -n 4"; }
grep -q "on 4 ranks" "$work/farm.log" || { cat "$work/farm.log"; fail "not run on 4 ranks"; }
# The farm's floats as an 8-bit PNG, through the same writer the single render used.
"$kdtrace" merge "$work/farm.exr" -o "$work/farm.png" >/dev/null || fail "merge of the farm image"
cmp "$work/single.png" "$work/farm.png" || fail "4-rank PNG differs from the single-process PNG"
if command -v idiff >/dev/null; then
  idiff -fail 0 -warn 0 "$work/single.exr" "$work/farm.exr" >/dev/null ||
    fail "4-rank EXR floats differ from the single-process EXR"
else
  echo "mpi-test: idiff (openimageio-tools) absent: EXR comparison skipped" >&2
fi

# Ranks 0-2 have the scene, rank 3 is given a missing file (MPMD launch, one MPI_COMM_WORLD).
set +e
start=$SECONDS
timeout 60 "$mpirun" --oversubscribe -n 3 "$kdtrace_mpi" render "${size[@]}" -o "$work/bad.png" \
  : -n 1 "$kdtrace_mpi" render "$work/missing.json" "${size[@]}" -o "$work/bad.png" \
  >"$work/bad.log" 2>&1
code=$?
set -e
[ "$code" -eq 2 ] || { cat "$work/bad.log"; fail "a rank without its scene: exit $code, expected 2"; }
grep -q "error on rank 3: .*missing.json" "$work/bad.log" || { cat "$work/bad.log"; fail "no message naming rank 3 and its scene"; }
[ ! -e "$work/bad.png" ] || fail "an image was written although a rank failed"
echo "mpi-test: PASS (4 ranks equal 1 process; a failing rank exits 2 in $((SECONDS - start)) s)"
