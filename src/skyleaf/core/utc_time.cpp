#include "skyleaf/core/utc_time.h"

#include "skyleaf/core/error.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>

namespace skyleaf {
namespace {

constexpr std::int64_t kSecondsPerDay = 86400;
// Julian day of 1970-01-01T00:00:00Z.
constexpr double kUnixEpochJulianDay = 2440587.5;
// |unix_seconds| beyond this (about ±3 million years) would overflow the day arithmetic.
constexpr double kMaxAbsUnixSeconds = 1e14;

constexpr bool is_leap_year(std::int64_t y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

constexpr int days_in_month(std::int64_t y, int m) {
  constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && is_leap_year(y) ? 29 : kDays[m - 1];
}

// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil). Integer
// arithmetic on 400-year eras, so it is exact for every year, including before 1970.
constexpr std::int64_t days_from_civil(std::int64_t y, int m, int d) {
  y -= m <= 2 ? 1 : 0;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const std::int64_t yoe = y - era * 400;                                   // [0, 399]
  const std::int64_t doy = (153 * (m > 2 ? m - 3 : m + 9) + 2) / 5 + d - 1;  // [0, 365]
  const std::int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;           // [0, 146096]
  return era * 146097 + doe - 719468;
}

struct Date {
  std::int64_t year;
  int month, day;
};

// Inverse of days_from_civil (H. Hinnant's civil_from_days).
constexpr Date civil_from_days(std::int64_t z) {
  z += 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const std::int64_t doe = z - era * 146097;                             // [0, 146096]
  const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;  // [0, 399]
  const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);      // [0, 365]
  const std::int64_t mp = (5 * doy + 2) / 153;                           // [0, 11]
  const int d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  const int m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  return {yoe + era * 400 + (m <= 2 ? 1 : 0), m, d};
}

static_assert(days_from_civil(1970, 1, 1) == 0);
static_assert(days_from_civil(2000, 3, 1) == 11017);
static_assert(civil_from_days(-719162).year == 1);  // 0001-01-01

// Floor division, so times before 1970 fall on the right day.
constexpr std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

void require_finite(UtcTime t, const char* what) {
  if (!std::isfinite(t.unix_seconds) || std::fabs(t.unix_seconds) > kMaxAbsUnixSeconds) {
    std::ostringstream os;
    os << what << ": time " << t.unix_seconds << " s since 1970 is not finite or out of range";
    throw InputError(os.str());
  }
}

// A strict left-to-right reader of the ISO 8601 subset the header documents.
class IsoParser {
 public:
  explicit IsoParser(const std::string& text) : text_(text) {}

  UtcTime parse() {
    const int year = number(4, 1, 9999, "a 4-digit year 0001..9999");
    expect('-', "'-' after the year");
    const int month = number(2, 1, 12, "a 2-digit month 01..12");
    expect('-', "'-' after the month");
    const int dim = days_in_month(year, month);
    char what[64];
    std::snprintf(what, sizeof what, "a 2-digit day 01..%d (%04d-%02d has %d days)", dim, year,
                  month, dim);
    const int day = number(2, 1, dim, what);
    std::int64_t seconds = days_from_civil(year, month, day) * kSecondsPerDay;
    double fraction = 0.0;
    if (!at_end()) {
      if (peek() != 'T' && peek() != ' ') {
        fail("'T' or a space before the time, or the end of the text");
      }
      ++pos_;
      seconds += 3600 * number(2, 0, 23, "a 2-digit hour 00..23");
      expect(':', "':' after the hour");
      seconds += 60 * number(2, 0, 59, "a 2-digit minute 00..59");
      const char* next = "':SS', 'Z', a '±HH:MM' offset or the end of the text";
      if (peek() == ':') {
        ++pos_;
        seconds += number(2, 0, 59, "2-digit seconds 00..59");
        next = "'.fff', 'Z', a '±HH:MM' offset or the end of the text";
        if (peek() == '.') {
          ++pos_;
          fraction = decimal_fraction();
          next = "'Z', a '±HH:MM' offset or the end of the text";
        }
      }
      seconds -= utc_offset_seconds(next);
    }
    if (!at_end()) fail("the end of the text");
    return UtcTime{static_cast<double>(seconds) + fraction};
  }

 private:
  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return at_end() ? '\0' : text_[pos_]; }
  static bool is_digit(char c) { return c >= '0' && c <= '9'; }

  [[noreturn]] void fail(const std::string& expected) const {
    std::ostringstream os;
    os << "invalid UTC time \"" << text_ << "\": expected " << expected << " at character "
       << pos_ + 1;
    throw InputError(os.str());
  }

