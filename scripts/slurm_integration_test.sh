#!/usr/bin/env bash
# Integration test: a skyleaf batch job sharded over a real Slurm cluster.
#
# Starts a one-node cluster on this machine (scripts/slurm/local_cluster.sh: munged,
# slurmctld, slurmd as root on 127.0.0.1, everything under a temporary folder), submits
# an 8-row job as a 4-task array plus the dependent merge with scripts/slurm/submit.sh,
# and checks that
#   - every task and the merge completed, and each shard holds exactly its rows;
#   - the merged leaves.csv and failures.csv equal those of an unsharded local
#     `skyleaf batch` byte for byte (one row names a missing plant);
#   - resubmitting the same command after losing one row's outputs redoes that row
#     only and merges to the same bytes again (the resume path of docs/slurm.md);
#   - a bad jobs file fails every task (it is not mistaken for failed rows) and the
#     merge is cancelled;
#   - a week of the Chicago weather cut into two parts (part-of) in different tasks
#     merges into the tables of the one row over the week (when ../shared/weather has
#     the file).
# Installs slurm-wlm and munge with apt-get if they are missing. Prints "SKIPPED: …"
# and exits 0 only where Slurm cannot run here (not root, no apt, daemons do not start);
# any wrong result exits 1. Always stops the daemons it started and removes its folder
# (SKYLEAF_KEEP_TMP=1 keeps the folder for debugging). Uses
# ${SKYLEAF_BUILD_DIR:-build}/bin/skyleaf, building it if missing.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(realpath -m "${SKYLEAF_BUILD_DIR:-$root/build}")"
skyleaf="$build/bin/skyleaf"
shards=4
timeout_s=120
start_s=$SECONDS

say() { echo "slurm_integration_test: $*"; }
skip() { echo "SKIPPED: slurm integration test: $*"; exit 0; }
fail() {
  echo "FAILED: slurm integration test: $*" >&2
  report >&2
  exit 1
}

# --- Slurm and munge ---------------------------------------------------------------
[ "$(id -u)" -eq 0 ] || skip "needs root to run slurmctld and slurmd (running as uid $(id -u))"
missing=()
for p in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  command -v apt-get >/dev/null || skip "${missing[*]} not installed and no apt-get"
  say "installing ${missing[*]}"
  apt_log="$(mktemp)"
  if ! (export DEBIAN_FRONTEND=noninteractive
        apt-get update -qq && apt-get install -y -qq --no-install-recommends "${missing[@]}") \
        >"$apt_log" 2>&1; then
    tail -n 20 "$apt_log"
    rm -f "$apt_log"
    skip "apt-get could not install ${missing[*]}"
  fi
  rm -f "$apt_log"
fi
for c in munged munge unmunge slurmctld slurmd sbatch squeue scontrol scancel sinfo; do
  command -v "$c" >/dev/null || skip "$c is not on PATH after installing slurm-wlm and munge"
done

# --- skyleaf -----------------------------------------------------------------------
if [ ! -x "$skyleaf" ]; then
  say "building $skyleaf"
  SKYLEAF_BUILD_DIR="$build" bash "$root/scripts/build.sh"
fi
for c in batch merge; do
  "$skyleaf" "$c" --help >/dev/null 2>&1 || { echo "FAILED: slurm integration test: $skyleaf has no '$c' command" >&2; exit 1; }
done
export SKYLEAF="$skyleaf"   # the sbatch scripts run it; sbatch passes the environment on

