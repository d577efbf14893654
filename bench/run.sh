#!/usr/bin/env bash
# One command for the speed suite: builds the benchmarks (Release, build-bench/), runs
# them and writes out/bench/<tag>.json (Google Benchmark JSON) and out/bench/<tag>.md
# (Markdown tables, bench/bench_table.py).
#
#   bash bench/run.sh                 # default suite (no 1 M canopy), ~10 min on 2 cores
#   bash bench/run.sh '^large/'       # the 1 M-triangle canopy (tens of minutes)
#   bash bench/run.sh 'targets'       # any Google Benchmark filter
#   bash bench/run.sh e2e             # `skyleaf score` end to end (bench/end_to_end.sh)
#   bash bench/run.sh peer            # against trimesh + embreex at equal rays (bench/peer_compare.sh)
#   bash bench/run.sh radiance        # against rtrace at equal accuracy (bench/radiance_compare.sh)
#
# Environment: SKYLEAF_BENCH_TAG names the output files (default: from the filter),
# SKYLEAF_BENCH_ARGS adds Google Benchmark flags.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SKYLEAF_BENCH_BUILD_DIR:-$root/build-bench}"
filter="${1:-}"
out="$root/out/bench"
mkdir -p "$out"

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSKYLEAF_BUILD_BENCHMARKS=ON >/dev/null
cmake --build "$build" --parallel 2 --target skyleaf_bench skyleaf

if [[ "$filter" == "e2e" ]]; then
  exec bash "$root/bench/end_to_end.sh" "$build/bin/skyleaf" "$out"
fi
if [[ "$filter" == "peer" ]]; then
  exec bash "$root/bench/peer_compare.sh" "$build/bin/skyleaf" "$out/peer"
fi
if [[ "$filter" == "radiance" ]]; then
  exec bash "$root/bench/radiance_compare.sh" "$build/bin/skyleaf" "$out/radiance"
fi

tag="${SKYLEAF_BENCH_TAG:-$(echo "${filter:-default}" | tr -c 'A-Za-z0-9_\n' '_' | sed 's/^_*//; s/_*$//')}"
[[ -n "$tag" ]] || tag=default
bench="$(find "$build" -name skyleaf_bench -type f -perm -u+x | head -n1)"
args=(--benchmark_out="$out/$tag.json" --benchmark_out_format=json --benchmark_counters_tabular=true)
[[ -n "$filter" ]] && args+=(--benchmark_filter="$filter")
# shellcheck disable=SC2206
[[ -n "${SKYLEAF_BENCH_ARGS:-}" ]] && args+=($SKYLEAF_BENCH_ARGS)
"$bench" "${args[@]}" | tee "$out/$tag.txt"
python3 "$root/bench/bench_table.py" "$out/$tag.json" > "$out/$tag.md"
echo "wrote $out/$tag.json, $out/$tag.md"
