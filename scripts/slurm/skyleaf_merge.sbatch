#!/usr/bin/env bash
# Joins the N shards written by skyleaf_array.sbatch into OUT/merged:
#
#   sbatch --dependency=afterok:ARRAY_JOB_ID skyleaf_merge.sbatch OUT N
#
# OUT/merged/leaves.csv is then byte-identical to what an unsharded
# `skyleaf batch JOBS.csv -o OUT` would have written, and OUT/merged/failures.csv lists
# every failed row. It refuses to merge if a shard is missing (its task never finished).
# `skyleaf` is taken from $SKYLEAF if set, else PATH.
#SBATCH --job-name=skyleaf-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem-per-cpu=2G
#SBATCH --time=00:30:00
#SBATCH --open-mode=append
set -euo pipefail

if [ $# -ne 2 ]; then
  echo "usage: sbatch $0 OUT N" >&2
  exit 1
fi
out=$1 shards=$2
skyleaf=${SKYLEAF:-skyleaf}

dirs=()
for ((k = 1; k <= shards; k++)); do
  # batch writes batch.json last, when the shard's run is over.
  if [ ! -f "$out/shard-$k/batch.json" ]; then
    echo "skyleaf_merge: $out/shard-$k/batch.json is missing: shard $k has not finished;" \
      "resubmit (see docs/slurm.md)" >&2
    exit 1
  fi
  dirs+=("$out/shard-$k")
done
"$skyleaf" merge "${dirs[@]}" -o "$out/merged"
echo "skyleaf_merge: $shards shards merged into $out/merged, $(date -u +%FT%TZ)"
