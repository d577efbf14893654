#include "skyleaf/core/time_zone.h"

#include "skyleaf/core/error.h"

#include <date/tz.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace skyleaf {
namespace {

using std::chrono::seconds;

// Debian's date-tz is built with USE_OS_TZDB: it reads the compiled zone files of the
// tzdata package and has no download code. A missing database is the machine's fault, not
// the input's, hence IoError.
const date::tzdb& database() {
  try {
    return date::get_tzdb();
  } catch (const std::exception& e) {
    throw IoError(std::string("cannot read the IANA time zone database (/usr/share/zoneinfo, "
                              "Debian package tzdata): ") + e.what());
  }
}

const date::time_zone& locate(const std::string& zone) {
  (void)database();  // first, so that a missing database is not reported as an unknown name
  try {
    // The free function: Debian's libdate-tz exports it but not tzdb::locate_zone.
    return *date::locate_zone(zone);
  } catch (const std::runtime_error&) {
    throw InputError("unknown time zone \"" + zone +
                     "\": expected an IANA name such as Europe/Amsterdam, America/New_York or UTC");
  }
}

// The wall-clock text of a local time, as the user would write it.
std::string local_text(double wall_seconds) {
  std::string text = format_utc_time(UtcTime{wall_seconds});
  text.pop_back();  // the 'Z': this is no UTC time
  return text;
}

// `wall`: the local wall clock's fields read as UTC, seconds since 1970.
UtcTime wall_clock_to_utc(double wall, const std::string& zone) {
  const date::time_zone& z = locate(zone);
  const double whole = std::floor(wall);
  const date::local_seconds at{seconds{static_cast<long long>(whole)}};
  const date::local_info info = z.get_info(at);
  const auto offset = [](const date::sys_info& i) { return static_cast<int>(i.offset.count()); };
  switch (info.result) {
    case date::local_info::unique:
      return UtcTime{wall - offset(info.first)};
    case date::local_info::nonexistent: {
      const double jump = static_cast<double>(info.first.end.time_since_epoch().count());
      throw InputError("local time " + local_text(wall) + " does not exist in " + zone +
                       ": the clocks jump from " + local_text(jump + offset(info.first)) + " (" +
                       format_utc_offset(offset(info.first)) + ") to " +
                       local_text(jump + offset(info.second)) + " (" + format_utc_offset(offset(info.second)) + ")");
    }
    case date::local_info::ambiguous:
      throw InputError("local time " + local_text(wall) + " happens twice in " + zone + ", at " +
                       format_utc_offset(offset(info.first)) + " (" + info.first.abbrev + ") and at " +
                       format_utc_offset(offset(info.second)) + " (" + info.second.abbrev +
                       "): write it with its offset instead of the zone, e.g. " + local_text(wall) +
                       format_utc_offset(offset(info.first)));
  }
  SKYLEAF_CHECK_MSG(false, "unknown date::local_info result " << info.result);
}

}  // namespace

std::string format_utc_offset(int offset_seconds) {
  const int minutes = std::abs(offset_seconds) / 60;
  char buf[16];
  std::snprintf(buf, sizeof buf, "%c%02d:%02d", offset_seconds < 0 ? '-' : '+', minutes / 60, minutes % 60);
  return buf;
}

UtcTime zone_local_to_utc(const CivilTime& local, const std::string& zone) {
  return wall_clock_to_utc(from_civil(local).unix_seconds, zone);
}

UtcTime parse_zone_local_time(const std::string& text, const std::string& zone) {
  const IsoTime iso = parse_iso_time(text);
  if (iso.has_offset)
    throw InputError("time \"" + text + "\" has its own UTC offset or 'Z'; it cannot also be local time in " +
                     zone + " (give one or the other)");
  return wall_clock_to_utc(iso.time.unix_seconds, zone);
}

int zone_utc_offset_seconds(const std::string& zone, UtcTime t) {
  const date::time_zone& z = locate(zone);
  // to_civil checks that the time is finite and has calendar fields.
  (void)to_civil(t);
  const date::sys_seconds at{seconds{static_cast<long long>(std::floor(t.unix_seconds))}};
  return static_cast<int>(z.get_info(at).offset.count());
}

}  // namespace skyleaf
