#include "skyleaf/weather/epw_reader.h"

#include "skyleaf/core/error.h"
#include "skyleaf/core/number_text.h"
#include "skyleaf/core/text_file.h"
#include "skyleaf/core/utf8_text.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>
#include <tuple>
#include <vector>

namespace skyleaf {

namespace {

// EPW is comma-separated without quoting (comments may hold stray quotes), so lines
// are split on every comma rather than read as RFC 4180 CSV.
struct Line {
  std::size_t number = 0;
  std::vector<std::string_view> fields;
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<Line> split_lines(const std::string& text) {
  std::vector<Line> lines;
  std::size_t number = 0, at = 0;
  std::string_view all(text);
  if (all.substr(0, 3) == "\xEF\xBB\xBF") at = 3;
  while (at < all.size()) {
    std::size_t end = all.find('\n', at);
    if (end == std::string_view::npos) end = all.size();
    ++number;
    const std::string_view line = all.substr(at, end - at);
    at = end + 1;
    if (trim(line).empty()) continue;
    Line l;
    l.number = number;
    std::size_t from = 0;
    while (true) {
      const std::size_t comma = line.find(',', from);
      l.fields.push_back(trim(line.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from)));
      if (comma == std::string_view::npos) break;
      from = comma + 1;
    }
    lines.push_back(std::move(l));
  }
  return lines;
}

std::string shortest(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

class Reader {
 public:
  Reader(std::string name, const EpwOptions& options) : name_(std::move(name)), options_(options) {}

  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw InputError(name_ + ":" + std::to_string(line) + ": " + what);
  }

  double number(const Line& l, std::size_t field, const char* what, double lo, double hi) const {
    double v = 0.0;
    const std::string text(l.fields.at(field));
    if (!parse_double(text, v) || !std::isfinite(v))
      fail(l.number, std::string(what) + " (field " + std::to_string(field + 1) + "): expected a number, got '" + text + "'");
    if (v < lo || v > hi)
      fail(l.number, std::string(what) + " (field " + std::to_string(field + 1) + ") = " + text + ": expected " +
                         shortest(lo) + " … " + shortest(hi));
    return v;
  }

  int integer(const Line& l, std::size_t field, const char* what, int lo, int hi) const {
    int64_t v = 0;
    const std::string text(l.fields.at(field));
    if (!parse_int(text, v) || v < lo || v > hi)
      fail(l.number, std::string(what) + " (field " + std::to_string(field + 1) + "): expected a whole number " +
                         std::to_string(lo) + " … " + std::to_string(hi) + ", got '" + text + "'");
    return static_cast<int>(v);
  }

  void location(const Line& l, WeatherSeries& w) const {
    if (l.fields.empty() || l.fields[0] != "LOCATION")
      fail(l.number, "expected the EPW header 'LOCATION,city,state,country,source,WMO,latitude,longitude,time zone,elevation'");
    if (l.fields.size() < 10) fail(l.number, "LOCATION has " + std::to_string(l.fields.size()) + " fields, expected 10");
    w.station = std::string(l.fields[1]) + ", " + std::string(l.fields[2]) + ", " + std::string(l.fields[3]) +
                " (WMO " + std::string(l.fields[5]) + ")";
    check_utf8(w.station, name_ + ":" + std::to_string(l.number), "the LOCATION station name");
    w.site.latitude_deg = number(l, 6, "LOCATION latitude", -90.0, 90.0);
    w.site.longitude_deg = number(l, 7, "LOCATION longitude", -180.0, 180.0);
    w.utc_offset_hours = number(l, 8, "LOCATION time zone (hours from UTC)", -12.0, 14.0);
    w.site.elevation_m = number(l, 9, "LOCATION elevation (m)", -1000.0, 9000.0);
  }

  // DATA PERIODS,1,records per hour,name,start weekday,start M/D[/Y],end M/D[/Y]
  struct Period {
    int start_month = 1, start_day = 1, end_month = 12, end_day = 31;
    std::size_t line = 0;
  };

  std::pair<int, int> month_day(const Line& l, std::size_t field) const {
    const std::string text(l.fields.at(field));
    const std::size_t slash = text.find('/');
    int64_t m = 0, d = 0;
    const std::size_t second = slash == std::string::npos ? std::string::npos : text.find('/', slash + 1);
    if (slash == std::string::npos || !parse_int(trim(std::string_view(text).substr(0, slash)), m) ||
        !parse_int(trim(std::string_view(text).substr(slash + 1, second == std::string::npos ? std::string::npos
                                                                                                : second - slash - 1)),
                   d) ||
        m < 1 || m > 12 || d < 1 || d > 31)
      fail(l.number, "DATA PERIODS date (field " + std::to_string(field + 1) + "): expected M/D, got '" + text + "'");
    return {static_cast<int>(m), static_cast<int>(d)};
  }

  Period data_periods(const Line& l) const {
    if (l.fields.size() < 7) fail(l.number, "DATA PERIODS has " + std::to_string(l.fields.size()) + " fields, expected 7");
    if (integer(l, 1, "DATA PERIODS count", 1, 1000) != 1)
      fail(l.number, "DATA PERIODS: only files of one data period are read, this one declares " + std::string(l.fields[1]));
    const int per_hour = integer(l, 2, "DATA PERIODS records per hour", 1, 60);
    if (per_hour != 1)
      fail(l.number, "DATA PERIODS: " + std::to_string(per_hour) +
                         " records per hour; only hourly EPW files (1 per hour) are read");
    Period p;
    p.line = l.number;
    std::tie(p.start_month, p.start_day) = month_day(l, 5);
    std::tie(p.end_month, p.end_day) = month_day(l, 6);
    return p;
  }

  // A missing irradiance is 9999 (or more) in EPW.
  std::optional<double> irradiance(const Line& l, std::size_t field, const char* what) const {
    const double v = number(l, field, what, -1e9, 1e9);
    if (v >= 9999.0) return std::nullopt;
    if (v < 0.0) fail(l.number, std::string(what) + " (field " + std::to_string(field + 1) + ") = " +
                                    std::string(l.fields[field]) + ": expected ≥ 0 Wh m-2");
    if (v > kMaxIrradianceWm2)
      fail(l.number, std::string(what) + " (field " + std::to_string(field + 1) + ") = " + std::string(l.fields[field]) +
                         ": expected at most 2000 Wh m-2 in an hour, or 9999 for missing");
    return v;
  }

  std::optional<double> optional_number(const Line& l, std::size_t field, double missing_from) const {
    double v = 0.0;
    if (!parse_double(l.fields[field], v) || !std::isfinite(v) || v >= missing_from) return std::nullopt;
    return v;
  }

  WeatherSeries parse(const std::string& text) {
    const std::vector<Line> lines = split_lines(text);
    if (lines.empty()) throw InputError(name_ + ": empty file, expected an EPW weather file");
    WeatherSeries w;
    w.source = name_;
    location(lines[0], w);
    std::size_t first_data = 0;
    Period period;
    for (std::size_t i = 1; i < lines.size() && first_data == 0; ++i)
      if (!lines[i].fields.empty() && lines[i].fields[0] == "DATA PERIODS") {
        period = data_periods(lines[i]);
        first_data = i + 1;
      }
    if (first_data == 0) fail(lines.back().number, "no DATA PERIODS header line before the data");
    if (first_data >= lines.size()) fail(period.line, "DATA PERIODS is followed by no data rows");

    int prev_year = 0, prev_month = 0, prev_day = 0, prev_hour = 0;
    std::size_t prev_line = 0;
    for (std::size_t i = first_data; i < lines.size(); ++i) {
      const Line& l = lines[i];
      if (l.fields.size() != 35)
        fail(l.number, "a data row has " + std::to_string(l.fields.size()) + " fields, expected 35");
      const int year = integer(l, 0, "year", 1, 9999);
      const int month = integer(l, 1, "month", 1, 12);
      const int day = integer(l, 2, "day", 1, 31);
      const int hour = integer(l, 3, "hour", 1, 24);
      integer(l, 4, "minute", 0, 60);
      UtcTime day_start;
      try {
        day_start = from_civil(CivilTime{year, month, day, 0, 0, 0.0});
      } catch (const InputError&) {
        fail(l.number, "date " + std::to_string(year) + "-" + std::to_string(month) + "-" + std::to_string(day) +
                           " does not exist");
      }
      if (prev_line == 0) {
        if (month != period.start_month || day != period.start_day || hour != 1)
          fail(l.number, "the first row is " + std::to_string(month) + "/" + std::to_string(day) + " hour " +
                             std::to_string(hour) + ", but DATA PERIODS (line " + std::to_string(period.line) +
                             ") starts at " + std::to_string(period.start_month) + "/" +
                             std::to_string(period.start_day) + " hour 1");
      } else {
        expect_next(l, prev_year, prev_month, prev_day, prev_hour, prev_line, month, day, hour);
      }
      prev_year = year, prev_month = month, prev_day = day, prev_hour = hour, prev_line = l.number;

      const auto ghi = irradiance(l, 13, "global horizontal irradiance");
      const auto dni = irradiance(l, 14, "direct normal irradiance");
      const auto dhi = irradiance(l, 15, "diffuse horizontal irradiance");
      if (!ghi || !dni || !dhi) {
        if (!options_.skip_missing)
          fail(l.number, std::string("missing ") + (!ghi ? "global horizontal" : !dni ? "direct normal" : "diffuse horizontal") +
                             " irradiance (9999); use --skip-missing to leave such hours out");
        if (w.repairs.skipped_missing++ == 0) w.repairs.first_skipped_line = l.number;
        continue;
      }
      if (*dhi > *ghi)
        fail(l.number, "diffuse horizontal irradiance " + std::string(l.fields[15]) + " exceeds global horizontal " +
                           std::string(l.fields[13]) + " Wh m-2");
      WeatherStep s;
      s.start = UtcTime{day_start.unix_seconds + (hour - 1 - w.utc_offset_hours) * 3600.0};
      s.end = UtcTime{s.start.unix_seconds + 3600.0};
      s.ghi_w_m2 = *ghi;
      s.dni_w_m2 = *dni;
      s.dhi_w_m2 = *dhi;
      s.dry_bulb_c = optional_number(l, 6, 99.9);
      if (const auto pa = optional_number(l, 9, 999999.0)) s.pressure_mbar = *pa / 100.0;
      s.line = l.number;
      w.steps.push_back(s);
    }
    if (prev_month != period.end_month || prev_day != period.end_day || prev_hour != 24)
      fail(prev_line, "the file ends at " + std::to_string(prev_month) + "/" + std::to_string(prev_day) + " hour " +
                          std::to_string(prev_hour) + ", but DATA PERIODS (line " + std::to_string(period.line) +
                          ") declares data to " + std::to_string(period.end_month) + "/" +
                          std::to_string(period.end_day) + " hour 24: truncated or mislabelled");
    return w;
  }

 private:
  // Rows follow hour by hour; the year may change between rows (a typical-year file
  // takes each month from another year), the calendar day may not skip or repeat.
  void expect_next(const Line& l, int year, int month, int day, int hour, std::size_t prev_line, int got_month,
                   int got_day, int got_hour) const {
    int m = month, d = day, h = hour + 1;
    if (h > 24) {
      h = 1;
      const UtcTime next = UtcTime{from_civil(CivilTime{year, month, day, 0, 0, 0.0}).unix_seconds + 86400.0};
      const CivilTime c = to_civil(next);
      m = c.month, d = c.day;
    }
    if (got_month == m && got_day == d && got_hour == h) return;
    // Feb 29 of a leap year may be left out of a typical year: the hour after Feb 28
    // hour 24 is then Mar 1 hour 1.
    if (m == 2 && d == 29 && got_month == 3 && got_day == 1 && got_hour == 1) return;
    fail(l.number, "rows out of order or with a gap: after " + std::to_string(month) + "/" + std::to_string(day) +
                       " hour " + std::to_string(hour) + " (line " + std::to_string(prev_line) + ") expected " +
                       std::to_string(m) + "/" + std::to_string(d) + " hour " + std::to_string(h) + ", got " +
                       std::to_string(got_month) + "/" + std::to_string(got_day) + " hour " + std::to_string(got_hour));
  }

  std::string name_;
  EpwOptions options_;
};

}  // namespace

WeatherSeries parse_epw(const std::string& text, const std::string& name, const EpwOptions& options) {
  return Reader(name, options).parse(text);
}

WeatherSeries read_epw(const std::string& path, const EpwOptions& options) {
  return parse_epw(read_text_file(path, "the weather file"), path, options);
}

}  // namespace skyleaf