# --- a temporary folder for everything, cleaned up on every exit ---------------------
tmp="$(mktemp -d "${TMPDIR:-/tmp}/skyleaf-slurm-test.XXXXXX")"
chmod 0755 "$tmp"   # munged wants every directory above its socket searchable by all
# shellcheck source-path=SCRIPTDIR source=slurm/local_cluster.sh
source "$root/scripts/slurm/local_cluster.sh"
cleanup() {
  local status=$?
  local_cluster_stop
  if [ "${SKYLEAF_KEEP_TMP:-0}" = 1 ]; then say "kept $tmp"; else rm -rf "$tmp"; fi
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

report() {
  local f
  for f in "$tmp"/slurm/logs/*; do
    [ -f "$f" ] || continue
    echo "----- $f"
    tail -n 30 "$f"
  done
  if [ ${#LOCAL_CLUSTER_PIDS[@]} -gt 0 ]; then   # our cluster, not one SLURM_CONF named before
    echo "----- squeue"; squeue 2>&1 || true
    for id in ${job_ids:-}; do
      scontrol -o show job "$id" 2>&1 |
        awk '{l = ""; for (i = 1; i <= NF; i++) if ($i ~ /^(JobId|ArrayTaskId|JobState|Reason|ExitCode)=/) l = l " " $i; print "job" l}'
    done
    local_cluster_logs
  fi
}

# --- the job: 8 rows, one plant, one row with a missing plant --------------------------
mkdir -p "$tmp/job"
ln -s "$root/data/plants" "$tmp/job/plants"
jobs_csv="$tmp/job/jobs.csv"
cat >"$jobs_csv" <<'CSV'
plant,lat,lon,from,to,steps,model,lights,receivers,samples
plants/rosette.obj,51.97,5.67,2026-06-21T04:00:00Z,2026-06-21T20:00:00Z,8,,16,leaf.*,1
plants/rosette.obj,51.97,5.67,2026-03-20T06:00:00Z,2026-03-20T18:00:00Z,6,,16,leaf.*,1
plants/rosette.obj,40.0,-105.0,2026-06-21T11:00:00Z,2026-06-22T03:00:00Z,8,cie-overcast,16,,1
plants/rosette.obj,-33.9,18.4,2026-12-21T04:00:00Z,2026-12-21T18:00:00Z,8,,64,leaf.*,4
plants/missing.obj,51.97,5.67,2026-06-21T04:00:00Z,2026-06-21T20:00:00Z,8,,16,leaf.*,1
plants/rosette.obj,0.0,0.0,2026-09-22T06:00:00Z,2026-09-22T18:00:00Z,4,uniform,16,leaf.*,1
plants/rosette.obj,60.0,10.0,2026-06-21T00:00:00Z,2026-06-22T00:00:00Z,12,cie-clear,64,leaf_00.*,1
plants/rosette.obj,51.97,5.67,2026-06-21T04:00:00Z,2026-06-21T20:00:00Z,8,,16,leaf.*,9
CSV
good_rows="1 2 3 4 6 7 8"

# The reference: the same job, unsharded, in this process. Exit 2: one row failed.
status=0
"$skyleaf" batch "$jobs_csv" -o "$tmp/local" --quiet 2>"$tmp/local.stderr" || status=$?
[ "$status" -eq 2 ] ||
  fail "local skyleaf batch exited $status, expected 2 (one bad row): $(cat "$tmp/local.stderr")"

# The 'row' column (1-based data row) of a batch leaves.csv, distinct, in file order.
rows_of() {
  awk -F, '/^#/ {next} !header {for (i = 1; i <= NF; i++) if ($i == "row") c = i; header = 1; next}
           !seen[$c]++ {printf "%s%s", sep, $c; sep = " "} END {print ""}' "$1"
}
[ "$(rows_of "$tmp/local/leaves.csv")" = "$good_rows" ] ||
  fail "local leaves.csv has rows '$(rows_of "$tmp/local/leaves.csv")', expected '$good_rows'"
[ "$(grep -c 'missing.obj' "$tmp/local/failures.csv")" -eq 1 ] ||
  fail "local failures.csv does not name plants/missing.obj once: $(cat "$tmp/local/failures.csv")"

# --- the cluster ---------------------------------------------------------------------
mkdir -p "$tmp/cluster"
local_cluster_start "$tmp/cluster" || skip "the local Slurm cluster did not come up (logs above)"
say "cluster up after $((SECONDS - start_s)) s ($(sinfo -h -o '%n %c CPUs %m MB'))"

# Submits JOBS.csv into OUT with the shipped script, waits until both jobs have left the
# queue, and checks the array tasks' and the merge's final states.
job_ids=""
submit_and_wait() {
  local jobs=$1 out=$2 want_tasks=$3 want_merge=$4 ids deadline
  ids="$(bash "$root/scripts/slurm/submit.sh" "$jobs" "$out" "$shards" \
          --cpus-per-task=1 --mem-per-cpu=200M --time=00:05:00)" || fail "submit.sh failed"
  job_ids="$ids"
  deadline=$((SECONDS + timeout_s))
  while [ -n "$(squeue -h -j "${ids// /,}" -o %i 2>/dev/null)" ]; do
    [ $SECONDS -lt $deadline ] || fail "jobs $ids still queued after $timeout_s s"
    sleep 0.5
  done
  local array_id=${ids% *} merge_id=${ids#* } states
  states="$(scontrol -o show job "$array_id" | grep -o 'JobState=[A-Z_]*' | sort | uniq -c | xargs)"
  [ "$states" = "$shards JobState=$want_tasks" ] ||
    fail "array job $array_id: $states, expected $shards JobState=$want_tasks"
  states="$(scontrol -o show job "$merge_id" | grep -o 'JobState=[A-Z_]*')"
  [ "$states" = "JobState=$want_merge" ] || fail "merge job $merge_id: $states, expected $want_merge"
}

check_result() {
  local k rows want r
  for ((k = 1; k <= shards; k++)); do
    want=""
    for r in $good_rows; do
      if [ $(((r - 1) % shards)) -eq $((k - 1)) ]; then want="${want:+$want }$r"; fi
    done
    rows="$(rows_of "$tmp/slurm/shard-$k/leaves.csv")"
    [ "$rows" = "$want" ] || fail "shard $k has rows '$rows', expected '$want'"
  done
  cmp "$tmp/local/leaves.csv" "$tmp/slurm/merged/leaves.csv" ||
    fail "merged leaves.csv differs from the unsharded run"
  cmp "$tmp/local/failures.csv" "$tmp/slurm/merged/failures.csv" ||
    fail "merged failures.csv differs from the unsharded run"
}

submit_and_wait "$jobs_csv" "$tmp/slurm" COMPLETED COMPLETED
check_result
say "array of $shards tasks + merge: merged leaves.csv equals the local run" \
  "($(($(wc -l <"$tmp/local/leaves.csv") - 1)) lines), $((SECONDS - start_s)) s so far"

# --- resume: lose one row's outputs, resubmit the same command -------------------------
lost="$tmp/slurm/shard-3/rows/row3"
[ -d "$lost" ] || fail "no per-row outputs in $lost"
# Every other row's outputs: name, size, modification time.
kept_outputs() {
  find "$tmp/slurm" -path "$lost" -prune -o -path '*/rows/*' -type f -printf '%P %s %T@\n' | sort
}
before="$(kept_outputs)"
[ "$(wc -l <<<"$before")" -ge 6 ] || fail "expected outputs of 6 complete rows, found: $before"
rm -rf "$lost"
submit_and_wait "$jobs_csv" "$tmp/slurm" COMPLETED COMPLETED
[ -d "$lost" ] || fail "resubmission did not redo the lost row ($lost)"
[ "$(kept_outputs)" = "$before" ] ||
  fail "resubmission rewrote outputs of complete rows: $(diff <(echo "$before") <(kept_outputs))"
check_result
say "resubmission redid the lost row only and merged to the same bytes"

# --- a bad jobs file fails every task (not "rows failed"), and the merge never runs ---
sed '1s/lights/lightz/' "$jobs_csv" >"$tmp/job/bad.csv"
submit_and_wait "$tmp/job/bad.csv" "$tmp/bad" FAILED CANCELLED
grep -q "unknown column 'lightz'" "$tmp/bad/logs/batch-${job_ids% *}_1.out" ||
  fail "the failed task's log does not say why"
[ ! -e "$tmp/bad/merged" ] || fail "a merge was written for a failed job"
say "a bad jobs file fails all $shards tasks and cancels the merge"

# --- a weather run in two parts, merged into the one run's tables ----------------------
chicago="$root/../shared/weather/USA_IL_Chicago-OHare.Intl.AP.725300_TMY3.epw"
if [ -f "$chicago" ]; then
  ln -s "$chicago" "$tmp/job/chicago.epw"
  cat >"$tmp/job/weather.csv" <<'CSV'
id,plant,weather,from,to,lights,receivers,part-of
week,plants/rosette.obj,chicago.epw,1979-06-16T00:00-06:00,1979-06-23T00:00-06:00,16,leaf.*,
wk_a,plants/rosette.obj,chicago.epw,1979-06-16T00:00-06:00,1979-06-19T13:00-06:00,16,leaf.*,wk
wk_b,plants/rosette.obj,chicago.epw,1979-06-19T13:00-06:00,1979-06-23T00:00-06:00,16,leaf.*,wk
CSV
  submit_and_wait "$tmp/job/weather.csv" "$tmp/weather" COMPLETED COMPLETED
  one="$tmp/weather/shard-1/rows/week/rosette" merged="$tmp/weather/merged/rows/wk/rosette"
  [ -f "$tmp/weather/shard-2/rows/wk_a/rosette.timeseries.nc" ] && [ -f "$tmp/weather/shard-3/rows/wk_b/rosette.timeseries.nc" ] ||
    fail "the weather parts are not in shards 2 and 3"
  for f in weather.csv daily.csv; do
    cmp "$one.$f" "$merged.$f" || fail "merged $f of the two weather parts differs from the one run's"
  done
  if command -v ncdump >/dev/null; then
    cmp <(ncdump "$one.timeseries.nc" | tail -n +2) <(ncdump "$merged.timeseries.nc" | tail -n +2) ||
      fail "the merged time series differs from the one run's"
  fi
  say "a week of weather in two parts merged into the one run's tables"
else
  say "no $chicago: the weather job is left out"
fi
say "PASSED in $((SECONDS - start_s)) s"
