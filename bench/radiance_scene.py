#!/usr/bin/env python3
"""Scene, exact answer and errors for bench/radiance_compare.sh (docs/speed.md, "End to end (#15)").

Twelve horizontal square leaves (z = 0) under four opaque squares turned 30 degrees
(z = 0.5 m) and three parallel lights. A leaf's direct irradiance is exact: for each light
the occluders' shadows are the occluders translated, so the shaded share of a leaf is the
area of its square met with the union of those convex polygons (inclusion-exclusion of
clipped convex polygons), divided by its area.

  radiance_scene.py scene DIR SUBDIV      DIR/scene.obj (each leaf SUBDIV x SUBDIV squares of
                                          two triangles), scene.light (CARIBU), scene.rad
  radiance_scene.py points DIR N          DIR/points_N.txt: N x N cell centres per leaf (rtrace -I)
  radiance_scene.py error-skyleaf LEAVES_CSV   max |E - exact| / E_free over the leaves
  radiance_scene.py error-radiance RTRACE_OUT N
  radiance_scene.py exact                 the exact table
"""
import csv
import itertools
import math
import os
import sys

SIDE = 0.2                                     # leaf square side, m
LEAVES = [(f"leaf_{r}{c}", -0.45 + 0.3 * c, -0.3 + 0.3 * r) for r in range(3) for c in range(4)]
OCC_Z, OCC_SIDE, OCC_TURN_DEG = 0.5, 0.25, 30.0
OCCLUDERS = [(-0.35, -0.25), (0.1, -0.05), (-0.2, 0.3), (0.35, 0.25)]
# (E horizontal W m-2, zenith deg, azimuth deg clockwise from north): the direction toward the light
LIGHTS = [(500.0, 20.0, 180.0), (200.0, 40.0, 100.0), (100.0, 55.0, 290.0)]
E_FREE = sum(e for e, _z, _a in LIGHTS)
OFFSET = 1e-4                                  # rtrace points above the leaf
SOURCE_DEG = 0.01                              # Radiance source full angle (a near-parallel beam)


def toward(zen, az):
    z, a = math.radians(zen), math.radians(az)
    return (math.sin(z) * math.sin(a), math.sin(z) * math.cos(a), math.cos(z))


def occluder_polygon(cx, cy):
    t, h = math.radians(OCC_TURN_DEG), OCC_SIDE / 2
    return [(cx + x * math.cos(t) - y * math.sin(t), cy + x * math.sin(t) + y * math.cos(t))
            for x, y in ((-h, -h), (h, -h), (h, h), (-h, h))]


def clip(poly, a, b):
    """The part of convex polygon poly left of the line a -> b (Sutherland-Hodgman)."""
    def side(p):
        return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
    out = []
    for i, p in enumerate(poly):
        q = poly[(i + 1) % len(poly)]
        sp, sq = side(p), side(q)
        if sp >= 0:
            out.append(p)
        if (sp >= 0) != (sq >= 0):
            t = sp / (sp - sq)
            out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    return out


def intersect(p, q):
    for i in range(len(q)):
        if not p:
            break
        p = clip(p, q[i], q[(i + 1) % len(q)])
    return p


def area(poly):
    return 0.5 * abs(sum(p[0] * q[1] - q[0] * p[1] for p, q in zip(poly, poly[1:] + poly[:1])))


def leaf_square(cx, cy):
    h = SIDE / 2
    return [(cx - h, cy - h), (cx + h, cy - h), (cx + h, cy + h), (cx - h, cy + h)]


def exact_irradiance(cx, cy):
    total = 0.0
    for e, zen, az in LIGHTS:
        d = toward(zen, az)
        sx, sy = -OCC_Z * d[0] / d[2], -OCC_Z * d[1] / d[2]   # shadow = occluder shifted down-beam
        shadows = [[(x + sx, y + sy) for x, y in occluder_polygon(*o)] for o in OCCLUDERS]
        leaf = leaf_square(cx, cy)
        shaded = 0.0
        for k in range(1, len(shadows) + 1):
            for subset in itertools.combinations(shadows, k):
                p = leaf
                for s in subset:
                    p = intersect(p, s)
                shaded += (-1) ** (k + 1) * area(p)
        total += e * (1.0 - shaded / (SIDE * SIDE))
    return total


