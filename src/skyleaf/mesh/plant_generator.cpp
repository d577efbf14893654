// Plant generator: the shared building blocks, mesh statistics and the benchmark canopy.
// The single plants are in plant_generator_shapes.cpp.
#include "skyleaf/mesh/plant_generator.h"

#include "skyleaf/core/error.h"
#include "skyleaf/mesh/plant_generator_internal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <utility>

namespace skyleaf {
namespace plant_gen {

uint64_t derive_seed(uint64_t seed, uint64_t stream) {
  uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

void require(bool ok, const char* what, const char* rule, double value) {
  if (ok) return;
  std::ostringstream os;
  os << what << " must be " << rule << " (got " << value << ")";
  throw InputError(os.str());
}

void MeshBuilder::begin_leaf(std::string name, bool receiver) {
  Leaf leaf;
  leaf.name = std::move(name);
  leaf.receiver = receiver;
  mesh_.leaves.push_back(std::move(leaf));
}

uint32_t MeshBuilder::vertex(const Vec3& p) {
  SKYLEAF_CHECK_MSG(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z),
                    "non-finite vertex in organ " << mesh_.leaves.size());
  SKYLEAF_CHECK(mesh_.positions.size() < std::numeric_limits<uint32_t>::max());
  mesh_.positions.push_back(p);
  return static_cast<uint32_t>(mesh_.positions.size() - 1);
}

void MeshBuilder::triangle(uint32_t a, uint32_t b, uint32_t c) {
  SKYLEAF_CHECK(!mesh_.leaves.empty());
  const Vec3& pa = mesh_.positions[a];
  const Vec3& pb = mesh_.positions[b];
  const Vec3& pc = mesh_.positions[c];
  const Vec3 e1 = pb - pa, e2 = pc - pa, e3 = pc - pb;
  const double cross = glm::length(glm::cross(e1, e2));
  const double longest = std::max({glm::dot(e1, e1), glm::dot(e2, e2), glm::dot(e3, e3)});
  // A sliver check, not just area > 0: the triangle must survive rounding to ~9 digits.
  SKYLEAF_CHECK_MSG(std::isfinite(cross) && cross > 1e-9 * longest,
                    "degenerate triangle in organ " << mesh_.leaves.back().name);
  mesh_.triangles.push_back({a, b, c});
  mesh_.triangle_leaf.push_back(static_cast<uint32_t>(mesh_.leaves.size() - 1));
  mesh_.triangle_source_face.push_back(static_cast<uint32_t>(mesh_.triangles.size() - 1));
}

void MeshBuilder::sheet(uint32_t first, int rows, int cols, bool first_collapsed, bool last_collapsed) {
  SKYLEAF_CHECK(rows >= 2 && cols >= 1);
  SKYLEAF_CHECK(!(rows == 2 && first_collapsed && last_collapsed));
  const uint32_t width = static_cast<uint32_t>(cols) + 1;
  auto row_start = [&](int r) -> uint32_t {
    if (!first_collapsed) return first + static_cast<uint32_t>(r) * width;
    return r == 0 ? first : first + 1 + static_cast<uint32_t>(r - 1) * width;
  };
  for (int r = 0; r + 1 < rows; ++r) {
    const uint32_t a = row_start(r), b = row_start(r + 1);
    const bool a_point = r == 0 && first_collapsed;
    const bool b_point = r + 1 == rows - 1 && last_collapsed;
    for (uint32_t j = 0; j < width - 1; ++j) {
      if (a_point) {
        triangle(a, b + j, b + j + 1);
      } else if (b_point) {
        triangle(a + j, b, a + j + 1);
      } else {
        triangle(a + j, b + j, b + j + 1);
        triangle(a + j, b + j + 1, a + j + 1);
      }
    }
  }
}

void MeshBuilder::tube(const std::vector<Vec3>& axis, const std::vector<double>& radius, int sides) {
  SKYLEAF_CHECK(axis.size() >= 2 && radius.size() == axis.size() && sides >= 3);
  const std::size_t n = axis.size();
  const uint32_t first = static_cast<uint32_t>(mesh_.positions.size());
  Vec3 u{0.0};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 t = glm::normalize(axis[std::min(i + 1, n - 1)] - axis[i == 0 ? 0 : i - 1]);
    // Parallel transport of the ring's reference direction keeps the rings untwisted.
    u = i == 0 ? any_perpendicular(t) : glm::normalize(u - glm::dot(u, t) * t);
    const Vec3 w = glm::cross(t, u);
    for (int k = 0; k < sides; ++k) {
      const double a = kTwoPi * k / sides;
      vertex(axis[i] + radius[i] * (std::cos(a) * u + std::sin(a) * w));
    }
  }
  const uint32_t m = static_cast<uint32_t>(sides);
  auto at = [&](std::size_t ring, uint32_t k) { return first + static_cast<uint32_t>(ring) * m + k % m; };
  for (std::size_t i = 0; i + 1 < n; ++i)
    for (uint32_t k = 0; k < m; ++k) {
      triangle(at(i, k), at(i, k + 1), at(i + 1, k + 1));
      triangle(at(i, k), at(i + 1, k + 1), at(i + 1, k));
    }
  for (uint32_t k = 1; k + 1 < m; ++k) {
    triangle(at(0, 0), at(0, k + 1), at(0, k));              // bottom cap faces −axis
    triangle(at(n - 1, 0), at(n - 1, k), at(n - 1, k + 1));  // top cap faces +axis
  }
}

void place_on_ground(Mesh& mesh) {
  if (mesh.positions.empty()) return;
  double lo = mesh.positions.front().z;
  for (const Vec3& p : mesh.positions) lo = std::min(lo, p.z);
  for (Vec3& p : mesh.positions) p.z -= lo;
}

std::string numbered(const std::string& prefix, std::size_t index, std::size_t count) {
  int digits = 1;
  for (std::size_t v = count > 0 ? count - 1 : 0; v >= 10; v /= 10) ++digits;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%0*zu", std::max(3, digits), index);
  return prefix + "_" + buf;
}

Vec3 any_perpendicular(const Vec3& d) {
  const Vec3 helper = std::abs(d.x) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
  return glm::normalize(glm::cross(d, helper));
}

Vec3 rotate(const Vec3& v, const Vec3& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return c * v + s * glm::cross(axis, v) + (1.0 - c) * glm::dot(axis, v) * axis;
}

void add_blade(MeshBuilder& builder, const Vec3& base, const Vec3& dir, const Vec3& side,
               double curvature, const std::vector<double>& s, const std::vector<double>& half_width,
               double fold_rad, int cols) {
  SKYLEAF_CHECK(s.size() >= 2 && s.size() == half_width.size() && cols >= 1);
  const Vec3 front = glm::cross(dir, side);
  const double cf = std::cos(fold_rad), sf = std::sin(fold_rad);
  const bool first_point = half_width.front() == 0.0, last_point = half_width.back() == 0.0;
  uint32_t first = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    // Circular arc in the plane (dir, front); the bend angle at s is curvature·s.
    const double angle = curvature * s[i];
    Vec3 centre, tangent;
    if (std::abs(curvature) < 1e-12) {
      centre = base + s[i] * dir;
      tangent = dir;
    } else {
      centre = base + (std::sin(angle) / curvature) * dir - ((1.0 - std::cos(angle)) / curvature) * front;
      tangent = std::cos(angle) * dir - std::sin(angle) * front;
    }
    const Vec3 up = glm::cross(tangent, side);
    uint32_t v;
    if (half_width[i] == 0.0) {
      v = builder.vertex(centre);
    } else {
      v = 0;
      for (int j = 0; j <= cols; ++j) {
        const double t = -1.0 + 2.0 * j / cols;
        const double sign = t < 0.0 ? -1.0 : 1.0;
        const Vec3 off = (half_width[i] * std::abs(t)) * (sign * cf * side + sf * up);
        const uint32_t idx = builder.vertex(centre + off);
        if (j == 0) v = idx;
      }
    }
    if (i == 0) first = v;
  }
  builder.sheet(first, static_cast<int>(s.size()), cols, first_point, last_point);
}

