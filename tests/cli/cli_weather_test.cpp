// `skyleaf score PLANT --weather FILE`: the files it writes, read back with libnetcdf
// itself and the CSV reader, and the flags it refuses.
#include "cli_run.h"
#include "skyleaf/core/csv_reader.h"
#include "skyleaf/core/utc_time.h"
#include "skyleaf/score/weather_score.h"
#include "skyleaf/weather/epw_reader.h"
#include "skyleaf/weather/weather_year.h"
#include "test_util.h"
#include "tiny_plant.h"

#include <gtest/gtest.h>
#include <netcdf.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

using namespace skyleaf;

namespace {

const std::string kChicago = std::string(SKYLEAF_SHARED_DIR) + "/weather/USA_IL_Chicago-OHare.Intl.AP.725300_TMY3.epw";

std::vector<double> read_variable(int nc, const char* name, std::size_t n) {
  int var = -1;
  EXPECT_EQ(nc_inq_varid(nc, name, &var), NC_NOERR) << name;
  std::vector<double> v(n);
  EXPECT_EQ(nc_get_var_double(nc, var, v.data()), NC_NOERR) << name;
  return v;
}

}  // namespace

TEST(CliWeather, WritesTimeSeriesTotalsAndSummary) {
  test::TempDir dir;
  const std::string plant = test::write_tiny_plant(dir);
  const std::string out = dir / "out";
  const auto r = test::run_cli({"score", plant, "--weather", kChicago, "--from", "1979-06-16T00:00", "--to",
                                "1979-06-18T00:00", "--tz", "America/Chicago", "--lights", "64", "-o", out});
  ASSERT_EQ(r.code, 0) << r.err;
  // 48 hours of local (daylight) time: 05:00Z on the 16th to 05:00Z on the 18th.
  int nc = -1;
  ASSERT_EQ(nc_open((dir / "out/tiny.timeseries.nc").c_str(), NC_NOWRITE, &nc), NC_NOERR);
  int time_dim = -1, leaf_dim = -1;
  std::size_t steps = 0, leaves = 0;
  ASSERT_EQ(nc_inq_dimid(nc, "time", &time_dim), NC_NOERR);
  ASSERT_EQ(nc_inq_dimid(nc, "leaf", &leaf_dim), NC_NOERR);
  nc_inq_dimlen(nc, time_dim, &steps);
  nc_inq_dimlen(nc, leaf_dim, &leaves);
  EXPECT_EQ(steps, 48u);
  EXPECT_EQ(leaves, 12u);
  const std::vector<double> time = read_variable(nc, "time", steps);
  EXPECT_DOUBLE_EQ(time[0], parse_utc_time("1979-06-16T05:30Z").unix_seconds);  // the middle of the first hour
  char units[64] = {0};
  int time_var = -1;
  nc_inq_varid(nc, "time", &time_var);
  ASSERT_EQ(nc_get_att_text(nc, time_var, "units", units), NC_NOERR);
  EXPECT_STREQ(units, "seconds since 1970-01-01 00:00:00");
  const std::vector<double> sun = read_variable(nc, "flux_sun_w", steps * leaves);
  const std::vector<double> sky = read_variable(nc, "flux_sky_w", steps * leaves);
  const std::vector<double> ground = read_variable(nc, "flux_ground_w", steps * leaves);
  const std::vector<double> irradiance = read_variable(nc, "irradiance_w_m2", steps * leaves);
  const std::vector<double> area = read_variable(nc, "leaf_area_m2", leaves);
  nc_close(nc);
  // The totals table is the time series summed (× 3600 s), the irradiance its flux per area.
  const auto table = read_csv_file(dir / "out/tiny.weather.csv", false);
  ASSERT_EQ(table.size(), leaves + 1);
  double night = 0.0;
  for (std::size_t l = 0; l < leaves; ++l) {
    double energy = 0.0;
    for (std::size_t s = 0; s < steps; ++s) {
      const std::size_t i = s * leaves + l;
      for (double v : {sun[i], sky[i], ground[i], irradiance[i]}) EXPECT_TRUE(std::isfinite(v) && v >= 0.0);
      energy += (sun[i] + sky[i] + ground[i]) * 3600.0;
      EXPECT_NEAR(irradiance[i] * area[l], sun[i] + sky[i] + ground[i], 1e-9 * (1.0 + irradiance[i]));
      if (s == 22) night += sun[i] + sky[i] + ground[i];  // 03:00 local time
    }
    EXPECT_NEAR(std::stod(table[l + 1].cells[4].text), energy * 1e-6, 1e-6 * energy * 1e-6);
  }
  EXPECT_EQ(night, 0.0);
  const nlohmann::json j = nlohmann::json::parse(test::read_file(dir / "out/tiny.weather.json"));
  EXPECT_EQ(j["sky"]["model"], "perez");
  EXPECT_EQ(j["window"]["steps"], 48);
  EXPECT_LT(j["sky"]["worst_horizontal_error"].get<double>(), 1e-4);
  // Two days' suns: the second day's mostly share the first's cells of the default grid.
  EXPECT_EQ(j["sun"]["merge_deg"].get<double>(), 1.5);
  EXPECT_EQ(j["sun"]["grid_faces"].get<int>(), 16384);
  EXPECT_GT(j["sun"]["lit_steps"].get<int>(), 20);
  EXPECT_LT(j["sun"]["directions_traced"].get<int>(), 0.75 * j["sun"]["lit_steps"].get<int>());
}

