#include "skyleaf/sky/lights_io.h"

#include "skyleaf/core/atomic_file.h"
#include "skyleaf/core/error.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace skyleaf {
namespace {

constexpr const char* kHeader = "id,kind,dx,dy,dz,excitance_w_m2,solid_angle_sr";
constexpr const char* kRelativeNote = "# relative mode: excitance_w_m2 is in units of Lz (zenith radiance = 1), not W/m2";

std::string fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v == 0.0 ? 0.0 : v);  // no "-0"
  return buf;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream is(line);
  while (std::getline(is, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

[[noreturn]] void fail(const std::string& file, int line, const std::string& what) {
  throw InputError(file + ":" + std::to_string(line) + ": " + what);
}

double number(const std::string& cell, const std::string& column, const std::string& file, int line) {
  const char* begin = cell.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  // The whole cell must be the number: an embedded NUL would stop strtod early.
  if (cell.empty() || end != begin + cell.size() || errno == ERANGE || !std::isfinite(v))
    fail(file, line, "column " + column + ": expected a finite number, got '" + cell + "'");
  return v;
}

}  // namespace

std::string format_lights_csv(const LightsFile& file) {
  std::ostringstream os;
  os << "# skyleaf lights: directions toward the light in the ENU world frame (x east, y north, z up)\n";
  if (file.relative) os << kRelativeNote << "\n";
  os << kHeader << "\n";
  for (const Light& l : file.lights) {
    os << l.id << ',' << light_kind_name(l.kind) << ',' << fmt(l.direction.x) << ',' << fmt(l.direction.y) << ','
       << fmt(l.direction.z) << ',' << fmt(l.excitance) << ',' << fmt(l.solid_angle_sr) << '\n';
  }
  return os.str();
}

void write_lights_csv(const std::string& path, const LightsFile& file) {
  write_text_atomically(path, format_lights_csv(file));
}

LightsFile parse_lights_csv(const std::string& text, const std::string& file) {
  LightsFile out;
  std::istringstream is(text);
  std::string line;
  int number_of_line = 0;
  bool header_seen = false;
  std::set<int> ids;
  while (std::getline(is, line)) {
    ++number_of_line;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (line.find("relative mode") != std::string::npos) out.relative = true;
      continue;
    }
    if (!header_seen) {
      if (line != kHeader) fail(file, number_of_line, std::string("expected the header '") + kHeader + "', got '" + line + "'");
      header_seen = true;
      continue;
    }
    const std::vector<std::string> cells = split(line);
    if (cells.size() != 7)
      fail(file, number_of_line, "expected 7 columns (" + std::string(kHeader) + "), got " + std::to_string(cells.size()));
    Light l;
    const double id = number(cells[0], "id", file, number_of_line);
    if (id != std::floor(id) || id < 0 || id > 1e9) fail(file, number_of_line, "column id: expected a whole number >= 0, got '" + cells[0] + "'");
    l.id = static_cast<int>(id);
    if (!ids.insert(l.id).second) fail(file, number_of_line, "duplicate light id " + cells[0]);
    try {
      l.kind = parse_light_kind(cells[1]);
    } catch (const InputError& e) {
      fail(file, number_of_line, e.what());
    }
    l.direction = Vec3{number(cells[2], "dx", file, number_of_line), number(cells[3], "dy", file, number_of_line),
                       number(cells[4], "dz", file, number_of_line)};
    if (std::abs(glm::length(l.direction) - 1.0) > 1e-6)
      fail(file, number_of_line, "direction (" + cells[2] + "," + cells[3] + "," + cells[4] + ") is not unit length");
    l.direction = glm::normalize(l.direction);
    l.excitance = number(cells[5], "excitance_w_m2", file, number_of_line);
    if (l.excitance < 0.0) fail(file, number_of_line, "excitance " + cells[5] + " is negative");
    l.solid_angle_sr = number(cells[6], "solid_angle_sr", file, number_of_line);
    if (l.solid_angle_sr < 0.0 || l.solid_angle_sr > 4.0 * 3.141592653589793)
      fail(file, number_of_line, "solid angle " + cells[6] + " sr is outside [0, 4π]");
    out.lights.push_back(l);
  }
  if (!header_seen) fail(file, number_of_line, std::string("no header '") + kHeader + "' found");
  return out;
}

LightsFile read_lights_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open lights file '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_lights_csv(ss.str(), path);
}

}  // namespace skyleaf
