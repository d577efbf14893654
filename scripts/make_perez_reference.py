#!/usr/bin/env python3
"""Writes tests/data/perez_reference.csv: the sky diffuse irradiance on tilted planes
under the Perez all-weather sky, from two references independent of skyleaf's code:

- allweather_w_m2: a separate implementation of Perez, Seals & Michalsky (1993) in
  numpy: its coefficient table transcribed from another public implementation
  (per-coefficient arrays, not skyleaf's per-bin rows), the radiance integrated over
  the plane's side of the sky on a 0.25-degree grid, normalised to the hour's DHI on
  the same grid, negative radiance held at 0 as Radiance's gendaymtx does;
- pvlib_perez1990_w_m2: pvlib's Perez et al. (1990) transposition model, a different
  (but related) model of the same skies, used as the issue asks: the two are expected
  to differ by a few percent, and the test states by how much.

Hours: every 9th daylight hour of the Chicago TMY3 EPW of ../shared/weather with
DHI > 0 and the mid-hour sun above 5 degrees (pvlib's SPA at the middle of the hour
ending at the row's local standard time). The rows carry the sun's position, so the C++
test (tests/sky/perez_sky_test.cpp) builds each sky for a fixed sun with the same
inputs; the extraterrestrial irradiance is 1367 W m-2 on both sides, as skyleaf uses
for a fixed sun.

Usage (pvlib is a generator-only dependency):
    python3 -m venv /tmp/pvenv && /tmp/pvenv/bin/pip install pvlib
    /tmp/pvenv/bin/python scripts/make_perez_reference.py ../shared/weather/USA_IL_Chicago-OHare.Intl.AP.725300_TMY3.epw \
        > tests/data/perez_reference.csv
"""
import csv
import datetime as dt
import math
import sys

import numpy as np
import pandas as pd
import pvlib

# Perez, Seals & Michalsky 1993, table 1, one array per coefficient over the 8 bins.
A1 = [1.3525, -1.2219, -1.1000, -0.5484, -0.6000, -1.0156, -1.0000, -1.0500]
A2 = [-0.2576, -0.7730, -0.2515, -0.6654, -0.3566, -0.3670, 0.0211, 0.0289]
A3 = [-0.2690, 1.4148, 0.8952, -0.2672, -2.5000, 1.0078, 0.5025, 0.4260]
A4 = [-1.4366, 1.1016, 0.0156, 0.7117, 2.3250, 1.4051, -0.5119, 0.3590]
B1 = [-0.7670, -0.2054, 0.2782, 0.7234, 0.2937, 0.2875, -0.3000, -0.3250]
B2 = [0.0007, 0.0367, -0.1812, -0.6219, 0.0496, -0.5328, 0.1922, 0.1156]
B3 = [1.2734, -3.9128, -4.5000, -5.6812, -5.6812, -3.8500, 0.7023, 0.7781]
B4 = [-0.1233, 0.9156, 1.1766, 2.6297, 1.8415, 3.3750, -1.6317, 0.0025]
C1 = [2.8000, 6.9750, 24.7219, 33.3389, 21.0000, 14.0000, 19.0000, 31.0625]
C2 = [0.6004, 0.1774, -13.0812, -18.3000, -4.7656, -0.9999, -5.0000, -14.5000]
C3 = [1.2375, 6.4477, -37.7000, -62.2500, -21.5906, -7.1406, 1.2438, -46.1148]
C4 = [1.0000, -0.1239, 34.8438, 52.0781, 7.2492, 7.5469, -1.9094, 55.3750]
D1 = [1.8734, -1.5798, -5.0000, -3.5000, -3.5000, -3.4000, -4.0000, -7.2312]
D2 = [0.6297, -0.5081, 1.5218, 0.0016, -0.1554, -0.1078, 0.0250, 0.4050]
D3 = [0.9738, -1.7812, 3.9229, 1.1477, 1.4062, -1.0750, 0.3844, 13.3500]
D4 = [0.2809, 0.1080, -2.6204, 0.1062, 0.3988, 1.5702, 0.2656, 0.6234]
E1 = [0.0356, 0.2624, -0.0156, 0.4659, 0.0032, -0.0672, 1.0468, 1.5000]
E2 = [-0.1246, 0.0672, 0.1597, -0.3296, 0.0766, 0.4016, -0.3788, -0.6426]
E3 = [-0.5718, -0.2190, 0.4199, -0.0876, -0.0656, 0.3017, -2.4517, 1.8564]
E4 = [0.9938, -0.4285, -0.5562, -0.0329, -0.1294, -0.4844, 1.4656, 0.5636]
BIN_UPPER = [1.065, 1.23, 1.5, 1.95, 2.8, 4.5, 6.2, math.inf]

