"""skyleaf.score_weather() and skyleaf.sky(weather=...): the command's weather files
(`skyleaf score --weather`, `skyleaf sky --weather`) reproduced from Python bit for bit
on the bundled maize over three June days of the Chicago typical year, and the
command's refusals as ValueError."""
import csv
import json
import pathlib
import re
import shutil
import subprocess

import numpy as np
import pytest

import skyleaf
from test_score import csv_cell

ROOT = pathlib.Path(__file__).resolve().parents[2]
EPW = ROOT.parent / "shared" / "weather" / "USA_IL_Chicago-OHare.Intl.AP.725300_TMY3.epw"
WINDOW = ["--year", "2026", "--from", "2026-06-01T00:00:00Z", "--to", "2026-06-04T00:00:00Z"]
KW = dict(year=2026, start="2026-06-01T00:00:00Z", end="2026-06-04T00:00:00Z")

pytestmark = pytest.mark.skipif(not EPW.exists(), reason=f"the weather file {EPW} is not there")


def netcdf_variables(path, names):
    """Variables of a NetCDF file as float64 arrays, read by ncdump at 17 significant
    digits (exact for doubles): independent of the library's NetCDF writer."""
    if shutil.which("ncdump") is None:
        pytest.skip("ncdump (netcdf-bin) is not installed")
    text = subprocess.run(["ncdump", "-v", ",".join(names), "-p", "9,17", str(path)], check=True,
                          capture_output=True, text=True).stdout
    data = text[text.index("\ndata:") + len("\ndata:"):]
    out = {}
    for block in data.split(";"):
        m = re.match(r"\s*(\w+)\s*=(.*)", block, re.S)
        if m and m.group(1) in names:
            out[m.group(1)] = np.array([float(v) for v in m.group(2).replace("\n", " ").split(",") if v.strip()])
    assert set(out) == set(names), set(names) - set(out)
    return out


def table(path):
    lines = [l for l in pathlib.Path(path).read_text().splitlines() if not l.startswith("#")]
    return list(csv.DictReader(lines))


@pytest.mark.parametrize("quantity", ["shortwave", "ppfd"])
def test_score_weather_equals_the_commands_weather_files(cli, maize, tmp_path, quantity):
    out = tmp_path / "out"
    subprocess.run([str(cli), "score", str(maize), "--weather", str(EPW), *WINDOW, "--quantity", quantity, "-m", "4",
                    "-p", "64", "-o", str(out), "-q"], check=True)
    r = skyleaf.score_weather(skyleaf.Scene.from_file(maize), EPW, quantity=quantity, samples=4, lights=64, **KW)
    steps, leaves = r.sun.shape
    assert steps == 72 and leaves == r.leaves.shape[0] > 0

    prefix, suffix = ("", "_w") if quantity == "shortwave" else ("photon_", "_umol_s")
    irradiance = "irradiance_w_m2" if quantity == "shortwave" else "ppfd_umol_m2_s"
    names = [f"{prefix}flux_{p}{suffix}" for p in ("sun", "sky", "ground")] + [
        irradiance, "time", "time_bnds", "leaf_id", "leaf_area_m2", "ghi", "dni", "dhi", "sun_zenith_deg",
        "sun_azimuth_deg", "sun_placement", "par_per_shortwave_sun", "par_per_shortwave_sky"]
    nc = netcdf_variables(out / "maize.timeseries.nc", names)
    for part in ("sun", "sky", "ground"):
        np.testing.assert_array_equal(getattr(r, part).ravel(), nc[f"{prefix}flux_{part}{suffix}"], err_msg=part)
    np.testing.assert_array_equal(r.irradiance.ravel(), nc[irradiance])
    np.testing.assert_array_equal(r.time_s, nc["time"])
    np.testing.assert_array_equal((r.time_bounds.astype(np.int64) / 1000.0).ravel(), nc["time_bnds"])
    np.testing.assert_array_equal(r.leaves["leaf_id"], nc["leaf_id"])
    np.testing.assert_array_equal(r.leaves["area_m2"], nc["leaf_area_m2"])
    for name, column in (("ghi", "ghi_w_m2"), ("dni", "dni_w_m2"), ("dhi", "dhi_w_m2")):
        np.testing.assert_array_equal(r.steps[column], nc[name])
    for name in ("sun_zenith_deg", "sun_azimuth_deg", "sun_placement", "par_per_shortwave_sun", "par_per_shortwave_sky"):
        np.testing.assert_array_equal(r.steps[name], nc[name], err_msg=name)
    assert r.times[0] == np.datetime64("2026-06-01T00:30:00")
    assert np.all(r.step_seconds == 3600.0)

    # weather.csv: the totals over the run (MJ or mol there, J or umol here) at %.9g.
    rows = table(out / "maize.weather.csv")
    assert len(rows) == leaves
    header = list(rows[0])
    names = list(r.leaves.dtype.names)
    assert header[:4] == names[:4] == ["leaf_id", "name", "triangles", "area_m2"]
    for row, leaf in zip(rows, r.leaves):
        assert row["leaf_id"] == str(leaf["leaf_id"]) and row["name"] == leaf["name"]
        assert row["triangles"] == str(leaf["triangles"])
        assert row["area_m2"] == csv_cell(leaf["area_m2"])
        for cli_name, name in zip(header[4:8], names[4:8]):
            assert row[cli_name] == csv_cell(leaf[name] * 1e-6), (cli_name, name)
        assert row[header[8]] == csv_cell(leaf[names[8]])
    # The time series sum to the totals: the energies are the fluxes times the steps' seconds.
    np.testing.assert_allclose((r.total * r.step_seconds[:, None]).sum(axis=0), r.leaves[names[4]], rtol=1e-12)

    # weather.json: everything but the wall times.
    summary = json.loads((out / "maize.weather.json").read_text())
    for key in set(summary) - {"seconds"}:
        assert r.summary[key] == summary[key], key