TEST(CliWeather, DailyLightIntegralOfAnUnshadedHorizontalLeaf) {
  // One horizontal 1 m² leaf, nothing else: its top receives DHI + DNI cos z exactly (the
  // moment rule is exact for an unshaded plane, the sun is one light), its underside the
  // ground's albedo × the same. DLI = day's J × 0.5 × 4.57e-6 mol per J (the stated PAR
  // constants), against the weather file's own numbers and the sun the run placed.
  test::TempDir dir;
  test::write_file(dir / "leaf.obj", "o leaf\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const auto r = test::run_cli({"score", dir / "leaf.obj", "--weather", kChicago, "--from", "1979-06-16T06:00Z", "--to",
                                "1979-06-17T06:00Z", "--lights", "16", "--albedo", "0.25", "-o", dir / "out"});
  ASSERT_EQ(r.code, 0) << r.err;
  const WeatherSeries w = read_epw(kChicago);
  const std::vector<std::size_t> steps =
      weather_window(w, parse_utc_time("1979-06-16T06:00Z"), parse_utc_time("1979-06-17T06:00Z"));
  ASSERT_EQ(steps.size(), 24u);
  const SkyBasis basis = sky_basis(16);
  WeatherSkyOptions o;
  o.faces = 16;
  double joules = 0.0;
  for (std::size_t s : steps) {
    const StepSky sky = weather_step_sky(w, s, basis, o);
    joules += 1.25 * (w.steps[s].dhi_w_m2 + sky.sun_excitance_w_m2 * std::max(0.0, sky.sun.z)) * 3600.0;
  }
  const auto daily = read_csv_file(dir / "out/leaf.daily.csv", true);
  ASSERT_EQ(daily.size(), 2u);  // header and the one local day, 1979-06-16 (UTC−6: 00:00–24:00)
  EXPECT_EQ(daily[1].cells[0].text, "1979-06-16");
  EXPECT_NEAR(std::stod(daily[1].cells[3].text), joules * 1e-6, 1e-8 * joules * 1e-6);
  EXPECT_NEAR(std::stod(daily[1].cells[8].text), joules * 0.5 * 4.57e-6, 1e-8 * joules * 0.5 * 4.57e-6);
  std::printf("unshaded horizontal leaf, 1979-06-16 at Chicago: DLI %s mol m-2 d-1\n", daily[1].cells[8].text.c_str());
}

