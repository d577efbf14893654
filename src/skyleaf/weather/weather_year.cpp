#include "skyleaf/weather/weather_year.h"

#include "skyleaf/core/error.h"

#include <string>

namespace skyleaf {

void place_in_year(WeatherSeries& w, int year) {
  if (year < 1 || year > 9999) throw InputError("--year " + std::to_string(year) + ": expected a year in 1 … 9999");
  const double offset_s = w.utc_offset_hours * 3600.0;
  for (WeatherStep& s : w.steps) {
    CivilTime c = to_civil(UtcTime{s.start.unix_seconds + offset_s});
    if (c.month == 2 && c.day == 29 && !(year % 4 == 0 && (year % 100 != 0 || year % 400 == 0)))
      throw InputError(w.source + ":" + std::to_string(s.line) + ": February 29 has no place in --year " +
                       std::to_string(year) + ", a common year: pick a leap year or leave --year out");
    c.year = year;
    const double length = s.end.unix_seconds - s.start.unix_seconds;
    s.start = UtcTime{from_civil(c).unix_seconds - offset_s};
    s.end = UtcTime{s.start.unix_seconds + length};
  }
  for (std::size_t i = 1; i < w.steps.size(); ++i)
    if (w.steps[i].start.unix_seconds < w.steps[i - 1].end.unix_seconds - 1e-6)
      throw InputError(w.source + ":" + std::to_string(w.steps[i].line) + ": in --year " + std::to_string(year) +
                       " this step starts before the one on line " + std::to_string(w.steps[i - 1].line) +
                       " ends: the file's rows are not in calendar order within a year");
}

bool in_time_order(const WeatherSeries& w) {
  for (std::size_t i = 1; i < w.steps.size(); ++i)
    if (w.steps[i].start.unix_seconds < w.steps[i - 1].end.unix_seconds - 1e-6) return false;
  return true;
}

}  // namespace skyleaf
