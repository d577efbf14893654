#include "skyleaf/weather/csv_weather.h"

#include "skyleaf/core/csv_reader.h"
#include "skyleaf/core/error.h"
#include "skyleaf/core/math.h"
#include "skyleaf/core/number_text.h"
#include "skyleaf/core/text_file.h"
#include "skyleaf/core/time_zone.h"
#include "skyleaf/sky/clear_sky.h"
#include "skyleaf/weather/decomposition.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <utility>

namespace skyleaf {

IntervalLabel parse_interval_label(const std::string& text) {
  if (text == "ending") return IntervalLabel::kEnding;
  if (text == "starting") return IntervalLabel::kStarting;
  if (text == "middle") return IntervalLabel::kMiddle;
  throw InputError("--interval-label '" + text + "': expected ending, starting or middle");
}

namespace {

[[noreturn]] void fail(const std::string& name, std::size_t line, const std::string& what) {
  throw InputError(name + ":" + std::to_string(line) + ": " + what);
}

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

WeatherSeries parse_csv_weather(const std::string& text, const std::string& name, const CsvWeatherOptions& o) {
  const std::vector<CsvRecord> records = parse_csv(text, name, /*skip_comments=*/true);
  if (records.empty()) throw InputError(name + ": empty file, expected a header 'time,ghi,dni,dhi' (any of the three)");
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < records[0].cells.size(); ++i) column[records[0].cells[i].text] = i;
  const std::size_t header_line = records[0].line;
  if (!column.count("time")) fail(name, header_line, "no 'time' column");
  const bool has_ghi = column.count("ghi"), has_dni = column.count("dni"), has_dhi = column.count("dhi");
  if (!has_ghi && !(has_dni && has_dhi))
    fail(name, header_line, "expected 'ghi', or two of 'ghi', 'dni', 'dhi' (DNI or DHI alone cannot be split)");
  if (records.size() < 2) fail(name, header_line, "no data rows");

  const bool has_dew = column.count("dew_point_c") > 0;
  WeatherSeries w;
  w.source = name;
  w.station = name;
  w.site = o.site;
  std::vector<UtcTime> times;
  for (std::size_t r = 1; r < records.size(); ++r) {
    const CsvRecord& rec = records[r];
    if (rec.cells.size() != records[0].cells.size())
      fail(name, rec.line, std::to_string(rec.cells.size()) + " cells, expected " + std::to_string(records[0].cells.size()));
    const std::string& t = rec.cells[column["time"]].text;
    IsoTime parsed;
    try {
      parsed = parse_iso_time(t);
    } catch (const InputError& e) {
      fail(name, rec.line, e.what());
    }
    if (!parsed.has_offset) {
      if (o.time_zone.empty())
        fail(name, rec.line, "time '" + t + "' has no UTC offset: give it one (Z, +02:00) or name the zone with --tz");
      parsed.time = parse_zone_local_time(t, o.time_zone);
    }
    times.push_back(parsed.time);
  }
  double interval = o.interval_s.value_or(times.size() > 1 ? times[1].unix_seconds - times[0].unix_seconds : 3600.0);
  if (!(interval > 0.0) || interval > 31.0 * 86400.0)
    fail(name, records[1].line, "rows " + number_text(interval) + " s apart: expected a positive interval of at most 31 days");
  // Rows whose GHI alone DIRINT splits once all rows are read (it needs their neighbours).
  struct Pending {
    std::size_t step;
    DirintStep input;
    double extraterrestrial_w_m2;
  };
  std::vector<Pending> pending;
  const double pressure_pa = pressure_at_elevation_pa(o.site.elevation_m);
  const double begin_offset = o.label == IntervalLabel::kEnding ? -interval : o.label == IntervalLabel::kMiddle ? -0.5 * interval : 0.0;

