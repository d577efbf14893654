// Plant generator: the single plants (rosette, maize-like, shrub).
#include "skyleaf/core/error.h"
#include "skyleaf/mesh/plant_generator.h"
#include "skyleaf/mesh/plant_generator_internal.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace skyleaf {

using plant_gen::require;

namespace {

double lerp(double a, double b, double t) { return a + (b - a) * t; }

/// ẑ × h: the horizontal direction to the left of horizontal unit `h`.
Vec3 left_of(const Vec3& h) { return glm::normalize(Vec3{-h.y, h.x, 0.0}); }

void check_rosette(const RosetteParams& p) {
  require(p.leaf_count >= 1 && p.leaf_count <= 64, "rosette leaf_count", "in 1..64", p.leaf_count);
  require(p.leaf_length > 0.0, "rosette leaf_length", "> 0 m", p.leaf_length);
  require(p.youngest_scale > 0.0 && p.youngest_scale <= 1.0, "youngest_scale", "in (0, 1]", p.youngest_scale);
  require(p.petiole_fraction >= 0.0 && p.petiole_fraction <= 0.9, "petiole_fraction", "in [0, 0.9]",
          p.petiole_fraction);
  require(p.blade_width_ratio > 0.0 && p.blade_width_ratio <= 2.0, "blade_width_ratio", "in (0, 2]",
          p.blade_width_ratio);
  require(p.petiole_width > 0.0, "petiole_width", "> 0 m", p.petiole_width);
  require(p.oldest_elevation_deg >= 0.0 && p.oldest_elevation_deg <= 80.0, "oldest_elevation_deg",
          "in [0, 80]", p.oldest_elevation_deg);
  require(p.youngest_elevation_deg >= 0.0 && p.youngest_elevation_deg <= 80.0, "youngest_elevation_deg",
          "in [0, 80]", p.youngest_elevation_deg);
  require(std::abs(p.curl_deg) <= 60.0, "curl_deg", "in [-60, 60]", p.curl_deg);
  require(std::isfinite(p.divergence_deg), "divergence_deg", "finite", p.divergence_deg);
  require(std::isfinite(p.first_azimuth_deg), "first_azimuth_deg", "finite", p.first_azimuth_deg);
  require(p.azimuth_jitter_deg >= 0.0 && p.azimuth_jitter_deg <= 180.0, "azimuth_jitter_deg", "in [0, 180]",
          p.azimuth_jitter_deg);
  require(p.elevation_jitter_deg >= 0.0 && p.elevation_jitter_deg <= 10.0, "elevation_jitter_deg",
          "in [0, 10]", p.elevation_jitter_deg);
  require(p.size_jitter >= 0.0 && p.size_jitter < 0.5, "rosette size_jitter", "in [0, 0.5)", p.size_jitter);
  require(p.apex_height >= 0.0, "apex_height", ">= 0 m", p.apex_height);
  require(p.blade_segments >= 2 && p.blade_segments <= 200, "blade_segments", "in 2..200", p.blade_segments);
  require(p.blade_columns >= 1 && p.blade_columns <= 100, "blade_columns", "in 1..100", p.blade_columns);
  require(p.petiole_segments >= 1 && p.petiole_segments <= 100, "petiole_segments", "in 1..100",
          p.petiole_segments);
}

}  // namespace