PLANES = [(0, 0)] + [(t, a) for t in (30, 60, 90) for a in (0, 90, 180, 270)] + [(180, 0)]
STEP_DEG = 0.25


def coefficients(dhi, dni, zenith_deg, etr=1367.0):
    z = math.radians(min(max(zenith_deg, 3.0), 90.0))
    eps = min(((dhi + dni) / dhi + 1.041 * z**3) / (1 + 1.041 * z**3), 11.9)
    am = 1.0 / (math.cos(z) + 0.15 * (93.885 - math.degrees(z)) ** -1.253)  # Kasten 1966
    delta = max(dhi * am / etr, 0.01)
    i = next(k for k, u in enumerate(BIN_UPPER) if eps < u)
    if 1.065 < eps < 2.8:
        delta = max(delta, 0.2)
    f = lambda x1, x2, x3, x4: x1[i] + x2[i] * z + delta * (x3[i] + x4[i] * z)
    a, b, e = f(A1, A2, A3, A4), f(B1, B2, B3, B4), f(E1, E2, E3, E4)
    if i == 0:
        c = math.exp((delta * (C1[i] + C2[i] * z)) ** C3[i]) - C4[i]
        d = -math.exp(delta * (D1[i] + D2[i] * z)) + D3[i] + delta * D4[i]
    else:
        c, d = f(C1, C2, C3, C4), f(D1, D2, D3, D4)
    return a, b, c, d, e


# The upper hemisphere on a midpoint grid in zenith angle and azimuth (clockwise from north).
theta = np.radians(np.arange(STEP_DEG / 2, 90, STEP_DEG))[:, None]
phi = np.radians(np.arange(STEP_DEG / 2, 360, STEP_DEG))[None, :]
solid = (np.sin(theta) * math.radians(STEP_DEG) ** 2) * np.ones_like(phi)
dirs = np.stack([np.sin(theta) * np.sin(phi), np.sin(theta) * np.cos(phi), np.cos(theta) * np.ones_like(phi)])


def plane_irradiance(dhi, dni, zenith_deg, azimuth_deg):
    a, b, c, d, e = coefficients(dhi, dni, zenith_deg)
    zs, az = math.radians(zenith_deg), math.radians(azimuth_deg)
    sun = np.array([math.sin(zs) * math.sin(az), math.sin(zs) * math.cos(az), math.cos(zs)])
    cosg = np.clip(np.tensordot(sun, dirs, axes=1), -1, 1)
    cz = np.maximum(dirs[2], 0.01)
    lum = np.maximum((1 + a * np.exp(b / cz)) * (1 + c * np.exp(d * np.arccos(cosg)) + e * cosg**2), 0.0)
    scale = dhi / np.sum(lum * dirs[2] * solid)
    out = []
    for tilt, paz in PLANES:
        t, p = math.radians(tilt), math.radians(paz)
        n = np.array([math.sin(t) * math.sin(p), math.sin(t) * math.cos(p), math.cos(t)])
        out.append(scale * np.sum(lum * np.maximum(np.tensordot(n, dirs, axes=1), 0.0) * solid))
    return out


def main(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    loc = rows[0]
    lat, lon, tz = float(loc[6]), float(loc[7]), float(loc[8])
    data = rows[8:]
    times = [dt.datetime(int(r[0]), int(r[1]), int(r[2]), tzinfo=dt.timezone.utc)
             + dt.timedelta(hours=int(r[3]) - 0.5 - tz) for r in data]
    sp = pvlib.solarposition.get_solarposition(pd.DatetimeIndex(times), lat, lon, altitude=float(loc[9]))
    out = csv.writer(sys.stdout, lineterminator="\n")
    out.writerow(["line", "zenith_deg", "azimuth_deg", "dhi_w_m2", "dni_w_m2", "tilt_deg", "surface_azimuth_deg",
                  "allweather_w_m2", "pvlib_perez1990_w_m2"])
    kept = 0
    for k, r in enumerate(data):
        zen, azi = float(sp["apparent_zenith"].iloc[k]), float(sp["azimuth"].iloc[k])
        dni, dhi = float(r[14]), float(r[15])
        if dhi <= 0 or zen > 85:
            continue
        kept += 1
        if kept % 9:
            continue
        aw = plane_irradiance(dhi, dni, zen, azi)
        am = pvlib.atmosphere.get_relative_airmass(zen, model="kasten1966")
        for (tilt, paz), v in zip(PLANES, aw):
            pv = pvlib.irradiance.perez(tilt, paz, dhi, dni, 1367.0, zen, azi, am)
            out.writerow([k + 9, f"{zen:.10f}", f"{azi:.10f}", dhi, dni, tilt, paz, f"{v:.6f}", f"{float(pv):.6f}"])


if __name__ == "__main__":
    main(sys.argv[1])
