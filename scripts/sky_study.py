#!/usr/bin/env python3
"""Accuracy of the sky discretizer, measured with the skyleaf CLI.

Writes docs/sky_accuracy.md: (1) the error of each excitance rule's horizontal
irradiance against the exact value for p = 16 … 65536 at several sun positions;
(2) the time-averaging error against the number of steps n, midpoint and left rules.

Usage: python3 scripts/sky_study.py [path/to/skyleaf] (default build/bin/skyleaf)
"""
import csv
import json
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SKYLEAF = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "bin", "skyleaf")


def sky(args, out):
    t0 = time.perf_counter()
    subprocess.run([SKYLEAF, "sky", "-q", "--map-size", "16", "-o", out] + args, check=True)
    seconds = time.perf_counter() - t0
    with open(os.path.join(out, "sky.json")) as f:
        summary = json.load(f)
    lights = {}
    with open(os.path.join(out, "lights.csv")) as f:
        rows = [r for r in f if not r.startswith("#")]
    for r in csv.DictReader(rows):
        lights[(r["kind"], int(r["id"]))] = float(r["excitance_w_m2"])
    return summary, lights, seconds


def rule_table(tmp):
    ps = [16, 64, 256, 1024, 4096, 16384, 65536]
    suns = [0, 30, 60, 85]
    lines = ["| rule | sun zenith | " + " | ".join(f"p = {p}" for p in ps) + " |",
             "|---|---|" + "---|" * len(ps)]
    for rule in ["moment", "corners", "paper"]:
        for z in suns:
            cells = []
            for p in ps:
                s, _, _ = sky(["--relative", "--model", "cie:12", "--sun-zenith", str(z), "--sun-azimuth", "180",
                               "-p", str(p), "--excitance", rule, "--ground", "none"], os.path.join(tmp, "r"))
                cells.append(f"{s['relative_difference']:+.2e}")
            lines.append(f"| {rule} | {z}° | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def time_table(tmp):
    place = ["--lat", "51.97", "--lon", "5.67", "--from", "2026-06-21T03:00Z", "--to", "2026-06-21T21:00Z",
             "-p", "256", "--ground", "none", "--sun-merge", "0"]
    ref_n = 20000
    ref, ref_lights, ref_seconds = sky(place + ["--steps", str(ref_n)], os.path.join(tmp, "ref"))
    ref_sky = {k: v for k, v in ref_lights.items() if k[0] == "sky"}
    peak = max(ref_sky.values())
    lines = [f"Reference: midpoint rule with n = {ref_n} ({ref_seconds:.1f} s). Errors relative to it; "
             "per-light error over the sky lights carrying > 1 % of the brightest.", "",
             "| rule | n | diffuse horizontal | direct horizontal | worst sky light | median sky light | seconds |",
             "|---|---|---|---|---|---|---|"]
    for rule in ["midpoint", "left"]:
        for n in [1, 3, 10, 30, 100, 300, 1000]:
            s, lights, seconds = sky(place + ["--steps", str(n), "--time-rule", rule], os.path.join(tmp, "n"))
            d = s["exact_horizontal_irradiance"] / ref["exact_horizontal_irradiance"] - 1
            b = s["sun_horizontal_irradiance"] / ref["sun_horizontal_irradiance"] - 1
            errs = sorted(abs(lights.get(k, 0.0) / v - 1) for k, v in ref_sky.items() if v > 0.01 * peak)
            lines.append(f"| {rule} | {n} | {d:+.2e} | {b:+.2e} | {errs[-1]:.2e} | {errs[len(errs) // 2]:.2e} | {seconds:.2f} |")
    return "\n".join(lines)


def main():
    with tempfile.TemporaryDirectory() as tmp:
        rules = rule_table(tmp)
        times = time_table(tmp)
    version = subprocess.run([SKYLEAF, "--version"], capture_output=True, text=True).stdout.strip()
    doc = f"""# Accuracy of the sky discretizer

Made by `python3 scripts/sky_study.py` with {version} (every figure below is recomputed
by that command; nothing is typed in).

## 1. Excitance rules against the exact horizontal irradiance

Relative difference (Σ_k E_k max(0, d_k·z) − ∫ L cos θ dω) / ∫ L cos θ dω for the CIE
clear sky (type 12, relative mode, sun at azimuth 180°), the exact value by the
independent quadrature of `hemisphere_integral.h`. `moment` is the default; `corners`
uses the exact face solid angles with the mean corner radiance; `paper` is the
literal eq. 7 (an excitance equal to a mean radiance, so its "irradiance" is off by
the face solid angle: that is the point of showing it).

{rules}

## 2. Time averaging against the number of steps

A clear summer solstice at Wageningen (51.97° N, 5.67° E), 03:00–21:00 UTC, CIE 12,
absolute mode, p = 256, no merging of sun positions. `midpoint` is skyleaf's rule;
`left` is the paper's loop (a left Riemann sum).

{times}
"""
    with open(os.path.join(ROOT, "docs", "sky_accuracy.md"), "w") as f:
        f.write(doc)
    print(doc)


if __name__ == "__main__":
    main()
