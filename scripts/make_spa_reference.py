#!/usr/bin/env python3
"""Writes tests/data/spa_reference.csv: sun positions from pvlib's independent SPA port.

The C++ test (tests/sky/solar_position_test.cpp) recomputes every row with skyleaf::solar_position
and requires agreement to 0.01 degrees. Each row carries everything the C++ call needs, so the
two sides use identical inputs: UTC time, site, pressure, temperature, delta T, and SPA's
default horizon refraction of 0.5667 degrees.

Usage (pvlib is a generator-only dependency; keep it out of the project's environment):
    python3 -m venv /tmp/pvenv && /tmp/pvenv/bin/pip install pvlib
    /tmp/pvenv/bin/python scripts/make_spa_reference.py > tests/data/spa_reference.csv
"""
import datetime as dt
import random
import sys

import pandas as pd
import pvlib
from pvlib import spa

ATMOS_REFRACT_DEG = 0.5667  # SPA's default; skyleaf hard-codes the same value.
UTC = dt.timezone.utc


def standard_pressure_mbar(elevation_m):
    return round(pvlib.atmosphere.alt2pres(elevation_m) / 100.0, 2)


def case(when, lat, lon, elev=0.0, pressure=None, temp=12.0, tag=""):
    """One input row; `when` is a UTC datetime with whole seconds."""
    if pressure is None:
        pressure = standard_pressure_mbar(elev)
    return dict(when=when.replace(microsecond=0), lat=round(lat, 6), lon=round(lon, 6),
                elev=round(elev, 2), pressure=pressure, temp=round(temp, 1), tag=tag)


def utc(*args):
    return dt.datetime(*args, tzinfo=UTC)


def sun(c):
    """pvlib's apparent zenith and azimuth in degrees for a case."""
    delta_t = float(spa.calculate_deltat(c["when"].year, c["when"].month))
    frame = pvlib.solarposition.spa_python(
        pd.DatetimeIndex([c["when"]]), c["lat"], c["lon"], altitude=c["elev"],
        pressure=c["pressure"] * 100.0, temperature=c["temp"], delta_t=delta_t,
        atmos_refract=ATMOS_REFRACT_DEG, how="numpy")
    return delta_t, float(frame["apparent_zenith"].iloc[0]), float(frame["azimuth"].iloc[0])


def overhead(lat, lon, start, minutes):
    """The whole second, in a window, at which the sun passes closest to the zenith."""
    times = pd.date_range(start, periods=minutes * 60, freq="s")
    delta_t = float(spa.calculate_deltat(start.year, start.month))
    frame = pvlib.solarposition.spa_python(times, lat, lon, delta_t=delta_t,
                                           atmos_refract=ATMOS_REFRACT_DEG, how="numpy")
    return frame["apparent_zenith"].idxmin().to_pydatetime()


