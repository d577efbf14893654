// `skyleaf sun`: the apparent sun position for a place and an instant, or for every
// row of a CSV file (for checking many cases at once).
#include "commands.h"

#include <skyleaf/core/atomic_file.h>
#include <skyleaf/core/math.h>
#include <skyleaf/core/error.h>
#include <skyleaf/sky/solar_position.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <fstream>
#include <sstream>

namespace skyleaf::cli {
namespace {

struct SunArgs {
  std::optional<double> latitude_deg, longitude_deg;
  double elevation_m = 0.0;
  double pressure_mbar = 0.0;
  double temperature_c = 12.0;
  std::string at;
  std::string times_file;
  std::string output;
  bool json = false;
};

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

double parse_number(const std::string& cell, const std::string& what, const std::string& where) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(cell, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != cell.size() || !std::isfinite(v))
    throw InputError(where + ": " + what + ": expected a number, got '" + cell + "'");
  return v;
}

std::string solve_rows(const SunArgs& a) {
  std::ifstream in(a.times_file, std::ios::binary);
  if (!in) throw InputError("cannot open times file '" + a.times_file + "'");
  std::ostringstream out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::string where = a.times_file + ":" + std::to_string(n);
    if (line.rfind("utc", 0) == 0) {  // a header row
      out << line << ",zenith_deg,azimuth_deg\n";
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (cells.size() < 3 || cells.size() > 4)
      throw InputError(where + ": expected utc,lat,lon[,elevation_m], got " + std::to_string(cells.size()) + " columns");
    UtcTime t;
    try {
      t = parse_utc_time(cells[0]);
    } catch (const InputError& e) {
      throw InputError(where + ": " + e.what());
    }
    Site site{parse_number(cells[1], "lat", where), parse_number(cells[2], "lon", where),
              cells.size() == 4 ? parse_number(cells[3], "elevation_m", where) : a.elevation_m};
    SolarPosition p;
    try {
      p = solar_position(site, t, {a.pressure_mbar, a.temperature_c});
    } catch (const InputError& e) {
      throw InputError(where + ": " + e.what());
    }
    out << line << "," << fixed(rad_to_deg(p.zenith_rad), 6) << "," << fixed(rad_to_deg(p.azimuth_rad), 6) << "\n";
  }
  return out.str();
}

void run_sun(const SunArgs& a, std::ostream& out) {
  if (!a.times_file.empty()) {
    if (!a.at.empty() || a.latitude_deg || a.longitude_deg)
      throw InputError("--times reads place and time from the file; it takes no --at, --lat or --lon");
    const std::string rows = solve_rows(a);
    if (a.output.empty())
      out << rows;
    else
      write_text_atomically(a.output, rows);
    return;
  }
  if (a.at.empty() || !a.latitude_deg || !a.longitude_deg)
    throw InputError("skyleaf sun needs --lat, --lon and --at (or --times FILE.csv)");
  const UtcTime t = parse_utc_time(a.at);
  const SolarPosition p = solar_position({*a.latitude_deg, *a.longitude_deg, a.elevation_m}, t,
                                         {a.pressure_mbar, a.temperature_c});
  const double zenith = rad_to_deg(p.zenith_rad), azimuth = rad_to_deg(p.azimuth_rad);
  std::string text;
  if (a.json) {
    nlohmann::json j = {{"utc", format_utc_time(t)}, {"latitude_deg", *a.latitude_deg},
                        {"longitude_deg", *a.longitude_deg}, {"elevation_m", a.elevation_m},
                        {"zenith_deg", zenith}, {"azimuth_deg", azimuth}, {"elevation_deg", 90.0 - zenith},
                        {"algorithm", "NREL SPA (Reda & Andreas 2004), apparent topocentric"}};
    text = j.dump(2) + "\n";
  } else {
    text = "zenith_deg " + fixed(zenith, 6) + "\nazimuth_deg " + fixed(azimuth, 6) + "\n";
  }
  if (a.output.empty())
    out << text;
  else
    write_text_atomically(a.output, text);
}

}  // namespace

void add_sun_command(CLI::App& app, Command& command) {
  auto args = std::make_shared<SunArgs>();
  CLI::App* sub = app.add_subcommand("sun", "apparent sun zenith and azimuth (NREL SPA)");
  sub->add_option("--lat", args->latitude_deg, "latitude, degrees north");
  sub->add_option("--lon", args->longitude_deg, "longitude, degrees east");
  sub->add_option("--elevation", args->elevation_m, "elevation, m");
  sub->add_option("--pressure", args->pressure_mbar, "pressure, mbar (default: from the elevation)");
  sub->add_option("--temperature", args->temperature_c, "temperature, degrees C");
  sub->add_option("--at", args->at, "instant, ISO 8601 (UTC unless an offset is given)");
  sub->add_option("--times", args->times_file, "CSV of rows utc,lat,lon[,elevation_m]: appends zenith_deg,azimuth_deg");
  sub->add_option("-o,--output", args->output, "write to this file instead of standard output");
  sub->add_flag("--json", args->json, "machine-readable output");
  sub->callback([args, &command] { command.action = [args](std::ostream& out, std::ostream&) { run_sun(*args, out); }; });
}

}  // namespace skyleaf::cli
