#pragma once
/// UTC instants: parsing ISO 8601 text and converting to Julian days. The calendar
/// (which days exist, day counts, formatting) is Howard Hinnant's date library, kept out
/// of this header; the text's shape is checked by one regular expression.
#include <string>

namespace skyleaf {

/// A UTC instant as seconds since 1970-01-01T00:00:00Z on the proleptic Gregorian
/// calendar (leap seconds ignored, as in civil timekeeping and SPA's input).
struct UtcTime {
  double unix_seconds = 0.0;
};

/// Parses ISO 8601: `YYYY-MM-DD`, `YYYY-MM-DDTHH:MM[:SS[.fff]]` with an optional `Z`
/// or `±HH:MM` / `±HHMM` offset (no offset means UTC); a space may stand for `T`.
/// Years 1..9999. Throws InputError naming the text and the field that is wrong (or
/// the accepted forms, when the shape is not one of them).
UtcTime parse_utc_time(const std::string& text);

/// What the ISO 8601 text said: the instant, and whether it carried `Z` or an offset (when
/// not, `time` holds the wall-clock fields read as UTC, for a caller that knows the zone).
struct IsoTime {
  UtcTime time;
  bool has_offset = false;
};
/// parse_utc_time, also telling whether the text gave its offset.
IsoTime parse_iso_time(const std::string& text);

/// ISO 8601 in UTC: `YYYY-MM-DDTHH:MM:SSZ` (fractional seconds when not whole, rounded to the
/// millisecond, trailing zeros dropped). Throws InputError for a non-finite time or one
/// outside the years -32767..32767.
std::string format_utc_time(UtcTime t);

/// Day of the year (1 = January 1st, UTC) of an instant.
int day_of_year(UtcTime t);

/// Julian day (UT) of an instant.
double julian_day(UtcTime t);

/// Calendar fields of an instant (UTC).
struct CivilTime {
  int year, month, day, hour, minute;
  double second;
};
/// Calendar fields (UTC, proleptic Gregorian) of an instant. Throws InputError for a
/// non-finite time or one outside the years -32767..32767.
CivilTime to_civil(UtcTime t);
/// The instant of calendar fields (UTC). Throws InputError for a month, day, hour, minute or
/// second that does not exist (e.g. April 31, Feb 29 of a common year, second >= 60).
UtcTime from_civil(const CivilTime& c);

}  // namespace skyleaf
