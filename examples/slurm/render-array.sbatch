#!/bin/bash
# Render a folder of point files on a SLURM cluster: task K of an array of N renders shard
# K/N of the batch (a stable hash of each file's path decides its shard, so the tasks need
# no coordination), and writes its own manifest.
#
#   sbatch --array=1-4 --cpus-per-task=2 examples/slurm/render-array.sbatch
#   splinefig merge-manifests out/manifest-*.json --inputs data --recursive -o out/manifest.json
#
# Environment (relative paths are taken from the folder sbatch was run in):
#   DATA        the input folder (default: data); always taken as a path, never as an
#               option, even when it starts with "-"
#   OUT         the output folder (default: out)
#   SPLINEFIG   the splinefig binary (default: splinefig on PATH)
#   SHARDS      N, the number of shards (default: the array's task count). Set it when
#               resubmitting part of an array: SHARDS=4 sbatch --array=2 ... --skip-up-to-date
#   SHARD_BASE  what the first task ID is: 1 (--array=1-N, shard K is task K) or 0
#               (--array=0-M, common: shard K is task K-1). The default is 0 when the array
#               starts at 0 (SLURM_ARRAY_TASK_MIN), else 1; set SHARD_BASE=0 when
#               resubmitting part of a 0-based array (SHARDS=4 SHARD_BASE=0 sbatch --array=2).
# Arguments after the script name go to `splinefig batch` (--skip-up-to-date, --format svg,
# --size 8cmx6cm, --style report.toml, ...); options only: the input is DATA.
#SBATCH --job-name=splinefig
#SBATCH --cpus-per-task=1
set -euo pipefail
DATA=${DATA:-data}
OUT=${OUT:-out}
if [ -z "$DATA" ] || [ -z "$OUT" ]; then
  echo "render-array.sbatch: DATA and OUT must not be empty" >&2
  exit 2
fi
ID=${SLURM_ARRAY_TASK_ID:?submit this script as an array job: sbatch --array=1-N}
N=${SHARDS:-${SLURM_ARRAY_TASK_COUNT:?submit this script as an array job: sbatch --array=1-N}}
if [ -z "${SHARD_BASE:-}" ]; then
  if [ "${SLURM_ARRAY_TASK_MIN:-1}" = 0 ]; then SHARD_BASE=0; else SHARD_BASE=1; fi
fi
ok=yes
case "$ID" in '' | *[!0-9]*) ok=no ;; esac
case "$N" in '' | *[!0-9]*) ok=no ;; esac
case "$SHARD_BASE" in 0 | 1) ;; *) ok=no ;; esac
if [ "$ok" != yes ]; then
  echo "render-array.sbatch: need a numeric task ID and shard count and SHARD_BASE 0 or 1" \
    "(SLURM_ARRAY_TASK_ID=$ID, SHARDS=$N, SHARD_BASE=$SHARD_BASE)" >&2
  exit 2
fi
K=$((ID + 1 - SHARD_BASE))
if [ "$K" -lt 1 ] || [ "$K" -gt "$N" ]; then
  echo "render-array.sbatch: task $ID is shard $K of $N, which does not exist:" \
    "a 0-based array (--array=0-$((N - 1))) needs SHARD_BASE=0, a 1-based one --array=1-$N" >&2
  exit 2
fi
# exec: splinefig itself gets the scheduler's SIGTERM (scancel, a time limit), finishes the
# files it is writing, starts no more and writes its manifest; --skip-up-to-date resumes.
# The input comes last, after "--", so that no DATA value is read as an option.
exec "${SPLINEFIG:-splinefig}" batch --recursive --out-dir="$OUT" \
  --shard="$K/$N" --manifest="$OUT/manifest-$K.json" --jobs="${SLURM_CPUS_PER_TASK:-1}" \
  "$@" -- "$DATA"
