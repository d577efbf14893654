#!/usr/bin/env bash
# The cost of a year of weather against today's one-day span (issue #11's target), side
# by side in one run: the bundled maize at p = 256, `skyleaf score` on the default
# clear-sky day (n = 100, sky computed inline) and `skyleaf score --weather` on the
# Chicago TMY3 year (8 760 hourly Perez skies, suns merged at the weather default),
# alternating, REPS times each. Prints the wall times, the phases of the weather run, the
# suns it traced, the machine's load and the ratio of the medians.
#   bash bench/weather_cost.sh SKYLEAF_BINARY OUT_DIR [REPS]
set -euo pipefail
skyleaf="$1"
out="$2"
reps="${3:-3}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
epw="$root/../shared/weather/USA_IL_Chicago-OHare.Intl.AP.725300_TMY3.epw"
plant="$root/data/plants/maize.obj"
mkdir -p "$out"
day=() year=()
seconds() { local s e; s=$(date +%s.%N); "$@" >/dev/null; e=$(date +%s.%N); echo "$e - $s" | bc; }
for r in $(seq "$reps"); do
  day+=("$(seconds "$skyleaf" score "$plant" --receivers 'leaf.*' --lights 256 -o "$out/day" -q)")
  year+=("$(seconds "$skyleaf" score "$plant" --receivers 'leaf.*' --lights 256 --weather "$epw" -o "$out/year" -q)")
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
d=$(median "${day[@]}")
y=$(median "${year[@]}")
echo "one-day span (n = 100, p = 256): ${day[*]} s; median $d s"
echo "Chicago year (8760 steps, perez, p = 256): ${year[*]} s; median $y s"
python3 -c "import json; j = json.load(open('$out/year/maize.weather.json')); print('year phases:', j['seconds'], 'rays', j['rays'], 'suns traced', j['sun']['directions_traced'], 'of', j['sun']['lit_steps'], 'lit steps, grid of', j['sun']['grid_faces'], 'cells (merge', j['sun']['merge_deg'], 'deg)')"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "ratio year / day: $(echo "scale=2; $y / $d" | bc)"
