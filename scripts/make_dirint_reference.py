#!/usr/bin/env python3
"""Writes tests/data/dirint_reference.csv: DIRINT (Perez et al. 1992) by pvlib, an
independent implementation, on four runs of five days of the Chicago TMY3 year's GHI
(January, April, July, October), with and without the file's dew point, as contiguous
hourly series (DIRINT's delta kt' uses each hour's neighbours). Each row carries the
inputs pvlib was given (its own apparent sun zenith at mid-hour, day of year, pressure
from the station's elevation, dew point), so the C++ test
(tests/weather/decomposition_test.cpp) compares only the model.

Usage (pvlib is a generator-only dependency):
    python3 -m venv /tmp/pvenv && /tmp/pvenv/bin/pip install pvlib
    /tmp/pvenv/bin/python scripts/make_dirint_reference.py > tests/data/dirint_reference.csv
"""
import csv
import os
import sys

import pandas as pd
import pvlib

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
epw = os.path.join(root, "..", "shared", "weather", "USA_IL_Chicago-OHare.Intl.AP.725300_TMY3.epw")
data, meta = pvlib.iotools.read_epw(epw)
pressure = float(pvlib.atmosphere.alt2pres(meta["altitude"]))
out = csv.writer(sys.stdout, lineterminator="\n")
out.writerow(["run", "ghi_w_m2", "zenith_deg", "day_of_year", "pressure_pa", "dew_point_c", "dni_dew_w_m2",
              "dni_no_dew_w_m2"])
for run, start in enumerate((10 * 24, 100 * 24, 190 * 24, 280 * 24)):
    block = data.iloc[start:start + 120]
    # EPW hours end at their label: the sun at the middle of each hour.
    times = pd.DatetimeIndex(block.index) - pd.Timedelta(minutes=30)
    sun = pvlib.solarposition.get_solarposition(times, meta["latitude"], meta["longitude"], meta["altitude"])
    ghi = pd.Series(block["ghi"].values, index=times)
    zen = pd.Series(sun["apparent_zenith"].values, index=times)
    dew = pd.Series(block["temp_dew"].values, index=times)
    with_dew = pvlib.irradiance.dirint(ghi, zen, times, pressure=pressure, temp_dew=dew)
    without = pvlib.irradiance.dirint(ghi, zen, times, pressure=pressure)
    for i in range(len(times)):
        out.writerow([run, float(ghi.iloc[i]), f"{float(zen.iloc[i]):.10f}", int(times[i].day_of_year), f"{pressure:.6f}",
                      float(dew.iloc[i]), f"{float(with_dew.iloc[i]):.10f}", f"{float(without.iloc[i]):.10f}"])