Mesh make_rosette(const RosetteParams& p) {
  check_rosette(p);
  Mesh mesh;
  plant_gen::MeshBuilder builder(mesh);
  plant_gen::Rng rng(p.seed);
  const std::size_t n = static_cast<std::size_t>(p.leaf_count);
  const double f_max = (2.0 / 3.0) * std::sqrt(1.0 / 3.0);  // max of u·√(1 − u), at u = 2/3
  for (std::size_t k = 0; k < n; ++k) {
    const double age = n > 1 ? static_cast<double>(k) / static_cast<double>(n - 1) : 0.0;
    const double j_len = rng.symmetric(p.size_jitter);
    const double j_az = rng.symmetric(p.azimuth_jitter_deg);
    const double j_el = rng.symmetric(p.elevation_jitter_deg);
    const double length = p.leaf_length * (1.0 - (1.0 - p.youngest_scale) * age) * (1.0 + j_len);
    const double az = deg_to_rad(p.first_azimuth_deg + static_cast<double>(k) * p.divergence_deg + j_az);
    const double el = deg_to_rad(std::max(0.0, lerp(p.oldest_elevation_deg, p.youngest_elevation_deg, age) + j_el));
    const Vec3 h = plant_gen::horizontal(az);
    const Vec3 side = left_of(h);
    const Vec3 dir = plant_gen::direction(az, el);
    const Vec3 front = glm::cross(dir, side);
    const Vec3 base{0.0, 0.0, p.apex_height * age};
    const double curvature = -deg_to_rad(p.curl_deg) / length;  // negative: curls toward the front (up)
    const double petiole = p.petiole_fraction * length;
    const double blade = length - petiole;

    if (petiole > 0.0) {
      builder.begin_leaf(plant_gen::numbered("petiole", k, n), false);
      std::vector<double> s, hw;
      for (int i = 0; i <= p.petiole_segments; ++i) {
        s.push_back(petiole * i / p.petiole_segments);
        hw.push_back(0.5 * p.petiole_width);
      }
      plant_gen::add_blade(builder, base, dir, side, curvature, s, hw, 0.0, 1);
    }
    // The blade continues the petiole's arc: its base and heading at arc length `petiole`.
    const double a0 = curvature * petiole;
    Vec3 blade_base = base + petiole * dir, blade_dir = dir;
    if (std::abs(curvature) >= 1e-12) {
      blade_base = base + (std::sin(a0) / curvature) * dir - ((1.0 - std::cos(a0)) / curvature) * front;
      blade_dir = std::cos(a0) * dir - std::sin(a0) * front;
    }
    builder.begin_leaf(plant_gen::numbered("leaf", k, n), true);
    const double width = p.blade_width_ratio * blade;
    std::vector<double> s, hw;
    for (int i = 0; i <= p.blade_segments; ++i) {
      // u = sin(πt/2) crowds rows toward the round tip, where the width falls like √(1 − u).
      const double u = i == p.blade_segments ? 1.0 : std::sin(kHalfPi * i / p.blade_segments);
      s.push_back(blade * u);
      hw.push_back(i == 0 || i == p.blade_segments ? 0.0 : 0.5 * width * u * std::sqrt(1.0 - u) / f_max);
    }
    plant_gen::add_blade(builder, blade_base, blade_dir, side, curvature, s, hw, 0.0, p.blade_columns);
  }
  plant_gen::place_on_ground(mesh);
  return mesh;
}

