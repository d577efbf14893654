#!/usr/bin/env bash
# One shard of a skyleaf batch job per Slurm array task.
#
#   sbatch --array=1-N skyleaf_array.sbatch JOBS.csv OUT N
#
# Array task K (1 ≤ K ≤ N) runs `skyleaf batch JOBS.csv -o OUT/shard-K --shard K/N`, i.e.
# the rows i (0-based) with i mod N = K − 1. N is passed explicitly, not taken from the
# array size, so that resubmitting only some tasks (`--array=3,7`) keeps the same split.
# Rerunning a task is always safe: batch skips rows whose outputs are complete and
# redoes missing or partial ones, so a task that timed out, was preempted or died with
# its node simply continues when it runs again (`--requeue` lets Slurm do that itself).
# A row that fails on bad input is recorded in OUT/shard-K/failures.csv; the task still
# succeeds (exit 0), so the dependent merge runs. Anything else that stops skyleaf (a bad
# jobs file, OUT/shard-K locked by a run of the same task, exit code 1) fails the task.
# `skyleaf` is taken from $SKYLEAF if set (sbatch passes the environment), else PATH.
# Usually submitted by submit.sh, which adds the merge job; adjust the defaults below
# for your cluster (or override them on the sbatch command line).
#SBATCH --job-name=skyleaf-batch
#SBATCH --cpus-per-task=4
#SBATCH --mem-per-cpu=1G
#SBATCH --time=04:00:00
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail

if [ $# -ne 3 ]; then
  echo "usage: sbatch --array=1-N $0 JOBS.csv OUT N" >&2
  exit 1
fi
jobs_csv=$1 out=$2 shards=$3
shard=${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=1-N}
if ! [ "$shards" -ge 1 ] 2>/dev/null || ! [ "$shard" -ge 1 ] || [ "$shard" -gt "$shards" ]; then
  echo "skyleaf_array: array task $shard is outside 1..$shards (use --array=1-$shards)" >&2
  exit 1
fi
skyleaf=${SKYLEAF:-skyleaf}

echo "skyleaf_array: shard $shard/$shards of $jobs_csv on $(hostname -s)," \
  "job ${SLURM_ARRAY_JOB_ID:-?}_$shard, restart ${SLURM_RESTART_COUNT:-0}, $(date -u +%FT%TZ)"
# Exit code 2 means bad input: either some rows failed (the run went on and wrote
# batch.json last) or the run refused to start (bad jobs file or arguments, OUT locked
# by another run). Told apart by whether this run wrote batch.json; the marker sits on
# the same file system, so both times come from the same clock.
mkdir -p "$out"
started="$out/.shard-$shard.started"
touch "$started"
status=0
"$skyleaf" batch "$jobs_csv" -o "$out/shard-$shard" --shard "$shard/$shards" || status=$?
if [ "$status" -eq 2 ] && [ "$out/shard-$shard/batch.json" -nt "$started" ]; then
  # Bad rows are results too (failures.csv); the shard itself is complete.
  echo "skyleaf_array: some rows failed, see $out/shard-$shard/failures.csv" >&2
  status=0
fi
rm -f "$started"
echo "skyleaf_array: shard $shard/$shards exit $status, $(date -u +%FT%TZ)"
exit "$status"
