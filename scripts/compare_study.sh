#!/usr/bin/env bash
# What uniform (and turtle) skies get wrong, leaf by leaf: runs `skyleaf compare` on
# the bundled plants and the real plants of ../shared/plants under three skies, then
# rewrites the tables between the study markers of docs/compare.md. Every number in
# those tables comes from this script; nothing is typed in.
#
#   scripts/compare_study.sh                 # build/bin/skyleaf, results in a temp dir
#   SKYLEAF=build-cmp/bin/skyleaf KEEP=/tmp/study scripts/compare_study.sh
#
# Needs python3 (standard library only) to read the JSON and write the tables.
set -euo pipefail
set -f  # receiver patterns (leaf.*) are words for skyleaf, never globs
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
skyleaf="${SKYLEAF:-$root/build/bin/skyleaf}"
shared="${SHARED:-$root/../shared/plants}"
doc="$root/docs/compare.md"
if [[ -n "${KEEP:-}" ]]; then
  work="$KEEP"
  mkdir -p "$work"
else
  work="$(mktemp -d)"
  trap 'rm -rf "$work"' EXIT
fi
[[ -x "$skyleaf" ]] || { echo "no skyleaf binary at $skyleaf (set SKYLEAF)" >&2; exit 1; }

baselines=(-b uniform:9 -b uniform:32 -b turtle:16 -b turtle:46)

# The skies, made once and read by every run (p = 256, the default discretization).
# clear-52N: Wageningen, the whole UTC day of the 2026 summer solstice, CIE 12 with the
#   Bird clear-sky irradiances (the defaults of `skyleaf sky`).
# clear-13N: Niamey (13.5° N, 2.1° E), the same day: a sun that passes 10° from the zenith.
# overcast: CIE 1 (standard overcast), DHI 200 W/m², no sun; its radiance does not depend
#   on the sun or the time, so one instant stands for any span.
declare -A sky_flags=(
  [clear-52N]="--lat 51.97 --lon 5.67"
  [clear-13N]="--lat 13.5 --lon 2.1"
  [overcast]="--model cie-overcast --lat 51.97 --lon 5.67 --at 2026-06-21T12:00Z --dhi 200 --dni 0"
)
skies=(clear-52N clear-13N overcast)
for s in "${skies[@]}"; do
  # shellcheck disable=SC2086  # the flags are words on purpose
  "$skyleaf" sky -q --map-size 64 -o "$work/sky/$s" ${sky_flags[$s]}
done

# The plants: name, file, flags. Receivers are the leaf blades only; stems, petioles,
# branches and trunks still cast shadows.
plants=(rosette maize shrub wheat birch sorghum maize-phenomenal)
declare -A plant_file=(
  [rosette]="$root/data/plants/rosette.obj"
  [maize]="$root/data/plants/maize.obj"
  [shrub]="$root/data/plants/shrub.obj"
  [wheat]="$shared/wheat_helios_arbaro/wheat.obj"
  [birch]="$shared/white_birch_helios/white_birch.obj"
  [sorghum]="$shared/sorghum_mccormick_phenomenal/segmentedMesh.ply"
  [maize-phenomenal]="$shared/maize_synthetic_phenomenal/synthetic_plant.ply"
)
# Receivers: wheat's and birch's leaf groups are split into components "leaves:<k>",
# "leaves.003:<k>"; sorghum's stem is the cyan label; the synthetic maize's stem is
# component_1 (312 triangles, the only one not of 774: the JSON's stem polyline).
declare -A plant_flags=(
  [rosette]="--receivers leaf.*"
  [maize]="--receivers leaf.*"
  [shrub]="--receivers leaf.*"
  [wheat]="--up y --receivers leaves:.*"
  [birch]="--receivers leaves.*"
  [sorghum]='--unit mm --receivers (?!colour_0_255_255$).*'
  [maize-phenomenal]='--unit cm --receivers component_(?!1$)[0-9]+'
)

run() {  # plant sky basis
  local plant="$1" sky="$2" basis="$3" flag=()
  [[ "$basis" == keep-sun ]] && flag=(--keep-sun)
  [[ "$basis" == global ]] && flag=(--global)
  local out="$work/out/$plant/$sky/$basis"
  local cmd=("$skyleaf" compare "${plant_file[$plant]}" --sky "$work/sky/$sky" "${baselines[@]}" "${flag[@]}" -o "$out" -q)
  # shellcheck disable=SC2206
  local extra=(${plant_flags[$plant]})
  cmd+=("${extra[@]}")
  "${cmd[@]}"
  local stem
  stem="$(basename "${plant_file[$plant]}")"
  echo "$plant $sky $basis $out/${stem%.*}.compare.json" >>"$work/runs.txt"
}

: >"$work/runs.txt"
for plant in "${plants[@]}"; do
  if [[ ! -f "${plant_file[$plant]}" ]]; then
    echo "skipping $plant: no ${plant_file[$plant]}" >&2
    continue
  fi
  for sky in "${skies[@]}"; do
    echo "compare: $plant under $sky" >&2
    run "$plant" "$sky" diffuse-only
    if [[ "$sky" != overcast ]]; then
      run "$plant" "$sky" keep-sun
      run "$plant" "$sky" global
    fi
  done
done

version="$("$skyleaf" --version)"
python3 - "$work/runs.txt" "$doc" "$version" <<'PY'
import json, statistics, sys

