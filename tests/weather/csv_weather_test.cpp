// CSV weather: a week of the Chicago EPW rewritten as CSV must read back as the same
// steps; closure and the Erbs split fill what a table leaves out, counted; and each
// kind of bad row is refused with its line.
#include "skyleaf/core/error.h"
#include "skyleaf/core/math.h"
#include "skyleaf/sky/clear_sky.h"
#include "skyleaf/weather/csv_weather.h"
#include "skyleaf/weather/epw_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

using namespace skyleaf;

namespace {

const std::string kChicago = std::string(SKYLEAF_SHARED_DIR) + "/weather/USA_IL_Chicago-OHare.Intl.AP.725300_TMY3.epw";
constexpr std::size_t kFirst = 4000, kCount = 168;  // a week of June 1979

// The EPW week as CSV: each row's time is its step's end, local standard time (−06:00)
// or, with `offset` false, without an offset.
std::string week_csv(const WeatherSeries& w, const std::string& columns, bool offset = true) {
  std::string text = "# a week of " + w.source + "\ntime," + columns + "\n";
  for (std::size_t i = kFirst; i < kFirst + kCount; ++i) {
    const WeatherStep& s = w.steps[i];
    const CivilTime c = to_civil(UtcTime{s.end.unix_seconds - 6 * 3600.0});
    char t[40];
    std::snprintf(t, sizeof t, "%04d-%02d-%02dT%02d:%02d:00%s", c.year, c.month, c.day, c.hour, c.minute,
                  offset ? "-06:00" : "");
    text += t;
    for (const std::string& col : {std::string("ghi"), std::string("dni"), std::string("dhi")})
      if (columns.find(col) != std::string::npos) {
        const double v = col == "ghi" ? s.ghi_w_m2 : col == "dni" ? s.dni_w_m2 : s.dhi_w_m2;
        text += "," + std::to_string(static_cast<int>(v));
      }
    text += "\n";
  }
  return text;
}

CsvWeatherOptions chicago() {
  CsvWeatherOptions o;
  o.site = {41.98, -87.92, 201.0};
  return o;
}

std::string refusal(const std::string& text, const CsvWeatherOptions& o = chicago()) {
  try {
    parse_csv_weather(text, "w.csv", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(CsvWeather, AnEpwWeekReadsBackAsTheSameSteps) {
  const WeatherSeries epw = read_epw(kChicago);
  const WeatherSeries csv = parse_csv_weather(week_csv(epw, "ghi,dni,dhi"), "w.csv", chicago());
  ASSERT_EQ(csv.steps.size(), kCount);
  for (std::size_t i = 0; i < kCount; ++i) {
    const WeatherStep &a = csv.steps[i], &b = epw.steps[kFirst + i];
    EXPECT_EQ(a.start.unix_seconds, b.start.unix_seconds) << i;
    EXPECT_EQ(a.end.unix_seconds, b.end.unix_seconds) << i;
    EXPECT_EQ(a.ghi_w_m2, b.ghi_w_m2);
    EXPECT_EQ(a.dni_w_m2, b.dni_w_m2);
    EXPECT_EQ(a.dhi_w_m2, b.dhi_w_m2);
  }
  // The same times without an offset, in the zone UTC−6 (POSIX names invert the sign).
  CsvWeatherOptions zone = chicago();
  zone.time_zone = "Etc/GMT+6";
  const WeatherSeries local = parse_csv_weather(week_csv(epw, "ghi,dni,dhi", false), "w.csv", zone);
  EXPECT_EQ(local.steps[10].start.unix_seconds, epw.steps[kFirst + 10].start.unix_seconds);
  // Labels: the same times read as starting or middle move each interval.
  zone.label = IntervalLabel::kStarting;
  EXPECT_EQ(parse_csv_weather(week_csv(epw, "ghi,dni,dhi", false), "w.csv", zone).steps[0].start.unix_seconds,
            epw.steps[kFirst].end.unix_seconds);
  zone.label = IntervalLabel::kMiddle;
  EXPECT_EQ(parse_csv_weather(week_csv(epw, "ghi,dni,dhi", false), "w.csv", zone).steps[0].sun_at().unix_seconds,
            epw.steps[kFirst].end.unix_seconds);
}

TEST(CsvWeather, ClosureAndErbsFillWhatIsLeftOutAndAreCounted) {
  const WeatherSeries epw = read_epw(kChicago);
  for (const std::string& columns : {std::string("ghi,dhi"), std::string("ghi,dni"), std::string("dni,dhi"), std::string("ghi")}) {
    const WeatherSeries w = parse_csv_weather(week_csv(epw, columns), "w.csv", chicago());
    ASSERT_EQ(w.steps.size(), kCount) << columns;
    double ghi = 0.0, ghi_file = 0.0;
    for (std::size_t i = 0; i < kCount; ++i) {
      const WeatherStep& s = w.steps[i];
      const double cos_z = std::cos(solar_position(w.site, s.sun_at()).zenith_rad);
      EXPECT_LE(s.dhi_w_m2, s.ghi_w_m2 + 1e-9);
      if (columns != "ghi,dni,dhi" && cos_z > 0.05)
        EXPECT_NEAR(s.dhi_w_m2 + s.dni_w_m2 * cos_z, s.ghi_w_m2, 1e-6 * (1.0 + s.ghi_w_m2)) << columns << " step " << i;
      ghi += s.ghi_w_m2;
      ghi_file += epw.steps[kFirst + i].ghi_w_m2;
    }
    const WeatherRepairs& r = w.repairs;
    if (columns == "ghi,dhi") EXPECT_EQ(r.closed_dni, kCount);
    if (columns == "ghi,dni") EXPECT_EQ(r.closed_dhi, kCount);
    if (columns == "dni,dhi") {
      EXPECT_EQ(r.closed_ghi, kCount);
      EXPECT_NEAR(ghi / ghi_file, 1.0, 0.01);  // the file's own closure is good to 0.2 % over a year
    }
    if (columns == "ghi") EXPECT_EQ(r.decomposed_erbs, kCount);
  }
}

TEST(CsvWeather, DirintSplitsGhiWithItsNeighbours) {
  // GHI alone split by DIRINT: closure on every row, each row's split that of
  // dirint_decomposition with the kt' of the rows before and after (checked against
  // pvlib in decomposition_test.cpp), the counts in the repairs; how far each model is
  // from the file's own DNI over the week is printed.
  const WeatherSeries epw = read_epw(kChicago);
  CsvWeatherOptions o = chicago();
  o.decomposition = DecompositionModel::kDirint;
  const WeatherSeries w = parse_csv_weather(week_csv(epw, "ghi"), "w.csv", o);
  const WeatherSeries erbs = parse_csv_weather(week_csv(epw, "ghi"), "w.csv", chicago());
  ASSERT_EQ(w.steps.size(), kCount);
  EXPECT_EQ(w.repairs.decomposed_dirint, kCount);
  EXPECT_EQ(w.repairs.decomposed_erbs, 0u);
  const double pressure = pressure_at_elevation_pa(w.site.elevation_m);
  const auto input = [&](std::size_t i) {
    const WeatherStep& s = w.steps[i];
    return DirintStep{s.ghi_w_m2, solar_position(w.site, s.sun_at()).zenith_rad, day_of_year(s.sun_at()), pressure,
                      std::nullopt};
  };
  double dirint_error = 0.0, erbs_error = 0.0;
  for (std::size_t i = 1; i + 1 < kCount; ++i) {
    const WeatherStep& s = w.steps[i];
    const double cos_z = std::cos(input(i).zenith_rad);
    EXPECT_NEAR(s.dhi_w_m2 + s.dni_w_m2 * std::max(0.0, cos_z), s.ghi_w_m2, 1e-9 * (1.0 + s.ghi_w_m2)) << i;
    const Decomposition d = dirint_decomposition(input(i), dirint_kt_prime(input(i - 1)), dirint_kt_prime(input(i + 1)),
                                                 extraterrestrial_irradiance_w_m2(day_of_year(s.sun_at())));
    EXPECT_DOUBLE_EQ(s.dni_w_m2, d.dni_w_m2) << i;
    dirint_error += std::abs(s.dni_w_m2 - epw.steps[kFirst + i].dni_w_m2);
    erbs_error += std::abs(erbs.steps[i].dni_w_m2 - epw.steps[kFirst + i].dni_w_m2);
  }
  std::printf("a June week at Chicago, |DNI - file DNI| summed: DIRINT %.0f, Erbs %.0f W m-2 h\n", dirint_error, erbs_error);
  EXPECT_EQ(parse_decomposition_model("erbs"), DecompositionModel::kErbs);
  EXPECT_THROW(parse_decomposition_model("disc"), InputError);
}

TEST(CsvWeather, BadRowsNameTheLine) {
  const WeatherSeries epw = read_epw(kChicago);
  const std::string good = week_csv(epw, "ghi,dni,dhi");
  EXPECT_NE(refusal(week_csv(epw, "ghi,dni,dhi", false)).find("w.csv:3: time '1979-06-16T17:00:00' has no UTC offset"),
            std::string::npos)
      << refusal(week_csv(epw, "ghi,dni,dhi", false));
  std::string back = good;
  back.replace(back.find("1979-06-16T19:00:00"), 19, "1979-06-16T17:30:00");
  EXPECT_NE(refusal(back).find("w.csv:5: time 1979-06-16T17:30:00-06:00 is less than one interval"), std::string::npos)
      << refusal(back);
  std::string negative = good;
  negative.replace(negative.find("1979-06-16T18:00:00-06:00,") + 26, 3, "-12");
  EXPECT_NE(refusal(negative).find("w.csv:4: ghi = -12: expected ≥ 0"), std::string::npos) << refusal(negative);
  std::string missing = good;
  missing.replace(missing.find("1979-06-16T18:00:00-06:00,") + 26, 3, "");
  EXPECT_NE(refusal(missing).find("w.csv:4: a missing irradiance"), std::string::npos) << refusal(missing);
  CsvWeatherOptions skip = chicago();
  skip.skip_missing = true;
  EXPECT_EQ(parse_csv_weather(missing, "w.csv", skip).repairs.skipped_missing, 1u);
  // The week read as UTC times (a classic mistake): daylight lands in the night.
  CsvWeatherOptions utc = chicago();
  utc.time_zone = "UTC";
  const std::string night = refusal(week_csv(epw, "ghi,dni,dhi", false), utc);
  EXPECT_NE(night.find("while the sun stays more than 6 degrees below the horizon"), std::string::npos) << night;
  EXPECT_NE(refusal("time,dni\n2026-06-21T12:00Z,100\n").find("w.csv:1: expected 'ghi', or two of"), std::string::npos);
  EXPECT_NE(refusal("ghi,dni\n").find("w.csv:1: no 'time' column"), std::string::npos);
  EXPECT_NE(refusal("time,ghi,dhi\n2026-06-21T12:00Z,100,150\n2026-06-21T13:00Z,100,50\n").find("DHI 150 exceeds GHI 100"),
            std::string::npos);
  EXPECT_THROW(parse_interval_label("end"), InputError);
}
