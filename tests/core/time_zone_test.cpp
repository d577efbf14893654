// IANA zones through the system tzdata: offsets in both seasons, the two DST transitions of
// Europe/Amsterdam in 2026 (last Sundays of March and October, at 01:00 UTC), unknown names.
#include "skyleaf/core/time_zone.h"

#include "skyleaf/core/error.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace skyleaf {
namespace {

double utc_of(const std::string& local, const std::string& zone) {
  return parse_zone_local_time(local, zone).unix_seconds;
}

std::string local_error(const std::string& local, const std::string& zone) {
  try {
    parse_zone_local_time(local, zone);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TimeZone, LocalTimesInBothSeasons) {
  EXPECT_EQ(utc_of("2026-06-21T12:00", "Europe/Amsterdam"), parse_utc_time("2026-06-21T10:00Z").unix_seconds);
  EXPECT_EQ(utc_of("2026-01-15T12:00", "Europe/Amsterdam"), parse_utc_time("2026-01-15T11:00Z").unix_seconds);
  EXPECT_EQ(utc_of("2026-06-21 07:30:15.5", "America/New_York"),
            parse_utc_time("2026-06-21T11:30:15.5Z").unix_seconds);
  EXPECT_EQ(utc_of("2026-06-21T12:00", "Asia/Kolkata"), parse_utc_time("2026-06-21T06:30Z").unix_seconds);
  EXPECT_EQ(utc_of("2026-06-21T12:00", "UTC"), parse_utc_time("2026-06-21T12:00Z").unix_seconds);
  EXPECT_EQ(utc_of("2026-06-21", "Australia/Sydney"), parse_utc_time("2026-06-20T14:00Z").unix_seconds);
}

TEST(TimeZone, CivilFieldsAndTheirOffset) {
  const UtcTime t = zone_local_to_utc({2026, 3, 29, 3, 0, 0.0}, "Europe/Amsterdam");
  EXPECT_EQ(format_utc_time(t), "2026-03-29T01:00:00Z");
  EXPECT_EQ(zone_utc_offset_seconds("Europe/Amsterdam", t), 7200);
  EXPECT_EQ(zone_utc_offset_seconds("Europe/Amsterdam", UtcTime{t.unix_seconds - 1.0}), 3600);
  EXPECT_EQ(zone_utc_offset_seconds("America/St_Johns", parse_utc_time("2026-01-01")), -(3 * 3600 + 1800));
  EXPECT_THROW(zone_local_to_utc({2026, 2, 29, 12, 0, 0.0}, "Europe/Amsterdam"), InputError);
  EXPECT_THROW(zone_utc_offset_seconds("Europe/Amsterdam", UtcTime{std::numeric_limits<double>::infinity()}), InputError);
}

TEST(TimeZone, SkippedLocalTimeIsAnError) {
  // 2026-03-29: Amsterdam's clocks jump from 02:00 to 03:00; 02:30 never shows.
  const std::string message = local_error("2026-03-29T02:30", "Europe/Amsterdam");
  EXPECT_NE(message.find("2026-03-29T02:30:00 does not exist in Europe/Amsterdam"), std::string::npos) << message;
  EXPECT_NE(message.find("jump from 2026-03-29T02:00:00 (+01:00) to 2026-03-29T03:00:00 (+02:00)"),
            std::string::npos)
      << message;
  EXPECT_EQ(utc_of("2026-03-29T01:59:59", "Europe/Amsterdam"), parse_utc_time("2026-03-29T00:59:59Z").unix_seconds);
}

TEST(TimeZone, RepeatedLocalTimeIsAnErrorNamingBothOffsets) {
  // 2026-10-25: the clocks go back from 03:00 to 02:00; 02:30 shows twice.
  const std::string message = local_error("2026-10-25T02:30", "Europe/Amsterdam");
  EXPECT_NE(message.find("happens twice in Europe/Amsterdam, at +02:00 (CEST) and at +01:00 (CET)"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("e.g. 2026-10-25T02:30:00+02:00"), std::string::npos) << message;
  // The suggested text is accepted, as UTC with its offset.
  EXPECT_EQ(parse_utc_time("2026-10-25T02:30:00+02:00").unix_seconds, parse_utc_time("2026-10-25T00:30Z").unix_seconds);
  EXPECT_EQ(utc_of("2026-10-25T03:00", "Europe/Amsterdam"), parse_utc_time("2026-10-25T02:00Z").unix_seconds);
}

TEST(TimeZone, UnknownZoneIsNamed) {
  const std::string message = local_error("2026-06-21T12:00", "Europe/Atlantis");
  EXPECT_NE(message.find("unknown time zone \"Europe/Atlantis\""), std::string::npos) << message;
  EXPECT_THROW(zone_utc_offset_seconds("", UtcTime{0.0}), InputError);
}

TEST(TimeZone, TextWithItsOwnOffsetIsRefused) {
  for (const char* text : {"2026-06-21T12:00Z", "2026-06-21T12:00+02:00"}) {
    const std::string message = local_error(text, "Europe/Amsterdam");
    EXPECT_NE(message.find("has its own UTC offset"), std::string::npos) << message;
  }
  // Malformed text keeps the parser's message.
  EXPECT_NE(local_error("2026-13-01", "Europe/Amsterdam").find("month 13 is outside 01..12"), std::string::npos);
}

TEST(TimeZone, FormatsOffsets) {
  EXPECT_EQ(format_utc_offset(0), "+00:00");
  EXPECT_EQ(format_utc_offset(7200), "+02:00");
  EXPECT_EQ(format_utc_offset(-(3 * 3600 + 1800)), "-03:30");
  EXPECT_EQ(format_utc_offset(5 * 3600 + 45 * 60), "+05:45");
}

}  // namespace
}  // namespace skyleaf
