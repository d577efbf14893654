#!/usr/bin/env python3
"""Writes tests/data/spitters_reference.csv: the diffuse fraction of PAR from the
diffuse fraction of global shortwave and the sun's zenith angle, Spitters et al. (1986)
eqs. 9-10, by pvlib's diffuse_par_spitters (an independent implementation), over a grid
of both. skyleaf applies the relation per weather step (weather/light_quantity.h).

Usage (pvlib is a generator-only dependency):
    python3 -m venv /tmp/pvenv && /tmp/pvenv/bin/pip install pvlib
    /tmp/pvenv/bin/python scripts/make_spitters_reference.py > tests/data/spitters_reference.csv
"""
import csv
import sys

import pvlib

out = csv.writer(sys.stdout, lineterminator="\n")
out.writerow(["zenith_deg", "diffuse_fraction", "par_diffuse_fraction"])
for zenith in (0.0, 10.0, 30.0, 45.0, 60.0, 75.0, 85.0, 89.5):
    for kd in (0.0, 0.05, 0.1, 0.2, 0.35, 0.5, 0.7, 0.9, 0.99, 1.0):
        f = float(pvlib.irradiance.diffuse_par_spitters(zenith, kd))
        out.writerow([zenith, kd, f"{f:.15f}"])