void add_elliptic_leaf(MeshBuilder& builder, const Vec3& base, const Vec3& dir, const Vec3& side,
                       double length, double width, double droop_rad, double fold_rad, int segments,
                       int cols) {
  std::vector<double> s(static_cast<std::size_t>(segments) + 1), hw(s.size());
  for (int i = 0; i <= segments; ++i) {
    const double t = static_cast<double>(i) / segments;
    s[static_cast<std::size_t>(i)] = length * 0.5 * (1.0 - std::cos(kPi * t));
    hw[static_cast<std::size_t>(i)] = (i == 0 || i == segments) ? 0.0 : 0.5 * width * std::sin(kPi * t);
  }
  add_blade(builder, base, dir, side, droop_rad / length, s, hw, fold_rad, cols);
}

namespace {

/// "leaf_003" of copy 12 → "leaf_012_003"; "stem" → "stem_012".
std::string copy_name(const std::string& name, std::size_t copy, std::size_t copies) {
  const std::size_t cut = name.find('_');
  const std::string head = name.substr(0, cut);
  const std::string tail = cut == std::string::npos ? std::string() : name.substr(cut);
  return numbered(head, copy, copies) + tail;
}

Mesh canopy_of_leaves(const CanopyParams& p) {
  using namespace plant_gen;
  require(p.leaf_length > 0.0, "canopy leaf_length", "> 0 m", p.leaf_length);
  require(p.leaf_width > 0.0, "canopy leaf_width", "> 0 m", p.leaf_width);
  require(p.canopy_bottom >= 0.0, "canopy_bottom", ">= 0 m", p.canopy_bottom);
  require(p.canopy_top >= p.canopy_bottom + p.leaf_length, "canopy_top",
          ">= canopy_bottom + leaf_length", p.canopy_top);
  require(p.max_inclination_deg > 0.0 && p.max_inclination_deg <= 90.0, "max_inclination_deg",
          "in (0, 90]", p.max_inclination_deg);
  require(p.leaf_segments >= 2 && p.leaf_segments <= 100, "canopy leaf_segments", "in 2..100",
          p.leaf_segments);
  require(p.leaf_columns >= 1 && p.leaf_columns <= 100, "canopy leaf_columns", "in 1..100", p.leaf_columns);

  const std::size_t per_leaf = 2 * static_cast<std::size_t>(p.leaf_columns) * (p.leaf_segments - 1);
  const std::size_t verts_per_leaf =
      2 + static_cast<std::size_t>(p.leaf_segments - 1) * (p.leaf_columns + 1);
  const std::size_t n = std::max<std::size_t>(1, (p.target_triangles + per_leaf / 2) / per_leaf);
  require(n * verts_per_leaf < std::numeric_limits<uint32_t>::max(), "target_triangles",
          "small enough for 32-bit vertex indices", static_cast<double>(p.target_triangles));

  Mesh mesh;
  mesh.positions.reserve(n * verts_per_leaf);
  mesh.triangles.reserve(n * per_leaf);
  mesh.triangle_leaf.reserve(n * per_leaf);
  mesh.triangle_source_face.reserve(n * per_leaf);
  mesh.leaves.reserve(n);
  MeshBuilder builder(mesh);
  Rng rng(p.seed);
  const double half = 0.5 * p.leaf_length;  // a flat leaf reaches at most this far from its centre
  const double cos_max = std::cos(deg_to_rad(p.max_inclination_deg));
  std::vector<double> s(static_cast<std::size_t>(p.leaf_segments) + 1), hw(s.size());
  for (int i = 0; i <= p.leaf_segments; ++i) {
    const double t = static_cast<double>(i) / p.leaf_segments;
    s[static_cast<std::size_t>(i)] = p.leaf_length * 0.5 * (1.0 - std::cos(kPi * t));
    hw[static_cast<std::size_t>(i)] =
        (i == 0 || i == p.leaf_segments) ? 0.0 : 0.5 * p.leaf_width * std::sin(kPi * t);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double x = rng.uniform(-0.5, 0.5) * p.plot_size_x;
    const double y = rng.uniform(-0.5, 0.5) * p.plot_size_y;
    const double z = rng.uniform(p.canopy_bottom + half, p.canopy_top - half);
    const double cos_incl = rng.uniform(cos_max, 1.0);
    const double normal_az = rng.uniform(0.0, kTwoPi);
    const double spin = rng.uniform(0.0, kTwoPi);
    const double sin_incl = std::sqrt(std::max(0.0, 1.0 - cos_incl * cos_incl));
    const Vec3 normal = sin_incl * horizontal(normal_az) + Vec3{0.0, 0.0, cos_incl};
    const Vec3 a = any_perpendicular(normal);
    const Vec3 dir = rotate(a, normal, spin);
    const Vec3 side = glm::cross(normal, dir);  // dir × side = normal
    const Vec3 centre{x, y, z};
    builder.begin_leaf(numbered("leaf", k, n), true);
    add_blade(builder, centre - half * dir, dir, side, 0.0, s, hw, 0.0, p.leaf_columns);
  }
  return mesh;
}

Mesh canopy_of_copies(const CanopyParams& p) {
  using namespace plant_gen;
  require(p.position_jitter >= 0.0 && p.position_jitter <= 0.5, "position_jitter", "in [0, 0.5]",
          p.position_jitter);
  const uint64_t template_seed = derive_seed(p.seed, 1);
  Mesh plant;
  if (p.kind == CanopyParams::Kind::kRosette) {
    RosetteParams q = p.rosette;
    q.seed = template_seed;
    plant = make_rosette(q);
  } else if (p.kind == CanopyParams::Kind::kMaize) {
    MaizeParams q = p.maize;
    q.seed = template_seed;
    plant = make_maize_like(q);
  } else {
    ShrubParams q = p.shrub;
    q.seed = template_seed;
    plant = make_shrub(q);
  }
  const std::size_t per_plant = plant.triangle_count();
  const std::size_t n = std::max<std::size_t>(1, (p.target_triangles + per_plant / 2) / per_plant);
  require(n * plant.positions.size() < std::numeric_limits<uint32_t>::max(), "target_triangles",
          "small enough for 32-bit vertex indices", static_cast<double>(p.target_triangles));

  // The most nearly square grid of cells of the plot's aspect with at least n cells;
  // plants fill it row by row from the south-west.
  const double aspect = p.plot_size_x / p.plot_size_y;
  std::size_t cols = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n) * aspect))));
  cols = std::min(cols, n);
  const std::size_t rows = (n + cols - 1) / cols;
  const double dx = p.plot_size_x / static_cast<double>(cols), dy = p.plot_size_y / static_cast<double>(rows);

  Mesh mesh;
  mesh.positions.reserve(n * plant.positions.size());
  mesh.triangles.reserve(n * per_plant);
  mesh.triangle_leaf.reserve(n * per_plant);
  mesh.triangle_source_face.reserve(n * per_plant);
  mesh.leaves.reserve(n * plant.leaves.size());
  Rng rng(derive_seed(p.seed, 2));
  for (std::size_t c = 0; c < n; ++c) {
    const double jx = rng.symmetric(p.position_jitter);
    const double jy = rng.symmetric(p.position_jitter);
    const double turn = rng.uniform(0.0, kTwoPi);
    const double cx = -0.5 * p.plot_size_x + (static_cast<double>(c % cols) + 0.5 + jx) * dx;
    const double cy = -0.5 * p.plot_size_y + (static_cast<double>(c / cols) + 0.5 + jy) * dy;
    const double ct = std::cos(turn), st = std::sin(turn);
    const uint32_t vbase = static_cast<uint32_t>(mesh.positions.size());
    const uint32_t lbase = static_cast<uint32_t>(mesh.leaves.size());
    const uint32_t tbase = static_cast<uint32_t>(mesh.triangles.size());
    for (const Vec3& q : plant.positions)
      mesh.positions.push_back({cx + ct * q.x + st * q.y, cy - st * q.x + ct * q.y, q.z});
    for (const Leaf& leaf : plant.leaves) {
      Leaf l = leaf;
      l.name = copy_name(leaf.name, c, n);
      mesh.leaves.push_back(std::move(l));
    }
    for (std::size_t t = 0; t < per_plant; ++t) {
      const auto& tri = plant.triangles[t];
      mesh.triangles.push_back({vbase + tri[0], vbase + tri[1], vbase + tri[2]});
      mesh.triangle_leaf.push_back(lbase + plant.triangle_leaf[t]);
      mesh.triangle_source_face.push_back(tbase + static_cast<uint32_t>(t));
    }
  }
  return mesh;
}

}  // namespace
}  // namespace plant_gen