def test_the_weather_sky_equals_the_commands_sky_folder_and_scores_as_it(cli, maize, tmp_path):
    subprocess.run([str(cli), "sky", "--weather", str(EPW), *WINDOW, "-p", "64", "-o", str(tmp_path / "sky"), "-q"],
                   check=True)
    sky = skyleaf.sky(weather=EPW, lights=64, **KW)
    read = skyleaf.Sky.from_dir(tmp_path / "sky")
    assert np.array_equal(sky.lights, read.lights)
    assert sky.summary == read.summary and sky.summary["kind"] == "cumulative weather sky"
    assert sky.span_seconds == read.span_seconds == 72 * 3600.0
    assert set(sky.lights["kind"]) == {"sky", "sun", "ground"}
    written = sky.write(tmp_path / "again")
    for path in written:
        name = pathlib.Path(path).name
        assert pathlib.Path(path).read_bytes() == (tmp_path / "sky" / name).read_bytes(), name
    # Scored, the two skies give the same bits, and energy over the three days.
    scene = skyleaf.Scene.from_file(maize)
    a, b = skyleaf.score(scene, sky), skyleaf.score(scene, read)
    assert np.array_equal(a.triangles, b.triangles)
    assert "energy_j" in a.leaves.dtype.names


def test_at_takes_the_one_step_holding_that_instant(tmp_path, cli):
    one = skyleaf.sky(weather=EPW, year=2026, at="2026-06-01T17:30:00Z", lights=16)
    window = one.summary["window"]
    assert (window["steps"], window["first_step_start"], window["last_step_end"]) == (
        1, "2026-06-01T17:00:00Z", "2026-06-01T18:00:00Z")
    # A step boundary belongs to the later step; the same as --from T --to T+1 s.
    edge = skyleaf.sky(weather=EPW, year=2026, at="2026-06-01T17:00:00Z", lights=16)
    assert np.array_equal(edge.lights, one.lights)
    subprocess.run([str(cli), "sky", "--weather", str(EPW), "--year", "2026", "--from", "2026-06-01T17:00:00Z", "--to",
                    "2026-06-01T17:00:01Z", "-p", "16", "-o", str(tmp_path / "sky"), "-q"], check=True)
    assert np.array_equal(skyleaf.Sky.from_dir(tmp_path / "sky").lights, one.lights)


@pytest.mark.parametrize("kwargs, message", [
    (dict(lat=40.0), "--lat does not go with an EPW --weather file"),
    (dict(dhi=100.0), "--dhi does not go with --weather"),
    (dict(steps=4), "--steps does not go with --weather"),
    (dict(lights=5), "5"),
    (dict(start="2030-01-01T00:00:00Z", end="2030-01-02T00:00:00Z"), "no weather step lies in"),
])
def test_the_weather_sky_refuses_what_the_command_refuses(kwargs, message):
    with pytest.raises(ValueError, match=message):
        skyleaf.sky(weather=EPW, **{"year": 2026, **kwargs})


@pytest.mark.parametrize("kwargs, flags", [
    (dict(weather=EPW, lat=40.0), ["--weather", str(EPW), "--lat", "40"]),
    (dict(weather=EPW, excitance="mean", dhi=100.0), ["--weather", str(EPW), "--excitance", "mean", "--dhi", "100"]),
    (dict(weather=ROOT / "w.csv"), ["--weather", str(ROOT / "w.csv")]),
    (dict(year=2026, interval=60.0), ["--year", "2026", "--interval", "60"]),
])
def test_the_weather_checks_give_the_commands_message_word_for_word(cli, tmp_path, kwargs, flags):
    # One library function checks both (weather/weather_settings.h): the same text, the
    # same flag first when several are given.
    run = subprocess.run([str(cli), "sky", *flags, "-o", str(tmp_path / "sky")], capture_output=True, text=True)
    assert run.returncode == 2
    with pytest.raises(ValueError) as e:
        skyleaf.sky(**kwargs)
    assert run.stderr == f"skyleaf: {e.value}\n"


def test_weather_only_arguments_need_a_weather_file():
    with pytest.raises(ValueError, match="--skip-missing goes with --weather"):
        skyleaf.sky(skip_missing=True)
    with pytest.raises(ValueError, match="--year goes with --weather"):
        skyleaf.sky(year=2026)


@pytest.mark.parametrize("kwargs, message", [
    (dict(quantity="lux"), "lux"),
    (dict(lon=5.0), "--lon does not go with an EPW"),
    (dict(sun_merge=30.0), "30"),
    (dict(receivers="nothing_here"), "matches none of the"),
])
def test_score_weather_refuses_what_the_command_refuses(maize, kwargs, message):
    with pytest.raises(ValueError, match=message):
        skyleaf.score_weather(skyleaf.Scene.from_file(maize), EPW, **{**KW, **kwargs})


def test_a_missing_weather_file_is_a_value_error(maize, tmp_path):
    with pytest.raises(ValueError, match="nothing.epw"):
        skyleaf.score_weather(skyleaf.Scene.from_file(maize), tmp_path / "nothing.epw")
