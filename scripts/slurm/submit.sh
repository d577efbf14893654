#!/usr/bin/env bash
# Submits a skyleaf batch job to Slurm as N array tasks plus a merge that runs after all
# of them succeeded:
#
#   scripts/slurm/submit.sh JOBS.csv OUT N [sbatch options…]
#
# e.g. `submit.sh plants.csv /scratch/$USER/season 64 --partition=cpu --cpus-per-task=8`.
# The sbatch options apply to both jobs and override the scripts' #SBATCH defaults.
# Prints "ARRAY_JOB_ID MERGE_JOB_ID" on stdout; logs go to OUT/logs/. To resume after
# failures, timeouts or preemption, run the very same command again: finished rows are
# skipped. Set SKYLEAF to the skyleaf executable if it is not on the nodes' PATH.
set -euo pipefail

if [ $# -lt 3 ]; then
  echo "usage: $0 JOBS.csv OUT N [sbatch options…]" >&2
  exit 2
fi
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
[ -f "$1" ] || { echo "submit.sh: no jobs file $1" >&2; exit 2; }
jobs_csv="$(realpath "$1")" out="$(realpath -m "$2")" shards=$3
shift 3
if ! [ "$shards" -ge 1 ] 2>/dev/null; then
  echo "submit.sh: N must be a positive integer, not '$shards'" >&2
  exit 2
fi
mkdir -p "$out/logs"

array_id="$(sbatch --parsable --array="1-$shards" --output="$out/logs/batch-%A_%a.out" \
  "$@" "$here/skyleaf_array.sbatch" "$jobs_csv" "$out" "$shards")"
array_id="${array_id%%;*}"
merge_id="$(sbatch --parsable --dependency="afterok:$array_id" --kill-on-invalid-dep=yes \
  --output="$out/logs/merge-%j.out" "$@" "$here/skyleaf_merge.sbatch" "$out" "$shards")"
merge_id="${merge_id%%;*}"
echo "submit.sh: array job $array_id ($shards tasks), merge job $merge_id; logs in $out/logs" >&2
echo "$array_id $merge_id"
