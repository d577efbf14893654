// Restamping a typical-year file into one calendar year: the Chicago TMY3 file's months
// come from 1976–1990; placed in 2001 its 8 760 hours are one monotonic year with the
// same local month, day and hour on every line, and a leap day is refused by line.
#include "skyleaf/core/error.h"
#include "skyleaf/weather/epw_reader.h"
#include "skyleaf/weather/weather_year.h"

#include <gtest/gtest.h>

#include <string>

using namespace skyleaf;

namespace {
const std::string kChicago = std::string(SKYLEAF_SHARED_DIR) + "/weather/USA_IL_Chicago-OHare.Intl.AP.725300_TMY3.epw";
}

TEST(WeatherYear, TypicalYearBecomesOneMonotonicYear) {
  const WeatherSeries original = read_epw(kChicago);
  ASSERT_FALSE(in_time_order(original));
  WeatherSeries w = original;
  place_in_year(w, 2001);
  ASSERT_TRUE(in_time_order(w));
  ASSERT_EQ(w.steps.size(), 8760u);
  const double offset = w.utc_offset_hours * 3600.0;
  EXPECT_EQ(format_utc_time(UtcTime{w.steps.front().start.unix_seconds}), "2001-01-01T06:00:00Z");
  EXPECT_EQ(w.steps.back().end.unix_seconds - w.steps.front().start.unix_seconds, 8760.0 * 3600.0);
  for (std::size_t i = 0; i < w.steps.size(); ++i) {
    const CivilTime a = to_civil(UtcTime{original.steps[i].start.unix_seconds + offset});
    const CivilTime b = to_civil(UtcTime{w.steps[i].start.unix_seconds + offset});
    ASSERT_EQ(b.year, 2001);
    ASSERT_TRUE(a.month == b.month && a.day == b.day && a.hour == b.hour) << "line " << w.steps[i].line;
    ASSERT_EQ(w.steps[i].ghi_w_m2, original.steps[i].ghi_w_m2);
  }
}

TEST(WeatherYear, LeapDayNeedsALeapYear) {
  WeatherSeries w;
  w.source = "leap.csv";
  WeatherStep s;
  s.start = parse_utc_time("2004-02-29T12:00Z");
  s.end = UtcTime{s.start.unix_seconds + 3600.0};
  s.line = 7;
  w.steps.push_back(s);
  WeatherSeries common = w;
  try {
    place_in_year(common, 2001);
    FAIL() << "a leap day placed in 2001";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("leap.csv:7"), std::string::npos) << e.what();
  }
  place_in_year(w, 2008);
  EXPECT_EQ(format_utc_time(w.steps[0].start), "2008-02-29T12:00:00Z");
  EXPECT_THROW(place_in_year(w, 0), InputError);
}
