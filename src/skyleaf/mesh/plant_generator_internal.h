#pragma once
// Internal to the plant generator files (plant_generator.cpp, plant_generator_shrub.cpp):
// the portable random numbers and the mesh-building primitives. Not a public header.
#include "skyleaf/core/math.h"
#include "skyleaf/mesh/mesh.h"

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace skyleaf::plant_gen {

/// Random numbers that are the same on every standard library: std::mt19937_64's output
/// sequence is fixed by the standard; every distribution here is written out by hand.
/// (Transcendental functions still come from the platform's libm.)
class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}
  uint64_t bits() { return engine_(); }
  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// Uniform in [−half_width, half_width).
  double symmetric(double half_width) { return half_width * (2.0 * uniform() - 1.0); }

 private:
  std::mt19937_64 engine_;
};

/// A derived seed for a sub-stream (splitmix64 of seed + stream), so that independent
/// parts of a plant do not shift each other's random numbers.
uint64_t derive_seed(uint64_t seed, uint64_t stream);

/// Appends organs to a Mesh, one organ (Leaf) at a time, its triangles contiguous and in
/// leaf order, so triangle_source_face (= triangle index) is the face order write_obj
/// produces.
class MeshBuilder {
 public:
  explicit MeshBuilder(Mesh& mesh) : mesh_(mesh) {}

  /// Starts a new organ; the triangles that follow belong to it.
  void begin_leaf(std::string name, bool receiver);
  uint32_t vertex(const Vec3& p);
  /// A triangle over three vertices (counter-clockwise = front). Checked: finite, non-zero
  /// area — a degenerate triangle is a bug of the generator.
  void triangle(uint32_t a, uint32_t b, uint32_t c);

  /// Triangulates a sheet whose vertices were added row by row from `first`: `rows` rows,
  /// each `cols` + 1 vertices across (t from −1 to +1), except the first and/or the last
  /// row, which may be collapsed to one vertex (a pointed base/tip). With rows running
  /// along ∂s and columns along ∂t, the front face is ∂s × ∂t.
  void sheet(uint32_t first, int rows, int cols, bool first_collapsed, bool last_collapsed);

  /// A closed tube along `axis` (≥ 2 points, distinct consecutive points) with a radius
  /// per axis point: `sides`-gon rings perpendicular to the local axis direction, side
  /// walls facing outward and both ends capped (fans over the ring vertices, so every
  /// edge is shared by exactly two triangles).
  void tube(const std::vector<Vec3>& axis, const std::vector<double>& radius, int sides);

 private:
  Mesh& mesh_;
};

/// Translates the mesh vertically so that its lowest vertex is at z = 0 exactly.
void place_on_ground(Mesh& mesh);

/// "<prefix>_<index>" with the index zero-padded to the width of `count - 1` (≥ 3 digits).
std::string numbered(const std::string& prefix, std::size_t index, std::size_t count);

/// A unit vector perpendicular to unit `d`.
Vec3 any_perpendicular(const Vec3& d);

/// `v` rotated by `angle` (rad) about unit `axis` (right-hand rule).
Vec3 rotate(const Vec3& v, const Vec3& axis, double angle);

/// Unit horizontal direction of an azimuth, clockwise from north (+y).
inline Vec3 horizontal(double azimuth_rad) { return {std::sin(azimuth_rad), std::cos(azimuth_rad), 0.0}; }

/// Unit vector of an azimuth and an elevation above the horizontal.
inline Vec3 direction(double azimuth_rad, double elevation_rad) {
  return std::cos(elevation_rad) * horizontal(azimuth_rad) + Vec3{0.0, 0.0, std::sin(elevation_rad)};
}

/// A blade along a constant-curvature midrib: it starts at `base` heading along unit
/// `dir`; unit `side` (perpendicular to `dir`) is the width direction and the front face
/// is dir × side. `curvature` (rad/m) bends the midrib about `side`, positive toward the
/// back (a leaf facing up droops), negative toward the front (it curls up). Row i is at
/// arc length s[i] with half-width half_width[i] (a first/last half-width of 0 makes a
/// pointed base/tip); `cols` columns across. `fold_rad` lifts both halves toward the
/// front (a V about the midrib; the width along each half is kept).
void add_blade(MeshBuilder& builder, const Vec3& base, const Vec3& dir, const Vec3& side,
               double curvature, const std::vector<double>& s, const std::vector<double>& half_width,
               double fold_rad, int cols);

/// An elliptic blade of `length` × `width` via add_blade: `segments` rows along
/// (u = (1 − cos πt)/2, half-width (width/2)·sin πt, so the outline is an inscribed
/// polygon of the ellipse), bent by `droop_rad` in all.
void add_elliptic_leaf(MeshBuilder& builder, const Vec3& base, const Vec3& dir, const Vec3& side,
                       double length, double width, double droop_rad, double fold_rad, int segments,
                       int cols);

/// Throws InputError "<what> must be <rule> (got <value>)" unless `ok`.
void require(bool ok, const char* what, const char* rule, double value);

}  // namespace skyleaf::plant_gen
