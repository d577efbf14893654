#!/usr/bin/env bash
# The speed/accuracy study of issue #5: `skyleaf study` on the bundled maize and two
# real plants, under a clear summer day and an overcast sky. Writes out/study/<run>/
# and docs/speed_accuracy.md with its figures in docs/figures/study_<run>.png.
# About 30–60 min on 2 cores. Usage: scripts/speed_accuracy.sh [RUN…] (default: all).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SKYLEAF_BUILD_DIR:-$root/build}"
bin="$build/bin/skyleaf"
[[ -x "$bin" ]] || bash "$root/scripts/build.sh"
out="$root/out/study"
shared="$root/../shared/plants"

# Clear: the defaults of `skyleaf sky` (Wageningen, 2026-06-21 as a whole UTC day,
# CIE 12 with the Bird clear-sky sun, n = 100). Overcast: CIE 1 at DHI 150 W/m², no sun.
clear=(--label "clear summer day")
overcast=(--label "overcast" --model cie:1 --dhi 150 --dni 0 --sun-zenith 50 --sun-azimuth 180)
maize=("$root/data/plants/maize.obj" --receivers 'leaf.*')
# The sorghum (63 742 triangles, every leaf a receiver) is traced in full; p·m is capped
# at 4096 rays per triangle there to keep the run affordable (p = 16384 left out).
sorghum=("$shared/sorghum_mccormick_phenomenal/segmentedMesh.ply" --unit mm
         --receivers '(?!colour_0_255_255$).*' --max-rays-per-triangle 4096)
# The wheat (75 607 triangles, 1 715 leaves): 150 leaves drawn at random receive, all cast shadows.
wheat=("$shared/wheat_helios_arbaro/wheat.obj" --up y --receivers 'leaves:.*' --leaf-sample 150)

declare -A runs=(
  [maize-clear]="maize clear" [maize-overcast]="maize overcast"
  [sorghum-clear]="sorghum clear" [sorghum-overcast]="sorghum overcast"
  [wheat-clear]="wheat clear" [wheat-overcast]="wheat overcast"
)
order=(maize-clear maize-overcast wheat-clear wheat-overcast sorghum-clear sorghum-overcast)
selected=("$@")
[[ ${#selected[@]} -gt 0 ]] || selected=("${order[@]}")

for run in "${selected[@]}"; do
  read -r plant sky <<<"${runs[$run]}"
  declare -n p="$plant" s="$sky"
  echo "== $run" >&2
  "$bin" study "${p[@]}" "${s[@]}" -o "$out/$run" --quiet
  unset -n p s
done

# The report: every run that has finished, in a fixed order.
doc="$root/docs/speed_accuracy.md"
mkdir -p "$root/docs/figures"
{
  cat "$root/docs/speed_accuracy_intro.md"
  printf "\n## The runs\n"
  for run in "${order[@]}"; do
    md=$(ls "$out/$run"/*_study.md 2>/dev/null | head -1) || true
    [[ -n "$md" ]] || continue
    png="${md%.md}.png"
    cp "$png" "$root/docs/figures/study_$run.png"
    echo
    cat "$md"
    echo
    echo "![$run](figures/study_$run.png)"
  done
} >"$doc.tmp"
mv "$doc.tmp" "$doc"
echo "wrote $doc" >&2
