#!/usr/bin/env bash
# `skyleaf score` against the Python script a user would write (bench/peer_trimesh.py:
# trimesh 5.2.0 + embreex 4.4.0.post1, one thread), on the same rays: a random-leaf
# canopy (`skyleaf generate canopy`), p sky lights + the sun (no ground light), one
# centroid ray per (triangle, light). Both read the same lights.csv (`skyleaf sky`);
# they run alternately, REPEATS times, in one run. Reports wall and CPU seconds of each
# process, their ratios (median) and the total-flux agreement; docs/speed.md, "End to
# end (#15)". Not a test: it installs the pinned packages into a venv (once).
#   bash bench/peer_compare.sh [SKYLEAF_BINARY] [OUT_DIR]
# Environment: TRIANGLES (default 100000), LIGHTS (p, default 256), REPEATS (default 3),
#   PEER_VENV (default OUT_DIR/peer-venv).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
skyleaf="$(realpath "${1:-$root/build/bin/skyleaf}")"
out="$(realpath -m "${2:-$root/out/bench/peer}")"
triangles="${TRIANGLES:-100000}"
lights="${LIGHTS:-256}"
repeats="${REPEATS:-3}"
venv="${PEER_VENV:-$out/peer-venv}"
pins=(trimesh==5.2.0 embreex==4.4.0.post1 numpy==2.2.6)

mkdir -p "$out"
[[ -x "$venv/bin/python" ]] || python3 -m venv "$venv"
if ! "$venv/bin/python" - <<'PY' 2>/dev/null; then
import importlib.metadata as m
want = {"trimesh": "5.2.0", "embreex": "4.4.0.post1", "numpy": "2.2.6"}
assert all(m.version(k) == v for k, v in want.items())
PY
  "$venv/bin/pip" install -q "${pins[@]}"
fi

canopy="$out/canopy_$triangles.ply"
[[ -f "$canopy" ]] || "$skyleaf" generate canopy --triangles "$triangles" -o "$canopy" -q
sky="$out/sky_p$lights"
"$skyleaf" sky --model cie:12 --sun-zenith 34.4 --sun-azimuth 180 --dhi 100 --dni 500 -p "$lights" --ground none \
  -o "$sky" -q

# The peer is a one-thread script: numpy's BLAS (the n @ d products) may not spread.
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1
python3 - "$skyleaf" "$canopy" "$sky" "$out" "$repeats" "$venv/bin/python" "$root/bench/peer_trimesh.py" <<'PY'
import json, os, resource, statistics, subprocess, sys, time
skyleaf, canopy, sky, out, repeats, python, peer = sys.argv[1:]
def timed(cmd):
    r0, t0 = resource.getrusage(resource.RUSAGE_CHILDREN), time.perf_counter()
    text = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    t1, r1 = time.perf_counter(), resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    return t1 - t0, cpu, text
runs = []
for i in range(int(repeats)):
    load = os.getloadavg()[0]
    score_dir = os.path.join(out, "score")
    sw, sc, _ = timed([skyleaf, "score", canopy, "--sky", sky, "--samples", "1", "-o", score_dir, "-q"])
    summary = json.load(open(os.path.join(score_dir, os.path.basename(canopy)[:-4] + ".summary.json")))
    pw, pc, text = timed([python, peer, canopy, os.path.join(sky, "lights.csv")])  # numpy's BLAS held to one thread below
    words = text.split()
    peer_flux, peer_rays = float(words[1]), int(words[3])
    flux = summary["total"]["flux_w"]
    runs.append({"load_average": load, "skyleaf_wall_s": sw, "skyleaf_cpu_s": sc, "peer_wall_s": pw, "peer_cpu_s": pc,
                 "rays": summary["counts"]["rays"], "peer_rays": peer_rays, "seconds": summary["seconds"],
                 "flux_w": flux, "peer_flux_w": peer_flux, "flux_relative_difference": abs(flux - peer_flux) / flux})
    print(f"run {i + 1}: skyleaf {sw:.2f} s wall ({sc:.2f} s CPU), peer {pw:.2f} s wall ({pc:.2f} s CPU), "
          f"ratio {pw / sw:.2f} wall, {pc / sc:.2f} CPU; load average {load:.1f}", file=sys.stderr)
json.dump(runs, open(os.path.join(out, "peer.json"), "w"), indent=1)
med = lambda k: statistics.median(r[k] for r in runs)
ratio = lambda a, b: statistics.median(r[a] / r[b] for r in runs)
lines = ["| figure | median | runs |", "|---|---|---|"]
def row(name, values, fmt):
    lines.append(f"| {name} | {fmt.format(statistics.median(values))} | {', '.join(fmt.format(v) for v in values)} |")
row("rays (skyleaf = peer)", [r["rays"] for r in runs], "{:.0f}")
row("skyleaf wall s", [r["skyleaf_wall_s"] for r in runs], "{:.3g}")
row("skyleaf CPU s", [r["skyleaf_cpu_s"] for r in runs], "{:.3g}")
row("peer wall s", [r["peer_wall_s"] for r in runs], "{:.3g}")
row("peer CPU s", [r["peer_cpu_s"] for r in runs], "{:.3g}")
row("end to end ratio (peer wall / skyleaf wall)", [r["peer_wall_s"] / r["skyleaf_wall_s"] for r in runs], "{:.3g}")
row("CPU ratio (peer CPU / skyleaf CPU)", [r["peer_cpu_s"] / r["skyleaf_cpu_s"] for r in runs], "{:.3g}")
row("total flux relative difference", [r["flux_relative_difference"] for r in runs], "{:.2g}")
row("load average (1 min) at the start", [r["load_average"] for r in runs], "{:.2g}")
assert all(r["rays"] == r["peer_rays"] for r in runs), "skyleaf and the peer cast different numbers of rays"
open(os.path.join(out, "peer.md"), "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