  for (std::size_t r = 1; r < records.size(); ++r) {
    const CsvRecord& rec = records[r];
    const std::size_t line = rec.line;
    WeatherStep s;
    s.start = UtcTime{times[r - 1].unix_seconds + begin_offset};
    s.end = UtcTime{s.start.unix_seconds + interval};
    s.line = line;
    if (r > 1 && times[r - 1].unix_seconds < times[r - 2].unix_seconds + interval - 1e-6)
      fail(name, line, "time " + rec.cells[column["time"]].text + " is less than one interval (" + number_text(interval) +
                           " s) after the row before: rows must go forward without overlapping");
    const auto value = [&](const char* col) -> std::optional<double> {
      if (!column.count(col)) return std::nullopt;
      const std::string& cell = rec.cells[column[col]].text;
      double v = 0.0;
      if (cell.empty() || cell == "NaN" || cell == "nan") return std::numeric_limits<double>::quiet_NaN();
      if (!parse_double(cell, v) || !std::isfinite(v)) fail(name, line, std::string(col) + ": expected a number, got '" + cell + "'");
      if (v < 0.0) fail(name, line, std::string(col) + " = " + cell + ": expected ≥ 0 W m-2");
      if (v > kMaxIrradianceWm2)
        fail(name, line, std::string(col) + " = " + cell + ": expected at most 2000 W m-2 (a mean over the interval; "
                         "Wh or J per interval instead of W?)");
      return v;
    };
    std::optional<double> ghi = value("ghi"), dni = value("dni"), dhi = value("dhi");
    const bool missing = (ghi && std::isnan(*ghi)) || (dni && std::isnan(*dni)) || (dhi && std::isnan(*dhi));
    if (missing) {
      if (!o.skip_missing) fail(name, line, "a missing irradiance; use --skip-missing to leave such rows out");
      if (w.repairs.skipped_missing++ == 0) w.repairs.first_skipped_line = line;
      continue;
    }
    // The sun at the middle of the interval, and the highest it gets over it.
    const SolarPosition mid = solar_position(w.site, s.sun_at());
    const double cos_z = std::cos(mid.zenith_rad);
    double highest = kPi;
    for (UtcTime at : {s.start, s.sun_at(), s.end}) highest = std::min(highest, solar_position(w.site, at).zenith_rad);
    const double total = ghi ? *ghi : *dhi + *dni * std::max(0.0, cos_z);
    const double extraterrestrial = extraterrestrial_irradiance_w_m2(day_of_year(s.sun_at()));
    if (total > 0.0 && highest > deg_to_rad(96.0))
      fail(name, line, "GHI " + number_text(total) + " W m-2 while the sun stays more than 6 degrees below the horizon "
                           "(zenith " + number_text(rad_to_deg(highest)) + "): a wrong time zone or interval label?");
    if (ghi && dni && dhi) {
      s.ghi_w_m2 = *ghi, s.dni_w_m2 = *dni, s.dhi_w_m2 = *dhi;
    } else if (ghi && dhi) {
      s.ghi_w_m2 = *ghi, s.dhi_w_m2 = *dhi;
      s.dni_w_m2 = cos_z > 0.01 ? std::max(0.0, (*ghi - *dhi) / cos_z) : 0.0;
      if (s.dni_w_m2 > extraterrestrial)
        fail(name, line, "GHI − DHI = " + number_text(*ghi - *dhi) + " W m-2 with the sun at zenith " +
                             number_text(rad_to_deg(mid.zenith_rad)) + " degrees would need DNI " + number_text(s.dni_w_m2) +
                             ", above the extraterrestrial " + number_text(extraterrestrial) + ": a wrong time or column?");
      ++w.repairs.closed_dni;
    } else if (ghi && dni) {
      s.ghi_w_m2 = *ghi, s.dni_w_m2 = *dni;
      s.dhi_w_m2 = *ghi - *dni * std::max(0.0, cos_z);
      if (s.dhi_w_m2 < 0.0)
        fail(name, line, "DNI " + number_text(*dni) + " × cos z exceeds GHI " + number_text(*ghi) + ": no diffuse left");
      ++w.repairs.closed_dhi;
    } else if (dni && dhi) {
      s.dni_w_m2 = *dni, s.dhi_w_m2 = *dhi;
      s.ghi_w_m2 = *dhi + *dni * std::max(0.0, cos_z);
      ++w.repairs.closed_ghi;
    } else if (o.decomposition == DecompositionModel::kDirint) {
      s.ghi_w_m2 = *ghi, s.dni_w_m2 = 0.0, s.dhi_w_m2 = *ghi;  // split below
      DirintStep in{*ghi, mid.zenith_rad, day_of_year(s.sun_at()), pressure_pa, std::nullopt};
      if (has_dew) {
        const std::string& cell = rec.cells[column["dew_point_c"]].text;
        double dew = 0.0;
        if (!cell.empty() && (!parse_double(cell, dew) || !(dew > -100.0 && dew < 60.0)))
          fail(name, line, "dew_point_c: expected a temperature in (-100, 60) degrees C or nothing, got '" + cell + "'");
        if (!cell.empty()) in.dew_point_c = dew;
      }
      pending.push_back({w.steps.size(), in, extraterrestrial});
      ++w.repairs.decomposed_dirint;
    } else {
      const Decomposition d = erbs_decomposition(*ghi, mid.zenith_rad, extraterrestrial);
      s.ghi_w_m2 = *ghi, s.dni_w_m2 = d.dni_w_m2, s.dhi_w_m2 = d.dhi_w_m2;
      ++w.repairs.decomposed_erbs;
    }
    // A derived value can exceed the cap that each given value passed (DHI + DNI·cos z).
    for (const auto& [what, v] : {std::pair{"GHI", s.ghi_w_m2}, std::pair{"DNI", s.dni_w_m2}, std::pair{"DHI", s.dhi_w_m2}})
      if (v > kMaxIrradianceWm2)
        fail(name, line, std::string(what) + " " + number_text(v) + " W m-2 derived from the other columns: expected at most 2000 W m-2");
    if (s.dhi_w_m2 > s.ghi_w_m2 + 1e-9)
      fail(name, line, "DHI " + number_text(s.dhi_w_m2) + " exceeds GHI " + number_text(s.ghi_w_m2) + " W m-2");
    w.steps.push_back(s);
  }
  // DIRINT's Δkt' from the kt' of the steps just before and after, where they are the
  // next interval in time (a skipped row or a gap leaves that side out).
  std::vector<std::optional<double>> kt_prime(pending.empty() ? 0 : w.steps.size());
  for (std::size_t i = 0; i < kt_prime.size(); ++i) {
    const WeatherStep& s = w.steps[i];
    const double zenith = solar_position(w.site, s.sun_at()).zenith_rad;
    kt_prime[i] = dirint_kt_prime({s.ghi_w_m2, zenith, day_of_year(s.sun_at()), pressure_pa, std::nullopt});
  }
  for (const Pending& p : pending) {
    const std::size_t i = p.step;
    const bool joined_before = i > 0 && std::abs(w.steps[i - 1].end.unix_seconds - w.steps[i].start.unix_seconds) < 1e-6;
    const bool joined_after =
        i + 1 < w.steps.size() && std::abs(w.steps[i].end.unix_seconds - w.steps[i + 1].start.unix_seconds) < 1e-6;
    const Decomposition d = dirint_decomposition(p.input, joined_before ? kt_prime[i - 1] : std::nullopt,
                                                 joined_after ? kt_prime[i + 1] : std::nullopt, p.extraterrestrial_w_m2);
    w.steps[i].dni_w_m2 = d.dni_w_m2;
    w.steps[i].dhi_w_m2 = d.dhi_w_m2;
  }
  return w;
}

WeatherSeries read_csv_weather(const std::string& path, const CsvWeatherOptions& o) {
  return parse_csv_weather(read_text_file(path, "the weather file"), path, o);
}

}  // namespace skyleaf
