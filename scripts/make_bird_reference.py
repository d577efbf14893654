#!/usr/bin/env python3
"""Generate tests/data/bird_reference.csv from pvlib's Bird clear-sky model.

This is a one-off reference-data generator; skyleaf itself does not depend on
Python. Run it from a throw-away virtualenv outside the source tree, e.g.

    python3 -m venv /tmp/birdvenv
    /tmp/birdvenv/bin/pip install pvlib
    /tmp/birdvenv/bin/python scripts/make_bird_reference.py

The grid is zenith x day_of_year x pressure (zenith outermost, pressure
innermost).  Every value is written with repr(), i.e. the shortest decimal
string that round-trips to the same IEEE-754 double.
"""

import csv
import os
import sys

import numpy as np
import pvlib
from pvlib import atmosphere, clearsky, irradiance

ZENITHS_DEG = [0.0, 10.0, 30.0, 45.0, 60.0, 75.0, 85.0, 89.0, 89.9]
DAYS_OF_YEAR = [1, 172, 355]
PRESSURES_PA = [101325.0, 82000.0]

AOD380 = 0.15
AOD500 = 0.1
PRECIPITABLE_WATER_CM = 1.5
OZONE_CM = 0.3
ASYMMETRY = 0.85
ALBEDO = 0.2
SOLAR_CONSTANT = 1367.0
AIRMASS_MODEL = "kastenyoung1989"
EXTRA_METHOD = "spencer"

COLUMNS = [
    "zenith_deg",
    "day_of_year",
    "pressure_pa",
    "dni_extra_w_m2",
    "airmass_relative",
    "dni_w_m2",
    "dhi_w_m2",
    "ghi_w_m2",
]


def _f(x):
    """Shortest round-trip text for a float (scalar or 0-d array)."""
    return repr(float(np.asarray(x)))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out_path = os.path.join(here, os.pardir, "tests", "data", "bird_reference.csv")
    out_path = os.path.normpath(out_path)
    os.makedirs(os.path.dirname(out_path), exist_ok=True)

    header = (
        f"# pvlib {pvlib.__version__} (numpy {np.__version__}) "
        f"clearsky.bird(zenith, airmass_relative, aod380={AOD380}, "
        f"aod500={AOD500}, precipitable_water={PRECIPITABLE_WATER_CM}, "
        f"ozone={OZONE_CM}, pressure, dni_extra, asymmetry={ASYMMETRY}, "
        f"albedo={ALBEDO}); airmass_relative=atmosphere.get_relative_airmass("
        f"zenith, model='{AIRMASS_MODEL}'); dni_extra=irradiance."
        f"get_extra_radiation(day_of_year, method='{EXTRA_METHOD}', "
        f"solar_constant={SOLAR_CONSTANT})\n"
    )

    rows = 0
    with open(out_path, "w", newline="") as fh:
        fh.write(header)
        writer = csv.writer(fh, lineterminator="\n")
        writer.writerow(COLUMNS)
        for zenith in ZENITHS_DEG:
            am_rel = atmosphere.get_relative_airmass(zenith, model=AIRMASS_MODEL)
            for doy in DAYS_OF_YEAR:
                dni_extra = irradiance.get_extra_radiation(
                    doy, method=EXTRA_METHOD, solar_constant=SOLAR_CONSTANT
                )
                for pressure in PRESSURES_PA:
                    res = clearsky.bird(
                        zenith,
                        am_rel,
                        aod380=AOD380,
                        aod500=AOD500,
                        precipitable_water=PRECIPITABLE_WATER_CM,
                        ozone=OZONE_CM,
                        pressure=pressure,
                        dni_extra=dni_extra,
                        asymmetry=ASYMMETRY,
                        albedo=ALBEDO,
                    )
                    writer.writerow(
                        [
                            _f(zenith),
                            str(doy),
                            _f(pressure),
                            _f(dni_extra),
                            _f(am_rel),
                            _f(res["dni"]),
                            _f(res["dhi"]),
                            _f(res["ghi"]),
                        ]
                    )
                    rows += 1

    print(f"wrote {rows} rows to {out_path}", file=sys.stderr)


if __name__ == "__main__":
    main()
