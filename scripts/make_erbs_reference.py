#!/usr/bin/env python3
"""Writes tests/data/erbs_reference.csv: the Erbs et al. (1982) split of global
horizontal irradiance into direct and diffuse, by pvlib (an independent implementation),
over a grid of GHI, sun zenith angle and day of year. Each row carries pvlib's
extraterrestrial irradiance, so the C++ test (tests/weather/decomposition_test.cpp)
gives its decomposition the same input and compares only the model.

Usage (pvlib is a generator-only dependency):
    python3 -m venv /tmp/pvenv && /tmp/pvenv/bin/pip install pvlib
    /tmp/pvenv/bin/python scripts/make_erbs_reference.py > tests/data/erbs_reference.csv
"""
import csv
import sys

import pvlib

out = csv.writer(sys.stdout, lineterminator="\n")
out.writerow(["ghi_w_m2", "zenith_deg", "day_of_year", "dni_extra_w_m2", "dni_w_m2", "dhi_w_m2", "kt"])
for doy in (1, 80, 172, 266, 355):
    extra = float(pvlib.irradiance.get_extra_radiation(doy))
    for zenith in (0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 80.0, 85.0, 86.9, 87.5, 89.0):
        for ghi in (0.0, 5.0, 20.0, 50.0, 100.0, 200.0, 300.0, 450.0, 600.0, 750.0, 900.0, 1050.0):
            r = pvlib.irradiance.erbs(ghi, zenith, doy)
            out.writerow([ghi, zenith, doy, f"{extra:.10f}", f"{float(r['dni']):.10f}", f"{float(r['dhi']):.10f}",
                          f"{float(r['kt']):.12f}"])