namespace {

void check_maize(const MaizeParams& p) {
  require(p.leaf_count >= 1 && p.leaf_count <= 40, "maize leaf_count", "in 1..40", p.leaf_count);
  require(p.stem_height > 0.0, "stem_height", "> 0 m", p.stem_height);
  require(p.stem_base_radius > 0.0, "stem_base_radius", "> 0 m", p.stem_base_radius);
  require(p.stem_top_radius > 0.0, "stem_top_radius", "> 0 m", p.stem_top_radius);
  require(p.first_leaf_height > 0.0 && p.first_leaf_height <= p.stem_height, "first_leaf_height",
          "in (0, stem_height]", p.first_leaf_height);
  require(p.last_leaf_height >= p.first_leaf_height && p.last_leaf_height <= p.stem_height, "last_leaf_height",
          "in [first_leaf_height, stem_height]", p.last_leaf_height);
  require(p.max_leaf_length > 0.0, "max_leaf_length", "> 0 m", p.max_leaf_length);
  require(p.max_leaf_width > 0.0, "max_leaf_width", "> 0 m", p.max_leaf_width);
  require(p.bottom_elevation_deg >= 0.0 && p.bottom_elevation_deg <= 89.0, "bottom_elevation_deg",
          "in [0, 89]", p.bottom_elevation_deg);
  require(p.top_elevation_deg >= 0.0 && p.top_elevation_deg <= 89.0, "top_elevation_deg", "in [0, 89]",
          p.top_elevation_deg);
  require(p.bottom_droop_deg >= 0.0 && p.bottom_droop_deg <= 180.0, "bottom_droop_deg", "in [0, 180]",
          p.bottom_droop_deg);
  require(p.top_droop_deg >= 0.0 && p.top_droop_deg <= 180.0, "top_droop_deg", "in [0, 180]", p.top_droop_deg);
  require(std::abs(p.twist_deg) <= 180.0, "twist_deg", "in [-180, 180]", p.twist_deg);
  require(p.fold_deg >= 0.0 && p.fold_deg <= 60.0, "fold_deg", "in [0, 60]", p.fold_deg);
  require(std::isfinite(p.first_azimuth_deg), "first_azimuth_deg", "finite", p.first_azimuth_deg);
  require(p.azimuth_jitter_deg >= 0.0 && p.azimuth_jitter_deg <= 180.0, "azimuth_jitter_deg", "in [0, 180]",
          p.azimuth_jitter_deg);
  require(p.elevation_jitter_deg >= 0.0 && p.elevation_jitter_deg <= 30.0, "elevation_jitter_deg",
          "in [0, 30]", p.elevation_jitter_deg);
  require(p.size_jitter >= 0.0 && p.size_jitter < 0.5, "maize size_jitter", "in [0, 0.5)", p.size_jitter);
  require(p.leaf_segments >= 2 && p.leaf_segments <= 1000, "maize leaf_segments", "in 2..1000", p.leaf_segments);
  require(p.leaf_columns >= 2 && p.leaf_columns <= 100 && p.leaf_columns % 2 == 0, "maize leaf_columns",
          "even, in 2..100", p.leaf_columns);
  require(p.stem_sides >= 3 && p.stem_sides <= 64, "stem_sides", "in 3..64", p.stem_sides);
  require(p.stem_segments >= 1 && p.stem_segments <= 1000, "stem_segments", "in 1..1000", p.stem_segments);
}

/// Maize blade width profile before normalisation: a short widening base, then a long
/// taper to a pointed tip.
double maize_width_shape(double u) {
  return (0.4 + 0.6 * std::sin(kHalfPi * std::min(u / 0.35, 1.0))) * (1.0 - u * u * std::sqrt(u));
}

/// Midrib points of a maize leaf, rows at s_i = L·i/segments, elevation e(s) = e0 −
/// droop·(s/L)^1.6, integrated segment by segment with Simpson's rule.
std::vector<Vec3> maize_midrib(const Vec3& base, double az, double e0, double droop, double length, int segments) {
  auto elevation = [&](double s) { return e0 - droop * std::pow(s / length, 1.6); };
  std::vector<Vec3> pts{base};
  const double ds = length / segments;
  for (int i = 0; i < segments; ++i) {
    const double s0 = ds * i;
    const Vec3 d0 = plant_gen::direction(az, elevation(s0));
    const Vec3 dm = plant_gen::direction(az, elevation(s0 + 0.5 * ds));
    const Vec3 d1 = plant_gen::direction(az, elevation(s0 + ds));
    pts.push_back(pts.back() + (ds / 6.0) * (d0 + 4.0 * dm + d1));
  }
  return pts;
}

}  // namespace