Mesh make_canopy(const CanopyParams& params) {
  using plant_gen::require;
  require(params.target_triangles >= 1, "target_triangles", ">= 1", static_cast<double>(params.target_triangles));
  require(params.plot_size_x > 0.0, "plot_size_x", "> 0 m", params.plot_size_x);
  require(params.plot_size_y > 0.0, "plot_size_y", "> 0 m", params.plot_size_y);
  if (params.kind == CanopyParams::Kind::kLeaves) return plant_gen::canopy_of_leaves(params);
  return plant_gen::canopy_of_copies(params);
}

MeshStats mesh_stats(const Mesh& mesh) {
  MeshStats st;
  st.vertices = mesh.positions.size();
  st.triangles = mesh.triangle_count();
  st.leaves = mesh.leaves.size();
  for (const Leaf& leaf : mesh.leaves) st.receiver_leaves += leaf.receiver ? 1 : 0;
  for (std::size_t t = 0; t < st.triangles; ++t) {
    const double a = triangle_area(mesh, t);
    st.total_area += a;
    const uint32_t leaf = t < mesh.triangle_leaf.size() ? mesh.triangle_leaf[t] : 0;
    if (leaf < mesh.leaves.size() && mesh.leaves[leaf].receiver) {
      st.receiver_area += a;
      ++st.receiver_triangles;
    }
  }
  st.bounds = mesh_bounds(mesh);
  return st;
}

}  // namespace skyleaf
