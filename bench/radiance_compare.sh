#!/usr/bin/env bash
# `skyleaf score` against Radiance (`rtrace -I -ab 1`, binaries from the pyradiance 1.3.1
# PyPI package) at equal per-leaf accuracy on a small shadowed scene with an exact answer
# (bench/radiance_scene.py: 12 horizontal leaves, 4 opaque turned squares, 3 parallel
# lights). Each tool's sampling (skyleaf: leaf subdivision x --samples m; Radiance: an
# N x N grid of rtrace points per leaf) is scanned for the cheapest setting whose max
# per-leaf error is within TOL of the free horizontal irradiance; then both run at that
# setting alternately, REPEATS times, timed end to end (skyleaf: the process; Radiance:
# oconv + rtrace). Radiance -ab 0 (the direct part alone, all this scene has: its
# surfaces are black) is timed too. docs/speed.md, "End to end (#15)". Not a test: it
# installs pyradiance into a venv (once).
#   bash bench/radiance_compare.sh [SKYLEAF_BINARY] [OUT_DIR]
# Environment: TOL (default 1e-3), REPEATS (default 5), RADIANCE_VENV (default OUT_DIR/radiance-venv).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
skyleaf="$(realpath "${1:-$root/build/bin/skyleaf}")"
out="$(realpath -m "${2:-$root/out/bench/radiance}")"
venv="${RADIANCE_VENV:-$out/radiance-venv}"
mkdir -p "$out"
[[ -x "$venv/bin/python" ]] || python3 -m venv "$venv"
"$venv/bin/python" -c 'import importlib.metadata as m; assert m.version("pyradiance") == "1.3.1"' 2>/dev/null ||
  "$venv/bin/pip" install -q pyradiance==1.3.1
pkg="$("$venv/bin/python" -c 'import pyradiance, os; print(os.path.dirname(pyradiance.__file__))')"
export PATH="$pkg/bin:$PATH" RAYPATH=".:$pkg/lib"

python3 - "$skyleaf" "$out" "$root/bench/radiance_scene.py" "${TOL:-1e-3}" "${REPEATS:-5}" <<'PY'
import json, os, resource, statistics, subprocess, sys, time
skyleaf, out, scene, tol, repeats = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), int(sys.argv[5])
def run(cmd, cwd, stdin=None, stdout=None):
    r0, t0 = resource.getrusage(resource.RUSAGE_CHILDREN), time.perf_counter()
    subprocess.run(cmd, cwd=cwd, check=True, stdin=stdin, stdout=stdout or subprocess.DEVNULL)
    t1, r1 = time.perf_counter(), resource.getrusage(resource.RUSAGE_CHILDREN)
    return t1 - t0, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
def error(*args):
    text = subprocess.run([sys.executable, scene, *args], check=True, capture_output=True, text=True).stdout
    return float(text.split()[1])

# skyleaf: each leaf as SUB x SUB squares (2 SUB^2 triangles), m samples per triangle.
sky_scan = []
for sub in (1, 2, 4, 8):
    d = os.path.join(out, f"sub{sub}")
    subprocess.run([sys.executable, scene, "scene", d, str(sub)], check=True)
    for m in (16, 64, 256, 1024):
        if 2 * sub * sub * m > 8192:
            continue
        subprocess.run([skyleaf, "score", "scene.obj", "--light", "scene.light", "--receivers", "leaf_.*",
                        "--samples", str(m), "-o", f"m{m}", "-q"], cwd=d, check=True)
        e = error("error-skyleaf", os.path.join(d, f"m{m}", "scene.leaves.csv"))
        sky_scan.append({"subdiv": sub, "samples": m, "points_per_leaf": 2 * sub * sub * m, "max_error": e})
# Radiance: N x N rtrace points per leaf (-ab 0 and -ab 1 give the same values here: black surfaces).
rdir = os.path.join(out, "sub1")
subprocess.run("oconv scene.rad > scene.oct", shell=True, cwd=rdir, check=True)
rad_scan = []
for n in (8, 16, 24, 32, 48, 64):
    subprocess.run([sys.executable, scene, "points", rdir, str(n)], check=True)
    with open(os.path.join(rdir, f"points_{n}.txt")) as i, open(os.path.join(rdir, f"rad_{n}.txt"), "w") as o:
        subprocess.run(["rtrace", "-h", "-I", "-ab", "1", "-av", "0", "0", "0", "scene.oct"], cwd=rdir, stdin=i,
                       stdout=o, check=True)
    rad_scan.append({"grid": n, "points_per_leaf": n * n, "max_error": error("error-radiance", o.name, str(n))})
ok_sky = [s for s in sky_scan if s["max_error"] <= tol]
ok_rad = [r for r in rad_scan if r["max_error"] <= tol]
if not ok_sky or not ok_rad:
    print("no setting meets the tolerance", sky_scan, rad_scan, file=sys.stderr)
    sys.exit(1)