Mesh make_maize_like(const MaizeParams& p) {
  check_maize(p);
  Mesh mesh;
  plant_gen::MeshBuilder builder(mesh);
  plant_gen::Rng rng(p.seed);

  builder.begin_leaf("stem", false);
  std::vector<Vec3> axis;
  std::vector<double> radius;
  for (int i = 0; i <= p.stem_segments; ++i) {
    const double t = static_cast<double>(i) / p.stem_segments;
    axis.push_back({0.0, 0.0, p.stem_height * t});
    radius.push_back(lerp(p.stem_base_radius, p.stem_top_radius, t));
  }
  builder.tube(axis, radius, p.stem_sides);

  double shape_max = 0.0;
  for (int i = 0; i <= 1000; ++i) shape_max = std::max(shape_max, maize_width_shape(i / 1000.0));
  const std::size_t n = static_cast<std::size_t>(p.leaf_count);
  const int cols = p.leaf_columns;
  const double clearance = 0.02;  // m, lowest allowed point of a leaf above the ground
  for (std::size_t k = 0; k < n; ++k) {
    const double a = n > 1 ? static_cast<double>(k) / static_cast<double>(n - 1) : 0.0;
    const double x = (static_cast<double>(k) + 0.5) / static_cast<double>(n);
    const double j_az = rng.symmetric(p.azimuth_jitter_deg);
    const double j_el = rng.symmetric(p.elevation_jitter_deg);
    const double j_len = rng.symmetric(p.size_jitter);
    const double j_wid = rng.symmetric(p.size_jitter);
    const double j_droop = rng.symmetric(p.size_jitter);
    const double twist_sign = rng.uniform() < 0.5 ? -1.0 : 1.0;

    const double z = p.first_leaf_height + (p.last_leaf_height - p.first_leaf_height) * std::pow(a, 0.85);
    const double g = std::exp(-std::pow((x - 0.6) / 0.33, 2.0));
    const double length = p.max_leaf_length * (0.4 + 0.6 * g) * (1.0 + j_len);
    const double width = p.max_leaf_width * (0.65 + 0.35 * g) * (1.0 + j_wid);
    const double e0 = deg_to_rad(std::clamp(lerp(p.bottom_elevation_deg, p.top_elevation_deg, a) + j_el, 0.0, 89.0));
    double droop = deg_to_rad(lerp(p.bottom_droop_deg, p.top_droop_deg, a)) * (1.0 + j_droop);
    const double az = deg_to_rad(p.first_azimuth_deg + 180.0 * static_cast<double>(k) + j_az);
    const Vec3 h = plant_gen::horizontal(az);
    const Vec3 side0 = left_of(h);
    const double r = lerp(p.stem_base_radius, p.stem_top_radius, z / p.stem_height);
    const Vec3 base = Vec3{0.0, 0.0, z} + 0.8 * r * h;

    std::vector<double> hw(static_cast<std::size_t>(p.leaf_segments) + 1);
    for (int i = 0; i <= p.leaf_segments; ++i) {
      const double u = static_cast<double>(i) / p.leaf_segments;
      hw[static_cast<std::size_t>(i)] =
          i == p.leaf_segments ? 0.0 : 0.5 * width * maize_width_shape(u) / shape_max;
    }
    // Less droop where the full droop would bring the leaf near the ground.
    auto clears = [&](double d) {
      const std::vector<Vec3> pts = maize_midrib(base, az, e0, d, length, p.leaf_segments);
      for (std::size_t i = 0; i < pts.size(); ++i)
        if (pts[i].z - hw[i] < clearance) return false;
      return true;
    };
    if (!clears(droop)) {
      double lo = 0.0, hi = droop;
      for (int it = 0; it < 30; ++it) {
        const double mid = 0.5 * (lo + hi);
        (clears(mid) ? lo : hi) = mid;
      }
      droop = lo;
    }
    const std::vector<Vec3> mid = maize_midrib(base, az, e0, droop, length, p.leaf_segments);

    builder.begin_leaf(plant_gen::numbered("leaf", k, n), true);
    const double cf = std::cos(deg_to_rad(p.fold_deg)), sf = std::sin(deg_to_rad(p.fold_deg));
    uint32_t first = 0;
    for (int i = 0; i <= p.leaf_segments; ++i) {
      const double u = static_cast<double>(i) / p.leaf_segments;
      const std::size_t iu = static_cast<std::size_t>(i);
      if (i == p.leaf_segments) {
        builder.vertex(mid[iu]);
        continue;
      }
      const Vec3 t = plant_gen::direction(az, e0 - droop * std::pow(u, 1.6));
      const Vec3 up = glm::cross(t, side0);  // upper (adaxial) side
      const double tau = deg_to_rad(twist_sign * p.twist_deg * u);
      const Vec3 b = std::cos(tau) * side0 + std::sin(tau) * up;
      const Vec3 nrm = std::cos(tau) * up - std::sin(tau) * side0;
      for (int j = 0; j <= cols; ++j) {
        const double tt = -1.0 + 2.0 * j / cols;
        const double sign = tt < 0.0 ? -1.0 : 1.0;
        const uint32_t v = builder.vertex(mid[iu] + (hw[iu] * std::abs(tt)) * (sign * cf * b + sf * nrm));
        if (i == 0 && j == 0) first = v;
      }
    }
    builder.sheet(first, p.leaf_segments + 1, cols, false, true);
  }
  plant_gen::place_on_ground(mesh);
  return mesh;
}

