#!/usr/bin/env python3
"""Fits the error model of `skyleaf score --tolerance` (src/skyleaf/error_model.h) to
the studies of scripts/speed_accuracy.sh and prints the coefficients (C++ and Markdown).

    e_q = f_d · a_q · (p/16)^-α_q · (1 + c_q/√m)  +  f_s · b_q · (n/100)^-β_q   (q = median, p95)

Only points well above a run's noise floor (3 × the smallest error of that run, which
is the reference's own realised error) enter a fit: below it the error no longer
measures the discretization. Exponents come from a least-squares line in log–log
space over every run; amplitudes are the upper envelope (the largest a that any point
needs), so the model is conservative on the plants it was fitted to.
Usage: scripts/fit_error_model.py [out/study]
"""
import json
import math
import pathlib
import sys

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out/study")
runs = [json.loads(p.read_text()) for p in sorted(root.glob("*/*_study.json"))]
if not runs:
    sys.exit(f"no *_study.json under {root}")


def slope(xs, ys):
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else 0.0


def floor(run, q):
    return min(p[q] for p in run["points"] if p["family"] == "sky")


out = {}
for q in ("median", "p95"):
    # Diffuse term in p, at m = 1 and the grid's n.
    pts = []
    for r in runs:
        fd, fl = r["diffuse_fraction"], floor(r, q)
        for p in r["points"]:
            if p["family"] == "sky" and p["samples"] == 1 and p["steps"] == r["base_steps"] and p[q] > 3 * fl:
                pts.append((math.log(p["lights"] / 16), math.log(p[q] / fd), r, p))
    alpha = -slope([x for x, _, _, _ in pts], [y for _, y, _, _ in pts]) if len(pts) > 1 else 1.0
    alpha = max(alpha, 0.25)
    a = max((math.exp(y + alpha * x) for x, y, _, _ in pts), default=0.05)
    # Sample points: the ratio m = 1 against the largest m at one p, above the floor.
    c = 0.0
    for r in runs:
        fl = floor(r, q)
        grid = {(p["lights"], p["samples"]): p[q] for p in r["points"]
                if p["family"] == "sky" and p["steps"] == r["base_steps"]}
        for (lights, m), e1 in grid.items():
            if m != 1 or e1 <= 3 * fl:
                continue
            ms = [mm for (ll, mm) in grid if ll == lights and mm > 1]
            if not ms:
                continue
            mmax = max(ms)
            ratio = e1 / max(grid[(lights, mmax)], 1e-12)
            k = 1 / math.sqrt(mmax)
            if ratio > 1 and ratio * k < 1:
                c = max(c, (ratio - 1) / (1 - ratio * k))
    # Sun term in n (spans), with the diffuse part of the same p taken off.
    spts = []
    for r in runs:
        if not r["span"]:
            continue
        fd, fl = r["diffuse_fraction"], floor(r, q)
        fs = 1 - fd
        for p in r["points"]:
            if p["family"] != "sky" or p["samples"] != 1 or p[q] <= 3 * fl:
                continue
            diffuse = fd * a * (p["lights"] / 16) ** -alpha * (1 + c)
            sun = p[q] - diffuse
            if sun > 0 and p["steps"] > 0:
                spts.append((math.log(p["steps"] / 100), math.log(sun / fs)))
    beta = -slope([x for x, _ in spts], [y for _, y in spts]) if len(spts) > 1 else 1.0
    beta = max(beta, 0.25)
    b = max((math.exp(y + beta * x) for x, y in spts), default=0.01)
    out[q] = dict(a=a, alpha=alpha, c=c, b=b, beta=beta, diffuse_points=len(pts), sun_points=len(spts))

print("// C++ (src/skyleaf/error_model.cpp)")
for q, name in (("median", "median"), ("p95", "p95")):
    o = out[q]
    print(f"    m.diffuse_{name} = {{{o['a']:.4g}, {o['alpha']:.4g}}};")
    print(f"    m.samples_{name} = {o['c']:.4g};")
    print(f"    m.sun_{name} = {{{o['b']:.4g}, {o['beta']:.4g}}};")
print()
print("| quantile | a (p = 16) | α | c (m) | b (n = 100) | β | points (diffuse, sun) |")
print("|---|---:|---:|---:|---:|---:|---:|")
for q in ("median", "p95"):
    o = out[q]
    print(f"| {q} | {o['a']:.4g} | {o['alpha']:.3g} | {o['c']:.3g} | {o['b']:.4g} | {o['beta']:.3g} | "
          f"{o['diffuse_points']}, {o['sun_points']} |")
print()
print("Runs:", ", ".join(f"{pathlib.Path(r['plant']).name} / {r['sky']} (f_d = {r['diffuse_fraction']:.3f})" for r in runs))
