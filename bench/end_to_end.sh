#!/usr/bin/env bash
# `skyleaf score` end to end on generated canopies (`skyleaf generate canopy`, flat
# leaves), m = 1, an overcast-type sky (cie:12, DHI 100 W/m2, no beam) with p sky lights
# + ground: the summary's seconds (load, BVH, trace, aggregate, write), rays, and
# peak_rss_bytes, one process per run so each peak is its own. Writes
# OUT/end_to_end.json (one object per run) and OUT/end_to_end.md.
#   bash bench/end_to_end.sh SKYLEAF_BINARY OUT_DIR
# SKYLEAF_E2E_RUNS overrides the runs: "triangles:p ..." (default below: peak memory
# against triangles at small p, and against p at 10 k; add 1000000:256 for the full run).
set -euo pipefail
skyleaf="$1"
out="$2"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
runs="${SKYLEAF_E2E_RUNS:-10000:64 10000:4096 100000:64 1000000:16}"
mkdir -p "$out/e2e"
results="$out/end_to_end.json"
echo "[" > "$results.tmp"
first=1
for run in $runs; do
  n="${run%%:*}"
  p="${run##*:}"
  plant="$out/e2e/canopy_$n.ply"
  [[ -f "$plant" ]] || "$skyleaf" generate canopy --triangles "$n" -o "$plant" >/dev/null
  dir="$out/e2e/score_${n}_p$p"
  start=$(date +%s.%N)
  "$skyleaf" score "$plant" --model cie:12 --sun-zenith 34.4 --sun-azimuth 180 --dhi 100 --dni 0 -p "$p" \
    --samples 1 -o "$dir" -q
  end=$(date +%s.%N)
  summary="$dir/canopy_$n.summary.json"
  [[ $first -eq 1 ]] || echo "," >> "$results.tmp"
  first=0
  python3 - "$summary" "$n" "$p" "$start" "$end" >> "$results.tmp" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print(json.dumps({"target_triangles": int(sys.argv[2]), "p": int(sys.argv[3]),
                  "process_wall_s": float(sys.argv[5]) - float(sys.argv[4]),
                  "triangles": s["counts"]["triangles"], "rays": s["counts"]["rays"],
                  "lights": s["counts"]["lights"], "seconds": s["seconds"],
                  "rays_per_second": s["rays_per_second"], "peak_rss_bytes": s["peak_rss_bytes"]}))
PY
  echo "e2e: $n triangles, p = $p done" >&2
done
echo "]" >> "$results.tmp"
mv "$results.tmp" "$results"
python3 "$root/bench/bench_table.py" --end-to-end "$results" > "$out/end_to_end.md"
echo "wrote $results, $out/end_to_end.md"
