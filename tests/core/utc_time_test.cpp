#include "skyleaf/core/utc_time.h"

#include "skyleaf/core/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace skyleaf {
namespace {

double unix_of(const std::string& text) { return parse_utc_time(text).unix_seconds; }

// The InputError message for a text, or "" if it parsed.
std::string parse_error(const std::string& text) {
  try {
    parse_utc_time(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_rejected(const std::string& text, const std::string& expected_fragment) {
  const std::string message = parse_error(text);
  ASSERT_FALSE(message.empty()) << "accepted \"" << text << "\"";
  EXPECT_NE(message.find("\"" + text + "\""), std::string::npos) << message;
  EXPECT_NE(message.find(expected_fragment), std::string::npos) << message;
}

TEST(UtcTime, ParsesKnownInstants) {
  EXPECT_EQ(unix_of("1970-01-01"), 0.0);
  EXPECT_EQ(unix_of("1970-01-01T00:00:00Z"), 0.0);
  EXPECT_EQ(unix_of("2000-01-01T12:00:00Z"), 946728000.0);
  EXPECT_EQ(unix_of("1969-12-31T23:59:59Z"), -1.0);
  EXPECT_EQ(unix_of("1900-01-01"), -2208988800.0);
  EXPECT_EQ(unix_of("1900-03-01"), -2203891200.0);  // 1900 has no Feb 29
  EXPECT_EQ(unix_of("2000-03-01") - unix_of("2000-02-28"), 2 * 86400.0);  // 2000 has one
  EXPECT_EQ(unix_of("0001-01-01"), -62135596800.0);
  EXPECT_EQ(unix_of("9999-12-31T23:59:59Z"), 253402300799.0);
  EXPECT_EQ(unix_of("2038-01-19T03:14:07Z"), 2147483647.0);
}

TEST(UtcTime, ParsesEveryDocumentedForm) {
  const double t = 1066419030.0;  // 2003-10-17T19:30:30Z, the SPA paper's instant
  EXPECT_EQ(unix_of("2003-10-17T19:30:30Z"), t);
  EXPECT_EQ(unix_of("2003-10-17T19:30:30"), t);  // no offset means UTC
  EXPECT_EQ(unix_of("2003-10-17 19:30:30"), t);
  EXPECT_EQ(unix_of("2003-10-17T12:30:30-07:00"), t);
  EXPECT_EQ(unix_of("2003-10-17T12:30:30-0700"), t);
  EXPECT_EQ(unix_of("2003-10-18T01:00:30+05:30"), t);
  EXPECT_EQ(unix_of("2003-10-17T19:30:30+00:00"), t);
  EXPECT_EQ(unix_of("2003-10-17T19:30Z"), t - 30.0);
  EXPECT_EQ(unix_of("2003-10-17T19:30"), t - 30.0);
  EXPECT_EQ(unix_of("2003-10-17T19:30-01:00"), t - 30.0 + 3600.0);
  EXPECT_EQ(unix_of("2003-10-17T19:30:30.5Z"), t + 0.5);
  EXPECT_EQ(unix_of("2003-10-17T19:30:30.25-07:00"), t + 0.25 + 7 * 3600.0);
  EXPECT_NEAR(unix_of("2003-10-17T19:30:30.123456789"), t + 0.123456789, 1e-6);
  // An offset may carry the local date across midnight and the year boundary.
  EXPECT_EQ(unix_of("2000-12-31T23:00:00-02:00"), unix_of("2001-01-01T01:00:00Z"));
}

TEST(UtcTime, AcceptsLeapDaysOnlyInLeapYears) {
  EXPECT_NO_THROW(parse_utc_time("2000-02-29"));
  EXPECT_NO_THROW(parse_utc_time("2024-02-29T23:59:59Z"));
  EXPECT_NO_THROW(parse_utc_time("0004-02-29"));
  expect_rejected("1900-02-29", "day 29 does not exist (1900-02 has 28 days)");
  expect_rejected("2023-02-29", "day 29 does not exist (2023-02 has 28 days)");
  expect_rejected("2100-02-29", "day 29 does not exist (2100-02 has 28 days)");
  expect_rejected("2024-02-30", "day 30 does not exist (2024-02 has 29 days)");
}

TEST(UtcTime, RejectsMalformedTextNamingTheField) {
  const std::string shape = "expected YYYY-MM-DD, YYYY-MM-DDTHH:MM[:SS[.fff]]";
  for (const char* text : {"", "10000-01-01", "24-01-01", "2024-1-01", "2024/01/01", "2024-01-01x", "2024-01-01T",
                           "2024-01-01T12", "2024-01-01T12:00:5", "2024-01-01T12:00:00.",
                           "2024-01-01T12:00:00.1234567891", "2024-01-01T12:00.5", "2024-01-01T12:00:00Zjunk",
                           "2024-01-01T12:00:00 ", "2024-01-01T12:00:00.5x", " 2024-01-01", "2024-01-01T12:00:00+5",
                           "2024-01-01T12:00:00+05:30:00", "2024-01-01Z", "２０２４-01-01"})
    expect_rejected(text, shape.substr(std::string("expected ").size()));
  expect_rejected("0000-01-01", "year 0000 is outside 0001..9999");
  expect_rejected("2024-13-01", "month 13 is outside 01..12");
  expect_rejected("2024-00-10", "month 00 is outside 01..12");
  expect_rejected("2024-04-31", "day 31 does not exist (2024-04 has 30 days)");
  expect_rejected("2024-06-00", "day 00 does not exist (2024-06 has 30 days)");
  expect_rejected("2024-01-32", "day 32 does not exist (2024-01 has 31 days)");
  expect_rejected("2024-01-01T24:00:00", "hour 24 is outside 00..23");
  expect_rejected("2024-01-01T24:00", "hour 24 is outside 00..23");
  expect_rejected("2024-01-01T12:60", "minute 60 is outside 00..59");
  expect_rejected("2024-01-01T12:00:60", "second 60 is outside 00..59");
  expect_rejected("2024-01-01T12:00:00+24:00", "offset hour 24 is outside 00..23");
  expect_rejected("2024-01-01T12:00:00+05:60", "offset minute 60 is outside 00..59");
}

TEST(UtcTime, IsoTimeTellsWhetherAnOffsetWasGiven) {
  EXPECT_FALSE(parse_iso_time("2026-06-21").has_offset);
  EXPECT_FALSE(parse_iso_time("2026-06-21T12:00:00.5").has_offset);
  EXPECT_TRUE(parse_iso_time("2026-06-21T12:00Z").has_offset);
  EXPECT_TRUE(parse_iso_time("2026-06-21T14:00+02:00").has_offset);
  EXPECT_EQ(parse_iso_time("2026-06-21T14:00+02:00").time.unix_seconds, unix_of("2026-06-21T12:00Z"));
}

TEST(UtcTime, CalendarCoversTheYearsOfDateLibrary) {
  // date::year holds -32767..32767: the first and last second of that range convert,
  // one second beyond does not (rather than wrapping to a wrong year).
  const double first = from_civil({-32767, 1, 1, 0, 0, 0.0}).unix_seconds;
  const double last = from_civil({32767, 12, 31, 23, 59, 59.0}).unix_seconds;
  EXPECT_EQ(to_civil(UtcTime{first}).year, -32767);
  EXPECT_EQ(to_civil(UtcTime{last}).year, 32767);
  EXPECT_THROW(to_civil(UtcTime{first - 1.0}), InputError);
  EXPECT_THROW(to_civil(UtcTime{last + 1.0}), InputError);
  EXPECT_THROW(from_civil({32768, 1, 1, 0, 0, 0.0}), InputError);
  EXPECT_THROW(from_civil({2024, 257, 1, 0, 0, 0.0}), InputError);  // no truncation to month 1
}

TEST(UtcTime, FormatsInUtc) {
  EXPECT_EQ(format_utc_time(UtcTime{0.0}), "1970-01-01T00:00:00Z");
  EXPECT_EQ(format_utc_time(UtcTime{-1.0}), "1969-12-31T23:59:59Z");
  EXPECT_EQ(format_utc_time(parse_utc_time("2003-10-17T12:30:30-07:00")), "2003-10-17T19:30:30Z");
  EXPECT_EQ(format_utc_time(UtcTime{0.5}), "1970-01-01T00:00:00.5Z");
  EXPECT_EQ(format_utc_time(UtcTime{-0.25}), "1969-12-31T23:59:59.75Z");
  EXPECT_EQ(format_utc_time(UtcTime{1.0 + 0.123}), "1970-01-01T00:00:01.123Z");
  // Rounding to the millisecond carries into the next day rather than printing 60 seconds.
  EXPECT_EQ(format_utc_time(UtcTime{86399.9999}), "1970-01-02T00:00:00Z");
  EXPECT_EQ(format_utc_time(parse_utc_time("0001-01-01")), "0001-01-01T00:00:00Z");
  EXPECT_EQ(format_utc_time(parse_utc_time("9999-12-31T23:59:59.999")),
            "9999-12-31T23:59:59.999Z");
  EXPECT_THROW(format_utc_time(UtcTime{std::numeric_limits<double>::quiet_NaN()}), InputError);
}

TEST(UtcTime, FormatRoundTripsThroughParse) {
  for (const char* text : {"1900-03-01T00:00:00Z", "2000-02-29T12:34:56Z", "1969-07-20T20:17:40Z",
                           "2024-02-29T23:59:59.5Z", "1583-10-15T01:02:03Z"}) {
    EXPECT_EQ(format_utc_time(parse_utc_time(text)), text);
  }
}

TEST(UtcTime, JulianDay) {
  EXPECT_EQ(julian_day(UtcTime{0.0}), 2440587.5);
  EXPECT_EQ(julian_day(parse_utc_time("2000-01-01T12:00:00Z")), 2451545.0);  // J2000.0
  // SPA paper, table A5.1.
  EXPECT_NEAR(julian_day(parse_utc_time("2003-10-17T12:30:30-07:00")), 2452930.312847, 1e-6);
  // Meeus, Astronomical Algorithms, example 7.a: 1957-10-04.81 = JD 2436116.31.
  EXPECT_NEAR(julian_day(parse_utc_time("1957-10-04T19:26:24Z")), 2436116.31, 1e-9);
  // Proleptic Gregorian 0001-01-01 is JD 1721425.5.
  EXPECT_EQ(julian_day(parse_utc_time("0001-01-01")), 1721425.5);
}

TEST(UtcTime, CivilConversionAgreesDayByDayFromYear1To9999) {
  // Walks the calendar one day at a time with its own month lengths, so every date of
  // years 1..9999 is checked in both directions, including all century leap rules.
  int y = 1, m = 1, d = 1;
  double expected = from_civil({1, 1, 1, 0, 0, 0.0}).unix_seconds;
  ASSERT_EQ(expected, -62135596800.0);
  int days = 0;
  while (y <= 9999) {
    const CivilTime c{y, m, d, 0, 0, 0.0};
    const double t = from_civil(c).unix_seconds;
    ASSERT_EQ(t, expected) << y << "-" << m << "-" << d;
    const CivilTime back = to_civil(UtcTime{t});
    ASSERT_TRUE(back.year == y && back.month == m && back.day == d && back.hour == 0 &&
                back.minute == 0 && back.second == 0.0)
        << y << "-" << m << "-" << d;
    const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    const int month_length[] = {31, leap ? 29 : 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    if (++d > month_length[m - 1]) {
      d = 1;
      if (++m > 12) {
        m = 1;
        ++y;
      }
    }
    expected += 86400.0;
    ++days;
  }
  EXPECT_EQ(days, 3652059);  // days in 9999 Gregorian years
}

TEST(UtcTime, ToCivilSplitsTheTimeOfDay) {
  const CivilTime c = to_civil(parse_utc_time("1955-11-05T06:15:42.25-01:00"));
  EXPECT_EQ(c.year, 1955);
  EXPECT_EQ(c.month, 11);
  EXPECT_EQ(c.day, 5);
  EXPECT_EQ(c.hour, 7);
  EXPECT_EQ(c.minute, 15);
  EXPECT_DOUBLE_EQ(c.second, 42.25);
  // Just before the epoch.
  const CivilTime before = to_civil(UtcTime{-0.5});
  EXPECT_EQ(before.year, 1969);
  EXPECT_EQ(before.day, 31);
  EXPECT_EQ(before.hour, 23);
  EXPECT_EQ(before.minute, 59);
  EXPECT_DOUBLE_EQ(before.second, 59.5);
  EXPECT_EQ(from_civil(c).unix_seconds, unix_of("1955-11-05T07:15:42.25Z"));
  EXPECT_THROW(to_civil(UtcTime{std::numeric_limits<double>::infinity()}), InputError);
}

TEST(UtcTime, FromCivilRejectsFieldsThatDoNotExist) {
  EXPECT_THROW(from_civil({2023, 2, 29, 0, 0, 0.0}), InputError);
  EXPECT_THROW(from_civil({2024, 4, 31, 0, 0, 0.0}), InputError);
  EXPECT_THROW(from_civil({2024, 13, 1, 0, 0, 0.0}), InputError);
  EXPECT_THROW(from_civil({2024, 1, 1, 24, 0, 0.0}), InputError);
  EXPECT_THROW(from_civil({2024, 1, 1, 0, 60, 0.0}), InputError);
  EXPECT_THROW(from_civil({2024, 1, 1, 0, 0, 60.0}), InputError);
  EXPECT_THROW(from_civil({2024, 1, 1, 0, 0, -0.5}), InputError);
  EXPECT_NO_THROW(from_civil({2024, 2, 29, 23, 59, 59.999}));
}

}  // namespace
}  // namespace skyleaf