namespace {

void check_shrub(const ShrubParams& p) {
  require(p.height > 0.0, "shrub height", "> 0 m", p.height);
  require(p.main_branches >= 1 && p.main_branches <= 12, "main_branches", "in 1..12", p.main_branches);
  require(p.levels >= 2 && p.levels <= 6, "levels", "in 2..6", p.levels);
  require(p.leaves_per_twig >= 1 && p.leaves_per_twig <= 20, "leaves_per_twig", "in 1..20", p.leaves_per_twig);
  require(p.trunk_radius > 0.0, "trunk_radius", "> 0 m", p.trunk_radius);
  require(p.leaf_length > 0.0 && p.leaf_length < p.height, "shrub leaf_length", "in (0, height)", p.leaf_length);
  require(p.leaf_width > 0.0, "shrub leaf_width", "> 0 m", p.leaf_width);
  require(p.leaf_droop_deg >= 0.0 && p.leaf_droop_deg <= 90.0, "leaf_droop_deg", "in [0, 90]", p.leaf_droop_deg);
  require(p.leaf_fold_deg >= 0.0 && p.leaf_fold_deg <= 60.0, "leaf_fold_deg", "in [0, 60]", p.leaf_fold_deg);
  require(p.size_jitter >= 0.0 && p.size_jitter < 0.5, "shrub size_jitter", "in [0, 0.5)", p.size_jitter);
  require(p.leaf_segments >= 2 && p.leaf_segments <= 100, "shrub leaf_segments", "in 2..100", p.leaf_segments);
  require(p.leaf_columns >= 1 && p.leaf_columns <= 100, "shrub leaf_columns", "in 1..100", p.leaf_columns);
  require(p.branch_sides >= 3 && p.branch_sides <= 32, "branch_sides", "in 3..32", p.branch_sides);
}

struct Branch {
  Vec3 a, b;        // axis from a (base) to b (tip)
  double ra, rb;    // radius at a and b, m
  double length;    // |b − a| before scaling
  int level;        // 0 = trunk
  double roll;      // phyllotactic angle carried to the children
};

/// `d` pulled toward the vertical and away from the trunk axis, and kept from pointing
/// far below the horizontal.
Vec3 tropism(const Vec3& d, const Vec3& at, double up, double out) {
  Vec3 radial{at.x, at.y, 0.0};
  const double r = glm::length(radial);
  radial = r > 1e-9 ? radial / r : Vec3{0.0};
  Vec3 v = glm::normalize(d + up * Vec3{0.0, 0.0, 1.0} + out * radial);
  if (v.z < -0.2) v = glm::normalize(Vec3{v.x, v.y, 0.0} + Vec3{0.0, 0.0, -0.2});
  return v;
}

}  // namespace

