#!/usr/bin/env python3
"""The periodic-tile benchmark's two helpers (bench/periodic_field.sh).

  periodic_field.py field PLANT.obj X Y RINGS OUT.obj
      writes the explicit field: (2·RINGS+1)² copies of PLANT at (i·X, j·Y); the centre
      copy's groups keep their names, the others' become "copy_<i>_<j>_<name>" (the
      bench scores the centre with --receivers so the copies only cast shadows).
  periodic_field.py compare TILE_DIR FIELD_DIR STEM_TILE STEM_FIELD
      prints per-leaf flux side by side, the largest relative difference and the
      seconds of each run from the summaries, and the speed ratio.
"""
import csv
import json
import sys


def write_field(plant, x, y, rings, out):
    verts, body = [], []
    with open(plant) as f:
        for line in f:
            (verts if line.startswith("v ") else body).append(line)
    n = len(verts)
    with open(out, "w") as o:
        o.write("# explicit field of %s: %dx%d copies at %g m x %g m\n" % (plant, 2 * rings + 1, 2 * rings + 1, x, y))
        copies = [(0, 0)] + [(i, j) for j in range(-rings, rings + 1) for i in range(-rings, rings + 1) if (i, j) != (0, 0)]
        for k, (i, j) in enumerate(copies):
            for v in verts:
                p = v.split()
                o.write("v %.9g %.9g %s\n" % (float(p[1]) + i * x, float(p[2]) + j * y, p[3]))
            for line in body:
                if line.startswith("g ") or line.startswith("o "):
                    name = line.split(None, 1)[1].strip()
                    o.write("g %s\n" % (name if k == 0 else "copy_%d_%d_%s" % (i, j, name)))
                elif line.startswith("f "):
                    idx = [str(int(t.split("/")[0]) + k * n) for t in line.split()[1:]]
                    o.write("f %s\n" % " ".join(idx))


def leaves(path):
    with open(path) as f:
        return {r["name"]: float(r["flux_w"]) for r in csv.DictReader(line for line in f if not line.startswith("#"))}


def compare(tile_dir, field_dir, stem_tile, stem_field):
    a, b = leaves("%s/%s.leaves.csv" % (tile_dir, stem_tile)), leaves("%s/%s.leaves.csv" % (field_dir, stem_field))
    worst = 0.0
    print("| leaf | periodic tile W | 7x7 centre W | relative |")
    print("|---|---|---|---|")
    for name in sorted(a):
        rel = (a[name] - b[name]) / b[name] if b[name] else 0.0
        worst = max(worst, abs(rel))
        print("| %s | %.6g | %.6g | %+.2e |" % (name, a[name], b[name], rel))
    st = json.load(open("%s/%s.summary.json" % (tile_dir, stem_tile)))["seconds"]
    sf = json.load(open("%s/%s.summary.json" % (field_dir, stem_field)))["seconds"]
    print("largest per-leaf relative difference: %.3e" % worst)
    for key in ("load", "bvh", "trace"):
        print("%-6s periodic %.3f s, field %.3f s" % (key, st[key], sf[key]))
    tt, tf = sum(st[k] for k in ("load", "bvh", "trace")), sum(sf[k] for k in ("load", "bvh", "trace"))
    print("load+bvh+trace: periodic %.3f s, field %.3f s: ratio %.1fx" % (tt, tf, tf / tt))


if __name__ == "__main__":
    if sys.argv[1] == "field":
        write_field(sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), int(sys.argv[5]), sys.argv[6])
    else:
        compare(*sys.argv[2:6])