  void expect(char c, const char* what) {
    if (peek() != c) fail(what);
    ++pos_;
  }

  // Exactly `width` digits with a value in [lo, hi]; on failure points at the field's start.
  int number(int width, int lo, int hi, const char* what) {
    const std::size_t start = pos_;
    int value = 0;
    for (int i = 0; i < width; ++i) {
      if (!is_digit(peek())) fail(what);
      value = value * 10 + (text_[pos_++] - '0');
    }
    if (value < lo || value > hi) {
      pos_ = start;
      fail(what);
    }
    return value;
  }

  // 1..9 digits after the decimal point. Digits/10^n with both exact gives the nearest double.
  double decimal_fraction() {
    std::int64_t digits = 0;
    std::int64_t scale = 1;
    while (is_digit(peek())) {
      if (scale == 1000000000) fail("at most 9 fractional-second digits");
      digits = digits * 10 + (text_[pos_++] - '0');
      scale *= 10;
    }
    if (scale == 1) fail("digits after the decimal point");
    return static_cast<double>(digits) / static_cast<double>(scale);
  }

  // `Z`, `±HH:MM`, `±HHMM` or nothing (UTC); the offset is local time minus UTC. `expected`
  // lists what may follow the time read so far, for the error message.
  std::int64_t utc_offset_seconds(const char* expected) {
    if (at_end()) return 0;
    if (peek() == 'Z') {
      ++pos_;
      return 0;
    }
    if (peek() != '+' && peek() != '-') fail(expected);
    const int sign = text_[pos_++] == '-' ? -1 : 1;
    const int hours = number(2, 0, 23, "a 2-digit offset hour 00..23");
    if (peek() == ':') ++pos_;
    const int minutes = number(2, 0, 59, "a 2-digit offset minute 00..59");
    return sign * (3600 * hours + 60 * minutes);
  }

  const std::string& text_;
  std::size_t pos_ = 0;
};

}  // namespace

UtcTime parse_utc_time(const std::string& text) { return IsoParser(text).parse(); }

std::string format_utc_time(UtcTime t) {
  require_finite(t, "format_utc_time");
  // Whole milliseconds in integers, so rounding can never print "60" seconds.
  const auto ms = static_cast<std::int64_t>(std::llround(t.unix_seconds * 1000.0));
  const std::int64_t days = floor_div(ms, kSecondsPerDay * 1000);
  const std::int64_t ms_of_day = ms - days * kSecondsPerDay * 1000;
  const Date date = civil_from_days(days);
  const auto s = static_cast<int>(ms_of_day / 1000);
  const auto milli = static_cast<int>(ms_of_day % 1000);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04lld-%02d-%02dT%02d:%02d:%02d",
                static_cast<long long>(date.year), date.month, date.day, s / 3600, s / 60 % 60,
                s % 60);
  std::string out = buf;
  if (milli != 0) {
    std::snprintf(buf, sizeof buf, ".%03d", milli);
    std::string frac = buf;
    while (frac.back() == '0') frac.pop_back();
    out += frac;
  }
  return out + "Z";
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
  const Date date = civil_from_days(days);
  SKYLEAF_CHECK(s >= 0 && s < kSecondsPerDay);
  return CivilTime{static_cast<int>(date.year), date.month, date.day, s / 3600, s / 60 % 60,
                   s % 60 + (second_of_day - whole)};
}

UtcTime from_civil(const CivilTime& c) {
  const bool date_ok = c.month >= 1 && c.month <= 12 && c.day >= 1 &&
                       c.day <= days_in_month(c.year, c.month);
  const bool time_ok = c.hour >= 0 && c.hour <= 23 && c.minute >= 0 && c.minute <= 59 &&
                       std::isfinite(c.second) && c.second >= 0.0 && c.second < 60.0;
  if (!date_ok || !time_ok) {
    std::ostringstream os;
    os << "invalid civil time " << c.year << "-" << c.month << "-" << c.day << " " << c.hour << ":"
       << c.minute << ":" << c.second
       << ": expected month 1..12, a day that exists in that month, hour 0..23, minute 0..59 and "
          "second in [0, 60)";
    throw InputError(os.str());
  }
  const std::int64_t whole =
      days_from_civil(c.year, c.month, c.day) * kSecondsPerDay + 3600 * c.hour + 60 * c.minute;
  return UtcTime{static_cast<double>(whole) + c.second};
}

}  // namespace skyleaf
