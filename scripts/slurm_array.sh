#!/usr/bin/env bash
# Spread a large rehabsim sweep over a Slurm job array: task K of N runs
# shard K/N of the batch (the runs whose batch index is K-1 modulo N) and
# writes its run folders and OUT/summary.shard-K-of-N.{csv,json}.
#
# Usage (the last argument is the output folder, on a file system all nodes share):
#   sbatch --array=1-N scripts/slurm_array.sh FILE|DIR... OUT
# then, once every task has ended:
#   rehabsim merge OUT        # -> OUT/summary.csv and OUT/summary.json
# or chain it: sbatch --dependency=afterany:<array job id> --wrap "rehabsim merge OUT"
# (afterany, not afterok: a task whose batch has failed runs exits non-zero,
# and its failures belong in the merged summary too).
#
# The array must be 1-N without a step (--array=1-8, not 0-7 or 1-8:2), so
# that the task ids are exactly the shards 1..N. Every task must see the
# same FILE|DIR... arguments: the shards are cut from the whole batch's order.
#
# Environment:
#   REHABSIM                  the rehabsim binary (default: rehabsim on PATH)
#   REHABSIM_BATCH_OPTIONS    extra batch options, split on spaces
#                             (e.g. "--resume --set simulation.duration=5s")
#   SLURM_CPUS_PER_TASK       worker threads per task (-j); default: all cores
# Exit code: rehabsim batch's (0: all runs of the shard ok; 1: some of its
# runs failed, their count is in the summary and on the log's last line;
# 2: a usage error).
#
# Example resources; change them to fit the sweep and the cluster.
#SBATCH --job-name=rehabsim-batch
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --output=rehabsim-batch-%A_%a.log
set -euo pipefail

die() {
  echo "slurm_array.sh: $*" >&2
  exit 2
}

[ "$#" -ge 2 ] || die "usage: sbatch --array=1-N $0 FILE|DIR... OUT"
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] || die "SLURM_ARRAY_TASK_ID is not set: submit with sbatch --array=1-N"
[ -n "${SLURM_ARRAY_TASK_COUNT:-}" ] || die "SLURM_ARRAY_TASK_COUNT is not set: submit with sbatch --array=1-N"
if [ "${SLURM_ARRAY_TASK_MIN:-1}" != 1 ] || [ "${SLURM_ARRAY_TASK_MAX:-$SLURM_ARRAY_TASK_COUNT}" != "$SLURM_ARRAY_TASK_COUNT" ]; then
  die "the array must be 1-N without a step (got ids ${SLURM_ARRAY_TASK_MIN:-?}-${SLURM_ARRAY_TASK_MAX:-?} for $SLURM_ARRAY_TASK_COUNT tasks)"
fi

inputs=("${@:1:$#-1}")
output="${!#}"
rehabsim="${REHABSIM:-rehabsim}"
jobs=()
if [ -n "${SLURM_CPUS_PER_TASK:-}" ]; then jobs=(-j "$SLURM_CPUS_PER_TASK"); fi
# shellcheck disable=SC2206  # word splitting of the extra options is wanted
extra=(${REHABSIM_BATCH_OPTIONS:-})

exec "$rehabsim" batch "${inputs[@]}" -o "$output" \
  --shard "${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}" "${jobs[@]}" "${extra[@]}"
