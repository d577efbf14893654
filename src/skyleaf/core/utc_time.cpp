#include "skyleaf/core/utc_time.h"

#include "skyleaf/core/error.h"

#include <date/date.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <regex>
#include <sstream>

namespace skyleaf {
namespace {

using std::chrono::milliseconds;

constexpr std::int64_t kSecondsPerDay = 86400;
// Julian day of 1970-01-01T00:00:00Z.
constexpr double kUnixEpochJulianDay = 2440587.5;

// date::year holds -32767..32767; instants outside those years have no calendar fields.
constexpr double kMinUnixSeconds = static_cast<double>(
    date::sys_seconds{date::sys_days{date::year::min() / 1 / 1}}.time_since_epoch().count());
constexpr double kMaxUnixSeconds = static_cast<double>(
    (date::sys_seconds{date::sys_days{date::year::max() / 12 / 31}} + date::days{1}).time_since_epoch().count() - 1);

int days_in_month(int y, int m) {
  return static_cast<int>(static_cast<unsigned>((date::year{y} / m / date::last).day()));
}

std::int64_t days_from_civil(int y, int m, int d) {
  return date::sys_days{date::year{y} / m / d}.time_since_epoch().count();
}

date::year_month_day civil_from_days(std::int64_t days) {
  return date::year_month_day{date::sys_days{date::days{days}}};
}

void require_finite(UtcTime t, const char* what) {
  if (!(t.unix_seconds >= kMinUnixSeconds && t.unix_seconds <= kMaxUnixSeconds)) {  // NaN fails too
    std::ostringstream os;
    os << what << ": time " << t.unix_seconds << " s since 1970 is not finite or out of range";
    throw InputError(os.str());
  }
}

// The ISO 8601 subset of the header: the shape by a regular expression, the calendar
// (which days exist) by date. Groups: year, month, day, hour, minute, second, fraction,
// offset.
const std::regex kIsoShape(
    R"(^(\d{4})-(\d{2})-(\d{2})(?:[T ](\d{2}):(\d{2})(?::(\d{2})(?:\.(\d{1,9}))?)?(Z|[+-]\d{2}:?\d{2})?)?$)");

[[noreturn]] void invalid(const std::string& text, const std::string& why) {
  throw InputError("invalid UTC time \"" + text + "\": " + why);
}

int field(const std::smatch& m, int group) { return m[group].matched ? std::stoi(m[group].str()) : 0; }

void require_range(const std::string& text, const char* what, int value, int lo, int hi, int digits = 2) {
  if (value < lo || value > hi) {
    char why[96];
    std::snprintf(why, sizeof why, "%s %0*d is outside %0*d..%0*d", what, digits, value, digits, lo, digits, hi);
    invalid(text, why);
  }
}

}  // namespace

IsoTime parse_iso_time(const std::string& text) {
  std::smatch m;
  if (!std::regex_match(text, m, kIsoShape))
    invalid(text, "expected YYYY-MM-DD, YYYY-MM-DDTHH:MM[:SS[.fff]] with an optional Z, ±HH:MM or ±HHMM offset "
                  "(a space may stand for T; at most 9 fractional digits)");
  const int year = field(m, 1), month = field(m, 2), day = field(m, 3);
  require_range(text, "year", year, 1, 9999, 4);
  require_range(text, "month", month, 1, 12);
  const date::year_month_day ymd{date::year{year} / month / day};
  if (!ymd.ok()) {
    const int dim = days_in_month(year, month);
    char why[96];
    std::snprintf(why, sizeof why, "day %02d does not exist (%04d-%02d has %d days)", day, year, month, dim);
    invalid(text, why);
  }
  require_range(text, "hour", field(m, 4), 0, 23);
  require_range(text, "minute", field(m, 5), 0, 59);
  require_range(text, "second", field(m, 6), 0, 59);
  std::int64_t seconds = date::sys_days{ymd}.time_since_epoch().count() * kSecondsPerDay + 3600 * field(m, 4) +
                         60 * field(m, 5) + field(m, 6);
  // Digits/10^n with both exact gives the nearest double.
  double fraction = 0.0;
  if (m[7].matched) {
    const std::string digits = m[7].str();
    fraction = static_cast<double>(std::stoll(digits)) / std::pow(10.0, static_cast<double>(digits.size()));
  }
  IsoTime out;
  if (m[8].matched) {
    out.has_offset = true;
    const std::string offset = m[8].str();
    if (offset != "Z") {
      const int hours = std::stoi(offset.substr(1, 2));
      const int minutes = std::stoi(offset.substr(offset.size() - 2));
      require_range(text, "offset hour", hours, 0, 23);
      require_range(text, "offset minute", minutes, 0, 59);
      seconds -= (offset[0] == '-' ? -1 : 1) * (3600 * hours + 60 * minutes);
    }
  }
  out.time = UtcTime{static_cast<double>(seconds) + fraction};
  return out;
}
UtcTime parse_utc_time(const std::string& text) { return parse_iso_time(text).time; }

std::string format_utc_time(UtcTime t) {
  require_finite(t, "format_utc_time");
  // Whole milliseconds in integers, so rounding can never print "60" seconds.
  const date::sys_time<milliseconds> ms{milliseconds{std::llround(t.unix_seconds * 1000.0)}};
  if (ms.time_since_epoch().count() % 1000 == 0) return date::format("%FT%TZ", date::floor<std::chrono::seconds>(ms));
  std::string out = date::format("%FT%T", ms);  // "….SS.mmm"
  while (out.back() == '0') out.pop_back();
  return out + "Z";
}

int day_of_year(UtcTime t) {
  const CivilTime c = to_civil(t);
  const UtcTime jan1 = from_civil({c.year, 1, 1, 0, 0, 0.0});
  return 1 + static_cast<int>(std::floor((t.unix_seconds - jan1.unix_seconds) / 86400.0));
}

double julian_day(UtcTime t) {
  return t.unix_seconds / static_cast<double>(kSecondsPerDay) + kUnixEpochJulianDay;
}

CivilTime to_civil(UtcTime t) {
  require_finite(t, "to_civil");
  auto days = static_cast<std::int64_t>(std::floor(t.unix_seconds / kSecondsPerDay));
  double second_of_day = t.unix_seconds - static_cast<double>(days * kSecondsPerDay);
  // Rounding in the division can leave the remainder a hair outside [0, 86400).
  if (second_of_day >= kSecondsPerDay) {
    second_of_day -= kSecondsPerDay;
    ++days;
  } else if (second_of_day < 0.0) {
    second_of_day += kSecondsPerDay;
    --days;
  }
  const double whole = std::floor(second_of_day);
  const auto s = static_cast<int>(whole);
  const date::year_month_day ymd = civil_from_days(days);
  SKYLEAF_CHECK(s >= 0 && s < kSecondsPerDay);
  return CivilTime{static_cast<int>(ymd.year()), static_cast<int>(static_cast<unsigned>(ymd.month())),
                   static_cast<int>(static_cast<unsigned>(ymd.day())), s / 3600, s / 60 % 60,
                   s % 60 + (second_of_day - whole)};
}

UtcTime from_civil(const CivilTime& c) {
  // Range checks before any date type: date::year and date::month silently truncate.
  const bool date_ok = c.year >= static_cast<int>(date::year::min()) &&
                       c.year <= static_cast<int>(date::year::max()) && c.month >= 1 &&
                       c.month <= 12 && c.day >= 1 && c.day <= days_in_month(c.year, c.month);
  const bool time_ok = c.hour >= 0 && c.hour <= 23 && c.minute >= 0 && c.minute <= 59 &&
                       std::isfinite(c.second) && c.second >= 0.0 && c.second < 60.0;
  if (!date_ok || !time_ok) {
    std::ostringstream os;
    os << "invalid civil time " << c.year << "-" << c.month << "-" << c.day << " " << c.hour << ":"
       << c.minute << ":" << c.second
       << ": expected year -32767..32767, month 1..12, a day that exists in that month, hour 0..23, minute 0..59 and "
          "second in [0, 60)";
    throw InputError(os.str());
  }
  const std::int64_t whole =
      days_from_civil(c.year, c.month, c.day) * kSecondsPerDay + 3600 * c.hour + 60 * c.minute;
  return UtcTime{static_cast<double>(whole) + c.second};
}

}  // namespace skyleaf
