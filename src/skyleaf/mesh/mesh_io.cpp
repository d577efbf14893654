#include "skyleaf/mesh/mesh_io.h"

#include "skyleaf/core/error.h"
#include "skyleaf/mesh/mesh_io_internal.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

namespace skyleaf {
namespace mesh_io {

std::string read_whole_file(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status))
    throw InputError("cannot open mesh file '" + path + "': no such file");
  if (std::filesystem::is_directory(status))
    throw InputError("cannot open mesh file '" + path + "': it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open mesh file '" + path + "': " + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw IoError("cannot read mesh file '" + path + "'");
  in.seekg(0, std::ios::beg);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), size);
  if (in.gcount() != size) throw IoError("cannot read mesh file '" + path + "': short read");
  return bytes;
}

void fail(const std::string& path, std::size_t line, const std::string& what) {
  if (line == 0) throw InputError(path + ": " + what);
  throw InputError(path + ":" + std::to_string(line) + ": " + what);
}

void append_number(std::string& out, double value, int significant_digits) {
  char buf[40];
  // to_chars, unlike printf, ignores the locale: always a '.' decimal point.
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, significant_digits);
  out.append(buf, r.ptr);
}

void append_int(std::string& out, int64_t value) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, r.ptr);
}

}  // namespace mesh_io

namespace {

using mesh_io::RawMesh;

// A triangle is zero-area when the sine of its angle at the first corner is below this:
// exactly collinear or coincident corners, allowing for the rounding of the cross product.
constexpr double kZeroAreaSine = 1e-12;

// Polygons with more corners than this are fan-triangulated (ear clipping is cubic).
constexpr std::size_t kMaxEarClipCorners = 64;

bool zero_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a;
  const Vec3 e2 = c - a;
  const Vec3 n = glm::cross(e1, e2);
  return glm::dot(n, n) <= kZeroAreaSine * kZeroAreaSine * glm::dot(e1, e1) * glm::dot(e2, e2);
}

bool has_repeated_index(const uint32_t* idx, std::size_t n) {
  if (n <= 16) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (idx[i] == idx[j]) return true;
    return false;
  }
  std::vector<uint32_t> sorted(idx, idx + n);
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
}

double cross2(const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

// Triangulates polygon `idx` (n >= 4 distinct vertices) into n − 2 triangles of the
// polygon's winding: ear clipping in the plane of its Newell normal, so that concave
// quads (common in leaf blades) are split along the inside diagonal. False when the
// polygon has zero area.
bool triangulate_polygon(const std::vector<Vec3>& pos, const uint32_t* idx, std::size_t n,
                         std::vector<std::array<uint32_t, 3>>& out) {
  Vec3 normal{0.0};
  double edge2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = pos[idx[i]];
    const Vec3& q = pos[idx[(i + 1) % n]];
    normal += glm::cross(p - pos[idx[0]], q - pos[idx[0]]);
    edge2 += glm::dot(q - p, q - p);
  }
  if (glm::dot(normal, normal) <= kZeroAreaSine * kZeroAreaSine * edge2 * edge2) return false;

  if (n > kMaxEarClipCorners) {
    for (std::size_t i = 1; i + 1 < n; ++i) out.push_back({idx[0], idx[i], idx[i + 1]});
    return true;
  }
  // Project on the plane of the two axes the normal is least aligned with, oriented so
  // that the polygon runs counter-clockwise.
  const Vec3 an = glm::abs(normal);
  const int k = an.x >= an.y && an.x >= an.z ? 0 : (an.y >= an.z ? 1 : 2);
  const int u = (k + 1) % 3;
  const int v = (k + 2) % 3;
  const double flip = normal[k] < 0.0 ? -1.0 : 1.0;
  std::vector<std::array<double, 2>> p2(n);
  for (std::size_t i = 0; i < n; ++i) p2[i] = {pos[idx[i]][u], flip * pos[idx[i]][v]};

  std::vector<std::size_t> rest(n);
  for (std::size_t i = 0; i < n; ++i) rest[i] = i;
  while (rest.size() > 3) {
    const std::size_t m = rest.size();
    bool clipped = false;
    for (std::size_t i = 0; i < m && !clipped; ++i) {
      const std::size_t a = rest[(i + m - 1) % m], b = rest[i], c = rest[(i + 1) % m];
      if (cross2(p2[a], p2[b], p2[c]) <= 0.0) continue;  // reflex or flat corner
      bool empty = true;
      for (std::size_t j = 0; j < m && empty; ++j) {
        const std::size_t q = rest[j];
        if (q == a || q == b || q == c) continue;
        empty = !(cross2(p2[a], p2[b], p2[q]) >= 0.0 && cross2(p2[b], p2[c], p2[q]) >= 0.0 &&
                  cross2(p2[c], p2[a], p2[q]) >= 0.0);
      }
      if (!empty) continue;
      out.push_back({idx[a], idx[b], idx[c]});
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) break;  // self-intersecting or flat remainder: fan the rest
  }
  for (std::size_t i = 1; i + 1 < rest.size(); ++i) out.push_back({idx[rest[0]], idx[rest[i]], idx[rest[i + 1]]});
  return true;
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

void check_extension(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext != ".obj" && ext != ".ply")
    throw InputError("mesh file '" + path + "': unknown extension '" + ext + "'; expected .obj or .ply");
}

