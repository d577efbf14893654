#!/usr/bin/env bash
# Writes the jobs-file rows that split one EPW weather run into its months, for
# `skyleaf batch --shard K/N` array tasks and `skyleaf merge` (docs/batch.md,
# "Splitting a weather run"):
#
#   scripts/weather_month_rows.sh WEATHER.epw PLANT RUN [COLUMN=VALUE ...] > jobs.csv
#
# prints a header and one row per month of the file, id RUN_m01 … RUN_m12, part-of RUN,
# from/to the month's first and next month's first midnight in the file's own standard
# time (its LOCATION offset, so no day is cut), each in the year the file's rows of that
# month carry (a typical-year file takes its months from different years). WEATHER and
# PLANT are written as given: paths in a jobs file are relative to the jobs file's
# folder. COLUMN=VALUE pairs add columns common to every row (lights=256,
# receivers=leaf.*; a value with a comma or a quote is not supported).
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 WEATHER.epw PLANT RUN [COLUMN=VALUE ...]" >&2
  exit 2
fi
weather=$1 plant=$2 run=$3
shift 3
extra_names="" extra_values=""
for pair in "$@"; do
  case $pair in *=*) ;; *) echo "$0: '$pair' is not COLUMN=VALUE" >&2; exit 2 ;; esac
  extra_names="$extra_names,${pair%%=*}"
  extra_values="$extra_values,${pair#*=}"
done
[ -r "$weather" ] || { echo "$0: cannot read '$weather'" >&2; exit 2; }
echo "id,plant,weather,from,to,part-of$extra_names"
awk -F, -v weather="$weather" -v plant="$plant" -v run="$run" -v extra="$extra_values" '
  NR == 1 {
    if ($1 != "LOCATION") { print "weather_month_rows: " FILENAME ":1: expected the EPW LOCATION line" > "/dev/stderr"; exit 2 }
    tz = $9 + 0; sign = tz < 0 ? "-" : "+"; a = tz < 0 ? -tz : tz
    offset = sprintf("%s%02d:%02d", sign, int(a), int((a - int(a)) * 60 + 0.5))
  }
  NR > 8 && !(($2 + 0) in year) { year[$2 + 0] = $1 + 0; order[++months] = $2 + 0 }
  END {
    for (i = 1; i <= months; i++) {
      m = order[i]; y = year[m]; nm = m == 12 ? 1 : m + 1; ny = m == 12 ? y + 1 : y
      printf "%s_m%02d,%s,%s,%04d-%02d-01T00:00:00%s,%04d-%02d-01T00:00:00%s,%s%s\n",
             run, m, plant, weather, y, m, offset, ny, nm, offset, run, extra
    }
  }' "$weather"
