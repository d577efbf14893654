// The weather flags as values (what `skyleaf score/sky --weather` and skyleaf.sky() /
// score_weather() share): an EPW file refuses the CSV-only flags, a CSV table needs
// its place, the defaults of a CSV table, and the flags a weather file replaces or
// that need one, refused in their fixed order with the CLI's messages.
#include "skyleaf/core/error.h"
#include "skyleaf/weather/weather_settings.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

using namespace skyleaf;

namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

const std::string kEpwWords =
    " does not go with an EPW --weather file: its header gives the place and its rows are hourly, labelled by their "
    "end, with all of GHI, DNI and DHI";
const std::string kGivesWords =
    " does not go with --weather: the weather file gives the place, the times and the irradiances (see "
    "docs/weather.md)";

TEST(WeatherSettings, EpwFileTakesItsOwnOptionsAndYear) {
  WeatherSettings s;
  s.file = "site.EPW";
  s.skip_missing = true;
  s.year = 2024;
  const WeatherFileRequest r = resolve_weather_settings(s);
  EXPECT_FALSE(r.csv);
  EXPECT_EQ(r.path, "site.EPW");
  EXPECT_TRUE(r.epw_options.skip_missing);
  EXPECT_EQ(r.year, 2024);
}

TEST(WeatherSettings, EpwFileRefusesEachCsvOnlyFlagFirstInOrder) {
  WeatherSettings s;
  s.file = "a.epw";
  s.decomposition = "erbs";
  EXPECT_EQ(message_of([&] { resolve_weather_settings(s); }), "--decomposition" + kEpwWords);
  s.interval_label = "ending";
  EXPECT_EQ(message_of([&] { resolve_weather_settings(s); }), "--interval-label" + kEpwWords);
  s.interval_s = 3600.0;
  EXPECT_EQ(message_of([&] { resolve_weather_settings(s); }), "--interval" + kEpwWords);
  s.elevation_m = 0.0;  // given, even at its default value
  EXPECT_EQ(message_of([&] { resolve_weather_settings(s); }), "--elevation" + kEpwWords);
  s.longitude_deg = 5.0;
  EXPECT_EQ(message_of([&] { resolve_weather_settings(s); }), "--lon" + kEpwWords);
  s.latitude_deg = 50.0;
  EXPECT_EQ(message_of([&] { resolve_weather_settings(s); }), "--lat" + kEpwWords);
}

TEST(WeatherSettings, CsvTableNeedsLatitudeAndLongitude) {
  WeatherSettings s;
  s.file = "w.csv";
  s.latitude_deg = 50.0;
  EXPECT_EQ(message_of([&] { resolve_weather_settings(s); }),
            "--weather w.csv: a CSV weather file names no place: give --lat and --lon");
  s.latitude_deg.reset();
  s.longitude_deg = 5.0;
  EXPECT_EQ(message_of([&] { resolve_weather_settings(s); }),
            "--weather w.csv: a CSV weather file names no place: give --lat and --lon");
}

TEST(WeatherSettings, CsvTableDefaultsAndGivenValues) {
  WeatherSettings s;
  s.file = "w.csv";
  s.latitude_deg = -33.5;
  s.longitude_deg = 151.25;
  s.tz = "Australia/Sydney";
  const WeatherFileRequest d = resolve_weather_settings(s);
  EXPECT_TRUE(d.csv);
  EXPECT_EQ(d.csv_options.site.latitude_deg, -33.5);
  EXPECT_EQ(d.csv_options.site.longitude_deg, 151.25);
  EXPECT_EQ(d.csv_options.site.elevation_m, 0.0);
  EXPECT_EQ(d.csv_options.time_zone, "Australia/Sydney");
  EXPECT_EQ(d.csv_options.label, parse_interval_label("ending"));
  EXPECT_EQ(d.csv_options.decomposition, parse_decomposition_model("erbs"));
  EXPECT_FALSE(d.csv_options.interval_s.has_value());
  EXPECT_FALSE(d.csv_options.skip_missing);

  s.elevation_m = 120.0;
  s.interval_s = 600.0;
  s.interval_label = "starting";
  s.decomposition = "dirint";
  s.skip_missing = true;
  const WeatherFileRequest g = resolve_weather_settings(s);
  EXPECT_EQ(g.csv_options.site.elevation_m, 120.0);
  EXPECT_EQ(g.csv_options.interval_s, 600.0);
  EXPECT_EQ(g.csv_options.label, parse_interval_label("starting"));
  EXPECT_EQ(g.csv_options.decomposition, parse_decomposition_model("dirint"));
  EXPECT_TRUE(g.csv_options.skip_missing);

  s.interval_label = "sideways";
  EXPECT_THROW(resolve_weather_settings(s), InputError);
  s.interval_label.reset();
  s.decomposition = "guess";
  EXPECT_THROW(resolve_weather_settings(s), InputError);
}

TEST(WeatherSettings, NeitherEpwNorCsvIsRefused) {
  WeatherSettings s;
  s.file = "w.txt";
  EXPECT_THROW(resolve_weather_settings(s), InputError);
}

TEST(WeatherSettings, FlagsTheWeatherGivesAreRefusedInTheirOrderThenTheCommandsOwn) {
  EXPECT_NO_THROW(refuse_flags_weather_gives({}));
  EXPECT_NO_THROW(refuse_flags_weather_gives({"--lat", "--lights", "--model", "--from"}));
  EXPECT_EQ(message_of([] { refuse_flags_weather_gives({"--excitance", "--dhi"}); }), "--dhi" + kGivesWords);
  EXPECT_EQ(message_of([] { refuse_flags_weather_gives({"--ozone", "--sky"}); }), "--sky" + kGivesWords);
  // A command's own come after the shared list, in their own order.
  EXPECT_EQ(message_of([] { refuse_flags_weather_gives({"--render", "--refine"}, {"--refine", "--render"}); }),
            "--refine" + kGivesWords);
  EXPECT_EQ(message_of([] { refuse_flags_weather_gives({"--render", "--at"}, {"--render"}); }), "--at" + kGivesWords);
  EXPECT_NO_THROW(refuse_flags_weather_gives({"--render"}));  // not refused unless the command says so
  for (const std::string& flag : flags_weather_gives())
    EXPECT_EQ(message_of([&] { refuse_flags_weather_gives({flag}); }), flag + kGivesWords);
  EXPECT_EQ(flags_weather_gives().size(), 16u);
}

TEST(WeatherSettings, WeatherOnlyFlagsNeedWeather) {
  EXPECT_NO_THROW(refuse_weather_only_flags({"--lat", "--sky"}));
  EXPECT_EQ(message_of([] { refuse_weather_only_flags({"--every", "--year"}); }), "--year goes with --weather");
  for (const std::string& flag : weather_only_flags())
    EXPECT_EQ(message_of([&] { refuse_weather_only_flags({flag}); }), flag + " goes with --weather");
  EXPECT_EQ(weather_only_flags(),
            (std::vector<std::string>{"--skip-missing", "--interval", "--interval-label", "--decomposition", "--year",
                                      "--quantity", "--every"}));
}

}  // namespace