RawMesh parse_raw(const std::string& bytes, const std::string& path, bool want_extra_properties) {
  check_extension(path);
  return lower_extension(path) == ".obj" ? mesh_io::read_obj(path, bytes)
                                         : mesh_io::read_ply(path, bytes, want_extra_properties);
}

RawMesh read_raw(const std::string& path, bool want_extra_properties) {
  check_extension(path);  // before the read: a wrong extension is the clearer message
  return parse_raw(mesh_io::read_whole_file(path), path, want_extra_properties);
}

void check_options(const MeshLoadOptions& options) {
  if (!std::isfinite(options.unit_to_m) || options.unit_to_m <= 0.0)
    throw InputError("mesh unit: expected a positive number of metres per unit, got " +
                     std::to_string(options.unit_to_m));
  if (!std::isfinite(options.north_deg))
    throw InputError("mesh north: expected a finite angle in degrees");
}

Mesh mesh_from_raw(RawMesh raw, const std::string& path, const MeshLoadOptions& options, MeshLoadReport* report);

Vec3 to_enu(Vec3 p, const MeshLoadOptions& options, double cos_n, double sin_n) {
  if (options.up == MeshLoadOptions::Up::kY) p = Vec3{p.x, -p.z, p.y};
  p *= options.unit_to_m;
  // Clockwise turn by north_deg seen from above: file north (0, 1) → (sin, cos).
  return Vec3{p.x * cos_n + p.y * sin_n, -p.x * sin_n + p.y * cos_n, p.z};
}

// Where the first face skipped for a reason is, for the warning.
std::string face_where(const RawMesh& raw, std::size_t f) {
  if (!raw.face_line.empty()) return "line " + std::to_string(raw.face_line[f]);
  return "face " + std::to_string(f);
}

}  // namespace

double parse_unit(const std::string& unit) {
  if (unit == "m") return 1.0;
  if (unit == "cm") return 0.01;
  if (unit == "mm") return 0.001;
  throw InputError("unknown length unit '" + unit + "'; expected m, cm or mm");
}

Mesh load_mesh(const std::string& path, const MeshLoadOptions& options, MeshLoadReport* report) {
  check_options(options);
  return mesh_from_raw(read_raw(path, false), path, options, report);
}

Mesh load_mesh_from_bytes(const std::string& bytes, const std::string& name, const MeshLoadOptions& options,
                          MeshLoadReport* report) {
  check_options(options);
  return mesh_from_raw(parse_raw(bytes, name, false), name, options, report);
}

