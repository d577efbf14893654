#!/usr/bin/env bash
# The periodic tile against the centre plant of an explicit 7 × 7 field (issue #12), in
# one run, same sky, same rays from the same plant:
#   bash bench/periodic_field.sh [SKYLEAF] [OUT]      (default build/bin/skyleaf, out/bench/periodic)
# Writes the field OBJ, scores both, prints per-leaf flux side by side, each phase's
# seconds and the ratio (bench/periodic_field.py). Environment: SKY="sky flags" (default a
# clear summer solstice day at Wageningen, p = 256).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
skyleaf="${1:-$root/build/bin/skyleaf}"
out="${2:-$root/out/bench/periodic}"
plant="$root/data/plants/maize.obj"
sky=(${SKY:---from 2026-06-21T04:00Z --to 2026-06-21T20:00Z --steps 50 -p 256})
mkdir -p "$out"
python3 "$root/bench/periodic_field.py" field "$plant" 0.2 0.75 3 "$out/field7x7.obj"
# The sky once, so both runs time the scoring alone.
"$skyleaf" sky "${sky[@]}" -o "$out/sky" -q
t0=$(date +%s.%N)
"$skyleaf" score "$plant" --periodic --plot 0.2,0.75 --sky "$out/sky" -o "$out/tile" -q
t1=$(date +%s.%N)
"$skyleaf" score "$out/field7x7.obj" --receivers '(stem|leaf_.*)' --sky "$out/sky" -o "$out/field" -q
t2=$(date +%s.%N)
{
  python3 "$root/bench/periodic_field.py" compare "$out/tile" "$out/field" maize field7x7
  python3 -c "import sys; a, b = float(sys.argv[2]) - float(sys.argv[1]), float(sys.argv[3]) - float(sys.argv[2]); print('wall (skyleaf score, end to end): periodic %.2f s, field %.2f s: ratio %.1fx' % (a, b, b / a))" "$t0" "$t1" "$t2"
} | tee "$out/result.md"
