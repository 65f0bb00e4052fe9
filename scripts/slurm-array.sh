#!/usr/bin/env bash
# Renders one image as a Slurm job array of N parts, then merges them in a dependent job.
#   sbatch --array=0-7 scripts/slurm-array.sh scenes/default.json out/final.png
# Each array task renders band $SLURM_ARRAY_TASK_ID of $SLURM_ARRAY_TASK_COUNT (kdtrace render
# --tile I/N, whole rows of 32-pixel tiles) to out/part-I.exr; task 0 also submits the merge,
# which runs once every task of the array has succeeded (afterok). See docs/cluster.md.
#SBATCH --job-name=kdtrace
#SBATCH --cpus-per-task=8
#SBATCH --time=01:00:00
#SBATCH --output=kdtrace-%A_%a.log
set -euo pipefail

scene=${1:?usage: sbatch --array=0-N scripts/slurm-array.sh SCENE OUTPUT [render options...]}
output=${2:?usage: sbatch --array=0-N scripts/slurm-array.sh SCENE OUTPUT [render options...]}
shift 2
kdtrace=${KDTRACE:-kdtrace}  # the installed binary, or build/<dir>/bin/kdtrace
index=${SLURM_ARRAY_TASK_ID:?run me with sbatch --array}
count=${SLURM_ARRAY_TASK_COUNT:?run me with sbatch --array}
# Task ids must be 0..count-1 (--array=0-7, not 1-8): a part per id, and the merge checks coverage.
parts=$(dirname "$output")/parts-${SLURM_ARRAY_JOB_ID}
mkdir -p "$parts"

if [ "$index" -eq 0 ]; then
  # The merge names every part; it fails with exit 2 naming the culprit if one is missing or wrong.
  sbatch --dependency="afterok:${SLURM_ARRAY_JOB_ID}" --job-name=kdtrace-merge \
    --output="kdtrace-merge-${SLURM_ARRAY_JOB_ID}.log" \
    --wrap="$kdtrace merge $parts/part-*.exr -o $output"
fi

"$kdtrace" render "$scene" "$@" --threads "${SLURM_CPUS_PER_TASK:-0}" \
  --tile "$index/$count" -o "$parts/part-$index.exr"
