#!/usr/bin/env python3
"""Fits the error model of `skyleaf score --tolerance` (src/skyleaf/score/error_model.h) to
the studies of scripts/speed_accuracy.sh and prints the coefficients (C++ and Markdown).

    e_q = f_d · a_q · (p/16)^-α_q  +  f_s · b_q · (n/100)^-β_q  +  g_q · (m·T/100)^-γ_q

(q = median, p95; T = receiver triangles per receiving leaf). The terms are fitted one
after the other, each on the points it dominates once the terms fitted before it are
taken off: first the sample-point term on the finest skies (p ≥ 1024, the grid's n),
then the face term, then the sun-path term on the n sweep. Only residuals above 3 ×
the run's noise floor (its smallest error: the reference's own realised error) enter.
Exponents come from a least-squares line in log–log space over every run (at least
0.25); amplitudes are the upper envelope, so the model is conservative on these plants.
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


def fit(points, default_exponent):
    """points: (log x, log y). Returns (amplitude at x = 1, exponent)."""
    if len(points) < 2:
        return (max((math.exp(y) for _, y in points), default=0.0), default_exponent)
    n = len(points)
    mx = sum(x for x, _ in points) / n
    my = sum(y for _, y in points) / n
    sxx = sum((x - mx) ** 2 for x, _ in points)
    k = -sum((x - mx) * (y - my) for x, y in points) / sxx if sxx > 0 else default_exponent
    k = max(k, 0.25)
    return (max(math.exp(y + k * x) for x, y in points), k)


def sky_points(r):
    return [p for p in r["points"] if p["family"] == "sky"]


out = {}
for q in ("median", "p95"):
    floors = {id(r): min(p[q] for p in sky_points(r)) for r in runs}
    T = {id(r): r["receiver_triangles"] / max(r["leaves"], 1) for r in runs}
    # 1. Sample points: the finest skies, where faces no longer matter.
    pts = [(math.log(p["samples"] * T[id(r)] / 100), math.log(p[q]))
           for r in runs for p in sky_points(r)
           if p["lights"] >= 1024 and p["steps"] == r["base_steps"] and p[q] > 3 * floors[id(r)]]
    g, gamma = fit(pts, 0.7)
    n_samples = len(pts)

    def samples_term(r, p):
        return g * (p["samples"] * T[id(r)] / 100) ** -gamma

    # 2. Faces: the grid at the base n, the sample term taken off.
    pts = []
    for r in runs:
        for p in sky_points(r):
            if p["steps"] != r["base_steps"]:
                continue
            rest = p[q] - samples_term(r, p)
            if rest > 3 * floors[id(r)]:
                pts.append((math.log(p["lights"] / 16), math.log(rest / r["diffuse_fraction"])))
    a, alpha = fit(pts, 1.0)
    n_diffuse = len(pts)
    # 3. Sun path: the n sweep, both terms above taken off.
    pts = []
    for r in runs:
        if not r["span"]:
            continue
        fs = 1 - r["diffuse_fraction"]
        for p in sky_points(r):
            rest = p[q] - samples_term(r, p) - r["diffuse_fraction"] * a * (p["lights"] / 16) ** -alpha
            if p["steps"] > 0 and rest > 3 * floors[id(r)]:
                pts.append((math.log(p["steps"] / 100), math.log(rest / fs)))
    b, beta = fit(pts, 1.0)
    out[q] = dict(a=a, alpha=alpha, b=b, beta=beta, g=g, gamma=gamma, n=(n_diffuse, len(pts), n_samples))

print("// C++ (src/skyleaf/score/error_model.cpp)")
for q in ("median", "p95"):
    o = out[q]
    print(f"    m.diffuse_{q} = {{{o['a']:.4g}, {o['alpha']:.4g}}};")
    print(f"    m.sun_{q} = {{{o['b']:.4g}, {o['beta']:.4g}}};")
    print(f"    m.samples_{q} = {{{o['g']:.4g}, {o['gamma']:.4g}}};")
print()
print("| quantile | a (p = 16) | α | b (n = 100) | β | g (m·T = 100) | γ | points (faces, sun, samples) |")
print("|---|---:|---:|---:|---:|---:|---:|---:|")
for q in ("median", "p95"):
    o = out[q]
    print(f"| {q} | {o['a']:.4g} | {o['alpha']:.3g} | {o['b']:.4g} | {o['beta']:.3g} | {o['g']:.4g} | "
          f"{o['gamma']:.3g} | {o['n'][0]}, {o['n'][1]}, {o['n'][2]} |")
print()
print("Runs: " + "; ".join(
    f"{pathlib.Path(r['plant']).name} / {r['sky']} (f_d = {r['diffuse_fraction']:.3f}, "
    f"T = {r['receiver_triangles'] / max(r['leaves'], 1):.0f})" for r in runs))