TEST(CliWeather, CsvWeatherWithGhiAloneIsSplitAndCounted) {
  test::TempDir dir;
  const std::string plant = test::write_tiny_plant(dir);
  std::string csv = "time,ghi\n";
  for (int h = 1; h <= 24; ++h) {
    const double ghi = std::max(0.0, 800.0 * std::sin(3.14159265 * (h - 6.5) / 14.0));
    char t[24];
    std::snprintf(t, sizeof t, "2026-06-%02dT%02d:00", h == 24 ? 22 : 21, h % 24);
    csv += std::string(t) + "," + std::to_string(ghi) + "\n";  // each hour labelled by its end
  }
  test::write_file(dir / "day.csv", csv);
  const auto r = test::run_cli({"score", plant, "--weather", dir / "day.csv", "--lat", "51.97", "--lon", "5.67",
                                "--tz", "Etc/GMT-1", "--lights", "16", "-o", dir / "out"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::read_file(dir / "out/tiny.weather.json"));
  EXPECT_EQ(j["window"]["steps"], 24);
  EXPECT_GT(j["weather"]["split_by_erbs_1982"].get<int>(), 10);
  const auto no_place = test::run_cli({"score", plant, "--weather", dir / "day.csv", "--tz", "Etc/GMT-1", "-o", dir / "o2"});
  EXPECT_EQ(no_place.code, 2);
  EXPECT_NE(no_place.err.find("give --lat and --lon"), std::string::npos) << no_place.err;
}

TEST(CliWeather, RefusesWhatTheWeatherFileGives) {
  test::TempDir dir;
  const std::string plant = test::write_tiny_plant(dir);
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--at", "2026-06-21T12:00Z"}, {"--lat", "10"}, {"--dhi", "100"}, {"--sky", "x"},
        {"--ground", "paper"}}) {
    std::vector<std::string> args = {"score", plant, "--weather", kChicago, "-o", dir / "o"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = test::run_cli(args);
    EXPECT_EQ(r.code, 2) << extra[0];
    EXPECT_NE(r.err.find("--weather"), std::string::npos) << r.err;
  }
  const auto missing = test::run_cli({"score", plant, "--weather", dir / "none.epw", "-o", dir / "o"});
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("none.epw"), std::string::npos) << missing.err;
  EXPECT_EQ(test::run_cli({"score", plant, "--skip-missing", "-o", dir / "o"}).code, 2);
  const auto merge = test::run_cli({"score", plant, "--weather", kChicago, "--sun-merge", "12", "-o", dir / "o"});
  EXPECT_EQ(merge.code, 2);
  EXPECT_NE(merge.err.find("--sun-merge 12"), std::string::npos) << merge.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "o"));
}

TEST(CliWeather, PhotonsOfAnUnshadedHorizontalLeafFollowSpitters) {
  // The top of a lone horizontal leaf gets DHI from the sky and DNI cos z from the sun
  // exactly, so its photons are Σ 4.57 µmol/J × 0.50 × GHI × (the diffuse share of PAR by
  // Spitters et al. 1986, itself checked against pvlib) for the sky, and the rest for the
  // sun; the ground gives the underside 4.57 × 0.50 × albedo × GHI. The PAR total is the
  // same as with one fraction for both: Spitters only moves PAR between sky and sun.
  test::TempDir dir;
  test::write_file(dir / "leaf.obj", "o leaf\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const auto r = test::run_cli({"score", dir / "leaf.obj", "--weather", kChicago, "--from", "1979-06-16T06:00Z", "--to",
                                "1979-06-17T06:00Z", "--lights", "16", "--quantity", "ppfd", "--every", "year", "-o",
                                dir / "out"});
  ASSERT_EQ(r.code, 0) << r.err;
  const WeatherSeries w = read_epw(kChicago);
  const std::vector<std::size_t> steps =
      weather_window(w, parse_utc_time("1979-06-16T06:00Z"), parse_utc_time("1979-06-17T06:00Z"));
  const SkyBasis basis = sky_basis(16);
  WeatherSkyOptions o;
  o.faces = 16;
  double sky_umol = 0.0, sun_umol = 0.0, ground_umol = 0.0, mixed = 0.0;
  for (std::size_t s : steps) {
    const StepSky sky = weather_step_sky(w, s, basis, o);
    const double dhi = w.steps[s].dhi_w_m2, beam = sky.sun_excitance_w_m2 * std::max(0.0, sky.sun.z);
    const double ghi = dhi + beam;
    const double diffuse_par = ghi > 0.0 && beam > 0.0 && dhi > 0.0 ? spitters_diffuse_par_fraction(dhi / ghi, sky.sun_zenith_rad)
                               : beam > 0.0                        ? 0.0
                                                                   : 1.0;
    mixed += ghi > 0.0 && std::abs(diffuse_par - dhi / ghi) > 0.01;
    sky_umol += 4.57 * 0.5 * ghi * diffuse_par * 3600.0;
    sun_umol += 4.57 * 0.5 * ghi * (1.0 - diffuse_par) * 3600.0;
    ground_umol += 4.57 * 0.5 * 0.2 * ghi * 3600.0;
  }
  EXPECT_GT(mixed, 5) << "the day must have hours where the split matters";
  const auto totals = read_csv_file(dir / "out/leaf.weather.csv", true);
  ASSERT_EQ(totals.size(), 2u);
  EXPECT_EQ(totals[0].cells[5].text, "photons_sun_mol");
  EXPECT_NEAR(std::stod(totals[1].cells[5].text), sun_umol * 1e-6, 1e-8 * sun_umol * 1e-6);
  EXPECT_NEAR(std::stod(totals[1].cells[6].text), sky_umol * 1e-6, 1e-8 * sky_umol * 1e-6);
  EXPECT_NEAR(std::stod(totals[1].cells[7].text), ground_umol * 1e-6, 1e-8 * ground_umol * 1e-6);
  // The time series in µmol s-1 sums to the same totals; the yearly table is the day.
  int nc = -1;
  ASSERT_EQ(nc_open((dir / "out/leaf.timeseries.nc").c_str(), NC_NOWRITE, &nc), NC_NOERR);
  const std::vector<double> sky_series = read_variable(nc, "photon_flux_sky_umol_s", steps.size());
  const std::vector<double> ppfd = read_variable(nc, "ppfd_umol_m2_s", steps.size());
  nc_close(nc);
  double series = 0.0, total = 0.0;
  for (double v : sky_series) series += v * 3600.0;
  for (double v : ppfd) total += v * 3600.0;
  EXPECT_NEAR(series, sky_umol, 1e-9 * sky_umol);
  EXPECT_NEAR(total, sky_umol + sun_umol + ground_umol, 1e-9 * total);
  const auto yearly = read_csv_file(dir / "out/leaf.yearly.csv", true);
  const auto daily = read_csv_file(dir / "out/leaf.daily.csv", true);
  ASSERT_EQ(yearly.size(), 2u);
  EXPECT_EQ(yearly[0].cells[0].text, "year");
  EXPECT_EQ(yearly[1].cells[0].text, "1979");
  EXPECT_EQ(yearly[1].cells[1].text, "1");  // days
  EXPECT_EQ(yearly[1].cells[9].text, daily[1].cells[8].text);  // par_mol
  EXPECT_NEAR(std::stod(daily[1].cells[8].text), (sky_umol + sun_umol + ground_umol) * 1e-6, 1e-8 * total * 1e-6);
}

