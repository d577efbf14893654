#include "skyleaf/scene/sensor_file.h"

#include "skyleaf/core/csv_cell.h"
#include "skyleaf/core/csv_reader.h"
#include "skyleaf/core/error.h"
#include "skyleaf/core/number_text.h"
#include "skyleaf/core/text_file.h"

#include <cmath>
#include <set>

namespace skyleaf {
namespace {

// The columns, in the order SensorSpec fills them: 7 required, then the bar's 4.
constexpr int kColumns = 11;
constexpr int kRequired = 7;
const char* const kNames[kColumns] = {"name", "x", "y", "z", "nx", "ny", "nz", "x2", "y2", "z2", "points"};
constexpr int kPoints = 10;

std::string at(const std::string& file, const CsvCell& c) { return csv_cell_where(file, c); }

// The bar's point count: an integer in [2, kMaxBarPoints].
int bar_points(const std::string& file, const CsvCell& c) {
  int64_t n = 0;
  if (!parse_int(c.text, n) || n < 2 || n > kMaxBarPoints)
    throw InputError(at(file, c) + ": points '" + c.text + "' must be an integer from 2 to " +
                     std::to_string(kMaxBarPoints) + " (a bar has both ends)");
  return static_cast<int>(n);
}

}  // namespace

std::vector<SensorSpec> parse_sensor_csv(const std::string& text, const std::string& name) {
  const std::vector<CsvRecord> records = parse_csv(text, name, true);
  if (records.empty()) throw InputError(name + ": empty sensor file (expected a header name,x,y,z,nx,ny,nz[,x2,y2,z2,points])");
  int column[kColumns];
  for (int& c : column) c = -1;
  for (std::size_t i = 0; i < records[0].cells.size(); ++i) {
    const CsvCell& c = records[0].cells[i];
    int k = 0;
    while (k < kColumns && c.text != kNames[k]) ++k;
    if (k == kColumns)
      throw InputError(at(name, c) + ": unknown column '" + c.text + "' (known: name,x,y,z,nx,ny,nz,x2,y2,z2,points)");
    if (column[k] >= 0) throw InputError(at(name, c) + ": column '" + c.text + "' twice");
    column[k] = static_cast<int>(i);
  }
  const std::string header_at = name + ":" + std::to_string(records[0].line);
  for (int k = 0; k < kRequired; ++k)
    if (column[k] < 0) throw InputError(header_at + ": the header needs a '" + kNames[k] + "' column");
  int bar_columns = 0;
  for (int k = kRequired; k < kColumns; ++k) bar_columns += column[k] >= 0;
  if (bar_columns != 0 && bar_columns != kColumns - kRequired)
    throw InputError(header_at + ": a bar needs all of x2,y2,z2,points (or none of them for point sensors only)");

  std::vector<SensorSpec> out;
  std::set<std::string> names;
  std::size_t total_points = 0;
  for (std::size_t r = 1; r < records.size(); ++r) {
    const CsvRecord& row = records[r];
    const std::string line_at = name + ":" + std::to_string(row.line);
    if (row.cells.size() != records[0].cells.size())
      throw InputError(line_at + ": " + std::to_string(row.cells.size()) + " cells, the header has " +
                       std::to_string(records[0].cells.size()));
    const auto cell = [&](int k) -> const CsvCell& { return row.cells[static_cast<std::size_t>(column[k])]; };
    SensorSpec s;
    s.line = row.line;
    s.name = cell(0).text;
    if (s.name.empty()) throw InputError(at(name, cell(0)) + ": a sensor needs a name");
    if (!names.insert(s.name).second) throw InputError(at(name, cell(0)) + ": sensor name '" + s.name + "' twice");
    double v[kPoints];
    for (int k = 1; k < kRequired; ++k) v[k] = csv_finite_cell(name, cell(k), kNames[k]);
    s.position_m = Vec3(v[1], v[2], v[3]);
    const Vec3 n(v[4], v[5], v[6]);
    const double length = glm::length(n);
    // Finite cells can still make an infinite length (1e200 squared); a zero one has no plane.
    if (!(length > 0.0) || !std::isfinite(length))
      throw InputError(line_at + ": the normal (" + cell(4).text + ", " + cell(5).text + ", " + cell(6).text +
                       ") has no direction (zero or too long to normalise)");
    s.normal = n / length;
    if (bar_columns > 0) {
      int filled = 0;
      for (int k = kRequired; k < kColumns; ++k) filled += !cell(k).text.empty();
      if (filled != 0 && filled != kColumns - kRequired)
        throw InputError(line_at + ": a bar needs all of x2,y2,z2,points (leave all four empty for a point sensor)");
      if (filled > 0) {
        for (int k = kRequired; k < kPoints; ++k) v[k] = csv_finite_cell(name, cell(k), kNames[k]);
        s.end_m = Vec3(v[7], v[8], v[9]);
        s.points = bar_points(name, cell(kPoints));
        if (s.end_m == s.position_m) throw InputError(line_at + ": the bar's two ends are the same point");
      }
    }
    total_points += static_cast<std::size_t>(s.points);
    if (total_points > kMaxSensorPoints)
      throw InputError(line_at + ": more than " + std::to_string(kMaxSensorPoints) + " sensor points in the file");
    out.push_back(std::move(s));
  }
  if (out.empty()) throw InputError(name + ": the sensor file has a header but no sensor");
  return out;
}

std::vector<SensorSpec> read_sensor_file(const std::string& path) {
  return parse_sensor_csv(read_text_file(path, "the sensor file"), path);
}

Vec3 sensor_point(const SensorSpec& s, int i) {
  if (s.points <= 1) return s.position_m;
  const double u = static_cast<double>(i) / static_cast<double>(s.points - 1);
  // The last point is the end itself, not position + 1.0·(end − position) rounded.
  return i == s.points - 1 ? s.end_m : s.position_m + u * (s.end_m - s.position_m);
}

}  // namespace skyleaf