best_sky = min(ok_sky, key=lambda s: (s["points_per_leaf"], s["subdiv"]))
best_rad = min(ok_rad, key=lambda r: r["points_per_leaf"])
d = os.path.join(out, f"sub{best_sky['subdiv']}")
n = best_rad["grid"]
runs = []
for i in range(repeats):
    load = os.getloadavg()[0]
    sw, sc = run([skyleaf, "score", "scene.obj", "--light", "scene.light", "--receivers", "leaf_.*",
                  "--samples", str(best_sky["samples"]), "-o", "timed", "-q"], d)
    times = {}
    for ab in ("1", "0"):
        ow, oc = run(["oconv", "scene.rad"], rdir, stdout=open(os.path.join(rdir, "timed.oct"), "w"))
        with open(os.path.join(rdir, f"points_{n}.txt")) as pts:
            rw, rc = run(["rtrace", "-h", "-I", "-ab", ab, "-av", "0", "0", "0", "timed.oct"], rdir, stdin=pts)
        times[ab] = (ow + rw, oc + rc)
    summary = json.load(open(os.path.join(d, "timed", "scene.summary.json")))
    runs.append({"load_average": load, "skyleaf_wall_s": sw, "skyleaf_cpu_s": sc, "skyleaf_seconds": summary["seconds"],
                 "radiance_ab1_wall_s": times["1"][0], "radiance_ab1_cpu_s": times["1"][1],
                 "radiance_ab0_wall_s": times["0"][0], "radiance_ab0_cpu_s": times["0"][1]})
    r = runs[-1]
    print(f"run {i + 1}: skyleaf {sw:.3f} s ({sc:.3f} CPU), Radiance -ab 1 {r['radiance_ab1_wall_s']:.3f} s "
          f"({r['radiance_ab1_cpu_s']:.3f} CPU), -ab 0 {r['radiance_ab0_wall_s']:.3f} s; load {load:.1f}", file=sys.stderr)
json.dump({"tolerance": tol, "skyleaf_scan": sky_scan, "radiance_scan": rad_scan, "skyleaf": best_sky,
           "radiance": best_rad, "runs": runs}, open(os.path.join(out, "radiance.json"), "w"), indent=1)
lines = [f"skyleaf: {best_sky['subdiv']}x{best_sky['subdiv']} squares per leaf, --samples {best_sky['samples']} "
         f"({best_sky['points_per_leaf']} points per leaf), max error {best_sky['max_error']:.2g}; "
         f"Radiance: {n}x{n} points per leaf, max error {best_rad['max_error']:.2g} (tolerance {tol:g})", "",
         "| figure | median | runs |", "|---|---|---|"]
def row(name, values, fmt="{:.3g}"):
    lines.append(f"| {name} | {fmt.format(statistics.median(values))} | {', '.join(fmt.format(v) for v in values)} |")
row("skyleaf wall s", [r["skyleaf_wall_s"] for r in runs])
row("skyleaf CPU s", [r["skyleaf_cpu_s"] for r in runs])
row("Radiance -ab 1 wall s (oconv + rtrace)", [r["radiance_ab1_wall_s"] for r in runs])
row("Radiance -ab 1 CPU s", [r["radiance_ab1_cpu_s"] for r in runs])
row("Radiance -ab 0 wall s", [r["radiance_ab0_wall_s"] for r in runs])
row("ratio -ab 1 wall / skyleaf wall", [r["radiance_ab1_wall_s"] / r["skyleaf_wall_s"] for r in runs])
row("ratio -ab 1 CPU / skyleaf CPU", [r["radiance_ab1_cpu_s"] / r["skyleaf_cpu_s"] for r in runs])
row("ratio -ab 0 wall / skyleaf wall", [r["radiance_ab0_wall_s"] / r["skyleaf_wall_s"] for r in runs])
row("ratio -ab 0 CPU / skyleaf CPU", [r["radiance_ab0_cpu_s"] / r["skyleaf_cpu_s"] for r in runs])
for k in ("load", "bvh", "trace", "aggregate", "write"):
    row(f"skyleaf summary seconds: {k}", [r["skyleaf_seconds"][k] for r in runs], "{:.2g}")
row("load average (1 min)", [r["load_average"] for r in runs], "{:.2g}")
lines += ["", "| skyleaf subdivision | --samples | points per leaf | max error |", "|---|---|---|---|"]
lines += [f"| {s['subdiv']} | {s['samples']} | {s['points_per_leaf']} | {s['max_error']:.2g} |" for s in sky_scan]
lines += ["", "| Radiance grid | points per leaf | max error |", "|---|---|---|"]
lines += [f"| {r['grid']} | {r['points_per_leaf']} | {r['max_error']:.2g} |" for r in rad_scan]
open(os.path.join(out, "radiance.md"), "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
