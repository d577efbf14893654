#!/usr/bin/env bash
# docs/figures/season_dli_maize_chicago.png: the daily light integral of the bundled
# maize's lower, middle and upper leaves over the Chicago TMY3 year (Perez, p = 256),
# against the PAR of an unshaded horizontal surface from the file's own rows. Needs
# matplotlib (a figure-only dependency, like pvlib for the references):
#   python3 -m venv /tmp/pvenv && /tmp/pvenv/bin/pip install matplotlib
#   PYTHON=/tmp/pvenv/bin/python bash scripts/make_season_figure.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
skyleaf="${SKYLEAF:-$root/build/bin/skyleaf}"
python="${PYTHON:-python3}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$skyleaf" score "$root/data/plants/maize.obj" --receivers 'leaf.*' --year 2001 --every month \
  --weather "$root/../shared/weather/USA_IL_Chicago-OHare.Intl.AP.725300_TMY3.epw" -o "$out" -q
"$python" - "$out/maize.daily.csv" "$out/maize.timeseries.nc" "$root/docs/figures/season_dli_maize_chicago.png" <<'PY'
import csv, sys, datetime as dt
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from netCDF4 import Dataset

daily, nc, png = sys.argv[1:]
rows = [r for r in csv.reader(l for l in open(daily) if not l.startswith("#"))]
head, rows = rows[0], rows[1:]
i_date, i_id, i_dli = head.index("date"), head.index("leaf_id"), head.index("dli_mol_m2_d")
leaves = sorted({int(r[i_id]) for r in rows})
groups = {"lower leaves (1-4, 0.2-0.7 m)": leaves[:4], "middle leaves (5-8, 0.8-1.3 m)": leaves[4:8],
          "upper leaves (9-12, 1.4-1.7 m)": leaves[8:]}
by_day = {}
for r in rows:
    by_day.setdefault(r[i_date], {})[int(r[i_id])] = float(r[i_dli])
days = sorted(by_day)
doy = [dt.date.fromisoformat(d).timetuple().tm_yday for d in days]
# An unshaded horizontal surface: 0.5 x GHI x 4.57 umol/J per day, from the file's rows.
ds = Dataset(nc)
ghi, t0 = ds["ghi"][:], ds["time_bnds"][:, 0]
offset = -6 * 3600
open_par = {}
for g, t in zip(ghi, t0):
    d = dt.datetime.utcfromtimestamp(float(t) + offset).date().isoformat()
    open_par[d] = open_par.get(d, 0.0) + float(g) * 3600 * 0.5 * 4.57e-6
fig, ax = plt.subplots(figsize=(9, 4.5), dpi=110)
ax.plot(doy, [open_par.get(d, 0.0) for d in days], color="0.75", lw=0.8, label="open horizontal surface (0.5 GHI)")
for (name, ids), colour in zip(groups.items(), ["#1b7837", "#5aae61", "#d9f0a3"]):
    mean = [sum(by_day[d][i] for i in ids) / len(ids) for d in days]
    week = [sum(mean[max(0, k - 3):k + 4]) / len(mean[max(0, k - 3):k + 4]) for k in range(len(mean))]
    ax.plot(doy, week, color=colour, lw=1.8, label=name + ", 7-day mean", path_effects=None)
ax.set_xlabel("day of year (Chicago TMY3, local standard time)")
ax.set_ylabel("DLI, mol m$^{-2}$ d$^{-1}$ (one-sided leaf area)")
ax.set_xlim(1, 365)
ax.set_ylim(0, None)
ax.grid(alpha=0.3)
ax.legend(loc="upper left", fontsize=8)
ax.set_title("Bundled maize (12 leaves) under the Perez sky, p = 256, both leaf sides counted")
fig.tight_layout()
fig.savefig(png)
print("wrote", png)
for name, ids in groups.items():
    for month, d0, d1 in (("June", 152, 181), ("December", 335, 365)):
        sel = [sum(by_day[d][i] for i in ids) / len(ids) for d, n in zip(days, doy) if d0 <= n <= d1]
        print(f"{name}: mean DLI in {month} {sum(sel) / len(sel):.1f} mol m-2 d-1")
PY
