#include "skyleaf/core/utc_time.h"

#include "skyleaf/core/error.h"

#include <date/date.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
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

// A strict left-to-right reader of the ISO 8601 subset the header documents.
class IsoParser {
 public:
  explicit IsoParser(const std::string& text) : text_(text) {}

  IsoTime parse() {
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
    return IsoTime{UtcTime{static_cast<double>(seconds) + fraction}, has_offset_};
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
    has_offset_ = true;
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
  bool has_offset_ = false;
};

}  // namespace

IsoTime parse_iso_time(const std::string& text) { return IsoParser(text).parse(); }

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
