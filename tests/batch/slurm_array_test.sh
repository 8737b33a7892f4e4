#!/usr/bin/env bash
# scripts/slurm_array.sh without Slurm: each array task is run by hand with
# the variables Slurm sets, then `rehabsim merge` must give the unsharded
# batch's summary byte for byte. Arguments: REHABSIM SOURCE_DIR WORK_DIR.
set -euo pipefail
rehabsim="$1"
source_dir="$2"
work="$3"
script="$source_dir/scripts/slurm_array.sh"
files=("$source_dir/tests/batch/data/frequency_sweep.rehab" "$source_dir/tests/batch/data/load_sweep.rehab")
fail() { echo "FAIL: $*" >&2; exit 1; }

rm -rf "$work"
mkdir -p "$work"

# Unsharded reference; exactly one run fails (the 1500 N load).
status=0
"$rehabsim" batch "${files[@]}" -o "$work/whole" -j 2 > "$work/whole.log" 2>&1 || status=$?
[ "$status" = 1 ] || fail "unsharded batch exited with $status, expected 1 (one failed run)"

# The array tasks 1..3, one after the other.
for task in 1 2 3; do
  status=0
  SLURM_ARRAY_TASK_ID=$task SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_MAX=3 \
    SLURM_CPUS_PER_TASK=1 REHABSIM="$rehabsim" bash "$script" "${files[@]}" "$work/array" \
    > "$work/task$task.log" 2>&1 || status=$?
  [ "$status" -le 1 ] || fail "task $task exited with $status: $(cat "$work/task$task.log")"
  [ -f "$work/array/summary.shard-$task-of-3.json" ] || fail "task $task wrote no shard summary"
done
[ ! -e "$work/array/summary.csv" ] || fail "a shard wrote the whole summary"

# Merging two of three shards must fail and write nothing.
mkdir -p "$work/partial"
cp "$work/array/summary.shard-1-of-3.json" "$work/array/summary.shard-3-of-3.json" "$work/partial/"
if "$rehabsim" merge "$work/partial" > "$work/partial.log" 2>&1; then fail "merge of 2 of 3 shards succeeded"; fi
grep -q "missing shard(s) 2/3" "$work/partial.log" || fail "merge did not name the missing shard: $(cat "$work/partial.log")"
[ ! -e "$work/partial/summary.csv" ] || fail "a failed merge wrote summary.csv"

"$rehabsim" merge "$work/array" > "$work/merge.log" 2>&1 || fail "merge failed: $(cat "$work/merge.log")"
cmp "$work/whole/summary.csv" "$work/array/summary.csv" || fail "merged summary.csv differs from the unsharded one"
cmp "$work/whole/summary.json" "$work/array/summary.json" || fail "merged summary.json differs from the unsharded one"

# Outside an array job, or with an array not starting at 1, the script refuses to run.
if env -u SLURM_ARRAY_TASK_ID bash "$script" "${files[@]}" "$work/none" > /dev/null 2>&1; then
  fail "the script ran without SLURM_ARRAY_TASK_ID"
fi
if SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_MAX=2 \
  REHABSIM="$rehabsim" bash "$script" "${files[@]}" "$work/zero" > /dev/null 2>&1; then
  fail "the script accepted an array 0-2"
fi
[ ! -e "$work/none" ] && [ ! -e "$work/zero" ] || fail "a refused task wrote output"
rm -rf "$work"
echo "slurm array: 3 tasks merged into the unsharded summary"