runs_path, doc_path, version = sys.argv[1:4]
runs = []
for line in open(runs_path):
    plant, sky, basis, path = line.split()
    j = json.load(open(path))
    j["_path"] = path
    runs.append((plant, sky, basis, j))

def pct(v, sign=False):
    if v is None:
        return "n/a"
    return f"{100 * v:+.1f}" if sign else f"{100 * v:.1f}"

def rho(v):
    return "n/a" if v is None else f"{v:.3f}"

out = [f"Made by `scripts/compare_study.sh` with {version}. Per-leaf errors are |relative difference| of leaf flux, "
       "in %; ρ is Spearman's rank correlation of leaf irradiance; *moved* is the share of leaves whose rank moves by "
       "more than 10 % of the leaf count; *top* is the overlap of the top-10 % leaves (%).", ""]

# Headline: per basis, sky and baseline, the median over the plants of each statistic.
out += ["### Headline: median over the plants", "",
        "| basis | sky | baseline | total Δ | median | p95 | max | ρ | moved | top |",
        "|---|---|---|---:|---:|---:|---:|---:|---:|---:|"]
skies = sorted({r[1] for r in runs}, key=["clear-52N", "clear-13N", "overcast"].index)
labels = [b["label"] for b in runs[0][3]["baselines"]]
def median(xs):
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else None
for basis in ["diffuse-only", "keep-sun", "global"]:
    for sky in skies:
        for i, label in enumerate(labels):
            st = [r[3]["baselines"][i]["stats"] for r in runs if r[1] == sky and r[2] == basis]
            if not st:
                continue
            m = lambda k: median([s[k] for s in st])
            out.append(f"| {basis} | {sky} | {label} | {pct(m('total_relative_difference'), True)} | "
                       f"{pct(m('median_abs_relative_difference'))} | {pct(m('p95_abs_relative_difference'))} | "
                       f"{pct(m('max_abs_relative_difference'))} | {rho(m('spearman'))} | "
                       f"{pct(m('share_rank_moved'))} | {pct(m('top_overlap'))} |")
out.append("")

def table(basis, title):
    rows = [r for r in runs if r[2] == basis]
    if not rows:
        return []
    t = [f"### {title}", "", "| plant | leaves | sky | baseline | total Δ | median | p95 | max | ρ | moved | top |",
         "|---|---:|---|---|---:|---:|---:|---:|---:|---:|---:|"]
    for plant, sky, _, j in rows:
        for b in j["baselines"]:
            s = b["stats"]
            t.append(f"| {plant} | {s['leaves']} | {sky} | {b['label']} | {pct(s['total_relative_difference'], True)} | "
                     f"{pct(s['median_abs_relative_difference'])} | {pct(s['p95_abs_relative_difference'])} | "
                     f"{pct(s['max_abs_relative_difference'])} | {rho(s['spearman'])} | {pct(s['share_rank_moved'])} | "
                     f"{pct(s['top_overlap'])} |")
    return t + [""]

out += table("diffuse-only", "Diffuse light only (default): the sky's shape, sun and ground left out on both sides")
out += table("keep-sun", "`--keep-sun`: the whole light, the reference's sun and ground kept, only the diffuse part replaced")
out += table("global", "`--global`: the baseline replaces the sun too (what a model lit by the uniform sky alone gets)")

# Which leaves: the signed relative difference by how well lit a leaf is under the
# reference, for the plants with enough leaves to make deciles (≥ 100).
import csv, os
def deciles(path, key):
    rows = [r for r in csv.DictReader(l for l in open(path) if not l.startswith("#"))]
    rows = [r for r in rows if r[key + "_relative_difference"] != ""]
    rows.sort(key=lambda r: float(r["reference_irradiance_w_m2"]))
    n = len(rows)
    k = max(1, (n + 9) // 10)
    rel = lambda part: statistics.median(float(r[key + "_relative_difference"]) for r in part)
    return rel(rows[:k]), rel(rows[k:n - k]), rel(rows[n - k:])
out += ["### Which leaves: signed relative difference by how well lit the leaf is", "",
        "Median of (baseline − reference) / reference over the leaves least lit by the reference sky (bottom 10 % by "
        "irradiance), the middle 80 % and the best lit (top 10 %), in %.", "",
        "| plant | basis | sky | baseline | least-lit 10 % | middle 80 % | best-lit 10 % |", "|---|---|---|---|---:|---:|---:|"]
for plant, sky, basis, j in runs:
    if j["reference"]["receiving_leaves"] < 100 or basis == "keep-sun":
        continue
    path = os.path.splitext(j["_path"])[0] + ".csv"
    for b in j["baselines"]:
        if not b["key"].startswith("uniform"):
            continue
        lo, mid, hi = deciles(path, b["key"])
        out.append(f"| {plant} | {basis} | {sky} | {b['label']} | {pct(lo, True)} | {pct(mid, True)} | {pct(hi, True)} |")
out.append("")

doc = open(doc_path).read()
begin, end = "<!-- BEGIN compare_study -->", "<!-- END compare_study -->"
a, b = doc.index(begin) + len(begin), doc.index(end)
open(doc_path, "w").write(doc[:a] + "\n" + "\n".join(out) + "\n" + doc[b:])
print(f"wrote {len(runs)} runs into {doc_path}", file=sys.stderr)
PY
