#!/usr/bin/env bash
# Adaptive penumbra sampling (#15, docs/penumbra.md): `skyleaf study` on the bundled
# maize, the sorghum, the wheat, a random-leaf canopy and the synthetic maize (16
# connected components: stem and 15 leaves) under one clear instant, with
# today's `--tolerance 1` choice and the `--tolerance 1 --penumbra 256` choice scored
# side by side in one run against the Monte Carlo reference (single upward ground light,
# as every point). Writes out/penumbra/<run>/ and prints the rows of the table in
# docs/speed_accuracy.md. Usage: scripts/penumbra_study.sh [RUN…] (default: all).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SKYLEAF_BUILD_DIR:-$root/build}"
bin="$build/bin/skyleaf"
[[ -x "$bin" ]] || bash "$root/scripts/build.sh"
out="$root/out/penumbra"
shared="$root/../shared/plants"
mkdir -p "$out"

sky=(--at 2026-06-21T10:00Z --label "clear, 2026-06-21T10:00Z")
# Grid points for context (p = 64 at m = 1, 4, 16 and adaptive M = 16 on every leaf), then the choices.
points=(--grid-lights 64 --grid-samples 1,4,16 --grid-penumbra 16 --baseline none --tolerances 1 --tolerance-penumbra 256)
[[ -f "$out/canopy.obj" ]] || "$bin" generate canopy --triangles 4000 --seed 1 -o "$out/canopy.obj" --quiet

declare -A runs=(
  [maize]="$root/data/plants/maize.obj --receivers leaf.* --reference-se 0.1"
  [sorghum]="$shared/sorghum_mccormick_phenomenal/segmentedMesh.ply --unit mm --receivers (?!colour_0_255_255$).* --reference-se 0.1"
  [wheat]="$shared/wheat_helios_arbaro/wheat.obj --up y --receivers leaves:.* --leaf-sample 40 --reference-se 0.3"
  [canopy]="$out/canopy.obj --leaf-sample 60 --reference-se 0.3 --tolerances 2,5"
  [synthetic]="$shared/maize_synthetic_phenomenal/synthetic_plant.ply --unit cm --reference-se 0.1 --tolerances 2,5"
)
order=(maize sorghum wheat canopy synthetic)
selected=("$@")
[[ ${#selected[@]} -gt 0 ]] || selected=("${order[@]}")
for run in "${selected[@]}"; do
  echo "== $run ($(uptime | sed 's/.*load/load/'))" >&2
  # shellcheck disable=SC2086
  "$bin" study ${runs[$run]} "${sky[@]}" "${points[@]}" -o "$out/$run" --quiet
done
for run in "${order[@]}"; do
  csv=$(ls "$out/$run"/*.csv 2>/dev/null | head -1) || true
  [[ -n "$csv" ]] || continue
  echo "## $run"
  cat "$csv"
done
