#!/usr/bin/env python3
"""Markdown tables from skyleaf_bench's Google Benchmark JSON (bench/run.sh), or from
bench/end_to_end.sh's results (--end-to-end). Several JSON files may be given (e.g. the
default run and the large/ run); their benchmarks are tabulated together."""
import json
import re
import sys
from collections import OrderedDict


def fmt(x, digits=3):
    if isinstance(x, str):
        return x
    if x == 0:
        return "0"
    if abs(x) >= 1000:
        return f"{x:,.0f}".replace(",", " ")
    return f"{x:.{digits}g}"


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(fmt(c) for c in r) + " |" for r in rows]
    return "\n".join(out) + "\n"


def spread(values):
    v = sorted(values)
    med = v[len(v) // 2] if len(v) % 2 else 0.5 * (v[len(v) // 2 - 1] + v[len(v) // 2])
    return f"{fmt(med)} ({fmt(v[0])}–{fmt(v[-1])})" if len(v) > 1 else fmt(med)


def benchmarks(paths):
    context, runs = None, []
    for p in paths:
        d = json.load(open(p))
        context = context or d["context"]
        runs += [b for b in d["benchmarks"] if b.get("run_type", "iteration") == "iteration" and not b.get("error_occurred")]
    return context, runs


def strip(name):
    return re.sub(r"/(iterations:\d+|real_time|repeats:\d+)", "", re.sub(r"^large/", "", name))


def main_bench(paths):
    context, runs = benchmarks(paths)
    out = [f"Machine: {context.get('num_cpus')} CPUs at {context.get('mhz_per_cpu')} MHz, "
           f"load average {', '.join(fmt(x) for x in context.get('load_avg', []))} at the start; {context.get('date')}\n"]

    sky = [b for b in runs if b["name"].startswith("BM_SkyDay")]
    if sky:
        rows = []
        for b in sky:
            m = re.search(r"p:(\d+)/n:(\d+)", b["name"])
            rows.append([m.group(1), m.group(2), b.get("lights", 0), b["real_time"] / (1000.0 if b["time_unit"] == "ms" else 1.0)])
        out.append("### Sky generation (a whole summer day, cie:12)\n")
        out.append(table(["p", "n", "lights", "wall s"], rows))

    build = [b for b in runs if strip(b["name"]).startswith("build/")]
    if build:
        rows = [[strip(b["name"]), b["triangles"], b["commit_s"], b["Mtriangles_per_s"], b["MB"], b["bytes_per_triangle"],
                 b["peak_MB"]] for b in build]
        out.append("### BVH build (rtcCommitScene)\n")
        out.append(table(["case", "triangles", "commit s", "Mtriangles/s", "BVH MB", "bytes/triangle", "build peak MB"], rows))

    rays = [b for b in runs if re.match(r"(rays|scoring)/", strip(b["name"]))]
    if rays:
        cols, rows = [], OrderedDict()
        for b in rays:
            parts = strip(b["name"]).split("/")
            size = f"{int(parts[-2]) // 1000}k tri, {int(b['lights'])} lights"
            key = "/".join(parts[1:-2]) if parts[0] == "rays" else "scoring loop (compute_flux)"
            if size not in cols:
                cols.append(size)
            rows.setdefault(key, {})[size] = b["Mrays_per_s"]
        out.append("### Shadow rays, wall-clock Mrays/s (mode/order/loop; 2 threads)\n")
        out.append(table(["mode/order/loop"] + cols, [[k] + [v.get(c, "") for c in cols] for k, v in rows.items()]))

    targets = OrderedDict()
    for b in runs:
        if strip(b["name"]).startswith("targets/"):
            targets.setdefault(strip(b["name"]), []).append(b)
    for name, reps in targets.items():
        keys = ["naive_light_major_Mrays", "naive_triangle_major_Mrays"]
        keys += sorted(k for k in reps[0] if k.startswith("raw_") and k.endswith("_Mrays") and k != "raw_best_Mrays")
        keys += ["raw_best_Mrays", "score_Mrays", "score_vs_raw_best", "score_vs_naive", "score_vs_naive_light_major"]
        rows = [[k.replace("_Mrays", " Mrays/s")] + [r[k] for r in reps] + [spread([r[k] for r in reps])] for k in keys]
        out.append(f"### Targets: {name} ({int(reps[0]['triangles'])} triangles, {int(reps[0]['lights'])} lights, "
                   f"{int(reps[0]['rays'])} rays per pass; every pass back to back in each repetition)\n")
        out.append(table(["figure"] + [f"rep {i + 1}" for i in range(len(reps))] + ["median (min–max)"], rows))
    e2e = [b for b in runs if strip(b["name"]).startswith("end_to_end/")]
    if e2e:
        rows = [[strip(b["name"]), b["rays"], b["generate_s"], b["bvh_s"], b["trace_s"], b["aggregate_s"], b["end_to_end_s"],
                 b["raw_Mrays"], b["rays_over_raw_s"], b["end_to_end_over_rays_over_raw"], b["peak_rss_MB"]] for b in e2e]
        out.append("### End to end (generate, BVH, compute_flux, leaf table), then raw Embree on the same rays\n")
        out.append(table(["case", "rays", "generate s", "BVH s", "trace s", "aggregate s", "end to end s",
                          "raw Mrays/s", "rays ÷ raw s", "end to end ÷ (rays ÷ raw)", "peak RSS MB"], rows))
    return "\n".join(out)


def main_e2e(path):
    runs = json.load(open(path))
    rows = []
    for r in runs:
        s = r["seconds"]
        work = s["load"] + s["bvh"] + s["trace"] + s["aggregate"]
        rows.append([r["triangles"], r["p"], r["rays"], s["load"], s["bvh"], s["trace"], s["aggregate"], s["write"], work,
                     r["process_wall_s"], r["rays_per_second"] / 1e6, r["peak_rss_bytes"] / 1e6,
                     r["peak_rss_bytes"] / r["triangles"]])
    return table(["triangles", "p", "rays", "load s", "BVH s", "trace s", "aggregate s", "write s",
                  "load→aggregate s", "process wall s", "trace Mrays/s", "peak RSS MB", "RSS bytes/triangle"], rows)


if __name__ == "__main__":
    if sys.argv[1] == "--end-to-end":
        print(main_e2e(sys.argv[2]))
    else:
        print(main_bench(sys.argv[1:]))