namespace {

// Triangulates the scored faces of `raw`, assigns leaves and moves to ENU.
Mesh mesh_from_raw(RawMesh raw, const std::string& path, const MeshLoadOptions& options, MeshLoadReport* report) {
  MeshLoadReport rep;
  rep.vertices = raw.positions.size();
  rep.faces_in_file = raw.face_count();
  rep.warnings = std::move(raw.warnings);

  Mesh mesh;
  mesh.triangles.reserve(raw.corners.size() / 3 + 1);
  mesh.triangle_source_face.reserve(raw.corners.size() / 3 + 1);
  std::size_t first_zero = 0, first_repeated = 0, first_few = 0;
  std::vector<std::array<uint32_t, 3>> polygon;
  for (std::size_t f = 0; f < raw.face_count(); ++f) {
    const uint32_t* idx = raw.corners.data() + raw.face_start[f];
    const std::size_t n = raw.face_start[f + 1] - raw.face_start[f];
    if (n < 3) {
      if (rep.skipped_too_few_corners++ == 0) first_few = f;
      continue;
    }
    if (has_repeated_index(idx, n)) {
      if (rep.skipped_repeated_index++ == 0) first_repeated = f;
      continue;
    }
    polygon.clear();
    bool flat = false;
    if (n == 3) {
      flat = zero_area(raw.positions[idx[0]], raw.positions[idx[1]], raw.positions[idx[2]]);
      if (!flat) polygon.push_back({idx[0], idx[1], idx[2]});
    } else {
      flat = !triangulate_polygon(raw.positions, idx, n, polygon);
      // A flat ear inside a polygon that has area adds nothing; drop and count it.
      const auto kept = std::remove_if(polygon.begin(), polygon.end(), [&](const std::array<uint32_t, 3>& t) {
        return zero_area(raw.positions[t[0]], raw.positions[t[1]], raw.positions[t[2]]);
      });
      rep.zero_area_triangles_in_polygons += static_cast<std::size_t>(polygon.end() - kept);
      polygon.erase(kept, polygon.end());
      flat = flat || polygon.empty();
    }
    if (flat) {
      if (rep.skipped_zero_area++ == 0) first_zero = f;
      continue;
    }
    ++rep.faces_scored;
    if (n > 3) ++rep.polygons_triangulated;
    for (const auto& t : polygon) {
      mesh.triangles.push_back(t);
      mesh.triangle_source_face.push_back(static_cast<uint32_t>(f));
    }
  }
  rep.skipped_degenerate = rep.skipped_zero_area + rep.skipped_repeated_index + rep.skipped_too_few_corners;
  rep.triangles = mesh.triangles.size();
  if (rep.skipped_zero_area > 0)
    rep.warnings.push_back("skipped " + std::to_string(rep.skipped_zero_area) + " zero-area faces (first at " +
                           face_where(raw, first_zero) + ")");
  if (rep.skipped_repeated_index > 0)
    rep.warnings.push_back("skipped " + std::to_string(rep.skipped_repeated_index) +
                           " faces that repeat a vertex index (first at " + face_where(raw, first_repeated) + ")");
  if (rep.skipped_too_few_corners > 0)
    rep.warnings.push_back("skipped " + std::to_string(rep.skipped_too_few_corners) +
                           " faces with fewer than 3 corners (first at " + face_where(raw, first_few) + ")");
  if (mesh.triangles.empty()) {
    if (rep.faces_in_file == 0) mesh_io::fail(path, 0, "no faces");
    mesh_io::fail(path, 0, "no faces to score: all " + std::to_string(rep.faces_in_file) +
                               " faces are degenerate (zero area, repeated index or fewer than 3 corners)");
  }

  std::vector<char> used(raw.positions.size(), 0);
  for (const auto& t : mesh.triangles) used[t[0]] = used[t[1]] = used[t[2]] = 1;
  const auto unused = static_cast<std::size_t>(std::count(used.begin(), used.end(), 0));
  if (unused > 0)
    rep.warnings.push_back(std::to_string(unused) + " vertices are used by no scored face (kept, unused)");

  mesh_io::assign_leaves(raw, mesh, rep);

  const double north = deg_to_rad(options.north_deg);
  const double cos_n = std::cos(north), sin_n = std::sin(north);
  mesh.positions.resize(raw.positions.size());
  for (std::size_t i = 0; i < raw.positions.size(); ++i) mesh.positions[i] = to_enu(raw.positions[i], options, cos_n, sin_n);

  if (report != nullptr) *report = std::move(rep);
  return mesh;
}

}  // namespace

std::vector<std::pair<std::string, std::vector<double>>> read_ply_face_properties(const std::string& path) {
  if (lower_extension(path) != ".ply")
    throw InputError("'" + path + "': expected a .ply file for face properties");
  return read_raw(path, true).extra_face_properties;
}

}  // namespace skyleaf