def cases():
    rng = random.Random(20031017)
    out = []
    # Random instants, places and weather over 1900-2100.
    for _ in range(200):
        year = rng.randint(1900, 2100)
        start = utc(year, 1, 1)
        length = (utc(year + 1, 1, 1) - start).total_seconds()
        when = start + dt.timedelta(seconds=rng.randrange(int(length)))
        elev = rng.choice([0.0, rng.uniform(-400.0, 4500.0)])
        out.append(case(when, rng.uniform(-90, 90), rng.uniform(-180, 180), elev,
                        temp=rng.uniform(-40, 45), tag="random"))
    # Poles, the last digits before them, and the polar circles at solstices and equinoxes.
    for lat in (90.0, -90.0, 89.99, -89.99, 66.56, -66.56):
        for day in (utc(2000, 3, 20), utc(2010, 6, 21), utc(2050, 9, 23), utc(1950, 12, 21)):
            for hour, lon in ((0, 0.0), (9, 123.4), (17, -77.7)):
                out.append(case(day + dt.timedelta(hours=hour), lat, lon, tag="polar"))
    # The sun (nearly) overhead at the tropics and the equator, and just beside the zenith
    # where the azimuth swings fastest.
    for lat, lon, start in ((23.44, 0.0, utc(2024, 6, 20, 11, 50)),
                            (-23.44, 30.0, utc(2023, 12, 22, 9, 50)),
                            (0.0, -60.0, utc(2021, 3, 20, 15, 55))):
        t0 = overhead(lat, lon, start, 20)
        for offset_s in (0, -90, 90, -600, 600):
            out.append(case(t0 + dt.timedelta(seconds=offset_s), lat, lon, tag="overhead"))
    # The date line from both sides.
    for lat in (0.0, 45.0, -45.0, 70.0):
        for when in (utc(1999, 12, 31, 23, 59, 59), utc(2000, 1, 1, 0, 0, 1),
                     utc(2077, 7, 4, 6, 0), utc(1923, 5, 17, 18, 30)):
            for lon in (180.0, -180.0):
                out.append(case(when, lat, lon, tag="dateline"))
    # Leap days and their neighbours, including 1900 and 2100 (not leap years).
    for day in (utc(2000, 2, 29), utc(2024, 2, 29), utc(1900, 2, 28), utc(1900, 3, 1),
                utc(2100, 2, 28), utc(2100, 3, 1)):
        for hour, lat, lon in ((0, 51.48, 0.0), (6, 35.68, 139.69), (12, -33.87, 151.21),
                               (18, 40.71, -74.01)):
            out.append(case(day + dt.timedelta(hours=hour), lat, lon, tag="leap"))
    # Midnight sun (local midnight, sun up) and polar night (sun down all day).
    for when, lat, lon in ((utc(2015, 6, 21, 0), 80.0, 0.0), (utc(2015, 6, 20, 18), 80.0, 90.0),
                           (utc(2020, 6, 21, 23), 70.0, 15.0), (utc(1980, 12, 21, 0), -80.0, 0.0),
                           (utc(2040, 12, 21, 12), -75.0, -180.0)):
        out.append(case(when, lat, lon, tag="midnight-sun"))
    for hour in range(0, 24, 3):
        out.append(case(utc(2022, 12, 21, hour), 89.0, 0.0, tag="polar-night"))
        out.append(case(utc(1960, 6, 21, hour), -85.0, 45.0, tag="polar-night"))
    # The ends of the range and extreme elevations and weather.
    out.append(case(utc(1900, 1, 1), 0.0, 0.0, tag="range"))
    out.append(case(utc(2100, 12, 31, 23, 59, 59), 0.0, 0.0, tag="range"))
    out.append(case(utc(2008, 5, 22, 5, 0), 27.9881, 86.925, 8848.0, temp=-30.0, tag="everest"))
    out.append(case(utc(2012, 8, 1, 3, 30), 31.5, 35.5, -430.0, temp=45.0, tag="dead-sea"))
    out.append(case(utc(2003, 10, 17, 19, 30, 30), 39.742476, -105.1786, 1830.14, 820.0, 11.0,
                    tag="spa-paper-location"))
    return out


def main():
    w = sys.stdout.write
    w("# Sun positions from pvlib %s spa_python(how='numpy', atmos_refract=%g);\n"
      % (pvlib.__version__, ATMOS_REFRACT_DEG))
    w("# delta_t from pvlib.spa.calculate_deltat(year, month). "
      "Made by scripts/make_spa_reference.py.\n")
    w("utc,latitude_deg,longitude_deg,elevation_m,pressure_mbar,temperature_c,delta_t_s,"
      "zenith_deg,azimuth_deg,tag\n")
    for c in cases():
        delta_t, zenith, azimuth = sun(c)
        w("%s,%.6f,%.6f,%.2f,%.2f,%.1f,%.6f,%.8f,%.8f,%s\n" % (
            c["when"].strftime("%Y-%m-%dT%H:%M:%SZ"), c["lat"], c["lon"], c["elev"],
            c["pressure"], c["temp"], delta_t, zenith, azimuth, c["tag"]))


if __name__ == "__main__":
    main()
