#!/bin/bash
# Render a folder of point files on a SLURM cluster: task K of an array of N renders shard
# K/N of the batch (a stable hash of each file's path decides its shard, so the tasks need
# no coordination), and writes its own manifest.
#
#   sbatch --array=1-4 --cpus-per-task=2 examples/slurm/render-array.sbatch
#   splinefig merge-manifests out/manifest-*.json --inputs data --recursive -o out/manifest.json
#
# Environment (relative paths are taken from the folder sbatch was run in):
#   DATA       the input folder (default: data)
#   OUT        the output folder (default: out)
#   SPLINEFIG  the splinefig binary (default: splinefig on PATH)
#   SHARDS     N, the number of shards (default: the array's task count). Set it when
#              resubmitting part of an array: SHARDS=4 sbatch --array=2 ... --skip-up-to-date
# Arguments after the script name go to `splinefig batch` (--skip-up-to-date, --format svg,
# --size 8cmx6cm, --style report.toml, ...).
#SBATCH --job-name=splinefig
#SBATCH --cpus-per-task=1
set -euo pipefail
DATA=${DATA:-data}
OUT=${OUT:-out}
K=${SLURM_ARRAY_TASK_ID:?submit this script as an array job: sbatch --array=1-N}
N=${SHARDS:-${SLURM_ARRAY_TASK_COUNT:?submit this script as an array job: sbatch --array=1-N}}
# exec: splinefig itself gets the scheduler's SIGTERM (scancel, a time limit), finishes the
# files it is writing, starts no more and writes its manifest; --skip-up-to-date resumes.
exec "${SPLINEFIG:-splinefig}" batch "$DATA" --recursive --out-dir "$OUT" \
  --shard "$K/$N" --manifest "$OUT/manifest-$K.json" -j "${SLURM_CPUS_PER_TASK:-1}" "$@"
