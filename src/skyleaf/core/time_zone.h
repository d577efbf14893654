#pragma once
/// IANA time zones ("Europe/Amsterdam"): local wall-clock times to UTC and the UTC offset
/// of a zone at an instant, from the system's tz database (/usr/share/zoneinfo, Debian
/// package tzdata) through Howard Hinnant's date/tz; nothing is ever downloaded.
#include "skyleaf/core/utc_time.h"

#include <string>

namespace skyleaf {

/// The instant at which the wall clocks of `zone` show `local` (calendar fields as in
/// from_civil). Throws InputError for an unknown zone, for invalid fields, and for a local
/// time the zone skips (clocks jumping forward) or shows twice (clocks going back): the
/// message says which and gives the offsets, so the caller can write the time with one.
UtcTime zone_local_to_utc(const CivilTime& local, const std::string& zone);

/// ISO 8601 local time without an offset (the forms of parse_utc_time) in `zone`, to UTC.
/// Throws InputError when the text has its own `Z` or offset (it would contradict the
/// zone), and as zone_local_to_utc.
UtcTime parse_zone_local_time(const std::string& text, const std::string& zone);

/// Local time minus UTC in `zone` at `t`, seconds (e.g. 7200 for Amsterdam in summer).
/// Throws InputError for an unknown zone or a non-finite time.
int zone_utc_offset_seconds(const std::string& zone, UtcTime t);

/// `+HH:MM` / `-HH:MM` of an offset in seconds (whole minutes; IANA zones since 1970 have
/// no seconds in their offsets).
std::string format_utc_offset(int offset_seconds);

}  // namespace skyleaf