def write_scene(d, subdiv):
    sub = int(subdiv)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "scene.obj"), "w") as f:
        n = 0
        for name, cx, cy in LEAVES:
            f.write(f"o {name}\n")
            x0, y0, step = cx - SIDE / 2, cy - SIDE / 2, SIDE / sub
            for i in range(sub + 1):
                for j in range(sub + 1):
                    f.write("v %.17g %.17g 0\n" % (x0 + i * step, y0 + j * step))
            for i in range(sub):
                for j in range(sub):
                    a = n + i * (sub + 1) + j + 1
                    b, c, e = a + sub + 1, a + sub + 2, a + 1
                    f.write(f"f {a} {b} {c}\nf {a} {c} {e}\n")   # counter-clockwise from above: front up
            n += (sub + 1) ** 2
        for k, o in enumerate(OCCLUDERS):
            f.write(f"o occluder_{k}\n")
            for x, y in occluder_polygon(*o):
                f.write("v %.17g %.17g %.17g\n" % (x, y, OCC_Z))
            f.write(f"f {n + 1} {n + 2} {n + 3}\nf {n + 1} {n + 3} {n + 4}\n")
            n += 4
    with open(os.path.join(d, "scene.light"), "w") as f:
        for e, zen, az in LIGHTS:
            t = toward(zen, az)
            f.write("%.17g %.17g %.17g %.17g\n" % (e, -t[0], -t[1], -t[2]))
    omega = 2 * math.pi * (1 - math.cos(math.radians(SOURCE_DEG / 2)))
    with open(os.path.join(d, "scene.rad"), "w") as f:
        for k, (e, zen, az) in enumerate(LIGHTS):
            t = toward(zen, az)
            radiance = e / t[2] / omega
            f.write(f"void light beam{k} 0 0 3 {radiance:.9g} {radiance:.9g} {radiance:.9g}\n")
            f.write(f"beam{k} source src{k} 0 0 4 %.17g %.17g %.17g {SOURCE_DEG}\n" % t)
        f.write("void plastic black 0 0 5 0 0 0 0 0\n")
        for name, cx, cy in LEAVES:
            f.write(f"black polygon {name} 0 0 12\n")
            for x, y in leaf_square(cx, cy):
                f.write("  %.17g %.17g 0\n" % (x, y))
        for k, o in enumerate(OCCLUDERS):
            f.write(f"black polygon occluder_{k} 0 0 12\n")
            for x, y in occluder_polygon(*o):
                f.write("  %.17g %.17g %.17g\n" % (x, y, OCC_Z))


def write_points(d, n):
    n = int(n)
    with open(os.path.join(d, f"points_{n}.txt"), "w") as f:
        for _name, cx, cy in LEAVES:
            for i in range(n):
                for j in range(n):
                    x = cx - SIDE / 2 + (i + 0.5) * SIDE / n
                    y = cy - SIDE / 2 + (j + 0.5) * SIDE / n
                    f.write("%.9g %.9g %.9g 0 0 1\n" % (x, y, OFFSET))


def report(errors):
    worst = max(abs(e) for e in errors.values())
    print(f"max_error {worst:.6g}")


def error_skyleaf(leaves_csv):
    rows = {r["name"]: r for r in csv.DictReader(l for l in open(leaves_csv) if not l.startswith("#"))}
    report({name: (float(rows[name]["irradiance_w_m2"]) - exact_irradiance(cx, cy)) / E_FREE
            for name, cx, cy in LEAVES})


def error_radiance(rtrace_out, n):
    per = int(n) ** 2
    vals = [float(l.split()[0]) for l in open(rtrace_out) if l.strip()]
    assert len(vals) == per * len(LEAVES), (len(vals), per * len(LEAVES))
    report({name: (sum(vals[k * per:(k + 1) * per]) / per - exact_irradiance(cx, cy)) / E_FREE
            for k, (name, cx, cy) in enumerate(LEAVES)})


def exact():
    print("| leaf | exact irradiance W m-2 | shaded share |")
    print("|---|---|---|")
    for name, cx, cy in LEAVES:
        e = exact_irradiance(cx, cy)
        print(f"| {name} | {e:.6f} | {1 - e / E_FREE:.4f} |")


if __name__ == "__main__":
    cmd, args = sys.argv[1], sys.argv[2:]
    {"scene": write_scene, "points": write_points, "error-skyleaf": error_skyleaf,
     "error-radiance": error_radiance, "exact": exact}[cmd](*args)