Mesh make_shrub(const ShrubParams& p) {
  check_shrub(p);
  plant_gen::Rng rng(p.seed);
  const double golden = deg_to_rad(137.50776405003785);

  // Skeleton in relative units (trunk length 1), scaled to the height below.
  std::vector<Branch> branches;
  const double trunk_tilt = deg_to_rad(rng.uniform(0.0, 6.0));
  const double trunk_az = rng.uniform(0.0, kTwoPi);
  branches.push_back({Vec3{0.0}, 0.3 * plant_gen::direction(trunk_az, kHalfPi - trunk_tilt), p.trunk_radius,
                      0.85 * p.trunk_radius, 0.3, 0, rng.uniform(0.0, kTwoPi)});
  for (std::size_t i = 0; i < branches.size(); ++i) {
    const Branch parent = branches[i];  // a copy: push_back below may reallocate
    if (parent.level >= p.levels) continue;
    const Vec3 pdir = (parent.b - parent.a) / parent.length;
    auto add = [&](double frac, const Vec3& d, double len, double roll) {
      const Vec3 at = parent.a + frac * (parent.b - parent.a);
      const double r0 = 0.7 * lerp(parent.ra, parent.rb, frac);
      branches.push_back({at, at + len * d, r0, 0.75 * r0, len, parent.level + 1, roll});
    };
    if (parent.level == 0) {
      for (int k = 0; k < p.main_branches; ++k) {
        const double az = trunk_az + kTwoPi * k / p.main_branches + rng.symmetric(0.35);
        const double el = deg_to_rad(rng.uniform(45.0, 70.0));
        const double len = 1.0 * (1.0 + rng.symmetric(0.1));
        add(1.0, plant_gen::direction(az, el), len, rng.uniform(0.0, kTwoPi));
      }
      continue;
    }
    double roll = parent.roll;
    const double fracs[2] = {0.45, 0.75};
    for (double frac : fracs) {
      roll += golden;
      const double angle = deg_to_rad(rng.uniform(35.0, 50.0));
      const double len = 0.6 * parent.length * (1.0 + rng.symmetric(0.1));
      const Vec3 axis = plant_gen::rotate(plant_gen::any_perpendicular(pdir), pdir, roll);
      const Vec3 d = tropism(plant_gen::rotate(pdir, axis, angle), parent.a + frac * (parent.b - parent.a), 0.25, 0.1);
      add(frac, d, len, roll);
    }
    const double bend = deg_to_rad(rng.uniform(8.0, 18.0));
    const double bend_roll = rng.uniform(0.0, kTwoPi);
    const double len = 0.7 * parent.length * (1.0 + rng.symmetric(0.1));
    const Vec3 axis = plant_gen::rotate(plant_gen::any_perpendicular(pdir), pdir, bend_roll);
    add(1.0, tropism(plant_gen::rotate(pdir, axis, bend), parent.b, 0.15, 0.1), len, roll + golden);
  }
  double top = 0.0;
  for (const Branch& br : branches) top = std::max({top, br.a.z, br.b.z});
  const double scale = (p.height - 0.5 * p.leaf_length) / top;
  for (Branch& br : branches) {
    br.a *= scale;
    br.b *= scale;
  }

  Mesh mesh;
  plant_gen::MeshBuilder builder(mesh);
  std::size_t twigs = 0;
  for (std::size_t i = 0; i < branches.size(); ++i) {
    builder.begin_leaf(plant_gen::numbered("branch", i, branches.size()), false);
    builder.tube({branches[i].a, branches[i].b}, {branches[i].ra, branches[i].rb}, p.branch_sides);
    if (branches[i].level >= p.levels - 1) ++twigs;
  }
  const std::size_t leaf_count = twigs * static_cast<std::size_t>(p.leaves_per_twig);
  plant_gen::Rng leaf_rng(plant_gen::derive_seed(p.seed, 1));
  std::size_t leaf = 0;
  for (const Branch& br : branches) {
    if (br.level < p.levels - 1) continue;
    const Vec3 tdir = glm::normalize(br.b - br.a);
    const Vec3 ref = plant_gen::any_perpendicular(tdir);
    double roll = br.roll;
    for (int j = 0; j < p.leaves_per_twig; ++j) {
      roll += golden;
      const double frac = 0.3 + 0.7 * (j + 1.0) / p.leaves_per_twig;
      const double size = 1.0 + leaf_rng.symmetric(p.size_jitter);
      const double aspect = 1.0 + leaf_rng.symmetric(0.5 * p.size_jitter);
      const double spread = deg_to_rad(leaf_rng.uniform(45.0, 70.0));
      const double tilt = deg_to_rad(leaf_rng.symmetric(20.0));
      // Leaf direction: off the twig by `spread`, then clamped to a near-horizontal band.
      const Vec3 axis = plant_gen::rotate(ref, tdir, roll);
      Vec3 d = plant_gen::rotate(tdir, axis, spread);
      Vec3 hd{d.x, d.y, 0.0};
      if (glm::length(hd) < 1e-6) hd = plant_gen::rotate(ref, tdir, roll + kHalfPi);
      hd.z = 0.0;
      const double az = std::atan2(hd.x, hd.y);
      const double el = std::clamp(std::asin(std::clamp(d.z, -1.0, 1.0)), deg_to_rad(-30.0), deg_to_rad(40.0));
      d = plant_gen::direction(az, el);
      const Vec3 side = plant_gen::rotate(left_of(plant_gen::horizontal(az)), d, tilt);
      const double r_here = lerp(br.ra, br.rb, frac);
      const Vec3 base = br.a + frac * (br.b - br.a) + r_here * plant_gen::horizontal(az);
      builder.begin_leaf(plant_gen::numbered("leaf", leaf++, leaf_count), true);
      plant_gen::add_elliptic_leaf(builder, base, d, side, p.leaf_length * size, p.leaf_width * size * aspect,
                                   deg_to_rad(p.leaf_droop_deg), deg_to_rad(p.leaf_fold_deg), p.leaf_segments,
                                   p.leaf_columns);
    }
  }
  plant_gen::place_on_ground(mesh);
  return mesh;
}

}  // namespace skyleaf