TEST(CliWeather, MonthlyTablesAddUpToTheRun) {
  // A window across a month boundary of the typical year, whose May and June come from
  // different years until --year puts them in one: the months' energies and PAR add up
  // to the run's totals, and a month's DLI is its PAR per area over its days.
  test::TempDir dir;
  const std::string plant = test::write_tiny_plant(dir);
  WeatherSeries w = read_epw(kChicago);
  EXPECT_FALSE(in_time_order(w));
  place_in_year(w, 2001);
  EXPECT_TRUE(in_time_order(w));
  std::size_t june = 0;
  while (to_civil(UtcTime{w.steps[june].start.unix_seconds + w.utc_offset_hours * 3600.0}).month < 6) ++june;
  const std::string from = format_utc_time(w.steps[june - 48].start), to = format_utc_time(w.steps[june + 71].end);
  const auto r = test::run_cli({"score", plant, "--weather", kChicago, "--from", from, "--to", to, "--lights", "16",
                                "--every", "month", "--year", "2001", "-o", dir / "out"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto monthly = read_csv_file(dir / "out/tiny.monthly.csv", true);
  const auto totals = read_csv_file(dir / "out/tiny.weather.csv", true);
  const std::size_t leaves = totals.size() - 1;
  ASSERT_EQ(monthly.size(), 1 + 2 * leaves);
  EXPECT_EQ(monthly[1].cells[1].text, "2");
  EXPECT_EQ(monthly[1 + leaves].cells[1].text, "3");
  for (std::size_t l = 0; l < leaves; ++l) {
    const double sum = std::stod(monthly[1 + l].cells[4].text) + std::stod(monthly[1 + leaves + l].cells[4].text);
    const double run = std::stod(totals[1 + l].cells[4].text);
    EXPECT_NEAR(sum, run, 1e-8 * run) << "leaf " << l;
    const double area = std::stod(totals[1 + l].cells[3].text);
    EXPECT_NEAR(std::stod(monthly[1 + leaves + l].cells[9].text),
                std::stod(monthly[1 + leaves + l].cells[8].text) / area / 3.0,
                2e-8 * std::stod(monthly[1 + leaves + l].cells[9].text));  // 9 digits in the CSV
  }
  EXPECT_EQ(monthly[1].cells[0].text, "2001-05");
  EXPECT_EQ(test::run_cli({"score", plant, "--weather", kChicago, "--every", "week", "-o", dir / "o2"}).code, 2);
  EXPECT_EQ(test::run_cli({"score", plant, "--weather", kChicago, "--quantity", "lux", "-o", dir / "o2"}).code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "o2"));
}
